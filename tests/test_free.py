"""Tests of symvib.free: the free response in every damping case (Eqs. 9-10, 16-28).

Each response is checked against the seed's own form (exactly where symvib
builds it), in its equation of motion (Eq. 16) by substitution (the residual
expanded to zero, or else ``checkodesol`` or simplification), at t = 0 against
x(0) = x0 and x'(0) = v0, and against the independent ``sympy.dsolve`` route.
"""

import numpy as np
import pytest
import sympy as sp
from sympy.solvers.ode import checkodesol

import symvib.free as free
from symvib import (
    SDOF,
    DampingCase,
    ModelError,
    SymvibTypeError,
    VerificationError,
    coordinate,
    t,
)
from symvib.free import compare_routes, _free_response

x = coordinate("x")
m, c, k = sp.symbols("m c k", positive=True)
c_nonneg = sp.Symbol("c", nonnegative=True)
x0, v0 = sp.symbols("x_0 v_0", real=True)
A, B = sp.symbols("A B", real=True)
wn_, p, q = sp.symbols("omega_n p q", positive=True)
cc = 2 * sp.sqrt(k * m)                                 # critical damping (Eq. 22)

U, UD, CD, OD = (DampingCase.UNDAMPED, DampingCase.UNDERDAMPED,
                 DampingCase.CRITICALLY_DAMPED, DampingCase.OVERDAMPED)

#: numeric models of each case: (m, c, k, case)
NUMERIC = [
    (1, 0, 4, U),
    (sp.Rational(1, 2), 0, 3, U),
    (1, 1, 1, UD),
    (2, sp.Rational(3, 10), 7, UD),
    (1, 2, 1, CD),
    (2, 4, 2, CD),
    (sp.Rational(1, 4), 1, 1, CD),
    (3, 12, 12, CD),
    (1, 3, 1, OD),
    (sp.Rational(3, 7), 5, sp.Rational(5, 11), OD),
]

#: symbolic models of each case, with the damping the case needs: (c, case)
SYMBOLIC = [(0, U), (c, UD), (cc, CD), (c, OD)]


def cheaply_zero(expr) -> bool:
    """Whether ``expr`` expands to zero, or that over one denominator does, or does with the
    radicands factored (√((c/2m)² - k/m) = √(c² - 4km)/(2m)): exact, cheap."""
    expanded = sp.expand(expr)
    if expanded == 0 or sp.cancel(expanded) == 0:
        return True
    factored = expanded.replace(
        lambda e: e.is_Pow and e.exp.is_Rational and e.exp.q == 2 and e.base.is_Add,
        lambda e: sp.Pow(sp.factor(e.base), e.exp))
    return factored != expanded and sp.cancel(sp.expand(factored)) == 0


def same(a, b) -> bool:
    """Whether two derived expressions are equal (differing only in arrangement).

    Their difference is :func:`cheaply_zero`, or else simplifies to zero.
    """
    return cheaply_zero(a - b) or sp.simplify(a - b) == 0


def ode(mass, damping, stiffness) -> sp.Equality:
    """m x'' + c x' + k x = 0 (Eq. 16), written here, not taken from symvib."""
    return sp.Eq(mass * x.diff(t, 2) + damping * x.diff(t) + stiffness * x, 0)


def assert_solves(mass, damping, stiffness, response, ic=(x0, v0), *, by="checkodesol"):
    """The response satisfies Eq. 16 and x(0) = x0, x'(0) = v0.

    Eq. 16 holds where m x'' + c x' + kx, differentiated here, is
    :func:`cheaply_zero` (a proof); where it is not, ``checkodesol`` must show
    it, or (``by="substitution"``, where checkodesol itself fails inside SymPy)
    simplification.
    """
    expr = response.rhs
    velocity = expr.diff(t)
    residual = mass * velocity.diff(t) + damping * velocity + stiffness * expr
    if not cheaply_zero(residual):
        if by == "checkodesol":
            assert checkodesol(ode(mass, damping, stiffness), response, x) == (True, 0)
        else:
            assert same(residual, 0)
    assert same(expr.subs(t, 0), ic[0])
    assert same(velocity.subs(t, 0), ic[1])


def exponents(expr) -> set:
    """The rates s of the factors e^{s t} in ``expr``."""
    return {sp.expand(e.args[0] / t) for e in expr.atoms(sp.exp)}


# --- undamped (Eqs. 8-10) ---------------------------------------------------


def test_undamped_symbolic_is_eq10_exactly():
    """Eq. 10: x = (ẋ(0)/ωn) sin ωn t + x(0) cos ωn t, exactly as built."""
    wn = sp.sqrt(k / m)
    response = SDOF(m, 0, k).free_response(x0, v0)
    assert response.lhs == x
    assert response.rhs == v0 / wn * sp.sin(wn * t) + x0 * sp.cos(wn * t)


