"""ωn and ζ fitted from measured arrays: a free decay or a frequency response.

:func:`from_free_decay` reads a recorded free vibration the way the textbook
does — the logarithmic decrement of its peaks (Eq. 26) and their spacing, the
damped period — but over every peak and trough at once, by least squares,
with standard errors. :func:`from_frf` fits the single-degree-of-freedom
receptance |X/F| (Eq. 35 scaled by 1/k) to a measured amplitude curve,
starting from the peak and the half-power points.

The exact formulas are those of :mod:`symvib.identification`; here they are
applied to noisy numbers. This module needs scipy and is loaded on first use
(``symvib.identify``), so ``import symvib`` does not import scipy; scipy.signal
and scipy.optimize are imported by the functions that use them (0.45 s of
CPU that a process importing this module for its names need not spend).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from .errors import ModelError, SymvibTypeError
from .identification import damping_ratio_from_decrement

__all__ = ["IdentificationError", "FreeDecayFit", "FrequencyResponseFit",
           "from_free_decay", "from_frf"]


class IdentificationError(ModelError):
    """Measured data from which the parameters cannot be fitted (the problem is named).

    Too few peaks, non-finite or unsorted samples, arrays of different lengths,
    a response that grows, a curve without a resonance peak.
    """


# ζ(δ) and ωn(ωd, δ) are the exact formulas of symvib.identification (Eq. 26, Eq. 25),
# turned into numpy functions once, with the derivatives that carry the standard errors
_delta, _wd = sp.symbols("delta omega_d", positive=True)
_zeta_of_delta = damping_ratio_from_decrement(_delta)
_wn_of = _wd / sp.sqrt(1 - _zeta_of_delta**2)                      # ωd = ωn sqrt(1 - ζ²)
_zeta_and_slope = sp.lambdify(_delta, (_zeta_of_delta, sp.diff(_zeta_of_delta, _delta)), "numpy")
_wn_and_slopes = sp.lambdify((_wd, _delta), (_wn_of, sp.diff(_wn_of, _wd), sp.diff(_wn_of, _delta)),
                             "numpy")

#: The fewest extrema (peaks and troughs together) a free decay is fitted from.
MIN_EXTREMA = 4


def _shown(value: float, stderr: float) -> str:
    return f"{value:.7g} ± {stderr:.2g}"


def _samples(values, what: str) -> np.ndarray:
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise SymvibTypeError(
            f"{what} must be an array of numbers, got {type(values).__name__}") from None
    if array.ndim != 1:
        raise IdentificationError(f"{what} must be one-dimensional, got shape {array.shape}")
    bad = np.flatnonzero(~np.isfinite(array))
    if bad.size:
        raise IdentificationError(
            f"{what} must be finite, got {array[bad[0]]} at index {bad[0]}"
            + (f" (and {bad.size - 1} more)" if bad.size > 1 else ""))
    return array


def _pair(first, second, names: tuple[str, str], least: int) -> tuple[np.ndarray, np.ndarray]:
    """Two finite 1-D arrays of one length, the first strictly increasing."""
    a, b = _samples(first, names[0]), _samples(second, names[1])
    if a.size != b.size:
        raise IdentificationError(
            f"{names[0]} and {names[1]} must have the same length, got {a.size} and {b.size}")
    if a.size < least:
        raise IdentificationError(f"{names[0]} needs at least {least} samples, got {a.size}")
    steps = np.diff(a)
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0])
        raise IdentificationError(
            f"{names[0]} must be strictly increasing, got {a[i]} then {a[i + 1]} at index {i}")
    return a, b


def _line(x: np.ndarray, y: np.ndarray, weights: np.ndarray | None = None):
    """Slope, intercept and the slope's standard error of a (weighted) least-squares line."""
    w = np.ones_like(x) if weights is None else weights
    design = np.column_stack([x, np.ones_like(x)]) * np.sqrt(w)[:, None]
    (slope, intercept), *_ = np.linalg.lstsq(design, y * np.sqrt(w), rcond=None)
    residual = (y - slope * x - intercept) * np.sqrt(w)
    dof = x.size - 2
    scale = residual @ residual / dof if dof > 0 else 0.0
    covariance = scale * np.linalg.inv(design.T @ design)
    return float(slope), float(intercept), float(np.sqrt(covariance[0, 0]))


