"""The response to pulses and impulses (symvib.transient), checked against textbook closed
forms, against solve_ivp integrated piecewise across the breaks (rtol 1e-11), against the
step and impulse responses of symvib.excitation; its peaks; and the shock spectrum."""

import itertools
import math
from types import SimpleNamespace

import mpmath
import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

from symvib import SDOF, DampingCase, coordinate, evaluator, laplace, t
from symvib.errors import ModelError, UnsupportedForcingError, VerificationError
from symvib.excitation import impulse_response, step_response
from symvib.loads import (
    decompose,
    delayed,
    half_sine_pulse,
    impulse,
    ramp,
    rectangular_pulse,
    triangular_pulse,
)
from symvib.transient import (
    first_peak,
    overshoot,
    response,
    settling_time,
    shock_spectrum,
)

m, c, k, F0, t1 = sp.symbols("m c k F_0 t_1", positive=True)
wn = sp.sqrt(k / m)
x_of_t = coordinate("x")


def integrate(model, x0, v0, until, rtol=1e-11):
    """solve_ivp across the load's breaks (an impulse adds I/m to x'); a dense solution."""
    d = decompose(model.forcing)
    mass, damping, stiffness = (float(v) for v in (model.mass, model.damping, model.stiffness))
    edges = [float(b) for b in d.breaks if float(b) < until] + [until]
    kicks = {float(b): float(i) for b, i in d.impulses}
    state = np.array([float(x0), float(v0)])
    segments = []
    for index, (lo, hi) in enumerate(itertools.pairwise(edges)):
        piece = sp.lambdify(t, d.on_interval(index), "math")      # the load off its jumps
        state[1] += kicks.get(lo, 0.0) / mass
        sol = solve_ivp(lambda u, y, piece=piece: [y[1], (piece(u) - damping * y[1]
                                                           - stiffness * y[0]) / mass],
                        (lo, hi), state, rtol=rtol, atol=1e-14, dense_output=True, method="DOP853",
                        max_step=(hi - lo) / 100)         # the interpolant as good as the steps
        segments.append((lo, hi, sol.sol))
        state = sol.y[:, -1].copy()
    return segments


def assert_matches_ode(model, x0, v0, until, atol):
    x = response(model, x0, v0).rhs
    f = evaluator(x, [t])
    for lo, hi, sol in integrate(model, x0, v0, until):
        times = np.linspace(lo, hi, 41)[1:-1]
        assert_allclose(f(times), sol(times)[0], rtol=1e-9, atol=atol)


def on_interval(expr, index):
    return decompose(expr).on_interval(index)


# --- textbook problems, end to end ----------------------------------------------------


def test_rectangular_pulse_on_an_undamped_system():
    """x = (F0/k)(1 − cos ωn t) during the pulse, (F0/k)[cos ωn(t − t1) − cos ωn t] after."""
    x = response(SDOF(m, 0, k, rectangular_pulse(F0, t1)), 0, 0).rhs
    during = F0 / k * (1 - sp.cos(wn * t))
    after = F0 / k * (sp.cos(wn * (t - t1)) - sp.cos(wn * t))
    assert sp.simplify(on_interval(x, 0) - during) == 0
    assert sp.simplify(on_interval(x, 1) - after) == 0


def test_ramp_on_an_undamped_system():
    """x = (F0/(k t1))(t − sin ωn t/ωn), then (F0/k)[1 − (sin ωn t − sin ωn(t − t1))/(ωn t1)]."""
    x = response(SDOF(m, 0, k, ramp(F0, t1)), 0, 0).rhs
    during = F0 / (k * t1) * (t - sp.sin(wn * t) / wn)
    after = F0 / k * (1 - (sp.sin(wn * t) - sp.sin(wn * (t - t1))) / (wn * t1))
    assert sp.simplify(on_interval(x, 0) - during) == 0
    assert sp.simplify(on_interval(x, 1) - after) == 0


