"""FreeBody.equilibria() and FreeBody.linearized(about): the Newton route to small oscillations.

Each system is checked three ways: the equilibria against the energy route
(:class:`symvib.EnergyModel` of the same T and V), the linearized forces
against SymPy's series expansion, and the linear model's ωn² = k/m (Eq. 7)
against the energy route's.
"""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from symvib import (EnergyModel, FreeBody, Stability, coordinate, damper, spring, t,
                    torsional_spring, weight)
from symvib.errors import ModelError, NoEquilibriumError, NonlinearModelError

m, g, l, k, c, k3, a, J = sp.symbols("m g l k c k_3 a J", positive=True)
x = coordinate("x")
theta = coordinate("theta", angular=True)
v, w = x.diff(t), theta.diff(t)

#: (name, body, the same system by its energies (T, V, D, coordinate), equilibria)
SYSTEMS = [
    ("simple pendulum", FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)]),
     (m * l**2 * w**2 / 2, m * g * l * (1 - sp.cos(theta)), 0, theta), [0, sp.pi]),
    ("pendulum with a torsional spring",
     FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta), torsional_spring(k, theta)]),
     (m * l**2 * w**2 / 2, m * g * l * (1 - sp.cos(theta)) + k * theta**2 / 2, 0, theta),
     None),
    ("weight on a spring", FreeBody(m, x, [weight(m, g), spring(k, x), damper(c, x)]),
     (m * v**2 / 2, k * x**2 / 2 - m * g * x, c * v**2 / 2, x), [m * g / k]),
    ("softening spring (Duffing)", FreeBody(m, x, [k * x - k3 * x**3]),
     (m * v**2 / 2, -k * x**2 / 2 + k3 * x**4 / 4, 0, x),
     [-sp.sqrt(k / k3), 0, sp.sqrt(k / k3)]),
    ("numeric quartic", FreeBody(m, x, [-(x**2 - 1) * (x - 2) * x]),
     (m * v**2 / 2, sp.integrate((x**2 - 1) * (x - 2) * x, x), 0, x), [-1, 0, 1, 2]),
]


@pytest.mark.parametrize("name, body, energies, expected", SYSTEMS, ids=[s[0] for s in SYSTEMS])
def test_the_equilibria_agree_with_the_energy_route(name, body, energies, expected):
    T, V, D, q = energies
    energy = EnergyModel(T, V, q, dissipation=D)
    newton, lagrange = body.equation_of_motion(), energy.equation_of_motion()
    assert sp.simplify(newton.lhs - newton.rhs - (lagrange.lhs - lagrange.rhs)) == 0
    if expected is None:
        with pytest.raises(NoEquilibriumError, match="cannot list the equilibria exactly"):
            body.equilibria()
        return
    assert body.equilibria() == expected == energy.equilibria()


@pytest.mark.parametrize("name, body, energies, expected", SYSTEMS, ids=[s[0] for s in SYSTEMS])
def test_linearized_about_each_equilibrium_agrees_with_the_energy_route(name, body, energies,
                                                                        expected):
    """Eq. 7: ωn² = k_eff/m_eff by both routes, stable or not, about every equilibrium."""
    T, V, D, q = energies
    energy = EnergyModel(T, V, q, dissipation=D)
    for about in expected or [0]:
        newton, lagrange = body.linearized(about=about).sdof(), energy.linearized(about).sdof()
        for part in ("mass", "damping", "stiffness", "forcing"):
            assert sp.simplify(getattr(newton, part) - getattr(lagrange, part)) == 0, part
        assert newton.stability() == lagrange.stability()


@pytest.mark.parametrize("force, about", [
    (-m * g * l * sp.sin(theta), 0),
    (-m * g * l * sp.sin(theta), sp.pi),
    (-m * g * l * sp.sin(theta) - c * sp.cos(theta) * w, 0),
    (-m * g * l * sp.sin(theta) - k * theta, 0),
    (-m * g * l * sp.sin(theta) + a * w**2, sp.pi),
])
def test_each_force_becomes_its_first_order_series(force, about):
    """The linearized force is the series of f(θ_e + θ, θ') to first order in (θ, θ')."""
    u, r, eps = sp.symbols("u r epsilon")
    body = FreeBody(m * l**2, theta, [force])
    got = body.linearized(about=about).net_force()
    plain = force.xreplace({w: eps * r}).xreplace({theta: about + eps * u})
    series = sp.series(plain, eps, 0, 2).removeO().subs(eps, 1)
    assert sp.simplify(got.xreplace({w: r}).xreplace({theta: u}) - series) == 0


