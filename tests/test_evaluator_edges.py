"""Evaluators at the edges of their range ("Range" in symvib.numeric), against mpmath.

Each case below was reproduced before the fix: NaN at t = 0 for ζωn above 1.3e154;
OverflowError of the curves for r or ζ = 1e300; inf for the magnification at
r = 1, ζ = 1e-300 (truth 5e299); ZeroDivisionError at ωn = 0; dsolve running
for minutes on exact coefficients such as c = 10**-400. Inside the range the
value is finite and agrees with mpmath (50 digits); outside it the error is an
EvaluatorError that says why. Every floating-point warning is an error.
"""

import time
import warnings

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symvib import (
    SDOF,
    EvaluatorError,
    displacement_transmissibility,
    evaluator,
    magnification_factor,
    omega_n,
    phase_angle,
    r,
    t,
    transmissibility_phase,
    unbalance_ratio,
    zeta,
)
from symvib.free import compare_routes
from symvib.special import (
    curve_numpy,
    damped_cos_math,
    damped_cos_numpy,
    damped_pair_numpy,
    damped_sinc_math,
    damped_sinc_numpy,
)

@pytest.fixture(autouse=True)
def _fifty_digits():
    """mpmath at 50 digits for this module's references, restored afterwards (no global leak)."""
    with mp.workdps(50):
        yield
x0, v0 = sp.symbols("x_0 v_0", real=True)
m, k = sp.symbols("m k", positive=True)
c = sp.Symbol("c", nonnegative=True)


def quietly(function, *values, **named):
    with np.errstate(all="raise", under="ignore"), warnings.catch_warnings():
        warnings.simplefilter("error")
        return function(*values, **named)


def free_truth(sigma, wn, a, b, time_) -> mp.mpf:
    """x'' + 2σx' + ωn² x = 0, x(0) = a, x'(0) = b, at 60 digits, without cancellation."""
    with mp.workdps(60):
        sigma, wn, a, b, time_ = (mp.mpf(float(v)) for v in (sigma, wn, a, b, time_))
        if sigma < wn:
            wd = mp.sqrt(wn - sigma) * mp.sqrt(wn + sigma)
            return mp.exp(-sigma * time_) * (a * mp.cos(wd * time_)
                                             + (b + sigma * a) * mp.sin(wd * time_) / wd)
        if sigma == wn:
            return mp.exp(-sigma * time_) * (a + (b + sigma * a) * time_)
        beta = mp.sqrt(sigma - wn) * mp.sqrt(sigma + wn)
        s1, s2 = -wn**2 / (sigma + beta), -(sigma + beta)           # s1 without cancellation
        return ((b - s2 * a) * mp.exp(s1 * time_) - (b - s1 * a) * mp.exp(s2 * time_)) / (2 * beta)


# --- the free response: every ζ >= 0 with ζωn <= 1e307 ---------------------------------


@pytest.fixture(scope="module")
def free_in_zeta():
    """ẍ + 2ζωn ẋ + ωn² x = 0 for every ζ >= 0 (the README's promise), as an evaluator."""
    expr = SDOF(1, 2 * zeta * omega_n, omega_n**2).free_response(x0, v0).rhs
    return {modules: evaluator(expr, [t, zeta, omega_n, x0, v0], modules=modules)
            for modules in ("numpy", "math")}


HUGE_ZETAS = [1.3e154, 1.4e154, 1e200, 1e300, 1e307]
TIMES = [0.0, 1e-300, 1e-154, 1.0, 1e3, 1e300]


@pytest.mark.parametrize("modules", ["numpy", "math"])
def test_free_response_is_finite_and_exact_for_huge_zeta(free_in_zeta, modules):
    """ζωn up to 1e307 (NaN at t = 0 above 1.3e154 before): error ≤ 1e-14 of |x0| + |v0|/ωn."""
    fn = free_in_zeta[modules]
    for z in HUGE_ZETAS:
        got = (quietly(fn, np.array(TIMES), z, 1.0, 1.0, 1.0) if modules == "numpy"
               else [quietly(fn, tt, z, 1.0, 1.0, 1.0) for tt in TIMES])
        for value, tt in zip(got, TIMES):
            want = free_truth(z, 1.0, 1.0, 1.0, tt)
            assert abs(value - want) <= 1e-14 * 2, (z, tt, value, want)


@pytest.mark.parametrize("z, wn", [(0.3, 1e200), (1.0, 1e200), (3.0, 1e200), (0.3, 1e-100),
                                   (1e-300, 1.0), (0.0, 1e306), (2.0, 1e-150)])
def test_free_response_at_extreme_frequencies(free_in_zeta, z, wn):
    """Large and small ωn, on each side of ζ = 1, over t ~ 1/ωn: error ≤ 1e-14 of the scale."""
    times = np.array([0.0, 0.1, 1.0, 7.0]) / wn
    got = quietly(free_in_zeta["numpy"], times, z, wn, 1.0, wn)
    for value, tt in zip(got, times):
        want = free_truth(z * wn, wn, 1.0, wn, tt)
        assert abs(value - want) <= 2e-14 * (1 + 2 * 7.0), (tt, value, want)   # + ε ωn t


