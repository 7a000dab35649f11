"""Turn user values into exact SymPy expressions, refusing what is not one.

SymPy's own ``sympify`` evaluates strings with ``eval``; symvib never passes user
text to it.  Text goes through :func:`symvib.parse` instead.
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction
from numbers import Integral, Real

import sympy as sp

from .errors import ModelError, SymvibTypeError

__all__ = ["sympify_strict", "exact_float"]


def exact_float(value: float, *, what: str) -> sp.Rational:
    """Return the float as the exact rational of its shortest decimal form."""
    if math.isnan(value) or math.isinf(value):
        raise ModelError(f"{what} must be finite, got {value!r}")
    return sp.Rational(repr(float(value)))


def sympify_strict(value, *, what: str) -> sp.Expr:
    """Return ``value`` as an exact SymPy expression.

    Floats become the rationals of their decimal form (``0.1`` -> ``1/10``);
    strings, booleans, relations and other objects are refused; NaN and
    infinities raise :class:`~symvib.errors.ModelError`.

    Examples
    --------
    >>> sympify_strict(0.25, what="mass")
    1/4
    >>> sympify_strict("k", what="stiffness")
    Traceback (most recent call last):
    ...
    symvib.errors.SymvibTypeError: stiffness must be a number or a SymPy expression, got the string 'k'; parse text with symvib.parse(...) first
    """
    if isinstance(value, str):
        raise SymvibTypeError(
            f"{what} must be a number or a SymPy expression, got the string {value!r}; "
            "parse text with symvib.parse(...) first"
        )
    if isinstance(value, (bool, sp.logic.boolalg.BooleanAtom, sp.logic.boolalg.BooleanFunction,
                          sp.core.relational.Relational)):
        raise SymvibTypeError(f"{what} must be a number or a SymPy expression, got {value!r}")
    if isinstance(value, sp.Basic):
        expr = value
    elif isinstance(value, Integral):
        expr = sp.Integer(int(value))
    elif isinstance(value, Fraction):
        expr = sp.Rational(value.numerator, value.denominator)
    elif isinstance(value, Decimal):
        if not value.is_finite():
            raise ModelError(f"{what} must be finite, got {value!r}")
        expr = sp.Rational(str(value))
    elif isinstance(value, Real):
        expr = exact_float(float(value), what=what)
    elif isinstance(value, complex):
        expr = exact_float(value.real, what=what) + sp.I * exact_float(value.imag, what=what)
    else:
        raise SymvibTypeError(
            f"{what} must be a number or a SymPy expression, got {type(value).__name__} {value!r}"
        )
    if not isinstance(expr, sp.Expr):
        raise SymvibTypeError(
            f"{what} must be a SymPy expression, got {type(expr).__name__} {expr}"
        )
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise ModelError(f"{what} must be finite, got {expr}")
    floats = expr.atoms(sp.Float)
    if floats:
        expr = expr.xreplace({f: exact_float(float(f), what=what) for f in floats})
    return expr
