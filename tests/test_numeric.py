"""Tests of symvib.numeric: stable forms and evaluators (Eqs. 10, 25-28, 35-36, 40).

Accuracy is checked against mpmath at 50 digits, at the float inputs the
evaluator sees, for ζ in ZETAS, in ONE vectorized call over an array mixing
them, under ``np.errstate(all="raise", under="ignore")`` with warnings as
errors: error ≤ 1e-12 of the response scale |x0| + |v0|/ωn (plus the rounding
of the phase ωn t itself, ε ωn t, which no double evaluator escapes), for
symvib.evaluator *and* plain ``sympy.lambdify``. Underflow of a decayed mode to
0 is not an error. The stable forms are proven equal to the textbook's
symbolically.
"""

import inspect
import subprocess
import sys
import warnings

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from sympy.codegen.cfunctions import expm1

from symvib import (
    SDOF,
    EvaluatorError,
    SymvibError,
    SymvibTypeError,
    evaluator,
    magnification_factor,
    models,
    omega_n,
    phase_angle,
    r,
    t,
    unbalance_ratio,
    zeta,
)
from symvib.special import damped_cos, damped_sinc

ZETAS = [0, 1e-6, 0.3, 1 - 1e-12, 1 - 1e-9, 1, 1 + 1e-12, 1 + 1e-9, 3, 1e3, 1e6]
EPS = np.finfo(float).eps
TOL = 1e-12
M, WN = 1.7, 2.3                               # mass and natural frequency of the test model
K = M * WN**2
m, k = sp.symbols("m k", positive=True)
c = sp.Symbol("c", nonnegative=True)
x0, v0 = sp.symbols("x_0 v_0", real=True)
s_, w_ = sp.symbols("sigma omega", positive=True)

@pytest.fixture(autouse=True)
def _fifty_digits():
    """mpmath at 50 digits for this module's references, restored afterwards (no global leak)."""
    with mp.workdps(50):
        yield


def exact(value) -> mp.mpf:
    """The float ``value`` exactly, as an mpmath number."""
    return mp.mpf(float(value))


def free_reference(mass, damping, stiffness, a, b, time) -> mp.mpf:
    """The textbook free response at 50 digits (Eqs. 25, 27, 28 by the exact case)."""
    mass, damping, stiffness, a, b, time = map(exact, (mass, damping, stiffness, a, b, time))
    sigma, d = damping / (2 * mass), (damping / (2 * mass)) ** 2 - stiffness / mass
    if d < 0:
        wd = mp.sqrt(-d)
        return mp.exp(-sigma * time) * (a * mp.cos(wd * time) + (b + sigma * a) * mp.sin(wd * time) / wd)
    if d == 0:
        return mp.exp(-sigma * time) * (a + (b + sigma * a) * time)
    beta = mp.sqrt(d)
    s1, s2 = -sigma + beta, -sigma - beta
    return ((b - s2 * a) * mp.exp(s1 * time) - (b - s1 * a) * mp.exp(s2 * time)) / (s1 - s2)


def horizon(z: float) -> float:
    """Five slowest time constants: 1/(ζωn) below critical (ζ = 0 as 1e-6), 1/|s1| above."""
    z = max(z, 1e-6)
    if z < 1:
        return 5 / (z * WN)
    return 5 * (z + np.sqrt(z * z - 1)) / WN


def time_grid(points: int = 40) -> np.ndarray:
    """(points, len(ZETAS)): t = 0 and a geometric grid out to each ζ's horizon."""
    return np.array([np.concatenate([[0.0], np.geomspace(1e-3 / WN, horizon(z), points - 1)])
                     for z in ZETAS]).T


def quietly(function, *values, **named):
    """``function(*values)`` with every floating-point warning an error (underflow aside)."""
    with np.errstate(all="raise", under="ignore"), warnings.catch_warnings():
        warnings.simplefilter("error")
        return function(*values, **named)


def assert_accurate(got, want, scale, times):
    """|got - want| ≤ (1e-12 + 2 ε ωn t) scale, everywhere, and finite."""
    assert np.isfinite(got).all()
    bound = (TOL + 2 * EPS * WN * times) * scale
    error = np.abs(got - want)
    worst = np.unravel_index(np.argmax(error / bound), error.shape)
    assert (error <= bound).all(), (f"error {error[worst]:.3g} > {bound[worst]:.3g} at "
                                    f"t = {times[worst]}, column {worst[1:]}")


