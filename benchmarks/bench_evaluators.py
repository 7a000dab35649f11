"""Benchmark symvib's numeric evaluators and its symbolic side against the alternatives.

Run from the repository root:

    python benchmarks/bench_evaluators.py            # full run, a few minutes
    python benchmarks/bench_evaluators.py --quick    # fewer repeats, smaller N
    python benchmarks/bench_evaluators.py --symbolic # only the symbolic rows (issue 17)
    python benchmarks/bench_evaluators.py --derive   # only derive() and the command

Everything is measured side by side in one run and reported as ratios of
medians (these machines are noisy): each row times the two contenders in
alternation, several rounds, and takes the median of each. Accuracy is
measured against mpmath at 50 digits. Optional backends (numexpr, numba) are
timed where installed. Every row prints its target beside it. The symbolic
rows start each call from cold caches (SymPy's and symvib's own) unless they
say "warm"; imports and the command are timed in fresh interpreters with their
bytecode compiled (as an installed package has it).
"""

from __future__ import annotations

import argparse
import gc
import os
import statistics
import subprocess
import sys
import time
import tracemalloc
import warnings

import mpmath as mp
import numpy as np
import sympy as sp
from sympy.core.cache import clear_cache

import symvib
from symvib import SDOF, evaluator, magnification_factor, phase_angle, r, t, zeta

mp.mp.dps = 50
m, c, k = sp.symbols("m c k", positive=True)
x0, v0 = sp.symbols("x_0 v_0", real=True)
ARGS = [t, m, c, k, x0, v0]
MASS, DAMPING, STIFFNESS, X0, V0 = 1.0, 0.2, 4.0, 1.0, 0.5          # ζ = 0.05, ωn = 2

ROWS: list[tuple[str, str, str, str, str]] = []


def median_times(functions, rounds: int, numbers=None) -> list[float]:
    """Median seconds per call of each function, timed in alternation over ``rounds``.

    ``numbers``: calls per sample of each function (a fast one is repeated, so
    that it is not timed cold right after a slow one).
    """
    numbers = numbers or [1] * len(functions)
    samples = [[] for _ in functions]
    for f in functions:                     # warm up (compilation, caches)
        f()
    for _ in range(rounds):
        for i, f in enumerate(functions):
            gc.disable()
            start = time.perf_counter()
            for _ in range(numbers[i]):
                f()
            samples[i].append((time.perf_counter() - start) / numbers[i])
            gc.enable()
    return [statistics.median(s) for s in samples]


def row(what: str, ours: str, theirs: str, ratio: float, target: str, met: bool | None):
    verdict = "" if met is None else ("yes" if met else "NO")
    ROWS.append((what.replace("|", "\\|"), ours, theirs, f"{ratio:.3g}×",   # a Markdown table
                 f"{target} {verdict}".strip()))


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms"


def hand_underdamped(t, m, c, k, x0, v0):
    """The underdamped free response (Eq. 25) written by hand in numpy."""
    sigma = c / (2 * m)
    wd = np.sqrt(4 * k * m - c * c) / (2 * m)
    return np.exp(-sigma * t) * (x0 * np.cos(wd * t) + (v0 + sigma * x0) / wd * np.sin(wd * t))


def reference(times, z=DAMPING):
    """The underdamped response at 50 digits (mpmath), at the float inputs."""
    mass, damping, stiffness = mp.mpf(MASS), mp.mpf(z), mp.mpf(STIFFNESS)
    sigma = damping / (2 * mass)
    wd = mp.sqrt(stiffness / mass - sigma**2)
    return np.array([float(mp.exp(-sigma * mp.mpf(tt)) * (X0 * mp.cos(wd * mp.mpf(tt))
                     + (V0 + sigma * X0) * mp.sin(wd * mp.mpf(tt)) / wd)) for tt in times])


def bench_free(n: int, rounds: int, all_case, underdamped):
    times = np.linspace(0.0, 50.0, n)
    case = evaluator(underdamped, ARGS)
    general = evaluator(all_case, ARGS)
    select = sp.lambdify(ARGS, all_case, "numpy")
    values = (times, MASS, DAMPING, STIFFNESS, X0, V0)
    hand, ours_case, ours_all, plain = median_times(
        [lambda: hand_underdamped(*values), lambda: case(*values), lambda: general(*values),
         lambda: select(*values)], rounds)
    label = f"{n:.0e}".replace("e+0", "e")
    row(f"free response, underdamped, {label} points: case-specific evaluator vs hand numpy",
        ms(ours_case), ms(hand), ours_case / hand, "≤ 1.1×", ours_case / hand <= 1.1)
    row(f"free response, {label} points: all-case evaluator vs hand numpy (underdamped)",
        ms(ours_all), ms(hand), ours_all / hand, "≤ 1.5×", ours_all / hand <= 1.5)
    row("  (for comparison) plain lambdify of the all-case Piecewise (numpy.select)",
        ms(plain), ms(hand), plain / hand, "", None)


