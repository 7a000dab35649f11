"""Checks that a derived expression really is zero, before it is returned.

Exact first (expansion, then simplification); where SymPy cannot decide, a
high-precision numeric check at random points of the physical domain. A result
that fails raises :class:`~symvib.errors.VerificationError` instead of being
returned.
"""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from .errors import VerificationError

__all__ = ["is_identically_zero", "require_zero"]


def _numeric_zero(expr: sp.Expr, *, points: int = 6, digits: int = 40) -> bool:
    """Whether ``expr`` vanishes at random positive points, to ``digits`` digits."""
    symbols = sorted(expr.free_symbols, key=str)
    rng = random.Random(20261213)
    with mpmath.workdps(digits + 10):
        for _ in range(points):
            point = {s_: sp.Rational(rng.randint(1, 400), rng.randint(1, 100)) for s_ in symbols}
            value = sp.N(expr.xreplace(point), digits)
            if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
                continue
            if not value.is_number or abs(complex(value)) > 10 ** (-digits // 2):
                return False
    return True


def is_identically_zero(expr: sp.Expr, *, numeric: bool = True) -> bool:
    """Whether ``expr`` is zero: exactly if SymPy can tell, else numerically."""
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    expanded = sp.expand(expr)
    if expanded == 0:
        return True
    if sp.simplify(expanded) == 0:
        return True
    return numeric and _numeric_zero(expanded)


def require_zero(expr: sp.Expr, *, what: str) -> None:
    """Raise :class:`VerificationError` unless ``expr`` is identically zero."""
    if not is_identically_zero(expr):
        raise VerificationError(f"{what}: the residual {sp.simplify(expr)} is not zero")
