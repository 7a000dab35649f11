"""Tests of symvib.damping: the damping case of m x'' + c x' + k x = 0 (Eqs. 18-28).

The case is the sign of the discriminant c² - 4 k m of Eq. 18, i.e. ζ = c/cc
(Eqs. 22-23) against 1: undamped ζ = 0 (Eqs. 9-10), underdamped ζ < 1
(Eqs. 25-26), critically damped ζ = 1 (Eq. 28), overdamped ζ > 1 (Eq. 27).
"""

import re

import pytest
import sympy as sp

from symvib import (
    SDOF,
    DampingCase,
    IndeterminateCaseError,
    ModelError,
    SymvibError,
    SymvibTypeError,
    UnstableModelError,
    omega_n,
    zeta,
)
from symvib.damping import as_case, _case_conditions, cases_to_build, _damping_case

m, c, k = sp.symbols("m c k", positive=True)
M, C, K = sp.symbols("M C K")
U, O, CD, UD = (DampingCase.UNDAMPED, DampingCase.OVERDAMPED, DampingCase.CRITICALLY_DAMPED,
                DampingCase.UNDERDAMPED)


def test_damping_case_enum_eqs_23_28():
    """The four cases of Eqs. 23-28, in order, with readable values."""
    assert [case.name for case in DampingCase] == [
        "UNDAMPED", "UNDERDAMPED", "CRITICALLY_DAMPED", "OVERDAMPED"]
    assert [case.value for case in DampingCase] == [
        "undamped", "underdamped", "critically damped", "overdamped"]


@pytest.mark.parametrize(
    "case, ratio, holds",
    [(U, 0, True), (U, sp.Rational(1, 2), False), (UD, sp.Rational(1, 2), True),
     (UD, 0, False), (UD, 1, False), (CD, 1, True), (CD, sp.Rational(3, 2), False),
     (O, sp.Rational(3, 2), True), (O, 1, False)],
)
def test_zeta_condition_eqs_25_28(case, ratio, holds):
    """ζ = 0, 0 < ζ < 1, ζ = 1, ζ > 1 (Eqs. 25-28) as conditions on the symbol ζ."""
    assert bool(case.zeta_condition.subs(zeta, ratio)) is holds


# --- decided from numbers --------------------------------------------------


@pytest.mark.parametrize(
    "mass, damping, stiffness, expected",
    [
        # integers
        (1, 0, 1, U), (1, 1, 1, UD), (1, 2, 1, CD), (1, 3, 1, O),
        # exact rationals, at and either side of c = cc = 2 sqrt(k m) (Eq. 22)
        (sp.Rational(1, 2), sp.Rational(1, 2), sp.Rational(1, 8), CD),
        (sp.Rational(1, 2), sp.Rational(49, 100), sp.Rational(1, 8), UD),
        (sp.Rational(1, 2), sp.Rational(51, 100), sp.Rational(1, 8), O),
        (sp.Rational(3, 7), 0, sp.Rational(2, 9), U),
        # floats, taken exactly: 0.2**2 - 4*0.1*0.1 is 0 only in exact arithmetic
        (0.1, 0.2, 0.1, CD), (1.0, 0.5, 2.0, UD), (0.5, 2.0, 2.0, CD), (2.5, 0.0, 4.0, U),
        (1.0, 2.5, 1.5, O), (1.0, 1.9999999, 1.0, UD), (1.0, 2.0000001, 1.0, O),
        # irrational, decided exactly (the second needs simplification)
        (1, 2 * sp.sqrt(2), 2, CD), (1, sp.sqrt(2) + sp.sqrt(3), (5 + 2 * sp.sqrt(6)) / 4, CD),
        (1, sp.pi, sp.pi**2 / 4, CD), (1, sp.pi, sp.Rational(5, 2), UD),
        (1, sp.pi, sp.Rational(12, 5), O),
        # pi**2/4 = 2.46740110...: either side by 1e-6
        (1, sp.pi, sp.Rational(2467400, 10**6), O), (1, sp.pi, sp.Rational(2467402, 10**6), UD),
        # no spring: roots 0 and -c/m (ζ -> ∞), or a free mass
        (1, 1, 0, O), (1, 0, 0, U),
    ],
    ids=str,
)
def test_damping_case_from_numbers_eqs_22_23(mass, damping, stiffness, expected):
    """The case from c against cc = 2 sqrt(k m) (Eqs. 22-23), in exact arithmetic."""
    model = SDOF(mass, damping, stiffness)
    assert model.damping_case() is expected
    assert _damping_case(model) is expected


