"""The energy route for several coordinates: Lagrange's equations give the MDOF Newton's do.

For each model both routes are written independently: the free bodies with
their springs and dampers (``System``), and T, V, D (``EnergyModel``). Their
``mdof()`` must be the same M, C, K and F(t), exactly.
"""

import pytest
import sympy as sp

from symvib import (
    MDOF, EnergyModel, NoEquilibriumError, FreeBody, ModelError, NonlinearModelError, System, SymvibTypeError, coordinate,
    damper, harmonic_force, spring, t, torsional_damper, torsional_spring,
)

x1, x2, x3 = coordinate("x_1"), coordinate("x_2"), coordinate("x_3")
th1, th2 = coordinate("theta_1", angular=True), coordinate("theta_2", angular=True)
m1, m2, m3, k1, k2, k3, c1, c2 = sp.symbols("m_1 m_2 m_3 k_1 k_2 k_3 c_1 c_2", positive=True)
J1, J2, F0, w = sp.symbols("J_1 J_2 F_0 omega", positive=True)


def v(q):
    return q.diff(t)


def chain_pair():
    newton = System([FreeBody(m1, x1, [spring(k1, x1), spring(k2, x1 - x2)]),
                     FreeBody(m2, x2, [])])
    energy = EnergyModel(m1 * v(x1)**2 / 2 + m2 * v(x2)**2 / 2,
                         k1 * x1**2 / 2 + k2 * (x1 - x2)**2 / 2, [x1, x2])
    return newton, energy


def damped_absorber_pair():
    force = harmonic_force(F0, w)
    newton = System([FreeBody(m1, x1, [spring(k1, x1), spring(k2, x1 - x2),
                                       damper(c2, x1 - x2), force]),
                     FreeBody(m2, x2, [])])
    energy = EnergyModel(m1 * v(x1)**2 / 2 + m2 * v(x2)**2 / 2,
                         k1 * x1**2 / 2 + k2 * (x2 - x1)**2 / 2, [x1, x2],
                         dissipation=c2 * (v(x2) - v(x1))**2 / 2,
                         forcing=[F0 * sp.sin(w * t), 0])
    return newton, energy


def quarter_car_pair():
    """Sprung mass m_1 on the suspension (k_1, c_1), unsprung m_2 on the tyre k_2."""
    newton = System([FreeBody(m1, x1, [spring(k1, x1 - x2), damper(c1, x1 - x2)]),
                     FreeBody(m2, x2, [spring(k2, x2)])])
    energy = EnergyModel(m1 * v(x1)**2 / 2 + m2 * v(x2)**2 / 2,
                         k1 * (x1 - x2)**2 / 2 + k2 * x2**2 / 2, [x1, x2],
                         dissipation=c1 * (v(x1) - v(x2))**2 / 2)
    return newton, energy


def building_pair():
    """Three storeys, storey stiffnesses k_1 (ground), k_2, k_3, dampers between floors."""
    newton = System([FreeBody(m1, x1, [spring(k1, x1), damper(c1, x1)]),
                     FreeBody(m2, x2, [spring(k2, x2 - x1)]),
                     FreeBody(m3, x3, [spring(k3, x3 - x2), damper(c2, x3 - x2)])])
    energy = EnergyModel(sum(m * v(q)**2 for m, q in ((m1, x1), (m2, x2), (m3, x3))) / 2,
                         (k1 * x1**2 + k2 * (x2 - x1)**2 + k3 * (x3 - x2)**2) / 2, [x1, x2, x3],
                         dissipation=(c1 * v(x1)**2 + c2 * (v(x3) - v(x2))**2) / 2)
    return newton, energy


