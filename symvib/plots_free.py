"""The figures of free vibration: Figs. 4, 5 and 6 of the lecture note, and the decay envelope.

Each curve is a verified free response of :meth:`symvib.SDOF.free_response`
(Eq. 26 and its overdamped and critically damped forms), drawn against the
nondimensional time ωn t from x(0) = 1 at rest unless told otherwise;
:func:`free_title` says in words which cases a figure draws.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import sympy as sp

from .damping import DampingCase
from .plots_common import (
    _REFERENCE, PlotError, _colors, _damping_ratios, _duration, _evaluate, _finish,
    _free_model, _initial, _legend_beside, _number, _single_axes, _time_axes, _time_grid,
    _zeta_text,
)
from .sdof import SDOF
from .symbols import t

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["underdamped", "overdamped", "critically_damped", "damping_cases", "free_title",
           "envelope"]


#: One damping ratio per case for Fig. 6: underdamped, critically damped, overdamped.
FREE_ZETAS = (0.2, 1, 2)
#: Damping ratios of the envelope figure.
ENVELOPE_ZETAS = (0.05, 0.1, 0.2, 0.5)


# --- free vibration: Figs. 4, 5, 6 ----------------------------------------------


_RANGES = {DampingCase.UNDERDAMPED: "0 < zeta < 1", DampingCase.OVERDAMPED: "zeta > 1"}


def _free_case(z: sp.Expr, case: DampingCase, function: str) -> SDOF:
    model = _free_model(z)
    actual = model.damping_case()
    if actual is not case:
        raise PlotError(
            f"{function}() draws the {case.value} case ({_RANGES[case]}), got "
            f"zeta = {z}, which is {actual.value}"
        )
    return model


def _amplitude_and_oscillation(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Split X e^{-ζωn t} sin(ωd t + φ) (Eq. 26) into its envelope and its sinusoid."""
    factors = sp.Mul.make_args(expr)
    waves = [f for f in factors if isinstance(f, (sp.sin, sp.cos))]
    if len(waves) != 1:                                  # at rest: x = 0
        return expr, sp.Integer(1)
    return sp.Mul(*(f for f in factors if f is not waves[0])), waves[0]


def underdamped(*, zeta=0.1, x0=1, v0=0, t_max=None, num=None, show_envelope: bool = True,
                ax: Axes | None = None) -> Figure:
    """Draw the underdamped free response with its envelope (Fig. 4, Eq. 26).

    Parameters
    ----------
    zeta : number
        The damping ratio, 0 < ζ < 1.
    x0, v0 : number
        x(0) and ẋ(0) (ωn = 1).
    t_max : number, optional
        The end of the time axis ωn t; by default long enough for the
        envelope to fall to a few per cent.
    num : int, optional
        Number of points; by default 60 per period, at least 1001.
    show_envelope : bool
        Draw the envelope ±X e^{-ζωn t}.
    ax : matplotlib Axes, optional
        Draw into this axes instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        One axes with the response ``x(t)`` and, if asked, the two branches of
        the envelope (the lower one unlabelled).

    Raises
    ------
    PlotError
        If ζ is not in (0, 1), or an option is out of range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    x = X e^{-ζωn t} sin(ωd t + φ) with ωd = ωn sqrt(1 - ζ²) (Eqs. 25-26),
    from :meth:`SDOF.free_response` in its amplitude-phase form; the envelope
    is the same expression without its sine.

    Examples
    --------
    >>> fig = underdamped(zeta=0.1)
    >>> [line.get_label() for line in fig.axes[0].get_lines()][1:]
    ['$x(t)$', '$\\\\pm X e^{-\\\\zeta\\\\omega_n t}$', '_nolegend_']
    """
    z = _number(zeta, "damping ratio zeta")
    model = _free_case(z, DampingCase.UNDERDAMPED, "underdamped")
    x0, v0 = _initial(x0, v0)
    tau = _time_grid(_duration([model], t_max), num)
    expr = model.free_response(x0, v0, form="amplitude_phase").rhs
    bound, _ = _amplitude_and_oscillation(expr)
    fig, ax = _single_axes(ax, (6.4, 3.8))
    _time_axes(ax, tau, rf"Fig. 4: damped oscillation, $\zeta = {_zeta_text(z)} < 1$ (Eq. 26)")
    ax.plot(tau, _evaluate(expr, (t,), tau), color="C0", linewidth=1.6, label=r"$x(t)$")
    if show_envelope:
        upper = _evaluate(bound, (t,), tau)
        style = {"color": "0.35", "linewidth": 1.0, "linestyle": "--"}
        ax.plot(tau, upper, label=r"$\pm X e^{-\zeta\omega_n t}$", **style)
        ax.plot(tau, -upper, label="_nolegend_", **style)
    ax.legend(loc="upper right", frameon=False)
    return fig


