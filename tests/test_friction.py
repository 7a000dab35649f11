"""Dry (Coulomb) friction: the piecewise free response, its stop, and equivalent damping."""

import functools
import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from symvib import ModelError, SymvibTypeError, coordinate, t
from symvib.derivation import Step
from symvib.friction import (
    MAX_HALF_CYCLES,
    CoulombDamped,
    HalfCycle,
    equivalent_viscous_damping,
)

m_, k_, F_ = sp.symbols("m k F", positive=True)


def _pieces(response):
    """The (expression, end time) of each half cycle, and the rest position."""
    pieces = response.rhs.args
    return [(expr, cond.rhs) for expr, cond in pieces[:-1]], pieces[-1].expr


def _vanishes(expr):
    """Exactly zero: expanded, or simplified with symbols; numbers to 60 digits.

    ``simplify`` of a number holding atan(...) inside cos(...) takes tens of
    seconds, so numbers are decided by expansion, else at 60 digits.
    """
    expr = sp.expand(sp.sympify(expr))
    if expr == 0:
        return True
    if expr.free_symbols:
        return sp.simplify(expr) == 0
    return abs(sp.N(expr, 60)) < sp.Float(10) ** -50


def _integrate(m, k, F, x0, v0):
    """Stop time and rest position by solve_ivp, restarting at every stop of x'."""
    t0, state, switches = 0.0, np.array([x0, v0], float), 0
    while True:
        x, v = state
        if v == 0:
            if abs(k * x) <= F:
                return t0, x, switches
            direction = -math.copysign(1.0, x)
        else:
            direction = math.copysign(1.0, v)

        def rhs(_, y, direction=direction):
            return [y[1], (-k * y[0] - F * direction) / m]

        def stopped(_, y):
            return y[1]

        stopped.terminal, stopped.direction = True, -direction
        solution = solve_ivp(rhs, (t0, t0 + 10 * math.pi * math.sqrt(m / k)), state,
                             method="DOP853", rtol=1e-13, atol=1e-15 * max(1.0, abs(x0)),
                             events=stopped)
        assert solution.status == 1, "every half cycle ends where x' = 0"
        t0 = solution.t_events[0][0]
        state = np.array([solution.y_events[0][0][0], 0.0])
        switches += 1
        assert switches < 10_000


# --- Rao's example: 10 cm to 1 cm in five cycles of 2 s ------------------------------


RAO_MASS = sp.Integer(1)
RAO_STIFFNESS = 25 * sp.pi**2          # five cycles in 2 s: τn = 0.4 s, ωn = 5π
RAO_G = sp.Rational("9.81")


def _rao():
    decay = (sp.Rational(10, 100) - sp.Rational(1, 100)) / 5     # 4F/k, from the readings
    friction = decay * RAO_STIFFNESS / 4
    return CoulombDamped(RAO_MASS, RAO_STIFFNESS, friction), friction


def test_rao_coefficient_of_friction_from_the_decay():
    """μ = k (x0 - x5)/(4 · 5 · m g) = 0.1132 (Rao, Mechanical Vibrations, ch. 2, Coulomb damping)."""
    model, friction = _rao()
    assert model.natural_frequency == 5 * sp.pi
    assert model.decay_per_cycle == sp.Rational(18, 1000)
    mu = friction / (RAO_MASS * RAO_G)
    assert mu == sp.Rational(5, 436) * sp.pi**2
    assert round(float(mu), 4) == 0.1132


def test_rao_response_is_at_one_centimetre_after_five_cycles_and_stops_after_eleven():
    model, _ = _rao()
    response = model.free_response(sp.Rational(1, 10))
    x = response.rhs
    assert x.subs(t, 2) == sp.Rational(1, 100)                    # five cycles: 2 s
    # the sixth half cycle [1, 6/5) from x = -0.055 passes its center -F/k a quarter period in
    assert x.subs(t, sp.Rational(11, 10)) == -sp.Rational(45, 10000)
    assert len(model.half_cycles(sp.Rational(1, 10))) == 11
    assert model.stop_time(sp.Rational(1, 10)) == sp.Rational(11, 5)
    assert model.rest_position(sp.Rational(1, 10)) == -sp.Rational(1, 1000)
    assert x.subs(t, 3) == -sp.Rational(1, 1000)


