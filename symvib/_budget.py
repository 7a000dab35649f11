"""The CPU-time budget: stop a stage of symbolic work when its time is up.

:func:`budget` bounds a block in CPU seconds, in any thread. Inside the
checker's worker process (:mod:`symvib.checking.sandbox`) it lets a slow
simplification give way to numeric sampling before the hard limit is reached;
in the calling process :func:`limited` bounds the heavy step of an entry point
(a derivation, identifying m, c and k), and :func:`time_limit` lets a caller
give that step more time, or less. It lives at the package level so that
modules the checker imports (the model, the derivation) can bound their heavy
steps too; :mod:`symvib.checking.budget` re-exports it.

How a budget interrupts the block:

- On the main thread, ``SIGPROF`` (``ITIMER_PROF``) counts the process's CPU time
  (:func:`time.process_time`).
- On any other thread (a web server's, a thread pool's), one watcher thread
  reads the thread's own CPU clock (``pthread_getcpuclockid``; where that is
  missing, the wall clock) and raises :class:`OutOfTime` in it with
  ``PyThreadState_SetAsyncExc``. The watcher runs only while a budget is held
  and ends with the last one.

Either way the exception arrives between bytecodes (a long call into C finishes
first), and it is raised again every :data:`REFIRE` seconds while the block runs
past its deadline, so code that swallows one (SymPy's ``except Exception``) does
not leave the block unbounded.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import gc
import math
import os
import signal
import threading
import time

from .errors import ModelError, SymvibTypeError

__all__ = ["OutOfTime", "budget", "expired", "limited", "time_limit", "untrusted",
           "UNTRUSTED_SECONDS", "REFIRE"]

#: CPU seconds the heavy step of input from outside the program (a model file read by
#: :func:`symvib.load_model`, the command) gets, unless the caller's :func:`time_limit` says.
UNTRUSTED_SECONDS = 5.0
#: Seconds between two OutOfTime raised into a block past its deadline.
REFIRE = 0.05


class OutOfTime(Exception):
    """Raised inside a :func:`budget` block when the budget runs out (internal)."""


# --------------------------------------------------------------------------- state per thread

class _State:
    """One thread's budgets: its deadlines (innermost last, never later than the one
    before) on its clock, and the time limits the caller set (:func:`time_limit`)."""

    def __init__(self) -> None:
        self.ident = threading.get_ident()
        self.main = threading.current_thread() is threading.main_thread()
        self.deadlines: list[float] = []
        self.limits: list[float] = []
        self.leaving = False
        self.fired: float | None = None          # the clock when OutOfTime was last raised
        self.postponed = 0                       # signals put off in a row (main thread)
        self.previous = None                     # the SIGPROF handler before the first budget
        self.clockid = None
        if self.main:
            self.clock = time.process_time
        elif _THREAD_CLOCK:
            self.clockid = time.pthread_getcpuclockid(self.ident)
            self.clock = time.thread_time
        else:
            self.clock = time.monotonic

    def read(self) -> float:
        """The thread's clock, read from another thread (the watcher)."""
        if self.clockid is None:
            return self.clock()
        return time.clock_gettime(self.clockid)


_THREAD_CLOCK = hasattr(time, "pthread_getcpuclockid") and hasattr(time, "clock_gettime")
_SIGNALS = hasattr(signal, "setitimer") and hasattr(signal, "SIGPROF")
_ASYNC = getattr(getattr(ctypes, "pythonapi", None), "PyThreadState_SetAsyncExc", None)
_local = threading.local()


def _state() -> _State:
    """This thread's budgets (a plain object, so that the watcher thread reads the same)."""
    try:
        return _local.state
    except AttributeError:
        _local.state = _State()
        return _local.state


def _usable(state: _State) -> bool:
    return _SIGNALS if state.main else _ASYNC is not None


def expired() -> bool:
    """Whether the innermost running :func:`budget` of this thread has run out."""
    state = _state()
    return bool(state.deadlines) and state.deadlines[-1] <= state.clock()


# --------------------------------------------------------------------------- the main thread

#: Signals in a row that land in a finalizer (:func:`_finalizing`) and are put off by a
#: millisecond each; the next one raises wherever it lands.
_POSTPONED = 100


def _alarm(_signum, frame):
    """SIGPROF: raise OutOfTime once the process's CPU clock has passed the deadline (a
    signal that comes early, by the kernel's accounting, is left to the next one).

    A signal that lands in a garbage collector's callback or a ``__del__`` is put off by a
    millisecond of CPU: raised there, OutOfTime would not reach the block -- Python prints
    it ("Exception ignored in ...") and goes on -- and the block would run another
    :data:`REFIRE` seconds."""
    state = _state()
    if state.deadlines and not state.leaving and state.deadlines[-1] <= state.clock():
        if state.postponed < _POSTPONED and _finalizing(frame):
            state.postponed += 1
            _arm(0.001)
            return
        state.postponed = 0
        raise OutOfTime


