"""symvib.check and check_steps: verdicts on students' answers, diagnoses, limits (Eqs. 7-41)."""

import json
import math
import time

import numpy as np
import pytest
import sympy as sp

import symvib
from symvib import (
    SDOF, CheckTimeout, DampingCase, ParseError, StepsVerdict, SymvibError,
    check, check_steps, magnification_factor, models, phase_angle, r, t, unbalance_ratio, zeta,
)
from symvib.checking import QUANTITIES, Counterexample, reference_quantity
from symvib.cli import _run_check_command as run_check_command
from symvib.errors import SymvibTypeError
from symvib.modelfile import example_path

m, c, k = sp.symbols("m c k", positive=True)
x0, v0 = sp.symbols("x_0 v_0", real=True)
UNDAMPED = SDOF(m, 0, k)
DAMPED = models.damped()
FORCED = models.forced()
UNBALANCE = models.unbalance()

# --------------------------------------------------------------------------- the table

# (equation, candidate, reference, options, equivalent, diagnosis)
ANSWERS = [
    # Eq. 7: natural frequency
    ("Eq. 7", "sqrt(k/m)", UNDAMPED, {"quantity": "natural_frequency"}, True, None),
    ("Eq. 7", r"\omega_n = \sqrt{\frac{k}{m}}", UNDAMPED, {"quantity": "natural_frequency"},
     True, None),
    ("Eq. 7", "omega_n^2 = k/m", UNDAMPED, {"quantity": "natural_frequency"}, True, None),
    ("Eq. 7", "sqrt(m/k)", UNDAMPED, {"quantity": "natural_frequency"}, False, "factor"),
    ("Eq. 7", "k/m", UNDAMPED, {"quantity": "natural_frequency"}, False, "power"),
    # Eq. 10: undamped free response
    ("Eq. 10", "x0 cos(wn t) + v0/wn sin(wn t)", UNDAMPED, {"quantity": "free_response"},
     True, None),
    ("Eq. 10", r"x(t) = x_0\cos\omega_n t + \frac{v_0}{\omega_n}\sin\omega_n t", UNDAMPED,
     {"quantity": "free_response"}, True, None),
    ("Eq. 10", "sqrt(x_0^2 + (v_0/omega_n)^2) sin(omega_n t + atan2(x_0 omega_n, v_0))",
     UNDAMPED, {"quantity": "free_response"}, True, None),
    ("Eq. 10", "x_0 sin(omega_n t) + v_0/omega_n cos(omega_n t)", UNDAMPED,
     {"quantity": "free_response"}, False, "sin/cos swapped"),
    ("Eq. 10", "x_0 cos(omega_n t) - v_0/omega_n sin(omega_n t)", UNDAMPED,
     {"quantity": "free_response"}, False, "term sign"),
    ("Eq. 10", "x_0 cos(omega_n t)", UNDAMPED, {"quantity": "free_response"}, False,
     "missing term"),
    # Eqs. 19, 24: characteristic roots and equation
    ("Eq. 19", "s = -c/(2m) ± sqrt((c/(2m))^2 - k/m)", DAMPED,
     {"quantity": "characteristic_roots"}, True, None),
    ("Eq. 24", r"s = \left(-\zeta \pm \sqrt{\zeta^2 - 1}\right)\omega_n", DAMPED,
     {"quantity": "characteristic_roots"}, True, None),
    ("Eq. 18", "s^2 + 2 zeta omega_n s + omega_n^2 = 0", DAMPED,
     {"quantity": "characteristic_equation"}, True, None),
    ("Eq. 18", "s^2 + zeta omega_n s + omega_n^2 = 0", DAMPED,
     {"quantity": "characteristic_equation"}, False, "term factor"),
    # Eqs. 22-23: critical damping, damping ratio
    ("Eq. 22", "c_c = 2 m omega_n", DAMPED, {"quantity": "critical_damping"}, True, None),
    ("Eq. 22", r"c_c = 2\sqrt{km}", DAMPED, {"quantity": "critical_damping"}, True, None),
    ("Eq. 22", "sqrt(k m)", DAMPED, {"quantity": "critical_damping"}, False, "constant factor"),
    ("Eq. 23", "zeta = c/(2 m omega_n)", DAMPED, {"quantity": "damping_ratio"}, True, None),
    ("Eq. 23", "c/(2 k m)", DAMPED, {"quantity": "damping_ratio"}, False, "factor"),
    # Eq. 25: damped frequency
    ("Eq. 25", "omega_d = omega_n sqrt(1 - zeta^2)", DAMPED, {"quantity": "damped_frequency"},
     True, None),
    ("Eq. 25", "omega_n sqrt(zeta^2 - 1)", DAMPED, {"quantity": "damped_frequency"}, False,
     "not real"),
    # Eq. 26: underdamped response
    ("Eq. 26", r"e^{-\zeta\omega_n t}\left(x_0\cos\omega_d t + \frac{v_0 + \zeta\omega_n x_0}"
     r"{\omega_d}\sin\omega_d t\right)", DAMPED,
     {"quantity": "free_response", "case": "underdamped"}, True, None),
    ("Eq. 26", "sqrt(x_0^2 + ((v_0 + zeta omega_n x_0)/omega_d)^2) exp(-zeta omega_n t) "
     "sin(omega_d t + atan2(x_0 omega_d, v_0 + zeta omega_n x_0))", DAMPED,
     {"quantity": "free_response", "case": "underdamped"}, True, None),
    ("Eq. 26", "exp(-zeta omega_n t) (x_0 cos(omega_n t) + (v_0 + zeta omega_n x_0)/omega_n "
     "sin(omega_n t))", DAMPED, {"quantity": "free_response", "case": "underdamped"}, False,
     "omega_n for omega_d"),
    ("Eq. 26", "exp(-zeta omega_n t) (x_0 cos(omega_d t) + v_0/omega_d sin(omega_d t))", DAMPED,
     {"quantity": "free_response", "case": "underdamped"}, False, "missing term"),
    ("Eq. 26", "exp(zeta omega_n t) (x_0 cos(omega_d t) + (v_0 + zeta omega_n x_0)/omega_d "
     "sin(omega_d t))", DAMPED, {"quantity": "free_response", "case": "underdamped"}, False,
     "sign"),
    # Eq. 27: overdamped response, exponentials against hyperbolic functions
    ("Eq. 27", "exp(-zeta omega_n t) (x_0 cosh(omega_n sqrt(zeta^2 - 1) t) + (v_0 + zeta "
     "omega_n x_0)/(omega_n sqrt(zeta^2 - 1)) sinh(omega_n sqrt(zeta^2 - 1) t))", DAMPED,
     {"quantity": "free_response", "case": "overdamped"}, True, None),
    ("Eq. 27", "exp(-zeta omega_n t) (x_0 cosh(omega_n sqrt(zeta^2 - 1) t) - (v_0 + zeta "
     "omega_n x_0)/(omega_n sqrt(zeta^2 - 1)) sinh(omega_n sqrt(zeta^2 - 1) t))", DAMPED,
     {"quantity": "free_response", "case": "overdamped"}, False, "initial conditions"),
    # Eq. 28: critically damped response
    ("Eq. 28", "(x_0 + (v_0 + omega_n x_0) t) exp(-omega_n t)", DAMPED,
     {"quantity": "free_response", "case": "critical"}, True, None),
    ("Eq. 28", "(x_0 + v_0 t) exp(-omega_n t)", DAMPED,
     {"quantity": "free_response", "case": "critical"}, False, "missing term"),
    # Eqs. 31-32: steady-state amplitude and phase
    ("Eq. 31", r"X = \frac{F_0}{\sqrt{(k - m\omega^2)^2 + (c\omega)^2}}", FORCED,
     {"quantity": "steady_state_amplitude"}, True, None),
    ("Eq. 33", "(F_0/k)/sqrt((1 - m omega^2/k)^2 + (c omega/k)^2)", FORCED,
     {"quantity": "steady_state_amplitude"}, True, None),
    ("Eq. 31", "F_0/sqrt((k + m omega^2)^2 + (c omega)^2)", FORCED,
     {"quantity": "steady_state_amplitude"}, False, "part"),
    ("Eq. 31", "F_0/((k - m omega^2)^2 + (c omega)^2)", FORCED,
     {"quantity": "steady_state_amplitude"}, False, "number"),
    ("Eq. 32", "phi = atan2(c omega, k - m omega^2)", FORCED, {"quantity": "steady_state_phase"},
     True, None),
    ("Eq. 32", r"\phi = \tan^{-1}\left(\frac{c\omega}{k - m\omega^2}\right)", FORCED,
     {"quantity": "steady_state_phase"}, False, "quadrant"),
    ("Eq. 34", "tan(phi) = c omega/(k - m omega^2)", FORCED, {"quantity": "steady_state_phase"},
     True, None),
    ("Eq. 30", "F_0/sqrt((k - m omega^2)^2 + (c omega)^2) sin(omega t - atan(c omega/(k - m "
     "omega^2)))", FORCED, {"quantity": "steady_state"}, False, "quadrant"),
    # Eqs. 35-36, 40: nondimensional forms
    ("Eq. 35", r"\frac{Xk}{F_0} = \frac{1}{\sqrt{(1 - r^2)^2 + (2\zeta r)^2}}",
     magnification_factor(r, zeta), {}, True, None),
    ("Eq. 35", "1/sqrt((1 - r^2)^2 + (zeta r)^2)", magnification_factor(r, zeta), {}, False,
     "part"),
    ("Eq. 36", r"\operatorname{atan2}(2\zeta r, 1 - r^2)", phase_angle(r, zeta), {}, True, None),
    ("Eq. 36", "atan(2 zeta r/(1 - r^2))", phase_angle(r, zeta), {}, False, "quadrant"),
    ("Eq. 40", r"\frac{MX}{me} = \frac{r^2}{\sqrt{(1 - r^2)^2 + (2\zeta r)^2}}",
     unbalance_ratio(r, zeta), {}, True, None),
    ("Eq. 40", "r/sqrt((1 - r^2)^2 + (2 zeta r)^2)", unbalance_ratio(r, zeta), {}, False,
     "factor"),
    ("Eq. 38", "m e omega^2/sqrt((k - M omega^2)^2 + (c omega)^2)", UNBALANCE,
     {"quantity": "steady_state_amplitude"}, True, None),
    ("Eq. 38", "m e omega^2/sqrt((k - m omega^2)^2 + (c omega)^2)", UNBALANCE,
     {"quantity": "steady_state_amplitude"}, False, "part"),
]


