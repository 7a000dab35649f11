"""The derivation's steps before the lecture note's: equivalent stiffness, linearization,
dry friction and hysteretic damping (each relation checked against a hand derivation)."""

import pytest
import sympy as sp

from symvib import (SDOF, CoulombDamped, FreeBody, coordinate, derive, dry_friction,
                    equivalent_stiffness, spring, t, torsional_spring, weight)
from symvib.errors import ModelError, NonlinearModelError, SymvibTypeError, UnsupportedForcingError
from symvib.modelfile import example_path, load_model, read_model

m, g, l, k1 = sp.symbols("m g l k_1", positive=True)
x = coordinate("x")
theta = coordinate("theta", angular=True)


def _step(derivation, title):
    found = [step for step in derivation if step.title == title]
    assert found, f"no step {title!r} in {[s.title for s in derivation]}"
    return found[0]


# --- equivalent stiffness ---------------------------------------------------------------

SERIES_FILE = """
[model]
title = "Thomson 2-2: a second spring in series"
mass = "m"
[symbols]
m = "positive"
k_1 = "positive"
[[forces]]
kind = "spring"
label = "springs in series"
stiffness = { series = ["k_1", "k_1/3"] }
"""


def test_thomson_2_2_a_second_spring_in_series_halves_fn_through_the_model_file():
    """Thomson 2-2: k_2 = k_1/3 in series halves fn; the derivation shows the equivalent
    stiffness k = 1/(1/k_1 + 3/k_1) = k_1/4 before Newton's law (Eq. 7)."""
    derivation = read_model(SERIES_FILE).derive()
    titles = [step.title for step in derivation]
    assert titles.index("Equivalent stiffness") < titles.index("Newton's second law")
    step = _step(derivation, "Equivalent stiffness")
    assert step.relation == sp.Eq(sp.Symbol("k_eq"), k1 / 4)   # by hand: k1 (k1/3)/(4 k1/3)
    assert "1/k_eq = 1/k₁ + 3/k₁" in step.justification
    assert "series" in step.justification
    wn = _step(derivation, "Natural frequency").relation.rhs
    assert sp.simplify(wn - sp.sqrt(k1 / m) / 2) == 0       # half the single spring's


def test_the_equivalent_stiffness_with_values_ends_in_the_number():
    """series(300, 600) = 300·600/900 = 200 N/m, shown as k = definition = formula = 200."""
    model = read_model(SERIES_FILE.replace('m = "positive"', 'm = { value = 2 }').replace(
        'k_1 = "positive"', 'k_1 = { value = 300 }\nk_2 = { value = 600 }').replace(
        '"k_1/3"', '"k_2"'))
    step = _step(model.derive(), "Equivalent stiffness")
    k_2 = sp.Symbol("k_2", positive=True)
    assert step.relation.rhs == k1 * k_2 / (k1 + k_2)
    value = _step(model.derive(), "Equivalent stiffness, value")
    assert value.relation == sp.Eq(sp.Symbol("k_eq"), 200)
    assert "k₁ = 300" in value.justification and "k₂ = 600" in value.justification
    assert _step(model.derive(), "Natural frequency").relation.rhs == 10   # sqrt(200/2)


def test_a_cantilever_water_tank_shows_3EI_over_l_cubed():
    """Rao 2.1: the tank on a cantilever column, k = 3 E I / l³, ωn² = 3 E I/(m l³)."""
    E, I = sp.symbols("E I", positive=True)
    body = FreeBody(m, x, [spring(equivalent_stiffness("cantilever", E=E, I=I, l=l), x)])
    derivation = derive(body)
    step = _step(derivation, "Equivalent stiffness")
    assert step.relation == sp.Eq(sp.Symbol("k_eq"), 3 * E * I / l**3)
    assert "P l³/(3 E I)" in step.justification
    assert sp.simplify(_step(derivation, "Natural frequency").relation.rhs**2
                       - 3 * E * I / (m * l**3)) == 0


def test_nested_elements_and_several_springs_are_numbered():
    """(k1 ∥ k2) in series with k3, and a second plain element: k_eq1, k_eq2."""
    k2, k3 = sp.symbols("k_2 k_3", positive=True)
    inner = equivalent_stiffness("parallel", k1, k2)
    outer = equivalent_stiffness("series", inner, k3)
    assert sp.simplify(outer.formula - (k1 + k2) * k3 / (k1 + k2 + k3)) == 0
    body = FreeBody(m, x, [spring(outer, x), spring(equivalent_stiffness("cut_spring", k=k3,
                                                                            fraction=sp.S(1) / 2), x)])
    rows = [step for step in derive(body) if step.title.startswith("Equivalent stiffness")]
    assert [row.relation.lhs for row in rows] == [sp.Symbol("k_eq1"), sp.Symbol("k_eq2")]
    assert rows[1].relation.rhs == 2 * k3                       # half a spring: twice as stiff


