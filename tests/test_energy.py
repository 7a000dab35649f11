"""The energy route: Lagrange's equation from T, V, D gives the linear model of
Eq. 15 (m x'' + c x' + k x = F), its natural frequency (Eq. 7) by Rayleigh's
method, the equilibria and the linearization about them."""

import dataclasses

import pytest
import sympy as sp

from symvib import (
    SDOF, FreeBody, ModelError, NoEquilibriumError, NonlinearModelError, Stability,
    SymvibTypeError,
    TimeVaryingModelError, coordinate, damper, spring, t,
)
from symvib.derivation import Step
from symvib.energy import EnergyModel
from symvib.symbols import g

x, theta = coordinate("x"), coordinate("theta")
xd, thd = x.diff(t), theta.diff(t)
m, c, k, g, l, m_s, a, k_G = sp.symbols("m c k g l m_s a k_G", positive=True)
M, e, w, Y, R, Om, k3 = sp.symbols("M e omega Y R Omega k_3", positive=True)
y = sp.Symbol("y")
J_O = m * k_G**2 + m * a**2


def pendulum():
    return EnergyModel(m * l**2 * thd**2 / 2, m * g * l * (1 - sp.cos(theta)), theta)


def spring_own_mass():
    """A mass m on a spring of mass m_s, whose points move as y/l of the end (Rayleigh)."""
    T = m * xd**2 / 2 + sp.Integral(m_s / l * (y / l * xd)**2 / 2, (y, 0, l))
    return EnergyModel(T, k * x**2 / 2, x)


# --- Lagrange's equation against Newton's (Eq. 15) ----------------------------

def test_spring_mass_damper_from_energy_is_newtons_sdof():
    """T = ½ m ẋ², V = ½ k x², D = ½ c ẋ² give FreeBody's m x'' + c x' + k x = 0 (Eq. 15)."""
    model = EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, dissipation=c * xd**2 / 2)
    newton = FreeBody(m, x, [spring(k, x), damper(c, x)]).equation_of_motion()
    assert model.sdof() == SDOF.from_equation(newton, x) == SDOF(m, c, k, coordinate=x)
    assert model.equation_of_motion() == sp.Eq(m * x.diff(t, 2) + c * xd + k * x, 0)


def test_forcing_is_the_right_side():
    F0 = sp.Symbol("F_0", positive=True)
    model = EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, forcing=F0 * sp.sin(w * t))
    assert model.equation_of_motion().rhs == F0 * sp.sin(w * t)
    assert model.sdof() == SDOF(m, 0, k, F0 * sp.sin(w * t), coordinate=x)


def test_explicit_time_in_T_rotating_unbalance_equals_newton():
    """T may depend on t: the eccentric mass at x + e sin ωt gives Eq. 37's model."""
    T = (M - m) * xd**2 / 2 + m * (xd + e * w * sp.cos(w * t))**2 / 2
    model = EnergyModel(T, k * x**2 / 2, x, dissipation=c * xd**2 / 2)
    body = FreeBody(M - m, x, [spring(k, x), damper(c, x)], attached=[(m, x + e * sp.sin(w * t))])
    assert model.sdof() == body.sdof() == SDOF(M, c, k, m * e * w**2 * sp.sin(w * t), coordinate=x)
    assert model.equilibria() == [0]


def test_explicit_time_in_V_moving_support():
    """V = ½ k (x − Y sin ωt)²: the support's motion is a force k Y sin ωt."""
    model = EnergyModel(m * xd**2 / 2, k * (x - Y * sp.sin(w * t))**2 / 2, x)
    assert model.sdof() == SDOF(m, 0, k, k * Y * sp.sin(w * t), coordinate=x)
    assert model.equilibria() == [0]
    assert model.linearized().sdof() == model.sdof()


# --- the standard systems: pendulum, rolling cylinder, spring's mass, compound pendulum ---

