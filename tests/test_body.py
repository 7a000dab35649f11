"""The free body: Newton's second law (Eq. 6), static equilibrium (Eq. 5), the
shift of origin (Eq. 6), fn from the static deflection (Eqs. 12-13), several and
attached masses (rotating unbalance, Eq. 37)."""

import dataclasses

import pytest
import sympy as sp

from symvib import (
    SDOF, Force, FreeBody, ModelError, NoEquilibriumError, NonlinearModelError, SymvibTypeError,
    coordinate, damper, harmonic_force, natural_frequency_from_deflection, spring, t, weight,
)
from symvib.forces import Damper, Spring

x = coordinate("x")
y = coordinate("y")
m, c, k, g, Delta, F0, w, P = sp.symbols("m c k g Delta F_0 omega P", positive=True)
M, e, m1, m2, a = sp.symbols("M e m_1 m_2 a", positive=True)
xdd = x.diff(t, 2)
xd = x.diff(t)


def fig2(offset=Delta, *more):
    """The seed's Fig. 2: a mass on a spring under its weight."""
    return FreeBody(m, x, [weight(m, g), spring(k, x, offset=offset), *more])


# --- Newton's second law (Eq. 6) ----------------------------------------

@pytest.mark.parametrize(
    "body, lhs, rhs",
    [
        (fig2(), m * xdd, m * g - k * (Delta + x)),
        (fig2(0), m * xdd, m * g - k * x),
        (fig2(Delta, damper(c, x)), m * xdd, m * g - k * (Delta + x) - c * xd),
        (FreeBody(m, x, [spring(k, x), harmonic_force(F0, w)]), m * xdd,
         -k * x + F0 * sp.sin(w * t)),
        (FreeBody(m, x, []), m * xdd, 0),
    ],
)
def test_eq6_equation_of_motion_before_the_shift(body, lhs, rhs):
    """Eq. 6: m ẍ = ΣF = w − k(Δ + x), the forces as given."""
    eom = body.equation_of_motion()
    assert isinstance(eom, sp.Equality)
    assert eom.lhs == lhs
    assert eom.rhs == rhs


def test_eq6_net_force_is_the_sum_of_the_forces():
    """Eq. 6: ΣF is the plain sum of the forces' expressions."""
    assert fig2().net_force() == m * g - k * (Delta + x)


def test_eq6_body_is_immutable():
    """Eq. 6: a FreeBody is a frozen value; the forces are a tuple."""
    body = fig2()
    assert isinstance(body.forces, tuple)
    with pytest.raises(dataclasses.FrozenInstanceError):
        body.mass = 2 * m


# --- static equilibrium (Eq. 5) -----------------------------------------

def test_eq5_static_deflection_from_a_symbolic_offset():
    """Eq. 5: k Δ = w = m g, so Δ = m g/k."""
    solution = fig2().static_equilibrium()
    assert solution == {Delta: m * g / k}
    assert sp.Eq(k * Delta, weight(m, g).expr).subs(solution) is sp.true


def test_eq5_equilibrium_position_without_offset():
    """Eq. 5: with x from the unstretched spring, the equilibrium is x = m g/k."""
    assert fig2(0).static_equilibrium() == {x: m * g / k}


@pytest.mark.parametrize(
    "body, solve_for, expected",
    [
        (fig2(), x, {x: m * g / k - Delta}),
        (fig2(), k, {k: m * g / Delta}),
        (fig2(), Delta, {Delta: m * g / k}),
        (FreeBody(m, x, [spring(k, x)]), None, {x: 0}),
        (FreeBody(m, x, [damper(c, x)]), None, {x: 0}),
        (FreeBody(m, x, [P, spring(k, x)]), None, {x: P / k}),
        (FreeBody(m, x, [weight(m, g), spring(k, x), spring(2 * k, x)]), None, {x: g * m / (3 * k)}),
        (FreeBody(m, x, [weight(m, g), -k * x**3]), None, {x: (g * m / k) ** sp.Rational(1, 3)}),
    ],
)
def test_eq5_static_equilibrium_cases(body, solve_for, expected):
    """Eq. 5: the balance of the constant loads at rest, for the unknown asked."""
    got = body.static_equilibrium(solve_for=solve_for)
    assert got.keys() == expected.keys()
    for key, value in expected.items():
        assert sp.simplify(got[key] - value) == 0