@pytest.fixture(scope="module")
def all_case():
    """The all-case free response of m x'' + c x' + k x = 0, c ≥ 0: four branches."""
    return SDOF(m, c, k).free_response(x0, v0).rhs


F0, w = sp.symbols("F_0 omega", positive=True)


@pytest.fixture(scope="module", params=["c > 0", "c >= 0"])
def total(request):
    """The all-case total response to F0 sin ωt (Fig. 7): c > 0 (three cases), or c ≥ 0
    (five branches: with c = 0 the resonance ω = ωn, and the beats)."""
    damping = sp.Symbol("c", positive=True) if request.param == "c > 0" else c
    return SDOF(m, damping, k, F0 * sp.sin(w * t)).response(x0, v0).rhs, damping


# --- the stable functions, proven equal to the textbook ---------------------------


def test_damped_functions_are_eq25_below_critical():
    """Eq. 25: damped_cos = e^{-σt} cos ωd t, damped_sinc = e^{-σt} sin(ωd t)/ωd, ωd² = ω² - σ²."""
    wd = sp.sqrt(w_**2 - s_**2)
    assert damped_cos(s_, w_, t).rewrite(sp.cos) == sp.exp(-s_ * t) * sp.cos(wd * t)
    assert damped_sinc(s_, w_, t).rewrite(sp.sin) == sp.exp(-s_ * t) * sp.sin(wd * t) / wd


def test_damped_functions_are_eq27_above_critical():
    """Eq. 27: the two exponentials of the roots -σ ± sqrt(σ² - ω²)."""
    beta = sp.sqrt(s_**2 - w_**2)
    slow, fast = sp.exp((-s_ + beta) * t), sp.exp((-s_ - beta) * t)
    assert sp.expand(damped_cos(s_, w_, t).rewrite(sp.exp) - (slow + fast) / 2) == 0
    assert sp.expand(damped_sinc(s_, w_, t).rewrite(sp.exp) - (slow - fast) / (2 * beta)) == 0
    assert sp.simplify(damped_cos(s_, w_, t).rewrite(sp.cosh).rewrite(sp.exp)
                       - damped_cos(s_, w_, t).rewrite(sp.exp)) == 0


@pytest.mark.parametrize("sigma, omega, cos_form, sinc_form", [
    (sp.Rational(1, 2), 1, sp.exp(-t / 2) * sp.cos(sp.sqrt(3) * t / 2),
     2 * sp.sqrt(3) / 3 * sp.exp(-t / 2) * sp.sin(sp.sqrt(3) * t / 2)),
    (1, 1, sp.exp(-t), t * sp.exp(-t)),                                          # Eq. 28
    (0, 2, sp.cos(2 * t), sp.sin(2 * t) / 2),                                    # Eq. 10
    (sp.Rational(5, 2), 2, (sp.exp(-t) + sp.exp(-4 * t)) / 2, (sp.exp(-t) - sp.exp(-4 * t)) / 3),
])
def test_with_numbers_they_are_the_textbook_forms(sigma, omega, cos_form, sinc_form):
    """Numbers for σ and ω give the elementary form of their case (Eqs. 10, 25, 27, 28)."""
    assert sp.expand(damped_cos(sigma, omega, t) - cos_form) == 0
    assert sp.expand(damped_sinc(sigma, omega, t) - sinc_form) == 0


def test_values_at_t_zero_and_closure_under_d_dt():
    """C(0) = 1, S(0) = 0; C' = -σC + (σ² - ω²)S, S' = C - σS, as the cosh form says."""
    C, S = damped_cos(s_, w_, t), damped_sinc(s_, w_, t)
    assert (C.subs(t, 0), S.subs(t, 0)) == (1, 0)
    assert C.diff(t) == -s_ * C + (s_**2 - w_**2) * S
    assert S.diff(t) == C - s_ * S
    for f in (C, S):
        for var in (t, s_, w_) if f is C else (t,):
            assert sp.simplify((f.diff(var) - f.rewrite(sp.cosh).diff(var)).rewrite(sp.cosh)) == 0