def test_simple_pendulum():
    model = pendulum()
    assert model.equation_of_motion() == sp.Eq(
        m * l**2 * theta.diff(t, 2) + m * g * l * sp.sin(theta), 0)
    assert model.equilibria() == [0, sp.pi]
    linear = model.linearized()
    assert linear.kinetic == m * l**2 * thd**2 / 2
    assert linear.potential == m * g * l * theta**2 / 2
    assert linear.sdof() == SDOF(l**2 * m, 0, g * l * m, coordinate=theta)
    assert linear.sdof().natural_frequency == sp.sqrt(g / l)


def test_pendulum_is_nonlinear_until_linearized():
    with pytest.raises(NonlinearModelError, match=r"sin\(theta\(t\)\).*linearized\(about="):
        pendulum().sdof()


def test_inverted_pendulum_has_negative_stiffness():
    """About θ = π the stiffness is −m g l: an unstable model, accepted, whose free
    response grows as cosh(sqrt(g/l) t)."""
    linear = pendulum().linearized(about=sp.pi)
    assert linear.potential == -m * g * l * theta**2 / 2
    assert linear.effective_stiffness() == -m * g * l
    model = linear.sdof()
    assert model.stability() is Stability.UNSTABLE
    growing = model.free_response(sp.Rational(1, 100), 0).rhs
    assert sp.simplify(growing - sp.cosh(sp.sqrt(g / l) * t) / 100) == 0
    with pytest.raises(ModelError, match="no minimum.*unstable"):
        pendulum().rayleigh_frequency(about=sp.pi)


@pytest.mark.parametrize(
    "model, frequency",
    [
        (EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, dissipation=c * xd**2 / 2), sp.sqrt(k / m)),
        (pendulum(), sp.sqrt(g / l)),
        (EnergyModel(3 * m * xd**2 / 4, k * x**2 / 2, x), sp.sqrt(2 * k / (3 * m))),  # rolling
        (spring_own_mass(), sp.sqrt(k / (m + m_s / 3))),
        (EnergyModel(J_O * thd**2 / 2, m * g * a * (1 - sp.cos(theta)), theta),
         sp.sqrt(m * g * a / J_O)),                                              # compound
        (EnergyModel(m * xd**2 / 2, -k * x**2 / 2 + k3 * x**4 / 4, x), None),  # Duffing, below
    ],
    ids=["spring-mass", "pendulum", "rolling-cylinder", "spring-own-mass", "compound-pendulum",
         "duffing"],
)
def test_natural_frequency_and_rayleigh_agree(model, frequency):
    """ωn of the linearized SDOF (Eq. 7) equals Rayleigh's T_max = V_max frequency."""
    about = 0 if frequency is not None else sp.sqrt(k / k3)
    linear = model.linearized(about=about)
    omega_n = linear.sdof().natural_frequency
    if frequency is None:
        frequency = sp.sqrt(2 * k / m)       # V'' = -k + 3 k3 x² = 2 k at x² = k/k3
    assert sp.simplify(omega_n - frequency) == 0
    assert sp.simplify(model.rayleigh_frequency(about=about) - frequency) == 0


def test_spring_own_mass_adds_a_third():
    """The integral over the spring's mass is carried out: m_eff = m + m_s/3."""
    model = spring_own_mass()
    assert sp.expand(model.energies[0] - (m + m_s / 3) * xd**2 / 2) == 0
    assert model.kinetic.has(sp.Integral)          # the model keeps what was given
    assert model.effective_mass() == m + m_s / 3
    assert model.effective_stiffness() == k
    assert sp.simplify(model.sdof().mass / model.sdof().stiffness - (m + m_s / 3) / k) == 0


def test_compound_pendulum_effective_values():
    model = EnergyModel(J_O * thd**2 / 2, m * g * a * (1 - sp.cos(theta)), theta)
    assert model.effective_mass() == m * k_G**2 + m * a**2
    assert model.effective_stiffness() == m * g * a


# --- equilibria -------------------------------------------------------------

