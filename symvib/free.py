"""The free response x(t) with x(0) = x0, x'(0) = v0, in every damping case.

Two independent routes: the characteristic equation (Eqs. 17-28), which is
the default, and ``sympy.dsolve``. Each result is substituted back into its
equation and initial conditions before it is returned.

A response of one damping case is the textbook's own formula. The all-case
``Piecewise`` (the case undecided) is arranged to be evaluated: its
underdamped and overdamped branches are x0 damped_cos(σ, ωn, t) +
(v0 + σ x0) damped_sinc(σ, ωn, t) (:mod:`symvib.numeric`), one formula that is
Eq. 25 below critical damping and Eq. 27 above it, finite and accurate at
every ζ, so that any evaluator of the ``Piecewise`` (``numpy.select``
computes every branch everywhere) is exact to rounding and raises no warning.
"""

from __future__ import annotations

import functools

import sympy as sp

from ._validate import initial_conditions
from ._verify import is_identically_zero, require_solution
from .damping import DampingCase, cases_to_build
from .errors import SymvibTypeError, VerificationError
from .special import damped_cos, damped_sinc
from .symbols import t

__all__ = []

_METHODS = ("characteristic", "dsolve")
_FORMS = ("standard", "amplitude_phase")


def case_model(model, case: DampingCase):
    """Return the model with its damping set to what ``case`` requires (0 or c_c).

    Used to verify a case-specific response of a symbolic model: the critically
    damped formula satisfies the ODE with ``c = 2 sqrt(k m)``, not with a free ``c``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF, DampingCase
    >>> m, c, k = sp.symbols("m c k", positive=True)
    >>> case_model(SDOF(m, c, k), DampingCase.CRITICALLY_DAMPED).damping
    2*sqrt(k)*sqrt(m)
    """
    if case is DampingCase.UNDAMPED:
        return model.replace(damping=0)
    if case is DampingCase.CRITICALLY_DAMPED:          # c = -c_c: the unstable double root
        sign = -1 if model.damping.is_negative else 1
        return model.replace(damping=sign * model.critical_damping)
    return model


def _characteristic(model, x0, v0, case: DampingCase, form: str) -> sp.Expr:
    """The response built from the roots of m s**2 + c s + k = 0 (Eqs. 19-28).

    The discriminant's common factors are taken out of its root, so that a
    model written with ζ and ωn reads 2 ωn sqrt(ζ² - 1), as in Eq. 27.
    """
    m, c, k = model.mass, model.damping, model.stiffness
    sigma = c / (2 * m)                                   # ζ ωn
    if case is DampingCase.UNDAMPED:
        wn = model.natural_frequency
        if wn.is_zero:
            return x0 + v0 * t
        if form == "amplitude_phase" and (x0, v0) != (0, 0):           # atan2(0, 0) is nan
            amplitude = sp.sqrt(x0**2 + (v0 / wn) ** 2)
            return amplitude * sp.sin(wn * t + sp.atan2(x0 * wn, v0))
        return v0 / wn * sp.sin(wn * t) + x0 * sp.cos(wn * t)            # Eq. 10
    if case is DampingCase.UNDERDAMPED:
        root = sp.sqrt(sp.factor_terms(4 * k * m - c**2))                 # 2 m ωd
        wd = root / (2 * m)                                               # Eq. 25
        b = (2 * m * v0 + c * x0) / root                                  # (v0 + ζωn x0)/ωd
        if form == "amplitude_phase" and (x0, v0) != (0, 0):             # Eq. 26
            amplitude = sp.sqrt(x0**2 + b**2)
            return amplitude * sp.exp(-sigma * t) * sp.sin(wd * t + sp.atan2(x0, b))
        return sp.exp(-sigma * t) * (x0 * sp.cos(wd * t) + b * sp.sin(wd * t))
    if case is DampingCase.CRITICALLY_DAMPED:
        if model.damping.is_negative:                     # a double root σ = -c/(2m) > 0
            return (x0 + (v0 + sigma * x0) * t) * sp.exp(-sigma * t)
        wn = model.natural_frequency
        return (x0 + (v0 + wn * x0) * t) * sp.exp(-wn * t)               # Eq. 28
    root = sp.sqrt(sp.factor_terms(c**2 - 4 * k * m))                     # 2 m sqrt(ζ²-1) ωn
    s1, s2 = (-c + root) / (2 * m), (-c - root) / (2 * m)                 # Eqs. 19, 24
    a = (2 * m * v0 + (c + root) * x0) / (2 * root)                       # (v0 - s2 x0)/(s1 - s2)
    b = -(2 * m * v0 + (c - root) * x0) / (2 * root)                      # (s1 x0 - v0)/(s1 - s2)
    return a * sp.exp(s1 * t) + b * sp.exp(s2 * t)                        # Eqs. 20, 27