def test_the_kernels_arrangement_is_the_same_function():
    """s1 = -ω²/(σ + β) is -σ + β, and -e^{s1 t} expm1(-2βt)/(2β) is e^{-σt} sinh(βt)/β."""
    beta = sp.sqrt(s_**2 - w_**2)
    assert sp.cancel(sp.radsimp(-(w_**2) / (s_ + beta) - (-s_ + beta))) == 0
    slow = sp.Symbol("s_1")                                   # = -σ + β, as just shown
    stable_sinc = -sp.exp(slow * t) * expm1(-2 * beta * t) / (2 * beta)
    textbook = sp.exp(-s_ * t) * sp.sinh(beta * t) / beta
    difference = stable_sinc.rewrite(sp.exp).subs(slow, -s_ + beta) - textbook.rewrite(sp.exp)
    assert sp.expand(difference) == 0
    stable_cos = (sp.exp(slow * t) + sp.exp(-(s_ + beta) * t)) / 2
    assert sp.expand(stable_cos.subs(slow, -s_ + beta)
                     - (sp.exp(-s_ * t) * sp.cosh(beta * t)).rewrite(sp.exp)) == 0


def cosh_form(kind, sigma, omega, time) -> mp.mpf:
    """e^{-σt} cosh(√D t) or e^{-σt} sinh(√D t)/√D, D = σ² - ω², at 50 digits (t e^{-σt} at D = 0)."""
    sigma, omega, time = map(exact, (sigma, omega, time))
    root = mp.sqrt(mp.mpc(sigma**2 - omega**2))
    decay = mp.exp(-sigma * time)
    if kind == "cos":
        return mp.re(decay * mp.cosh(root * time))
    return decay * time if root == 0 else mp.re(decay * mp.sinh(root * time) / root)


@pytest.mark.parametrize("sigma, omega", [(0.3, 1.0), (1.0, 1.0), (1.0 + 1e-9, 1.0), (3e5, 1.0),
                                          (0.0, 0.0), (2.0, 0.0), (0.0, 3.0)])
@pytest.mark.parametrize("modules", ["numpy", "math", "mpmath"])
def test_any_lambdify_of_them_is_accurate(sigma, omega, modules):
    """Plain sympy.lambdify with numpy, math or mpmath calls kernels exact to rounding."""
    for function, kind in ((damped_cos, "cos"), (damped_sinc, "sinc")):
        fn = sp.lambdify((s_, w_, t), function(s_, w_, t), modules)
        for time in (0.0, 0.5, 7.0, 40.0):
            got = quietly(fn, sigma, omega, time)
            want = cosh_form(kind, sigma, omega, time)
            # relative, or to the envelope e^{-σt}(1 + t) times the phase ω t near zero crossings
            envelope = mp.exp(-exact(sigma) * exact(time)) * (1 + time) * (1 + omega * time)
            assert abs(mp.mpf(got) - want) <= 8 * EPS * (abs(want) + envelope), (kind, time)


def test_evalf_matches_the_kernel():
    """N(damped_sinc(...)) at 40 digits, unevaluated numbers (evaluate=False) included."""
    value = damped_sinc(sp.Float(1.5), sp.Integer(1), sp.Integer(2), evaluate=False)
    beta = mp.sqrt(mp.mpf("1.25"))
    want = mp.exp(-3) * mp.sinh(2 * beta) / beta
    assert abs(sp.N(value, 40) - sp.Float(want, 40)) < 1e-38


# --- the all-case free response (Eqs. 10, 25-28) -----------------------------------


@pytest.mark.parametrize("build", ["evaluator", "lambdify"])
@pytest.mark.parametrize("a, b", [(1.0, 0.0), (0.0, 1.0), (0.3, -2.0)])
def test_all_case_free_response_is_accurate_for_every_zeta(all_case, build, a, b):
    """One vectorized call over every ζ: error ≤ 1e-12 of |x0| + |v0|/ωn, no warning."""
    args = [t, m, c, k, x0, v0]
    fn = evaluator(all_case, args) if build == "evaluator" else sp.lambdify(args, all_case, "numpy")
    times = time_grid()
    damping = np.array([2 * z * np.sqrt(K * M) for z in ZETAS])
    got = quietly(fn, times, M, damping[None, :], K, a, b)
    want = np.array([[float(free_reference(M, damping[j], K, a, b, times[i, j]))
                      for j in range(len(ZETAS))] for i in range(len(times))])
    assert_accurate(got, want, abs(a) + abs(b) / WN, times)


