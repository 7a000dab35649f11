"""Loads in time (symvib.loads): pulses, ramps, delays, impulses, their decomposition
into shifted pieces, and Fourier series checked against quadrature."""

import math

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import quad

from symvib import t
from symvib.errors import ModelError, SymvibTypeError, UnsupportedForcingError
from symvib.loads import (
    decompose,
    delayed,
    fourier_series,
    half_sine_pulse,
    impulse,
    is_switched,
    known_sign,
    ramp,
    rectangular_pulse,
    triangular_pulse,
)

F0, t1, t0 = sp.symbols("F_0 t_1 t_0", positive=True)
H = sp.Heaviside


def values(f, times):
    return [f.subs(t, u) for u in times]


# --- the loads, exactly --------------------------------------------------------------


@pytest.mark.parametrize("load, expected", [
    (rectangular_pulse(F0, t1), F0 * (H(t, 1) - H(t - t1, 1))),
    (half_sine_pulse(F0, t1), F0 * sp.sin(sp.pi * t / t1) * (H(t, 1) - H(t - t1, 1))),
    (ramp(F0, t1), F0 / t1 * (t * H(t, 1) - (t - t1) * H(t - t1, 1))),
    (impulse(F0, t0), F0 * sp.DiracDelta(t - t0)),
    (impulse(3), 3 * sp.DiracDelta(t)),
    (delayed(rectangular_pulse(F0, t1), t0), F0 * (H(t - t0, 1) - H(t - t0 - t1, 1))),
    (delayed(F0, t0), F0 * H(t - t0, 1)),
    (delayed(sp.sin(t), 2), sp.sin(t - 2) * H(t - 2, 1)),
])
def test_loads_are_the_textbook_expressions(load, expected):
    assert sp.expand(load - expected) == 0


@pytest.mark.parametrize("load, times, expected", [
    # on at the jump, off at the end (Heaviside(0, 1) = 1)
    (rectangular_pulse(2, 3), [-1, 0, 1, 3, 4], [0, 2, 2, 0, 0]),
    (half_sine_pulse(2, 4), [-1, 0, 2, 4, 5], [0, 0, 2, 0, 0]),
    (triangular_pulse(2, 4), [-1, 0, 1, 2, 3, 4, 5], [0, 0, 1, 2, 1, 0, 0]),
    (triangular_pulse(2, 4, peak=1), [0, 1, 2, 4], [0, 2, sp.Rational(4, 3), 0]),
    (triangular_pulse(2, 4, peak=0), [0, 1, 2, 4], [2, sp.Rational(3, 2), 1, 0]),   # blast load
    (triangular_pulse(2, 4, peak=4), [0, 2, sp.Rational(399, 100), 4], [0, 1, sp.Rational(399, 200), 0]),
    (ramp(3, 2), [-1, 0, 1, 2, 10], [0, 0, sp.Rational(3, 2), 3, 3]),
    (delayed(ramp(3, 2), 1), [0, 1, 2, 3, 10], [0, 0, sp.Rational(3, 2), 3, 3]),
])
def test_loads_take_their_values(load, times, expected):
    assert values(load, times) == expected


def test_the_blast_load_is_f0_times_one_minus_t_over_t1():
    """triangular_pulse(peak=0) is F0 (1 - t/t1) on [0, t1), zero after."""
    blast = triangular_pulse(F0, t1, peak=0)
    d = decompose(blast)
    assert d.breaks == (0, t1)
    assert sp.simplify(d.on_interval(0) - F0 * (1 - t / t1)) == 0
    assert sp.simplify(d.on_interval(1)) == 0


@pytest.mark.parametrize("build, match", [
    (lambda: rectangular_pulse(1, 0), "pulse duration t1 must be positive, got 0"),
    (lambda: half_sine_pulse(1, -2), "pulse duration t1 must be positive, got -2"),
    (lambda: rectangular_pulse(1, sp.Symbol("tau")), "whose sign is not known"),
    (lambda: ramp(1, 0), "ramp rise time t1 must be positive"),
    (lambda: triangular_pulse(1, 2, peak=3), r"peak time must lie in \[0, t1\]"),
    (lambda: triangular_pulse(1, 2, peak=-1), "peak time must be >= 0, got -1"),
    (lambda: rectangular_pulse(t, 1), "pulse amplitude F0 must be a constant"),
    (lambda: rectangular_pulse(sp.I, 1), "pulse amplitude F0 must be real"),
    (lambda: impulse(1, -1), "impulse time t0 must be >= 0, got -1"),
    (lambda: impulse(1, sp.Symbol("b")), "impulse time t0 must be >= 0, got b, whose sign"),
    (lambda: delayed(1, -2), "delay t0 must be >= 0, got -2"),
])
def test_bad_parameters_are_named(build, match):
    with pytest.raises(ModelError, match=match):
        build()


