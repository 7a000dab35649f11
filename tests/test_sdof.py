"""Tests of symvib.sdof: the linear model m x'' + c x' + k x = F(t) (Eq. 15).

Construction and validation (with symvib._sympify), identification from an
equation of motion, the textbook quantities (Eqs. 7, 11-13, 22-23, 25), the
standard form (Eq. 8) and the characteristic equation and roots (Eqs. 17-19,
21, 24-25).
"""

import dataclasses
import re
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from symvib import (
    SDOF,
    ModelError,
    NonlinearModelError,
    SymvibError,
    SymvibTypeError,
    TimeVaryingModelError,
    coordinate,
    natural_frequency_from_deflection,
    omega_n,
    s,
    t,
    zeta,
)
from symvib._sympify import exact_float, sympify_strict

x = coordinate("x")
y = coordinate("y")
xd, xdd = x.diff(t), x.diff(t, 2)
m, c, k, F0, w, g, Delta = sp.symbols("m c k F_0 omega g Delta", positive=True)
F = sp.Function("F")(t)
M, K = sp.symbols("M K")                       # no assumptions: taken as real, sign open

#: a string that would end the test run if anything passed it to eval
HOSTILE = "__import__('sys').exit(3)"


def same(a, b) -> bool:
    """Whether two derived expressions are equal (differing only in arrangement)."""
    return sp.simplify(a - b) == 0


# --- construction (Eq. 15) -------------------------------------------------


def test_attributes_eq15():
    """SDOF(m, c, k, F) keeps the parameters of m x'' + c x' + k x = F(t) (Eq. 15)."""
    model = SDOF(m, c, k, F0 * sp.sin(w * t))
    assert (model.mass, model.damping, model.stiffness) == (m, c, k)
    assert model.forcing == F0 * sp.sin(w * t)
    assert model.coordinate == x


def test_defaults_free_vibration_eq16():
    """Without forcing the model is the free equation m x'' + c x' + k x = 0 (Eq. 16)."""
    model = SDOF(m, c, k)
    assert model.forcing == 0
    assert model.coordinate == coordinate("x")
    assert model.equation_of_motion() == sp.Eq(m * xdd + c * xd + k * x, 0, evaluate=False)


def test_own_coordinate_eq15():
    """The coordinate may be any applied function of t (Eq. 15 in y)."""
    model = SDOF(m, c, k, coordinate=y)
    assert model.coordinate == y
    assert model.homogeneous_lhs() == m * y.diff(t, 2) + c * y.diff(t) + k * y


def test_immutable_eq15():
    """The model is a frozen value object; replace() gives a new model (Eq. 15)."""
    model = SDOF(m, c, k)
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.mass = 2 * m
    changed = model.replace(damping=0)
    assert changed.damping == 0
    assert model.damping == c
    assert changed == SDOF(m, 0, k)
    assert hash(SDOF(m, c, k)) == hash(model)


@pytest.mark.parametrize(
    "given, expected",
    [
        ((0.1, 0.25, 1e-3), (sp.Rational(1, 10), sp.Rational(1, 4), sp.Rational(1, 1000))),
        ((2.0, 0.0, 8.0), (2, 0, 8)),
        ((Decimal("0.1"), Fraction(1, 3), 5), (sp.Rational(1, 10), sp.Rational(1, 3), 5)),
        ((np.float64(0.5), np.int64(2), np.float32(0.25)),
         (sp.Rational(1, 2), 2, sp.Rational(1, 4))),
        ((sp.Float(0.3) * m, 1.5 * c, k), (sp.Rational(3, 10) * m, sp.Rational(3, 2) * c, k)),
        ((1e20, 1, 1), (10**20, 1, 1)),
    ],
)
def test_floats_become_exact_rationals_eq15(given, expected):
    """Floats in m, c, k are taken as the exact rationals of their decimal form (Eq. 15)."""
    model = SDOF(*given)
    assert (model.mass, model.damping, model.stiffness) == tuple(map(sp.sympify, expected))
    for value in (model.mass, model.damping, model.stiffness):
        assert not value.atoms(sp.Float)


def test_float_forcing_exact_eq29():
    """A float amplitude in F0 sin ωt (Eq. 29) is kept as an exact rational."""
    model = SDOF(1, 1, 1, 0.3 * sp.sin(2.5 * t))
    assert model.forcing == sp.Rational(3, 10) * sp.sin(sp.Rational(5, 2) * t)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(mass=0, damping=1, stiffness=1), "mass must be positive, got 0"),
        (dict(mass=0.0, damping=1, stiffness=1), "mass must be positive, got 0"),
        (dict(mass=-1, damping=1, stiffness=1), "mass must be positive, got -1"),
        (dict(mass=-m, damping=c, stiffness=k), "mass must be positive, got -m"),
        (dict(mass=sp.I, damping=c, stiffness=k), "mass must be real, got I"),
        (dict(mass=m, damping=1j, stiffness=k), "damping must be real, got I"),
        (dict(mass=m, damping=c, stiffness=k * (1 + sp.I)), "stiffness must be real"),
        (dict(mass=1, damping=0, stiffness=K + sp.I * K + 1 + sp.I),
         "stiffness must be real, got K + I*K + 1 + I, whose imaginary part K + 1 is not zero"),
        (dict(mass=1, damping=0, stiffness=(1 + sp.I) * (K + 1)),
         "stiffness must be real, got (1 + I)*(K + 1), whose imaginary part K + 1 is not zero"),
        (dict(mass=M + sp.I * (M - M)**2 - sp.I, damping=0, stiffness=1), "mass must be real"),
        (dict(mass=1, damping=0, stiffness=1, forcing=sp.I * F), "forcing must be real, got I*F(t)"),
    ],
)
def test_unphysical_parameters_raise_eq15(kwargs, match):
    """A known non-positive mass, negative c or k, or a complex one is refused (Eq. 15)."""
    with pytest.raises(ModelError, match=re.escape(match)):
        SDOF(**kwargs)


