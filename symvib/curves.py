"""The curves in the frequency ratio r = ω/ωn and the damping ratio ζ, and their peaks.

One exact detuning, 1 - r² written (1 - r)(1 + r) (exact in floating point
near r = 1, where 1 - r is), under every curve:

    X k / F0 = 1 / sqrt((1 - r²)² + (2 ζ r)²)                  (Eq. 35)
    φ = atan2(2 ζ r, 1 - r²)                                   (Eq. 36)
    M X / (m e) = r² / sqrt((1 - r²)² + (2 ζ r)²)              (Eq. 40)
    X / Y = sqrt(1 + (2 ζ r)²) / sqrt((1 - r²)² + (2 ζ r)²)    (transmissibility)

and the relative motion of base excitation, Z/Y (the curve of Eq. 40) and its
lag (that of Eq. 36). :func:`magnification_peak`, :func:`unbalance_peak` and
:func:`peak_of_transmissibility` give where each curve peaks and its value.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._validate import constant
from .errors import ModelError, ResonanceError

__all__ = [
    "magnification_factor",
    "phase_angle",
    "unbalance_ratio",
    "displacement_transmissibility",
    "force_transmissibility",
    "transmissibility_phase",
    "relative_motion_ratio",
    "relative_motion_phase",
    "ResonancePeak",
    "magnification_peak",
    "unbalance_peak",
    "peak_of_transmissibility",
]


# --- nondimensional curves (Eqs. 35, 36, 40) ------------------------------


def _ratio_and_zeta(r, zeta) -> tuple[sp.Expr, sp.Expr]:
    r, zeta = _nonnegative_ratio_and_zeta(r, zeta)
    if zeta.is_zero and (r - 1).is_zero:
        raise ResonanceError(
            "an undamped system (zeta = 0) at resonance (r = 1) has no steady state: the "
            "amplitude grows without bound (x = -F0 t cos(wn t)/(2 m wn)); use SDOF.response()"
        )
    return r, zeta


def _detuning(r: sp.Expr) -> sp.Expr:
    """1 - r², written (1 - r)(1 + r): exact in floating point near r = 1, where 1 - r is."""
    return (1 - r) * (1 + r)


def _denominator(r: sp.Expr, zeta: sp.Expr) -> sp.Expr:
    return sp.sqrt(_detuning(r) ** 2 + (2 * zeta * r) ** 2)


def magnification_factor(r, zeta) -> sp.Expr:
    """Return the magnification factor X k / F0 (Eq. 35).

    Parameters
    ----------
    r : expression
        The frequency ratio ω/ωn, r >= 0.
    zeta : expression
        The damping ratio ζ >= 0.

    Returns
    -------
    sympy.Expr
        ``1 / sqrt((1 - r**2)**2 + (2*zeta*r)**2)``, with 1 - r² written
        (1 - r)(1 + r).

    Raises
    ------
    ModelError
        If r or ζ is negative or not real.
    ResonanceError
        For ζ = 0 at r = 1, where the amplitude is unbounded.

    Notes
    -----
    The steady amplitude over the static deflection F0/k, Eq. 35.
    Written with (1 - r)(1 + r) for 1 - r², so that an evaluator keeps every
    digit near resonance (1 - r is exact in floating point there, 1 - r**2
    is not: it would lose ε/(4ζ) relatively at r ≈ 1). At r = 1, ζ = 0 an
    evaluator gives +inf (the true value).

    Examples
    --------
    >>> from symvib import r, zeta
    >>> magnification_factor(r, zeta)
    1/sqrt(4*r**2*zeta**2 + (1 - r)**2*(r + 1)**2)
    >>> magnification_factor(1, zeta)
    1/(2*zeta)
    >>> magnification_factor(0.5, 0)
    4/3
    """
    r, zeta = _ratio_and_zeta(r, zeta)
    return 1 / _denominator(r, zeta)


def phase_angle(r, zeta) -> sp.Expr:
    """Return the phase lag φ of the steady state behind the force (Eq. 36).

    Parameters
    ----------
    r : expression
        The frequency ratio ω/ωn, r >= 0.
    zeta : expression
        The damping ratio ζ >= 0.

    Returns
    -------
    sympy.Expr
        ``atan2(2*zeta*r, 1 - r**2)``, with 1 - r² written (1 - r)(1 + r),
        in [0, π]: 0 at r = 0, π/2 at r = 1, tending to π above resonance.

    Raises
    ------
    ModelError
        If r or ζ is negative or not real.
    ResonanceError
        For ζ = 0 at r = 1, where the phase is undefined.

    Notes
    -----
    Eq. 36 reads tan φ = 2ζr/(1 - r²); the two-argument arctangent keeps
    φ in [0, π], as Fig. 9 of the lecture note draws it. (1 - r)(1 + r) keeps an
    evaluator exact near r = 1. At r = 1, ζ = 0, where φ is undefined, an
    evaluator gives atan2(0, 0) = 0.

    Examples
    --------
    >>> from symvib import r, zeta
    >>> phase_angle(r, zeta)
    atan2(2*r*zeta, (1 - r)*(r + 1))
    >>> phase_angle(1, 0.1)
    pi/2
    >>> phase_angle(2, 0)
    pi
    """
    r, zeta = _ratio_and_zeta(r, zeta)
    return sp.atan2(2 * zeta * r, _detuning(r))


def unbalance_ratio(r, zeta) -> sp.Expr:
    """Return the rotating-unbalance amplitude ratio M X / (m e) (Eq. 40).

    Parameters
    ----------
    r : expression
        The frequency ratio ω/ωn, r >= 0.
    zeta : expression
        The damping ratio ζ >= 0.

    Returns
    -------
    sympy.Expr
        ``r**2 / sqrt((1 - r**2)**2 + (2*zeta*r)**2)`` (1 - r² as
        (1 - r)(1 + r)); 1/(2ζ) at r = 1 and tending to 1 for r >> 1.

    Raises
    ------
    ModelError
        If r or ζ is negative or not real.
    ResonanceError
        For ζ = 0 at r = 1.

    Notes
    -----
    The phase is that of Eq. 36 (Eq. 41): :func:`phase_angle`.

    Examples
    --------
    >>> from symvib import r, zeta
    >>> unbalance_ratio(r, zeta)
    r**2/sqrt(4*r**2*zeta**2 + (1 - r)**2*(r + 1)**2)
    >>> unbalance_ratio(1, zeta)
    1/(2*zeta)
    """
    r, zeta = _ratio_and_zeta(r, zeta)
    return r**2 / _denominator(r, zeta)


@dataclass(frozen=True)
class ResonancePeak:
    """The maximum of a response curve: at ``ratio`` = ω/ωn it takes ``value``.

    ``condition`` is where the curve has that peak (ζ < 1/√2), ``True`` when
    the numbers decide it.
    """

    ratio: sp.Expr
    value: sp.Expr
    condition: sp.Basic = sp.true

    def _repr_latex_(self) -> str:
        return (f"$\\displaystyle r_{{peak}} = {sp.latex(self.ratio)},\\quad "
                f"\\text{{peak}} = {sp.latex(self.value)}$")


def _peak(zeta, curve: str, falls: str) -> tuple[sp.Expr, sp.Basic]:
    zeta = constant(zeta, "damping ratio zeta", sign="nonnegative")
    if zeta.is_zero:
        raise ResonanceError(
            f"an undamped system (zeta = 0) has no finite peak: the {curve} is unbounded at r = 1"
        )
    condition = sp.And(zeta > 0, zeta < 1 / sp.sqrt(2))
    if condition is sp.false:
        raise ModelError(
            f"the {curve} has no resonance peak for zeta = {zeta} >= 1/sqrt(2): it {falls}"
        )
    return zeta, condition


def magnification_peak(zeta) -> ResonancePeak:
    """Return the peak of the magnification factor (Eq. 35).

    Parameters
    ----------
    zeta : expression
        The damping ratio, 0 < ζ < 1/√2.

    Returns
    -------
    ResonancePeak
        ``ratio = sqrt(1 - 2 ζ²)``, ``value = 1/(2 ζ sqrt(1 - ζ²))``.

    Raises
    ------
    ResonanceError
        For ζ = 0: the curve is unbounded at r = 1.
    ModelError
        For ζ >= 1/√2, where the curve falls monotonically from 1 at r = 0
        (no peak), or a negative ζ.

    Notes
    -----
    d/dr of Eq. 35 vanishes where r² = 1 - 2ζ²; the peak lies below r = 1.

    Examples
    --------
    >>> import sympy as sp
    >>> peak = magnification_peak(sp.Rational(1, 10))
    >>> peak.ratio, peak.value
    (7*sqrt(2)/10, 50*sqrt(11)/33)
    """
    zeta, condition = _peak(zeta, "magnification factor", "falls monotonically from 1 at r = 0")
    return ResonancePeak(sp.sqrt(1 - 2 * zeta**2), 1 / (2 * zeta * sp.sqrt(1 - zeta**2)),
                         condition)


def unbalance_peak(zeta) -> ResonancePeak:
    """Return the peak of the unbalance ratio M X/(m e) (Eq. 40).

    Parameters
    ----------
    zeta : expression
        The damping ratio, 0 < ζ < 1/√2.

    Returns
    -------
    ResonancePeak
        ``ratio = 1/sqrt(1 - 2 ζ²)``, ``value = 1/(2 ζ sqrt(1 - ζ²))``.

    Raises
    ------
    ResonanceError
        For ζ = 0: the curve is unbounded at r = 1.
    ModelError
        For ζ >= 1/√2, where the curve rises monotonically towards 1 (no
        peak), or a negative ζ.

    Notes
    -----
    The peak lies above r = 1 (the worked example of Fig. 11).

    Examples
    --------
    >>> import sympy as sp
    >>> peak = unbalance_peak(sp.Rational(1, 10))
    >>> peak.ratio, peak.value
    (5*sqrt(2)/7, 50*sqrt(11)/33)
    """
    zeta, condition = _peak(zeta, "unbalance ratio", "rises monotonically towards 1")
    return ResonancePeak(1 / sp.sqrt(1 - 2 * zeta**2), 1 / (2 * zeta * sp.sqrt(1 - zeta**2)),
                         condition)



def _nonnegative(value, what: str) -> sp.Expr:
    return constant(value, what, sign="nonnegative")


def _nonnegative_ratio_and_zeta(r, zeta) -> tuple:
    return (_nonnegative(r, "frequency ratio r"), _nonnegative(zeta, "damping ratio zeta"))


def _off_resonance(r, zeta, what: str) -> tuple:
    """r and ζ, refusing the undamped resonance r = 1, ζ = 0, where ``what`` is undefined."""
    r, zeta = _nonnegative_ratio_and_zeta(r, zeta)
    if zeta.is_zero and (r - 1).is_zero:
        raise ResonanceError(
            f"the {what} is undefined at r = 1 with zeta = 0: the undamped system at "
            "resonance has no steady state"
        )
    return r, zeta


# --- base excitation: nondimensional curves --------------------------------------


def displacement_transmissibility(r, zeta) -> sp.Expr:
    """Return X/Y = sqrt(1 + (2ζr)²) / sqrt((1 - r²)² + (2ζr)²) for base motion Y sin ωt.

    The amplitude of the absolute motion of a mass whose base moves
    harmonically, the spring and damper acting on x - y.

    Raises
    ------
    ModelError
        If r or ζ is negative.
    ResonanceError
        At the undamped resonance r = 1, ζ = 0 (unbounded).

    Examples
    --------
    >>> from symvib import r, zeta
    >>> displacement_transmissibility(r, zeta)
    sqrt(4*r**2*zeta**2 + 1)/sqrt(4*r**2*zeta**2 + (1 - r)**2*(r + 1)**2)
    """
    r, zeta = _off_resonance(r, zeta, "transmissibility")
    return sp.sqrt(1 + (2 * zeta * r) ** 2) / _denominator(r, zeta)


def force_transmissibility(r, zeta) -> sp.Expr:
    """Return F_T/F0, the force passed to the foundation per unit harmonic force F0.

    The spring and damper pass F_T = k x + c x' of a mass driven by
    F0 sin ωt (Eq. 29); its amplitude ratio is the same expression as the
    displacement transmissibility X/Y, and lags the force by
    :func:`transmissibility_phase`.

    Examples
    --------
    >>> force_transmissibility(0, 0)
    1
    """
    return displacement_transmissibility(r, zeta)


def transmissibility_phase(r, zeta) -> sp.Expr:
    """Return the lag, in [0, π], of x behind y (and of F_T behind the force).

    Raises
    ------
    ResonanceError
        At r = 1 with ζ = 0, where the phase is undefined.

    Notes
    -----
    X/Y = (1 + 2iζr)/(1 - r² + 2iζr), whose argument is minus
    atan2(2ζr³, 1 - r² + (2ζr)²); atan2 keeps the lag in [0, π]. 1 - r² is
    written (1 - r)(1 + r), as under every curve here.

    Examples
    --------
    >>> from symvib import r, zeta
    >>> transmissibility_phase(r, zeta)
    atan2(2*r**3*zeta, 4*r**2*zeta**2 + (1 - r)*(r + 1))
    >>> transmissibility_phase(2, 0)
    pi
    """
    r, zeta = _off_resonance(r, zeta, "phase")
    return sp.atan2(2 * zeta * r**3, _detuning(r) + (2 * zeta * r) ** 2)


def relative_motion_ratio(r, zeta) -> sp.Expr:
    """Return Z/Y = r² / sqrt((1 - r²)² + (2ζr)²) for the relative motion z = x - y.

    The same curve as the unbalance ratio M X/(m e) of Eq. 40: both are
    driven by a force proportional to ω²; its peak is :func:`symvib.unbalance_peak`.

    Raises
    ------
    ModelError
        If r or ζ is negative.
    ResonanceError
        At r = 1, ζ = 0 (unbounded).

    Examples
    --------
    >>> from symvib import r, zeta
    >>> relative_motion_ratio(r, zeta)
    r**2/sqrt(4*r**2*zeta**2 + (1 - r)**2*(r + 1)**2)
    """
    r, zeta = _off_resonance(r, zeta, "relative motion ratio")
    return unbalance_ratio(r, zeta)


def relative_motion_phase(r, zeta) -> sp.Expr:
    """Return the lag, in [0, π], of z = x - y behind y: atan2(2ζr, 1 - r²) (as Eq. 36).

    Raises
    ------
    ResonanceError
        At r = 1 with ζ = 0, where the phase is undefined.

    Examples
    --------
    >>> relative_motion_phase(1, 1)
    pi/2
    """
    r, zeta = _off_resonance(r, zeta, "phase")
    return phase_angle(r, zeta)



def _evaluation_forms(r, zeta) -> tuple:
    """The curves in (r, ζ) an evaluator computes by a kernel of :mod:`symvib.special`.

    Pairs (kernel name, the curve's expression), products before the lone
    1/sqrt(...) they contain: :func:`symvib.numeric.evaluator` replaces each
    occurrence by its kernel, which neither overflows nor underflows.
    """
    return (("unbalance", unbalance_ratio(r, zeta)),
            ("transmissibility", displacement_transmissibility(r, zeta)),
            ("magnification", magnification_factor(r, zeta)),
            ("phase", phase_angle(r, zeta)),
            ("transmissibility_phase", transmissibility_phase(r, zeta)))


# --- the peak of the transmissibility ---------------------------------------------


def peak_of_transmissibility(zeta) -> ResonancePeak:
    """Return the peak of the transmissibility T = X/Y = F_T/F0.

    The peaks of Eq. 35 and Eq. 40 (and of Z/Y, the same curve as Eq. 40)
    are :func:`symvib.magnification_peak` and :func:`symvib.unbalance_peak`.

    Parameters
    ----------
    zeta : expression
        The damping ratio, ζ > 0.

    Returns
    -------
    ResonancePeak
        With w = sqrt(1 + 8ζ²): ``ratio = sqrt(2/(1 + w))`` (below 1) and
        ``value = (1 + w)^{3/2}/(2√2 ζ sqrt(3 + w))``. Unlike Eqs. 35 and 40,
        T has a peak for every ζ > 0 (it tends to r = 0, T = 1 as ζ grows);
        ``condition`` is ζ > 0 when the assumptions do not decide it.

    Raises
    ------
    ResonanceError
        For ζ = 0: T is unbounded at r = 1.
    ModelError
        For a negative ζ.

    Notes
    -----
    dT²/d(r²) = 0 gives 4ζ² r⁴ + 2r² - 2 = 0, so r² = 2/(1 + w). The value
    is (1 + w)/sqrt((w - 1)(w + 3)), written without the cancellation in
    w - 1 = 8ζ²/(1 + w).

    Examples
    --------
    >>> peak = peak_of_transmissibility(1)
    >>> peak.ratio, peak.value
    (sqrt(2)/2, 2*sqrt(3)/3)
    """
    zeta = _nonnegative(zeta, "damping ratio zeta")
    if zeta.is_zero:
        raise ResonanceError(
            "an undamped system (zeta = 0) has no finite peak: the transmissibility is "
            "unbounded at r = 1"
        )
    w = sp.sqrt(1 + 8 * zeta**2)
    value = (1 + w) ** sp.Rational(3, 2) / (2 * sp.sqrt(2) * zeta * sp.sqrt(3 + w))
    condition = sp.true if zeta.is_positive else sp.Gt(zeta, 0)
    return ResonancePeak(sp.sqrt(2 / (1 + w)), value, condition)


