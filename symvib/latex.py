"""Notation and rendering: how relations look in text, LaTeX and Markdown.

One notation everywhere: ``x`` for ``x(t)``, ẋ and ẍ for its derivatives
(``\\dot{x}``, ``\\ddot{x}`` in LaTeX), ω_n, ζ, ω_d, F_0, c_c as subscripted
symbols. Documents are complete LaTeX articles that compile with pdflatex.
"""

from __future__ import annotations

import re

import sympy as sp

from .symbols import t

__all__ = [
    "display", "relation_latex", "text_latex",
    "derivation_latex", "derivation_markdown", "derivation_document",
]


def _coordinates(expr: sp.Basic) -> set:
    return {f for f in expr.atoms(sp.core.function.AppliedUndef) if f.args == (t,)}


class _Dotted(sp.Symbol):
    """A displayed derivative such as ẋ or θ̈: prints as the textbook does.

    Its name is the text form (the dots on the letter, before any subscript:
    ẋ₁, θ̈); its LaTeX is ``\\dot{x}_{1}``, ``\\ddot{\\theta}``.
    """

    def __new__(cls, base: str, order: int):
        head = base.split("_", 1)[0]
        mark = "\u0308" if order == 2 else "\u0307"
        shown_head = sp.pretty(sp.Symbol(head), use_unicode=True)
        shown = sp.pretty(sp.Symbol(base), use_unicode=True)
        if not shown.startswith(shown_head):        # SymPy left the name as it is
            shown_head = shown
        obj = super().__new__(cls, shown_head + mark + shown[len(shown_head):])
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
        mapping[f.diff(t, 2)] = _Dotted(name, 2)
        mapping[f.diff(t)] = _Dotted(name, 1)
    shown = expr.xreplace(mapping)
    return shown.xreplace({f: sp.Symbol(f.func.__name__) for f in functions})


def relation_latex(expr: sp.Basic) -> str:
    """LaTeX of a relation in textbook notation: ``\\dot{x}``, ``\\ddot{x}``, ``x``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> x = coordinate("x")
    >>> m, k = sp.symbols("m k", positive=True)
    >>> relation_latex(sp.Eq(m * x.diff(t, 2) + k * x, 0))
    'k x + m \\\\ddot{x} = 0'
    """
    shown = display(expr)
    return sp.latex(shown)


_GREEK = {
    "ζ": r"\zeta", "ω": r"\omega", "φ": r"\phi", "ψ": r"\psi", "π": r"\pi", "Δ": r"\Delta",
    "τ": r"\tau", "σ": r"\sigma", "β": r"\beta", "δ": r"\delta", "Σ": r"\Sigma",
}
_MARKS = {"ẋ": r"\dot{x}", "ẍ": r"\ddot{x}", "²": "^2", "³": "^3", "−": "-", "≥": r"\geq",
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


def derivation_latex(derivation) -> str:
    """An ``align`` environment, one numbered, labelled line per step."""
    rows = []
    for number, step in enumerate(derivation.steps, 1):
        tag = f"\\text{{{text_latex(step.title)}}}"
        rows.append(f"  {relation_latex(step.relation)} && {tag} \\label{{eq:step{number}}}")
    return "\\begin{align}\n" + " \\\\\n".join(rows) + "\n\\end{align}"


def derivation_markdown(derivation) -> str:
    """Markdown with one ``$$`` block per step, for notebooks and READMEs."""
    parts = [f"## {derivation.title}", ""]
    for number, step in enumerate(derivation.steps, 1):
        cite = f" ({step.equation})" if step.equation else ""
        parts += [f"**{number}. {step.title}**{cite}: {step.justification}", "",
                  f"$$ {relation_latex(step.relation)} $$", ""]
    return "\n".join(parts)


def _force_items(model) -> list[str]:
    forces = getattr(model, "forces", None)
    if forces is None:
        return []
    items = [f"\\item {text_latex(f.label.capitalize())}: $F = {relation_latex(f.expr)}$"
             for f in forces]
    for mass, position in getattr(model, "attached", ()):
        items.append(f"\\item Attached mass ${sp.latex(mass)}$ at "
                     f"${relation_latex(position)}$")
    return items


def derivation_document(derivation, *, title: str | None = None) -> str:
    """A complete LaTeX article of the derivation; compiles with pdflatex.

    It holds the title, the free body's forces (for a FreeBody), one numbered
    displayed equation per step with its justification and seed equation, and
    long relations broken across lines by ``breqn``.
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
    items = _force_items(derivation.model)
    if items:
        lines += [r"\section*{Free body}",
                  r"Forces on the body, each positive along $x$:",
                  r"\begin{itemize}", *items, r"\end{itemize}"]
    lines.append(r"\section*{Derivation}")
    for number, step in enumerate(derivation.steps, 1):
        cite = f" (seed {text_latex(step.equation)})" if step.equation else ""
        lines += [
            f"\\paragraph{{{number}. {text_latex(step.title)}}}{cite}. "
            f"{text_latex(step.justification)}.",
            f"\\begin{{dmath}}[label={{eq:step{number}}}]",
            relation_latex(step.relation),
            r"\end{dmath}",
        ]
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"