def _dsolve(model, x0, v0, case: DampingCase) -> sp.Expr:
    """The response through ``sympy.dsolve``.

    Solved in the case's own positive parameters (decay rate σ, frequency ω)
    and initial values, so that dsolve sees the root structure of the case,
    then mapped back to the model's m, c, k and x0, v0, symbols or numbers.
    (Given the numbers themselves, dsolve ran over 15 s on exact coefficients
    such as c = 10**-400 or 5.678e300; in σ and ω it takes about a second
    whatever their size.) The solution in σ, ω is the same for every model of
    the case, so dsolve runs once per case in a process (:func:`_solved_case`).
    """
    m, c, k = model.mass, model.damping, model.stiffness
    if case is DampingCase.UNDAMPED and model.natural_frequency.is_zero:
        x = model.coordinate
        return sp.dsolve(x.diff(t, 2), x, ics={x.subs(t, 0): x0, x.diff(t).subs(t, 0): v0}).rhs
    if case is DampingCase.UNDAMPED:
        values = {"omega": model.natural_frequency}
    elif case is DampingCase.UNDERDAMPED:
        values = {"sigma": c / (2 * m), "omega": sp.sqrt(sp.factor_terms(4 * k * m - c**2)) / (2 * m)}
    elif case is DampingCase.CRITICALLY_DAMPED:
        values = {"omega": model.natural_frequency}
    else:
        values = {"sigma": c / (2 * m), "omega": sp.sqrt(sp.factor_terms(c**2 - 4 * k * m)) / (2 * m)}
    sign = -1 if case is DampingCase.CRITICALLY_DAMPED and c.is_negative else 1
    solution, names = _solved_case(case, sign)                  # c = -c_c: the double root is +ωn
    values.update(x0=x0, v0=v0)
    return solution.xreplace({names[n]: v for n, v in values.items()})


@functools.cache
def _solved_case(case: DampingCase, sign: int) -> tuple[sp.Expr, dict]:
    """dsolve's solution of the case's equation in positive σ, ω and real x0, v0 (Dummies)."""
    x = sp.Function("x")(t)
    names = {"sigma": sp.Dummy("sigma", positive=True), "omega": sp.Dummy("omega", positive=True),
             "x0": sp.Dummy("x0", real=True), "v0": sp.Dummy("v0", real=True)}
    sig, w = names["sigma"], names["omega"]
    lhs = {DampingCase.UNDAMPED: x.diff(t, 2) + w**2 * x,
           DampingCase.UNDERDAMPED: x.diff(t, 2) + 2 * sig * x.diff(t) + (sig**2 + w**2) * x,
           DampingCase.CRITICALLY_DAMPED: x.diff(t, 2) + sign * 2 * w * x.diff(t) + w**2 * x,
           DampingCase.OVERDAMPED: x.diff(t, 2) + 2 * sig * x.diff(t) + (sig**2 - w**2) * x}[case]
    ics = {x.subs(t, 0): names["x0"], x.diff(t).subs(t, 0): names["v0"]}
    return sp.dsolve(lhs, x, ics=ics).rhs, names


def _verify(model, expr: sp.Expr, x0, v0, case: DampingCase, route: str) -> None:
    exact = case_model(model, case)
    require_solution(expr, (exact.stiffness, exact.damping, exact.mass), x0=x0, v0=v0,
                     what=f"{case.value} free response ({route})")