@pytest.mark.parametrize(
    "values, expected",
    [
        ({m: 1, c: 0, k: 1}, U), ({m: 1, c: 1, k: 1}, UD), ({m: 1, c: 2, k: 1}, CD),
        ({m: 1, c: 3, k: 1}, O),
        ({"m": 1, "c": 2, "k": 1}, CD), ({"m": 2, c: 1, "k": 8}, UD),
        ({"m": 1.0, "c": 1.5, "k": 0.5625}, CD), ({"m": 1.0, "c": 1.5, "k": 0.5}, O),
        ({c: 2 * sp.sqrt(k * m)}, CD), ({"c": sp.sqrt(k * m)}, UD), ({"c": 0}, U),
    ],
    ids=str,
)
def test_damping_case_from_values_eq23(values, expected):
    """values= decides the case; keys are the model's symbols or their names (Eq. 23)."""
    model = SDOF(m, c, k)
    assert model.damping_case(values) is expected
    assert model == SDOF(m, c, k)


@pytest.mark.parametrize(
    "values, expected",
    [({zeta: 0}, U), ({"zeta": sp.Rational(1, 2)}, UD), ({"zeta": 1}, CD), ({zeta: 2}, O),
     ({"zeta": 0.999}, UD)],
    ids=str,
)
def test_damping_case_of_standard_form_eq24(values, expected):
    """A model written in ζ and ωn (Eq. 24) is decided by the value of ζ."""
    model = SDOF(1, 2 * zeta * omega_n, omega_n**2)
    assert model.damping_case(values) is expected


@pytest.mark.parametrize(
    "values, error, match",
    [
        ({"q": 1}, ModelError, r"^the model has no symbol named 'q'; it has \['c', 'k', 'm'\]$"),
        ({"zeta": 1}, ModelError, r"^the model has no symbol named 'zeta'"),
        ({sp.Symbol("q"): 1}, ModelError, r"^the model has no symbol q; it has"),
        ({sp.Symbol("c"): 1}, ModelError, r"^the model has no symbol c \(its c is a symbol with "
                                          r"other assumptions; pass the name 'c'"),
        ({2: 1}, SymvibTypeError, r"^values keys must be symbols or names, got 2$"),
        ([("c", 1)], SymvibTypeError, r"^values must be a dict of symbol -> value, got "),
        ({"c": "2"}, SymvibTypeError, r"^value of c must be a number or a SymPy expression"),
        ({"c": float("inf")}, ModelError, r"^value of c must be finite, got inf$"),
        ({"c": -1}, UnstableModelError, r"^the model is unstable \(damping -1, stiffness k\)"),
    ],
)
def test_damping_case_bad_values_raise(values, error, match):
    """values= must name the model's symbols and give numbers or expressions (Eq. 23)."""
    with pytest.raises(error, match=match):
        SDOF(m, c, k).damping_case(values)


# --- decided from assumptions ------------------------------------------------


@pytest.mark.parametrize(
    "damping, expected",
    [(3 * sp.sqrt(k * m), O), (2 * sp.sqrt(k * m), CD), (2 * sp.sqrt(k) * sp.sqrt(m), CD),
     (sp.sqrt(k * m), UD), (sp.sqrt(k * m) / 100, UD), (0, U), (2 * sp.sqrt(k * m) + c, O)],
    ids=str,
)
def test_damping_case_from_assumptions_eqs_22_23(damping, expected):
    """With positive k, m the assumptions decide c against cc = 2 sqrt(k m) (Eqs. 22-23)."""
    assert SDOF(m, damping, k).damping_case() is expected


def test_damping_case_from_assumptions_unassumed_undamped_eq8():
    """c = 0 is undamped (Eq. 8) whatever is known of m and k."""
    assert SDOF(M, 0, K).damping_case() is U


