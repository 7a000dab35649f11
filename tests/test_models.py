"""The seed's standard systems (Figs. 2, 3, 7, 10): each builds a FreeBody whose
linear model is the seed's equation (Eqs. 6, 16, 29, 37)."""

import pytest
import sympy as sp

from symvib import SDOF, FreeBody, ModelError, SymvibTypeError, coordinate, t
from symvib.models import MODELS, StandardModel, get_model

x = coordinate("x")
m, c, k, g, Delta, F0, w, M, e = sp.symbols("m c k g Delta F_0 omega M e", positive=True)
xdd, xd = x.diff(t, 2), x.diff(t)

# name, figure, the seed's equation of motion  m x'' + c x' + k x = F(t)  as (lhs, rhs)
SEED = [
    ("undamped", "Fig. 2", m * xdd + k * x, 0),                                  # Eq. 6
    ("damped", "Fig. 3", m * xdd + c * xd + k * x, 0),                           # Eq. 16
    ("forced", "Fig. 7", m * xdd + c * xd + k * x, F0 * sp.sin(w * t)),          # Eq. 29
    ("unbalance", "Fig. 10", M * xdd + c * xd + k * x, m * e * w**2 * sp.sin(w * t)),  # Eq. 37
]


def test_models_are_the_seeds_four_systems():
    """Figs. 2, 3, 7, 10: the table holds exactly the seed's standard systems."""
    assert sorted(MODELS) == sorted(name for name, *_ in SEED)
    assert {name: entry.figure for name, entry in MODELS.items()} == \
        {name: figure for name, figure, *_ in SEED}


@pytest.mark.parametrize("name, figure, lhs, rhs", SEED)
def test_eqs_6_16_29_37_model_sdof_is_the_seeds_equation(name, figure, lhs, rhs):
    """Fig. 2: m ẍ + kx = 0 (Eq. 6); Fig. 3: m ẍ + cẋ + kx = 0 (Eq. 16);
    Fig. 7: Eq. 29; Fig. 10: Eq. 37 — exactly, after sdof()."""
    entry = MODELS[name]
    assert isinstance(entry, StandardModel)
    assert entry.name == name and entry.figure == figure and entry.title
    body = entry.build()
    assert isinstance(body, FreeBody)
    model = body.sdof()
    assert model.homogeneous_lhs() == lhs
    assert model.forcing == rhs
    assert model.coordinate == x


@pytest.mark.parametrize(
    "name, expected",
    [
        ("undamped", SDOF(m, 0, k)),
        ("damped", SDOF(m, c, k)),
        ("forced", SDOF(m, c, k, F0 * sp.sin(w * t))),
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
         r"no standard model named 'nope'; choose one of \['damped', 'forced', 'unbalance', "
         r"'undamped'\]"),
        ("Damped", ModelError, r"no standard model named 'Damped'"),
        ("", ModelError, r"no standard model named ''"),
        (3, SymvibTypeError, r"a model name must be a string, got int 3"),
        (["damped"], SymvibTypeError, r"a model name must be a string, got list \['damped'\]"),
        (None, SymvibTypeError, r"a model name must be a string, got NoneType None"),
    ],
)
def test_get_model_errors(name, error, match):
    """An unknown name lists the choices; a non-string is a type error."""
    with pytest.raises(error, match=match):
        get_model(name)
