"""symvib.parse: plain text and LaTeX to SymPy, without eval, within bounds."""

import ast
import time

import pytest
import sympy as sp

import _shipped

from symvib import ParseError, SymvibError, coordinate, models, omega, omega_d, omega_n, t, zeta
from symvib.errors import SymvibTypeError
from symvib.latex import relation_latex
from symvib.parsing import Limits, _check_tree, parse

a, b, c, d, e, f, g, k, m, y = sp.symbols("a b c d e f g k m y")
xs, X, M, phi, v = sp.symbols("x X M phi v")
F_0, c_c, x_0, v_0, t_0 = sp.symbols("F_0 c_c x_0 v_0 t_0")
x = coordinate("x")
xd, xdd = x.diff(t), x.diff(t, 2)


def unevaluated(relation, lhs, rhs):
    return relation(lhs, rhs, evaluate=False)


# --------------------------------------------------------------------------- plain text

PLAIN = [
    ("2x", 2 * xs),
    ("2 m", 2 * m),
    ("k x", k * xs),
    ("mg", sp.Symbol("mg")),                 # a run of letters is one name
    ("2(x + 1)", 2 * xs + 2),
    ("(a + b)(c + d)", (a + b) * (c + d)),
    ("sin(x) cos(x)", sp.sin(xs) * sp.cos(xs)),
    ("m(g + a)", m * (g + a)),
    ("pi(2) + i(3)", 2 * sp.pi + 3 * sp.I),
    ("x^2", xs**2),
    ("x**-1", 1 / xs),
    ("2^-1", sp.Rational(1, 2)),
    ("a/b/c", a / (b * c)),
    ("a - b - c", a - b - c),
    ("-x^2", -xs**2),
    ("0.1", sp.Rational(1, 10)),
    ("1.5e-3", sp.Rational(3, 2000)),
    ("2e3", sp.Integer(2000)),
    (".5 x", xs / 2),
    ("pi", sp.pi),
    ("exp(1)", sp.E),
    ("e^2", e**2),                           # e is a symbol; Euler's number only via exp()
    ("i", sp.I),
    ("sqrt(k/m)", sp.sqrt(k / m)),
    ("atan2(y, x)", sp.atan2(y, xs)),
    ("arctan(x) + atan(x)", 2 * sp.atan(xs)),
    ("ln(x) - log(x, 10)", sp.log(xs) - sp.log(xs, 10)),
    ("Abs(x) + abs(y)", sp.Abs(xs) + sp.Abs(y)),
    ("sign(x) + sgn(y)", sp.sign(xs) + sp.sign(y)),
    ("root(x, 3)", sp.root(xs, 3)),
    ("sinh(x) + cosh(x) + tanh(x) + asin(x) + acos(x)",
     sp.sinh(xs) + sp.cosh(xs) + sp.tanh(xs) + sp.asin(xs) + sp.acos(xs)),
    ("a = b", unevaluated(sp.Eq, a, b)),
    ("a == b", unevaluated(sp.Eq, a, b)),
    ("1 = 1", unevaluated(sp.Eq, sp.Integer(1), sp.Integer(1))),   # kept as typed, not True
    ("Eq(a, b)", unevaluated(sp.Eq, a, b)),
    ("zeta < 1", unevaluated(sp.Lt, zeta, sp.Integer(1))),
    ("zeta <= 1", unevaluated(sp.Le, zeta, sp.Integer(1))),
    ("zeta >= 1", unevaluated(sp.Ge, zeta, sp.Integer(1))),
    ("zeta > 1", unevaluated(sp.Gt, zeta, sp.Integer(1))),
    ("a != b", unevaluated(sp.Ne, a, b)),
    ("a = 1, b = 2", sp.Tuple(sp.Eq(a, 1), sp.Eq(b, 2))),
    ("\u03b6 + \u03c9_n + \u03c9t", zeta + omega_n + omega * t),          # ζ + ω_n + ωt
    ("2\u00b7x \u2212 3 + x\u00b2", 2 * xs - 3 + xs**2),                  # 2·x − 3 + x²
]


@pytest.mark.parametrize(("text", "expected"), PLAIN)
def test_plain_text(text, expected):
    assert parse(text) == expected


def test_floats_become_exact_rationals():
    assert parse("0.1*m + 2.50*k") == m / 10 + 5 * k / 2
    assert not parse("0.1*m + 1e-3*k").atoms(sp.Float)


