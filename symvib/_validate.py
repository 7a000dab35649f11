"""One rule for the values symvib takes: real, constant, of a sign; and the initial conditions.

Every parameter a user gives (a mass, a stiffness, a frequency ratio, an
amplitude reading, an initial condition) goes through :func:`constant`, and
every expression that must be real (a force, a position) through :func:`real`.
They share one policy, stated here once:

*Sign.* A value is refused when SymPy proves it has the wrong sign; a value
whose sign the assumptions leave open (a plain ``sp.Symbol("k")``) is
accepted. Engineers write models with plain symbols, and :func:`symvib.parse`
returns them; the results symvib derives are the formulas that hold for
values of the required sign. Where a sign decides *which* result is right
(the damping case, resonance, which of two readings is larger), the code that
needs it asks that question and raises an error naming the condition when
the assumptions do not answer it; for a result whose very form branches on
the sign (the half cycles of Coulomb friction), ``constant(..., decided=True)``
is that question, refusing an open sign with a message that says so.

*Reality.* A value is real when SymPy proves it, with a symbol or an
undefined function about whose reality the assumptions say nothing taken as
a real quantity (the same convention: ``m``, ``x(t)`` are real). The proof
tries the value, its ``expand`` and its ``factor``: real by its assumptions,
or with ``as_real_imag`` giving an imaginary part that is zero. A value left
unproven is refused when it holds the imaginary unit or a symbol allowed to
be non-real (``complex=True``): ``k + I*k + 1 + I`` is (1 + i)(k + 1), not
real. One left unproven only by the sign of a real parameter, such as
``sqrt(k*m)``, is accepted like an undecided sign.
"""

from __future__ import annotations

import sympy as sp

from ._memo import Memo
from ._sympify import sympify_strict
from .errors import ModelError, SymvibTypeError
from .symbols import coordinate as make_coordinate
from .symbols import is_coordinate, t

__all__ = ["constant", "coordinate", "initial_conditions", "is_real", "real", "v_0", "x_0"]

#: The initial displacement and velocity when none are given.
x_0 = sp.Symbol("x_0", real=True)
v_0 = sp.Symbol("v_0", real=True)

_SIGNS = {None: None, "positive": "positive", "nonnegative": "non-negative"}
_WRONG = {"positive": "is_nonpositive", "nonnegative": "is_negative"}


def _as_real_quantities(expr: sp.Expr) -> tuple[sp.Expr, dict]:
    """``expr`` with its symbols and functions of open reality replaced by real dummies.

    Returns the replaced expression and the map back. Derivatives of a function
    are replaced whole, so ``x'(t)`` is a real quantity like ``x(t)``.
    """
    def open_reality(atom) -> bool:
        return atom.is_extended_real is None and atom.is_complex is None

    found = [d for d in expr.atoms(sp.Derivative)
             if isinstance(d.expr, sp.core.function.AppliedUndef) and open_reality(d.expr)]
    found += [f for f in expr.atoms(sp.core.function.AppliedUndef) if open_reality(f)]
    found += [s for s in expr.free_symbols if open_reality(s)]
    to_real = {atom: sp.Dummy(str(atom), real=True) for atom in found}
    return expr.xreplace(to_real), {d: a for a, d in to_real.items()}


def _imaginary_part(expr: sp.Expr) -> sp.Expr | None:
    """0 if ``expr`` is proven real, else its imaginary part (None: not even that is known)."""
    if expr.is_extended_real:
        return sp.Integer(0)
    part = None
    for form in (expr, sp.expand(expr), sp.factor(expr)):
        if form.is_extended_real:
            return sp.Integer(0)
        part = form.as_real_imag()[1]
        if part.is_zero or sp.expand(part) == 0:
            return sp.Integer(0)
    return part


#: What :func:`_reality` found for each expression: a pure function of it, asked again for
#: every force of every model built (a file read again, the same spring in many models),
#: each time with new dummies, an expansion and a factorization.
_REALITY = Memo(4096)


