"""Tests of symvib.curves: one exact detuning under every curve in r and ζ (Eqs. 35, 36, 40).

Every curve writes 1 - r² as (1 - r)(1 + r), exact in floating point near
r = 1. Its evaluator, ``symvib.evaluator(curve(r, zeta), [r, zeta])``, is
checked against mpmath at 50 digits (at the float inputs the evaluator sees)
near resonance for tiny ζ, for r → 0, r >> 1 and ζ >> 1: relative error
≤ 1e-14, for the numpy backend (one vectorized call) and the math backend,
with every floating-point warning an error. The textbook 1 - r**2 lost about
7 digits there (relative error 1.8e-10 at r = 1 - 3e-8, ζ = 1e-8).
"""

import warnings

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symvib import (
    displacement_transmissibility,
    evaluator,
    force_transmissibility,
    magnification_factor,
    phase_angle,
    r,
    relative_motion_phase,
    relative_motion_ratio,
    transmissibility_phase,
    unbalance_ratio,
    zeta,
)

@pytest.fixture(autouse=True)
def _fifty_digits():
    """mpmath at 50 digits for this module's references, restored afterwards (no global leak)."""
    with mp.workdps(50):
        yield
TOL = 1e-14


def _response(rr, zz):
    """P = 1 - r² + 2iζr, exactly, at the floats r, ζ."""
    return mp.mpc(1 - rr**2, 2 * zz * rr)


def _amplitude(numerator):
    return lambda rr, zz: abs(numerator(rr, zz)) / abs(_response(rr, zz))


REFERENCES = {                    # the curves by their definitions, at 50 digits
    magnification_factor: _amplitude(lambda rr, zz: 1),                          # Eq. 35
    phase_angle: lambda rr, zz: mp.arg(_response(rr, zz)),                      # Eq. 36
    unbalance_ratio: _amplitude(lambda rr, zz: rr**2),                          # Eq. 40
    displacement_transmissibility: _amplitude(lambda rr, zz: mp.mpc(1, 2 * zz * rr)),
    force_transmissibility: _amplitude(lambda rr, zz: mp.mpc(1, 2 * zz * rr)),
    transmissibility_phase: lambda rr, zz: mp.arg(_response(rr, zz) / mp.mpc(1, 2 * zz * rr)),
    relative_motion_ratio: _amplitude(lambda rr, zz: rr**2),
    relative_motion_phase: lambda rr, zz: mp.arg(_response(rr, zz)),
}
CURVES = list(REFERENCES)

# the two points, a grid around r = 1 for tiny ζ, r → 0, r >> 1, ζ >> 1
NEAR = [1 - 3e-8, 1 + 1e-9, 1 - 1e-12, 1 + 1e-12, 1 - 2**-52, 1 + 2**-52, 1 - 1e-6, 1 + 1e-6]
POINTS = ([(1 - 3e-8, 1e-8), (1 + 1e-9, 1e-9)]
          + [(ratio, z) for ratio in NEAR for z in (1e-12, 1e-9, 1e-8, 1e-6)]
          + [(ratio, z) for ratio in (0.0, 1e-12, 1e-6, 1e-3) for z in (0.0, 1e-9, 0.3, 1e6)]
          + [(ratio, z) for ratio in (10.0, 1e3, 1e6) for z in (0.0, 1e-9, 0.3, 1e6)]
          + [(ratio, z) for ratio in (0.5, 1.0, 2.0) for z in (10.0, 1e3, 1e6)])


def quietly(function, *values):
    with np.errstate(all="raise", under="ignore"), warnings.catch_warnings():
        warnings.simplefilter("error")
        return function(*values)


def assert_relative(got, want, where):
    """|got - want| ≤ 1e-14 |want| (0 exactly where the truth is 0)."""
    error = abs(mp.mpf(float(got)) - want)
    assert error <= TOL * abs(want), f"{where}: got {float(got)!r}, want {float(want)!r}"


def test_every_curve_writes_the_exact_detuning():
    """1 - r² appears nowhere: each curve holds (1 - r)(1 + r) (Eqs. 35, 36, 40, transmissibility)."""
    detuning = (1 - r) * (1 + r)
    for curve in CURVES:
        expr = curve(r, zeta)
        assert not expr.has(1 - r**2) and not expr.has(r**2 - 1), curve.__name__
        assert expr.has(detuning) or expr.has(detuning**2), curve.__name__


@pytest.mark.parametrize("curve, expected", [
    (displacement_transmissibility,
     sp.sqrt(1 + 4 * r**2 * zeta**2) / sp.sqrt((1 - r) ** 2 * (1 + r) ** 2 + 4 * r**2 * zeta**2)),
    (transmissibility_phase, sp.atan2(2 * zeta * r**3, (1 - r) * (1 + r) + 4 * r**2 * zeta**2)),
])
def test_transmissibility_and_its_phase_are_written_with_the_detuning(curve, expected):
    """The two curves that wrote 1 - r**2, exactly as they now read."""
    assert curve(r, zeta) == expected


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: c.__name__)
@pytest.mark.parametrize("modules", ["numpy", "math"])
def test_evaluator_of_every_curve_is_exact_near_resonance_and_at_the_ends(curve, modules):
    """Relative error ≤ 1e-14 against mpmath on POINTS, no warning (numpy: one call)."""
    fn = evaluator(curve(r, zeta), [r, zeta], modules=modules)
    ratios, zetas = (np.array(column) for column in zip(*POINTS))
    got = (quietly(fn, ratios, zetas) if modules == "numpy"
           else [quietly(fn, ratio, z) for ratio, z in POINTS])
    for value, (ratio, z) in zip(got, POINTS):
        want = REFERENCES[curve](mp.mpf(ratio), mp.mpf(z))
        assert_relative(value, want, f"{curve.__name__} at r = {ratio!r}, zeta = {z!r}")


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: c.__name__)
def test_plain_lambdify_of_the_formula_is_exact_near_resonance(curve):
    """The formula itself, printed by plain sympy.lambdify, keeps every digit near r = 1.

    (The evaluator calls a kernel; this checks the expression the curve returns.)
    """
    fn = sp.lambdify((r, zeta), curve(r, zeta), "numpy")
    for ratio, z in POINTS[:34]:
        want = REFERENCES[curve](mp.mpf(ratio), mp.mpf(z))
        assert_relative(quietly(fn, np.float64(ratio), np.float64(z)), want,
                        f"{curve.__name__} at r = {ratio!r}, zeta = {z!r}")


def test_the_evaluator_calls_the_curve_kernel():
    """Each curve, alone or inside a product, is computed by its kernel in symvib.special."""
    F0 = sp.Symbol("F_0", positive=True)
    for curve, kind in ((magnification_factor, "magnification"), (unbalance_ratio, "unbalance"),
                        (displacement_transmissibility, "transmissibility"),
                        (phase_angle, "phase"), (transmissibility_phase, "transmissibility_phase")):
        source = evaluator(F0 * curve(r, zeta), [r, zeta, F0]).source
        assert f"curve_numpy('{kind}', r, zeta)" in source, source


def test_undamped_resonance_is_infinite_and_its_phase_zero():
    """r = 1, ζ = 0: the amplitudes are +inf (the true value), the phases atan2(0, 0) = 0."""
    for curve in CURVES:
        for modules in ("numpy", "math"):
            value = quietly(evaluator(curve(r, zeta), [r, zeta], modules=modules), 1.0, 0.0)
            assert value == (0.0 if "phase" in curve.__name__ else np.inf), curve.__name__
