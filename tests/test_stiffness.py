"""Equivalent stiffnesses (symvib.stiffness), each against its textbook derivation done
here independently: the beam equation EI w'''' = 0 integrated with SymPy for the
supports and the load, Hooke's law along a rod or shaft, the torsion energy of a coil's
wire, the equal-force and equal-deflection conditions of springs in series and parallel."""

import mpmath
import pytest
import sympy as sp

import symvib
from symvib import FreeBody, ModelError, SymvibTypeError, coordinate, spring, stiffness
from symvib.design import solve_design

E, I, l, a, A, G, J, d, D, n, P, T = sp.symbols("E I l a A G J d D n P T", positive=True)
k, k1, k2, k3, m = sp.symbols("k k1 k2 k3 m", positive=True)
s = sp.Symbol("s", real=True)


# --- the beam equation, integrated here -----------------------------------------

#: The derivatives of w that vanish at a support.
SUPPORTS = {"clamped": (0, 1), "pinned": (0, 2), "free": (2, 3)}


def general_deflection(name):
    """The general solution of EI w'''' = 0 on one span, from dsolve."""
    w = sp.Function("w")
    solution = sp.dsolve(w(s).diff(s, 4), w(s)).rhs
    constants = sorted(solution.free_symbols - {s}, key=str)
    renamed = {c: sp.Symbol(f"{name}{i}") for i, c in enumerate(constants)}
    return solution.xreplace(renamed), list(renamed.values())


def deflection_under_load(left, right, length, at):
    """w at the point load P placed at ``at`` on a beam with the given end supports.

    Two spans [0, at] and [at, length]; w, w', w'' continuous at the load and the
    shear jumping by the load: EI (w2''' - w1''') = P there.
    """
    w1, c1 = general_deflection("p")
    w2, c2 = general_deflection("q")
    conditions = [w1.diff(s, order).subs(s, 0) for order in SUPPORTS[left]]
    conditions += [w2.diff(s, order).subs(s, length) for order in SUPPORTS[right]]
    conditions += [(w2 - w1).diff(s, order).subs(s, at) for order in (0, 1, 2)]
    conditions.append(E * I * (w2 - w1).diff(s, 3).subs(s, at) - P)
    constants = sp.solve(conditions, c1 + c2, dict=True)
    assert len(constants) == 1
    return sp.simplify(w1.subs(constants[0]).subs(s, at))


def test_cantilever_is_p_over_the_tip_deflection_of_the_beam_equation():
    """3EI/l³: EI w'''' = 0, w(0) = w'(0) = 0, w''(l) = 0, EI w'''(l) = -P."""
    w, constants = general_deflection("c")
    conditions = [w.subs(s, 0), w.diff(s).subs(s, 0), w.diff(s, 2).subs(s, l),
                  E * I * w.diff(s, 3).subs(s, l) + P]
    (solution,) = sp.solve(conditions, constants, dict=True)
    tip = w.subs(solution).subs(s, l)
    assert sp.simplify(stiffness.cantilever(E, I, l) - P / tip) == 0
    assert stiffness.cantilever(E, I, l) == 3 * E * I / l**3


def test_cantilever_from_the_two_span_solution_with_the_load_at_the_tip():
    """The two-span solver agrees with the one-span one: a check of the solver itself."""
    assert sp.simplify(P / deflection_under_load("clamped", "free", 2 * l, l)
                       - stiffness.cantilever(E, I, l)) == 0


@pytest.mark.parametrize("at", [l / 2, l / 3, l / 5, 3 * l / 4, a])
def test_simply_supported_is_p_over_the_deflection_under_the_load(at):
    """3EIl/(a²(l - a)²) from EI w'''' = 0, pinned at both ends, load P at a."""
    if at == a:
        b = sp.Symbol("b", positive=True)           # l = a + b keeps 0 < a < l known
        expected = P / deflection_under_load("pinned", "pinned", a + b, a)
        assert sp.simplify(stiffness.simply_supported(E, I, a + b, a) - expected) == 0
        return
    expected = P / deflection_under_load("pinned", "pinned", l, at)
    assert sp.simplify(stiffness.simply_supported(E, I, l, at) - expected) == 0


def test_simply_supported_at_midspan_is_48_ei_over_l_cubed():
    assert stiffness.simply_supported(E, I, l) == 48 * E * I / l**3
    assert sp.simplify(stiffness.simply_supported(E, I, l, l / 2) - 48 * E * I / l**3) == 0
    assert sp.simplify(P / deflection_under_load("pinned", "pinned", l, l / 2)
                       - 48 * E * I / l**3) == 0


