"""Run a function in a worker process under a time, CPU and memory limit.

:func:`symvib.check` compares a student's answer with SymPy, and SymPy's
simplification can take unbounded time on some inputs; a thread cannot be
stopped, but a process can. So every comparison runs here:

* one worker process (``python -m symvib.checking.sandbox``), started on first use and
  reused, so a check costs a round trip through a pipe rather than a start-up;
* its limits are set inside it: address space (``RLIMIT_AS``, start-up size
  plus :data:`MEMORY_BUDGET`), CPU seconds per job (``RLIMIT_CPU``), no file
  writes (``RLIMIT_FSIZE = 0``), no core dumps;
* the parent waits at most ``timeout`` seconds for the answer; then it kills the
  worker (``SIGKILL``), which stops SymPy wherever it is, even inside C code,
  and raises :class:`~symvib.errors.CheckTimeout`. The next job starts a fresh
  worker.

A plain subprocess rather than :mod:`multiprocessing`: no start method to
choose, no re-import of the caller's ``__main__`` (scripts without an
``if __name__ == "__main__"`` guard stay safe) and no shared global state. Jobs
and answers are pickles sent over the worker's stdin and stdout; the worker's
own prints go to stderr. Inside the worker, :func:`budget` bounds a stage of a
job with ``SIGALRM`` so that a slow simplification gives way to numeric
sampling before the hard limit is reached.
"""

from __future__ import annotations

import contextlib
import importlib
import math
import os
import pickle
import queue
import signal
import struct
import subprocess
import sys
import threading
import time

from ..errors import CheckTimeout, SymvibError
from .budget import OutOfTime

__all__ = ["run", "shutdown", "MEMORY_BUDGET"]

#: Bytes of address space a job may use beyond the worker's size at start-up.
MEMORY_BUDGET = 1 << 30
#: Seconds the worker may take to start (import SymPy and symvib); not part of a check's timeout.
START_TIMEOUT = 60.0
#: Seconds granted beyond ``timeout`` for pickling and the pipe.
GRACE = 0.3

_HEADER = struct.Struct("!Q")


# --------------------------------------------------------------------------- parent side

def _write(stream, obj) -> None:
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(_HEADER.pack(len(data)) + data)
    stream.flush()


def _read(stream):
    """One message, or None at the end of the stream."""
    header = stream.read(_HEADER.size)
    if len(header) < _HEADER.size:
        return None
    (size,) = _HEADER.unpack(header)
    data = stream.read(size)
    if len(data) < size:
        return None
    return pickle.loads(data)


class _Worker:
    """The worker process, its pipe and a thread that reads its answers."""

    def __init__(self, preload: str) -> None:
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
        env["PYTHONDONTWRITEBYTECODE"] = "1"
        for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            env[name] = "1"
        self.process = subprocess.Popen(
            [sys.executable, "-m", "symvib.checking.sandbox", preload],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
            env=env, close_fds=True,
        )
        self.answers: queue.Queue = queue.Queue()
        reader = threading.Thread(target=self._read_answers, daemon=True,
                                  name="symvib-check-reader")
        reader.start()
        hello = self._answer(START_TIMEOUT)
        if hello is None or hello[0] != "ready":
            self.kill()
            raise SymvibError("the worker process for symvib.check did not start "
                              f"(exit status {self.process.poll()})")

    def _read_answers(self) -> None:
        stream = self.process.stdout
        while True:
            try:
                message = _read(stream)
            except Exception:                   # a truncated or undecodable answer
                message = None
            self.answers.put(message)
            if message is None:
                return

    def _answer(self, timeout: float):
        try:
            return self.answers.get(timeout=timeout)
        except queue.Empty:
            return "timeout"

    def alive(self) -> bool:
        return self.process.poll() is None

    def kill(self) -> None:
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()
        for stream in (self.process.stdin, self.process.stdout):
            with contextlib.suppress(OSError):
                stream.close()

    def call(self, function, args, timeout: float):
        try:
            _write(self.process.stdin, (function, args, timeout))
        except (OSError, ValueError):          # a broken pipe, or stdin already closed
            self.kill()
            raise SymvibError("the worker process for symvib.check has died; try again") \
                from None
        return self._answer(timeout + GRACE)


_lock = threading.Lock()
_worker: _Worker | None = None


def shutdown() -> None:
    """Stop the worker process, if one is running (a new one starts on the next job)."""
    global _worker
    with _lock:
        if _worker is not None:
            _worker.kill()
            _worker = None