def test_all_case_response_in_zeta_and_omega_n():
    """ẍ + 2ζωn ẋ + ωn² x = 0 with ζ ≥ 0 a symbol: same accuracy, ζ passed directly."""
    expr = SDOF(1, 2 * zeta * omega_n, omega_n**2).free_response(x0, v0).rhs
    assert isinstance(expr, sp.Piecewise) and len(expr.args) == 4
    fn = evaluator(expr, [t, zeta, omega_n, x0, v0])
    times = time_grid(24)
    got = quietly(fn, times, np.array(ZETAS)[None, :], WN, 1.0, 0.5)
    want = np.array([[float(free_reference(1, 2 * exact(z) * exact(WN), exact(WN) ** 2, 1.0, 0.5,
                                           times[i, j])) for j, z in enumerate(ZETAS)]
                     for i in range(len(times))])
    assert_accurate(got, want, 1 + 0.5 / WN, times)


def test_all_case_mpmath_evaluator_is_exact_to_its_precision(all_case):
    """lambdify with mpmath at 50 digits agrees with the textbook to 1e-40 (ζ = 1 ± 1e-12)."""
    fn = evaluator(all_case, [t, m, c, k, x0, v0], modules="mpmath")
    for z in (1 - 1e-12, 1 + 1e-12, 1e6):
        damping = 2 * z * np.sqrt(K * M)
        for time in (0.1, 3.0, horizon(z)):
            got = fn(exact(time), exact(M), exact(damping), exact(K), exact(0.3), mp.mpf(-2))
            want = free_reference(M, damping, K, 0.3, -2.0, time)
            assert abs(got - want) < 1e-40


@pytest.mark.parametrize("z", [1e-6, 0.3, 1 - 1e-9, 1 - 1e-12])
def test_underdamped_textbook_form_is_accurate_in_its_own_case(z):
    """Eq. 25 as free_response(case="underdamped") builds it: accurate for 0 < ζ < 1."""
    expr = SDOF(m, sp.Symbol("c", positive=True), k).free_response(
        x0, v0, case="underdamped").rhs
    fn = evaluator(expr, [t, m, sp.Symbol("c", positive=True), k, x0, v0])
    times = np.concatenate([[0.0], np.geomspace(1e-3, horizon(z), 30)])
    damping = 2 * z * np.sqrt(K * M)
    got = quietly(fn, times, M, damping, K, 0.3, -2.0)
    want = np.array([float(free_reference(M, damping, K, 0.3, -2.0, tt)) for tt in times])
    assert_accurate(got[:, None], want[:, None], 0.3 + 2 / WN, times[:, None])


def test_evaluator_agrees_with_the_expression_at_exact_points(all_case):
    """At rational points the evaluator is the expression's own value (sympy N, 30 digits)."""
    fn = evaluator(all_case, [t, m, c, k, x0, v0])
    for point in [(sp.Rational(7, 3), 2, 1, 3, 1, 0), (1, 2, 4, 2, -1, 3), (5, 1, 2, 1, 1, 1),
                  (sp.Rational(1, 2), 3, 0, 5, 2, 1)]:
        want = sp.N(all_case.subs(dict(zip([t, m, c, k, x0, v0], point))), 30)
        got = fn(*(float(p) for p in point))
        assert abs(got - float(want)) <= 1e-14 * max(1, abs(float(want)))


# --- steady state on (r, ζ) grids (Eqs. 35, 36, 40) --------------------------------


RATIOS = [0, 1e-3, 0.5, 1 - 1e-9, 1 - 1e-12, 1 - 2**-52, 1, 1 + 2**-52, 1 + 1e-12, 1 + 1e-9,
          1.5, 2, 10, 1e3, 1e6]