def test_undamped_is_eq9_with_a_b_from_the_initial_conditions():
    """Eq. 9: x = A sin ωn t + B cos ωn t, with A = ẋ(0)/ωn and B = x(0)."""
    wn = sp.sqrt(k / m)
    response = SDOF(m, 0, k).free_response(B, A * wn)
    assert response.rhs == A * sp.sin(wn * t) + B * sp.cos(wn * t)


def test_undamped_in_omega_n_eq8():
    """Eq. 8-10 for the model ẍ + ωn² x = 0 written in ωn itself."""
    response = SDOF(1, 0, wn_**2).free_response(x0, v0)
    assert response.rhs == v0 / wn_ * sp.sin(wn_ * t) + x0 * sp.cos(wn_ * t)
    assert_solves(1, 0, wn_**2, response)


@pytest.mark.parametrize("mass, stiffness, ic, expected", [
    (1, 4, (1, 2), sp.sin(2 * t) + sp.cos(2 * t)),
    (1, 1, (0, 1), sp.sin(t)),
    (2, 8, (3, 0), 3 * sp.cos(2 * t)),
    (1, 9, (0, -6), -2 * sp.sin(3 * t)),
])
def test_undamped_numeric_eq10(mass, stiffness, ic, expected):
    """Eq. 10 for numeric models: exact values, no floats."""
    response = SDOF(mass, 0, stiffness).free_response(*ic)
    assert response.rhs == expected
    assert_solves(mass, 0, stiffness, response, ic)


def test_undamped_default_initial_symbols():
    """Omitted initial conditions are the real symbols x_0 and v_0."""
    assert SDOF(m, 0, k).free_response() == SDOF(m, 0, k).free_response(x0, v0)


# --- characteristic equation (Eqs. 16-21) -------------------------------------


@pytest.mark.parametrize("damping, case", SYMBOLIC)
@pytest.mark.parametrize("method", ["characteristic", "dsolve"])
def test_symbolic_response_solves_eq16(damping, case, method):
    """Eq. 16: every symbolic response satisfies m ẍ + c ẋ + kx = 0 and its ICs."""
    response = SDOF(m, damping, k).free_response(x0, v0, case=case, method=method)
    assert response.lhs == x
    assert_solves(m, damping, k, response)


@pytest.mark.parametrize("mass, damping, stiffness, case", NUMERIC)
@pytest.mark.parametrize("method", ["characteristic", "dsolve"])
def test_numeric_response_solves_eq16(mass, damping, stiffness, case, method):
    """Eq. 16 for numeric models of each case, with symbolic initial conditions."""
    model = SDOF(mass, damping, stiffness)
    assert model.damping_case() is case
    response = model.free_response(x0, v0, method=method)
    assert not response.rhs.atoms(sp.Float)
    assert_solves(mass, damping, stiffness, response)


@pytest.mark.parametrize("mass, damping, stiffness", [
    (1, 3, 1), (sp.Rational(3, 7), 5, sp.Rational(5, 11)), (1, 5, 4), (2, 6, 4),
])
def test_trial_solution_eq17(mass, damping, stiffness):
    """Eq. 17-18: with x(0) = 1, ẋ(0) = s for a (real) root s of m s² + c s + k, x = e^{st}."""
    model = SDOF(mass, damping, stiffness)
    for root in model.characteristic_roots():
        response = model.free_response(1, root)
        assert same(response.rhs, sp.exp(root * t))


@pytest.mark.parametrize("mass, damping, stiffness", [
    (1, 3, 1), (sp.Rational(3, 7), 5, sp.Rational(5, 11)), (1, 1, 1), (2, sp.Rational(3, 10), 7),
    (1, 0, 4),
])
def test_two_exponentials_eq20(mass, damping, stiffness):
    """Eq. 20: x = A e^{s1 t} + B e^{s2 t}, A + B = x0, A s1 + B s2 = v0 (complex s if ζ < 1)."""
    model = SDOF(mass, damping, stiffness)
    s1, s2 = model.characteristic_roots()
    a = (v0 - s2 * x0) / (s1 - s2)
    b = (s1 * x0 - v0) / (s1 - s2)
    response = model.free_response(x0, v0).rhs
    assert same(response.rewrite(sp.exp), a * sp.exp(s1 * t) + b * sp.exp(s2 * t))


