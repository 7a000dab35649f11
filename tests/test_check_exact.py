"""symvib.check: exactness before tolerance (issue 19, item 3).

A difference that is an exact nonzero number is never rounded away; answers
with large or small numbers are evaluated to as many digits as those numbers
need; the rounding allowance is only for the decimals the student typed.
"""

import mpmath
import pytest
import sympy as sp

from symvib import check, parse, t
from symvib.checking.candidate import place_decimals
from symvib.checking.domain import exact_at, working_digits

x, y = sp.symbols("x y", positive=True)
BIG = 10**40


def _point_and_sides(verdict, candidate, reference):
    """The counterexample point and both sides parsed in the same positive symbols."""
    a, b = (parse(text, symbols=[x, y, t]) for text in (candidate, reference))
    symbols = {s.name: s for s in (a.free_symbols | b.free_symbols)}
    point = {symbols[name]: value for name, value in verdict.counterexample.values.items()}
    return point, a, b

# --------------------------------------------------------------------------- rejected

# (candidate, reference, exact difference candidate - reference or None)
DISTINCT = [
    ("699206955303666043012756095258951706768351", "699206955303666043012756095258951706768352",
     -1),
    ("x + 10^40", "x + 10^40 + 1", -1),
    ("(x - 10^15)^2", "(x - 10^15)^2 + 1", -1),
    ("x + 10^100", "x + 10^100 + 1", -1),
    ("10^100 + x", "10^100 + x + 10^-100", -sp.Rational(1, 10**100)),
    ("exp(x) + 10^40", "exp(x) + 10^40 + 1", -1),
    ("sin(x) + 10^-40", "sin(x)", sp.Rational(1, BIG)),
    ("(10^40 + 1)/10^40", "1", sp.Rational(1, BIG)),
    ("123456789012345678901234567890/987654321098765432109876543211",
     "123456789012345678901234567890/987654321098765432109876543210",
     sp.Rational(123456789012345678901234567890, 987654321098765432109876543211)
     - sp.Rational(123456789012345678901234567890, 987654321098765432109876543210)),
    ("sqrt(10^30 + 1)", "10^15", sp.sqrt(10**30 + 1) - 10**15),
    ("x^100", "x^100 + 1", -1),
    ("y = x + 10^40", "y = x + 10^40 + 1", -1),
    ("(10^40, 1)", "(10^40 + 1, 1)", -1),
]


@pytest.mark.parametrize("candidate, reference, difference", DISTINCT)
def test_exact_nonzero_difference_is_never_equivalent(candidate, reference, difference):
    verdict = check(candidate, reference)
    assert verdict.equivalent is False, verdict.explanation
    assert verdict.method == "exact"
    assert verdict.diagnosis == "offset"
    assert f"differs from the reference by the constant {sp.sstr(difference)}".replace(
        "**", "^").replace("*", " ").replace("sqrt", "√") in verdict.explanation


@pytest.mark.parametrize("candidate, reference", [
    ("(1 + 10^-30) x^2 y + x y^2", "x^2 y + x y^2"),     # Issue 19: 10^-30, typed exactly
    ("x y + x^2/10^30", "x y"),
    ("x/(x + 10^40)", "x/(x + 10^40 + 1)"),
    ("x^100 + x", "x^100"),
])
def test_rational_functions_differ_exactly_at_a_rational_point(candidate, reference):
    verdict = check(candidate, reference)
    assert verdict.equivalent is False, verdict.explanation
    point, a, b = _point_and_sides(verdict, candidate, reference)
    exact_a, exact_b = exact_at(a, point), exact_at(b, point)
    assert exact_a is not None and exact_b is not None and exact_a != exact_b
    # the counterexample's values tell the two apart
    assert verdict.counterexample.candidate != verdict.counterexample.reference


