"""Derivations that read like a textbook page: prose from the model, textbook names, the PDF."""

import os
import re
import shutil
import subprocess

import pytest
import sympy as sp

import _shipped

from symvib import SDOF, coordinate, derive, models, omega_d, omega_n, t, zeta
from symvib.body import FreeBody
from symvib.forces import torsional_damper, torsional_spring
from symvib.latex import (
    Prose,
    inline_text,
    parameter_latex,
    relation_latex,
    unit_latex,
    unit_text,
)
from symvib.modelfile import example_path, load_model
from symvib.symbols import r

theta = coordinate("theta", angular=True)
J, k_t, c_t = sp.symbols("J k_t c_t", positive=True)
m, c, k = models.m, models.c, models.k


def torsional() -> FreeBody:
    return FreeBody(J, theta, [torsional_spring(k_t, theta), torsional_damper(c_t, theta)])


def steps(model, **initial):
    return {step.title: step for step in derive(model, **initial)}


def outside_math(latex: str) -> str:
    return re.sub(r"\$[^$]*\$", "", latex)


def _model(name: str):
    """A shipped model by name, or the torsional body; built in the test, not at collection
    (some build pint's unit registry, which every xdist worker would pay)."""
    return torsional() if name == "torsional_body" else models.get_model(name).build()


@pytest.mark.parametrize("name", [*models.MODELS, "torsional_body"])
def test_every_justification_is_a_sentence_with_its_math_in_math_mode(name):
    """Capital first, full stop last; no `_`, `^`, `sqrt(` or "seed" outside math in LaTeX."""
    for step in (derive(_model(name)) if name == "torsional_body" else _shipped.derivation(name)):
        assert step.justification[0].isupper() and step.justification.endswith("."), step.title
        words = outside_math(step.justification_tex)
        for leak in ("_", "^", "sqrt(", "seed", "**"):
            assert leak not in words, (step.title, step.justification_tex)
        assert step.justification_tex.count("$") % 2 == 0


def test_a_torsional_model_speaks_of_moments_and_the_moment_of_inertia():
    d = steps(torsional())
    assert d["Moments on the free body"].relation.lhs == sp.Symbol("M_net")
    eom = d["Equation of motion"].justification
    assert eom == ("The torsional equation of motion is linear with constant coefficients: the "
                   "mass moment of inertia J, the torsional damping cₜ and the torsional "
                   "stiffness kₜ.")
    assert d["Natural frequency"].justification == (
        "The undamped torsional natural frequency is the square root of the torsional "
        "stiffness over the mass moment of inertia, ωₙ² = kₜ/J.")
    assert d["Natural frequency"].relation == sp.Eq(omega_n, sp.sqrt(k_t / J))        # Eq. 7
    assert "force" not in " ".join(s.justification for s in d.values())
    assert r"$\theta(0) = x_{0}$ and $\dot{\theta}(0) = v_{0}$" in \
        d["Free response, underdamped (0 < \u03b6 < 1)"].justification_latex


def test_a_translational_model_speaks_of_forces_and_the_mass():
    d = steps(models.damped())
    assert d["Newton's second law"].justification == (
        "The mass m times the acceleration x\u0308 equals the sum of the forces.")
    assert d["Standard form"].justification == (
        "Divide by the mass m and write c/m = 2ζωₙ and k/m = ωₙ² (Eqs. 7 and 23).")
    assert relation_latex(d["Standard form"].relation) == (
        r"\ddot{x} + 2 \zeta \omega_{n} \dot{x} + \omega_{n}^{2} x = 0")


def test_the_equation_of_motion_reads_m_x_dd_plus_c_x_d_plus_k_x():
    """Eq. 15 in the textbook's order, in LaTeX and in text."""
    eom = steps(models.forced())["Equation of motion"].relation
    assert relation_latex(eom) == r"m \ddot{x} + c \dot{x} + k x = F_{0} \sin{\left(\omega t \right)}"
    assert inline_text(eom) == "mx\u0308 + cx\u0307 + kx = F\u2080 sin(\u03c9t)"


