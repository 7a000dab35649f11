"""Hostile and extreme input, bounded in the calling process (issue 18).

Each input of the issue is a regression case: it once hung for minutes, or
ended in a bare RecursionError, OverflowError or ValueError, because the
bounds held only in the checker's worker. Now it is a ParseError (or one line
on stderr and exit 2 from the command) naming the bound and the value, well
within :data:`SECONDS`.
"""

import re
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from fractions import Fraction

import pytest
import sympy as sp

from symvib import SDOF, coordinate, derive, load_model
from symvib._budget import OutOfTime, budget, limited
from symvib.cli import _number, main
from symvib.errors import ModelError, ModelFileError, ParseError, UnitError
from symvib.modelfile import example_path
from symvib.units import parse_unit
import symvib
from symvib.symbols import omega_n, t, zeta
from symvib.parsing import (
    MODEL_TERMS, Limits, _Builder, estimate_terms, guarded, parse, require_bounded, require_terms,
)
from symvib.srepr import _SreprReader, from_srepr

#: Seconds any refusal may take (it takes milliseconds).
SECONDS = 5.0
a, b, m = sp.symbols("a b m")


def _refused(call, text, match):
    started = time.monotonic()
    with pytest.raises(ParseError, match=match):
        call(text)
    assert time.monotonic() - started < SECONDS


REAL_PART = (r"the absolute value of exp\(c\*\*852\) is refused: its real part would expand "
             r"powers of degree 852 of a symbol not known to be real; at most 100 \(the bound "
             r"on a real part\)")
EXP_OF_1E300 = r"the argument of exp\(1000000000000.*real part of about 1\.0e\+300; at most 10000"


@pytest.mark.parametrize(("text", "match"), [
    # hung for minutes: SymPy evaluated exp(10^7) to decide the sign
    ("Abs(sin(exp(10000000)))",
     r"the argument of exp\(10000000\) has a real part of about 1\.0e\+7; at most 10000 in size"),
    ("Abs(sin(exp(exp(15))))",
     r"the argument of exp\(exp\(15\)\) has a real part of about 3\.3e\+6"),
    (r"\left|\sin{\left(e^{10000000} \right)}\right|", r"real part of about 1\.0e\+7"),
    # bare RecursionError
    ("sign(sin(exp(1e300)))", EXP_OF_1E300),
    ("Abs(sin(exp(1e300)))", EXP_OF_1E300),
    ("log(sin(exp(1e300)))", EXP_OF_1E300),
    ("atan2(sin(exp(1e300)), 1)", EXP_OF_1E300),
    ("acosh(sin(exp(1e300)))", EXP_OF_1E300),
    # bare OverflowError
    ("Abs(sin(exp(exp(exp(10)))))", r"exp\(exp\(10\)\) has a real part of about 2\.2e\+4"),
    # the other bounds of the estimates
    ("exp(700)", r"exp\(700\) is about 1\.0e\+304; numbers from 1e-300 to 1e300 in size \(and 0\)"),
    ("exp(-700)", r"exp\(-700\) is about 9\.9e-305; numbers from 1e-300 to 1e300"),
    ("1/exp(-10000)", r"exp\(-10000\) is about 1\.1e-4343"),
    ("exp(-100000)", r"exp\(-100000\) has a real part of about -1\.0e\+5"),
    ("cosh(20000)", r"cosh\(20000\) has a real part of about 2\.0e\+4"),
    ("sin(100000*sqrt(-1))", r"sin\(100000\*I\) has an imaginary part of about 1\.0e\+5"),
    ("x^(exp(15))", r"the exponent of Pow\(x, exp\(15\)\) is about 3\.3e\+6; at most 1000"),
    ("2^(pi*10^4)", r"the exponent of Pow\(2, 10000\*pi\) is about 3\.1e\+4"),
    ("99999e300", r"the number 99999e300 is above 1e300 in size; numbers from 1e-300 to 1e300"),
    ("0.001e-299", r"the number 0.001e-299 is below 1e-300 in size"),
    ("1e-301", r"decimal exponent beyond ±300"),
    # found by the long fuzz run (1e5 inputs to parse): hung for minutes, as SymPy wrote
    # Abs(exp(z)) as exp(re(z)) and expanded the real part of c**852 binomially
    (r"\left|\left|e^{{c}^{852}}\right|\right|", REAL_PART),
    ("Abs(exp(c**852))", REAL_PART),
    ("Abs(exp(c)*exp(d^101))", r"exp\(d\*\*101\) is refused: .* degree 101 .* at most 100"),
])
def test_hostile_formulas_are_refused_in_the_calling_process(text, match):
    _refused(parse, text, match)