@pytest.mark.parametrize(
    "potential, forcing, expected",
    [
        (k * x**2 / 2, 0, [0]),
        (k * x**2 / 2 - m * g * x, 0, [m * g / k]),                # hanging under its weight
        (k * x**2 / 2, 3 + sp.sin(t), [3 / k]),                    # constant part of Q only
        (-k * x**2 / 2 + k3 * x**4 / 4, 0, [-sp.sqrt(k / k3), 0, sp.sqrt(k / k3)]),
        ((x**2 - 2)**2, 0, [-sp.sqrt(2), 0, sp.sqrt(2)]),
        (-m * g * x, 0, []),                                       # nothing balances the weight
        (1 - sp.cos(x) + (1 - sp.cos(x))**2, 0, [0, sp.pi]),      # periodic: one period
        (sp.sin(x)**2 / 2 - sp.cos(x) / 2, 0, [-2 * sp.pi / 3, 0, 2 * sp.pi / 3, sp.pi]),  # cos = -1/2
    ],
)
def test_equilibria_exact_and_sorted(potential, forcing, expected):
    model = EnergyModel(m * xd**2 / 2, potential, x, forcing=forcing)
    assert model.equilibria() == expected


def test_equilibria_of_a_numeric_polynomial_are_exact_roots():
    model = EnergyModel(xd**2 / 2, x**6 / 6 - x**2, x)
    found = model.equilibria()          # x**5 - 2 x = 0: 0 and ±2**(1/4)
    assert found == [-2**sp.Rational(1, 4), 0, 2**sp.Rational(1, 4)]


def test_equilibria_of_the_bead_on_a_spinning_hoop_name_the_condition():
    """T holds a term in θ alone (the centrifugal effect); its roots depend on g ≤ R Ω²."""
    model = EnergyModel(m * R**2 * (thd**2 + Om**2 * sp.sin(theta)**2) / 2,
                        m * g * R * (1 - sp.cos(theta)), theta)
    with pytest.raises(NoEquilibriumError, match=r"depend on whether g/\(Omega\*\*2\*R\) <= 1"):
        model.equilibria()
    assert sp.simplify(model.linearized().sdof().natural_frequency**2 - (g / R - Om**2)) == 0
    with pytest.raises(ModelError, match="Rayleigh's method needs"):
        model.rayleigh_frequency()
    spinning = EnergyModel((thd**2 + 4 * sp.sin(theta)**2) / 2, 2 * (1 - sp.cos(theta)),
                           theta)                     # m = R = 1, g = 2, Ω = 2: cos θ = 1/2
    assert spinning.equilibria() == [-sp.pi / 3, 0, sp.pi / 3, sp.pi]


@pytest.mark.parametrize(
    "potential, error, match",
    [
        (sp.Integer(0), NoEquilibriumError, "every position is an equilibrium"),
        (k * x**2 / 2 + sp.exp(x), NoEquilibriumError, "cannot list the equilibria exactly"),
        (k * (1 + sp.sin(t)) * x**2 / 2, TimeVaryingModelError, "depends on both the position and t"),
        (-sp.cos(sp.Symbol("b", real=True) * x), NoEquilibriumError, "not known to be positive"),
        (sum(sp.Symbol(f"a{i}", positive=True) * x**i for i in range(2, 9)), NoEquilibriumError,
         "degree 7 with symbolic coefficients"),
        (sum(x**i for i in range(2, 30)), NoEquilibriumError, "degree 28, above the 24"),
        (-k * x**2 / 2 + sp.Symbol("b", real=True) * x**4 / 4, NoEquilibriumError,
         r"SymPy finds Intersection"),
    ],
)
def test_equilibria_that_cannot_be_listed_say_why(potential, error, match):
    with pytest.raises(error, match=match):
        EnergyModel(m * xd**2 / 2, potential, x).equilibria()


def test_equilibria_of_a_huge_balance_are_refused():
    V = sum(sp.cos(i * x) * sp.sin(x / i) for i in range(1, 60))
    with pytest.raises(NoEquilibriumError, match="too large to solve exactly"):
        EnergyModel(m * xd**2 / 2, V, x).equilibria()