def test_overdamped_symbolic_eq20_eq21():
    """Eqs. 19-21: x = e^{-(c/2m)t}(A e^{√((c/2m)²-k/m) t} + B e^{-√((c/2m)²-k/m) t})."""
    response = SDOF(m, c, k).free_response(x0, v0, case="overdamped").rhs
    r = sp.sqrt((c / (2 * m)) ** 2 - k / m)
    a = (v0 + (c / (2 * m) + r) * x0) / (2 * r)            # A + B = x0, ẋ(0) = v0
    b = x0 - a
    expected = sp.exp(-c / (2 * m) * t) * (a * sp.exp(r * t) + b * sp.exp(-r * t))
    assert same(sp.expand(response - expected, power_exp=True), 0)
    assert same(response.coeff(sp.exp(t * (-c + sp.sqrt(c**2 - 4 * k * m)) / (2 * m))), a)
    # exactly the two rates of Eq. 19, and nothing else depends on t
    assert exponents(response) == {sp.expand((-c + sp.sqrt(c**2 - 4 * k * m)) / (2 * m)),
                                   sp.expand((-c - sp.sqrt(c**2 - 4 * k * m)) / (2 * m))}
    assert len(sp.Add.make_args(response)) == 2


# --- overdamped (Eqs. 24, 27) -----------------------------------------------


def test_overdamped_exponents_eq27_symbolic():
    """Eq. 27: the exponents are (-ζ ± √(ζ²-1)) ωn, with ζ = c/c_c and ωn = √(k/m)."""
    model = SDOF(m, c, k)
    zeta, wn = model.damping_ratio, model.natural_frequency
    response = model.free_response(x0, v0, case="overdamped").rhs
    got = sorted(exponents(response), key=lambda e: e.subs({m: 1, k: 1, c: 3}))
    expected = [(-zeta - sp.sqrt(zeta**2 - 1)) * wn, (-zeta + sp.sqrt(zeta**2 - 1)) * wn]
    assert all(same(g, e) for g, e in zip(got, expected))


def test_overdamped_exponents_eq27_in_zeta_and_omega_n():
    """Eq. 27 for ẍ + 2ζωn ẋ + ωn² x = 0 with ζ = 1 + p > 1: rates read (-ζ ± √(ζ²-1)) ωn."""
    zeta = 1 + p
    model = SDOF(1, 2 * zeta * wn_, wn_**2)
    assert model.damping_case() is OD
    response = model.free_response(x0, v0).rhs
    assert exponents(response) == {sp.expand((-zeta + sp.sqrt(zeta**2 - 1)) * wn_),
                                   sp.expand((-zeta - sp.sqrt(zeta**2 - 1)) * wn_)}
    assert_solves(1, 2 * zeta * wn_, wn_**2, sp.Eq(x, response))


@pytest.mark.parametrize("mass, damping, stiffness, rates", [
    (1, 3, 1, {-sp.Rational(3, 2) + sp.sqrt(5) / 2, -sp.Rational(3, 2) - sp.sqrt(5) / 2}),
    (1, 5, 4, {-1, -4}),
    (2, 6, 4, {-1, -2}),
])
def test_overdamped_numeric_rates_eq27(mass, damping, stiffness, rates):
    """Eq. 27 with numbers: the exponents are the exact real roots."""
    response = SDOF(mass, damping, stiffness).free_response(x0, v0).rhs
    assert exponents(response) == rates


def test_overdamped_rational_roots_exact():
    """m=1, c=5, k=4 (roots -1, -4): x = (4x0+v0)/3 e^{-t} - (x0+v0)/3 e^{-4t}."""
    response = SDOF(1, 5, 4).free_response(x0, v0).rhs
    expected = (4 * x0 + v0) / 3 * sp.exp(-t) - (x0 + v0) / 3 * sp.exp(-4 * t)
    assert sp.expand(response) == sp.expand(expected)


# --- underdamped (Eqs. 25-26) -------------------------------------------------


def test_underdamped_standard_form_eq25():
    """Eq. 25: x = e^{-ζωn t}(x0 cos ωd t + (v0 + ζωn x0)/ωd sin ωd t)."""
    model = SDOF(m, c, k)
    response = model.free_response(x0, v0, case="underdamped").rhs
    sigma = model.damping_ratio * model.natural_frequency
    assert sigma == c / (2 * m)
    wd = model.damped_frequency
    expected = sp.exp(-sigma * t) * (x0 * sp.cos(wd * t) + (v0 + sigma * x0) / wd * sp.sin(wd * t))
    assert same(response - expected, 0)
    # built with ωd = √(4km - c²)/(2m) exactly
    root = sp.sqrt(4 * k * m - c**2)
    assert response == sp.exp(-c * t / (2 * m)) * (
        x0 * sp.cos(root * t / (2 * m)) + (2 * m * v0 + c * x0) / root * sp.sin(root * t / (2 * m)))


