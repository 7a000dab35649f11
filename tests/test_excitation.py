"""Base excitation, the transmissibility peak, and step, impulse and convolution
(Duhamel) responses, checked against the ODE, sympy.dsolve and solve_ivp."""

import functools
import warnings

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import quad, solve_ivp
from scipy.optimize import minimize_scalar

from symvib import (
    SDOF,
    ModelError,
    ResonanceError,
    SymvibTypeError,
    coordinate,
    t,
)
import symvib._verify as verify
from symvib import excitation
from symvib.errors import UnsupportedForcingError, VerificationError
from symvib.curves import (
    displacement_transmissibility,
    force_transmissibility,
    peak_of_transmissibility,
    relative_motion_phase,
    relative_motion_ratio,
    transmissibility_phase,
)
from symvib.excitation import BaseExcitation, duhamel_response, impulse_response, step_response

x = coordinate("x")
m, c, k, Y, w = sp.symbols("m c k Y omega", positive=True)
F0 = sp.Symbol("F_0", positive=True)
r, z = sp.symbols("r z", positive=True)


def ode(model, forcing):
    """m x'' + c x' + k x = F(t), written out here."""
    return sp.Eq(model.mass * x.diff(t, 2) + model.damping * x.diff(t) + model.stiffness * x,
                 forcing)


def assert_solves(model, forcing, solution, x0, v0):
    """checkodesol, and both initial conditions."""
    assert sp.checkodesol(ode(model, forcing), sp.Eq(x, solution)) == (True, 0)
    assert sp.simplify(solution.subs(t, 0) - x0) == 0
    assert sp.simplify(sp.diff(solution, t).subs(t, 0) - v0) == 0


def numeric_solution(model, forcing, x0, v0, times):
    """solve_ivp of the model, rtol 1e-11."""
    mm, cc, kk = (float(v) for v in (model.mass, model.damping, model.stiffness))
    force = sp.lambdify(t, forcing, "math")

    def rhs(time, state):
        return [state[1], (force(time) - cc * state[1] - kk * state[0]) / mm]

    sol = solve_ivp(rhs, (0, times[-1]), [float(x0), float(v0)], t_eval=times,
                    method="DOP853", rtol=1e-11, atol=1e-13)
    assert sol.success
    return sol.y[0]


def eq35(ratio, zeta):
    return 1 / sp.sqrt((1 - ratio**2) ** 2 + (2 * zeta * ratio) ** 2)


# --- base excitation: the model ---------------------------------------------------


def test_base_excitation_free_body_and_equation_of_motion():
    """Spring and damper act on x - y: m x'' + c x' + k x = k Y sin ωt + c Y ω cos ωt."""
    system = BaseExcitation(m, c, k, Y, w)
    y = Y * sp.sin(w * t)
    assert system.base_motion == y
    body = system.free_body()
    assert [f.label for f in body.forces] == ["spring on x - y", "damper on x' - y'"]
    assert body.forces[0].expr == -k * (x - y)
    assert body.forces[1].expr == -c * (x.diff(t) - y.diff(t))
    model = system.sdof()
    assert (model.mass, model.damping, model.stiffness) == (m, c, k)
    assert sp.expand(model.forcing - (k * Y * sp.sin(w * t) + c * Y * w * sp.cos(w * t))) == 0


def test_base_excitation_amplitudes_in_r_and_zeta():
    """X/Y and Z/Y of the dimensional steady state equal the (r, ζ) curves."""
    system = BaseExcitation(m, c, k, Y, w)
    values = {r: w * sp.sqrt(m / k), z: c / (2 * sp.sqrt(k * m))}
    absolute, relative = system.absolute_motion(), system.relative_motion()
    assert sp.simplify((absolute.amplitude / Y) ** 2
                       - displacement_transmissibility(r, z).subs(values) ** 2) == 0
    assert sp.simplify((relative.amplitude / Y) ** 2
                       - relative_motion_ratio(r, z).subs(values) ** 2) == 0
    for got, expected in ((absolute.phase, transmissibility_phase(r, z)),
                          (relative.phase, relative_motion_phase(r, z))):
        (y1, x1), (y2, x2) = got.args, expected.subs(values).args   # atan2(y, x)
        ratio = sp.simplify(y1 / y2)
        assert ratio.is_positive
        assert sp.simplify(x1 - ratio * x2) == 0