# --- free decay ------------------------------------------------------------------


@dataclass(frozen=True)
class FreeDecayFit:
    """ωn, ζ, ωd and δ of a measured free decay, each with its standard error.

    Attributes
    ----------
    natural_frequency, damping_ratio, damped_frequency, logarithmic_decrement : float
        ωn, ζ, ωd (rad per unit of t) and δ = ln(x_i/x_{i+1}) per full cycle.
    natural_frequency_stderr, damping_ratio_stderr, damped_frequency_stderr,
    logarithmic_decrement_stderr : float
        Their standard errors, from the least-squares fits.
    offset : float
        The level the decay settles to (the median of the local fits' levels).
    extremum_times, extremum_values : ndarray
        The fitted peaks and troughs: times and values measured from the offset.
    half_cycle_decrements : ndarray
        ln|x_j/x_{j+1}| of successive extrema, a peak and the trough after it (δ/2 each).
    """

    natural_frequency: float
    natural_frequency_stderr: float
    damping_ratio: float
    damping_ratio_stderr: float
    damped_frequency: float
    damped_frequency_stderr: float
    logarithmic_decrement: float
    logarithmic_decrement_stderr: float
    offset: float
    extremum_times: np.ndarray = field(repr=False, compare=False)
    extremum_values: np.ndarray = field(repr=False, compare=False)
    half_cycle_decrements: np.ndarray = field(repr=False, compare=False)

    def __repr__(self) -> str:
        return ("FreeDecayFit("
                f"natural_frequency={_shown(self.natural_frequency, self.natural_frequency_stderr)}, "
                f"damping_ratio={_shown(self.damping_ratio, self.damping_ratio_stderr)}, "
                f"damped_frequency={_shown(self.damped_frequency, self.damped_frequency_stderr)}, "
                "logarithmic_decrement="
                f"{_shown(self.logarithmic_decrement, self.logarithmic_decrement_stderr)}, "
                f"offset={self.offset:.4g}, extrema={self.extremum_times.size})")


def _noise_level(x: np.ndarray) -> float:
    """The standard deviation of white noise on a smooth record, from its fourth differences."""
    fourth = np.diff(x, 4)
    if fourth.size == 0:
        return 0.0
    return float(1.4826 * np.median(np.abs(fourth - np.median(fourth))) / np.sqrt(70.0))


def _sample_extrema(x: np.ndarray, noise: float) -> np.ndarray:
    """Indices of the peaks and troughs that stand out of the noise, in time order."""
    from scipy.signal import find_peaks

    span = float(np.ptp(x))
    prominence = max(10 * noise, 1e-9 * span)
    peaks, _ = find_peaks(x, prominence=prominence)
    troughs, _ = find_peaks(-x, prominence=prominence)
    return np.sort(np.concatenate([peaks, troughs]))


def _refine(t, x, index, half_width, sigma, wd, level=None):
    """The extremum near sample ``index`` from a local fit p + e^{-στ}(a cos ωd τ + b sin ωd τ).

    Linear least squares on the window around the sample, with σ and ωd the
    current estimates and the rest level p fitted too unless it is given;
    returns (time, value above the level p, p).
    """
    window = slice(index - half_width, index + half_width + 1)
    tau = t[window] - t[index]
    decay = np.exp(-sigma * tau)
    columns = [decay * np.cos(wd * tau), decay * np.sin(wd * tau)]
    if level is None:
        (a, b, level), *_ = np.linalg.lstsq(np.column_stack(columns + [np.ones_like(tau)]),
                                            x[window], rcond=None)
    else:
        (a, b), *_ = np.linalg.lstsq(np.column_stack(columns), x[window] - level, rcond=None)
    # the derivative of e^{-στ}(a cos ωd τ + b sin ωd τ) vanishes where
    # tan(ωd τ) = (ωd b - σ a)/(σ b + ωd a); take the root nearest the sample
    peak = np.arctan((wd * b - sigma * a) / (sigma * b + wd * a)) / wd
    value = np.exp(-sigma * peak) * (a * np.cos(wd * peak) + b * np.sin(wd * peak))
    return t[index] + peak, value, level


