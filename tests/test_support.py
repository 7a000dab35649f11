"""Support motion m z'' + c z' + k z = −m a(t): symbolic accelerations through SDOF, sampled
records through the exact piecewise-linear recurrence, and the response spectrum."""

import mpmath
import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.linalg import expm

import symvib
from symvib import SDOF, BaseExcitation, ModelError, SymvibTypeError, coordinate, t
from symvib.loads import half_sine_pulse, impulse, triangular_pulse
from symvib.support import (
    AccelerationRecord,
    RecordedSupportMotion,
    SupportMotion,
    _expm,
    response_spectrum,
    support_motion,
)

z = coordinate("z")
m, c, k, Y, w, A = sp.symbols("m c k Y omega A", positive=True)


# --- symbolic accelerations ------------------------------------------------------------


def test_support_motion_is_the_relative_coordinate_model():
    """m z'' + c z' + k z = −m a(t) (Eq. 15 with the inertia load of the moving support)."""
    motion = support_motion(m, c, k, A * sp.sin(w * t))
    assert isinstance(motion, SupportMotion)
    assert isinstance(support_motion(1, 0, 4, AccelerationRecord([0, 1], [0, 1])),
                      RecordedSupportMotion)
    assert motion.model == SDOF(m, c, k, -m * A * sp.sin(w * t), coordinate=z)
    assert motion.acceleration == A * sp.sin(w * t)
    assert symvib.support_motion is support_motion


def test_harmonic_support_acceleration_agrees_with_base_excitation():
    """y = Y sin ωt is a = −Y ω² sin ωt: the steady z is BaseExcitation's relative motion."""
    motion = support_motion(m, c, k, -Y * w**2 * sp.sin(w * t))
    steady = motion.model.steady_state()
    relative = BaseExcitation(m, c, k, Y, w).relative_motion()
    assert sp.simplify(steady.amplitude - relative.amplitude) == 0
    assert sp.simplify(steady.expression - relative.expression) == 0


@pytest.mark.parametrize("acceleration", [
    half_sine_pulse(3, sp.Rational(1, 2)),
    triangular_pulse(2, 1),
    impulse(sp.Rational(1, 2)),
    5 * sp.sin(3 * t),
])
def test_symbolic_response_solves_the_relative_equation(acceleration):
    """z(t) from SDOF.response; on each interval m z'' + c z' + k z = −m a(t), z(0) = 0.01."""
    motion = support_motion(2, 1, 50, acceleration)
    zt = motion.response(sp.Rational(1, 100), 0).rhs
    assert sp.simplify(zt.subs(t, 0) - sp.Rational(1, 100)) == 0
    # at sample times away from the breaks (DiracDelta zero there), at 30 digits:
    # the residual vanishes
    def at(expr, *sevenths):
        f = sp.lambdify(t, expr.replace(sp.DiracDelta, lambda *a: 0), "mpmath")
        with mpmath.workdps(30):
            return [float(f(mpmath.mpf(n) / 7)) for n in sevenths]

    residual = 2 * zt.diff(t, 2) + zt.diff(t) + 50 * zt + 2 * acceleration
    assert max(map(abs, at(residual, 1, 5, 17))) < 1e-12
    # the absolute acceleration x'' = z'' + a = −(c z' + k z)/m
    absolute = motion.absolute_acceleration(sp.Rational(1, 100), 0)
    assert max(map(abs, at(absolute - zt.diff(t, 2) - acceleration, 1, 17))) < 1e-12


# --- sampled records: the exact recurrence --------------------------------------------


@pytest.mark.parametrize("wn, zeta", [(0.1, 0.05), (2 * np.pi, 0), (40.0, 0.05), (300.0, 1.0),
                                      (50.0, 8.0)])
@pytest.mark.parametrize("h", [1e-3, 0.02, 0.2])
def test_matrix_exponential_agrees_with_scipy(wn, zeta, h):
    """exp(M h) of the augmented state matrix, ωn h from 1e-4 to 60, against scipy (1e-12)."""
    M = np.array([[0, 1, 0, 0], [-wn**2, -2 * zeta * wn, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]]) * h
    expected = expm(M)
    assert_allclose(_expm(M[None])[0], expected, rtol=1e-12,
                    atol=1e-14 * np.abs(expected).max())


