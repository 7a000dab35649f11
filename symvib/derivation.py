"""A derivation as numbered, verified steps, from the free body to the response.

Each step holds a title, the SymPy relation, a justification (a sentence
written from the model: its symbols, its coordinate, force or moment) and the
equation of the lecture note it corresponds to ("Eq. 26", numbered as in
docs/theory.md). :func:`derive` builds the steps the lecture note takes;
renderings live in :mod:`symvib.latex`.
"""

from __future__ import annotations

import json
import re
import shutil
import textwrap
from dataclasses import dataclass, field

import sympy as sp

from ._budget import limited
from ._validate import initial_conditions as initial_values
from ._verify import is_identically_zero, require_zero
from .body import FreeBody
from .curves import unbalance_ratio
from .damping import DampingCase, Stability, cases_to_build
from .errors import (IndeterminateStabilityError, ResonanceError, SymvibTypeError,
                     VerificationError)
from .forces import Friction, is_torsional
from .friction import CoulombDamped
from .identification import damping_ratio_from_decrement, quality_factor
from .mdof_derivation import is_several, mdof_rows
from .latex import (
    Prose,
    derivation_document,
    derivation_latex,
    derivation_markdown,
    relation_latex,
    relation_text,
    text_latex,
)
from .loads import is_switched
from .parsing import guarded, require_bounded, require_terms
from .routes import (coulomb_rows, equivalent_rows, hysteretic_rows, linearization_rows,
                     load_rows)
from .sdof import SDOF
from .units import Approximation
from .symbols import is_angular, omega, omega_d, omega_n, s, t, zeta
from .symbols import r as r_symbol
from .symbols import zeta as zeta_symbol

__all__ = ["Step", "Derivation", "derive"]

c_c = sp.Symbol("c_c", positive=True)
f_n = sp.Symbol("f_n", positive=True)
tau_n = sp.Symbol("tau_n", positive=True)
delta = sp.Symbol("delta", positive=True)
Q = sp.Symbol("Q", positive=True)