def overdamped(*, zeta=2, x0=1, v0=0, t_max=None, num=None, ax: Axes | None = None) -> Figure:
    """Draw the overdamped (aperiodic) free response (Fig. 5, Eq. 27).

    Parameters
    ----------
    zeta : number
        The damping ratio, ζ > 1.
    x0, v0, t_max, num, ax
        As for :func:`underdamped`.

    Returns
    -------
    matplotlib.figure.Figure
        One axes with one line, the response.

    Raises
    ------
    PlotError
        If ζ <= 1, or an option is out of range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    x = A e^{(-ζ + sqrt(ζ²-1))ωn t} + B e^{(-ζ - sqrt(ζ²-1))ωn t} (Eq. 27).

    Examples
    --------
    >>> fig = overdamped(zeta=2)
    >>> fig.axes[0].get_title()
    'Fig. 5: aperiodic motion, $\\\\zeta = 2 > 1$ (Eq. 27)'
    """
    z = _number(zeta, "damping ratio zeta")
    model = _free_case(z, DampingCase.OVERDAMPED, "overdamped")
    return _free_figure([model], x0, v0, t_max, num, ax,
                        rf"Fig. 5: aperiodic motion, $\zeta = {_zeta_text(z)} > 1$ (Eq. 27)")


def critically_damped(*, x0=1, v0=0, t_max=None, num=None, ax: Axes | None = None) -> Figure:
    """Draw the critically damped free response (Fig. 6, Eq. 28).

    Parameters
    ----------
    x0, v0, t_max, num, ax
        As for :func:`underdamped`.

    Returns
    -------
    matplotlib.figure.Figure
        One axes with one line, the response.

    Raises
    ------
    PlotError
        If an option is out of range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    x = (A + B t) e^{-ωn t} (Eq. 28), ζ = 1.

    Examples
    --------
    >>> fig = critically_damped()
    >>> fig.axes[0].get_xlabel()
    '$\\\\omega_n t$'
    """
    return _free_figure([_free_model(sp.Integer(1))], x0, v0, t_max, num, ax,
                        r"Fig. 6: critically damped motion, $\zeta = 1$ (Eq. 28)")


def damping_cases(*, zetas=None, x0=1, v0=0, t_max=None, num=None,
                  ax: Axes | None = None) -> Figure:
    """Draw the free responses of several damping ratios from the same x(0) (Fig. 6).

    Parameters
    ----------
    zetas : sequence of numbers, optional
        Damping ratios ζ >= 0; by default 0.2, 1 and 2, one for each case
        (underdamped, critically damped, overdamped).
    x0, v0, t_max, num, ax
        As for :func:`underdamped`.

    Returns
    -------
    matplotlib.figure.Figure
        One axes with one line per ζ, labelled with ζ and its damping case,
        the legend beside the data. The title says what is drawn: "the three
        damping cases" only when the three are (see :func:`free_title`).

    Raises
    ------
    PlotError
        If a ζ is negative, or an option is out of range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    Each curve is :meth:`SDOF.free_response` of x'' + 2ζ x' + x = 0 (ωn = 1)
    in its own case (Eqs. 10, 26-28).

    Examples
    --------
    >>> fig = damping_cases()
    >>> fig.axes[0].get_legend_handles_labels()[1]  # doctest: +NORMALIZE_WHITESPACE
    ['$\\\\zeta = 0.2$ (underdamped)', '$\\\\zeta = 1$ (critically damped)',
     '$\\\\zeta = 2$ (overdamped)']
    """
    models = [_free_model(z) for z in _damping_ratios(zetas, FREE_ZETAS)]
    return _free_figure(models, x0, v0, t_max, num, ax,
                        free_title([m.damping_case() for m in models]), labelled=True)


_CASE_EQUATION = {DampingCase.UNDAMPED: 10, DampingCase.UNDERDAMPED: 26,
                  DampingCase.OVERDAMPED: 27, DampingCase.CRITICALLY_DAMPED: 28}