ENGINEERING_NAMES = ["e", "E", "I", "S", "N", "Q", "O", "beta", "gamma", "lambda", "zeta",
                     "omega_n", "F_0", "c_c", "x_st", "Delta", "delta_st", "Omega", "mu"]


@pytest.mark.parametrize("name", ENGINEERING_NAMES)
def test_engineering_names_are_symbols(name):
    """Names are symbols as engineers use them; E, I, S, N, Q, O are not SymPy's."""
    value = parse(name)
    assert isinstance(value, sp.Symbol) and value.name == name


LATEX_NAMES = [(r"e", "e"), (r"E", "E"), (r"I", "I"), (r"S", "S"), (r"N", "N"), (r"Q", "Q"),
               (r"O", "O"), (r"\beta", "beta"), (r"\gamma", "gamma"), (r"\lambda", "lambda"),
               (r"\zeta", "zeta"), (r"\omega_n", "omega_n"), (r"\omega_{n}", "omega_n"),
               (r"F_0", "F_0"), (r"F_{0}", "F_0"), (r"c_c", "c_c"), (r"\Delta", "Delta"),
               (r"\Delta_{st}", "Delta_st"), (r"\varphi", "phi"), (r"\mathrm{F}_{net}", "F_net"),
               (r"\dot{x}_{0}", "xdot_0"), (r"\hat{x}", "xhat")]


@pytest.mark.parametrize(("text", "name"), LATEX_NAMES)
def test_latex_names_are_symbols(text, name):
    value = parse(text, latex=True)
    assert isinstance(value, sp.Symbol) and value.name == name


def test_shared_symbols_keep_their_assumptions():
    """t, zeta, omega_n, omega_d and omega are symvib.symbols' (time real, ζ nonnegative)."""
    assert parse("t + zeta + omega_n + omega_d + omega") == t + zeta + omega_n + omega_d + omega
    assert parse("t").is_real and parse("omega_n").is_positive


# --------------------------------------------------------------------------- coordinates

COORDINATES = [
    ("m*x'' + c*x' + k*x = 0", sp.Eq(m * xdd + c * xd + k * x, 0)),     # Eq. 16
    ("m x'' + c x' + k x = 0", sp.Eq(m * xdd + c * xd + k * x, 0)),
    ("x'' + omega_n^2 x = 0", sp.Eq(xdd + omega_n**2 * x, 0)),          # Eq. 8
    ("x(t)", x),
    ("diff(x, t)", xd),
    ("diff(x, t, 2)", xdd),
    ("diff(x(t), t, t)", xdd),
    ("Derivative(x(t), t)", xd),
    ("Derivative(x(t), (t, 2))", xdd),
    ("xdot + xddot + x", xd + xdd + x),
    ("x'(0) = v_0", sp.Eq(xd.subs(t, 0), v_0)),
    ("x(0) = x_0", sp.Eq(sp.Function("x")(0), x_0)),
    ("x'(t_0)", xd.subs(t, t_0)),
    ("diff(x)", xd),
    ("x 2", 2 * sp.Symbol("x")),
]


@pytest.mark.parametrize(("text", "expected"), COORDINATES)
def test_coordinates_are_inferred_from_primes_calls_and_derivatives(text, expected):
    assert parse(text) == expected


@pytest.mark.parametrize(("text", "expected"), [
    ("x", x), ("xdot", xd), ("xddot", xdd), ("x(0)", sp.Function("x")(0)),
    ("xddot*(M - m)", xdd * (M - m)), ("diff(x, t)", xd),
    ("diff(x + e*sin(omega*t), t, 2)", xdd - e * omega**2 * sp.sin(omega * t)),   # Eq. 37
])
def test_explicit_coordinate(text, expected):
    assert parse(text, coordinate="x") == expected
    assert parse(text, coordinate=x) == expected


def test_several_coordinates():
    yc = coordinate("y")
    assert parse("x' - y'", coordinate=["x", yc]) == xd - yc.diff(t)


# --------------------------------------------------------------------------- LaTeX

