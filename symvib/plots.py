"""Figures of the lecture note: Figs. 1, 4-6, 9, the rotating-unbalance curve, and the
shock spectrum of a pulse.

Every function draws one textbook figure and returns the matplotlib
``Figure``; nothing is shown, so the figures work headless (Agg) and in
notebooks alike. The numbers are symvib's own: each curve is a symvib
expression (a verified free response, Eqs. 35, 36, 40, Eq. 1) turned into a
numpy function by :func:`~symvib.plots_common._numeric`, never a formula typed
again here.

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

Here are Fig. 1, :data:`FIGURES` and :func:`save_figure`; the free-vibration
figures are in :mod:`symvib.plots_free`, the forced ones (Fig. 9, unbalance,
shock spectrum) in :mod:`symvib.plots_forced`, and what they share (the
evaluator, the options, the axes) in :mod:`symvib.plots_common`. Every name is
importable from here.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from .errors import SymvibTypeError
from .harmonic import HarmonicMotion
# what the figures share lives in symvib.plots_common, the figures in plots_free and
# plots_forced; the names stay importable from here
from .plots_common import (  # noqa: F401
    MatplotlibMissingError, PlotError, _axes_pair, _count, _damping_ratios, _evaluate, _finish,
    _legend_beside, _matplotlib, _number, _single_axes,
)
from .plots_forced import (  # noqa: F401
    FORCED_ZETAS, PULSES, SHOCK_ZETAS, magnification, shock_spectrum, unbalance,
)
from .plots_free import (  # noqa: F401
    ENVELOPE_ZETAS, FREE_ZETAS, critically_damped, damping_cases, envelope, free_title,
    overdamped, underdamped,
)
from .symbols import t

if TYPE_CHECKING:  # pragma: no cover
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

#: File types :func:`save_figure` writes.
SUFFIXES = (".png", ".svg", ".pdf")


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
