"""Fuzzing every entry point a user types into, beyond the readers (issue 18).

:mod:`test_fuzz` fuzzes :func:`~symvib.parse` and :func:`~symvib.from_srepr`;
this file feeds the same grammar-based text and LaTeX and byte noise to
:func:`~symvib.check`, :func:`~symvib.check_steps` and :func:`~symvib.grade`,
mutated TOML model files (the shipped examples with values, keys or bytes
changed) to :func:`~symvib.load_model` and then :func:`~symvib.derive`, random
equations of motion (as text and as SymPy objects with large unevaluated powers
of sums) to :meth:`~symvib.SDOF.from_equation`, and random argument lists to
the command, in process (:func:`symvib.cli.main`). Each call must return (for
the command: exit 0 or 2 with one line on stderr) or raise a
:class:`~symvib.errors.SymvibError`, within its time bound, with the process's
peak memory less than :data:`MEMORY` above what it was when the file was
imported.

The normal run draws a few inputs per entry point (the checker and the command
start worker processes, so each input costs a fraction of a second); set
``SYMVIB_FUZZ_EXAMPLES`` for the long run, marked ``fuzz`` and ``slow``.
"""

import contextlib
import io
import os
import re
import resource
import tempfile
import time
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from test_fuzz import LATEX, LONG_EXAMPLES, NOISE, TEXT, WALL_TIME, Progress, mutated

import symvib
from symvib import SDOF, check, check_steps, derive, grade, load_model
from symvib._budget import UNTRUSTED_SECONDS
from symvib.cli import main
from symvib.errors import SymvibError
from symvib.modelfile import examples

#: Bytes the process's peak memory may grow by while fuzzing (the issue's bound).
MEMORY = 2**30
#: CPU seconds of one call in process: the readers' own bound (3 s) and the size bounds
#: answer in well under a second; the margin is for a slow machine. CPU time, not wall
#: time, because on a shared machine the wall clock runs five times ahead of it.
CPU_TIME = WALL_TIME
#: CPU seconds of one derivation: its budget (symvib.derivation.DERIVE_SECONDS) and a margin.
DERIVE_TIME = 1.5 * symvib.derivation.DERIVE_SECONDS
#: CPU seconds of a model file's derivation: its budget (UNTRUSTED_SECONDS, the file being
#: input from outside the program) and the steps around it (the body, the decimals).
FILE_DERIVE_TIME = 3 * UNTRUSTED_SECONDS
#: Seconds of one check, whose work is done in the worker: the timeout given to it, the
#: worker's start and a loaded machine.
CHECK_TIMEOUT = 2.0
CHECK_WALL = 60.0

_START = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


#: No shrinking: one input costs up to seconds, and shrinking a slow one took hypothesis
#: over five minutes; the failing input is reported as drawn.
_PHASES = (Phase.explicit, Phase.reuse, Phase.generate)


def _few(examples):
    return settings(max_examples=examples, deadline=None, derandomize=True, database=None,
                    phases=_PHASES, suppress_health_check=list(HealthCheck))


LONG = settings(max_examples=max(LONG_EXAMPLES, 1), deadline=None, database=None,
                phases=_PHASES, suppress_health_check=list(HealthCheck))
long_run = [pytest.mark.fuzz, pytest.mark.slow,
            pytest.mark.skipif(LONG_EXAMPLES <= 0, reason="set SYMVIB_FUZZ_EXAMPLES=100000")]


def _bounded(seconds, call, *args, clock=time.process_time, **kwargs):
    """Run ``call``: it returns or raises a SymvibError within ``seconds`` of ``clock`` (CPU
    time of this process; the wall clock for work done in the checker's worker), with the
    peak memory within MEMORY of the start."""
    started = clock()
    try:
        result = call(*args, **kwargs)
    except SymvibError:
        result = None
    elapsed = clock() - started
    assert elapsed < seconds, f"{getattr(call, '__name__', call)}{args!r:.200} took {elapsed:.1f} s"
    grown = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 - _START
    assert grown < MEMORY, f"the peak memory grew by {grown / 2**20:.0f} MiB"
    return result


FORMULAS = st.one_of(TEXT, LATEX, mutated(TEXT), mutated(LATEX), NOISE)
REFERENCES = st.sampled_from([
    "A*cos(omega_n*t) + B*sin(omega_n*t)", "sqrt(k/m)", "m*x'' + c*x' + k*x = 0",
    r"\frac{c}{2 \sqrt{k m}}", "F_0/k",
])