@pytest.mark.parametrize("name", ["mass", "damping", "stiffness", "forcing"])
@pytest.mark.parametrize(
    "bad", [float("nan"), float("inf"), float("-inf"), sp.nan, sp.oo, -sp.oo, sp.zoo,
            Decimal("NaN"), Decimal("Infinity"), np.float64("nan"), complex(float("nan"), 1),
            m + sp.oo],
    ids=str,
)
def test_nan_and_inf_raise_naming_the_parameter_eq15(name, bad):
    """NaN and infinities are not parameters of Eq. 15; the message names the parameter."""
    values = dict(mass=m, damping=c, stiffness=k, forcing=0)
    values[name] = bad
    with pytest.raises(ModelError, match=rf"^{name} must be finite, got "):
        SDOF(**values)


@pytest.mark.parametrize("name", ["mass", "damping", "stiffness", "forcing"])
@pytest.mark.parametrize("text", ["m", "2", HOSTILE])
def test_strings_refused_never_evaluated_eq15(name, text):
    """Strings are refused, not eval'd (the hostile one would exit); Eq. 15 takes expressions."""
    values = dict(mass=m, damping=c, stiffness=k, forcing=0)
    values[name] = text
    with pytest.raises(SymvibTypeError,
                       match=rf"^{name} must be a number or a SymPy expression, got the string "
                             + re.escape(repr(text)) + r"; parse text with symvib\.parse"):
        SDOF(**values)


@pytest.mark.parametrize(
    "bad, match",
    [
        (True, "got True"),
        (sp.true, "got True"),
        (None, "got NoneType None"),
        ([1], r"got list \[1\]"),
        (sp.Matrix([1]), "got MutableDenseMatrix"),
        (sp.Eq(c, 1), r"got Eq\(c, 1\)"),
        (c > 1, "got c > 1"),
        (sp.And(c > 0, k > 0), "got"),
    ],
)
def test_non_expressions_refused_eq15(bad, match):
    """Booleans, relations, containers and None are not a damping coefficient (Eq. 15)."""
    with pytest.raises(SymvibTypeError, match=r"^damping must be a number or a SymPy expression, "
                                              + match):
        SDOF(m, bad, k)


@pytest.mark.parametrize(
    "bad, kind",
    [(sp.Tuple(1, 2), "Tuple"), (sp.Interval(0, 1), "Interval")],
)
def test_sympy_non_expression_refused_eq15(bad, kind):
    """A SymPy object that is not an expression is not a stiffness (Eq. 15)."""
    with pytest.raises(SymvibTypeError,
                       match=rf"^stiffness must be a SymPy expression, got {kind}"):
        SDOF(m, c, bad)


@pytest.mark.parametrize(
    "name, value",
    [("mass", m * (1 + t)), ("damping", c * sp.exp(-t)), ("stiffness", k * sp.cos(w * t)),
     ("stiffness", sp.Function("K")(t))],
)
def test_time_varying_coefficient_raises_eq15(name, value):
    """Eq. 15 has constant coefficients: one depending on t is refused, and named."""
    values = dict(mass=m, damping=c, stiffness=k)
    values[name] = value
    with pytest.raises(TimeVaryingModelError,
                       match=rf"^{name} must be constant, got .*, which depends on t"):
        SDOF(**values)


@pytest.mark.parametrize(
    "name, value",
    [("mass", m + x**2), ("damping", c * x), ("stiffness", x), ("stiffness", k * xd),
     ("damping", x.subs(t, 0))],
)
def test_coefficient_depending_on_x_raises_eq15(name, value):
    """A coefficient depending on the coordinate makes Eq. 15 nonlinear; the parameter is named."""
    values = dict(mass=m, damping=c, stiffness=k)
    values[name] = value
    with pytest.raises(NonlinearModelError, match=rf"^{name} must not depend on x\(t\), got "):
        SDOF(**values)


@pytest.mark.parametrize(
    "forcing", [x, k * x, sp.sin(x), F0 * sp.sin(w * t) - c * xd, x.subs(t, t - 1), x.subs(t, 0)],
    ids=str,
)
def test_forcing_depending_on_x_raises_eq15(forcing):
    """F(t) in Eq. 15 is a function of t only; a term in x belongs on the left side."""
    with pytest.raises(ModelError, match=r"^forcing must be a function of t only, got .*"
                                         r"which involves the coordinate x; move that term"):
        SDOF(m, c, k, forcing)


@pytest.mark.parametrize("bad", [sp.Symbol("x"), "x", x.diff(t), sp.Function("x")(2 * t),
                                 sp.Function("x")(t, s)], ids=str)
