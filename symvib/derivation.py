"""A derivation as numbered, verified steps, from the free body to the response.

Each step holds a title, the SymPy relation, a one-line justification and the
seed equation it corresponds to. :func:`derive` builds the steps the seed note
takes; renderings live in :mod:`symvib.latex`.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

import sympy as sp

from ._validate import initial_conditions as initial_values
from ._verify import is_identically_zero, require_zero
from .body import FreeBody
from .curves import unbalance_ratio
from .damping import DampingCase, Stability, cases_to_build
from .errors import IndeterminateStabilityError, SymvibTypeError, VerificationError
from .forces import is_torsional
from .latex import (
    derivation_document,
    derivation_latex,
    derivation_markdown,
    display,
    relation_latex,
)
from .sdof import SDOF
from .symbols import is_angular, omega_n, s, t, zeta
from .symbols import r as r_symbol
from .symbols import zeta as zeta_symbol

__all__ = ["Step", "Derivation", "derive"]

c_c = sp.Symbol("c_c", positive=True)
f_n = sp.Symbol("f_n", positive=True)
tau_n = sp.Symbol("tau_n", positive=True)


@dataclass(frozen=True)
class Step:
    """One step of a derivation."""

    title: str
    relation: sp.Basic
    justification: str
    equation: str | None = None   # the seed's equation number(s), e.g. "Eq. 18"

    def _repr_latex_(self) -> str:
        return f"$\\displaystyle {relation_latex(self.relation)}$"


@dataclass(frozen=True)
class Derivation:
    """An immutable, numbered sequence of steps."""

    title: str
    steps: tuple[Step, ...]
    model: object = field(default=None, compare=False, repr=False)   # the FreeBody or SDOF

    def __iter__(self):
        return iter(self.steps)

    def __len__(self) -> int:
        return len(self.steps)

    def __getitem__(self, index: int) -> Step:
        return self.steps[index]

    def to_text(self) -> str:
        """Readable terminal text, with SymPy's pretty printer."""
        lines = [self.title, "=" * len(self.title), ""]
        for number, step in enumerate(self.steps, 1):
            cite = f"  [{step.equation}]" if step.equation else ""
            lines.append(f"{number}. {step.title}{cite}")
            lines.append(f"   {step.justification}")
            pretty = sp.pretty(display(step.relation), use_unicode=True, wrap_line=False)
            lines.extend("     " + line for line in pretty.splitlines())
            lines.append("")
        return "\n".join(lines)

    def to_latex(self) -> str:
        """An ``align`` environment, one numbered, labelled line per step."""
        return derivation_latex(self)

    def to_markdown(self) -> str:
        """Markdown with one ``$$`` block per step."""
        return derivation_markdown(self)

    def to_document(self, *, title: str | None = None) -> str:
        """A complete LaTeX article (forces, steps, results) that compiles with pdflatex."""
        return derivation_document(self, title=title)

    def to_json(self) -> str:
        """JSON: each step's relation as LaTeX and as ``srepr``, so it can be reloaded."""
        return json.dumps({
            "title": self.title,
            "steps": [
                {"number": i, "title": st.title, "justification": st.justification,
                 "equation": st.equation, "latex": relation_latex(st.relation),
                 "srepr": sp.srepr(st.relation)}
                for i, st in enumerate(self.steps, 1)
            ],
        }, indent=2, ensure_ascii=False)

    def _repr_latex_(self) -> str:
        # no \label: a notebook page is one MathJax document, where a label shown
        # twice (two derivations, or one re-rendered) is "multiply defined"
        body = re.sub(r" ?\\label\{[^}]*\}", "", self.to_latex().replace("align", "aligned"))
        return "$\\displaystyle " + body + "$"

    def _repr_markdown_(self) -> str:
        return self.to_markdown()

    def __str__(self) -> str:
        return self.to_text()


_ZETA_TEXT = {
    DampingCase.UNDAMPED: "\u03b6 = 0",
    DampingCase.UNDERDAMPED: "0 < \u03b6 < 1",
    DampingCase.CRITICALLY_DAMPED: "\u03b6 = 1",
    DampingCase.OVERDAMPED: "\u03b6 > 1",
}


