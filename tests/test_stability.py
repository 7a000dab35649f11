"""Stability (issue: the stability chapter): SDOF.stability(), unstable models accepted and
derived, their free responses checked like every other (Eqs. 18-28 by root structure)."""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from symvib import (
    SDOF, DampingCase, IndeterminateStabilityError, derive, ModelError, Stability, UnstableModelError,
    t,
)
from symvib.damping import cases_to_build, root_case

m, c, k, g, l = sp.symbols("m c k g l", positive=True)


@pytest.mark.parametrize("model, expected", [
    (SDOF(m, c, k), Stability.STABLE),
    (SDOF(2, 1, 8), Stability.STABLE),
    (SDOF(m, 0, k), Stability.MARGINALLY_STABLE),           # ±i ωn
    (SDOF(m, c, 0), Stability.MARGINALLY_STABLE),           # a root at 0: settles elsewhere
    (SDOF(m, 0, 0), Stability.UNSTABLE),                    # x0 + v0 t
    (SDOF(m * l**2, 0, -m * g * l), Stability.UNSTABLE),    # the inverted pendulum
    (SDOF(1, -c, k), Stability.UNSTABLE),                   # negative damping (self-excited)
    (SDOF(1, -1, -1), Stability.UNSTABLE),
], ids=str)
def test_stability_from_the_signs_of_c_and_k(model, expected):
    assert model.stability() is expected


def test_stability_from_values():
    c_any, k_any = sp.Symbol("c", real=True), sp.Symbol("k", real=True)
    model = SDOF(1, c_any, k_any)
    assert model.stability({"c": 1, "k": 4}) is Stability.STABLE
    assert model.stability({"c": -1, "k": 4}) is Stability.UNSTABLE
    with pytest.raises(IndeterminateStabilityError,
                       match=r"cannot decide the stability: the sign of the damping c and the "
                             r"stiffness k is not known"):
        model.stability()


def test_an_unstable_model_has_no_damping_case():
    with pytest.raises(UnstableModelError, match=r"the model is unstable .*see SDOF.stability\(\)"):
        SDOF(1, 0, -4).damping_case()
    with pytest.raises(UnstableModelError, match=r"case='overdamped' was asked for, but the "
                                                 r"model is unstable .* the form of the "
                                                 r"underdamped one"):
        SDOF(1, -1, 4).free_response(1, 0, case="overdamped")
    assert isinstance(UnstableModelError("x"), ModelError)


def test_a_known_non_positive_mass_stays_an_error():
    with pytest.raises(ModelError, match="mass must be positive, got -1"):
        SDOF(-1, 1, 1)


def vanishes(expr) -> bool:
    """Whether ``expr`` is exactly zero: its expansion is (cheap), or it simplifies to zero."""
    return sp.expand(expr) == 0 or sp.simplify(expr) == 0


@pytest.mark.parametrize("damping, stiffness, form", [
    (0, -4, DampingCase.OVERDAMPED),              # e^{±2t}
    (-1, 4, DampingCase.UNDERDAMPED),             # a growing oscillation
    (-4, 4, DampingCase.CRITICALLY_DAMPED),       # (A + Bt) e^{2t}
    (-5, 4, DampingCase.OVERDAMPED),              # e^{t}, e^{4t}
    (1, -6, DampingCase.OVERDAMPED),              # e^{2t}, e^{-3t}
])
def test_unstable_free_responses_are_verified_and_grow(damping, stiffness, form):
    """Each by the root structure of Eq. 18: substituted into the ODE, meeting x(0), x'(0),
    and against solve_ivp at rtol 1e-11."""
    model = SDOF(1, damping, stiffness)
    assert root_case(model) is form and cases_to_build(model) == [(form, sp.true)]
    x0, v0 = sp.Rational(1, 10), sp.Rational(1, 5)
    response = model.free_response(x0, v0).rhs
    velocity = sp.diff(response, t)
    assert vanishes(velocity.diff(t) + damping * velocity + stiffness * response)
    assert vanishes(response.subs(t, 0) - x0)
    assert vanishes(velocity.subs(t, 0) - v0)
    assert vanishes(response - model.free_response(x0, v0, method="dsolve").rhs)
    times = np.linspace(0, 8, 81)
    solution = solve_ivp(lambda _, y: [y[1], -damping * y[1] - stiffness * y[0]], (0, 8),
                         [float(x0), float(v0)], t_eval=times, rtol=1e-12, atol=1e-14,
                         method="DOP853")
    exact = sp.lambdify(t, response, "numpy")(times)
    assert np.allclose(solution.y[0], exact, rtol=1e-9, atol=1e-12)
    assert np.abs(exact[-20:]).max() > 10 * abs(float(x0))     # it grows
    evaluator = model.evaluator("free", x0=x0, v0=v0)
    assert np.allclose(evaluator(times), exact, rtol=1e-12, atol=1e-15)


def test_the_inverted_pendulum_grows_as_cosh():
    model = SDOF(m * l**2, 0, -m * g * l)
    response = model.free_response(sp.Rational(1, 100), 0).rhs
    assert vanishes((response - sp.cosh(sp.sqrt(g / l) * t) / 100).rewrite(sp.exp))


def test_the_derivation_of_an_unstable_model_says_so():
    """No ωn, ζ or damping case: the roots, a Stability step, the growing response."""
    steps = derive(SDOF(1, 0, -4), x0=1, v0=0).steps
    titles = [step.title for step in steps]
    assert "Damping case" not in titles and "Damping ratio" not in titles
    assert titles[-2:] == ["Stability", "Free response, growing"]
    assert "unstable" in steps[-2].justification
    assert steps[-1].relation.rhs == sp.exp(2 * t) / 2 + sp.exp(-2 * t) / 2
