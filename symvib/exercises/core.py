"""Problem templates: parameters drawn per student, question text, answers derived by symvib.

A :class:`Template` is one textbook problem with its numbers left open: its
:class:`Parameter`\\ s (each a physically sensible range, drawn to a few
significant figures), its statement, its :class:`Part`\\ s (the quantities
asked for), and the function that derives the answers with symvib from the
drawn numbers. The numbers of a student are a pure function of the course
seed, the student id and the template's name (SHA-256 of the three), so the
sheet, the answer key and the notebook's check agree without storing anything.
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from decimal import ROUND_HALF_EVEN, Decimal

import sympy as sp

from .. import checking          # the checker loads on the first check, not with the templates
from ..checking import Verdict
from ..errors import SymvibTypeError, VerificationError
from ..latex import inline_text, text_latex, unit_latex, unit_text

__all__ = ["Parameter", "Part", "Template", "DEFAULT_SEED", "MAX_ATTEMPTS", "number_text",
           "symbol_latex", "FORMATS"]

#: The formats of :meth:`Template.question`.
FORMATS = ("text", "latex", "markdown")

#: The course seed used when none is given: give your course its own (``seed="ME370-2027"``).
DEFAULT_SEED = "symvib"
#: How many draws a template may make before its ranges are declared unworkable.
MAX_ATTEMPTS = 500

_PLACEHOLDER = re.compile(r"\{(\$?)(\w+)\}")
_WORD_SUBSCRIPT = re.compile(r"_\{([A-Za-z]{2,})\}")


def symbol_latex(symbol: sp.Symbol) -> str:
    r"""A symbol as LaTeX, a subscript that is a word set upright: ``v_{\mathrm{max}}``.

    Examples
    --------
    >>> import sympy as sp
    >>> symbol_latex(sp.Symbol("v_max")), symbol_latex(sp.Symbol("omega_n"))
    ('v_{\\mathrm{max}}', '\\omega_{n}')
    """
    return _WORD_SUBSCRIPT.sub(r"_{\\mathrm{\1}}", sp.latex(symbol))


def _decimal(value) -> Decimal:
    return value if isinstance(value, Decimal) else Decimal(str(value))


def number_text(value) -> str:
    """A drawn or exact number as a plain decimal: ``2500``, ``0.035``, ``4.2``.

    Examples
    --------
    >>> import sympy as sp
    >>> number_text(sp.Rational(7, 200)), number_text(2500), number_text(sp.Rational(42, 10))
    ('0.035', '2500', '4.2')
    """
    value = sp.Rational(value)
    shown = format(Decimal(value.p) / Decimal(value.q), "f")
    if "." in shown:
        shown = shown.rstrip("0").rstrip(".")
    return shown


@dataclass(frozen=True)
class Parameter:
    r"""One number of a problem, drawn per student from a range.

    Parameters
    ----------
    name : str
        The key of the value and the SymPy symbol it prints as (``"m"``,
        ``"zeta"`` prints ζ, ``"k_1"`` prints k₁).
    description : str
        What it is, for the statement: ``"the mass"``.
    low, high : str or number
        The range, in the shown unit (decimal text keeps it exact: ``"0.02"``).
    unit : str
        The shown unit (``"kN/m"``); empty for a pure number.
    scale : number
        The SI value is the shown value times ``scale`` (1000 for kN/m).
    digits : int
        Significant figures of the drawn value (2 by default).
    step : str or number, optional
        Draw a multiple of ``step`` instead (``1`` for a whole number).
    log : bool
        Draw uniformly in the logarithm (for ranges over a decade or more).

    Examples
    --------
    >>> p = Parameter("k", "the stiffness", 1, 50, "kN/m", scale=1000, log=True)
    >>> p.draw(0.5), p.draw(0.0), p.draw(0.999999)
    (71/10, 1, 50)
    >>> p.text(p.draw(0.5)), p.latex(p.draw(0.5))
    ('k = 7.1 kN/m', '$k = 7.1\\,\\mathrm{kN/m}$')
    """

    name: str
    description: str
    low: object
    high: object
    unit: str = ""
    scale: object = 1
    digits: int = 2
    step: object = None
    log: bool = False

    def __post_init__(self) -> None:
        low, high = _decimal(self.low), _decimal(self.high)
        if not low < high or (self.log and low <= 0):
            raise SymvibTypeError(f"parameter {self.name!r}: the range must have low < high "
                                  f"(and low > 0 for a logarithmic draw), got [{low}, {high}]")
        if self.step is None and not (isinstance(self.digits, int) and self.digits >= 1):
            raise SymvibTypeError(f"parameter {self.name!r}: digits must be a whole number "
                                  f">= 1, got {self.digits!r}")
        object.__setattr__(self, "low", low)
        object.__setattr__(self, "high", high)
        object.__setattr__(self, "scale", sp.Rational(str(self.scale)))

    @property
    def symbol(self) -> sp.Symbol:
        """The symbol the statement prints (a plain SymPy symbol of the name)."""
        return sp.Symbol(self.name)

    def draw(self, u: float) -> sp.Rational:
        """The value for a uniform number ``u`` in [0, 1): rounded, within the range, exact."""
        low, high = float(self.low), float(self.high)
        x = low * (high / low) ** u if self.log else low + u * (high - low)
        if self.step is not None:
            step = _decimal(self.step)
            value = (Decimal(repr(x)) / step).to_integral_value(ROUND_HALF_EVEN) * step
        else:
            exponent = math.floor(math.log10(abs(x))) - self.digits + 1 if x else 0
            quantum = Decimal(1).scaleb(exponent)
            value = (Decimal(repr(x)) / quantum).to_integral_value(ROUND_HALF_EVEN) * quantum
        value = min(max(value, self.low), self.high)
        return sp.Rational(str(value))

    def text(self, value) -> str:
        """``m = 4.2 kg`` in plain text."""
        unit = f" {unit_text(self.unit)}" if self.unit else ""
        return f"{inline_text(self.symbol)} = {number_text(value)}{unit}"

    def latex(self, value) -> str:
        """``$m = 4.2\\,\\mathrm{kg}$`` in LaTeX."""
        unit = f"\\,{unit_latex(self.unit)}" if self.unit else ""
        return f"${symbol_latex(self.symbol)} = {number_text(value)}{unit}$"


@dataclass(frozen=True)
class Part:
    """One quantity a problem asks for.

    Parameters
    ----------
    name : str
        The answer's id within the template, and the symbol it prints as
        (``"omega_n"`` prints ωₙ); the grading key calls it ``template.name``.
    description : str
        ``"the natural frequency"``.
    unit : str
        The unit the answer is asked in (empty for a pure number).
    scale : number
        The answer is the SI value divided by ``scale`` (1/1000 for mm).
    symbol : str, optional
        The name of the symbol to print instead of ``name`` (``""`` for none).

    The symbol goes where the description has ``{}``, else after it.

    Examples
    --------
    >>> Part("T_R", "the transmissibility {} = X/Y").text()
    'the transmissibility T_R = X/Y'
    >>> Part("omega_n", "the natural frequency", "rad/s").text()
    'the natural frequency ωₙ, in rad/s'
    """

    name: str
    description: str
    unit: str = ""
    scale: object = 1
    symbol: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "scale", sp.Rational(str(self.scale)))

    def _with_symbol(self, described: str, shown: str) -> str:
        if "{}" in described:
            return described.replace("{}", shown).replace("  ", " ")
        return f"{described} {shown}".rstrip()

    def _symbol(self) -> sp.Symbol | None:
        name = self.name if self.symbol is None else self.symbol
        return sp.Symbol(name) if name else None

    def text(self) -> str:
        """``the natural frequency ωₙ, in rad/s``."""
        symbol = self._symbol()
        shown = inline_text(symbol) if symbol is not None else ""
        unit = f", in {unit_text(self.unit)}" if self.unit else ""
        return self._with_symbol(self.description, shown) + unit

    def latex(self) -> str:
        """``the natural frequency $\\omega_{n}$, in $\\mathrm{rad/s}$``."""
        symbol = self._symbol()
        shown = f"${symbol_latex(symbol)}$" if symbol is not None else ""
        unit = f", in ${unit_latex(self.unit)}$" if self.unit else ""
        return self._with_symbol(text_latex(self.description).replace(r"\{\}", "{}"),
                                 shown) + unit


def _uniform(*words: str) -> float:
    digest = hashlib.sha256("\x1f".join(words).encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big") / 2.0 ** 64


def _student(student_id) -> str:
    if isinstance(student_id, bool) or not isinstance(student_id, (str, int)) \
            or not str(student_id).strip():
        raise SymvibTypeError(f"a student id must be nonempty text (or a whole number), "
                              f"got {student_id!r}")
    return str(student_id).strip()


def _seed(seed) -> str:
    if not isinstance(seed, str):
        raise SymvibTypeError(f"the course seed must be text, got {seed!r}")
    return seed


@dataclass(frozen=True)
class Template:
    """A problem with numbers drawn per student and answers derived by symvib.

    Parameters
    ----------
    name : str
        The id (``"natural_frequency"``); answers are graded as ``name.part``.
    title, lesson : str
        The heading, and the lesson of the course it exercises.
    statement : str or tuple
        The problem's text: ``{m}`` prints a parameter (``m = 4.2 kg``),
        ``{$omega_n}`` a symbol (ωₙ); Greek letters are allowed. A tuple
        joins such strings and ``(text, LaTeX math)`` pairs, as
        :class:`symvib.latex.Prose` does (``("x = A sin(ωt)", r"x = A\\sin\\omega t")``).
    givens : tuple of Parameter
        The numbers drawn per student (:meth:`parameters` gives their values).
    parts : tuple of Part
    solve : callable
        ``solve(values)`` -> ``{part name: value}``, both in SI units; it
        derives the answers with symvib (never typed in).
    admissible : callable, optional
        ``admissible(values)`` (SI) is False for a degenerate draw (r near 1,
        a mass that never moves); such a draw is made again.
    tolerance : float
        The relative tolerance of a numeric answer (1 % by default).
    """

    name: str
    title: str
    lesson: str
    statement: str | tuple
    givens: tuple
    parts: tuple
    solve: Callable = field(repr=False)
    admissible: Callable | None = field(default=None, repr=False)
    tolerance: float = 0.01

    def __post_init__(self) -> None:
        names = [p.name for p in self.givens]
        text = "".join(p for p in self._pieces() if isinstance(p, str))
        for placeholder in _PLACEHOLDER.finditer(text):
            if not placeholder.group(1) and placeholder.group(2) not in names:
                raise SymvibTypeError(f"template {self.name!r}: the statement names "
                                      f"{placeholder.group(2)!r}, not a parameter")

    # --- the numbers -------------------------------------------------------

    def parameters_si(self, student_id: str | int, *, seed: str = DEFAULT_SEED) -> dict:
        """The drawn values in SI units, ``{name: Rational}`` (what :attr:`solve` takes)."""
        shown = self.parameters(student_id, seed=seed)
        return {p.name: shown[p.name] * p.scale for p in self.givens}

    def parameters(self, student_id: str | int, *, seed: str = DEFAULT_SEED) -> dict:
        """The student's numbers, ``{name: Rational}``, in the units the question shows.

        Drawn from SHA-256 of (seed, student id, template name, attempt,
        parameter name); a draw that :attr:`admissible` refuses is made again
        with the next attempt number.

        Raises
        ------
        SymvibTypeError
            If the student id is empty or not text, or the seed is not text.
        VerificationError
            If no admissible draw is found in :data:`MAX_ATTEMPTS` attempts.

        Examples
        --------
        >>> from symvib.exercises import template
        >>> t = template("natural_frequency")
        >>> t.parameters("s001") == t.parameters("s001") != t.parameters("s002")
        True
        """
        student, seed = _student(student_id), _seed(seed)
        for attempt in range(MAX_ATTEMPTS):
            shown = {p.name: p.draw(_uniform(seed, student, self.name, str(attempt), p.name))
                     for p in self.givens}
            if self.admissible is None or self.admissible(
                    {p.name: shown[p.name] * p.scale for p in self.givens}):
                return shown
        raise VerificationError(f"template {self.name!r}: no admissible draw in "
                                f"{MAX_ATTEMPTS} attempts; widen its ranges")

    def answers(self, student_id: str | int, *, seed: str = DEFAULT_SEED) -> dict:
        """``{part name: exact SymPy value}`` in the units the question asks for.

        Raises
        ------
        VerificationError
            If a derived answer is not a finite real number (a defect of the template).
        """
        derived = self.solve(self.parameters_si(student_id, seed=seed))
        out = {}
        for part in self.parts:
            value = sp.sympify(derived[part.name]) / part.scale
            if value.free_symbols or not value.is_finite or value.is_extended_real is False:
                raise VerificationError(f"template {self.name!r}: the answer {part.name} "
                                        f"is {value}, not a finite real number")
            out[part.name] = value
        return out

    def part(self, name: str) -> Part:
        """The :class:`Part` called ``name``.

        Raises
        ------
        SymvibTypeError
            If the template has no such part (the message lists its parts).
        """
        for part in self.parts:
            if part.name == name:
                return part
        raise SymvibTypeError(f"template {self.name!r} has no part {name!r}; its parts are "
                              f"{', '.join(p.name for p in self.parts)}")

    # --- the text ----------------------------------------------------------

    def _pieces(self) -> tuple:
        return (self.statement,) if isinstance(self.statement, str) else tuple(self.statement)

    def _statement(self, values: Mapping, latex: bool) -> str:
        by_name = {p.name: p for p in self.givens}

        def fill(match):
            if match.group(1):
                symbol = sp.Symbol(match.group(2))
                return f"${symbol_latex(symbol)}$" if latex else inline_text(symbol)
            parameter = by_name[match.group(2)]
            value = values[parameter.name]
            return parameter.latex(value) if latex else parameter.text(value)

        pieces = []
        for piece in self._pieces():
            if not isinstance(piece, str):              # (text, LaTeX math) by hand
                pieces.append(f"${piece[1]}$" if latex else piece[0])
            elif not latex:
                pieces.append(_PLACEHOLDER.sub(fill, piece))
            else:
                last = 0
                for match in _PLACEHOLDER.finditer(piece):
                    pieces += [text_latex(piece[last:match.start()]), fill(match)]
                    last = match.end()
                pieces.append(text_latex(piece[last:]))
        return "".join(pieces)

    def question(self, student_id: str | int, *, seed: str = DEFAULT_SEED,
                 format: str = "text") -> str:
        """The problem for the student: statement and parts, as text, LaTeX or Markdown.

        Each part names the id its answer is graded under (``natural_frequency.omega_n``).
        Markdown (with ``$...$`` math) is for a notebook's cell.

        Raises
        ------
        SymvibTypeError
            If ``format`` is not one of :data:`FORMATS`.
        """
        if format not in FORMATS:
            raise SymvibTypeError(f"format must be one of {', '.join(map(repr, FORMATS))}, "
                                  f"got {format!r}")
        values = self.parameters(student_id, seed=seed)
        statement = self._statement(values, format != "text")
        letters = [chr(97 + i) for i in range(len(self.parts))]
        if format == "text":
            lines = [f"{self.title} ({self.lesson})", statement, "Find:"]
            lines += [f"  ({letter}) {part.text()}   [answer {self.name}.{part.name}]"
                      for letter, part in zip(letters, self.parts)]
            return "\n".join(lines)
        if format == "markdown":
            lines = [f"**{self.title}** ({self.lesson})", "", statement, "", "Find", ""]
            lines += [f"- ({letter}) {part.latex()} (answer `{self.name}.{part.name}`)"
                      for letter, part in zip(letters, self.parts)]
            return "\n".join(lines)
        items = [f"  \\item {part.latex()} \\hfill\\texttt{{{text_latex(self.name)}."
                 f"{text_latex(part.name)}}}" for part in self.parts]
        return "\n".join([statement, "", "Find", r"\begin{enumerate}", *items,
                          r"\end{enumerate}"])

    # --- checking ----------------------------------------------------------

    def check(self, student_id: str | int, part: str, answer, *,
              seed: str = DEFAULT_SEED, timeout: float | None = None) -> Verdict:
        """Check a student's answer to one part against their own numbers.

        Parameters
        ----------
        student_id : str
        part : str
            The part's name (``"omega_n"``).
        answer : str or SymPy expression
            The student's answer: a number (``"24.4"``) or an exact
            expression (``"sqrt(2500/4.2)"``), accepted within
            :attr:`tolerance`.

        Returns
        -------
        Verdict
            ``bool(verdict)`` and its explanation, from :func:`symvib.check`; for
            no answer (None or blank text), a verdict that is False with method
            ``"unanswered"`` (so a notebook's empty answer cell runs).

        Raises
        ------
        SymvibTypeError
            If the template has no such part.
        ParseError
            If the answer is not a formula.
        """
        asked = self.part(part)
        if answer is None or (isinstance(answer, str) and not answer.strip()):
            unit = f" in {unit_text(asked.unit)}" if asked.unit else ""
            return Verdict(False, "unanswered", f"No answer yet: type {asked.text().split(',')[0]}"
                                                f"{unit}, as a number or an exact expression.")
        reference = self.answers(student_id, seed=seed)[part]
        return checking.check(answer, reference, tolerance=self.tolerance, timeout=timeout)