def _rotational(body: FreeBody) -> bool:
    """A body that turns: on an angle, or held by torsional elements."""
    return is_angular(body.x) or any(is_torsional(f) for f in body.forces)


def _forces_steps(body: FreeBody) -> list[Step]:
    labels = ", ".join(f.label for f in body.forces)
    name = display(body.x)
    if _rotational(body):
        total = sp.Symbol("M_net")
        first = Step("Moments on the free body", sp.Eq(total, body.net_force(), evaluate=False),
                     f"the sum of the moments about the axis ({labels}), each positive along "
                     f"{sp.pretty(name, use_unicode=True)}", None)
        law = ("Newton's second law for rotation",
               "the mass moment of inertia times the angular acceleration equals the sum of "
               "the moments")
    else:
        total = sp.Symbol("F_net")
        first = Step("Forces on the free body", sp.Eq(total, body.net_force(), evaluate=False),
                     f"the sum of the forces on the body ({labels}), each positive along "
                     f"{sp.pretty(name, use_unicode=True)}", "Fig. 2-3")
        law = ("Newton's second law", "mass times acceleration equals the sum of the forces")
    steps = [first]
    eom = body.equation_of_motion()
    steps.append(Step(law[0], eom, law[1], "Eq. 6" if not body.attached else "Eq. 37"))
    if body.has_constant_loads():
        equilibrium = body.static_equilibrium()
        (unknown, value), = equilibrium.items()
        steps.append(Step("Static equilibrium", sp.Eq(unknown, value, evaluate=False),
                          "at rest the constant loads balance (k Δ = w)", "Eq. 5"))
        shifted = body.about_equilibrium().equation_of_motion()
        # the shifted law is Newton's with the balance put in (x -> x + x_e, or Δ -> its value)
        shift = {body.x: body.x + value} if unknown == body.x else {unknown: value}
        _require_same(shifted, eom.subs(shift).doit(), "Measured from static equilibrium")
        steps.append(Step("Measured from static equilibrium", shifted,
                          "the weight and the static spring force cancel", "Eq. 6"))
    return steps


def _difference(relation: sp.Equality) -> sp.Expr:
    return relation.lhs - relation.rhs


def _require_same(relation: sp.Equality, previous: sp.Equality, title: str, *,
                  factor=1) -> None:
    """Verify that ``relation`` is ``previous`` divided by ``factor`` before recording it."""
    residual = sp.expand(_difference(relation) - _difference(previous) / factor)
    for f in residual.atoms(sp.core.function.AppliedUndef):   # x(t), x', x'' as plain symbols
        residual = residual.xreplace({f.diff(t, 2): sp.Dummy(), f.diff(t): sp.Dummy()})
        residual = residual.xreplace({f: sp.Dummy()})
    require_zero(residual, what=f"derivation step {title!r}")


