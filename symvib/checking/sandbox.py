"""Run a function in a worker process under a time, CPU and memory limit.

:func:`symvib.check` compares a student's answer with SymPy, and SymPy's
simplification can take unbounded time on some inputs; a thread cannot be
stopped, but a process can. So every comparison runs here, in a :class:`Pool`
of worker processes (:func:`run` uses one pool of ``os.cpu_count()`` workers):

* each worker imports only the installed symvib and its dependencies: it is
  started isolated (``python -I``, which ignores ``PYTHON*`` variables, the user
  site and the working directory), with the directory that holds the
  ``symvib`` package and the caller's ``sys.path`` -- without ``''``, the
  working directory and the caller's script directory -- in front; in an empty
  temporary directory and with a clean environment. A ``numpy.py`` among the
  students' files in the grader's working directory is never imported.
  On Linux a pool's workers are forked from a launcher process started that
  way (:mod:`symvib.checking._launcher`), which imports SymPy once: a worker
  that replaces one stopped at its limit starts in milliseconds, not the half
  second of an import;
* its limits are set inside it before it reads a job: address space
  (``RLIMIT_AS``, start-up size plus :data:`MEMORY_BUDGET`), CPU seconds per
  job (``RLIMIT_CPU``), no file writes (``RLIMIT_FSIZE = 0``), no core dumps;
* a job's ``timeout`` is wall time for the caller: waiting for a free worker
  counts against it, and at the limit the caller gets
  :class:`~symvib.errors.CheckTimeout` whatever the load. Only the start-up of
  a pool that has no running worker (importing SymPy, about half a second) is
  not counted; it is bounded by :data:`START_TIMEOUT`;
* the parent waits at most ``timeout`` (plus :data:`GRACE`) for the answer;
  then it kills the worker (``SIGKILL``), which stops SymPy wherever it is, even
  inside C code, and a fresh worker replaces it. A worker that died while idle
  is replaced before the next job; a job that it never took is retried once.

A plain subprocess rather than :mod:`multiprocessing`: no start method to
choose, no re-import of the caller's ``__main__`` (scripts without an
``if __name__ == "__main__"`` guard stay safe) and no shared global state. Jobs
and answers are pickles sent over the worker's stdin and stdout; the worker's
own prints go to stderr. A :class:`~symvib.errors.SymvibError` raised by the job
arrives as itself (class, message and attributes); any other exception as a
:class:`~symvib.errors.SymvibError` that names it. Inside the worker,
:func:`~symvib.checking.budget.budget` bounds a stage of a job in CPU seconds (``ITIMER_PROF``)
so that a slow simplification gives way to numeric sampling before the hard
limit is reached.
"""

from __future__ import annotations

import atexit
import collections
import contextlib
import json
import math
import os
import pickle
import queue
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
import weakref

from ..errors import CheckTimeout, SymvibError, SymvibTypeError
from . import _launcher
from .budget import OutOfTime, budget

__all__ = ["Pool", "run", "start", "shutdown", "MEMORY_BUDGET", "START_TIMEOUT", "GRACE"]

#: Bytes of address space a job may use beyond the worker's size at start-up.
MEMORY_BUDGET = 1 << 30
#: Seconds a worker may take to start (import SymPy and symvib).
START_TIMEOUT = 60.0
#: Seconds granted beyond ``timeout`` for pickling and the pipe.
GRACE = 0.3

_HEADER = struct.Struct("!Q")
_SECONDS = struct.Struct("!dd")        # the seconds left, the timeout asked for

#: The directory that holds the ``symvib`` package: first on the worker's path.
_HOME = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

#: The worker's first code: its path, then the serving loop (``python -I -c``).
_BOOTSTRAP = ("import json, sys; path = json.loads(sys.argv[1]); "
              "sys.path[:] = path + [p for p in sys.path if p not in path]; "
              "from symvib.checking.sandbox import _serve; _serve()")
#: The launcher's: the same path, then the loop that forks workers which serve.
_LAUNCHER_BOOTSTRAP = _BOOTSTRAP.replace(
    "_serve()", "from symvib.checking._launcher import serve; serve(int(sys.argv[2]), _serve)")

