"""What every figure of :mod:`symvib.plots` shares: its errors, numbers, options and axes.

A curve's numbers come from symvib's own evaluator (:func:`_numeric`, never a
formula typed again); the options are checked here (:func:`_number`,
:func:`_damping_ratios`, the grids in ω/ωn and ωn t); and matplotlib, which is
optional, is imported by :func:`_matplotlib` when a figure is drawn, so that
importing this module never loads it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import sympy as sp

from ._sympify import sympify_strict
from .errors import SymvibError, SymvibTypeError
from .numeric import evaluator
from .sdof import SDOF

__all__ = ["PlotError", "MatplotlibMissingError"]


_REFERENCE = {"color": "0.45", "linewidth": 0.8, "linestyle": ":"}


class PlotError(SymvibError, ValueError):
    """A figure name, file type or plot option that symvib cannot draw."""


class MatplotlibMissingError(SymvibError, ImportError):
    """matplotlib, which the figures need, is not installed."""


# --- numbers ------------------------------------------------------------------


def _numeric(expr: sp.Expr, args: Sequence[sp.Symbol]) -> Callable:
    """A numpy function of ``args`` for ``expr``: symvib's evaluator, accurate for every ζ."""
    return evaluator(expr, tuple(args))


def _evaluate(expr: sp.Expr, args: Sequence[sp.Symbol], *values) -> np.ndarray:
    """``expr`` at ``values`` (broadcast together) as a float array."""
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in values))
    out = np.asarray(_numeric(expr, args)(*arrays), dtype=float)
    return np.broadcast_to(out, arrays[0].shape).copy()


# --- options ------------------------------------------------------------------


def _number(value, what: str, *, low=None, high=None, strict_low=False) -> sp.Expr:
    """``value`` as an exact real number within the stated bounds."""
    try:
        number = sympify_strict(value, what=what)
    except SymvibError as exc:
        raise PlotError(str(exc)) from None
    if not number.is_number or number.is_extended_real is not True:
        raise PlotError(f"{what} must be a real number, got {number}")
    if low is not None and (number < low or (strict_low and number == low)):
        bound = ">" if strict_low else ">="
        raise PlotError(f"{what} must be {bound} {low}, got {number}")
    if high is not None and number > high:
        raise PlotError(f"{what} must be <= {high}, got {number}")
    return number


def _damping_ratios(zetas, default: Sequence) -> tuple[sp.Expr, ...]:
    """The damping ratios to draw, exact, non-negative, at most 12."""
    values = default if zetas is None else zetas
    if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
        raise PlotError(
            f"zetas must be a sequence of damping ratios such as [0.1, 0.2], got {values!r}"
        )
    if not 1 <= len(values) <= 12:
        raise PlotError(f"zetas must hold 1 to 12 damping ratios, got {len(values)}")
    return tuple(_number(z, "damping ratio zeta", low=0) for z in values)


def _count(num, what: str = "num") -> int:
    if isinstance(num, bool) or not isinstance(num, (int, np.integer)) or not 2 <= num <= 10**6:
        raise PlotError(
            f"{what} must be an integer number of points from 2 to 1000000, got {num!r}")
    return int(num)


def _ratio_grid(ratio, num: int, xscale: str, special: Sequence[float]) -> np.ndarray:
    """Frequency ratios from ``ratio = (low, high)``, with the ``special`` points inside it."""
    if xscale not in ("linear", "log"):
        raise PlotError(f"xscale must be 'linear' or 'log', got {xscale!r}")
    if ratio is None:
        ratio = (0.1, 10) if xscale == "log" else (0, 3)
    if isinstance(ratio, (str, bytes)) or not isinstance(ratio, Sequence) or len(ratio) != 2:
        raise PlotError(f"ratio must be a pair (low, high) of frequency ratios, got {ratio!r}")
    low, high = (float(_number(v, "frequency ratio r", low=0)) for v in ratio)
    if not low < high:
        raise PlotError(f"ratio must be (low, high) with low < high, got {ratio!r}")
    if xscale == "log" and low == 0:
        raise PlotError(f"a log frequency axis needs ratio with low > 0, got {ratio!r}")
    grid = np.geomspace(low, high, num) if xscale == "log" else np.linspace(low, high, num)
    inside = [p for p in special if low < p < high]
    return np.unique(np.concatenate([grid, inside]))