@dataclass(frozen=True)
class Step:
    """One step of a derivation."""

    title: str
    relation: sp.Basic
    justification: str
    equation: str | None = None   # the lecture note's equation number(s), e.g. "Eq. 18"
    justification_latex: str | None = field(default=None, compare=False)
    #: The result as a decimal with its unit (:class:`symvib.units.Approximation`), for a
    #: numeric model read from a file with units (:meth:`symvib.ModelFile.derive`).
    approximation: Approximation | None = field(default=None, compare=False)

    @classmethod
    def said(cls, title: str, relation: sp.Basic, prose: Prose,
             equation: str | None = None) -> "Step":
        """Return the step whose justification is ``prose``, in text and in LaTeX."""
        return cls(title, relation, prose.text, equation, prose.latex)

    @property
    def justification_tex(self) -> str:
        """The justification as LaTeX text, its mathematics in math mode."""
        if self.justification_latex is not None:
            return self.justification_latex
        return text_latex(self.justification)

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

    def to_text(self, *, width: int | None = None) -> str:
        """Readable terminal text, wrapped to ``width`` columns (default: the terminal's)."""
        width = max(width or shutil.get_terminal_size((80, 24)).columns, 40)
        lines = [self.title, "=" * len(self.title), ""]
        for number, step in enumerate(self.steps, 1):
            cite = f"  ({step.equation})" if step.equation else ""
            lines += textwrap.wrap(f"{number}. {step.title}{cite}", width,
                                   subsequent_indent="   ")
            lines += textwrap.wrap(step.justification, width, initial_indent="   ",
                                   subsequent_indent="   ")
            pretty = relation_text(step.relation, width=width - 5)
            lines.extend("     " + line for line in pretty.splitlines())
            if step.approximation is not None:
                shown = step.approximation.text(width=width - 5)
                lines.extend("     " + line for line in shown.splitlines())
            lines.append("")
        return "\n".join(lines)

    def to_latex(self) -> str:
        """An ``align`` environment, one numbered, labelled line per step."""
        return derivation_latex(self)

    def to_markdown(self, *, heading: str | None = None,
                    parameters: list[str] | None = None) -> str:
        """Markdown with one ``$$`` block per step, under ``heading`` and ``parameters``."""
        return derivation_markdown(self, heading=heading, parameters=parameters)

    def to_document(self, *, title: str | None = None,
                    parameters: list[str] | None = None) -> str:
        """A complete LaTeX article (parameters, forces, steps) that compiles with pdflatex.

        ``parameters`` are lines of LaTeX text, one per parameter
        (:func:`symvib.latex.parameter_latex`).
        """
        return derivation_document(self, title=title, parameters=parameters)

    def to_json(self) -> str:
        """JSON: each step's relation as LaTeX and as ``srepr``, so it can be reloaded."""
        return json.dumps({
            "title": self.title,
            "steps": [
                {"number": i, "title": st.title, "justification": st.justification,
                 "justification_latex": st.justification_tex, "equation": st.equation, "latex": relation_latex(st.relation),
                 "srepr": sp.srepr(st.relation),
                 **({} if st.approximation is None else {
                     "decimal": sp.sstr(st.approximation.value),
                     "unit": st.approximation.unit or None,
                     "decimal_latex": st.approximation.latex()})}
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


_ZETA = {     # each case's condition on ζ, as (text, LaTeX) for prose
    DampingCase.UNDAMPED: ("\u03b6 = 0", r"\zeta = 0"),
    DampingCase.UNDERDAMPED: ("0 < \u03b6 < 1", r"0 < \zeta < 1"),
    DampingCase.CRITICALLY_DAMPED: ("\u03b6 = 1", r"\zeta = 1"),
    DampingCase.OVERDAMPED: ("\u03b6 > 1", r"\zeta > 1"),
}
_AGAINST = {DampingCase.UNDAMPED: "zero", DampingCase.UNDERDAMPED: "below",
            DampingCase.CRITICALLY_DAMPED: "equal to", DampingCase.OVERDAMPED: "above"}
_ZETA_TEXT = {
    DampingCase.UNDAMPED: "\u03b6 = 0",
    DampingCase.UNDERDAMPED: "0 < \u03b6 < 1",
    DampingCase.CRITICALLY_DAMPED: "\u03b6 = 1",
    DampingCase.OVERDAMPED: "\u03b6 > 1",
}
_SHAPE = {
    DampingCase.UNDAMPED: "a harmonic oscillation at the natural frequency",
    DampingCase.UNDERDAMPED: "an oscillation at the damped frequency inside a decaying envelope",
    DampingCase.CRITICALLY_DAMPED: "the fastest return without overshoot",
    DampingCase.OVERDAMPED: "two decaying exponentials, without oscillation",
}


@dataclass(frozen=True)
class _Words:
    """The words a textbook uses for a body that moves or turns."""

    rotational: bool

    @property
    def load(self) -> str:
        return "moment" if self.rotational else "force"

    @property
    def inertia(self) -> str:
        return "mass moment of inertia" if self.rotational else "mass"

    @property
    def kind(self) -> str:
        return "torsional" if self.rotational else "translational"

    @property
    def damping(self) -> str:
        return "torsional damping" if self.rotational else "damping"

    @property
    def stiffness(self) -> str:
        return "torsional stiffness" if self.rotational else "stiffness"


def _rotational(body: FreeBody) -> bool:
    """A body that turns: on an angle, or held by torsional elements."""
    return is_angular(body.x) or any(is_torsional(f) for f in body.forces)


def _quantity(expr) -> tuple:
    """A coefficient as a prose part: ``m``, or ``(4)`` when the model has numbers."""
    return (expr,) if expr.free_symbols else ("(", expr, ")")


def _initial(x, x0, v0) -> tuple:
    """The initial conditions as a prose part: ``x(0) = x₀ and ẋ(0) = v₀``."""
    a, b = sp.Eq(sp.Symbol("__0"), x0), sp.Eq(sp.Symbol("__1"), v0)
    from_text = Prose(a).text.split(" = ", 1)[1], Prose(b).text.split(" = ", 1)[1]
    text = (f"{Prose(x).text}(0) = {from_text[0]} and {Prose(x.diff(t)).text}(0) = "
            f"{from_text[1]}")
    latex = (f"{relation_latex(x)}(0) = {relation_latex(x0)}$ and "
             f"${relation_latex(x.diff(t))}(0) = {relation_latex(v0)}")
    return text, latex


def _forces_steps(body: FreeBody, *, newton_only: bool = False) -> list[Step]:
    words = _Words(_rotational(body))
    labels = ", ".join(f.label for f in body.forces)
    x, inertia = body.x, body.total_mass
    if words.rotational:
        first = Step.said(
            "Moments on the free body", sp.Eq(sp.Symbol("M_net"), body.net_force(), evaluate=False),
            Prose(f"Sum the moments about the axis ({labels}), each positive along ", x, "."),
            None)
        law = ("Newton's second law for rotation",
               Prose("The mass moment of inertia ", *_quantity(inertia), " times the angular "
                     "acceleration ",
                     x.diff(t, 2), " equals the sum of the moments."))
    else:
        first = Step.said(
            "Forces on the free body", sp.Eq(sp.Symbol("F_net"), body.net_force(), evaluate=False),
            Prose(f"Sum the forces on the body ({labels}), each positive along ", x, "."),
            "Fig. 2-3")
        law = ("Newton's second law",
               Prose("The mass ", *_quantity(inertia), " times the acceleration ", x.diff(t, 2),
                     " equals the sum of the forces."))
    steps = [Step.said(*row) for row in equivalent_rows(body)] + [first]
    eom = body.equation_of_motion()
    steps.append(Step.said(law[0], eom, law[1], "Eq. 6" if not body.attached else "Eq. 37"))
    if newton_only:
        return steps
    if body.has_constant_loads():
        equilibrium = body.static_equilibrium()
        (unknown, value), = equilibrium.items()
        steps.append(Step.said(
            "Static equilibrium", sp.Eq(unknown, value, evaluate=False),
            Prose(f"At rest the constant {words.load}s balance: set ", x, " and its derivatives "
                  "to zero and solve for ", unknown, "."), "Eq. 5"))
        shifted = body.about_equilibrium().equation_of_motion()
        # the shifted law is Newton's with the balance put in (x -> x + x_e, or Δ -> its value)
        shift = {body.x: body.x + value} if unknown == body.x else {unknown: value}
        _require_same(shifted, _unevaluated(_difference(eom).subs(shift).doit()),
                      "Measured from static equilibrium")
        steps.append(Step.said(
            "Measured from static equilibrium", shifted,
            Prose("Measure ", x, f" from the static equilibrium: the constant {words.load}s and "
                  f"the static part of the spring {words.load} cancel."), "Eq. 6"))
    return steps


def _difference(relation: sp.Equality) -> sp.Expr:
    return relation.lhs - relation.rhs


def _unevaluated(difference: sp.Expr) -> sp.Equality:
    """``Eq(difference, 0)`` as written: an evaluated Eq asks SymPy's assumptions whether the
    two sides are equal, a tenth of a second per derivation, and the check is made anyway."""
    return sp.Eq(difference, 0, evaluate=False)


def _require_same(relation: sp.Equality, previous: sp.Equality, title: str, *,
                  factor=1) -> None:
    """Verify that ``relation`` is ``previous`` divided by ``factor`` before recording it."""
    residual = sp.expand(_difference(relation) - _difference(previous) / factor)
    for f in residual.atoms(sp.core.function.AppliedUndef):   # x(t), x', x'' as plain symbols
        residual = residual.xreplace({f.diff(t, 2): sp.Dummy(), f.diff(t): sp.Dummy()})
        residual = residual.xreplace({f: sp.Dummy()})
    require_zero(residual, what=f"derivation step {title!r}")


def _standard_steps(model: SDOF, words: _Words, eom, unstable: bool) -> list[Step]:
    """Eq. 8 in ζ and ωn (Eqs. 7, 23), or divided by the mass where ζ and ωn do not apply."""
    m, c, k = model.mass, model.damping, model.stiffness
    plain = model.standard_form()
    _require_same(plain, eom, "Standard form", factor=m)
    if unstable or k.is_zero:
        return [Step.said("Standard form", plain,
                          Prose(f"Divide by the {words.inertia} ", *_quantity(m), "."),
                          "Eq. 8")]
    symbolic = model.standard_form(symbolic=True)
    _require_same(_unevaluated(_difference(symbolic).subs({zeta: model.damping_ratio,
                                                           omega_n: model.natural_frequency})),
                  eom, "Standard form", factor=m)
    parts = [f"Divide by the {words.inertia} ", *_quantity(m), " and write "]
    if not c.is_zero:
        parts += [sp.Eq(c / m, 2 * zeta * omega_n, evaluate=False), " and "]
    parts += [sp.Eq(k / m, omega_n**2, evaluate=False), " (Eqs. 7 and 23)."]
    return [Step.said("Standard form", symbolic, Prose(*parts), "Eq. 8")]


def _frequency_steps(model: SDOF, words: _Words, cases) -> list[Step]:
    m, c, k = model.mass, model.damping, model.stiffness
    steps = [
        Step.said("Natural frequency", sp.Eq(omega_n, model.natural_frequency, evaluate=False),
                  Prose(f"The undamped {words.kind} natural frequency is the square root of the "
                        f"{words.stiffness} over the {words.inertia}, ",
                        sp.Eq(omega_n**2, k / m, evaluate=False), "."), "Eq. 7"),
        Step.said("Natural period", sp.Eq(tau_n, model.period, evaluate=False),
                  Prose("One cycle takes ", sp.Eq(tau_n, 2 * sp.pi / omega_n, evaluate=False),
                        "."), "Eq. 11"),
        Step.said("Natural frequency in hertz",
                  sp.Eq(f_n, model.natural_frequency_hz, evaluate=False),
                  Prose("In cycles per second, ",
                        sp.Eq(f_n, omega_n / (2 * sp.pi), evaluate=False), "."), "Eq. 12"),
        Step.said("Critical damping", sp.Eq(c_c, model.critical_damping, evaluate=False),
                  Prose("The damping at which the radical of Eq. 19 vanishes, ",
                        sp.Eq(c_c, sp.Mul(2, m, omega_n, evaluate=not m.is_number or m == 1),
                              evaluate=False), "."), "Eq. 22"),     # 2·4·ωn, not 8ωn; 2ωn
        Step.said("Damping ratio", sp.Eq(zeta, model.damping_ratio, evaluate=False),
                  Prose("The damping coefficient over the critical damping, ",
                        sp.Eq(zeta, c / c_c, evaluate=False), "."), "Eq. 23"),
    ]
    if not c.is_zero and DampingCase.UNDERDAMPED in cases:
        steps.append(Step.said(
            "Damped natural frequency", sp.Eq(omega_d, model.damped_frequency, evaluate=False),
            Prose("For ", _ZETA[DampingCase.UNDERDAMPED], " the roots are complex and the motion "
                  "oscillates at ", sp.Eq(omega_d, omega_n * sp.sqrt(1 - zeta**2), evaluate=False),
                  ", below the natural frequency."), "Eq. 25"))
    return steps


def _decay_steps(model: SDOF) -> list[Step]:
    """The logarithmic decrement and the quality factor (docs/theory.md, after Eq. 28)."""
    decrement = 2 * sp.pi * zeta / sp.sqrt(1 - zeta**2)
    sample = sp.Rational(1, 3)            # any 0 < ζ < 1: the inverse must give it back
    require_zero(damping_ratio_from_decrement(decrement.subs(zeta, sample)) - sample,
                 what="derivation step 'Logarithmic decrement'")
    steps = [Step.said("Logarithmic decrement", sp.Eq(delta, decrement, evaluate=False),
                       Prose("Over one cycle of the underdamped motion the amplitude falls by "
                             "the factor ", sp.exp(delta), ", whatever the initial conditions."),
                       None),
             Step.said("Quality factor", sp.Eq(Q, quality_factor(zeta), evaluate=False),
                       Prose("The sharpness of the resonance of a lightly damped model, about "
                             "the peak of the magnification factor."), None)]
    return steps


def _case_steps(model: SDOF, cases) -> list[Step]:
    ratio = model.damping_ratio
    if len(cases) == 1:
        case = cases[0]
        return [Step.said("Damping case", sp.Eq(zeta, ratio, evaluate=False),
                          Prose("The model is ", case.value, " since ", _ZETA[case], "."),
                          "Eqs. 25-28")]
    conditions = model.case_conditions()
    c_c_value = model.critical_damping
    steps = []
    for case in cases:
        condition = conditions[case]
        if condition in (True, False) or not isinstance(condition, sp.core.relational.Relational):
            continue
        steps.append(Step.said(
            f"Damping case, {case.value}", condition,
            Prose("The model is ", case.value, " when ", _ZETA[case], ", that is when the "
                  f"damping is {_AGAINST[case]} the critical damping ",
                  sp.Eq(c_c, c_c_value, evaluate=False), "."),
            "Eqs. 25-28"))
    return steps


def _eom_prose(model: SDOF, words: _Words, inertia) -> Prose:
    """Eq. 15 in words: the physical coefficients, or, where the model was multiplied
    through (its coefficient of ẍ is not the body's inertia), the coefficients by term."""
    x, m, c, k = model.coordinate, model.mass, model.damping, model.stiffness
    lead = f"The {words.kind} equation of motion is linear with constant coefficients: "
    if inertia is not None and not is_identically_zero(inertia - m):
        terms = [(m, x.diff(t, 2)), (c, x.diff(t)), (k, x)]
        parts = [lead]
        for coefficient, term in ((a, b) for a, b in terms if not a.is_zero):
            parts += [", " if len(parts) > 1 else "", *_quantity(coefficient), " on ", term]
        return Prose(*parts, ", the equation multiplied through by a constant.")
    parts = [lead, f"the {words.inertia} ", *_quantity(m)]
    if not c.is_zero:
        parts += [f", the {words.damping} ", *_quantity(c)]
    return Prose(*parts, f" and the {words.stiffness} ", *_quantity(k), ".")


def _checked(cross_check: bool) -> str:
    """How a free response was verified, as its step says it."""
    return ("checked in the equation of motion and the initial conditions"
            + (", and against dsolve" if cross_check else ""))


def _against_dsolve(model: SDOF, response: sp.Equality, x0, v0, case=None) -> None:
    """Require dsolve's response (:func:`symvib.free.compare_routes`' second route) to be
    ``response``: the cross-check of ``derive(..., cross_check=True)``."""
    check = model.free_response(x0, v0, case=case, method="dsolve")
    if not is_identically_zero(response.rhs - check.rhs):
        what = "unstable model" if case is None else case.value
        raise VerificationError(f"{what}: the characteristic and dsolve routes differ")


def _model_steps(model: SDOF, x0, v0, *, rotational: bool | None = None,
                 inertia=None, cross_check: bool = False) -> list[Step]:
    x = model.coordinate
    words = _Words(is_angular(x) if rotational is None else rotational)
    eom = model.equation_of_motion()
    trial = sp.exp(s * t)
    characteristic = model.characteristic_equation()
    _require_same(characteristic, _unevaluated(model.homogeneous_lhs().subs(x, trial).doit() / trial),
                  "Characteristic equation")
    s1, s2 = model.characteristic_roots()
    for root in (s1, s2):
        require_zero(_difference(characteristic).subs(s, root),
                     what="derivation step 'Characteristic roots'")
    unstable = _is_unstable(model)
    cases = [case for case, _ in cases_to_build(model)]
    c, k = model.damping, model.stiffness
    steps = [Step.said("Equation of motion", eom, _eom_prose(model, words, inertia), "Eq. 15")]
    steps += _standard_steps(model, words, eom, unstable)
    if not k.is_zero and not unstable:
        steps += _frequency_steps(model, words, cases)
    elif not unstable:
        steps.append(Step.said("Natural frequency",
                               sp.Eq(omega_n, model.natural_frequency, evaluate=False),
                               Prose("Without a spring the model has no natural frequency, ",
                                     sp.Eq(omega_n, 0, evaluate=False), "."), "Eq. 7"))
    steps += [
        Step.said("Characteristic equation", characteristic,
                  Prose("Substitute the trial solution ", sp.Eq(x, trial, evaluate=False),
                        " into the homogeneous equation and divide by ", trial, "."),
                  "Eq. 18"),
        Step.said("Characteristic roots",
                  sp.Tuple(sp.Eq(sp.Symbol("s_1"), s1, evaluate=False),
                           sp.Eq(sp.Symbol("s_2"), s2, evaluate=False)),
                  Prose("The quadratic formula gives the two roots."), "Eq. 19"),
    ]
    equations = {DampingCase.UNDAMPED: "Eq. 10", DampingCase.UNDERDAMPED: "Eq. 26",
                 DampingCase.CRITICALLY_DAMPED: "Eq. 28", DampingCase.OVERDAMPED: "Eq. 27"}
    start = _initial(x, x0, v0)
    if unstable:
        growing = sp.factor_terms(sp.re(s1)) if sp.im(s1) != 0 else s1
        root = sp.Symbol("s_1")
        steps.append(Step.said(
            "Stability", sp.Gt(root if sp.im(s1) == 0 else sp.re(root), 0, evaluate=False),
            Prose("The model is unstable: the root ", root, " has the positive real part ",
                  growing, " (a negative stiffness or damping), so the free vibration grows "
                  "instead of dying out; it has no damping case."), None))
        response = model.free_response(x0, v0)
        if cross_check:
            _against_dsolve(model, response, x0, v0)
        steps.append(Step.said(
            "Free response, growing", response,
            Prose("With ", start, ", the roots' form of ", equations[cases[0]],
                  f", {_checked(cross_check)}."), equations[cases[0]]))
        return steps
    steps += _case_steps(model, cases)
    for case in cases:
        response = model.free_response(x0, v0, case=case)
        if cross_check:
            _against_dsolve(model, response, x0, v0, case)
        condition = "" if len(cases) == 1 else f" ({_ZETA_TEXT[case]})"
        steps.append(Step.said(
            f"Free response, {case.value}{condition}", response,
            Prose("With ", start, f", {_SHAPE[case]}; {_checked(cross_check)}."),
            equations[case]))
    if not c.is_zero and DampingCase.UNDERDAMPED in cases:
        steps += _decay_steps(model)
    if model.forcing != 0:
        rows = _forced_steps(model, words, initial=(x0, v0))
        steps += [Step(*row) for row in rows]
        secular = any(row[0].startswith("Response at resonance") for row in rows)
        for case in cases:
            total = model.response(x0, v0, case=case)
            condition = "" if len(cases) == 1 else f" ({_ZETA_TEXT[case]})"
            prose = (Prose("The inverse transform, piece by piece by the shift theorem, checked "
                           "in the equation of motion on each interval, continuous at each "
                           "switch, and meeting ", start, " (an impulse at t = 0 counted whole)."
                           ) if is_switched(model.forcing) else
                     Prose("The free vibration of the damping case plus the "
                           f"{'secular response' if secular else 'steady state'}, with "
                           "constants that meet ", start, "."))
            steps.append(Step.said(f"Total response, {case.value}{condition}", total, prose,
                                   None if is_switched(model.forcing) else "Eqs. 29-30"))
    return steps


def _forced_steps(model, words: _Words | None = None, *, initial=None) -> list[tuple]:
    """The steps of the steady-state derivation, as rows in the field order of :class:`Step`.

    Each row is ``(title, relation, justification, equation, justification_latex)``,
    so that ``Step(*row)`` builds it; empty for an unforced model. Nondimensional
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
    if is_switched(model.forcing):
        return [(title, relation, prose.text, equation, prose.latex)
                for title, relation, prose, equation in load_rows(model, *(initial or ()))]
    words = words or _Words(is_angular(model.coordinate))
    try:
        state = model.steady_state()
    except ResonanceError:
        return _secular_rows(model, words)
    X, phi = sp.Symbol("X"), sp.Symbol("phi")
    x_p = sp.Symbol(f"{model.coordinate.func.__name__}_p")
    single = len(state.components) == 1
    form = model.nondimensional_steady_state() if single and not model.stiffness.is_zero else None
    unbalance = form is not None and form.static_deflection.has(r_symbol) and not sp.simplify(
        form.static_deflection / r_symbol**2).has(r_symbol)      # F0 = m e ω² (Eq. 37)
    cite = ("Eq. 38", "Eq. 39", "Eq. 40", "Eq. 41") if unbalance else (
        "Eq. 31", "Eq. 32", "Eq. 35", "Eq. 36")
    m, c, k = model.mass, model.damping, model.stiffness

    def row(title, relation, prose, equation):
        return (title, relation, prose.text, equation, prose.latex)

    rows = []
    if single:
        trial = sp.Eq(x_p, X * sp.sin(omega * t - phi), evaluate=False)
        lag = sp.Eq(sp.tan(phi), c * omega / (k - m * omega**2), evaluate=False)
        rows += [
            row("Steady-state amplitude", sp.Eq(X, state.amplitude, evaluate=False),
                Prose("Substitute ", trial, " into the equation of motion and match the sine "
                      "and cosine terms."), cite[0]),
            row("Phase lag", sp.Eq(phi, state.phase, evaluate=False),
                Prose(f"The lag of the response behind the {words.load}, ", lag,
                      ", taken between 0 and \u03c0."), cite[1]),
        ]
    rows.append(row("Steady-state response", sp.Eq(x_p, state.expression, evaluate=False),
                    Prose("The motion at the driving frequency, checked in the equation of "
                          "motion."), "Eq. 30"))
    if form is not None:
        scale = form.static_deflection / r_symbol**2 if unbalance else form.static_deflection
        curve = unbalance_ratio(r_symbol, zeta_symbol) if unbalance else form.magnification
        # the curves as the lecture note prints them, in r and ζ alone (Eqs. 35, 36, 40, 41)
        radical = sp.sqrt((1 - r_symbol**2)**2 + (2 * zeta_symbol * r_symbol)**2)
        printed = (r_symbol**2 if unbalance else 1) / radical
        lag = sp.atan2(2 * zeta_symbol * r_symbol, 1 - r_symbol**2)
        require_zero(sp.simplify(printed - curve), what=f"derivation step {cite[2]}")
        require_zero(sp.simplify(sp.expand(lag.args[1] - form.phase.args[1])) if isinstance(
            form.phase, sp.atan2) else sp.simplify(lag - form.phase),
            what=f"derivation step {cite[3]}")
        if isinstance(form.phase, sp.atan2):
            require_zero(lag.args[0] - form.phase.args[0], what=f"derivation step {cite[3]}")
        curve, phase = printed, lag
        ratio = sp.Eq(r_symbol, omega / omega_n, evaluate=False)
        lead = (Prose("Divide the amplitude by ", scale, " and write it in the frequency ratio ",
                      ratio, " and the damping ratio ", zeta, ".") if unbalance else
                Prose("The amplitude over the static deflection ", scale, ", in the frequency "
                      "ratio ", ratio, " and the damping ratio ", zeta, "."))
        amplitude_ratio = X / scale
        if not unbalance and scale.is_number:      # X/δ_st, not 200X/17 (numbers half-substituted)
            delta = sp.Symbol("delta_st")
            amplitude_ratio = X / delta
            lead = Prose("The amplitude over the static deflection ",
                         sp.Eq(delta, scale, evaluate=False), ", in the frequency ratio ", ratio,
                         " and the damping ratio ", zeta, ".")
        rows += [
            row("Unbalance ratio" if unbalance else "Magnification factor",
                sp.Eq(amplitude_ratio, curve, evaluate=False), lead, cite[2]),
            row("Phase lag, nondimensional", sp.Eq(phi, phase, evaluate=False),
                Prose("The phase lag in ", r_symbol, " and ", zeta, ", since ",
                      sp.Eq(c * omega / k, 2 * zeta * r_symbol, evaluate=False), "."), cite[3]),
        ]
    return rows


def _secular_rows(model, words: _Words) -> list[tuple]:
    """The undamped model driven at ω = ωn: the secular particular solution t(A cos ωn t +
    B sin ωn t), its constants solved from the equation of motion and verified there."""
    wn = model.natural_frequency
    A, B = sp.Symbol("A"), sp.Symbol("B")
    x_p = sp.Symbol(f"{model.coordinate.func.__name__}_p")
    trial = t * (A * sp.cos(omega_n * t) + B * sp.sin(omega_n * t))
    guess = trial.subs(omega_n, wn)
    residual = model.mass * guess.diff(t, 2) + model.stiffness * guess - model.forcing
    # the t-growing parts cancel (ωn is a root), leaving α cos ωn t + β sin ωn t = 0
    solved = sp.solve([residual.subs(t, 0), residual.subs(t, sp.pi / (2 * wn))], [A, B],
                      dict=True)
    if len(solved) != 1:
        raise VerificationError("the secular response at resonance has no unique constants")
    particular = sp.simplify(guess.subs(solved[0]))
    require_zero(sp.expand(model.mass * particular.diff(t, 2) + model.stiffness * particular
                           - model.forcing), what="derivation step 'Response at resonance'")
    prose = Prose("The undamped model is driven at its natural frequency, ",
                  sp.Eq(omega, omega_n, evaluate=False), " (", sp.Eq(omega_n, wn, evaluate=False),
                  "), so "
                  "the harmonic trial solves only the homogeneous equation; try ",
                  sp.Eq(x_p, trial, evaluate=False), " and match the terms. The amplitude "
                  "grows in proportion to the time: there is no steady state. Checked in the "
                  "equation of motion.")
    return [("Response at resonance (secular)", sp.Eq(x_p, particular, evaluate=False),
             prose.text, None, prose.latex)]
#: CPU seconds a derivation may take when called from Python: the shipped models take at
#: most 1.4 cold (0.6 warm), a body of two springs, dampers and unbalances 2.0, a pulse
#: 3.2, but a numeric five-storey shear building 7.4 (cold), so the bound stays above 5 s;
#: a model file's derivation (ModelFile.derive, the command) gets 5 s
#: (symvib._budget.UNTRUSTED_SECONDS), and ``with symvib.time_limit(seconds):`` sets
#: either. Past it :func:`derive` raises a ModelError, the backstop behind the size bound.
DERIVE_SECONDS = 30
_PARTS = ("mass", "damping", "stiffness", "forcing")


def _is_unstable(model) -> bool:
    try:
        return model.stability() is Stability.UNSTABLE and not (
            model.damping.is_zero and model.stiffness.is_zero)
    except IndeterminateStabilityError:
        return False


@guarded("the derivation")
@limited(DERIVE_SECONDS, "the derivation")
def derive(model, *, cross_check: bool = False, **initial_conditions) -> Derivation:
    """Derive, step by step, what the lecture note derives by hand for ``model``.

    Parameters
    ----------
    model : FreeBody or SDOF; System, MDOF or EnergyModel for several coordinates
    cross_check : bool
        Also solve each damping case's free response with ``sympy.dsolve`` and
        require it to be the derived one (about a second per case, once per
        process). Without it each response is proved as it is built: it
        satisfies the equation of motion identically and meets the initial
        conditions (:func:`symvib._verify.require_solution`), which its step says.
    x0, v0 : expression, optional
        Initial displacement and velocity (symbols x_0, v_0 if omitted); a
        list of one per coordinate for several.

    Returns
    -------
    Derivation
        A linearized body (:meth:`FreeBody.linearized`) starts from the body as
        written, its equilibria and the expansion of each nonlinear force; a
        body with dry friction (or a :class:`CoulombDamped`) takes the half
        cycles; a hysteretic model its steady state; pulses and impulses the
        Laplace route.
    """
    if not isinstance(cross_check, bool):
        raise SymvibTypeError(f"cross_check must be True or False, got {cross_check!r}")
    unknown = set(initial_conditions) - {"x0", "v0"}
    if unknown:
        raise SymvibTypeError(f"derive takes the initial conditions x0 and v0, got {sorted(unknown)}")
    if is_several(model):          # several coordinates: symvib.mdof_derivation
        title, rows = mdof_rows(model, **initial_conditions)
        return Derivation(title, tuple(Step(*row) for row in rows), model)
    for name in ("x0", "v0"):
        require_bounded(initial_conditions.get(name), f"the initial condition {name}")
    x0, v0 = initial_values(initial_conditions.get("x0"), initial_conditions.get("v0"))
    special = _special_route(model, x0, v0, cross_check)
    if special is not None:
        return special
    if isinstance(model, FreeBody):
        steps = _forces_steps(model)
        sdof = model.sdof()
        title = "Derivation for the free body"
    elif isinstance(model, SDOF):
        steps, sdof, title = [], model, "Derivation for the model"
        for part in _PARTS:
            require_bounded(getattr(model, part), f"the model's {part}")
        require_terms(sp.Add(*(getattr(model, part) for part in _PARTS), evaluate=False),
                      "the model's equation of motion")
    else:
        raise SymvibTypeError(f"derive needs a FreeBody or an SDOF, got {type(model).__name__}")
    if isinstance(model, FreeBody):
        inertia = model.total_mass
        steps += _model_steps(sdof, x0, v0, rotational=_rotational(model), inertia=inertia,
                              cross_check=cross_check)
    else:
        steps += _model_steps(sdof, x0, v0, cross_check=cross_check)
    return Derivation(title, tuple(steps), model)


def _special_route(model, x0, v0, cross_check: bool = False) -> Derivation | None:
    """The derivations that leave the lecture note's route: linearized, dry friction,
    hysteretic; None for the others."""
    if isinstance(model, FreeBody) and model.linearized_from is not None:
        original = model.linearized_from[0]
        linear = _forces_steps(model)
        steps = _forces_steps(original, newton_only=True)
        steps += [Step.said(*row) for row in linearization_rows(model)]
        newton = next(i for i, step in enumerate(linear) if step.title.startswith("Newton"))
        steps.append(Step.said("Linearized equation of motion", linear[newton].relation,
                               Prose("Newton's law with the linearized "
                                     f"{_Words(_rotational(model)).load}s, ", model.x,
                                     " measured from the equilibrium.")))
        steps += linear[newton + 1:]
        steps += _model_steps(model.sdof(), x0, v0, rotational=_rotational(model),
                              inertia=model.total_mass, cross_check=cross_check)
        return Derivation("Derivation for the free body, linearized", tuple(steps), model)
    if isinstance(model, FreeBody) and any(isinstance(f, Friction) for f in model.forces):
        steps = _forces_steps(model, newton_only=True)
        steps += [Step.said(*row) for row in coulomb_rows(model.coulomb_damped(), x0, v0)]
        return Derivation("Derivation for the free body with dry friction", tuple(steps), model)
    if isinstance(model, CoulombDamped):
        steps = [Step.said(*row) for row in coulomb_rows(model, x0, v0)]
        return Derivation("Derivation for the model with dry friction", tuple(steps), model)
    if isinstance(model, SDOF) and model.hysteretic:
        steps = [Step.said(*row) for row in hysteretic_rows(model)]
        return Derivation("Derivation for the hysteretic model", tuple(steps), model)
    return None