@pytest.mark.parametrize("forcing, switched", [
    (rectangular_pulse(1, 2), True), (impulse(1, 3), True), (ramp(2, 1), True),
    (sp.Piecewise((1, t < 1), (0, True)), True), (sp.Piecewise((1, F0 > 1), (0, True)), False),
    (sp.sin(3 * t) + 2, False), (0, False),
])
def test_is_switched_tells_pulses_from_harmonic_forcing(forcing, switched):
    assert is_switched(forcing) is switched


def test_known_sign_raises_for_an_undecided_sign():
    assert known_sign(sp.Integer(2), "x") is True
    assert known_sign(sp.Integer(0), "x") is None
    with pytest.raises(ModelError, match=r"cannot decide the sign of a \(a test\)"):
        known_sign(sp.Symbol("a"), "a test")


# --- decomposition ---------------------------------------------------------------


def test_decomposition_of_a_combination():
    load = rectangular_pulse(2, 3) + delayed(half_sine_pulse(1, 1), 4) + impulse(5, 1) + impulse(7)
    d = decompose(load)
    tau = d.tau
    assert [a for a, _ in d.steps] == [0, 3, 4, 5]
    assert d.steps[0][1] == 2 and d.steps[1][1] == -2
    assert sp.simplify(d.steps[2][1] - sp.sin(sp.pi * tau)) == 0
    assert sp.simplify(d.steps[3][1] - sp.sin(sp.pi * tau)) == 0       # -sin(π(τ + 1))
    assert d.impulses == ((0, 7), (1, 5))
    assert d.breaks == (0, 1, 3, 4, 5)


def test_decomposition_of_a_piecewise_and_falling_switches():
    pw = sp.Piecewise((0, t < 1), (2 * t, t < 3), (0, True))
    d = decompose(pw)
    assert d.breaks == (0, 1, 3)
    assert [sp.expand(d.on_interval(i)) for i in range(3)] == [0, 2 * t, 0]
    falling = decompose(4 * H(2 - t))                  # on until t = 2
    assert [d_ for d_ in falling.steps] == [(0, 4), (2, -4)]


def test_loads_before_time_zero_are_dropped():
    d = decompose(H(t + 1) + impulse(3, 0) + 2 * sp.DiracDelta(t + 1))
    assert d.steps == ((0, 1),)
    assert d.impulses == ((0, 3),)


def test_an_impulse_scaled_inside_its_argument():
    """δ(2t - 2) = δ(t - 1)/2."""
    assert decompose(6 * sp.DiracDelta(2 * t - 2)).impulses == ((1, 3),)


@pytest.mark.parametrize("load, error, match", [
    (H(t**2 - 1), UnsupportedForcingError, "is not linear in t"),
    (sp.DiracDelta(t - 1, 1), UnsupportedForcingError, "not their derivatives"),
    (sp.DiracDelta(t - 1) * sp.DiracDelta(t - 2), UnsupportedForcingError, "product of impulses"),
    (sp.sin(H(t - 1)), UnsupportedForcingError, "write switches as Heaviside"),
    (sp.Piecewise((1, sp.Eq(t, 1)), (0, True)), UnsupportedForcingError, "not an interval of t"),
    (H(t - sp.Symbol("a", real=True)), ModelError, "cannot decide the sign of a"),
    (rectangular_pulse(1, t1) + delayed(impulse(1), t0), ModelError, "break order"),
])
def test_decompose_refuses_what_it_cannot_split(load, error, match):
    with pytest.raises(error, match=match):
        decompose(load)


def test_a_load_is_decomposed_once_and_a_refusal_is_not_kept():
    """The same load gives the same Decomposition object, computed once per process."""
    load = rectangular_pulse(2, 3) + impulse(5, 1)
    assert decompose(load) is decompose(load)
    for _ in range(2):
        with pytest.raises(UnsupportedForcingError, match="is not linear in t"):
            decompose(H(t**2 - 1))


# --- Fourier series --------------------------------------------------------------


