"""The CPU-time budget (symvib._budget) in every thread, nested, and the time limits of the
entry points (issue 18: a bound exceeded is a SymvibError naming it, within 5 s).

A budget on the main thread counts the process's CPU time (SIGPROF); on any other
thread, the thread's own CPU time, read by a watcher thread that raises OutOfTime in
it. Each test runs its spinning block on the main thread and in a thread of its own.
"""

import gc
import signal
import sys
import threading
import time

import pytest

from symvib import _budget, derive, load_model, models, time_limit
from symvib._budget import (REFIRE, UNTRUSTED_SECONDS, OutOfTime, _state, _watched, budget, expired,
                            limited, untrusted)
from symvib.derivation import DERIVE_SECONDS
from symvib.errors import ModelError, ModelFileError, SymvibTypeError
from symvib.modelfile import read_model
from symvib.parsing import estimate_terms

#: Seconds a stopped block may run past its budget: the watcher's or the timer's delay
#: (one REFIRE) and a loaded machine's scheduling.
SLACK = 0.5


def _spin():
    while True:
        pass


def _in_thread(work):
    """Run ``work()`` in a new thread; return what it returned, raise what it raised."""
    box = {}

    def run():
        try:
            box["value"] = work()
        except BaseException as error:          # handed back to the test's thread
            box["error"] = error

    thread = threading.Thread(target=run)
    thread.start()
    thread.join(60)
    assert not thread.is_alive(), "the budget did not stop the thread within 60 s"
    if "error" in box:
        raise box["error"]
    return box["value"]


def _here(work):
    return work()


RUNNERS = [pytest.param(_here, id="main-thread"), pytest.param(_in_thread, id="other-thread")]


def _clock():
    """The clock a budget of this thread counts."""
    if threading.current_thread() is threading.main_thread():
        return time.process_time()
    return time.thread_time()


def _stopped_after(seconds, work=_spin):
    """Run ``work`` under budget(seconds); return the CPU seconds until OutOfTime."""
    started = _clock()
    with pytest.raises(OutOfTime):
        with budget(seconds):
            work()
    return _clock() - started


@pytest.mark.parametrize("run", RUNNERS)
def test_a_budget_stops_a_spinning_block_in_any_thread(run):
    spent = run(lambda: _stopped_after(0.3))
    assert 0.29 <= spent < 0.3 + SLACK


def _slow_gc_callback(phase, info):
    """A garbage collector's callback that holds each collection for a millisecond."""
    if phase == "start":
        end = time.process_time() + 0.001
        while time.process_time() < end:
            pass


def _allocate():
    """Containers without end (a collection every 700), for at most 2 s of CPU."""
    end = time.process_time() + 2
    while time.process_time() < end:
        [[] for _ in range(50)]


def test_a_budget_that_runs_out_in_a_gc_callback_still_stops_its_block():
    """Most of the block's time is in the callback, where OutOfTime would be printed and
    dropped ("Exception ignored in ...", hypothesis installs such a callback): the signal
    is put off until it lands outside, and the block stops at its deadline."""
    dropped = []
    hook, sys.unraisablehook = sys.unraisablehook, dropped.append
    gc.callbacks.append(_slow_gc_callback)
    try:
        spent = _stopped_after(0.2, _allocate)
    finally:
        gc.callbacks.remove(_slow_gc_callback)
        sys.unraisablehook = hook
    assert [type(d.exc_value) for d in dropped] == []
    assert 0.19 <= spent < 0.2 + SLACK


def test_finalizing_knows_a_gc_callback_and_a_finalizer_from_other_code():
    frames = {}

    def callback(phase, info):
        frames.setdefault("callback", sys._getframe())

    class Finalized:
        def __del__(self):
            frames["__del__"] = sys._getframe()

    gc.callbacks.append(callback)
    try:
        gc.collect()
    finally:
        gc.callbacks.remove(callback)
    Finalized()
    assert _budget._finalizing(frames["__del__"])
    gc.callbacks.append(callback)       # a frame is in one while its code is a callback's
    try:
        assert _budget._finalizing(frames["callback"])
    finally:
        gc.callbacks.remove(callback)
    assert not _budget._finalizing(sys._getframe())