#: The caller's environment variables a worker keeps; nothing else (no PYTHON*).
_KEPT_ENVIRONMENT = ("PATH", "LANG", "LC_ALL", "LC_CTYPE", "TMPDIR", "SYSTEMROOT")
#: One thread for numeric libraries: a worker is one job on one core.
_THREADS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS",
            "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS")


def _frame(data: bytes) -> bytes:
    return _HEADER.pack(len(data)) + data


def _read_frame(stream) -> bytes | None:
    """One message's bytes, or None at the end of the stream."""
    header = stream.read(_HEADER.size)
    if len(header) < _HEADER.size:
        return None
    (size,) = _HEADER.unpack(header)
    data = stream.read(size)
    return data if len(data) == size else None


# --------------------------------------------------------------------------- parent side

def _script_directory() -> str | None:
    """The directory of the caller's script, which Python put first on ``sys.path``."""
    main = sys.modules.get("__main__")
    if getattr(main, "__spec__", None) is None and getattr(main, "__file__", None):
        return os.path.realpath(os.path.dirname(os.path.abspath(main.__file__)))
    return None


def _worker_path() -> list[str]:
    """The worker's ``sys.path`` entries: symvib's home, then the caller's trusted ones."""
    untrusted = {os.path.realpath(os.getcwd()), _script_directory()}
    path = [_HOME]
    for entry in sys.path:
        if not isinstance(entry, str) or not os.path.isabs(entry) or entry in path \
                or os.path.realpath(entry) in untrusted:
            continue                    # '' and relative entries mean the working directory
        path.append(entry)
    return path


def _worker_environment() -> dict[str, str]:
    env = {name: os.environ[name] for name in _KEPT_ENVIRONMENT if name in os.environ}
    env.update({name: "1" for name in _THREADS})
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


def _status_text(status: int | None) -> str:
    if status is None:
        return "still running"
    if status < 0:
        with contextlib.suppress(ValueError):
            return f"killed by {signal.Signals(-status).name}"
        return f"killed by signal {-status}"
    return f"exit status {status}"


class _DiedIdle(Exception):
    """The worker ended before it took the job: safe to retry on another (internal)."""


class _Worker:
    """One worker process, its pipes, its directory and the thread that reads its answers."""

    def __init__(self, pool: Pool, epoch: int) -> None:
        self.pool = pool
        self.epoch = epoch
        self.started = time.monotonic()
        self.stopped_by_shutdown = False
        self.answers: queue.Queue = queue.Queue()
        self.directory = tempfile.mkdtemp(prefix="symvib-worker-")
        try:
            self.process = pool._process(self.directory)
        except BaseException:
            shutil.rmtree(self.directory, ignore_errors=True)
            raise
        self.reader = threading.Thread(target=self._read_answers, daemon=True,
                                       name="symvib-check-reader")
        self.reader.start()

    def _read_answers(self) -> None:
        stream = self.process.stdout
        ready = False
        while True:
            try:
                data = _read_frame(stream)
            except (OSError, ValueError):
                data = None
            if data is None:
                break
            try:
                message = pickle.loads(data)
            except Exception as error:           # e.g. an error class the caller cannot import
                message = ("error", SymvibError(f"the answer of the worker could not be read: "
                                                f"{type(error).__name__}: {error}"))
            if not ready:
                if not (isinstance(message, tuple) and message[:1] == ("ready",)):
                    break
                ready = True
                if isinstance(self.process, _launcher.Child):     # its pid, before it is used
                    self.process.forked.wait(START_TIMEOUT)
                self.pool._ready(self)
                continue
            self.answers.put(message)
        self.answers.put(None)
        self.status(wait=2.0)                    # reap it: no zombie
        with contextlib.suppress(OSError, ValueError):
            stream.close()
        shutil.rmtree(self.directory, ignore_errors=True)
        self.pool._lost(self)

    def alive(self) -> bool:
        return self.process.poll() is None

    def status(self, wait: float) -> int:
        """The exit status, after waiting up to ``wait`` seconds for the end (then killing)."""
        try:
            return self.process.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            self.kill()
            return self.process.returncode

    def send(self, data: bytes) -> bool:
        """Write a job; False when the pipe is broken (the worker has ended)."""
        try:
            self.process.stdin.write(data)
            self.process.stdin.flush()
        except (OSError, ValueError):
            return False
        return True

    def kill(self) -> None:
        """Stop the process and reap it; the reader thread then closes the rest."""
        with contextlib.suppress(OSError):
            self.process.kill()                  # a no-op once it has been reaped
        self.process.wait()
        with contextlib.suppress(OSError, ValueError):
            self.process.stdin.close()