def test_two_impulses_count_the_one_at_zero_whole():
    """20 N·s at t = 0 and 10 N·s at t = 0.2 s on m = 5, c = 10, k = 2000: x(0.1) = 0.1649 m.

    Before the second blow x = (I/(m ωd)) e^{-ζωn t} sin ωd t with ζωn = 1, ωd = sqrt(399).
    """
    model = SDOF(5, 10, 2000, impulse(20) + impulse(10, 0.2))
    x = response(model, 0, 0).rhs
    wd = sp.sqrt(399)
    assert sp.simplify(on_interval(x, 0) - 4 / wd * sp.exp(-t) * sp.sin(wd * t)) == 0
    assert round(float(x.subs(t, sp.Rational(1, 10))), 4) == 0.1649
    assert sp.diff(on_interval(x, 0), t).subs(t, 0) == 4                 # x'(0+) = I/m
    jump = sp.diff(on_interval(x, 1) - on_interval(x, 0), t).subs(t, sp.Rational(1, 5))
    assert sp.simplify(jump) == 2                                          # 10/5
    assert_matches_ode(model, 0, 0, 1.0, atol=1e-12)


def test_half_sine_pulse_on_a_damped_system_against_solve_ivp():
    model = SDOF(1, sp.Rational(1, 5), 4, half_sine_pulse(1, 1))
    assert_matches_ode(model, 0, 0, 6.0, atol=1e-12)


def test_half_sine_at_resonance_has_the_secular_term():
    """Undamped, t1 = τn/2 (π/t1 = ωn): x = (sin ωn t − ωn t cos ωn t)/(2 k) during the pulse."""
    model = SDOF(1, 0, sp.pi**2, half_sine_pulse(1, 1))
    x = response(model, 0, 0).rhs
    during = (sp.sin(sp.pi * t) - sp.pi * t * sp.cos(sp.pi * t)) / (2 * sp.pi**2)
    assert sp.simplify(on_interval(x, 0) - during) == 0
    assert_matches_ode(model, 0, 0, 4.0, atol=1e-12)


@pytest.mark.parametrize("model, x0, v0", [
    (SDOF(1, 2, 1, triangular_pulse(3, 2)), sp.Rational(1, 2), -1),          # critically damped
    (SDOF(2, 10, 3, delayed(half_sine_pulse(2, 1), sp.Rational(1, 2)) + impulse(1, 2)), 0, 1),
    (SDOF(1, 4, 3, triangular_pulse(1, 1, peak=0) + impulse(2)), 0, 0),       # overdamped, blast
    (SDOF(1, 0, 0, rectangular_pulse(1, 1)), 0, 0),                           # no spring
    (SDOF(1, 3, 0, ramp(1, 1)), 1, 0),                                        # damper, no spring
    (SDOF(1, 2, 1, delayed(5 * sp.exp(-t), 1)), 0, 0),                        # resonant exponential
    (SDOF(3, 1, 12, ramp(2, 1) - delayed(ramp(2, 1), 2)), 1, 2),              # up, hold, down
    (SDOF(1, 0, 4, sp.Piecewise((0, t < 1), (t, t < 2), (0, True))), 0, 0),
])
def test_every_case_against_solve_ivp(model, x0, v0):
    assert_matches_ode(model, x0, v0, 5.0, atol=2e-12)


def test_a_step_is_the_step_response_and_an_impulse_the_impulse_response():
    """Independent code paths in symvib.excitation (Duhamel and the free response)."""
    model = SDOF(2, 3, 5)
    assert sp.simplify(response(model.replace(forcing=7), 0, 0).rhs
                       - step_response(model, 7).rhs) == 0
    assert sp.simplify(response(model.replace(forcing=impulse(7)), 0, 0).rhs
                       - impulse_response(model, 7).rhs) == 0


def test_symbolic_underdamped_ramp_satisfies_the_ode():
    x = response(SDOF(m, c, k, ramp(F0, t1)), 0, 0, case="underdamped").rhs
    for index, load in enumerate((F0 * t / t1, F0)):
        piece = on_interval(x, index)
        residual = m * piece.diff(t, 2) + c * piece.diff(t) + k * piece - load
        point = {m: 2, c: 1, k: 3, F0: 5, t1: sp.Rational(7, 10), t: sp.Rational(3, 2)}
        assert abs(sp.N(residual.subs(point), 30)) < 1e-25


def test_symbolic_delay_impulse_and_initial_state_undamped():
    """A pulse delayed by t0 and an impulse I at t0, from x0, v0 (symbols; x0, v0 omitted)."""
    t0, I = sp.symbols("t_0 I", positive=True)
    x = response(SDOF(m, 0, k, delayed(rectangular_pulse(F0, t1), t0) + impulse(I, t0))).rhs
    x0, v0 = sp.Symbol("x_0", real=True), sp.Symbol("v_0", real=True)
    free = x0 * sp.cos(wn * t) + v0 / wn * sp.sin(wn * t)
    pieces = [free,
              free + F0 / k * (1 - sp.cos(wn * (t - t0))) + I / (m * wn) * sp.sin(wn * (t - t0)),
              free + F0 / k * (sp.cos(wn * (t - t0 - t1)) - sp.cos(wn * (t - t0)))
              + I / (m * wn) * sp.sin(wn * (t - t0))]
    assert decompose(x).breaks == (0, t0, t0 + t1)
    for index, expected in enumerate(pieces):
        assert sp.simplify(on_interval(x, index) - expected) == 0


