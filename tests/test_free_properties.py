"""Property-based tests of symvib.free over random exact models of every damping case.

Models are drawn so that their case is known by construction: with m, c > 0
and k = λ c²/(4m) for a rational λ, ζ² = 1/λ, so λ > 1 is underdamped, λ = 1
exactly critical (c = 2√(km) with km a perfect square) and λ < 1 overdamped;
c = 0 is undamped; k = 0 is the free mass. For each, the response must satisfy
m ẍ + c ẋ + kx = 0 (Eq. 16) and x(0) = x0, ẋ(0) = v0 exactly, and agree with
the numerical solution of the state equation (x, ẋ)' = A (x, ẋ) to 1e-8 of the
response scale |x0| + |v0|/ωn on a grid over two natural periods. That
solution is e^{At} (x0, v0), stepped along the grid with the state-transition
matrix of one step, ``mpmath.expm`` at 30 digits: exact for a linear equation
up to rounding, and ten times cheaper than ``scipy.integrate.solve_ivp``
(DOP853 at rtol = 1e-12 with its step capped, 17 ms a call), which it replaced.
(``scipy.linalg.expm`` starts OpenBLAS's threads, which spin on the other core.)
"""

import functools

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symvib import SDOF, DampingCase, t

U, UD, CD, OD = (DampingCase.UNDAMPED, DampingCase.UNDERDAMPED,
                 DampingCase.CRITICALLY_DAMPED, DampingCase.OVERDAMPED)

#: relative tolerance of the comparison with the numerical solution
TOLERANCE = 1e-8

positive = st.builds(sp.Rational, st.integers(1, 40), st.integers(1, 12))
signed = st.builds(sp.Rational, st.integers(-40, 40), st.integers(1, 12))


@st.composite
def lambdas(draw, case):
    """λ = 1/ζ² as an exact rational on the side of 1 that ``case`` needs."""
    if case is CD:
        return sp.Integer(1)
    den = draw(st.integers(1, 20))
    if case is UD:
        return sp.Rational(draw(st.integers(den + 1, den + 60)), den)
    return sp.Rational(draw(st.integers(1, den)), den + draw(st.integers(1, 40)))


@st.composite
def models(draw, case):
    """An exact model (m, c, k) whose damping case is ``case`` by construction."""
    m = draw(positive)
    if case is U:
        return SDOF(m, 0, draw(positive))
    c = draw(positive)
    return SDOF(m, c, draw(lambdas(case)) * c**2 / (4 * m))


@st.composite
def free_masses(draw):
    """k = 0: a free mass, with a damper (c > 0, overdamped) or without (c = 0, undamped)."""
    return SDOF(draw(positive), draw(st.one_of(st.just(sp.Integer(0)), positive)), 0)


def exactly_zero(expr) -> bool:
    """Whether an exact expression in t is zero (expansion, then simplification)."""
    expanded = sp.expand(expr)
    return expanded == 0 or sp.simplify(expanded) == 0


def horizon(model) -> float:
    """Two natural periods, or for k = 0 four time constants m/c (1 s without a damper)."""
    if model.stiffness != 0:
        return float(4 * sp.pi / model.natural_frequency)
    return 4 * float(model.mass / model.damping) if model.damping != 0 else 1.0


def scale(model, x0, v0, end: float) -> float:
    """The response scale |x0| + |v0|/ωn (|x0| + |v0| T for a free mass), never 0."""
    if model.stiffness != 0:
        size = abs(float(x0)) + abs(float(v0)) / float(model.natural_frequency)
    else:
        size = abs(float(x0)) + abs(float(v0)) * end
    return size or 1.0


def integrate(model, x0, v0, times):
    """x(t) of m ẍ + c ẋ + kx = 0, x(0) = x0, ẋ(0) = v0, numerically, on the uniform grid
    ``times``: the state advances by E = e^{Ah}, A = [[0, 1], [-k/m, -c/m]], from each time
    to the next (h the grid's step; E from ``mpmath.expm`` at 30 digits, the 2×2 products in
    floats). Over the 200 steps it stays within 1e-12 of e^{At} (x0, v0) computed at each
    time: checked on 3,000 random models of every case, the worst 1.4e-13 of the scale."""
    m, c, k = (float(p) for p in (model.mass, model.damping, model.stiffness))
    with mpmath.workdps(30):
        step = mpmath.expm(mpmath.matrix([[0, 1], [-k / m, -c / m]]) * float(times[1] - times[0]))
        e00, e01, e10, e11 = (float(step[i, j]) for i in (0, 1) for j in (0, 1))
    x, v = float(x0), float(v0)
    path = []
    for _ in times:
        path.append(x)
        x, v = e00 * x + e01 * v, e10 * x + e11 * v
    return np.array(path)


