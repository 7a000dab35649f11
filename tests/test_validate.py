"""The one rule for parameters: exact, real, constant, of a sign (symvib._validate)."""

import pytest
import sympy as sp

from symvib import SDOF, coordinate, derive, t
from symvib._validate import constant, initial_conditions, real, v_0, x_0
from symvib.checking.checker import reference_quantity
from symvib.errors import ModelError, SymvibTypeError

k = sp.Symbol("k")                                  # no assumptions: sign and reality open
kp = sp.Symbol("k", positive=True)
z = sp.Symbol("z", complex=True)
x = coordinate("x")


@pytest.mark.parametrize("value, sign, expected", [
    (0.25, "positive", sp.Rational(1, 4)),
    (0, "nonnegative", sp.Integer(0)),
    (-3, None, sp.Integer(-3)),
    (k, "positive", k),                             # sign left open: accepted
    (-k, "nonnegative", -k),                        # -k with k open: still open
    (kp, "positive", kp),
    (2 * sp.sqrt(k * sp.Symbol("m")), "nonnegative", 2 * sp.sqrt(k * sp.Symbol("m"))),
    (sp.exp(sp.I * kp) + sp.exp(-sp.I * kp), None, sp.exp(sp.I * kp) + sp.exp(-sp.I * kp)),
    ((kp - 1) ** 2 - kp**2 + 2 * kp, "positive", (kp - 1) ** 2 - kp**2 + 2 * kp),
])
def test_constant_accepts(value, sign, expected):
    """Values of the sign, or of an undecided sign, come back exact and unchanged."""
    assert constant(value, "p", sign=sign) == expected


@pytest.mark.parametrize("value, sign, message", [
    (0, "positive", r"^p must be positive, got 0$"),
    (-kp, "positive", r"^p must be positive, got -k$"),
    (-kp, "nonnegative", r"^p must be non-negative, got -k$"),
    (-sp.Rational(5, 2), "nonnegative", r"^p must be non-negative, got -5/2$"),
    (1 - (kp + 1) ** 2, "positive", r"^p must be positive, got 1 - \(k \+ 1\)\*\*2$"),
    (sp.I, None, r"^p must be real, got I$"),
    (1j, "positive", r"^p must be real, got I$"),
    (sp.I * k, "positive", r"^p must be real, got I\*k, whose imaginary part k is not zero$"),
    (k + sp.I * k + 1 + sp.I, None,
     r"^p must be real, got k \+ I\*k \+ 1 \+ I, whose imaginary part k \+ 1 is not zero$"),
    ((1 + sp.I) * (k + 1), None, r"^p must be real, got \(1 \+ I\)\*\(k \+ 1\)"),
    (z, None, r"^p must be real, got z, whose imaginary part im\(z\) is not zero$"),
    (sp.sqrt(-kp - 1), None, r"^p must be real, got sqrt\(-k - 1\)$"),
    (sp.sqrt(-k**2 - 1), None, r"^p must be real, got sqrt\(-k\*\*2 - 1\)$"),
    (kp * t, "positive", r"^p must be constant, got k\*t, which depends on t$"),
    (kp * x, None, r"^p must be constant, got k\*x\(t\), which depends on the coordinate x\(t\)$"),
    (sp.Symbol("t", positive=True), None, (r"^p must be constant, got t, which holds a symbol t "
                                           r"that is not symvib.t, the time; rename it, or use "
                                           r"symvib.t for time$")),
    (float("inf"), None, r"^p must be finite, got inf$"),
])
def test_constant_refuses(value, sign, message):
    """A proven wrong sign, a value not proven real, or one that varies: ModelError, named."""
    with pytest.raises(ModelError, match=message):
        constant(value, "p", sign=sign)


@pytest.mark.parametrize("value, sign, message", [
    (k, "positive", (r"^p must be positive, got k, whose sign the assumptions do not decide; "
                     r"declare its symbols positive=True$")),
    (sp.Symbol("k", nonnegative=True), "positive", r"^p must be positive, got k, whose sign"),
    (k, "nonnegative", (r"^p must be non-negative, got k, whose sign the assumptions do not "
                        r"decide; declare its symbols nonnegative=True$")),
    (-kp, "positive", r"^p must be positive, got -k$"),
])
def test_constant_decided_refuses_an_open_sign(value, sign, message):
    """decided=True: the question for a result whose form branches on the sign."""
    with pytest.raises(ModelError, match=message):
        constant(value, "p", sign=sign, decided=True)