def test_eq5_time_varying_loads_do_not_shift_the_equilibrium():
    """Eq. 5: only constant loads enter the static balance; F0 sin ωt does not."""
    body = fig2(0, harmonic_force(F0, w))
    assert body.static_equilibrium() == {x: m * g / k}


# --- shift of origin (Eq. 6) --------------------------------------------

@pytest.mark.parametrize("offset", [Delta, 0])
def test_eq6_about_equilibrium_gives_m_xddot_equals_minus_k_x(offset):
    """Eq. 6: with k Δ = w, m ẍ = −k x; the weight drops out of the forces."""
    moved = fig2(offset).about_equilibrium()
    assert moved.equation_of_motion() == sp.Eq(m * xdd, -k * x)
    assert [f.label for f in moved.forces] == ["spring"]
    assert moved.forces == (spring(k, x),)


@pytest.mark.parametrize("offset", [Delta, 0])
def test_eq16_about_equilibrium_keeps_the_damper(offset):
    """Eq. 16: the damper is unchanged by the shift: m ẍ = −k x − c ẋ."""
    moved = fig2(offset, damper(c, x)).about_equilibrium()
    assert moved.equation_of_motion() == sp.Eq(m * xdd, -k * x - c * xd)
    assert moved.forces == (spring(k, x), damper(c, x))
    assert isinstance(moved.forces[1], Damper)


def test_eq6_about_equilibrium_keeps_a_moving_support():
    """Eq. 6 with a support moving as y(t): only the static part of the spring force goes."""
    moved = fig2(Delta - y).about_equilibrium()
    assert moved.forces == (spring(k, x, offset=-y),)
    assert moved.sdof() == SDOF(m, 0, k, k * y)


def test_eq6_about_equilibrium_of_a_body_without_constant_loads_is_the_same():
    """Eq. 6: with no weight or preload there is nothing to remove."""
    body = FreeBody(m, x, [spring(k, x), damper(c, x), harmonic_force(F0, w)])
    assert body.about_equilibrium() == body
    assert not body.has_constant_loads()
    assert fig2().has_constant_loads()


@pytest.mark.parametrize(
    "body, expected",
    [
        (fig2(), SDOF(m, 0, k)),
        (fig2(0), SDOF(m, 0, k)),
        (fig2(Delta, damper(c, x)), SDOF(m, c, k)),
        (fig2(0, damper(c, x), harmonic_force(F0, w)), SDOF(m, c, k, F0 * sp.sin(w * t))),
        (FreeBody(m, x, [-k * x, -c * xd]), SDOF(m, c, k)),
        (FreeBody(m, x, [m * g, -k * (x + Delta)]), SDOF(m, 0, k)),
        (FreeBody(m, x, [weight(m, g), -k * x, F0 * sp.cos(w * t)]), SDOF(m, 0, k, F0 * sp.cos(w * t))),
    ],
)
def test_eq15_sdof_measured_from_equilibrium(body, expected):
    """Eqs. 6, 15: sdof() measures x from the static equilibrium, so w drops out."""
    assert body.sdof() == expected


def test_eq15_sdof_can_keep_the_constant_loads():
    """Eq. 15: with about_equilibrium=False the weight stays in the forcing."""
    assert fig2(0).sdof(about_equilibrium=False) == SDOF(m, 0, k, m * g)


# --- fn from the static deflection (Eqs. 12-13) --------------------------