# --------------------------------------------------------------------------- the checker

def _check(candidate, reference):
    return check(candidate, reference, timeout=CHECK_TIMEOUT)


def _check_steps(steps):
    return check_steps(steps, timeout=CHECK_TIMEOUT)


def _grade(answers, reference):
    submissions = {f"s{i}": {"q": answer} for i, answer in enumerate(answers)}
    return grade(submissions, {"q": reference}, workers=1, timeout=CHECK_TIMEOUT)


def _fuzz_check(pair):
    _bounded(CHECK_WALL, _check, *pair, clock=time.monotonic)


def _fuzz_check_steps(steps):
    _bounded(CHECK_WALL, _check_steps, steps, clock=time.monotonic)


def _fuzz_grade(pair):
    _bounded(2 * CHECK_WALL, _grade, *pair, clock=time.monotonic)


CHECK_INPUTS = st.tuples(FORMULAS, REFERENCES | FORMULAS)
STEPS_INPUTS = st.lists(FORMULAS | REFERENCES, min_size=1, max_size=3)
GRADE_INPUTS = st.tuples(st.lists(FORMULAS, min_size=1, max_size=3), REFERENCES | FORMULAS)


@pytest.mark.slow
@_few(12)
@given(CHECK_INPUTS)
def test_check_returns_or_raises_a_symvib_error_quickly(pair):
    _fuzz_check(pair)


@pytest.mark.slow
@_few(8)
@given(STEPS_INPUTS)
def test_check_steps_returns_or_raises_a_symvib_error_quickly(steps):
    _fuzz_check_steps(steps)


@pytest.mark.slow
@_few(4)
@given(GRADE_INPUTS)
def test_grade_returns_or_raises_a_symvib_error_quickly(pair):
    _fuzz_grade(pair)


# --------------------------------------------------------------------------- model files

EXAMPLE_TEXTS = [path.read_text("utf-8") for path in examples().values()]
VALUE = re.compile(r'"[^"\n]*"|\b\d+(?:\.\d+)?\b|\btrue\b|\bfalse\b')
KEY = re.compile(r"^\s*([A-Za-z_]+)\s*=", re.M)
TOML_PIECES = ['"', "[", "]", "[[forces]]\n", "=", "\n", "{", "}", ",", "#", "'''",
               'kind = "force"\n', 'expr = "x^9"\n', "1e309", "nan", "inf", "-0", "\\u0000",
               "[symbols]\n", "a = [[[[[[[[[[1]]]]]]]]]]\n"]
HUGE_VALUES = ["(a+b+c+d+e+f+g+h+i+j)^8*x", "(m+k+c)^99", "exp(exp(15))", "9" * 400,
               "1e-301", "x^x^x^x", "x''*x", "sin(x)^1000", "1/0", "Abs(sin(exp(10000000)))"]


@st.composite
def model_files(draw):
    """A shipped example with some values, keys or bytes changed."""
    text = draw(st.sampled_from(EXAMPLE_TEXTS))
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["value", "key", "bytes", "cut", "repeat"]))
        if kind == "value" and (values := list(VALUE.finditer(text))):
            where = draw(st.sampled_from(values))
            new = draw(FORMULAS | st.sampled_from(HUGE_VALUES) | st.integers().map(str))
            new = '"' + new.replace("\\", "\\\\").replace('"', "'").replace("\n", " ") + '"' \
                if draw(st.booleans()) else new
            text = text[:where.start()] + new + text[where.end():]
        elif kind == "key" and (keys := list(KEY.finditer(text))):
            where = draw(st.sampled_from(keys))
            new = draw(st.sampled_from(["kind", "expr", "mass", "inertia", "stiffness",
                                        "coordinate", "x0", "v0", "assume", "__class__",
                                        "linearize_about"]) | st.text(max_size=8))
            text = text[:where.start(1)] + new + text[where.end(1):]
        elif kind == "bytes":
            at = draw(st.integers(0, len(text)))
            text = text[:at] + draw(st.sampled_from(TOML_PIECES) | NOISE) + text[at:]
        elif kind == "cut":
            at = draw(st.integers(0, len(text)))
            text = text[:at] + text[at + draw(st.integers(1, 40)):]
        elif kind == "repeat":
            forces = text.find("[[forces]]")
            if forces >= 0:
                text += "\n" + text[forces:] * draw(st.integers(1, 30))
    return text