def test_square_wave_series_is_exact():
    """+1 then -1 over a period 2π: bₙ = 4/(nπ) for odd n, every aₙ = 0."""
    series = fourier_series(sp.Piecewise((1, t < sp.pi), (-1, True)), 2 * sp.pi, 5)
    assert series.exact
    assert series.a0 == 0
    assert series.a == (0,) * 5
    assert series.b == tuple(4 / (n * sp.pi) if n % 2 else 0 for n in range(1, 6))
    assert series.mean_square == 1
    assert sp.simplify(series.mean_square_error
                       - (1 - sp.Rational(1, 2) * sum((4 / (n * sp.pi)) ** 2 for n in (1, 3, 5)))) == 0
    assert sp.simplify(series.expression - sum(4 / (n * sp.pi) * sp.sin(n * t) for n in (1, 3, 5))) == 0


def test_sawtooth_with_a_symbolic_period():
    """f = t on [0, T): a0 = T/2, aₙ = 0, bₙ = -T/(nπ); mean square T²/3."""
    T = sp.Symbol("T", positive=True)
    series = fourier_series(t, T, 3)
    assert series.a0 == T / 2
    assert all(sp.simplify(a) == 0 for a in series.a)
    assert all(sp.simplify(b + T / (n * sp.pi)) == 0 for n, b in enumerate(series.b, 1))
    assert sp.simplify(series.mean_square - T**2 / 3) == 0
    assert series.fundamental == 2 * sp.pi / T


@pytest.mark.parametrize("f, period, terms", [
    (rectangular_pulse(3, 1), 4, 6),                               # a pulse train
    (half_sine_pulse(2, 1), 2, 4),                                 # half-wave rectified sine
    (triangular_pulse(1, 2, peak=sp.Rational(1, 2)), 3, 5),
])
def test_series_error_is_parseval_against_quadrature(f, period, terms):
    """The stated mean square error equals (1/T) ∫ (f − series)² dt, by quadrature (1e-10)."""
    series = fourier_series(f, period, terms)
    assert series.exact
    T = float(period)
    function = sp.lambdify(t, f, "math")
    approx = sp.lambdify(t, series.expression, "math")
    points = [float(b) for b in decompose(f).breaks if float(b) < T]
    direct = quad(lambda u: (function(u) - approx(u)) ** 2, 0, T, points=points, limit=400,
                  epsabs=1e-14, epsrel=1e-13)[0] / T
    assert float(series.mean_square_error) == pytest.approx(direct, rel=1e-10, abs=1e-13)
    assert float(series.rms_error) == pytest.approx(math.sqrt(direct), rel=1e-9)
    for n in range(1, terms + 1):
        w = 2 * math.pi * n / T
        an = 2 / T * quad(lambda u, w=w: function(u) * math.cos(w * u), 0, T, points=points,
                          epsabs=1e-13, limit=200)[0]
        assert float(series.a[n - 1]) == pytest.approx(an, abs=1e-12)


def test_series_of_a_non_elementary_force_is_numeric_to_thirty_digits():
    series = fourier_series(sp.exp(-t**2), 2, 2)
    assert not series.exact
    assert isinstance(series.b[0], sp.Float)
    b1 = quad(lambda u: math.exp(-u * u) * math.sin(math.pi * u), 0, 2, epsabs=1e-15)[0]
    assert float(series.b[0]) == pytest.approx(b1, abs=1e-14)
    with pytest.raises(UnsupportedForcingError, match="cannot be computed numerically"):
        fourier_series(sp.exp(-F0 * t**2), 2, 1)


@pytest.mark.parametrize("args, error, match", [
    ((t, 1, 0), SymvibTypeError, "terms must be a positive integer, got 0"),
    ((t, 1, True), SymvibTypeError, "terms must be a positive integer"),
    ((t, -1, 2), ModelError, "period T must be positive, got -1"),
    ((impulse(1), 1, 2), UnsupportedForcingError, "train of impulses"),
])
def test_fourier_series_refuses_bad_input(args, error, match):
    with pytest.raises(error, match=match):
        fourier_series(*args)


def test_series_converges_to_the_wave():
    """The square wave's partial sums approach it in the mean: the error falls with N."""
    wave = sp.Piecewise((1, t < sp.pi), (-1, True))
    series = [fourier_series(wave, 2 * sp.pi, n) for n in (1, 3, 9)]
    errors = [float(s.mean_square_error) for s in series]
    assert errors[0] > errors[1] > errors[2] > 0
    assert_allclose(errors[2], 1 - 8 / math.pi**2 * sum(1 / n**2 for n in (1, 3, 5, 7, 9)),
                    rtol=1e-12)
    assert np.isclose(float(series[2].expression.subs(t, 1)), 1, atol=0.2)