class Pool:
    """Worker processes that run jobs under limits, at most ``size`` jobs at once.

    Workers start when jobs need them (or all at once with :meth:`start`) and
    are reused; a worker that timed out, ran out of memory or died is replaced.
    A job waits for a free worker when all are busy, and that wait counts
    against its ``timeout``.

    Parameters
    ----------
    size : int, optional
        The number of workers, ``os.cpu_count()`` by default.

    Examples
    --------
    >>> import math
    >>> with Pool(1) as pool:
    ...     pool.run(math.factorial, 5, timeout=5)
    120
    """

    def __init__(self, size: int | None = None) -> None:
        if size is None:
            size = os.cpu_count() or 1
        if isinstance(size, bool) or not isinstance(size, int) or size < 1:
            raise SymvibTypeError(f"size must be a positive whole number of workers, got {size!r}")
        self.size = size
        self._reset()
        _pools.add(self)

    def _reset(self) -> None:
        self._cond = threading.Condition()
        self._idle: list[_Worker] = []
        self._busy: set[_Worker] = set()
        self._starting: set[_Worker] = set()
        self._line: collections.deque = collections.deque()   # jobs waiting, in order
        self._failures = 0                      # workers that did not start
        self._failure = ""
        self._epoch = 0
        self._launchers: dict[tuple, _launcher.Launcher] = {}

    def __enter__(self) -> Pool:
        return self

    def __exit__(self, *exc) -> None:
        self.shutdown()

    # ----------------------------------------------------------------- workers (under the lock)

    def _count(self) -> int:
        return len(self._idle) + len(self._busy) + len(self._starting)

    def _process(self, directory: str):
        """A new worker process in ``directory``: forked by the launcher where there is one.

        One launcher per interpreter, path and environment (a caller that
        changes them gets a new one) serves every pool of the process that
        uses them, and stops when the last of those pools shuts down: a
        :func:`symvib.grade` while the shared pool runs forks its workers at
        once. Without fork (or off Linux) the worker is started as its own
        ``python -I -B``.
        """
        command = [sys.executable, "-I", "-B", "-c"]
        path, env = json.dumps(_worker_path()), _worker_environment()
        if not _launcher.available():
            return subprocess.Popen(
                [*command, _BOOTSTRAP, path], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=subprocess.DEVNULL, cwd=directory, env=env, close_fds=True)
        key = (sys.executable, path, tuple(sorted(env.items())))
        with _launchers_lock:
            launcher = _launchers.get(key)
            if launcher is None or not launcher.running():
                if launcher is not None:
                    _release(launcher, None)
                launcher = _launcher.Launcher([*command, _LAUNCHER_BOOTSTRAP, path], env,
                                              START_TIMEOUT)
                _launchers[key] = launcher
            _users.setdefault(launcher, set()).add(self)
            self._launchers[key] = launcher
        return launcher.fork(directory)

    def _spawn(self) -> None:
        try:
            worker = _Worker(self, self._epoch)
        except OSError as error:
            self._failed(f"the worker process for symvib.check did not start: {error}")
            return
        self._starting.add(worker)

    def _failed(self, message: str) -> None:
        self._failures += 1
        self._failure = message
        self._cond.notify_all()

    def _replace(self, worker: _Worker) -> None:
        """Start a worker in place of one that has gone, unless the pool was shut down."""
        if worker.epoch == self._epoch and self._count() < self.size:
            self._spawn()
        self._cond.notify_all()

    def _ready(self, worker: _Worker) -> None:            # from the reader thread
        with self._cond:
            if worker not in self._starting:            # shut down meanwhile
                worker.kill()
                return
            self._starting.discard(worker)
            self._idle.append(worker)
            self._cond.notify_all()

    def _lost(self, worker: _Worker) -> None:             # from the reader thread, at the end
        with self._cond:
            if worker in self._starting:
                self._starting.discard(worker)
                self._failed("the worker process for symvib.check did not start "
                             f"({_status_text(worker.process.returncode)})")
            elif worker in self._idle:                  # died between jobs
                self._idle.remove(worker)
                self._replace(worker)

    def _take_idle(self) -> _Worker | None:
        while self._idle:
            worker = self._idle.pop()
            if worker.alive():
                self._busy.add(worker)
                return worker
            worker.kill()                               # dead but not yet noticed
            self._replace(worker)
        return None

    def _acquire(self, timeout: float, spent: float) -> tuple[_Worker, float]:
        """A free worker and the job's deadline, first come first served.

        The clock of the job (``timeout`` minus ``spent``) starts once the pool
        has a running worker: waiting for a busy one counts, a pool's start-up
        does not.
        """
        ticket = object()
        with self._cond:
            self._line.append(ticket)
            try:
                return self._wait_for_worker(ticket, timeout, spent)
            finally:
                self._line.remove(ticket)
                self._cond.notify_all()               # the next in line moves up

    def _wait_for_worker(self, ticket, timeout: float, spent: float) -> tuple[_Worker, float]:
        failures = self._failures
        begun = time.monotonic()
        deadline = None
        while True:
            if deadline is None and (self._idle or self._busy):
                deadline = time.monotonic() + timeout - spent      # the clock starts
            if self._line.index(ticket) < len(self._idle):
                worker = self._take_idle()
                if worker is not None:
                    return worker, deadline if deadline is not None \
                        else time.monotonic() + timeout - spent
            if self._failures > failures and not self._starting:
                raise SymvibError(self._failure)
            if len(self._starting) + len(self._idle) < len(self._line) \
                    and self._count() < self.size:
                self._spawn()
                continue                                # it may have failed at once
            now = time.monotonic()
            for starting in list(self._starting):
                if now - starting.started > START_TIMEOUT:
                    starting.kill()                     # its reader reports the failure
            limit = deadline if deadline is not None else begun + START_TIMEOUT + 1
            if now >= limit:
                if deadline is None:
                    raise SymvibError("the worker process for symvib.check did not start "
                                      f"within {START_TIMEOUT:g} s")
                raise CheckTimeout(
                    f"the check took longer than the time limit of {timeout:g} s waiting for "
                    f"a free worker process (all {self.size} were busy) and was stopped; "
                    "pass a larger timeout=, or run fewer checks at once")
            self._cond.wait(limit - now)

    def _release(self, worker: _Worker, reusable: bool) -> None:
        with self._cond:
            if worker not in self._busy:                # shut down meanwhile
                worker.kill()
                return
            self._busy.discard(worker)
            if reusable and worker.alive():
                self._idle.append(worker)
                self._cond.notify_all()
                return
        worker.kill()
        with self._cond:
            self._replace(worker)

    # ----------------------------------------------------------------- public

    def start(self) -> None:
        """Start every worker now, in parallel, and wait until they are ready.

        Raises
        ------
        SymvibError
            If a worker does not start (the message gives its exit status).
        """
        with self._cond:
            failures = self._failures
            while self._count() < self.size and self._failures == failures:
                self._spawn()
            limit = time.monotonic() + START_TIMEOUT
            while self._starting and self._failures == failures:
                left = limit - time.monotonic()
                if left <= 0:
                    break
                self._cond.wait(left)
            if self._failures > failures:
                raise SymvibError(self._failure)
            if self._starting:
                raise SymvibError("the worker process for symvib.check did not start "
                                  f"within {START_TIMEOUT:g} s")

    def shutdown(self) -> None:
        """Stop every worker, running jobs included (they fail); the next job starts anew."""
        with self._cond:
            workers = [*self._idle, *self._busy, *self._starting]
            self._idle.clear()
            self._busy.clear()
            self._starting.clear()
            self._epoch += 1
            for worker in workers:
                worker.stopped_by_shutdown = True
            launchers = list(self._launchers.values())
            self._launchers.clear()
            self._cond.notify_all()
        for worker in workers:
            worker.kill()
        with _launchers_lock:
            for launcher in launchers:
                _release(launcher, self)
        for worker in workers:
            if worker.reader is not threading.current_thread():
                worker.reader.join(timeout=5)

    def run(self, function, *args, timeout: float):
        """Return ``function(*args)`` computed in a worker within ``timeout`` seconds.

        ``function`` must be picklable by reference (a module-level function) and
        ``args`` picklable; so must the result.

        Raises
        ------
        CheckTimeout
            If the job (waiting for a worker included) takes longer than
            ``timeout`` seconds, or exceeds the CPU or memory limit, or kills its
            worker; that worker is replaced.
        SymvibError
            The job's own :class:`~symvib.errors.SymvibError`, as raised; any
            other exception of the job as a SymvibError that names it; or when
            no worker can be started.
        SymvibTypeError
            If ``timeout`` is not a positive number, or the job cannot be pickled.
        """
        if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) \
                or not 0 < timeout < math.inf:
            raise SymvibTypeError(f"timeout must be a positive number of seconds, got {timeout!r}")
        try:
            job = pickle.dumps((function, args), protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as error:
            raise SymvibTypeError(f"the job could not be sent to the worker: "
                                  f"{type(error).__name__}: {error}") from None
        spent = 0.0
        for attempt in range(2):
            worker, deadline = self._acquire(timeout, spent)
            try:
                return self._call(worker, job, timeout, deadline)
            except _DiedIdle:
                spent = max(0.0, timeout - (deadline - time.monotonic()))
                if attempt:
                    raise SymvibError("the worker process for symvib.check ended before it "
                                      "took the check, twice; try again") from None
        raise AssertionError("unreachable")    # pragma: no cover

    def _call(self, worker: _Worker, job: bytes, timeout: float, deadline: float):
        reusable = False
        sent = time.monotonic()
        try:
            seconds = max(deadline - sent, 0.001)
            if not worker.send(_frame(_SECONDS.pack(seconds, timeout) + job)):
                raise _DiedIdle
            taken = False
            while True:
                try:
                    message = worker.answers.get(
                        timeout=max(deadline + GRACE - time.monotonic(), 0))
                except queue.Empty:
                    worker.kill()
                    raise CheckTimeout(f"the check took longer than the time limit of "
                                       f"{timeout:g} s and was stopped; simplify the "
                                       "expression, or pass a larger timeout=") from None
                if message is None:
                    if worker.stopped_by_shutdown:
                        raise SymvibError("the check was stopped: its worker process was shut "
                                          "down (sandbox.shutdown)")
                    if not taken:
                        raise _DiedIdle
                    raise self._ended(worker, time.monotonic() - sent)
                if message == ("taken",):
                    taken = True
                    continue
                kind, payload = message
                if kind == "limit":                     # not reused after running out
                    raise CheckTimeout(payload)
                reusable = True
                if kind == "ok":
                    return payload
                raise payload
        finally:
            self._release(worker, reusable)

    @staticmethod
    def _ended(worker: _Worker, elapsed: float) -> CheckTimeout:
        status = worker.status(wait=2.0)
        if hasattr(signal, "SIGXCPU") and status == -signal.SIGXCPU:
            return CheckTimeout(f"the check was stopped after {elapsed:.1f} s: it exceeded its "
                                "CPU time limit")
        return CheckTimeout(f"the check was stopped after {elapsed:.1f} s: it exceeded its "
                            f"memory limit or crashed the worker ({_status_text(status)})")


_pools: weakref.WeakSet = weakref.WeakSet()
#: The launchers by (interpreter, path, environment), and the pools that use each.
_launchers: dict[tuple, _launcher.Launcher] = {}
_users: dict[_launcher.Launcher, set] = {}
_launchers_lock = threading.Lock()
_inherited: list = []            # a forked child's copies of its parent's workers: never touched
_default_lock = threading.Lock()
_default: Pool | None = None


def _release(launcher: _launcher.Launcher, pool: Pool | None) -> None:
    """``pool`` no longer uses ``launcher`` (None: no pool does); stop it when none does."""
    users = _users.get(launcher, set())
    users.discard(pool)
    if pool is not None and users:
        return
    _users.pop(launcher, None)
    for key, known in list(_launchers.items()):
        if known is launcher:
            del _launchers[key]
    launcher.stop()


def _default_pool() -> Pool:
    global _default
    with _default_lock:
        if _default is None:
            _default = Pool()
        return _default


def run(function, *args, timeout: float, pool: Pool | None = None):
    """Return ``function(*args)`` computed in a worker of ``pool`` within ``timeout`` seconds.

    ``pool`` is the shared pool of ``os.cpu_count()`` workers unless given; see
    :meth:`Pool.run` for the rules and the errors.

    Examples
    --------
    >>> import math
    >>> run(math.factorial, 5, timeout=5)
    120
    """
    return (pool or _default_pool()).run(function, *args, timeout=timeout)


def start() -> None:
    """Start all the shared pool's workers now (in parallel) and wait until they are ready.

    Not needed before :func:`run` -- workers start when jobs need them -- but
    a caller about to run many checks at once can start them first, so that no
    check waits for a worker to import SymPy. See :meth:`Pool.start`.
    """
    _default_pool().start()


def warm_up() -> None:
    """Start one worker of the shared pool in the background, unless one runs; return at once.

    Called when the checker is imported, so that the first check does not wait
    the half second a worker takes to import SymPy.
    """
    pool = _default_pool()
    with pool._cond:
        if pool._count() == 0:
            pool._spawn()


def shutdown() -> None:
    """Stop the shared pool's workers, if any run (new ones start on the next job)."""
    with _default_lock:
        pool = _default
    if pool is not None:
        pool.shutdown()


def _shutdown_all() -> None:
    for pool in list(_pools):
        pool.shutdown()


def _forget_after_fork() -> None:
    """In a forked child: the workers are the parent's; start afresh, touch nothing."""
    global _default_lock, _launchers_lock, _launchers, _users
    _default_lock = threading.Lock()
    _inherited.append((_launchers, _users))
    _launchers_lock, _launchers, _users = threading.Lock(), {}, {}
    for pool in list(_pools):
        _inherited.append((pool._idle, pool._busy, pool._starting, pool._launchers))
        pool._reset()


atexit.register(_shutdown_all)
if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_after_fork)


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