@pytest.mark.parametrize(
    "model, disc, stated, not_stated",
    [
        (SDOF(m, c, k), c**2 - 4 * k * m,
         ["underdamped if c < 2*sqrt(k)*sqrt(m)", "critically damped if Eq(c, 2*sqrt(k)*sqrt(m))",
          "overdamped if c > 2*sqrt(k)*sqrt(m)"], ["undamped if"]),
        (SDOF(M, C, K), C**2 - 4 * K * M,
         ["undamped if Eq(C, 0)", "underdamped if (C > 0) & (C < 2*sqrt(K*M))",
          "critically damped if (C > 0) & Eq(C, 2*sqrt(K*M))", "overdamped if C > 2*sqrt(K*M)"],
         []),
        (SDOF(m, sp.Symbol("c", nonnegative=True), 0), sp.Symbol("c", nonnegative=True)**2,
         ["undamped if Eq(c, 0)", "overdamped if c > 0"], ["underdamped if", "critically"]),
        (SDOF(m, c, k).subs({"c": sp.Rational(1, 2)}), sp.Rational(1, 4) - 4 * k * m,
         ["underdamped if 1/2 < 2*sqrt(k)*sqrt(m)"], ["undamped if"]),
    ],
    ids=str,
)
def test_undecidable_case_states_conditions_eq22(model, disc, stated, not_stated):
    """Undecided: IndeterminateCaseError names the discriminant of Eq. 18 and, with
    cc = 2 sqrt(k m) (Eq. 22), the condition of every case still possible."""
    with pytest.raises(IndeterminateCaseError,
                       match=r"^cannot decide the damping case: the sign of the discriminant "
                             + re.escape(str(disc)) + " is not known") as info:
        model.damping_case()
    message = str(info.value)
    for text in stated:
        assert text in message
    for text in not_stated:
        assert text not in message
    assert message.endswith("; pass values=..., give the symbols assumptions, or choose case=...")
    assert info.value.conditions == model.case_conditions()
    assert info.value.discriminant == disc


def test_indeterminate_case_error_is_a_value_error():
    """IndeterminateCaseError is a SymvibError and a ValueError."""
    assert issubclass(IndeterminateCaseError, SymvibError)
    with pytest.raises(ValueError, match="cannot decide the damping case"):
        SDOF(m, c, k).damping_case()


def test_indeterminate_case_error_without_conditions():
    """Built from a discriminant alone, the error still names it."""
    error = IndeterminateCaseError(c**2 - 4 * k * m)
    assert error.conditions == {}
    assert str(error) == ("cannot decide the damping case: the sign of the discriminant "
                          "c**2 - 4*k*m is not known from the values or assumptions given; pass "
                          "values=..., give the symbols assumptions, or choose case=...")


# --- case_conditions ---------------------------------------------------------


def test_case_conditions_positive_symbols_eq22():
    """Conditions on c against cc = 2 sqrt(k m) (Eq. 22); c > 0 rules out undamped."""
    cc = 2 * sp.sqrt(k) * sp.sqrt(m)
    assert SDOF(m, c, k).case_conditions() == {
        U: sp.false, UD: c < cc, CD: sp.Eq(c, cc), O: c > cc}


def test_case_conditions_unassumed_symbols_eq22():
    """With nothing assumed each case needs its sign of c as well (Eq. 22)."""
    cc = 2 * sp.sqrt(K * M)
    assert _case_conditions(SDOF(M, C, K)) == {
        U: sp.Eq(C, 0), UD: sp.And(C > 0, C < cc), CD: sp.And(sp.Eq(C, cc), C > 0), O: C > cc}


@pytest.mark.parametrize(
    "model",
    [SDOF(1, 0, 1), SDOF(1, 1, 1), SDOF(1, 2, 1), SDOF(1, 3, 1), SDOF(0.1, 0.2, 0.1),
     SDOF(1, sp.pi, sp.pi**2 / 4), SDOF(m, sp.sqrt(k * m), k), SDOF(m, 3 * sp.sqrt(k * m), k)],
    ids=str,
)
def test_case_conditions_decided_agree_with_damping_case_eq23(model):
    """When the case is decided, exactly its condition is True (Eq. 23)."""
    conditions = model.case_conditions()
    assert list(conditions) == list(DampingCase)
    decided = model.damping_case()
    assert conditions[decided] == sp.true
    assert all(cond == sp.false for case, cond in conditions.items() if case is not decided)


