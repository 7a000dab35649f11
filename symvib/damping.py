"""The damping case of a linear single-degree-of-freedom model (Eqs. 22-28).

The case follows from the sign of the discriminant ``c**2 - 4 m k`` of the
characteristic equation (Eq. 18), i.e. from ζ = c/c_c against 1 (Eq. 23).
It is decided from numbers or from the symbols' assumptions, never guessed.
"""

from __future__ import annotations

import enum

import sympy as sp

from .errors import IndeterminateCaseError, ModelError, SymvibTypeError
from .symbols import zeta

__all__ = ["DampingCase", "as_case", "case_conditions", "cases_to_build", "damping_case",
           "resolve_case"]


class DampingCase(enum.Enum):
    """The four cases of viscously damped free vibration."""

    UNDAMPED = "undamped"                    #: ζ = 0 (Eqs. 9-10)
    UNDERDAMPED = "underdamped"              #: 0 < ζ < 1 (Eqs. 25-26, Fig. 4)
    CRITICALLY_DAMPED = "critically damped"  #: ζ = 1 (Eq. 28, Fig. 6)
    OVERDAMPED = "overdamped"                #: ζ > 1 (Eq. 27, Fig. 5)

    @property
    def zeta_condition(self) -> sp.Basic:
        """The case as a condition on the damping ratio symbol ζ."""
        return {
            DampingCase.UNDAMPED: sp.Eq(zeta, 0),
            DampingCase.UNDERDAMPED: sp.And(zeta > 0, zeta < 1),
            DampingCase.CRITICALLY_DAMPED: sp.Eq(zeta, 1),
            DampingCase.OVERDAMPED: zeta > 1,
        }[self]


def as_case(case) -> DampingCase:
    """Return ``case`` as a :class:`DampingCase`; names like ``"underdamped"`` are accepted.

    Case, spaces, hyphens and underscores do not matter (``"over-damped"``,
    ``"critically damped"``, ``"CRITICALLY_DAMPED"``); ``"critical"`` is critically damped.

    Examples
    --------
    >>> as_case("Under-damped")
    <DampingCase.UNDERDAMPED: 'underdamped'>
    """
    if isinstance(case, DampingCase):
        return case
    if isinstance(case, str):
        key = "".join(case.split()).upper().replace("-", "").replace("_", "")
        names = {name.replace("_", ""): member for name, member in DampingCase.__members__.items()}
        names["CRITICAL"] = DampingCase.CRITICALLY_DAMPED
        if key in names:
            return names[key]
    raise SymvibTypeError(
        f"case must be a DampingCase or one of {[c.value for c in DampingCase]}, got {case!r}"
    )


def case_conditions(model) -> dict:
    """Return ``{DampingCase: condition}`` in the model's parameters.

    With c_c = 2 sqrt(k m) (Eq. 22): undamped if c = 0, underdamped if
    0 < c < c_c, critically damped if c = c_c, overdamped if c > c_c.
    Conditions that the numbers already decide appear as ``True``/``False``;
    without a spring (k = 0, so c_c = 0) only undamped and overdamped remain.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> m, c, k = sp.symbols("m c k", positive=True)
    >>> case_conditions(SDOF(m, c, k))[DampingCase.UNDERDAMPED]
    c < 2*sqrt(k)*sqrt(m)
    """
    c, cc = model.damping, model.critical_damping
    no_spring = bool(cc.is_zero)
    return {
        DampingCase.UNDAMPED: sp.Eq(c, 0),
        DampingCase.UNDERDAMPED: sp.false if no_spring else sp.And(c > 0, c < cc),
        DampingCase.CRITICALLY_DAMPED: sp.false if no_spring else sp.And(sp.Eq(c, cc), c > 0),
        DampingCase.OVERDAMPED: c > cc,
    }


def _sign(expr: sp.Expr):
    """-1, 0, 1 or None (unknown) for a real expression, trying harder once."""
    for candidate in (expr, None):
        if candidate is None:
            candidate = sp.factor(sp.simplify(expr))
        if candidate.is_zero:
            return 0
        if candidate.is_positive:
            return 1
        if candidate.is_negative:
            return -1
    return None