def test_magnification_phase_and_unbalance_on_a_grid():
    """Eqs. 35, 36, 40 over (r, ζ): relative error ≤ 1e-12, φ in [0, π], no warning.

    At r = 1, ζ = 0 the amplitude is +inf (the true value) and the phase, undefined
    there, is atan2(0, 0) = 0: the documented choice.
    """
    ratios, zetas = np.array(RATIOS)[:, None], np.array(ZETAS)[None, :]
    amplitude = quietly(evaluator(magnification_factor(r, zeta), [r, zeta]), ratios, zetas)
    phase = quietly(evaluator(phase_angle(r, zeta), [r, zeta]), ratios, zetas)
    unbalance = quietly(evaluator(unbalance_ratio(r, zeta), [r, zeta]), ratios, zetas)
    assert ((0 <= phase) & (phase <= np.pi)).all()
    for i, ratio in enumerate(RATIOS):
        for j, z in enumerate(ZETAS):
            rr, zz = exact(ratio), exact(z)
            root = mp.sqrt((1 - rr**2) ** 2 + (2 * zz * rr) ** 2)
            if root == 0:
                assert amplitude[i, j] == np.inf and unbalance[i, j] == np.inf
                assert phase[i, j] == 0
                continue
            assert abs(amplitude[i, j] - 1 / root) <= TOL * (1 / root)
            assert abs(unbalance[i, j] - rr**2 / root) <= TOL * (rr**2 / root)
            assert abs(phase[i, j] - mp.atan2(2 * zz * rr, 1 - rr**2)) <= TOL


def test_plain_lambdify_of_the_curves_is_accurate_and_warns_only_at_the_pole():
    """lambdify (numpy) too: accurate near r = 1; numpy's divide warning only at r = 1, ζ = 0."""
    fn = sp.lambdify((r, zeta), magnification_factor(r, zeta), "numpy")
    ratios = np.array([1 - 1e-9, 1 + 1e-12, 2.0])
    got = quietly(fn, ratios, 1e-6)
    for g, ratio in zip(got, ratios):
        rr = exact(ratio)
        want = 1 / mp.sqrt((1 - rr**2) ** 2 + (2 * exact(1e-6) * rr) ** 2)
        assert abs(g - want) <= TOL * want
    with pytest.warns(RuntimeWarning, match="divide by zero"):
        assert fn(1.0, 0.0) == np.inf


# --- the total response ---------------------------------------------------------------


@pytest.mark.parametrize("build", ["evaluator", "lambdify"])
def test_all_case_total_response_is_accurate_for_every_zeta(total, build):
    """Eqs. 29-30 + transient: one vectorized call over every ζ (ω = ωn/2), no warning.

    (Plain lambdify gets arrays of one shape: SymPy prints And(a, b) as
    logical_and.reduce((a, b)), which fails for a condition on c and one on ω of
    different shapes; symvib.evaluator broadcasts them.)
    """
    expr, damping_symbol = total
    args = [t, m, damping_symbol, k, F0, w, x0, v0]
    fn = evaluator(expr, args) if build == "evaluator" else sp.lambdify(args, expr, "numpy")
    times = time_grid(24)
    damping = np.array([2 * z * np.sqrt(K * M) for z in ZETAS])
    force, omega, a, b = 3.0, 0.5 * WN, 0.3, -2.0
    values = [times, M, damping[None, :], K, force, omega, a, b]
    if build == "lambdify":
        values = np.broadcast_arrays(*values)
    got = quietly(fn, *values)
    want = np.empty_like(got)
    for j in range(len(ZETAS)):
        mm, cc, kk, f0, ww = map(exact, (M, damping[j], K, force, omega))
        detuning = kk - mm * ww**2
        amplitude = f0 / mp.sqrt(detuning**2 + (cc * ww) ** 2)
        lag = mp.atan2(cc * ww, detuning)
        p0, p1 = amplitude * mp.sin(-lag), amplitude * ww * mp.cos(-lag)
        for i in range(len(times)):
            steady = amplitude * mp.sin(ww * exact(times[i, j]) - lag)
            transient = free_reference(M, damping[j], K, a - p0, b - p1, times[i, j])
            want[i, j] = float(steady + transient)
    assert_accurate(got, want, abs(a) + abs(b) / WN + force / K * 4, times)


def test_total_response_branches_are_the_textbook_ones(total):
    """The stable transients are Eq. 25 and Eq. 27 once rewritten (case-specific responses)."""
    expr, damping_symbol = total
    model = SDOF(m, damping_symbol, k, F0 * sp.sin(w * t))
    for branch, case, rule in ((expr.args[-3].expr, "underdamped", sp.cos),
                               (expr.args[-1].expr, "overdamped", sp.exp)):
        textbook = model.response(x0, v0, case=case).rhs
        rewritten = branch.rewrite(damped_cos, damped_sinc, rule)
        assert sp.expand(rewritten - textbook) == 0