def _model_steps(model: SDOF, x0, v0) -> list[Step]:
    x = model.coordinate
    eom, standard = model.equation_of_motion(), model.standard_form()
    _require_same(standard, eom, "Standard form", factor=model.mass)
    trial = sp.exp(s * t)
    characteristic = model.characteristic_equation()
    _require_same(characteristic, sp.Eq(model.homogeneous_lhs().subs(x, trial).doit() / trial, 0),
                  "Characteristic equation")
    s1, s2 = model.characteristic_roots()
    for root in (s1, s2):
        require_zero(_difference(characteristic).subs(s, root),
                     what="derivation step 'Characteristic roots'")
    steps = [
        Step("Equation of motion", eom,
             "linear, constant coefficients: m x'' + c x' + k x = F(t)", "Eq. 15"),
        Step("Standard form", standard,
             "divide by m; 2 ζ ωn = c/m and ωn² = k/m", "Eq. 8"),
        Step("Natural frequency", sp.Eq(omega_n, model.natural_frequency, evaluate=False),
             "ωn² = k/m", "Eq. 7"),
    ]
    unstable = _is_unstable(model)
    if unstable:                       # ωn, ζ describe a stable model: the roots tell instead
        steps = steps[:2]
    if not model.stiffness.is_zero and not unstable:
        steps += [
            Step("Natural period", sp.Eq(tau_n, model.period, evaluate=False),
                 "τn = 2π/ωn", "Eq. 11"),
            Step("Natural frequency in hertz", sp.Eq(f_n, model.natural_frequency_hz,
                                                     evaluate=False), "fn = ωn/(2π)", "Eq. 12"),
            Step("Critical damping", sp.Eq(c_c, model.critical_damping, evaluate=False),
                 "the damping at which the radical of Eq. 19 vanishes", "Eq. 22"),
            Step("Damping ratio", sp.Eq(zeta, model.damping_ratio, evaluate=False),
                 "ζ = c/c_c", "Eq. 23"),
        ]
    steps += [
        Step("Characteristic equation", characteristic,
             "substitute the trial solution x = e^{st} into the homogeneous equation", "Eq. 18"),
        Step("Characteristic roots",
             sp.Tuple(sp.Eq(sp.Symbol("s_1"), s1, evaluate=False),
                      sp.Eq(sp.Symbol("s_2"), s2, evaluate=False)),
             "quadratic formula", "Eq. 19"),
    ]
    cases = [case for case, _ in cases_to_build(model)]
    equations = {DampingCase.UNDAMPED: "Eq. 10", DampingCase.UNDERDAMPED: "Eq. 26",
                 DampingCase.CRITICALLY_DAMPED: "Eq. 28", DampingCase.OVERDAMPED: "Eq. 27"}
    if unstable:
        growing = sp.factor_terms(sp.re(s1)) if sp.im(s1) != 0 else s1
        steps.append(Step("Stability", sp.Gt(sp.Symbol("s_1") if sp.im(s1) == 0
                                              else sp.re(sp.Symbol("s_1")), 0, evaluate=False),
                          f"the model is unstable: the root s_1 has the positive real part "
                          f"{growing} (a negative stiffness or damping), so the free vibration "
                          "grows instead of dying out; it has no damping case", None))
        response = model.free_response(x0, v0)
        check = model.free_response(x0, v0, method="dsolve")
        if not is_identically_zero(response.rhs - check.rhs):
            raise VerificationError("unstable model: the characteristic and dsolve routes differ")
        steps.append(Step("Free response, growing", response,
                          f"x(0) = {x0}, x'(0) = {v0}; the roots' form of "
                          f"{equations[cases[0]]}, checked in the ODE and against dsolve",
                          equations[cases[0]]))
        return steps
    if len(cases) > 1:
        steps.append(Step("Damping cases", sp.Eq(zeta, model.damping_ratio, evaluate=False),
                          "; ".join(f"{case.value} if {_ZETA_TEXT[case]}" for case in cases),
                          "Eqs. 25-28"))
    else:
        steps.append(Step("Damping case", sp.Eq(zeta, model.damping_ratio, evaluate=False),
                          f"the model is {cases[0].value}", "Eqs. 25-28"))
    for case in cases:
        response = model.free_response(x0, v0, case=case)
        check = model.free_response(x0, v0, case=case, method="dsolve")
        if not is_identically_zero(response.rhs - check.rhs):
            raise VerificationError(f"{case.value}: the characteristic and dsolve routes differ")
        condition = "" if len(cases) == 1 else f" ({_ZETA_TEXT[case]})"
        steps.append(Step(f"Free response, {case.value}{condition}", response,
                          f"x(0) = {x0}, x'(0) = {v0}; checked in the ODE and against dsolve",
                          equations[case]))
    if model.forcing != 0:
        steps += [Step(*row) for row in _forced_steps(model)]
        for case in cases:
            total = model.response(x0, v0, case=case)
            condition = "" if len(cases) == 1 else f" ({_ZETA_TEXT[case]})"
            steps.append(Step(f"Total response, {case.value}{condition}", total,
                              "transient plus steady state, meeting the initial conditions",
                              "Eqs. 29-30"))
    return steps