@pytest.mark.parametrize(
    "values",
    [{m: 1, c: 1, k: 1}, {m: 1, c: 2, k: 1}, {m: 1, c: 3, k: 1}, {m: 2, c: 7, k: 6},
     {m: 2, c: 6, k: 6}],
    ids=str,
)
def test_case_conditions_substituted_agree_with_values_eq23(values):
    """Substituting numbers into the symbolic conditions selects the case values= decides."""
    conditions = SDOF(m, c, k).case_conditions()
    decided = SDOF(m, c, k).damping_case(values)
    holding = [case for case, cond in conditions.items() if bool(cond.subs(values))]
    assert holding == [decided]


# --- as_case -------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, expected",
    [("undamped", U), ("underdamped", UD), ("critically damped", CD), ("overdamped", O),
     ("Underdamped", UD), ("UNDER-DAMPED", UD), ("under damped", UD), (" overdamped ", O),
     ("over-damped", O), ("CRITICALLY_DAMPED", CD), ("critically-damped", CD), ("critical", CD),
     ("Critical", CD), ("un-damped", U), (U, U), (CD, CD)],
    ids=str,
)
def test_as_case_eqs_25_28(text, expected):
    """Case names as the seed writes them (Eqs. 25-28), in any spelling of separators."""
    assert as_case(text) is expected


@pytest.mark.parametrize("bad", ["crit", "", "damped", "zeta < 1", "OVERDAMPEDX", 3, None,
                                 "over damped please", 1.0, ["underdamped"]], ids=repr)
def test_as_case_bad_raises(bad):
    """Anything else is refused, listing the cases."""
    with pytest.raises(SymvibTypeError,
                       match=r"^case must be a DampingCase or one of \['undamped', 'underdamped', "
                             r"'critically damped', 'overdamped'\], got " + re.escape(repr(bad))):
        as_case(bad)


@pytest.mark.parametrize("damping", [C, sp.Symbol("c", nonnegative=True)], ids=str)
def test_case_conditions_without_spring_eq22(damping):
    """With k = 0, cc = 0 (Eq. 22): the mass is undamped (c = 0) or overdamped (c > 0)."""
    assert SDOF(m, damping, 0).case_conditions() == {
        U: sp.Eq(damping, 0), UD: sp.false, CD: sp.false, O: damping > 0}


@pytest.mark.parametrize("model, case, expected", [
    (SDOF(1, 3, 1), None, [(O, sp.true)]),                                # decided by numbers
    (SDOF(1, 2, 1), "critically damped", [(CD, sp.true)]),               # given and agreeing
    (SDOF(m, c, k), "underdamped", [(UD, sp.true)]),                     # given, allowed
    (SDOF(m, c, k), None, [(UD, c < 2 * sp.sqrt(k) * sp.sqrt(m)),
                           (CD, sp.Eq(c, 2 * sp.sqrt(k) * sp.sqrt(m))),
                           (O, c > 2 * sp.sqrt(k) * sp.sqrt(m))]),
    (SDOF(m, C, 0), None, [(U, sp.Eq(C, 0)), (O, C > 0)]),               # no spring (Eq. 22)
])
def test_cases_to_build_eqs_22_28(model, case, expected):
    """The one decision of which cases to build: the given or decided one, else those allowed."""
    assert cases_to_build(model, case) == expected


@pytest.mark.parametrize("model, case, match", [
    (SDOF(1, 3, 1), "underdamped", r"^case='underdamped' was asked for, but the model is overdamped$"),
    (SDOF(m, c, k), "undamped", r"^case='undamped' was asked for, but the assumptions on the "
     r"model's symbols exclude it: it needs c = 0, and c = c$"),
])
def test_cases_to_build_refuses_a_contradicted_case(model, case, match):
    with pytest.raises(ModelError, match=match):
        cases_to_build(model, case)
