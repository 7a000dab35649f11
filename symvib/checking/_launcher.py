"""Fork the checker's workers from one process that imported SymPy once (internal; Linux).

A worker of :mod:`symvib.checking.sandbox` starts by importing SymPy, NumPy and
symvib: about 0.6 s of CPU, paid again for each worker of a pool, for every
worker that replaces one stopped at its time limit, and for every pool
(:func:`symvib.grade` makes one per call). A :class:`Launcher` is started
exactly as a worker was -- ``python -I -B``, the trusted path, a clean
environment, an empty directory -- imports them once, and then forks each
worker from itself: a fork takes milliseconds, and the workers share the
imported modules' memory until they write to it.

The launcher is single-threaded and does nothing but fork, kill and reap. The
parent talks to it over one ``AF_UNIX`` ``SOCK_SEQPACKET`` socket: it sends
``["fork", id, directory]`` with the two pipe ends of the new worker's stdin
and stdout, and ``["kill", id]``; the launcher answers ``["forked", id, pid]``
and, when it has reaped the worker, ``["ended", id, returncode]`` (negative: the
signal that killed it, as in :mod:`subprocess`). A worker dies with its
launcher (``PR_SET_PDEATHSIG``), and the launcher ends when the parent stops it
(its last pool shut down) or goes away. :class:`Child` is a worker as its pool
sees it, with the part of :class:`subprocess.Popen` that the pool uses.
"""

from __future__ import annotations

import contextlib
import ctypes
import json
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

__all__: list[str] = []

#: Linux's prctl option that signals a process when its parent ends.
_PR_SET_PDEATHSIG = 1


def available() -> bool:
    """Whether workers can be forked from a launcher here (Linux with ``socket.send_fds``)."""
    return sys.platform.startswith("linux") and hasattr(socket, "send_fds") \
        and hasattr(os, "waitstatus_to_exitcode")


class Child:
    """A forked worker as the pool sees it: its pipes, its pid and its end.

    Only what :mod:`symvib.checking.sandbox` uses of :class:`subprocess.Popen`:
    ``stdin``, ``stdout``, ``pid``, ``returncode``, :meth:`poll`, :meth:`wait`
    and :meth:`kill`. The launcher reports the end; until it has forked the
    worker, ``pid`` is None.
    """

    def __init__(self, launcher: Launcher, number: int, stdin, stdout) -> None:
        self.launcher = launcher
        self.number = number
        self.stdin = stdin
        self.stdout = stdout
        self.created = time.monotonic()
        self.pid: int | None = None
        self.returncode: int | None = None
        #: Set once ``pid`` is known (the worker may speak to the pool before that).
        self.forked = threading.Event()
        self._ended = threading.Event()

    def _end(self, returncode: int) -> None:
        if self.returncode is None:
            self.returncode = returncode
        self.forked.set()
        self._ended.set()

    def poll(self) -> int | None:
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        if not self._ended.wait(timeout):
            raise subprocess.TimeoutExpired("symvib worker", timeout)
        return self.returncode

    def kill(self) -> None:
        """SIGKILL the worker (through its launcher, which alone may reuse its pid).

        A worker not forked yet is waited for while its launcher may still be
        starting (its ``start_timeout``); a launcher stuck past that is killed,
        and every worker it forked with it.
        """
        if self.returncode is not None:
            return
        left = self.launcher.start_timeout - (time.monotonic() - self.created)
        if not self.forked.wait(max(left, 0.0)):
            self.launcher.kill()
            return
        if self.returncode is None:
            self.launcher.send(["kill", self.number])