# --- linearization ------------------------------------------------------------

@pytest.mark.parametrize(
    "model, about",
    [
        (pendulum(), 0),
        (pendulum(), sp.pi),
        (EnergyModel(m * xd**2 / 2, -k * x**2 / 2 + k3 * x**4 / 4, x, dissipation=c * xd**2 / 2),
         sp.sqrt(k / k3)),
        (EnergyModel((m + M * sp.sin(theta)**2) * thd**2 / 2, m * g * l * (1 - sp.cos(theta)),
                     theta, dissipation=c * (1 + theta**2) * thd**2 / 2), 0),
        (EnergyModel(m * xd**2 / 2, k * x**2 / 2 - m * g * x, x), m * g / k),
    ],
    ids=["pendulum-0", "pendulum-pi", "duffing", "variable-inertia", "hanging"],
)
def test_linearized_equation_is_the_first_order_series(model, about):
    """The linearized equation is the full one's first-order term in ε for q = q_e + ε u."""
    eps = sp.Symbol("epsilon")
    q = model.coordinate
    full = model.equation_of_motion()
    residual = (full.lhs - full.rhs).subs(q, about + eps * q).doit()
    first_order = sp.series(residual, eps, 0, 2).removeO().coeff(eps)
    linear = model.linearized(about=about).equation_of_motion()
    assert sp.simplify(first_order - (linear.lhs - linear.rhs)) == 0


def test_linearized_folds_the_constant_force_into_the_equilibrium():
    model = EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, forcing=3 + sp.sin(t))
    linear = model.linearized(about=3 / k)
    assert linear == EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, forcing=sp.sin(t))


def test_linearized_about_a_non_equilibrium_is_refused():
    with pytest.raises(NoEquilibriumError, match=r"theta\(t\) = 1 is not an equilibrium.*"
                                                 r"sin\(1\).*equilibria are \[0, pi\]"):
        pendulum().linearized(about=1)
    hanging = EnergyModel(m * xd**2 / 2, k * x**2 / 2 - m * g * x, x)
    with pytest.raises(NoEquilibriumError, match=r"-g\*m, not 0; the equilibria are \[g\*m/k\]"):
        hanging.linearized()
    with pytest.raises(ModelError, match="about must be a constant position"):
        pendulum().linearized(about=t)


# --- derivation rows and display ---------------------------------------------

def test_steps_are_true_relations_ending_in_the_equation_of_motion():
    model = EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, dissipation=c * xd**2 / 2)
    rows = model.steps()
    titles = [row[0] for row in rows]
    assert titles == ["Kinetic energy", "Potential energy", "Dissipation function", "Lagrangian",
                      "Generalized momentum ∂L/∂q̇", "Its rate d/dt ∂L/∂q̇", "Derivative ∂L/∂q",
                      "Damping term ∂D/∂q̇", "Lagrange's equation"]
    for title, relation, justification, equation in rows[4:-1]:
        assert sp.simplify(relation.lhs.doit() - relation.rhs) == 0, title
    assert rows[-1][1] == model.equation_of_motion() and rows[-1][3] == "Eq. 15"
    steps = [Step(*row) for row in rows]
    assert steps[-1].equation == "Eq. 15"
    assert pendulum().steps()[-1][3] is None          # nonlinear: not Eq. 15's form


def test_steps_show_the_integral_then_its_value():
    rows = spring_own_mass().steps()
    assert [r[0] for r in rows[:2]] == ["Kinetic energy", "Kinetic energy, integrated"]
    assert rows[0][1].rhs.has(sp.Integral) and not rows[1][1].rhs.has(sp.Integral)


def test_repr_latex():
    model = EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, dissipation=c * xd**2 / 2,
                        forcing=sp.sin(t))
    assert model._repr_latex_() == (
        r"$\displaystyle T = \frac{m \dot{x}^{2}}{2}, \quad V = \frac{k x^{2}}{2}, "
        r"\quad D = \frac{c \dot{x}^{2}}{2}, \quad Q = \sin{\left(t \right)}$")