LATEX = [
    (r"m\ddot{x} + c\dot{x} + kx = 0", sp.Eq(m * xdd + c * xd + k * x, 0)),   # Eq. 16
    (r"\omega_n = \sqrt{k/m}", sp.Eq(omega_n, sp.sqrt(k / m))),                # Eq. 7
    (r"\omega_n = \sqrt{\frac{k}{m}}", sp.Eq(omega_n, sp.sqrt(k / m))),
    (r"\frac{1}{2} m v^{2}", m * v**2 / 2),
    (r"\frac12", sp.Rational(1, 2)),
    (r"x^23", 3 * xs**2),                    # TeX: the superscript is one token
    (r"\sqrt[3]{x}", sp.root(xs, 3)),
    (r"e^{x}", sp.exp(xs)),                  # a power of e is the exponential ...
    (r"\mathrm{e}^{x} + \exp(y)", sp.exp(xs) + sp.exp(y)),
    (r"e m \omega^{2}", e * m * omega**2),   # ... a bare e the eccentricity (Eq. 37)
    (r"2\pi f t", 2 * sp.pi * f * t),
    (r"\frac{i \sqrt{k}}{\sqrt{m}}", sp.I * sp.sqrt(k) / sp.sqrt(m)),
    (r"\mathrm{i}", sp.I),
    (r"\sin x + y", sp.sin(xs) + y),
    (r"2\sin x\cos x", 2 * sp.sin(xs) * sp.cos(xs)),
    (r"\sin \omega t", sp.sin(omega * t)),
    (r"\sin^{2} x + \cos^2 x", sp.sin(xs)**2 + sp.cos(xs)**2),
    (r"\sin^{-1} x + \tan^{-1}(x)", sp.asin(xs) + sp.atan(xs)),
    (r"\log_{10} x + \ln x", sp.log(xs, 10) + sp.log(xs)),
    (r"\left|x - y\right| + \lvert a \rvert", sp.Abs(xs - y) + sp.Abs(a)),
    (r"\operatorname{atan}_{2}{\left(a,b \right)}", sp.atan2(a, b)),       # SymPy 1.14's print
    (r"\operatorname{atan_{2}}{\left(a,b \right)}", sp.atan2(a, b)),
    (r"\operatorname{sign}{\left(a \right)}", sp.sign(a)),
    (r"\frac{d}{dt} x", xd),
    (r"\frac{d^{2}}{d t^{2}} x{\left(t \right)}", xdd),
    (r"\frac{dx}{dt}", xd),
    (r"\frac{\mathrm{d}^2 x}{\mathrm{d} t^2}", xdd),
    (r"\frac{d}{2}", d / 2),                 # not a derivative
    (r"x'' + \omega_n^2 x = 0", sp.Eq(xdd + omega_n**2 * x, 0)),
    (r"x^{\prime}", xd),
    (r"a \cdot b \times c \div d", a * b * c / d),
    (r"\zeta \geq 1", unevaluated(sp.Ge, zeta, sp.Integer(1))),
    (r"\zeta \le 1", unevaluated(sp.Le, zeta, sp.Integer(1))),
    (r"a \neq b", unevaluated(sp.Ne, a, b)),
    (r"$x^2$", xs**2),
    (r"\[ x^{2}, \]", xs**2),
    (r"\left( a, b \right)", sp.Tuple(a, b)),
    (r"0.1x", xs / 10),
    (r"\alpha sin(x)", sp.Symbol("alpha") * sp.sin(xs)),   # function names without backslash
    (r"\ddot{x} \left(M - m\right)", xdd * (M - m)),       # a product, not x'' at M - m
    (r"x(t) = x_{0} \cos{\left(\omega_{d} t \right)}", sp.Eq(x, x_0 * sp.cos(omega_d * t))),
    (r"\frac{d}{dt}\left(x + e \sin{\left(\omega t \right)}\right)",
     xs.diff(t) + e * omega * sp.cos(omega * t)),
    (r"\left. x^{2} \right.", xs**2),
    (r"\{ a + b \} c", (a + b) * c),
    (r"2pi", 2 * sp.pi),
    (r"a &= b~c", sp.Eq(a, b * c)),
    (r"a <= b", unevaluated(sp.Le, a, b)),
    (r"a \cdot -b", -a * b),
    (r"\sin x \mathrm{abc}", sp.sin(xs * sp.Symbol("abc"))),
    (r"\frac ab", a / b),
    (r"x{(t) + 1}", xs * (t + 1)),
    (r"\dot x", xd),
    (r"x^'", xd),
]


@pytest.mark.parametrize(("text", "expected"), LATEX)
def test_latex(text, expected):
    assert parse(text, latex=True) == expected


def test_latex_detection_and_override():
    assert parse("kx", latex=True) == k * xs
    assert parse("kx") == sp.Symbol("kx")
    assert parse("x_0", latex=True) == parse("x_{0}") == x_0