def test_an_absolute_value_of_exp_of_a_power_of_a_real_symbol_or_below_the_bound_is_read():
    c = sp.Symbol("c")
    assert parse("Abs(exp(c**100))") == sp.Abs(sp.exp(c**100))
    assert parse("Abs(exp(-zeta*omega_n*t))") == sp.exp(-zeta * omega_n * t)


def test_from_srepr_refuses_the_absolute_value_of_exp_of_a_high_power():
    _refused(from_srepr, "Abs(exp(Pow(Symbol('c'), Integer(852))))", REAL_PART)


@pytest.mark.parametrize(("text", "expected"), [
    ("exp(-690)", sp.exp(-690)),
    ("sin(1e300)", sp.sin(sp.Integer(10)**300)),
    ("Abs(sin(exp(9)))", sp.Abs(sp.sin(sp.exp(9)))),
    ("exp(690)", sp.exp(690)),
    ("1e300 - 1", sp.Integer(10)**300 - 1),
    ("3*1e-300", sp.Rational(3, 10**300)),
    ("sin(100*sqrt(-1))", sp.I * sp.sinh(100)),
    ("x^(exp(6))", sp.Symbol("x")**sp.exp(6)),
    ("9" * 300, sp.Integer("9" * 300)),
])
def test_numbers_at_the_bounds_are_read(text, expected):
    started = time.monotonic()
    assert parse(text) == expected
    assert time.monotonic() - started < SECONDS


@pytest.mark.parametrize("crash", [RecursionError, OverflowError, MemoryError, ValueError,
                                   ZeroDivisionError, TypeError])
@pytest.mark.parametrize(("reader", "method", "call", "text"), [
    (_Builder, "build_root", parse, "x + 1"),
    (_SreprReader, "build", from_srepr, "Integer(1)"),
])
def test_no_bare_exception_escapes(crash, reader, method, call, text, monkeypatch):
    """A crash inside SymPy on hostile input is a ParseError naming it, never bare."""
    def build(self, node):
        raise crash("deep inside SymPy")
    monkeypatch.setattr(reader, method, build)
    with pytest.raises(ParseError, match=rf"cannot read {re.escape(repr(text))}: it is beyond "
                                         rf"what can be evaluated safely \({crash.__name__}: "
                                         "deep inside SymPy\\)"):
        call(text)


def test_the_bounds_hold_off_the_main_thread():
    """No signal is involved: a worker thread is refused as quickly as the main one."""
    with ThreadPoolExecutor(1) as pool:
        future = pool.submit(lambda: (threading.current_thread() is threading.main_thread(),
                                      pytest.raises(ParseError, parse, "Abs(sin(exp(exp(15))))")))
        on_main, refused = future.result(timeout=SECONDS)
    assert not on_main
    assert refused.match("real part of about 3.3e")


def test_building_is_bounded_in_time():
    with pytest.raises(ParseError, match=r"building the formula took more than -1.0 s of CPU time"):
        parse("a + b", limits=Limits(seconds=-1.0))


def test_a_smaller_function_argument_bound():
    assert parse("exp(-50)") == sp.exp(-50)
    with pytest.raises(ParseError, match=r"exp\(-50\) has a real part of about -5\.0e\+1; "
                                         "at most 10 in size"):
        parse("exp(-50)", limits=Limits(function_argument=10))


# --------------------------------------------------------------------------- LaTeX

@pytest.mark.parametrize(("latex", "text"), [
    (r"a - -\left(b\right)", "a - -(b)"),
    (r"a + -b", "a + -b"),
    (r"a - + - b", "a - + - b"),
    (r"m - -\frac{a}{b}", "m - -(a/b)"),
])
def test_latex_reads_a_double_sign_as_plain_text_does(latex, text):
    assert parse(latex, latex=True) == parse(text) == sp.sympify(text.replace("(b)", "b"))