def test_floats_are_taken_exactly():
    model = CoulombDamped(2.5, 10.0, 0.3)
    assert (model.mass, model.stiffness, model.friction_force) == (
        sp.Rational(5, 2), 10, sp.Rational(3, 10))
    assert model.dead_band == sp.Rational(3, 100)
    assert model.rest_position(0.1) == -sp.Rational(1, 50)     # 0.1 -> -0.04 -> -0.02


# --- each piece, each switch ------------------------------------------------------


CASES = [
    (1, 4, 1, 1, 0),
    (1, 4, 1, 1, 2),
    (2, 3, sp.Rational(1, 7), sp.Rational(-5, 2), sp.Rational(3, 4)),
    (3, 5, sp.Rational(1, 3), 0, -4),
    (1, 1, sp.Rational(1, 10), sp.Rational(1, 20), sp.Rational(1, 50)),   # moves once
    (m_, k_, F_, 10 * F_ / k_, 0),
    (m_, k_, F_, -7 * F_ / k_, sp.sqrt(15) * F_ / k_ * sp.sqrt(k_ / m_)),
]


@functools.cache
def _free_response(m, k, F, x0, v0):
    """One free response per case, for the tests of its pieces and of its switches."""
    return CoulombDamped(m, k, F).free_response(x0, v0)


@pytest.mark.parametrize("m, k, F, x0, v0", CASES)
def test_each_piece_solves_its_half_cycle_equation(m, k, F, x0, v0):
    """m x'' + k x = -F sign(x') on every half cycle, with the sign x' has there."""
    model = CoulombDamped(m, k, F)
    pieces, _ = _pieces(_free_response(m, k, F, x0, v0))
    cycles = model.half_cycles(x0, v0)
    assert len(pieces) == len(cycles)
    for (expr, end), cycle in zip(pieces, cycles):
        assert _vanishes(end - cycle.end)
        middle = (cycle.start + cycle.end) / 2
        velocity = expr.diff(t).subs(t, middle)
        direction = sp.sign(velocity if velocity.free_symbols else sp.N(velocity, 30))
        if direction not in (1, -1):
            direction = sp.sign(sp.simplify(velocity))
        assert direction in (1, -1)
        assert _vanishes(m * expr.diff(t, 2) + k * expr + F * direction)
        assert _vanishes(cycle.center + F * direction / k)


@pytest.mark.parametrize("m, k, F, x0, v0", CASES)
def test_x_and_velocity_are_continuous_at_every_switch(m, k, F, x0, v0):
    pieces, rest = _pieces(_free_response(m, k, F, x0, v0))
    first = pieces[0][0]
    assert _vanishes(first.subs(t, 0) - x0)
    assert _vanishes(first.diff(t).subs(t, 0) - v0)
    following = [expr for expr, _ in pieces[1:]] + [rest]
    for (expr, end), after in zip(pieces, following):
        for order in (0, 1):
            left = expr.diff(t, order).subs(t, end)
            right = sp.sympify(after).diff(t, order).subs(t, end)
            assert _vanishes(left - right)
        assert _vanishes(expr.diff(t).subs(t, end))      # every switch is a stop of x'
    band = F / k
    assert sp.simplify(sp.Abs(rest) - band).is_nonpositive


NUMERIC_CASES = [case for case in CASES if not sp.Tuple(*case).free_symbols]


