"""Figures of the lecture note: Figs. 1, 4-6, 9, the rotating-unbalance curve, and the
shock spectrum of a pulse.

Every function draws one textbook figure and returns the matplotlib
``Figure``; nothing is shown, so the figures work headless (Agg) and in
notebooks alike. The numbers are symvib's own: each curve is a symvib
expression (a verified free response, Eqs. 35, 36, 40, Eq. 1) turned into a
numpy function by :func:`_numeric`, never a formula typed again here.

Time is nondimensional, ωn t with ωn = 1, and the free responses start from
x(0) = 1 at rest unless told otherwise. Options are keyword-only; ``ax=`` (or
``axes=`` for the two-panel figures) draws into existing axes.

matplotlib is optional (``pip install symvib[plot]``): it is imported when a
figure is drawn, so ``import symvib`` and ``import symvib.plots`` never load it.

:data:`FIGURES` names the figures for the ``symvib plot`` command, and
:func:`save_figure` writes one to a .png, .svg or .pdf file. A figure's title
says what it draws (:func:`free_title`), and a legend sits under the axes,
off the curves. The figures of one's own model file, in the words of its
coordinate, are in :mod:`symvib.model_plots`.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from .errors import SymvibTypeError
from .curves import (
    magnification_factor, magnification_peak, phase_angle, unbalance_peak, unbalance_ratio,
)
from .harmonic import HarmonicMotion
# what the figures share lives in symvib.plots_common; the names stay importable from here
from .plots_common import (  # noqa: F401
    _REFERENCE, MatplotlibMissingError, PlotError, _axes_pair, _colors, _count, _damping_ratios, _duration,
    _evaluate, _finish, _free_model, _initial, _legend_beside, _matplotlib, _number,
    _ratio_grid, _single_axes, _time_axes, _time_grid, _zeta_text,
)
from .plots_free import (
    ENVELOPE_ZETAS, FREE_ZETAS, critically_damped, damping_cases, envelope, free_title,
    overdamped, underdamped,
)
from .symbols import r, t, zeta
from .transient import shock_spectrum as _spectrum
from . import loads

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "PlotError",
    "MatplotlibMissingError",
    "FigureSpec",
    "FIGURES",
    "damping_cases",
    "free_title",
    "shock_spectrum",
    "underdamped",
    "overdamped",
    "critically_damped",
    "envelope",
    "magnification",
    "unbalance",
    "harmonic_motion",
    "save_figure",
]

#: Damping ratios of Fig. 9 and of the unbalance curve.
FORCED_ZETAS = (0.05, 0.1, 0.2, 0.3, 0.5, 1.0)
#: File types :func:`save_figure` writes.
SUFFIXES = (".png", ".svg", ".pdf")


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


# --- harmonic motion: Fig. 1 ------------------------------------------------------


def _angle_ticks(ax, high: float) -> None:
    ticker = _matplotlib().ticker
    quarter = math.pi / 2
    count = int(round(high / quarter))
    names = {0: "$0$", 1: r"$\pi/2$", 2: r"$\pi$"}
    labels = [names.get(i, rf"${i // 2}\pi$" if i % 2 == 0 else rf"${i}\pi/2$")
              for i in range(count + 1)]
    ax.xaxis.set_major_locator(ticker.FixedLocator([i * quarter for i in range(count + 1)]))
    ax.xaxis.set_major_formatter(ticker.FixedFormatter(labels))


def _projection_axes(axes):
    """The circle's square axes and the trace's axes beside it, of the same height.

    Placed by hand, so that the x scale of the two is the same and the circle
    is round (the default figure); given ``axes`` are used as they are.
    """
    if axes is not None:
        fig, pair, _ = _axes_pair(axes, None)
        return fig, pair, False
    width, height, box = 7.6, 3.3, 0.68                 # inches; box: axes height / figure
    fig = _matplotlib().figure.Figure(figsize=(width, height))
    side = box * height / width                          # a square, in figure fractions
    circle_ax = fig.add_axes((0.09, 0.16, side, box))
    left = 0.09 + side + 0.05
    trace_ax = fig.add_axes((left, 0.16, 0.98 - left, box), sharey=circle_ax)
    trace_ax.tick_params(labelleft=False)
    return fig, (circle_ax, trace_ax), True


def harmonic_motion(*, amplitude=1, omega=1, angle=sp.pi / 3, cycles: int = 1, num: int = 721,
                    axes=None) -> Figure:
    """Draw harmonic motion as the projection of a point moving on a circle (Fig. 1, Eq. 1).

    Parameters
    ----------
    amplitude : number
        A > 0, the radius of the circle.
    omega : number
        ω > 0, the angular speed of the line o-p.
    angle : number
        ωt at the instant drawn, 0 <= ωt <= 2π·cycles (default π/3).
    cycles : int
        Periods of the trace, 1 to 8.
    num : int
        Number of points of the trace.
    axes : pair of matplotlib Axes, optional
        Draw the circle and the trace into these instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: the circle with the rotating line o-p (lines with gid
        ``"circle"`` and ``"phasor"``), and the trace x = A sin ωt against
        ωt (gid ``"trace"``), joined at the current x by a dashed projection.

    Raises
    ------
    PlotError
        If A or ω is not positive, or an option is out of range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    x = A sin ωt (Eq. 1) from :class:`symvib.harmonic.HarmonicMotion`; it
    repeats every 2π in ωt: τ = 2π/ω (Eq. 2).

    Examples
    --------
    >>> fig = harmonic_motion(amplitude=2)
    >>> [line.get_gid() for line in fig.axes[1].get_lines()]
    ['trace', 'point', 'axis']
    """
    A = _number(amplitude, "amplitude A", low=0, strict_low=True)
    w = _number(omega, "angular frequency omega", low=0, strict_low=True)
    if isinstance(cycles, bool) or not isinstance(cycles, int) or not 1 <= cycles <= 8:
        raise PlotError(f"cycles must be an integer from 1 to 8, got {cycles!r}")
    span = 2 * math.pi * cycles
    theta = float(_number(angle, "angle omega*t", low=0, high=2 * sp.pi * cycles))
    motion = HarmonicMotion(A, w)
    phases = np.linspace(0.0, span, _count(num))
    trace = _evaluate(motion.displacement, (t,), phases / float(w))     # t = (ωt)/ω
    A, now = float(A), float(_evaluate(motion.displacement, (t,), theta / float(w)))
    fig, (circle_ax, trace_ax), created = _projection_axes(axes)
    around = np.linspace(0.0, 2 * math.pi, 361)
    px = A * math.cos(theta)
    circle_ax.plot(A * np.cos(around), A * np.sin(around), color="0.2", linewidth=1.2, gid="circle")
    circle_ax.plot([0, px], [0, now], color="C3", linewidth=2.0, marker="o", markevery=[1],
                   gid="phasor")
    arc = np.linspace(0.0, theta % (2 * math.pi), 60)
    circle_ax.plot(0.28 * A * np.cos(arc), 0.28 * A * np.sin(arc), color="C3", linewidth=0.9,
                   gid="arc")
    middle = (theta % (2 * math.pi)) / 2
    circle_ax.annotate(r"$\omega t$", (0.42 * A * math.cos(middle), 0.42 * A * math.sin(middle)),
                       ha="center", va="center", color="C3")
    along, normal = (math.cos(theta), math.sin(theta)), (-math.sin(theta), math.cos(theta))
    for text, at, (dx, dy), color in (("$o$", (0, 0), (-along[0], -along[1]), "black"),
                                      ("$p$", (px, now), along, "black"),
                                      ("$A$", (px / 2, now / 2), normal, "C3")):
        circle_ax.annotate(text, at, xytext=(10 * dx, 10 * dy), textcoords="offset points",
                           ha="center", va="center", color=color)
    circle_ax.axhline(0.0, color="0.6", linewidth=0.6)
    circle_ax.axvline(0.0, color="0.6", linewidth=0.6)
    circle_ax.set_xlim(-1.25 * A, 1.25 * A)
    circle_ax.set_ylim(-1.25 * A, 1.25 * A)
    circle_ax.set_xticks([])
    circle_ax.set_ylabel(r"$x$")
    circle_ax.spines[["top", "right", "bottom"]].set_visible(False)
    trace_ax.plot(phases, trace, color="C0", linewidth=1.6, gid="trace",
                  label=r"$x = A\sin\omega t$")
    trace_ax.plot([theta], [now], color="C3", marker="o", linestyle="none", gid="point")
    trace_ax.axhline(0.0, color="0.6", linewidth=0.6, gid="axis")
    trace_ax.set_xlim(0, span)
    _angle_ticks(trace_ax, span)
    _finish(trace_ax, xlabel=r"$\omega t$ (rad)", ylabel="")
    trace_ax.legend(loc="upper right", frameon=False)
    link = _matplotlib().patches.ConnectionPatch(
        (px, now), (theta, now), coordsA="data", coordsB="data", axesA=circle_ax,
        axesB=trace_ax, color="0.4", linewidth=0.8, linestyle="--")
    fig.add_artist(link)
    title = "Fig. 1: harmonic motion as the projection of a point moving on a circle (Eq. 1)"
    if created:
        fig.suptitle(title, y=0.97)
    else:
        trace_ax.set_title(title)
    return fig


# --- registry and files ------------------------------------------------------------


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


@dataclass(frozen=True)
class FigureSpec:
    """A named figure: the function that draws it, what it shows, and its ζ option.

    ``damping`` is ``"zetas"`` when the function takes several damping ratios,
    ``"zeta"`` when it takes one, and ``None`` when it takes none.
    """

    name: str
    function: Callable[..., Figure]
    description: str
    damping: str | None


FIGURES: dict[str, FigureSpec] = {
    spec.name: spec
    for spec in (
        FigureSpec("free", damping_cases,
                   "Fig. 6: the three damping cases from the same x(0)", "zetas"),
        FigureSpec("underdamped", underdamped,
                   "Fig. 4: underdamped free response with its envelope", "zeta"),
        FigureSpec("overdamped", overdamped, "Fig. 5: overdamped (aperiodic) free response",
                   "zeta"),
        FigureSpec("critical", critically_damped, "Fig. 6: critically damped free response",
                   None),
        FigureSpec("magnification", magnification,
                   "Fig. 9: magnification factor and phase against w/wn (Eqs. 35-36)", "zetas"),
        FigureSpec("unbalance", unbalance,
                   "rotating unbalance M X/(m e) against w/wn (Eq. 40)", "zetas"),
        FigureSpec("harmonic", harmonic_motion,
                   "Fig. 1: harmonic motion as the projection of a rotating vector", None),
        FigureSpec("envelope", envelope, "the decay envelope exp(-zeta wn t) (Eq. 26)",
                   "zetas"),
        FigureSpec("shock", shock_spectrum,
                   "the shock spectrum of a pulse: peak response against t1/tau_n", "zetas"),
    )
}


def _options(spec: FigureSpec, zetas, options: dict) -> dict:
    accepted = [p for p in inspect.signature(spec.function).parameters if p not in ("ax", "axes")]
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        raise PlotError(f"figure {spec.name!r} has no option {', '.join(unknown)}; "
                        f"it takes {', '.join(accepted) or 'no options'}")
    if zetas is None:
        return options
    if spec.damping is None:
        raise PlotError(f"figure {spec.name!r} takes no damping ratio, got zetas={zetas!r}")
    values = _damping_ratios(zetas, ())
    if spec.damping == "zeta":
        if len(values) != 1:
            raise PlotError(f"figure {spec.name!r} takes one damping ratio, got {len(values)}: "
                            f"{', '.join(map(str, values))}")
        return {**options, "zeta": values[0]}
    return {**options, "zetas": values}


def save_figure(name: str, path: str | PathLike, *, zetas=None, **options) -> Path:
    """Draw the figure called ``name`` and write it to ``path`` (.png, .svg or .pdf).

    Parameters
    ----------
    name : str
        A key of :data:`FIGURES`: ``"free"``, ``"underdamped"``,
        ``"overdamped"``, ``"critical"``, ``"magnification"``, ``"unbalance"``,
        ``"harmonic"``, ``"envelope"``.
    path : str or path-like
        The file to write; its suffix chooses the format.
    zetas : sequence of numbers, optional
        The damping ratios, for the figures that take them (exactly one for
        ``"underdamped"`` and ``"overdamped"``).
    **options
        Further keyword options of the figure's function.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    PlotError
        For an unknown figure or file type, damping ratios the figure does not
        take, or an unknown option.
    MatplotlibMissingError
        If matplotlib is not installed.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     out = save_figure("magnification", pathlib.Path(folder) / "fig9.svg", zetas=[0.1])
    ...     out.name, out.stat().st_size > 0
    ('fig9.svg', True)
    """
    if not isinstance(name, str) or name not in FIGURES:
        raise PlotError(f"no figure named {name!r}; choose one of {', '.join(FIGURES)}")
    if not isinstance(path, (str, PathLike)):
        raise SymvibTypeError(f"path must be a file name, got {type(path).__name__} {path!r}")
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        raise PlotError(f"cannot write {str(path)!r}: the file type {suffix or '(none)'!r} is "
                        f"not one of {', '.join(SUFFIXES)}")
    spec = FIGURES[name]
    fig = spec.function(**_options(spec, zetas, options))
    fig.savefig(path, format=suffix[1:], dpi=150)
    return path
