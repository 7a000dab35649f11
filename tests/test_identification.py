"""Identification of ζ from measurements: the seed's worked example (Fig. 11,
Eq. 40), the logarithmic decrement (Eq. 26), the half-power bandwidth (Eq. 35)."""

from decimal import Decimal
from fractions import Fraction

import pytest
import sympy as sp

import symvib
from symvib import SDOF, ModelError, SymvibTypeError, t
from symvib.identification import (
    UnbalancePeakReading,
    damping_ratio_from_bandwidth,
    damping_ratio_from_decrement,
    damping_ratio_from_unbalance,
    decrement_from_damping_ratio,
    half_power_frequencies,
    logarithmic_decrement,
    quality_factor,
    quality_factor_from_bandwidth,
)

r = sp.Symbol("r", positive=True)


def eq35(ratio, z):
    """Xk/F0 (Eq. 35), written out here independently of symvib."""
    return 1 / sp.sqrt((1 - ratio**2) ** 2 + (2 * z * ratio) ** 2)


def eq40(ratio, z):
    """M X/(m e) (Eq. 40), written out here independently of symvib."""
    return ratio**2 / sp.sqrt((1 - ratio**2) ** 2 + (2 * z * ratio) ** 2)


# --- Fig. 11: the worked example -------------------------------------------------


def test_fig11_worked_example_gives_one_fifteenth():
    """Fig. 11 / Eq. 40: 0.60 cm at resonance, 0.08 cm far above -> ζ = 0.08/(2·0.60)."""
    zeta = symvib.damping_ratio_from_unbalance(0.60, 0.08)
    assert zeta == sp.Rational(1, 15)
    assert round(float(zeta), 4) == 0.0667


@pytest.mark.parametrize("resonant, high", [
    (0.6, 0.08),
    (sp.Rational(3, 5), sp.Rational(2, 25)),
    (Fraction(3, 5), Fraction(2, 25)),
    (Decimal("0.60"), Decimal("0.08")),
    (60, 8),
    (sp.Float("0.6"), sp.Float("0.08")),
])
def test_fig11_exact_for_every_exact_input_type(resonant, high):
    """Fig. 11: floats, Fractions, Decimals and integers are taken as exact rationals."""
    assert damping_ratio_from_unbalance(resonant, high) == sp.Rational(1, 15)


@pytest.mark.parametrize("zeta", [sp.Rational(1, 15), sp.Rational(1, 10), sp.Rational(1, 4),
                                  sp.Rational(2, 5)])
def test_reading_at_resonance_inverts_eq40_at_r_equal_1(zeta):
    """Eq. 40 at r = 1 is 1/(2ζ); the seed's reading gives ζ back exactly."""
    high = sp.Rational(2, 25)
    resonant = eq40(1, zeta) * high
    assert damping_ratio_from_unbalance(resonant, high) == zeta


@pytest.mark.parametrize("zeta", [sp.Rational(1, 15), sp.Rational(1, 10), sp.Rational(1, 4),
                                  sp.Rational(1, 2), sp.Rational(7, 10)])
def test_exact_peak_inverts_the_true_peak_of_eq40(zeta):
    """Eq. 40 peaks at r = 1/sqrt(1 - 2ζ²); reading that peak gives ζ back exactly."""
    high = sp.Rational(1, 10)
    peak_r = 1 / sp.sqrt(1 - 2 * zeta**2)
    assert sp.simplify(sp.diff(eq40(r, zeta), r).subs(r, peak_r)) == 0
    reading = damping_ratio_from_unbalance(eq40(peak_r, zeta) * high, high, exact_peak=True)
    assert isinstance(reading, UnbalancePeakReading)
    assert sp.simplify(reading.zeta - zeta) == 0
    assert sp.simplify(reading.peak_ratio - peak_r) == 0
    assert sp.simplify(reading.reading_at_resonance - 1 / (2 * eq40(peak_r, zeta))) == 0