BASE_CASES = [  # m, c, k, Y, ω: below, near, at and above resonance; undamped off resonance
    (1, sp.Rational(1, 5), 4, sp.Rational(1, 100), 1),
    (1, sp.Rational(1, 5), 4, sp.Rational(1, 100), 2),
    (2, 1, 8, 1, 3),
    (1, 3, 4, 2, 5),
    (1, 0, 4, 1, 1),
    (1, 0, 4, 1, 3),
]


@pytest.mark.parametrize("mm, cc, kk, YY, ww", BASE_CASES)
def test_base_excitation_steady_states_solve_their_odes(mm, cc, kk, YY, ww):
    """x = X sin(ωt - φ) solves the base-excited ODE; z = x - y solves
    m z'' + c z' + k z = m ω² Y sin ωt."""
    system = BaseExcitation(mm, cc, kk, YY, ww)
    model = system.sdof()
    absolute, relative = system.absolute_motion(), system.relative_motion()
    for equation, solution in ((ode(model, model.forcing), absolute.expression),
                               (ode(model, mm * ww**2 * YY * sp.sin(ww * t)), relative.expression)):
        residual = (equation.lhs - equation.rhs).subs(x, solution).doit()
        assert sp.expand(sp.expand_trig(residual)) == 0
    for result in (absolute, relative):
        assert 0 <= float(result.phase) <= float(sp.pi)
        assert result.expression == result.amplitude * sp.sin(ww * t - result.phase)


@pytest.mark.parametrize("mm, cc, kk, YY, ww", [case for case in BASE_CASES if case[1] != 0])
def test_base_excitation_phase_read_off_solve_ivp(mm, cc, kk, YY, ww):
    """After the transient dies out, solve_ivp matches X sin(ωt - φ) (atol 1e-7 Y)."""
    system = BaseExcitation(mm, cc, kk, YY, ww)
    model = system.sdof()
    settle = 40 * 2 * float(mm) / float(cc)                 # 40 decay times 2m/c
    times = np.linspace(settle, settle + 4 * np.pi / ww, 200)
    steady = sp.lambdify(t, system.absolute_motion().expression, "numpy")(times)
    numeric = numeric_solution(model, model.forcing, 0, 0, np.concatenate([[0], times]))[1:]
    assert_allclose(numeric, steady, rtol=0, atol=1e-7 * float(YY))


def test_force_transmissibility_from_the_force_excited_system():
    """F_T = k x_p + c x_p' for m x'' + c x' + k x = F0 sin ωt: |F_T|/F0 = T(r, ζ), lag as X/Y."""
    a, b = sp.symbols("a b")
    xp = a * sp.sin(w * t) + b * sp.cos(w * t)
    residual = sp.expand(m * xp.diff(t, 2) + c * xp.diff(t) + k * xp - F0 * sp.sin(w * t))
    coefficients = sp.solve([residual.coeff(sp.sin(w * t)), residual.coeff(sp.cos(w * t))], [a, b])
    transmitted = sp.expand((k * xp + c * xp.diff(t)).subs(coefficients))
    sin_part, cos_part = transmitted.coeff(sp.sin(w * t)), transmitted.coeff(sp.cos(w * t))
    values = {r: w * sp.sqrt(m / k), z: c / (2 * sp.sqrt(k * m))}
    ratio = force_transmissibility(r, z).subs(values)
    assert sp.simplify((sin_part**2 + cos_part**2) / F0**2 - ratio**2) == 0
    # F_T = T F0 sin(ωt - φ): sin part T F0 cos φ, cos part -T F0 sin φ
    y_arg, x_arg = transmissibility_phase(r, z).subs(values).args
    assert sp.simplify(-cos_part * x_arg - sin_part * y_arg) == 0
    scale = sp.simplify(-cos_part / y_arg)                   # T F0 / |(x_arg, y_arg)| > 0
    assert sp.simplify(scale - F0 * k**2 / ((k - m * w**2) ** 2 + (c * w) ** 2)) == 0