@pytest.mark.parametrize("equation, candidate, reference, options, equivalent, diagnosis",
                         ANSWERS, ids=[f"{row[0]}: {row[1][:40]}" for row in ANSWERS])
def test_student_answers(equation, candidate, reference, options, equivalent, diagnosis):
    """A table of realistic answers across the seed's results (Eqs. 7-41)."""
    verdict = check(candidate, reference, **options)
    assert verdict.equivalent is equivalent, verdict.explanation
    assert verdict.diagnosis == diagnosis, verdict.explanation
    assert bool(verdict) is equivalent
    if not equivalent:
        assert verdict.counterexample is not None or verdict.method == "exact"


SYMPY_FORMS = [
    ("Eq. 10", x0 * sp.cos(sp.sqrt(k / m) * t) + v0 * sp.sqrt(m / k) * sp.sin(sp.sqrt(k / m) * t),
     "free_response", True),
    ("Eq. 22", 2 * sp.sqrt(k) * sp.sqrt(m), "critical_damping", True),
    ("Eq. 23", sp.Symbol("c") / (2 * sp.sqrt(sp.Symbol("k") * sp.Symbol("m"))), "damping_ratio",
     True),
    ("Eq. 25", sp.sqrt(k / m - c**2 / (4 * m**2)), "damped_frequency", True),
    ("Eq. 25", sp.sqrt(k / m + c**2 / (4 * m**2)), "damped_frequency", False),
]