def test_the_standard_form_is_in_zeta_and_omega_n():
    """Eq. 8: ẍ + 2ζωn ẋ + ωn² x = F/m, with ζ and ωn as their own steps (Eqs. 7, 23)."""
    x = models.x
    d = steps(models.forced())
    F0, w = sp.symbols("F_0 omega", positive=True)
    assert d["Standard form"].relation == sp.Eq(
        x.diff(t, 2) + 2 * zeta * omega_n * x.diff(t) + omega_n**2 * x, F0 * sp.sin(w * t) / m)
    assert d["Damping ratio"].relation == sp.Eq(zeta, c / (2 * sp.sqrt(k * m)))          # Eq. 23


def test_damped_frequency_decrement_and_quality_factor_where_there_is_damping():
    """Eq. 25 ωd; δ = 2πζ/√(1 − ζ²) and Q = 1/(2ζ) only for a damped model."""
    d = steps(models.damped())
    assert sp.simplify(d["Damped natural frequency"].relation.rhs
                       - sp.sqrt(k / m) * sp.sqrt(1 - c**2 / (4 * k * m))) == 0
    assert d["Damped natural frequency"].relation.lhs == omega_d
    assert d["Logarithmic decrement"].relation.rhs == 2 * sp.pi * zeta / sp.sqrt(1 - zeta**2)
    assert d["Quality factor"].relation.rhs == 1 / (2 * zeta)
    undamped = steps(models.undamped())
    for title in ("Damped natural frequency", "Logarithmic decrement", "Quality factor"):
        assert title not in undamped


def test_each_damping_case_states_its_condition():
    d = steps(models.damped())
    assert d["Damping case, underdamped"].relation == sp.Lt(c, 2 * sp.sqrt(k) * sp.sqrt(m))
    assert d["Damping case, overdamped"].justification.startswith(
        "The model is overdamped when ζ > 1, that is when the damping is above")
    single = steps(SDOF(1, 2, 1), x0=1, v0=0)["Damping case"]
    assert single.justification == "The model is critically damped since ζ = 1."


def test_forced_curves_are_in_r_and_zeta_alone():
    """Eqs. 35-36 and Eq. 40 (in M X/(m e)) as the lecture note prints them."""
    radical = sp.sqrt((1 - r**2)**2 + (2 * zeta * r)**2)
    forced = steps(models.forced())
    assert forced["Magnification factor"].relation.rhs == 1 / radical                 # Eq. 35
    assert forced["Phase lag, nondimensional"].relation.rhs == sp.atan2(2 * zeta * r, 1 - r**2)
    unbalance = steps(models.unbalance())["Unbalance ratio"].relation                 # Eq. 40
    M, e, m_e = sp.Symbol("M", positive=True), sp.Symbol("e", positive=True), models.m
    assert unbalance.rhs == r**2 / radical
    assert unbalance.lhs == M * sp.Symbol("X") / (m_e * e)
    assert "sqrt" not in forced["Magnification factor"].justification


@pytest.mark.parametrize("unit, latex, text", [
    ("kg m^2", r"\mathrm{kg\,m^{2}}", "kg·m²"),
    ("N·s/m", r"\mathrm{N\,s/m}", "N·s/m"),
    ("m/s²", r"\mathrm{m/s^{2}}", "m/s²"),
    ("N m/rad", r"\mathrm{N\,m/rad}", "N·m/rad"),
    ("m⁴", r"\mathrm{m^{4}}", "m⁴"),
    ("m^-1", r"\mathrm{m^{-1}}", "m⁻¹"),
])
def test_units_as_a_textbook_prints_them(unit, latex, text):
    assert unit_latex(unit) == latex and unit_text(unit) == text