def test_eq13_natural_frequency_from_deflection():
    """Eq. 13: fn = (1/2π) sqrt(g/Δ)."""
    assert natural_frequency_from_deflection(Delta, g) == sp.sqrt(g / Delta) / (2 * sp.pi)


def test_eq13_with_the_static_deflection_equals_eq12():
    """Eqs. 12-13: with Δ = m g/k from Eq. 5, (1/2π) sqrt(g/Δ) = (1/2π) sqrt(k/m)."""
    body = fig2()
    deflection = body.static_equilibrium()[Delta]
    fn = natural_frequency_from_deflection(deflection, g)
    assert sp.simplify(fn - sp.sqrt(k / m) / (2 * sp.pi)) == 0
    assert sp.simplify(fn - body.sdof().natural_frequency_hz) == 0


# --- several and attached masses (Eq. 37) --------------------------------

@pytest.mark.parametrize(
    "masses, total",
    [
        ([m1, m2], m1 + m2),
        ((m, 2), m + 2),
        ([0.5, 1.5], 2),
        ([m], m),
    ],
)
def test_eq6_several_masses_move_together(masses, total):
    """Eq. 6: point masses on one coordinate add: (m1 + m2) ẍ = −k x."""
    body = FreeBody(masses, x, [spring(k, x)])
    assert body.mass == total
    assert body.equation_of_motion() == sp.Eq(total * xdd, -k * x)
    assert body.sdof() == SDOF(total, 0, k)


def test_eq37_rotating_unbalance_equation_of_motion():
    """Eq. 37 (Fig. 10): (M − m) ẍ + m d²/dt²(x + e sin ωt) = −k x − c ẋ."""
    body = FreeBody(M - m, x, [spring(k, x), damper(c, x)],
                    attached=[(m, x + e * sp.sin(w * t))])
    eom = body.equation_of_motion()
    assert eom.lhs == (M - m) * xdd + m * sp.diff(x + e * sp.sin(w * t), t, 2)
    assert eom.rhs == -k * x - c * xd
    assert body.total_mass == M


def test_eq37_rotating_unbalance_sdof():
    """Eq. 37: M ẍ + c ẋ + k x = m e ω² sin ωt, exactly."""
    body = FreeBody(M - m, x, [spring(k, x), damper(c, x)],
                    attached=[(m, x + e * sp.sin(w * t))])
    model = body.sdof()
    assert model.mass == M
    assert model.damping == c
    assert model.stiffness == k
    assert model.forcing == m * e * w**2 * sp.sin(w * t)


def test_eq37_unbalance_hanging_under_its_weight():
    """Eqs. 5, 37: with the weight M g and x from the unstretched spring, the shift
    removes the weight and moves the eccentric mass with the body."""
    body = FreeBody(M - m, x, [weight(M, g), spring(k, x), damper(c, x)],
                    attached=[(m, x + e * sp.sin(w * t))])
    assert body.static_equilibrium() == {x: M * g / k}
    moved = body.about_equilibrium()
    assert moved.attached == ((m, x + M * g / k + e * sp.sin(w * t)),)
    assert body.sdof() == SDOF(M, c, k, m * e * w**2 * sp.sin(w * t))


# --- nonlinear and unbalanced bodies -------------------------------------

@pytest.mark.parametrize(
    "forces",
    [
        [-k * x**3],
        [spring(k, x), -k * x**3],
        [weight(m, g), -k * x - k * x**3],
        [weight(m, g), spring(k, x, offset=Delta), -k * x**3],
    ],
)
def test_eq15_nonlinear_spring_raises_naming_the_term(forces):
    """Eq. 15 is linear: a spring force −k x³ is named, whatever else acts."""
    with pytest.raises(NonlinearModelError, match=r"nonlinear: the term k\*x\(t\)\*\*3 ") as info:
        FreeBody(m, x, forces).sdof()
    assert info.value.term == k * x**3