@pytest.mark.parametrize("zeta", [0, sp.Rational(1, 20), sp.Rational(1, 2), 2])
def test_transmissibility_crosses_one_at_root_2(zeta):
    """T(0) = 1 and T(√2) = 1 for every ζ; Z/Y(0) = 0."""
    assert displacement_transmissibility(0, zeta) == 1
    assert sp.simplify(displacement_transmissibility(sp.sqrt(2), zeta) - 1) == 0
    assert relative_motion_ratio(0, zeta) == 0


def test_transmissibility_symbolic_forms():
    """The (r, ζ) curves, exactly as written: every one with (1 - r)(1 + r) for 1 - r²."""
    assert displacement_transmissibility(r, z) == sp.sqrt(1 + 4 * z**2 * r**2) / sp.sqrt(
        (1 - r) ** 2 * (1 + r) ** 2 + 4 * z**2 * r**2)
    assert force_transmissibility(r, z) == displacement_transmissibility(r, z)
    # Z/Y is Eq. 40's curve and its lag Eq. 36's, written with (1 - r)(1 + r) for 1 - r²
    assert relative_motion_ratio(r, z) == r**2 / sp.sqrt((1 - r) ** 2 * (1 + r) ** 2
                                                         + 4 * z**2 * r**2)
    assert relative_motion_phase(r, z) == sp.atan2(2 * z * r, (1 - r) * (1 + r))
    assert sp.expand((1 - r) ** 2 * (1 + r) ** 2 - (1 - r**2) ** 2) == 0
    assert transmissibility_phase(r, z) == sp.atan2(2 * z * r**3,
                                                    (1 - r) * (1 + r) + 4 * z**2 * r**2)


def test_phases_stay_in_zero_to_pi_and_pass_ninety_degrees():
    """atan2, not tan⁻¹: the lags lie in [0, π] and exceed π/2 well above resonance."""
    ratios = np.linspace(0, 4, 401)
    for zeta in (0.01, 0.1, 0.5, 1.0, 3.0):
        for curve in (transmissibility_phase, relative_motion_phase):
            values = sp.lambdify(r, curve(r, zeta), "numpy")(ratios)
            assert np.all((values >= 0) & (values <= np.pi))
    assert float(transmissibility_phase(3, sp.Rational(1, 20))) > np.pi / 2
    assert float(relative_motion_phase(3, sp.Rational(1, 20))) > np.pi / 2


# --- the transmissibility peak ----------------------------------------------------


def test_transmissibility_peak_is_stationary_symbolically():
    """dT/dr = 0 at r = sqrt(2/(1 + sqrt(1 + 8ζ²))), where T equals the stated value."""
    peak = peak_of_transmissibility(z)
    curve = displacement_transmissibility(r, z)
    assert sp.simplify((sp.diff(curve**2, r)).subs(r, peak.ratio)) == 0
    assert sp.simplify(curve.subs(r, peak.ratio) ** 2 - peak.value**2) == 0
    assert peak.condition is sp.true


@pytest.mark.parametrize("zeta", [0.02, 0.05, 0.2, 0.5, 1, 2, 5])
def test_transmissibility_peak_is_the_numeric_maximum(zeta):
    """The peak agrees with a bounded numeric maximization (rtol 1e-7)."""
    peak = peak_of_transmissibility(zeta)
    curve = sp.lambdify(r, displacement_transmissibility(r, zeta), "math")
    found = minimize_scalar(lambda v: -curve(v), bounds=(0, 1.5), method="bounded",
                            options={"xatol": 1e-12})
    assert float(peak.ratio) == pytest.approx(found.x, rel=1e-5, abs=1e-6)
    assert float(peak.value) == pytest.approx(-found.fun, rel=1e-7)
    assert float(peak.ratio) < 1


def test_transmissibility_peak_condition_for_a_nonnegative_symbol():
    from symvib import zeta

    assert peak_of_transmissibility(zeta).condition == sp.Gt(zeta, 0)


def test_transmissibility_peak_tends_to_the_undamped_resonance():
    """As ζ → 0 the peak moves to r = 1 and its value grows like 1/(2ζ) (as Eq. 35)."""
    peak = peak_of_transmissibility(z)
    assert sp.limit(peak.ratio, z, 0) == 1
    assert sp.limit(peak.value / eq35(1, z), z, 0) == 1


# --- base excitation: bad input ---------------------------------------------------