def test_bad_coordinate_raises_eq15(bad):
    """The coordinate of Eq. 15 is an applied function x(t)."""
    with pytest.raises(SymvibTypeError, match=r"^coordinate must be an applied function of t"):
        SDOF(m, c, k, coordinate=bad)


def test_errors_are_builtin_errors_too():
    """Every error is a SymvibError and the built-in that fits (ValueError, TypeError)."""
    for error, builtin in ((ModelError, ValueError), (SymvibTypeError, TypeError),
                           (NonlinearModelError, ModelError), (TimeVaryingModelError, ModelError)):
        assert issubclass(error, SymvibError) and issubclass(error, builtin)
    with pytest.raises(ValueError, match="mass must be positive"):
        SDOF(-1, 0, 1)
    with pytest.raises(TypeError, match="mass must be a number"):
        SDOF("1", 0, 1)


# --- symvib._sympify ------------------------------------------------------


@pytest.mark.parametrize(
    "value, expected",
    [(0.1, sp.Rational(1, 10)), (0.25, sp.Rational(1, 4)), (-0.0, 0), (3, 3),
     (Fraction(2, 6), sp.Rational(1, 3)), (Decimal("2.50"), sp.Rational(5, 2)),
     (1 + 0.5j, 1 + sp.I / 2), (sp.Float("0.1", 50) * m, m / 10), (m, m)],
    ids=str,
)
def test_sympify_strict_exact(value, expected):
    """Numbers become exact SymPy numbers; floats their shortest decimal (Eq. 15 inputs)."""
    result = sympify_strict(value, what="mass")
    assert result == expected
    assert not result.atoms(sp.Float)


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf")])
def test_exact_float_refuses_non_finite(value):
    """exact_float names the quantity when refusing NaN or inf."""
    with pytest.raises(ModelError, match=r"^static deflection must be finite, got "):
        exact_float(value, what="static deflection")


def test_sympify_strict_unknown_type_names_what():
    """An object of no known kind is refused, with its type and the parameter named."""
    with pytest.raises(SymvibTypeError,
                       match=r"^value of k must be a number or a SymPy expression, got object"):
        sympify_strict(object(), what="value of k")


# --- the static deflection (Eq. 13) ---------------------------------------


def test_natural_frequency_from_deflection_eq13():
    """fn = (1/2π) sqrt(g/Δ) (Eq. 13) agrees with Eq. 12 when kΔ = mg (Eq. 5)."""
    fn = natural_frequency_from_deflection(Delta)
    assert fn == sp.sqrt(g / Delta) / (2 * sp.pi)
    assert same(fn, SDOF(m, 0, m * g / Delta).natural_frequency_hz)
    assert natural_frequency_from_deflection(sp.Rational(981, 10**6), g=9.81) == 50 / sp.pi


@pytest.mark.parametrize("delta, shown", [(0, "0"), (-0.5, "-1/2"), (-Delta, "-Delta")])
def test_natural_frequency_from_deflection_refuses_nonpositive_eq13(delta, shown):
    """Eq. 13 needs a positive static deflection."""
    with pytest.raises(ModelError, match=rf"^static deflection must be positive, got {shown}$"):
        natural_frequency_from_deflection(delta)


def test_natural_frequency_from_deflection_refuses_strings_eq13():
    """The deflection of Eq. 13 is not parsed from text here."""
    with pytest.raises(SymvibTypeError, match=r"^static deflection must be a number"):
        natural_frequency_from_deflection("0.01")


# --- identification: SDOF.from_equation (Eqs. 6, 15, 16, 29) --------------


@pytest.mark.parametrize(
    "equation, expected",
    [
        # terms on both sides
        (sp.Eq(m * xdd + c * xd, -k * x + F), (m, c, k, F)),
        (sp.Eq(0, F - m * xdd - c * xd - k * x), (m, c, k, F)),
        (sp.Eq(xdd, -(k / m) * x - (c / m) * xd), (m, c, k, 0)),
        # scaled by a constant
        (sp.Eq(2 * (m * xdd + c * xd + k * x), 2 * F), (m, c, k, F)),
        (sp.Eq((m * xdd + c * xd + k * x) / 2, F / 2), (m, c, k, F)),
        (sp.Eq(3 * m * xdd + 3 * c * xd + 3 * k * x, 0), (m, c, k, 0)),
        # negated
        (sp.Eq(-(m * xdd + c * xd + k * x), -F), (m, c, k, F)),
        (sp.Eq(-m * xdd - c * xd - k * x + F, 0), (m, c, k, F)),
        (sp.Eq(-2 * (m * xdd + c * xd + k * x), -2 * F0 * sp.sin(w * t)),
         (m, c, k, F0 * sp.sin(w * t))),
        # unexpanded
        (sp.Eq(m * (xdd + (c / m) * xd + (k / m) * x), F0 * sp.sin(w * t)),
         (m, c, k, F0 * sp.sin(w * t))),
        # divided by m, or by k
        (sp.Eq(xdd + c / m * xd + k / m * x, F / m), (m, c, k, F)),
        (sp.Eq(xdd + c / m * xd + k / m * x, 0), (m, c, k, 0)),
        (sp.Eq(m / k * xdd + c / k * xd + x, F0 / k), (m, c, k, F0)),
        # standard form in the symbols zeta, omega_n (Eq. 8 generalised)
        (sp.Eq(xdd + 2 * zeta * omega_n * xd + omega_n**2 * x, 0),
         (1, 2 * zeta * omega_n, omega_n**2, 0)),
        (sp.Eq(xdd + 2 * zeta * omega_n * xd + omega_n**2 * x, F0 * sp.sin(w * t)),
         (1, 2 * zeta * omega_n, omega_n**2, F0 * sp.sin(w * t))),
        # Eq. 6 after kΔ = w: m x'' = -k x
        (sp.Eq(m * xdd, m * g - k * (m * g / k + x)), (m, 0, k, 0)),
        # constant load kept as forcing
        (sp.Eq(m * xdd + k * x, m * g), (m, 0, k, m * g)),
        # no stiffness
        (sp.Eq(m * xdd + c * xd, 0), (m, c, 0, 0)),
        (sp.Eq(m * xdd + c * xd + k * x, k * x), (m, c, 0, 0)),
    ],
)
def test_from_equation_any_arrangement_eq15(equation, expected):
    """m, c, k and F(t) of Eq. 15 are identified whatever the arrangement."""
    model = SDOF.from_equation(equation, x)
    assert (model.mass, model.damping, model.stiffness, model.forcing) == expected
    assert model.coordinate == x
    as_expression = SDOF.from_equation(equation.lhs - equation.rhs, x)
    assert as_expression == model