def torsional_pair():
    """Two discs on a shaft: k_1 to the wall, k_2 between the discs."""
    newton = System([FreeBody(J1, th1, [torsional_spring(k1, th1), torsional_spring(k2, th1 - th2),
                                        torsional_damper(c1, th1 - th2)]),
                     FreeBody(J2, th2, [])])
    energy = EnergyModel(J1 * v(th1)**2 / 2 + J2 * v(th2)**2 / 2,
                         k1 * th1**2 / 2 + k2 * (th1 - th2)**2 / 2, [th1, th2],
                         dissipation=c1 * (v(th1) - v(th2))**2 / 2)
    return newton, energy


PAIRS = [chain_pair, damped_absorber_pair, quarter_car_pair, building_pair, torsional_pair]


@pytest.mark.parametrize("pair", PAIRS, ids=lambda p: p.__name__)
def test_energy_route_gives_newtons_mdof(pair):
    newton, energy = pair()
    a, b = newton.mdof(), energy.mdof()
    for name in ("M", "C", "K", "forcing"):
        assert (getattr(a, name) - getattr(b, name)).applyfunc(sp.expand) == sp.zeros(
            *getattr(a, name).shape), name
    assert a.coordinates == b.coordinates


@pytest.mark.parametrize("pair", PAIRS, ids=lambda p: p.__name__)
def test_lagrange_equations_are_newtons_equations(pair):
    """Each Lagrange equation, lhs - rhs, is Newton's m x'' - ΣF for the same body."""
    newton, energy = pair()
    for ne, le in zip(newton.equations_of_motion(), energy.equations_of_motion()):
        assert sp.expand((ne.lhs - ne.rhs) - (le.lhs - le.rhs)) == 0


def test_chain_stiffness_matrix_by_hand():
    """V = ½k₁x₁² + ½k₂(x₁-x₂)²: ∂²V/∂x₁² = k₁+k₂, ∂²V/∂x₁∂x₂ = -k₂, ∂²V/∂x₂² = k₂."""
    _, energy = chain_pair()
    model = energy.mdof()
    assert model.K == sp.Matrix([[k1 + k2, -k2], [-k2, k2]])
    assert model.M == sp.diag(m1, m2)
    assert model.C == sp.zeros(2, 2)


def test_a_list_of_one_coordinate_is_accepted():
    model = EnergyModel(m1 * v(x1)**2 / 2, k1 * x1**2 / 2, [x1])
    assert model.coordinates == (x1,)
    assert model.mdof().K == sp.Matrix([[k1]])


def test_several_coordinates_refuse_the_one_coordinate_methods():
    _, energy = chain_pair()
    for call in (energy.equation_of_motion, energy.equilibria, energy.sdof,
                 energy.rayleigh_frequency, energy.steps):
        with pytest.raises(ModelError, match=r"is for one coordinate; this model has 2 \(x_1\(t\), "
                                             r"x_2\(t\)\): use \.equations_of_motion\(\)"):
            call()


def test_the_latex_of_several_generalized_forces():
    _, energy = damped_absorber_pair()
    assert "Q_{1} = F_{0} \\sin" in energy._repr_latex_()


@pytest.mark.parametrize("coords, forcing, error, match", [
    ([], 0, SymvibTypeError, r"non-empty list of them, got \[\]"),
    ([x1, "x_2"], 0, SymvibTypeError, r"an applied function of t"),
    ([x1, x1], 0, ModelError, r"the coordinates must be distinct"),
    ([x1, x2], F0, ModelError, r"one generalized force per coordinate, forcing=\[Q_1, …, Q_2\]"),
    ([x1, x2], [F0], ModelError, r"forcing must hold 2 generalized forces, one per coordinate, got 1"),
    ([x1, x2], [0, k1 * x2], ModelError, r"involves x_2\(t\); put a conservative force"),
])
def test_bad_coordinates_and_forces_are_refused(coords, forcing, error, match):
    with pytest.raises(error, match=match):
        EnergyModel(m1 * v(x1)**2 / 2 + m2 * v(x2)**2 / 2, k1 * x1**2 / 2, coords, forcing=forcing)