@pytest.mark.parametrize("call, error, message", [
    (lambda: BaseExcitation(0, 1, 4, 1, 1), ModelError, "mass must be positive, got 0"),
    (lambda: BaseExcitation(-1, 1, 4, 1, 1), ModelError, "mass must be positive, got -1"),
    (lambda: BaseExcitation(1, 1, 0, 1, 1), ModelError, "stiffness must be positive, got 0"),
    (lambda: BaseExcitation(1, 1, 4, 1, 0), ModelError, "base frequency omega must be positive"),
    (lambda: BaseExcitation(1, 1, 4, t, 1), ModelError, "base amplitude Y must be constant, got t, which depends on t"),
    (lambda: BaseExcitation("m", 1, 4, 1, 1), SymvibTypeError, "got the string 'm'"),
    (lambda: BaseExcitation(1, 1, 4, 1, 1, coordinate=sp.Symbol("x")), SymvibTypeError,
     "coordinate must be an applied function"),
    (lambda: BaseExcitation(1, 0, 4, 1, 2).absolute_motion(), ResonanceError,
     "no steady state"),
    (lambda: BaseExcitation(1, 0, 4, 1, 2).relative_motion(), ResonanceError,
     "no steady state"),
    (lambda: displacement_transmissibility(1, 0), ResonanceError, "transmissibility is undefined"),
    (lambda: relative_motion_ratio(1, 0), ResonanceError, "relative motion ratio is undefined"),
    (lambda: transmissibility_phase(1, 0), ResonanceError, "phase is undefined"),
    (lambda: relative_motion_phase(1, 0), ResonanceError, "phase is undefined"),
    (lambda: displacement_transmissibility(-1, 0.1), ModelError, "frequency ratio r must be"),
    (lambda: transmissibility_phase(1, -0.1), ModelError, "damping ratio zeta must be"),
    (lambda: peak_of_transmissibility(0), ResonanceError, "unbounded at r = 1"),
    (lambda: peak_of_transmissibility(-1), ModelError, "damping ratio zeta must be"),
])
def test_base_excitation_bad_input_raises(call, error, message):
    with pytest.raises(error, match=message):
        call()


# --- step and impulse responses -----------------------------------------------------


CASES = {  # one numeric model per damping case
    "undamped": SDOF(1, 0, 4),
    "underdamped": SDOF(2, 3, 5),
    "critically damped": SDOF(1, 2, 1),
    "overdamped": SDOF(1, 5, 4),
}


@pytest.mark.parametrize("name", CASES)
def test_step_response_solves_the_ode_from_rest(name):
    """Step F0 at t = 0 from rest: m x'' + c x' + k x = F0, x(0) = 0, x'(0) = 0."""
    model = CASES[name]
    step = step_response(model, F0)
    assert step.lhs == x
    assert_solves(model, F0, step.rhs, 0, 0)
    if model.damping != 0:
        assert sp.limit(step.rhs, t, sp.oo) == F0 / model.stiffness


@pytest.mark.parametrize("name", CASES)
def test_impulse_response_is_the_derivative_of_the_step(name):
    """Impulse Î: x(0) = 0, x'(0) = Î/m, homogeneous ODE; x = (Î/F0) d/dt(step response)."""
    model = CASES[name]
    impulse = sp.Symbol("I_hat", positive=True)
    h = impulse_response(model, impulse).rhs
    assert_solves(model, 0, h, 0, impulse / model.mass)
    step = step_response(model, F0).rhs
    assert sp.simplify(h - impulse / F0 * sp.diff(step, t)) == 0


@pytest.mark.parametrize("name", CASES)
def test_step_and_impulse_agree_with_solve_ivp(name):
    """solve_ivp (DOP853, rtol 1e-11) agrees with the closed forms to 1e-8."""
    model = CASES[name]
    times = np.linspace(0, 10, 201)
    step = sp.lambdify(t, step_response(model, 3).rhs, "numpy")(times)
    assert_allclose(step, numeric_solution(model, 3, 0, 0, times), rtol=0, atol=1e-8)
    h = sp.lambdify(t, impulse_response(model, 2).rhs, "numpy")(times)
    assert_allclose(h, numeric_solution(model, 0, 0, 2 / model.mass, times), rtol=0, atol=1e-8)