@pytest.mark.parametrize(
    "equation, expected",
    [
        (sp.Eq(2 * xdd + 4 * xd + 6 * x, 8), (2, 4, 6, 8)),
        (sp.Eq(0.5 * xdd + 0.1 * xd + 2 * x, 0), (sp.Rational(1, 2), sp.Rational(1, 10), 2, 0)),
        (sp.Eq(xdd + xd / 3 + x / 2, sp.sin(t)), (1, sp.Rational(1, 3), sp.Rational(1, 2),
                                                   sp.sin(t))),
        (sp.Eq(xdd + x, 0), (1, 0, 1, 0)),
        (sp.Eq(-2 * xdd - 4 * x, 0), (2, 0, 4, 0)),
        (sp.Eq(m * xdd + sp.Rational(3, 2) * xd + 2 * x, 0), (m, sp.Rational(3, 2), 2, 0)),
        (sp.Eq(2 * m * xdd + c * xd + k * x, 0), (2 * m, c, k, 0)),
        (sp.Eq(2.5 * xdd + k * x, 0), (sp.Rational(5, 2), 0, k, 0)),
    ],
)
def test_from_equation_keeps_numbers_as_written_eq15(equation, expected):
    """Numeric coefficients of Eq. 15 are the parameters: they are not rescaled."""
    model = SDOF.from_equation(equation, x)
    assert (model.mass, model.damping, model.stiffness, model.forcing) == expected


@pytest.mark.parametrize(
    "model",
    [SDOF(m, c, k, F), SDOF(2, 4, 6, 8), SDOF(m, 0, k), SDOF(sp.Rational(1, 2), 3, 0, sp.cos(t)),
     SDOF(m, c, k, F0 * sp.sin(w * t), coordinate=y)],
    ids=str,
)
def test_from_equation_round_trip_eq15(model):
    """The model's own Eq. 15 identifies the model again."""
    assert SDOF.from_equation(model.equation_of_motion(), model.coordinate) == model


@pytest.mark.parametrize(
    "model",
    [SDOF(m, c, k, F), SDOF(m, 0, k), SDOF(m, c, k, F0 * sp.sin(w * t), coordinate=y),
     SDOF(1, sp.Rational(2, 5), 4, sp.sin(t))],
    ids=str,
)
def test_from_standard_form_round_trip_eq8(model):
    """The standard form (Eq. 8) gives back m, c, k (symbolic m, or m = 1)."""
    assert SDOF.from_equation(model.standard_form(), model.coordinate) == model


@pytest.mark.parametrize(
    "lhs, term",
    [
        (m * xdd + c * xd + k * x**3, k * x**3),
        (m * xdd + c * xd + k * x + k * x**3, k * x**3),
        (m * xdd + k * sp.sin(x), k * sp.sin(x)),
        (m * xdd + c * x * xd + k * x, c * x * xd),
        (m * xdd + c * xd**2 + k * x, c * xd**2),
        (m * xdd + c * sp.Abs(xd) * xd + k * x, c * sp.Abs(xd) * xd),
        (m * xdd * xd + k * x, m * xd * xdd),
        (m * xdd + k / x, k / x),
        (m * xdd + sp.sqrt(x), sp.sqrt(x)),
    ],
    ids=str,
)
def test_from_equation_nonlinear_term_named_eq15(lhs, term):
    """A term not linear in x, x', x'' is not Eq. 15; the error names it."""
    with pytest.raises(NonlinearModelError,
                       match=r"the equation of motion is nonlinear: the term "
                             + re.escape(str(term)) + " is not linear") as info:
        SDOF.from_equation(sp.Eq(lhs, 0), x)
    assert info.value.term == term


def test_from_equation_third_derivative_raises_eq15():
    """Eq. 15 is of second order: a third derivative is refused and shown."""
    eq = sp.Eq(m * x.diff(t, 3) + m * xdd + c * xd + k * x, 0)
    expected = ("the equation holds Derivative(x(t), (t, 3)); a single-degree-of-freedom "
                "model is of second order in time")
    with pytest.raises(ModelError, match=re.escape(expected)):
        SDOF.from_equation(eq, x)