# --------------------------------------------------------------------------- round trips

@pytest.fixture(scope="module")
def derivation_steps():
    return [(name, step, derivation.model.x) for name in models.MODELS   # one coordinate only
            for derivation in [_shipped.derivation(name)] if hasattr(derivation.model, "x")
            for step in derivation]


def test_every_derivation_step_parses_back_from_its_latex(derivation_steps):
    """The LaTeX of each relation symvib derives reads back to the same relation."""
    assert len(derivation_steps) > 40
    for name, step, coordinate in derivation_steps:
        relation = step.relation
        latex = relation_latex(relation)
        parsed = parse(latex, symbols=relation.free_symbols, coordinate=coordinate)
        assert parsed == relation, (name, step.title, latex)


Xp, kp, mp, cp, F0p = sp.symbols("X k m c F_0", positive=True)
SEED_RELATIONS = [
    sp.Eq(mp * xdd + cp * xd + kp * x, 0),                                       # Eq. 16
    sp.Eq(omega_n, sp.sqrt(kp / mp)),                                            # Eq. 7
    sp.Eq(x, Xp * sp.exp(-zeta * omega_n * t) * sp.sin(omega_d * t + phi)),      # Eq. 26
    sp.Eq(x, Xp * sp.exp(-zeta * omega_n * t) * sp.sin(sp.sqrt(1 - zeta**2) * omega_n * t + phi)),
    sp.Eq(sp.Symbol("c_c", positive=True), 2 * sp.sqrt(kp * mp)),               # Eq. 22
    sp.Eq(Xp, F0p / sp.sqrt((kp - mp * omega**2)**2 + (cp * omega)**2)),         # Eq. 31
    sp.Eq(sp.Symbol("phi"), sp.atan2(cp * omega, kp - mp * omega**2)),           # Eq. 32
    sp.Eq(x, (sp.Symbol("A") + sp.Symbol("B") * t) * sp.exp(-omega_n * t)),     # Eq. 28
    sp.Eq(mp * xdd + cp * xd + kp * x, F0p * sp.sin(omega * t)),                 # Eq. 29
]


@pytest.mark.parametrize("relation", SEED_RELATIONS)
def test_seed_relations_round_trip(relation):
    latex = relation_latex(relation)
    assert parse(latex, symbols=relation.free_symbols, coordinate=x) == relation


pos_a, pos_b = sp.symbols("a b", positive=True)
SYMPY_LATEX = [sp.Abs(pos_a - pos_b), sp.asin(pos_a), sp.acos(pos_a), sp.atan(pos_a),
               sp.log(pos_a, 10), 1 / sp.sqrt(pos_a), pos_a**sp.Rational(3, 2), sp.root(pos_a, 3),
               sp.exp(-pos_a), (pos_a + 1)**2, sp.sinh(pos_a) / sp.tanh(pos_b), pos_a / 10,
               sp.pi * pos_a / 2, 1 / (pos_a + pos_b)**3, sp.cot(pos_a) + sp.sec(pos_a),
               sp.acot(pos_a), 2 * pos_a * sp.cos(pos_a)**2, sp.exp(pos_a) * sp.sin(pos_b),
               sp.sqrt(pos_a) * pos_b, sp.I * pos_a, x.diff(t) + x]


@pytest.mark.parametrize("expr", SYMPY_LATEX)
def test_sympy_latex_round_trip(expr):
    assert parse(sp.latex(expr), symbols=expr.free_symbols, coordinate=x) == expr


# --------------------------------------------------------------------------- options

def test_names_take_the_reference_symbols_and_their_assumptions():
    """x against sqrt(x**2): right for positive x, Abs(x) for real x (issue 6)."""
    xp, xr = sp.Symbol("x", positive=True), sp.Symbol("x", real=True)
    assert parse("sqrt(x^2)", symbols={"x": xp}) == xp
    assert parse("sqrt(x^2)", symbols=[xr]) == sp.Abs(xr)
    assert parse("m*g/k", symbols={mp, kp}) == mp * g / kp


def test_symbols_options():
    assert parse("wn*t", symbols={"wn": omega_n}) == omega_n * t                 # an alias
    yc = coordinate("y")
    assert parse("y'", symbols={"y": yc}) == yc.diff(t)                          # a coordinate
    assert parse("y'", symbols=[yc]) == yc.diff(t)
    tau = sp.Symbol("t")                                                         # another time
    assert parse("x'", symbols={"t": tau}, coordinate="x") == sp.Function("x")(tau).diff(tau)
    shown = sp.Symbol("x\u0307")                                                 # untypeable
    assert parse("x", symbols=[shown, mp]) == xs


