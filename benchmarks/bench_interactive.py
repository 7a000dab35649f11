"""Benchmark a slider move of symvib.interactive's figures (issue 16: under 50 ms, 2000 points).

Run from the repository root:

    python benchmarks/bench_interactive.py            # 40 moves of each slider
    python benchmarks/bench_interactive.py --quick    # 10 moves

A move is what the slider's callback runs: evaluate the curves on 2000 points
with symvib's evaluators, redraw them over the stored axes (blitting), and
encode the JPEG that the Image widget sends. It is timed whole, and in its
parts, with the median and the slowest of the moves reported (these machines
are shared and noisy: the median is the number to read; the CPU time of the
move is what it costs a core of its own). A whole matplotlib redraw of the same
figure is timed beside it, for comparison.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np  # noqa: E402

from symvib import interactive  # noqa: E402

#: The issue's budget for one slider move, seconds.
BUDGET = 0.050

FIGURES = [
    ("free response", interactive.free_response, "zeta", (0.0, 3.0)),
    ("free response", interactive.free_response, "v0", (-2.0, 2.0)),
    ("magnification + phase", interactive.magnification, "zeta", (0.01, 2.0)),
    ("magnification + phase", interactive.magnification, "r", (0.0, 3.0)),
    ("unbalance", interactive.unbalance, "zeta", (0.01, 2.0)),
    ("transmissibility", interactive.transmissibility, "zeta", (0.01, 2.0)),
]


def _ms(seconds: list[float]) -> str:
    return f"{1e3 * statistics.median(seconds):7.1f} {1e3 * max(seconds):7.1f}"


def bench(moves: int) -> list[tuple]:
    rows = []
    for label, make, control, (low, high) in FIGURES:
        figure = make()
        values = np.linspace(low, high, moves)
        whole, cpu, draw, full = [], [], [], []
        figure.redraw(**{control: float(values[0])})          # warm: evaluators built
        for value in values:                                   # the slider's callback
            start, start_cpu = time.perf_counter(), time.process_time()
            figure.redraw(**{control: float(value)})
            whole.append(time.perf_counter() - start)
            cpu.append(time.process_time() - start_cpu)
        for value in values:                                   # without the JPEG
            start = time.perf_counter()
            figure.update(**{control: float(value)})
            draw.append(time.perf_counter() - start)
        for value in values:                                   # a whole matplotlib redraw
            figure._background = None
            start = time.perf_counter()
            figure.redraw(**{control: float(value)})
            full.append(time.perf_counter() - start)
        rows.append((label, control, whole, cpu, draw, full))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10 moves per slider")
    moves = 10 if parser.parse_args().quick else 40
    print(f"{interactive.POINTS} points per curve, {moves} moves per slider; "
          "milliseconds, median and slowest\n")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores\n")
    print("| figure | slider | move, wall | move, CPU | curves only, no JPEG | "
          "whole redraw + JPEG |")
    print("| --- | --- | --- | --- | --- | --- |")
    worst = worst_cpu = 0.0
    for label, control, whole, cpu, draw, full in bench(moves):
        worst = max(worst, statistics.median(whole))
        worst_cpu = max(worst_cpu, statistics.median(cpu))
        print(f"| {label} | {control} | {_ms(whole)} | {_ms(cpu)} | {_ms(draw)} | {_ms(full)} |")
    for what, seconds in (("wall clock", worst), ("CPU time", worst_cpu)):
        verdict = "within" if seconds < BUDGET else "OVER"
        print(f"slowest median move, {what}: {1e3 * seconds:.1f} ms, {verdict} the "
              f"{1e3 * BUDGET:.0f} ms budget")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
