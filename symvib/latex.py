"""Notation and rendering: how relations look in text, LaTeX and Markdown.

One notation everywhere: ``x`` for ``x(t)``, ẋ and ẍ for its derivatives
(``\\dot{x}``, ``\\ddot{x}`` in LaTeX), ω_n, ζ, ω_d, F_0, c_c as subscripted
symbols. Documents are complete LaTeX articles that compile with pdflatex.
"""

from __future__ import annotations

import functools
import re
import shutil

import sympy as sp
from sympy.printing.latex import LatexPrinter
from sympy.printing.pretty.pretty import PrettyPrinter
from sympy.printing.pretty.pretty_symbology import pretty_symbol
from sympy.printing.str import StrPrinter

from .forces import is_torsional
from .special import damped_cos, damped_sinc
from .symbols import is_angular, omega_n, rate, t, zeta

__all__ = [
    "display", "relation_latex", "relation_text", "inline_text", "text_latex", "unit_latex",
    "unit_text", "parameter_latex",
    "Prose", "derivation_latex", "derivation_markdown", "derivation_document",
    "THEORY_NOTE",
]

THEORY_NOTE = ("Equation numbers (Eq. N) refer to docs/theory.md, the theory page of the "
               "lecture note the project follows.")


def _rank(term: sp.Basic) -> int:
    """Where a term goes in a textbook sum: ẍ terms first, then ẋ, then k x, then the rest.

    Only a coordinate that is a factor of the term counts (``k x``, not ``k (Δ + x)``).
    """
    factors = sp.Mul.make_args(term)
    dotted = [f for f in factors if isinstance(f, _Dotted)]
    if any(f._order == 2 for f in dotted):
        return 0
    if dotted:
        return 1
    if any(getattr(f, "_coordinate", False) for f in factors):
        return 2
    return 3


_ZETA, _OMEGA_N = zeta, omega_n


def _textbook_factors(expr: sp.Mul):
    """The factors of a simple product in the textbook's order (2 ζ ωn ẋ, 2 ζ r), or None."""
    factors = expr.args
    simple = all(f.is_Number or f.is_NumberSymbol or isinstance(f, sp.Symbol) or (
        f.is_Pow and isinstance(f.base, sp.Symbol) and f.exp.is_Integer) for f in factors)
    if not simple or _ZETA not in factors:
        return None
    def key(f):
        if f.is_Number or f.is_NumberSymbol:
            return 0
        return {_ZETA: 1, _OMEGA_N: 2}.get(f, 3 + (_rank(f) < 3))
    return sorted(factors, key=key)


def _has_radical(expr: sp.Basic) -> bool:
    return any(p.exp.is_Rational and not p.exp.is_Integer for p in expr.atoms(sp.Pow))


class _TextbookOrder:
    """Print a sum as a textbook does: m ẍ + c ẋ + k x, then the other terms; ζ before ωn."""

    def _print_Mul(self, expr, *args, **kwargs):
        ordered = _textbook_factors(expr)
        if ordered is None:
            return super()._print_Mul(expr, *args, **kwargs)
        saved = self._settings["order"]
        self._settings["order"] = "none"
        try:
            return super()._print_Mul(sp.Mul(*ordered, evaluate=False), *args, **kwargs)
        finally:
            self._settings["order"] = saved

    def _as_ordered_terms(self, expr, order=None):
        terms = super()._as_ordered_terms(expr, order=order)
        if not any(_rank(term) < 2 for term in terms):        # Δ + x stays as SymPy has it
            return sorted(terms, key=lambda term: not _has_radical(expr)
                          and term.could_extract_minus_sign())
        # a stable sort: SymPy's order within a rank; in a sum without radicals positive terms
        # first (k - m ω², not -m ω² + k), while -c/(2m) + √(...) keeps the root's order
        return sorted(terms, key=lambda term: (
            _rank(term), not _has_radical(expr) and term.could_extract_minus_sign()))


    def _print_Heaviside(self, expr, exp=None):
        """The unit step as a textbook writes it, H(t - a): SymPy's θ would read as an angle."""
        shown = self._print(sp.Function("H")(expr.args[0]))
        return shown if exp is None else f"{shown}^{{{exp}}}"