def test_imaginary_unit_option():
    j = sp.Symbol("j")
    assert parse("i") == sp.I
    assert parse("i", imaginary_unit=None) == sp.Symbol("i")
    assert parse("i + j", imaginary_unit="j") == sp.Symbol("i") + sp.I
    assert parse(r"\mathrm{i} + j", imaginary_unit=None) == sp.I + j


def test_limits_option():
    with pytest.raises(ParseError, match="exponent 3 is too large"):
        parse("x**3", limits=Limits(exponent=2))
    assert parse("x**3", limits=Limits()) == xs**3


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"text": 5}, "text must be a string, got int 5"),
    ({"text": "x", "limits": 5}, "limits must be a symvib.parsing.Limits"),
    ({"text": "x", "imaginary_unit": "1j"}, "imaginary_unit must be a name"),
    ({"text": "x", "symbols": "m c k"}, "symbols must be a mapping"),
    ({"text": "x", "symbols": 5}, "symbols must be a mapping"),
    ({"text": "x", "symbols": {"2x": xs}}, "'2x' is not a name"),
    ({"text": "x", "symbols": {"x": 5}}, r"symbols\['x'\] must be a SymPy Symbol"),
    ({"text": "x", "symbols": [5]}, "symbols must hold SymPy symbols"),
    ({"text": "x", "coordinate": 5}, "coordinate must be a name, a coordinate"),
    ({"text": "x", "coordinate": ["2x"]}, "coordinate must be a name like 'x'"),
])
def test_bad_option_types(kwargs, match):
    with pytest.raises(SymvibTypeError, match=match):
        parse(**kwargs)


def test_parse_error_is_a_symvib_error_and_a_value_error():
    assert issubclass(ParseError, SymvibError) and issubclass(ParseError, ValueError)


# --------------------------------------------------------------------------- hostile text

PAYLOADS = [
    ("__import__('os').system('touch {marker}')", "'__import__' is not allowed"),
    ("__import__(os).system(touch)", "'__import__' is not allowed"),
    ("().__class__.__bases__[0].__subclasses__()", "'__class__' is not allowed"),
    ("x.real", "attribute access"),
    ("sin(x).func(x)", "attribute access"),
    ("x[0]", "subscripts"),
    ("f[0](x)", "only named functions"),
    ("lambda x: x", "lambda"),
    ("[x for x in y]", "comprehensions"),
    ("(x for x in y)", "comprehensions"),
    ("f'{x}'", "cannot read the LaTeX"),            # braces: read as LaTeX, and refused
    ('f"{__import__(1)}"', "string literals"),
    ("open('{marker}', 'w')", "string literals"),
    ("sin(*x)", "starred arguments"),
    ("sin(x=1)", "keyword arguments"),
    ("(y := 5)", "assignment expressions"),
    ("x if y else z", "conditional expressions"),
    ("a and b", "logical operators"),
    ("not a", "logical operators"),
    ("eval(x)", r"eval\(\) is not a known function"),
    ("exec(x)", r"exec\(\) is not a known function"),
    ("getattr(x, y)", r"getattr\(\) is not a known function"),
    ("factorial(10**6)", r"factorial\(\) is not a known function"),
    ("Piecewise(x)", r"Piecewise\(\) is not a known function"),
    ("Symbol(x)", r"Symbol\(\) is not a known function"),
    ("x % 2", "remainder"),
    ("x // 2", "floor division"),
    ("a @ b", "matrix product"),
    ("~a", "bitwise"),
    ("a | b", "bitwise"),
    ("a & b", "bitwise"),
    ("a << 2", "shift"),
    ("a >> 2", "shift"),
    ("a in b", "membership"),
    ("a not in b", "membership"),
    ("a is b", "identity"),
    ("a is not b", "identity"),
    ("[1, 2]", "lists"),
    ("x[1:2]", "slices"),
    ("True", "True is not a number"),
    ("None", "None is not a number"),
    ("await x", "await"),
    ("(yield x)", "yield"),
    ("x; y", "';' is not allowed"),
    ("x # comment", "comments"),
    ("x!", "factorials"),
    ("`x`", "backticks"),
    ("x ? y", r"'\?' is not allowed"),
    ("a -> b", "'->' is not allowed"),
    ("x \u20ac 2", "unexpected character"),
    ("a < b < c", "chained relations"),
    ("(a = b) + 1", "a relation cannot be part of an expression"),
    ("(a, b) + 1", r"a tuple \(a, b\) cannot be part of an expression"),
    ("x +", "cannot read 'x \\+' as a formula: invalid syntax"),
    (r"\input{/etc/passwd}", r"unknown LaTeX command \\input"),
    (r"\def\x{1}", r"unknown LaTeX command \\def"),
    (r"\mathrm{__import__}", "'__import__' is not allowed"),
    (r"\operatorname{eval}(x)", r"eval\(\) is not a known function"),
]