def _forced_steps(model) -> list[tuple[str, sp.Basic, str, str]]:
    """The steps of the steady-state derivation, as ``(title, relation, justification, equation)``.

    Rows in the field order of :class:`symvib.derivation.Step`, so that
    ``Step(*row)`` builds each; empty for an unforced model. Nondimensional
    rows are added when the model has a spring and a single harmonic.

    Examples
    --------
    >>> from symvib import models
    >>> [row[0] for row in _forced_steps(models.forced().sdof())]  # doctest: +NORMALIZE_WHITESPACE
    ['Steady-state amplitude', 'Phase lag', 'Steady-state response',
     'Magnification factor', 'Phase lag, nondimensional']
    """
    if model.forcing == 0:
        return []
    state = model.steady_state()
    X, phi = sp.Symbol("X"), sp.Symbol("phi")
    x_p = sp.Symbol(f"{model.coordinate.func.__name__}_p")
    single = len(state.components) == 1
    form = model.nondimensional_steady_state() if single and not model.stiffness.is_zero else None
    unbalance = form is not None and form.static_deflection.has(r_symbol) and not sp.simplify(
        form.static_deflection / r_symbol**2).has(r_symbol)      # F0 = m e ω² (Eq. 37)
    cite = ("Eq. 38", "Eq. 39", "Eq. 40", "Eq. 41") if unbalance else (
        "Eq. 31", "Eq. 32", "Eq. 35", "Eq. 36")
    rows = []
    if single:
        rows += [
            ("Steady-state amplitude", sp.Eq(X, state.amplitude, evaluate=False),
             "substitute x_p = X sin(ωt − φ) and match the sin and cos terms", cite[0]),
            ("Phase lag", sp.Eq(phi, state.phase, evaluate=False),
             "tan φ = cω/(k − mω²), taken in [0, π]", cite[1]),
        ]
    rows.append(("Steady-state response", sp.Eq(x_p, state.expression, evaluate=False),
                 "checked in the equation of motion", "Eq. 30"))
    if form is not None:
        scale = form.static_deflection / r_symbol**2 if unbalance else form.static_deflection
        curve = unbalance_ratio(r_symbol, zeta_symbol) if unbalance else form.magnification
        rows += [
            ("Unbalance ratio" if unbalance else "Magnification factor",
             sp.Eq(X / scale, curve, evaluate=False),
             f"r = ω/ωn = {sp.sstr(form.values[r_symbol])}, ζ = c/c_c", cite[2]),
            ("Phase lag, nondimensional", sp.Eq(phi, form.phase, evaluate=False),
             "cω/k = 2ζr", cite[3]),
        ]
    return rows


def _is_unstable(model) -> bool:
    try:
        return model.stability() is Stability.UNSTABLE and not (
            model.damping.is_zero and model.stiffness.is_zero)
    except IndeterminateStabilityError:
        return False


def derive(model, **initial_conditions) -> Derivation:
    """Derive, step by step, what the seed note derives by hand for ``model``.

    Parameters
    ----------
    model : FreeBody or SDOF
    x0, v0 : expression, optional
        Initial displacement and velocity (symbols x_0, v_0 if omitted).

    Returns
    -------
    Derivation
    """
    unknown = set(initial_conditions) - {"x0", "v0"}
    if unknown:
        raise SymvibTypeError(f"derive takes the initial conditions x0 and v0, got {sorted(unknown)}")
    x0, v0 = initial_values(initial_conditions.get("x0"), initial_conditions.get("v0"))
    if isinstance(model, FreeBody):
        steps = _forces_steps(model)
        sdof = model.sdof()
        title = "Derivation for the free body"
    elif isinstance(model, SDOF):
        steps, sdof, title = [], model, "Derivation for the model"
    else:
        raise SymvibTypeError(f"derive needs a FreeBody or an SDOF, got {type(model).__name__}")
    steps += _model_steps(sdof, x0, v0)
    return Derivation(title, tuple(steps), model)
