"""Benchmark symvib.check on the labelled corpus of tests/test_check_corpus.py (issue 14 item 7).

Run from the repository root:

    python benchmarks/bench_check.py              # every answer of the corpus, once
    python benchmarks/bench_check.py --limit 100  # the first 100 answers
    python benchmarks/bench_check.py --workers 2  # two checks at a time (threads feeding
                                                  # the worker pool), as grade() runs them

Prints checks per second (wall time of the whole run over the number of
checks), the median, 90th percentile and maximum of one check's wall time, and
how the verdicts compare with the corpus labels (false accepts, false
rejects, wrong answers whose planted mistake is named). The worker pool is
started before timing (its start-up, about half a second, is paid once per
process, not per check).
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from symvib import check
from symvib.checking import sandbox

HERE = Path(__file__).resolve().parent


def _corpus():
    path = HERE.parent / "tests" / "test_check_corpus.py"
    spec = importlib.util.spec_from_file_location("check_corpus", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module              # its dataclasses look themselves up there
    spec.loader.exec_module(module)
    return module


def _timed(answer):
    start = time.perf_counter()
    verdict = check(answer.candidate, answer.reference, case=answer.case, timeout=30,
                    **answer.options)
    return time.perf_counter() - start, verdict


def _percentile(values, fraction):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=None, help="check only the first N answers")
    parser.add_argument("--workers", type=int, default=1, help="checks at a time")
    args = parser.parse_args(argv)
    corpus = _corpus()
    answers = corpus.CORPUS[:args.limit] if args.limit else corpus.CORPUS
    sandbox.start()
    check("x", "x")                                      # a worker is warm
    start = time.perf_counter()
    with ThreadPoolExecutor(max(1, args.workers)) as pool:
        results = list(pool.map(_timed, answers))
    wall = time.perf_counter() - start
    times = [seconds for seconds, _ in results]
    truth = [corpus.oracle(answer) for answer in answers]
    false_accepts = sum(v.equivalent and not right for (_, v), right in zip(results, truth))
    false_rejects = sum(not v.equivalent and right for (_, v), right in zip(results, truth))
    wrong = [(a, v) for a, (_, v), right in zip(answers, results, truth) if not right]
    named = sum(v.diagnosis == a.tag for a, v in wrong)
    print(f"{len(answers)} checks in {wall:.1f} s with {args.workers} at a time: "
          f"{len(answers) / wall:.2f} checks per second")
    print(f"one check: median {statistics.median(times):.3f} s, 90th percentile "
          f"{_percentile(times, 0.9):.3f} s, maximum {max(times):.3f} s")
    print(f"verdicts: {false_accepts} false accepts, {false_rejects} false rejects of "
          f"{sum(truth)} right answers; planted mistake named for {named} of {len(wrong)} "
          f"wrong answers ({100 * named / max(1, len(wrong)):.1f} %)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
