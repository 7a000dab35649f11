"""Figures of one's own model: its free response, forced response and magnification curve.

:func:`model_figure` draws a model file (or a :class:`~symvib.FreeBody`, an
:class:`~symvib.SDOF`) with its numbers, in the words of its coordinate: a
translation in x, forces and the mass m; a rotation in θ (rad), moments and
the mass moment of inertia J. Each curve is symvib's verified response turned
into numbers by :func:`symvib.evaluator`; a body with dry friction is drawn
from :class:`~symvib.CoulombDamped`'s exact half cycles.

matplotlib is optional (``pip install symvib[plot]``), loaded when a figure is drawn.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from .body import FreeBody
from .curves import magnification_factor
from .errors import SymvibError
from .forces import Friction
from .loads import decompose, is_switched
from .modelfile import ModelFile
from .plots import PlotError, _count, _evaluate, _finish, _legend_beside, _number, _single_axes
from .sdof import SDOF
from .symbols import is_angular, r, t, zeta

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["RESPONSES", "model_figure"]

#: The figures of a model: name -> what it shows.
RESPONSES = {"free": "the free response from the initial conditions",
             "forced": "the total response to the model's load",
             "magnification": "the magnification factor against the frequency ratio"}


class _Words:
    """A figure's words for a coordinate that moves or turns."""

    def __init__(self, x) -> None:
        name = x.func.__name__
        self.angular = is_angular(x)
        symbol = sp.latex(sp.Symbol(name))
        self.coordinate = rf"${symbol}(t)$" + (" (rad)" if self.angular else "")
        self.amplitude = rf"${sp.latex(sp.Symbol(name.capitalize()))}$" if name.islower() \
            else rf"${symbol}$ amplitude"
        self.load = "moment" if self.angular else "force"
        self.load_symbol = "M_0" if self.angular else "F_0"
        self.stiffness = "k_t" if self.angular else "k"
        self.inertia = "J" if self.angular else "m"
        self.symbol = symbol


def _shown(value) -> str:
    """A number as a reader expects it on a figure: 0.05, not 1/20."""
    return f"{float(value):.6g}" if value.is_number else sp.latex(value)


def _title(model) -> str:
    return model.heading() if isinstance(model, ModelFile) else (
        "the free body" if isinstance(model, FreeBody) else "the model")


def _body_of(model):
    """(FreeBody or None, x0, v0) of what was given, with its numbers."""
    if isinstance(model, ModelFile):
        return model.free_body(), *model.initial_conditions()
    if isinstance(model, (FreeBody, SDOF)):
        return model, None, None
    raise PlotError(f"model_figure draws a model file, a FreeBody or an SDOF, got "
                    f"{type(model).__name__}")


def _numeric_only(expr: sp.Expr, what: str) -> None:
    free = sorted(str(s) for s in expr.free_symbols - {t})
    if free:
        raise PlotError(f"cannot draw {what}: {', '.join(free)} "
                        f"{'has' if len(free) == 1 else 'have'} no value; give "
                        f"{'it' if len(free) == 1 else 'each'} a value under [symbols]")


def _duration(wn: float, rate: float, breaks, t_max) -> float:
    if t_max is not None:
        return float(_number(t_max, "t_max", low=0, strict_low=True))
    period = 2 * math.pi / wn
    settle = 4 / rate if rate > 0 else 4 * period
    return float(max(breaks, default=0.0)) + min(max(settle, 2 * period), 20 * period)


