"""Fuzzing :func:`symvib.parse` and :func:`symvib.from_srepr` (issue 18).

Three kinds of input, each drawn by hypothesis: formulas of a small grammar of
the notation symvib reads (numbers, the names of a vibration problem, x and
x', sin/cos/exp/sqrt/Abs/atan2, + - * / ^ and brackets), in plain text and in
LaTeX, mutated by a few characters; arbitrary text; and ``srepr`` strings of
random expressions, mutated. Every call either returns or raises a
:class:`~symvib.errors.SymvibError`, within :data:`WALL_TIME` seconds in the
calling process. The oracle test renders a parsed formula with ``sp.latex`` and
reads it back: the two readings must be equal exactly.

The normal run draws :data:`EXAMPLES` inputs per test; set
``SYMVIB_FUZZ_EXAMPLES`` (e.g. to 100000) for the long run, which is marked
``fuzz`` and ``slow``.
"""

import contextlib
import os
import time

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, reject, settings
from hypothesis import strategies as st

from symvib.errors import ParseError, SymvibError
from symvib.parsing import parse
from symvib.srepr import from_srepr

#: Inputs per test in the normal suite.
EXAMPLES = 200
#: Inputs per test of the long run, when ``SYMVIB_FUZZ_EXAMPLES`` asks for one.
LONG_EXAMPLES = int(os.environ.get("SYMVIB_FUZZ_EXAMPLES", "0"))
#: Seconds one call may take in the calling process: the readers stop after 3 s of their own
#: work; the margin is for a loaded test machine (two test processes on two cores), where a
#: 5 s bound once failed in a fresh clone and could not be reproduced alone. A hang still fails.
WALL_TIME = 15.0