def test_underdamped_numeric_exact():
    """m = c = k = 1, x0 = 1, v0 = 0: e^{-t/2}(cos(√3t/2) + sin(√3t/2)/√3)."""
    response = SDOF(1, 1, 1).free_response(1, 0).rhs
    w = sp.sqrt(3) / 2
    assert response == sp.exp(-t / 2) * (sp.cos(w * t) + sp.sin(w * t) / sp.sqrt(3))


def test_amplitude_phase_eq26_structure():
    """Eq. 26: x = X e^{-ζωn t} sin(ωd t + φ), X = √(x0² + b²), φ = atan2(x0, b).

    Here b = (v0 + ζωn x0)/ωd, the coefficient of sin ωd t in Eq. 25.
    """
    model = SDOF(m, c, k)
    response = model.free_response(x0, v0, case="underdamped", form="amplitude_phase").rhs
    root = sp.sqrt(4 * k * m - c**2)
    b = (2 * m * v0 + c * x0) / root                      # (v0 + ζωn x0)/ωd
    expected = (sp.sqrt(x0**2 + b**2) * sp.exp(-c * t / (2 * m))
                * sp.sin(root * t / (2 * m) + sp.atan2(x0, b)))
    assert response == expected
    decay, = (f for f in response.args if isinstance(f, sp.exp))
    assert decay == sp.exp(-model.damping_ratio * model.natural_frequency * t)
    wave, = (f for f in response.args if isinstance(f, sp.sin))
    assert same(wave.args[0].coeff(t), model.damped_frequency)


@pytest.mark.parametrize("damping, case", [(c, UD), (0, U)])
def test_amplitude_phase_eq26_equals_standard_form(damping, case):
    """Eq. 26: the amplitude-phase form is the standard form (Eqs. 10, 25)."""
    model = SDOF(m, damping, k)
    standard = model.free_response(x0, v0, case=case).rhs
    polar = model.free_response(x0, v0, case=case, form="amplitude_phase")
    assert same(sp.expand_trig(polar.rhs) - standard, 0)
    assert_solves(m, damping, k, polar)


@pytest.mark.parametrize("mass, damping, stiffness, ic, expected", [
    (1, 0, 4, (1, 2), sp.sqrt(2) * sp.sin(2 * t + sp.pi / 4)),
    (1, 0, 1, (0, -1), sp.sin(t + sp.pi)),
    (1, 0, 1, (-1, 0), sp.sin(t - sp.pi / 2)),
    (1, 2, 2, (1, -1), sp.exp(-t) * sp.sin(t + sp.pi / 2)),
    (1, 1, 1, (1, 0), 2 * sp.sqrt(3) / 3 * sp.exp(-t / 2) * sp.sin(sp.sqrt(3) * t / 2 + sp.pi / 3)),
])
def test_amplitude_phase_eq26_numeric(mass, damping, stiffness, ic, expected):
    """Eq. 26 with numbers: exact amplitude and phase, φ in the right quadrant (atan2)."""
    polar = SDOF(mass, damping, stiffness).free_response(*ic, form="amplitude_phase")
    assert polar.rhs == expected
    assert same(sp.expand_trig(polar.rhs), SDOF(mass, damping, stiffness).free_response(*ic).rhs)
    assert_solves(mass, damping, stiffness, polar, ic)


@pytest.mark.parametrize("damping", [0, 1])
def test_amplitude_phase_at_rest_is_zero_not_nan(damping):
    """x0 = v0 = 0: the amplitude-phase form is 0 (atan2(0, 0) would be nan)."""
    response = SDOF(1, damping, 1).free_response(0, 0, form="amplitude_phase")
    assert response == sp.Eq(x, 0)


def test_amplitude_phase_in_zeta_and_omega_n():
    """Eq. 26 for ẍ + 2ζωn ẋ + ωn² x = 0, ζ = 1/(1+q) < 1: decay e^{-ζωn t}, ωd = ωn√(1-ζ²)."""
    zeta = 1 / (1 + q)
    model = SDOF(1, 2 * zeta * wn_, wn_**2)
    assert model.damping_case() is UD
    polar = model.free_response(x0, v0, form="amplitude_phase")
    decay, = (f for f in polar.rhs.args if isinstance(f, sp.exp))
    assert decay == sp.exp(-zeta * wn_ * t)
    wave, = (f for f in polar.rhs.args if isinstance(f, sp.sin))
    assert wave.args[0].coeff(t) == wn_ * sp.sqrt(1 - zeta**2)
    # checkodesol raises "Invalid NaN comparison" inside SymPy 1.14 on this one
    assert_solves(1, 2 * zeta * wn_, wn_**2, polar, by="substitution")