def _finalizing(frame) -> bool:
    """Whether ``frame`` runs inside one of ``gc.callbacks`` or a ``__del__`` method."""
    callbacks = {getattr(getattr(callback, "__func__", callback), "__code__", None)
                 for callback in gc.callbacks}
    while frame is not None:
        if frame.f_code in callbacks or frame.f_code.co_name == "__del__":
            return True
        frame = frame.f_back
    return False


def _arm(seconds: float) -> None:
    signal.setitimer(signal.ITIMER_PROF, max(seconds, 0.001), REFIRE)


def _enter_main(state: _State, deadline: float, now: float) -> None:
    if not state.deadlines:
        state.previous = signal.signal(signal.SIGPROF, _alarm)
    state.deadlines.append(deadline)
    _arm(deadline - now)


def _leave_main(state: _State) -> None:
    signal.setitimer(signal.ITIMER_PROF, 0)
    state.deadlines.pop()
    if state.deadlines:
        _arm(state.deadlines[-1] - state.clock())
    else:
        signal.signal(signal.SIGPROF, state.previous)


# --------------------------------------------------------------------------- other threads

_lock = threading.Condition(threading.Lock())
_watched: dict[int, _State] = {}
_watcher: threading.Thread | None = None


def _raise_in(ident: int, error) -> None:
    """Raise ``error`` in the thread ``ident`` at its next bytecode; None takes back one
    raised but not yet arrived."""
    _ASYNC(ctypes.c_ulong(ident), None if error is None else ctypes.py_object(error))


def _watch() -> None:
    """The watcher thread: raise OutOfTime in each watched thread past its deadline.

    A thread's CPU time runs no faster than the wall clock, so waiting the time
    left never oversleeps a deadline. It ends when no thread holds a budget.
    """
    global _watcher
    with _lock:
        while _watched:
            pause = 1.0
            for ident, state in list(_watched.items()):
                try:
                    now = state.read()
                except OSError:                  # the thread is gone
                    del _watched[ident]
                    continue
                left = state.deadlines[-1] - now
                if left <= 0 and not state.leaving:
                    if state.fired is None or now - state.fired >= REFIRE:
                        _raise_in(ident, OutOfTime)
                        state.fired = now
                    left = REFIRE
                pause = min(pause, max(left, 0.001))
            _lock.wait(pause)
        _watcher = None


def _enter_thread(state: _State, deadline: float) -> None:
    global _watcher
    with _lock:
        state.deadlines.append(deadline)
        state.fired = None
        _watched[state.ident] = state
        if _watcher is None:
            _watcher = threading.Thread(target=_watch, name="symvib budget watcher", daemon=True)
            _watcher.start()
        _lock.notify()


def _leave_thread(state: _State) -> None:
    with _lock:
        state.deadlines.pop()
        state.fired = None
        if not state.deadlines:
            _watched.pop(state.ident, None)
        _raise_in(state.ident, None)             # an OutOfTime raised but not yet arrived
        _lock.notify()


def _forget_after_fork() -> None:
    global _watcher, _lock
    _lock = threading.Condition(threading.Lock())
    _watched.clear()
    _watcher = None


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_after_fork)


# --------------------------------------------------------------------------- budget

