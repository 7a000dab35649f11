"""The CPU-time budget: stop a stage of symbolic work when its time is up.

Inside the checker's worker process (:mod:`symvib.checking.sandbox`),
:func:`budget` bounds a stage of a job in CPU seconds (``ITIMER_PROF``) so that a slow
simplification gives way to numeric sampling before the hard limit is reached.
It lives at the package level so that modules the checker imports (the model,
the derivation) can bound their heavy steps too; :mod:`symvib.checking.budget`
re-exports it.
"""

from __future__ import annotations

import contextlib
import functools
import math
import signal
import threading
import time

from .errors import ModelError

__all__ = ["OutOfTime", "budget", "expired", "limited"]


class OutOfTime(Exception):
    """Raised inside the worker when a :func:`budget` runs out (internal)."""


_deadlines: list[float] = []


def _alarm(_signum, _frame):
    raise OutOfTime


def _clock() -> float:
    """CPU seconds of this process: what a budget counts."""
    return time.process_time()


def expired() -> bool:
    """Whether the innermost running :func:`budget` has run out."""
    return bool(_deadlines) and _deadlines[-1] <= _clock()


@contextlib.contextmanager
def budget(seconds: float):
    """Interrupt the block with :class:`OutOfTime` after ``seconds`` of CPU time (main thread, POSIX).

    A budget counts the process's CPU time (``ITIMER_PROF``), not the wall
    clock, so that what a stage of a check gets done within its budget -- and
    so the verdict -- does not depend on how busy the machine is; the caller's
    wall-time limit is the sandbox's (:mod:`symvib.checking.sandbox`). Budgets nest: an inner one never outlasts the outer, and when the outer
    has run out by the time the inner block ends, :class:`OutOfTime` is raised
    there. Pure-Python work is interrupted between bytecodes; a long call into
    C finishes first; time spent waiting (``sleep``, I/O) is not counted. Where ``SIGPROF`` is unavailable, or off the main thread,
    the block runs unbounded (the worker's hard limit still applies).

    Examples
    --------
    >>> try:
    ...     with budget(0.05):
    ...         while True:
    ...             pass
    ... except OutOfTime:
    ...     print("stopped")
    stopped
    """
    usable = (hasattr(signal, "setitimer") and hasattr(signal, "SIGPROF")
              and threading.current_thread() is threading.main_thread())
    if not usable:
        yield
        return
    now = _clock()
    deadline = now + max(seconds, 0.0)
    if _deadlines:
        deadline = min(deadline, _deadlines[-1])
    if deadline <= now:
        raise OutOfTime
    previous = signal.signal(signal.SIGPROF, _alarm) if not _deadlines else None
    _deadlines.append(deadline)
    signal.setitimer(signal.ITIMER_PROF, deadline - now)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        _deadlines.pop()
        if _deadlines:
            left = _deadlines[-1] - _clock()
            if left <= 0:
                raise OutOfTime
            signal.setitimer(signal.ITIMER_PROF, left)
        else:
            signal.signal(signal.SIGPROF, previous)


def limited(seconds: float, what: str):
    """Decorate a public function so that it gives up after ``seconds`` of CPU time.

    The heavy symbolic step of an entry point (building a model from an
    equation, a derivation) runs under :func:`budget`; when the budget runs out
    the call ends in a :class:`~symvib.errors.ModelError` that names the bound,
    instead of running for minutes. This is a backstop behind the size bounds
    (:func:`symvib.parsing.estimate_terms`), which refuse most large input at
    once; it holds on the main thread only (see :func:`budget`).

    Examples
    --------
    >>> @limited(0.05, "spinning")
    ... def spin():
    ...     while True:
    ...         pass
    >>> spin()
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: spinning took more than 0.05 s of CPU time, the bound on it; the input is too large to work on by hand (make it smaller, or substitute numbers)
    """
    def decorate(function):
        @functools.wraps(function)
        def bounded(*args, **kwargs):
            outer = _deadlines[-1] if _deadlines else math.inf
            mine = _clock() + seconds
            try:
                with budget(seconds):
                    return function(*args, **kwargs)
            except OutOfTime:
                if outer <= mine:            # an enclosing budget ran out: its OutOfTime
                    raise
                raise ModelError(f"{what} took more than {seconds:g} s of CPU time, the bound "
                                 "on it; the input is too large to work on by hand (make it "
                                 "smaller, or substitute numbers)") from None
        return bounded
    return decorate