def test_fixed_fixed_is_p_over_the_midspan_deflection_of_the_clamped_beam():
    """192EI/l³ from EI w'''' = 0, clamped at both ends, load P at midspan."""
    expected = P / deflection_under_load("clamped", "clamped", l, l / 2)
    assert sp.simplify(stiffness.fixed_fixed(E, I, l) - expected) == 0
    assert stiffness.fixed_fixed(E, I, l) == 192 * E * I / l**3


# --- rods, shafts, coils --------------------------------------------------------


def test_axial_rod_from_ea_u_double_prime_zero():
    """EA/l: EA u'' = 0, u(0) = 0, EA u'(l) = P (Hooke's law along the rod)."""
    u = sp.Function("u")
    solution = sp.dsolve(u(s).diff(s, 2), u(s),
                         ics={u(0): 0, u(s).diff(s).subs(s, l): P / (E * A)}).rhs
    assert sp.simplify(stiffness.axial_rod(E, A, l) - P / solution.subs(s, l)) == 0


def test_shaft_from_gj_theta_double_prime_zero():
    """GJ/l: GJ θ'' = 0, θ(0) = 0, GJ θ'(l) = T (torsion of a circular shaft)."""
    theta = sp.Function("theta")
    solution = sp.dsolve(theta(s).diff(s, 2), theta(s),
                         ics={theta(0): 0, theta(s).diff(s).subs(s, l): T / (G * J)}).rhs
    assert sp.simplify(stiffness.shaft(G, J, l) - T / solution.subs(s, l)) == 0


def test_helical_spring_from_the_torsion_energy_of_the_wire():
    """Gd⁴/(8D³n): the wire of length πDn carries the torque PD/2; δ = ∂U/∂P (Castigliano)."""
    wire_polar_moment = sp.pi * d**4 / 32
    energy = sp.integrate((P * D / 2) ** 2 / (2 * G * wire_polar_moment), (s, 0, sp.pi * D * n))
    deflection = sp.diff(energy, P)
    assert sp.simplify(stiffness.helical_spring(G, d, D, n) - P / deflection) == 0
    assert stiffness.helical_spring(G, d, D, n) == G * d**4 / (8 * D**3 * n)


# --- combinations ---------------------------------------------------------------


def series_from_equal_forces(*ks):
    """k_eq = F/δ when each spring of a chain, stretched δ in all, carries the same F."""
    delta = sp.Symbol("delta", positive=True)
    nodes = sp.symbols(f"u1:{len(ks)}")
    positions = [0, *nodes, delta]
    forces = [kk * (positions[i + 1] - positions[i]) for i, kk in enumerate(ks)]
    equal = [forces[i] - forces[i + 1] for i in range(len(ks) - 1)]
    (solution,) = sp.solve(equal, nodes, dict=True) if nodes else [{}]
    return sp.simplify(forces[0].subs(solution) / delta)


@pytest.mark.parametrize("ks", [(k1,), (k1, k2), (k1, k2, k3), (k1, 2 * k1, 3 * k1)])
def test_series_from_the_equal_force_condition(ks):
    assert sp.simplify(stiffness.series(*ks) - series_from_equal_forces(*ks)) == 0


@pytest.mark.parametrize("ks", [(k1,), (k1, k2), (k1, k2, k3)])
def test_parallel_from_the_equal_deflection_condition(ks):
    delta = sp.Symbol("delta", positive=True)
    force = sum(kk * delta for kk in ks)
    assert sp.simplify(stiffness.parallel(*ks) - force / delta) == 0


@pytest.mark.parametrize(("ks", "expected"), [
    ((k1, k2), k1 * k2 / (k1 + k2)),
    ((300, 600), 200),
    ((0.1, 0.1), sp.Rational(1, 20)),
    ((k1, k1, k1, k1), k1 / 4),
])
def test_series_exact_values(ks, expected):
    assert sp.simplify(stiffness.series(*ks) - expected) == 0
    assert not stiffness.series(*ks).atoms(sp.Float)


def test_parallel_and_series_take_floats_as_exact_rationals():
    assert stiffness.parallel(0.1, 0.2) == sp.Rational(3, 10)
    assert stiffness.cantilever(200e9, 1e-6, 2) == 75000


@pytest.mark.parametrize("fraction", [sp.Rational(1, 2), sp.Rational(1, 3), sp.Rational(2, 7),
                                      sp.Rational(9, 10)])
def test_cut_spring_pieces_in_series_are_the_whole_spring(fraction):
    """The two pieces of a uniform spring, in series, give it back."""
    pieces = stiffness.series(stiffness.cut_spring(k, fraction),
                              stiffness.cut_spring(k, 1 - fraction))
    assert sp.simplify(pieces - k) == 0


def test_cut_spring_n_equal_pieces():
    assert stiffness.cut_spring(k, sp.Rational(1, 5)) == 5 * k
    assert sp.simplify(stiffness.series(*[stiffness.cut_spring(k, sp.Rational(1, 5))] * 5)
                       - k) == 0
    assert stiffness.cut_spring(k, 1) == k