@pytest.mark.parametrize("mass, damping, stiffness", [(1, 2, 1), (1, 3, 1)])
def test_amplitude_phase_keeps_standard_form_without_oscillation(mass, damping, stiffness):
    """Critically damped and overdamped responses have no amplitude-phase form (Eqs. 27-28)."""
    model = SDOF(mass, damping, stiffness)
    assert model.free_response(x0, v0, form="amplitude_phase") == model.free_response(x0, v0)


# --- critically damped (Eq. 28) ---------------------------------------------


def test_critical_symbolic_is_eq28_exactly():
    """Eq. 28: x = (A + Bt) e^{-ωn t}, A = x0, B = v0 + ωn x0, for c = 2√(km)."""
    wn = sp.sqrt(k / m)
    for response in (SDOF(m, cc, k).free_response(x0, v0),
                     SDOF(m, c, k).free_response(x0, v0, case="critically damped")):
        assert response.rhs == (x0 + (v0 + wn * x0) * t) * sp.exp(-wn * t)
        assert_solves(m, cc, k, response)


@pytest.mark.parametrize("mass, damping, stiffness, wn", [
    (1, 2, 1, 1), (2, 4, 2, 1), (sp.Rational(1, 4), 1, 1, 2), (3, 12, 12, 2),
    (0.5, 2.0, 2.0, 2), (2, 2 * sp.sqrt(6), 3, sp.sqrt(6) / 2),
])
@pytest.mark.parametrize("method", ["characteristic", "dsolve"])
def test_critical_numeric_is_eq28_never_0_over_0(mass, damping, stiffness, wn, method):
    """Eq. 28 for exactly critical numeric models (c² = 4km): no 0/0, no nan, exact."""
    model = SDOF(mass, damping, stiffness)
    assert model.damping_case() is CD
    response = model.free_response(x0, v0, method=method)
    expected = (x0 + (v0 + wn * x0) * t) * sp.exp(-wn * t)
    assert sp.expand(response.rhs) == sp.expand(expected)
    assert not response.rhs.has(sp.nan, sp.zoo, sp.oo)
    assert response.rhs.subs({x0: 1, v0: 1, t: 1}).is_finite
    assert_solves(model.mass, model.damping, model.stiffness, response)


def test_critical_numeric_exact_values():
    """Eq. 28, m=1, c=2, k=1, x0=1, v0=0: x = (1 + t) e^{-t}."""
    assert SDOF(1, 2, 1).free_response(1, 0).rhs == (t + 1) * sp.exp(-t)


# --- routes agree ----------------------------------------------------------


@pytest.mark.parametrize("damping, case", SYMBOLIC)
def test_routes_agree_symbolic(damping, case):
    """The characteristic route and sympy.dsolve give the same symbolic response."""
    model = SDOF(m, damping, k)
    a = model.free_response(x0, v0, case=case).rhs
    b = model.free_response(x0, v0, case=case, method="dsolve").rhs
    assert same(a, b)
    assert compare_routes(model, x0, v0, case=case) is True


@pytest.mark.parametrize("mass, damping, stiffness, case", NUMERIC)
def test_routes_agree_numeric(mass, damping, stiffness, case):
    """Both routes agree for numeric models of every case."""
    model = SDOF(mass, damping, stiffness)
    a = model.free_response(x0, v0).rhs
    b = model.free_response(x0, v0, method="dsolve").rhs
    assert same(a, b)
    assert compare_routes(model, x0, v0) is True


def test_compare_routes_over_all_cases_of_a_symbolic_model():
    """compare_routes checks every case a symbolic model allows."""
    assert compare_routes(SDOF(m, c_nonneg, k)) is True


def test_compare_routes_reports_a_difference(monkeypatch):
    """compare_routes raises VerificationError naming the case when the routes differ."""
    model = SDOF(1, 3, 1)
    right = free._characteristic(model, 1, 0, OD, "standard")
    monkeypatch.setattr(free, "_verify", lambda *args: None)
    monkeypatch.setattr(free, "_dsolve", lambda *args: right + sp.exp(-t) / 10**9)
    with pytest.raises(VerificationError, match="overdamped: the characteristic route gives"):
        compare_routes(model, 1, 0)


@pytest.mark.parametrize("wrong, where", [
    (sp.cos(3 * t), "in the equation of motion: the residual -5\\*cos\\(3\\*t\\) is not zero"),
    (2 * sp.cos(2 * t), "at x\\(0\\)"),
    (sp.cos(2 * t) + sp.sin(2 * t), "at x'\\(0\\)"),
])
@pytest.mark.parametrize("route", ["characteristic", "dsolve"])
def test_wrong_result_is_not_returned(monkeypatch, wrong, where, route):
    """A response that fails its ODE or an initial condition raises, instead of being returned."""
    monkeypatch.setattr(free, "_" + route, lambda *args: wrong)
    with pytest.raises(VerificationError, match=f"undamped free response \\({route}\\) {where}"):
        SDOF(1, 0, 4).free_response(1, 0, method=route)


