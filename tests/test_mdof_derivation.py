"""The derivation for several coordinates: each step checked independently, every rendering."""

import json
import os
import re
import shutil
import subprocess

import pytest
import sympy as sp

from symvib import (
    MDOF, EnergyModel, FreeBody, ModelError, System, SymvibTypeError, coordinate, damper, derive,
    harmonic_force, omega, spring, t,
)
from symvib import models
from symvib.cli import main
from symvib.mdof_derivation import mdof_rows
from symvib.modelfile import example_path, load_model

x1, x2 = coordinate("x_1"), coordinate("x_2")
m, k, k1, k2, m1, m2, F0, W = sp.symbols("m k k_1 k_2 m_1 m_2 F_0 Omega", positive=True)
MDOF_MODELS = ["chain_2dof", "absorber", "quarter_car", "shear_building"]


def steps(model, **ic):
    return {step.title: step for step in derive(model, **ic)}


def test_the_chain_derivation_step_by_step():
    """Two masses m, three springs k: every relation against a hand derivation."""
    chain = System([FreeBody(m, x1, [spring(k, x1), spring(k, x1 - x2)]),
                    FreeBody(m, x2, [spring(k, x2)])])
    d = steps(chain, x0=[1, 0], v0=[0, 0])
    law = d["Newton's second law, body 2"].relation
    assert sp.expand(law.lhs - law.rhs - (m * x2.diff(t, 2) + k * x2 - k * (x1 - x2))) == 0
    assert d["Mass matrix"].relation.rhs == sp.diag(m, m)
    assert d["Stiffness matrix"].relation.rhs == sp.Matrix([[2 * k, -k], [-k, 2 * k]])
    # det(K − ω²M) = (2k − mω²)² − k², by hand
    expanded = d["Frequency equation, expanded"].relation
    assert sp.expand(expanded.lhs - ((2 * k - m * omega**2)**2 - k**2)) == 0
    det = d["Frequency equation"].relation.lhs
    assert sp.expand(det.doit() - expanded.lhs) == 0
    assert d["Natural frequency 1"].relation.rhs == sp.sqrt(k / m)
    assert sp.simplify(d["Natural frequency 2"].relation.rhs - sp.sqrt(3 * k / m)) == 0
    half = 1 / sp.sqrt(2 * m)
    assert sp.simplify(d["Mode shape 1"].relation.rhs - sp.Matrix([half, half])) == sp.zeros(2, 1)
    assert sp.simplify(d["Mode shape 2"].relation.rhs - sp.Matrix([half, -half])) == sp.zeros(2, 1)
    assert d["Orthogonality, mass"].relation.rhs == sp.eye(2)
    # x(0) = (1, 0): x₁ = (cos ω₁t + cos ω₂t)/2, x₂ = (cos ω₁t − cos ω₂t)/2
    w1, w2 = sp.sqrt(k / m), sp.sqrt(3 * k / m)
    got = [d[f"Free response, coordinate {i}"].relation.rhs for i in (1, 2)]
    want = [(sp.cos(w1 * t) + sp.cos(w2 * t)) / 2, (sp.cos(w1 * t) - sp.cos(w2 * t)) / 2]
    for g, e in zip(got, want):
        assert sp.simplify(g - e) == 0


def test_the_free_response_step_satisfies_the_equations_and_initial_conditions():
    d = {step.title: step for step in load_model(example_path("chain_2dof")).derive()}
    model = models.chain_2dof().mdof()
    x = sp.Matrix([d[f"Free response, coordinate {i}"].relation.rhs for i in (1, 2)])
    residual = model.M * x.diff(t, 2) + model.K * x
    assert residual.applyfunc(sp.simplify) == sp.zeros(2, 1)
    assert x.subs(t, 0) == sp.Matrix([sp.Rational(1, 100), 0])
    assert x.diff(t).subs(t, 0).applyfunc(sp.simplify) == sp.zeros(2, 1)


def test_a_damped_chain_cites_the_damped_free_responses():
    """Rayleigh dampers beside the springs (C = 0.02 K): each modal coordinate is a damped
    free response (Eqs. 25-28), 2ζᵢωᵢ = 0.02 ωᵢ²; without dampers it is Eq. 10's."""
    c = sp.Rational(2)
    damped = System([FreeBody(1, x1, [spring(100, x1), spring(100, x1 - x2), damper(c, x1),
                                      damper(c, x1 - x2)]),
                     FreeBody(1, x2, [spring(100, x2), damper(c, x2)])])
    d = steps(damped, x0=[sp.Rational(1, 100), 0], v0=[0, 0])
    assert {d[f"Free response, coordinate {i}"].equation for i in (1, 2)} == {"Eqs. 25-28"}
    first = d["Modal equation 1"].relation.lhs
    q1 = first.atoms(sp.Function).pop()
    assert sp.expand(first - (q1.diff(t, 2) + 2 * q1.diff(t) + 100 * q1)) == 0
    undamped = System([FreeBody(1, x1, [spring(100, x1), spring(100, x1 - x2)]),
                       FreeBody(1, x2, [spring(100, x2)])])
    d = steps(undamped, x0=[sp.Rational(1, 100), 0], v0=[0, 0])
    assert {d[f"Free response, coordinate {i}"].equation for i in (1, 2)} == {"Eq. 10"}