class _Latex(_TextbookOrder, LatexPrinter):
    def _print_damped_cos(self, expr):
        """symvib.special's kernels as the lecture note writes them: e^{-σt} cos(ωd t),
        sin(ωd t)/ωd (Eq. 26), or cosh, sinh when σ > ωn (Eq. 27)."""
        return self._print(expr.rewrite(sp.cosh if (expr.args[0] - expr.args[1]).is_positive
                                        else sp.cos))

    _print_damped_sinc = _print_damped_cos

    def _print_Piecewise(self, expr):
        """The branch for ωn < σ (overdamped) shows its kernels as cosh and sinh."""
        def shown(e, c):
            over = {f: f.rewrite(sp.cosh) for f in e.atoms(damped_cos, damped_sinc)
                    if isinstance(c, sp.StrictLessThan) and (c.gts, c.lts) == f.args[:2]}
            return e.xreplace(over)
        return super()._print_Piecewise(
            sp.Piecewise(*[(shown(e, c), c) for e, c in expr.args], evaluate=False))


class _Pretty(_TextbookOrder, PrettyPrinter):
    pass


class _Inline(_TextbookOrder, StrPrinter):
    """One line of Unicode text: ωₙ² = k/m, √(k m), 2πζ."""

    def _print_Symbol(self, expr):
        return str(expr) if isinstance(expr, _Dotted) else pretty_symbol(expr.name)

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        shown = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Pow"])
        if exp == sp.S.Half:
            return f"\u221a{shown}" if base.is_Atom else f"\u221a({self._print(base)})"
        if exp in (2, 3):
            return shown + ("\u00b2" if exp == 2 else "\u00b3")
        return super()._print_Pow(expr, rational=rational)

    def _print_Mul(self, expr):
        shown = re.sub(r"\*(?=[A-Za-z]{2,}\()", " ", super()._print_Mul(expr))   # X sin(ωt)
        return re.sub(r"\*(?![0-9])", "", shown).replace("*", "\u00b7")

    def _print_exp(self, expr):
        return f"e^({self._print(expr.args[0])})"

    def _print_Relational(self, expr):
        op = {"==": "=", ">=": "\u2265", "<=": "\u2264", "!=": "\u2260"}.get(expr.rel_op,
                                                                           expr.rel_op)
        return f"{self._print(expr.lhs)} {op} {self._print(expr.rhs)}"

    def _print_Exp1(self, expr):
        return "e"

    def _print_Pi(self, expr):
        return "\u03c0"


def _coordinates(expr: sp.Basic) -> set:
    return {f for f in expr.atoms(sp.core.function.AppliedUndef) if f.args == (t,)}


@functools.lru_cache(maxsize=1024)
def _dotted_name(base: str, order: int) -> str:
    """The text form of ẋ or θ̈ (two runs of SymPy's pretty printer: kept per name)."""
    head = base.split("_", 1)[0]
    mark = "\u0308" if order == 2 else "\u0307"
    shown_head = sp.pretty(sp.Symbol(head), use_unicode=True)
    shown = sp.pretty(sp.Symbol(base), use_unicode=True)
    if not shown.startswith(shown_head):        # SymPy left the name as it is
        shown_head = shown
    return shown_head + mark + shown[len(shown_head):]


class _Dotted(sp.Symbol):
    """A displayed derivative such as ẋ or θ̈: prints as the textbook does.

    Its name is the text form (the dots on the letter, before any subscript:
    ẋ₁, θ̈); its LaTeX is ``\\dot{x}_{1}``, ``\\ddot{\\theta}``.
    """

    def __new__(cls, base: str, order: int):
        obj = super().__new__(cls, _dotted_name(base, order))
        obj._base, obj._order = base, order
        return obj

    def __getnewargs__(self):
        return (self._base, self._order)

    def _latex(self, printer) -> str:
        head = self._base.split("_", 1)[0]
        whole, top = printer._print(sp.Symbol(self._base)), printer._print(sp.Symbol(head))
        accent = "ddot" if self._order == 2 else "dot"
        if not whole.startswith(top):
            return f"\\{accent}{{{whole}}}"
        return f"\\{accent}{{{top}}}{whole[len(top):]}"


