"""ωn and ζ fitted from measured arrays: free decays (Eq. 26) and receptance curves (Eq. 35)."""

import numpy as np
import pytest
import sympy as sp

import symvib
from symvib import ModelError, SymvibTypeError
from symvib.identification import damping_ratio_from_decrement
from symvib.identify import (
    FreeDecayFit,
    FrequencyResponseFit,
    IdentificationError,
    from_free_decay,
    from_frf,
)


def _decay(m, c, k, x0, v0, time):
    """The exact free response of SDOF(m, c, k) (Eq. 26), through symvib's evaluator."""
    return symvib.SDOF(m, c, k).evaluator("free", x0=x0, v0=v0)(time)


def _receptance(omega, k, wn, zeta):
    """|X/F| = (1/k)/sqrt((1 - r²)² + (2ζr)²), written out here (Eq. 35 over k)."""
    r = omega / wn
    return (1 / k) / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


# --- free decay: noise-free ---------------------------------------------------------


@pytest.mark.parametrize("m, c, k, x0, v0, offset, samples, duration", [
    (1, sp.Rational(3, 100), 9, 1, 0, 0, 3001, 30),              # ζ = 0.005
    (2, sp.Rational(6, 5), 18, 1, sp.Rational(7, 10), -0.02, 4001, 10),   # ζ = 0.1, v0 ≠ 0
    (1, sp.Rational(6, 5), 9, 0, 3, 0.5, 4001, 10),              # ζ = 0.2, from x0 = 0
    (1, sp.Rational(9, 5), 9, -1, 0, 1e-3, 8001, 10),            # ζ = 0.3
    (1, sp.Rational(3, 10), 9, 1, 0, 0, 301, 10),                # 30 samples per period
])
def test_free_decay_noise_free_recovers_zeta_and_omega_n(m, c, k, x0, v0, offset, samples,
                                                         duration):
    """Noise-free: ζ and ωn to 1e-9 relative (Eq. 26), the offset to 1e-9."""
    model = symvib.SDOF(m, c, k)
    zeta, wn = float(model.damping_ratio), float(model.natural_frequency)
    time = np.linspace(0, duration, samples)
    fit = from_free_decay(time, _decay(m, c, k, x0, v0, time) + offset)
    assert isinstance(fit, FreeDecayFit)
    assert fit.damping_ratio == pytest.approx(zeta, rel=1e-9)
    assert fit.natural_frequency == pytest.approx(wn, rel=1e-9)
    assert fit.damped_frequency == pytest.approx(float(model.damped_frequency), rel=1e-9)
    delta = 2 * np.pi * zeta / np.sqrt(1 - zeta**2)
    assert fit.logarithmic_decrement == pytest.approx(delta, rel=1e-9)
    assert fit.offset == pytest.approx(offset, abs=1e-9)
    np.testing.assert_allclose(fit.half_cycle_decrements, delta / 2, rtol=1e-7)
    # the extrema lie π/ωd apart and are extrema of the exact response
    np.testing.assert_allclose(np.diff(fit.extremum_times), np.pi / fit.damped_frequency,
                               rtol=1e-9)
    exact = _decay(m, c, k, x0, v0, fit.extremum_times)
    np.testing.assert_allclose(fit.extremum_values, exact, rtol=1e-8)


def test_free_decay_sampled_nonuniformly():
    rng = np.random.default_rng(7)
    time = np.sort(rng.uniform(0, 10, 5000))
    fit = from_free_decay(time, _decay(1, sp.Rational(3, 5), 9, 1, 0, time))
    assert fit.damping_ratio == pytest.approx(0.1, rel=1e-6)
    assert fit.natural_frequency == pytest.approx(3, rel=1e-6)


# --- free decay: noisy -------------------------------------------------------------


@pytest.mark.parametrize("seed", range(6))
def test_free_decay_noisy_is_within_three_standard_errors(seed):
    zeta, wn = 0.03, 3 * np.pi
    wd = wn * np.sqrt(1 - zeta**2)
    time = np.linspace(0, 12, 3000)
    rng = np.random.default_rng(seed)
    x = (0.1 + np.exp(-zeta * wn * time) * np.cos(wd * time + 0.3)
         + rng.normal(0, 0.01, time.size))
    fit = from_free_decay(time, x)
    assert abs(fit.damping_ratio - zeta) < 3 * fit.damping_ratio_stderr
    assert abs(fit.natural_frequency - wn) < 3 * fit.natural_frequency_stderr
    assert abs(fit.damped_frequency - wd) < 3 * fit.damped_frequency_stderr
    assert 0 < fit.damping_ratio_stderr < 0.01 * zeta * 10
    assert fit.offset == pytest.approx(0.1, abs=0.01)