@pytest.mark.parametrize("value, sign", [(kp, "positive"), (0, "nonnegative"),
                                         ((kp - 1) ** 2 - kp**2 + 2 * kp, "positive")])
def test_constant_decided_accepts_a_proven_sign(value, sign):
    assert constant(value, "p", sign=sign, decided=True) == value


def test_constant_hint_follows_a_time_varying_value():
    with pytest.raises(ModelError, match=r"^c must be constant, got t, which depends on t; try$"):
        constant(t, "c", hint="; try")


@pytest.mark.parametrize("call, message", [
    (lambda: constant("k", "p"), r"^p must be a number or a SymPy expression, got the string 'k'"),
    (lambda: constant(1, "p", sign="negative"),
     r"^sign must be one of \[None, 'positive', 'nonnegative'\], got 'negative'$"),
])
def test_constant_bad_types_raise(call, message):
    with pytest.raises(SymvibTypeError, match=message):
        call()


@pytest.mark.parametrize("value", [
    -kp * (x + 1), sp.sin(x) * k, sp.Function("F")(t), x.diff(t) ** 2 + sp.Heaviside(t - k),
    sp.Piecewise((k, t > 1), (0, True)),
])
def test_real_accepts_expressions_of_the_coordinate_and_time(value):
    """x(t), its derivatives, plain functions and symbols are real quantities."""
    assert real(value, "force") == value


@pytest.mark.parametrize("value, message", [
    (sp.I * x, r"^force must be real, got I\*x\(t\), whose imaginary part x\(t\) is not zero$"),
    (sp.exp(sp.I * t), r"^force must be real, got exp\(I\*t\), whose imaginary part sin\(t\)"),
    (k * x.diff(t) * (1 + sp.I), r"^force must be real, got k\*\(1 \+ I\)\*Derivative"),
])
def test_real_refuses_complex_expressions(value, message):
    with pytest.raises(ModelError, match=message):
        real(value, "force")


def test_initial_conditions_default_to_the_real_symbols():
    assert initial_conditions() == (x_0, v_0)
    assert (x_0.is_real, v_0.is_real, str(x_0), str(v_0)) == (True, True, "x_0", "v_0")
    assert initial_conditions(0.5, k) == (sp.Rational(1, 2), k)
    assert initial_conditions(v0=0) == (x_0, 0)


@pytest.mark.parametrize("x0, v0, error, message", [
    (t, 0, ModelError, r"^x0 must be constant, got t, which depends on t$"),
    (0, x, ModelError, r"^v0 must be constant, got x\(t\), which depends on the coordinate"),
    (sp.I, 0, ModelError, r"^x0 must be real, got I$"),
    (0, "1", SymvibTypeError, r"^v0 must be a number or a SymPy expression, got the string"),
])
def test_initial_conditions_refuse(x0, v0, error, message):
    with pytest.raises(error, match=message):
        initial_conditions(x0, v0)


#: every place that takes x0, v0 with the default of Eqs. 10, 26-28 (the symbols x_0, v_0)
TAKERS = {
    "free_response": lambda model, **ic: model.free_response(**ic).rhs,
    "response": lambda model, **ic: model.response(**ic).rhs,
    "derive": lambda model, **ic: derive(model, **ic).steps[-1].relation.rhs,
    "reference": lambda model, **ic: reference_quantity(model, "free_response", **ic).rhs,
}


@pytest.mark.parametrize("taker", TAKERS)
def test_one_default_for_the_initial_conditions(taker):
    """Eq. 10: x = x0 cos ωn t + (v0/ωn) sin ωn t, with x_0, v_0 wherever they are omitted."""
    got = TAKERS[taker](SDOF(1, 0, 4))
    assert got == x_0 * sp.cos(2 * t) + v_0 * sp.sin(2 * t) / 2


@pytest.mark.parametrize("taker", TAKERS)
@pytest.mark.parametrize("x0, message", [
    (t, r"^x0 must be constant, got t, which depends on t$"),
    (sp.I, r"^x0 must be real, got I$"),
    (sp.Symbol("a") * (1 + sp.I), r"^x0 must be real, got a\*\(1 \+ I\), whose imaginary part a"),
])
def test_one_rule_for_the_initial_conditions(taker, x0, message):
    """x0 is a real constant, the value at t = 0, for every response and the derivation."""
    with pytest.raises(ModelError, match=message):
        TAKERS[taker](SDOF(1, 0, 4), x0=x0, v0=0)