def test_overdamped_decided_by_assumptions():
    """c = 2(1 + z) with z > 0, m = k = 1: x = (e^{s1 t} − e^{s2 t})/(s1 − s2) for an impulse."""
    z = sp.Symbol("z", positive=True)
    x = response(SDOF(1, 2 * (1 + z), 1, impulse(1)), 0, 0).rhs
    root = sp.sqrt(z**2 + 2 * z)
    s1, s2 = -(1 + z) + root, -(1 + z) - root
    difference = x - (sp.exp(s1 * t) - sp.exp(s2 * t)) / (s1 - s2)
    for point in ({z: sp.Rational(1, 3), t: sp.Rational(1, 2)}, {z: 2, t: 3}, {z: 7, t: 1}):
        assert abs(sp.N(difference.subs(point), 40)) < 1e-35


def test_symbolic_critically_damped_rectangular_pulse():
    """c = 2 sqrt(k m): x = (F0/k)[1 − (1 + ωn t) e^{−ωn t}] during the pulse."""
    x = response(SDOF(m, 2 * sp.sqrt(k * m), k, rectangular_pulse(F0, t1)), 0, 0).rhs
    assert sp.simplify(on_interval(x, 0) - F0 / k * (1 - (1 + wn * t) * sp.exp(-wn * t))) == 0


# --- refusals ----------------------------------------------------------------------


def test_an_undecided_case_gives_the_piecewise_over_the_cases():
    """As the free response: one branch per case the assumptions allow, each that case's."""
    model = SDOF(m, c, k, rectangular_pulse(1, 1))
    got = response(model, 0, 0).rhs
    assert isinstance(got, sp.Piecewise)
    conditions = model.case_conditions()
    cases = [case for case, cond in conditions.items() if cond is not sp.false]
    assert [cond for _, cond in got.args] == [conditions[case] for case in cases]
    for (branch, _), case in zip(got.args, cases):
        assert branch == response(model, 0, 0, case=case).rhs


def test_a_case_that_contradicts_the_model():
    with pytest.raises(ModelError, match="case='overdamped' was asked for, but the model is"):
        response(SDOF(1, 1, 1, impulse(1)), case=DampingCase.OVERDAMPED)


def test_an_undecided_resonance_is_refused():
    with pytest.raises(ModelError, match="cannot decide whether the load resonates"):
        response(SDOF(m, 0, k, half_sine_pulse(F0, t1)))


@pytest.mark.parametrize("forcing, error, match", [
    (sp.sqrt(t) * rectangular_pulse(1, 1), UnsupportedForcingError, "is not of the form"),
    (sp.Heaviside(t**2 - 1), UnsupportedForcingError, "is not linear in t"),
])
def test_unsupported_loads_are_named(forcing, error, match):
    with pytest.raises(error, match=match):
        response(SDOF(1, 1, 1, forcing))


def test_a_stiffness_that_may_be_zero_is_refused_when_overdamped():
    soft = sp.Symbol("kappa", nonnegative=True)
    with pytest.raises(ModelError, match="cannot tell whether the stiffness kappa is zero"):
        response(SDOF(1, 3, soft, impulse(1)), 0, 0, case="overdamped")


def test_a_forcing_on_the_coordinate_is_refused():
    """Any object with SDOF's attributes is accepted; its forcing must not hold x(t)."""
    model = SimpleNamespace(mass=sp.Integer(1), damping=sp.Integer(1), stiffness=sp.Integer(1),
                            coordinate=x_of_t, forcing=x_of_t, critical_damping=sp.Integer(2))
    with pytest.raises(ModelError, match="forcing must be a function of t only"):
        response(model, 0, 0)


def test_initial_conditions_must_be_constants():
    with pytest.raises(ModelError, match="x0 must be constant"):
        response(SDOF(1, 1, 1, impulse(1)), t, 0)


# --- peaks ------------------------------------------------------------------------------