def _free_model(z: sp.Expr) -> SDOF:
    """The nondimensional model x'' + 2ζ x' + x = 0 (ωn = 1)."""
    return SDOF(1, 2 * z, 1)


def _decay_rate(model: SDOF) -> float:
    """The slowest decay rate, -max Re(s), of the model's characteristic roots."""
    return float(-max(sp.re(root) for root in model.characteristic_roots()))


def _duration(models: Sequence[SDOF], t_max) -> float:
    """``t_max``, or long enough for the slowest response to die to a few per cent."""
    if t_max is not None:
        return float(_number(t_max, "t_max", low=0, strict_low=True))
    rates = [_decay_rate(m) for m in models]
    if min(rates) <= 0:
        return 4 * math.pi                             # undamped: two periods
    return min(5 * math.ceil(4 / min(rates) / 5), 400.0)


def _time_grid(duration: float, num) -> np.ndarray:
    if num is None:
        num = max(1001, int(60 * duration / (2 * math.pi)) + 1)    # 60 points a period
    return np.linspace(0.0, duration, _count(num))


def _initial(x0, v0) -> tuple[sp.Expr, sp.Expr]:
    return _number(x0, "x0"), _number(v0, "v0")


def _zeta_text(z: sp.Expr) -> str:
    return f"{float(z):g}"


# --- matplotlib -----------------------------------------------------------------


def _matplotlib():
    """The matplotlib modules the figures use, or a clear error if it is missing."""
    try:
        import matplotlib
        import matplotlib.axes
        import matplotlib.figure
        import matplotlib.patches
        import matplotlib.ticker
    except ImportError:
        raise MatplotlibMissingError(
            "symvib.plots needs matplotlib, which is not installed; "
            "install it with: pip install symvib[plot]"
        ) from None
    return matplotlib


def _single_axes(ax, figsize: tuple[float, float]):
    """``(figure, axes)``: a new figure with one axes, or ``ax`` and its figure."""
    mpl = _matplotlib()
    if ax is None:
        fig = mpl.figure.Figure(figsize=figsize, layout="constrained")
        return fig, fig.add_subplot()
    if not isinstance(ax, mpl.axes.Axes):
        raise SymvibTypeError(f"ax must be a matplotlib Axes, got {type(ax).__name__} {ax!r}")
    return ax.get_figure(), ax


def _axes_pair(axes, figsize, **gridspec):
    """``(figure, (ax1, ax2), created)`` for a two-panel figure."""
    mpl = _matplotlib()
    if axes is None:
        fig = mpl.figure.Figure(figsize=figsize, layout="constrained")
        return fig, tuple(fig.subplots(**gridspec)), True
    if (not isinstance(axes, Sequence) or len(axes) != 2
            or not all(isinstance(a, mpl.axes.Axes) for a in axes)):
        raise SymvibTypeError(f"axes must be a pair of matplotlib Axes, got {axes!r}")
    return axes[0].get_figure(), tuple(axes), False


def _colors(count: int):
    """``count`` colours from dark to light along viridis (light yellow left out)."""
    cmap = _matplotlib().colormaps["viridis"]
    return [cmap(v) for v in np.linspace(0.0, 0.82, count)] if count > 1 else [cmap(0.3)]


def _finish(ax, *, xlabel: str, ylabel: str, title: str | None = None) -> None:
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, linewidth=0.4, alpha=0.6)
    ax.spines[["top", "right"]].set_visible(False)


def _time_axes(ax, tau: np.ndarray, title: str) -> None:
    ax.axhline(0.0, color="0.2", linewidth=0.6)
    ax.set_xlim(tau[0], tau[-1])
    _finish(ax, xlabel=r"$\omega_n t$", ylabel=r"$x(t)$", title=title)


def _legend_beside(ax) -> None:
    """The legend under the axes, below the time labels, where it covers no curve."""
    labels = ax.get_legend_handles_labels()[1]
    width = max((len(label) for label in labels), default=0)
    across = 3 if width < 16 else 2 if width < 40 else 1     # a row no wider than the axes
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), frameon=False,
              ncols=min(len(labels), across), borderaxespad=0.0)
