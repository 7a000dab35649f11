"""Forces and the elements that produce them: spring, damper (Eq. 14), weight
(Eq. 5), harmonic force (Eq. 29)."""

import dataclasses

import numpy as np
import pytest
import sympy as sp

from symvib import (
    Force, ModelError, SymvibTypeError, coordinate, damper, harmonic_force, spring, t, weight,
)
from symvib import FreeBody, derive, torsional_damper, torsional_spring
from symvib.forces import Damper, Spring, as_force, is_torsional
from symvib.forces import g as standard_g

x = coordinate("x")
m, c, k, g, Delta, F0, w, phi = sp.symbols("m c k g Delta F_0 omega phi", positive=True)
y = coordinate("y")

NOT_COORDINATES = [
    sp.Symbol("x"),
    "x",
    sp.Function("x")(sp.Symbol("t")),  # a different t (no real assumption)
    sp.Function("x")(2 * t),
    x.diff(t),
    x**2,                               # a deformation is linear in the coordinates
]


def test_a_spring_or_damper_acts_on_a_linear_deformation():
    """2x (a lever arm) and x_1 - x_2 (a coupling) are deformations as well as x itself."""
    x1, x2 = coordinate("x_1"), coordinate("x_2")
    k_, c_ = sp.symbols("k c", positive=True)
    assert spring(k_, 2 * x).expr == -2 * k_ * x
    assert spring(k_, x1 - x2).expr == -k_ * (x1 - x2)
    assert damper(c_, x1 - x2).expr == -c_ * (x1.diff(t) - x2.diff(t))


# --- Force ---------------------------------------------------------------

@pytest.mark.parametrize(
    "expr, expected",
    [
        (sp.Symbol("P"), sp.Symbol("P")),
        (-k * x, -k * x),
        (3, sp.Integer(3)),
        (0.1, sp.Rational(1, 10)),
        (0.1 * k, k / 10),
        (sp.Float(0.25) * x, x / 4),
        (np.float64(0.5), sp.Rational(1, 2)),
    ],
)
def test_eq6_force_is_exact(expr, expected):
    """Eq. 6: a force term of ΣF is kept exact; floats become rationals (0.1 -> 1/10)."""
    force = Force("push", expr)
    assert force.label == "push"
    assert force.expr == expected
    assert not force.expr.atoms(sp.Float)


def test_eq6_force_is_immutable():
    """Eq. 6: a Force is a frozen value; ``replace`` validates again."""
    force = Force("push", k)
    with pytest.raises(dataclasses.FrozenInstanceError):
        force.expr = 2 * k
    with pytest.raises(SymvibTypeError, match=r"force 'push' must be .* got the string 'k'"):
        dataclasses.replace(force, expr="k")
    assert dataclasses.replace(force, expr=0.5).expr == sp.Rational(1, 2)


@pytest.mark.parametrize(
    "label, expr, error, match",
    [
        ("", k, SymvibTypeError, r"a force's label must be a non-empty string, got ''"),
        (3, k, SymvibTypeError, r"a force's label must be a non-empty string, got 3"),
        ("push", "k*x", SymvibTypeError,
         r"force 'push' must be a number or a SymPy expression, got the string 'k\*x'"),
        ("push", "__import__('os')", SymvibTypeError, r"got the string"),
        ("push", sp.Eq(x, 1), SymvibTypeError, r"force 'push' must be .* got Eq\(x\(t\), 1\)"),
        ("push", True, SymvibTypeError, r"force 'push' must be .* got True"),
        ("push", [1], SymvibTypeError, r"force 'push' must be .* got list \[1\]"),
        ("push", float("nan"), ModelError, r"force 'push' must be finite, got nan"),
        ("push", float("inf"), ModelError, r"force 'push' must be finite, got inf"),
        ("push", sp.oo * k, ModelError, r"force 'push' must be finite"),
        ("push", sp.I * k, ModelError, r"^force 'push' must be real, got I\*k$"),
        ("push", sp.Symbol("P") * (1 + sp.I) + sp.I, ModelError,
         r"^force 'push' must be real, got P\*\(1 \+ I\) \+ I, whose imaginary part P \+ 1 is "
         r"not zero$"),
    ],
)
def test_eq6_force_refuses_bad_input(label, expr, error, match):
    """Eq. 6: only exact, finite expressions enter ΣF; text is never evaluated."""
    with pytest.raises(error, match=match):
        Force(label, expr)


# --- spring ------------------------------------------------------------