@pytest.mark.parametrize("call, message", [
    (lambda: damped_cos_numpy(1e308, 1.0, 1.0), r"sigma = 1e\+308, omega_n = 1.0 is outside"),
    (lambda: damped_sinc_numpy(-1.0, 1.0, 1.0), r"sigma = -1.0, omega_n = 1.0 is outside"),
    (lambda: damped_pair_numpy(0.5, np.array([1.0, 1e-200]), 1.0, 1.0, 0.0),
     r"omega_n = 1e-200 is outside their range; .* 1e-150 <= omega_n <= 1e\+307"),
    (lambda: damped_cos_numpy(1.0, np.nan, 1.0), r"omega_n = nan is outside"),
    (lambda: damped_pair_numpy(1.0, 2.0, -1e3, 1.0, 0.0), r"at sigma = 1.0, omega_n = 2.0, "
                                                          r"t = -1000.0 is not finite"),
    (lambda: damped_cos_numpy(0.0, 1.0, np.inf), r"t = inf is not finite"),
    (lambda: damped_cos_math(1e308, 1.0, 1.0), r"outside the kernels' range"),
    (lambda: damped_sinc_math(3.0, 1.0, -1e3), r"outside the kernels' range"),
    (lambda: damped_cos_math(0.0, 1.0, 1e308 * 10), r"outside the kernels' range"),
])
def test_free_kernels_refuse_what_is_outside_their_range(call, message):
    """No NaN, no OverflowError: an EvaluatorError naming the range."""
    with pytest.raises(EvaluatorError, match=message):
        quietly(call)


def test_sdof_evaluator_whose_decay_rate_overflows_is_refused():
    """c/(2m) = 2.3e600 is no double: refused, not a wrong number (m = 1.234e-300, c = 5.678e300)."""
    fn = SDOF(1.234e-300, 5.678e300, 9.1011).evaluator(x0=1, v0=0)
    with pytest.raises(EvaluatorError, match=r"sigma = inf, .* is outside their range"):
        quietly(fn, 1.0)


# --- arguments outside their symbols' domain ------------------------------------------


@pytest.mark.parametrize("modules", ["numpy", "math"])
@pytest.mark.parametrize("z", [0.0, 0.5, 2.0])
def test_omega_n_zero_is_a_clear_error(free_in_zeta, modules, z):
    """ωn is declared positive; v0 sin(ωn t)/ωn has no value at 0 (ZeroDivisionError before)."""
    with pytest.raises(EvaluatorError, match=r"no value at omega_n = 0 .*give values > 0"):
        quietly(free_in_zeta[modules], 1.0, z, 0.0, 1.0, 1.0)


def test_a_positive_symbol_at_zero_is_taken_where_the_expression_is_finite():
    """c > 0 in the expression, c = 0 given: the undamped value (the limit), no error."""
    expr = SDOF(m, sp.Symbol("c", positive=True), k).free_response(x0, v0).rhs
    fn = evaluator(expr, [t, m, sp.Symbol("c", positive=True), k, x0, v0])
    assert quietly(fn, 2.0, 1.0, 0.0, 4.0, 1.0, 0.0) == pytest.approx(np.cos(4.0), rel=1e-15)
    swept = SDOF(1, 2, 1).evaluator(x0=1, v0=0)
    assert quietly(swept, 2.0, c=0.0) == pytest.approx(np.cos(2.0), rel=1e-15)


@pytest.mark.parametrize("values, message", [
    ((1.0, 1.0, -0.5, 1.0, 1.0, 0.0), r"c must be >= 0 \(its symbol is declared non-negative.*"
                                      r"got -0.5"),
    ((1.0, np.array([1.0, -2.0]), 1.0, 1.0, 1.0, 0.0), r"m must be >= 0 .*positive.*got -2.0"),
    ((np.nan, 1.0, 1.0, 1.0, 1.0, 0.0), r"t must be finite, got nan"),
    ((1.0, 1.0, 1.0, 1.0, np.array([0.0, np.inf]), 0.0), r"x_0 must be finite, got inf"),
    ((1.0, 1.0, 0.0, 0.0, 1.0, 1.0), r"no value at k = 0 \(the value is not finite\)"),
])
def test_values_outside_the_domain_are_refused(values, message):
    fn = evaluator(SDOF(m, c, k).free_response(x0, v0).rhs, [t, m, c, k, x0, v0])
    with pytest.raises(EvaluatorError, match=message):
        quietly(fn, *values)


@pytest.mark.parametrize("modules", ["numpy", "math"])
def test_python_float_overflow_is_an_evaluator_error(modules):
    """A formula whose Python-float arithmetic overflows (1e200**2) says so, not OverflowError."""
    y = sp.Symbol("y", positive=True)
    fn = evaluator(y**2 / (1 + y**2), [y], modules=modules)
    with pytest.raises(EvaluatorError, match=r"cannot be evaluated in double precision .*"
                                             r"OverflowError.*'Range' in symvib.numeric"):
        fn(1e200)