def test_step_response_of_a_symbolic_model_is_a_piecewise_over_the_cases():
    """Undecided case: a Piecewise whose branches are the numeric models' responses."""
    step = step_response(SDOF(m, c, k), F0).rhs
    assert isinstance(step, sp.Piecewise) and len(step.args) == 3
    for name in ("underdamped", "critically damped", "overdamped"):
        model = CASES[name]
        values = {m: model.mass, c: model.damping, k: model.stiffness}
        assert sp.simplify(step.subs(values) - step_response(model, F0).rhs) == 0


ZETAS = (sp.Rational(3, 10), sp.Integer(1), sp.Integer(3), sp.Integer(1000))


def mpmath_reference(response, zetas, times):
    """The case-specific response of SDOF(1, 2ζ, 1) per ζ, by mpmath at 30 digits."""
    import mpmath

    rows = []
    with mpmath.workdps(30):
        for zeta in zetas:
            f = sp.lambdify(t, response(SDOF(1, 2 * zeta, 1)).rhs, "mpmath")
            rows.append([float(f(mpmath.mpf(float(time)))) for time in times])
    return np.array(rows)


@pytest.mark.parametrize("response", [
    lambda model: step_response(model, 1),
    lambda model: impulse_response(model, 1),
], ids=["step", "impulse"])
def test_all_case_step_and_impulse_lambdify_stably_at_every_zeta(response):
    """Plain numpy lambdify of the all-case Piecewise: one call over ζ in {0.3, 1, 3, 1e3}
    (c = 2ζ sqrt(km), m = k = 1), t in [0, 10], exact to 1e-12 of the scale, no warning."""
    expr = response(SDOF(m, c, k)).rhs
    assert isinstance(expr, sp.Piecewise)
    f = sp.lambdify((t, m, c, k), expr, "numpy")
    times = np.linspace(0, 10, 201)
    zetas = np.array([float(v) for v in ZETAS])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with np.errstate(all="raise", under="ignore"):
            got = f(times[None, :], 1.0, 2 * zetas[:, None], 1.0)
    expected = mpmath_reference(response, ZETAS, times)
    scale = np.max(np.abs(expected), axis=1, keepdims=True)
    assert got.shape == expected.shape and np.all(np.isfinite(got))
    assert np.max(np.abs(got - expected) / scale) < 1e-12


def test_step_response_of_a_decided_case_keeps_the_textbook_form():
    """Only the all-case Piecewise gets damped_cos/damped_sinc; a case given does not."""
    from symvib.special import damped_cos, damped_sinc

    step = step_response(SDOF(m, c, k), F0, case="underdamped").rhs
    assert not step.has(damped_cos, damped_sinc) and step.has(sp.sin, sp.cos)
    assert step_response(SDOF(m, c, k), F0).rhs.has(damped_cos, damped_sinc)


def test_impulse_response_default_is_the_unit_impulse():
    """h(t) for Î = 1 (critically damped, Eq. 28): t e^{-t}."""
    assert impulse_response(SDOF(1, 2, 1)).rhs == t * sp.exp(-t)


@pytest.mark.parametrize("call, error, message", [
    (lambda: step_response(SDOF(1, 1, 0), 1), ModelError, "needs a positive stiffness"),
    (lambda: step_response(SDOF(1, 1, 4), t), ModelError, "step magnitude F0 must be constant, got t, which depends on t"),
    (lambda: step_response(SDOF(1, 5, 4), 1, case="underdamped"), ModelError,
     "was asked for, but the model is overdamped"),
    (lambda: impulse_response(SDOF(1, 1, 4), "1"), SymvibTypeError, "got the string '1'"),
    (lambda: impulse_response(SDOF(1, 1, 4), case="sideways"), SymvibTypeError,
     "case must be a DampingCase"),
])
def test_step_and_impulse_bad_input_raises(call, error, message):
    with pytest.raises(error, match=message):
        call()


# --- the convolution (Duhamel) integral ---------------------------------------------