def run(function, *args, timeout: float):
    """Return ``function(*args)`` computed in the worker within ``timeout`` seconds.

    ``function`` must be picklable by reference (a module-level function) and
    ``args`` picklable; so must the result.

    Raises
    ------
    CheckTimeout
        If the job takes longer than ``timeout`` seconds, or exceeds the CPU
        or memory limit; the worker is killed and replaced on the next job.
    SymvibError
        Re-raised as the same class when the job raises one.
    """
    global _worker
    with _lock:
        if _worker is None or not _worker.alive():
            _worker = _Worker(function.__module__)
        worker = _worker
        start = time.perf_counter()
        try:
            answer = worker.call(function, args, timeout)
        except SymvibError:
            _worker = None
            raise
        elapsed = time.perf_counter() - start
        if answer == "timeout" or answer is None:
            status = None
            if answer is None:                  # the worker ended: how?
                with contextlib.suppress(subprocess.TimeoutExpired):
                    status = worker.process.wait(timeout=2)
            worker.kill()
            _worker = None
            if answer == "timeout":
                raise CheckTimeout(f"the check took longer than the time limit of {timeout:g} s "
                                   "and was stopped; simplify the expression, or pass a "
                                   "larger timeout=")
            cpu = hasattr(signal, "SIGXCPU") and status == -signal.SIGXCPU
            raise CheckTimeout(
                f"the check was stopped after {elapsed:.1f} s: it exceeded its "
                + ("CPU time limit" if cpu else "memory limit or crashed the worker")
            )
    kind, payload = answer
    if kind == "ok":
        return payload
    if kind == "limit":
        shutdown()                      # a worker that ran out of memory is not reused
        raise CheckTimeout(payload)
    raise _rebuild(*payload)


def _rebuild(module: str, name: str, message: str) -> Exception:
    """The worker's exception, as its own class when that is a symvib error."""
    cls = None
    with contextlib.suppress(Exception):
        cls = getattr(importlib.import_module(module), name)
    if not (isinstance(cls, type) and issubclass(cls, SymvibError)):
        return SymvibError(f"the check failed inside the worker: {name}: {message}")
    error = cls.__new__(cls)
    Exception.__init__(error, message)
    return error


# --------------------------------------------------------------------------- worker side

def _address_space() -> int | None:
    """The process's current virtual size in bytes (Linux), or None."""
    try:
        with open("/proc/self/statm", encoding="ascii") as handle:
            pages = int(handle.read().split()[0])
        return pages * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, AttributeError):
        return None


def _limit(resource_module, which: str, soft: int, hard: int | None = None) -> None:
    kind = getattr(resource_module, which, None)
    if kind is None:
        return
    with contextlib.suppress(ValueError, OSError):
        _, old_hard = resource_module.getrlimit(kind)
        resource_module.setrlimit(kind, (soft, old_hard if hard is None else hard))


def _set_static_limits() -> None:
    try:
        import resource
    except ImportError:                   # Windows: the parent's timeout still applies
        return
    size = _address_space()
    if size is not None:
        _limit(resource, "RLIMIT_AS", size + MEMORY_BUDGET)
    if hasattr(signal, "SIGXFSZ"):
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)      # a write fails instead of killing
    _limit(resource, "RLIMIT_FSIZE", 0, 0)
    _limit(resource, "RLIMIT_CORE", 0, 0)


def _set_cpu_limit(timeout: float) -> None:
    try:
        import resource
    except ImportError:
        return
    usage = resource.getrusage(resource.RUSAGE_SELF)
    used = usage.ru_utime + usage.ru_stime
    _limit(resource, "RLIMIT_CPU", int(math.ceil(used + timeout)) + 1)


def _serve(preload: str) -> None:
    """The worker's loop: import ``preload``, then read (function, args, timeout), answer, until stdin closes."""
    inbox = sys.stdin.buffer
    outbox = os.fdopen(os.dup(sys.stdout.fileno()), "wb")
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())     # stray prints cannot corrupt answers
    sys.dont_write_bytecode = True
    importlib.import_module(preload)   # everything a job needs, before the limits
    _set_static_limits()
    _write(outbox, ("ready", os.getpid()))
    while True:
        job = _read(inbox)
        if job is None:
            return
        function, args, timeout = job
        _set_cpu_limit(timeout)
        try:
            answer = ("ok", function(*args))
        except MemoryError:
            answer = ("limit", "the check was stopped: it needed more than the memory limit "
                      f"of {MEMORY_BUDGET >> 20} MiB")
        except OutOfTime:
            answer = ("limit", f"the check took longer than the time limit of {timeout:g} s "
                      "and was stopped")
        except Exception as error:           # sent back, re-raised in the caller
            answer = ("error", (type(error).__module__, type(error).__qualname__, str(error)))
        try:
            _write(outbox, answer)
        except Exception as error:           # an unpicklable result
            _write(outbox, ("error", ("builtins", "TypeError",
                                      f"the result could not be sent back: {error}")))


if __name__ == "__main__":       # run as ``python -m symvib.checking.sandbox``: serve as the module
    from symvib.checking.sandbox import _serve as serve     # one module, not a __main__ copy

    serve(sys.argv[1])
