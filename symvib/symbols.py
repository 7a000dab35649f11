"""The symbols every derivation shares: time, the characteristic variable, and
the textbook's named quantities.

Convention, stated once: ``t`` is time; the coordinate ``x(t)`` is measured
positive in the direction the user chooses (the lecture note: downward, from the static
equilibrium position).
"""

from __future__ import annotations

import sympy as sp
from sympy.core.function import UndefinedFunction

from .errors import SymvibTypeError

__all__ = ["t", "s", "zeta", "omega_n", "omega_d", "omega", "r", "g", "STANDARD_GRAVITY",
           "coordinate", "is_coordinate", "is_angular"]

#: Time.
t = sp.Symbol("t", real=True)
#: The variable of the characteristic equation ``m s**2 + c s + k = 0`` (Eq. 18).
s = sp.Symbol("s")
#: Damping ratio ζ = c/c_c (Eq. 23).
zeta = sp.Symbol("zeta", nonnegative=True)
#: Undamped natural angular frequency ω_n (Eq. 7).
omega_n = sp.Symbol("omega_n", positive=True)
#: Damped natural angular frequency ω_d (Eq. 25).
omega_d = sp.Symbol("omega_d", positive=True)
#: Excitation angular frequency ω.
omega = sp.Symbol("omega", positive=True)
#: Frequency ratio r = ω/ω_n.
r = sp.Symbol("r", nonnegative=True)
#: Gravitational acceleration g: the weight is m g (Eq. 5), the static deflection
#: Δ = m g/k gives fn = sqrt(g/Δ)/(2π) (Eq. 13). The one g of symvib: the forces,
#: the standard models and the model files all use this symbol.
g = sp.Symbol("g", positive=True)
#: The standard value of g, 9.80665 m/s² exactly (by definition), kept for the units
#: work (g = 9.80665 m/s² = 386.09 in/s²); nothing substitutes it yet.
STANDARD_GRAVITY = sp.Rational("9.80665")


def coordinate(name: str = "x", *, angular: bool = False) -> sp.Expr:
    """Return the coordinate ``name`` as the applied function ``name(t)``.

    Parameters
    ----------
    name : str
        The coordinate's name, an identifier (``x``, ``x_1``, ``theta``).
    angular : bool
        True for an angle: a body on it turns, so its derivation speaks of
        moments, the mass moment of inertia and torsional elements.

    Examples
    --------
    >>> x = coordinate("x")
    >>> x
    x(t)
    >>> x.diff(t, 2)
    Derivative(x(t), (t, 2))
    >>> is_angular(coordinate("theta", angular=True)), is_angular(x)
    (True, False)
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise SymvibTypeError(f"coordinate name must be an identifier string, got {name!r}")
    if not isinstance(angular, bool):
        raise SymvibTypeError(f"angular must be True or False, got {angular!r}")
    if angular:
        return UndefinedFunction(name, angular=True)(t)     # part of its identity: θ(t) ≠ angle θ(t)
    return sp.Function(name)(t)


def rate(x: sp.Expr, order: int = 1) -> sp.Expr:
    """``x.diff(t, order)``; for a coordinate ``x = x(t)``, built as it stands.

    For a coordinate the derivative is the same object, but SymPy's evaluating
    constructor first tries to differentiate ``x(t)``, asks whether the result
    is zero and, for a second derivative, runs signsimp and factor_terms over
    it: about 0.2-0.4 ms for nothing, paid every time a derivation or a display
    names ẋ or ẍ. Anything else (a deformation x₁ − x₂) is differentiated.

    >>> x, y = coordinate("x"), coordinate("y")
    >>> rate(x, 2) == x.diff(t, 2), rate(x) == x.diff(t), rate(x - y) == x.diff(t) - y.diff(t)
    (True, True, True)
    """
    if isinstance(x, sp.core.function.AppliedUndef) and x.args == (t,):
        return sp.Derivative(x, (t, order), evaluate=False)
    return x.diff(t, order)


def is_angular(x) -> bool:
    """Whether the coordinate ``x`` (or an expression of it) is an angle.

    A coordinate is angular when :func:`coordinate` made it so; an expression
    is angular when every coordinate in it is.
    """
    found = [f for f in sp.sympify(x).atoms(sp.core.function.AppliedUndef) if f.args == (t,)] \
        if isinstance(x, sp.Basic) else []
    return bool(found) and all(f.func._kwargs.get("angular", False) for f in found)


def is_coordinate(x) -> bool:
    """Whether ``x`` is an applied undefined function of ``t`` alone, like ``x(t)``."""
    return isinstance(x, sp.core.function.AppliedUndef) and x.args == (t,)