def test_the_shipped_shaft_is_a_torsional_equivalent_stiffness():
    """The disc on a shaft: k_t = G J/l, spoken of as a torsional stiffness."""
    step = _step(load_model(example_path("torsional")).derive(), "Equivalent stiffness")
    G, J_p = sp.symbols("G J_p", positive=True)
    assert step.relation.lhs == sp.Symbol("k_eq")
    assert step.relation.rhs == G * J_p / l
    assert "torsional stiffness" in step.justification


def test_a_weighed_spring_keeps_its_element_when_measured_from_equilibrium():
    """A hanging mass on springs in series: the static deflection step and the element both."""
    k2 = sp.Symbol("k_2", positive=True)
    Delta = sp.Symbol("Delta", positive=True)
    body = FreeBody(m, x, [weight(m, g), spring(equivalent_stiffness("series", k1, k2), x,
                                                offset=Delta)])
    assert body.about_equilibrium().forces[0].equivalent is body.forces[1].equivalent
    derivation = derive(body)
    assert _step(derivation, "Static equilibrium").relation.rhs == sp.simplify(
        g * m * (k1 + k2) / (k1 * k2))
    assert _step(derivation, "Equivalent stiffness")


def test_a_torsional_spring_takes_an_element():
    G, J = sp.symbols("G J", positive=True)
    moment = torsional_spring(equivalent_stiffness("shaft", G=G, J=J, l=l), theta)
    assert moment.expr == -G * J * theta / l and moment.equivalent.name == "shaft"


@pytest.mark.parametrize("call, match", [
    (lambda: equivalent_stiffness("springy", k1), "unknown element 'springy'"),
    (lambda: equivalent_stiffness("series", k=k1), "takes stiffnesses as arguments"),
    (lambda: equivalent_stiffness("cantilever", k1), "takes its parts by name"),
    (lambda: equivalent_stiffness("cantilever", E=1, I=1), "stiffness.cantilever"),
])
def test_a_wrong_element_is_named(call, match):
    with pytest.raises(SymvibTypeError, match=match):
        call()


def test_an_element_refuses_what_its_stiffness_refuses():
    with pytest.raises(ModelError, match="length l must be positive"):
        equivalent_stiffness("cantilever", E=1, I=1, l=-2)


# --- linearization ----------------------------------------------------------------------

def test_the_pendulum_is_derived_from_sin_theta_to_sqrt_g_over_l():
    """The simple pendulum: equilibria 0 and π, -m g l sin θ ≈ -m g l θ, ωn = sqrt(g/l)."""
    derivation = load_model(example_path("simple_pendulum")).derive()
    titles = [step.title for step in derivation]
    assert titles[:2] == ["Moments on the free body", "Newton's second law for rotation"]
    assert _step(derivation, "Newton's second law for rotation").relation.rhs.has(sp.sin)
    theta_e = sp.Symbol("theta_e")
    assert _step(derivation, "Equilibria").relation == sp.Tuple(
        sp.Eq(theta_e, 0), sp.Eq(theta_e, sp.pi))
    expansion = _step(derivation, "Linearized gravity")
    by_hand = sp.series(-m * g * l * sp.sin(sp.Symbol("u")), sp.Symbol("u"), 0, 2).removeO()
    assert expansion.relation == sp.Eq(sp.Symbol("M_gravity"), by_hand.subs(sp.Symbol("u"), theta))
    assert "sin(θₑ + θ)" in expansion.justification and "order θ²" in expansion.justification
    linear = _step(derivation, "Linearized equation of motion").relation
    assert linear == sp.Eq(m * l**2 * theta.diff(t, 2), -m * g * l * theta)
    assert _step(derivation, "Natural frequency").relation.rhs == sp.sqrt(g) / sp.sqrt(l)
    assert titles.index("Equilibria") < titles.index("Linearized equation of motion") < \
        titles.index("Equation of motion")


def test_the_inverted_pendulum_linearized_about_pi_is_unstable_and_said_so():
    """About π: sin(π + θ) = -sin θ, the moment +m g l θ, a growing free response."""
    body = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)]).linearized(about=sp.pi)
    derivation = derive(body, x0=sp.Symbol("theta_0"), v0=0)
    expansion = _step(derivation, "Linearized F1")
    assert expansion.relation == sp.Eq(sp.Symbol("F1"), m * g * l * theta)
    assert "= glm sin(θ)" in expansion.justification
    assert _step(derivation, "Stability")
    growing = _step(derivation, "Free response, growing").relation.rhs
    assert sp.simplify((growing - sp.Symbol("theta_0") * sp.cosh(sp.sqrt(g / l) * t)).rewrite(sp.exp)) == 0