@contextlib.contextmanager
def budget(seconds: float):
    """Interrupt the block with :class:`OutOfTime` after ``seconds`` of CPU time.

    On the main thread a budget counts the process's CPU time (``SIGPROF``),
    on another thread that thread's own CPU time (where the platform has no
    per-thread CPU clock, the wall clock), not the wall clock, so that what a
    stage of a check gets done within its budget -- and so the verdict -- does
    not depend on how busy the machine is; the caller's wall-time limit is the
    sandbox's (:mod:`symvib.checking.sandbox`). Budgets nest, in each thread on
    its own: an inner one never outlasts the outer, and when the outer has run
    out by the time the inner block ends, :class:`OutOfTime` is raised there.
    Pure-Python work is interrupted between bytecodes; a long call into C
    finishes first; time spent waiting (``sleep``, I/O) is not counted. Where
    neither ``SIGPROF`` (main thread) nor ``PyThreadState_SetAsyncExc`` (other
    threads) is available, the block runs unbounded.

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
    state = _state()
    if not _usable(state):
        yield
        return
    now = state.clock()
    deadline = now + max(seconds, 0.0)
    if state.deadlines:
        deadline = min(deadline, state.deadlines[-1])
    if deadline <= now:
        raise OutOfTime
    if state.main:
        _enter_main(state, deadline, now)
    else:
        _enter_thread(state, deadline)
    try:
        yield
    finally:
        state.leaving = True                     # the first thing: no OutOfTime from here on
        leave = _leave_main if state.main else _leave_thread
        while True:
            try:
                leave(state)
                break
            except OutOfTime:                    # raised before the budget was taken down
                continue
        state.leaving = False
        if state.deadlines and state.deadlines[-1] <= state.clock():
            raise OutOfTime


# --------------------------------------------------------------------------- time limits

def _seconds(seconds) -> float:
    if isinstance(seconds, bool) or not isinstance(seconds, (int, float)):
        raise SymvibTypeError(f"a time limit is a number of seconds, got "
                              f"{type(seconds).__name__} {seconds!r}")
    if not (seconds > 0 and math.isfinite(seconds)):
        raise ModelError(f"a time limit must be a positive, finite number of seconds, "
                         f"got {seconds!r}")
    return float(seconds)


@contextlib.contextmanager
def time_limit(seconds: float):
    """Give the heavy step of :func:`symvib.derive` and :func:`SDOF.from_equation
    <symvib.SDOF.from_equation>` (and of :meth:`ModelFile.derive
    <symvib.modelfile.ModelFile.derive>`, the command's) ``seconds`` of CPU time
    in this block, in this thread, instead of their own bound.

    Without it ``derive`` gets :data:`symvib.derivation.DERIVE_SECONDS`,
    ``from_equation`` :data:`symvib.sdof.FROM_EQUATION_SECONDS`, and a model
    file's derivation :data:`UNTRUSTED_SECONDS`. Blocks nest: the innermost
    limit applies.

    Raises
    ------
    SymvibTypeError
        If ``seconds`` is not a number.
    ModelError
        If ``seconds`` is not positive and finite.

    Examples
    --------
    >>> @limited(10, "spinning")
    ... def spin():
    ...     while True:
    ...         pass
    >>> with time_limit(0.05):
    ...     spin()
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: spinning took more than 0.05 s of CPU time, the bound on it (symvib.time_limit gives more); the input is too large to work on by hand (make it smaller, or substitute numbers)
    >>> with time_limit(0):
    ...     pass
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: a time limit must be a positive, finite number of seconds, got 0
    """
    state = _state()
    state.limits.append(_seconds(seconds))
    try:
        yield
    finally:
        state.limits.pop()


@contextlib.contextmanager
def untrusted():
    """Bound the block as input from outside the program: :data:`UNTRUSTED_SECONDS`
    for each heavy step, unless the caller set a :func:`time_limit` around it.

    Examples
    --------
    >>> with untrusted():
    ...     _state().limits[-1]
    5.0
    >>> with time_limit(60), untrusted():
    ...     _state().limits[-1]
    60.0
    """
    if _state().limits:
        yield
        return
    with time_limit(UNTRUSTED_SECONDS):
        yield


def limited(seconds: float, what: str):
    """Decorate a public function so that it gives up after ``seconds`` of CPU time.

    The heavy symbolic step of an entry point (building a model from an
    equation, a derivation) runs under :func:`budget`; when the budget runs out
    the call ends in a :class:`~symvib.errors.ModelError` that names the bound
    and its value, instead of running for minutes. A :func:`time_limit` around
    the call replaces ``seconds``. This is a backstop behind the size bounds
    (:func:`symvib.parsing.estimate_terms`), which refuse most large input at
    once; it holds in every thread (see :func:`budget`).

    Examples
    --------
    >>> @limited(0.05, "spinning")
    ... def spin():
    ...     while True:
    ...         pass
    >>> spin()
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: spinning took more than 0.05 s of CPU time, the bound on it (symvib.time_limit gives more); the input is too large to work on by hand (make it smaller, or substitute numbers)
    """
    def decorate(function):
        @functools.wraps(function)
        def bounded(*args, **kwargs):
            state = _state()
            allowed = state.limits[-1] if state.limits else seconds
            outer = state.deadlines[-1] if state.deadlines else math.inf
            mine = state.clock() + allowed
            try:
                with budget(allowed):
                    return function(*args, **kwargs)
            except OutOfTime:
                if outer <= mine:            # an enclosing budget ran out: its OutOfTime
                    raise
                raise ModelError(f"{what} took more than {allowed:g} s of CPU time, the bound "
                                 "on it (symvib.time_limit gives more); the input is too large "
                                 "to work on by hand (make it smaller, or substitute numbers)"
                                 ) from None
        return bounded
    return decorate