@pytest.mark.parametrize(
    "kk, offset, expected, stiffness, expected_offset",
    [
        (k, 0, -k * x, k, 0),
        (k, Delta, -k * (x + Delta), k, Delta),
        (k, -y, -k * (x - y), k, -y),  # a moving support
        (0.1, 0.25, -(x + sp.Rational(1, 4)) / 10, sp.Rational(1, 10), sp.Rational(1, 4)),
        (2000, 0, -2000 * x, 2000, 0),
    ],
)
def test_eq6_spring_is_minus_k_times_x_plus_offset(kk, offset, expected, stiffness, expected_offset):
    """Eq. 6: the spring pulls back with −k(Δ + x); with no offset, −kx (Hooke)."""
    force = spring(kk, x, offset=offset)
    assert isinstance(force, Spring)
    assert force.label == "spring"
    assert force.expr == expected
    assert force.stiffness == stiffness
    assert force.offset == expected_offset


def test_eq6_spring_default_offset_is_zero():
    """Eq. 6 after the shift of origin: spring(k, x) is −kx."""
    assert spring(k, x) == spring(k, x, offset=0)
    assert spring(k, x).expr == -k * x


def test_eq6_spring_is_immutable():
    """Eq. 6: a Spring is a frozen value."""
    force = spring(k, x)
    with pytest.raises(dataclasses.FrozenInstanceError):
        force.stiffness = 2 * k


def test_eq6_spring_built_directly_is_validated():
    """Eq. 6: Spring(...) built directly sympifies and checks its stiffness and offset."""
    force = Spring("spring", -x / 2, stiffness=0.5, offset=0.0)
    assert force.stiffness == sp.Rational(1, 2)
    assert force.offset == 0 and isinstance(force.offset, sp.Integer)
    with pytest.raises(SymvibTypeError, match=r"spring stiffness k must be .* the string 'k'"):
        Spring("spring", -k * x, stiffness="k")
    with pytest.raises(SymvibTypeError, match=r"spring offset must be .* the string 'D'"):
        Spring("spring", -k * x, stiffness=k, offset="D")


@pytest.mark.parametrize(
    "kk, offset, error, match",
    [
        ("k", 0, SymvibTypeError, r"spring stiffness k must be .* got the string 'k'"),
        (k, "Delta", SymvibTypeError, r"spring offset must be .* got the string 'Delta'"),
        (float("nan"), 0, ModelError, r"spring stiffness k must be finite, got nan"),
        (float("inf"), 0, ModelError, r"spring stiffness k must be finite, got inf"),
        (k, float("inf"), ModelError, r"spring offset must be finite, got inf"),
        (-k, 0, ModelError, r"spring stiffness k must be non-negative, got -k"),
        (-2, 0, ModelError, r"spring stiffness k must be non-negative, got -2"),
        (k * x, 0, ModelError,
         r"spring stiffness k must be constant, got k\*x\(t\), which depends on the "
         r"coordinate x\(t\); write a nonlinear or time-varying force as a plain expression"),
        (k * t, 0, ModelError, r"spring stiffness k must be constant, got k\*t, which depends on t"),
    ],
)
def test_eq6_spring_refuses_bad_input(kk, offset, error, match):
    """Eq. 6: k is a non-negative constant; text is never evaluated."""
    with pytest.raises(error, match=match):
        spring(kk, x, offset=offset)


@pytest.mark.parametrize("bad", NOT_COORDINATES)
def test_eq6_spring_refuses_a_non_coordinate(bad):
    """Eq. 6: the spring acts on the coordinate x(t), from symvib.coordinate."""
    with pytest.raises(SymvibTypeError, match=r"spring needs the coordinate as an applied function"):
        spring(k, bad)


# --- damper ------------------------------------------------------------

@pytest.mark.parametrize(
    "cc, expected, coefficient",
    [
        (c, -c * x.diff(t), c),
        (0.5, -x.diff(t) / 2, sp.Rational(1, 2)),
        (0, sp.Integer(0), 0),
    ],
)
def test_eq14_damper_is_minus_c_xdot(cc, expected, coefficient):
    """Eq. 14: the dashpot force has magnitude F_d = c ẋ and opposes the velocity."""
    force = damper(cc, x)
    assert isinstance(force, Damper)
    assert force.label == "damper"
    assert force.expr == expected
    assert force.coefficient == coefficient