def display(expr: sp.Basic) -> sp.Basic:
    """Replace ``x(t)`` and its time derivatives by the symbols x, ẋ, ẍ for display.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> theta, x1 = coordinate("theta"), coordinate("x_1")
    >>> print(sp.latex(display(theta.diff(t, 2))), sp.latex(display(x1.diff(t))))
    \\ddot{\\theta} \\dot{x}_{1}
    >>> print(sp.pretty(display(theta.diff(t, 2)), use_unicode=True))
    θ̈
    """
    functions = _coordinates(expr)
    mapping = {}
    for f in functions:
        name = f.func.__name__
        mapping[rate(f, 2)] = _Dotted(name, 2)
        mapping[rate(f)] = _Dotted(name, 1)
    mapping2 = {f: _Coordinate(f.func.__name__) for f in functions}
    return _replaced(_replaced(expr, mapping), mapping2)


def _replaced(expr: sp.Basic, mapping: dict) -> sp.Basic:
    """``expr.xreplace(mapping)``, its relations (in tuples too) rebuilt as written: an
    evaluated Eq asks SymPy's assumptions whether its sides are equal, which costs most of
    the time of printing a derivation."""
    if isinstance(expr, sp.core.relational.Relational):
        return expr.func(_replaced(expr.lhs, mapping), _replaced(expr.rhs, mapping),
                         evaluate=False)
    if isinstance(expr, sp.Tuple):
        return sp.Tuple(*(_replaced(a, mapping) for a in expr.args))
    return expr.xreplace(mapping)


class _Coordinate(sp.Symbol):
    """A displayed coordinate x for x(t); equal to ``Symbol(name)`` in everything but rank."""

    _coordinate = True


def relation_latex(expr: sp.Basic) -> str:
    """LaTeX of a relation in textbook notation: ``\\dot{x}``, ``\\ddot{x}``, ``x``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> x = coordinate("x")
    >>> m, k = sp.symbols("m k", positive=True)
    >>> relation_latex(sp.Eq(m * x.diff(t, 2) + k * x, 0))
    'm \\\\ddot{x} + k x = 0'
    """
    return _Latex().doprint(display(expr))


def relation_text(expr: sp.Basic, *, width: int | None = None) -> str:
    """Unicode pretty text of a relation in textbook notation, broken to ``width`` columns.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> x = coordinate("x")
    >>> F, k = sp.symbols("F k", positive=True)
    >>> print(relation_text(sp.Eq(F - k * x, 0)))
    F - k⋅x = 0
    """
    columns = width or shutil.get_terminal_size((80, 24)).columns
    shown, limit = display(expr), columns
    for _ in range(3):      # SymPy's wrap may leave a row of a matrix past the limit ("⎤ ↪")
        printer = _Pretty({"use_unicode": True, "wrap_line": True, "num_columns": limit})
        lines = [line.rstrip() for line in printer.doprint(shown).splitlines()]
        over = max(map(len, lines), default=0) - columns
        if over <= 0 or limit - over < 20:
            break
        limit -= over
    return "\n".join(lines)


def inline_text(expr: sp.Basic) -> str:
    """One line of Unicode text for a short relation, for prose: ``ωₙ² = k/m``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import omega_n
    >>> k, m = sp.symbols("k m", positive=True)
    >>> inline_text(sp.Eq(omega_n**2, k / m, evaluate=False))
    'ωₙ² = k/m'
    """
    return _Inline().doprint(display(expr))


class Prose:
    """A sentence of words and mathematics, rendered as text and as LaTeX.

    Parts are strings (words) or SymPy objects (mathematics, set in math
    mode in LaTeX); a pair ``(text, latex)`` gives both renderings by hand.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import omega_n
    >>> k, m = sp.symbols("k m", positive=True)
    >>> p = Prose("The square of ", omega_n, " is ", k / m, ".")
    >>> p.text
    'The square of ωₙ is k/m.'
    >>> p.latex
    'The square of $\\\\omega_{n}$ is $\\\\frac{k}{m}$.'
    """

    def __init__(self, *parts) -> None:
        text, latex = [], []
        for part in parts:
            if isinstance(part, str):
                text.append(part)
                latex.append(text_latex(part))
            elif isinstance(part, tuple):
                text.append(part[0])
                latex.append(f"${part[1]}$")
            else:
                text.append(inline_text(part))
                latex.append(f"${relation_latex(part)}$")
        self.text, self.latex = "".join(text), "".join(latex)


_SUPERSCRIPTS = str.maketrans("\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207b",
                              "0123456789-")
