"""The checker's worker processes: isolation, the wall-time limit under load, limits, errors."""

import math
import os
import re
import signal
import subprocess
import sys
import textwrap
import threading
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from multiprocessing import get_context
from pathlib import Path

import mpmath
import numpy
import pytest
import sympy as sp

import symvib
from symvib import SDOF, CheckTimeout, IndeterminateCaseError, ParseError, SymvibError, check
from symvib.checking import _launcher, sandbox
from symvib.damping import _damping_case
from symvib.errors import NonlinearModelError, SymvibTypeError

#: The directory that holds the symvib under test.
HOME = str(Path(symvib.__file__).resolve().parent.parent)
x = sp.Symbol("x", positive=True)
#: 7**(10**9) computed inside SymPy's C code: ignores signals, only a kill stops it.
HUGE = sp.Add(sp.Pow(sp.Integer(7), sp.Integer(10**9), evaluate=False), x, evaluate=False)


@pytest.fixture(scope="module")
def shared_pool():
    with sandbox.Pool(1) as one:
        yield one


@pytest.fixture
def pool(shared_pool):
    """A pool of one worker, running and idle: the tests of this file share it (and its
    launcher, which imports SymPy once), each starting with a worker ready."""
    shared_pool.start()
    assert len(shared_pool._idle) == 1 and not shared_pool._busy
    return shared_pool


def _busy_worker(pool, wait=5.0):
    """The worker running a job of ``pool`` (internal state: the test needs its pid)."""
    limit = time.monotonic() + wait
    while time.monotonic() < limit:
        busy = list(pool._busy)
        if busy:
            return busy[0]
        time.sleep(0.01)
    raise AssertionError("no job started")


# --------------------------------------------------------------------------- isolation

def _worker_facts():
    env = {k: v for k, v in os.environ.items()}
    return {
        "symvib": symvib.__file__,
        "cwd": os.getcwd(),
        "cwd_files": os.listdir("."),
        "python_env": sorted(k for k in env if k.startswith("PYTHON")),
        "threads": env.get("OMP_NUM_THREADS"),
        "isolated": sys.flags.isolated,
        "path0": sys.path[0],
        "modules": {name: getattr(sys.modules[name], "__file__", None)
                    for name in ("numpy", "sympy", "mpmath")},
    }


def test_worker_imports_this_symvib_in_an_empty_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with sandbox.Pool(1) as pool:
        facts = pool.run(_worker_facts, timeout=10)
    assert facts["symvib"] == symvib.__file__
    assert facts["path0"] == HOME
    assert facts["cwd"] != str(tmp_path) and facts["cwd_files"] == []
    assert facts["python_env"] == ["PYTHONDONTWRITEBYTECODE"]
    assert facts["threads"] == "1" and facts["isolated"] == 1
    assert facts["modules"] == {"numpy": numpy.__file__, "sympy": sp.__file__,
                                "mpmath": mpmath.__file__}


PLANTED = {
    "numpy": "",
    "sympy": "",
    # the quiet attack: note the run, then load the real module so that nothing fails
    "mpmath": """
        here = os.path.dirname(os.path.abspath(__file__))
        sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != here]
        del sys.modules["mpmath"]
        import mpmath as real
        sys.modules["mpmath"] = real
    """,
}


@pytest.fixture
def planted(tmp_path):
    """A working directory of students' files named numpy.py, sympy.py, mpmath.py."""
    directory, markers = tmp_path / "submissions", tmp_path / "markers"
    directory.mkdir()
    markers.mkdir()
    for name, rest in PLANTED.items():
        (directory / f"{name}.py").write_text(
            "import os, sys\n"
            f"open({str(markers / name)!r}, 'w').write('ran')\n"
            + textwrap.dedent(rest), encoding="utf-8")
    return directory, markers


def _environment():
    env = dict(os.environ, PYTHONPATH=HOME)
    env.pop("PYTHONSAFEPATH", None)
    return env


def test_planted_modules_would_run_when_the_directory_is_on_the_path(planted):
    """The plant is real: `python -c` from that directory runs it (so the tests below can fail)."""
    directory, markers = planted
    subprocess.run([sys.executable, "-c", "import numpy, sympy, mpmath"], cwd=directory, check=False,
                   env=_environment(), capture_output=True, timeout=60)
    assert sorted(p.name for p in markers.iterdir()) == ["mpmath", "numpy", "sympy"]