@pytest.mark.parametrize("equation, candidate, quantity, equivalent", SYMPY_FORMS,
                         ids=[row[0] for row in SYMPY_FORMS])
def test_sympy_candidates(equation, candidate, quantity, equivalent):
    """SymPy objects as candidates, with symbols of any assumptions (Eqs. 10, 22-25)."""
    model = UNDAMPED if quantity == "free_response" else DAMPED
    assert check(candidate, model, quantity=quantity).equivalent is equivalent


# ----------------------------------------------------------- false negatives and positives

def test_names_take_the_references_assumptions():
    """A plain Symbol('m') in the candidate is the reference's positive m: sqrt(m**2) is m."""
    plain = sp.Symbol("m")
    assert sp.simplify(sp.sqrt(plain**2) - m) != 0          # what a bare CAS says
    verdict = check(sp.sqrt(plain**2), m)
    assert verdict.equivalent and verdict.method == "exact"


@pytest.mark.parametrize("reference, equivalent, phrase", [
    (sp.sqrt(sp.Symbol("x", positive=True) ** 2), True, "simplifies"),
    (sp.sqrt(sp.Symbol("x", real=True) ** 2), False, "agrees with the reference for x > 0 but "
     "not for x < 0"),
    ("sqrt(x^2)", True, "simplifies"),                       # a plain name is positive
])
def test_x_against_sqrt_x_squared(reference, equivalent, phrase):
    verdict = check("x", reference)
    assert verdict.equivalent is equivalent
    assert phrase in verdict.explanation


def test_assumptions_option_declares_a_name_real():
    verdict = check("x", "sqrt(x^2)", assumptions={"x": "real"})
    assert not verdict.equivalent
    assert verdict.diagnosis == "region"


@pytest.mark.parametrize("candidate, reference, options", [
    ("atan(2 zeta r/(1 - r^2))", phase_angle(r, zeta), {"domain": {"r": (0, 1)}}),
    ("atan(c omega/k)", "atan2(c omega, k)", {}),
    ("atan(x_0 omega_n/v_0)", "atan2(x_0 omega_n, v_0)", {"assumptions": {"v_0": "positive"}}),
])
def test_atan_against_atan2_in_the_right_quadrant(candidate, reference, options):
    """The principal value is right where the denominator is positive (below resonance)."""
    assert check(candidate, reference, **options).equivalent


def test_equal_below_resonance_only_is_caught():
    """Sampling r on both sides of 1 catches answers equal for r < 1 only."""
    verdict = check("1/(1 - r^2)", "1/sqrt((1 - r^2)^2)")
    assert not verdict.equivalent
    assert "below resonance (r < 1) but not above it (r > 1)" in verdict.explanation
    assert dict(verdict.counterexample.point)["r"] > 1


def test_damping_case_range_of_zeta():
    """With a damping case, ζ is sampled within its range only (Eqs. 25-28)."""
    assert check("Abs(1 - zeta)", "1 - zeta", case="underdamped").equivalent
    everywhere = check("Abs(1 - zeta)", "1 - zeta")
    assert not everywhere.equivalent
    assert "for ζ < 1 but not for ζ > 1" in everywhere.explanation
    assert check("Abs(1 - zeta)", "zeta - 1", case=DampingCase.OVERDAMPED).equivalent


def test_underdamped_form_continues_into_the_overdamped_case():
    """x0 cos ωd t + ... with ωd imaginary is the overdamped response: no case is needed."""
    verdict = check("exp(-zeta omega_n t) (x_0 cos(omega_d t) + (v_0 + zeta omega_n x_0)"
                    "/omega_d sin(omega_d t))", DAMPED, quantity="free_response")
    assert verdict.equivalent


def test_piecewise_reference_names_the_branch():
    verdict = check("x", sp.Piecewise((sp.Symbol("x"), r < 1), (2 * sp.Symbol("x"), True)))
    assert verdict.diagnosis == "case"
    assert "Your answer is the reference where r < 1" in verdict.explanation


# --------------------------------------------------------------------------- diagnoses