@pytest.mark.parametrize("zeta", [sp.Rational(1, 10), sp.Rational(1, 2), sp.Rational(9, 10)])
def test_first_peak_and_overshoot_of_the_underdamped_step_response(zeta):
    """t_p = π/ωd, overshoot exp(−ζπ/sqrt(1 − ζ²)), exactly (ωn = 2)."""
    model = SDOF(1, 4 * zeta, 4, rectangular_pulse(4, 100))             # a long step, F0/k = 1
    x = response(model, 0, 0)
    peak = first_peak(x)
    wd = 2 * sp.sqrt(1 - zeta**2)
    assert peak.exact
    assert sp.simplify(peak.time - sp.pi / wd) == 0
    expected = sp.exp(-zeta * sp.pi / sp.sqrt(1 - zeta**2))
    assert sp.simplify(peak.value - 1 - expected) == 0
    assert sp.simplify(overshoot(step_response(model.replace(forcing=0), 4)) - expected) == 0


def test_first_peak_of_a_half_sine_response_is_refined_to_1e_12():
    x = response(SDOF(1, sp.Rational(1, 5), 4, half_sine_pulse(1, 1)), 0, 0).rhs
    peak = first_peak(x)
    f = evaluator(-x, [t])                       # the peak is after the pulse, t1 = 1
    best = minimize_scalar(f, bounds=(0.5, 2.0), method="bounded", options={"xatol": 1e-12})
    assert not peak.exact and 1 < peak.time < 2
    assert float(peak.time) == pytest.approx(best.x, abs=1e-7)      # flat top: xatol bounds it
    assert float(peak.value) == pytest.approx(-best.fun, abs=1e-13)
    slope = sp.diff(on_interval(x, 1), t).subs(t, peak.time)
    assert abs(sp.N(slope, 30)) < 1e-12


def test_settling_time_against_brentq():
    """ζ = 1/2, ωn = 1: the last t where |x − 1| = 0.02, from the hand-written step response."""
    zeta, wd = 0.5, math.sqrt(0.75)

    def deviation(u):
        return -math.exp(-zeta * u) * (math.cos(wd * u) + zeta / wd * math.sin(wd * u))

    grid = np.linspace(0, 20, 200001)
    outside = np.nonzero(np.abs([deviation(u) for u in grid]) >= 0.02)[0][-1]
    root = brentq(lambda u: abs(deviation(u)) - 0.02, grid[outside], grid[outside + 1], xtol=1e-14)
    got = settling_time(step_response(SDOF(1, 1, 1), 1), 0.02)
    assert float(got) == pytest.approx(root, abs=1e-11)
    assert float(settling_time(step_response(SDOF(1, 1, 1), 1), 0.05)) < float(got)


@pytest.mark.parametrize("call, match", [
    (lambda: first_peak(step_response(SDOF(m, c, k), 1, case="underdamped")),
     "needs a response with numbers"),
    (lambda: overshoot(step_response(SDOF(1, 0, 1), 1)), "does not settle"),
    (lambda: overshoot(impulse_response(SDOF(1, 1, 1), 1)), "settles to zero"),
    (lambda: settling_time(step_response(SDOF(1, 1, 1), 1), 2), r"band must be a number in \(0, 1\)"),
    (lambda: settling_time(impulse_response(SDOF(1, 1, 1), 1)), "settles to zero"),
    (lambda: first_peak(sp.exp(-t)), "no maximum"),
])
def test_peak_helpers_refuse(call, match):
    with pytest.raises(ModelError, match=match):
        call()


# --- shock spectrum ----------------------------------------------------------------------


RATIOS = np.concatenate([np.linspace(0.02, 4, 200), [0.25, 0.5, 0.5 + 1e-9, 1.0, 1.5]])


def test_rectangular_pulse_spectrum_undamped():
    """2 sin(π t1/τn) below t1/τn = 1/2, 2 above (1e-9)."""
    ratios, peaks = shock_spectrum(rectangular_pulse(3, 2), 0, RATIOS)
    assert np.array_equal(ratios, RATIOS)
    expected = np.where(RATIOS >= 0.5, 2.0, 2 * np.sin(np.pi * RATIOS))
    assert_allclose(peaks, expected, rtol=0, atol=1e-9)


