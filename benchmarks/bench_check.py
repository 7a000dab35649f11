"""Benchmark symvib.check on the labelled corpus of tests/test_check_corpus.py (issue 14 item 7).

Run from the repository root:

    python benchmarks/bench_check.py              # every answer of the corpus, once
    python benchmarks/bench_check.py --limit 100  # the first 100 answers
    python benchmarks/bench_check.py --workers 2  # two checks at a time (threads feeding
                                                  # the worker pool), as grade() runs them
    python benchmarks/bench_check.py --textbook   # the 47 textbook answers of tests/test_check.py
    python benchmarks/bench_check.py --cpu        # CPU seconds of the comparison, run in this
                                                  # process (a fair measure on a busy machine)

Prints checks per second (wall time of the whole run over the number of
checks), the median, 90th percentile and maximum of one check's wall time, and
how the verdicts compare with the corpus labels (false accepts, false
rejects, wrong answers whose planted mistake is named). The worker pool is
started before timing (its start-up, about half a second, is paid once per
process, not per check). With ``--cpu`` the comparison runs in this process
under the same CPU budget as in a worker, and each check's CPU time is
timed instead of its wall time: on a machine shared with other work the wall
time measures the load as much as the checker.
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from symvib import check
from symvib.checking import sandbox
from symvib.checking.budget import budget

HERE = Path(__file__).resolve().parent


def _corpus():
    path = HERE.parent / "tests" / "test_check_corpus.py"
    spec = importlib.util.spec_from_file_location("check_corpus", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module              # its dataclasses look themselves up there
    spec.loader.exec_module(module)
    return module


class _InProcess:
    """A stand-in for the worker pool: the job runs here, under its CPU budget."""

    @staticmethod
    def run(function, *args, timeout: float):
        with budget(timeout):
            return function(*args)


def _textbook():
    """The 47 textbook answers of tests/test_check.py, labelled like the corpus's."""
    sys.path.insert(0, str(HERE.parent / "tests"))
    from test_check import ANSWERS

    @dataclass(frozen=True)
    class Answer:
        candidate: object
        reference: object
        options: dict
        right: bool
        tag: str | None
        case: str | None = None
        timeout: float | None = None         # the default limit, as bench_evaluators uses

    answers = [Answer(c, r, {k: v for k, v in o.items() if k != "case"}, right, tag,
                      o.get("case")) for _, c, r, o, right, tag in ANSWERS]
    return answers, lambda answer: answer.right


def _timed(answer, pool=None):
    clock = time.process_time if pool is not None else time.perf_counter
    start = clock()
    verdict = check(answer.candidate, answer.reference, case=answer.case,
                    timeout=getattr(answer, "timeout", 30), pool=pool, **answer.options)
    return clock() - start, verdict


def _percentile(values, fraction):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=None, help="check only the first N answers")
    parser.add_argument("--workers", type=int, default=1, help="checks at a time")
    parser.add_argument("--textbook", action="store_true",
                        help="the 47 textbook answers of tests/test_check.py instead")
    parser.add_argument("--cpu", action="store_true",
                        help="run the comparison in this process and time its CPU seconds")
    args = parser.parse_args(argv)
    if args.textbook:
        answers, oracle = _textbook()
    else:
        corpus = _corpus()
        answers, oracle = corpus.CORPUS, corpus.oracle
    answers = answers[:args.limit] if args.limit else answers
    pool = _InProcess() if args.cpu else None
    if pool is None:
        sandbox.start()
    check("x", "x", pool=pool)                           # a worker (or this process) is warm
    start = time.perf_counter()
    if pool is not None:
        results = [_timed(answer, pool) for answer in answers]
    else:
        with ThreadPoolExecutor(max(1, args.workers)) as threads:
            results = list(threads.map(_timed, answers))
    wall = time.perf_counter() - start
    times = [seconds for seconds, _ in results]
    truth = [oracle(answer) for answer in answers]
    false_accepts = sum(v.equivalent and not right for (_, v), right in zip(results, truth))
    false_rejects = sum(not v.equivalent and right for (_, v), right in zip(results, truth))
    wrong = [(a, v) for a, (_, v), right in zip(answers, results, truth) if not right]
    named = sum(v.diagnosis == a.tag for a, v in wrong)
    print(f"{len(answers)} checks in {wall:.1f} s "
          + ("in this process" if pool is not None else f"with {args.workers} at a time")
          + f": {len(answers) / wall:.2f} checks per second")
    print(f"one check ({'CPU' if pool is not None else 'wall'} time): median "
          f"{statistics.median(times):.3f} s, 90th percentile "
          f"{_percentile(times, 0.9):.3f} s, maximum {max(times):.3f} s")
    print(f"verdicts: {false_accepts} false accepts, {false_rejects} false rejects of "
          f"{sum(truth)} right answers; planted mistake named for {named} of {len(wrong)} "
          f"wrong answers ({100 * named / max(1, len(wrong)):.1f} %)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