SHORT = settings(max_examples=EXAMPLES, deadline=None, derandomize=True,
                 suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
LONG = settings(max_examples=max(LONG_EXAMPLES, 1), deadline=None, database=None,
                suppress_health_check=list(HealthCheck))
long_run = [pytest.mark.fuzz, pytest.mark.slow,
            pytest.mark.skipif(LONG_EXAMPLES <= 0, reason="set SYMVIB_FUZZ_EXAMPLES=100000")]
#: A file the long run appends its progress to (inputs so far, CPU and wall seconds), when
#: ``SYMVIB_FUZZ_PROGRESS`` names one: what has run is known even if the run is stopped.
PROGRESS = os.environ.get("SYMVIB_FUZZ_PROGRESS")


class Progress:
    """Count the inputs of a long run; every ``every`` of them, and at the end, append a line
    to :data:`PROGRESS`."""

    def __init__(self, name: str, every: int = 1000) -> None:
        self.name, self.every, self.count = name, every, 0
        self.cpu, self.wall = time.process_time(), time.monotonic()

    def tick(self) -> None:
        self.count += 1
        if self.count % self.every == 0:
            self.write()

    @contextlib.contextmanager
    def failure(self, value):
        """Log an input that fails, with what it raised, before hypothesis sees it."""
        try:
            yield
        except Exception as error:
            self.write(f"FAILURE on {value!r:.400}: {type(error).__name__}: {error!s:.400}")
            raise
        except KeyboardInterrupt:           # the time cap: what was running then
            self.write(f"INTERRUPTED during {value!r:.2000}")
            raise

    def write(self, note: str = "") -> None:
        if not PROGRESS:
            return
        cpu, wall = time.process_time() - self.cpu, time.monotonic() - self.wall
        with open(PROGRESS, "a", encoding="utf-8") as log:
            log.write(f"{self.name}: {self.count} inputs, {cpu:.0f} s CPU, {wall:.0f} s wall, "
                      f"{self.count / max(cpu, 1e-9):.1f} inputs/s of CPU {note}\n")

# --------------------------------------------------------------------------- grammar

NAMES = ["m", "k", "c", "omega_n", "zeta", "x", "x'", "t", "F_0"]
LATEX_NAMES = ["m", "k", "c", r"\omega_n", r"\zeta", "x", r"\dot{x}", r"\ddot x", "t", "F_{0}"]
NUMBERS = st.one_of(
    st.integers(0, 10**6).map(str),
    st.sampled_from(["0.5", "2.25", "1e-3", "3e8", "1e300", "1e-300", "9" * 50, "10000000",
                     "1e301", "1e-301"]),
)
FUNCTIONS = ["sin", "cos", "exp", "sqrt", "Abs"]
OPERATORS = ["+", "-", "*", "/", "^", " ", "**"]


def _text(children):
    return st.one_of(
        st.tuples(children, st.sampled_from(OPERATORS), children).map(
            lambda p: f"{p[0]}{p[1]}{p[2]}"),
        children.map(lambda a: f"({a})"),
        children.map(lambda a: f"-{a}"),
        st.tuples(st.sampled_from(FUNCTIONS), children).map(lambda p: f"{p[0]}({p[1]})"),
        st.tuples(children, children).map(lambda p: f"atan2({p[0]}, {p[1]})"),
    )


def _latex(children):
    return st.one_of(
        st.tuples(children, st.sampled_from(["+", "-", r"\cdot", " ", "-", "+ -"]),
                  children).map(lambda p: f"{p[0]} {p[1]} {p[2]}"),
        st.tuples(children, children).map(lambda p: rf"\frac{{{p[0]}}}{{{p[1]}}}"),
        st.tuples(children, children).map(lambda p: f"{{{p[0]}}}^{{{p[1]}}}"),
        children.map(lambda a: rf"\left({a}\right)"),
        children.map(lambda a: rf"\sqrt{{{a}}}"),
        children.map(lambda a: rf"\left|{a}\right|"),
        children.map(lambda a: f"e^{{{a}}}"),
        st.tuples(st.sampled_from([r"\sin", r"\cos", r"\exp"]), children).map(
            lambda p: rf"{p[0]}{{\left({p[1]}\right)}}"),
        st.tuples(children, children).map(
            lambda p: rf"\operatorname{{atan_{{2}}}}{{\left({p[0]},{p[1]}\right)}}"),
    )


LATEX_NUMBERS = st.one_of(
    st.integers(0, 10**6).map(str),
    st.sampled_from(["0.5", "2.25", r"10^{-3}", r"3 \cdot 10^{8}", r"10^{300}", "9" * 50]),
)
TEXT = st.recursive(st.one_of(NUMBERS, st.sampled_from(NAMES)), _text, max_leaves=25)
LATEX = st.recursive(st.one_of(LATEX_NUMBERS, st.sampled_from(LATEX_NAMES)), _latex,
                     max_leaves=25)
NOISE = st.text(st.characters(codec="utf-8"), max_size=80) | st.binary(max_size=80).map(
    lambda b: b.decode("latin-1"))
PUNCTUATION = "()[]{}^_*/+-=,.'|\\$ 0123456789eExit"


@st.composite
def mutated(draw, source):
    """A grammar formula with a few characters inserted, deleted or replaced."""
    text = draw(source)
    for _ in range(draw(st.integers(0, 3))):
        at = draw(st.integers(0, len(text)))
        char = draw(st.sampled_from(PUNCTUATION) | st.characters(codec="utf-8"))
        text = draw(st.sampled_from([text[:at] + char + text[at:],
                                     text[:at] + text[at + 1:],
                                     text[:at] + char + text[at + 1:]]))
    return text


def _bounded(call, *args, **kwargs):
    """Run ``call``; it returns or raises a SymvibError, within WALL_TIME seconds."""
    started = time.monotonic()
    try:
        result = call(*args, **kwargs)
    except SymvibError:
        result = None
    elapsed = time.monotonic() - started
    assert elapsed < WALL_TIME, f"{call.__name__}({args[0]!r}) took {elapsed:.1f} s"
    return result


# --------------------------------------------------------------------------- parse

PARSE_INPUTS = st.one_of(TEXT, LATEX, mutated(TEXT), mutated(LATEX), NOISE)


@SHORT
@given(PARSE_INPUTS)
def test_parse_returns_or_raises_a_symvib_error_quickly(text):
    _bounded(parse, text)


@pytest.mark.parametrize("reader", ["text", "latex"])
def test_the_grammar_yields_formulas_parse_reads(reader):
    """The fuzz grammar is not all noise: most of its formulas are read (guards the tests)."""
    source = TEXT if reader == "text" else LATEX
    read = []

    @settings(max_examples=100, deadline=None, derandomize=True, database=None)
    @given(source)
    def draw(text):
        read.append(_bounded(parse, text) is not None)

    draw()
    assert sum(read) >= len(read) // 3


# --------------------------------------------------------------------------- from_srepr

m, k, c, omega_n = sp.symbols("m k c omega_n", positive=True)
xt = sp.Function("x")(sp.Symbol("t"))
ATOMS = [m, k, c, omega_n, xt, xt.diff(sp.Symbol("t")), sp.pi, sp.E, sp.I, sp.Rational(3, 7),
         sp.Integer(10)**6, sp.Float("2.5e-7")]


def _expressions(atoms):
    def grow(children):
        return st.one_of(
            st.tuples(children, children).map(lambda p: p[0] + p[1]),
            st.tuples(children, children).map(lambda p: p[0] * p[1]),
            st.tuples(children, st.integers(-4, 4)).map(
                lambda p: p[0] ** p[1] if p[0] != 0 or p[1] >= 0 else p[0]),
            st.tuples(st.sampled_from([sp.sin, sp.cos, sp.exp, sp.sqrt, sp.Abs, sp.sign]),
                      children).map(lambda p: p[0](p[1])),
            st.tuples(children, children).map(lambda p: sp.atan2(p[0], p[1])),
        )
    return st.recursive(st.sampled_from(atoms), grow, max_leaves=12)


#: Expressions within the bounds, and ones with numbers at and past them.
EXPRESSIONS = _expressions(ATOMS)
EXTREME = _expressions(ATOMS + [sp.Integer(10)**300, sp.Rational(1, 10**300),
                                sp.exp(sp.Integer(9000)), sp.Float("1e-300")])
SREPR_PIECES = ["Pow(", "Integer(10000000)", "Integer(0)", "exp(", "Abs(", "sin(", ")", ",",
                "Symbol('x')", "Float('1e300')", "'", "(", "__class__", ".", "Rational(1, ",
                "false", "Function('f')(", "-", "10**9"]


@st.composite
def mutated_srepr(draw):
    """The srepr text of a random expression, with a few pieces spliced in or cut out."""
    try:
        text = sp.srepr(draw(EXTREME))
    except ValueError:      # SymPy's own printer refuses integers of more than 4300 digits:
        reject()            # no srepr text to mutate (a limit of the generator, not of symvib)
    for _ in range(draw(st.integers(0, 4))):
        at = draw(st.integers(0, len(text)))
        piece = draw(st.sampled_from(SREPR_PIECES) | st.characters(codec="utf-8"))
        cut = draw(st.integers(0, 12))
        text = text[:at] + piece + text[at + cut * draw(st.booleans()):]
    return text


@SHORT
@given(mutated_srepr())
def test_from_srepr_returns_or_raises_a_symvib_error_quickly(text):
    _bounded(from_srepr, text)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(EXPRESSIONS)
def test_from_srepr_reads_back_random_expressions(expr):
    assert _bounded(from_srepr, sp.srepr(expr)) == expr


# --------------------------------------------------------------------------- oracle

ORACLE_NUMBERS = st.one_of(st.integers(0, 1000).map(str), st.sampled_from(["0.5", "2.25"]))
ORACLE_PARTS = st.recursive(st.one_of(ORACLE_NUMBERS, st.sampled_from(NAMES)), _text,
                            max_leaves=8)
#: Two to five formulas of the grammar joined by operators, so that most are not tiny.
ORACLE = st.tuples(ORACLE_PARTS, st.lists(st.tuples(st.sampled_from(OPERATORS), ORACLE_PARTS),
                                          min_size=1, max_size=4)).map(
    lambda p: p[0] + "".join(f"{op}({part})" for op, part in p[1]))


@settings(max_examples=EXAMPLES, deadline=None, derandomize=True)
@given(ORACLE)
def test_text_and_latex_readings_agree(text):
    """parse(text) rendered by sp.latex and read back is the same SymPy object."""
    try:
        expr = parse(text)
    except ParseError:
        return
    if expr.has(sp.E):      # SymPy prints Euler's number alone as e, which symvib reads as
        return              # a symbol (the eccentricity); exp(x) prints as e^{x} and reads back
    if expr.has(sp.Subs):   # x'(0) prints as \left. ... \right|_{\substack{ t=0 }}, an
        return              # evaluation bar the LaTeX reader does not read yet
    rendered = sp.latex(expr)
    assert parse(rendered, latex=True) == expr, rendered


# --------------------------------------------------------------------------- long run

@pytest.mark.parametrize("source", ["parse", "srepr"])
@pytest.mark.parametrize("marks", [pytest.param(None, marks=long_run, id="long")])
def test_long_fuzz(source, marks):
    """The long run: SYMVIB_FUZZ_EXAMPLES inputs of each kind (at least 1e5 in CI's nightly)."""
    strategy = PARSE_INPUTS if source == "parse" else mutated_srepr()
    call = parse if source == "parse" else from_srepr

    progress = Progress(source)

    @LONG
    @given(strategy)
    def run(text):
        progress.tick()
        with progress.failure(text):
            _bounded(call, text)

    try:
        run()
    finally:
        progress.write("(end)")