# --- SDOF.evaluator ---------------------------------------------------------------------


@pytest.mark.parametrize("z", [1 + 1e-12, 3, 1e3, 1e6])
def test_sdof_evaluator_of_a_numeric_model_is_stable(z):
    """A numeric overdamped model: its numbers are bound, not put into Eq. 27's cancellation."""
    damping = 2 * z * np.sqrt(K * M)
    model = SDOF(sp.Rational(M), sp.Rational(damping), sp.Rational(K))
    fn = model.evaluator(x0=sp.Rational(3, 10), v0=-2)
    assert fn.parameters == ("t", "m", "c", "k")
    times = np.concatenate([[0.0], np.geomspace(1e-3, horizon(z), 30)])
    got = quietly(fn, times)
    mass, damp, stiff = (float(getattr(model, f)) for f in ("mass", "damping", "stiffness"))
    want = np.array([float(free_reference(mass, damp, stiff, 0.3, -2.0, tt)) for tt in times])
    assert_accurate(got[:, None], want[:, None], 0.3 + 2 / WN, times[:, None])


def test_sdof_evaluator_bound_parameters_can_be_swept():
    """The model's numbers are defaults: pass c to sweep the damping through critical."""
    fn = SDOF(1, 2, 1).evaluator(x0=1, v0=0)
    assert inspect.signature(fn).parameters["c"].default == 2.0
    sweep = quietly(fn, np.array([0.0, 1.0, 2.0])[:, None], c=np.array([0.0, 2.0, 2e6]))
    assert sweep.shape == (3, 3)
    assert sweep[2, 1] == pytest.approx(3 * np.exp(-2.0), rel=1e-15)    # (1 + t) e^{-t}
    assert sweep[2, 0] == pytest.approx(np.cos(2.0), rel=1e-15)


def test_sdof_evaluator_symbolic_initial_conditions_and_decided_case():
    """ζ = 1 + p (decided overdamped by assumptions) still gets the stable form."""
    p = sp.Symbol("p", positive=True)
    fn = SDOF(1, 2 * (1 + p) * omega_n, omega_n**2).evaluator()
    assert fn.parameters == ("t", "omega_n", "p", "v_0", "x_0")     # m = 1 stays 1
    got = quietly(fn, 2.0, WN, 1e-12, 0.5, 1.0)
    want = free_reference(1, 2 * (1 + exact(1e-12)) * exact(WN), exact(WN) ** 2, 1.0, 0.5, 2.0)
    assert abs(got - float(want)) <= TOL


@pytest.mark.parametrize("response", ["steady_state", "total"])
def test_sdof_evaluator_forced_responses(response):
    """Steady state (Eq. 30) and total response of a numeric forced model, by evaluator."""
    model = SDOF(2, sp.Rational(3, 10), 7, 3 * sp.sin(2 * t))
    fn = model.evaluator(response, x0=0, v0=0)
    expr = (model.steady_state().expression if response == "steady_state"
            else model.response(0, 0).rhs)
    times = np.linspace(0, 20, 9)
    want = sp.lambdify(t, expr, "mpmath")
    assert np.allclose(fn(times), [float(want(mp.mpf(tt))) for tt in times], rtol=0, atol=1e-13)


def test_sdof_evaluator_unknown_response():
    with pytest.raises(SymvibTypeError, match="response must be one of .*got 'transient'"):
        SDOF(1, 1, 1).evaluator("transient")


# --- the evaluator: broadcasting, arguments, errors ------------------------------------


def test_broadcasting_t_column_zeta_row(all_case):
    """t as a column and c as a row give the grid; scalars give a scalar."""
    fn = evaluator(all_case, [t, m, c, k, x0, v0])
    grid = fn(np.linspace(0, 1, 5)[:, None], 1.0, np.array([0.0, 1.0, 2.0, 3.0]), 1.0, 1.0, 0.0)
    assert grid.shape == (5, 4)
    assert np.ndim(fn(0.5, 1.0, 1.0, 1.0, 1.0, 0.0)) == 0
    assert fn(0.0, 1, 1, 1, 1, 0) == 1.0                      # integers are taken as floats
    constant = evaluator(sp.Integer(3), [t])
    assert constant(np.zeros((2, 3))).shape == (2, 3)


