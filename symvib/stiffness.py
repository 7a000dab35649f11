"""Equivalent stiffness of common elastic elements, exact.

A spring in a vibration model is often a piece of structure: a beam under the
mass, a rod, a shaft, a coil. Each function here returns the force (or moment)
per unit deflection (or rotation) at the load point as a plain SymPy
expression, usable as the stiffness of :func:`symvib.spring` (or of a
torsional spring, for :func:`shaft`):

=========================  ================================  ==========================
element                    stiffness                         load and deflection
=========================  ================================  ==========================
:func:`series`             1 / (1/k1 + 1/k2 + ...)           the same force in each
:func:`parallel`           k1 + k2 + ...                     the same deflection of each
:func:`cut_spring`         k / fraction                      a piece of a uniform spring
:func:`cantilever`         3 E I / l³                        tip load, tip deflection
:func:`simply_supported`   3 E I l / (a² (l - a)²)           load at a, deflection at a
                           (48 E I / l³ at midspan)
:func:`fixed_fixed`        192 E I / l³                      midspan load, both ends clamped
:func:`axial_rod`          E A / l                           axial load at the free end
:func:`shaft`              G J / l                           torque at the free end
:func:`helical_spring`     G d⁴ / (8 D³ n)                   axial load on a close-coiled spring
=========================  ================================  ==========================

Floats are taken as the exact rationals of their decimal form, as everywhere
in symvib. A length, modulus, area, moment of area or coil count known to be
zero or negative raises :class:`~symvib.errors.ModelError` naming it; a value
whose sign the assumptions leave open is accepted (declare symbols
``positive=True`` to get the simplest results).
"""

from __future__ import annotations

import sympy as sp

from ._validate import constant
from .errors import ModelError, SymvibTypeError

__all__ = [
    "series",
    "parallel",
    "cut_spring",
    "cantilever",
    "simply_supported",
    "fixed_fixed",
    "axial_rod",
    "shaft",
    "helical_spring",
]


def _positive(value, what: str) -> sp.Expr:
    """``value`` as an exact real constant, refused when it is known not to be positive."""
    return constant(value, what, sign="positive")


def _stiffnesses(k: tuple, combination: str) -> list[sp.Expr]:
    if not k:
        raise SymvibTypeError(f"{combination}() needs at least one stiffness, got none")
    values = []
    for index, value in enumerate(k, start=1):
        if isinstance(value, (list, tuple, set)):
            raise SymvibTypeError(
                f"stiffness #{index} of {combination}() must be an expression, got a "
                f"{type(value).__name__}; pass the stiffnesses as separate arguments "
                f"({combination}(*ks))"
            )
        values.append(constant(value, f"stiffness #{index} of {combination}()",
                               sign="nonnegative"))
    return values


def series(*k) -> sp.Expr:
    """Return the stiffness of springs in series, 1 / (1/k1 + 1/k2 + ...).

    Parameters
    ----------
    *k : expression
        The stiffnesses, at least one, none zero or negative.

    Returns
    -------
    expression
        The equivalent stiffness over one denominator (``k1*k2/(k1 + k2)``).

    Raises
    ------
    SymvibTypeError
        With no stiffness, or a value that is not an expression.
    ModelError
        If a stiffness is known to be negative or zero (a zero stiffness in
        series would be a break in the chain: it carries no force).

    Notes
    -----
    Springs in series carry the same force F; their deflections F/kᵢ add, so
    F = k_eq Σ F/kᵢ (Rao, *Mechanical Vibrations*, §1.7, combination of
    springs).

    Examples
    --------
    >>> import sympy as sp
    >>> k1, k2, k3 = sp.symbols("k1 k2 k3", positive=True)
    >>> series(k1, k2)
    k1*k2/(k1 + k2)
    >>> series(k1, k2, k3)
    k1*k2*k3/(k1*k2 + k1*k3 + k2*k3)
    >>> series(300, 600)
    200
    """
    values = _stiffnesses(k, "series")
    for index, value in enumerate(values, start=1):
        if value.is_zero:
            raise ModelError(
                f"stiffness #{index} of series() is zero: a zero stiffness in series is a "
                "break in the chain, which carries no force and has no equivalent stiffness"
            )
    return sp.together(1 / sp.Add(*(1 / value for value in values)))