@pytest.mark.parametrize(
    "equation, coord",
    [(sp.Eq(c * xd + k * x, F), x), (sp.Eq(m * xdd + k * x, m * xdd), x), (sp.Eq(k * x, 0), x),
     (sp.Eq(m * xdd + c * xd + k * x, 0), y)],
    ids=str,
)
def test_from_equation_without_acceleration_raises_eq15(equation, coord):
    """Without an x'' term there is no Eq. 15 (the last equation is in x, asked about y)."""
    with pytest.raises(ModelError, match=re.escape(f"the equation has no {coord.diff(t, 2)} term")):
        SDOF.from_equation(equation, coord)


@pytest.mark.parametrize(
    "lhs, coefficient, of",
    [(m * xdd + c * xd + t * x, t, x), (m * xdd + c * xd + k * sp.cos(w * t) * x,
                                        k * sp.cos(w * t), x),
     (t * m * xdd + k * x, m * t, xdd), (m * sp.exp(t) * xdd + k * x, m * sp.exp(t), xdd),
     ((m * xdd + c * xd) / (1 + t), c / (t + 1), xd)],
    ids=str,
)
def test_from_equation_time_varying_raises_eq15(lhs, coefficient, of):
    """A coefficient depending on t is not Eq. 15; the error names coefficient and term."""
    with pytest.raises(TimeVaryingModelError,
                       match=re.escape(f"the coefficient {coefficient} of {of} depends on t")):
        SDOF.from_equation(sp.Eq(lhs, 0), x)


@pytest.mark.parametrize(
    "other", [x.subs(t, t - 1), x.subs(t, 0), sp.Subs(xd, t, 0)], ids=str,
)
def test_from_equation_coordinate_at_another_time_raises_eq15(other):
    """Eq. 15 relates x, x', x'' at one time t: a delay or an initial value is refused."""
    with pytest.raises(ModelError, match=re.escape(f"the equation holds {other}, the coordinate "
                                                   "at another time than t")):
        SDOF.from_equation(sp.Eq(m * xdd + c * xd + k * x, k * other), x)


@pytest.mark.parametrize(
    "equation, match",
    [(sp.Eq(xdd + sp.I * k * x, 0), "stiffness must be real"),
     (sp.Eq(xdd + (K + sp.I * K + 1 + sp.I) * x, 0),
      "stiffness must be real, got K + I*K + 1 + I, whose imaginary part K + 1 is not zero"),
     (sp.Eq(M * xdd + sp.I * (M * xd + x) + x, 0), "damping must be real, got I*M")],
)
def test_from_equation_unphysical_raises_eq15(equation, match):
    """Identified coefficients are validated like SDOF's own (Eq. 15)."""
    with pytest.raises(ModelError, match=re.escape(match)):
        SDOF.from_equation(equation, x)


def test_from_equation_takes_a_negative_damping_or_stiffness_as_an_unstable_model():
    """m x'' - c x' + k x = 0 (self-excited) and m x'' + c x' - k x = 0 (inverted pendulum)."""
    for equation, (damping, stiffness) in ((sp.Eq(m * xdd - c * xd + k * x, 0), (-c, k)),
                                           (sp.Eq(m * xdd + c * xd - k * x, 0), (c, -k))):
        model = SDOF.from_equation(equation, x)
        assert (model.mass, model.damping, model.stiffness) == (m, damping, stiffness)
        assert model.stability().value == "unstable"


@pytest.mark.parametrize("bad", ["m*x'' + k*x", 5, None, sp.true, m * xdd > 0], ids=str)
def test_from_equation_bad_equation_type_raises(bad):
    """The equation of Eq. 15 is a SymPy Eq or expression, never text."""
    with pytest.raises(SymvibTypeError, match=r"^equation must be a SymPy Eq or an expression"):
        SDOF.from_equation(bad, x)


@pytest.mark.parametrize("bad", [sp.Symbol("x"), "x", xd], ids=str)
def test_from_equation_bad_coordinate_raises(bad):
    """The coordinate of Eq. 15 is an applied function x(t)."""
    with pytest.raises(SymvibTypeError, match=r"^x must be the coordinate as an applied function"):
        SDOF.from_equation(sp.Eq(m * xdd + k * x, 0), bad)


# --- subs, free symbols ----------------------------------------------------


def test_subs_by_symbol_and_name_eq15():
    """subs() puts numbers into Eq. 15 by symbol or by name, exactly."""
    model = SDOF(m, c, k, F0 * sp.sin(w * t))
    assert model.free_symbols == {m, c, k, F0, w}
    numeric = model.subs({m: 2, "c": 0.5, k: 8, "F_0": 1, "omega": 3})
    assert numeric == SDOF(2, sp.Rational(1, 2), 8, sp.sin(3 * t))
    assert model.mass == m


def test_subs_ignores_symbols_the_model_lacks_eq15():
    """Like SymPy's subs, a symbol the model does not hold changes nothing in Eq. 15."""
    model = SDOF(m, c, k)
    assert model.subs({sp.Symbol("m"): 1, sp.Symbol("q"): 2}) == model