@pytest.mark.parametrize(("latex", "expected"), [
    (r"\left|\left|a\right| - b\right|", sp.Abs(sp.Abs(a) - b)),
    (r"\left|a - \left|b\right|\right|", sp.Abs(a - sp.Abs(b))),
    (r"\lvert a \rvert + |b|", sp.Abs(a) + sp.Abs(b)),
    (r"|a| |b|", sp.Abs(a) * sp.Abs(b)),
])
def test_latex_nests_sized_absolute_values(latex, expected):
    """``\\left|`` opens and ``\\right|`` closes, as SymPy prints Abs(Abs(a) - b)."""
    assert parse(latex, latex=True) == expected
    assert parse(sp.latex(expected)) == expected


def test_a_coordinate_at_a_fraction_reads_back_from_latex():
    """m(0.5) is m at 1/2; SymPy prints it m{\\left(\\frac{1}{2} \\right)} (found by fuzzing)."""
    value = parse("m (0.5)")
    assert value == sp.Function("m")(sp.Rational(1, 2))
    assert parse(sp.latex(value)) == value == parse("m(1/2)")


def test_what_parse_builds_reads_back_as_text_and_latex():
    """A 51-digit rational once came out of -0.5^163 and was refused on the way back in."""
    value = parse("-0.5^163+(9)")
    assert value == 9 - sp.Rational(1, 2**163)
    assert parse(sp.latex(value)) == parse(str(value)) == value


# --------------------------------------------------------------------------- from_srepr

@pytest.mark.parametrize(("text", "match"), [
    # an unevaluated Pow(2, 10**9) that hung on .doit(), on e + 1 and inside check
    ("Pow(Integer(2), Integer(1000000000), Integer(0))", r"Pow with 3 arguments"),
    ("Pow(Integer(2), Integer(1000000000), false)", r"Pow with 3 arguments"),
    ("sqrt(Integer(2), false)", r"sqrt with 2 arguments"),
    ("Abs(sin(exp(Integer(10000000))))", r"exp\(10000000\) has a real part of about 1\.0e\+7"),
    ("sign(sin(exp(Float('1e300'))))", r"real part of about 1\.0e\+300"),
    ("Heaviside(sin(exp(Integer(100000))))", r"real part of about 1\.0e\+5"),
    ("Pow(Symbol('x'), exp(Integer(15)))",
     r"the exponent of Pow\(x, exp\(15\)\) is about 3\.3e\+6"),
    ("exp(Integer(700))", r"exp\(700\) is about 1\.0e\+304"),
    ("Rational(1, " + str(10**301) + ")", r"the number 1" + "0" * 29 + " is above 1e300"),
    ("Float('0.0001e-300')", r"the number 0.0001e-300 is below 1e-300 in size"),
    ("Pow(Add(Symbol('x'), Symbol('y'), Symbol('z')), Integer(1000))",
     r"expanding the formula would give more than 100000 terms"),
])
def test_hostile_srepr_is_refused_in_the_calling_process(text, match):
    _refused(from_srepr, text, match)


@pytest.mark.parametrize("obj", [
    sp.Integer(10)**300, sp.Rational(1, 10**300), sp.Float("1e300"), sp.Float("-1.5e-300"),
    sp.exp(-690), sp.sin(sp.Integer(10)**300), sp.Abs(sp.sin(sp.exp(9))),
    sp.Pow(sp.Symbol("x"), sp.exp(6)),
])
def test_srepr_at_the_bounds_reads_back(obj):
    assert from_srepr(sp.srepr(obj)) == obj


# --------------------------------------------------------------------------- the command

@pytest.mark.parametrize(("argv", "match"), [
    (["derive", "--v0", "1e99999"], "argument --v0: the number 1e99999 is beyond the bounds"),
    (["derive", "--x0", "1e-9999999"], "argument --x0: the number 1e-9999999 is beyond"),
    (["derive", "--v0", "1e999999999"], "argument --v0: the number 1e999999999 is beyond"),
    (["derive", "--v0", "1e9999999999999999999999"], "the number 1e99999999999999999999"),
    (["plot", "free", "--zeta", "1e9999999"], "argument --zeta: the number 1e9999999 is beyond"),
    (["derive", "--x0", "9" * 301], "has 301 digits; at most 300 are accepted"),
    (["derive", "--x0", "1/" + "1" + "0" * 301], "has 302 digits; at most 300"),
    (["derive", "--x0", "1/" + "1" + "0" * 299 + "1"], "the number 1/1000"),
    (["derive", "--x0", "1/0"], "argument --x0: 1/0 divides by zero"),
    (["derive", "--x0", "0x10"], "expected a number such as 0.01 or 1/2, got '0x10'"),
])
def test_number_options_are_bounded(argv, match, capsys):
    started = time.monotonic()
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert match in err
    assert time.monotonic() - started < SECONDS


