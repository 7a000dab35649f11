"""Jupyter kernels forked from one process that has imported what the lessons use (Linux).

A lesson's kernel spends about 1.8 s of CPU before its first line of content:
starting ipykernel, then importing IPython's display, matplotlib, SymPy, NumPy
and symvib. ``_build.execute`` runs every lesson in a fresh kernel, twenty for
a rebuild and ten for the test suite, so this module pays those imports once:

* the **server** (``python _forked_kernel.py serve ADDRESS``, one per process
  that executes lessons, started by ``_build``) imports them, listens on a Unix
  socket in a private folder, and forks one kernel per request. A forked
  kernel is a fresh process in which no cell has run: it holds the modules
  that a kernel would import, and nothing of any lesson;
* the **shim** (``python -I -S _forked_kernel.py -f CONNECTION_FILE ...``) is
  the kernel that jupyter_client starts, manages and stops. It hands its
  stdin, stdout, stderr, working directory and environment to the server,
  which forks the kernel with them; it passes SIGINT, SIGTERM, SIGHUP and
  SIGQUIT on to the kernel and exits as the kernel exits. If the shim is
  killed (jupyter_client's immediate shutdown), the server kills its kernel.

A kernel dies with its server (``PR_SET_PDEATHSIG``); the server ends when
its parent closes its stdin or ends itself.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import struct
import sys

#: The environment variable that gives a shim its server's address.
ADDRESS = "SYMVIB_KERNEL_SERVER"
#: What the server imports before it forks anything: what every lesson imports.
PRELOAD = ("ipykernel.kernelapp", "ipykernel.ipkernel", "IPython.display", "ipywidgets",
           "matplotlib", "matplotlib.pyplot", "matplotlib_inline.backend_inline",
           "numpy", "sympy", "symvib", "symvib.interactive", "symvib.plots")
_PR_SET_PDEATHSIG = 1
_FORWARDED = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT)


def available() -> bool:
    """Whether kernels can be forked here (Linux, with ``socket.send_fds``)."""
    return sys.platform.startswith("linux") and hasattr(socket, "send_fds") \
        and hasattr(os, "waitstatus_to_exitcode")


def _receive(conn: socket.socket, size: int) -> bytes:
    data = b""
    while len(data) < size:
        chunk = conn.recv(size - len(data))
        if not chunk:
            raise EOFError("the other side closed the connection")
        data += chunk
    return data


# --------------------------------------------------------------------------- the shim

def shim(argv: list[str]) -> int:
    """Have the server fork a kernel with this process's stdio, cwd and environment; wait."""
    env = dict(os.environ)
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    conn.connect(env.pop(ADDRESS))
    request = json.dumps({"argv": argv, "cwd": os.getcwd(), "env": env}).encode()
    socket.send_fds(conn, [struct.pack("!I", len(request)) + request], [0, 1, 2])
    (pid,) = struct.unpack("!i", _receive(conn, 4))
    for number in _FORWARDED:
        signal.signal(number, lambda received, _: os.kill(pid, received))
    try:
        (code,) = struct.unpack("!i", _receive(conn, 4))
    except EOFError:                       # the server is gone, and its kernels with it
        return 1
    if code < 0:                           # killed by a signal: end the same way
        signal.signal(-code, signal.SIG_DFL)
        os.kill(os.getpid(), -code)
    return code


# --------------------------------------------------------------------------- the server

