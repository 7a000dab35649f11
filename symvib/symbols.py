"""The symbols every derivation shares: time, the characteristic variable, and
the textbook's named quantities.

Convention, stated once: ``t`` is time; the coordinate ``x(t)`` is measured
positive in the direction the user chooses (the seed: downward, from the static
equilibrium position).
"""

from __future__ import annotations

import sympy as sp

from .errors import SymvibTypeError

__all__ = ["t", "s", "zeta", "omega_n", "omega_d", "omega", "r", "g", "STANDARD_GRAVITY",
           "coordinate", "is_coordinate"]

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


def coordinate(name: str = "x") -> sp.Expr:
    """Return the coordinate ``name`` as the applied function ``name(t)``.

    Examples
    --------
    >>> x = coordinate("x")
    >>> x
    x(t)
    >>> x.diff(t, 2)
    Derivative(x(t), (t, 2))
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise SymvibTypeError(f"coordinate name must be an identifier string, got {name!r}")
    return sp.Function(name)(t)


def is_coordinate(x) -> bool:
    """Whether ``x`` is an applied undefined function of ``t`` alone, like ``x(t)``."""
    return isinstance(x, sp.core.function.AppliedUndef) and x.args == (t,)