@pytest.mark.parametrize(
    "values, error, match",
    [
        ({"q": 1}, ModelError, r"^the model has no symbol named 'q'; it has \['c', 'k', 'm'\]"),
        ({1: 1}, SymvibTypeError, r"^values keys must be symbols or names, got 1"),
        ([(m, 1)], SymvibTypeError, r"^values must be a dict of symbol -> value"),
        ({"m": "1"}, SymvibTypeError, r"^value of m must be a number or a SymPy expression"),
        ({"c": float("nan")}, ModelError, r"^value of c must be finite"),
        ({"m": -1}, ModelError, r"^mass must be positive, got -1"),
    ],
)
def test_subs_bad_values_raise(values, error, match):
    """Values for Eq. 15's symbols must name its symbols and be numbers or expressions."""
    with pytest.raises(error, match=match):
        SDOF(m, c, k).subs(values)


# --- quantities (Eqs. 7, 11, 12, 22, 23, 25) ------------------------------


def test_natural_frequency_eq7():
    """ωn² = k/m (Eq. 7)."""
    model = SDOF(m, c, k)
    assert model.natural_frequency == sp.sqrt(k / m)
    assert model.natural_frequency**2 == k / m


def test_natural_frequency_hz_eq12():
    """fn = (1/2π) sqrt(k/m) (Eq. 12)."""
    assert SDOF(m, c, k).natural_frequency_hz == sp.sqrt(k / m) / (2 * sp.pi)


def test_period_eq11():
    """τn = 2π sqrt(m/k) (Eq. 11), the reciprocal of fn (Eq. 2)."""
    model = SDOF(m, c, k)
    assert model.period == 2 * sp.pi * sp.sqrt(m / k)
    assert same(model.period * model.natural_frequency_hz, 1)


def test_critical_damping_eq22():
    """cc = 2 m ωn = 2 sqrt(k m), from (cc/2m)² = k/m (Eq. 22)."""
    model = SDOF(m, c, k)
    cc = model.critical_damping
    assert cc == 2 * sp.sqrt(k * m)
    assert same(cc, 2 * m * model.natural_frequency)
    assert same((cc / (2 * m)) ** 2, k / m)


def test_damping_ratio_eq23():
    """ζ = c/cc (Eq. 23)."""
    model = SDOF(m, c, k)
    assert model.damping_ratio == c / (2 * sp.sqrt(k * m))
    assert model.damping_ratio == c / model.critical_damping


def test_damped_frequency_eq25():
    """ωd = ωn sqrt(1 - ζ²) (Eq. 25)."""
    model = SDOF(m, c, k)
    expected = sp.sqrt(k / m) * sp.sqrt(1 - (c / (2 * sp.sqrt(k * m))) ** 2)
    assert model.damped_frequency == expected
    assert same(model.damped_frequency**2, k / m - (c / (2 * m)) ** 2)


@pytest.mark.parametrize(
    "model, wn, fn, tau, cc, ratio, wd",
    [
        (SDOF(2, 4, 8), 2, 1 / sp.pi, sp.pi, 8, sp.Rational(1, 2), sp.sqrt(3)),
        (SDOF(1, 0, 4), 2, 1 / sp.pi, sp.pi, 4, 0, 2),
        (SDOF(0.5, 0.1, 2.0), 2, 1 / sp.pi, sp.pi, 2, sp.Rational(1, 20), sp.sqrt(399) / 10),
        (SDOF(1, 2, 1), 1, 1 / (2 * sp.pi), 2 * sp.pi, 2, 1, 0),
        (SDOF(1, 4, 1), 1, 1 / (2 * sp.pi), 2 * sp.pi, 2, 2, sp.sqrt(3) * sp.I),
    ],
    ids=str,
)
def test_quantities_numeric_eqs_7_11_12_22_23_25(model, wn, fn, tau, cc, ratio, wd):
    """ωn, fn, τn, cc, ζ and ωd of numeric models, exactly (Eqs. 7, 11, 12, 22, 23, 25)."""
    assert model.natural_frequency == wn
    assert model.natural_frequency_hz == fn
    assert model.period == tau
    assert model.critical_damping == cc
    assert model.damping_ratio == ratio
    assert model.damped_frequency == wd


def test_zero_stiffness_quantities_eqs_7_22():
    """With k = 0: ωn = 0 and cc = 0 (Eqs. 7, 22) are defined, the rest is not."""
    model = SDOF(m, c, 0)
    assert model.natural_frequency == 0
    assert model.natural_frequency_hz == 0
    assert model.critical_damping == 0


@pytest.mark.parametrize(
    "quantity, match",
    [("period", "the natural period is undefined: the stiffness is zero"),
     ("damping_ratio", r"the damping ratio is undefined: the stiffness is zero \(c_c = 0\)"),
     ("damped_frequency", "the damped frequency is undefined: the stiffness is zero")],
)
def test_zero_stiffness_errors_eqs_11_23_25(quantity, match):
    """τn (Eq. 11), ζ (Eq. 23) and ωd (Eq. 25) need k > 0; the error says which."""
    with pytest.raises(ModelError, match=rf"^{match}$"):
        getattr(SDOF(m, c, 0), quantity)


def test_symbol_values_eqs_7_23():
    """symbol_values() gives ζ (Eq. 23) and ωn (Eq. 7) in the model's parameters."""
    assert SDOF(m, c, k).symbol_values() == {zeta: c / (2 * sp.sqrt(k * m)),
                                             omega_n: sp.sqrt(k / m)}


# --- standard form (Eq. 8) -------------------------------------------------