def evaluate(expr, times):
    """The response evaluated by numpy through lambdify, broadcast over the grid."""
    return np.broadcast_to(sp.lambdify(t, expr, "numpy")(times), times.shape)


def assert_exact_solution(model, expr, x0, v0):
    """Eq. 16 and both initial conditions hold exactly.

    x'' is the derivative of x': ``diff(t, 2)`` would also run SymPy's
    signsimp and factor_terms over it, several times the cost of the
    derivative itself, before the expansion undoes them.
    """
    m, c, k = model.mass, model.damping, model.stiffness
    velocity = expr.diff(t)
    assert exactly_zero(m * velocity.diff(t) + c * velocity + k * expr)
    assert exactly_zero(expr.subs(t, 0) - x0)
    assert exactly_zero(velocity.subs(t, 0) - v0)


def assert_matches_integration(model, expr, x0, v0):
    """The closed form agrees with e^{At} on a grid, to TOLERANCE of the response scale."""
    end = horizon(model)
    times = np.linspace(0.0, end, 201)
    size = scale(model, x0, v0, end)
    np.testing.assert_allclose(evaluate(expr, times), integrate(model, x0, v0, times),
                               rtol=0, atol=TOLERANCE * size)


@pytest.mark.parametrize("case", [U, UD, CD, OD])
@settings(max_examples=40, deadline=None)
@given(data=st.data(), x0=signed, v0=signed)
def test_response_is_exact_and_matches_integration(case, data, x0, v0):
    """Every case: the response solves Eq. 16 with its ICs exactly and matches e^{At}."""
    model = data.draw(models(case))
    assert model.damping_case() is case
    response = model.free_response(x0, v0)
    assert not response.rhs.has(sp.Float, sp.nan, sp.zoo)
    assert_exact_solution(model, response.rhs, x0, v0)
    assert_matches_integration(model, response.rhs, x0, v0)


@settings(max_examples=25, deadline=None)
@given(model=free_masses(), x0=signed, v0=signed)
def test_free_mass_is_exact_and_matches_integration(model, x0, v0):
    """k = 0, with or without a damper: exact, and matching e^{At}."""
    response = model.free_response(x0, v0)
    assert_exact_solution(model, response.rhs, x0, v0)
    assert_matches_integration(model, response.rhs, x0, v0)


@pytest.mark.parametrize("case", [U, UD])
@settings(max_examples=20, deadline=None)
@given(data=st.data(), x0=signed, v0=signed)
def test_amplitude_phase_matches_integration(case, data, x0, v0):
    """Eq. 26: the amplitude-phase form is exact and matches e^{At} too."""
    model = data.draw(models(case))
    polar = model.free_response(x0, v0, form="amplitude_phase").rhs
    assert_exact_solution(model, polar, x0, v0)
    assert_matches_integration(model, polar, x0, v0)


@pytest.mark.parametrize("case", [U, UD, CD, OD])
@settings(max_examples=8, deadline=None)
@given(data=st.data(), x0=signed, v0=signed)
def test_dsolve_route_equals_characteristic_route(case, data, x0, v0):
    """The sympy.dsolve route gives exactly the same function as the characteristic route."""
    model = data.draw(models(case))
    a = model.free_response(x0, v0).rhs
    b = model.free_response(x0, v0, method="dsolve").rhs
    assert exactly_zero(a - b)


m_, k_ = sp.symbols("m k", positive=True)
c_ = sp.Symbol("c", nonnegative=True)
@functools.cache
def piecewise():
    """The all-case response of the symbolic model, built once (when first asked for, not
    while the tests are collected)."""
    return SDOF(m_, c_, k_).free_response(sp.Symbol("x_0", real=True), sp.Symbol("v_0", real=True))


@pytest.mark.parametrize("case", [U, UD, CD, OD])
@settings(max_examples=12, deadline=None)
@given(data=st.data(), x0=signed, v0=signed)
def test_piecewise_at_the_numbers_matches_integration(case, data, x0, v0):
    """The symbolic model's Piecewise, at the drawn numbers, is that model's response."""
    model = data.draw(models(case))
    values = {m_: model.mass, c_: model.damping, k_: model.stiffness,
              sp.Symbol("x_0", real=True): x0, sp.Symbol("v_0", real=True): v0}
    expr = piecewise().rhs.subs(values)
    assert not isinstance(expr, sp.Piecewise)
    assert exactly_zero(expr - model.free_response(x0, v0).rhs)
    assert_matches_integration(model, expr, x0, v0)
