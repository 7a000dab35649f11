"""symvib.derive: the seed's steps, each relation checked against the model."""

import json

import pytest
import sympy as sp

import _shipped

from symvib import SDOF, DampingCase, models, omega_n, spring, t, zeta
from symvib.derivation import Derivation, Step, derive
from symvib.errors import SymvibTypeError
from symvib.srepr import from_srepr

m, c, k, g, Delta = models.m, models.c, models.k, models.g, models.Delta
x = models.x


def titles(derivation):
    return [step.title for step in derivation]


def test_fig3_follows_the_seed_order():
    """Forces → Newton → equilibrium (Eq. 5) → shift (Eq. 6) → Eq. 15 → ... → responses."""
    d = derive(models.damped())
    assert titles(d)[:5] == ["Forces on the free body", "Newton's second law",
                             "Static equilibrium", "Measured from static equilibrium",
                             "Equation of motion"]
    cites = [step.equation for step in d]
    assert cites.index("Eq. 5") < cites.index("Eq. 18") < cites.index("Eq. 19")
    assert [s.title for s in d if s.title.startswith("Free response")] == [
        "Free response, underdamped (0 < \u03b6 < 1)",
        "Free response, critically damped (\u03b6 = 1)",
        "Free response, overdamped (\u03b6 > 1)",
    ]


def test_fig3_relations_are_the_seed_equations():
    d = {step.title: step.relation for step in derive(models.damped())}
    assert d["Static equilibrium"] == sp.Eq(Delta, g * m / k)                    # Eq. 5
    shifted = d["Measured from static equilibrium"]
    assert sp.expand(shifted.lhs - shifted.rhs - (m * x.diff(t, 2) + c * x.diff(t) + k * x)) == 0
    assert d["Natural frequency"] == sp.Eq(omega_n, sp.sqrt(k / m))              # Eq. 7
    assert d["Damping ratio"] == sp.Eq(zeta, c / (2 * sp.sqrt(k * m)))           # Eq. 23
    assert d["Characteristic equation"] == sp.Eq(m * sp.Symbol("s")**2 + c * sp.Symbol("s") + k, 0)


@pytest.mark.parametrize("case", [DampingCase.UNDERDAMPED, DampingCase.CRITICALLY_DAMPED,
                                  DampingCase.OVERDAMPED])
def test_each_recorded_response_is_the_free_response(case):
    d = derive(models.damped(), x0=1, v0=0)
    step = next(s for s in d if s.title.startswith(f"Free response, {case.value}"))
    expected = SDOF(m, c, k).free_response(1, 0, case=case)
    assert step.relation == expected


def test_numeric_model_has_one_case():
    d = derive(SDOF(1, 2, 1), x0=1, v0=0)
    responses = [s for s in d if s.title.startswith("Free response")]
    assert [s.title for s in responses] == ["Free response, critically damped"]
    assert responses[0].relation.rhs == (t + 1) * sp.exp(-t)                    # Eq. 28


def test_json_reloads_to_equal_relations():
    d = derive(models.undamped())
    for original, saved in zip(d, json.loads(d.to_json())["steps"]):
        assert from_srepr(saved["srepr"]) == original.relation


def test_renderings_use_textbook_notation():
    d = derive(models.damped())
    latex = d.to_latex()
    assert latex.startswith("\\begin{align}") and "\\ddot{x}" in latex and "\\dot{x}" in latex
    assert "Derivative" not in d.to_text() and "\\frac{d" not in latex
    assert d.to_markdown().count("$$") == 2 * len(d)
    assert d._repr_latex_().startswith("$\\displaystyle \\begin{aligned}")


def test_derivation_is_immutable():
    d = derive(models.undamped())
    assert isinstance(d, Derivation) and isinstance(d[0], Step)
    with pytest.raises(AttributeError):
        d.title = "other"


@pytest.mark.parametrize("bad, message", [
    (dict(model="damped"), "derive needs a FreeBody or an SDOF, got str"),
    (dict(model=SDOF(1, 0, 1), z0=1), r"derive takes the initial conditions x0 and v0, got \['z0'\]"),
])
def test_bad_input(bad, message):
    model = bad.pop("model")
    with pytest.raises(SymvibTypeError, match=message):
        derive(model, **bad)


def test_forced_model_shows_the_steady_state_and_total_response():
    """Eqs. 29-36: the forced model's derivation goes on to X, φ, Eq. 35 and the total response."""
    body = models.forced()
    d = {step.title: step for step in derive(body, x0=0, v0=0)}
    state = body.sdof().steady_state()
    assert d["Steady-state amplitude"].relation.rhs == state.amplitude          # Eq. 31
    assert d["Steady-state amplitude"].equation == "Eq. 31"
    assert d["Phase lag"].relation.rhs == state.phase                           # Eq. 32
    assert d["Magnification factor"].equation == "Eq. 35"
    total = d["Total response, underdamped (0 < \u03b6 < 1)"].relation
    assert total == body.sdof().response(0, 0, case=DampingCase.UNDERDAMPED)


def test_unbalance_model_cites_eqs_38_to_41():
    cites = [step.equation for step in derive(models.unbalance())]
    for eq in ("Eq. 37", "Eq. 38", "Eq. 39", "Eq. 40", "Eq. 41"):
        assert eq in cites


def test_each_step_is_verified_before_it_is_recorded(monkeypatch):
    """A wrong shift of origin (Eq. 6) or standard form (Eq. 8) is refused, not recorded."""
    from symvib.body import FreeBody
    from symvib.errors import VerificationError

    wrong = FreeBody(m, x, [spring(2 * k, x)])
    monkeypatch.setattr(FreeBody, "about_equilibrium", lambda self: wrong)
    with pytest.raises(VerificationError, match="Measured from static equilibrium"):
        derive(models.undamped())
    monkeypatch.undo()
    monkeypatch.setattr(SDOF, "standard_form", lambda self, symbolic=False: sp.Eq(
        self.coordinate.diff(t, 2) + self.stiffness * self.coordinate, 0))
    with pytest.raises(VerificationError, match="Standard form"):
        derive(SDOF(m, c, k))


@pytest.mark.slow
@pytest.mark.parametrize("name", models.MODELS)
def test_every_shipped_model_fits_80_columns(name):
    """The text of every shipped model at 80 columns, matrices of several coordinates included
    (SymPy's own line wrap leaves a matrix row two columns past its limit)."""
    text = _shipped.file_derivation(name).to_text(width=80)
    assert max(len(line) for line in text.splitlines()) <= 80