def _free_friction(body: FreeBody, x0, v0, t_max, num, ax, words, title) -> Figure:
    model = body.coulomb_damped()
    _numeric_only(sp.Add(model.mass, model.stiffness, model.friction_force), title)
    x0 = sp.Integer(1) if x0 is None else x0
    v0 = sp.Integer(0) if v0 is None else v0
    stop = float(model.stop_time(x0, v0))
    wn = float(model.natural_frequency)
    duration = float(t_max) if t_max is not None else max(stop * 1.15, 2 * math.pi / wn)
    times = np.linspace(0.0, duration, _count(num or 2001))
    values = _evaluate(model.free_response(x0, v0).rhs, (t,), times)
    fig, ax = _single_axes(ax, (6.4, 4.2))
    ax.axhline(0.0, color="0.2", linewidth=0.6)
    band = float(model.dead_band)
    ax.axhspan(-band, band, color="0.85", label="dead band $|k x| \\leq F$")
    start = (rf"${words.symbol}(0) = {_shown(x0)}$, "
             rf"$\dot{{{words.symbol}}}(0) = {_shown(v0)}$")
    ax.plot(times, values, color="C0", linewidth=1.6, label=f"free response, {start}")
    ax.axvline(stop, color="0.45", linewidth=0.8, linestyle=":", label="stop")
    ax.set_xlim(0.0, duration)
    _finish(ax, xlabel="$t$ (s)", ylabel=words.coordinate,
            title=f"{title}\nfree response with dry friction")
    _legend_beside(ax)
    return fig


def model_figure(model, *, response: str = "free", x0=None, v0=None, t_max=None, num=None,
                 ratio=(0.0, 3.0), ax: Axes | None = None) -> Figure:
    """Draw a figure of one's own model, with its numbers.

    Parameters
    ----------
    model : ModelFile, FreeBody or SDOF
        A model file (:func:`symvib.modelfile.load_model`; its [initial]
        conditions are used), or a body or model whose parameters are numbers.
    response : {"free", "forced", "magnification"}
        The free response from (x0, v0); the total response to the model's
        load (harmonic, pulses, impulses); the magnification factor X k/F0
        against ω/ωn at the model's ζ, the driving frequency marked.
    x0, v0 : number, optional
        The initial conditions, overriding the file's (by default 1 and 0 for
        the free response, 0 and 0 for the forced one).
    t_max : number, optional
        The end of the time axis, in seconds (by default, until the motion
        has settled, at most 20 natural periods).
    num : int, optional
        Points of the curve.
    ratio : (low, high)
        The range of ω/ωn of the magnification figure.
    ax : matplotlib Axes, optional
        Draw into these axes.

    Returns
    -------
    matplotlib.figure.Figure
        Labelled in the words of the coordinate: θ(t) (rad), moments, J and k_t
        for an angular one.

    Raises
    ------
    PlotError
        For an unknown response, a parameter without a value, a forced response
        of a model without a load, a model without a positive spring, a model
        file with hysteretic damping, or options out of range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Examples
    --------
    >>> from symvib.modelfile import example_path, load_model
    >>> fig = model_figure(load_model(example_path("harmonic")), response="forced")
    >>> fig.axes[0].get_ylabel()
    '$x(t)$'
    """
    if not isinstance(response, str) or response not in RESPONSES:
        raise PlotError(f"no response {response!r}; choose one of {', '.join(RESPONSES)}")
    if isinstance(model, ModelFile) and model.loss_factor is not None:
        raise PlotError(f"{_title(model)} has hysteretic damping, defined for harmonic motion "
                        "only: its figures are not drawn here; derive its steady state with "
                        "symvib derive")
    body, file_x0, file_v0 = _body_of(model)
    x0 = file_x0 if x0 is None else _number(x0, "x0")
    v0 = file_v0 if v0 is None else _number(v0, "v0")
    title = _title(model)
    x = body.x if isinstance(body, FreeBody) else body.coordinate
    words = _Words(x)
    if isinstance(body, FreeBody) and any(isinstance(f, Friction) for f in body.forces):
        if response != "free":
            raise PlotError(f"a body with dry friction has a free response only, not "
                            f"{response!r}")
        return _free_friction(body, x0, v0, t_max, num, ax, words, title)
    sdof = body.sdof() if isinstance(body, FreeBody) else body
    _numeric_only(sp.Add(sdof.mass, sdof.damping, sdof.stiffness, sdof.forcing), title)
    if sdof.stiffness.is_zero:
        raise PlotError(f"cannot draw {title}: it has no {words.stiffness}, so no natural "
                        "frequency to set the time axis")
    if response == "magnification":
        if not sdof.stiffness.is_positive:
            raise PlotError(f"{title} is unstable ({words.stiffness} = {sdof.stiffness}): it "
                            "has no magnification curve")
        return _magnification(sdof, ratio, num, ax, words, title)
    forced = response == "forced"
    if forced and sdof.forcing == 0:
        raise PlotError(f"{title} has no load: draw its free response, or add a "
                        f"{words.load} to the model file")
    default = sp.Integer(0) if forced else sp.Integer(1)
    x0 = default if x0 is None else x0
    v0 = sp.Integer(0) if v0 is None else v0
    wn = math.sqrt(abs(float(sdof.stiffness / sdof.mass)))   # an unstable model: its growth rate
    rate = float(sdof.damping / (2 * sdof.mass)) if sdof.stiffness.is_positive else 0.0
    breaks = [float(b) for b in decompose(sdof.forcing).breaks] if forced and is_switched(
        sdof.forcing) else []
    duration = _duration(wn, rate, breaks, t_max)
    if forced and not is_switched(sdof.forcing) and t_max is None:
        duration = max(duration, 10 * math.pi / wn)
    times = np.linspace(0.0, duration, _count(num or max(2001, int(80 * duration * wn / 6.3))))
    expr = (sdof.response(x0, v0) if forced else sdof.replace(forcing=0).free_response(x0, v0)
            ).rhs
    values = _evaluate(expr, (t,), times)
    fig, ax = _single_axes(ax, (6.4, 4.2))
    ax.axhline(0.0, color="0.2", linewidth=0.6)
    start = (rf"${words.symbol}(0) = {_shown(x0)}$, "
             rf"$\dot{{{words.symbol}}}(0) = {_shown(v0)}$")
    label = (f"total response to the {words.load}" if forced else "free response")
    ax.plot(times, values, color="C0", linewidth=1.6, label=f"{label}, {start}")
    for moment in breaks:
        if 0 < moment < duration:
            ax.axvline(moment, color="0.45", linewidth=0.8, linestyle=":", label="_nolegend_")
    ax.set_xlim(0.0, duration)
    what = (f"response to the {words.load}" if forced else "free response")
    _finish(ax, xlabel="$t$ (s)", ylabel=words.coordinate, title=f"{title}\n{what}")
    _legend_beside(ax)
    return fig


