"""The worker-side time budget: stop a stage of a check when its time is up.

Inside the checker's worker process (:mod:`symvib.checking.sandbox`),
:func:`budget` bounds a stage of a job with ``SIGALRM`` so that a slow
simplification gives way to numeric sampling before the hard limit is reached.
"""

from __future__ import annotations

import contextlib
import signal
import threading
import time

__all__ = ["OutOfTime", "budget", "expired"]


class OutOfTime(Exception):
    """Raised inside the worker when a :func:`budget` runs out (internal)."""


_deadlines: list[float] = []


def _alarm(_signum, _frame):
    raise OutOfTime


def expired() -> bool:
    """Whether the innermost running :func:`budget` has run out."""
    return bool(_deadlines) and _deadlines[-1] <= time.monotonic()


@contextlib.contextmanager
def budget(seconds: float):
    """Interrupt the block with :class:`OutOfTime` after ``seconds`` (main thread, POSIX).

    Budgets nest: an inner one never outlasts the outer, and when the outer
    has run out by the time the inner block ends, :class:`OutOfTime` is raised
    there. Pure-Python work is interrupted between bytecodes; a long call into
    C finishes first. Where ``SIGALRM`` is unavailable, or off the main thread,
    the block runs unbounded (the worker's hard limit still applies).

    Examples
    --------
    >>> import time
    >>> try:
    ...     with budget(0.05):
    ...         time.sleep(1)
    ... except OutOfTime:
    ...     print("stopped")
    stopped
    """
    usable = (hasattr(signal, "setitimer")
              and threading.current_thread() is threading.main_thread())
    if not usable:
        yield
        return
    now = time.monotonic()
    deadline = now + max(seconds, 0.0)
    if _deadlines:
        deadline = min(deadline, _deadlines[-1])
    if deadline <= now:
        raise OutOfTime
    previous = signal.signal(signal.SIGALRM, _alarm) if not _deadlines else None
    _deadlines.append(deadline)
    signal.setitimer(signal.ITIMER_REAL, deadline - now)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        _deadlines.pop()
        if _deadlines:
            left = _deadlines[-1] - time.monotonic()
            if left <= 0:
                raise OutOfTime
            signal.setitimer(signal.ITIMER_REAL, left)
        else:
            signal.signal(signal.SIGALRM, previous)