def test_parameters_are_symbols_in_math_mode():
    assert parameter_latex(sp.Symbol("k_t"), 50, "N m/rad", "shaft") == (
        r"$k_{t} = 50\,\mathrm{N\,m/rad}$, shaft")
    assert parameter_latex(sp.Symbol("theta")) == r"$\theta$"


def test_prose_renders_words_and_math_both_ways():
    p = Prose("With ", sp.Eq(omega_n**2, k / m, evaluate=False), " and 50% ",
              ("x(0)", "x(0)"), ".")
    assert p.text == "With ωₙ² = k/m and 50% x(0)."
    assert p.latex == r"With $\omega_{n}^{2} = \frac{k}{m}$ and 50\% $x(0)$."


def test_text_is_wrapped_to_the_width():
    d = derive(models.unbalance())
    for width in (60, 100):
        assert max(len(line) for line in d.to_text(width=width).splitlines()) <= width


# --------------------------------------------------------------------------- the PDF

@pytest.fixture
def pdftotext():
    """The path of pdftotext: skipped when it is missing locally, a failure in CI."""
    found = shutil.which("pdftotext")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("pdftotext is required in CI (.ci/run installs poppler-utils)")
        pytest.skip("pdftotext is not installed (Debian: poppler-utils)")
    return found


def _pdf_text(pdflatex, pdftotext, source: str, where) -> str:
    (where / "doc.tex").write_text(source, encoding="utf-8")
    done = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", "doc.tex"],
                          cwd=where, capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stdout[-2000:]
    subprocess.run([pdftotext, "-enc", "UTF-8", "doc.pdf", "doc.txt"], cwd=where, check=True,
                   timeout=60)
    return (where / "doc.txt").read_text(encoding="utf-8")


LEAKS = ("\u02c6", "sqrt(", "_0", "omega", "zeta", "Derivative", "seed", "?", "**")


def _document(name: str) -> str:
    if name != "torsional_body":           # a FreeBody built in Python, not a model file
        return load_model(example_path(name)).to_document()
    parameters = [parameter_latex(J, None, "kg m^2", "mass moment of inertia of the disc"),
                  parameter_latex(k_t, None, "N m/rad", "torsional stiffness of the shaft"),
                  parameter_latex(c_t, None, "N m s/rad", "torsional damping")]
    return derive(torsional()).to_document(title="Torsional pendulum", parameters=parameters)


@pytest.mark.parametrize("name", [*models.MODELS, "torsional_body"])
def test_the_pdf_reads_like_a_textbook_page(name, pdflatex, pdftotext, tmp_path):
    """No source leaks into the PDF of any shipped model, nor of a torsional one."""
    source = _document(name)
    assert "\\mathrm{kg\\,m^{2}}" in source or name != "torsional_body"
    text = _pdf_text(pdflatex, pdftotext, source, tmp_path)
    for leak in LEAKS:
        assert leak not in text, (name, leak, text[max(text.find(leak) - 200, 0):][:400])
    lowercase = re.search(r"[a-z0-9)]\. [a-z]{2,} [a-z]{2,}", text)     # "(Eq. 5). at rest"
    assert lowercase is None, (name, lowercase and lowercase.group())
    assert "Equation numbers (Eq. N) refer to docs/theory.md" in text
    if name in ("torsional", "torsional_body"):
        assert "Moments on the free body" in text and "mass moment of inertia" in text


def test_a_body_keeps_its_own_inertia_and_stiffness():
    """The shipped disc on a shaft: J = m R²/2 and k_t = G J_p/l stay as the body has them (Eq. 15),
    not the equation multiplied through by 2 l (R²lm on θ̈, 2GJₚ on θ)."""
    d = steps(models.get_model("torsional").build())
    assert d["Newton's second law for rotation"].justification.startswith(
        "The mass moment of inertia R²m/2 times the angular acceleration")
    assert d["Equation of motion"].justification == (
        "The torsional equation of motion is linear with constant coefficients: the mass moment "
        "of inertia R²m/2 and the torsional stiffness GJₚ/l.")