def _answer(data: bytes) -> tuple:
    """Run one job, given as its bytes: ("ok", result), ("limit", message) or ("error", error)."""
    seconds, timeout = _SECONDS.unpack_from(data)
    try:
        function, args = pickle.loads(data[_SECONDS.size:])
    except RecursionError as error:     # deeper than this worker's limit; the caller's may be
        return ("error", error)         # higher (IPython sets 3000): its boundary reports it
    except Exception as error:
        return ("error", SymvibError("the check could not be read by the worker: "
                                     f"{type(error).__name__}: {error}"))
    _set_cpu_limit(seconds)
    try:
        with budget(seconds):
            return ("ok", function(*args))
    except MemoryError:
        return ("limit", "the check was stopped: it needed more than the memory limit "
                f"of {MEMORY_BUDGET >> 20} MiB")
    except OutOfTime:
        return ("limit", f"the check took longer than the time limit of {timeout:g} s "
                "and was stopped")
    except SymvibError as error:            # sent back whole, raised in the caller
        return ("error", error)
    except Exception as error:
        return ("error", SymvibError(f"the check failed inside the worker: "
                                     f"{type(error).__name__}: {error}"))


def _encode(answer: tuple) -> bytes:
    try:
        return pickle.dumps(answer, protocol=pickle.HIGHEST_PROTOCOL)
    except Exception as error:               # an unpicklable result or error attribute
        what = "result" if answer[0] == "ok" else f"error ({type(answer[1]).__name__}: {answer[1]})"
        return pickle.dumps(("error", SymvibError(
            f"the check failed inside the worker: the {what} could not be sent back: "
            f"{type(error).__name__}: {error}")))


def _serve() -> None:
    """The worker's loop: set the limits, then read jobs and answer them until stdin closes.

    Started by :class:`_Worker` as ``python -I -B -c`` :data:`_BOOTSTRAP`, so
    symvib, SymPy and NumPy are already imported from trusted paths when this
    runs. Before each answer the worker writes ``("taken",)``: an end of the
    stream before it means the job never ran and can be retried.
    """
    inbox = sys.stdin.buffer
    outbox = os.fdopen(os.dup(sys.stdout.fileno()), "wb")
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())     # stray prints cannot corrupt answers
    sys.dont_write_bytecode = True
    _set_static_limits()
    taken = _frame(pickle.dumps(("taken",)))
    outbox.write(_frame(pickle.dumps(("ready", os.getpid()))))
    outbox.flush()
    while True:
        data = _read_frame(inbox)
        if data is None:
            return
        outbox.write(taken)
        outbox.flush()
        outbox.write(_frame(_encode(_answer(data))))
        outbox.flush()