@pytest.mark.parametrize(("payload", "match"), PAYLOADS)
def test_hostile_text_is_refused_and_runs_nothing(payload, match, tmp_path):
    marker = tmp_path / "pwned"
    with pytest.raises(ParseError, match=match):
        parse(payload.replace("{marker}", str(marker)))
    assert not marker.exists()


@pytest.mark.parametrize(("payload", "match"), [
    ("{1, 2}", "sets"),
    ("f'{x}'", "string literals"),
    ("{1: 2}", "dicts"),
    (r"\alpha", "backslashes are not allowed in plain text"),
    ("$x$", r"'\$' is not allowed in plain text"),
])
def test_plain_text_refusals_when_latex_is_off(payload, match):
    with pytest.raises(ParseError, match=match):
        parse(payload, latex=False)


HOSTILE_SIZES = [
    ("9**9**9", "exponent 387420489 is too large"),
    ("9^9^9", "exponent 387420489 is too large"),
    (r"9^{9^{9}}", "exponent 387420489 is too large"),
    ("((9**9)**9999)**9999", "exponent 9999 is too large"),
    ("x**(10**9)", "exponent 1000000000 is too large"),
    (r"x^{10^{9}}", "exponent 1000000000 is too large"),
    ("1e999999999", "decimal exponent beyond"),
    ("9" * 400, "has 400 digits"),
    ("(2**100)**100", "more than 1000 bits"),
    (" * ".join(["9" * 50] * 7), "number of more than 1000 bits came out"),
    ("+".join(["x"] * 100_000), "199999 characters long"),
    ("+".join(["x"] * 700), "more than 1200 tokens"),
    ("\\," + "+".join(["a"] * 700), "more than 1200 tokens"),
    ("(" * 500 + "x" + ")" * 500, "brackets are nested more than 40 deep"),
    ("{" * 500 + "x" + "}" * 500, "brackets are nested more than 40 deep"),
    ("{" * 40 + "x" + "}" * 40, "the formula is nested more than 40 deep"),
    (r"\sin" * 900 + " x", "the formula is nested more than 40 deep"),
    ("-" * 1100 + "x", "nested more than 100 deep"),
    ("x" + "**x" * 590, "nested more than 100 deep"),
    ("x" * 3999, "longer than 40 characters"),
    (r"\mathrm{" + "a" * 50 + "}", "longer than 40 characters"),
    ("(a+b+c+d+e+f)**100", "more than 100000 terms"),
    ("*".join(f"(a{i}+b{i})" for i in range(20)), "more than 100000 terms"),
    ("x**600 * x**600", "has an exponent beyond 1000"),
    ("diff(" + "*".join(f"a{i}" for i in range(50)) + "*t, t, 3)", "differentiating"),
    ("x'''''", "order 5 is beyond"),
    ("diff(x, t, t, t, t, t)", "order 5 is beyond"),
    ("1/0", "division by zero"),
    ("log(0)", "undefined or infinite"),
]


@pytest.mark.parametrize(("text", "match"), HOSTILE_SIZES)
def test_hostile_sizes_are_refused_quickly(text, match):
    start = time.thread_time()          # CPU time: a loaded machine does not fail it
    with pytest.raises(ParseError, match=match):
        parse(text)
    assert time.thread_time() - start < 1.0


@pytest.mark.parametrize("text", [
    "x" * 5000, "(" * 500 + "x" + ")" * 500, "9" * 400, "1e999999999", "+".join(["x"] * 700),
    "{" * 500 + "x" + "}" * 500, r"\frac{" * 45 + "x", "x" * 3999, "\\alpha" * 1300,
])
def test_size_bounds_are_checked_before_any_parsing(text, monkeypatch):
    """Bounds on length, tokens, nesting and literals refuse the text before it is parsed."""
    def forbidden(*args, **kwargs):
        raise AssertionError("the text was parsed")
    monkeypatch.setattr(ast, "parse", forbidden)
    monkeypatch.setattr("symvib.parsing._LatexParser.parse", forbidden)
    with pytest.raises(ParseError):
        parse(text)