@pytest.mark.parametrize(("text", "value"), [
    ("1e300", Fraction(10**300)), ("-1e-300", Fraction(-1, 10**300)), ("0e999999999", 0),
    (" 1/3 ", Fraction(1, 3)), ("0.25", Fraction(1, 4)), ("-2.5e-3", Fraction(-1, 400)),
    ("9" * 300, Fraction(int("9" * 300))),
])
def test_number_options_at_the_bounds(text, value):
    assert _number(text) == value


def test_check_refuses_a_hostile_candidate_before_the_worker(capsys):
    """It was killed after 60 s with no output: the candidate is read in the calling process."""
    started = time.monotonic()
    status = main(["check", "Abs(sin(exp(exp(15))))", "x", "--timeout", "1"])
    err = capsys.readouterr().err
    assert status == 2
    assert err == ("symvib: error: the argument of exp(exp(15)) has a real part of about "
                   "3.3e+6; at most 10000 in size is accepted\n")
    assert time.monotonic() - started < SECONDS


# --------------------------------------------------------------------------- models

TEN = "a+b+c+d+e+f+g+h+i+j"
_HEAD = "[model]\nmass = \"m\"\n[symbols]\nm = \"positive\"\nk = \"positive\"\n" + "".join(
    f'{name} = "positive"\n' for name in "abcdefghij")


def _model_file(tmp_path, forces):
    path = tmp_path / "hostile.toml"
    path.write_text(_HEAD + "".join(f'[[forces]]\nkind = "force"\nexpr = "{expr}"\n'
                                    for expr in forces), "utf-8")
    return path


@pytest.mark.parametrize(("forces", "match"), [
    # derive ran for more than 60 s on each (issue 18)
    ([f"-({TEN})**8*x"], r"\[\[forces\]\] #1 \(force\) expr: the expression would expand to "
                         r"about 24310 terms; at most 100 are accepted"),
    (["-(a+b+c+d+e+f)**9*x"] * 100, r"#1 \(force\) expr: the expression would expand to "
                                    r"about 2002 terms; at most 100"),
])
def test_a_model_file_of_huge_forces_is_refused_when_it_is_read(tmp_path, forces, match):
    path = _model_file(tmp_path, forces)
    started = time.monotonic()
    with pytest.raises(ModelFileError, match=match):
        load_model(path)
    assert time.monotonic() - started < SECONDS


def test_many_forces_each_within_the_bound_are_refused_by_the_derivation(tmp_path):
    """100 forces of 70 terms each: each is read, their sum is refused before it is expanded."""
    model = load_model(_model_file(tmp_path, [f"-(a+b+c+d+{i})**4*x" for i in range(100)]))
    started = time.monotonic()
    with pytest.raises(ModelError, match=r"the equation of motion would expand to about 6966 "
                                         r"terms; at most 100 are accepted"):
        model.derive()
    assert time.monotonic() - started < SECONDS


def test_from_equation_of_a_huge_power_is_refused_before_it_expands():
    x = coordinate("x")
    eq = parse(f"({TEN})**9*x'' + k*x = 0", coordinate="x")
    started = time.monotonic()
    with pytest.raises(ModelError, match=r"the equation of motion would expand to about 48620 "
                                         r"terms; at most 100 are accepted \(the bound on the "
                                         r"size of a model\)"):
        SDOF.from_equation(eq, x)
    assert time.monotonic() - started < SECONDS


def test_derive_refuses_a_huge_model_given_directly():
    x = coordinate("x")
    big = sp.Pow(sp.Add(*sp.symbols("a:j", positive=True)), 5, evaluate=False)
    model = SDOF(sp.Symbol("m", positive=True), 0, big, 0, coordinate=x)
    with pytest.raises(ModelError, match=r"the model's equation of motion would expand to "
                                         r"about 2002 terms"):
        derive(model)