@pytest.mark.parametrize("m, k, F, x0, v0", NUMERIC_CASES)
def test_stop_time_and_rest_position_agree_with_solve_ivp(m, k, F, x0, v0):
    """Against solve_ivp stepping across the stops of x' (rtol 1e-11).

    The rest position is a difference of the amplitude and multiples of 2F/k:
    its tolerance is 1e-11 of the initial amplitude sqrt(x0² + m v0²/k).
    """
    model = CoulombDamped(m, k, F)
    stop, rest, switches = _integrate(float(m), float(k), float(F), float(x0), float(v0))
    scale = math.hypot(float(x0), float(v0) * math.sqrt(float(m / k)))
    assert switches == len(model.half_cycles(x0, v0))
    assert float(model.stop_time(x0, v0)) == pytest.approx(stop, rel=1e-11)
    assert float(model.rest_position(x0, v0)) == pytest.approx(rest, rel=1e-11,
                                                               abs=1e-11 * scale)


def test_rao_stop_against_solve_ivp():
    model, friction = _rao()
    stop, rest, switches = _integrate(1.0, float(RAO_STIFFNESS), float(friction), 0.1, 0.0)
    assert switches == 11
    assert float(model.stop_time(sp.Rational(1, 10))) == pytest.approx(stop, rel=1e-11)
    assert float(model.rest_position(sp.Rational(1, 10))) == pytest.approx(rest, rel=1e-9)


def test_the_response_evaluates_like_solve_ivp_between_the_stops():
    model = CoulombDamped(2, 3, sp.Rational(1, 7))
    x0, v0 = sp.Rational(-5, 2), sp.Rational(3, 4)
    f = sp.lambdify(t, model.free_response(x0, v0).rhs, "numpy")

    def rhs(_, y):
        return [y[1], (-3 * y[0] - float(sp.Rational(1, 7)) * np.sign(y[1])) / 2]

    # the first half cycle only: x' > 0 throughout, so the sign is fixed
    end = float(model.half_cycles(x0, v0)[0].end)
    sol = solve_ivp(rhs, (0, end * 0.999), [-2.5, 0.75], method="DOP853", rtol=1e-13,
                    atol=1e-14, dense_output=True)
    inside = np.linspace(0, end * 0.999, 9)
    assert len(inside) >= 2
    np.testing.assert_allclose(f(inside), sol.sol(inside)[0], rtol=1e-10, atol=1e-12)


# --- the textbook's pieces ---------------------------------------------------------


def test_half_cycles_of_a_start_from_rest_are_the_textbook_table():
    """From x0 = 10F/k: amplitudes 9, 7, 5, 3, 1 (in F/k) about alternate centers."""
    model = CoulombDamped(m_, k_, F_)
    wn, band = sp.sqrt(k_ / m_), F_ / k_
    cycles = model.half_cycles(10 * band)
    assert cycles == tuple(
        HalfCycle(i * sp.pi / wn, (i + 1) * sp.pi / wn, (-1) ** i * band, (9 - 2 * i) * band)
        for i in range(5))
    assert model.rest_position(10 * band) == 0
    assert model.stop_time(10 * band) == 5 * sp.pi / wn


def test_first_piece_is_the_shifted_cosine():
    model = CoulombDamped(m_, k_, F_)
    wn, band = sp.sqrt(k_ / m_), F_ / k_
    response = model.free_response(10 * band)
    first = response.rhs.args[0]
    assert first.cond == sp.StrictLessThan(t, sp.pi / wn)
    assert sp.simplify(first.expr - (band + 9 * band * sp.cos(wn * t))) == 0
    second = response.rhs.args[1]
    assert sp.simplify(second.expr - (-band + 7 * band * sp.cos(wn * t))) == 0


def test_it_never_moves_from_rest_inside_the_dead_band():
    model = CoulombDamped(1, 4, 1)
    for x0 in (0, sp.Rational(1, 4), -sp.Rational(1, 4), sp.Rational(1, 10)):
        assert model.free_response(x0) == sp.Eq(coordinate("x"), x0)
        assert model.half_cycles(x0) == ()
        assert model.stop_time(x0) == 0
        assert model.rest_position(x0) == x0


