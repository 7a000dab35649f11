"""Tests of symvib.forced: forced harmonic vibration and rotating unbalance (Eqs. 29-41).

Exact equality with the seed's forms (EQUATIONS.md), every steady state and
total response substituted back into its equation and initial conditions,
agreement with ``scipy.integrate.solve_ivp`` (amplitude and phase read off the
numeric solution), and the errors on bad input.
"""

import mpmath
import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

import symvib
import symvib.forced as forced
from symvib import (
    SDOF,
    VerificationError,
    DampingCase,
    ModelError,
    NonHarmonicForcingError,
    ResonanceError,
    SteadyState,
    SymvibError,
    SymvibTypeError,
    coordinate,
    magnification_factor,
    magnification_peak,
    models,
    phase_angle,
    r,
    t,
    unbalance_peak,
    unbalance_ratio,
    zeta,
)
from symvib.forced import (
    HarmonicResponse,
    NondimensionalForm,
    _nondimensional_steady_state,
    _response,
    _steady_state,
)
from symvib.derivation import _forced_steps as forced_steps
from symvib.free import case_model

x = coordinate("x")
m, c, k, F0, w, M, e = sp.symbols("m c k F_0 omega M e", positive=True)
me = sp.Symbol("m", positive=True)          # the eccentric mass of Fig. 10 (models.py's m)
Rat = sp.Rational
FORCED = models.forced().sdof()              # m x'' + c x' + k x = F0 sin ωt (Fig. 7)
UNBALANCE = models.unbalance().sdof()        # M x'' + c x' + k x = m e ω² sin ωt (Fig. 10)


def vanishes(expr) -> bool:
    """Whether ``expr`` is zero: trig-expanded and cancelled, else simplified."""
    expanded = sp.expand(sp.expand_trig(expr))
    return expanded == 0 or sp.cancel(sp.together(expanded)) == 0 or sp.simplify(expanded) == 0


def residual(model, expr, force=None):
    """m x'' + c x' + k x - F for the candidate ``expr`` (direct substitution).

    x'' is the derivative of x': SymPy's ``diff(t, 2)`` (which ``doit`` of the
    substituted Derivative would call) also runs signsimp and factor_terms on it.
    """
    x, velocity = model.coordinate, sp.diff(expr, t)
    lhs = model.homogeneous_lhs().xreplace({x.diff(t, 2): velocity.diff(t), x.diff(t): velocity,
                                            x: expr})
    return lhs - (model.forcing if force is None else force)


