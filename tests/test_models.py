"""The lecture note's standard systems (Figs. 2, 3, 7, 10): one registry, the shipped model
files; each builds the FreeBody whose linear model is the lecture note's equation
(Eqs. 6, 16, 29, 37)."""

from dataclasses import replace

import pytest
import sympy as sp

from symvib import (SDOF, FreeBody, Force, Stability, ModelError, SymvibTypeError, coordinate, damper,
                    harmonic_force, models, spring, t, torsional_spring, weight)
from symvib.forces import g as forces_g
from symvib.modelfile import examples, load_model
from symvib.models import MODELS, StandardModel, get_model
from symvib.symbols import STANDARD_GRAVITY, g, is_angular

x = coordinate("x")
m, c, k, Delta, F0, w, M, e = sp.symbols("m c k Delta F_0 omega M e", positive=True)
xdd, xd = x.diff(t, 2), x.diff(t)

# name, figure, the lecture note's equation of motion  m x'' + c x' + k x = F(t)  as (lhs, rhs)
SEED = [
    ("undamped", "Fig. 2", m * xdd + k * x, 0),                                  # Eq. 6
    ("damped", "Fig. 3", m * xdd + c * xd + k * x, 0),                           # Eq. 16
    ("forced", "Fig. 7", m * xdd + c * xd + k * x, F0 * sp.sin(w * t)),          # Eq. 29
    ("harmonic", "Fig. 7", 4 * xdd + 32 * xd + 400 * x, 34 * sp.sin(5 * t)),     # Eq. 29
    ("unbalance", "Fig. 10", M * xdd + c * xd + k * x, m * e * w**2 * sp.sin(w * t)),  # Eq. 37
]

theta = coordinate("theta", angular=True)
l, a, d, J_G, R, G, J_p, L, k1, k2 = sp.symbols("l a d J_G R G J_p l k_1 k_2", positive=True)

#: The course's models beyond the lecture note's figures: name, the body as written, the
#: equilibrium the file linearizes about, and the linear model there (ωn² = k/m, Eq. 7).
COURSE = [
    ("compound_pendulum", FreeBody(J_G + m * d**2, theta, [Force("gravity", -m * g * d * sp.sin(theta))]), 0,
     SDOF(J_G + m * d**2, 0, m * g * d)),
    ("inverted_pendulum", FreeBody(m * l**2, theta, [Force("gravity", -m * g * l * sp.sin(theta))]), sp.pi,
     SDOF(m * l**2, 0, -m * g * l)),
    ("pendulum_spring", FreeBody(m * l**2, theta, [
        Force("gravity", -m * g * l * sp.sin(theta)),
        Force("spring", -k * a**2 * sp.sin(theta) * sp.cos(theta))]),
     0, SDOF(m * l**2, 0, m * g * l + k * a**2)),
    ("simple_pendulum", FreeBody(m * l**2, theta, [Force("gravity", -m * g * l * sp.sin(theta))]), 0,
     SDOF(m * l**2, 0, m * g * l)),
    ("springs_series", FreeBody(m, x, [replace(spring(k1 * k2 / (k1 + k2), x), label="springs in series")]), None,
     SDOF(m, 0, k1 * k2 / (k1 + k2))),
    ("torsional", FreeBody(m * R**2 / 2, theta, [replace(torsional_spring(G * J_p / l, theta), label="shaft")]), None,
     SDOF(m * R**2 / 2, 0, G * J_p / l)),
]

#: The bodies as symvib.models built them in Python before the files became the source.
BODIES = {
    "undamped": FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta)]),
    "damped": FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta), damper(c, x)]),
    "forced": FreeBody(m, x, [spring(k, x), damper(c, x), harmonic_force(F0, w)]),
    "harmonic": FreeBody(4, x, [spring(400, x), damper(32, x), harmonic_force(34, 5)]),
    "unbalance": FreeBody(M - m, x, [spring(k, x), damper(c, x)],
                          attached=[(m, x + e * sp.sin(w * t))]),
}