_FILES = tempfile.TemporaryDirectory(prefix="symvib-fuzz-")


def _load(text):
    path = Path(_FILES.name) / "model.toml"
    path.write_bytes(text.encode("utf-8", "surrogatepass"))
    return _bounded(CPU_TIME, load_model, path)


def _load_and_derive(text):
    model = _load(text)
    if model is not None:
        _bounded(FILE_DERIVE_TIME, model.derive)


@_few(20)
@given(model_files())
def test_load_model_returns_or_raises_a_symvib_error_quickly(text):
    _load(text)


@pytest.mark.slow
@_few(6)
@given(model_files())
def test_derive_of_a_mutated_model_file_returns_or_raises_a_symvib_error_quickly(text):
    _load_and_derive(text)


def test_the_mutated_model_files_are_not_all_refused():
    """The mutations leave a share of the files readable (guards the test above)."""
    loaded = []

    @_few(100)
    @given(model_files())
    def draw(text):
        loaded.append(_load(text) is not None)

    draw()                                   # 100 draws: 20 were too few to tell (3 of 20 read)
    assert sum(loaded) >= len(loaded) // 10, f"{sum(loaded)} of {len(loaded)} files were read"


# --------------------------------------------------------------------------- equations

x = symvib.coordinate("x")
_t = symvib.t
_SYMBOLS = sp.symbols("a b c d e f g h i j", positive=True)
_TERMS = [x.diff(_t, 2), x.diff(_t), x, x**2, sp.sin(x), x * x.diff(_t), sp.cos(_t), 1,
          x.diff(_t, 3), sp.Function("x")(_t - 1)]


@st.composite
def sympy_equations(draw):
    """sum of coefficient * (x'', x', x, a nonlinear term or a forcing) = 0, with coefficients
    that are symbols, numbers at the bounds and unevaluated powers of sums."""
    coefficient = st.one_of(
        st.sampled_from(_SYMBOLS),
        st.sampled_from([sp.Integer(10)**300, sp.Rational(1, 10**300), sp.Integer(0), -1,
                         sp.exp(sp.Integer(600)), sp.Float("1e-300"), _t, sp.pi]),
        st.tuples(st.integers(2, 10), st.integers(1, 12)).map(
            lambda p: sp.Pow(sp.Add(*_SYMBOLS[:p[0]]), p[1], evaluate=False)),
    )
    terms = draw(st.lists(st.tuples(coefficient, st.sampled_from(_TERMS)), min_size=1,
                          max_size=6))
    return sp.Eq(sp.Add(*(c * term for c, term in terms)), 0)


TEXT_EQUATIONS = st.tuples(
    st.lists(st.tuples(TEXT | st.sampled_from(HUGE_VALUES), st.sampled_from(
        ["x''", "x'", "x", "x^2", "sin(x)", "", "x'''"])), min_size=1, max_size=5),
    TEXT,
).map(lambda p: " + ".join(f"({c})*{term}" if term else f"({c})" for c, term in p[0])
      + f" = {p[1]}")


def _from_equation(equation):
    return SDOF.from_equation(equation, x)


def _fuzz_from_equation(equation):
    _bounded(CPU_TIME, _from_equation, equation)


def _read_and_identify(text):
    equation = _bounded(CPU_TIME, symvib.parse, text, coordinate="x")
    if isinstance(equation, (sp.Equality, sp.Expr)):
        _bounded(CPU_TIME, _from_equation, equation)


@_few(15)
@given(sympy_equations())
def test_from_equation_returns_or_raises_a_symvib_error_quickly(equation):
    _fuzz_from_equation(equation)


@_few(15)
@given(TEXT_EQUATIONS | FORMULAS)
def test_from_equation_of_text_returns_or_raises_a_symvib_error_quickly(text):
    _read_and_identify(text)


def _derive(equation):
    model = _bounded(CPU_TIME, _from_equation, equation)
    if model is not None:
        _bounded(DERIVE_TIME, derive, model)


@pytest.mark.slow
@_few(10)
@given(sympy_equations())
def test_derive_returns_or_raises_a_symvib_error_quickly(equation):
    _derive(equation)


# --------------------------------------------------------------------------- the command