def test_eq15_nonlinear_attached_position_raises():
    """Eq. 15: an attached mass at x² brings the nonlinear term 2 m ẋ²."""
    with pytest.raises(NonlinearModelError, match=r"the term 2\*m\*Derivative\(x\(t\), t\)\*\*2"):
        FreeBody(m, x, [spring(k, x)], attached=[(m, x**2)]).sdof()


NO_SPRING = r"no static equilibrium: the constant load P is not balanced by any force " \
            r"that depends on x\(t\) \(is there a spring\?\)"


@pytest.mark.parametrize("method", ["static_equilibrium", "about_equilibrium"])
def test_eq5_constant_load_without_spring_has_no_equilibrium(method):
    """Eq. 5: k Δ = w needs a spring; a constant load alone is not balanced."""
    body = FreeBody(m, x, [P, damper(c, x)])
    with pytest.raises(NoEquilibriumError, match=NO_SPRING):
        getattr(body, method)()


def test_eq6_sdof_of_a_constant_load_without_spring_says_what_to_do():
    """Eq. 6: sdof() cannot measure from an equilibrium there is none of, and says
    how to keep the load in the forcing instead."""
    body = FreeBody(m, x, [P, damper(c, x)])
    with pytest.raises(NoEquilibriumError,
                       match=NO_SPRING + r"; pass about_equilibrium=False to keep"):
        body.sdof()
    assert body.sdof(about_equilibrium=False) == SDOF(m, c, 0, P)


@pytest.mark.parametrize(
    "forces, match",
    [
        ([weight(m, g), -k * x**2],
         r"the static balance g\*m - k\*x\(t\)\*\*2 = 0 has no unique solution for x\(t\) "
         r"\(found -sqrt\(g\)\*sqrt\(m\)/sqrt\(k\), sqrt\(g\)\*sqrt\(m\)/sqrt\(k\)\)"),
        ([weight(m, g), k * sp.exp(x)],
         r"the static balance g\*m \+ k\*exp\(x\(t\)\) = 0 has no real solution for x\(t\)"),
        ([weight(m, g), -k * x - sp.cos(x) * x**5],
         r"cannot solve the static balance g\*m - k\*x\(t\) - x\(t\)\*\*5\*cos\(x\(t\)\) = 0 "
         r"for x\(t\)"),
    ],
)
def test_eq5_static_balance_without_a_unique_solution(forces, match):
    """Eq. 5: a balance with none, several or no found roots is refused, stated in x(t)."""
    with pytest.raises(NoEquilibriumError, match=match):
        FreeBody(m, x, forces).static_equilibrium()


@pytest.mark.parametrize("solve_for", [Delta, k])
def test_eq5_solve_for_a_symbol_the_balance_does_not_involve(solve_for):
    """Eq. 5: the balance 0 = 0 fixes no symbol."""
    with pytest.raises(NoEquilibriumError,
                       match=rf"the static balance 0 = 0 does not involve {solve_for}"):
        FreeBody(m, x, [-k * x]).static_equilibrium(solve_for=solve_for)


@pytest.mark.parametrize("solve_for", ["Delta", 2 * k, 1])
def test_eq5_solve_for_must_be_a_symbol_or_the_coordinate(solve_for):
    """Eq. 5: the unknown is a symbol (Δ, k, ...) or x(t)."""
    with pytest.raises(SymvibTypeError, match=r"solve_for must be a symbol or the coordinate x\(t\)"):
        fig2().static_equilibrium(solve_for=solve_for)


def test_eq6_steadily_accelerating_attached_mass_is_not_removed():
    """Eq. 6: a constant inertial load (attached mass at x + a t²/2) shifts the
    equilibrium, but cannot be cancelled by the forces."""
    body = FreeBody(m, x, [weight(m, g), spring(k, x)], attached=[(m, x + a * t**2 / 2)])
    assert body.static_equilibrium() == {x: m * (g - a) / k}
    with pytest.raises(NoEquilibriumError,
                       match=r"cannot measure x\(t\) from the static equilibrium: the constant "
                             r"forces there sum to a\*m, not 0"):
        body.about_equilibrium()