def test_models_are_the_shipped_model_files_in_figure_order():
    """Figs. 2, 3, 7, 10: one registry -- MODELS is the shipped examples, name for name."""
    assert list(MODELS)[:len(SEED)] == [name for name, *_ in SEED]
    assert list(MODELS) == list(examples())
    assert {name: entry.path for name, entry in MODELS.items()} == examples()
    assert {name: entry.figure for name, entry in MODELS.items()} == \
        {name: figure for name, figure, *_ in SEED} | {name: None for name, *_ in COURSE} \
        | {name: None for name in ("absorber", "chain_2dof", "quarter_car", "shear_building")}


@pytest.mark.parametrize("name, figure, lhs, rhs", SEED)
def test_eqs_6_16_29_37_model_sdof_is_the_seeds_equation(name, figure, lhs, rhs):
    """Fig. 2: m ẍ + kx = 0 (Eq. 6); Fig. 3: m ẍ + cẋ + kx = 0 (Eq. 16);
    Fig. 7: Eq. 29 (symbolic, and with numbers); Fig. 10: Eq. 37 — exactly, after sdof()."""
    entry = MODELS[name]
    assert isinstance(entry, StandardModel)
    assert entry.name == name and entry.figure == figure
    assert entry.title == load_model(entry.path).title
    body = entry.build()
    assert isinstance(body, FreeBody)
    model = body.sdof()
    assert model.homogeneous_lhs() == lhs
    assert model.forcing == rhs
    assert model.coordinate == x


@pytest.mark.parametrize("name", list(BODIES))
def test_each_function_returns_the_body_it_always_returned(name):
    """models.damped() etc. read from the files are the FreeBodies of the Python registry."""
    assert getattr(models, name)() == BODIES[name] == get_model(name).build()
    assert getattr(models, name)().equation_of_motion() == BODIES[name].equation_of_motion()


def test_harmonic_is_forced_with_the_files_numbers():
    """Eqs. 29-31: the harmonic model is Fig. 7 with m, c, k, F0, ω = 4, 32, 400, 34, 5."""
    entry = get_model("harmonic")
    assert entry.free_body(substitute=False) == models.forced()
    assert entry.free_body(keep=["k", "m"]) == FreeBody(
        m, x, [spring(k, x), damper(32, x), harmonic_force(34, 5)])
    assert models.harmonic().sdof().steady_state().amplitude == sp.Rational(1, 10)   # Eq. 31


@pytest.mark.parametrize(
    "name, expected",
    [
        ("undamped", SDOF(m, 0, k)),
        ("damped", SDOF(m, c, k)),
        ("forced", SDOF(m, c, k, F0 * sp.sin(w * t))),
        ("harmonic", SDOF(4, 32, 400, 34 * sp.sin(5 * t))),
        ("unbalance", SDOF(M, c, k, m * e * w**2 * sp.sin(w * t))),
    ],
)
def test_eqs_6_16_29_37_model_parameters(name, expected):
    """Eqs. 6, 16, 29, 37: mass, damping, stiffness and forcing of each model."""
    assert get_model(name).build().sdof() == expected


@pytest.mark.parametrize(
    "name, rhs",
    [
        ("undamped", m * g - k * (Delta + x)),
        ("damped", m * g - k * (Delta + x) - c * xd),
    ],
)
def test_eq5_hanging_models_carry_the_weight_and_the_static_deflection(name, rhs):
    """Eqs. 5-6: Figs. 2-3 hang under their weight: m ẍ = w − k(Δ + x) − ..., Δ = m g/k."""
    body = get_model(name).build()
    assert body.equation_of_motion() == sp.Eq(m * xdd, rhs)
    assert body.static_equilibrium() == {Delta: m * g / k}


def test_eq37_unbalance_model_masses():
    """Eq. 37 (Fig. 10): the non-rotating mass M − m at x, the eccentric m at x + e sin ωt."""
    body = get_model("unbalance").build()
    assert body.mass == M - m
    assert body.attached == ((m, x + e * sp.sin(w * t)),)
    assert body.total_mass == M


def test_the_module_symbols_are_the_ones_the_files_declare():
    """models.m, c, k, g, Delta, F0, M, e, omega, x are the symbols of the model files."""
    declared = {p.symbol for name, *_ in SEED for p in MODELS[name].model_file.parameters}
    ours = {models.m, models.c, models.k, models.g, models.Delta, models.F0, models.M,
            models.e, models.omega}
    assert ours == declared
    assert models.x == x == models.damped().x