DUHAMEL = [  # (case, forcing); resonant ones included
    ("undamped", F0), ("undamped", F0 * t), ("undamped", F0 * sp.sin(3 * t)),
    ("undamped", F0 * sp.sin(2 * t)), ("undamped", F0 * sp.exp(-2 * t)),
    ("underdamped", F0), ("underdamped", F0 * t), ("underdamped", F0 * sp.sin(3 * t)),
    ("underdamped", F0 * sp.exp(-2 * t)),
    ("critically damped", F0), ("critically damped", F0 * t),
    ("critically damped", F0 * sp.sin(3 * t)), ("critically damped", F0 * sp.exp(-t)),
    ("overdamped", F0), ("overdamped", F0 * t), ("overdamped", F0 * sp.sin(3 * t)),
    ("overdamped", F0 * sp.exp(-t)), ("overdamped", F0 * sp.exp(-2 * t)),
]


@functools.cache
def dsolve_general(name, forcing):
    """sympy.dsolve's general solution of a case's ODE (the oracle; once per input)."""
    hint = "nth_linear_constant_coeff_undetermined_coefficients"     # not 'factorable'
    return sp.dsolve(ode(CASES[name], forcing), x, hint=hint, simplify=False).rhs


def dsolve_from(name, forcing, x0, v0):
    """dsolve's general solution with its constants C1, C2 fitted to x(0) = x0, x'(0) = v0."""
    general = dsolve_general(name, forcing)
    constants = sp.symbols("C1 C2")
    fitted = sp.solve([general.subs(t, 0) - x0, general.diff(t).subs(t, 0) - v0], constants,
                      dict=True)
    assert len(fitted) == 1
    return general.subs(fitted[0])


@pytest.mark.parametrize("name, forcing", DUHAMEL)
def test_duhamel_agrees_with_dsolve(name, forcing):
    """x = ∫0^t F(τ) h(t - τ) dτ equals sympy.dsolve from rest, resonant forcing included."""
    got = duhamel_response(CASES[name], forcing).rhs
    assert sp.simplify(got - dsolve_from(name, forcing, 0, 0)) == 0
    assert not got.has(sp.Integral, sp.I)


@pytest.mark.parametrize("name", CASES)
def test_duhamel_with_initial_conditions_agrees_with_dsolve(name):
    """The free response of x(0), x'(0) is added: F = F0 sin 3t, x(0) = 1, x'(0) = -2."""
    forcing = F0 * sp.sin(3 * t)
    got = duhamel_response(CASES[name], forcing, x0=1, v0=-2).rhs
    assert sp.simplify(got - dsolve_from(name, forcing, 1, -2)) == 0


@pytest.mark.parametrize("name", CASES)
def test_duhamel_of_a_constant_force_is_the_step_response(name):
    model = CASES[name]
    assert sp.simplify(duhamel_response(model, F0).rhs - step_response(model, F0).rhs) == 0


@pytest.mark.parametrize("name, forcing", [
    ("underdamped", 3 * sp.exp(-t / 2) * sp.cos(2 * t)),
    ("overdamped", 2 * t**2 - 1),
    ("critically damped", t * sp.exp(-t)),
    ("undamped", sp.cos(2 * t) + 1),
])
def test_duhamel_agrees_with_solve_ivp(name, forcing):
    """solve_ivp (DOP853, rtol 1e-11) agrees to 1e-8, from x(0) = 1/2, x'(0) = 1."""
    model = CASES[name]
    times = np.linspace(0, 10, 201)
    got = sp.lambdify(t, duhamel_response(model, forcing, x0=sp.Rational(1, 2), v0=1).rhs,
                      "numpy")(times)
    assert_allclose(got, numeric_solution(model, forcing, 0.5, 1, times), rtol=0,
                    atol=1e-8 * max(1, np.max(np.abs(got))))


def test_duhamel_uses_the_models_own_forcing():
    model = SDOF(1, 2, 5, 4 * sp.sin(3 * t))
    assert duhamel_response(model) == duhamel_response(SDOF(1, 2, 5), 4 * sp.sin(3 * t))


def test_duhamel_of_a_symbolic_model_is_the_step_response_per_case():
    """Symbolic m, c, k: each case solved in its own parameters, as a Piecewise."""
    got = duhamel_response(SDOF(m, c, k), F0).rhs
    assert isinstance(got, sp.Piecewise)
    for name in ("underdamped", "critically damped", "overdamped"):
        model = CASES[name]
        values = {m: model.mass, c: model.damping, k: model.stiffness}
        assert sp.simplify(got.subs(values) - step_response(model, F0).rhs) == 0