def test_frozen_and_replace_revalidates():
    model = pendulum()
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.kinetic = 0
    assert dataclasses.replace(model, dissipation=c * thd**2 / 2).dissipation == c * thd**2 / 2
    with pytest.raises(ModelError, match="first time derivative only"):
        dataclasses.replace(model, kinetic=theta.diff(t, 2)**2)


def test_floats_are_exact():
    model = EnergyModel(0.5 * xd**2, 0.25 * x**2, x)
    assert model.kinetic == xd**2 / 2 and model.potential == x**2 / 4


# --- bad input ----------------------------------------------------------------

f = sp.Function("rho")


@pytest.mark.parametrize(
    "args, kwargs, error, match",
    [
        ((m * xd**2 / 2, k * x**2 / 2, sp.Symbol("x")), {}, SymvibTypeError,
         "applied function of t"),
        ((m * xd**2 / 2, k * x**2 / 2, sp.Function("x")(y)), {}, SymvibTypeError,
         "applied function of t"),
        ((m * xd**2 / 2, k * x**2 / 2, (x, theta)), {}, ModelError,
         r"velocity Derivative\(theta\(t\), t\), so the model has no inertia"),
        (("m*x'**2/2", k * x**2 / 2, x), {}, SymvibTypeError, "the string"),
        ((m * x.diff(t, 2)**2 / 2, k * x**2 / 2, x), {}, ModelError, "first time derivative only"),
        ((m * xd**2 / 2, k * xd**2 / 2, x), {}, ModelError, "depends on the position only"),
        ((m * xd**2 / 2, k * x**2 / 2, x), {"dissipation": c * x.diff(t, 2)**2}, ModelError,
         "dissipation function holds"),
        ((m * x**2 / 2, k * x**2 / 2, x), {}, ModelError, "no inertia"),
        ((-m * xd**2 / 2, k * x**2 / 2, x), {}, ModelError, "kinetic energy must be positive"),
        ((m * xd**2 / 2, k * x.subs(t, 0) * x, x), {}, ModelError, "at another time than t"),
        ((m * xd**2 / 2, k * (x - coordinate("z"))**2 / 2, x), {}, ModelError,
         r"z\(t\), an unknown function"),
        ((m * xd**2 / 2, k * x**2 / 2, x), {"forcing": -c * xd}, ModelError,
         "generalized force must be a function of t only"),
        ((sp.Integral(m * xd**2, (t, 0, 1)), 0, x), {}, ModelError, "integrates over t, which is time"),
        ((sp.Integral(m * xd**2, (x, 0, 1)), 0, x), {}, ModelError, "which is the coordinate"),
        ((sp.Integral(f(y) * xd**2, (y, 0, l)), 0, x), {}, ModelError,
         "cannot evaluate the integral"),
        ((m * xd**2 / 2, sp.nan, x), {}, ModelError, "must be finite"),
    ],
)
def test_bad_input_names_the_problem(args, kwargs, error, match):
    with pytest.raises(error, match=match):
        EnergyModel(*args, **kwargs)


def test_unevaluated_derivatives_in_the_energies_are_carried_out():
    model = EnergyModel(m * sp.Derivative(x, t)**2 / 2 + m * sp.Derivative(x**2, t) / 4,
                        k * x**2 / 2, x)
    assert model.sdof() == SDOF(m, 0, k, coordinate=x)


def test_an_energy_model_keeps_a_mass_given_as_weight_over_g():
    """T = W x'^2/(2 g): the mass is d2T/dx'2 = W/g, and c, k stay as written."""
    W, c, k = sp.symbols("W c k", positive=True)
    x = coordinate("x")
    model = EnergyModel(W / (2 * g) * x.diff(t)**2, k * x**2 / 2, x,
                        dissipation=c * x.diff(t)**2 / 2).sdof()
    assert (model.mass, model.damping, model.stiffness) == (W / g, c, k)