@pytest.mark.parametrize("candidate, reference", [
    ("exp(x) (x + 10^40)", "exp(x) (x + 10^40 + 1)"),     # differ by exp(x): relative 10^-40
    ("sin(x + 10^-40)", "sin(x)"),
    ("sqrt(x^2 + 10^30 + 1)", "sqrt(x^2 + 10^30)"),       # relative 5 10^-31
    ("cos(x/10^30)", "1"),                                # second order: 10^-60 x^2/2
    ("sin(x/10^30)", "x/10^30"),                          # relative 10^-60 x^2/6
    ("exp(-10^-20 t) cos(t)", "cos(t)"),
])
def test_transcendental_differences_beyond_40_digits(candidate, reference):
    verdict = check(candidate, reference)
    assert verdict.equivalent is False, verdict.explanation
    assert verdict.method == "numeric sampling"
    point, a, b = _point_and_sides(verdict, candidate, reference)
    with mpmath.workdps(150):
        difference = sp.N((a - b).xreplace(point), 30)
    assert difference != 0
    # the reported values differ by that difference, to 20 digits of it
    reported = sp.N(verdict.counterexample.candidate - verdict.counterexample.reference, 60)
    assert abs(reported - difference) <= abs(difference) * sp.Rational(1, 10**20)


# --------------------------------------------------------------------------- accepted

@pytest.mark.parametrize("candidate, reference, options, method", [
    ("(x - 10^15)^2", "x^2 - 2*10^15*x + 10^30", {}, "exact"),
    ("sqrt(10^30)", "10^15", {}, "exact"),
    ("exp(x) (x + 10^40)", "exp(x) x + 10^40 exp(x)", {}, "exact"),
    ("sqrt(3 + 2 sqrt(2))", "1 + sqrt(2)", {}, "exact"),
    ("sin(x + 10^40)^2 + cos(x + 10^40)^2", "1", {}, "exact"),
    ("atan(1/x)", "pi/2 - atan(x)", {}, "numeric sampling"),
    ("x + 10^40 + 0.5", "x + 10^40 + 1/2", {}, "exact"),
    ("y = x + 10^40", "y - 10^40 = x", {}, "relation"),
    ("0.0667", sp.Rational(1, 15), {}, "numeric sampling (within rounding)"),
    ("70.04", "sqrt(9.81/0.002)", {}, "numeric sampling (within rounding)"),
    ("sqrt(9.81/0.002)", "70.04", {}, "numeric sampling (within rounding)"),
    ("1/15 + 1/100000", sp.Rational(1, 15), {"tolerance": 0.01},
     "numeric sampling (within a relative tolerance of 0.01)"),
])
def test_right_answers_with_large_numbers_or_decimals_stay_accepted(candidate, reference,
                                                                     options, method):
    verdict = check(candidate, reference, **options)
    assert verdict.equivalent is True, verdict.explanation
    assert verdict.method == method


def test_a_typed_decimal_is_still_within_its_rounding():
    """0.0667 stands for [0.06665, 0.06675]: 1/15 inside, 0.0668 not (beside 10^40 too)."""
    assert check("0.0667 x + 10^40", "x/15 + 10^40").equivalent
    assert not check("0.0668 x + 10^40", "x/15 + 10^40").equivalent


# --------------------------------------------------------------------------- precision

@pytest.mark.parametrize("expr, digits", [
    (x**2 + 3 * x + 1, 40),
    (x + BIG, 61),
    ((x - 10**15)**2, 52),
    (x**2 / 10**30 + x * y, 53),
    (x**100, 100),
    (sp.cos(x / 10**30), 82),
])
def test_working_digits_follow_the_numbers_written(expr, digits):
    assert working_digits(expr) == digits


def test_working_digits_tell_the_offset_apart():
    """At the working digits, 10^40 + 1 and 10^40 differ by more than the round-off bound."""
    digits = working_digits(x + BIG)
    with mpmath.workdps(digits):
        a, b = mpmath.mpf(BIG) + 1, mpmath.mpf(BIG)
        assert abs(a - b) > mpmath.mpf(10) ** -(digits - 12) * abs(a)
    with mpmath.workdps(40):
        a, b = mpmath.mpf(BIG) + 1, mpmath.mpf(BIG)
        assert abs(a - b) <= mpmath.mpf(10) ** -28 * abs(a)      # what 40 digits cannot see


def test_exact_at_is_rational_or_none():
    assert exact_at(x**2 + BIG, {x: sp.Rational(1, 2)}) == sp.Rational(4 * BIG + 1, 4)
    assert exact_at(sp.exp(x), {x: sp.Rational(1, 2)}) is None
    assert exact_at(sp.sqrt(x), {x: sp.Integer(2)}) is None


