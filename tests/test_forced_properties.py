"""Property-based tests of symvib.forced over random exact parameters (Eqs. 29-41).

Every damping case (ζ = 0, 0 < ζ < 1, ζ = 1, ζ > 1) and every regime (below,
at and above resonance), with random exact masses, stiffnesses, force
amplitudes (either sign) and force phases. The checks are independent of
symvib's own verification: residuals evaluated by mpmath with 60 digits at
several times, and required below 1e-20.
"""

import mpmath
import pytest
import sympy as sp
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from symvib import (
    SDOF,
    DampingCase,
    ResonanceError,
    magnification_factor,
    magnification_peak,
    phase_angle,
    r,
    t,
    unbalance_ratio,
    zeta,
)

Rat = sp.Rational
DIGITS = 40
TIMES = (Rat(0), Rat(3, 7), Rat(5, 2), Rat(31, 3))
SETTINGS = settings(deadline=None, max_examples=25, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

positive = st.builds(Rat, st.integers(1, 20), st.integers(1, 5))
nonzero = st.builds(Rat, st.integers(-9, 9).filter(bool), st.integers(1, 4))
phases = st.sampled_from([sp.Integer(0), sp.pi / 2, sp.pi / 3, -Rat(1, 2), sp.pi])

#: (case, ζ) with ζ exact: 0, in (0, 1), 1, in (1, 3]
zetas = st.one_of(
    st.just((DampingCase.UNDAMPED, sp.Integer(0))),
    st.builds(lambda n: (DampingCase.UNDERDAMPED, Rat(n, 20)), st.integers(1, 19)),
    st.just((DampingCase.CRITICALLY_DAMPED, sp.Integer(1))),
    st.builds(lambda n: (DampingCase.OVERDAMPED, Rat(n, 10)), st.integers(11, 30)),
)
#: frequency ratio ω/ωn: below, at, above resonance
#: every case at, below and above resonance, whatever hypothesis draws
CORNERS = [
    ((DampingCase.UNDAMPED, sp.Integer(0)), sp.Integer(1)),
    ((DampingCase.UNDAMPED, sp.Integer(0)), Rat(1, 2)),
    ((DampingCase.UNDERDAMPED, Rat(1, 20)), sp.Integer(1)),
    ((DampingCase.UNDERDAMPED, Rat(19, 20)), Rat(3, 1)),
    ((DampingCase.CRITICALLY_DAMPED, sp.Integer(1)), sp.Integer(1)),
    ((DampingCase.OVERDAMPED, Rat(3)), Rat(1, 20)),
]
ratios = st.one_of(
    st.builds(lambda n: Rat(n, 20), st.integers(1, 19)),
    st.just(sp.Integer(1)),
    st.builds(lambda n: Rat(n, 20), st.integers(21, 80)),
)


def build(m, k, case_zeta, ratio, F0, psi):
    """The model with c = ζ c_c and ω = r ωn, exact."""
    case, z = case_zeta
    c = z * 2 * sp.sqrt(k * m)
    w = ratio * sp.sqrt(k / m)
    return SDOF(m, c, k, F0 * sp.sin(w * t + psi)), case, z, w


def tiny(value) -> bool:
    return abs(value) < 10 ** (-DIGITS // 2)


def mp(time):
    """An exact rational time as an mpmath number at the working precision."""
    time = sp.Rational(time)
    return mpmath.mpf(time.p) / time.q


@mpmath.workdps(DIGITS + 20)
def small(value, times=(0,)) -> bool:
    """Whether ``value`` is below 10^-(DIGITS/2) at each of ``times`` (of t, if it has t).

    Evaluated by mpmath at a fixed DIGITS + 20 digits: SymPy's evalf of an
    expression that is exactly zero raises its precision again and again
    looking for a first correct digit, which is most of the cost of a check.
    """
    function = sp.lambdify(t, value, "mpmath")
    return all(tiny(function(mp(time))) for time in times)


@mpmath.workdps(DIGITS + 20)
def residuals(model, expr, x0=None, v0=None) -> list:
    """m x'' + c x' + k x - F at each of TIMES, then x(0) - x0 and x'(0) - v0 where given.

    x, x' and x'' by :func:`mpmath.diffs` on ``expr`` lambdified for mpmath,
    all at DIGITS + 20 digits (good to ~1e-60 here, against a bound of
    1e-20); numeric derivatives, as SymPy's exact ones of a whole response
    cost more than the rest of a check.
    """
    m, c, k = (sp.lambdify([], p, "mpmath")() for p in
               (model.mass, model.damping, model.stiffness))
    x, force = sp.lambdify(t, expr, "mpmath"), sp.lambdify(t, model.forcing, "mpmath")
    result = []
    for time in TIMES:
        position, velocity, acceleration = mpmath.diffs(x, mp(time), 2)
        result.append(m * acceleration + c * velocity + k * position - force(mp(time)))
    position, velocity = mpmath.diffs(x, 0, 1)
    return result + [position - x0 if x0 is not None else 0,
                     velocity - v0 if v0 is not None else 0]


def with_corners(*rest):
    """Add the CORNERS as explicit examples of a (m, k, case_zeta, ratio, *rest) test."""
    def decorate(test):
        for case_zeta, ratio in CORNERS:
            test = example(Rat(3, 2), 6, case_zeta, ratio, *rest)(test)
        return test
    return decorate


@SETTINGS
@given(positive, positive, zetas, ratios, nonzero, phases)
@with_corners(-2, sp.pi / 3)
def test_steady_state_matches_eq35_eq36(m, k, case_zeta, ratio, F0, psi):
    """Eqs. 31-32 = Eqs. 35-36 at r = ω/ωn, ζ = c/c_c; φ in [0, π]; residual zero (Eq. 30)."""
    model, case, z, w = build(m, k, case_zeta, ratio, F0, psi)
    if case is DampingCase.UNDAMPED and ratio == 1:
        with pytest.raises(ResonanceError, match="natural frequency"):
            model.steady_state()
        return
    ss = model.steady_state()
    assert small(ss.amplitude * k / abs(F0) - magnification_factor(ratio, z))
    assert small(ss.phase - phase_angle(ratio, z))
    assert small(ss.force_amplitude - abs(F0)) and ss.amplitude.is_nonnegative
    phase = float(ss.phase)
    assert 0 <= phase <= float(sp.pi)
    if ratio < 1:
        assert phase < float(sp.pi / 2)
    elif ratio > 1:
        assert phase > float(sp.pi / 2)
    else:
        assert ss.phase == sp.pi / 2
    assert all(tiny(value) for value in residuals(model, ss.expression))


@SETTINGS
@given(positive, positive, zetas, ratios, nonzero, phases, nonzero, nonzero)
@with_corners(3, -Rat(1, 2), Rat(1, 3), -1)
def test_total_response_meets_ode_and_initial_conditions(m, k, case_zeta, ratio, F0, psi,
                                                         x0, v0):
    """Eqs. 26-30: transient + steady state satisfies the ODE, x(0) = x0 and x'(0) = v0."""
    model, case, z, w = build(m, k, case_zeta, ratio, F0, psi)
    assert model.damping_case() is case
    total = model.response(x0, v0).rhs
    assert not total.has(sp.nan, sp.zoo, sp.oo)
    assert all(tiny(value) for value in residuals(model, total, x0, v0))
    if case is DampingCase.UNDAMPED and ratio == 1:                # secular (Eq. 29 at ω = ωn)
        wn = sp.sqrt(k / m)
        expected = (x0 * sp.cos(wn * t) + (v0 + F0 * sp.cos(psi) / (2 * m * wn)) / wn
                    * sp.sin(wn * t) - F0 * t * sp.cos(wn * t + psi) / (2 * m * wn))
        assert small(total - expected, TIMES)


@SETTINGS
@given(positive, positive, zetas, ratios, nonzero)
def test_nondimensional_form_gives_back_the_dimensional_one(m, k, case_zeta, ratio, F0):
    """Eqs. 33-36: X and φ in r and ζ, evaluated at the model's r and ζ, are X and φ."""
    model, case, z, w = build(m, k, case_zeta, ratio, F0, 0)
    if case is DampingCase.UNDAMPED and ratio == 1:
        return
    ss, form = model.steady_state(), model.nondimensional_steady_state()
    assert small(form.values[r] - ratio) and small(form.values[zeta] - z)
    assert small(form.amplitude.subs(form.values) - ss.amplitude)
    assert small(form.phase.subs(form.values) - ss.phase)


@SETTINGS
@given(positive, positive, positive, zetas, ratios)
def test_unbalance_steady_state_is_eq40(M, me, k, case_zeta, ratio):
    """Eqs. 37-41: F0 = m e ω², so M X/(m e) = r²/sqrt(...) and φ is Eq. 41."""
    model, case, z, w = build(M, k, case_zeta, ratio, 1, 0)
    model = model.replace(forcing=me * w**2 * sp.sin(w * t))
    if case is DampingCase.UNDAMPED and ratio == 1:
        return
    ss = model.steady_state()
    assert small(M * ss.amplitude / me - unbalance_ratio(ratio, z))
    assert small(ss.phase - phase_angle(ratio, z))


curve_r = st.builds(Rat, st.integers(0, 400), st.integers(1, 100))
curve_zeta = st.builds(Rat, st.integers(0, 300), st.integers(1, 100))


@settings(deadline=None, max_examples=150, derandomize=True)
@given(curve_r, curve_zeta)
def test_curves_bounds_and_relations(ratio, z):
    """Eqs. 35, 36, 40: MF > 0, φ in [0, π], unbalance = r² MF, MF below its peak."""
    if z == 0 and ratio == 1:
        return
    mf = magnification_factor(ratio, z)
    assert mf.is_positive
    assert unbalance_ratio(ratio, z) == ratio**2 * mf
    phase = phase_angle(ratio, z)
    assert sp.S(0) <= phase <= sp.pi
    if 0 < z < 1 / sp.sqrt(2):
        assert float(mf) <= float(magnification_peak(z).value) * (1 + 1e-12)
    elif z >= 1 / sp.sqrt(2):
        assert mf <= 1
    # tan φ = 2ζr / (1 − r²) wherever it is finite (Eq. 36)
    if ratio != 1 and z * ratio != 0:
        assert small(sp.tan(phase) - 2 * z * ratio / (1 - ratio**2))
    assert magnification_factor(ratio, z) == 1 / sp.sqrt((1 - ratio**2) ** 2
                                                         + (2 * z * ratio) ** 2)