def test_free_decay_standard_errors_are_honest_over_many_records():
    """Over 60 noisy records the scatter of ζ is about its stated standard error."""
    zeta, wn = 0.05, 2 * np.pi
    wd = wn * np.sqrt(1 - zeta**2)
    time = np.linspace(0, 8, 2000)
    scores = []
    for seed in range(60):
        rng = np.random.default_rng(100 + seed)
        x = np.exp(-zeta * wn * time) * np.sin(wd * time) + rng.normal(0, 0.005, time.size)
        fit = from_free_decay(time, x)
        scores.append((fit.damping_ratio - zeta) / fit.damping_ratio_stderr)
    assert abs(np.mean(scores)) < 0.5
    assert 0.4 < np.std(scores) < 1.5


def test_rao_amplitude_falls_to_a_quarter_in_five_cycles():
    """m = 5 kg, k = 10 000 N/m, amplitude to 1/4 after five cycles: ζ = 0.0441,
    c = 2ζ sqrt(km) = 19.7 N s/m (Rao, Mechanical Vibrations, ch. 2)."""
    delta = sp.log(4) / 5
    zeta = damping_ratio_from_decrement(delta)
    assert round(float(zeta), 4) == 0.0441
    m, k = 5, 10_000
    c = 2 * zeta * sp.sqrt(k * m)
    assert round(float(c), 1) == 19.7
    time = np.linspace(0, 1.5, 6001)
    x = _decay(m, sp.nsimplify(float(c)), k, sp.Rational(1, 100), 0, time)
    fit = from_free_decay(time, x)
    assert fit.damping_ratio == pytest.approx(float(zeta), rel=1e-6)
    assert fit.logarithmic_decrement == pytest.approx(float(delta), rel=1e-6)
    assert 2 * fit.damping_ratio * fit.natural_frequency * m == pytest.approx(float(c), rel=1e-6)
    # five cycles = ten half cycles: the amplitude falls to 1/4
    values = np.abs(fit.extremum_values)
    assert values[10] / values[0] == pytest.approx(0.25, rel=1e-6)


def test_free_decay_repr_is_readable():
    time = np.linspace(0, 10, 4001)
    fit = from_free_decay(time, np.exp(-0.1 * time) * np.cos(2 * np.pi * time))
    text = repr(fit)
    assert text.startswith("FreeDecayFit(natural_frequency=6.28")
    assert "damping_ratio=0.0159" in text and " ± " in text and "extrema=" in text
    with pytest.raises(AttributeError):
        fit.damping_ratio = 0
    with pytest.raises(ValueError, match="read-only"):
        fit.extremum_times[0] = 0


# --- free decay: bad data ----------------------------------------------------------


def test_free_decay_errors_are_model_errors():
    assert issubclass(IdentificationError, ModelError)
    assert issubclass(IdentificationError, ValueError)


@pytest.mark.parametrize("t, x, message", [
    (np.arange(10.0), np.zeros(9), "t and x must have the same length, got 10 and 9"),
    (np.arange(5.0), np.zeros(5), "t needs at least 8 samples, got 5"),
    (np.array([0, 1, 2, 2, 4, 5, 6, 7, 8.0]), np.zeros(9),
     r"t must be strictly increasing, got 2.0 then 2.0 at index 2"),
    (np.arange(10.0), np.array([0, 1, np.nan, 0, 1, 0, 1, 0, 1, 0]),
     r"x must be finite, got nan at index 2"),
    (np.zeros((3, 3)), np.zeros((3, 3)), r"t must be one-dimensional, got shape \(3, 3\)"),
])
def test_free_decay_bad_arrays(t, x, message):
    with pytest.raises(IdentificationError, match=message):
        from_free_decay(t, x)


def test_free_decay_too_few_peaks():
    time = np.linspace(0, 1.2, 500)
    with pytest.raises(IdentificationError, match=r"found \d peaks and troughs .* at least 4"):
        from_free_decay(time, np.cos(2 * np.pi * time) * np.exp(-time))


def test_free_decay_too_coarse():
    time = np.linspace(0, 20, 101)            # 5 samples per period
    with pytest.raises(IdentificationError, match="sampled too coarsely: about 5.0 samples"):
        from_free_decay(time, np.cos(2 * np.pi * time) * np.exp(-0.05 * time))


def test_free_decay_that_grows():
    time = np.linspace(0, 10, 4001)
    with pytest.raises(IdentificationError, match=r"the peaks grow \(logarithmic decrement"):
        from_free_decay(time, np.exp(0.1 * time) * np.cos(2 * np.pi * time))


def test_free_decay_of_two_modes_is_refused():
    time = np.linspace(0, 10, 8001)
    x = np.exp(-0.05 * time) * (np.cos(2 * np.pi * time) + 0.9 * np.cos(2 * np.pi * 2.7 * time))
    with pytest.raises(IdentificationError, match="not a single-mode free decay"):
        from_free_decay(time, x)


def test_free_decay_non_numeric():
    with pytest.raises(SymvibTypeError, match="t must be an array of numbers, got list"):
        from_free_decay(["a", "b"], [1, 2])


# --- frequency response ------------------------------------------------------------