def test_standard_form_undamped_eq8():
    """Undamped: x'' + ωn² x = 0 (Eq. 8), with ωn² = k/m (Eq. 7)."""
    model = SDOF(m, 0, k)
    assert model.standard_form() == sp.Eq(xdd + k / m * x, 0, evaluate=False)
    assert model.standard_form(symbolic=True) == sp.Eq(xdd + omega_n**2 * x, 0, evaluate=False)


def test_standard_form_general_eq8():
    """x'' + 2ζωn x' + ωn² x = F/m, with 2ζωn = c/m and ωn² = k/m (Eqs. 7, 8, 23)."""
    model = SDOF(m, c, k, F0 * sp.sin(w * t))
    rhs = F0 * sp.sin(w * t) / m
    assert model.standard_form() == sp.Eq(xdd + c / m * xd + k / m * x, rhs, evaluate=False)
    assert model.standard_form(symbolic=True) == sp.Eq(
        xdd + 2 * zeta * omega_n * xd + omega_n**2 * x, rhs, evaluate=False)


@pytest.mark.parametrize(
    "model",
    [SDOF(m, c, k), SDOF(m, c, k, F), SDOF(m, 0, k), SDOF(2, 4, 8, sp.sin(t)), SDOF(1, 0, 4),
     SDOF(0.5, 0.1, 2.0), SDOF(m, c, k, coordinate=y)],
    ids=str,
)
def test_standard_form_symbols_substituted_eq8(model):
    """Substituting ζ and ωn (Eqs. 7, 23) into the symbolic Eq. 8 gives the default form."""
    symbolic = model.standard_form(symbolic=True)
    assert symbolic.subs(model.symbol_values()) == model.standard_form()


def test_standard_form_zero_stiffness_eq8():
    """With k = 0 the default form is x'' + (c/m) x' = F/m; ζ, ωn are undefined (Eq. 8)."""
    model = SDOF(m, c, 0)
    assert model.standard_form() == sp.Eq(xdd + c / m * xd, 0, evaluate=False)
    with pytest.raises(ModelError, match=r"^the standard form has no zeta, omega_n symbols: "
                                         r"the stiffness is zero"):
        model.standard_form(symbolic=True)


@pytest.mark.parametrize("model", [SDOF(m, c, k, F), SDOF(2, 4, 8, sp.sin(t))], ids=str)
def test_standard_form_is_eq15_divided_by_m(model):
    """Eq. 8 (general) is Eq. 15 divided by m."""
    eom, standard = model.equation_of_motion(), model.standard_form()
    assert same(model.mass * (standard.lhs - standard.rhs), eom.lhs - eom.rhs)


# --- characteristic equation and roots (Eqs. 17-19, 21, 24, 25) ------------


def test_characteristic_equation_eq18():
    """m s² + c s + k = 0 (Eq. 18) is what x = e^{st} (Eq. 17) leaves of Eq. 16."""
    model = SDOF(m, c, k)
    char = model.characteristic_equation()
    assert char == sp.Eq(m * s**2 + c * s + k, 0, evaluate=False)
    trial = model.homogeneous_lhs().subs(x, sp.exp(s * t)).doit()
    assert same(trial, char.lhs * sp.exp(s * t))


def test_characteristic_roots_eq19():
    """s1,2 = -c/(2m) ± sqrt((c/2m)² - k/m), exactly as Eq. 19 writes them."""
    root = sp.sqrt((c / (2 * m)) ** 2 - k / m)
    assert SDOF(m, c, k).characteristic_roots() == (-c / (2 * m) + root, -c / (2 * m) - root)


@pytest.mark.parametrize(
    "model",
    [SDOF(m, c, k), SDOF(m, 0, k), SDOF(m, c, 0), SDOF(1, 0, 1), SDOF(1, 1, 1), SDOF(1, 2, 1),
     SDOF(1, 3, 1), SDOF(0.5, 0.1, 2.0), SDOF(m, 2 * sp.sqrt(k * m), k)],
    ids=str,
)
def test_roots_satisfy_characteristic_equation_eqs_18_19(model):
    """Each root of Eq. 19 satisfies Eq. 18; their sum is -c/m and product k/m."""
    s1, s2 = model.characteristic_roots()
    char = model.characteristic_equation()
    for root in (s1, s2):
        assert same(char.lhs.subs(s, root), 0)
    assert same(s1 + s2, -model.damping / model.mass)
    assert same(s1 * s2, model.stiffness / model.mass)


def test_roots_give_eq21():
    """With the roots of Eq. 19, A e^{s1 t} + B e^{s2 t} (Eq. 20) is Eq. 21."""
    A, B = sp.symbols("A B")
    s1, s2 = SDOF(m, c, k).characteristic_roots()
    root = sp.sqrt((c / (2 * m)) ** 2 - k / m)
    eq21 = sp.exp(-c / (2 * m) * t) * (A * sp.exp(root * t) + B * sp.exp(-root * t))
    assert same(A * sp.exp(s1 * t) + B * sp.exp(s2 * t), eq21)