def synthetic_record(n=120, seed=7):
    """Non-uniform times, random accelerations: a rough accelerogram."""
    rng = np.random.default_rng(seed)
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.005, 0.03, n))])
    values = rng.normal(scale=3.0, size=times.size)
    return AccelerationRecord(times, values)


def piecewise_ivp(mm, cc, kk, record, z0, v0):
    """solve_ivp interval by interval (the load linear on each), rtol 1e-12."""
    state = [z0, v0]
    out = [state]
    for i in range(record.times.size - 1):
        t0, t1 = record.times[i], record.times[i + 1]
        a0, a1 = record.values[i], record.values[i + 1]

        def rhs(time, y, t0=t0, t1=t1, a0=a0, a1=a1):
            a = a0 + (a1 - a0) * (time - t0) / (t1 - t0)
            return [y[1], -a - (cc * y[1] + kk * y[0]) / mm]

        sol = solve_ivp(rhs, (t0, t1), state, method="DOP853", rtol=1e-13, atol=1e-16)
        state = list(sol.y[:, -1])
        out.append(state)
    return np.array(out).T


@pytest.mark.parametrize("mm, cc, kk", [
    (2.0, 0.0, 800.0),        # undamped
    (2.0, 4.0, 800.0),        # underdamped, ζ = 0.05
    (1.0, 20.0, 100.0),       # critically damped
    (1.0, 60.0, 100.0),       # overdamped
])
def test_record_response_agrees_with_solve_ivp(mm, cc, kk):
    """The recurrence against solve_ivp on a non-uniform synthetic record (rtol 1e-10)."""
    record = synthetic_record()
    result = support_motion(mm, cc, kk, record).response(0.001, -0.02)
    expected = piecewise_ivp(mm, cc, kk, record, 0.001, -0.02)
    for got, ref in ((result.displacement, expected[0]), (result.velocity, expected[1])):
        assert_allclose(got, ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max())
    assert_allclose(result.absolute_acceleration,
                    -(cc * expected[1] + kk * expected[0]) / mm,
                    rtol=1e-10, atol=1e-10 * np.abs(kk * expected[0]).max() / mm)
    assert result.times is record.times


@pytest.mark.parametrize("mm, cc, kk", [(1, sp.Rational(2, 5), 100), (1, 20, 100), (1, 0, 100)])
def test_record_linear_between_samples_matches_the_exact_response(mm, cc, kk):
    """A triangular pulse sampled at its corners and between: the record is exact, and the
    recurrence matches the symbolic response to 1e-12."""
    pulse = triangular_pulse(4, sp.Rational(1, 2))                # corners at 0, 1/4, 1/2
    times = np.linspace(0, 1.5, 31)                              # steps of 0.05: corners sampled
    values = sp.lambdify(t, pulse.replace(sp.Heaviside, lambda *a: sp.Heaviside(a[0], 1)),
                         "numpy")(times) * np.ones_like(times)
    record = AccelerationRecord(times, values)
    numeric = support_motion(mm, cc, kk, record).response(0, 0)
    exact = support_motion(mm, cc, kk, pulse)
    zt = exact.response(0, 0).rhs
    # the exact response at 30 digits (x' holds DiracDelta terms whose factors vanish)
    position = sp.lambdify(t, zt, "mpmath")
    speed = sp.lambdify(t, zt.diff(t).replace(sp.DiracDelta, lambda *a: 0), "mpmath")
    with mpmath.workdps(30):
        expected = np.array([float(position(mpmath.mpf(i) / 20)) for i in range(31)])
        velocity = np.array([float(speed(mpmath.mpf(i) / 20)) for i in range(31)])
    scale = np.abs(expected).max()
    assert np.max(np.abs(numeric.displacement - expected)) < 1e-12 * max(scale, 1e-3)
    assert np.max(np.abs(numeric.velocity - velocity)) < 1e-12 * np.abs(velocity).max()


def test_record_of_a_harmonic_acceleration_converges_at_second_order():
    """Sampling a = 5 sin(3t): the error against the exact response falls 4× per halving of h."""
    exact = support_motion(1, 1, 100, 5 * sp.sin(3 * t)).response(0, 0).rhs
    f = sp.lambdify(t, exact, "numpy")
    errors = []
    for n in (200, 400, 800):
        times = np.linspace(0, 4, n + 1)
        result = support_motion(1, 1, 100, AccelerationRecord(times, 5 * np.sin(3 * times)))
        errors.append(np.max(np.abs(result.response().displacement - f(times))))
    ratios = errors[0] / errors[1], errors[1] / errors[2]
    assert all(3.9 < ratio < 4.1 for ratio in ratios)