def parallel(*k) -> sp.Expr:
    """Return the stiffness of springs in parallel, k1 + k2 + ...

    Parameters
    ----------
    *k : expression
        The stiffnesses, at least one, none negative.

    Raises
    ------
    SymvibTypeError
        With no stiffness, or a value that is not an expression.
    ModelError
        If a stiffness is known to be negative.

    Notes
    -----
    Springs in parallel share one deflection x; their forces kᵢ x add
    (Rao, *Mechanical Vibrations*, §1.7, combination of springs).

    Examples
    --------
    >>> import sympy as sp
    >>> k1, k2 = sp.symbols("k1 k2", positive=True)
    >>> parallel(k1, k2)
    k1 + k2
    >>> parallel(k1, 2.5)
    k1 + 5/2
    """
    return sp.Add(*_stiffnesses(k, "parallel"))


def cut_spring(k, fraction) -> sp.Expr:
    """Return the stiffness k / fraction of a piece cut from a uniform spring of stiffness k.

    Parameters
    ----------
    k : expression
        The stiffness of the whole spring, positive.
    fraction : expression
        The piece's share of the whole length (or of its coils), in (0, 1].

    Raises
    ------
    ModelError
        If ``k`` is known not to be positive, or ``fraction`` is known to lie
        outside (0, 1].

    Notes
    -----
    The whole spring is its pieces in series: pieces of fractions f and 1 - f
    have stiffnesses k/f and k/(1 - f), and 1/(k/f) + 1/(k/(1 - f)) = 1/k
    (Rao, *Mechanical Vibrations*, §1.7). Half a spring is twice as stiff.

    Examples
    --------
    >>> import sympy as sp
    >>> k = sp.Symbol("k", positive=True)
    >>> cut_spring(k, sp.Rational(1, 3))
    3*k
    >>> cut_spring(k, 0.25)
    4*k
    """
    k = _positive(k, "stiffness k")
    fraction = _positive(fraction, "fraction")
    if (fraction - 1).is_positive:
        raise ModelError(f"fraction must be in (0, 1] (a piece of the spring), got {fraction}")
    return k / fraction


def _beam(E, I, l) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    return (_positive(E, "Young's modulus E"), _positive(I, "second moment of area I"),
            _positive(l, "length l"))


def cantilever(E, I, l) -> sp.Expr:
    """Return the stiffness 3 E I / l³ of a cantilever beam under a tip load.

    Parameters
    ----------
    E : expression
        Young's modulus, positive.
    I : expression
        Second moment of area of the cross-section about the bending axis, positive.
    l : expression
        Length from the clamp to the load, positive.

    Raises
    ------
    ModelError
        If a parameter is known not to be positive.

    Notes
    -----
    A tip load P deflects the tip by δ = P l³ / (3 E I) (Euler–Bernoulli
    beam; Gere, *Mechanics of Materials*, table of beam deflections, cantilever
    with a load at the free end), so k = P/δ; the beam's own mass is
    neglected (Rao, *Mechanical Vibrations*, §1.7 and Example 2.1, the water
    tank on a column).

    Examples
    --------
    >>> import sympy as sp
    >>> E, I, l = sp.symbols("E I l", positive=True)
    >>> cantilever(E, I, l)
    3*E*I/l**3
    >>> cantilever(200e9, 1e-6, 2)
    75000
    """
    E, I, l = _beam(E, I, l)
    return 3 * E * I / l**3


def simply_supported(E, I, l, a=None) -> sp.Expr:
    """Return the stiffness of a simply supported beam at a concentrated load.

    Parameters
    ----------
    E, I, l : expression
        Young's modulus, second moment of area and span, positive.
    a : expression, optional
        The load's distance from one support, in (0, l); midspan by default.

    Returns
    -------
    expression
        3 E I l / (a² (l - a)²): 48 E I / l³ at midspan.

    Raises
    ------
    ModelError
        If ``E``, ``I`` or ``l`` is known not to be positive, or ``a`` is
        known to lie outside (0, l).

    Notes
    -----
    A load P at distance a from one support (b = l - a from the other)
    deflects the beam under the load by δ = P a² b² / (3 E I l) (Gere,
    *Mechanics of Materials*, table of deflections of simply supported beams),
    so k = P/δ; the beam's mass is neglected (Rao, *Mechanical Vibrations*, §1.7).

    Examples
    --------
    >>> import sympy as sp
    >>> E, I, l, a = sp.symbols("E I l a", positive=True)
    >>> simply_supported(E, I, l)
    48*E*I/l**3
    >>> simply_supported(E, I, l, a)
    3*E*I*l/(a**2*(-a + l)**2)
    >>> simply_supported(E, I, 4, 1)
    4*E*I/3
    """
    E, I, l = _beam(E, I, l)
    if a is None:
        return 48 * E * I / l**3
    a = constant(a, "load position a")
    if a.is_positive is False or (l - a).is_positive is False:
        raise ModelError(f"load position a must be in (0, l) = (0, {l}), got {a}")
    return 3 * E * I * l / (a**2 * (l - a) ** 2)