# --- the Piecewise over the cases of a symbolic model ------------------------


def test_piecewise_positive_damping_drops_undamped():
    """c a positive symbol: three branches, underdamped / critical / overdamped, c against c_c."""
    model = SDOF(m, c, k)
    response = model.free_response(x0, v0)
    pw = response.rhs
    assert isinstance(pw, sp.Piecewise)
    conditions = [cond for _, cond in pw.args]
    assert conditions == [c < cc, sp.Eq(c, cc), c > cc]
    underdamped, critical, overdamped = (model.free_response(x0, v0, case=case).rhs
                                         for case in (UD, CD, OD))
    (stable_below, _), (at_critical, _), (stable_above, _) = pw.args
    # the branches are arranged to be evaluated (symvib.numeric): one formula below and
    # above critical damping, exactly Eq. 25 and Eq. 27 once rewritten
    assert stable_below == stable_above
    assert sp.expand(stable_below.rewrite(sp.cos) - underdamped) == 0
    assert sp.expand(stable_above.rewrite(sp.exp) - overdamped) == 0
    assert at_critical == critical


def test_piecewise_nonnegative_damping_keeps_undamped():
    """c ≥ 0: four branches, the first the undamped one under c = 0 (Eq. 10)."""
    model = SDOF(m, c_nonneg, k)
    pw = model.free_response(x0, v0).rhs
    assert len(pw.args) == 4
    (undamped, when), rest = pw.args[0], pw.args[1:]
    assert when == sp.Eq(c_nonneg, 0)
    assert undamped == SDOF(m, 0, k).free_response(x0, v0).rhs
    assert [cond.subs(c_nonneg, 1).subs({m: 1, k: 1}) for _, cond in rest] == [
        sp.true, sp.false, sp.false]


@pytest.mark.parametrize("method", ["characteristic", "dsolve"])
def test_piecewise_branches_solve_their_case(method):
    """Each branch satisfies Eq. 16 under its own case (c = 0, c < c_c, c = c_c, c > c_c)."""
    pw = SDOF(m, c_nonneg, k).free_response(x0, v0, method=method).rhs
    damping = {U: 0, UD: c_nonneg, CD: cc, OD: c_nonneg}
    for (branch, _), case in zip(pw.args, (U, UD, CD, OD)):
        assert_solves(m, damping[case], k, sp.Eq(x, branch))


@pytest.mark.parametrize("values, case", [
    ({m: 1, k: 1, c: sp.Rational(1, 2)}, UD),
    ({m: 1, k: 1, c: 2}, CD),
    ({m: 2, k: 8, c: 8}, CD),
    ({m: 1, k: 1, c: 3}, OD),
])
def test_piecewise_picks_the_branch_of_the_values(values, case):
    """Substituting numbers into the Piecewise gives that model's own response."""
    pw = SDOF(m, c, k).free_response(x0, v0).rhs
    numeric = SDOF(values[m], values[c], values[k]).free_response(x0, v0).rhs
    assert numeric == SDOF(values[m], values[c], values[k]).free_response(x0, v0, case=case).rhs
    assert same(pw.subs(values), numeric)


def test_piecewise_zeta_model_conditions_and_branches():
    """ẍ + 2ζωn ẋ + ωn² x = 0 with ζ > 0 a symbol: three cases, each solving Eq. 16."""
    zeta = sp.Symbol("zeta", positive=True)
    model = SDOF(1, 2 * zeta * wn_, wn_**2)
    pw = model.free_response(x0, v0).rhs
    assert len(pw.args) == 3
    zs = [sp.Rational(1, 2), 1, 2]
    for (branch, cond), z, damping in zip(pw.args, zs, (2 * zeta * wn_, 2 * wn_, 2 * zeta * wn_)):
        assert cond.subs(zeta, z) == sp.true
        assert_solves(1, damping, wn_**2, sp.Eq(x, branch))


def test_piecewise_amplitude_phase():
    """form="amplitude_phase" in the Piecewise: the underdamped branch is Eq. 26."""
    pw = SDOF(m, c, k).free_response(x0, v0, form="amplitude_phase").rhs
    polar = SDOF(m, c, k).free_response(x0, v0, case="underdamped", form="amplitude_phase").rhs
    assert pw.args[0] == (polar, c < cc)


# --- zero stiffness -----------------------------------------------------------