def test_the_absorber_derivation_finds_the_anti_resonance_by_hand():
    """H₁₁ = (k₂ − m₂ω²)/det: zero at ω = sqrt(k₂/m₂); the main mass stands still."""
    system = System([FreeBody(m1, x1, [spring(k1, x1), spring(k2, x1 - x2),
                                       harmonic_force(F0, W)]),
                     FreeBody(m2, x2, [])])
    d = steps(system)
    assert d["Anti-resonance"].relation.rhs == sp.sqrt(k2) / sp.sqrt(m2)
    H = d["Receptance of the first coordinate"].relation.rhs
    by_hand = (k2 - m2 * omega**2) / ((k1 + k2 - m1 * omega**2) * (k2 - m2 * omega**2) - k2**2)
    assert sp.simplify(H - by_hand) == 0
    shipped = steps(models.absorber())
    assert shipped["Steady-state amplitude, coordinate 1"].relation.rhs == 0
    assert shipped["Steady-state amplitude, coordinate 2"].relation.rhs == sp.Rational(1, 10)
    assert "Free response, coordinate 1" not in shipped        # forced, no initial conditions given


def test_the_energy_route_derives_the_same_matrices():
    v1, v2 = x1.diff(t), x2.diff(t)
    energy = EnergyModel(m * (v1**2 + v2**2) / 2, k * x1**2 / 2 + k * (x1 - x2)**2 / 2
                         + k * x2**2 / 2, [x1, x2])
    d = derive(energy)
    assert d.title == "Derivation from the energies"
    titles = [s.title for s in d]
    assert titles[:4] == ["Kinetic energy", "Potential energy", "Lagrange's equation, coordinate 1",
                          "Lagrange's equation, coordinate 2"]
    newton = steps(models.chain_2dof())
    assert {s.title: s for s in d}["Stiffness matrix"].relation.rhs.subs(k, 100) == \
        newton["Stiffness matrix"].relation.rhs


def test_an_mdof_derives_from_its_matrices_and_a_building_shows_its_roots():
    d = derive(MDOF([[1, 0], [0, 1]], None, [[2, -1], [-1, 2]]))
    assert d.title == "Derivation for the model"
    assert {s.title: s for s in d}["Natural frequency 2"].relation.rhs == sp.sqrt(3)
    building = steps(models.shear_building())
    exact = models.shear_building().mdof().natural_frequencies()
    for i, w in enumerate(exact, 1):
        shown = building[f"Natural frequency {i}"].relation.rhs
        assert abs(float(shown) - float(w)) < 1e-8
    assert "Free response, coordinate 1" not in building       # roots of a cubic: left to numbers


def test_bad_input_to_the_mdof_derivation_is_named():
    with pytest.raises(ModelError, match=r"x0 must be a list of 2 values, one per coordinate, "
                                         r"got 1"):
        derive(models.chain_2dof(), x0=1)
    with pytest.raises(SymvibTypeError, match=r"mdof_rows needs a System, an MDOF or an "
                                              r"EnergyModel of several coordinates, got int"):
        mdof_rows(3)
    symbolic = models.shear_building(3)
    with pytest.raises(ModelError, match=r"factor of degree 3 in ω²"):
        derive(symbolic)


@pytest.mark.parametrize("name", MDOF_MODELS)
def test_every_justification_is_a_sentence_with_its_math_in_math_mode(name):
    for step in derive(models.get_model(name).build()):
        assert step.justification[0].isupper() and step.justification.endswith("."), step.title
        words = re.sub(r"\$[^$]*\$", "", step.justification_tex)
        for leak in ("_", "^", "sqrt(", "**", "ᵀ", "Φ", "⁻"):
            assert leak not in words, (step.title, step.justification_tex)


@pytest.mark.parametrize("fmt", ["text", "latex", "markdown", "json"])
def test_the_command_derives_a_model_of_several_coordinates(fmt, capsys):
    assert main(["derive", "chain_2dof", "--format", fmt]) == 0
    out = capsys.readouterr().out
    if fmt == "json":
        data = json.loads(out)
        assert data["model"]["title"] == "Two masses and three springs between two walls"
        assert [s["title"] for s in data["steps"]][2] == "Matrix form"
    elif fmt == "text":
        assert "Frequency equation" in out and "ω₂ = 10⋅√3" in out
    else:
        assert r"\left[\begin{matrix}" in out


@pytest.fixture
def pdftotext():
    """pdftotext (poppler-utils), which .ci/run installs: required in CI."""
    found = shutil.which("pdftotext")
    if found is None and os.environ.get("CI"):
        pytest.fail("pdftotext is required in CI")
    if found is None:
        pytest.skip("pdftotext is not installed (Debian: poppler-utils)")
    return found


@pytest.mark.slow
@pytest.mark.parametrize("name", MDOF_MODELS)
def test_the_pdf_of_each_model_of_several_coordinates(name, tmp_path, pdflatex, pdftotext):
    target = tmp_path / f"{name}.pdf"
    assert main(["derive", name, "--pdf", "-o", str(target)]) == 0
    text = subprocess.run([pdftotext, str(target), "-"], capture_output=True, text=True,
                          check=True).stdout
    assert "Frequency equation" in text and "Mode shape 1" in text
    for leak in ("?", "sqrt(", "**", "Derivative"):
        assert leak not in text, (name, leak)
    assert load_model(example_path(name)).heading() in text.replace("\n", " ")