def test_eq14_damper_is_immutable_and_validated():
    """Eq. 14: a Damper is frozen; built directly, its coefficient is checked."""
    force = damper(c, x)
    with pytest.raises(dataclasses.FrozenInstanceError):
        force.coefficient = 0
    assert Damper("damper", -x.diff(t) / 10, coefficient=0.1).coefficient == sp.Rational(1, 10)
    with pytest.raises(ModelError, match=r"damping coefficient c must be non-negative, got -1"):
        Damper("damper", x.diff(t), coefficient=-1)


@pytest.mark.parametrize(
    "cc, error, match",
    [
        ("c", SymvibTypeError, r"damping coefficient c must be .* got the string 'c'"),
        (float("nan"), ModelError, r"damping coefficient c must be finite, got nan"),
        (-c, ModelError, r"damping coefficient c must be non-negative, got -c"),
        (c * x.diff(t), ModelError,
         r"damping coefficient c must be constant, got c\*Derivative\(x\(t\), t\), which "
         r"depends on the coordinate x\(t\)"),
        (c * sp.exp(-t), ModelError, r"damping coefficient c must be constant, .* depends on t"),
    ],
)
def test_eq14_damper_refuses_bad_input(cc, error, match):
    """Eq. 14: c is a non-negative constant; text is never evaluated."""
    with pytest.raises(error, match=match):
        damper(cc, x)


@pytest.mark.parametrize("bad", NOT_COORDINATES)
def test_eq14_damper_refuses_a_non_coordinate(bad):
    """Eq. 14: ẋ needs the coordinate x(t)."""
    with pytest.raises(SymvibTypeError, match=r"damper needs the coordinate as an applied function"):
        damper(c, bad)


# --- weight ------------------------------------------------------------

@pytest.mark.parametrize(
    "mass, gravity, expected",
    [
        (m, g, m * g),
        (2, g, 2 * g),
        (m, 9.81, sp.Rational(981, 100) * m),
        (0.5, 9.81, sp.Rational(981, 200)),
    ],
)
def test_eq5_weight_is_m_g(mass, gravity, expected):
    """Eq. 5: w = m g, positive downward along x."""
    force = weight(mass, gravity)
    assert force.label == "weight"
    assert force.expr == expected


def test_eq5_weight_default_gravity_is_the_positive_symbol_g():
    """Eq. 5: without a value, g is the positive symbol g."""
    assert weight(m).expr == m * standard_g
    assert standard_g == sp.Symbol("g", positive=True)


@pytest.mark.parametrize(
    "mass, gravity, error, match",
    [
        ("m", g, SymvibTypeError, r"mass must be a number .* got the string 'm'"),
        (m, "g", SymvibTypeError, r"gravity g must be a number .* got the string 'g'"),
        (float("inf"), g, ModelError, r"mass must be finite, got inf"),
        (m, float("nan"), ModelError, r"gravity g must be finite, got nan"),
        (-m, g, ModelError, r"mass must be positive, got -m"),
        (0, g, ModelError, r"mass must be positive, got 0"),
        (m * t, g, ModelError, r"mass must be constant, got m\*t, which depends on t"),
    ],
)
def test_eq5_weight_refuses_bad_input(mass, gravity, error, match):
    """Eq. 5: w = m g needs a positive constant mass."""
    with pytest.raises(error, match=match):
        weight(mass, gravity)


# --- harmonic force ----------------------------------------------------

@pytest.mark.parametrize(
    "amplitude, omega, phase, expected",
    [
        (F0, w, 0, F0 * sp.sin(w * t)),
        (F0, w, phi, F0 * sp.sin(w * t + phi)),
        (F0, w, -phi, F0 * sp.sin(w * t - phi)),
        (10, 2.5, 0.5, 10 * sp.sin(sp.Rational(5, 2) * t + sp.Rational(1, 2))),
        (-F0, w, 0, -F0 * sp.sin(w * t)),
        (F0, w, sp.pi / 2, F0 * sp.cos(w * t)),
    ],
)
def test_eq29_harmonic_force_with_phase(amplitude, omega, phase, expected):
    """Eq. 29: the excitation F0 sin(ωt + phase); with phase 0, F0 sin ωt."""
    force = harmonic_force(amplitude, omega, phase)
    assert force.label == "harmonic force"
    assert force.expr == expected


def test_eq29_harmonic_force_default_phase_is_zero():
    """Eq. 29: the seed's forcing has no phase."""
    assert harmonic_force(F0, w) == harmonic_force(F0, w, 0)