def _stable(model, x0, v0, case: DampingCase) -> sp.Expr:
    """The case's response as an expression finite and accurate at every ζ >= 0.

    Underdamped and overdamped: x0 damped_cos(σ, ωn, t) + (v0 + σ x0)
    damped_sinc(σ, ωn, t), σ = c/(2m) (Eqs. 25, 27 in one entire formula).
    Critically damped: Eq. 28. Undamped: Eq. 10, or with a stiffness that may
    be zero x0 cos ωn t + v0 t sinc(ωn t) (no division by ωn).
    """
    wn = model.natural_frequency
    if model.damping.is_negative or model.stiffness.is_negative:     # unstable: it grows, and
        return _characteristic(model, x0, v0, case, "standard")     # the textbook form is exact
    if case is DampingCase.UNDAMPED and not (wn.is_positive or wn.is_zero):
        return x0 * sp.cos(wn * t) + v0 * t * sp.sinc(wn * t)
    if case in (DampingCase.UNDAMPED, DampingCase.CRITICALLY_DAMPED):
        return _characteristic(model, x0, v0, case, "standard")
    sigma = sp.factor_terms(model.damping / (2 * model.mass))
    return x0 * damped_cos(sigma, wn, t) + (v0 + sigma * x0) * damped_sinc(sigma, wn, t)


def _one_case(model, x0, v0, case, method, form, stable: bool = False) -> sp.Expr:
    if stable:
        expr = _stable(model, x0, v0, case)
    elif method == "dsolve":
        expr = _dsolve(model, x0, v0, case)
    else:
        expr = _characteristic(model, x0, v0, case, form)
    _verify(model, expr, x0, v0, case, method)
    return expr


def _built(model, x0, v0, case, method, form, *, stable_one: bool, stable_all: bool):
    """The response in the case given or decided, else the ``Piecewise`` over the cases allowed.

    The cases come from :func:`symvib.damping.cases_to_build`. ``stable_one``,
    ``stable_all``: build the one case, or the branches of the ``Piecewise``,
    with the stable formula rather than the textbook one.
    """
    cases = cases_to_build(model, case)
    if cases[0][1] is sp.true:
        return _one_case(model, x0, v0, cases[0][0], method, form, stable_one)
    return sp.Piecewise(*[(_one_case(model, x0, v0, c, method, form, stable_all), cond)
                          for c, cond in cases])