def bench_solve_ivp(rounds: int, all_case):
    from scipy.integrate import solve_ivp

    times = np.linspace(0.0, 50.0, 2000)                # five time constants 1/(ζωn)
    general = evaluator(all_case, ARGS)
    scale = abs(X0) + abs(V0) / np.sqrt(STIFFNESS / MASS)

    def integrate():
        return solve_ivp(lambda _, y: [y[1], -(DAMPING * y[1] + STIFFNESS * y[0]) / MASS],
                         (0.0, times[-1]), [X0, V0], method="DOP853", t_eval=times,
                         rtol=1e-10, atol=1e-12 * scale).y[0]

    closed, numeric = median_times([lambda: general(times, MASS, DAMPING, STIFFNESS, X0, V0),
                                    integrate], rounds, numbers=[50, 1])
    want = reference(times)
    err_closed = np.max(np.abs(general(times, MASS, DAMPING, STIFFNESS, X0, V0) - want)) / scale
    err_ivp = np.max(np.abs(integrate() - want)) / scale
    row("all-case evaluator vs solve_ivp DOP853 (rtol 1e-10), 2000 points over 5/(ζωn): speed",
        ms(closed), ms(numeric), numeric / closed, "≥ 300× faster", numeric / closed >= 300)
    row("  the same: error vs mpmath (relative to |x0| + |v0|/ωn)",
        f"{err_closed:.1e}", f"{err_ivp:.1e}", err_ivp / max(err_closed, 1e-300),
        "≥ 1000× more accurate", err_ivp / max(err_closed, 1e-300) >= 1000)


def bench_grid(rounds: int):
    ratios = np.linspace(0.0, 3.0, 1000)[:, None]
    zetas = np.linspace(0.0, 1.0, 1000)[None, :]
    amplitude = evaluator(magnification_factor(r, zeta), [r, zeta])
    phase = evaluator(phase_angle(r, zeta), [r, zeta])

    def hand_amplitude():
        with np.errstate(divide="ignore"):
            return 1 / np.sqrt((1 - ratios**2) ** 2 + (2 * zetas * ratios) ** 2)

    def hand_phase():
        return np.arctan2(2 * zetas * ratios, 1 - ratios**2)

    ours_a, hand_a, ours_p, hand_p = median_times(
        [lambda: amplitude(ratios, zetas), hand_amplitude, lambda: phase(ratios, zetas),
         hand_phase], rounds)
    row("magnification factor (Eq. 35), 1000×1000 (r, ζ) grid vs hand numpy",
        ms(ours_a), ms(hand_a), ours_a / hand_a, "≤ 1.2×", ours_a / hand_a <= 1.2)
    row("phase angle (Eq. 36), 1000×1000 (r, ζ) grid vs hand numpy",
        ms(ours_p), ms(hand_p), ours_p / hand_p, "≤ 1.2×", ours_p / hand_p <= 1.2)
    # accuracy near resonance, ζ = 1e-6: (1 - r)(1 + r) against the textbook 1 - r**2
    near = 1 + np.array([-1e-9, -1e-12, 1e-12, 1e-9])
    exact_values = [1 / mp.sqrt((1 - mp.mpf(x) ** 2) ** 2 + (2 * mp.mpf(1e-6) * mp.mpf(x)) ** 2)
                    for x in near]
    textbook = 1 / np.sqrt((1 - near**2) ** 2 + (2e-6 * near) ** 2)
    ours = amplitude(near, 1e-6)
    e_ours = max(abs((o - e) / e) for o, e in zip(ours, exact_values))
    e_text = max(abs((o - e) / e) for o, e in zip(textbook, exact_values))
    row("  magnification near r = 1, ζ = 1e-6: relative error, ours vs textbook 1 - r²",
        f"{float(e_ours):.1e}", f"{float(e_text):.1e}", float(e_text / max(e_ours, 1e-300)),
        "", None)