@pytest.mark.parametrize(
    "model, underdamped",
    [(SDOF(1, 0, 1), False), (SDOF(1, 1, 1), True), (SDOF(2, 4, 8), True), (SDOF(1, 2, 1), False),
     (SDOF(1, 3, 1), False), (SDOF(0.5, 0.1, 2.0), True), (SDOF(sp.Rational(1, 2), 2, 2), False)],
    ids=str,
)
def test_zeta_roots_numeric_eqs_24_25(model, underdamped):
    """(-ζ ± sqrt(ζ² - 1)) ωn (Eq. 24), or (-ζ ± i sqrt(1 - ζ²)) ωn (Eq. 25) when ζ < 1,
    equal Eq. 19 with ζ = c/cc, ωn = sqrt(k/m), in every damping case."""
    general = ((-zeta + sp.sqrt(zeta**2 - 1)) * omega_n, (-zeta - sp.sqrt(zeta**2 - 1)) * omega_n)
    oscillating = ((-zeta + sp.I * sp.sqrt(1 - zeta**2)) * omega_n,
                   (-zeta - sp.I * sp.sqrt(1 - zeta**2)) * omega_n)
    roots = model.characteristic_roots(form="zeta")
    assert roots == (oscillating if underdamped else general)
    values = model.symbol_values()
    for got, expected in zip(roots, model.characteristic_roots()):
        assert same(got.subs(values), expected)


@pytest.mark.parametrize(
    "damping, underdamped",
    [(c, False), (sp.sqrt(k * m), True), (2 * sp.sqrt(k * m), False), (3 * sp.sqrt(k * m), False),
     (0, False)],
    ids=str,
)
def test_zeta_roots_symbolic_eqs_24_25(damping, underdamped):
    """Eq. 24 (and Eq. 25 when the assumptions make ζ < 1) equals Eq. 19 symbolically."""
    model = SDOF(m, damping, k)
    roots = model.characteristic_roots(form="zeta")
    assert roots[0].has(sp.I) is underdamped
    values = model.symbol_values()
    for got, expected in zip(roots, model.characteristic_roots()):
        assert same(got.subs(values), expected)


def test_underdamped_roots_imaginary_part_is_omega_d_eq25():
    """For ζ < 1 the roots are -ζωn ± i ωd (Eq. 25)."""
    model = SDOF(m, sp.sqrt(k * m), k)
    s1, s2 = model.characteristic_roots()
    decay = model.damping_ratio * model.natural_frequency
    assert same(s1, -decay + sp.I * model.damped_frequency)
    assert same(s2, -decay - sp.I * model.damped_frequency)


def test_zeta_roots_zero_stiffness_raise_eq24():
    """With k = 0, ζ is undefined and the roots have no Eq. 24 form."""
    with pytest.raises(ModelError, match=r"^the roots have no zeta form: the stiffness is zero"):
        SDOF(m, c, 0).characteristic_roots(form="zeta")


@pytest.mark.parametrize("form", ["bad", "Zeta", None])
def test_roots_bad_form_raises_eq19(form):
    """The roots come in the forms of Eq. 19 or Eq. 24 only."""
    with pytest.raises(SymvibTypeError,
                       match=r"^form must be 'parameters' or 'zeta', got " + re.escape(repr(form))):
        SDOF(1, 1, 1).characteristic_roots(form=form)


@pytest.mark.parametrize("eq", [
    sp.Eq(sp.Symbol("m", positive=True) * coordinate("x").diff(t, 2),
          -sp.Symbol("c", positive=True) * sp.Derivative(coordinate("x") + sp.Symbol("Delta"), t)
          - sp.Symbol("k", positive=True) * coordinate("x")),
    sp.Eq(sp.Derivative(sp.Symbol("m", positive=True) * coordinate("x"), (t, 2))
          + sp.Symbol("c", positive=True) * coordinate("x").diff(t)
          + sp.Symbol("k", positive=True) * coordinate("x"), 0),
])
def test_eq15_identified_with_unevaluated_derivatives(eq):
    """Eq. 15: derivatives written unevaluated, d/dt (x + Δ), d²/dt² (m x), are carried out."""
    m_, c_, k_ = sp.symbols("m c k", positive=True)
    model = SDOF.from_equation(eq, coordinate("x"))
    assert (model.mass, model.damping, model.stiffness, model.forcing) == (m_, c_, k_, 0)


@pytest.mark.parametrize("delta, g, message", [
    (sp.Symbol("Delta", positive=True), -9.81, "gravity g must be positive, got -981/100"),
    (sp.Symbol("Delta", positive=True), 0, "gravity g must be positive, got 0"),
    (sp.I, 9.81, "static deflection must be real, got I"),
    (sp.Symbol("Delta", positive=True) * t, 9.81, "static deflection must be constant"),
    (coordinate("x"), 9.81, "static deflection must be constant"),
])
def test_eq13_deflection_form_refuses_unphysical_input(delta, g, message):
    """Eq. 13: fn = sqrt(g/Δ)/(2π) needs constant positive g and Δ."""
    from symvib import natural_frequency_from_deflection
    with pytest.raises(ModelError, match=re.escape(message)):
        natural_frequency_from_deflection(delta, g)


@pytest.mark.parametrize("mass, damping, stiffness", [
    (M, 0, K), (M, 2 * sp.sqrt(K * M), K), (1, 0, sp.expand((K + sp.I) * (K - sp.I))),
])
def test_plain_symbols_are_real_parameters_eq15(mass, damping, stiffness):
    """Eq. 15 with symbols of no assumptions: taken as real (sign open), so accepted as given."""
    model = SDOF(mass, damping, stiffness)
    assert (model.mass, model.damping, model.stiffness) == (mass, damping, stiffness)
    assert SDOF.from_equation(model.equation_of_motion(), x) == model