def _reality(expr: sp.Expr) -> tuple[bool, str]:
    """``(counts as real, why not)`` under the module's policy."""
    return _REALITY.get_or(expr, lambda: _decide_reality(expr))


def _decide_reality(expr: sp.Expr) -> tuple[bool, str]:
    quantities, back = _as_real_quantities(expr)
    if quantities.is_extended_real is False:
        return False, ""
    part = _imaginary_part(quantities)
    if part is not None and part.is_zero:
        return True, ""
    if quantities.has(sp.I) or any(s.is_extended_real is not True
                                   for s in quantities.free_symbols):
        why = "" if part is None else f", whose imaginary part {part.xreplace(back)} is not zero"
        return False, why
    return True, ""


def is_real(expr: sp.Expr) -> bool:
    """Whether ``expr`` counts as real under the module's policy (see :func:`real`).

    Examples
    --------
    >>> import sympy as sp
    >>> k = sp.Symbol("k")
    >>> is_real(k), is_real(sp.factor(k + sp.I * k + 1 + sp.I))
    (True, False)
    """
    return _reality(expr)[0]


def real(value, what: str) -> sp.Expr:
    """Return ``value`` as an exact SymPy expression that is real.

    The policy for what counts as real is in the module's docstring: proven
    real, plain symbols and functions taken as real quantities; refused when
    the imaginary unit or a possibly complex symbol leaves it unproven.

    Parameters
    ----------
    value : number or expression
        It may depend on the coordinate and on time (a force, a position).
    what : str
        The parameter's name in the error message ("mass", "force 'push'").

    Returns
    -------
    Expr
        ``value`` as :func:`~symvib._sympify.sympify_strict` gives it.

    Raises
    ------
    ModelError
        If ``value`` is not real by that policy, or is NaN or infinite.
    SymvibTypeError
        If ``value`` is a string, a relation or not an expression.

    Examples
    --------
    >>> import sympy as sp
    >>> k = sp.Symbol("k")
    >>> real(k + 1, "stiffness")
    k + 1
    >>> real(sp.sqrt(k), "stiffness")
    sqrt(k)
    >>> real(k + sp.I * k + 1 + sp.I, "stiffness")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: stiffness must be real, got k + I*k + 1 + I, whose imaginary part k + 1 is not zero
    """
    expr = sympify_strict(value, what=what)
    ok, why = _reality(expr)
    if not ok:
        raise ModelError(f"{what} must be real, got {expr}{why}")
    return expr


def _require_time_free(expr: sp.Expr, what: str, hint: str) -> None:
    moving = sorted(str(f) for f in expr.atoms(sp.core.function.AppliedUndef) if f.has(t))
    if moving:
        raise ModelError(f"{what} must be constant, got {expr}, which depends on the "
                         f"coordinate {', '.join(moving)}{hint}")
    if expr.has(t):
        raise ModelError(f"{what} must be constant, got {expr}, which depends on t{hint}")
    if any(s.name == t.name for s in expr.free_symbols):
        raise ModelError(
            f"{what} must be constant, got {expr}, which holds a symbol t that is not "
            f"symvib.t, the time; rename it, or use symvib.t for time{hint}"
        )


def _proven(expr: sp.Expr, attribute: str) -> bool | None:
    """SymPy's ``expr.<attribute>`` (``"is_negative"``, ...), tried as given and expanded."""
    for form in (expr, sp.expand(expr)):
        holds = getattr(form, attribute)
        if holds is not None:
            return holds
    return None


