"""Benchmark symvib's numeric MDOF path against calling scipy directly (issue 15).

Run from the repository root:

    python benchmarks/bench_mdof.py            # full run, a few minutes
    python benchmarks/bench_mdof.py --quick    # fewer rounds

Everything is measured side by side in one run and reported as ratios of
medians (these machines are noisy): each row times the contenders in
alternation, several rounds, and takes the median of each. Accuracy of the
free response is measured against modal superposition at 30 digits (mpmath).

Rows:
- modal analysis of a 1000-DOF fixed-free chain: ``MDOF.numeric(M, K).modes()``
  (validation, ``eigh``, sign convention) against ``scipy.linalg.eigh(K, M)``;
- the lowest 10 modes of a sparse 100 000-DOF chain (``eigsh``, shift-invert
  about 0), for scale;
- the free response of a 100-DOF chain: the modal evaluator (numpy) against
  ``solve_ivp`` (DOP853, rtol 1e-10), at 10 output times up to T = 2e4 (where
  the integrator must march through all of [0, T] and the evaluator need not:
  the ≥ 1e5× row) and at 2000 output times up to T = 200 (dense output, where
  the ratio is far smaller), each with its error against mpmath.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
import warnings

import mpmath as mp
import numpy as np
import scipy
import scipy.linalg
from bench_evaluators import (  # the same timing and table rows
    ROWS,
    median_times,
    ms,
    row,
)
from scipy import sparse
from scipy.integrate import solve_ivp

from symvib.mdof import MDOF


def chain(n: int, *, sparse_format: bool = False):
    """A fixed-free chain of n masses and springs, masses 1..2, springs 1..3 (deterministic)."""
    masses = np.linspace(1.0, 2.0, n)
    springs = 1.0 + 2.0 * (np.arange(n) % 7) / 6
    main = springs + np.append(springs[1:], 0.0)
    K = sparse.diags([-springs[1:], main, -springs[1:]], [-1, 0, 1], format="csc")
    M = sparse.diags(masses, format="csc")
    return (M, K) if sparse_format else (M.toarray(), K.toarray())


def bench_modes(rounds: int):
    M, K = chain(1000)
    ours, theirs, bare = median_times([lambda: MDOF.numeric(M, K).modes(),
                                       lambda: scipy.linalg.eigh(K, M),
                                       lambda: scipy.linalg.eigh(K, M, check_finite=False)],
                                      rounds)
    got = MDOF.numeric(M, K).modes().frequencies
    want = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True))
    row("modal analysis, 1000-DOF chain: MDOF.numeric(M, K).modes() vs scipy.linalg.eigh(K, M)",
        ms(ours), ms(theirs), ours / theirs, "≤ 1.2×", ours / theirs <= 1.2)
    row("  the same vs scipy.linalg.eigh(K, M, check_finite=False) (what symvib calls)",
        ms(ours), ms(bare), ours / bare, "≤ 1.2×", ours / bare <= 1.2)
    row(f"  the same: max relative difference of the frequencies {np.max(abs(got / want - 1)):.1e}",
        "", "", 1.0, "", None)
    Ms, Ks = chain(100_000, sparse_format=True)
    start = time.perf_counter()
    lowest = MDOF.numeric(Ms, Ks).modes(10)
    elapsed = time.perf_counter() - start
    residual = np.abs(Ks @ lowest.shapes - Ms @ lowest.shapes * lowest.frequencies**2).max()
    row(f"  lowest 10 modes of a sparse 100000-DOF chain (eigsh, shift-invert), "
        f"residual {residual:.1e}", ms(elapsed), "", 1.0, "", None)


def reference(M, K, x0, v0, times, digits: int = 30):
    """Modal superposition at ``digits`` digits (mpmath), M diagonal."""
    with mp.workdps(digits):
        n = len(x0)
        root = [mp.sqrt(mp.mpf(M[i, i])) for i in range(n)]
        Kt = mp.matrix(n, n)            # M^-1/2 K M^-1/2, symmetric
        for i in range(n):
            for j in range(max(0, i - 1), min(n, i + 2)):
                Kt[i, j] = mp.mpf(K[i, j]) / (root[i] * root[j])
        lam, Q = mp.eigsy(Kt)
        u0 = [root[i] * mp.mpf(x0[i]) for i in range(n)]
        u1 = [root[i] * mp.mpf(v0[i]) for i in range(n)]
        q0 = [mp.fsum(Q[i, j] * u0[i] for i in range(n)) for j in range(n)]
        q1 = [mp.fsum(Q[i, j] * u1[i] for i in range(n)) for j in range(n)]
        w = [mp.sqrt(lam[j]) for j in range(n)]
        out = np.empty((n, len(times)))
        for k, tt in enumerate(times):
            tt = mp.mpf(tt)
            q = [q0[j] * mp.cos(w[j] * tt) + q1[j] / w[j] * mp.sin(w[j] * tt) for j in range(n)]
            for i in range(n):
                out[i, k] = float(mp.fsum(Q[i, j] * q[j] for j in range(n)) / root[i])
        return out


def bench_free(rounds: int):
    n, T, late = 100, 200.0, 2e4
    M, K = chain(n)
    x0 = np.zeros(n)
    x0[-1] = 1.0                         # pull the free end
    v0 = np.zeros(n)
    v0[0] = 0.5
    Minv_K = K / np.diag(M)[:, None]
    model = MDOF.numeric(M, K)
    evaluate = model.free_response(x0, v0)
    scale = np.abs(x0).max() + np.abs(v0).max()

    def integrate(times):
        return solve_ivp(lambda _, y: np.concatenate([y[n:], -Minv_K @ y[:n]]), (0.0, times[-1]),
                         np.concatenate([x0, v0]), method="DOP853", t_eval=times, rtol=1e-10,
                         atol=1e-12 * scale).y[:n]

    for label, times in ((f"10 output times up to T = {late:g}", np.linspace(late / 10, late, 10)),
                         (f"2000 output times up to T = {T:g}", np.linspace(0.0, T, 2000))):
        closed, numeric = median_times([lambda ts=times: evaluate(ts), lambda ts=times: integrate(ts)],
                                       max(3, rounds // 3), numbers=[200, 1])
        want = reference(M, K, x0, v0, times[:: max(1, len(times) // 10)])
        err_ours = np.abs(evaluate(times)[:, :: max(1, len(times) // 10)] - want).max() / scale
        err_ivp = np.abs(integrate(times)[:, :: max(1, len(times) // 10)] - want).max() / scale
        row(f"free response, {n}-DOF chain, {label}: modal evaluator vs solve_ivp DOP853 "
            "(rtol 1e-10)", ms(closed), ms(numeric), numeric / closed,
            "≥ 1e5× faster" if len(times) <= 10 else "", numeric / closed >= 1e5
            if len(times) <= 10 else None)
        row("  the same: max error vs mpmath at 30 digits (relative to the initial values)",
            f"{err_ours:.1e}", f"{err_ivp:.1e}", err_ivp / max(err_ours, 1e-300),
            "equal or better", err_ours <= err_ivp)
        if len(times) <= 10:
            late_numeric = numeric
    times = np.linspace(late / 10, late, 10)
    once, = median_times([lambda: MDOF.numeric(M, K).free_response(x0, v0)(times)],
                         max(3, rounds // 3))
    row("  the 10-time row including the modal analysis (MDOF.numeric, eigh, modal "
        "initial conditions)", ms(once), ms(late_numeric), late_numeric / once, "", None)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer rounds")
    options = parser.parse_args()
    rounds = 5 if options.quick else 15
    warnings.simplefilter("error", RuntimeWarning)       # a warning in a benchmark is a bug

    bench_modes(rounds)
    bench_free(rounds)

    print(f"symvib MDOF benchmark — Python {sys.version.split()[0]}, SciPy {scipy.__version__}, "
          f"NumPy {np.__version__}, {os.cpu_count()} cores; medians of alternating rounds")
    print()
    header = ("measurement", "symvib", "alternative", "ratio", "target")
    widths = [max(len(str(x[i])) for x in ROWS + [header]) for i in range(5)]
    print("| " + " | ".join(h.ljust(wd) for h, wd in zip(header, widths)) + " |")
    print("| " + " | ".join("-" * wd for wd in widths) + " |")
    for line in ROWS:
        print("| " + " | ".join(str(x).ljust(wd) for x, wd in zip(line, widths)) + " |")


if __name__ == "__main__":
    main()