def _half_periods(times: np.ndarray, half: float) -> np.ndarray:
    """Each extremum's count of half periods from the first, step by step (a missed one: 2)."""
    return np.concatenate([[0.0], np.cumsum(np.rint(np.diff(times) / half))])


def from_free_decay(t, x) -> FreeDecayFit:
    """Fit ωn, ζ and ωd to a measured free decay, from all its peaks and troughs.

    Parameters
    ----------
    t : array_like
        Sample times, strictly increasing (nearly uniform: peaks are found by sample).
    x : array_like
        The measured displacement; it may carry noise and a constant offset.

    Returns
    -------
    FreeDecayFit

    Raises
    ------
    IdentificationError
        For arrays of different lengths, non-finite or unsorted samples, fewer
        than four peaks and troughs that stand out of the noise, a record
        sampled too coarsely (fewer than 8 samples per period), or a decay that
        grows.
    SymvibTypeError
        If an argument is not an array of numbers.

    Notes
    -----
    The extrema of the underdamped response (Eq. 26) lie exactly π/ωd apart,
    and about the rest level their values fall by e^{-ζωn π/ωd} from each to
    the next, alternating in sign. The peaks and troughs are found with
    ``scipy.signal.find_peaks`` (prominence above ten times the noise level,
    read from the fourth differences; the tail from the first extremum within
    five noise levels of the rest level is left out); each is then located between samples by a local least-squares fit of the
    damped cosine around it (which also removes the offset). Then, by linear
    least squares over all extrema j = 0, 1, ...: their times against j give
    the half period π/ωd, and ln|x_j| against j (weighted by x_j², the inverse
    variance of ln|x_j| under additive noise) gives -δ/2. The local fits are
    repeated with the new ωd and σ = ζωn until they settle. ζ = δ/sqrt(4π² + δ²)
    and ωn = ωd/sqrt(1 - ζ²) are the exact formulas of
    :mod:`symvib.identification`; their standard errors follow from those of
    δ and ωd by first-order propagation.

    Examples
    --------
    >>> import numpy as np
    >>> time = np.linspace(0, 10, 4001)
    >>> zeta, wn = 0.05, 2 * np.pi
    >>> wd = wn * np.sqrt(1 - zeta**2)
    >>> x = 0.3 + np.exp(-zeta * wn * time) * np.cos(wd * time)
    >>> fit = from_free_decay(time, x)
    >>> round(fit.damping_ratio, 8), round(fit.natural_frequency, 7), round(fit.offset, 7)
    (0.05, 6.2831853, 0.3)
    """
    t, x = _pair(t, x, ("t", "x"), 8)
    noise = _noise_level(x)
    found = _sample_extrema(x, noise)
    if found.size < MIN_EXTREMA:
        raise _too_few(found.size)
    dt = float(np.median(np.diff(t)))
    half = float(np.median(np.diff(t[found])))              # π/ωd, first reading
    half_width = int(round(half / dt / 4))                  # a window of ±T/8
    if half_width < 2:
        raise IdentificationError(
            f"the record is sampled too coarsely: about {2 * half / dt:.1f} samples per period, "
            "the fit needs at least 8")
    found = found[(found >= half_width) & (found < x.size - half_width)]
    if found.size < MIN_EXTREMA:
        raise _too_few(found.size)
    # first σ from the peak-to-trough heights, which no offset changes
    heights = np.abs(np.diff(x[found]))
    wd = np.pi / half
    sigma = max(-_line(np.arange(heights.size, dtype=float), np.log(heights))[0] / half, 0.0)
    # first pass: each extremum with its own rest level; the offset is their median
    times, values, levels = np.array([_refine(t, x, i, half_width, sigma, wd)
                                      for i in found]).T
    offset = float(np.median(levels))
    order = _half_periods(times, half)
    slope, intercept, _ = _line(order, np.log(np.abs(values)), values**2)
    # the decay's tail, from where the first fit puts the envelope within 5 noise levels
    # of the rest level, is where noise moves the peaks: fit the extrema before it
    kept = int(np.sum(np.exp(intercept + slope * order) >= 5 * noise))
    if kept < MIN_EXTREMA:
        raise _too_few(kept)
    found = found[:kept]
    for sweep in range(4):
        if sweep:       # the rest level again, from local fits with the better σ and ωd
            offset = float(np.median([_refine(t, x, i, half_width, sigma, wd)[2]
                                      for i in found]))
        times, values, _ = np.array([_refine(t, x, i, half_width, sigma, wd, offset)
                                     for i in found]).T
        order = _half_periods(times, half)
        weights = values**2       # the variance of a time or of ln|x_j| goes as 1/x_j²
        slope_t, _, slope_t_err = _line(order, times, weights)
        slope_v, _, slope_v_err = _line(order, np.log(np.abs(values)), weights)
        half, wd, sigma = slope_t, np.pi / slope_t, -slope_v / slope_t
    flips = np.sign(values[1:]) != np.sign(values[:-1])
    if np.any(np.diff(order) < 1) or np.any(flips != (np.diff(order) % 2 == 1)):
        raise IdentificationError(
            "the peaks and troughs do not alternate one half period apart: the record is not "
            "a single-mode free decay (or the noise hides its peaks)")
    delta, delta_err = -2 * slope_v, 2 * slope_v_err
    if delta < 0:
        raise IdentificationError(
            f"the peaks grow (logarithmic decrement {delta:.3g} < 0): a free decay with "
            "positive damping shrinks")
    wd_err = np.pi * slope_t_err / slope_t**2
    zeta, dzeta = _zeta_and_slope(delta)
    wn, dwn_dwd, dwn_ddelta = _wn_and_slopes(wd, delta)
    return FreeDecayFit(
        natural_frequency=float(wn),
        natural_frequency_stderr=float(np.hypot(dwn_dwd * wd_err, dwn_ddelta * delta_err)),
        damping_ratio=float(zeta),
        damping_ratio_stderr=float(dzeta * delta_err),
        damped_frequency=float(wd),
        damped_frequency_stderr=float(wd_err),
        logarithmic_decrement=float(delta),
        logarithmic_decrement_stderr=float(delta_err),
        offset=offset,
        extremum_times=_frozen(times),
        extremum_values=_frozen(values),
        half_cycle_decrements=_frozen(np.log(np.abs(values[:-1] / values[1:]))),
    )