def fixed_fixed(E, I, l) -> sp.Expr:
    """Return the stiffness 192 E I / l³ of a beam clamped at both ends, loaded at midspan.

    Parameters
    ----------
    E, I, l : expression
        Young's modulus, second moment of area and span, positive.

    Raises
    ------
    ModelError
        If a parameter is known not to be positive.

    Notes
    -----
    A midspan load P on a beam built in at both ends deflects it there by
    δ = P l³ / (192 E I) (Gere, *Mechanics of Materials*, statically
    indeterminate beams, fixed–fixed with a central load), so k = P/δ: four
    times the simply supported beam. A machine on a clamped plate strip is
    the textbook case (Rao, *Mechanical Vibrations*, §1.7).

    Examples
    --------
    >>> import sympy as sp
    >>> E, I, l = sp.symbols("E I l", positive=True)
    >>> fixed_fixed(E, I, l)
    192*E*I/l**3
    """
    E, I, l = _beam(E, I, l)
    return 192 * E * I / l**3


def axial_rod(E, A, l) -> sp.Expr:
    """Return the axial stiffness E A / l of a uniform rod (a bar in tension or compression).

    Parameters
    ----------
    E : expression
        Young's modulus, positive.
    A : expression
        Cross-section area, positive.
    l : expression
        Length, positive.

    Raises
    ------
    ModelError
        If a parameter is known not to be positive.

    Notes
    -----
    An axial load P stretches the rod by δ = P l / (E A) (Hooke's law over
    the length; Gere, *Mechanics of Materials*, changes in length of axially
    loaded members), so k = P/δ (Rao, *Mechanical Vibrations*, §1.7).

    Examples
    --------
    >>> import sympy as sp
    >>> E, A, l = sp.symbols("E A l", positive=True)
    >>> axial_rod(E, A, l)
    A*E/l
    """
    return (_positive(E, "Young's modulus E") * _positive(A, "cross-section area A")
            / _positive(l, "length l"))


def shaft(G, J, l) -> sp.Expr:
    """Return the torsional stiffness G J / l of a uniform circular shaft (moment per radian).

    Parameters
    ----------
    G : expression
        Shear modulus, positive.
    J : expression
        Polar moment of area of the cross-section (π d⁴/32 for a solid
        shaft of diameter d), positive.
    l : expression
        Length, positive.

    Raises
    ------
    ModelError
        If a parameter is known not to be positive.

    Notes
    -----
    A torque T twists the shaft by φ = T l / (G J) (Gere, *Mechanics of
    Materials*, torsion of circular bars), so k_t = T/φ, the stiffness of a
    torsional spring (Rao, *Mechanical Vibrations*, §1.7 and §2.5, torsional
    vibration).

    Examples
    --------
    >>> import sympy as sp
    >>> G, d, l = sp.symbols("G d l", positive=True)
    >>> shaft(G, sp.pi * d**4 / 32, l)
    pi*G*d**4/(32*l)
    """
    return (_positive(G, "shear modulus G") * _positive(J, "polar moment of area J")
            / _positive(l, "length l"))


def helical_spring(G, d, D, n) -> sp.Expr:
    """Return the axial stiffness G d⁴ / (8 D³ n) of a close-coiled helical spring.

    Parameters
    ----------
    G : expression
        Shear modulus of the wire, positive.
    d : expression
        Wire diameter, positive.
    D : expression
        Mean coil diameter, positive.
    n : expression
        Number of active coils, positive (need not be an integer).

    Raises
    ------
    ModelError
        If a parameter is known not to be positive.

    Notes
    -----
    An axial load P twists the wire by the torque P D/2 along its length
    π D n; the torsional strain energy U = (P D/2)² π D n / (2 G π d⁴/32)
    gives the deflection δ = ∂U/∂P = 8 P D³ n / (G d⁴) (Castigliano; the
    shear from direct load and the curvature of the wire are neglected;
    Shigley, *Mechanical Engineering Design*, ch. 10, the spring rate of
    helical springs; Rao, *Mechanical Vibrations*, §1.7).

    Examples
    --------
    >>> import sympy as sp
    >>> G, d, D, n = sp.symbols("G d D n", positive=True)
    >>> helical_spring(G, d, D, n)
    G*d**4/(8*D**3*n)
    >>> helical_spring(80e9, 0.002, 0.02, 10)
    2000
    """
    return (_positive(G, "shear modulus G") * _positive(d, "wire diameter d") ** 4
            / (8 * _positive(D, "coil diameter D") ** 3
               * _positive(n, "number of active coils n")))