_UNIT_WORD = re.compile(r"([A-Za-z\u00b5\u03bc\u03a9]+)([\u2070\u00b9\u00b2\u00b3\u2074-\u2079\u207b]+"
                        r"|\^-?\d+)?")


def unit_latex(unit: str) -> str:
    r"""A unit as LaTeX math, upright with thin spaces: ``\mathrm{kg\,m^{2}}``.

    Examples
    --------
    >>> unit_latex("kg m^2"), unit_latex("N·s/m"), unit_latex("m/s²")
    ('\\mathrm{kg\\,m^{2}}', '\\mathrm{N\\,s/m}', '\\mathrm{m/s^{2}}')
    """
    def word(match):
        power = match.group(2) or ""
        power = power.lstrip("^").translate(_SUPERSCRIPTS)
        name = match.group(1).replace("\u00b5", "\\mu ").replace("\u03bc", "\\mu ")
        name = name.replace("\u03a9", "\\Omega ")
        return name + (f"^{{{power}}}" if power else "")

    shown = _UNIT_WORD.sub(word, unit.strip())
    shown = re.sub(r"\s*[\u00b7*]\s*|\s+", r"\\,", shown)
    return f"\\mathrm{{{shown}}}"


_GREEK = {
    "ζ": r"\zeta", "ω": r"\omega", "φ": r"\phi", "ψ": r"\psi", "π": r"\pi", "Δ": r"\Delta",
    "τ": r"\tau", "σ": r"\sigma", "β": r"\beta", "δ": r"\delta", "Σ": r"\Sigma",
}
_MARKS = {"₀": "_0", "₁": "_1", "₂": "_2", "ₙ": "_n", "ₜ": "_t", "π": r"\pi", "ẋ": r"\dot{x}", "ẍ": r"\ddot{x}", "²": "^2", "³": "^3", "−": "-", "≥": r"\geq",
          "≤": r"\leq", "<": "<", ">": ">", "|": "|", "≈": r"\approx", "≠": r"\neq", "·": r"\cdot", "√": r"\surd "}
_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
            "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\^{}"}


def text_latex(text: str) -> str:
    r"""Plain text (with Greek letters and marks like ζ, ωn, ẋ, ²) as LaTeX text.

    Special characters are escaped; Greek letters and marks become inline math,
    so the result compiles with pdflatex without Unicode setup.

    Examples
    --------
    >>> text_latex("ζ = c/c_c, ωn² = k/m")
    '$\\zeta$ = c/c\\_c, $\\omega$n$^2$ = k/m'
    """
    out = []
    for char in text:
        if char in _GREEK:
            out.append(f"${_GREEK[char]}$")
        elif char in _MARKS:
            out.append(f"${_MARKS[char]}$")
        elif char in _SPECIAL:
            out.append(_SPECIAL[char])
        elif ord(char) < 128:
            out.append(char)
        else:
            out.append("?")
    return re.sub(r"\$\$", "", "".join(out))


def unit_text(unit: str) -> str:
    """A unit as a textbook prints it in plain text: ``kg·m²``, ``N·s/m``.

    Examples
    --------
    >>> unit_text("kg m^2"), unit_text("N*s/m"), unit_text("m/s²")
    ('kg·m²', 'N·s/m', 'm/s²')
    """
    up = str.maketrans("0123456789-", "\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207b")
    shown = re.sub(r"\^(-?\d+)", lambda m: m.group(1).translate(up), unit.strip())
    return re.sub(r"\s*\*\s*|\s+", "\u00b7", shown)


def parameter_latex(symbol: sp.Symbol, value=None, unit: str | None = None,
                    description: str | None = None) -> str:
    r"""One parameter as a line of LaTeX text: ``$k = 50\,\mathrm{N/m}$, spring stiffness``.

    Examples
    --------
    >>> import sympy as sp
    >>> parameter_latex(sp.Symbol("J"), None, "kg m^2", "moment of inertia")
    '$J$ (in $\\mathrm{kg\\,m^{2}}$), moment of inertia'
    >>> parameter_latex(sp.Symbol("k_t"), 50, "N m/rad")
    '$k_{t} = 50\\,\\mathrm{N\\,m/rad}$'
    """
    name = sp.latex(symbol)
    if value is not None:
        text = f"${name} = {sp.latex(sp.sympify(value))}"
        text += (f"\\,{unit_latex(unit)}$" if unit else "$")
    else:
        text = f"${name}$" + (f" (in ${unit_latex(unit)}$)" if unit else "")
    return text + (f", {text_latex(description)}" if description else "")


