"""Checks that a derived expression really is zero, before it is returned.

Exact first: expansion; then a term-by-term check in which equal radicals are
written alike and each coefficient of the transcendental factors (``exp``,
``sin``, ``cos``, ...) is brought over one denominator; then simplification.
Where SymPy cannot decide, a high-precision numeric check at random points of
the physical domain. A result that fails raises
:class:`~symvib.errors.VerificationError` instead of being returned.
"""

from __future__ import annotations

import random
from collections import defaultdict

import mpmath
import sympy as sp

from .errors import VerificationError

__all__ = ["is_identically_zero", "require_zero"]

_UNDEFINED = (sp.nan, sp.zoo, sp.oo, -sp.oo)


def _numeric_zero(expr: sp.Expr, *, points: int = 6, digits: int = 40) -> bool:
    """Whether ``expr`` vanishes at random positive points, to ``digits`` digits.

    Points where the expression is undefined (``nan``, an infinity) are
    skipped, but ``points`` defined ones are needed: an expression undefined
    everywhere is not zero.
    """
    symbols = sorted(expr.free_symbols, key=str)
    rng = random.Random(20261213)
    checked = 0
    with mpmath.workdps(digits + 10):
        for _ in range(4 * points):
            point = {s_: sp.Rational(rng.randint(1, 400), rng.randint(1, 100)) for s_ in symbols}
            value = sp.N(expr.xreplace(point), digits)
            if value.has(*_UNDEFINED):
                continue
            if not value.is_number or abs(complex(value)) > 10 ** (-digits // 2):
                return False
            checked += 1
            if checked == points:
                return True
    return False


def _factored_radicals(expr: sp.Expr) -> sp.Expr:
    """``expr`` with the base of every radical of a sum factored.

    SymPy spells one radical in several ways (``sqrt(4*k*m - 4*k*m*zeta**2)``
    and ``2*sqrt(k)*sqrt(m)*sqrt(1 - zeta**2)``); factoring the base and letting
    SymPy take out the factors it may (those known to be positive) writes them
    alike. Each rewrite is an identity.
    """
    return expr.replace(
        lambda e: e.is_Pow and e.exp.is_Rational and not e.exp.is_Integer and e.base.is_Add,
        lambda e: sp.Pow(sp.factor(e.base), e.exp),
    )


def _vanishes_termwise(expanded: sp.Expr) -> bool:
    """Whether each coefficient of the transcendental factors of ``expanded`` is zero.

    The terms are grouped by their product of function factors (``exp(...)``,
    ``sin(...)``, ...); each group's algebraic coefficient is put over one
    denominator and its numerator expanded. All zero proves ``expanded`` zero;
    anything else is inconclusive (equal factors may be spelled differently).
    """
    groups = defaultdict(list)
    for term in sp.Add.make_args(_factored_radicals(expanded)):
        functions = [f for f in sp.Mul.make_args(term) if f.atoms(sp.Function)]
        groups[sp.Mul(*functions)].append(sp.Mul(*(f for f in sp.Mul.make_args(term)
                                                    if f not in functions)))
    for coefficients in groups.values():
        numerator = sp.numer(sp.together(sp.Add(*coefficients)))
        if sp.expand(_factored_radicals(sp.expand(numerator))) != 0:
            return False
    return True


def is_identically_zero(expr: sp.Expr, *, numeric: bool = True) -> bool:
    """Whether ``expr`` is zero: exactly if SymPy can tell, else numerically.

    An expression holding ``nan`` or an infinity is never zero.

    Examples
    --------
    >>> import sympy as sp
    >>> k, m, zeta, t = sp.symbols("k m zeta t", positive=True)
    >>> w = sp.sqrt(4*k*m - 4*k*m*zeta**2) / (2*m)
    >>> is_identically_zero(sp.sin(w*t) - sp.sin(sp.sqrt(k/m)*sp.sqrt(1 - zeta**2)*t))
    True
    >>> is_identically_zero(sp.nan)
    False
    """
    expr = sp.sympify(expr)
    if expr.has(*_UNDEFINED):
        return False
    if expr == 0:
        return True
    expanded = sp.expand(expr)
    if expanded == 0 or _vanishes_termwise(expanded):
        return True
    if sp.simplify(expanded) == 0:
        return True
    return numeric and _numeric_zero(expanded)


def require_zero(expr: sp.Expr, *, what: str) -> None:
    """Raise :class:`VerificationError` unless ``expr`` is identically zero."""
    if not is_identically_zero(expr):
        raise VerificationError(f"{what}: the residual {sp.simplify(expr)} is not zero")