NUMBER_TEXT = st.one_of(
    st.sampled_from(["1e300", "1e301", "1e-300", "1e-301", "1e99999", "1e-9999999", "0", "-0",
                     "nan", "inf", "-inf", "1/0", "0x10", "1_000", "9" * 301, "1/3", " 2 ",
                     "", "--", "1e", "١٢", "0.1e-299"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers().map(str),
    NOISE,
)
MODEL_NAMES = st.sampled_from([*examples(), "nope", "", "../../etc/passwd", "damped.toml"])


@st.composite
def argvs(draw):
    """An argument list of one of the commands, with fuzzed numbers and formulas."""
    command = draw(st.sampled_from(["derive", "check", "plot", "models", "bogus"]))
    argv = [command]
    if command == "derive":
        argv += draw(st.lists(MODEL_NAMES, max_size=1))
        for option in ("--x0", "--v0"):
            if draw(st.booleans()):
                argv += [option, draw(NUMBER_TEXT)]
        argv += draw(st.sampled_from([[], ["--format", "json"], ["--format", "latex"],
                                      ["--format", "nope"], ["--fragment"]]))
    elif command == "check":
        argv += [draw(FORMULAS | REFERENCES), draw(REFERENCES | FORMULAS)]
        argv += ["--timeout", draw(st.sampled_from([str(CHECK_TIMEOUT), "nan", "-1", "0",
                                                    "1e309", "inf"]))]
        if draw(st.booleans()):
            argv += ["--x0", draw(NUMBER_TEXT | FORMULAS)]
    elif command == "plot":
        argv += [draw(st.sampled_from(["free", "nope", "forced"])), "-o",
                 str(Path(_FILES.name) / "plot.png")]
        for _ in range(draw(st.integers(0, 2))):
            argv += ["--zeta", draw(NUMBER_TEXT)]
    return [arg.replace("\x00", "") for arg in argv]


def _command(argv):
    """Run the command in process: exit 0, 2 (bad input, one line on stderr) or, for
    ``check``, 1 (not equivalent); never the "internal error" of a defect."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(argv)
        except SystemExit as exit_:        # argparse refuses an option
            status = exit_.code
    message = err.getvalue()
    allowed = (0, 1, 2, None) if argv[0] == "check" else (0, 2, None)
    assert status in allowed, f"{argv!r:.200}: exit {status}: {message[:300]}"
    assert "internal error" not in message, f"{argv!r:.200}: {message[:300]}"
    if status == 2:
        assert message.count("\n") == 1 or message.startswith("usage:"), message[:500]
    assert "Traceback" not in message
    return status


def _fuzz_command(argv):
    _bounded(CHECK_WALL + 5 * DERIVE_TIME, _command, argv, clock=time.monotonic)


@pytest.mark.slow
@_few(15)
@given(argvs())
def test_the_command_exits_quickly_without_a_defect(argv):
    _fuzz_command(argv)


# --------------------------------------------------------------------------- long run

_LONG = {
    "check": (CHECK_INPUTS, _fuzz_check),
    "check_steps": (STEPS_INPUTS, _fuzz_check_steps),
    "grade": (GRADE_INPUTS, _fuzz_grade),
    "load_model": (model_files(), _load),
    "derive_model_file": (model_files(), _load_and_derive),
    "from_equation": (sympy_equations(), _fuzz_from_equation),
    "from_equation_text": (TEXT_EQUATIONS | FORMULAS, _read_and_identify),
    "derive": (sympy_equations(), _derive),
    "command": (argvs(), _fuzz_command),
}


#: The entry points answering in milliseconds; the others take up to seconds an input.
_CHEAP = {"load_model", "from_equation", "from_equation_text"}


@pytest.mark.parametrize("entry", list(_LONG))
@pytest.mark.parametrize("marks", [pytest.param(None, marks=long_run, id="long")])
def test_long_fuzz_of_the_entry_points(entry, marks):
    """SYMVIB_FUZZ_EXAMPLES inputs to one entry point (``-k`` picks it)."""
    strategy, call = _LONG[entry]
    progress = Progress(entry, every=1000 if entry in _CHEAP else 20)

    @LONG
    @given(strategy)
    def run(value):
        progress.tick()
        with progress.failure(value):
            call(value)

    try:
        run()
    finally:
        progress.write("(end)")