class Launcher:
    """The process that forks the workers of the pools that use it, and the thread that hears
    from it.

    Parameters
    ----------
    command : list of str
        The launcher's command line, to which the number of its socket is appended.
    env : dict
        Its whole environment, which its workers inherit.
    start_timeout : float
        Seconds it may take to start (its imports) before a worker it has not
        forked yet is given up, and the launcher with it.

    The launcher runs in an empty temporary directory of its own, removed when
    it is stopped.
    """

    def __init__(self, command: list[str], env: dict[str, str], start_timeout: float) -> None:
        self.start_timeout = start_timeout
        self.directory = tempfile.mkdtemp(prefix="symvib-launcher-")
        mine, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        try:
            self.process = subprocess.Popen(
                [*command, str(theirs.fileno())], stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=self.directory,
                env=env, close_fds=True, pass_fds=(theirs.fileno(),))
        except BaseException:
            mine.close()
            shutil.rmtree(self.directory, ignore_errors=True)
            raise
        finally:
            theirs.close()
        self.socket = mine
        self._lock = threading.Lock()
        self._children: dict[int, Child] = {}
        self._count = 0
        self._gone = False
        self.listener = threading.Thread(target=self._listen, daemon=True,
                                         name="symvib-check-launcher")
        self.listener.start()

    def running(self) -> bool:
        return not self._gone and self.process.poll() is None

    def fork(self, directory: str) -> Child:
        """A new worker in ``directory``; it has ended at once if the launcher has."""
        job_read, job_write = os.pipe()
        answer_read, answer_write = os.pipe()
        child = Child(self, 0, open(job_write, "wb"), open(answer_read, "rb"))
        try:
            with self._lock:
                child.number = self._count
                self._count += 1
                self._children[child.number] = child
                message = json.dumps(["fork", child.number, directory]).encode()
                try:
                    socket.send_fds(self.socket, [message], [job_read, answer_write])
                except OSError:         # the launcher has ended: so has this worker
                    self._children.pop(child.number, None)
                    child._end(self._status())
        finally:
            os.close(job_read)          # the launcher has its own copies (or none)
            os.close(answer_write)
        return child

    def send(self, message: list) -> None:
        with self._lock, contextlib.suppress(OSError):
            self.socket.send(json.dumps(message).encode())

    def _status(self) -> int:
        try:
            return self.process.wait(timeout=2.0)
        except subprocess.TimeoutExpired:
            self.process.kill()
            return self.process.wait()

    def _listen(self) -> None:
        while True:
            try:
                data = self.socket.recv(4096)
            except OSError:
                data = b""
            if not data:
                break
            kind, number, value = json.loads(data)
            with self._lock:
                child = self._children.get(number)
                if child is None:
                    continue
                if kind == "forked":
                    child.pid = value
                    child.forked.set()
                elif kind == "ended":
                    del self._children[number]
                    child._end(value)
        status = self._status()
        with self._lock:
            self._gone = True
            children, self._children = list(self._children.values()), {}
        for child in children:          # forked ones died with it (PR_SET_PDEATHSIG)
            child._end(status if child.pid is None else -signal.SIGKILL)

    def kill(self) -> None:
        """Stop the launcher (and so every worker it forked)."""
        with contextlib.suppress(OSError):
            self.process.kill()

    def stop(self) -> None:
        """End the launcher, which kills and reaps the workers left; reap it, close the socket.

        Shutting the socket down is its signal to end (whoever else holds a copy
        of it, such as a forked child of this process); it is killed if it has
        not ended within 5 s.
        """
        with contextlib.suppress(OSError):
            self.socket.shutdown(socket.SHUT_RDWR)
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.kill()
            self.process.wait()
        if self.listener is not threading.current_thread():
            self.listener.join(timeout=5)
        self.socket.close()
        shutil.rmtree(self.directory, ignore_errors=True)


# --------------------------------------------------------------------------- launcher side

def serve(control: int, work) -> None:
    """The launcher's loop: fork a worker that runs ``work()`` for each request, reap them.

    Runs in the launcher process (started with the number of its socket,
    ``control``) until the pool shuts the socket down; then it kills and reaps
    the workers that remain and ends the process (``os._exit``: nothing of
    the interpreter's shutdown is needed).
    """
    channel = socket.socket(fileno=control)
    signal.signal(signal.SIGINT, signal.SIG_IGN)       # a Ctrl-C is for the workers
    wake_read, wake_write = os.pipe()
    os.set_blocking(wake_read, False)
    os.set_blocking(wake_write, False)
    signal.set_wakeup_fd(wake_write)
    signal.signal(signal.SIGCHLD, lambda *_: None)     # wakes select through the pipe
    libc = ctypes.CDLL(None, use_errno=True)
    me = os.getpid()
    workers: dict[int, int] = {}                       # pid -> the pool's number
    numbers: dict[int, int] = {}                       # the pool's number -> pid
    while True:
        _reap(channel, workers, numbers)
        readable, _, _ = select.select([channel, wake_read], [], [])
        if wake_read in readable:
            with contextlib.suppress(OSError):
                os.read(wake_read, 4096)
        if channel not in readable:
            continue
        try:
            data, fds, _, _ = socket.recv_fds(channel, 4096, 2)
        except OSError:
            data, fds = b"", []
        if not data:
            break
        kind, number, *rest = json.loads(data)
        if kind == "fork" and len(fds) == 2:
            pid = os.fork()
            if pid == 0:
                _become_worker(channel, (wake_read, wake_write), fds, rest[0], libc, me, work)
            for fd in fds:
                os.close(fd)
            workers[pid], numbers[number] = number, pid
            _tell(channel, ["forked", number, pid])
        elif kind == "kill" and number in numbers:
            with contextlib.suppress(OSError):
                os.kill(numbers[number], signal.SIGKILL)
        else:
            for fd in fds:
                os.close(fd)
    for pid in workers:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)
    for pid in workers:
        with contextlib.suppress(OSError):
            os.waitpid(pid, 0)
    os._exit(0)


def _tell(channel: socket.socket, message: list) -> None:
    with contextlib.suppress(OSError):
        channel.send(json.dumps(message).encode())


def _reap(channel: socket.socket, workers: dict[int, int], numbers: dict[int, int]) -> None:
    while workers:
        try:
            pid, status = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return
        number = workers.pop(pid, None)
        if number is not None:
            numbers.pop(number, None)
            _tell(channel, ["ended", number, os.waitstatus_to_exitcode(status)])


def _become_worker(channel, wake: tuple[int, int], fds: list[int], directory: str, libc,
                   launcher: int, work) -> None:
    """In the forked child: drop the launcher's state, take the pipes, run ``work``; exit."""
    code = 1
    try:
        channel.close()
        signal.set_wakeup_fd(-1)
        for fd in wake:
            os.close(fd)
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if os.getppid() != launcher:                  # it ended before the prctl
            return
        os.dup2(fds[0], 0)
        os.dup2(fds[1], 1)
        for fd in fds:
            os.close(fd)
        os.chdir(directory)
        work()
        code = 0
    finally:
        os._exit(code)                                # never back into the launcher's loop
