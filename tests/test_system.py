"""symvib.System: several free bodies coupled by their forces, to M, C, K (issue: several
degrees of freedom). Each body's equation is Newton's law for it (Eq. 6 per body)."""

import pytest
import sympy as sp

from symvib import (
    MDOF, FreeBody, ModelError, NoEquilibriumError, SymvibTypeError, System, coordinate,
    damper, harmonic_force, omega, spring, t, torsional_spring, weight,
)

x1, x2 = coordinate("x_1"), coordinate("x_2")
m1, m2, k1, k2, c1, c2, g, F0 = sp.symbols("m_1 m_2 k_1 k_2 c_1 c_2 g F_0", positive=True)


def chain(*extra1, extra2=()):
    return System([FreeBody(m1, x1, [spring(k1, x1), damper(c1, x1), spring(k2, x1 - x2),
                                     damper(c2, x1 - x2), *extra1]),
                   FreeBody(m2, x2, list(extra2))])


def test_a_coupling_spring_listed_once_acts_on_both_bodies():
    """k_2 between the masses pulls m_2 with the reaction +k_2 (x_1 - x_2)."""
    first, second = chain().equations_of_motion()
    assert sp.expand(first.rhs - (-k1 * x1 - c1 * x1.diff(t) - k2 * (x1 - x2)
                                  - c2 * (x1.diff(t) - x2.diff(t)))) == 0
    assert sp.expand(second.rhs - (k2 * (x1 - x2) + c2 * (x1.diff(t) - x2.diff(t)))) == 0
    assert first.lhs == m1 * x1.diff(t, 2) and second.lhs == m2 * x2.diff(t, 2)


def test_the_two_mass_chain_gives_its_mass_damping_and_stiffness_matrices():
    model = chain().mdof()
    assert isinstance(model, MDOF)
    assert model.M == sp.Matrix([[m1, 0], [0, m2]])
    assert model.C == sp.Matrix([[c1 + c2, -c2], [-c2, c2]])
    assert model.K == sp.Matrix([[k1 + k2, -k2], [-k2, k2]])


def test_weights_are_removed_by_measuring_from_static_equilibrium():
    """Eqs. 5-6 per body: x_1 rests at g (m_1 + m_2)/k_1 and x_2 a further m_2 g/k_2 down."""
    system = chain(weight(m1, g), extra2=[weight(m2, g)])
    rest = system.static_equilibrium()
    assert sp.simplify(rest[x1] - g * (m1 + m2) / k1) == 0
    assert sp.simplify(rest[x2] - rest[x1] - m2 * g / k2) == 0
    model = system.mdof()
    assert model.forcing == sp.zeros(2, 1)
    assert model.K == chain().mdof().K
    assert system.mdof(about_equilibrium=False).forcing == sp.Matrix([m1 * g, m2 * g])


def test_natural_frequencies_of_two_equal_masses_and_springs():
    """m_1 = m_2 = m, k_1 = k_2 = k: ω² = (3 ∓ √5) k/(2m), the textbook 2-DOF chain."""
    m, k = sp.symbols("m k", positive=True)
    system = System([FreeBody(m, x1, [spring(k, x1), spring(k, x1 - x2)]), FreeBody(m, x2, [])])
    low, high = system.mdof().natural_frequencies()
    assert sp.simplify(low**2 - (3 - sp.sqrt(5)) * k / (2 * m)) == 0
    assert sp.simplify(high**2 - (3 + sp.sqrt(5)) * k / (2 * m)) == 0


def test_the_undamped_absorber_holds_the_main_mass_still_at_its_own_frequency():
    """Main mass m_1 on k_1 driven by F_0 sin ωt, absorber m_2 on k_2: X_1 = 0 at ω² = k_2/m_2."""
    system = System([FreeBody(m1, x1, [spring(k1, x1), spring(k2, x1 - x2),
                                       harmonic_force(F0, omega)]),
                     FreeBody(m2, x2, [])])
    receptance = system.mdof().frf()
    assert sp.simplify(receptance[0, 0].subs(omega, sp.sqrt(k2 / m2))) == 0


def test_torsional_shafts_couple_two_discs():
    th1, th2 = coordinate("theta_1", angular=True), coordinate("theta_2", angular=True)
    J1, J2, kt1, kt2 = sp.symbols("J_1 J_2 k_t1 k_t2", positive=True)
    system = System([FreeBody(J1, th1, [torsional_spring(kt1, th1),
                                        torsional_spring(kt2, th1 - th2)]),
                     FreeBody(J2, th2, [])])
    assert system.mdof().K == sp.Matrix([[kt1 + kt2, -kt2], [-kt2, kt2]])


def test_bad_systems_are_named():
    with pytest.raises(SymvibTypeError, match="System takes a list of FreeBody objects"):
        System(FreeBody(m1, x1, []))
    with pytest.raises(ModelError, match="each body needs its own coordinate"):
        System([FreeBody(m1, x1, []), FreeBody(m2, x1, [])])
    x3 = coordinate("x_3")
    with pytest.raises(ModelError, match=r"involves x_3\(t\), which no body of the system has"):
        System([FreeBody(m1, x1, [spring(k1, x1 - x3)])])
    with pytest.raises(ModelError, match="is listed on both bodies; list it once"):
        System([FreeBody(m1, x1, [spring(k2, x1 - x2)]), FreeBody(m2, x2, [spring(k2, x2 - x1)])])
    free = System([FreeBody(m1, x1, [spring(k2, x1 - x2), weight(m1, g)]), FreeBody(m2, x2, [])])
    with pytest.raises(NoEquilibriumError, match="no unique static equilibrium"):
        free.static_equilibrium()
