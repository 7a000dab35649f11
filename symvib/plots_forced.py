"""The figures of forced vibration: Fig. 9, the rotating-unbalance curve, the shock spectrum.

The frequency-response figures draw symvib's exact curves in r = ω/ωn and ζ
(:mod:`symvib.curves`: the magnification factor and phase, Eqs. 35 and 36; the
unbalance response M X/(m e), Eq. 40), with the peaks marked; the shock spectrum
draws the peak response to a pulse (:mod:`symvib.loads`) against t1/τn, from
:func:`symvib.shock_spectrum`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from . import loads
from .curves import (
    magnification_factor, magnification_peak, phase_angle, unbalance_peak, unbalance_ratio,
)
from .plots_common import (
    _REFERENCE, PlotError, _axes_pair, _colors, _count, _damping_ratios, _evaluate, _finish,
    _legend_beside, _number, _ratio_grid, _single_axes, _zeta_text,
)
from .symbols import r, zeta
from .transient import shock_spectrum as _spectrum

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["magnification", "unbalance", "shock_spectrum"]


#: Damping ratios of Fig. 9 and of the unbalance curve.
FORCED_ZETAS = (0.05, 0.1, 0.2, 0.3, 0.5, 1.0)


# --- forced vibration: Fig. 9 and the unbalance curve -------------------------------


def _peak_ratios(values, peak) -> list[float]:
    """The exact peak ratios of the curves that have a peak (0 < ζ < 1/√2), and r = 1."""
    points = [1.0]
    for z in values:
        if 0 < z < 1 / sp.sqrt(2):
            points.append(float(peak(z).ratio))
    return points


def _curve(expr: sp.Expr, grid: np.ndarray, z: sp.Expr) -> np.ndarray:
    """``expr(r, ζ)`` on the grid; for ζ = 0 the resonance r = 1 is left out (a gap)."""
    keep = grid != 1.0 if z == 0 else np.ones(grid.shape, dtype=bool)
    out = np.full(grid.shape, np.nan)
    out[keep] = _evaluate(expr, (r, zeta), grid[keep], float(z))
    return out


def _response_limits(curves, ylim) -> tuple[float, float]:
    if ylim is not None:
        if not isinstance(ylim, Sequence) or len(ylim) != 2:
            raise PlotError(f"ylim must be a pair (low, high), got {ylim!r}")
        return float(_number(ylim[0], "ylim low")), float(_number(ylim[1], "ylim high"))
    finite = [np.nanmax(c[np.isfinite(c)]) for c, z in curves if z > 0]
    top = max(finite) if finite else 10.0
    return 0.0, 1.08 * top


def _ratio_axis(ax, grid: np.ndarray, xscale: str) -> None:
    ax.set_xscale(xscale)
    ax.set_xlim(grid[0], grid[-1])
    ax.axvline(1.0, label="_nolegend_", **_REFERENCE)


def magnification(*, zetas=None, ratio=None, num: int = 1201, xscale: str = "linear",
                  ylim=None, axes=None) -> Figure:
    """Draw the magnification factor and the phase against ω/ωn (Fig. 9, Eqs. 35-36).

    Parameters
    ----------
    zetas : sequence of numbers, optional
        Damping ratios ζ >= 0; by default 0.05, 0.1, 0.2, 0.3, 0.5, 1.0.
    ratio : (low, high), optional
        The range of r = ω/ωn; (0, 3) on a linear axis, (0.1, 10) on a log one.
    num : int
        Number of grid points; the exact peak ratio of each curve and r = 1
        are added to the grid.
    xscale : {"linear", "log"}
        The frequency axis.
    ylim : (low, high), optional
        The range of X k/F0; by default up to just above the highest peak.
    axes : pair of matplotlib Axes, optional
        Draw the amplitude and the phase into these instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        Two axes, amplitude X k/F0 above and phase φ in degrees (0 to 180)
        below, one line per ζ in each (the reference lines at r = 1 and 90°
        are unlabelled).

    Raises
    ------
    PlotError
        For a negative ζ, a bad range or scale.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    X k/F0 = 1/sqrt((1 - r²)² + (2ζr)²) (Eq. 35) and φ = atan2(2ζr, 1 - r²)
    (Eq. 36), from :func:`symvib.magnification_factor` and
    :func:`symvib.phase_angle`; for ζ < 1/√2 the peak 1/(2ζ sqrt(1 - ζ²)) at
    r = sqrt(1 - 2ζ²) (:func:`symvib.magnification_peak`) is a grid point.
    For ζ = 0 the curve has a gap at r = 1.

    Examples
    --------
    >>> fig = magnification(zetas=[0.1])
    >>> len(fig.axes)
    2
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['$X k/F_0$', '$\\\\phi$ (deg)']
    """
    values = _damping_ratios(zetas, FORCED_ZETAS)
    grid = _ratio_grid(ratio, _count(num), xscale, _peak_ratios(values, magnification_peak))
    amplitude = magnification_factor(r, zeta)
    phase = phase_angle(r, zeta)
    fig, (top, bottom), created = _axes_pair(axes, (6.4, 6.8), nrows=2, sharex=True)
    curves = []
    for z, color in zip(values, _colors(len(values))):
        label = rf"$\zeta = {_zeta_text(z)}$"
        curve = _curve(amplitude, grid, z)
        curves.append((curve, z))
        top.plot(grid, curve, color=color, linewidth=1.5, label=label)
        bottom.plot(grid, np.degrees(_curve(phase, grid, z)), color=color, linewidth=1.5,
                    label=label)
    for ax in (top, bottom):
        _ratio_axis(ax, grid, xscale)
    bottom.axhline(90.0, label="_nolegend_", **_REFERENCE)
    top.set_ylim(*_response_limits(curves, ylim))
    bottom.set_ylim(0, 180)
    bottom.set_yticks([0, 45, 90, 135, 180])
    _finish(top, xlabel="" if created else r"$\omega/\omega_n$", ylabel=r"$X k/F_0$")
    _finish(bottom, xlabel=r"$\omega/\omega_n$", ylabel=r"$\phi$ (deg)")
    top.legend(loc="upper right", frameon=False, ncols=2 if len(values) > 3 else 1)
    title = "Fig. 9: magnification factor and phase, plot of Eqs. (35) and (36)"
    if created:
        fig.suptitle(title)
    else:
        top.set_title(title)
    return fig


def unbalance(*, zetas=None, ratio=None, num: int = 1201, xscale: str = "linear", ylim=None,
              ax: Axes | None = None) -> Figure:
    """Draw the rotating-unbalance amplitude M X/(m e) against ω/ωn (Eq. 40).

    Parameters
    ----------
    zetas, ratio, num, xscale, ylim
        As for :func:`magnification`; the exact peak ratio of each curve
        (:func:`symvib.unbalance_peak`) and r = 1 are grid points.
    ax : matplotlib Axes, optional
        Draw into this axes instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        One axes, one line per ζ; the reference lines (r = 1 and the
        high-speed limit 1) are unlabelled.

    Raises
    ------
    PlotError
        For a negative ζ, a bad range or scale.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    M X/(m e) = r²/sqrt((1 - r²)² + (2ζr)²) (Eq. 40), from
    :func:`symvib.unbalance_ratio`: 1/(2ζ) at r = 1, tending to 1 for r >> 1
    (the worked example of Fig. 11).

    Examples
    --------
    >>> fig = unbalance(zetas=[0.1, 0.2])
    >>> fig.axes[0].get_ylabel()
    '$M X/(m e)$'
    """
    values = _damping_ratios(zetas, FORCED_ZETAS)
    grid = _ratio_grid(ratio, _count(num), xscale, _peak_ratios(values, unbalance_peak))
    expr = unbalance_ratio(r, zeta)
    fig, ax = _single_axes(ax, (6.4, 4.2))
    curves = []
    for z, color in zip(values, _colors(len(values))):
        curve = _curve(expr, grid, z)
        curves.append((curve, z))
        ax.plot(grid, curve, color=color, linewidth=1.5, label=rf"$\zeta = {_zeta_text(z)}$")
    _ratio_axis(ax, grid, xscale)
    ax.axhline(1.0, label="_nolegend_", **_REFERENCE)
    ax.set_ylim(*_response_limits(curves, ylim))
    _finish(ax, xlabel=r"$\omega/\omega_n$", ylabel=r"$M X/(m e)$",
            title="Rotating unbalance: amplitude ratio, Eq. (40)")
    ax.legend(loc="upper right", frameon=False, ncols=2 if len(values) > 3 else 1)
    return fig


# --- the shock spectrum ----------------------------------------------------------

#: The pulses of the shock-spectrum figure: name -> (load of symvib.loads, what it is).
PULSES = {"rectangular": ("rectangular_pulse", "rectangular pulse"),
          "half_sine": ("half_sine_pulse", "half-sine pulse"),
          "triangular": ("triangular_pulse", "triangular pulse")}
#: Damping ratios of the shock-spectrum figure.
SHOCK_ZETAS = (0, 0.1, 0.2)


def shock_spectrum(*, pulse: str = "half_sine", zetas=None, ratio=(0.01, 4.0),
                   num: int = 500, ax: Axes | None = None) -> Figure:
    """Draw the shock (response) spectrum of a pulse: the peak response against t1/τn.

    Parameters
    ----------
    pulse : {"rectangular", "half_sine", "triangular"}
        The pulse of height F0 and duration t1 (:mod:`symvib.loads`).
    zetas : sequence of numbers, optional
        Damping ratios ζ >= 0, one curve each; by default 0, 0.1 and 0.2.
    ratio : (low, high)
        The range of t1/τn, τn = 2π/ωn the natural period.
    num : int
        Points per curve.
    ax : matplotlib Axes, optional
        Draw into these axes.

    Returns
    -------
    matplotlib.figure.Figure
        The peak displacement over the static deflection F0/k against t1/τn,
        computed by :func:`symvib.shock_spectrum` from symvib's own exact
        responses.

    Raises
    ------
    PlotError
        For an unknown pulse, a negative ζ, or a bad range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Examples
    --------
    >>> fig = shock_spectrum(pulse="rectangular", zetas=[0])
    >>> fig.axes[0].get_xlabel(), fig.axes[0].get_ylabel()
    ('$t_1/\\\\tau_n$', '$x_{max}\\\\,k/F_0$')
    """
    if not isinstance(pulse, str) or pulse not in PULSES:
        raise PlotError(f"no pulse named {pulse!r}; choose one of {', '.join(PULSES)}")
    values = _damping_ratios(zetas, SHOCK_ZETAS)
    if not (isinstance(ratio, Sequence) and len(ratio) == 2):
        raise PlotError(f"ratio must be a pair (low, high), got {ratio!r}")
    low = float(_number(ratio[0], "ratio low", low=0, strict_low=True))
    high = float(_number(ratio[1], "ratio high", low=low, strict_low=True))
    grid = np.linspace(low, high, _count(num))
    load_name, words = PULSES[pulse]
    load = getattr(loads, load_name)(1, 1)
    fig, ax = _single_axes(ax, (6.4, 4.2))
    for z, color in zip(values, _colors(len(values))):
        ratios, peaks = _spectrum(load, z, grid)[:2]
        ax.plot(ratios, peaks, color=color, linewidth=1.6, label=rf"$\zeta = {_zeta_text(z)}$")
    ax.set_xlim(low, high)
    ax.set_ylim(bottom=0)
    _finish(ax, xlabel=r"$t_1/\tau_n$", ylabel=r"$x_{max}\,k/F_0$",
            title=f"Shock spectrum of a {words}")
    _legend_beside(ax)
    return fig