def test_a_linear_body_has_no_linearization_steps():
    derivation = derive(FreeBody(m, x, [spring(k1, x)]))
    assert not [s for s in derivation if s.title in ("Equilibria", "Linearized equation of motion")]


# --- dry friction -----------------------------------------------------------------------

def test_a_body_with_dry_friction_takes_the_coulomb_route():
    """m x'' + k x = -μ m g sign(x'): decay 4 μ m g / k per cycle; stop at rest (x0 = 10 F/k)."""
    mu = sp.Symbol("mu", positive=True)
    body = FreeBody(m, x, [spring(k1, x), dry_friction(mu * m * g, x)])
    assert body.coulomb_damped() == CoulombDamped(m, k1, mu * m * g)
    derivation = derive(body, x0=10 * mu * m * g / k1, v0=0)
    assert _step(derivation, "Decay per cycle").relation.rhs == 4 * mu * m * g / k1
    assert _step(derivation, "Stop time").relation.rhs == 5 * sp.pi * sp.sqrt(m / k1)
    assert _step(derivation, "Rest position").relation.rhs == 0


def test_dry_friction_is_refused_by_sdof_with_the_way_to_its_model():
    body = FreeBody(m, x, [spring(k1, x), dry_friction(2, x)])
    with pytest.raises(NonlinearModelError, match=r"coulomb_damped\(\)"):
        body.sdof()


@pytest.mark.parametrize("forces, match", [
    ([spring(k1, x)], "no friction element"),
    ([spring(k1, x), dry_friction(1, x), -sp.Symbol("c", positive=True) * x.diff(t)],
     "without viscous damping"),
    ([spring(k1, x), dry_friction(1, x), sp.sin(t)], "without a load"),
])
def test_coulomb_damped_names_what_it_cannot_hold(forces, match):
    with pytest.raises(ModelError, match=match):
        FreeBody(m, x, forces).coulomb_damped()


def test_a_friction_force_must_be_positive():
    with pytest.raises(ModelError, match="friction force F must be positive"):
        dry_friction(-1, x)


# --- hysteretic damping -----------------------------------------------------------------

def test_the_hysteretic_derivation_gives_the_textbook_amplitude_and_c_eq():
    """k = 400, m = 1, F0 = 10 at ω = ωn = 20, β = 1/20: X = F0/(k β) = 1/2, φ = π/2,
    c_eq = β k/ω = 1 (by hand)."""
    model = SDOF(1, 0, 400, 10 * sp.sin(20 * t), loss_factor=sp.Rational(1, 20))
    derivation = derive(model)
    assert derivation.title == "Derivation for the hysteretic model"
    assert _step(derivation, "Steady-state amplitude").relation.rhs == sp.Rational(1, 2)
    assert _step(derivation, "Phase lag").relation.rhs == sp.pi / 2
    assert _step(derivation, "Equivalent viscous damping").relation.rhs == 1


def test_the_hysteretic_derivation_takes_one_harmonic():
    model = SDOF(1, 0, 400, sp.sin(20 * t) + sp.sin(30 * t), loss_factor=sp.Rational(1, 20))
    with pytest.raises(UnsupportedForcingError, match="one harmonic force"):
        derive(model)


def test_a_numeric_magnification_step_reads_x_over_the_static_deflection():
    """Eq. 35 for numbers: X/δ_st = 1/√(...) with δ_st = F0/k stated, not 200 X/17 = ..."""
    d = {step.title: step for step in load_model(example_path("harmonic")).derive().steps}
    relation = d["Magnification factor"].relation
    delta, X = sp.Symbol("delta_st"), sp.Symbol("X")
    assert relation.lhs == X / delta
    assert {s.name for s in relation.rhs.free_symbols} == {"r", "zeta"}
    assert "δₛₜ = 17/200" in d["Magnification factor"].justification


@pytest.mark.parametrize("mass, said", [(4, "c_c = 2·4ωₙ."), (1, "c_c = 2ωₙ."),
                                        (sp.Symbol("m", positive=True), "c_c = 2mωₙ.")])
def test_critical_damping_is_said_as_2_m_omega_n_with_the_models_mass(mass, said):
    """Eq. 22 with the mass written: 2·4·ωn for m = 4 (not the folded 8ωn), 2ωn for m = 1."""
    step = next(s for s in derive(SDOF(mass, 1, 4)).steps if s.title == "Critical damping")
    assert step.justification.endswith(said)
    assert step.relation.rhs == 2 * sp.sqrt(4 * mass)