def test_a_coordinate_without_inertia_is_refused():
    with pytest.raises(ModelError, match=r"does not hold the square of the velocity "
                                         r"Derivative\(x_2\(t\), t\)"):
        EnergyModel(m1 * v(x1)**2 / 2, k1 * x1**2 / 2 + k2 * x2**2 / 2, [x1, x2])


def test_a_nonlinear_two_coordinate_model_names_its_term():
    with pytest.raises(NonlinearModelError, match=r"x_1\(t\)\*\*3"):
        EnergyModel(m1 * v(x1)**2 / 2 + m2 * v(x2)**2 / 2,
                    k1 * x1**4 / 4 + k2 * (x1 - x2)**2 / 2, [x1, x2]).mdof()


def test_the_double_pendulum_linearized_by_hand():
    """Two masses on two rods: about hanging straight down,
    M = [[(m₁+m₂)l₁², m₂l₁l₂], [m₂l₁l₂, m₂l₂²]], K = diag((m₁+m₂)g l₁, m₂ g l₂)."""
    l1, l2, g = sp.symbols("l_1 l_2 g", positive=True)
    a, b = th1, th2
    xa, ya = l1 * sp.sin(a), -l1 * sp.cos(a)
    xb, yb = xa + l2 * sp.sin(b), ya - l2 * sp.cos(b)
    T = (m1 * (xa.diff(t)**2 + ya.diff(t)**2) + m2 * (xb.diff(t)**2 + yb.diff(t)**2)) / 2
    V = g * (m1 * ya + m2 * yb)
    pendulum = EnergyModel(T, V, [a, b])
    with pytest.raises(NonlinearModelError):
        pendulum.mdof()
    model = pendulum.linearized(about=[0, 0]).mdof()
    assert (model.M - sp.Matrix([[(m1 + m2) * l1**2, m2 * l1 * l2],
                                 [m2 * l1 * l2, m2 * l2**2]])).applyfunc(sp.expand) == sp.zeros(2, 2)
    assert (model.K - sp.diag((m1 + m2) * g * l1, m2 * g * l2)).applyfunc(sp.expand) == \
        sp.zeros(2, 2)
    # equal masses and rods: ω² = (2 ∓ √2) g/l, the textbook's double pendulum
    equal = model.M.subs({m2: m1, l2: l1}), model.K.subs({m2: m1, l2: l1})
    w = MDOF(equal[0], None, equal[1]).natural_frequencies()
    assert [sp.simplify(v**2 - (2 + s * sp.sqrt(2)) * g / l1) for v, s in zip(w, (-1, 1))] == [0, 0]


def test_a_weight_on_two_coordinates_is_measured_from_its_equilibrium():
    g = sp.Symbol("g", positive=True)
    model = EnergyModel(m1 * v(x1)**2 / 2 + m2 * v(x2)**2 / 2,
                        k1 * x1**2 / 2 + k2 * (x2 - x1)**2 / 2, [x1, x2],
                        forcing=[m1 * g, m2 * g])
    rest = [(m1 + m2) * g / k1, (m1 + m2) * g / k1 + m2 * g / k2]
    linear = model.linearized(about=rest)
    assert linear.mdof().forcing == sp.zeros(2, 1)
    assert linear.mdof().K == sp.Matrix([[k1 + k2, -k2], [-k2, k2]])


@pytest.mark.parametrize("about, match", [
    ([0], r"about must hold 2 positions, one per coordinate, got \[0\]"),
    ([t, 0], r"about must hold constant positions"),
])
def test_linearizing_two_coordinates_about_a_bad_point_is_named(about, match):
    _, energy = chain_pair()
    with pytest.raises(ModelError, match=match):
        energy.linearized(about=about)


def test_linearizing_two_coordinates_off_equilibrium_names_the_balance():
    _, energy = chain_pair()
    with pytest.raises(NoEquilibriumError, match=r"\[1, 0\] is not an equilibrium: the balance "
                                                 r"of x_1\(t\) at rest there is k_1"):
        energy.linearized(about=[1, 0])