def serve(address: str) -> None:
    """Import ``PRELOAD``, listen at ``address``, fork a kernel per shim; never returns."""
    import ctypes
    import importlib
    import select
    import threading
    import time

    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    signal.signal(signal.SIGINT, signal.SIG_IGN)          # a Ctrl-C is for the kernels
    for name in PRELOAD:
        importlib.import_module(name)
    # Importing symvib starts a checker worker in the background (sandbox.warm_up); the
    # server stops it, and each kernel starts its own as its import of symvib would.
    sys.modules["symvib.checking.sandbox"].shutdown()
    deadline = time.monotonic() + 10
    while threading.active_count() != 1:                  # a fork keeps only this thread
        if time.monotonic() > deadline:
            raise RuntimeError(f"threads still run after the imports: {threading.enumerate()}")
        time.sleep(0.01)
    wake_read, wake_write = os.pipe()
    os.set_blocking(wake_read, False)
    os.set_blocking(wake_write, False)
    signal.set_wakeup_fd(wake_write)
    signal.signal(signal.SIGCHLD, lambda *_: None)        # wakes select through the pipe
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(address)
    listener.listen(16)
    kernels: dict[socket.socket, int] = {}                # a shim's connection -> its kernel
    sys.stdout.write("ready\n")
    sys.stdout.flush()
    while True:
        readable, _, _ = select.select([sys.stdin, listener, wake_read, *kernels], [], [])
        if sys.stdin in readable and not os.read(sys.stdin.fileno(), 4096):
            for pid in kernels.values():                  # the parent is done
                _kill(pid)
            os._exit(0)
        if wake_read in readable:
            while True:
                try:
                    if not os.read(wake_read, 4096):
                        break
                except BlockingIOError:
                    break
            _reap(kernels)
        if listener in readable:
            try:
                conn, _ = listener.accept()
            except OSError:
                conn = None
            pid = conn and _fork(conn, listener, [wake_read, wake_write], kernels, libc)
            if pid is not None:
                kernels[conn] = pid
        for conn in [c for c in readable if c in kernels]:
            try:
                gone = not conn.recv(1)
            except OSError:
                gone = True
            if gone:                                      # the shim was killed: so is its kernel
                _kill(kernels[conn])


def _kill(pid: int) -> None:
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _reap(kernels: dict) -> None:
    """Tell each shim whose kernel has ended how it ended, and forget it."""
    owners = {pid: conn for conn, pid in kernels.items()}
    while True:
        try:
            pid, status = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return
        conn = owners.get(pid)
        if conn is None:
            continue
        del kernels[conn]
        try:
            conn.sendall(struct.pack("!i", os.waitstatus_to_exitcode(status)))
        except OSError:
            pass
        conn.close()


def _fork(conn, listener, pipes, kernels, libc) -> int | None:
    """Fork a kernel for the shim on ``conn``; its pid (None if the shim went away)."""
    try:
        head, fds, _, _ = socket.recv_fds(conn, 4, 3)
        if len(head) < 4 or len(fds) != 3:
            raise EOFError("a shim sent no request")
        (size,) = struct.unpack("!I", head)
        request = json.loads(_receive(conn, size))
    except (OSError, EOFError, ValueError):
        conn.close()
        return None
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid:
        for fd in fds:
            os.close(fd)
        try:
            conn.sendall(struct.pack("!i", pid))
        except OSError:                                   # the shim is gone already
            _kill(pid)
        return pid                                        # reaped as any other
    code = 1                                              # the kernel, from here on
    try:
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
        os.setsid()
        signal.set_wakeup_fd(-1)
        for number in (signal.SIGCHLD, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
            signal.signal(number, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        for other in (listener, conn, *kernels):
            other.close()
        for fd in pipes:
            os.close(fd)
        for target, fd in enumerate(fds):
            os.dup2(fd, target)
            os.close(fd)
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        # ipykernel read JPY_PARENT_PID when the server imported it (before any shim): it
        # is this kernel's parent, the server, that its parent poller is to watch.
        sys.argv = ["ipykernel_launcher", *request["argv"],
                    f"--IPKernelApp.parent_handle={os.getppid()}"]
        sys.modules["symvib.checking.sandbox"].warm_up()
        from ipykernel import kernelapp

        try:
            kernelapp.launch_new_instance()
            code = 0
        except SystemExit as stop:
            code = stop.code if isinstance(stop.code, int) else int(stop.code is not None)
    except BaseException:                                 # noqa: BLE001 - report, then end
        import traceback

        traceback.print_exc()
    finally:
        import atexit

        atexit._run_exitfuncs()
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        os._exit(code)


if __name__ == "__main__":
    if sys.argv[1:2] == ["serve"]:
        serve(sys.argv[2])
    sys.exit(shim(sys.argv[1:]))