@pytest.mark.parametrize(
    "amplitude, omega, phase, error, match",
    [
        ("F0", w, 0, SymvibTypeError, r"force amplitude F0 must be .* got the string 'F0'"),
        (F0, "omega", 0, SymvibTypeError, r"forcing frequency omega .* got the string 'omega'"),
        (F0, w, "phi", SymvibTypeError, r"forcing phase must be .* got the string 'phi'"),
        (F0, float("nan"), 0, ModelError, r"forcing frequency omega must be finite, got nan"),
        (F0, w, float("inf"), ModelError, r"forcing phase must be finite, got inf"),
        (float("-inf"), w, 0, ModelError, r"force amplitude F0 must be finite, got -inf"),
        (F0, 0, 0, ModelError, r"forcing frequency omega must be positive, got 0"),
        (F0, -w, 0, ModelError, r"forcing frequency omega must be positive, got -omega"),
        (F0, x, 0, ModelError,
         r"forcing frequency omega must be constant, got x\(t\), which depends on the coordinate"),
        (F0 * t, w, 0, ModelError, r"force amplitude F0 must be constant, got F_0\*t"),
        (F0, w, t, ModelError, r"forcing phase must be constant, got t, which depends on t"),
    ],
)
def test_eq29_harmonic_force_refuses_bad_input(amplitude, omega, phase, error, match):
    """Eq. 29: F0, ω > 0 and the phase are constants; text is never evaluated."""
    with pytest.raises(error, match=match):
        harmonic_force(amplitude, omega, phase)


# --- plain expressions as forces ----------------------------------------

@pytest.mark.parametrize(
    "value, index, expected",
    [
        (-k * x, 0, Force("F1", -k * x)),
        (3, 1, Force("F2", 3)),
        (0.25, 2, Force("F3", sp.Rational(1, 4))),
        (np.float64(2.0), 0, Force("F1", 2)),
    ],
)
def test_eq6_plain_expression_becomes_a_labelled_force(value, index, expected):
    """Eq. 6: a plain term of ΣF gets the label F1, F2, ..."""
    assert as_force(value, index=index) == expected


def test_eq6_force_passes_through_as_force():
    """Eq. 6: a Force (or Spring) is used as it is."""
    force = spring(k, x)
    assert as_force(force) is force


@pytest.mark.parametrize(
    "value, match",
    [
        ("k*x", r"force #1 must be a Force or a SymPy expression, got str 'k\*x'"),
        (True, r"force #1 must be .* got bool True"),
        (sp.Eq(x, 1), r"force #1 must be .* got Equality Eq\(x\(t\), 1\)"),
        (sp.Lt(x, 1), r"force #1 must be .* got StrictLessThan"),
        (None, r"force #1 must be .* got NoneType None"),
        (1 + 2j, r"force #1 must be .* got complex"),
        (sp.Matrix([1]), r"force #1 must be .* got MutableDenseMatrix"),
        (sp.true, r"force 'F1' must be a number or a SymPy expression, got True"),
    ],
)
def test_eq6_as_force_refuses_what_is_not_a_force(value, match):
    """Eq. 6: ΣF holds forces only: no strings, relations, booleans or None."""
    with pytest.raises(SymvibTypeError, match=match):
        as_force(value)


def test_torsional_elements_are_moments_on_an_angle():
    """-k_t (θ + offset) and -c_t θ' (DESIGN: torsional_spring, torsional_damper), labelled as
    torsional, and a body on them is derived in the words of rotation."""
    theta = coordinate("theta", angular=True)
    k_t, c_t, J, a = sp.symbols("k_t c_t J alpha", positive=True)
    spring_ = torsional_spring(k_t, theta, offset=a)
    damper_ = torsional_damper(c_t, theta)
    assert spring_.expr == -k_t * (theta + a) and spring_.stiffness == k_t
    assert damper_.expr == -c_t * theta.diff(t) and damper_.coefficient == c_t
    assert is_torsional(spring_) and is_torsional(damper_)
    assert not is_torsional(spring(k_t, theta))
    with pytest.raises(ModelError, match="torsional stiffness k_t must be non-negative, got -1"):
        torsional_spring(-1, theta)
    with pytest.raises(SymvibTypeError, match="torsional_damper needs the coordinate"):
        torsional_damper(c_t, sp.Symbol("theta"))
    steps = derive(FreeBody(J, theta, [torsional_spring(k_t, theta), damper_])).steps
    assert steps[0].title == "Moments on the free body"
    assert "moments about the axis" in steps[0].justification and "θ" in steps[0].justification
    assert steps[1].title == "Newton's second law for rotation"
    assert steps[1].relation == sp.Eq(J * theta.diff(t, 2), -c_t * theta.diff(t) - k_t * theta)