DIAGNOSES = [
    ("sign", "-x_0 cos(omega_n t) - v_0/omega_n sin(omega_n t)",
     "it is the negative of the reference"),
    ("term sign", "x_0 cos(omega_n t) - v_0/omega_n sin(omega_n t)",
     "The term v0 sin(ωn t)/ωn has the wrong sign"),
    ("missing term", "x_0 cos(omega_n t)", "You are missing the term v0 sin(ωn t)/ωn"),
    ("extra term", "x_0 cos(omega_n t) + v_0/omega_n sin(omega_n t) + x_0",
     "Your answer has an extra term, x0"),
    ("constant factor", "2 x_0 cos(omega_n t) + 2 v_0/omega_n sin(omega_n t)",
     "Your answer is 2 times the reference"),
    ("sin/cos swapped", "x_0 sin(omega_n t) + v_0/omega_n cos(omega_n t)",
     "sin and cos are swapped"),
    ("initial conditions", "x_0 cos(omega_n t) + v_0 sin(omega_n t)",
     "satisfies the equation of motion but not the initial condition x'(0) = v0"),
]


@pytest.mark.parametrize("diagnosis, candidate, phrase", DIAGNOSES,
                         ids=[row[0] for row in DIAGNOSES])
def test_diagnoses_of_the_undamped_response(diagnosis, candidate, phrase):
    """Each kind of mistake in Eq. 10, named in the explanation."""
    verdict = check(candidate, UNDAMPED, quantity="free_response")
    assert not verdict.equivalent
    assert phrase in verdict.explanation
    if diagnosis != "initial conditions":
        assert verdict.diagnosis == diagnosis


def test_diagnosis_omega_n_where_omega_d_belongs():
    verdict = check("exp(-zeta omega_n t) (x_0 cos(omega_n t) + (v_0 + zeta omega_n x_0)"
                    "/omega_n sin(omega_n t))", DAMPED, quantity="free_response",
                    case="underdamped")
    assert "You used ωn where the damped frequency belongs" in verdict.explanation
    assert "does not satisfy the equation of motion" in verdict.explanation


def test_diagnosis_quadrant():
    verdict = check("phi = atan(c omega/(k - m omega^2))", FORCED, quantity="steady_state_phase")
    assert verdict.diagnosis == "quadrant"
    assert "wrong quadrant" in verdict.explanation
    assert "atan2(c ω, k - m ω^2)" in verdict.explanation


def test_diagnosis_satisfies_the_ode_but_not_x0():
    """A general solution with unfitted constants satisfies the ODE but not x(0) = x0 (Eq. 28)."""
    verdict = check("(A + B t) exp(-omega_n t)", DAMPED, quantity="free_response",
                    case="critically damped")
    assert not verdict.equivalent
    assert ("Your answer satisfies the equation of motion but not the initial condition "
            "x(0) = x0: it gives x(0) = A") in verdict.explanation


def test_diagnosis_residual_of_the_equation_of_motion():
    verdict = check("x_0 cos(2 omega_n t)", UNDAMPED, quantity="free_response")
    assert "does not satisfy the equation of motion" in verdict.explanation
    assert "substituting it leaves" in verdict.explanation


def test_diagnosis_with_an_explicit_ode():
    """``ode=`` gives the equation of motion for a reference that is an equation."""
    reference = sp.Eq(symvib.coordinate("x"), x0 * sp.cos(2 * t))
    ode = "x'' + 4 x = 0"
    right = check("x_0 cos(2 t) + x_0", reference, ode=ode)
    assert "does not satisfy the equation of motion" in right.explanation
    shifted = check("x_0 cos(2 t + 1)", reference, ode=ode)
    assert "satisfies the equation of motion but not the initial condition x(0) = x0" in \
        shifted.explanation


def test_diagnosis_decay_rate_and_frequency():
    decay = check("x_0 exp(-2 t)", "x_0 exp(-3 t)")
    assert decay.diagnosis == "decay rate" and "exp(-2 t)" in decay.explanation
    frequency = check("sin(2 t) + t", "sin(3 t) + t")
    assert frequency.diagnosis == "frequency"
    assert "your sin/cos run at 2, the reference's at 3" in frequency.explanation


def test_diagnosis_offset_power_and_not_real():
    offset = check("sin(m)^2", "-cos(m)^2")
    assert offset.diagnosis == "offset"
    assert "differs from the reference by the constant 1" in offset.explanation
    assert "is a square root missing?" in check("k/m", "sqrt(k/m)").explanation
    not_real = check("log(m - 100)", "m")
    assert not_real.diagnosis == "not real" and "check the sign under a square root" in \
        not_real.explanation


def test_no_diagnosis_still_gives_a_point():
    verdict = check("sin(m) + m^3", "cos(m^2)")
    assert not verdict.equivalent
    assert "your answer is" in verdict.explanation and "the reference" in verdict.explanation
    point = verdict.counterexample
    value = sp.N((sp.sin(m) + m**3).subs(m, point.values["m"]), 20)
    assert abs(value - point.candidate) < 1e-12


# --------------------------------------------------------------------------- tolerance policy