def _magnification(sdof: SDOF, ratio, num, ax, words, title) -> Figure:
    z = sdof.damping_ratio
    if not (isinstance(ratio, (tuple, list)) and len(ratio) == 2):
        raise PlotError(f"ratio must be a pair (low, high), got {ratio!r}")
    low = float(_number(ratio[0], "ratio low", low=0))
    high = float(_number(ratio[1], "ratio high", low=low, strict_low=True))
    grid = np.linspace(low, high, _count(num or 1201))
    values = _evaluate(magnification_factor(r, zeta), (r, zeta), grid, float(z))
    fig, ax = _single_axes(ax, (6.4, 4.2))
    wn = sdof.natural_frequency
    label = rf"$\zeta = {float(z):.4g}$, $\omega_n = \sqrt{{{words.stiffness}/{words.inertia}}}"
    label += rf" = {float(wn):.4g}$ rad/s"
    ax.plot(grid, values, color="C0", linewidth=1.6, label=label)
    try:
        state = sdof.steady_state() if sdof.forcing != 0 else None
    except SymvibError:
        state = None
    if state is not None and len(state.components) == 1:
        driving = float(state.components[0].frequency / wn)
        if low <= driving <= high:
            ax.axvline(driving, color="C3", linewidth=1.0, linestyle="--",
                       label=rf"the model's $\omega/\omega_n = {driving:.3g}$")
    ax.axvline(1.0, color="0.45", linewidth=0.8, linestyle=":", label="_nolegend_")
    ax.set_xlim(low, high)
    ax.set_ylim(bottom=0)
    amplitude = words.amplitude.strip("$")
    _finish(ax, xlabel=r"$\omega/\omega_n$",
            ylabel=rf"${amplitude}\,{words.stiffness}/{words.load_symbol}$",
            title=f"{title}\nmagnification factor of the {words.load} (Eq. 35)")
    _legend_beside(ax)
    return fig
