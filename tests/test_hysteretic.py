"""Hysteretic (structural) damping: the loss factor β, the complex stiffness k(1 + iβ),
its harmonic steady state, and the time-domain responses it refuses."""

import dataclasses

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from symvib import SDOF, ModelError, equivalent_viscous_damping, t
from symvib.excitation import duhamel_response, impulse_response, step_response
from symvib.symbols import r as r_symbol

m, k, F0, w, beta, c, X = sp.symbols("m k F_0 omega beta c X", positive=True)
r = sp.Symbol("r", positive=True)


def hysteretic(damping=0, forcing=None):
    return SDOF(m, damping, k, F0 * sp.sin(w * t) if forcing is None else forcing,
                loss_factor=beta)


def test_loss_factor_defaults_to_zero_and_is_keyword_only():
    assert SDOF(1, 2, 3).loss_factor == 0
    assert SDOF(1, 2, 3).hysteretic is False
    with pytest.raises(TypeError, match="positional argument"):
        SDOF(1, 2, 3, 0, None, sp.Rational(1, 10))


def test_loss_factor_float_is_exact_and_shown_in_repr():
    model = SDOF(1, 0, 400, loss_factor=0.05)
    assert model.loss_factor == sp.Rational(1, 20)
    assert model.hysteretic is True
    assert repr(model) == ("SDOF(mass=1, damping=0, stiffness=400, forcing=0, "
                           "coordinate=x(t), loss_factor=1/20)")
    assert repr(SDOF(1, 0, 400)) == "SDOF(mass=1, damping=0, stiffness=400, forcing=0, coordinate=x(t))"


@pytest.mark.parametrize("value, error, message", [
    (-0.1, ModelError, "loss factor beta must be non-negative, got -1/10"),
    (sp.I, ModelError, "loss factor beta"),
    (t, ModelError, "loss factor beta must be constant, got t, which depends on t"),
    (sp.nan, ModelError, "loss factor beta"),
    ("0.1", TypeError, "got the string '0.1'"),
])
def test_bad_loss_factor_raises(value, error, message):
    with pytest.raises(error, match=message):
        SDOF(1, 0, 4, loss_factor=value)


def test_replace_subs_and_free_symbols_carry_the_loss_factor():
    model = hysteretic()
    assert dataclasses.replace(model, mass=2).loss_factor == beta
    assert model.replace(damping=c).loss_factor == beta
    assert beta in model.free_symbols
    numeric = model.subs({"beta": sp.Rational(1, 20), m: 1, "k": 400})
    assert numeric.loss_factor == sp.Rational(1, 20) and numeric.stiffness == 400
    assert model.subs({m: 2}).loss_factor == beta


def test_hysteretic_steady_state_amplitude_and_phase_in_r():
    """X = F0/(k sqrt((1 − r²)² + β²)), φ = atan2(β, 1 − r²), with r = ω/ωn."""
    ss = hysteretic().steady_state()
    in_r = {w: r * sp.sqrt(k / m)}
    expected = F0 / (k * sp.sqrt((1 - r**2) ** 2 + beta**2))
    assert sp.simplify(ss.amplitude.subs(in_r) - expected) == 0
    assert ss.amplitude == F0 / sp.sqrt(beta**2 * k**2 + (k - m * w**2) ** 2)
    assert ss.phase == sp.atan2(beta * k, k - m * w**2)
    (y1, x1), (y2, x2) = ss.phase.subs(in_r).args, (beta, 1 - r**2)
    ratio = sp.simplify(y1 / y2)
    assert ratio.is_positive and sp.simplify(x1 - ratio * x2) == 0
    assert ss.expression == ss.amplitude * sp.sin(w * t - ss.phase)


def test_hysteretic_nondimensional_form():
    form = hysteretic().nondimensional_steady_state()
    assert form.magnification == 1 / sp.sqrt((1 - r_symbol) ** 2 * (1 + r_symbol) ** 2 + beta**2)
    assert form.phase == sp.atan2(beta, (1 - r_symbol) * (1 + r_symbol))
    assert form.static_deflection == F0 / k


@pytest.mark.parametrize("damping", [0, c])
def test_complex_amplitude_equation_holds_exactly(damping):
    """(k(1 + iβ) − m ω² + i c ω) X e^{−iφ} = F0, exactly."""
    ss = hysteretic(damping).steady_state()
    lhs = (k * (1 + sp.I * beta) - m * w**2 + sp.I * damping * w) * ss.amplitude \
        * sp.exp(-sp.I * ss.phase)
    difference = sp.expand_complex(lhs - F0)
    assert sp.simplify(sp.re(difference)) == 0 and sp.simplify(sp.im(difference)) == 0