@pytest.mark.parametrize("candidate, reference, equivalent", [
    ("0.0667", sp.Rational(1, 15), True),                    # rounds to 1/15
    ("0.0668", sp.Rational(1, 15), False),                   # off by more than half a unit
    ("3.14 r", sp.pi * r, True),
    ("3.15 r", sp.pi * r, False),
    ("0.5 sin(2 t)", sp.Rational(6, 10) * sp.sin(2 * t), False),
    ("2.0 x", "2 x", True),
    ("x^0.5", "sqrt(x)", True),                              # an exponent is exact
    (0.1 + 0.2, sp.Rational(3, 10), True),                   # a float's own arithmetic
    ("X = 0.0667 F_0/k", "X = F_0/(15 k)", True),
])
def test_typed_decimals_count_within_their_rounding(candidate, reference, equivalent):
    verdict = check(candidate, reference)
    assert verdict.equivalent is equivalent, verdict.explanation


def test_rounding_is_stated():
    close = check("0.0667", sp.Rational(1, 15))
    assert close.method == "numeric sampling (within rounding)"
    far = check("0.0668", sp.Rational(1, 15))
    assert "more than the rounding of the decimals you typed allows" in far.explanation


def test_explicit_relative_tolerance():
    assert check("0.0668", sp.Rational(1, 15), tolerance=0.01).equivalent
    assert not check("0.07", sp.Rational(1, 15), tolerance=0.01).equivalent
    assert "relative tolerance of 0.01" in check("0.0668", sp.Rational(1, 15),
                                                 tolerance=0.01).method


# --------------------------------------------------------------------------- relations

@pytest.mark.parametrize("candidate, reference, equivalent, method", [
    ("m x'' + c x' + k x = 0", "x'' + (c/m) x' + (k/m) x = 0", True, "relation"),
    ("k x = -c x' - m x''", "m x'' + c x' + k x = 0", True, "relation"),
    ("m x'' + c x' + k x = 0", "x'' + 2 zeta omega_n x' + omega_n^2 x = 0", True, "relation"),
    ("m x'' + c x' - k x = 0", "m x'' + c x' + k x = 0", False, "relation"),
    ("omega_n^2 = k/m", "omega_n = sqrt(k/m)", True, "relation (solved for ωn)"),
    ("omega_n^2 = k/m", "omega_n = k/m", False, "relation (solved for ωn)"),
    ("c < 2 sqrt(k m)", "zeta < 1", True, "relation"),
    ("c < 2 sqrt(k m)", "c <= 2 sqrt(k m)", False, "relation"),
])
def test_relations_up_to_a_factor_and_sides(candidate, reference, equivalent, method):
    verdict = check(candidate, reference)
    assert verdict.equivalent is equivalent, verdict.explanation
    assert verdict.method == method


def test_relation_diagnosis_names_the_term():
    verdict = check("m x'' + c x' - k x = 0", "m x'' + c x' + k x = 0")
    assert "the term k x/m has the wrong sign" in verdict.explanation


def test_tuples_in_any_order():
    roots = reference_quantity(DAMPED, "characteristic_roots")
    swapped = check([roots[1], roots[0]], roots)
    assert swapped.equivalent and "in another order" in swapped.explanation
    assert not check([roots[0], roots[0]], roots).equivalent
    assert check([roots[0]], roots).diagnosis == "structure"


# --------------------------------------------------------------------------- Python functions

def free_undamped(t, x_0, v_0, m, k):
    wn = math.sqrt(k / m)
    return x_0 * math.cos(wn * t) + v_0 / wn * math.sin(wn * t)


def free_numpy(t, x0, v0, omega_n):
    return x0 * np.cos(omega_n * t) + v0 * np.sin(omega_n * t)


def branching(m, k):
    if k > m:
        return k
    return m


def star_args(*args):
    return args[0]


def unknown_numpy(m):
    return np.linspace(0, m, 3)


def amplitude(F_0, k, m, c, omega):
    return F_0 / math.hypot(k - m * omega**2, c * omega)


def test_function_with_math_is_called_with_the_references_symbols():
    verdict = check(free_undamped, UNDAMPED, quantity="free_response")
    assert verdict.equivalent
    assert r"\cos" in verdict.candidate_latex and "free" in verdict.candidate_latex


def test_function_with_numpy_and_loose_names():
    verdict = check(free_numpy, UNDAMPED, quantity="free_response")
    assert not verdict.equivalent
    assert "v0 sin(ωn t) should be v0 sin(ωn t)/ωn" in verdict.explanation


@pytest.mark.parametrize("function, equivalent", [
    (amplitude, True),
    (lambda m, k: (k / m) ** 0.5, True),
    (lambda m, k: 0.5 * (k / m) ** 0.5, False),
])
def test_function_candidates(function, equivalent):
    quantity = "steady_state_amplitude" if function is amplitude else "natural_frequency"
    model = FORCED if function is amplitude else UNDAMPED
    assert check(function, model, quantity=quantity).equivalent is equivalent


def test_function_closure_over_math():
    sin = math.sin

    def response(t, omega_n):
        return sin(omega_n * t)

    assert check(response, "sin(omega_n t)").equivalent


@pytest.mark.parametrize("function, message", [
    (branching, "branches on its arguments"),
    (star_args, r"takes \*args or \*\*kwargs"),
    (unknown_numpy, "uses numpy.linspace, which has no SymPy counterpart"),
    (lambda m: m.undefined_attribute, "calling <lambda> with the symbols m failed"),
    (lambda m: m + "text", "calling <lambda> with the symbols m failed"),
    (len, "a candidate function must be a Python function"),
])
def test_function_errors(function, message):
    with pytest.raises(SymvibTypeError, match=message):
        check(function, "m")


# --------------------------------------------------------------------------- check_steps