def _too_few(count: int) -> IdentificationError:
    return IdentificationError(
        f"found {count} peaks and troughs that stand out of the noise; the fit needs at least "
        f"{MIN_EXTREMA} (two periods of the decay)")


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


# --- frequency response ---------------------------------------------------------


@dataclass(frozen=True)
class FrequencyResponseFit:
    """ωn, ζ, k and m of a measured receptance amplitude |X/F|, with standard errors.

    Attributes
    ----------
    natural_frequency, damping_ratio : float
        ωn (in the unit of ``omega``) and ζ.
    stiffness, mass : float
        k = 1/(static compliance) and m = k/ωn²; when the static compliance is
        given it is taken as exact (its standard error 0).
    static_compliance : float
        X/F at ω = 0, the scale of the curve (given or fitted).
    natural_frequency_stderr, damping_ratio_stderr, stiffness_stderr, mass_stderr,
    static_compliance_stderr : float
        Standard errors from the Jacobian of the fit.
    rms_log_residual : float
        The root-mean-square of ln(fitted/measured): the relative misfit.
    """

    natural_frequency: float
    natural_frequency_stderr: float
    damping_ratio: float
    damping_ratio_stderr: float
    stiffness: float
    stiffness_stderr: float
    mass: float
    mass_stderr: float
    static_compliance: float
    static_compliance_stderr: float
    rms_log_residual: float

    def __repr__(self) -> str:
        return ("FrequencyResponseFit("
                f"natural_frequency={_shown(self.natural_frequency, self.natural_frequency_stderr)}, "
                f"damping_ratio={_shown(self.damping_ratio, self.damping_ratio_stderr)}, "
                f"stiffness={_shown(self.stiffness, self.stiffness_stderr)}, "
                f"mass={_shown(self.mass, self.mass_stderr)}, "
                f"rms_log_residual={self.rms_log_residual:.2g})")