# ------------------------------------------------------------- typed decimals (issue 14)

OMEGA_D = "exp(-4*t)*(cos(2*sqrt(21)*t) + 2/sqrt(21)*sin(2*sqrt(21)*t))/100"     # ωd = 2√21


@pytest.mark.parametrize("candidate, reference, equivalent", [
    # an integer-valued decimal keeps the precision of its last digit
    ("70.0", "sqrt(9.81/0.002)", True),                      # 70.04 is in [69.95, 70.05]
    ("70.1", "sqrt(9.81/0.002)", False),
    ("1.0", "1.04", True),
    ("1.0", "1.06", False),
    ("2.0*k", "2.04*k", True),
    ("2.0*k", "2.06*k", False),
    ("x + 1.0e40", "x + 10^40 + 1", True),                   # 1.0e40 stands for ±5e38
    ("2.0*k + 1", "2*k", False),
    ("x^2.0 + 2", "x^2 + 2.04", False),                      # 2.0 is the exponent: the 2 is exact
    # the decimals' allowances are one choice of values at every point
    ("0.01*exp(-4*t)*(cos(9.17*t) + 0.436*sin(9.17*t))", OMEGA_D, True),      # rounded
    ("0.01*exp(-4*t)*(cos(9.165*t) + 0.4364*sin(9.165*t))", OMEGA_D, True),
    ("0.01*exp(-4*t)*(cos(9.16*t) + 0.436*sin(9.16*t))", OMEGA_D, False),     # truncated
    ("1.41 x + 1.41 y", "sqrt(2)*(x + y)", True),
    ("1.42 x + 1.41 y", "sqrt(2)*(x + y)", False),
    ("0.707 sin(t) + 0.707 cos(t)", "sin(t + pi/4)", True),
    ("0.707 sin(t) + 0.708 cos(t)", "sin(t + pi/4)", False),
    ("x(t) = 0.05 cos(7.07 t)", "x(t) = cos(5*sqrt(2)*t)/20", True),
    ("x(t) = 0.05 cos(7.08 t)", "x(t) = cos(5*sqrt(2)*t)/20", False),
    ("2.72^x", "exp(x)", True),
])
def test_typed_decimals_stand_for_their_rounding_and_no_more(candidate, reference, equivalent):
    verdict = check(candidate, reference)
    assert verdict.equivalent is equivalent, verdict.explanation
    if equivalent:
        assert verdict.method in ("numeric sampling (within rounding)", "exact")


def test_a_truncated_digit_is_named():
    verdict = check("0.01*exp(-4*t)*(cos(9.16*t) + 0.436*sin(9.16*t))", OMEGA_D)
    assert verdict.diagnosis == "frequency"
    assert "your sin/cos run at 229/25, the reference's at 2 √(21)" in verdict.explanation


def test_a_decimal_typed_twice_has_one_placeholder():
    t_ = sp.Symbol("t", positive=True)
    expr = sp.cos(sp.Rational(229, 25) * t_) + sp.Rational(109, 250) * sp.sin(
        sp.Rational(229, 25) * t_)
    half = sp.Rational(1, 200)
    placed_expr, placed, unplaced = place_decimals(
        expr, [(sp.Rational(229, 25), half), (sp.Rational(109, 250), sp.Rational(1, 2000)),
               (sp.Rational(229, 25), half)])
    assert [(value, h) for _, value, h in placed] == [(sp.Rational(229, 25), half),
                                                     (sp.Rational(109, 250),
                                                      sp.Rational(1, 2000))]
    assert unplaced == 0.0
    holder = placed[0][0]
    assert placed_expr.count(holder) == 2


@pytest.mark.parametrize("expr, value, placed_count, unplaced", [
    (sp.Integer(70), sp.Integer(70), 1, 0.0),
    (2 * sp.Symbol("k", positive=True) + 2 * sp.Symbol("m", positive=True), sp.Integer(2), 0,
     0.025),                                         # two 2s: which one was typed is unknown
    (sp.Symbol("x", positive=True)**2 + 2, sp.Integer(2), 0, 0.0),     # the exponent 2.0
])
def test_integer_valued_decimals_are_placed_only_where_unambiguous(expr, value, placed_count,
                                                                    unplaced):
    _, placed, left = place_decimals(expr, [(value, sp.Rational(1, 20))])
    assert len(placed) == placed_count
    assert left == pytest.approx(unplaced, rel=1e-12)