def test_argument_order_is_kept_and_names_are_parameters():
    """args order is the call order; names work as keywords; the signature shows them."""
    expr = x0 * sp.exp(-zeta * omega_n * t)
    ab = evaluator(expr, [t, zeta, omega_n, x0])
    ba = evaluator(expr, ["x_0", omega_n, "zeta", "t"])
    assert ab.parameters == ("t", "zeta", "omega_n", "x_0")
    assert ba.parameters == ("x_0", "omega_n", "zeta", "t")
    assert ab(1.0, 0.1, 2.0, 3.0) == ba(3.0, 2.0, 0.1, 1.0) == ab(1.0, 0.1, x_0=3.0, omega_n=2.0)
    assert str(inspect.signature(ab)) == "(t, zeta, omega_n, x_0)"


def test_an_eq_names_the_function_and_latex_reads_like_math(all_case):
    """Eq(x(t), ...) gives a function named x; .latex (latexify-py) has ζ, ωn, x0, v0."""
    fn = evaluator(SDOF(1, 2 * zeta * omega_n, omega_n**2).free_response(x0, v0),
                   [t, zeta, omega_n, x0, v0])
    assert fn.name == "x"
    latex = fn.latex
    assert latex.count(r"x(t, \zeta, \omega_{n}, x_{0}, v_{0}) =") == 1
    assert r"\mathrm{damped\_cos}" in latex and "u_{0}" in latex
    assert fn._repr_latex_() == f"$\\displaystyle {latex}$"
    named = evaluator(magnification_factor(r, zeta), [r, zeta], name="magnification")
    assert named.latex.startswith(r"\mathrm{magnification}(r, \zeta) = \frac{1}{\sqrt{")


def test_parameter_names_that_shadow_module_names_still_work():
    """A symbol named e next to Euler's number (printed as numpy's e) evaluates right."""
    e = sp.Symbol("e")
    fn = evaluator(e * sp.E**t, [t, e])
    assert fn.parameters == ("t", "e")
    assert fn(1.0, 2.0) == pytest.approx(2 * np.e, rel=1e-15)


@pytest.mark.parametrize("call, error, message", [
    (lambda: evaluator(x0 * sp.exp(-zeta * t), [t, zeta]), EvaluatorError,
     r"free symbols x_0 that are not among the arguments \(t, zeta\)"),
    (lambda: evaluator(zeta * t, [t, t, zeta]), EvaluatorError, "args names t twice"),
    (lambda: evaluator(zeta * t, [t, 2 * zeta]), SymvibTypeError, "args must be symbols"),
    (lambda: evaluator(zeta * t, 5), SymvibTypeError, "args must be a sequence of symbols"),
    (lambda: evaluator("zeta*t", [t]), SymvibTypeError, "expr must be a SymPy expression"),
    (lambda: evaluator(zeta * t, [t, zeta], modules="torch"), SymvibTypeError,
     "modules must be one of"),
    (lambda: evaluator(sp.Function("x")(t), [t]), EvaluatorError, "has no numeric value"),
])
def test_building_errors(call, error, message):
    with pytest.raises(error, match=message):
        call()
    assert issubclass(error, SymvibError)


@pytest.mark.parametrize("args, kwargs, error, message", [
    ((np.zeros(3), np.zeros(4)), {}, EvaluatorError,
     r"do not broadcast together \(shapes: t \(3,\), zeta \(4,\)\).*t\[:, None\]"),
    ((1.0,), {}, SymvibTypeError, r"missing a value for zeta"),
    ((1.0, 2.0, 3.0), {}, SymvibTypeError, r"takes 2 arguments \(t, zeta\), got 3"),
    ((1.0,), {"eta": 1.0}, SymvibTypeError, "has no parameter 'eta'"),
    ((1.0, 2.0), {"t": 1.0}, SymvibTypeError, "got two values for 't'"),
    (("1.0", 2.0), {}, SymvibTypeError, "t must be a number or an array of numbers"),
    (([[1.0, 2.0], [3.0]], 2.0), {}, EvaluatorError, "rectangular array"),
    ((sp.Symbol("q"), 2.0), {}, SymvibTypeError, "t must be a number"),
])
def test_calling_errors(args, kwargs, error, message):
    fn = evaluator(zeta * t, [t, zeta])
    with pytest.raises(error, match=message):
        fn(*args, **kwargs)