def test_fig11_exact_peak_changes_zeta_by_a_fifth_of_a_percent():
    """Fig. 11 read at the true peak of Eq. 40: ζ = (√255 - √195)/30, 0.224 % above 1/15."""
    reading = damping_ratio_from_unbalance(0.60, 0.08, exact_peak=True)
    assert sp.expand(reading.zeta - (sp.sqrt(255) - sp.sqrt(195)) / 30) == 0
    assert reading.reading_at_resonance == sp.Rational(1, 15)
    assert sp.simplify(reading.relative_change - (15 * reading.zeta - 1)) == 0
    a = sp.Rational(2, 15)                               # X_high / X_res
    change = float(reading.relative_change)
    assert 0.00223 < change < 0.00225
    assert abs(change - float(a**2 / 8)) < float(a**4)  # ≈ a²/8, as the Notes state
    assert float(reading.peak_ratio) == pytest.approx(1 / (1 - 2 * (1 / 15) ** 2) ** 0.5, rel=1e-3)


def test_exact_peak_with_symbolic_amplitudes():
    """Eq. 40 with X_res = X(1 + p): ζ in closed form, its peak equal to 1 + p."""
    X, p = sp.symbols("X p", positive=True)
    reading = damping_ratio_from_unbalance(X * (1 + p), X, exact_peak=True)
    z = reading.zeta
    assert sp.simplify(1 / (4 * z**2 * (1 - z**2)) - (1 + p) ** 2) == 0
    assert sp.simplify(damping_ratio_from_unbalance(X * (1 + p), X) - 1 / (2 * (1 + p))) == 0


@pytest.mark.parametrize("resonant, high, error, message", [
    (0, 0.08, ModelError, "resonant_amplitude must be positive, got 0"),
    (0.6, -0.08, ModelError, "high_speed_amplitude must be positive, got -2/25"),
    (0.08, 0.08, ModelError, r"must be greater than high_speed_amplitude \(2/25\)"),
    (0.05, 0.08, ModelError, "must be greater than"),
    ("0.6", 0.08, SymvibTypeError, "got the string '0.6'"),
    (float("nan"), 0.08, ModelError, "must be finite"),
    (sp.Symbol("X"), 0.08, ModelError, "assumptions do not decide"),
])
def test_unbalance_bad_readings_raise(resonant, high, error, message):
    """Amplitudes that admit no damping ratio are refused with a clear message."""
    with pytest.raises(error, match=message):
        damping_ratio_from_unbalance(resonant, high)


def test_unbalance_undecided_order_raises():
    """Positive symbols whose order is unknown: whether X_res > X_high is not decided."""
    a, b = sp.symbols("a b", positive=True)
    with pytest.raises(ModelError, match="the assumptions do not decide it"):
        damping_ratio_from_unbalance(a, b)


def test_unbalance_exact_peak_must_be_a_bool():
    with pytest.raises(SymvibTypeError, match="exact_peak must be True or False"):
        damping_ratio_from_unbalance(0.6, 0.08, exact_peak="yes")


# --- logarithmic decrement (Eq. 26) ----------------------------------------------


@pytest.mark.parametrize("first, later, cycles, expected", [
    (2, 1, 1, sp.log(2)),
    (8, 1, 3, sp.log(2)),
    (1, 1, 1, 0),
    (sp.E, 1, 2, sp.Rational(1, 2)),
    (0.5, 0.25, 1, sp.log(2)),
])
def test_logarithmic_decrement_values(first, later, cycles, expected):
    """δ = (1/n) ln(x_0/x_n)."""
    assert sp.simplify(logarithmic_decrement(first, later, cycles=cycles) - expected) == 0


UNDERDAMPED = [(1, 1, 4), (2, 3, 50), (1, sp.Rational(1, 5), 1), (3, 10, 12)]


@pytest.mark.parametrize("m, c, k", UNDERDAMPED)
@pytest.mark.parametrize("cycles", [1, 3])
def test_decrement_of_symvib_free_response_gives_zeta(m, c, k, cycles):
    """Eq. 26: peaks of the underdamped free response n damped periods apart have the
    ratio e^{n ζ ωn τd}; their decrement gives ζ back exactly."""
    model = SDOF(m, c, k)
    x = model.free_response(0, 1).rhs                      # e^{-σt} sin(ωd t)/ωd
    zeta, wn, wd = model.damping_ratio, model.natural_frequency, model.damped_frequency
    tau_d = 2 * sp.pi / wd
    sigma = zeta * wn
    t_peak = sp.atan(wd / sigma) / wd                      # first maximum
    assert sp.simplify(sp.diff(x, t).subs(t, t_peak)) == 0
    assert float(sp.diff(x, t, 2).subs(t, t_peak)) < 0
    first, later = x.subs(t, t_peak), x.subs(t, t_peak + cycles * tau_d)
    # exactly, by identities: powsimp merges the exponentials, expansion reduces sin(x + 2πn)
    assert sp.expand(sp.powsimp(first / later) - sp.exp(cycles * zeta * wn * tau_d)) == 0
    delta = logarithmic_decrement(first, later, cycles=cycles)
    assert sp.simplify(delta - 2 * sp.pi * zeta / sp.sqrt(1 - zeta**2)) == 0
    assert sp.simplify(damping_ratio_from_decrement(delta) - zeta) == 0


