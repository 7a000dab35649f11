"""Rendering: textbook notation, and LaTeX documents that compile with pdflatex."""

import subprocess

import pytest
import sympy as sp

import _shipped

from symvib import SDOF, coordinate, models, t
from symvib.derivation import derive
from symvib.latex import display, relation_latex, text_latex

x = coordinate("x")
m, c, k = sp.symbols("m c k", positive=True)


@pytest.mark.parametrize("expr, expected", [
    (sp.Eq(m * x.diff(t, 2) + c * x.diff(t) + k * x, 0), r"m \ddot{x} + c \dot{x} + k x = 0"),
    (sp.Eq(k * x + c * x.diff(t) + m * x.diff(t, 2), sp.Symbol("F")),
     r"m \ddot{x} + c \dot{x} + k x = F"),
    (sp.Eq(x, sp.exp(-t)), r"x = e^{- t}"),
    (sp.Symbol("omega_n") * sp.Symbol("zeta"), r"\omega_{n} \zeta"),
    (sp.Symbol("F_0") / sp.Symbol("c_c"), r"\frac{F_{0}}{c_{c}}"),
])
def test_relation_latex_uses_textbook_notation(expr, expected):
    assert relation_latex(expr) == expected


def test_display_shows_dots_in_text():
    assert sp.pretty(display(m * x.diff(t, 2) + k * x), use_unicode=True) == "k\u22c5x + m\u22c5x\u0308"


@pytest.mark.parametrize("text, expected", [
    ("0 < ζ < 1", r"0 $<$ $\zeta$ $<$ 1"),
    ("ωn² = k/m", r"$\omega$n$^2$ = k/m"),
    ("50% & c_c {x} #1 $", r"50\% \& c\_c \{x\} \#1 \$"),
    ("a\\b ~ ^", r"a\textbackslash{}b \textasciitilde{} \^{}"),
])
def test_text_latex_escapes_and_maps_greek(text, expected):
    assert text_latex(text) == expected


@pytest.mark.parametrize("name", sorted(models.MODELS))
def test_document_of_each_seed_model_compiles(name, tmp_path, pdflatex):
    """to_document() of every shipped model compiles with pdflatex, without errors."""
    source = _shipped.derivation(name).to_document()
    assert source.startswith(r"\documentclass") and source.rstrip().endswith(r"\end{document}")
    (tmp_path / "doc.tex").write_text(source)
    done = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", "doc.tex"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout[-2000:]
    assert (tmp_path / "doc.pdf").stat().st_size > 1000
    assert "Missing character" not in (tmp_path / "doc.log").read_text(errors="replace")


def test_document_lists_the_forces_and_cites_the_lecture_note():
    """Steps cite "Eq. N"; the document says once that the numbers are docs/theory.md's."""
    source = derive(models.damped()).to_document()
    assert r"\item Weight: $F = g m$" in source
    assert r"\item Spring: $F = - k \left(\Delta + x\right)$" in source
    assert r"\item Damper: $F = - c \dot{x}$" in source
    assert r"\paragraph{3. Static equilibrium (Eq. 5).}" in source
    assert r"\begin{dmath}[label={eq:step3}]" in source
    assert "seed" not in source and source.count("docs/theory.md") == 1


def test_document_of_an_sdof_has_no_force_list():
    source = derive(SDOF(1, 2, 1), x0=1, v0=0).to_document(title="Critical damping")
    assert r"\section*{Free body}" not in source and r"\title{Critical damping}" in source