def test_two_threads_with_different_budgets_each_stop_at_their_own():
    spent = {}

    def work(seconds):
        spent[seconds] = _stopped_after(seconds)

    threads = [threading.Thread(target=work, args=(seconds,)) for seconds in (0.2, 0.9)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(60)
    assert sorted(spent) == [0.2, 0.9]
    for seconds, used in spent.items():
        assert seconds - 0.01 <= used < seconds + SLACK, (seconds, used)


@pytest.mark.parametrize("run", RUNNERS)
def test_an_inner_budget_ends_first_and_the_outer_is_rearmed_for_the_rest(run):
    def work():
        started = _clock()
        with pytest.raises(OutOfTime):
            with budget(0.6):
                with pytest.raises(OutOfTime):
                    with budget(0.1):
                        _spin()
                inner = _clock() - started
                _spin()
        return inner, _clock() - started

    inner, outer = run(work)
    assert 0.09 <= inner < 0.1 + SLACK
    assert 0.59 <= outer < 0.6 + SLACK


@pytest.mark.parametrize("run", RUNNERS)
def test_an_inner_budget_never_outlasts_the_outer(run):
    def work():
        started = _clock()
        with pytest.raises(OutOfTime):
            with budget(0.2):
                with budget(30):
                    _spin()
        return _clock() - started

    assert 0.19 <= run(work) < 0.2 + SLACK


@pytest.mark.parametrize("run", RUNNERS)
def test_an_outer_budget_run_out_inside_an_inner_block_is_raised_when_it_ends(run):
    def work():
        with budget(0.1):
            with budget(5):
                try:
                    _spin()
                except OutOfTime:           # swallowed, as SymPy's except Exception may
                    pass
                assert expired()

    with pytest.raises(OutOfTime):
        run(work)


@pytest.mark.parametrize("run", RUNNERS)
def test_a_swallowed_out_of_time_is_raised_again(run):
    """Code that catches the first OutOfTime (SymPy's ``except Exception``) and works on
    is stopped again REFIRE seconds later: the budget is not armed only once."""
    def work():
        swallowed = []

        def careless():
            try:
                _spin()
            except Exception as error:
                swallowed.append(error)
            _spin()                          # works on past the budget

        spent = _stopped_after(0.2, careless)
        return swallowed, spent

    swallowed, spent = run(work)
    assert [type(error) for error in swallowed] == [OutOfTime]
    assert 0.2 + REFIRE - 0.01 <= spent < 0.2 + REFIRE + SLACK


def test_a_budget_held_by_another_thread_does_not_clobber_this_one():
    """Another thread entering and leaving its own budgets (the old module-level list of
    deadlines was shared) leaves this thread's budget armed."""
    def other():
        for _ in range(50):
            with budget(10):
                time.sleep(0.001)

    started = time.process_time()
    with pytest.raises(OutOfTime):
        with budget(0.4):
            thread = threading.Thread(target=other)
            thread.start()
            thread.join()
            _spin()
    assert time.process_time() - started < 0.4 + SLACK


@pytest.mark.parametrize("run", RUNNERS)
def test_a_budget_entered_and_left_1000_times_leaves_no_thread_or_timer_behind(run):
    def work():
        for _ in range(1000):
            with budget(10):
                pass
            try:
                with budget(10):
                    raise KeyError("left by an error")
            except KeyError:
                pass

    before = threading.active_count()
    handler = signal.getsignal(signal.SIGPROF)
    run(work)
    assert signal.getitimer(signal.ITIMER_PROF) == (0.0, 0.0)     # no timer left armed
    assert signal.getsignal(signal.SIGPROF) is handler
    deadline = time.monotonic() + 5
    while threading.active_count() > before and time.monotonic() < deadline:
        time.sleep(0.01)                     # the watcher ends with the last budget
    assert threading.active_count() == before
    assert not _watched
    time.sleep(0.1)                          # a late OutOfTime would be raised here
    assert not expired()


# --------------------------------------------------------------------------- the entry points

def _tall_building_file(tmp_path, storeys=8):
    """A model file of a numeric shear building of ``storeys`` floors: far under the term
    bound, but its derivation (an 8th-degree frequency equation solved exactly) runs for
    more than 30 s of CPU time."""
    floors = [f"x_{i}" for i in range(1, storeys + 1)]
    forces = "".join(f'\n[[forces]]\nkind = "spring"\nstiffness = "k"\non = "{x}"\n'
                     + (f'to = "{under}"\n' if under else "")
                     for x, under in zip(floors, [None, *floors[:-1]]))
    path = tmp_path / "tall.toml"
    path.write_text(f'[model]\ntitle = "Tall building"\ncoordinates = {floors!r}\n'
                    f'mass = {["m"] * storeys!r}\n\n[symbols]\n'
                    'm = { assume = "positive", value = 1 }\n'
                    'k = { assume = "positive", value = 100 }\n' + forces.replace("'", '"'))
    return path


@pytest.mark.slow
def test_a_model_file_under_the_term_bound_that_would_run_long_is_refused_at_the_bound(
        tmp_path, monkeypatch):
    """A model file's derivation gets the bound of untrusted input (no time_limit around
    it): lowered here from its 5 s (asserted by the test below) to 0.5 s, not to spend 5 s
    of CPU time showing that the derivation stops at it."""
    model = load_model(_tall_building_file(tmp_path))
    assert all(estimate_terms(eq.lhs - eq.rhs) <= 100
               for eq in model.free_body().equations_of_motion())
    monkeypatch.setattr(_budget, "UNTRUSTED_SECONDS", 0.5)
    started = time.process_time()
    with pytest.raises(ModelError, match=r"^the derivation took more than 0\.5 s of CPU time, "
                                         r"the bound on it \(symvib\.time_limit gives more\)"):
        model.derive()
    assert time.process_time() - started < 0.5 + 2 * SLACK


def test_time_limit_sets_the_bound_of_a_model_file_and_of_derive(tmp_path):
    model = load_model(_tall_building_file(tmp_path))
    started = time.process_time()
    with time_limit(0.5):
        with pytest.raises(ModelError, match=r"more than 0\.5 s of CPU time"):
            model.derive()
        with pytest.raises(ModelError, match=r"more than 0\.5 s of CPU time"):
            derive(models.shear_building(8, mass=1, stiffness=100))
    assert time.process_time() - started < 1 + 2 * SLACK


def test_derive_in_a_thread_is_stopped_within_its_time_limit():
    """Off the main thread (a web server, a thread pool) derive is bounded too."""
    def work():
        started = time.thread_time()
        with time_limit(0.5), pytest.raises(ModelError, match=r"more than 0\.5 s of CPU time"):
            derive(models.shear_building(8, mass=1, stiffness=100))
        return time.thread_time() - started

    assert _in_thread(work) < 0.5 + SLACK


def test_limited_in_a_thread_names_the_bound():
    @limited(0.2, "the heavy step")
    def heavy():
        _spin()

    with pytest.raises(ModelError, match=r"^the heavy step took more than 0\.2 s of CPU time"):
        _in_thread(heavy)


def test_the_innermost_time_limit_applies_and_untrusted_input_gets_5_s():
    assert UNTRUSTED_SECONDS == 5 < DERIVE_SECONDS
    with untrusted():
        assert _state().limits == [5.0]
    with time_limit(60):
        with untrusted():                    # the caller's limit stands
            assert _state().limits == [60.0]
        with time_limit(2):
            assert _state().limits[-1] == 2.0
    assert _state().limits == []


@pytest.mark.parametrize("seconds, error, message", [
    ("5", SymvibTypeError, r"a time limit is a number of seconds, got str '5'"),
    (True, SymvibTypeError, r"got bool True"),
    (0, ModelError, r"positive, finite number of seconds, got 0"),
    (-1.5, ModelError, r"got -1\.5"),
    (float("inf"), ModelError, r"got inf"),
    (float("nan"), ModelError, r"got nan"),
])
def test_a_bad_time_limit_is_refused(seconds, error, message):
    with pytest.raises(error, match=message):
        with time_limit(seconds):
            pass


def _pendulum_file(name: str) -> str:
    """A pendulum with a spring, linearized when read; a fresh symbol name per call keeps
    the per-process caches of equilibria and expansions out of it."""
    return f"""
[model]
coordinate = "theta"
angular = true
inertia = "m*l**2"

[symbols]
m = {{ assume = "positive" }}
l = {{ assume = "positive" }}
{name} = {{ assume = "positive" }}
g = {{ assume = "positive" }}

[[forces]]
kind = "pendulum_gravity"
mass = "m"
length = "l"

[[forces]]
kind = "moment"
label = "spring"
expr = "-{name}*l**2*sin(theta)*cos(theta)/4"

[derive]
linearize_about = 0
"""


def test_reading_a_model_file_is_bounded_in_cpu_time():
    """Reading a file may linearize its body (solving for the equilibria): that is under the
    bound of input from outside too, a ModelFileError naming the file and the bound."""
    started = time.process_time()
    with time_limit(0.01), pytest.raises(ModelFileError, match=r"^slow\.toml: reading the "
                                         r"model file took more than 0\.01 s of CPU time"):
        read_model(_pendulum_file("k_slow"), source="slow.toml")
    assert time.process_time() - started < 1
    model = read_model(_pendulum_file("k_read"), source="ok.toml")     # 5 s is plenty
    assert model.free_body().linearized_from is not None