# --- optional backends (skipped only where the package is not installed) ----------------


def test_numexpr_backend(all_case):
    pytest.importorskip("numexpr")
    fn = evaluator(all_case, [t, m, c, k, x0, v0], modules="numexpr")
    times = time_grid(16)
    damping = np.array([2 * z * np.sqrt(K * M) for z in ZETAS])
    got = quietly(fn, times, M, damping[None, :], K, 0.3, -2.0)
    want = evaluator(all_case, [t, m, c, k, x0, v0])(times, M, damping[None, :], K, 0.3, -2.0)
    assert_accurate(got, want, 0.3 + 2 / WN, times)


def test_numba_backend(all_case):
    pytest.importorskip("numba")
    fn = evaluator(all_case, [t, m, c, k, x0, v0], modules="numba")
    times = time_grid(16)
    damping = np.array([2 * z * np.sqrt(K * M) for z in ZETAS])
    got = quietly(fn, times, M, damping[None, :], K, 0.3, -2.0)
    want = evaluator(all_case, [t, m, c, k, x0, v0])(times, M, damping[None, :], K, 0.3, -2.0)
    assert_accurate(got, want, 0.3 + 2 / WN, times)


@pytest.mark.parametrize("module", ["jax", "cupy"])
def test_array_backends_pass_through(all_case, module):
    lib = pytest.importorskip(module)
    fn = evaluator(all_case, [t, m, c, k, x0, v0], modules=module)
    damping = np.array([2 * z * np.sqrt(K * M) for z in ZETAS])
    got = np.asarray(fn(lib.asarray(np.full_like(damping, 2.0)), 1.7, lib.asarray(damping),
                        K, 0.3, -2.0))
    want = evaluator(all_case, [t, m, c, k, x0, v0])(2.0, M, damping, K, 0.3, -2.0)
    assert np.allclose(got, want, rtol=1e-6, atol=1e-6)   # jax defaults to float32


def test_backend_missing_is_a_clear_error(monkeypatch):
    """Without numexpr installed, modules='numexpr' says what to install."""
    monkeypatch.setitem(sys.modules, "numexpr", None)
    with pytest.raises(SymvibTypeError, match="needs numexpr, which is not installed"):
        evaluator(zeta * t, [t, zeta], modules="numexpr")


# --- imports --------------------------------------------------------------------------


def test_import_symvib_is_light():
    """import symvib loads neither scipy, matplotlib nor latexify (they are lazy)."""
    code = ("import sys, symvib; heavy = [m for m in ('scipy', 'matplotlib', 'latexify', "
            "'numba', 'numexpr') if m in sys.modules]; print(heavy)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_models_forced_evaluator_latex_and_numbers():
    """The seed's Fig. 7 model: the total response evaluator of its symbols runs and renders."""
    model = models.forced().sdof()
    fn = model.evaluator("total", x0=0, v0=0)
    assert fn.parameters[0] == "t" and "c" in fn.parameters
    values = dict(F_0=1.0, c=0.4, k=4.0, m=1.0, omega=1.0)
    assert np.isfinite(quietly(fn, np.linspace(0, 30, 50), **values)).all()
    assert fn.latex.startswith(r"\begin{array}{l}")


def test_integers_beyond_a_double_reach_numpy_as_doubles():
    """sqrt(10^30 + 7) and a model built from floats such as (2π·0.2)² evaluate (numpy's
    ufuncs take no Python int of more than 64 bits), against mpmath at 1e-15."""
    expr = sp.sqrt(sp.Integer(10) ** 30 + 7) * sp.sin(t)
    got = evaluator(expr, [t])(np.array([1.0]))[0]
    assert got == pytest.approx(float(mp.sqrt(mp.mpf(10) ** 30 + 7) * mp.sin(1)), rel=1e-15)
    model = SDOF(1, 0.1, (2 * sp.pi * sp.Float("0.2")) ** 2)
    value = model.evaluator("free", x0=1, v0=0)(np.array([1.0]))[0]
    exact = model.free_response(1, 0).rhs.subs(t, 1)
    assert value == pytest.approx(float(sp.N(exact, 30)), rel=1e-13)