def test_one_half_cycle_when_the_first_stop_is_in_the_dead_band():
    model = CoulombDamped(1, 1, sp.Rational(1, 10))
    x0, v0 = sp.Rational(1, 20), sp.Rational(1, 50)
    (cycle,) = model.half_cycles(x0, v0)
    assert cycle.center == -sp.Rational(1, 10)
    assert cycle.amplitude == sp.sqrt(sp.Rational(3, 20) ** 2 + sp.Rational(1, 50) ** 2)
    assert model.rest_position(x0, v0) == cycle.amplitude - sp.Rational(1, 10)


def test_negative_start_and_velocity_toward_the_origin():
    model = CoulombDamped(3, 5, sp.Rational(1, 3))
    cycles = model.half_cycles(0, -4)
    assert cycles[0].center == sp.Rational(1, 15)            # x' < 0: friction pushes +F
    assert all(a.center == -b.center for a, b in zip(cycles, cycles[1:]))
    drops = [a.amplitude - b.amplitude for a, b in zip(cycles[1:], cycles[2:])]
    assert set(drops) == {sp.Rational(2, 15)}


def test_symbolic_count_that_is_not_decidable_is_refused():
    model = CoulombDamped(m_, k_, F_)
    X = sp.Symbol("X", positive=True)
    with pytest.raises(ModelError, match=r"cannot count the half cycles: .* = X\*k/\(2\*F\) "
                                         r"is not a number"):
        model.free_response(3 * F_ / k_ + X)


def test_symbolic_sign_that_is_not_decidable_is_refused():
    model = CoulombDamped(m_, k_, F_)
    with pytest.raises(ModelError, match=r"cannot decide the sign of \|x0\| - F/k"):
        model.stop_time(sp.Symbol("x0", real=True))
    with pytest.raises(ModelError, match=r"cannot decide the sign of the initial velocity v0"):
        model.stop_time(1, sp.Symbol("v0", real=True))


def test_the_count_of_half_cycles_is_bounded():
    model = CoulombDamped(1, 1, sp.Rational(1, 10**6))
    with pytest.raises(ModelError, match=r"has 500000 half cycles, more than the limit of 10000"):
        model.free_response(1)
    with pytest.raises(ModelError, match=r"more than the limit of 3 \(max_half_cycles\)"):
        CoulombDamped(1, 4, 1).stop_time(10, max_half_cycles=3)
    assert MAX_HALF_CYCLES == 10_000
    assert CoulombDamped(1, 4, 1).stop_time(3, max_half_cycles=6) == 3 * sp.pi


def test_max_half_cycles_is_checked():
    model = CoulombDamped(1, 4, 1)
    with pytest.raises(SymvibTypeError, match="max_half_cycles must be an integer"):
        model.free_response(1, max_half_cycles=2.5)
    with pytest.raises(ModelError, match="max_half_cycles must be at least 1, got 0"):
        model.free_response(1, max_half_cycles=0)


# --- construction -----------------------------------------------------------------


def test_from_friction_coefficient():
    mu, g = sp.symbols("mu g", positive=True)
    model = CoulombDamped.from_friction_coefficient(m_, k_, mu, m_ * g)
    assert model.friction_force == mu * m_ * g
    assert model.decay_per_cycle == 4 * mu * m_ * g / k_
    with pytest.raises(ModelError, match="coefficient of friction mu must be positive, got -1/10"):
        CoulombDamped.from_friction_coefficient(1, 1, -0.1, 1)


@pytest.mark.parametrize("args, message", [
    ((0, 1, 1), "mass must be positive, got 0"),
    ((1, -2, 1), "stiffness must be positive, got -2"),
    ((1, 1, 0), "friction_force must be positive, got 0"),
    ((1, 1, sp.Symbol("F")), "friction_force must be positive, got F, whose sign the "
                             "assumptions do not decide"),
    ((1, 1, float("nan")), "friction_force must be finite"),
    ((1, sp.Symbol("k", positive=True) * t, 1), "stiffness must be a constant"),
])
def test_bad_parameters_are_named(args, message):
    with pytest.raises(ModelError, match=message):
        CoulombDamped(*args)