def _crossing(omega, amplitude, level, indices) -> float | None:
    """The frequency where the curve first falls below ``level``, walking along ``indices``."""
    previous = indices[0]
    for i in indices[1:]:
        if amplitude[i] < level:
            share = (amplitude[previous] - level) / (amplitude[previous] - amplitude[i])
            return float(omega[previous] + share * (omega[i] - omega[previous]))
        previous = i
    return None


def _starting_values(omega, amplitude):
    """ωn, ζ and the scale from the peak and the half-power points (Eq. 35)."""
    top = int(np.argmax(amplitude))
    if top in (0, amplitude.size - 1):
        raise IdentificationError(
            f"the amplitude has its largest value at the end of the data (omega = {omega[top]}): "
            "measure across the resonance peak")
    level = amplitude[top] / np.sqrt(2)
    low = _crossing(omega, amplitude, level, np.arange(top, -1, -1))
    high = _crossing(omega, amplitude, level, np.arange(top, amplitude.size))
    if low is None and high is None:
        raise IdentificationError(
            "the data hold no half-power point (amplitude peak/sqrt(2)) on either side of the "
            "peak: measure further from the resonance")
    width = (high - low) if low is not None and high is not None else 2 * abs(
        (high if high is not None else low) - omega[top])
    zeta = min(width / (2 * omega[top]), 0.5)
    wn = omega[top] / np.sqrt(1 - 2 * zeta**2)               # the peak lies at r = sqrt(1 - 2ζ²)
    scale = amplitude[top] * 2 * zeta * np.sqrt(1 - zeta**2)
    return wn, zeta, scale


def _receptance_fit(omega, amplitude, static_compliance):
    """Least squares on ln|H| = ln s - ln sqrt((1 - r²)² + (2ζr)²), in (ln ωn, ln ζ, ln s)."""
    wn0, zeta0, scale0 = _starting_values(omega, amplitude)
    fixed = static_compliance is not None
    target = np.log(amplitude)

    def parts(p):
        wn, zeta = np.exp(p[0]), np.exp(p[1])
        r2 = (omega / wn) ** 2
        d = (1 - r2) ** 2 + 4 * zeta**2 * r2
        return wn, zeta, r2, d

    def residual(p):
        _, _, _, d = parts(p)
        log_scale = np.log(static_compliance) if fixed else p[2]
        return log_scale - 0.5 * np.log(d) - target

    def jacobian(p):
        _, zeta, r2, d = parts(p)
        columns = [-2 * r2 * (1 - r2 - 2 * zeta**2) / d, -4 * zeta**2 * r2 / d]
        if not fixed:
            columns.append(np.ones_like(r2))
        return np.column_stack(columns)

    from scipy.optimize import least_squares

    start = [np.log(wn0), np.log(zeta0)] + ([] if fixed else [np.log(scale0)])
    result = least_squares(residual, start, jac=jacobian, method="lm", xtol=1e-15,
                           ftol=1e-15, gtol=1e-15)
    if not result.success:
        raise IdentificationError(f"the fit of the receptance did not converge: {result.message}")
    dof = omega.size - result.x.size
    scale = 2 * result.cost / dof
    covariance = scale * np.linalg.pinv(result.jac.T @ result.jac)
    return result, covariance