def _free_response(model, x0=None, v0=None, *, case=None, method: str = "characteristic",
                  form: str = "standard") -> sp.Equality:
    """Return the free response ``Eq(x(t), ...)`` with x(0) = x0, x'(0) = v0.

    Parameters
    ----------
    model : SDOF
    x0, v0 : expression, optional
        Initial displacement and velocity, real constants; symbols ``x_0``,
        ``v_0`` if omitted.
    case : DampingCase or str, optional
        The damping case; decided from the model if omitted. When the model
        does not decide it, the result is a ``Piecewise`` over the cases its
        assumptions allow, whose underdamped and overdamped branches are the
        stable x0 damped_cos + (v0 + σ x0) damped_sinc (see Notes).
    method : {"characteristic", "dsolve"}
        Build the response from the characteristic roots, or by ``sympy.dsolve``.
    form : {"standard", "amplitude_phase"}
        For the oscillating cases, ``A cos + B sin`` or ``X sin(ω t + φ)``
        (Eq. 26); the critically damped and overdamped responses have no such
        form and keep the standard one. Only the characteristic route builds
        the amplitude-phase form.

    Returns
    -------
    Equality
        ``Eq(x(t), response)``, verified by substitution into the equation of
        motion of its case and into both initial conditions.

    Raises
    ------
    SymvibTypeError
        For an unknown ``method``, ``form`` or ``case``, ``form="amplitude_phase"``
        with ``method="dsolve"``, or initial conditions that are not
        expressions (strings, ...).
    ModelError
        If ``case`` contradicts the damping the model has (or its assumptions
        allow), or ``x0``, ``v0`` depend on time or are not real.
    VerificationError
        If the result does not satisfy its equation or initial conditions.

    Notes
    -----
    Undamped: x = (v0/ωn) sin ωn t + x0 cos ωn t (Eq. 10), and x0 + v0 t when
    k = 0. Underdamped: x = e^{-ζωn t} (x0 cos ωd t + (v0 + ζωn x0)/ωd sin ωd t),
    or X e^{-ζωn t} sin(ωd t + φ) (Eqs. 25-26). Critically damped:
    x = (x0 + (v0 + ωn x0) t) e^{-ωn t} (Eq. 28). Overdamped:
    x = A e^{s1 t} + B e^{s2 t} with s1,2 = (-ζ ± sqrt(ζ² - 1)) ωn (Eqs. 24, 27).

    The all-case ``Piecewise`` (characteristic route, standard form) is
    written to be evaluated: x0 damped_cos(σ, ωn, t) + (v0 + σ x0)
    damped_sinc(σ, ωn, t) with σ = c/(2m) in its underdamped and overdamped
    branches, which ``.rewrite(cos)`` and ``.rewrite(exp)`` turn into the
    formulas above; its other branches are Eqs. 10 and 28. Every branch is
    finite at every ζ, so ``lambdify`` of it is accurate for every ζ and
    raises no warning. The dsolve route and the amplitude-phase form give the
    textbook branches (the amplitude-phase form is singular at ζ = 1).

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> m, k = sp.symbols("m k", positive=True)
    >>> _free_response(SDOF(m, 0, k), 1, 0)
    Eq(x(t), cos(sqrt(k)*t/sqrt(m)))
    >>> _free_response(SDOF(1, 2, 1), 1, 0)
    Eq(x(t), (t + 1)*exp(-t))
    >>> _free_response(SDOF(1, 0, 4), 1, 2, form="amplitude_phase")
    Eq(x(t), sqrt(2)*sin(2*t + pi/4))
    """
    if method not in _METHODS:
        raise SymvibTypeError(f"method must be one of {_METHODS}, got {method!r}")
    if form not in _FORMS:
        raise SymvibTypeError(f"form must be one of {_FORMS}, got {form!r}")
    if method == "dsolve" and form != "standard":
        raise SymvibTypeError(
            f"form={form!r} is built by method='characteristic'; method='dsolve' gives "
            "the form sympy.dsolve returns (form='standard')"
        )
    x0, v0 = initial_conditions(x0, v0)
    stable = method == "characteristic" and form == "standard"
    return sp.Eq(model.coordinate,       # not evaluated: deciding x(t) = ... costs 50 ms
                 _built(model, x0, v0, case, method, form, stable_one=False, stable_all=stable),
                 evaluate=False)


def stable_free_response(model, x0=None, v0=None, *, case=None) -> sp.Expr:
    """Return the free response arranged to be evaluated at every ζ, decided or not.

    Like :func:`free_response`, but a case given, or decided by the symbols'
    assumptions (say ζ = 1 + p, p > 0), also gets the stable formula, not the
    textbook one; an undecided case gives the all-case ``Piecewise``. Used by
    :meth:`SDOF.evaluator` and the total response. Verified by substitution
    like every response.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> p, w = sp.symbols("p omega_n", positive=True)
    >>> stable_free_response(SDOF(1, 2 * (1 + p) * w, w**2), 1, 0)
    omega_n*(p + 1)*damped_sinc(omega_n*(p + 1), omega_n, t) + damped_cos(omega_n*(p + 1), omega_n, t)
    """
    x0, v0 = initial_conditions(x0, v0)
    return _built(model, x0, v0, case, "characteristic", "standard",
                  stable_one=True, stable_all=True)


def compare_routes(model, x0=None, v0=None, *, case=None) -> bool:
    """Check that the characteristic and dsolve routes give the same response.

    Parameters
    ----------
    model : SDOF
    x0, v0 : expression, optional
        Initial conditions, as for :func:`free_response`.
    case : DampingCase or str, optional
        The case to compare; all the cases the model allows if it decides none.

    Returns
    -------
    bool
        True.

    Raises
    ------
    VerificationError
        Naming the case whose two responses differ.
    ModelError
        If ``case`` contradicts the model.

    Examples
    --------
    >>> from symvib import SDOF
    >>> compare_routes(SDOF(1, 3, 1), 1, 0)
    True
    """
    for c, _ in cases_to_build(model, case):
        a = _free_response(model, x0, v0, case=c).rhs
        b = _free_response(model, x0, v0, case=c, method="dsolve").rhs
        if not is_identically_zero(a - b):
            raise VerificationError(
                f"{c.value}: the characteristic route gives {a}, dsolve gives {b}"
            )
    return True