def numerically_zero(expr, digits=40) -> bool:
    """``expr`` vanishes at several rational points (all symbols positive), to ``digits``.

    Evaluated by mpmath at a fixed ``digits`` + 20 digits (SymPy's evalf of an
    expression that is zero raises its precision again and again instead).
    """
    symbols = sorted(expr.free_symbols, key=str)
    points = [[Rat(3 + 7 * i + j, 5 + i * j) for j in range(len(symbols))] for i in range(4)]
    function = sp.lambdify(symbols, expr, "mpmath")
    with mpmath.workdps(digits + 20):
        for point in points:
            if abs(function(*(mpmath.mpf(p.p) / p.q for p in point))) > 10 ** (-digits // 2):
                return False
    return True


def at_times(expr, times, digits=60) -> list:
    """``expr`` at each of the rational ``times``, by mpmath at ``digits`` digits."""
    function = sp.lambdify(t, expr, "mpmath")
    with mpmath.workdps(digits):
        return [function(mpmath.mpf(time.p) / time.q) for time in times]


def same_angle(a, b) -> bool:
    """Two angles are equal: same sine and same cosine."""
    return vanishes(sp.sin(a) - sp.sin(b)) and vanishes(sp.cos(a) - sp.cos(b))


# --- Eq. 29-34: the forced model and its steady state -------------------------


def test_eq29_forced_model_from_the_free_body():
    """Eq. 29: Fig. 7 gives m x'' + c x' + k x = F0 sin ωt."""
    assert (FORCED.mass, FORCED.damping, FORCED.stiffness) == (m, c, k)
    assert FORCED.forcing == F0 * sp.sin(w * t)
    eq = FORCED.equation_of_motion()
    assert sp.expand(eq.lhs - eq.rhs - (m * x.diff(t, 2) + c * x.diff(t) + k * x
                                         - F0 * sp.sin(w * t))) == 0


def test_eq30_steady_state_is_x_sin_wt_minus_phi():
    """Eq. 30: x_p = X sin(ωt − φ), exactly, with X and φ of Eqs. 31-32."""
    ss = FORCED.steady_state()
    assert isinstance(ss, SteadyState) and ss == _steady_state(FORCED)
    assert ss.expression == ss.amplitude * sp.sin(w * t - ss.phase)
    assert (ss.frequency, ss.force_amplitude, ss.force_phase) == (w, F0, 0)
    assert vanishes(residual(FORCED, ss.expression))


def test_eq31_amplitude_exactly_the_seed_form():
    """Eq. 31: X = F0 / sqrt((k − mω²)² + (cω)²)."""
    assert FORCED.steady_state().amplitude == F0 / sp.sqrt((k - m * w**2) ** 2 + (c * w) ** 2)


def test_eq32_phase_is_atan2_of_the_seed_tangent():
    """Eq. 32: φ = tan⁻¹(cω/(k − mω²)), read in [0, π] (atan2)."""
    phase = FORCED.steady_state().phase
    assert phase == sp.atan2(c * w, k - m * w**2)
    assert sp.simplify(sp.tan(phase) - c * w / (k - m * w**2)) == 0


def test_eq33_amplitude_divided_by_k():
    """Eq. 33: X = (F0/k) / sqrt((1 − mω²/k)² + (cω/k)²)."""
    seed = (F0 / k) / sp.sqrt((1 - m * w**2 / k) ** 2 + (c * w / k) ** 2)
    assert sp.simplify(FORCED.steady_state().amplitude - seed) == 0


def test_eq34_tangent_divided_by_k():
    """Eq. 34: tan φ = (cω/k) / (1 − mω²/k)."""
    seed = (c * w / k) / (1 - m * w**2 / k)
    assert sp.simplify(sp.tan(FORCED.steady_state().phase) - seed) == 0


@pytest.mark.parametrize("omega, expected", [
    (1, sp.atan(Rat(1, 3))),               # below resonance: the principal value
    (2, sp.pi / 2),                        # at ω = ωn: 90°
    (3, sp.pi - sp.atan(Rat(3, 5))),       # above: beyond 90°
    (100, sp.pi - sp.atan(Rat(100, 9996))),
])
def test_eq32_phase_runs_from_0_through_90_degrees_to_180(omega, expected):
    """Eq. 32 (Fig. 9): m = 1, c = 1, k = 4: φ in [0, π], π/2 at resonance."""
    ss = SDOF(1, 1, 4, 5 * sp.sin(omega * t)).steady_state()
    assert ss.phase == expected
    assert 0 <= ss.phase <= sp.pi
    assert vanishes(ss.amplitude - 5 / sp.sqrt((4 - omega**2) ** 2 + omega**2))


@pytest.mark.parametrize("forcing, expression", [
    # F0 cos ωt: x_p = X cos(ωt − φ)
    (3 * sp.cos(t), 3 * sp.sqrt(10) / 10 * sp.cos(t - sp.atan(Rat(1, 3)))),
    # F0 sin(ωt + ψ): x_p = X sin(ωt + ψ − φ)
    (3 * sp.sin(t + 1), 3 * sp.sqrt(10) / 10 * sp.sin(t + 1 - sp.atan(Rat(1, 3)))),
    # a negative amplitude is the force turned by π
    (-3 * sp.sin(t), 3 * sp.sqrt(10) / 10 * sp.sin(t + sp.pi - sp.atan(Rat(1, 3)))),
    # a constant force: the static deflection F/k
    (8, 2),
])
def test_eq30_other_harmonic_forms(forcing, expression):
    """Eq. 30 for F0 cos ωt, a phase ψ, a negative F0 and a constant (m=1, c=1, k=4)."""
    model = SDOF(1, 1, 4, forcing)
    ss = model.steady_state()
    assert vanishes(ss.expression - expression)
    assert vanishes(residual(model, ss.expression))


def test_eq30_sum_of_harmonics_superposes():
    """Eq. 30 by superposition: one component per frequency, plus the static part."""
    model = SDOF(2, 3, 5, 7 * sp.sin(2 * t) + sp.cos(3 * t) + 1 + 4 * sp.cos(2 * t))
    ss = model.steady_state()
    assert [part.frequency for part in ss.components] == [2, 3]
    assert ss.static == Rat(1, 5)
    two = ss.components[0]
    assert two.force_amplitude == sp.sqrt(65)                  # 7 sin 2t + 4 cos 2t
    assert vanishes(two.force - 7 * sp.sin(2 * t) - 4 * sp.cos(2 * t))
    assert vanishes(ss.expression - ss.static - sum(p.expression for p in ss.components))
    assert vanishes(residual(model, ss.expression))
    for part in ss.components:
        assert isinstance(part, HarmonicResponse)
        assert vanishes(residual(model, part.expression, part.force))


@pytest.mark.parametrize("forcing, static, frequencies", [
    (sp.sin(t) ** 2, Rat(1, 2), [2]),
    (sp.sin(t) * sp.cos(3 * t), 0, [2, 4]),
    (sp.sin(2 * t) ** 3, 0, [2, 6]),
    (sp.sin(t) * sp.cos(t), 0, [2]),
    (sp.sin(t) ** 2 * sp.cos(t) ** 2, Rat(1, 8), [4]),
])
def test_eq30_products_of_sines_are_sums_of_harmonics(forcing, static, frequencies):
    """Eq. 30: powers and products of sinusoids are rewritten as harmonics first."""
    model = SDOF(1, 1, 1, forcing)
    ss = model.steady_state()
    assert ss.static == static
    assert [p.frequency for p in ss.components] == frequencies
    assert vanishes(residual(model, ss.expression))


def test_eq30_symbolic_phase_and_cosine():
    """Eq. 30 with symbols: F0 sin(ωt + ψ) and F0 cos ωt."""
    psi = sp.Symbol("psi", real=True)
    ss = FORCED.replace(forcing=F0 * sp.sin(w * t + psi)).steady_state()
    assert ss.expression == ss.amplitude * sp.sin(w * t + psi - ss.phase)
    cosine = FORCED.replace(forcing=F0 * sp.cos(w * t))
    ss = cosine.steady_state()
    assert ss.expression == ss.amplitude * sp.cos(w * t - ss.phase)
    assert vanishes(residual(cosine, ss.expression))


def test_eq31_undamped_symbolic_frequency_holds_off_resonance():
    """Eq. 31 with c = 0: X = F0/|k − mω²|, valid for ω ≠ ωn (stated in .condition)."""
    model = SDOF(m, 0, k, F0 * sp.sin(w * t))
    ss = model.steady_state()
    assert ss.amplitude == F0 / sp.Abs(k - m * w**2)
    assert ss.condition == sp.Ne(w, sp.sqrt(k / m))
    assert ss.expression == F0 * sp.sin(w * t) / (k - m * w**2)
    assert vanishes(residual(model, ss.expression))
    maybe = sp.Symbol("c", nonnegative=True)
    assert model.replace(damping=maybe).steady_state().condition == sp.Or(
        sp.Ne(maybe, 0), sp.Ne(w, sp.sqrt(k / m)))
    assert FORCED.steady_state().condition is sp.true


def test_steady_state_of_an_unforced_model_is_zero():
    """Eq. 30 with F0 = 0: nothing to respond to."""
    ss = SDOF(1, 1, 1).steady_state()
    assert ss.expression == 0 and ss.components == ()


def test_steady_state_latex():
    """Eq. 30-32 shown for a notebook."""
    latex = FORCED.steady_state()._repr_latex_()
    assert latex.startswith("$\\displaystyle x_{p}(t) = ") and "X = " in latex
    assert "\\phi" in latex
    part = FORCED.steady_state().components[0]
    assert part._repr_latex_() == (f"$\\displaystyle X = {sp.latex(part.amplitude)},\\quad "
                                   f"\\phi = {sp.latex(part.phase)}$")
    form = FORCED.nondimensional_steady_state()
    assert form._repr_latex_().startswith("$\\displaystyle X = ")


# --- Eq. 35-36: the nondimensional forms -------------------------------------


def test_eq35_magnification_factor_exact():
    """Eq. 35: Xk/F0 = 1 / sqrt((1 − r²)² + (2ζr)²), 1 − r² written (1 − r)(1 + r)."""
    curve = magnification_factor(r, zeta)
    assert curve == 1 / sp.sqrt(((1 - r) * (1 + r)) ** 2 + (2 * zeta * r) ** 2)
    # the radicand is the seed's, exactly
    assert sp.expand(curve**-2) == sp.expand((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


def test_eq36_phase_angle_exact():
    """Eq. 36: tan φ = 2ζr/(1 − r²), φ = atan2(2ζr, 1 − r²) with 1 − r² as (1 − r)(1 + r)."""
    assert phase_angle(r, zeta) == sp.atan2(2 * zeta * r, (1 - r) * (1 + r))
    y, x_ = phase_angle(r, zeta).args
    assert y == 2 * zeta * r and sp.expand(x_) == 1 - r**2
    assert sp.simplify(sp.tan(phase_angle(r, zeta)) - 2 * zeta * r / (1 - r**2)) == 0


@pytest.mark.parametrize("ratio, z, magnification, phase", [
    (0, Rat(1, 10), 1, 0),
    (1, Rat(1, 10), 5, sp.pi / 2),
    (Rat(1, 2), 0, Rat(4, 3), 0),
    (2, 0, Rat(1, 3), sp.pi),
    (0.5, 0.25, 1 / sp.sqrt(Rat(9, 16) + Rat(1, 16)), sp.atan(Rat(1, 3))),
    (3, 1, 1 / sp.sqrt(64 + 36), sp.pi - sp.atan(Rat(3, 4))),
])
def test_eq35_eq36_values(ratio, z, magnification, phase):
    """Eqs. 35-36 at numbers (floats taken as exact rationals)."""
    assert vanishes(magnification_factor(ratio, z) - magnification)
    assert phase_angle(ratio, z) == phase
    assert 0 <= phase_angle(ratio, z) <= sp.pi


def test_eq35_model_amplitude_in_r_and_zeta_equals_the_dimensional_one():
    """Eqs. 33, 35: the model's X rewritten in r = ω/ωn and ζ, and back."""
    form = FORCED.nondimensional_steady_state()
    assert isinstance(form, NondimensionalForm)
    assert form.static_deflection == F0 / k
    assert form.magnification == magnification_factor(r, zeta)
    assert form.amplitude == F0 / k * magnification_factor(r, zeta)
    assert form.values == {r: w / FORCED.natural_frequency, zeta: FORCED.damping_ratio}
    ss = FORCED.steady_state()
    assert sp.simplify(form.amplitude.subs(form.values) - ss.amplitude) == 0
    assert sp.simplify(ss.amplitude * k / F0 - form.magnification.subs(form.values)) == 0


def test_eq36_model_phase_in_r_and_zeta_equals_the_dimensional_one():
    """Eqs. 34, 36: cω/k = 2ζr and mω²/k = r², so the two phases are one angle."""
    form = FORCED.nondimensional_steady_state()
    assert form.phase == phase_angle(r, zeta)
    assert same_angle(form.phase.subs(form.values), FORCED.steady_state().phase)


@pytest.mark.parametrize("params", [(1, Rat(1, 5), 4, 1), (2, 3, 5, 3), (1, 0, 4, 1), (3, 6, 3, 7)])
def test_eq35_eq36_numeric_models(params):
    """Eqs. 35-36 for numeric models: X k/F0 and φ equal the curves at r, ζ."""
    mass, damping, stiffness, omega = params
    model = SDOF(mass, damping, stiffness, 2 * sp.sin(omega * t))
    ss, form = model.steady_state(), model.nondimensional_steady_state()
    ratio, z = form.values[r], form.values[zeta]
    assert vanishes(ss.amplitude * stiffness / 2 - magnification_factor(ratio, z))
    assert same_angle(ss.phase, phase_angle(ratio, z))


def test_eq35_peak_of_the_magnification_factor():
    """Eq. 35 peaks at r = sqrt(1 − 2ζ²) with 1/(2ζ sqrt(1 − ζ²)), for ζ < 1/√2."""
    peak = magnification_peak(zeta)
    assert peak.ratio == sp.sqrt(1 - 2 * zeta**2)
    assert peak.value == 1 / (2 * zeta * sp.sqrt(1 - zeta**2))
    assert peak.condition == sp.And(zeta > 0, zeta < 1 / sp.sqrt(2))
    curve = magnification_factor(r, zeta)
    for z in (Rat(1, 20), Rat(1, 5), Rat(7, 10)):
        at = magnification_peak(z)
        assert vanishes(sp.diff(curve, r).subs({r: at.ratio, zeta: z}))
        assert vanishes(curve.subs({r: at.ratio, zeta: z}) - at.value)
        grid = [curve.subs({r: Rat(i, 100), zeta: z}) for i in range(0, 300, 7)]
        assert max(float(v) for v in grid) <= float(at.value) * (1 + 1e-12)
    assert "$" in peak._repr_latex_()


def test_eq40_peak_of_the_unbalance_ratio():
    """Eq. 40 peaks at r = 1/sqrt(1 − 2ζ²), above resonance (the Fig. 11 remark)."""
    peak = unbalance_peak(zeta)
    assert peak.ratio == 1 / sp.sqrt(1 - 2 * zeta**2)
    assert peak.value == 1 / (2 * zeta * sp.sqrt(1 - zeta**2))
    curve = unbalance_ratio(r, zeta)
    for z in (Rat(1, 15), Rat(3, 10)):
        at = unbalance_peak(z)
        assert at.ratio > 1
        assert vanishes(sp.diff(curve, r).subs({r: at.ratio, zeta: z}))
        assert vanishes(curve.subs({r: at.ratio, zeta: z}) - at.value)


@pytest.mark.parametrize("peak, falls", [
    (magnification_peak, "falls monotonically"), (unbalance_peak, "rises monotonically")])
@pytest.mark.parametrize("z", [sp.sqrt(2) / 2, Rat(4, 5), 2])
def test_no_peak_at_or_above_one_over_root_two(peak, falls, z):
    """Eqs. 35, 40: no resonance peak for ζ >= 1/√2."""
    with pytest.raises(ModelError, match=f"no resonance peak for zeta = .* {falls}"):
        peak(z)


@pytest.mark.parametrize("peak", [magnification_peak, unbalance_peak])
def test_peak_of_an_undamped_system_is_unbounded(peak):
    """Eqs. 35, 40 at ζ = 0: unbounded at r = 1."""
    with pytest.raises(ResonanceError, match="no finite peak: the .* is unbounded at r = 1"):
        peak(0)
    with pytest.raises(ModelError, match=r"^damping ratio zeta must be non-negative, got -1/10$"):
        peak(-Rat(1, 10))


# --- Eq. 37-41: rotating unbalance --------------------------------------------


def test_eq37_unbalance_equation_of_motion():
    """Eq. 37: (M − m) x'' + m (x + e sin ωt)'' = −kx − cx' gives M x'' + c x' + kx = m e ω² sin ωt."""
    assert (UNBALANCE.mass, UNBALANCE.damping, UNBALANCE.stiffness) == (M, c, k)
    assert UNBALANCE.forcing == me * e * w**2 * sp.sin(w * t)


def test_eq38_unbalance_amplitude():
    """Eq. 38: X = m e ω² / sqrt((k − Mω²)² + (cω)²)."""
    ss = UNBALANCE.steady_state()
    assert ss.amplitude == me * e * w**2 / sp.sqrt((k - M * w**2) ** 2 + (c * w) ** 2)
    assert ss.force_amplitude == me * e * w**2
    assert vanishes(residual(UNBALANCE, ss.expression))


def test_eq39_unbalance_phase():
    """Eq. 39: tan φ = cω / (k − Mω²), φ in [0, π]."""
    phase = UNBALANCE.steady_state().phase
    assert phase == sp.atan2(c * w, k - M * w**2)
    assert sp.simplify(sp.tan(phase) - c * w / (k - M * w**2)) == 0


def test_eq40_unbalance_ratio():
    """Eq. 40: M X/(m e) = r² / sqrt((1 − r²)² + (2ζr)²), in the model and back."""
    curve = unbalance_ratio(r, zeta)
    assert curve == r**2 / sp.sqrt(((1 - r) * (1 + r)) ** 2 + (2 * zeta * r) ** 2)
    assert sp.expand((r**2 / curve) ** 2) == sp.expand((1 - r**2) ** 2 + (2 * zeta * r) ** 2)
    form = UNBALANCE.nondimensional_steady_state()
    assert form.static_deflection == me * e * r**2 / M
    assert sp.simplify(form.amplitude * M / (me * e) - unbalance_ratio(r, zeta)) == 0
    assert sp.simplify(form.amplitude.subs(form.values) - UNBALANCE.steady_state().amplitude) == 0
    assert unbalance_ratio(1, zeta) == 1 / (2 * zeta)
    assert sp.limit(unbalance_ratio(r, Rat(1, 10)), r, sp.oo) == 1


def test_eq41_unbalance_phase_nondimensional():
    """Eq. 41: tan φ = 2ζr/(1 − r²), the same angle as Eq. 39."""
    form = UNBALANCE.nondimensional_steady_state()
    assert form.phase == phase_angle(r, zeta)
    assert same_angle(form.phase.subs(form.values), UNBALANCE.steady_state().phase)


def test_eq38_numeric_unbalance_solve_ivp():
    """Eqs. 37-40 numerically: M = 10, m e = 1/10, k = 1000, c = 20 (ζ = 0.1), ω = 12."""
    model = models.unbalance().sdof().subs({"M": 10, "m": 1, "e": Rat(1, 10), "k": 1000,
                                            "c": 20, "omega": 12})
    ss = model.steady_state()
    amplitude, phase = _fit_steady(model, 12, t_end=45.0)
    assert_allclose(amplitude, float(ss.amplitude), rtol=1e-6)
    assert_allclose(phase, float(ss.phase), rtol=1e-6)
    ratio = 12 / float(model.natural_frequency)
    assert_allclose(10 * amplitude / 0.1, float(unbalance_ratio(ratio, Rat(1, 10))),
                    rtol=1e-6)


# --- the total response --------------------------------------------------------


RESPONSE_CASES = [
    # (m, c, k, forcing, case)
    (1, Rat(1, 5), 4, 3 * sp.sin(t), DampingCase.UNDERDAMPED),
    (1, Rat(1, 5), 4, 3 * sp.cos(2 * t), DampingCase.UNDERDAMPED),
    (1, 4, 4, 3 * sp.sin(t + 1), DampingCase.CRITICALLY_DAMPED),
    (1, 5, 4, 3 * sp.sin(3 * t) + 2, DampingCase.OVERDAMPED),
    (1, 0, 4, 3 * sp.sin(t), DampingCase.UNDAMPED),
    (1, 0, 4, 3 * sp.sin(2 * t), DampingCase.UNDAMPED),          # at resonance: secular
    (2, 0, 8, sp.cos(2 * t) + sp.sin(5 * t), DampingCase.UNDAMPED),
    (1, 0, 0, 3 * sp.sin(t) + 1, DampingCase.UNDAMPED),          # no spring: t² drift
    (1, 2, 0, 1, DampingCase.OVERDAMPED),                         # no spring: t/c drift
]


@pytest.mark.parametrize("mass, damping, stiffness, forcing, case", RESPONSE_CASES)
def test_response_satisfies_the_ode_and_initial_conditions(mass, damping, stiffness, forcing,
                                                           case):
    """Eqs. 29, 10, 26-28: the total response, substituted back (ODE, x(0), x'(0))."""
    model = SDOF(mass, damping, stiffness, forcing)
    x0, v0 = Rat(1, 2), -3
    total = model.response(x0, v0).rhs
    assert model.damping_case() is case
    assert vanishes(residual(model, total))
    assert total.subs(t, 0) == x0 or vanishes(total.subs(t, 0) - x0)
    assert vanishes(sp.diff(total, t).subs(t, 0) - v0)
    assert not total.has(sp.nan, sp.zoo, sp.oo)


def test_response_at_undamped_resonance_is_secular():
    """Eq. 29 with c = 0 at ω = ωn: x = x0 cos + (v0 + F0/(2mωn))/ωn sin − F0 t cos ωn t/(2mωn)."""
    wn = sp.sqrt(k / m)
    model = SDOF(m, 0, k, F0 * sp.sin(wn * t))
    total = model.response(1, 0).rhs
    secular = -F0 * t * sp.cos(wn * t) / (2 * m * wn)
    expected = sp.cos(wn * t) + F0 / (2 * m * wn**2) * sp.sin(wn * t) + secular
    assert vanishes(total - expected)
    with pytest.raises(ResonanceError, match="driven at its natural frequency .* use SDOF.response"):
        model.steady_state()


def test_response_symbolic_frequency_undamped_piecewise():
    """Eq. 29 with c = 0 and a symbolic ω: a Piecewise whose first branch is ω = ωn."""
    model = SDOF(m, 0, k, F0 * sp.sin(w * t))
    total = model.response(0, 0).rhs
    assert isinstance(total, sp.Piecewise)
    (secular, at), (regular, rest) = total.args
    wn = sp.sqrt(k / m)
    assert at == sp.Eq(w, wn) and rest is sp.true
    assert secular.has(t * sp.cos(wn * t))
    assert vanishes(residual(model.replace(forcing=F0 * sp.sin(wn * t)), secular))
    # the off-resonance branch is the textbook F0/(k − mω²) (sin ωt − (ω/ωn) sin ωn t),
    # written in beats so that it is finite at ω = ωn, where it is the secular branch
    textbook = F0 / (k - m * w**2) * (sp.sin(w * t) - w / wn * sp.sin(wn * t))
    assert numerically_zero(regular - textbook)
    assert numerically_zero(residual(model, regular))
    assert vanishes(regular.subs(w, wn) - secular)


def test_response_near_undamped_resonance_evaluates_accurately():
    """Eq. 29, c = 0: an evaluator of the Piecewise is finite and accurate at and near ω = ωn.

    No floating-point warning (they are errors in this suite); agreement with the
    textbook form evaluated by mpmath at 50 digits, to 1e-12 relative.
    """
    model = SDOF(1, 0, 4, 3 * sp.sin(w * t))
    total = model.response(Rat(1, 2), 0).rhs
    f = sp.lambdify((w, t), total, "numpy")
    omegas = 2 * (1 + np.array([-1e-3, -1e-9, -1e-13, 0.0, 1e-13, 1e-9, 1e-3]))
    times = np.array([0.0, 0.7, 13.0, 151.0])
    got = f(omegas[:, None], times[None, :])
    textbook = (sp.cos(2 * t) / 2 + 3 / (4 - w**2) * (sp.sin(w * t) - w / 2 * sp.sin(2 * t)))
    at_resonance = sp.cos(2 * t) / 2 + 3 * sp.sin(2 * t) / 8 - 3 * t * sp.cos(2 * t) / 4
    for i, omega in enumerate(omegas):
        for j, time in enumerate(times):
            exact_w = sp.Float(omega, 30)   # the float the evaluator saw, exactly
            value = (at_resonance.subs(t, time) if omega == 2
                     else textbook.subs({w: exact_w, t: sp.Float(time, 30)}))
            want = float(sp.N(value, 50))
            assert_allclose(got[i, j], want, rtol=1e-12, atol=1e-12 * (1 + time))


def test_response_case_undecided_is_a_piecewise_over_cases():
    """Eqs. 26-29: symbolic c gives one branch per damping case, each verified."""
    total = FORCED.response(0, 0).rhs
    assert isinstance(total, sp.Piecewise)
    conditions = [cond for _, cond in total.args]
    cases = FORCED.case_conditions()
    assert conditions == [cases[DampingCase.UNDERDAMPED], cases[DampingCase.CRITICALLY_DAMPED],
                          cases[DampingCase.OVERDAMPED]]
    for (expr, _), case in zip(total.args, (DampingCase.UNDERDAMPED,
                                             DampingCase.CRITICALLY_DAMPED,
                                             DampingCase.OVERDAMPED)):
        exact = case_model(FORCED, case)
        assert sp.simplify(expr.subs(t, 0)) == 0
        assert vanishes(residual(exact, expr))


def test_response_with_possibly_zero_damping_includes_resonance():
    """Eq. 29: c >= 0 and symbolic ω: the undamped resonance is the first branch."""
    cn = sp.Symbol("c", nonnegative=True)
    total = SDOF(m, cn, k, F0 * sp.sin(w * t)).response(0, 0).rhs
    first = total.args[0][1]
    assert first == sp.And(sp.Eq(cn, 0), sp.Eq(w, sp.sqrt(k / m)))
    assert len(total.args) == 5


def test_response_chosen_case_and_default_initial_conditions():
    """Eq. 26 + 30: case= picks the branch; x0, v0 default to symbols."""
    underdamped = FORCED.response(case="underdamped")
    x0, v0 = sp.symbols("x_0 v_0", real=True)
    assert underdamped.lhs == x
    assert vanishes(underdamped.rhs.subs(t, 0) - x0)
    assert vanishes(sp.diff(underdamped.rhs, t).subs(t, 0) - v0)
    assert underdamped == _response(FORCED, case=DampingCase.UNDERDAMPED)


def test_response_of_an_unforced_model_is_the_free_response():
    """Eq. 26: no forcing, the total response is the free one."""
    model = SDOF(1, 1, 1)
    assert vanishes(model.response(1, 0).rhs - model.free_response(1, 0).rhs)


# --- numeric agreement with solve_ivp -----------------------------------------


def _integrate(model, x0, v0, t_end, t_eval):
    m_, c_, k_ = (float(v) for v in (model.mass, model.damping, model.stiffness))
    force = sp.lambdify(t, model.forcing, "math")          # scalar times: math, not numpy

    def rhs(time, y):
        return [y[1], (force(time) - c_ * y[1] - k_ * y[0]) / m_]

    done = solve_ivp(rhs, (0, t_end), [x0, v0], method="DOP853", rtol=1e-12, atol=1e-14,
                     t_eval=t_eval)
    assert done.success
    return done.y[0]


def _fit_steady(model, omega, t_end):
    """Amplitude and lag read off the numeric solution over its last ten periods."""
    period = 2 * np.pi / omega
    times = np.linspace(t_end - 10 * period, t_end, 2001)
    values = _integrate(model, 0.0, 0.0, t_end, times)
    basis = np.column_stack([np.sin(omega * times), np.cos(omega * times)])
    (a, b), *_ = np.linalg.lstsq(basis, values, rcond=None)
    return np.hypot(a, b), np.arctan2(-b, a)          # x = X sin(ωt − φ)


NUMERIC = [
    # (m, c, k, F0, omega, t_end): ζ = c/(2 sqrt(km))
    (1, Rat(2, 5), 4, 3, 1, 160.0),        # ζ = 0.1, below resonance
    (1, Rat(2, 5), 4, 3, 2, 160.0),        # at resonance
    (1, Rat(2, 5), 4, 3, 5, 160.0),        # above
    (2, 8, 8, 1, 3, 40.0),                 # critically damped
    (1, 10, 4, 2, Rat(3, 2), 80.0),        # overdamped (ζ = 2.5)
]


@pytest.mark.parametrize("mass, damping, stiffness, amplitude, omega, t_end", NUMERIC)
def test_steady_amplitude_and_phase_match_solve_ivp(mass, damping, stiffness, amplitude, omega,
                                                    t_end):
    """Eqs. 31-32 against the integrated ODE, after the transient dies (rtol 1e-6)."""
    model = SDOF(mass, damping, stiffness, amplitude * sp.sin(omega * t))
    ss = model.steady_state()
    X, phi = _fit_steady(model, float(omega), t_end)
    assert_allclose(X, float(ss.amplitude), rtol=1e-6)
    assert_allclose(phi, float(ss.phase), rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("mass, damping, stiffness, forcing", [
    (1, Rat(2, 5), 4, 3 * sp.sin(t) + sp.cos(3 * t)),
    (1, 4, 4, 3 * sp.sin(2 * t + 1)),
    (1, 0, 4, 3 * sp.sin(2 * t)),                     # undamped resonance: secular growth
    (1, 0, 4, 3 * sp.sin(t)),
])
def test_total_response_matches_solve_ivp(mass, damping, stiffness, forcing):
    """Eqs. 26-30: the closed-form total response equals the integrated ODE (atol 1e-8)."""
    model = SDOF(mass, damping, stiffness, forcing)
    times = np.linspace(0, 30, 601)
    closed = sp.lambdify(t, model.response(Rat(1, 2), -1).rhs, "numpy")(times)
    numeric = _integrate(model, 0.5, -1.0, 30.0, times)
    assert_allclose(numeric, closed, rtol=1e-8, atol=1e-8)


# --- derivation rows and the public surface ------------------------------------


def test_forced_steps_cite_the_lecture_note():
    """Eqs. 30-32, 35-36 for Fig. 7; Eqs. 38-41 for Fig. 10."""
    rows = forced_steps(FORCED)
    assert [row[3] for row in rows] == ["Eq. 31", "Eq. 32", "Eq. 30", "Eq. 35", "Eq. 36"]
    assert rows[0][1] == sp.Eq(sp.Symbol("X"), FORCED.steady_state().amplitude)
    rows = forced_steps(UNBALANCE)
    assert [row[3] for row in rows] == ["Eq. 38", "Eq. 39", "Eq. 30", "Eq. 40", "Eq. 41"]
    assert sp.simplify(rows[3][1].rhs - unbalance_ratio(r, zeta)) == 0   # shown with 1 - r²
    assert forced_steps(SDOF(1, 1, 1)) == []
    assert [row[0] for row in forced_steps(SDOF(1, 1, 1, sp.sin(t) + sp.sin(2 * t)))] == [
        "Steady-state response"]


def test_public_names():
    """DESIGN.md: the forced-vibration names exist at the top level."""
    for name in ("SteadyState", "magnification_factor", "phase_angle", "unbalance_ratio",
                 "magnification_peak", "unbalance_peak", "NonHarmonicForcingError",
                 "ResonanceError"):
        assert name in symvib.__all__ and hasattr(symvib, name)
    assert issubclass(NonHarmonicForcingError, ModelError)
    assert issubclass(ResonanceError, ValueError) and issubclass(ResonanceError, SymvibError)


def test_results_are_immutable():
    """Frozen result objects."""
    ss = FORCED.steady_state()
    with pytest.raises(AttributeError):
        ss.static = 1
    with pytest.raises(AttributeError):
        ss.components[0].amplitude = 1


# --- bad input and edges --------------------------------------------------------


@pytest.mark.parametrize("forcing, term", [
    (sp.exp(-t), r"exp\(-t\)"),
    (t * sp.sin(t), r"t\*sin\(t\)"),
    (t**2, r"t\*\*2"),
    (sp.sin(t**2), r"sin\(t\*\*2\)"),
    (sp.exp(-t) * sp.sin(t) + sp.sin(t), r"exp\(-t\)\*sin\(t\)"),
    (sp.Heaviside(t), r"Heaviside\(t\)"),
    (sp.exp(t) * sp.sin(t) ** 2, r"exp\(t\)\*sin\(t\)\*\*2"),     # named as written
])
def test_non_harmonic_forcing_is_named(forcing, term):
    """Eq. 29 needs a harmonic force: anything else raises NonHarmonicForcingError."""
    model = SDOF(1, 1, 1, forcing)
    with pytest.raises(NonHarmonicForcingError, match=f"the term {term}.* is not harmonic"):
        model.steady_state()
    if forcing.has(sp.Heaviside):           # a switched load: the Laplace route (transient)
        response = model.response(0, 0).rhs
        assert sp.simplify(response - (1 - sp.exp(-t / 2) * (
            sp.cos(sp.sqrt(3) * t / 2) + sp.sin(sp.sqrt(3) * t / 2) / sp.sqrt(3)))) == 0
        return
    with pytest.raises(NonHarmonicForcingError, match="Duhamel"):
        model.response(0, 0)


def test_undamped_resonance_has_no_steady_state():
    """Eq. 31 at ζ = 0, ω = ωn: a clear error pointing to response()."""
    with pytest.raises(ResonanceError, match=r"omega = 2 = omega_n.*use SDOF.response\(\)"):
        SDOF(1, 0, 4, 3 * sp.sin(2 * t)).steady_state()


@pytest.mark.parametrize("function", [magnification_factor, phase_angle, unbalance_ratio])
def test_curves_at_zeta_zero_r_one(function):
    """Eqs. 35, 36, 40 at ζ = 0, r = 1: unbounded / undefined."""
    with pytest.raises(ResonanceError, match=r"zeta = 0\) at resonance \(r = 1\)"):
        function(1, 0)
    with pytest.raises(ResonanceError, match="SDOF.response"):
        function(1.0, 0.0)


@pytest.mark.parametrize("function", [magnification_factor, phase_angle, unbalance_ratio])
@pytest.mark.parametrize("ratio, z, message", [
    (-1, Rat(1, 10), "frequency ratio r must be non-negative, got -1"),
    (2, -Rat(1, 10), "damping ratio zeta must be non-negative, got -1/10"),
    (sp.I, Rat(1, 10), "frequency ratio r must be real, got I"),
])
def test_curves_reject_negative_or_complex_ratios(function, ratio, z, message):
    """Eqs. 35, 36, 40 need r >= 0 and ζ >= 0."""
    with pytest.raises(ModelError, match=message):
        function(ratio, z)


def test_curves_take_exact_input_only():
    """Eqs. 35-36: strings are refused (sympify_strict), floats made exact."""
    with pytest.raises(SymvibTypeError, match="frequency ratio r must be a number"):
        magnification_factor("r", 0)
    assert magnification_factor(0.5, 0) == Rat(4, 3)


@pytest.mark.parametrize("forcing, message", [
    (3 * sp.sin(sp.Symbol("w", negative=True) * t),
     r"^the frequency of the forcing term 3\*sin\(t\*w\) must be positive, got w$"),
    (3 * sp.sin(sp.Symbol("w", real=True) * t), "cannot tell that the frequency w .* is positive"),
    (3 * sp.sin(sp.Symbol("w", nonnegative=True) * t), r"omega = 0 is a static load"),
    (3 * sp.cos(sp.Symbol("w", imaginary=True) * t),       # cos(i a t) = cosh(a t) is real
     r"^the frequency of the forcing term 3\*cos\(t\*w\) must be real, got w$"),
])
def test_frequency_must_be_positive(forcing, message):
    """Eq. 29: ω > 0; a negative, complex, zero-able or undecided ω is refused."""
    model = SDOF(1, 1, 1, forcing)
    with pytest.raises(ModelError, match=message):
        model.steady_state()


def test_zero_frequency_is_a_static_load():
    """Eq. 29 at ω = 0: F0 cos(0 t) is the constant F0, whose steady state is F0/k."""
    model = FORCED.replace(forcing=F0 * sp.cos(w * t)).subs({w: 0})
    assert model.steady_state().expression == F0 / k


@pytest.mark.parametrize("forcing, message", [
    (sp.I * sp.sin(t), r"^forcing must be real, got I\*sin\(t\), whose imaginary part sin\(t\) "
     r"is not zero$"),
    (sp.sin(sp.I * t), r"^forcing must be real, got I\*sinh\(t\)"),
    (sp.Symbol("F") * (1 + sp.I) + sp.I, r"^forcing must be real, got F\*\(1 \+ I\) \+ I, whose "
     r"imaginary part F \+ 1 is not zero$"),
])
def test_complex_forcing_is_refused(forcing, message):
    """Eq. 29: the force is real; SDOF refuses one that is not (the steady state never sees it)."""
    with pytest.raises(ModelError, match=message):
        SDOF(1, 1, 1, forcing)


def test_several_harmonics_have_no_single_amplitude():
    """Eq. 31 per component: .amplitude needs one harmonic."""
    ss = SDOF(1, 1, 1, sp.sin(t) + sp.sin(2 * t)).steady_state()
    for name in ("amplitude", "phase", "frequency", "force_amplitude", "force_phase"):
        with pytest.raises(ModelError, match=r"2 harmonic components \(frequencies \[1, 2\]\)"):
            getattr(ss, name)
    model = SDOF(1, 1, 1, sp.sin(t) + sp.sin(2 * t))
    with pytest.raises(ModelError, match="take one from .components"):
        model.nondimensional_steady_state()
    assert model.nondimensional_steady_state(1).values[r] == 2


def test_constant_force_without_spring_has_no_static_state():
    """k = 0: F/k does not exist; response() gives the drift instead."""
    model = SDOF(1, 1, 0, 2)
    with pytest.raises(ModelError, match=r"constant force 2 on a model without a spring"):
        model.steady_state()
    assert vanishes(residual(model, model.response(0, 0).rhs))


def test_nondimensional_needs_a_spring():
    """Eq. 35: r = ω/ωn is undefined when k = 0."""
    with pytest.raises(ModelError, match="frequency ratio r = omega/omega_n is undefined"):
        _nondimensional_steady_state(SDOF(1, 1, 0, sp.sin(t)))


def test_response_bad_initial_conditions_and_case():
    """response(): constant initial conditions, a case the model has."""
    model = SDOF(1, 1, 4, sp.sin(t))
    with pytest.raises(ModelError, match=r"^x0 must be constant, got t, which depends on t$"):
        model.response(t, 0)
    with pytest.raises(ModelError, match="case='overdamped' was asked for, but the model is "
                                         "underdamped"):
        model.response(0, 0, case="overdamped")
    with pytest.raises(SymvibTypeError, match="v0 must be a number or a SymPy expression"):
        model.response(0, "1")


def test_a_wrong_result_is_never_returned(monkeypatch):
    """Eq. 30: a steady state that fails its equation raises VerificationError."""
    right = forced._response_to

    def wrong(harmonic, model):
        part = right(harmonic, model)
        return forced.HarmonicResponse(*[getattr(part, f) for f in (
            "force_amplitude", "frequency", "force_phase", "amplitude", "phase")],
            2 * part.expression)

    monkeypatch.setattr(forced, "_response_to", wrong)
    with pytest.raises(VerificationError, match="the steady state .* in the equation of motion"):
        SDOF(1, 1, 4, sp.sin(t)).steady_state()
    with pytest.raises(VerificationError, match="underdamped forced response: the particular"):
        SDOF(1, 1, 4, sp.sin(t)).response(0, 0)


def test_response_case_excluded_by_assumptions_is_refused():
    """Eqs. 29-30: c > 0 cannot be undamped; the total response says so, as the free one does."""
    model = SDOF(m, c, k, F0 * sp.sin(w * t))
    with pytest.raises(ModelError, match=r"^case='undamped' was asked for, but the assumptions "
                                         r"on the model's symbols exclude it"):
        model.response(0, 0, case="undamped")


def test_periodic_steady_state_is_the_sum_of_the_harmonics_steady_states():
    """A square wave (+1, then -1, period 2) on m = 1, c = 1/10, k = 4: the Fourier series
    is Σ 4/(nπ) sin(nπt) over odd n; the steady state is the sum of Eq. 30 per harmonic,
    satisfies the equation of motion with the series as the force, and the truncation error
    is Parseval's: 1 - (1/2) Σ b_n²."""
    square = 1 - 2 * sp.Heaviside(t - 1, 1)
    model = SDOF(1, Rat(1, 10), 4)
    periodic = model.periodic_steady_state(square, 2, 5)
    b = [4 / (n * sp.pi) if n % 2 else 0 for n in range(1, 6)]
    assert [sp.simplify(got - want) for got, want in zip(periodic.series.b, b)] == [0] * 5
    force = sum(bn * sp.sin(n * sp.pi * t) for n, bn in enumerate(b, 1))
    one_by_one = sum(SDOF(1, Rat(1, 10), 4, bn * sp.sin(n * sp.pi * t)).steady_state().expression
                     for n, bn in enumerate(b, 1) if bn)
    at = [Rat(1, 10), Rat(7, 10), Rat(13, 10), Rat(19, 10)]
    assert all(abs(value) < 1e-35 for value in                       # mpmath at 60 digits
               at_times(residual(model, periodic.expression, force), at))
    assert all(abs(value) < 1e-35 for value in at_times(periodic.expression - one_by_one, at))
    assert sp.simplify(periodic.series.mean_square_error
                       - (1 - sum(bn**2 for bn in b) / 2)) == 0