def test_integer_valued_floats_in_code_stay_exact():
    """2.0 written in a Python function is the integer 2, not a rounded decimal."""
    verdict = check(lambda k: 2.0 * k, "2.04*k")
    assert verdict.equivalent is False


# --------------------------------------------------------------------------- relations

@pytest.mark.parametrize("candidate, reference, equivalent", [
    ("x^2 - 10^40 = 0", "x^2 - 10^40 - 1 = 0", False),      # the factor is 1 + 10^-40, not 1
    ("x^2 - 10^40 = 0", "2 x^2 - 2*10^40 = 0", True),
    ("x^2 - 10^40 = 0", "(x^2 - 10^40) (x^2 + 1) = 0", True),
    ("y^2 = x^2 + 10^40", "y^2 = x^2 + 10^40 + 1", False),
])
def test_relations_with_large_numbers(candidate, reference, equivalent):
    verdict = check(candidate, reference)
    assert verdict.equivalent is equivalent, verdict.explanation


def test_a_relation_off_by_one_in_10_to_the_40_shows_the_difference():
    verdict = check("x^2 - 10^40 = 0", "x^2 - 10^40 - 1 = 0")
    assert verdict.method == "relation (numeric sampling)"
    assert "its left minus right side is -9999999999999999999999999999999999999993.75, " \
        "the reference's -9999999999999999999999999999999999999994.75" in verdict.explanation


@pytest.mark.parametrize("candidate, reference, equivalent", [
    ("x + 10^40 + 0.5", "x + 10^40 + 3/2", False),      # the decimal merged into 10^40 + 1/2
    ("x + 10^40 + 0.5", "x + 10^40 + 1/2", True),
    ("x + 10^40 + 0.52", "x + 10^40 + 1/2", False),     # 0.52 stands for [0.515, 0.525]
    ("x - 10^30 - 0.25", "x - 10^30 - 1/4", True),
    ("x - 10^30 - 0.25", "x - 10^30 - 1/2", False),
    ("3 + 0.333", "10/3", True),                          # 0.333 for 1/3, added to 3
])
def test_a_decimal_added_to_a_large_integer_keeps_its_own_rounding(candidate, reference,
                                                                   equivalent):
    """SymPy adds x + 10^40 + 0.5 into x + (10^40 + 1/2): the 0.5 still stands for its
    rounding only, not for a tenth of the whole number (which accepted a wrong answer)."""
    assert check(candidate, reference, timeout=30).equivalent is equivalent


# ------------------------------------------------ identities proved without simplify

@pytest.mark.parametrize("candidate, reference", [
    # atan2(a y, a x) = atan2(y, x) for a > 0 (Eq. 36 with its arguments scaled)
    ("atan2(2*zeta*r/(1 + r^2), (1 - r^2)/(1 + r^2))", "atan2(2*zeta*r, 1 - r^2)"),
    ("atan2(4*zeta*r, 2 - 2*r^2)", "atan2(2*zeta*r, 1 - r^2)"),
    # cosh as exponentials, the radicals of the roots written alike (Eq. 27)
    ("x_0*cosh(sqrt(c^2 - 4*k*m)*t/(2*m))",
     "x_0*(exp(sqrt(c^2/(4*m^2) - k/m)*t) + exp(-sqrt(c^2/(4*m^2) - k/m)*t))/2"),
    # the amplitude-phase form of Eq. 10, sin of a sum expanded
    ("sqrt(x_0^2 + v_0^2) sin(t + atan2(x_0, v_0))", "x_0 cos(t) + v_0 sin(t)"),
])
def test_rewritten_forms_are_proved_exactly(candidate, reference):
    verdict = check(candidate, reference)
    assert verdict.equivalent and verdict.method == "exact", verdict.explanation


def test_a_negative_factor_common_to_the_arguments_of_atan2_is_not_divided_out():
    """atan2(-y, -x) is atan2(y, x) -+ pi: another quadrant, not the same angle."""
    verdict = check("atan2(-2*zeta*r, r^2 - 1)", "atan2(2*zeta*r, 1 - r^2)")
    assert not verdict.equivalent and verdict.diagnosis == "quadrant"
