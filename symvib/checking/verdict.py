"""What a check answers: a verdict, its counterexample, the verdict on a derivation's steps."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..latex import display
from .domain import show

__all__ = ["Verdict", "Counterexample", "StepsVerdict"]


@dataclass(frozen=True)
class Counterexample:
    """A point where the candidate and the reference differ, with both values.

    Attributes
    ----------
    point : tuple of (name, value)
        The values of the symbols, exact (``("m", 41/20)``).
    candidate, reference : sympy.Float or None
        The two values there (40 digits); None where one is undefined.
    """

    point: tuple
    candidate: sp.Expr | None
    reference: sp.Expr | None

    @property
    def values(self) -> dict:
        """The point as ``{name: value}``."""
        return dict(self.point)

    def _repr_latex_(self) -> str:
        """The point, then both values: ``m = 41/20: yours ..., reference ...``."""
        point = ",\\ ".join(f"{sp.latex(sp.Symbol(name))} = {sp.latex(value)}"
                             for name, value in self.point)
        shown = [sp.latex(sp.N(v, 6)) if v is not None else r"\text{undefined}"
                 for v in (self.candidate, self.reference)]
        return (f"$\\displaystyle {point}:\\quad \\text{{yours }} {shown[0]},\\ "
                f"\\text{{reference }} {shown[1]}$")

    def __str__(self) -> str:
        where = ", ".join(f"{show(sp.Symbol(name))} = {_decimal(value)}"
                          for name, value in self.point)
        return (f"at {where}: " if where else "") + \
            f"yours {_decimal(self.candidate)}, reference {_decimal(self.reference)}"

    def to_dict(self) -> dict:
        """JSON-ready: names to decimal strings, the two values as decimal strings."""
        return {"point": {name: _decimal(value, 15) for name, value in self.point},
                "candidate": _decimal(self.candidate, 15),
                "reference": _decimal(self.reference, 15)}


def _decimal(value, digits: int = 6) -> str:
    if value is None:
        return "undefined"
    value = sp.sympify(value)
    if value.is_Integer:
        return str(value)
    text = sp.sstr(sp.N(value, digits))
    return text.rstrip("0").rstrip(".") if "." in text and "e" not in text else text


@dataclass(frozen=True)
class Verdict:
    """Whether a candidate equals its reference, how that was decided, and why not.

    Attributes
    ----------
    equivalent : bool
        The answer; ``bool(verdict)`` is the same.
    method : str
        How it was decided: ``"exact"`` (simplification), ``"numeric sampling"``
        (random points at 40 digits; ``"... (within rounding)"`` for typed
        decimals), ``"relation"`` (an equation rearranged or scaled),
        ``"relation (solved for s)"``, ...
    explanation : str
        One or two sentences to act on.
    counterexample : Counterexample or None
        A point where they differ (None when equivalent, or decided exactly
        without one).
    diagnosis : str or None
        The kind of mistake found; None if none was found. One of:

        * ``"sign"``: the negative of the reference (or a growing exponential);
        * ``"term sign"``, ``"missing term"``, ``"extra term"``, ``"term factor"``:
          one additive term with the wrong sign, missing, extra, or with a wrong
          coefficient;
        * ``"constant factor"``: a number times the reference (2, 1/2, π, ...);
        * ``"factor"``: a symbolic factor wrong, missing or extra (sqrt(m/k) for
          sqrt(k/m), ωn for ωn sqrt(1 - ζ²) as a value);
        * ``"precedence"``: the square of a factor of the reference's denominator,
          the mark of a/2*π typed for a/(2π) (or k/m*c for k/(m c));
        * ``"Hz for rad/s"``, ``"rad/s for Hz"``: 1/(2π) or 2π times the reference;
        * ``"degrees for radians"``, ``"radians for degrees"``: 180/π or π/180 times;
        * ``"g factor"``: g (9.81) times the reference, or divided by it;
        * ``"power of ten"``: 10^±1 to 10^±9 times (a unit prefix, a decimal point);
        * ``"power"``: the square or the square root of the reference;
        * ``"omega_n for omega_d"``, ``"omega_d for omega_n"``: the undamped
          frequency where the damped one belongs (in sin/cos, or as a number with
          a model's ζ), or the other way round;
        * ``"frequency"``, ``"decay rate"``: another oscillation frequency or
          exponential rate in a response;
        * ``"sin/cos swapped"``; ``"quadrant"`` (tan⁻¹ where atan2 belongs);
          ``"atan2 arguments"`` (atan2(x, y) for atan2(y, x));
        * ``"part"``: one subexpression differs, everything else agrees (named);
          ``"number"``: one number in it differs;
        * ``"initial conditions"``, ``"equation of motion"``: a response that does
          not meet x(0), x'(0), or does not satisfy the equation of motion;
        * ``"case"``: the reference's value for one case only; ``"region"``: right
          on one side of resonance or of ζ = 1 only;
        * ``"offset"``: a constant added; ``"extra symbols"``: symbols the
          reference lacks; ``"undefined"``: undefined where the reference is not;
          ``"not real"``: complex where the reference is real;
        * ``"relation"``, ``"structure"``: an equation or tuple of another shape;
        * ``"significant figures"`` (``significant_figures=``): the right value with
          other figures, or not one number.
        * with units (``check(..., unit="rad/s")``, :mod:`symvib.checking.units`):
          ``"unit"`` (a unit of another kind, or the right number under another
          unit of the same kind: 0.1 mm for 0.1 m), ``"missing unit"`` (the right
          number without its unit), ``"Hz for rad/s"`` (hertz and radians per
          second confused, either way round), ``"degrees for radians"`` (either
          way round), ``"2pi factor"`` (off by 2π in the right unit).
    candidate, reference : sympy object
        Both as compared (the candidate parsed, its names matched).
    candidate_latex : str or None
        The candidate as LaTeX; for a Python function, as latexify-py shows it.
    """

    equivalent: bool
    method: str
    explanation: str
    counterexample: Counterexample | None = None
    diagnosis: str | None = None
    candidate: sp.Basic | None = field(default=None, compare=False)
    reference: sp.Basic | None = field(default=None, compare=False)
    candidate_latex: str | None = field(default=None, compare=False)

    def __bool__(self) -> bool:
        return self.equivalent

    def headline(self) -> str:
        """``"equivalent (exact)"`` or ``"not equivalent (numeric sampling)"``."""
        return f"{'equivalent' if self.equivalent else 'not equivalent'} ({self.method})"

    def to_text(self) -> str:
        """The headline, the explanation and the counterexample, one per line."""
        lines = [self.headline(), self.explanation]
        if self.counterexample is not None:
            lines.append(f"counterexample: {self.counterexample}")
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """JSON-ready fields (expressions as SymPy strings)."""
        return {
            "equivalent": self.equivalent, "method": self.method,
            "diagnosis": self.diagnosis, "explanation": self.explanation,
            "counterexample": None if self.counterexample is None
            else self.counterexample.to_dict(),
            "candidate": None if self.candidate is None else sp.sstr(self.candidate),
            "reference": None if self.reference is None else sp.sstr(self.reference),
        }

    def __str__(self) -> str:
        return self.to_text()

    def _math(self) -> str:
        relation = r"\equiv" if self.equivalent else r"\not\equiv"
        candidate = self.candidate_latex or _latex(self.candidate)
        return f"{candidate} \\quad {relation} \\quad {_latex(self.reference)}"

    def _repr_latex_(self) -> str:
        return f"$\\displaystyle {self._math()} \\qquad \\text{{({self.method})}}$"

    def _repr_markdown_(self) -> str:
        verdict = "Equivalent" if self.equivalent else "Not equivalent"
        text = f"**{verdict}** ({self.method}). {self.explanation}\n\n$$ {self._math()} $$"
        if self.counterexample is not None:
            text += f"\n\nCounterexample: {self.counterexample}"
        return text


def _latex(expr) -> str:
    if expr is None:
        return ""
    text = sp.latex(display(expr))
    if isinstance(expr, sp.core.relational.Relational):
        return f"\\left[\\, {text} \\,\\right]"
    return text


@dataclass(frozen=True)
class StepsVerdict:
    """The first step of a derivation that does not follow from the one before.

    Attributes
    ----------
    follows : bool
        True when every step follows from its predecessor; ``bool()`` is the same.
    steps : tuple
        The steps as read (SymPy objects).
    verdicts : tuple of Verdict
        One per pair checked: step 1 against step 0, ..., up to the first failure.
    index : int or None
        The position (from 0) of the first step that does not follow; None if all do.
    previous, step : sympy object or None
        That step and the one before it.
    verdict : Verdict or None
        Its verdict against the step before.
    """

    follows: bool
    steps: tuple
    verdicts: tuple
    index: int | None = None
    previous: sp.Basic | None = None
    step: sp.Basic | None = None
    verdict: Verdict | None = None

    def __bool__(self) -> bool:
        return self.follows

    @property
    def explanation(self) -> str:
        """One sentence, then the failing step's explanation."""
        if self.follows:
            return f"Each of the {len(self.steps)} steps follows from the one before."
        return (f"Step {self.index + 1} does not follow from step {self.index} (taken as "
                f"the reference): {self.verdict.explanation}")

    def to_text(self) -> str:
        """A line per checked step, then the failing step's explanation."""
        lines = []
        for number, verdict in enumerate(self.verdicts, start=2):
            mark = "follows" if verdict.equivalent else "does NOT follow"
            lines.append(f"step {number}: {mark} ({verdict.method})")
        lines.append(self.explanation)
        if self.verdict is not None and self.verdict.counterexample is not None:
            lines.append(f"counterexample: {self.verdict.counterexample}")
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """JSON-ready fields; ``index`` counts from 0."""
        return {"follows": self.follows, "index": self.index,
                "explanation": self.explanation,
                "steps": [sp.sstr(s) for s in self.steps],
                "verdicts": [v.to_dict() for v in self.verdicts]}

    def _repr_latex_(self) -> str:
        """The steps one per row, each marked whether it follows from the one before."""
        rows = []
        for number, step in enumerate(self.steps, start=1):
            if number == 1:
                mark = r"\text{given}"
            else:
                follows = self.verdicts[number - 2].equivalent if number - 2 < len(
                    self.verdicts) else None
                mark = {True: r"\text{follows}", False: r"\text{does not follow}",
                        None: r"\text{not checked}"}[follows]
            rows.append(f"{number}.\\ & {_latex(step)} & {mark}")
        return "$\\displaystyle \\begin{array}{rll} " + r" \\ ".join(rows) + r" \end{array}$"

    def _repr_markdown_(self) -> str:
        lines = []
        for number, step in enumerate(self.steps, start=1):
            mark = ""
            if self.index is not None and number - 1 == self.index:
                mark = " ← does not follow"
            lines.append(f"{number}. $ {_latex(step)} ${mark}")
        return "\n".join(lines) + f"\n\n{self.explanation}"