def test_decrement_ratio_holds_at_any_time_for_a_symbolic_model():
    """Eq. 26: x(t)/x(t + τd) = e^{ζωn τd} for the symbolic underdamped response."""
    m, c, k = sp.symbols("m c k", positive=True)
    model = SDOF(m, c, k)
    x = model.free_response(case="underdamped").rhs
    sigma, wd = c / (2 * m), sp.sqrt(4 * k * m - c**2) / (2 * m)
    shifted = x.subs(t, t + 2 * sp.pi / wd)
    ratio = sp.simplify(sp.expand_trig(sp.expand(shifted)) / x)
    assert sp.simplify(ratio - sp.exp(-sigma * 2 * sp.pi / wd)) == 0


@pytest.mark.parametrize("zeta", [0, sp.Rational(1, 20), sp.Rational(1, 2), sp.sqrt(2) / 2,
                                  sp.Rational(9, 10), 0.3])
def test_decrement_and_damping_ratio_are_inverse(zeta):
    """ζ = δ/sqrt(4π² + δ²) inverts δ = 2πζ/sqrt(1 - ζ²)."""
    zeta = sp.nsimplify(zeta)
    assert sp.simplify(damping_ratio_from_decrement(decrement_from_damping_ratio(zeta)) - zeta) == 0


def test_decrement_formulas_symbolically():
    """The two relations invert each other for a symbolic decrement."""
    delta = sp.Symbol("delta", positive=True)
    zeta = damping_ratio_from_decrement(delta)
    assert sp.simplify(2 * sp.pi * zeta / sp.sqrt(1 - zeta**2) - delta) == 0


