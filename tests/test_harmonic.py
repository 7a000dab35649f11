"""Harmonic motion x = A sin ωt and its derivatives (seed Eqs. 1-4, Fig. 1)."""

import dataclasses

import pytest
import sympy as sp

from symvib import ModelError, SymvibTypeError, t
from symvib.harmonic import HarmonicMotion

A, w, tau = sp.symbols("A omega tau", positive=True)
a, u = sp.symbols("a u")  # no assumptions: sign unknown

# (amplitude, omega) pairs: symbolic with and without assumptions, exact numbers.
MOTIONS = [
    (A, w),
    (a, u),
    (-A, w),
    (3, 2),
    (sp.Rational(1, 4), sp.pi),
    (A, 2 * sp.pi / tau),
]


@pytest.mark.parametrize("amp, om", MOTIONS)
def test_eq1_displacement_is_A_sin_omega_t(amp, om):
    """Eq. 1: x = A sin ωt."""
    assert HarmonicMotion(amp, om).displacement == amp * sp.sin(om * t)


def test_eq1_displacement_in_terms_of_the_period():
    """Eq. 1: x = A sin(2π t/τ) when ω = 2π/τ."""
    assert HarmonicMotion(A, 2 * sp.pi / tau).displacement == A * sp.sin(2 * sp.pi * t / tau)


@pytest.mark.parametrize("amp, om", MOTIONS)
def test_eq2_period_and_frequency(amp, om):
    """Eq. 2: τ = 2π/ω and f = 1/τ = ω/(2π)."""
    motion = HarmonicMotion(amp, om)
    assert motion.period == 2 * sp.pi / om
    assert motion.frequency == om / (2 * sp.pi)
    assert sp.simplify(motion.frequency - 1 / motion.period) == 0


def test_eq2_period_of_omega_2pi_over_tau_is_tau():
    """Eq. 2: with ω = 2π/τ the period is τ."""
    assert HarmonicMotion(A, 2 * sp.pi / tau).period == tau


@pytest.mark.parametrize("amp, om", MOTIONS)
def test_eq3_velocity_is_omega_A_cos_omega_t(amp, om):
    """Eq. 3: ẋ = ωA cos ωt."""
    assert HarmonicMotion(amp, om).velocity == om * amp * sp.cos(om * t)


@pytest.mark.parametrize("amp, om", MOTIONS)
def test_eq3_velocity_leads_by_pi_over_2(amp, om):
    """Eq. 3: ẋ = ωA sin(ωt + π/2): the velocity leads the displacement by 90°."""
    motion = HarmonicMotion(amp, om)
    assert motion.velocity_lead == sp.pi / 2
    assert sp.simplify(motion.velocity - om * motion.shifted(sp.pi / 2)) == 0


@pytest.mark.parametrize("amp, om", MOTIONS)
def test_eq4_acceleration_is_minus_omega_squared_x(amp, om):
    """Eq. 4: ẍ = −ω²A sin ωt, i.e. ẍ = −ω² x."""
    motion = HarmonicMotion(amp, om)
    assert motion.acceleration == -om**2 * amp * sp.sin(om * t)
    assert motion.acceleration == -om**2 * motion.displacement


@pytest.mark.parametrize("amp, om", MOTIONS)
def test_eq4_acceleration_leads_by_pi(amp, om):
    """Eq. 4: ẍ = ω²A sin(ωt + π): the acceleration leads the displacement by 180°."""
    motion = HarmonicMotion(amp, om)
    assert motion.acceleration_lead == sp.pi
    assert sp.simplify(motion.acceleration - om**2 * motion.shifted(sp.pi)) == 0


@pytest.mark.parametrize("lead", [sp.pi / 2, sp.pi])
def test_eqs3_4_shifted_is_written_as_the_seed_writes_it(lead):
    """Eqs. 3-4: ``shifted`` keeps A sin(ωt + lead) unevaluated, as the seed prints it."""
    expr = HarmonicMotion(A, w).shifted(lead)
    (sine,) = expr.atoms(sp.sin)
    assert expr == A * sine
    assert sine.args[0] == sp.Add(w * t, lead, evaluate=False)
    assert expr.doit() == A * sp.sin(w * t + lead)


def test_eq1_floats_become_exact_rationals():
    """Eq. 1 with float inputs: 0.1 and 2.5 are taken as 1/10 and 5/2."""
    motion = HarmonicMotion(0.1, 2.5)
    assert motion.amplitude == sp.Rational(1, 10)
    assert motion.omega == sp.Rational(5, 2)
    assert motion.displacement == sp.Rational(1, 10) * sp.sin(sp.Rational(5, 2) * t)


def test_eq1_motion_is_immutable():
    """Eq. 1: a HarmonicMotion is a frozen value."""
    motion = HarmonicMotion(A, w)
    with pytest.raises(dataclasses.FrozenInstanceError):
        motion.omega = 2


@pytest.mark.parametrize(
    "amp, om, error, match",
    [
        (A, 0, ModelError, r"angular frequency omega must be positive, got 0"),
        (A, -2, ModelError, r"angular frequency omega must be positive, got -2"),
        (A, -w, ModelError, r"angular frequency omega must be positive, got -omega"),
        (A, sp.I, ModelError, r"angular frequency omega must be positive, got I"),
        (A, float("nan"), ModelError, r"angular frequency omega must be finite, got nan"),
        (A, float("inf"), ModelError, r"angular frequency omega must be finite, got inf"),
        (float("inf"), w, ModelError, r"amplitude A must be finite, got inf"),
        (0, w, ModelError, r"amplitude A must be nonzero"),
        (A * t, w, ModelError, r"amplitude A must be constant, got A\*t, which depends on t"),
        (A, w * t, ModelError, r"angular frequency omega must be constant, got omega\*t"),
        ("A", w, SymvibTypeError, r"amplitude A must be a number .* got the string 'A'"),
        (A, "omega", SymvibTypeError, r"angular frequency omega .* got the string 'omega'"),
        (A, [2], SymvibTypeError, r"angular frequency omega must be a number .* got list"),
    ],
)
def test_eq1_bad_input_raises(amp, om, error, match):
    """Eq. 1 needs a nonzero constant A and a positive constant ω."""
    with pytest.raises(error, match=match):
        HarmonicMotion(amp, om)


def test_eq3_shifted_refuses_text():
    """Eqs. 3-4: the lead of ``shifted`` is never taken from a string (no eval)."""
    with pytest.raises(SymvibTypeError, match=r"phase lead .* got the string 'pi/2'"):
        HarmonicMotion(A, w).shifted("pi/2")


def test_eq3_lead_of_a_non_harmonic_signal_raises():
    """Eqs. 3-4: a lead is found only for a harmonic of x; sin² ωt is not one."""
    with pytest.raises(ModelError, match=r"sin\(omega\*t\)\*\*2 is not a harmonic of A\*sin"):
        HarmonicMotion(A, w)._lead(sp.sin(w * t) ** 2)