# --- the curves: finite for every finite r, ζ >= 0 ------------------------------------


def curve_truth(kind, rr, zz):
    rr, zz = mp.mpf(float(rr)), mp.mpf(float(zz))
    P, T = mp.mpc(1 - rr**2, 2 * zz * rr), mp.mpc(1, 2 * zz * rr)
    return {"magnification": lambda: 1 / abs(P), "unbalance": lambda: rr**2 / abs(P),
            "transmissibility": lambda: abs(T) / abs(P), "phase": lambda: mp.arg(P),
            "transmissibility_phase": lambda: mp.arg(P / T)}[kind]()


CURVES = {"magnification": magnification_factor, "unbalance": unbalance_ratio,
          "transmissibility": displacement_transmissibility, "phase": phase_angle,
          "transmissibility_phase": transmissibility_phase}
EXTREME_R = [0.0, 1e-300, 1e-154, 1e-5, 1 - 2**-52, 1.0, 1 + 2**-52, 1e5, 1.4e154, 1e300, 1.7e308]
EXTREME_Z = [0.0, 1e-300, 1e-9, 0.3, 1e154, 1e300, 1.7e308]


def assert_scaled(got, want, where):
    """Relative error ≤ 1e-14; below 1e-290 (no longer normal precision), absolute 1e-304."""
    if abs(want) > mp.mpf("1.7976931348623157e308"):
        assert got == np.inf, where
        return
    bound = 1e-14 * max(abs(want), mp.mpf("1e-290"))
    assert abs(mp.mpf(float(got)) - want) <= bound, f"{where}: {float(got)!r} vs {float(want)!r}"


@pytest.mark.parametrize("kind", list(CURVES))
@pytest.mark.parametrize("modules", ["numpy", "math"])
def test_curve_evaluators_are_finite_and_exact_for_every_finite_r_and_zeta(kind, modules):
    """r, ζ from 0 to 1.7e308 (OverflowError for 1e300 on scalars before): error ≤ 1e-14."""
    fn = evaluator(CURVES[kind](r, zeta), [r, zeta], modules=modules)
    grid = [(rr, zz) for rr in EXTREME_R for zz in EXTREME_Z if (rr, zz) != (1.0, 0.0)]
    if modules == "numpy":
        ratios, zetas = (np.array(column) for column in zip(*grid))
        got = quietly(fn, ratios, zetas)
    else:
        got = [quietly(fn, rr, zz) for rr, zz in grid]
    for value, (rr, zz) in zip(got, grid):
        assert_scaled(value, curve_truth(kind, rr, zz), f"{kind} at r = {rr!r}, zeta = {zz!r}")


@pytest.mark.parametrize("modules", ["numpy", "math"])
def test_magnification_at_resonance_with_tiny_damping_is_not_inf(modules):
    """r = 1, ζ = 1e-300: X k/F0 = 1/(2ζ) = 5e299 (inf before: (2ζr)² underflowed)."""
    for kind in ("magnification", "unbalance", "transmissibility"):
        fn = evaluator(CURVES[kind](r, zeta), [r, zeta], modules=modules)
        assert quietly(fn, 1.0, 1e-300) == pytest.approx(5e299, rel=1e-15)


def test_curve_kernel_broadcasts_and_scalars_agree():
    """The numpy kernel on a grid equals the scalar evaluator point by point (same formula)."""
    ratios, zetas = np.geomspace(1e-3, 1e3, 7)[:, None], np.geomspace(1e-6, 1e6, 5)[None, :]
    for kind in CURVES:
        scalar = evaluator(CURVES[kind](r, zeta), [r, zeta], modules="math")
        grid = quietly(curve_numpy, kind, ratios, zetas)
        assert grid.shape == (7, 5)
        for i in range(7):
            for j in range(5):
                assert grid[i, j] == pytest.approx(scalar(ratios[i, 0], zetas[0, j]), rel=4e-16)


# --- extreme coefficients: solved within seconds ---------------------------------------


@pytest.mark.parametrize("coefficients", [
    (1, sp.Rational(1, 10**400), 1), (1.234e-300, 5.678e300, 9.1011), (1, 1e300, 1),
    (1, 0.3, 1e300),
], ids=["c=10**-400", "m=1.234e-300,c=5.678e300", "c=1e300", "k=1e300"])
def test_dsolve_on_extreme_coefficients_is_fast_and_agrees(coefficients):
    """Both routes, exact, within 10 s (dsolve on the numbers ran for minutes; ~2 s now)."""
    model = SDOF(*coefficients)
    start = time.perf_counter()
    by_dsolve = model.free_response(1, 0, method="dsolve").rhs
    assert time.perf_counter() - start < 10
    assert compare_routes(model, 1, 0)
    assert sp.simplify(by_dsolve - model.free_response(1, 0).rhs) == 0