def from_frf(omega, amplitude, *, static_compliance=None) -> FrequencyResponseFit:
    """Fit ωn, ζ (and k, m) to a measured receptance amplitude |X/F| against ω.

    Parameters
    ----------
    omega : array_like
        Excitation frequencies, positive and strictly increasing, across the resonance.
    amplitude : array_like
        The measured |X/F| at each frequency (displacement per unit force), positive.
    static_compliance : float, optional
        X/F at ω = 0, i.e. 1/k, when it is known (a static test); the scale of
        the curve is then fixed. By default it is fitted.

    Returns
    -------
    FrequencyResponseFit

    Raises
    ------
    IdentificationError
        For arrays of different lengths or fewer than 5 points, non-finite,
        unsorted or non-positive data, a curve whose largest value is at an end
        of the data, or no half-power point; a non-positive ``static_compliance``.
    SymvibTypeError
        If an argument is not numeric.

    Notes
    -----
    The model is |H| = (1/k)/sqrt((1 - r²)² + (2ζr)²), r = ω/ωn: Eq. 35 times
    the static compliance 1/k. Starting values come from the peak, at
    r = sqrt(1 - 2ζ²), and the half-power points, ζ ≈ (ω2 - ω1)/(2ωp); then
    ``scipy.optimize.least_squares`` fits ln|H| (so each point counts by its
    relative error), in ln ωn, ln ζ and ln(1/k), with the analytic Jacobian.
    The standard errors are those of the linearized fit, s² (JᵀJ)⁻¹ with s²
    the residual variance; k = 1/scale and m = k/ωn² carry them by first-order
    propagation, the correlation included.

    Examples
    --------
    >>> import numpy as np
    >>> w = np.linspace(50, 150, 201)
    >>> k, wn, zeta = 4.0e4, 100.0, 0.02
    >>> H = (1 / k) / np.sqrt((1 - (w / wn)**2)**2 + (2 * zeta * w / wn)**2)
    >>> fit = from_frf(w, H)
    >>> round(fit.natural_frequency, 8), round(fit.damping_ratio, 10), round(fit.stiffness, 4)
    (100.0, 0.02, 40000.0)
    >>> round(fit.mass, 6)
    4.0
    """
    omega, amplitude = _pair(omega, amplitude, ("omega", "amplitude"), 5)
    for name, values in (("omega", omega), ("amplitude", amplitude)):
        if np.any(values <= 0):
            i = int(np.flatnonzero(values <= 0)[0])
            raise IdentificationError(f"{name} must be positive, got {values[i]} at index {i}")
    if static_compliance is not None:
        (static_compliance,) = _samples([static_compliance], "static_compliance")
        if static_compliance <= 0:
            raise IdentificationError(
                f"static_compliance must be positive, got {static_compliance}")
    result, covariance = _receptance_fit(omega, amplitude, static_compliance)
    wn, zeta = np.exp(result.x[:2])
    errors = np.sqrt(np.clip(np.diag(covariance), 0, None))
    if static_compliance is None:
        scale, scale_log_err = float(np.exp(result.x[2])), errors[2]
        # ln m = -ln s - 2 ln ωn
        mass_log_var = covariance[2, 2] + 4 * covariance[0, 0] + 4 * covariance[0, 2]
    else:
        scale, scale_log_err = float(static_compliance), 0.0
        mass_log_var = 4 * covariance[0, 0]
    stiffness = 1 / scale
    mass = stiffness / wn**2
    return FrequencyResponseFit(
        natural_frequency=float(wn),
        natural_frequency_stderr=float(wn * errors[0]),
        damping_ratio=float(zeta),
        damping_ratio_stderr=float(zeta * errors[1]),
        stiffness=float(stiffness),
        stiffness_stderr=float(stiffness * scale_log_err),
        mass=float(mass),
        mass_stderr=float(mass * np.sqrt(max(mass_log_var, 0.0))),
        static_compliance=scale,
        static_compliance_stderr=float(scale * scale_log_err),
        rms_log_residual=float(np.sqrt(np.mean(result.fun**2))),
    )
