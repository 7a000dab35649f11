"""symvib.check: exactness before tolerance (issue 19, item 3).

A difference that is an exact nonzero number is never rounded away; answers
with large or small numbers are evaluated to as many digits as those numbers
need; the rounding allowance is only for the decimals the student typed.
"""

import mpmath
import pytest
import sympy as sp

from symvib import check, parse, t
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