def test_check_steps_finds_the_first_wrong_step():
    result = check_steps([
        "X = F_0/sqrt((k - m omega^2)^2 + (c omega)^2)",
        "X = (F_0/k)/sqrt((1 - m omega^2/k)^2 + (c omega/k)^2)",
        "X = (F_0/k)/sqrt((1 - m omega^2/k)^2 + (c omega)^2)",
        "X = (F_0/k)/sqrt((1 - r^2)^2 + (2 zeta r)^2)",
    ])
    assert isinstance(result, StepsVerdict)
    assert not result.follows and not result
    assert result.index == 2
    assert result.previous == result.steps[1] and result.step == result.steps[2]
    assert not result.verdict.equivalent and len(result.verdicts) == 2
    assert result.explanation.startswith("Step 3 does not follow from step 2")
    assert "does NOT follow" in result.to_text()


def test_check_steps_all_good_in_textbook_symbols():
    """Eq. 31 to Eq. 35 through Eq. 33: every step follows."""
    result = check_steps([
        r"X = \frac{F_0}{\sqrt{(k - m\omega^2)^2 + (c\omega)^2}}",
        "X = (F_0/k)/sqrt((1 - m omega^2/k)^2 + (c omega/k)^2)",
        sp.Eq(sp.Symbol("X"), sp.Symbol("F_0") / sp.Symbol("k") * magnification_factor(r, zeta)),
    ])
    assert result.follows and result.index is None and result.verdict is None
    assert result.explanation == "Each of the 3 steps follows from the one before."
    assert result.to_dict()["follows"] is True


def test_check_steps_relations():
    result = check_steps(["m x'' + c x' + k x = 0", "x'' + (c/m) x' + (k/m) x = 0",
                          "x'' + 2 zeta omega_n x' - omega_n^2 x = 0"])
    assert result.index == 2
    assert "the term k x/m has the wrong sign" in result.explanation


@pytest.mark.parametrize("steps, options, message", [
    (["x"], {}, "at least two steps"),
    ("x = 1", {}, "steps must be a list"),
    (["x", "x"], {"quantity": "free_response"}, "check_steps takes the options"),
])
def test_check_steps_errors(steps, options, message):
    with pytest.raises(SymvibTypeError, match=message):
        check_steps(steps, **options)


def test_check_steps_timeout_names_the_step():
    x = sp.Symbol("x", positive=True)
    huge = sp.Add(sp.Pow(sp.Integer(7), sp.Integer(10**9), evaluate=False), x, evaluate=False)
    with pytest.raises(CheckTimeout, match="step 2: the check took longer"):
        check_steps([x, huge], timeout=0.5)


def test_check_steps_parse_error():
    with pytest.raises(ParseError, match="not allowed"):
        check_steps(["x", "__import__('os')"])


# --------------------------------------------------------------------------- limits and safety

def test_hanging_simplification_is_stopped_within_the_limit():
    """7**(10**9) computed inside SymPy ignores signals; killing the worker stops it."""
    x = sp.Symbol("x", positive=True)
    huge = sp.Add(sp.Pow(sp.Integer(7), sp.Integer(10**9), evaluate=False), x, evaluate=False)
    check("x", "x")
    start = time.perf_counter()
    with pytest.raises(CheckTimeout, match="time limit of 0.5 s"):
        check(huge, x, timeout=0.5)
    assert time.perf_counter() - start < 0.5 + 1.0


def test_slow_evaluation_gives_a_verdict_within_the_limit():
    check("x", "x")                                          # the worker is running
    start = time.perf_counter()
    # each evaluation has its own CPU budget, so the tower is called "too large" long before
    # the limit (a wall-time limit generous enough for a loaded test machine)
    verdict = check("exp(exp(exp(exp(exp(exp(x))))))", "x", timeout=10)
    assert time.perf_counter() - start < 10 + 0.5
    assert not verdict.equivalent and verdict.diagnosis == "undefined"
    assert "too large to evaluate" in verdict.explanation


PAYLOADS = [
    "__import__('os').system('touch pwned')",
    "9^9^9^9",
    "(a + b + c + d)^1000",
    "x" * 5000,
    r"\input{/etc/passwd}",
    "sin(10^300 x)",
    "open('pwned', 'w')",
    "x.__class__",
    "lambda: 0",
]


