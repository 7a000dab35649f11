"""The stability and the damping case of a linear single-degree-of-freedom model (Eqs. 22-28).

The stability follows from the signs of c and k (m > 0): both positive, the
free vibration dies out; one zero and the other positive, it stays bounded;
either negative (the linearized inverted pendulum, negative damping of
self-excited vibration) or both zero, it grows. The damping case of a stable or
marginally stable model follows from the sign of the discriminant
``c**2 - 4 m k`` of the characteristic equation (Eq. 18), i.e. from ζ = c/c_c
against 1 (Eq. 23). Both are decided from numbers or from the symbols'
assumptions, never guessed.
"""

from __future__ import annotations

import enum

import sympy as sp

from .errors import (
    IndeterminateCaseError,
    IndeterminateStabilityError,
    ModelError,
    SymvibTypeError,
    UnstableModelError,
)
from .symbols import zeta

__all__ = ["DampingCase", "Stability", "as_case", "cases_to_build", "resolve_case"]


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


class Stability(enum.Enum):
    """Whether the free vibration of a linear model dies out, stays bounded or grows."""

    STABLE = "stable"                        #: c > 0, k > 0: every free response decays
    MARGINALLY_STABLE = "marginally stable"  #: c = 0 < k or k = 0 < c: bounded, not decaying
    UNSTABLE = "unstable"                    #: c < 0 or k < 0 (or c = k = 0): it grows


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


def _case_conditions(model) -> dict:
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
    >>> _case_conditions(SDOF(m, c, k))[DampingCase.UNDERDAMPED]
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
        if candidate is None:                 # a polynomial needs no simplify to be factored
            candidate = sp.factor(expr if expr.is_polynomial() else sp.simplify(expr))
        if candidate.is_zero:
            return 0
        if candidate.is_positive:
            return 1
        if candidate.is_negative:
            return -1
    return None


def _with_values(model, values):
    """``model`` with ``values`` substituted, refusing a symbol the model does not hold."""
    if not values:
        return model
    known = model.free_symbols
    for key in values:
        if isinstance(key, sp.Symbol) and key not in known:
            names = sorted(str(sym) for sym in known)
            hint = (f" (its {key.name} is a symbol with other assumptions; pass the name "
                    f"{key.name!r} or the model's own symbol)" if key.name in names else "")
            raise ModelError(f"the model has no symbol {key}{hint}; it has {names}")
    return model.subs(values)


def _stability(model, values=None) -> Stability:
    """Decide whether the free vibration of ``model`` decays, stays bounded or grows.

    Parameters
    ----------
    model : SDOF
    values : dict, optional
        Values for the model's symbols (keys may be the symbols or their names).

    Returns
    -------
    Stability
        ``STABLE`` for c > 0 and k > 0 (both roots of Eq. 18 in the left half
        plane); ``MARGINALLY_STABLE`` for c = 0 < k (roots ±i ωn) or k = 0 < c
        (a root at 0: the mass settles elsewhere); ``UNSTABLE`` for c < 0 or
        k < 0 (a root with positive real part) and for c = k = 0 (a double root
        at 0: x = x0 + v0 t).

    Raises
    ------
    IndeterminateStabilityError
        If the numbers and assumptions leave a needed sign open; the message
        states the conditions.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> m, g, l = sp.symbols("m g l", positive=True)
    >>> _stability(SDOF(m * l**2, 0, -m * g * l))          # the inverted pendulum
    <Stability.UNSTABLE: 'unstable'>
    >>> _stability(SDOF(1, sp.Symbol("c", positive=True), 4))
    <Stability.STABLE: 'stable'>
    """
    model = _with_values(model, values)
    c_sign, k_sign = _sign(model.damping), _sign(model.stiffness)
    if c_sign == -1 or k_sign == -1:
        return Stability.UNSTABLE
    if c_sign is None or k_sign is None:
        c, k = model.damping, model.stiffness
        raise IndeterminateStabilityError(
            f"cannot decide the stability: the sign of the "
            f"{'damping ' + str(c) if c_sign is None else ''}"
            f"{' and the ' if c_sign is None and k_sign is None else ''}"
            f"{'stiffness ' + str(k) if k_sign is None else ''} is not known from the values "
            f"or assumptions given (stable if {c} > 0 and {k} > 0; marginally stable if one "
            "is 0 and the other positive; unstable if either is negative); pass values=... or "
            "give the symbols assumptions"
        )
    if c_sign == 1 and k_sign == 1:
        return Stability.STABLE
    if c_sign + k_sign == 1:
        return Stability.MARGINALLY_STABLE
    return Stability.UNSTABLE


