"""Figures for several degrees of freedom: mode shapes, receptances, Den Hartog's fixed points.

Each function returns a matplotlib ``Figure`` (nothing is shown; Agg works):

* :func:`mode_shapes` draws each mode as the chain or building displaced by
  its mass-normalized shape, floor (or mass) i at height i, the ground at 0;
* :func:`receptances` draws |H_i1(ω)| of every coordinate for a force on the
  first, the natural frequencies marked, and the anti-resonance of the first
  coordinate (the undamped absorber's main mass standing still) where there is one;
* :func:`den_hartog_fixed_points` draws the main mass's amplitude of a damped
  absorber at Den Hartog's tuning for several damping ratios, all through the
  two fixed points P and Q, the optimal ζ flat at both.

The numbers are symvib's own: the exact modes of :meth:`symvib.MDOF.modal`
(or ``scipy.linalg.eigh`` beyond the exact reach), :meth:`symvib.MDOF.frf`
and :func:`symvib.den_hartog`, turned into numpy by ``lambdify``.
matplotlib is optional and imported when a figure is drawn.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .absorber import den_hartog
from .errors import ModelError, SymvibTypeError
from .mdof import MDOF
from .plots import _matplotlib
from .symbols import omega
from .system import System

__all__ = ["den_hartog_fixed_points", "mode_shapes", "receptances"]


def _model(model, values) -> MDOF:
    if isinstance(model, System):
        model = model.mdof()
    if not isinstance(model, MDOF):
        raise SymvibTypeError(f"expected a System or an MDOF, got {type(model).__name__}")
    if values:
        model = MDOF(*(A.subs(values) for A in (model.M, model.C, model.K)),
                     forcing=model.forcing.subs(values), coordinates=model.coordinates)
    left = set().union(*(A.free_symbols for A in (model.M, model.C, model.K)))
    if left:
        raise ModelError(f"the figure needs numbers: give values=... for "
                         f"{', '.join(sorted(map(str, left)))}")
    return model


def _name(x) -> str:
    """The LaTeX of a coordinate's name, x_1 for x_1(t)."""
    return sp.latex(sp.Symbol(x.func.__name__))


def _figure(count: int, width: float, height: float):
    mpl = _matplotlib()
    fig = mpl.figure.Figure(figsize=(width, height), layout="constrained")
    return fig, np.atleast_1d(fig.subplots(1, count, sharey=True) if count > 1
                              else fig.add_subplot())


def _numeric_modes(model: MDOF) -> tuple:
    """(frequencies, shapes) as floats: exact where in reach, else ``scipy.linalg.eigh``."""
    if model.size <= 8:
        frequencies = model.natural_frequencies()
        shapes = model.mode_shapes()
        return (np.array([float(w) for w in frequencies]),
                np.array(sp.Matrix(shapes).evalf(17).tolist(), dtype=float))
    found = model.numeric_modes()
    return found.frequencies, found.shapes


def mode_shapes(model, *, values=None, modes: int | None = None, building: bool = True):
    """Draw each mode shape as the structure displaced: one panel per mode.

    Parameters
    ----------
    model : System or MDOF
        Numbers throughout (or ``values`` for its symbols).
    modes : int, optional
        How many of the lowest modes (all by default).
    building : bool
        Draw the ground at height 0 and each floor at i (a shear building or a
        vertical chain); false leaves the ground out.
    """
    model = _model(model, values)
    frequencies, shapes = _numeric_modes(model)
    count = model.size if modes is None else modes
    if not isinstance(count, int) or not 1 <= count <= model.size:
        raise ModelError(f"modes must be a number of modes in 1..{model.size}, got {modes!r}")
    fig, axes = _figure(count, 2.4 * count + 1, 4.2)
    levels = np.arange(0, model.size + 1) if building else np.arange(1, model.size + 1)
    for j, ax in enumerate(axes):
        shape = shapes[:, j] / np.abs(shapes[:, j]).max()
        offsets = np.concatenate([[0.0], shape]) if building else shape
        ax.plot(np.zeros_like(levels, dtype=float), levels, color="0.6", ls="--", lw=1)
        ax.plot(offsets, levels, color="C0", lw=2)
        ax.plot(offsets[-model.size:], levels[-model.size:], "s", color="C0", ms=11)
        if building:
            ax.axhline(0, color="0.3", lw=3)
        ax.set_xlim(-1.35, 1.35)
        ax.set_title(f"Mode {j + 1}\n$\\omega_{{{j + 1}}}$ = {frequencies[j]:.4g} rad/s")
        ax.set_xlabel("displacement (scaled)")
    axes[0].set_ylabel("floor" if building else "mass")
    axes[0].set_yticks(levels)
    return fig