@pytest.mark.parametrize("text", PAYLOADS, ids=range(len(PAYLOADS)))
def test_payloads_are_refused_quickly_and_create_no_file(text, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    start = time.perf_counter()
    with pytest.raises(ParseError):
        check(text, "x")
    assert time.perf_counter() - start < 1
    assert list(tmp_path.iterdir()) == []


def test_default_timeout_and_overhead():
    """A trivial check costs milliseconds once the worker runs."""
    check("x", "x")
    start = time.perf_counter()
    for _ in range(20):
        check("sqrt(k/m)", "sqrt(k)/sqrt(m)")
    assert (time.perf_counter() - start) / 20 < 0.1


# --------------------------------------------------------------------------- the verdict

def test_verdict_is_frozen_and_renders():
    verdict = check("x_0 cos(omega_n t)", UNDAMPED, quantity="free_response")
    with pytest.raises(AttributeError):
        verdict.equivalent = True
    assert verdict.headline() == "not equivalent (numeric sampling)"
    latex = verdict._repr_latex_()
    assert latex.startswith("$\\displaystyle") and "\\not\\equiv" in latex
    markdown = verdict._repr_markdown_()
    assert markdown.startswith("**Not equivalent** (numeric sampling).")
    assert "Counterexample: at" in markdown
    data = verdict.to_dict()
    json.dumps(data)
    assert data["diagnosis"] == "missing term" and data["equivalent"] is False
    assert str(verdict) == verdict.to_text()


def test_counterexample_has_both_values():
    verdict = check("x_0 cos(omega_n t)", UNDAMPED, quantity="free_response")
    point = verdict.counterexample
    assert isinstance(point, Counterexample)
    values = point.values
    assert set(values) == {"k", "m", "t", "x_0", "v_0"}
    reference = reference_quantity(UNDAMPED, "free_response").rhs
    at = {sym: values[sym.name] for sym in reference.free_symbols}
    assert abs(sp.N(reference.subs(at), 30) - point.reference) < 1e-25
    assert "yours" in str(point) and "reference" in str(point)
    assert point.to_dict()["point"]["m"] == str(sp.N(values["m"], 15)).rstrip("0").rstrip(".")


def test_equivalent_verdict_renders():
    verdict = check("sqrt(k/m)", UNDAMPED, quantity="natural_frequency")
    assert "\\equiv" in verdict._repr_latex_() and verdict.counterexample is None
    assert verdict._repr_markdown_().startswith("**Equivalent** (exact).")


def test_steps_verdict_renders():
    result = check_steps(["x = 2 a", "x = a + a", "x = 3 a"])
    assert "← does not follow" in result._repr_markdown_()
    assert result.to_dict()["index"] == 2


# --------------------------------------------------------------------------- references

@pytest.mark.parametrize("quantity", list(QUANTITIES))
def test_every_quantity_checks_against_itself(quantity):
    """Each quantity of the forced model (Eqs. 7-36) is its own reference, in any form."""
    value = reference_quantity(FORCED, quantity, case="underdamped")
    assert isinstance(value, sp.Basic)
    verdict = check(value, FORCED, quantity=quantity, case="underdamped")
    assert verdict.equivalent, verdict.explanation


def test_reference_quantities_match_the_model():
    model = DAMPED.sdof()
    assert reference_quantity(DAMPED, "natural_frequency") == model.natural_frequency
    assert reference_quantity(models.get_model("damped"), "critical_damping") == \
        model.critical_damping
    assert reference_quantity(model, "free_response", x0=1, v0=0, case="critical") == \
        model.free_response(1, 0, case="critical")


@pytest.mark.parametrize("call, message", [
    (lambda: reference_quantity(DAMPED, "amplitude"), "quantity must be one of"),
    (lambda: reference_quantity("damped", "natural_frequency"), "the model must be an SDOF"),
    (lambda: check("x", DAMPED), "needs quantity="),
    (lambda: check("x", "x", quantity="natural_frequency"), "go with a model"),
    (lambda: check("x", FORCED.sdof().steady_state()), "take .amplitude, .phase"),
    (lambda: check("x", object()), "reference must be a number or a SymPy expression"),
])
def test_reference_errors(call, message):
    with pytest.raises(SymvibTypeError, match=message):
        call()


# --------------------------------------------------------------------------- options

@pytest.mark.parametrize("options, message", [
    ({"timeout": 0}, "timeout must be a positive number"),
    ({"timeout": "5"}, "timeout must be a positive number"),
    ({"tolerance": 2}, "tolerance must be a relative tolerance"),
    ({"assumptions": ["x"]}, "assumptions must map names"),
    ({"assumptions": {"2x": "real"}}, "is not a symbol or a name"),
    ({"assumptions": {"x": "bogus"}}, "unknown assumption 'bogus'"),
    ({"assumptions": {"x": 3}}, "must be a word like 'real'"),
    ({"assumptions": {"x": {"positive": True, "negative": True}}}, r"assumptions\['x'\]"),
    ({"domain": [("x", 0, 1)]}, "domain must map names to intervals"),
    ({"domain": {"2x": (0, 1)}}, "is not a symbol or a name"),
    ({"domain": {"x": (0,)}}, "must be an interval"),
    ({"domain": {"x": (1, 0)}}, "low < high"),
    ({"definitions": ["x"]}, "definitions must map symbols"),
    ({"definitions": {3: "x"}}, "is not a symbol or a name"),
    ({"ode": "x + 1"}, "ode must be an equation"),
    ({"case": "sideways"}, "case must be a DampingCase"),
])
def test_option_errors(options, message):
    with pytest.raises(SymvibTypeError, match=message):
        check("x", "x", **options)


def test_definitions_and_domain_options():
    verdict = check("w_d", "omega_n sqrt(1 - zeta^2)", definitions={"w_d": "omega_n sqrt(1 - "
                                                                    "zeta^2)"})
    assert verdict.equivalent and "with w_d = ωn √(1 - ζ^2)" in verdict.explanation
    assert not check("w_d", "omega_n sqrt(1 - zeta^2)").equivalent
    assert check("Abs(zeta - 1)", "zeta - 1", domain={"zeta": (1, 2)}).equivalent
    assert not check("Abs(zeta - 1)", "zeta - 1").equivalent


@pytest.mark.parametrize("candidate, message", [
    (object(), "candidate must be a number or a SymPy expression"),
    (b"x", "candidate must be a number or a SymPy expression"),
])
def test_candidate_errors(candidate, message):
    with pytest.raises(SymvibTypeError, match=message):
        check(candidate, "x")


# --------------------------------------------------------------------------- the command

def test_command_against_a_reference_text_and_json():
    text, status = run_check_command("atan(c*omega/(k - m*omega^2))",
                                     "atan2(c*omega, k - m*omega^2)")
    assert status == 1
    assert text.splitlines()[0] == "not equivalent (numeric sampling)"
    assert "counterexample: at" in text
    output, status = run_check_command("2*sqrt(k*m)", "2*m*sqrt(k/m)", fmt="json")
    data = json.loads(output)
    assert status == 0 and data["equivalent"] is True and data["method"] == "exact"


def test_command_with_a_standard_model_and_a_model_file():
    text, status = run_check_command("sqrt(k/m)", None, model_path="damped",
                                     quantity="natural_frequency")
    assert (status, text.splitlines()[0]) == (0, "equivalent (exact)")
    text, status = run_check_command("x0 cos(wn t) + v0/wn sin(wn t)", None,
                                     model_path=str(example_path("undamped")),
                                     quantity="free_response")
    assert status == 0, text
    text, status = run_check_command("x_0 cos(omega_n t)", None, model_path="undamped",
                                     quantity="free_response", x0="1", v0="0")
    assert status == 1 and "x0" in text


def test_command_with_a_steps_file(tmp_path):
    path = tmp_path / "steps.txt"
    path.write_text("# Eq. 7\nomega_n^2 = k/m\n\nomega_n = sqrt(k/m)\n% done\n"
                    "omega_n = k/m\n", encoding="utf-8")
    text, status = run_check_command(None, None, steps_path=path)
    assert status == 1
    assert "Step 3 does not follow from step 2" in text
    output, status = run_check_command(None, None, steps_path=path, fmt="json")
    assert json.loads(output)["index"] == 2


@pytest.mark.parametrize("args, options, error, message", [
    (("x", "x"), {"fmt": "latex"}, SymvibTypeError, "format must be 'text' or 'json'"),
    (("x", None), {"steps_path": "s.txt"}, SymvibTypeError, "either a candidate or a steps"),
    ((None, "x"), {"steps_path": "s.txt"}, SymvibTypeError, "checked on its own"),
    ((None, "x"), {}, SymvibTypeError, "give the candidate answer"),
    (("x", "x"), {"model_path": "damped", "quantity": "period"}, SymvibTypeError,
     "either a reference or --model"),
    (("x", None), {"model_path": "damped"}, SymvibTypeError, "--model needs --quantity"),
    (("x", None), {}, SymvibTypeError, "give a reference, or --model"),
    (("x", "x"), {"quantity": "period"}, SymvibTypeError, "go with --model"),
    ((None, None), {"steps_path": "/no/such/steps.txt"}, SymvibTypeError,
     "cannot read the steps file"),
    (("x", None), {"model_path": "sprung", "quantity": "period"}, SymvibError,
     "no model file or shipped example named 'sprung'"),
    (("x", None), {"model_path": "/no/such.toml", "quantity": "period"}, SymvibError,
     "cannot read the model file"),
    (("x +", "x"), {}, ParseError, "cannot read"),
])
def test_command_errors(args, options, error, message):
    with pytest.raises(error, match=message):
        run_check_command(*args, **options)


def test_command_refuses_a_huge_steps_file(tmp_path):
    path = tmp_path / "big.txt"
    path.write_text("x\n" * 140_000, encoding="utf-8")
    with pytest.raises(SymvibTypeError, match="larger than 256 KiB"):
        run_check_command(None, None, steps_path=path)


def test_the_default_time_limit_comes_from_the_environment(monkeypatch):
    """SYMVIB_CHECK_TIMEOUT sets the default limit (a busy course server); 5 s without it."""
    from symvib.checking.checker import default_timeout

    monkeypatch.delenv("SYMVIB_CHECK_TIMEOUT", raising=False)
    assert default_timeout() == 5.0
    monkeypatch.setenv("SYMVIB_CHECK_TIMEOUT", "12.5")
    assert default_timeout() == 12.5
    monkeypatch.setenv("SYMVIB_CHECK_TIMEOUT", "soon")
    with pytest.raises(SymvibTypeError, match="SYMVIB_CHECK_TIMEOUT must be a positive number"):
        check("x", "x")


class _Recorder:
    """A stand-in for the worker pool: records the limit and the job's CPU, runs it here."""

    def __init__(self) -> None:
        self.seen = []

    def run(self, function, job, timeout):
        self.seen.append((timeout, job.timeout))
        return function(job)


def test_the_environments_limit_is_more_wall_time_not_more_work(monkeypatch):
    """With SYMVIB_CHECK_TIMEOUT the check may take longer, its stages get the default's CPU
    (the verdict of an idle machine, later); an explicit timeout= is both."""
    pool = _Recorder()
    monkeypatch.setenv("SYMVIB_CHECK_TIMEOUT", "20")
    assert check("sqrt(k/m)", "sqrt(k)/sqrt(m)", pool=pool).method == "exact"
    check("sqrt(k/m)", "sqrt(k)/sqrt(m)", pool=pool, timeout=12)
    monkeypatch.setenv("SYMVIB_CHECK_TIMEOUT", "2")
    check("sqrt(k/m)", "sqrt(k)/sqrt(m)", pool=pool)
    assert pool.seen == [(20.0, 5.0), (12.0, 12.0), (2.0, 2.0)]