# --------------------------------------------------------------------------- messages

LATEX_REFUSALS = [
    (r"\int x dx", "integrals are not supported"),
    (r"\sum_{i=1}^n i", r"sums \(\\sum\) are not supported"),
    (r"\prod_{i=1}^n i", "products"),
    (r"\lim_{x \to 0} x", "limits"),
    (r"x = \infty", "infinity"),
    (r"\binom{n}{k}", "binomial"),
    (r"\partial x", "partial derivatives"),
    (r"\begin{cases} x \end{cases}", "environments"),
    (r"\max(a, b)", r"\\max is not supported"),
    (r"x = a \pm b", r"\\pm gives two values"),
    (r"x \approx y", r"\\approx is not a relation"),
    (r"\det A", "determinants"),
    (r"a \\ b", "line breaks"),
    (r"50\%", "unexpected LaTeX"),
    (r"\alpha ? 1", "unexpected character '\\?'"),
    (r"\alpha!", "factorials"),
    (r"\alpha^2^3", "double superscript"),
    (r"\alpha^-1", "in braces"),
    (r"\alpha = b = c", "chained relations"),
    (r"x_{+}", "a subscript may hold only letters and digits"),
    (r"x_{}", "empty subscript"),
    (r"\dot{+}", "expected a letter or a Greek letter"),
    (r"\alpha + )", "unexpected operator"),
    (r"\alpha + 'x", "a prime ' must follow a name"),
    (r"\alpha + _1", "a subscript must follow a name"),
    (r"\alpha +", "expected a number, a name or a bracket, found the end"),
    (r"\alpha )", "unexpected token"),
    (r"\frac{a", "expected '}'"),
    (r'\text{x} + "os"', "string literals"),
    (r"\foo", r"unknown LaTeX command \\foo"),
]


@pytest.mark.parametrize(("text", "match"), LATEX_REFUSALS)
def test_latex_refusals_name_the_problem(text, match):
    with pytest.raises(ParseError, match=match):
        parse(text)


BUILD_REFUSALS = [
    ("sin", "sin is a function: write sin"),
    ("sin x", "sin is a function"),
    ("t'", "t is not a coordinate, so t' has no meaning; pass coordinate='t'"),
    ("Eq(a)", "Eq takes 2 arguments"),
    ("atan2(x)", "atan2 takes 2 arguments, got 1"),
    ("sin(x, y)", "sin takes 1 argument, got 2"),
    ("root(x, 0)", "root index must be a nonzero integer"),
    ("root(x, y)", "root index must be a nonzero integer"),
    ("diff()", "diff needs what to differentiate"),
    ("diff(x, 2)", "an order must follow a variable"),
    ("diff(x, (t, 2, 3))", r"variable and order as \(t, 2\)"),
    ("diff(x, 2*t)", "with respect to a symbol"),
    ("diff(x, t, 0)", "order must be a positive integer"),
    ("diff(x, (t, 9))", "order 9 is beyond"),
    ("f(a, b)", r"f\(\) is not a known function"),
]


@pytest.mark.parametrize(("text", "match"), BUILD_REFUSALS)
def test_build_refusals_name_the_problem(text, match):
    with pytest.raises(ParseError, match=match):
        parse(text)


def test_a_coordinate_takes_one_argument():
    with pytest.raises(ParseError, match="the coordinate x takes one argument"):
        parse("x(1, 2)", coordinate="x")


def test_a_result_that_grows_past_the_bound_is_refused():
    with pytest.raises(ParseError, match="grew too large"):
        parse("diff(exp(a*t)*sin(b*t)*cos(c*t)*sinh(d*t), t, 4)", limits=Limits(nodes=28))


def test_too_many_nodes():
    with pytest.raises(ParseError, match="more than 5 parts"):
        parse("a + b + c + d + e + f", limits=Limits(nodes=5))


def test_a_parser_crash_becomes_a_parse_error(monkeypatch):
    def crash(*args, **kwargs):
        raise RecursionError("maximum recursion depth exceeded")
    monkeypatch.setattr(ast, "parse", crash)
    with pytest.raises(ParseError, match="too complex"):
        parse("x + 1")