def _shown(step) -> str:
    """The step's relation as LaTeX, with its decimal and unit when it has one."""
    shown = relation_latex(step.relation)
    approximation = getattr(step, "approximation", None)
    return shown if approximation is None else f"{shown} {approximation.latex()}"


def derivation_latex(derivation) -> str:
    """An ``align`` environment, one numbered, labelled line per step."""
    rows = []
    for number, step in enumerate(derivation.steps, 1):
        tag = f"\\text{{{text_latex(step.title)}}}"
        rows.append(f"  {_shown(step)} && {tag} \\label{{eq:step{number}}}")
    return "\\begin{align}\n" + " \\\\\n".join(rows) + "\n\\end{align}"


def derivation_markdown(derivation, *, heading: str | None = None,
                        parameters: list[str] | None = None) -> str:
    """Markdown with one ``$$`` block per step, for notebooks and READMEs.

    ``heading`` (the model's title and figure) and ``parameters`` (one line of
    Markdown each) come first when given.
    """
    parts = [f"# {heading}", ""] if heading else []
    if parameters:
        parts += ["Parameters:", "", *(f"- {p}" for p in parameters), ""]
    parts += [f"## {derivation.title}", "", f"*{THEORY_NOTE}*", ""]
    for number, step in enumerate(derivation.steps, 1):
        cite = f" ({step.equation})" if step.equation else ""
        parts += [f"**{number}. {step.title}**{cite}. {step.justification_tex}", "",
                  f"$$ {_shown(step)} $$", ""]
    return "\n".join(parts)


def _turns(model) -> bool:
    """Whether the free body turns: on an angle, or held by torsional elements."""
    return is_angular(model.x) or any(is_torsional(f) for f in model.forces)


def _force_items(model) -> list[str]:
    forces = getattr(model, "forces", None)
    if forces is None:
        return []
    name = "M" if _turns(model) else "F"
    items = [f"\\item {text_latex(f.label.capitalize())}: ${name} = {relation_latex(f.expr)}$"
             for f in forces]
    for mass, position in getattr(model, "attached", ()):
        items.append(f"\\item Attached mass ${sp.latex(mass)}$ at "
                     f"${relation_latex(position)}$")
    return items


def derivation_document(derivation, *, title: str | None = None,
                        parameters: list[str] | None = None) -> str:
    """A complete LaTeX article of the derivation; compiles with pdflatex.

    It holds the title, the parameters (lines of LaTeX text, when given), the
    free body's forces (for a FreeBody), one numbered displayed equation per
    step with its justification and the lecture note's equation, and long
    relations broken across lines by ``breqn``.
    """
    heading = text_latex(title or derivation.title)
    lines = [
        r"\documentclass[11pt]{article}",
        r"\usepackage{amsmath,amssymb}",
        r"\usepackage[margin=2.2cm]{geometry}",
        r"\usepackage{breqn}",
        f"\\title{{{heading}}}",
        r"\author{derived by symvib}",
        r"\date{}",
        r"\begin{document}",
        r"\maketitle",
    ]
    if parameters:
        lines += [r"\section*{Parameters}", r"\begin{itemize}",
                  *(f"\\item {p}" for p in parameters), r"\end{itemize}"]
    items = _force_items(derivation.model)
    if items:
        lines += [r"\section*{Free body}",
                  f"{'Moments' if _turns(derivation.model) else 'Forces'} on the body, "
                  f"each positive along ${relation_latex(derivation.model.x)}$:",
                  r"\begin{itemize}", *items, r"\end{itemize}"]
    lines += [r"\section*{Derivation}", text_latex(THEORY_NOTE), ""]
    for number, step in enumerate(derivation.steps, 1):
        cite = f" ({text_latex(step.equation)})" if step.equation else ""
        lines += [
            f"\\paragraph{{{number}. {text_latex(step.title)}{cite}.}} {step.justification_tex}",
            f"\\begin{{dmath}}[label={{eq:step{number}}}]",
            _shown(step),
            r"\end{dmath}",
        ]
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"