def constant(value, what: str, *, sign: str | None = None, decided: bool = False,
             hint: str = "") -> sp.Expr:
    """Return ``value`` as an exact real constant of the given ``sign``.

    One rule for every parameter symvib takes, with the policy of the module's
    docstring: refused when SymPy proves it has the wrong sign, accepted when
    the assumptions leave its sign open.

    Parameters
    ----------
    value : number or expression
        Floats are taken as the rationals of their decimal form.
    what : str
        The parameter's name in the error messages ("spring stiffness k").
    sign : {None, "positive", "nonnegative"}
        The sign required; ``None`` for any real value.
    decided : bool
        Also refuse a value whose sign the assumptions leave open. Only for a
        result whose form branches on the sign (the half cycles of Coulomb
        friction): the caller then asks the question, and says so.
    hint : str
        Appended to the message for a value that depends on time (how to
        write such a value instead).

    Returns
    -------
    Expr

    Raises
    ------
    ModelError
        If ``value`` depends on t or on the coordinate (or holds a symbol
        named t other than :data:`symvib.t`), is not real, is proven to be of
        the wrong sign (or, with ``decided``, not proven of the right one), or
        is NaN or infinite.
    SymvibTypeError
        If ``value`` is a string or not an expression, or ``sign`` is unknown.

    Examples
    --------
    >>> import sympy as sp
    >>> constant(0.5, "mass", sign="positive")
    1/2
    >>> constant(sp.Symbol("m"), "mass", sign="positive")      # sign left open: accepted
    m
    >>> constant(-sp.Symbol("m", positive=True), "mass", sign="positive")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: mass must be positive, got -m
    >>> from symvib import t
    >>> constant(sp.sin(t), "force amplitude F0")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: force amplitude F0 must be constant, got sin(t), which depends on t
    """
    if sign not in _SIGNS:
        raise SymvibTypeError(f"sign must be one of {list(_SIGNS)}, got {sign!r}")
    expr = sympify_strict(value, what=what)
    _require_time_free(expr, what, hint)
    expr = real(expr, what)
    if sign is None:
        return expr
    if _proven(expr, _WRONG[sign]):
        raise ModelError(f"{what} must be {_SIGNS[sign]}, got {expr}")
    if decided and not _proven(expr, f"is_{sign}"):
        raise ModelError(
            f"{what} must be {_SIGNS[sign]}, got {expr}, whose sign the assumptions do not "
            f"decide; declare its symbols {sign}=True"
        )
    return expr


def initial_conditions(x0=None, v0=None) -> tuple[sp.Expr, sp.Expr]:
    """Return the initial displacement and velocity, ``x_0`` and ``v_0`` if omitted.

    The one default for every response and derivation: an omitted value is
    the real symbol ``x_0`` (``v_0``); a given one is a real constant
    (:func:`constant`), the value at t = 0.

    Raises
    ------
    ModelError
        If a value depends on time or the coordinate, or is not real.
    SymvibTypeError
        If a value is a string or not an expression.

    Examples
    --------
    >>> initial_conditions()
    (x_0, v_0)
    >>> initial_conditions(0.1)
    (1/10, v_0)
    """
    return (x_0 if x0 is None else constant(x0, "x0"),
            v_0 if v0 is None else constant(v0, "v0"))


def coordinate(value=None, default: str = "x") -> sp.Expr:
    """Return the model's coordinate: ``value``, or ``default(t)`` when omitted.

    The one check of every single-coordinate model (SDOF, base excitation,
    Coulomb friction): the coordinate is an applied function of time.

    Raises
    ------
    SymvibTypeError
        If ``value`` is not an applied function of t.

    Examples
    --------
    >>> coordinate()
    x(t)
    >>> coordinate(sp.Symbol("x"))
    Traceback (most recent call last):
    ...
    symvib.errors.SymvibTypeError: coordinate must be an applied function of t such as symvib.coordinate('x'), got x
    """
    x = make_coordinate(default) if value is None else value
    if not is_coordinate(x):
        raise SymvibTypeError(
            "coordinate must be an applied function of t such as symvib.coordinate('x'), "
            f"got {x!r}"
        )
    return x
