"""check(..., significant_figures=n), as STACK's NumSigFigs (issue 14 item 2).

The reference values are worked by hand: ωn = sqrt(9.81/0.002) = sqrt(4905) = 70.0357...
rad/s (Eq. 7 for a static deflection of 2 mm, ωn = sqrt(g/Δ)); fn = ωn/(2π) = 11.1465...
Hz (Eq. 12).
"""

import json

import mpmath
import pytest

from symvib import check
from symvib.checking.sigfigs import judge, read_number
from symvib.cli import main
from symvib.errors import SymvibTypeError

WN = "sqrt(9.81/0.002)"


def test_the_hand_values():
    assert mpmath.sqrt(4905) == pytest.approx(70.0357, abs=5e-5)
    assert mpmath.sqrt(4905) / (2 * mpmath.pi) == pytest.approx(11.1465, abs=5e-5)


@pytest.mark.parametrize("text, low, high", [
    ("70.0", 3, 3), ("70", 1, 2), ("700", 1, 3), ("7.00e1", 3, 3), ("7.00E+1", 3, 3),
    ("0.00452", 3, 3), ("0.004520", 4, 4), (r"4.52 \times 10^{-3}", 3, 3), ("4.52*10^(-3)", 3, 3),
    ("-11.1", 3, 3), ("1.", 1, 1), ("0.0", 1, 1), ("100.", 3, 3),
])
def test_figures_are_counted_as_stack_counts_them(text, low, high):
    typed = read_number(text)
    assert (typed.low, typed.high) == (low, high)


@pytest.mark.parametrize("text", ["sqrt(4905)", "70 + 1", "7e", "", ".", "1.2.3", "70 rad/s"])
def test_only_one_number_is_read(text):
    assert read_number(text) is None


@pytest.mark.parametrize("answer", ["70.0", "7.00e1", r"7.00 \times 10^{1}", "70.0 "])
def test_the_reference_rounded_is_right(answer):
    verdict = check(answer, WN, significant_figures=3)
    assert verdict.equivalent is True and verdict.method == "significant figures"


@pytest.mark.parametrize("answer, has", [("70", "1 to 2"), ("70.04", "4"), ("70.036", "5"),
                                         ("7e1", "1")])
def test_a_right_value_with_other_figures_is_named(answer, has):
    verdict = check(answer, WN, significant_figures=3)
    assert verdict.equivalent is False and verdict.diagnosis == "significant figures"
    assert verdict.explanation == ("Right value, but give 3 significant figures (your answer "
                                   f"has {has}).")


@pytest.mark.parametrize("answer", ["70.1", "69.9", "70.05", "71", "700", "7.01e1"])
def test_a_wrong_value_is_not_accepted_and_says_what_was_asked(answer):
    verdict = check(answer, WN, significant_figures=3)
    assert verdict.equivalent is False
    assert verdict.explanation.startswith("Not the reference rounded to 3 significant figures")


def test_a_wrong_value_keeps_its_diagnosis():
    verdict = check("11.1", WN, significant_figures=3)           # Hz for rad/s
    assert verdict.equivalent is False and verdict.diagnosis == "Hz for rad/s"


def test_an_expression_is_not_a_number_with_figures():
    verdict = check("sqrt(4905)", WN, significant_figures=3)
    assert verdict.equivalent is False and verdict.diagnosis == "significant figures"
    assert "one number with 3 significant figures" in verdict.explanation


def test_whole_numbers_with_trailing_zeros_pass_for_each_reading():
    assert check("700", "703", significant_figures=1).equivalent
    assert check("700", "703", significant_figures=2).equivalent
    assert not check("700", "703", significant_figures=3).equivalent


def test_rounding_goes_by_the_reference_value_not_its_text():
    # 0.1 + 0.2 is exactly 3/10 here: 0.300 to 3 figures
    assert check("0.300", "0.1 + 0.2", significant_figures=3).equivalent
    # 2/3 = 0.6667 to 4 figures, not 0.6666
    assert check("0.6667", "2/3", significant_figures=4).equivalent
    assert not check("0.6666", "2/3", significant_figures=4).equivalent


def test_judge_at_a_rounding_boundary():
    """1.25 exactly, to 2 figures, is 1.3 (halves away from zero)."""
    assert judge(read_number("1.3"), mpmath.mpf("1.25"), 2).equivalent
    assert judge(read_number("1.2"), mpmath.mpf("1.25"), 2) is None


@pytest.mark.parametrize("value", [0, -1, 31, 2.5, True, "3"])
def test_bad_figures(value):
    with pytest.raises(SymvibTypeError, match="significant_figures must be a whole number"):
        check("70.0", WN, significant_figures=value)


def test_a_symbolic_reference_has_no_figures():
    with pytest.raises(SymvibTypeError, match="significant_figures= needs a reference that is "
                                              "a number"):
        check("70.0", "sqrt(k/m)", significant_figures=3)


def test_the_command(capsys):
    assert main(["check", "70", WN, "--sig-figs", "3", "--format", "json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["diagnosis"] == "significant figures"
    assert data["explanation"].startswith("Right value, but give 3 significant figures")
    assert main(["check", "70.0", WN, "--sig-figs", "3"]) == 0
    assert capsys.readouterr().out.startswith("equivalent (significant figures)")