def test_duhamel_detects_resonance_of_a_symbolic_undamped_model():
    """F0 sin(ωn t) on m x'' + k x: the secular solution, t-growing, checked in the ODE."""
    model = SDOF(m, 0, k)
    forcing = F0 * sp.sin(sp.sqrt(k / m) * t)
    got = duhamel_response(model, forcing).rhs
    assert_solves(model, forcing, got, 0, 0)
    assert got.has(t * sp.cos(sp.sqrt(k) * t / sp.sqrt(m)))


def test_duhamel_symbolic_decay_rate_off_resonance():
    """m x'' + k x = F0 e^{-a t}: a > 0 never meets the roots ±i ωn."""
    a = sp.Symbol("a", positive=True)
    model = SDOF(m, 0, k)
    got = duhamel_response(model, F0 * sp.exp(-a * t)).rhs
    assert_solves(model, F0 * sp.exp(-a * t), got, 0, 0)


def test_duhamel_unevaluated_integral_matches_solve_ivp():
    """unevaluated=True: the Integral for any F; evaluated by quadrature it solves the ODE."""
    model = CASES["underdamped"]
    forcing = 1 / (1 + t)
    got = duhamel_response(model, forcing, unevaluated=True).rhs
    assert isinstance(got, sp.Integral)
    (tau, low, high), = got.limits
    assert (low, high) == (0, t)
    integrand = sp.lambdify((tau, t), got.function, "math")
    times = np.array([0.0, 1.0, 2.5, 6.0])
    values = [quad(integrand, 0, T, args=(T,), epsabs=1e-13, epsrel=1e-12)[0] for T in times]
    assert_allclose(values, numeric_solution(model, forcing, 0, 0, times), rtol=0, atol=1e-9)


def test_duhamel_unevaluated_keeps_the_free_response():
    model = CASES["undamped"]
    got = duhamel_response(model, 0, x0=1, unevaluated=True).rhs
    assert sp.simplify(got.doit() - sp.cos(2 * t)) == 0