def free_title(cases: Sequence[DampingCase]) -> str:
    """The title of a figure of free responses: what is drawn, with its equations.

    Examples
    --------
    >>> free_title([DampingCase.UNDERDAMPED, DampingCase.CRITICALLY_DAMPED,
    ...             DampingCase.OVERDAMPED])
    'Fig. 6: the three damping cases from the same $x(0)$ (Eqs. 26-28)'
    >>> free_title([DampingCase.UNDAMPED, DampingCase.UNDERDAMPED])
    'Free response: undamped and underdamped (Eqs. 10, 26)'
    >>> free_title([DampingCase.UNDERDAMPED, DampingCase.UNDERDAMPED])
    'Free response: underdamped, two damping ratios (Eq. 26)'
    """
    distinct = list(dict.fromkeys(cases))
    three = {DampingCase.UNDERDAMPED, DampingCase.CRITICALLY_DAMPED, DampingCase.OVERDAMPED}
    if set(distinct) == three and len(distinct) == len(cases):
        return "Fig. 6: the three damping cases from the same $x(0)$ (Eqs. 26-28)"
    if len(distinct) == 4 and len(cases) == 4:
        return "The four damping cases from the same $x(0)$ (Eqs. 10, 26-28)"
    order = sorted(distinct, key=list(_CASE_EQUATION).index)
    words = [case.value for case in order]
    named = words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]
    if len(distinct) == 1 and len(cases) > 1:
        count = {2: "two", 3: "three", 4: "four"}.get(len(cases), str(len(cases)))
        named += f", {count} damping ratios"
    equations = sorted(_CASE_EQUATION[case] for case in distinct)
    cite = (f"Eq. {equations[0]}" if len(equations) == 1
            else "Eqs. " + ", ".join(map(str, equations)))
    return f"Free response: {named} ({cite})"


def _free_figure(models, x0, v0, t_max, num, ax, title: str, labelled: bool = False) -> Figure:
    x0, v0 = _initial(x0, v0)
    tau = _time_grid(_duration(models, t_max), num)
    fig, ax = _single_axes(ax, (6.4, 3.8))
    _time_axes(ax, tau, title)
    styles = ["-", "--", "-.", ":"]
    palette = [f"C{i}" for i in (0, 3, 2, 1, 4, 5, 6, 8, 9, 7)]
    for i, (model, color) in enumerate(zip(models, palette * 2)):
        z = model.damping_ratio
        label = rf"$\zeta = {_zeta_text(z)}$"
        if labelled:
            label += f" ({model.damping_case().value})"
        values = _evaluate(model.free_response(x0, v0).rhs, (t,), tau)
        ax.plot(tau, values, color=color if labelled else "C0", linewidth=1.6,
                linestyle=styles[i % len(styles)] if labelled else "-", label=label)
    _legend_beside(ax)
    return fig


def envelope(*, zetas=None, t_max=None, num=None, ax: Axes | None = None) -> Figure:
    """Draw the decay envelope e^{-ζωn t} of the underdamped response for several ζ.

    Parameters
    ----------
    zetas : sequence of numbers, optional
        Damping ratios 0 <= ζ < 1; by default 0.05, 0.1, 0.2, 0.5.
    t_max, num, ax
        As for :func:`underdamped`.

    Returns
    -------
    matplotlib.figure.Figure
        One axes with one line per ζ, each starting at 1.

    Raises
    ------
    PlotError
        If a ζ is not in [0, 1), or an option is out of range.
    MatplotlibMissingError
        If matplotlib is not installed.

    Notes
    -----
    The amplitude of x = X e^{-ζωn t} sin(ωd t + φ) (Eq. 26) over its
    initial value X: it falls to 1/e at ωn t = 1/ζ.

    Examples
    --------
    >>> fig = envelope(zetas=[0.1, 0.2])
    >>> len(fig.axes[0].get_legend_handles_labels()[1])
    2
    """
    values = _damping_ratios(zetas, ENVELOPE_ZETAS)
    for z in values:
        if z >= 1:
            raise PlotError(f"envelope() draws oscillating responses, 0 <= zeta < 1; got {z}")
    models = [_free_model(z) for z in values]
    tau = _time_grid(_duration(models, t_max), num)
    fig, ax = _single_axes(ax, (6.4, 3.8))
    for model, color in zip(models, _colors(len(models))):
        bound, _ = _amplitude_and_oscillation(
            model.free_response(1, 0, form="amplitude_phase").rhs)
        decay = bound / bound.subs(t, 0)
        ax.plot(tau, _evaluate(decay, (t,), tau), color=color, linewidth=1.6,
                label=rf"$\zeta = {_zeta_text(model.damping_ratio)}$")
    ax.axhline(math.exp(-1), label="_nolegend_", **_REFERENCE)
    ax.annotate("$1/e$", (tau[-1], math.exp(-1)), xytext=(-2, 3), textcoords="offset points",
                ha="right", va="bottom", color="0.35")
    ax.set_xlim(tau[0], tau[-1])
    ax.set_ylim(0, 1.05)
    _finish(ax, xlabel=r"$\omega_n t$", ylabel=r"$e^{-\zeta\omega_n t}$",
            title=r"Envelope of the damped oscillation, $e^{-\zeta\omega_n t}$ (Eq. 26)")
    ax.legend(loc="upper right", frameon=False)
    return fig