# --- usable as a spring -------------------------------------------------------------


def test_series_stiffness_is_the_stiffness_of_a_spring_and_of_the_sdof_model():
    x = coordinate("x")
    force = spring(stiffness.series(k1, k2), x)
    assert sp.simplify(force.expr + k1 * k2 / (k1 + k2) * x) == 0
    wn = FreeBody(m, x, [force]).sdof().natural_frequency
    assert sp.simplify(wn - sp.sqrt(k1 * k2 / (m * (k1 + k2)))) == 0


def test_cantilever_under_a_mass_gives_sqrt_3ei_over_m_l_cubed():
    x = coordinate("x")
    wn = FreeBody(m, x, [spring(stiffness.cantilever(E, I, l), x)]).sdof().natural_frequency
    assert sp.simplify(wn - sp.sqrt(3 * E * I / (m * l**3))) == 0


def test_shaft_stiffness_on_an_angle_coordinate():
    """A disc of moment of inertia J0 on a shaft: ωn = sqrt(GJ/(l J0))."""
    J0 = sp.Symbol("J_0", positive=True)
    theta = coordinate("theta")
    wn = FreeBody(J0, theta, [spring(stiffness.shaft(G, J, l), theta)]).sdof().natural_frequency
    assert sp.simplify(wn - sp.sqrt(G * J / (l * J0))) == 0


def test_shaft_stiffness_as_a_torsional_spring():
    if not hasattr(symvib, "torsional_spring"):
        pytest.skip("symvib.torsional_spring is not on this branch yet")
    J0 = sp.Symbol("J_0", positive=True)
    theta = coordinate("theta")
    moment = symvib.torsional_spring(stiffness.shaft(G, J, l), theta)
    wn = FreeBody(J0, theta, [moment]).sdof().natural_frequency
    assert sp.simplify(wn - sp.sqrt(G * J / (l * J0))) == 0


# --- textbook problems ------------------------------------------------------------


def test_thomson_2_2_a_second_spring_in_series_halves_fn():
    """Thomson, Theory of Vibration, problem 2-2 style: k2 in series lowers fn to fn/2
    exactly when k2 = k1/3."""
    x = coordinate("x")
    alone = FreeBody(m, x, [spring(k1, x)]).sdof().natural_frequency
    both = FreeBody(m, x, [spring(stiffness.series(k1, k2), x)]).sdof().natural_frequency
    assert solve_design(sp.Eq(both, alone / 2), k2) == (k1 / 3,)


def test_rao_example_2_1_style_water_tank_on_a_cantilever_column():
    """Rao, Mechanical Vibrations, Example 2.1 style: a tank of weight 6e5 lb on a
    tubular concrete column 300 ft high (outer/inner diameters 10/8 ft, E = 4e6 psi),
    the column a cantilever. The book's rounded values: ωn = 0.9977 rad/s,
    τn = 6.2977 s."""
    outer, inner = 120, 96                                    # in
    second_moment = sp.pi / 64 * (outer**4 - inner**4)       # in^4
    k_column = stiffness.cantilever(4e6, second_moment, 3600)  # lb/in
    assert k_column == 3 * 4 * 10**6 * second_moment / 3600**3
    mass = sp.Rational(600000) / sp.Rational("386.4")         # lb s²/in
    x = coordinate("x")
    wn = FreeBody(mass, x, [spring(k_column, x)]).sdof().natural_frequency
    assert abs(float(k_column) - 1545.66) < 0.01
    assert abs(float(wn) - 0.9977) < 5e-5
    assert abs(float(2 * sp.pi / wn) - 6.2977) < 5e-5


def test_pump_on_a_clamped_plate_strip_is_192_ei_over_l_cubed():
    """A 75 kg pump at the middle of a steel plate 2 m x 0.5 m x 10 mm clamped along its
    two short edges (a fixed-fixed beam, E = 207 GPa): k = 192EI/l³ = 207 kN/m."""
    width, thickness, span, modulus = sp.Rational(1, 2), sp.Rational(1, 100), 2, 207 * 10**9
    second_moment = width * thickness**3 / 12
    k_plate = stiffness.fixed_fixed(modulus, second_moment, span)
    assert k_plate == 207000
    deflection = deflection_under_load("clamped", "clamped", span, 1).subs(
        {E: modulus, I: second_moment})
    assert sp.simplify(k_plate - P / deflection) == 0
    x = coordinate("x")
    wn = FreeBody(75, x, [spring(k_plate, x)]).sdof().natural_frequency
    expected = mpmath.sqrt(mpmath.mpf(192) * 207e9 * 0.5 * 0.01**3 / 12 / 2**3 / 75)
    assert abs(float(wn) - float(expected)) < 1e-12 * float(expected)
    assert wn == sp.sqrt(2760)