def test_the_size_estimate_is_the_multinomial_count():
    """Terms of (a_1 + ... + a_n)**p: C(n + p - 1, p), checked against sp.expand."""
    symbols = sp.symbols("a:e")
    for n, p in [(2, 3), (3, 4), (5, 3), (4, 1)]:
        power = sp.Pow(sp.Add(*symbols[:n]), p, evaluate=False)
        assert round(estimate_terms(power)) == len(sp.Add.make_args(sp.expand(power)))
    assert estimate_terms((a + b) * (a + m) + m) == 5.0   # an upper bound: a*m is counted twice
    assert estimate_terms(sp.Add(*symbols) ** 2, nodes=3) is None


def test_require_terms_at_the_bound():
    symbols = sp.symbols("a:z")
    require_terms(sp.Add(*symbols[:MODEL_TERMS // 4]) * sp.Add(*symbols[:4]), "it")
    with pytest.raises(ParseError, match=r"the force would expand to about 101 terms"):
        require_terms(sp.Add(*symbols[:1]) + sp.Add(*sp.symbols(f"b:{MODEL_TERMS}")),
                      "the force", error=ParseError)
    with pytest.raises(ModelError, match=r"it has more than 40000 parts"):
        require_terms(sp.Add(*sp.symbols("y:40001")), "it")


def test_a_heavy_step_past_its_budget_is_a_model_error():
    @limited(0.2, "the heavy step")
    def heavy():
        return sp.expand(sp.Add(*sp.symbols("a:l")) ** 12)

    started = time.process_time()
    with pytest.raises(ModelError, match=r"the heavy step took more than 0\.2 s of CPU time, "
                                         r"the bound on it"):
        heavy()
    assert time.process_time() - started < SECONDS


# --------------------------------------------------------------------------- SymPy objects

def _deep(levels):
    value = sp.Symbol("y")
    for _ in range(levels):
        value = sp.sin(value, evaluate=False)
    return value


X = coordinate("x")
BIG = sp.Integer(10)**5000          # str() of it is a ValueError: more than 4300 digits


@pytest.mark.parametrize(("call", "match"), [
    # each was a bare ValueError, RecursionError or a hang (found by probing, issue 18)
    (lambda: SDOF.from_equation(sp.Eq(BIG * X.diff(sp.Symbol("t", real=True), 2) + X, 0), X),
     r"the equation of motion holds a number of 16611 bits; at most 1000 are accepted"),
    (lambda: SDOF.from_equation(sp.Eq(sp.exp(sp.exp(sp.Integer(15)), evaluate=False)
                                      * X.diff(sp.Symbol("t", real=True), 2) + X, 0), X),
     r"the equation of motion: the argument of exp\(exp\(15\)\) has a real part of about 3\.3e\+6"),
    (lambda: derive(SDOF(BIG, 1, 1, 0, coordinate=X)),
     r"the model's mass holds a number of 16611 bits"),
    (lambda: derive(SDOF(m, 0, sp.Pow(2, 10**7, evaluate=False), 0, coordinate=X)),
     r"the model's stiffness: the exponent 10000000 is too large: at most 1000"),
    (lambda: derive(SDOF(m, 0, 1, 0, coordinate=X), x0=BIG),
     r"the initial condition x0 holds a number of 16611 bits"),
    (lambda: derive(SDOF(m, 0, 1, 0, coordinate=X), x0=_deep(700)),
     r"the initial condition x0 is nested more than 100 deep; at most 100 is accepted"),
])
def test_extreme_sympy_objects_are_model_errors(call, match):
    started = time.monotonic()
    with pytest.raises(ModelError, match=match):
        call()
    assert time.monotonic() - started < SECONDS


@pytest.mark.slow
@pytest.mark.parametrize(("call", "match"), [
    (lambda: symvib.check(_deep(700), "x"), r"checking the answer: the input is beyond what can "
                                            r"be evaluated safely \(RecursionError"),
    (lambda: symvib.check("x", _deep(700)), r"\(RecursionError"),
    # the steps are read in the caller; where its recursion limit is raised (IPython), the
    # step reaches the check of the answer, which the worker cannot read
    (lambda: symvib.check_steps(["x", _deep(700)]),
     r"checking the (steps|answer): .*RecursionError"),
    (lambda: symvib.grade({"s": {"q": "x"}}, {"q": BIG}, workers=1),
     r"grading the answers: .*ValueError: Exceeds the limit \(4300 digits\)"),
    (lambda: symvib.grade({"s": {"q": _deep(700)}}, {"q": "x"}, workers=1),
     r"grading the answers: .*RecursionError"),
])
def test_a_crash_in_the_checker_on_extreme_objects_is_a_parse_error(call, match):
    with pytest.raises(ParseError, match=match):
        call()


@pytest.mark.slow
def test_an_object_too_deep_for_the_worker_is_the_same_parse_error():
    """With the caller's recursion limit raised (IPython sets 3000, so in a notebook or after
    a notebook test), the answer pickles but the worker cannot read it back: the same
    ParseError as where the caller fails, not "could not be read by the worker"."""
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(3000)
    try:
        with pytest.raises(ParseError, match=r"checking the answer: the input is beyond what "
                                             r"can be evaluated safely \(RecursionError"):
            symvib.check(_deep(700), "x")
    finally:
        sys.setrecursionlimit(limit)


@pytest.mark.parametrize(("path", "error", "match"), [
    (3, symvib.errors.SymvibTypeError, r"path must be a str or a path-like object, got int 3"),
    ("a\x00b", ModelFileError, r"cannot read the model file 'a\\x00b': embedded null byte"),
])
def test_load_model_refuses_a_file_descriptor_and_a_nul(path, error, match):
    """load_model(3) read file descriptor 3; a NUL was a bare ValueError."""
    with pytest.raises(error, match=match):
        load_model(path)


@pytest.mark.slow
@pytest.mark.parametrize("zeta", ["1e300", "1e-300"])
def test_plot_of_an_extreme_damping_ratio_is_bad_input(zeta, tmp_path, capsys):
    """It was an internal OverflowError (exit 1)."""
    assert main(["plot", "free", "--zeta", zeta, "-o", str(tmp_path / "f.png")]) == 2
    assert capsys.readouterr().err == (
        "symvib: error: plotting the figure: the input is beyond what can be evaluated "
        "safely (OverflowError: int too large to convert to float)\n")


def test_guarded_passes_defects_and_other_value_errors():
    @guarded("working")
    def fail(error):
        raise error

    with pytest.raises(KeyError):
        fail(KeyError("a defect"))
    with pytest.raises(ValueError, match="^plain$"):
        fail(ValueError("plain"))
    with pytest.raises(ModelError, match=r"working: the input is beyond what can be evaluated "
                                         r"safely \(OverflowError: big\)"):
        fail(OverflowError("big"))
    assert require_bounded(3, "it") == 3


def test_an_enclosing_budget_running_out_stays_out_of_time():
    """Inside the checker's worker a stage's budget may end first: compare falls back on
    OutOfTime, so limited must not turn the enclosing budget's expiry into a ModelError."""
    @limited(30, "the inner step")
    def spin():
        while True:
            pass

    with pytest.raises(OutOfTime):
        with budget(0.1):
            spin()


# found by the long fuzz run of load_model: pint's bare AssertionError (no args) on a unit
# that ends in an operator made parse_unit raise a bare IndexError
@pytest.mark.parametrize("unit", ["kg^", "/", "m/s^", "N·", "()", "kg^2^", "."])
def test_a_unit_pint_cannot_read_is_a_unit_error(unit):
    with pytest.raises(UnitError, match=rf"^unknown unit {re.escape(repr(unit))}$"):
        parse_unit(unit)


def test_a_model_file_with_such_a_unit_is_a_model_file_error(tmp_path):
    text = example_path("harmonic").read_text(encoding="utf-8")
    path = tmp_path / "unit.toml"
    path.write_text(re.sub(r'(\nm = \{[^}]*unit = ")[^"]*"', r'\1kg^"', text, count=1),
                    encoding="utf-8")
    with pytest.raises(ModelFileError, match=r"\[symbols\] m unit: unknown unit 'kg\^'$"):
        load_model(path)