# --- bad input -----------------------------------------------------------

@pytest.mark.parametrize(
    "mass, error, match",
    [
        (0, ModelError, r"mass must be positive, got 0"),
        (-m, ModelError, r"mass must be positive, got -m"),
        (sp.I * m, ModelError, r"^mass must be real, got I\*m$"),
        (m * t, ModelError, r"^mass must be constant, got m\*t, which depends on t$"),
        (m * (1 + x**2), ModelError, r"mass must be constant, got m\*\(x\(t\)\*\*2 \+ 1\)"),
        ("m", SymvibTypeError, r"mass must be a number or a SymPy expression, got the string 'm'"),
        (float("nan"), ModelError, r"mass must be finite, got nan"),
        ([], ModelError, r"FreeBody needs at least one mass, got an empty sequence"),
        ([m, -m], ModelError, r"mass #2 must be positive, got -m"),
        ([m, "m"], SymvibTypeError, r"mass #2 must be a number .* got the string 'm'"),
        ([m, m * t], ModelError, r"mass #2 must be constant"),
        ([m, sp.I], ModelError, r"^mass #2 must be real, got I$"),
        (sp.Symbol("M") + sp.I * sp.Symbol("M"), ModelError,
         r"^mass must be real, got M \+ I\*M, whose imaginary part M is not zero$"),
    ],
)
def test_eq6_mass_must_be_a_positive_constant(mass, error, match):
    """Eq. 6: m in m ẍ is positive and constant."""
    with pytest.raises(error, match=match):
        FreeBody(mass, x, [spring(k, x)])


@pytest.mark.parametrize("bad", ["x", sp.Symbol("x"), x.diff(t), sp.Function("x")(2 * t)])
def test_eq6_body_needs_a_coordinate(bad):
    """Eq. 6: the body moves along the coordinate x(t)."""
    with pytest.raises(SymvibTypeError, match=r"FreeBody needs the coordinate as an applied function"):
        FreeBody(m, bad, [])


@pytest.mark.parametrize(
    "forces, match",
    [
        ([sp.Eq(m * xdd, -k * x)], r"force #1 must be a Force or a SymPy expression, got Equality"),
        (["-k*x"], r"force #1 must be a Force or a SymPy expression, got str '-k\*x'"),
        ([spring(k, x), None], r"force #2 must be a Force or a SymPy expression, got NoneType"),
        ("-k*x", r"forces must be an iterable of forces, got the string '-k\*x'; parse text"),
        (None, r"forces must be an iterable of forces, got None"),
        ([True], r"force #1 must be .* got bool True"),
    ],
)
def test_eq6_forces_must_be_forces(forces, match):
    """Eq. 6: ΣF holds forces or expressions; equations and text are refused."""
    with pytest.raises(SymvibTypeError, match=match):
        FreeBody(m, x, forces)


@pytest.mark.parametrize(
    "forces, expected",
    [
        (spring(k, x), (spring(k, x),)),
        (-k * x, (Force("F1", -k * x),)),
        (5, (Force("F1", 5),)),
        ((f for f in [spring(k, x), -c * xd]), (spring(k, x), Force("F2", -c * xd))),
    ],
)
def test_eq6_a_single_force_or_any_iterable_is_accepted(forces, expected):
    """Eq. 6: one force on its own, or any iterable of them."""
    assert FreeBody(m, x, forces).forces == expected