def test_the_simple_pendulum_has_the_natural_frequency_sqrt_g_over_l():
    """J = m l², k_eff = m g l: ωn = √(g/l) (Eq. 7); about π the inverted pendulum is unstable."""
    pendulum = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
    down = pendulum.linearized()
    assert down.equation_of_motion() == sp.Eq(m * l**2 * theta.diff(t, 2), -g * l * m * theta)
    assert down.sdof().natural_frequency == sp.sqrt(g / l)
    assert down.sdof().stability() is Stability.MARGINALLY_STABLE
    up = pendulum.linearized(about=sp.pi)
    assert up.sdof().stiffness == -m * g * l
    assert up.sdof().stability() is Stability.UNSTABLE


def test_a_spring_keeps_its_kind_and_its_offset_grows_by_the_equilibrium():
    body = FreeBody(m, x, [weight(m, g), spring(k, x), damper(c, x)])
    linear = body.linearized(about=m * g / k)
    kinds = [type(f).__name__ for f in linear.forces]
    assert kinds == ["Force", "Spring", "Damper"]
    assert linear.forces[1].offset == m * g / k
    assert linear.forces[2] == body.forces[2]
    assert linear.sdof().stiffness == k and linear.sdof().damping == c


def test_a_time_varying_load_stays_as_it_is():
    F0, omega = sp.symbols("F_0 omega", positive=True)
    body = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta), F0 * sp.sin(omega * t)])
    assert body.linearized().sdof().forcing == F0 * sp.sin(omega * t)


def test_a_nonlinear_body_gives_sdof_only_once_linearized():
    body = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
    with pytest.raises(NonlinearModelError, match="sin"):
        body.sdof()


def test_a_point_that_is_not_an_equilibrium_is_refused_with_the_equilibria_listed():
    body = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
    with pytest.raises(NoEquilibriumError,
                       match=r"^theta\(t\) = 1 is not an equilibrium: the forces at rest there "
                             r"sum to -g\*l\*m\*sin\(1\), not 0; the equilibria are \[0, pi\]$"):
        body.linearized(about=1)


def test_a_non_constant_point_is_refused():
    body = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
    with pytest.raises(ModelError, match=r"about must be a constant position, got t"):
        body.linearized(about=t)


@pytest.mark.parametrize("forces, match", [
    ([weight(m, g)], r"^no equilibrium: the constant load g\*m is not balanced by any force "
                     r"that depends on x\(t\)$"),
    ([damper(c, x)], r"^every position is an equilibrium: no force restores x\(t\)"),
    ([-k * x**2 - 1], r"^no equilibrium: the balance at rest -k\*x\(t\)\*\*2 - 1 = 0 has no "
                      r"real solution$"),
    ([-k * x**7 + a * x], r"degree 7 with symbolic coefficients, above the 4 solved exactly"),
    ([-k * x - sp.exp(x)], r"cannot list the equilibria exactly: for x\(t\)\*k \+ exp\(x\(t\)\) = 0, "
                           r"SymPy finds ConditionSet"),
    ([-3 * x - x**30], r"degree 30, above the 24 solved exactly"),
])
def test_no_equilibrium_or_an_undecidable_one_is_refused_naming_the_condition(forces, match):
    with pytest.raises(NoEquilibriumError, match=match):
        FreeBody(m, x, forces).equilibria()


def test_an_acceleration_in_a_force_is_refused():
    body = FreeBody(m, x, [-k * x - a * x.diff(t, 2)])
    with pytest.raises(ModelError, match=r"forces may hold the coordinate and its velocity only"):
        body.linearized()


def test_small_oscillations_of_the_nonlinear_pendulum_follow_the_linearized_one():
    """θ0 = 10⁻³ rad: solve_ivp of θ'' = -(g/l) sin θ against Eq. 10 at ωn = √(g/l).

    The difference is of order θ0³ (the cubic term of sin), so |Δθ| < 10⁻⁸ over five periods.
    """
    values = {m: 2, g: sp.Rational(981, 100), l: sp.Rational(1, 2)}
    body = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
    linear = body.linearized().sdof()
    theta0 = sp.Rational(1, 1000)
    response = linear.free_response(theta0, 0).rhs.subs(values)
    times = np.linspace(0, 5 * float(linear.period.subs(values)), 200)
    exact = solve_ivp(lambda _, y: [y[1], -9.81 / 0.5 * np.sin(y[0])], (0, times[-1]),
                      [1e-3, 0], t_eval=times, rtol=1e-12, atol=1e-15)
    expected = sp.lambdify(t, response, "numpy")(times)
    assert np.max(np.abs(exact.y[0] - expected)) < 1e-8