def test_a_node_outside_the_whitelist_is_named():
    with pytest.raises(ParseError, match="Pass is not allowed in a formula"):
        _check_tree(ast.Expression(body=ast.Pass()), Limits())


# --------------------------------------------------------------------------- from_srepr

from symvib.srepr import from_srepr  # noqa: E402

pos_k, pos_m = sp.symbols("k m", positive=True)
SREPR_OBJECTS = [
    sp.Eq(pos_m * xdd + pos_k * x, 0),
    sp.Eq(x, sp.exp(-zeta * omega_n * t) * (sp.Symbol("A") * sp.cos(omega_d * t)
                                            + sp.Symbol("B") * sp.sin(omega_d * t))),
    sp.Eq(sp.Symbol("phi"), sp.atan2(pos_k * omega, pos_m - omega**2)),
    sp.Piecewise((sp.sqrt(pos_k), zeta < 1), (sp.Rational(-3, 7), True)),
    sp.Tuple(sp.Eq(sp.Symbol("s_1"), -zeta + sp.I * sp.sqrt(1 - zeta**2)), -sp.oo),
    sp.Float("1.25", 30) * pos_k + sp.pi + sp.E,
    sp.Eq(pos_k, pos_k),                       # stays an equation, as printed
    sp.Function("f")(t).diff(t, 3),
    sp.And(zeta > 0, zeta <= 1),
]


@pytest.mark.parametrize("obj", SREPR_OBJECTS)
def test_from_srepr_reads_back_what_srepr_prints(obj):
    assert from_srepr(sp.srepr(obj)) == obj


def test_from_srepr_keeps_the_assumptions():
    symbol = from_srepr(sp.srepr(sp.Symbol("c", nonnegative=True)))
    assert symbol.is_nonnegative and symbol == sp.Symbol("c", nonnegative=True)


@pytest.mark.parametrize("payload, match", [
    ("__import__('os').system('touch pwned')", r"an attribute access \(\.system\)"),
    ("Symbol('k').__class__", r"an attribute access \(\.__class__\)"),
    ("eval('1')", r"a call of 'eval'"),
    ("open('pwned', 'w')", r"a call of 'open'"),
    ("(lambda: Symbol('x'))()", r"may not hold Lambda"),
    ("[Integer(1)]", r"List"),
    ("Symbol('a b')", r"the name 'a b' is not allowed"),
    ("Symbol('x', evil=True)", r"the keyword evil=\.\.\."),
    ("Symbol('x', positive='yes')", r"the keyword positive=\.\.\."),
    ("Symbol(Symbol('x'))", r"a Symbol without a single name in quotes"),
    ("Integer('1')", r"\"'1'\" where an integer belongs"),
    ("Rational(1, 0)", r"Rational\(p, 0\) is not a number"),
    ("Float('nan')", r"a Float without its decimal digits"),
    ("Float('1e999999')", r"beyond 1e300"),
    ("x", r"the name 'x'"),
    ("Integer(" + "9" * 400 + ")", r"an integer of more than 1000 bits"),
    ("Pow(Integer(9), Pow(Integer(9), Integer(9)))", r"the exponent 387420489 is too large"),
    ("Pow(Integer(3), Integer(999))", r"a number of more than 1000 bits"),
    ("Derivative(Function('x')(Symbol('t')), Tuple(Symbol('t'), Integer(99)))",
     r"a derivative of order 99"),
    ("Add(" * 300 + "Integer(1)" + ")" * 300, r"too many nested parentheses"),
    ("Add(" * 180 + "Integer(1)" + ")" * 180, r"too large or nested too deep"),
    ("Integer(1) +", r"cannot read the srepr text"),
    ("Equality(Integer(1))", r"Equality with 1 sides"),
])
def test_from_srepr_refuses_anything_outside_the_whitelist(payload, match, tmp_path,
                                                          monkeypatch):
    monkeypatch.chdir(tmp_path)
    started = time.thread_time()
    with pytest.raises(ParseError, match=match):
        from_srepr(payload)
    assert time.thread_time() - started < 1
    assert list(tmp_path.iterdir()) == []


def test_from_srepr_needs_a_string():
    with pytest.raises(SymvibTypeError, match="text must be a string, got int 1"):
        from_srepr(1)


def test_from_srepr_bounds_the_text():
    with pytest.raises(ParseError, match="the srepr text is 600000 characters long"):
        from_srepr(" " * 600_000)