def test_free_mass_is_uniform_motion():
    """k = 0, c = 0: x = x0 + v0 t (both routes)."""
    for method in ("characteristic", "dsolve"):
        response = SDOF(m, 0, 0).free_response(x0, v0, method=method)
        assert response.rhs == x0 + v0 * t
        assert_solves(m, 0, 0, response)


@pytest.mark.parametrize("mass, damping", [(m, c), (2, 3), (1, 1)])
@pytest.mark.parametrize("method", ["characteristic", "dsolve"])
def test_free_mass_with_damper(mass, damping, method):
    """k = 0, c > 0: x = x0 + (m v0/c)(1 - e^{-ct/m}) (overdamped: roots 0 and -c/m)."""
    model = SDOF(mass, damping, 0)
    assert model.damping_case() is OD
    response = model.free_response(x0, v0, method=method)
    expected = x0 + mass * v0 / damping * (1 - sp.exp(-damping * t / mass))
    assert same(response.rhs, expected)
    assert exponents(response.rhs) == {-sp.sympify(damping) / mass}
    assert_solves(mass, damping, 0, response)


def test_free_mass_nonnegative_damping_piecewise():
    """k = 0 and c ≥ 0 a symbol: uniform motion if c = 0, else the damped drift."""
    pw = SDOF(m, c_nonneg, 0).free_response(x0, v0).rhs
    assert pw.args[0] == (x0 + v0 * t, sp.Eq(c_nonneg, 0))
    branch, cond = pw.args[-1]
    assert cond == (c_nonneg > 0)
    # the branch is arranged to be evaluated (symvib.numeric); rewritten, it is the drift
    assert same(branch.rewrite(sp.exp), x0 + m * v0 / c_nonneg * (1 - sp.exp(-c_nonneg * t / m)))
    assert_solves(m, c_nonneg, 0, sp.Eq(x, branch))


# --- cases, models, inputs --------------------------------------------------


@pytest.mark.parametrize("case", [UD, "underdamped", "Under-damped", "UNDERDAMPED"])
def test_case_accepts_names(case):
    """case may be a DampingCase or its name, in any spelling as_case accepts."""
    assert SDOF(1, 1, 1).free_response(1, 0, case=case) == SDOF(1, 1, 1).free_response(1, 0)


def test_critical_by_its_short_name():
    """case="critical" is the critically damped case."""
    assert SDOF(1, 2, 1).free_response(1, 0, case="critical").rhs == (t + 1) * sp.exp(-t)


@pytest.mark.parametrize("model, case, actual", [
    (SDOF(1, 3, 1), "underdamped", "overdamped"),
    (SDOF(1, 1, 1), "overdamped", "underdamped"),
    (SDOF(1, 1, 1), "critically damped", "underdamped"),
    (SDOF(1, 2, 1), "undamped", "critically damped"),
    (SDOF(m, 0, k), "underdamped", "undamped"),
    (SDOF(m, cc, k), "overdamped", "critically damped"),
])
def test_case_contradicting_the_model(model, case, actual):
    """A case the model does not have raises ModelError naming both."""
    with pytest.raises(ModelError, match=f"case='{case}' was asked for, but the model is {actual}"):
        model.free_response(x0, v0, case=case)
    with pytest.raises(ModelError, match="was asked for"):
        compare_routes(model, x0, v0, case=case)


def test_case_excluded_by_assumptions():
    """c a positive symbol cannot be undamped: ModelError, not the c = 0 response."""
    message = r"case='undamped' .* exclude it: it needs c = 0, and c = c"
    with pytest.raises(ModelError, match=message):
        SDOF(m, c, k).free_response(x0, v0, case="undamped")
    assert isinstance(SDOF(m, c_nonneg, k).free_response(x0, v0, case="undamped").rhs, sp.Add)


@pytest.mark.parametrize("case", ["overdamp", "heavy", 3, 1.5])
def test_unknown_case(case):
    """An unknown case is a SymvibTypeError listing the cases."""
    with pytest.raises(SymvibTypeError, match="case must be a DampingCase or one of"):
        SDOF(1, 1, 1).free_response(1, 0, case=case)


@pytest.mark.parametrize("method", ["laplace", "Dsolve", "", None, 1])
def test_bad_method(method):
    """method must be "characteristic" or "dsolve"."""
    message = r"method must be one of \('characteristic', 'dsolve'\), got"
    with pytest.raises(SymvibTypeError, match=message):
        SDOF(1, 1, 1).free_response(1, 0, method=method)


@pytest.mark.parametrize("form", ["polar", "Standard", "", None, ["standard"]])
def test_bad_form(form):
    """form must be "standard" or "amplitude_phase"."""
    message = r"form must be one of \('standard', 'amplitude_phase'\), got"
    with pytest.raises(SymvibTypeError, match=message):
        SDOF(1, 1, 1).free_response(1, 0, form=form)


