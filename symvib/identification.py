"""The damping ratio from what engineers measure.

Three readings: the resonant and high-speed amplitudes of a rotating
unbalance (the lecture note's Fig. 11, Eq. 40), the logarithmic decrement of a free decay
(Eq. 26), and the half-power bandwidth of the magnification curve (Eq. 35);
with the quality factor Q. Every formula is exact for exact input; floats are
taken as the rationals of their decimal form.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._validate import constant
from ._verify import require_zero
from .errors import ModelError, SymvibTypeError

__all__ = [
    "UnbalancePeakReading",
    "damping_ratio_from_unbalance",
    "logarithmic_decrement",
    "damping_ratio_from_decrement",
    "decrement_from_damping_ratio",
    "half_power_frequencies",
    "damping_ratio_from_bandwidth",
    "quality_factor",
    "quality_factor_from_bandwidth",
]


def _require_greater(big: sp.Expr, small: sp.Expr, message: str) -> None:
    holds = (big - small).is_positive
    if holds is None:
        holds = sp.simplify(big - small).is_positive
    if holds is None:
        raise ModelError(message + "; the assumptions do not decide it")
    if not holds:
        raise ModelError(message)


# --- rotating unbalance (Eq. 40, Fig. 11) ---------------------------------------


@dataclass(frozen=True)
class UnbalancePeakReading:
    """ζ read from the true peak of Eq. 40, beside the lecture note's reading at r = 1.

    Attributes
    ----------
    zeta : Expr
        The damping ratio for which the peak of M X/(m e) equals the measured
        ratio X_res/X_high (the physical root, ζ < 1/√2).
    reading_at_resonance : Expr
        ζ = X_high/(2 X_res), the lecture note's reading (resonance taken at r = 1).
    relative_change : Expr
        ``zeta/reading_at_resonance - 1``: how much the exact reading changes ζ.
    peak_ratio : Expr
        The frequency ratio r = 1/sqrt(1 - 2ζ²) of the peak.
    """

    zeta: sp.Expr
    reading_at_resonance: sp.Expr
    relative_change: sp.Expr
    peak_ratio: sp.Expr

    def _repr_latex_(self) -> str:
        def shown(value: sp.Expr) -> str:
            text = sp.latex(value)
            if value.is_number and not value.is_Rational:
                text += f" \\approx {sp.latex(sp.N(value, 4))}"
            return text

        return (f"$\\displaystyle \\zeta = {shown(self.zeta)},\\quad "
                f"\\zeta_{{r = 1}} = {shown(self.reading_at_resonance)},\\quad "
                f"\\frac{{\\zeta}}{{\\zeta_{{r = 1}}}} - 1 = "
                f"{shown(self.relative_change)},\\quad "
                f"r_{{\\text{{peak}}}} = {shown(self.peak_ratio)}$")


def damping_ratio_from_unbalance(resonant_amplitude, high_speed_amplitude, *,
                                 exact_peak: bool = False):
    """Return ζ from the resonant and high-speed amplitudes of a rotating unbalance.

    Parameters
    ----------
    resonant_amplitude : expression
        X_res, the amplitude at resonance (0.60 cm in the lecture note's Fig. 11).
    high_speed_amplitude : expression
        X_high, the amplitude the response tends to far above resonance, which
        by Eq. 40 is m e/M (0.08 cm in Fig. 11). Any unit, the same for both.
    exact_peak : bool
        False (default): read the resonance at ω = ωn as the lecture note does and
        return ζ. True: read it as the true peak of Eq. 40 and return an
        :class:`UnbalancePeakReading` that also holds the lecture note's reading and
        the relative change.

    Returns
    -------
    Expr or UnbalancePeakReading

    Raises
    ------
    ModelError
        If an amplitude is not positive, or the resonant amplitude is not
        greater than the high-speed one (no damping ratio gives such a curve).

    Notes
    -----
    With a = X_high/X_res: at r = 1 Eq. 40 gives M X/(m e) = 1/(2ζ), so the
    lecture note's reading is ζ = a/2. The true peak lies at r = 1/sqrt(1 - 2ζ²) with
    value 1/(2ζ sqrt(1 - ζ²)); setting it to 1/a gives 4ζ⁴ - 4ζ² + a² = 0, a
    quadratic in ζ² whose root with ζ < 1/√2 is
    ζ = (sqrt(1 + a) - sqrt(1 - a))/2 = a/2 (1 + a²/8 + ...); the exact
    reading is larger by about a²/8. The result is checked by substitution.

    Examples
    --------
    The lecture note's worked example (Fig. 11): 0.60 cm at resonance, 0.08 cm far above.

    >>> damping_ratio_from_unbalance(0.60, 0.08)
    1/15
    >>> reading = damping_ratio_from_unbalance(0.60, 0.08, exact_peak=True)
    >>> reading.zeta
    (-sqrt(195) + sqrt(255))/30
    >>> round(float(reading.relative_change), 5)
    0.00224
    """
    if not isinstance(exact_peak, bool):
        raise SymvibTypeError(f"exact_peak must be True or False, got {exact_peak!r}")
    x_res = constant(resonant_amplitude, "resonant_amplitude", sign="positive")
    x_high = constant(high_speed_amplitude, "high_speed_amplitude", sign="positive")
    _require_greater(
        x_res, x_high,
        f"resonant_amplitude ({x_res}) must be greater than high_speed_amplitude ({x_high}): "
        "Eq. 40 rises above its high-speed limit m e/M at resonance only when ζ < 1/√2",
    )
    a = x_high / x_res
    at_resonance = a / 2
    if not exact_peak:
        return at_resonance
    tidy = sp.radsimp if a.is_number else (lambda expr: expr)
    z = tidy((sp.sqrt(1 + a) - sp.sqrt(1 - a)) / 2)
    peak_ratio = tidy(1 / (1 - a**2) ** sp.Rational(1, 4))       # 1/sqrt(1 - 2ζ²)
    peak_value = 1 / (2 * z * sp.sqrt(1 - z**2))
    require_zero(peak_value**2 - 1 / a**2, what="exact-peak reading of Eq. 40")
    require_zero(peak_ratio**4 * (1 - 2 * z**2) ** 2 - 1, what="peak frequency of Eq. 40")
    return UnbalancePeakReading(
        zeta=z,
        reading_at_resonance=at_resonance,
        relative_change=tidy(z / at_resonance - 1),
        peak_ratio=peak_ratio,
    )


# --- logarithmic decrement (Eq. 26) -------------------------------------------


def logarithmic_decrement(first_peak, later_peak, *, cycles: int = 1) -> sp.Expr:
    """Return the logarithmic decrement δ = (1/n) ln(x_0/x_n) of a free decay.

    Parameters
    ----------
    first_peak, later_peak : expression
        Two peak amplitudes of the underdamped free response, ``cycles`` damped
        periods apart (x_1 and x_2 for successive peaks).
    cycles : int
        n, the number of cycles between the two peaks (1 for successive peaks).

    Raises
    ------
    ModelError
        If a peak is not positive or the later peak is larger (a growing
        oscillation has no positive damping); if ``cycles`` is not a positive
        integer (:class:`SymvibTypeError` for a non-integer).

    Notes
    -----
    The underdamped response (Eq. 26) decays by e^{-ζωn τd} per damped
    period τd = 2π/ωd, so δ = ζωn τd = 2πζ/sqrt(1 - ζ²).

    Examples
    --------
    >>> logarithmic_decrement(2, 1)
    log(2)
    >>> logarithmic_decrement(8, 1, cycles=3)
    log(2)
    """
    if isinstance(cycles, bool) or not isinstance(cycles, (int, sp.Integer)):
        raise SymvibTypeError(f"cycles must be a positive integer, got {cycles!r}")
    if cycles < 1:
        raise ModelError(f"cycles must be a positive integer, got {cycles}")
    x0 = constant(first_peak, "first_peak", sign="positive")
    xn = constant(later_peak, "later_peak", sign="positive")
    if (x0 - xn).is_negative:
        raise ModelError(
            f"later_peak ({xn}) must not exceed first_peak ({x0}): a free response that "
            "grows has no positive damping"
        )
    return sp.expand_log(sp.log(sp.simplify(x0 / xn)), force=True) / cycles


def damping_ratio_from_decrement(delta) -> sp.Expr:
    """Return ζ = δ / sqrt(4π² + δ²) from the logarithmic decrement δ (exact).

    Raises
    ------
    ModelError
        If δ is negative.

    Examples
    --------
    >>> import sympy as sp
    >>> damping_ratio_from_decrement(2*sp.pi)
    sqrt(2)/2
    """
    delta = constant(delta, "logarithmic decrement delta", sign="nonnegative")
    return delta / sp.sqrt(4 * sp.pi**2 + delta**2)


def decrement_from_damping_ratio(zeta) -> sp.Expr:
    """Return δ = 2πζ / sqrt(1 - ζ²), the decrement of an underdamped system.

    Raises
    ------
    ModelError
        If ζ is negative or not below 1 (without oscillation there are no
        peaks to compare).

    Examples
    --------
    >>> import sympy as sp
    >>> decrement_from_damping_ratio(sp.sqrt(2)/2)
    2*pi
    """
    zeta = constant(zeta, "damping ratio zeta", sign="nonnegative")
    _require_greater(
        sp.Integer(1), zeta,
        f"damping ratio zeta must be less than 1 for a decrement, got {zeta}: only the "
        "underdamped response oscillates",
    )
    return 2 * sp.pi * zeta / sp.sqrt(1 - zeta**2)


# --- half-power bandwidth and quality factor (Eq. 35) ----------------------------


def half_power_frequencies(zeta) -> tuple:
    """Return the half-power frequency ratios (r1, r2) of Eq. 35, exactly.

    They are where the magnification factor Xk/F0 falls to Q/√2, Q = 1/(2ζ)
    being its value at r = 1: the power is half that at r = 1 (the usual
    convention; the true peak of Eq. 35, at r = sqrt(1 - 2ζ²), is slightly higher).

    Raises
    ------
    ModelError
        If ζ is not positive, or ζ >= √2/4, when the curve never falls to
        Q/√2 below resonance (no lower half-power point).

    Notes
    -----
    (1 - r²)² + (2ζr)² = 8ζ² gives r² = 1 - 2ζ² ∓ 2ζ sqrt(1 + ζ²).

    Examples
    --------
    >>> import sympy as sp
    >>> half_power_frequencies(sp.Rational(1, 10))
    (sqrt(49/50 - sqrt(101)/50), sqrt(sqrt(101)/50 + 49/50))
    """
    zeta = constant(zeta, "damping ratio zeta", sign="positive")
    _require_greater(
        sp.sqrt(2) / 4, zeta,
        f"damping ratio zeta must be less than sqrt(2)/4 for two half-power points, got {zeta}",
    )
    spread = 2 * zeta * sp.sqrt(1 + zeta**2)
    return (sp.sqrt(1 - 2 * zeta**2 - spread), sp.sqrt(1 - 2 * zeta**2 + spread))


def _band(omega_1, omega_2, natural_frequency):
    w1 = constant(omega_1, "omega_1", sign="positive")
    w2 = constant(omega_2, "omega_2", sign="positive")
    wn = constant(natural_frequency, "natural_frequency", sign="positive")
    _require_greater(w2, w1, f"omega_2 ({w2}) must be greater than omega_1 ({w1})")
    return w1, w2, wn


def damping_ratio_from_bandwidth(omega_1, omega_2, natural_frequency, *,
                                 exact: bool = False) -> sp.Expr:
    """Return ζ from the half-power frequencies ω1 < ω2 and ωn.

    Parameters
    ----------
    omega_1, omega_2 : expression
        The half-power frequencies (Eq. 35 at Q/√2), in any unit.
    natural_frequency : expression
        ωn, in the same unit.
    exact : bool
        False (default): the usual ζ ≈ (ω2 - ω1)/(2ωn). True: the exact
        inversion of Eq. 35.

    Notes
    -----
    From :func:`half_power_frequencies`, r2² - r1² = 4ζ sqrt(1 + ζ²) exactly,
    so with D = (ω2² - ω1²)/ωn², ζ = sqrt((sqrt(1 + D²/4) - 1)/2). The usual
    formula takes r1 + r2 ≈ 2: it overestimates ζ by the relative amount
    2ζ² + O(ζ⁴) (0.5 % at ζ = 0.05, 2 % at ζ = 0.1).

    Examples
    --------
    >>> damping_ratio_from_bandwidth(95, 105, 100)
    1/20
    >>> import sympy as sp
    >>> r1, r2 = half_power_frequencies(sp.Rational(1, 10))
    >>> damping_ratio_from_bandwidth(r1, r2, 1, exact=True)
    1/10
    """
    if not isinstance(exact, bool):
        raise SymvibTypeError(f"exact must be True or False, got {exact!r}")
    w1, w2, wn = _band(omega_1, omega_2, natural_frequency)
    if not exact:
        return (w2 - w1) / (2 * wn)
    d = sp.expand((w2**2 - w1**2) / wn**2)
    return sp.sqrt((sp.sqrt(1 + d**2 / 4) - 1) / 2)


def quality_factor(zeta) -> sp.Expr:
    """Return the quality factor Q = 1/(2ζ), the magnification at resonance (Eq. 35).

    Examples
    --------
    >>> quality_factor(0.05)
    10
    """
    return 1 / (2 * constant(zeta, "damping ratio zeta", sign="positive"))


def quality_factor_from_bandwidth(omega_1, omega_2, natural_frequency) -> sp.Expr:
    """Return Q = ωn/(ω2 - ω1) from the half-power frequencies (approximate, as ζ).

    Examples
    --------
    >>> quality_factor_from_bandwidth(95, 105, 100)
    10
    """
    w1, w2, wn = _band(omega_1, omega_2, natural_frequency)
    return wn / (w2 - w1)
