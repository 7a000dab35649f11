"""Shared fixtures, and the ``slow`` marker for the tests a contributor skips while iterating.

``pytest -m "not slow"`` leaves out the notebooks (a Jupyter kernel each), the
command run as a subprocess (tests/test_cli.py marks its few; the rest run it
in-process), the property-based tests (every ``hypothesis`` test), the PDF
compiles and the tests of :data:`SLOW_TESTS`, slower than :data:`SLOW_SECONDS` in the
run recorded in tests/durations.txt; CI runs everything.
"""

import gc
import os
import shutil
from pathlib import Path

import pytest

#: Test files whose every test is slow: a kernel or many generated examples each.
SLOW_FILES = {"test_notebooks.py"}
SLOW_SUFFIX = "_properties.py"


#: A test function is slow when one of its cases took longer than this, in seconds, in the
#: whole-suite run recorded in tests/durations.txt (``python -m pytest -n 2`` on the quiet
#: 2-core machine; regenerate it with tests/_durations.py): the comparison table of the
#: checker, the model derivations, the numeric cross-checks.
SLOW_SECONDS = 0.12
#: How many of the longest tests (by their total time) xdist starts first.
FIRST = 12


def _durations() -> dict[str, tuple[float, float]]:
    """``{"file.py::function": (longest case, total)}`` from tests/durations.txt."""
    found = {}
    path = Path(__file__).with_name("durations.txt")
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            longest, total, key = line.split(maxsplit=2)
            found[key] = (float(longest), float(total))
    return found


DURATIONS = _durations()
#: Tests (``file::name``, every parametrization) slower than :data:`SLOW_SECONDS`.
SLOW_TESTS: set[str] = {key for key, (longest, _) in DURATIONS.items()
                        if longest > SLOW_SECONDS}


def _is_slow(item) -> bool:
    name = Path(str(item.fspath)).name
    return (name in SLOW_FILES or name.endswith(SLOW_SUFFIX)
            or "pdflatex" in getattr(item, "fixturenames", ())
            or getattr(getattr(item, "obj", None), "is_hypothesis_test", False)
            or _key(item) in SLOW_TESTS)


#: The longest tests of the suite (``file::name``, every parametrization), from
#: tests/durations.txt: under xdist they are collected first, so that no worker starts one
#: when the others have run out of tests (``--dist worksteal`` in pyproject.toml lets an
#: idle worker take the tests still queued on a busy one).
LONGEST = tuple(sorted(DURATIONS, key=lambda key: -DURATIONS[key][1])[:FIRST])


def _key(item) -> str:
    return f"{Path(str(item.fspath)).name}::{getattr(item, 'originalname', item.name)}"


def pytest_collection_modifyitems(config, items):
    for item in items:
        if _is_slow(item):
            item.add_marker(pytest.mark.slow)
    if hasattr(config, "workerinput"):      # an xdist worker: every worker sorts alike
        rank = {key: index for index, key in enumerate(LONGEST)}
        items.sort(key=lambda item: rank.get(_key(item), len(rank)))   # stable: the rest keep


# Collection imports sympy, scipy, matplotlib and every module and builds ~5,000 test items,
# all of which live to the end: CPython's full garbage collections walk them again and
# again. Collect with fewer full collections, then move what collection built out of the
# collector's sight (gc.freeze) and restore the usual thresholds for the tests themselves.
# Measured (CPU): collect-only 11.6 s -> 9.7 s; tests/test_free.py + test_prose.py, not slow,
# 5.0 s -> 4.2 s. Nothing is kept alive that collection had not kept already.
_GC_THRESHOLDS = gc.get_threshold()
gc.set_threshold(_GC_THRESHOLDS[0], _GC_THRESHOLDS[1], 100)


def pytest_collection_finish(session):
    gc.collect()
    gc.freeze()
    gc.set_threshold(*_GC_THRESHOLDS)


def pytest_unconfigure(config):
    """Collect once more, then freeze what is left: pytest's cleanup after this hook runs
    five full collections to bring out unraisable exceptions, and each walked the whole
    heap the tests leave behind (SymPy's caches, kept results) again. This collection
    finds the same garbage and runs the same finalizers while pytest's hook still
    listens; the five that follow find nothing and walk nothing."""
    gc.collect()
    gc.freeze()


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
# (20 s is 4x the default). It is wall time only: the stages still share at most the
# default 5 s of CPU, so the suite checks with the work a user's check gets.
# The limit itself is tested with explicit timeouts (tests/test_sandbox.py, test_check.py).
os.environ.setdefault("SYMVIB_CHECK_TIMEOUT", "20")
