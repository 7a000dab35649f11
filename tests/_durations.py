"""Write ``tests/durations.txt`` from the JUnit XML of a whole-suite run.

The ``slow`` marker (tests/conftest.py) reads the file: a test function one of
whose cases took more than :data:`conftest.SLOW_SECONDS` is slow, and the
longest are started first under xdist. Regenerate it after changing what a
test costs, on a quiet machine::

    python -m pytest -p no:cacheprovider -n 2 --junitxml=/tmp/suite.xml
    python tests/_durations.py /tmp/suite.xml

Each line is ``longest-case-seconds total-seconds file::function``, longest
total first.
"""

from __future__ import annotations

import collections
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

TARGET = Path(__file__).with_name("durations.txt")


def measured(junit: str) -> dict[str, list[float]]:
    """The times of every case of every test function, ``{"file.py::name": [s, ...]}``."""
    cases = collections.defaultdict(list)
    for case in ET.parse(junit).getroot().iter("testcase"):
        where = case.get("classname", "")
        if not where.startswith("tests."):
            continue                     # doctests of the package: each one is quick
        module = where.split(".")[1]
        name = re.sub(r"\[.*", "", case.get("name", ""))
        cases[f"{module}.py::{name}"].append(float(case.get("time", 0)))
    return cases


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__)
        return 2
    cases = measured(argv[0])
    rows = sorted(cases.items(), key=lambda item: -sum(item[1]))
    lines = [f"{max(times):8.3f} {sum(times):8.3f} {key}" for key, times in rows]
    TARGET.write_text("# written by tests/_durations.py from a whole-suite run: "
                      "longest case, total (s), test\n" + "\n".join(lines) + "\n",
                      encoding="utf-8")
    print(f"{len(lines)} test functions, {sum(map(sum, cases.values())):.0f} s in all")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