@pytest.mark.parametrize("rho", [sp.Rational(1, 2), 1, 2])
def test_numeric_hysteretic_steady_state(rho):
    """m = 1, k = 400, β = 1/20, F0 = 3: X k/F0 = 1/sqrt((1 − r²)² + β²) exactly."""
    b, ww = sp.Rational(1, 20), 20 * rho
    ss = SDOF(1, 0, 400, 3 * sp.sin(ww * t), loss_factor=b).steady_state()
    assert sp.simplify(ss.amplitude - sp.Rational(3, 400) / sp.sqrt((1 - rho**2) ** 2 + b**2)) == 0
    assert sp.simplify(sp.tan(ss.phase) - b / (1 - rho**2)) == 0 if rho != 1 else ss.phase == sp.pi / 2


def test_equivalent_viscous_damping_matches_the_loss_factor():
    """β k X² π dissipated per cycle is c_eq = β k/ω, and the hysteretic steady state at ω
    is the viscous one of c_eq (same X, same φ)."""
    c_eq = equivalent_viscous_damping(sp.pi * beta * k * X**2, w, X)
    assert c_eq == beta * k / w
    model = hysteretic()
    viscous = model.equivalent_viscous(w)
    assert viscous.damping == c_eq and viscous.loss_factor == 0
    a, b = model.steady_state(), viscous.steady_state()
    assert sp.simplify(a.amplitude - b.amplitude) == 0
    assert a.phase == b.phase


def test_hysteretic_steady_state_agrees_with_solve_ivp_of_the_equivalent_dashpot():
    """The dashpot c + βk/ω: solve_ivp after the transient (rtol 1e-11) gives X sin(ωt − φ)."""
    b, ww = 0.05, 17.0
    ss = SDOF(1, 1, 400, 3 * sp.sin(17 * t), loss_factor=b).steady_state()
    ceq = 1 + b * 400 / ww
    sol = solve_ivp(lambda _, y: [y[1], 3 * np.sin(ww * _) - ceq * y[1] - 400 * y[0]],
                    (0, 30), [0, 0], method="DOP853", rtol=1e-11, atol=1e-13,
                    t_eval=np.linspace(28, 30, 50))
    steady = sp.lambdify(t, ss.expression, "numpy")(sol.t)
    assert_allclose(sol.y[0], steady, rtol=0, atol=1e-10)


@pytest.mark.parametrize("call, what", [
    (lambda model: model.free_response(1, 0), "the free response"),
    (lambda model: model.response(0, 0), "the total response"),
    (lambda model: model.evaluator(), "the free response"),
    (lambda model: step_response(model, 1), "the step response"),
    (lambda model: impulse_response(model), "the impulse response"),
    (lambda model: duhamel_response(model, 1), "the convolution"),
])
def test_time_domain_response_of_a_hysteretic_model_raises(call, what):
    model = SDOF(1, 0, 400, sp.sin(20 * t), loss_factor=sp.Rational(1, 20))
    with pytest.raises(ModelError, match=f"{what}.* ill-posed in the time domain"):
        call(model)


def test_equivalent_viscous_bad_frequency_raises():
    with pytest.raises(ModelError, match="frequency omega must be positive"):
        SDOF(1, 0, 400, loss_factor=0.05).equivalent_viscous(0)


def test_equivalent_viscous_model_has_a_free_response():
    viscous = SDOF(1, 0, 400, loss_factor=sp.Rational(1, 20)).equivalent_viscous(20)
    assert viscous.damping == 1
    assert viscous.free_response(1, 0).rhs.subs(t, 0) == 1


def test_latex_shows_the_complex_stiffness():
    assert SDOF(1, 0, k, loss_factor=beta)._repr_latex_() == (
        r"$\displaystyle \ddot{x} + k \left(1 + i \beta\right) x = 0$")
    assert SDOF(2, 0, 400, loss_factor=0.05)._repr_latex_() == (
        r"$\displaystyle 2 \ddot{x} + 400 \left(1 + \frac{i}{20}\right) x = 0$")


def test_steady_state_evaluator_of_a_hysteretic_model():
    """The evaluator of the steady state is X sin(ωt − φ) (1e-15)."""
    model = SDOF(1, 0, 400, 3 * sp.sin(17 * t), loss_factor=sp.Rational(1, 20))
    times = np.linspace(0, 1, 11)
    expected = sp.lambdify(t, model.steady_state().expression, "numpy")(times)
    assert_allclose(model.evaluator("steady_state")(times), expected, rtol=1e-15, atol=1e-17)