def test_one_g():
    """Eq. 5: one g, the positive symbol of symvib.symbols, in the forces, models and files;
    its standard value 9.80665 m/s² is recorded exactly."""
    assert g == sp.Symbol("g", positive=True)
    assert forces_g is g and models.g is g
    assert weight(m).expr == m * g
    assert STANDARD_GRAVITY == sp.Rational(980665, 100000)
    assert {p.symbol for p in get_model("damped").model_file.parameters if p.symbol.name == "g"} \
        == {g}


def test_models_build_fresh_equal_bodies():
    """Figs. 2, 3, 7, 10: a build is a pure function: equal bodies every time."""
    for entry in MODELS.values():
        assert entry.build() == entry.build()


def test_get_model_returns_the_table_entry():
    """get_model(name) is MODELS[name]."""
    for name, entry in MODELS.items():
        assert get_model(name) is entry


@pytest.mark.parametrize(
    "name, error, match",
    [
        ("nope", ModelError,
         r"^no standard model named 'nope'; the standard models are undamped, damped, forced, "
         r"harmonic, unbalance, absorber, chain_2dof, compound_pendulum, inverted_pendulum, "
         r"pendulum_spring, quarter_car, shear_building, simple_pendulum, springs_series, "
         r"torsional \(see symvib models\)$"),
        ("Damped", ModelError, r"^no standard model named 'Damped' \(did you mean 'damped'\?\)"),
        ("harmonik", ModelError, r"named 'harmonik' \(did you mean 'harmonic'\?\)"),
        ("", ModelError, r"^no standard model named ''; "),
        (3, SymvibTypeError, r"a model name must be a string, got int 3"),
        (["damped"], SymvibTypeError, r"a model name must be a string, got list \['damped'\]"),
        (None, SymvibTypeError, r"a model name must be a string, got NoneType None"),
    ],
)
def test_get_model_errors(name, error, match):
    """An unknown name lists the choices; a non-string is a type error."""
    with pytest.raises(error, match=match):
        get_model(name)


@pytest.mark.parametrize("name, body, about, linear", COURSE, ids=[c[0] for c in COURSE])
def test_the_course_models_are_the_bodies_of_their_figures_linearized_as_the_file_says(
        name, body, about, linear):
    """Each file's body as written, and its linear model about the file's equilibrium (Eq. 7)."""
    entry = get_model(name)
    assert entry.figure is None
    assert entry.build(linearized=False) == body
    assert entry.model_file.linearize_about == about
    expected = body if about is None else body.linearized(about=about)
    assert entry.build() == expected
    got = entry.build().sdof()
    assert sp.simplify(got.natural_frequency**2 - linear.stiffness / linear.mass) == 0
    assert getattr(models, name)() == expected


@pytest.mark.parametrize("name, omega_n_squared", [
    ("simple_pendulum", g / l),
    ("compound_pendulum", m * g * d / (J_G + m * d**2)),
    ("pendulum_spring", (m * g * l + k * a**2) / (m * l**2)),
    ("torsional", 2 * G * J_p / (l * m * R**2)),
    ("springs_series", k1 * k2 / (m * (k1 + k2))),
])
def test_eq7_natural_frequencies_of_the_course_models(name, omega_n_squared):
    """Eq. 7, ωn² = k/m with the model's k_eff and J: exactly."""
    assert sp.simplify(getattr(models, name)().sdof().natural_frequency**2
                       - omega_n_squared) == 0


def test_the_inverted_pendulum_is_unstable_and_the_hanging_one_marginally_stable():
    assert models.inverted_pendulum().sdof().stability() is Stability.UNSTABLE
    assert models.simple_pendulum().sdof().stability() is Stability.MARGINALLY_STABLE
    assert models.inverted_pendulum(linearized=False) == models.simple_pendulum(linearized=False)
    assert models.simple_pendulum(linearized=False).equilibria() == [0, sp.pi]


def test_the_angular_models_are_on_an_angle():
    for name in ("compound_pendulum", "inverted_pendulum", "pendulum_spring", "simple_pendulum",
                 "torsional"):
        assert is_angular(getattr(models, name)().x) and models.theta == theta