def test_amplitude_phase_needs_the_characteristic_route():
    """dsolve does not build the amplitude-phase form: say so instead of ignoring form."""
    message = "form='amplitude_phase' is built by method='characteristic'"
    with pytest.raises(SymvibTypeError, match=message):
        SDOF(1, 1, 1).free_response(1, 0, method="dsolve", form="amplitude_phase")


@pytest.mark.parametrize("value, shown", [
    (t, "t"),
    (sp.sin(t), r"sin\(t\)"),
    (x, r"x\(t\)"),
    (x.diff(t), "Derivative"),
    (sp.Symbol("t"), "t"),                               # a plain symbol that reads as time
    (sp.Symbol("t", positive=True) + 1, r"t \+ 1"),
])
@pytest.mark.parametrize("name", ["x0", "v0"])
def test_initial_condition_must_be_constant(value, shown, name):
    """x0 and v0 depending on time raise ModelError naming the argument."""
    kwargs = {"x0": 1, "v0": 0, name: value}
    with pytest.raises(ModelError, match=f"^{name} must be constant, got {shown}"):
        SDOF(1, 1, 1).free_response(kwargs["x0"], kwargs["v0"])


@pytest.mark.parametrize("value", [sp.I, 1 + 2j, sp.Symbol("z", imaginary=True)])
def test_initial_condition_must_be_real(value):
    """A complex initial condition is a ModelError (the coordinate is real)."""
    with pytest.raises(ModelError, match="x0 must be real"):
        SDOF(1, 1, 1).free_response(value, 0)
    with pytest.raises(ModelError, match="v0 must be real"):
        SDOF(1, 1, 1).free_response(0, value)


@pytest.mark.parametrize("value, error, message", [
    ("1", SymvibTypeError, "must be a number or a SymPy expression, got the string '1'"),
    ("x_0", SymvibTypeError, "must be .* got the string .x_0.; parse text with symvib.parse"),
    ([1], SymvibTypeError, "must be a number or a SymPy expression, got list"),
    (True, SymvibTypeError, "must be a number or a SymPy expression, got True"),
    (float("nan"), ModelError, "must be finite"),
    (sp.oo, ModelError, "must be finite"),
])
@pytest.mark.parametrize("name", ["x0", "v0"])
def test_initial_condition_types(value, error, message, name):
    """Strings and other non-expressions are refused with a SymvibError naming the argument."""
    kwargs = {"x0": 1, "v0": 0, name: value}
    with pytest.raises(error, match=f"{name} {message}"):
        SDOF(1, 1, 1).free_response(kwargs["x0"], kwargs["v0"])


def test_floats_become_exact_rationals():
    """Float initial conditions are taken as the rationals of their decimal form."""
    response = SDOF(1, 0, 4).free_response(0.5, 0.25)
    assert response.rhs == sp.sin(2 * t) / 8 + sp.cos(2 * t) / 2


def test_initial_conditions_may_be_expressions_of_parameters():
    """x0 = mg/k (a static deflection), v0 = 0: a constant in the model's symbols."""
    g = sp.Symbol("g", positive=True)
    response = SDOF(m, 0, k).free_response(-m * g / k, 0)
    assert response.rhs == -m * g / k * sp.cos(sp.sqrt(k / m) * t)


def test_other_coordinate():
    """The response is written in the model's own coordinate."""
    y = coordinate("y")
    response = SDOF(1, 2, 1, coordinate=y).free_response(1, 0)
    assert response == sp.Eq(y, (t + 1) * sp.exp(-t))


def test_forcing_is_ignored_by_the_free_response():
    """The free response is the homogeneous solution (Eq. 16), whatever F(t)."""
    forced = SDOF(1, 1, 1, sp.sin(t)).free_response(x0, v0)
    assert forced == SDOF(1, 1, 1).free_response(x0, v0)


def test_sdof_method_and_function_agree():
    """SDOF.free_response delegates to symvib.free.free_response."""
    model = SDOF(m, c, k)
    assert model.free_response(x0, v0, case="overdamped") == _free_response(
        model, x0, v0, case="overdamped")


def test_response_evaluates_to_its_numbers():
    """A sanity check by numbers: the underdamped response at t = 1 (m = c = k = 1)."""
    value = float(SDOF(1, 1, 1).free_response(1, 0).rhs.subs(t, 1))
    w = np.sqrt(3) / 2
    np.testing.assert_allclose(value, np.exp(-0.5) * (np.cos(w) + np.sin(w) / np.sqrt(3)),
                               rtol=1e-15)
