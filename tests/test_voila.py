"""A lesson as a student sees it without Python (issue 16): Voilà in a headless Chromium.

Voilà serves the student's version of lesson 4 on 127.0.0.1; Debian's
``/usr/bin/chromium``, driven by playwright (no browser of its own: the
``executable_path``), opens it. The page must show the lesson's figures, the
slider figure must redraw when its ζ slider moves, and an answer typed into
the exercise's box must get its verdict from ``symvib.check``. Screenshots are
saved (to ``$SYMVIB_SCREENSHOTS`` if set, else the test's temporary folder) to
be looked at.

Locally a missing Voilà, playwright or Chromium skips the test; in CI
(``CI=true``), where ``.ci/run`` installs them, it fails instead.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
LESSON = "04_forced_vibration_resonance.ipynb"
CHROMIUM = "/usr/bin/chromium"
#: Seconds for Voilà to start, and for it to execute the lesson and render it.
START_SECONDS, RENDER_SECONDS = 60, 240


def _needed():
    """playwright's sync API, or a skip (a failure in CI) naming what is missing."""
    missing = [name for name in ("voila", "playwright") if shutil.which(name) is None
               and not _importable(name)]
    if not Path(CHROMIUM).exists():
        missing.append(CHROMIUM)
    if missing:
        message = f"the Voilà test needs {', '.join(missing)} (.ci/run installs them)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    from playwright.sync_api import sync_playwright

    return sync_playwright


def _importable(name: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(name) is not None


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture
def screenshots(tmp_path) -> Path:
    folder = Path(os.environ.get("SYMVIB_SCREENSHOTS", tmp_path))
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@pytest.fixture
def voila(tmp_path):
    """The URL of the lesson served by a Voilà of this Python on 127.0.0.1; stopped after."""
    _needed()
    port = _free_port()
    env = {**os.environ, "MPLBACKEND": "Agg",
           "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    log = (tmp_path / "voila.log").open("w")
    server = subprocess.Popen(
        [sys.executable, "-m", "voila", LESSON, "--no-browser", f"--port={port}",
         "--Voila.ip=127.0.0.1", "--Voila.port_retries=0"],
        cwd=ROOT / "notebooks", env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}/"
    try:
        deadline = time.monotonic() + START_SECONDS
        while True:
            try:
                with urllib.request.urlopen(url + "api", timeout=5):
                    break
            except urllib.error.HTTPError:            # an answer, if a refusal: it is up
                break
            except OSError:
                if server.poll() is not None or time.monotonic() > deadline:
                    log.flush()
                    raise AssertionError("Voilà did not start:\n"
                                         + (tmp_path / "voila.log").read_text()[-3000:])
                time.sleep(0.5)
        yield url
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()


def test_a_student_moves_a_slider_and_gets_a_verdict_in_voila(voila, screenshots):
    sync_playwright = _needed()
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, headless=True,
                                             args=["--no-sandbox", "--disable-gpu"])
        try:
            page = browser.new_page(viewport={"width": 1100, "height": 900})
            page.goto(voila, timeout=RENDER_SECONDS * 1000)
            figure = page.locator(".symvib-figure").first
            figure.wait_for(timeout=RENDER_SECONDS * 1000)
            # the page loaded: the lesson's title, its static figures, the slider figure
            assert page.locator("h1").first.inner_text().startswith("4. Forced harmonic vibration")
            assert page.locator("img").count() >= 4
            figure.scroll_into_view_if_needed()
            page.screenshot(path=str(screenshots / "voila-1-loaded.png"))

            # a slider moves: ζ up by ten steps from the keyboard (PageUp: five), and the
            # picture redraws
            image = figure.locator("img").first
            before = image.get_attribute("src")
            readout = figure.locator(".widget-readout").first
            assert readout.inner_text().strip() == "0.10"
            handle = figure.locator(".noUi-handle").first
            handle.focus()
            for _ in range(2):
                handle.press("PageUp")
            page.wait_for_function(
                "([img, before]) => img.getAttribute('src') !== before",
                arg=[image.element_handle(), before], timeout=30_000)
            assert readout.inner_text().strip() == "0.20"
            figure.screenshot(path=str(screenshots / "voila-2-slider-moved.png"))

            # a typed answer gets its verdict, with the explanation
            exercise = page.locator(".symvib-exercise").first
            exercise.scroll_into_view_if_needed()
            assert "No answer yet." in exercise.inner_text()
            box = exercise.locator("input[type=text]")
            box.fill("1/zeta")
            exercise.locator("button", has_text="Check").click()
            page.wait_for_function("el => el.innerText.includes('Not yet')",
                                   arg=exercise.element_handle(), timeout=60_000)
            assert "Your answer is 2 times the reference" in exercise.inner_text()
            exercise.screenshot(path=str(screenshots / "voila-3-wrong-answer.png"))
            box.fill("1/(2*zeta)")
            box.press("Enter")
            page.wait_for_function("el => el.innerText.includes('Correct')",
                                   arg=exercise.element_handle(), timeout=60_000)
            assert "Correct: equivalent (exact)" in exercise.inner_text()
            exercise.screenshot(path=str(screenshots / "voila-4-right-answer.png"))
        finally:
            browser.close()