@pytest.mark.parametrize("k, wn, zeta, low, high, points", [
    (4e4, 100.0, 0.02, 50, 150, 201),
    (1e3, 10.0, 0.1, 1, 30, 120),
    (250.0, 3.0, 0.3, 0.3, 9, 80),
    (1e3, 10.0, 0.05, 9.0, 30, 60),      # the lower half-power point is outside the data
])
def test_frf_noise_free_recovers_the_parameters(k, wn, zeta, low, high, points):
    omega = np.linspace(low, high, points)
    fit = from_frf(omega, _receptance(omega, k, wn, zeta))
    assert isinstance(fit, FrequencyResponseFit)
    assert fit.natural_frequency == pytest.approx(wn, rel=1e-9)
    assert fit.damping_ratio == pytest.approx(zeta, rel=1e-9)
    assert fit.stiffness == pytest.approx(k, rel=1e-9)
    assert fit.mass == pytest.approx(k / wn**2, rel=1e-9)
    assert fit.static_compliance == pytest.approx(1 / k, rel=1e-9)
    assert fit.rms_log_residual < 1e-10


def test_frf_with_a_known_static_compliance():
    omega = np.linspace(50, 150, 101)
    fit = from_frf(omega, _receptance(omega, 4e4, 100.0, 0.02), static_compliance=1 / 4e4)
    assert fit.natural_frequency == pytest.approx(100, rel=1e-9)
    assert fit.damping_ratio == pytest.approx(0.02, rel=1e-9)
    assert fit.stiffness == 4e4 and fit.stiffness_stderr == 0
    assert fit.mass == pytest.approx(4, rel=1e-9)


@pytest.mark.parametrize("seed", range(6))
def test_frf_noisy_is_within_three_standard_errors(seed):
    """Two per cent multiplicative noise: ωn, ζ, k and m within 3 standard errors."""
    omega = np.linspace(20, 200, 150)
    k, wn, zeta = 1e3, 100.0, 0.05
    rng = np.random.default_rng(seed)
    measured = _receptance(omega, k, wn, zeta) * np.exp(rng.normal(0, 0.02, omega.size))
    fit = from_frf(omega, measured)
    assert abs(fit.natural_frequency - wn) < 3 * fit.natural_frequency_stderr
    assert abs(fit.damping_ratio - zeta) < 3 * fit.damping_ratio_stderr
    assert abs(fit.stiffness - k) < 3 * fit.stiffness_stderr
    assert abs(fit.mass - k / wn**2) < 3 * fit.mass_stderr
    assert fit.rms_log_residual == pytest.approx(0.02, rel=0.3)
    assert "FrequencyResponseFit(natural_frequency=" in repr(fit)


def test_frf_from_the_sdof_model_magnification():
    """The fitted curve is Eq. 35 scaled by 1/k: symvib's own magnification factor."""
    r, z = sp.symbols("r zeta", positive=True)
    curve = sp.lambdify((r, z), symvib.magnification_factor(r, z), "numpy")
    omega = np.linspace(5, 15, 81)
    fit = from_frf(omega, curve(omega / 10, 0.08) / 500)
    assert fit.natural_frequency == pytest.approx(10, rel=1e-9)
    assert fit.damping_ratio == pytest.approx(0.08, rel=1e-9)
    assert fit.stiffness == pytest.approx(500, rel=1e-9)


@pytest.mark.parametrize("omega, amplitude, options, message", [
    (np.linspace(1, 2, 10), np.ones(9), {}, "omega and amplitude must have the same length"),
    (np.linspace(1, 2, 4), np.ones(4), {}, "omega needs at least 5 samples, got 4"),
    (np.array([1, 3, 2, 4, 5.0]), np.ones(5), {}, "omega must be strictly increasing"),
    (np.linspace(0, 2, 6), np.ones(6), {}, "omega must be positive, got 0.0 at index 0"),
    (np.linspace(1, 2, 6), -np.ones(6), {}, "amplitude must be positive, got -1.0"),
    (np.linspace(1, 2, 6), np.array([1, 2, np.inf, 2, 1, 0.5]), {},
     "amplitude must be finite, got inf at index 2"),
    (np.linspace(1, 2, 6), np.linspace(1, 2, 6), {}, "largest value at the end of the data"),
    (np.linspace(1, 2, 6), np.array([1, 1.1, 1.2, 1.1, 1.0, 0.95]), {},
     "no half-power point"),
    (np.linspace(1, 2, 6), np.array([1, 2, 3, 2, 1, 0.5]), {"static_compliance": -1.0},
     "static_compliance must be positive, got -1.0"),
])
def test_frf_bad_data(omega, amplitude, options, message):
    with pytest.raises(IdentificationError, match=message):
        from_frf(omega, amplitude, **options)


def test_frf_non_numeric():
    with pytest.raises(SymvibTypeError, match="amplitude must be an array of numbers"):
        from_frf(np.linspace(1, 2, 6), object())