def half_sine_spectrum(T):
    """Undamped half-sine: 4T cos(πT)/(1 − 4T²) below 1/2, π/2 at 1/2,
    max over n of (2T/(2T − 1)) sin(2πn/(1 + 2T)) above (the forced-era peaks)."""
    if abs(T - 0.5) < 1e-12:
        return math.pi / 2
    with mpmath.workdps(40):                      # 0/0 near T = 1/2: in 40 digits
        T_ = mpmath.mpf(T)
        residual = float(abs(4 * T_ * mpmath.cos(mpmath.pi * T_) / (1 - 4 * T_ * T_)))
        if T < 0.5:
            return residual
        forced = max(2 * T_ / (2 * T_ - 1) * mpmath.sin(2 * mpmath.pi * n / (1 + 2 * T_))
                     for n in range(1, int((1 + 2 * T) // 2) + 1))
        return max(residual, float(forced))


def test_half_sine_pulse_spectrum_undamped():
    _, peaks = shock_spectrum(half_sine_pulse(1, 1), 0, RATIOS)
    expected = [half_sine_spectrum(T) for T in RATIOS]
    assert_allclose(peaks, expected, rtol=0, atol=1e-9)
    assert peaks[RATIOS == 0.5][0] == pytest.approx(math.pi / 2, abs=1e-12)


@pytest.mark.parametrize("pulse, zeta", [
    (half_sine_pulse(1, 1), 0.1),
    (triangular_pulse(2, 1), 0.05),
    (triangular_pulse(1, 1, peak=0), 1),
    (rectangular_pulse(1, 1), 2),
])
def test_damped_spectra_against_solve_ivp(pulse, zeta):
    """max |x| k/F0 from a dense solve_ivp solution, its grid maximum refined (1e-7).

    Damped, the residual motion peaks within half a damped period after the pulse;
    1.5 natural periods are integrated.
    """
    ratios = np.array([0.2, 0.5, 0.8, 1.7, 3.1])
    _, peaks = shock_spectrum(pulse, zeta, ratios)
    load = sp.lambdify(t, pulse, "numpy")
    peak_force = float(np.max(np.abs(load(np.linspace(0, 1, 2001)))))
    for ratio, got in zip(ratios, peaks):
        w = 2 * np.pi * ratio
        model = SDOF(1, 2 * zeta * w, w**2, pulse)
        best = 0.0
        for lo, hi, sol in integrate(model, 0, 0, 1 + 1.5 / ratio):
            grid = np.linspace(lo, hi, 2001)
            i = int(np.argmax(np.abs(sol(grid)[0])))
            a, b = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
            refined = minimize_scalar(lambda u, sol=sol: -abs(sol(u)[0]), bounds=(a, b),
                                      method="bounded", options={"xatol": 1e-12})
            best = max(best, -refined.fun, float(np.abs(sol(grid)[0][i])))
        assert got == pytest.approx(best * w**2 / peak_force, rel=1e-9)


def test_spectrum_of_500_points_is_finite_everywhere():
    """Not a timing assertion: the call runs, and gives finite values everywhere."""
    ratios = np.linspace(0.01, 5, 500)
    _, peaks = shock_spectrum(half_sine_pulse(1, 1), 0, ratios)
    assert np.all(np.isfinite(peaks)) and peaks.shape == (500,)


@pytest.mark.parametrize("args, match", [
    ((ramp(1, 1), 0, [1.0]), "does not end"),
    ((rectangular_pulse(F0, 1), 0, [1.0]), "must be given by numbers"),
    ((rectangular_pulse(1, 1) + impulse(1, sp.Rational(1, 2)), 0, [1.0]), "impulses have no"),
    ((rectangular_pulse(1, 1), -0.1, [1.0]), "zeta must be a number >= 0"),
    ((rectangular_pulse(1, 1), 0, [0.0, 1.0]), "ratios must be a 1-D array of positive"),
    ((rectangular_pulse(1, 1), 0, [[1.0]]), "ratios must be a 1-D array"),
])
def test_shock_spectrum_refuses(args, match):
    with pytest.raises(ModelError, match=match):
        shock_spectrum(*args)


def test_sdof_response_takes_the_laplace_route_for_switched_loads():
    """SDOF.response with pulses and impulses is transient.response (issue: two impulses,
    20 N·s at t = 0 counted whole and 10 N·s at t = 0.2 s on m = 5, c = 10, k = 2000)."""
    model = SDOF(5, 10, 2000, impulse(20) + impulse(10, sp.Rational(1, 5)))
    got = model.response(0, 0)
    assert got == response(model, 0, 0)
    # x(t) = (I/(m ωd)) e^{-σt} sin ωd t for t < 0.2, σ = 1, ωd = sqrt(399)
    wd = sp.sqrt(399)
    expected = 20 / (5 * wd) * sp.exp(-t) * sp.sin(wd * t)
    at = sp.Rational(1, 10)
    assert abs(float(got.rhs.subs(t, at) - expected.subs(t, at))) < 1e-15
    assert abs(float(got.rhs.subs(t, at)) - 0.164947) < 5e-7


# --- the verification, piece by piece ----------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("wrong, match", [
    (lambda w: t / 1000, "the piece switched on at t = 0: in the equation of motion"),
    (lambda w: sp.cos(w * t) / 1000, "the piece switched on at t = 0: its value at the start"),
    (lambda w: sp.sin(w * t) / 1000, "the piece switched on at t = 0: its slope at the start"),
])
def test_a_wrong_piece_is_refused(monkeypatch, wrong, match):
    """A piece off by t/1000 fails the equation; by a free vibration cos ωn t or sin ωn t
    (ωn the case's parameter), its start: each found by the full check after the cheap one."""
    inverse = laplace._inverse

    def off(terms):
        y = inverse(terms)
        w, = (s_ for s_ in y.free_symbols if s_.name == "omega_n")
        return y + wrong(w)

    monkeypatch.setattr(laplace, "_inverse", off)
    one, zero = sp.Integer(1), sp.Integer(0)
    with pytest.raises(VerificationError, match=match):
        laplace._solve_computed(one, zero, sp.Integer(4), rectangular_pulse(8, 1), zero, zero,
                                DampingCase.UNDAMPED)


@pytest.mark.slow
@pytest.mark.parametrize("model, x0, v0, case", [
    (SDOF(1, sp.Rational(1, 5), 4, half_sine_pulse(1, 1)), 0, 0, "underdamped"),
    (SDOF(2, 10, 3, delayed(half_sine_pulse(2, 1), sp.Rational(1, 2)) + impulse(1, 2)), 0, 1,
     "overdamped"),
    (SDOF(1, 2, 1, delayed(5 * sp.exp(-t), 1)), 0, 0, "critically damped"),   # resonant
    (SDOF(1, 0, sp.pi**2, half_sine_pulse(1, 1)), 0, 0, "undamped"),          # resonant
    (SDOF(1, 3, 0, ramp(1, 1)), 1, 0, "overdamped"),                          # no spring
    (SDOF(m, c, k, ramp(F0, t1)), 0, 0, "underdamped"),
    (SDOF(m, 0, k, delayed(rectangular_pulse(F0, t1), t1) + impulse(F0, t1)),
     sp.Symbol("x_0", real=True), sp.Symbol("v_0", real=True), "undamped"),
])
def test_every_piece_is_proved_on_its_coefficients(monkeypatch, model, x0, v0, case):
    """Pulses, delays, impulses, resonance, symbols: no piece needs the full check."""
    def full_check(expr, what):
        raise AssertionError(f"{what} was not proved on its coefficients")

    monkeypatch.setattr(laplace, "_exp_zero", full_check)
    laplace._solve_computed(model.mass, model.damping, model.stiffness, model.forcing,
                            sp.sympify(x0), sp.sympify(v0), DampingCase(case))


@pytest.mark.slow
def test_a_cosine_switched_off_is_the_textbook_response():
    """cos t on for 0 <= t < 1 on x'' + 4x: x = (cos t - cos 2t)/3 during it; after it the
    piece switched on at 1 answers -cos(τ + 1), y = -[cos(τ + 1) - cos 1 cos 2τ
    + (sin 1/2) sin 2τ]/3 with τ = t - 1 (y(0) = y'(0) = 0). Its start holds sin 1 and cos 1
    in a denominator, which the full check once could not evaluate (a TypeError)."""
    x = response(SDOF(1, 0, 4, sp.cos(t) * rectangular_pulse(1, 1)), 0, 0).rhs
    during = (sp.cos(t) - sp.cos(2 * t)) / 3
    assert sp.simplify(on_interval(x, 0) - during) == 0
    tau = t - 1
    after = during - (sp.cos(tau + 1) - sp.cos(1) * sp.cos(2 * tau)
                      + sp.sin(1) / 2 * sp.sin(2 * tau)) / 3
    for when in (sp.Rational(3, 2), sp.Rational(7, 3), 5):
        assert abs(sp.N((on_interval(x, 1) - after).subs(t, when), 30)) < 1e-25