@pytest.mark.parametrize(
    "attached, error, match",
    [
        ([m], SymvibTypeError, r"attached mass #1 must be a \(mass, position\) pair .* got m"),
        ((m, x), SymvibTypeError, r"attached mass #1 must be a \(mass, position\) pair .* got m; "
                                  r"attached takes a list of pairs"),
        ([(m,)], SymvibTypeError, r"attached mass #1 must be a \(mass, position\) pair"),
        ([(m, x), (m, x, 1)], SymvibTypeError, r"attached mass #2 must be a \(mass, position\) pair"),
        (None, SymvibTypeError, r"attached must be an iterable of \(mass, position\) pairs, got None"),
        (m, SymvibTypeError, r"attached must be an iterable of \(mass, position\) pairs, got m"),
        ([(-m, x)], ModelError, r"attached mass #1 must be positive, got -m"),
        ([(m * t, x)], ModelError, r"attached mass #1 must be constant"),
        ([("m", x)], SymvibTypeError, r"attached mass #1 must be a number .* the string 'm'"),
        ([(m, "x + e")], SymvibTypeError,
         r"position of attached mass #1 must be a number .* the string 'x \+ e'"),
        ([(m, float("inf"))], ModelError, r"position of attached mass #1 must be finite"),
        ([(m, x + sp.I * sp.Symbol("e") * sp.sin(t))], ModelError,
         r"^position of attached mass #1 must be real, got I\*e\*sin\(t\) \+ x\(t\), whose "
         r"imaginary part e\*sin\(t\) is not zero$"),
    ],
)
def test_eq37_attached_masses_are_mass_position_pairs(attached, error, match):
    """Eq. 37: each attached mass is a (mass, position) pair such as (m, x + e sin ωt)."""
    with pytest.raises(error, match=match):
        FreeBody(M - m, x, [spring(k, x)], attached=attached)


def test_eq6_spring_force_kept_as_a_spring_after_the_shift():
    """Eq. 6: after the shift the spring is still a Spring, of the same stiffness."""
    (force,) = fig2().about_equilibrium().forces
    assert isinstance(force, Spring)
    assert force.stiffness == k
    assert force.offset == 0


@pytest.mark.parametrize("force, match", [
    (sp.I * k * x, r"^force 'F2' must be real, got I\*k\*x\(t\), whose imaginary part k\*x\(t\) is not "
     r"zero$"),
    (-sp.Symbol("b") * (1 + sp.I) * x.diff(t) + sp.I * x.diff(t),
     r"^force 'F2' must be real, got .*, whose imaginary part -\(b - 1\)\*Derivative\(x\(t\), t\) "
     r"is not zero$"),
])
def test_eq6_forces_on_the_body_are_real(force, match):
    """Eq. 6: ΣF is real: a force SymPy cannot prove real, with I in it, is refused."""
    with pytest.raises(ModelError, match=match):
        FreeBody(m, x, [spring(k, x), force])


def test_eq6_plain_symbols_are_real_parameters():
    """Eq. 6: symbols without assumptions are taken as real, as symvib.parse writes them."""
    M, K, C = sp.symbols("M K C")
    model = FreeBody(M, x, [spring(K, x), damper(C, x), sp.sqrt(K * M) * sp.sin(t)]).sdof()
    assert (model.mass, model.damping, model.stiffness, model.forcing) == (
        M, C, K, sp.sqrt(K * M) * sp.sin(t))


def test_a_mass_given_as_weight_over_g_stays_the_mass():
    """m = W/g: c_c = 2 sqrt(m k) (Eq. 14) of the body's own m, c, k, not of W, c g, k g."""
    W, c, k, F0 = sp.symbols("W c k F_0", positive=True)
    x = coordinate("x")
    model = FreeBody(W / g, x, [spring(k, x), damper(c, x), F0 * sp.sin(3 * t)]).sdof()
    assert (model.mass, model.damping, model.stiffness) == (W / g, c, k)
    assert model.forcing == F0 * sp.sin(3 * t)
    assert sp.simplify(model.critical_damping - 2 * sp.sqrt(W * k / g)) == 0