def test_bad_initial_conditions_and_types():
    model = CoulombDamped(1, 4, 1)
    with pytest.raises(ModelError, match=r"x0 must be real, got 1 \+ I"):
        model.free_response(1 + sp.I)
    with pytest.raises(ModelError, match="v0 must be a constant, got t"):
        model.free_response(1, t)
    with pytest.raises(SymvibTypeError, match="mass must be a number or a SymPy expression"):
        CoulombDamped("1", 1, 1)
    with pytest.raises(SymvibTypeError, match="coordinate must be an applied function"):
        CoulombDamped(1, 1, 1, coordinate=sp.Symbol("x"))


def test_a_coordinate_of_ones_own():
    y = coordinate("y")
    model = CoulombDamped(1, 4, 1, coordinate=y)
    assert model.free_response(1).lhs == y
    assert model.equation_of_motion() == sp.Eq(y.diff(t, 2) + 4 * y, -sp.sign(y.diff(t)))


# --- derivation rows --------------------------------------------------------------


def test_steps_rows():
    model = CoulombDamped(m_, k_, F_)
    rows = model.steps()
    assert [row[0] for row in rows] == [
        "Equation of motion", "Natural frequency", "One half cycle", "Decay per half cycle",
        "Decay per cycle", "Stop condition"]
    assert all(len(row) == 4 for row in rows)
    x = coordinate("x")
    assert rows[0][1] == sp.Eq(m_ * x.diff(t, 2) + k_ * x, -F_ * sp.sign(x.diff(t)))
    assert rows[4][1].rhs == 4 * F_ / k_
    half = rows[2][1].rhs
    wn = sp.Symbol("omega_n", positive=True)
    residual = (m_ * half.diff(t, 2) + k_ * half - F_).subs(wn, sp.sqrt(k_ / m_))
    assert sp.simplify(residual) == 0
    assert rows[5][1] == sp.And(sp.Eq(x.diff(t), 0), sp.Le(sp.Abs(x), F_ / k_))
    assert [Step(*row).title for row in rows] == [row[0] for row in rows]


# --- equivalent viscous damping -----------------------------------------------------


def test_equivalent_viscous_damping_of_coulomb_friction():
    X, w = sp.symbols("X omega", positive=True)
    assert equivalent_viscous_damping(4 * F_ * X, w, X) == 4 * F_ / (sp.pi * w * X)


def test_equivalent_viscous_damping_of_hysteretic_damping():
    X, w, beta = sp.symbols("X omega beta", positive=True)
    assert equivalent_viscous_damping(sp.pi * beta * k_ * X**2, w, X) == beta * k_ / w


def test_equivalent_viscous_damping_of_a_dashpot_is_the_dashpot():
    """A dashpot c at X sin(ωt) dissipates ∫ c x'² dt over a period = π c ω X²."""
    c, X, w = sp.symbols("c X omega", positive=True)
    work = sp.integrate(c * (X * w * sp.cos(w * t)) ** 2, (t, 0, 2 * sp.pi / w))
    assert equivalent_viscous_damping(work, w, X) == c


def test_equivalent_viscous_damping_numbers_are_exact():
    assert equivalent_viscous_damping(0.5, 2, 0.1) == 25 / sp.pi


@pytest.mark.parametrize("args, message", [
    ((-1, 1, 1), "energy_per_cycle must be non-negative, got -1"),
    ((1, 0, 1), "omega must be positive, got 0"),
    ((1, 1, -2), "amplitude must be positive, got -2"),
    ((1, sp.Symbol("w"), 1), "omega must be positive, got w, whose sign"),
])
def test_equivalent_viscous_damping_bad_input(args, message):
    with pytest.raises(ModelError, match=message):
        equivalent_viscous_damping(*args)