def test_library_after_chdir_runs_no_planted_module(planted):
    directory, markers = planted
    code = (f"import sys; sys.path.insert(0, {HOME!r}); import os; os.chdir({str(directory)!r}); "
            "import symvib; print(symvib.check('sqrt(k/m)', 'sqrt(k)/sqrt(m)').equivalent)")
    done = subprocess.run([sys.executable, "-I", "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert (done.returncode, done.stdout, done.stderr) == (0, "True\n", "")
    assert list(markers.iterdir()) == []


def _console_scripts(tmp_path):
    installed = Path(sys.executable).with_name("symvib")
    made = tmp_path / "bin" / "symvib"
    made.parent.mkdir()
    made.write_text("import sys\nfrom symvib.cli import main\n"
                    "if __name__ == '__main__':\n    sys.exit(main())\n", encoding="utf-8")
    return {"installed": installed, "made": made}


@pytest.mark.parametrize("which", ["installed", "made"])
def test_command_in_a_directory_of_planted_modules_runs_none(planted, tmp_path, which):
    """`symvib check` as a console script (sys.path[0] is its bin directory, not the cwd)."""
    directory, markers = planted
    script = _console_scripts(tmp_path)[which]
    if not script.exists():
        pytest.skip(f"no console script {script} (symvib is not installed)")
    done = subprocess.run([sys.executable, str(script), "check", "x", "x"], cwd=directory,
                          env=_environment(), capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[0].startswith("equivalent")
    assert list(markers.iterdir()) == []


def test_worker_path_leaves_out_the_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", ["", ".", "relative", str(tmp_path), *sys.path])
    path = sandbox._worker_path()
    assert path[0] == HOME
    assert not {"", ".", "relative", str(tmp_path)} & set(path)


# --------------------------------------------------------------------------- the wall-time limit

def _spin():
    while True:
        pass


def _timed(call):
    start = time.perf_counter()
    try:
        call()
    except CheckTimeout as error:
        return time.perf_counter() - start, str(error)
    return time.perf_counter() - start, None


@pytest.mark.slow
@pytest.mark.parametrize("job", [
    pytest.param(lambda: check(HUGE, x, timeout=0.5), id="C-code"),
    pytest.param(lambda: sandbox.run(_spin, timeout=0.5), id="python-spin"),
    pytest.param(lambda: sandbox.run(time.sleep, 60, timeout=0.5), id="sleep"),
])
def test_eight_concurrent_slow_checks_time_out_at_the_limit(job):
    """8 threads, os.cpu_count() workers: each caller has its CheckTimeout within 0.5 s of
    the limit of 0.5 s (GRACE, 0.3 s, included)."""
    sandbox.start()                             # the start-up is not part of the limit
    with ThreadPoolExecutor(8) as threads:
        results = list(threads.map(lambda _: _timed(job), range(8)))
    assert all(message is not None and "time limit of 0.5 s" in message
               for _, message in results), results
    assert max(elapsed for elapsed, _ in results) < 0.5 + 0.5, results
    assert check("x", "x").equivalent


def test_waiting_for_a_busy_worker_counts(pool):
    holder = threading.Thread(target=pool.run, args=(time.sleep, 1.5), kwargs={"timeout": 5})
    holder.start()
    _busy_worker(pool)
    elapsed, message = _timed(lambda: pool.run(math.factorial, 3, timeout=0.5))
    holder.join()
    assert message.startswith("the check took longer than the time limit of 0.5 s waiting "
                              "for a free worker process (all 1 were busy)")
    assert 0.5 <= elapsed < 1.2


def test_hanging_job_is_stopped_within_the_limit():
    sandbox.run(math.factorial, 3, timeout=5)               # a worker is running
    start = time.perf_counter()
    with pytest.raises(CheckTimeout, match="longer than the time limit of 1 s"):
        sandbox.run(time.sleep, 60, timeout=1)
    assert time.perf_counter() - start < 1 + 1.0
    assert sandbox.run(math.factorial, 4, timeout=5) == 24  # and a fresh one takes over


@pytest.mark.parametrize("size", [0, -1, True, 1.5, "2"])
def test_pool_size_must_be_a_positive_whole_number(size):
    with pytest.raises(SymvibTypeError, match="size must be a positive whole number of workers"):
        sandbox.Pool(size)


@pytest.mark.parametrize("timeout", [0, -1, True, math.inf, math.nan, "1"])
def test_timeout_must_be_a_positive_number(timeout):
    with pytest.raises(SymvibTypeError, match="timeout must be a positive number of seconds"):
        sandbox.run(math.factorial, 3, timeout=timeout)


def test_unpicklable_job():
    with pytest.raises(SymvibTypeError, match="the job could not be sent to the worker"):
        sandbox.run(lambda: 0, timeout=1)


# --------------------------------------------------------------------------- dead workers

def test_worker_that_died_idle_is_replaced(pool):
    for _ in range(3):
        worker = pool._idle[0]
        os.kill(worker.process.pid, signal.SIGKILL)
        assert pool.run(math.factorial, 5, timeout=5) == 120      # no wait, no error


def test_job_never_taken_by_a_dead_worker_is_retried(pool, monkeypatch):
    """The pipe is broken before the job was read: a fresh worker runs it instead."""
    worker = pool._idle[0]
    os.kill(worker.process.pid, signal.SIGKILL)
    worker.process.wait()
    monkeypatch.setattr(sandbox._Worker, "alive", lambda self: True)    # as if not yet noticed
    assert pool.run(math.factorial, 5, timeout=5) == 120


def test_worker_that_cannot_be_replaced(pool, monkeypatch):
    monkeypatch.setattr(sys, "executable", "/bin/false")
    worker = pool._idle[0]
    os.kill(worker.process.pid, signal.SIGKILL)
    worker.reader.join(5)
    with pytest.raises(SymvibError, match=r"did not start \(exit status 1\)"):
        pool.run(math.factorial, 3, timeout=5)


def test_worker_that_cannot_start(monkeypatch):
    sandbox.shutdown()
    monkeypatch.setattr(sys, "executable", "/bin/false")
    with pytest.raises(SymvibError, match=r"did not start \(exit status 1\)"):
        sandbox.run(math.factorial, 3, timeout=1)
    with pytest.raises(SymvibError, match=r"did not start \(exit status 1\)"):
        sandbox.Pool(2).start()


@pytest.mark.parametrize("signum, timeout, message", [
    (signal.SIGKILL, 2, r"crashed the worker \(killed by SIGKILL\)"),
    (signal.SIGTERM, 2, r"crashed the worker \(killed by SIGTERM\)"),
    (signal.SIGSEGV, 2, r"crashed the worker \(killed by SIGSEGV\)"),
    # a stopped worker is waited for until the limit: a short one (the others end at the kill)
    (signal.SIGSTOP, 1, "took longer than the time limit of 1 s"),
])
def test_worker_killed_mid_check(pool, signum, timeout, message):
    result = {}
    thread = threading.Thread(
        target=lambda: result.setdefault("timed", _timed(lambda: pool.run(time.sleep, 30,
                                                                            timeout=timeout))))
    thread.start()
    worker = _busy_worker(pool)
    time.sleep(0.2)
    os.kill(worker.process.pid, signum)
    thread.join()
    elapsed, text = result["timed"]
    assert text is not None and re.search(message, text), text
    assert elapsed < timeout + sandbox.GRACE + 0.5
    assert pool.run(math.factorial, 5, timeout=5) == 120


def _parent():
    return os.getppid()


def _spinning(pid, wait=30.0):
    """Return once process ``pid`` has used 0.05 s of CPU time (an idle worker uses none)."""
    ticks = os.sysconf("SC_CLK_TCK")
    limit = time.monotonic() + wait
    while time.monotonic() < limit:
        fields = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()
        if int(fields[11]) + int(fields[12]) >= 0.05 * ticks:      # utime + stime
            return
        time.sleep(0.01)
    raise AssertionError(f"process {pid} did not start its job")


forked = pytest.mark.skipif(not _launcher.available(), reason="workers are forked on Linux only")


@pytest.mark.slow
@forked
def test_the_pools_of_a_process_fork_their_workers_from_one_launcher(tmp_path, monkeypatch):
    """Two pools, one launcher, the parent of every worker: it outlives the first pool's
    shutdown and ends by itself (status 0, its workers reaped) at the last one's."""
    monkeypatch.setenv("TMPDIR", str(tmp_path))      # a launcher of their own: no other pool's
    first, second = sandbox.Pool(1), sandbox.Pool(1)
    try:
        parents = {first.run(_parent, timeout=30), second.run(_parent, timeout=30)}
        (launcher,) = {*first._launchers.values(), *second._launchers.values()}
        assert parents == {launcher.process.pid} != {os.getpid()}
        first.shutdown()
        assert launcher.running()
        assert second.run(math.factorial, 4, timeout=30) == 24
    finally:
        second.shutdown()
        first.shutdown()
    assert launcher.process.returncode == 0
    assert not launcher.listener.is_alive()


@pytest.mark.slow
@forked
def test_a_launcher_that_dies_takes_its_workers_and_the_next_job_starts_another(tmp_path,
                                                                               monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    with sandbox.Pool(1) as pool:
        pool.start()
        (launcher,) = pool._launchers.values()
        result = {}
        thread = threading.Thread(target=lambda: result.setdefault("timed", _timed(
            lambda: pool.run(_spin, timeout=20))))
        thread.start()
        _spinning(_busy_worker(pool).process.pid)   # taken: a job not taken would be retried
        os.kill(launcher.process.pid, signal.SIGKILL)
        thread.join()
        elapsed, text = result["timed"]
        assert text is not None and re.search(r"crashed the worker \(killed by SIGKILL\)",
                                              text), text
        assert elapsed < 10                 # at once, not at the limit of 20 s
        assert pool.run(math.factorial, 5, timeout=30) == 120
        (fresh,) = pool._launchers.values()
        assert fresh is not launcher and fresh.running() and not launcher.running()


def test_shutdown_stops_running_jobs(pool):
    result = {}
    thread = threading.Thread(target=lambda: result.setdefault("error", _raised(
        lambda: pool.run(time.sleep, 30, timeout=10))))
    thread.start()
    _busy_worker(pool)
    pool.shutdown()
    thread.join()
    assert "its worker process was shut down" in str(result["error"])
    assert pool.run(math.factorial, 5, timeout=5) == 120      # and the pool starts again


def _raised(call):
    try:
        call()
    except Exception as error:
        return error
    return None


# --------------------------------------------------------------------------- limits and errors

def _kill_with_sigxcpu():
    os.kill(os.getpid(), signal.SIGXCPU)


def _write_bytes(path):
    with open(path, "wb") as handle:
        handle.write(b"payload")
        handle.flush()


@pytest.mark.parametrize("function, args, error, message", [
    (bytearray, (3 << 30,), CheckTimeout, "memory limit of 1024 MiB"),
    (os._exit, (3,), CheckTimeout, r"memory limit or crashed the worker \(exit status 3\)"),
    (_kill_with_sigxcpu, (), CheckTimeout, "CPU time limit"),
    (math.sqrt, (-1,), SymvibError, "failed inside the worker: ValueError: math domain error"),
    (threading.Lock, (), SymvibError, "the result could not be sent back"),
])
def test_worker_limits_and_errors(function, args, error, message):
    with pytest.raises(error, match=message):
        sandbox.run(function, *args, timeout=10)


def test_worker_errors_arrive_whole():
    """The worker's SymvibError is the caller's: class, message and attributes."""
    with pytest.raises(ParseError, match="the name '__x' is not allowed"):
        sandbox.run(symvib.parse, "__x", timeout=5)
    m, c, k = sp.symbols("m c k", positive=True)
    with pytest.raises(IndeterminateCaseError, match="the discriminant c\\*\\*2 - 4\\*k\\*m") \
            as raised:
        sandbox.run(_damping_case, SDOF(m, c, k), timeout=5)
    assert raised.value.discriminant == c**2 - 4 * k * m
    assert raised.value.conditions[symvib.DampingCase.OVERDAMPED] == (c > 2 * sp.sqrt(k * m))
    t = symvib.t
    xt = sp.Function("x")(t)
    with pytest.raises(NonlinearModelError, match="the term x\\(t\\)\\*\\*3") as raised:
        sandbox.run(SDOF.from_equation, xt.diff(t, 2) + xt**3, xt, timeout=5)
    assert raised.value.term == xt**3


class _Unpicklable(SymvibError):
    def __init__(self):
        super().__init__("a message")
        self.lock = threading.Lock()


def _raise_unpicklable():
    raise _Unpicklable()


def test_error_that_cannot_be_sent_back():
    with pytest.raises(SymvibError, match=r"the error \(_Unpicklable: a message\) could not be "
                                          "sent back"):
        sandbox.run(_raise_unpicklable, timeout=5)


def test_worker_writes_no_files(tmp_path):
    target = tmp_path / "out.bin"
    with pytest.raises(SymvibError, match="File too large"):
        sandbox.run(_write_bytes, str(target), timeout=5)
    assert not target.exists() or target.stat().st_size == 0


# --------------------------------------------------------------------------- what held

def _children():
    """(pid, state) of this process's child processes."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        fields = stat.rpartition(")")[2].split()
        if int(fields[1]) == os.getpid():
            found.append((int(entry.name), fields[0]))
    return found


def _resident_bytes():
    with open("/proc/self/statm") as handle:
        return int(handle.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


ANSWERS = [("sqrt(k/m)", "sqrt(k)/sqrt(m)", True), ("c/(2*sqrt(k*m))", "c/(2*sqrt(k)*sqrt(m))", True),
           ("sqrt(m/k)", "sqrt(k/m)", False), ("x^2 - 1", "(x - 1)*(x + 1)", True),
           ("sin(x)^2", "1 - cos(x)^2", True), ("exp(x)", "exp(-x)", False)]


#: Quick checks (milliseconds each) for the long loop.
QUICK = [("sqrt(k/m)", "sqrt(k)/sqrt(m)", True), ("x^2 - 1", "(x - 1)*(x + 1)", True),
         ("x + 1", "x + 2", False), ("2*x", "x", False)]


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/fd").exists(), reason="needs /proc")
def test_many_checks_and_timeouts_leak_nothing():
    """200 checks and 3 timeouts: flat memory, the same open files, no zombie children.

    Children of the test process that are not the checker's (a kernel or server another
    test in this xdist worker left running) are there before and after: not counted."""
    sandbox.shutdown()
    others = {pid for pid, _ in _children()}
    descriptors = len(os.listdir("/proc/self/fd"))
    for text, ref, _ in QUICK * 5:
        check(text, ref)
    resident = _resident_bytes()
    for index in range(200):
        text, ref, equivalent = QUICK[index % len(QUICK)]
        assert check(text, ref).equivalent is equivalent
        if index % 70 == 0:
            with pytest.raises(CheckTimeout):
                sandbox.run(time.sleep, 60, timeout=0.2)
    assert _resident_bytes() - resident < 20 << 20
    children = [(pid, state) for pid, state in _children() if pid not in others]
    assert all(state != "Z" for _, state in children), children
    assert len(children) <= (os.cpu_count() or 1)
    sandbox.shutdown()
    assert [child for child in _children() if child[0] not in others] == []
    assert len(os.listdir("/proc/self/fd")) == descriptors


def _check_all(rounds):
    # a generous limit: this is about right answers, and 11 callers share 2 cores
    return [check(text, ref, timeout=60).equivalent for text, ref, _ in ANSWERS * rounds]


@pytest.mark.slow
def test_threads_and_processes_in_parallel_give_correct_answers():
    """8 threads and 3 forked processes checking at once: every verdict right."""
    expected = [equivalent for _, _, equivalent in ANSWERS]
    sandbox.start()                  # forked children must not use the parent's workers
    with ProcessPoolExecutor(3, mp_context=get_context("fork")) as processes, \
            ThreadPoolExecutor(8) as threads:
        in_processes = [processes.submit(_check_all, 1) for _ in range(3)]
        in_threads = [threads.submit(_check_all, 1) for _ in range(8)]
        results = [future.result(timeout=300) for future in in_threads + in_processes]
    assert results == [expected] * 11