def receptances(model, *, values=None, force_on: int = 0, omega_max: float | None = None,
                num: int = 2000):
    """Draw |H_ij(ω)|, every coordinate's amplitude per unit force on coordinate j, log scale.

    ``force_on`` is j, counted from 0 (the first coordinate by default). The
    natural frequencies are marked (dotted); for an undamped model whose H_jj
    has a zero, the anti-resonance of coordinate j is marked too.
    """
    model = _model(model, values)
    if isinstance(force_on, bool) or not isinstance(force_on, int) or \
            not 0 <= force_on < model.size:
        raise ModelError(f"force_on must be a coordinate index in 0..{model.size - 1}, "
                         f"got {force_on!r}")
    j = force_on
    frequencies, _ = _numeric_modes(model)
    top = float(omega_max) if omega_max is not None else 1.6 * float(frequencies[-1])
    grid = np.linspace(top / num, top, num)
    H = model.frf()
    mpl = _matplotlib()
    fig = mpl.figure.Figure(figsize=(7, 4.2), layout="constrained")
    ax = fig.add_subplot()
    for i, x in enumerate(model.coordinates):
        curve = sp.lambdify(omega, H[i, j], "numpy")
        with np.errstate(divide="ignore", invalid="ignore"):
            amplitude = np.abs(np.broadcast_to(curve(grid.astype(complex)), grid.shape))
        ax.semilogy(grid, amplitude, lw=1.6, label=f"$|H_{{{i + 1}{j + 1}}}|$, ${_name(x)}$")
    for w in frequencies:
        ax.axvline(w, color="0.5", ls=":", lw=1)
    numerator = sp.numer(sp.together(H[j, j]))
    if model.C.is_zero_matrix and numerator.has(omega):
        for z in sp.solve(numerator, omega):
            if z.is_positive:
                ax.axvline(float(z), color="C3", ls="--", lw=1.2,
                           label=f"anti-resonance of ${_name(model.coordinates[j])}$, "
                                 f"$\\omega$ = {float(z):.4g}")
    ax.set_xlabel(r"forcing frequency $\omega$ (rad/s)")
    ax.set_ylabel("receptance amplitude")
    ax.set_title(f"Receptances for a force on ${_name(model.coordinates[j])}$")
    ax.legend(fontsize=8)
    return fig


def den_hartog_fixed_points(mu=sp.Rational(1, 20), *, zetas=(0, 0.05, 0.3, 10), num: int = 1500):
    """Draw |X₁ k/F₀| of the damped absorber at Den Hartog's tuning against g = ω/ωₙ.

    Curves for ``zetas`` and for the optimal ζ, the fixed points P and Q (where
    every curve crosses, at equal height at this tuning) marked.
    """
    tuning = den_hartog(mu)
    f, G, z = tuning.symbols
    squared = tuning.receptance_squared.subs(f, tuning.frequency_ratio)
    curve = sp.lambdify((G, z), sp.sqrt(squared), "numpy")
    g = np.linspace(0.6, 1.4, num)
    mpl = _matplotlib()
    fig = mpl.figure.Figure(figsize=(7, 4.2), layout="constrained")
    ax = fig.add_subplot()
    for value in zetas:
        with np.errstate(divide="ignore", invalid="ignore"):
            ax.plot(g, curve(g**2, float(value)), lw=1.2, label=f"$\\zeta$ = {value:g}")
    best = float(tuning.damping_ratio)
    ax.plot(g, curve(g**2, best), color="k", lw=2.2, label=f"optimal $\\zeta$ = {best:.4f}")
    points = [float(p) for p in tuning.fixed_points]
    height = float(tuning.height)
    ax.plot(points, [height, height], "o", color="C3", ms=8, zorder=5)
    for name, p in zip("PQ", points):
        ax.annotate(name, (p, height), textcoords="offset points", xytext=(0, 8), ha="center")
    ax.set_ylim(0, 3 * height)
    ax.set_xlabel(r"frequency ratio $g = \omega/\omega_n$")
    ax.set_ylabel(r"$|X_1|\,k/F_0$")
    ax.set_title(f"Den Hartog's absorber, $\\mu = {sp.latex(tuning.mass_ratio)}$, "
                 f"$f = {float(tuning.frequency_ratio):.4f}$")
    ax.legend(fontsize=8)
    return fig