@pytest.mark.parametrize("call, error, message", [
    (lambda: duhamel_response(SDOF(1, 2, 5), 1 / (1 + t)), UnsupportedForcingError,
     r"the forcing has the term 1/\(t \+ 1\), which is not of the form"),
    (lambda: duhamel_response(SDOF(1, 2, 5), sp.Heaviside(t**2 - 1)), UnsupportedForcingError,
     r"the Heaviside argument t\*\*2 - 1 is not linear in t"),
    (lambda: duhamel_response(SDOF(1, 2, 5), sp.sin(t**2)), UnsupportedForcingError,
     "is not of the form"),
    (lambda: duhamel_response(SDOF(1, 0, 4), sp.sin(w * t)), ModelError,
     "cannot decide whether the forcing resonates"),
    (lambda: duhamel_response(SDOF(1, 2, 5), x), ModelError, "forcing must be a function of t"),
    (lambda: duhamel_response(SDOF(1, 2, 5), 1, x0=t), ModelError, "x0 must be constant, got t, which depends on t"),
    (lambda: duhamel_response(SDOF(1, 2, 5), 1, unevaluated="no"), SymvibTypeError,
     "unevaluated must be True or False"),
    (lambda: duhamel_response(SDOF(1, 2, 5), "sin(t)"), SymvibTypeError, "got the string"),
])
def test_duhamel_bad_input_raises(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_unsupported_forcing_error_is_a_model_error():
    assert issubclass(UnsupportedForcingError, ModelError)
    assert issubclass(UnsupportedForcingError, ValueError)


# --- impulses in the convolution integral: the one at t = 0 counts whole ------------

IMPULSES = 20 * sp.DiracDelta(t) + 10 * sp.DiracDelta(t - sp.Rational(1, 5))
STRUCK = SDOF(5, 10, 2000, IMPULSES)
X_AT_0_1 = 0.164947   # 20 N·s at t = 0 on m = 5, c = 10, k = 2000: x(0.1) = (20/5) h(0.1)


@pytest.mark.parametrize("route", [
    lambda: STRUCK.response(0, 0).rhs,
    lambda: duhamel_response(STRUCK).rhs,
    lambda: duhamel_response(SDOF(5, 10, 2000), IMPULSES).rhs,
    lambda: duhamel_response(STRUCK, unevaluated=True).rhs.doit(),
], ids=["SDOF.response", "duhamel", "duhamel forcing given", "unevaluated doit"])
def test_an_impulse_at_t_zero_counts_whole_through_every_route(route):
    """x(0.1) = 0.164947 for 20 N·s at 0 and 10 N·s at 0.2 s (the second not yet struck)."""
    expr = route()
    assert abs(float(expr.subs(t, sp.Rational(1, 10))) - X_AT_0_1) < 1e-6
    # after both impulses: the sum of the two shifted impulse responses
    h = impulse_response(SDOF(5, 10, 2000)).rhs
    exact = 20 * h.subs(t, sp.Rational(3, 10)) + 10 * h.subs(t, sp.Rational(1, 10))
    assert abs(float(expr.subs(t, sp.Rational(3, 10)) - exact)) < 1e-12


def test_unevaluated_duhamel_takes_the_impulse_at_zero_out_of_the_integral():
    """I δ(t) gives I h(t) outside the Integral; DiracDelta(2 t) strikes with 1/2."""
    h = impulse_response(SDOF(5, 10, 2000)).rhs
    got = duhamel_response(SDOF(5, 10, 2000), 20 * sp.DiracDelta(t), unevaluated=True).rhs
    integrals = got.atoms(sp.Integral)
    assert all(i.function == 0 for i in integrals)
    assert sp.simplify(got.doit() - 20 * h) == 0
    halved = duhamel_response(SDOF(5, 10, 2000), sp.DiracDelta(2 * t), unevaluated=True).rhs
    assert sp.simplify(halved.doit() - h / 2) == 0


def test_duhamel_of_a_pulse_is_the_laplace_response():
    """A rectangular pulse: the switched forcing is evaluated exactly (the Laplace route)."""
    from symvib.loads import rectangular_pulse
    model = SDOF(1, 0, 4, rectangular_pulse(8, 1))
    assert duhamel_response(model).rhs == model.response(0, 0).rhs
    assert duhamel_response(model, x0=1, v0=2).rhs == model.response(1, 2).rhs
    step = duhamel_response(SDOF(1, 2, 5), sp.Heaviside(t - 1)).rhs     # was refused before
    assert step == SDOF(1, 2, 5, sp.Heaviside(t - 1)).response(0, 0).rhs


# --- the verification of step, impulse and convolution responses ----------------------


@pytest.mark.slow
@pytest.mark.parametrize("name, call, off, match", [
    ("_free", lambda: step_response(SDOF(2, 3, 5), 1), t / 1000,
     "underdamped step response in the equation of motion"),
    ("_free", lambda: impulse_response(SDOF(1, 0, 4)), sp.cos(2 * t) / 1000,
     r"undamped impulse response at x\(0\)"),
    ("_free", lambda: impulse_response(SDOF(1, 0, 4)), sp.sin(2 * t) / 1000,
     r"undamped impulse response at x'\(0\)"),
    ("_real_form", lambda: duhamel_response(SDOF(1, 5, 4), t), t / 1000,
     "overdamped convolution integral in the equation of motion"),
])
def test_a_wrong_response_is_refused(monkeypatch, name, call, off, match):
    """Off by t/1000 (not a solution), or by a free vibration of x'' + 4x (a wrong start)."""
    right = getattr(excitation, name)
    monkeypatch.setattr(excitation, name, lambda *args, **kwargs: right(*args, **kwargs) + off)
    with pytest.raises(VerificationError, match=match):
        call()


@pytest.mark.slow
@pytest.mark.parametrize("name", CASES)
def test_responses_are_proved_on_their_coefficients(monkeypatch, name):
    """Step, impulse and convolution responses need no substituted residual (each case)."""
    def full_check(expr, what):
        raise AssertionError(f"{what} was not proved on its coefficients")

    for module in (verify, excitation):
        monkeypatch.setattr(module, "require_zero", full_check)
    model = CASES[name]
    step_response(model, F0)
    impulse_response(model, 3)
    duhamel_response(model, F0 * t * sp.exp(-t) + sp.cos(3 * t))