def bench_scaling(sizes, rounds: int, all_case):
    """Time per point of each backend against numpy, pairwise (thread pools do not mix)."""
    backends = {"numpy": evaluator(all_case, ARGS)}
    for name in ("numexpr", "numba"):
        try:
            backends[name] = evaluator(all_case, ARGS, modules=name)
        except symvib.SymvibTypeError:
            pass
    lines = []
    for n in sizes:
        times = np.linspace(0.0, 50.0, int(n))
        calls = {name: (lambda f=f: f(times, MASS, DAMPING, STIFFNESS, X0, V0))
                 for name, f in backends.items()}
        repeat = max(1, int(1e5 // n))
        rounds_n = rounds if n <= 1e6 else max(3, rounds // 3)
        medians = {}
        for name in backends:
            if name == "numpy":
                continue
            ours, other = median_times([calls["numpy"], calls[name]], rounds_n, [repeat, repeat])
            medians.setdefault("numpy", ours)
            medians[name] = other
        if "numpy" not in medians:
            medians["numpy"] = median_times([calls["numpy"]], rounds_n, [repeat])[0]
        tracemalloc.start()
        calls["numpy"]()
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        lines.append((int(n), medians, peak / (8 * n)))
    return lines, list(backends)


#: Fresh interpreters that may write bytecode: an installed package has its .pyc files.
_FRESH = {key: value for key, value in os.environ.items() if key != "PYTHONDONTWRITEBYTECODE"}


def subprocess_medians(codes: list[str], rounds: int) -> list[float]:
    """Median in-process time of each ``code`` in fresh interpreters, run in alternation.

    One untimed run of each first, so that every module's bytecode is compiled.
    """
    samples = [[] for _ in codes]
    for round_ in range(rounds + 1):
        for i, code in enumerate(codes):
            program = (f"import time; start = time.perf_counter(); {code}; "
                       "print(time.perf_counter() - start)")
            out = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True,
                                 check=True, env=_FRESH).stdout
            if round_:
                samples[i].append(float(out))
    return [statistics.median(s) for s in samples]


def cold() -> None:
    """Forget every cache a symbolic derivation may use: SymPy's, and symvib's own."""
    from symvib import damping, free
    from symvib._memo import clear_memos
    from symvib.mdof import MDOF

    clear_cache()
    for method in (MDOF.modal, MDOF.steady_state, MDOF.frf):
        method.cache_clear()
    free._solved_case.cache_clear()
    damping._DECIDED.clear()
    clear_memos()                 # equilibria, linearizations, Laplace solutions, proofs


def seconds(value: float) -> str:
    return f"{value:.3g} s"


def bench_symbolic(rounds: int):
    F0, w = sp.symbols("F_0 omega", positive=True)
    x = symvib.coordinate("x")

    def characteristic():
        cold()
        return SDOF(m, c, k).free_response(x0, v0, case="underdamped")

    def dsolve_route():
        cold()
        return SDOF(m, c, k).free_response(x0, v0, case="underdamped", method="dsolve")

    ours, theirs = median_times([characteristic, dsolve_route], max(3, rounds // 3))
    row("free response, symbolic m, c, k (underdamped, verified): characteristic vs dsolve",
        ms(ours), ms(theirs), theirs / ours, "≥ 10× faster", theirs / ours >= 10)
    from symvib import free
    from symvib.damping import DampingCase

    def derive_only(route):
        def run():
            cold()
            model = SDOF(m, c, k)
            if route == "characteristic":
                return free._characteristic(model, x0, v0, DampingCase.UNDERDAMPED, "standard")
            return free._dsolve(model, x0, v0, DampingCase.UNDERDAMPED)
        return run

    ours, theirs = median_times([derive_only("characteristic"), derive_only("dsolve")],
                                max(3, rounds // 3))
    row("  the same, derivation only (before the substitution check both routes share)",
        ms(ours), ms(theirs), theirs / ours, "≥ 10× faster", theirs / ours >= 10)

    forced = SDOF(m, c, k, F0 * sp.sin(w * t))

    def total():
        cold()
        return forced.response(x0, v0, case="underdamped")

    def dsolve_total():
        cold()
        ode = m * x.diff(t, 2) + c * x.diff(t) + k * x - F0 * sp.sin(w * t)
        return sp.dsolve(ode, x, ics={x.subs(t, 0): x0, x.diff(t).subs(t, 0): v0})

    ours, theirs = median_times([total, dsolve_total], 3)
    row("total response to F0 sin ωt, symbolic (underdamped, verified) vs sympy.dsolve with ICs",
        ms(ours), ms(theirs), theirs / ours, "≥ 10× faster", theirs / ours >= 10)

    ours, theirs = subprocess_medians(["import symvib", "import sympy, numpy"], rounds)
    row("import symvib vs import sympy, numpy (the checker, TOML, scipy, matplotlib on first use)",
        ms(ours), ms(theirs), ours / theirs, "≤ 1.3×", ours / theirs <= 1.3)


def bench_derive(rounds: int):
    """derive() of each shipped model, warm (after one call), and the command, cold."""
    from symvib.models import MODELS

    worst = 0.0
    for name, model in MODELS.items():
        symvib.derive(model.build())
        (took,) = median_times([lambda: symvib.derive(model.build())], max(3, rounds // 3))
        worst = max(worst, took)
        row(f"  derive(models.{name}()), warm", ms(took), "", took / 0.3, "< 0.3 s",
            took < 0.3)
    row("derive of every shipped model, warm: the slowest", ms(worst), "", worst / 0.3,
        "< 0.3 s", worst < 0.3)
    command = ["symvib.cli", "derive", "damped", "--x0", "1/100", "--v0", "0"]
    for _ in range(2):                                  # compile the bytecode first
        subprocess.run([sys.executable, "-m", *command], capture_output=True, env=_FRESH)
    samples = []
    for _ in range(max(3, rounds // 3)):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", *command], capture_output=True, check=True,
                       env=_FRESH)
        samples.append(time.perf_counter() - start)
    took = statistics.median(samples)
    row("symvib derive damped --x0 1/100 --v0 0 (a fresh process, cold caches)", seconds(took),
        "", took / 1.0, "< 1 s", took < 1.0)


def bench_checker():
    """The checker on the project's own table of textbook answers (tests/test_check.py)."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
    from test_check import ANSWERS

    start = time.perf_counter()
    symvib.check("x", "x")                               # the worker's start, once a session
    first = time.perf_counter() - start
    times, stopped = [], 0
    for _, candidate, reference, options, _, _ in ANSWERS:
        start = time.perf_counter()
        try:                        # the default limit: a larger one lets simplify run longer
            symvib.check(candidate, reference, **options)
        except symvib.CheckTimeout:
            stopped += 1
        times.append(time.perf_counter() - start)
    times.sort()
    p50, p90 = statistics.median(times), times[int(0.9 * (len(times) - 1))]
    row(f"check(), {len(times)} textbook answers (tests/test_check.py; {stopped} stopped at "
        "the time limit): median", ms(p50), "", p50 / 0.1, "≈ 0.1 s", p50 <= 0.1)
    row("  the same: 90th percentile", ms(p90), "", p90 / 0.3, "< 0.3 s", p90 < 0.3)
    row("  the first check of a session (the worker's start included)", ms(first), "",
        first / 0.3, "", None)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats, N up to 1e6")
    parser.add_argument("--symbolic", action="store_true", help="only the symbolic rows")
    parser.add_argument("--derive", action="store_true",
                        help="only the rows of derive() and the symvib derive command")
    options = parser.parse_args()
    rounds = 5 if options.quick else 15
    sizes = [1e3, 1e4, 1e5, 1e6] if options.quick else [1e3, 1e4, 1e5, 1e6, 1e7]
    warnings.simplefilter("error", RuntimeWarning)       # a warning in a benchmark is a bug

    model = SDOF(m, c, k)
    all_case = model.free_response(x0, v0).rhs
    underdamped = model.free_response(x0, v0, case="underdamped").rhs

    scaling, backends = [], []
    if not (options.symbolic or options.derive):
        bench_free(10**6, rounds, all_case, underdamped)
        bench_solve_ivp(rounds, all_case)
        bench_grid(rounds)
        scaling, backends = bench_scaling(sizes, rounds, all_case)
    if not options.derive:
        bench_symbolic(rounds)
    bench_derive(rounds)
    if not options.derive:
        bench_checker()

    print(f"symvib evaluator benchmark — Python {sys.version.split()[0]}, SymPy {sp.__version__}, "
          f"NumPy {np.__version__}, {os.cpu_count()} cores")
    print(f"model: m = {MASS}, c = {DAMPING}, k = {STIFFNESS} (ζ = 0.05), x0 = {X0}, v0 = {V0}; "
          f"medians of {rounds} alternating rounds")
    print()
    header = ("measurement", "symvib", "alternative", "ratio", "target")
    widths = [max(len(str(x[i])) for x in ROWS + [header]) for i in range(5)]
    print("| " + " | ".join(h.ljust(wd) for h, wd in zip(header, widths)) + " |")
    print("| " + " | ".join("-" * wd for wd in widths) + " |")
    for line in ROWS:
        print("| " + " | ".join(str(x).ljust(wd) for x, wd in zip(line, widths)) + " |")
    if not scaling:
        return
    print()
    print("Scaling of the all-case evaluator with N (time per point; peak memory of the numpy "
          "evaluator in arrays of N floats, tracemalloc):")
    print()
    names = list(backends)
    print("| N | " + " | ".join(f"{b} ns/point" for b in names)
          + " | numpy peak memory (× 8N bytes) | fastest |")
    print("| - | " + " | ".join("-" for _ in names) + " | - | - |")
    for n, medians, peak in scaling:
        cells = " | ".join(f"{medians[b] / n * 1e9:.3g}" for b in names)
        fastest = min(medians, key=medians.get)
        speedup = medians["numpy"] / medians[fastest]
        print(f"| {n:.0e} | {cells} | {peak:.2f} | {fastest}"
              + (f" ({speedup:.2g}× numpy)" if fastest != "numpy" else "") + " |")


if __name__ == "__main__":
    main()