@pytest.mark.parametrize("call, error, message", [
    (lambda: logarithmic_decrement(1, 2), ModelError, r"later_peak \(2\) must not exceed"),
    (lambda: logarithmic_decrement(0, 1), ModelError, "first_peak must be positive"),
    (lambda: logarithmic_decrement(2, -1), ModelError, "later_peak must be positive"),
    (lambda: logarithmic_decrement(2, 1, cycles=0), ModelError, "cycles must be a positive"),
    (lambda: logarithmic_decrement(2, 1, cycles=1.5), SymvibTypeError, "cycles must be a positive"),
    (lambda: logarithmic_decrement(2, 1, cycles=True), SymvibTypeError, "got True"),
    (lambda: damping_ratio_from_decrement(-1), ModelError, "must be non-negative, got -1"),
    (lambda: decrement_from_damping_ratio(1), ModelError, "must be less than 1"),
    (lambda: decrement_from_damping_ratio(-0.1), ModelError, "must be non-negative"),
])
def test_decrement_bad_input_raises(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_decrement_of_undecided_sign_is_accepted():
    """Eq. 26: a δ whose sign the assumptions leave open gives the formula (one policy)."""
    d = sp.Symbol("d")
    assert damping_ratio_from_decrement(d) == d / sp.sqrt(4 * sp.pi**2 + d**2)


# --- half-power bandwidth and Q (Eq. 35) -------------------------------------------


HALF_POWER_ZETAS = [sp.Rational(1, 100), sp.Rational(1, 20), sp.Rational(1, 10),
                    sp.Rational(1, 5), sp.Rational(3, 10)]


@pytest.mark.parametrize("zeta", HALF_POWER_ZETAS)
def test_half_power_points_lie_on_eq35_at_q_over_root_2(zeta):
    """Eq. 35 at r1 and r2 equals Q/√2 = 1/(2√2 ζ); r1 < 1 < r2."""
    r1, r2 = half_power_frequencies(zeta)
    for ratio in (r1, r2):
        assert sp.simplify(eq35(ratio, zeta) ** 2 - 1 / (8 * zeta**2)) == 0
    assert float(r1) < 1 < float(r2)


@pytest.mark.parametrize("zeta", HALF_POWER_ZETAS)
@pytest.mark.parametrize("wn", [1, 10])
def test_exact_bandwidth_formula_gives_zeta_back(zeta, wn):
    """Eq. 35 inverted exactly: (ω1, ω2, ωn) from ζ give ζ back."""
    r1, r2 = half_power_frequencies(zeta)
    got = damping_ratio_from_bandwidth(wn * r1, wn * r2, wn, exact=True)
    assert sp.simplify(got - zeta) == 0


@pytest.mark.parametrize("zeta, low, high", [
    (sp.Rational(1, 100), 0.0002, 0.000201),
    (sp.Rational(1, 20), 0.0050, 0.00505),      # 0.5 % at ζ = 0.05 (docstring)
    (sp.Rational(1, 10), 0.0205, 0.0207),       # 2 % at ζ = 0.1 (docstring)
    (sp.Rational(1, 5), 0.091, 0.0925),
])
def test_approximate_bandwidth_error_is_about_two_zeta_squared(zeta, low, high):
    """ζ ≈ (ω2 - ω1)/(2ωn) overestimates ζ by 2ζ² + 6ζ⁴ + ... (stated in the docs)."""
    r1, r2 = half_power_frequencies(zeta)
    error = float(damping_ratio_from_bandwidth(r1, r2, 1) / zeta - 1)
    assert low < error < high


def test_approximate_bandwidth_error_series():
    """The error of the usual formula, as a series in ζ: 2ζ² + 6ζ⁴ + ..."""
    z = sp.Symbol("z", positive=True)
    spread = 2 * z * sp.sqrt(1 + z**2)
    r1, r2 = sp.sqrt(1 - 2 * z**2 - spread), sp.sqrt(1 - 2 * z**2 + spread)
    assert half_power_frequencies(sp.Rational(1, 7)) == tuple(v.subs(z, sp.Rational(1, 7))
                                                              for v in (r1, r2))
    series = sp.series((r2 - r1) / (2 * z) - 1, z, 0, 6).removeO()
    assert sp.expand(series) == 2 * z**2 + 6 * z**4


@pytest.mark.parametrize("zeta", [sp.Rational(1, 20), sp.Rational(1, 4), 1])
def test_quality_factor_is_eq35_at_resonance(zeta):
    """Q = 1/(2ζ) = Xk/F0 at r = 1 (Eq. 35)."""
    assert quality_factor(zeta) == eq35(1, zeta)


def test_quality_factor_from_bandwidth_matches_approximate_zeta():
    """Q = ωn/(ω2 - ω1) = 1/(2ζ) with the approximate ζ."""
    assert quality_factor_from_bandwidth(95, 105, 100) == 10
    assert quality_factor_from_bandwidth(95, 105, 100) == quality_factor(
        damping_ratio_from_bandwidth(95, 105, 100))


@pytest.mark.parametrize("call, error, message", [
    (lambda: half_power_frequencies(sp.sqrt(2) / 4), ModelError, "less than sqrt\\(2\\)/4"),
    (lambda: half_power_frequencies(0.5), ModelError, "less than sqrt\\(2\\)/4"),
    (lambda: half_power_frequencies(0), ModelError, "zeta must be positive, got 0"),
    (lambda: damping_ratio_from_bandwidth(105, 95, 100), ModelError,
     r"omega_2 \(95\) must be greater than omega_1 \(105\)"),
    (lambda: damping_ratio_from_bandwidth(95, 105, 0), ModelError, "natural_frequency must be"),
    (lambda: damping_ratio_from_bandwidth(95, 105, 100, exact=1), SymvibTypeError,
     "exact must be True or False"),
    (lambda: quality_factor(0), ModelError, "zeta must be positive"),
    (lambda: quality_factor_from_bandwidth(100, 100, 100), ModelError, "must be greater"),
])
def test_bandwidth_bad_input_raises(call, error, message):
    with pytest.raises(error, match=message):
        call()