def _require_not_unstable(model) -> None:
    """Refuse an unstable model the damping case, which it does not have."""
    if _is_unstable(model):
        raise UnstableModelError(
            f"the model is unstable (damping {model.damping}, stiffness {model.stiffness}): "
            "a damping case (ζ = c/c_c against 1) describes a stable model, and this one's free "
            "vibration grows; see SDOF.stability(). Its free response is still derived "
            "(SDOF.free_response())"
        )


def root_case(model) -> DampingCase:
    """The form of the free response of any model, stable or not, from the roots of Eq. 18.

    The same formulas as the damping cases, named by the root structure:
    complex roots (``UNDERDAMPED``'s formula, Eq. 26, its envelope growing when
    c < 0), a double root (``CRITICALLY_DAMPED``'s, (A + Bt) e^{-ct/(2m)}),
    distinct real roots (``OVERDAMPED``'s, Eqs. 20-21: k < 0 always has them),
    and no damping and no spring (``UNDAMPED``'s, x0 + v0 t).

    Raises
    ------
    IndeterminateCaseError
        If the sign of the discriminant is not decided.
    """
    c, k = model.damping, model.stiffness
    if c.is_zero and k.is_zero:
        return DampingCase.UNDAMPED
    disc = c**2 - 4 * model.mass * k
    d_sign = _sign(disc)
    if d_sign is None:
        raise IndeterminateCaseError(disc, _case_conditions(model))
    return {1: DampingCase.OVERDAMPED, 0: DampingCase.CRITICALLY_DAMPED,
            -1: DampingCase.UNDERDAMPED}[d_sign]


def _damping_case(model, values=None) -> DampingCase:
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
    UnstableModelError
        For an unstable model (c < 0 or k < 0), which has no damping case; its
        :func:`stability` says so, and its free response is still derived.
    ModelError
        If ``values`` names a symbol the model does not hold (a value that
        would silently change nothing, e.g. for a symbol with other assumptions).
    """
    model = _with_values(model, values)
    c = model.damping
    disc = c**2 - 4 * model.mass * model.stiffness
    _require_not_unstable(model)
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
    raise IndeterminateCaseError(disc, _case_conditions(model))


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
            return _damping_case(model)
        except IndeterminateCaseError:
            return None
    case = as_case(case)
    try:
        actual = _damping_case(model)
    except IndeterminateCaseError:
        if _case_conditions(model)[case] is sp.false:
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
    # decided once per (m, c, k, case): a derivation asks about one model a dozen times
    key = (model.mass, model.damping, model.stiffness, None if case is None else as_case(case))
    if key not in _DECIDED:
        if len(_DECIDED) >= 512:
            _DECIDED.clear()
        _DECIDED[key] = tuple(_cases_to_build(model, case))
    return list(_DECIDED[key])


#: The answers of :func:`cases_to_build`, by the model's m, c, k and the case asked for.
_DECIDED: dict = {}


def _cases_to_build(model, case):
    if _is_unstable(model):
        form = root_case(model)
        if case is not None and as_case(case) is not form:
            raise UnstableModelError(
                f"case={as_case(case).value!r} was asked for, but the model is unstable "
                "(see SDOF.stability()): it has no damping case, and its free response has "
                f"the form of the {form.value} one")
        return [(form, sp.true)]
    decided = resolve_case(model, case)
    if decided is not None:
        return [(decided, sp.true)]
    return [(c, cond) for c, cond in _case_conditions(model).items() if cond is not sp.false]


def _is_unstable(model) -> bool:
    """Unstable, and not the free mass (c = k = 0, whose x0 + v0 t is the "undamped" case)."""
    if model.damping.is_zero and model.stiffness.is_zero:
        return False
    try:
        return _stability(model) is Stability.UNSTABLE
    except IndeterminateStabilityError:
        return False