# --- the response spectrum --------------------------------------------------------------


def test_response_spectrum_matches_each_oscillator_one_by_one():
    """The vectorized march equals one RecordedSupportMotion per period (1e-13), and
    Sa = ωn² Sd, Sv = ωn Sd."""
    record = synthetic_record(300, seed=3)
    periods = np.array([0.05, 0.1, 0.3, 1.0, 3.0])
    spectrum = response_spectrum(record, periods, zeta=0.05)
    for period, sd in zip(periods, spectrum.displacement):
        wn = 2 * np.pi / period
        one = support_motion(1, sp.Float(2 * 0.05 * wn), sp.Float(wn**2), record).response()
        assert sd == pytest.approx(np.max(np.abs(one.displacement)), rel=1e-13)
    wn = 2 * np.pi / periods
    assert_allclose(spectrum.pseudo_acceleration, wn**2 * spectrum.displacement, rtol=1e-15)
    assert_allclose(spectrum.pseudo_velocity, wn * spectrum.displacement, rtol=1e-15)
    assert spectrum.zeta == 0.05


def test_response_spectrum_tends_to_the_peak_ground_acceleration_at_short_periods():
    """A rigid oscillator (τn → 0) follows the ground: Sa → max |a|."""
    times = np.linspace(0, 5, 5001)
    record = AccelerationRecord(times, np.sin(2 * np.pi * times) * np.exp(-times))
    spectrum = response_spectrum(record, [0.002], zeta=0.05)
    assert spectrum.pseudo_acceleration[0] == pytest.approx(np.abs(record.values).max(), rel=1e-3)


# --- bad input ---------------------------------------------------------------------------


@pytest.mark.parametrize("call, error, message", [
    (lambda: AccelerationRecord([0, 1], [0, 1, 2]), ModelError, "same length, got 2 and 3"),
    (lambda: AccelerationRecord([0, 1, 1], [0, 1, 2]), ModelError,
     r"strictly increasing; times\[2\] = 1.0 follows times\[1\] = 1.0"),
    (lambda: AccelerationRecord([0], [0]), ModelError, "at least two samples, got 1"),
    (lambda: AccelerationRecord([0, np.nan], [0, 1]), ModelError, "times must be finite"),
    (lambda: AccelerationRecord([[0, 1]], [[0, 1]]), ModelError, "one-dimensional"),
    (lambda: AccelerationRecord("0 1", [0, 1]), SymvibTypeError, "1-D array of numbers"),
    (lambda: support_motion(m, 1, 4, AccelerationRecord([0, 1], [0, 1])), ModelError,
     "needs a numeric mass, got m"),
    (lambda: support_motion(1, 1, 4, np.zeros(3)), SymvibTypeError,
     r"AccelerationRecord\(times, values\)"),
    (lambda: support_motion(1, 1, 4, "sin(t)"), SymvibTypeError, "got the string"),
    (lambda: support_motion(0, 1, 4, sp.sin(t)), ModelError, "mass must be positive"),
    (lambda: support_motion(1, 1, 4, z), ModelError, "forcing must be a function of t only"),
    (lambda: response_spectrum(AccelerationRecord([0, 1], [0, 1]), [0, 1]), ModelError,
     "periods must be positive"),
    (lambda: response_spectrum(AccelerationRecord([0, 1], [0, 1]), [1], zeta=-0.1), ModelError,
     "damping ratio zeta must be non-negative"),
    (lambda: response_spectrum(([0, 1], [0, 1]), [1]), SymvibTypeError,
     "record must be an AccelerationRecord"),
])
def test_bad_support_input_raises(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_spectrum_in_chunks_equals_the_spectrum_at_once(monkeypatch):
    """A non-uniform record marched a few periods at a time gives the same numbers."""
    from symvib import support

    record = synthetic_record(60, seed=11)
    periods = np.geomspace(0.05, 2, 7)
    whole = response_spectrum(record, periods, zeta=0.02)
    monkeypatch.setattr(support, "_MATRICES", 3 * 60)       # 3 periods per chunk
    chunked = response_spectrum(record, periods, zeta=0.02)
    assert np.array_equal(whole.displacement, chunked.displacement)