# --- validation -----------------------------------------------------------------

BEAM_PARAMETERS = [("Young's modulus E", 0), ("second moment of area I", 1), ("length l", 2)]


@pytest.mark.parametrize("function", [stiffness.cantilever, stiffness.fixed_fixed,
                                      stiffness.simply_supported])
@pytest.mark.parametrize(("name", "position"), BEAM_PARAMETERS)
@pytest.mark.parametrize("bad", [0, -2, -0.5])
def test_a_beam_refuses_a_known_nonpositive_parameter(function, name, position, bad):
    arguments = [E, I, l]
    arguments[position] = bad
    with pytest.raises(ModelError, match=f"{name} must be positive, got {sp.nsimplify(bad)}"):
        function(*arguments)


@pytest.mark.parametrize(("function", "arguments", "name"), [
    (stiffness.axial_rod, (0, A, l), "Young's modulus E"),
    (stiffness.axial_rod, (E, -1, l), "cross-section area A"),
    (stiffness.axial_rod, (E, A, 0), "length l"),
    (stiffness.shaft, (-3, J, l), "shear modulus G"),
    (stiffness.shaft, (G, 0, l), "polar moment of area J"),
    (stiffness.shaft, (G, J, -l), "length l"),
    (stiffness.helical_spring, (0, d, D, n), "shear modulus G"),
    (stiffness.helical_spring, (G, -d, D, n), "wire diameter d"),
    (stiffness.helical_spring, (G, d, 0, n), "coil diameter D"),
    (stiffness.helical_spring, (G, d, D, 0), "number of active coils n"),
    (stiffness.cut_spring, (0, sp.Rational(1, 2)), "stiffness k"),
    (stiffness.cut_spring, (k, 0), "fraction"),
    (stiffness.cut_spring, (k, -0.5), "fraction"),
])
def test_refuses_a_known_nonpositive_parameter(function, arguments, name):
    with pytest.raises(ModelError, match=f"^{name} must be positive"):
        function(*arguments)


@pytest.mark.parametrize("value", [sp.I, 1 + 2 * sp.I])
def test_refuses_a_complex_parameter(value):
    with pytest.raises(ModelError, match="length l must be real"):
        stiffness.cantilever(E, I, value)


def test_a_symbol_of_unknown_sign_is_accepted():
    L = sp.Symbol("L")
    assert stiffness.cantilever(E, I, L) == 3 * E * I / L**3


def test_cut_spring_refuses_a_fraction_above_one():
    with pytest.raises(ModelError, match=r"fraction must be in \(0, 1\] .*got 3/2"):
        stiffness.cut_spring(k, 1.5)


@pytest.mark.parametrize("position", [0, 4, 5, -1])
def test_simply_supported_refuses_a_load_outside_the_span(position):
    with pytest.raises(ModelError, match=rf"load position a must be in \(0, l\) = \(0, 4\), "
                                         rf"got {position}"):
        stiffness.simply_supported(E, I, 4, position)


def test_simply_supported_refuses_a_load_known_beyond_a_symbolic_span():
    with pytest.raises(ModelError, match=r"load position a must be in \(0, l\)"):
        stiffness.simply_supported(E, I, l, 2 * l)


@pytest.mark.parametrize("combination", [stiffness.series, stiffness.parallel])
def test_a_combination_needs_a_stiffness(combination):
    with pytest.raises(SymvibTypeError, match=rf"{combination.__name__}\(\) needs at least one "
                                              "stiffness, got none"):
        combination()


@pytest.mark.parametrize("combination", [stiffness.series, stiffness.parallel])
def test_a_combination_refuses_a_list_and_says_to_unpack_it(combination):
    with pytest.raises(SymvibTypeError, match=r"stiffness #1 .* got a list; pass the "
                                              r"stiffnesses as separate arguments"):
        combination([k1, k2])


def test_series_refuses_a_zero_stiffness():
    with pytest.raises(ModelError, match="stiffness #2 of series\\(\\) is zero: a zero "
                                         "stiffness in series is a break in the chain"):
        stiffness.series(k1, 0)


@pytest.mark.parametrize("combination", [stiffness.series, stiffness.parallel])
def test_a_combination_refuses_a_negative_stiffness(combination):
    with pytest.raises(ModelError, match=rf"stiffness #2 of {combination.__name__}\(\) must be "
                                         "non-negative, got -5"):
        combination(k1, -5)


def test_parallel_accepts_a_zero_stiffness():
    assert stiffness.parallel(k1, 0) == k1


def test_a_string_is_refused_with_the_hint_to_parse_it():
    with pytest.raises(SymvibTypeError, match="length l must be a number or a SymPy "
                                              "expression, got the string 'l'"):
        stiffness.cantilever(E, I, "l")