def damping_case(model, values=None) -> DampingCase:
    """Decide the damping case of ``model``, from ``values`` or from assumptions.

    Parameters
    ----------
    model : SDOF
    values : dict, optional
        Values for the model's symbols (keys may be the symbols or their names).

    Raises
    ------
    IndeterminateCaseError
        If neither the numbers nor the assumptions decide the sign of
        ``c**2 - 4 k m``; the message states the conditions of each case.
    ModelError
        If ``values`` names a symbol the model does not hold (a value that
        would silently change nothing, e.g. for a symbol with other assumptions).
    """
    if values:
        known = model.free_symbols
        numeric = model.subs(values)
        for key in values:
            if isinstance(key, sp.Symbol) and key not in known:
                names = sorted(str(sym) for sym in known)
                hint = (f" (its {key.name} is a symbol with other assumptions; pass the name "
                        f"{key.name!r} or the model's own symbol)" if key.name in names else "")
                raise ModelError(f"the model has no symbol {key}{hint}; it has {names}")
        model = numeric
    c = model.damping
    disc = c**2 - 4 * model.mass * model.stiffness
    c_sign = _sign(c)
    if c_sign == 0:
        return DampingCase.UNDAMPED
    d_sign = _sign(disc)
    if d_sign == 1:
        return DampingCase.OVERDAMPED
    if c_sign == 1 and d_sign == 0:
        return DampingCase.CRITICALLY_DAMPED
    if c_sign == 1 and d_sign == -1:
        return DampingCase.UNDERDAMPED
    raise IndeterminateCaseError(disc, case_conditions(model))


_NEEDS = {
    DampingCase.UNDAMPED: "c = 0",
    DampingCase.UNDERDAMPED: "0 < c < 2*sqrt(k*m)",
    DampingCase.CRITICALLY_DAMPED: "c = 2*sqrt(k*m) > 0",
    DampingCase.OVERDAMPED: "c > 2*sqrt(k*m)",
}


def resolve_case(model, case) -> DampingCase | None:
    """The case to use: ``case`` if given (and not contradicted), else the decided one.

    ``None`` when no case is given and the model does not decide one.

    Raises
    ------
    ModelError
        If ``case`` contradicts the model's numbers or its symbols' assumptions.
    """
    if case is None:
        try:
            return damping_case(model)
        except IndeterminateCaseError:
            return None
    case = as_case(case)
    try:
        actual = damping_case(model)
    except IndeterminateCaseError:
        if case_conditions(model)[case] is sp.false:
            raise ModelError(
                f"case={case.value!r} was asked for, but the assumptions on the model's "
                f"symbols exclude it: it needs {_NEEDS[case]}, and c = {model.damping}"
            ) from None
        return case
    if actual is not case:
        raise ModelError(f"case={case.value!r} was asked for, but the model is {actual.value}")
    return case


def cases_to_build(model, case=None) -> list[tuple[DampingCase, sp.Basic]]:
    """Return the damping cases to build a response of ``model`` in, each with its condition.

    The one place that decides it, for the free, forced, step, impulse and
    convolution responses and the derivation.

    Parameters
    ----------
    model : SDOF
    case : DampingCase or str, optional
        The case asked for; checked against the model by :func:`resolve_case`.

    Returns
    -------
    list of (DampingCase, condition)
        ``[(case, True)]`` when ``case`` is given or the model decides one;
        otherwise every case the model's assumptions allow, each with its
        condition from :func:`case_conditions` (the branches of an all-case
        ``Piecewise``).

    Raises
    ------
    ModelError
        If ``case`` contradicts the model's numbers or its symbols' assumptions.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> cases_to_build(SDOF(1, 3, 1))
    [(<DampingCase.OVERDAMPED: 'overdamped'>, True)]
    >>> m, k = sp.symbols("m k", positive=True)
    >>> [case.value for case, _ in cases_to_build(SDOF(m, sp.Symbol("c"), k))]
    ['undamped', 'underdamped', 'critically damped', 'overdamped']
    >>> cases_to_build(SDOF(1, sp.Symbol("c", positive=True), 0))
    [(<DampingCase.OVERDAMPED: 'overdamped'>, True)]
    """
    decided = resolve_case(model, case)
    if decided is not None:
        return [(decided, sp.true)]
    return [(c, cond) for c, cond in case_conditions(model).items() if cond is not sp.false]
