"""Shared fixtures, and the ``slow`` marker for the tests a contributor skips while iterating.

``pytest -m "not slow"`` leaves out the notebooks (a Jupyter kernel each), the
command run as a subprocess, the property-based tests (every ``hypothesis``
test), the PDF compiles and the tests listed in :data:`SLOW_TESTS` (measured
with ``--durations``: several seconds each on a 2-core machine); CI runs
everything.
"""

import os
import shutil
from pathlib import Path

import pytest

#: Test files whose every test is slow: a subprocess, a kernel or many generated examples each.
SLOW_FILES = {"test_notebooks.py", "test_cli.py"}
SLOW_SUFFIX = "_properties.py"


#: Tests (``file::name``, every parametrization) that take several seconds each, from
#: ``python -m pytest -n 2 --durations=0`` of the whole suite.
SLOW_TESTS: set[str] = set()


def _is_slow(item) -> bool:
    name = Path(str(item.fspath)).name
    return (name in SLOW_FILES or name.endswith(SLOW_SUFFIX)
            or "pdflatex" in getattr(item, "fixturenames", ())
            or getattr(getattr(item, "obj", None), "is_hypothesis_test", False)
            or f"{name}::{getattr(item, 'originalname', item.name)}" in SLOW_TESTS)


def pytest_collection_modifyitems(config, items):
    for item in items:
        if _is_slow(item):
            item.add_marker(pytest.mark.slow)


@pytest.fixture
def pdflatex():
    """The path of pdflatex: skipped when it is missing locally, a failure in CI."""
    found = shutil.which("pdflatex")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is required in CI (.ci/run installs TeX Live)")
        pytest.skip("pdflatex is not installed (Debian: texlive-latex-base, -recommended)")
    return found


# The checker's time limit is the caller's wall time, and the stages inside a check count
# CPU time (so a verdict does not depend on load). The suite runs its checks on a shared
# machine, two test processes at once: give each check the wall time of a busy server
# (the stages' shares grow with it too, so not more than needed: 20 s is 4x the default).
# The limit itself is tested with explicit timeouts (tests/test_sandbox.py, test_check.py).
os.environ.setdefault("SYMVIB_CHECK_TIMEOUT", "20")
