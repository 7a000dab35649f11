"""check_steps through the solution of the characteristic equation (Eqs. 18-19), comments, lines."""

import pytest
import sympy as sp

from symvib import check_steps
from symvib.checking.checker import read_steps
from symvib.errors import ParseError, SymvibTypeError

CHARACTERISTIC = "m*s^2 + c*s + k = 0"                              # Eq. 18
ROOT = "sqrt(c^2/(4*m^2) - k/m)"
m, c, k, s = sp.symbols("m c k s", positive=True)


@pytest.mark.parametrize("step", [f"s = -c/(2*m) + {ROOT}", f"s = -c/(2*m) - {ROOT}",
                                  "s = (-c + sqrt(c^2 - 4*k*m))/(2*m)"])
def test_one_root_of_the_characteristic_equation_is_accepted_as_one_of_the_roots(step):
    """Eq. 19: a step that gives one root follows, and says it is one of them."""
    result = check_steps([CHARACTERISTIC, step])
    verdict = result.verdicts[0]
    assert result.follows
    assert verdict.method == "root (solved for s)"
    assert "is one of the roots of step 1. The other is s = " in verdict.explanation


@pytest.mark.parametrize("step", [f"s = c/(2*m) + {ROOT}", "s = -c/m", "s = 1"])
def test_a_value_that_is_not_a_root_is_rejected_with_its_own_message(step):
    result = check_steps([CHARACTERISTIC, step])
    assert not result.follows and result.index == 1
    assert result.verdict.diagnosis == "not a root"
    assert "is not a root of step 1: it does not satisfy it. Its roots are s = " \
        in result.verdict.explanation
    assert "one of the roots" not in result.verdict.explanation
    point = {sp.Symbol(n, positive=True): v for n, v in result.verdict.counterexample.point}
    value = sp.sympify(step.split("=")[1].replace("^", "**"),
                       locals={"m": m, "c": c, "k": k})
    residual = (m * s**2 + c * s + k).subs(s, value).subs(point)
    assert abs(complex(sp.N(residual))) > 1e-6          # really not a root there


@pytest.mark.parametrize("pm", ["±", "+-", "+/-"])
def test_plus_minus_gives_the_pair_of_roots(pm):
    result = check_steps([CHARACTERISTIC, f"s = -c/(2*m) {pm} {ROOT}"])
    assert result.follows
    assert isinstance(result.steps[1], sp.Tuple) and len(result.steps[1]) == 2
    assert result.verdicts[0].explanation == "these are the 2 roots of step 1."


def test_latex_pm_gives_the_pair_of_roots():
    result = check_steps([CHARACTERISTIC,
                          r"s = -\frac{c}{2m} \pm \sqrt{\frac{c^2}{4m^2} - \frac{k}{m}}"])
    assert result.follows and len(result.steps[1]) == 2


def test_a_pair_with_a_wrong_root_is_rejected():
    result = check_steps([CHARACTERISTIC, f"s = c/(2*m) ± {ROOT}"])
    assert not result.follows and result.verdict.diagnosis == "not a root"
    assert result.verdict.explanation.startswith("your value s = c/(2*m) + sqrt(")


def test_after_one_root_the_next_step_is_checked_against_that_root():
    result = check_steps([CHARACTERISTIC, f"s = -c/(2*m) + {ROOT}",
                          "s = (-c + sqrt(c^2 - 4*k*m))/(2*m)",
                          "s = (-c - sqrt(c^2 - 4*k*m))/(2*m)"])
    assert not result.follows and result.index == 3


def test_a_linear_equation_is_still_checked_as_a_relation():
    result = check_steps(["2*x = 4", "x = 2"])
    assert result.follows and result.verdicts[0].method != "root (solved for x)"


def test_steps_may_carry_comments():
    result = check_steps([f"{CHARACTERISTIC}  # Eq. 18", f"s = -c/(2*m) + {ROOT}  # Eq. 19"])
    assert result.follows
    assert sp.sstr(result.steps[0]) == "Eq(c*s + k + m*s**2, 0)"


def test_read_steps_skips_comments_and_blank_lines_and_keeps_line_numbers():
    text = f"# the characteristic equation\n{CHARACTERISTIC}\n\n% LaTeX comment\n" \
           f"s = -c/(2*m) +- {ROOT}   # both roots\n"
    assert read_steps(text) == {2: CHARACTERISTIC, 5: f"s = -c/(2*m) +- {ROOT}"}
    assert check_steps(read_steps(text)).follows


def test_errors_name_the_line_of_a_steps_file():
    with pytest.raises(ParseError, match=r"^line 4: cannot read 's = \(\(' as a formula"):
        check_steps(read_steps(f"# derivation\n{CHARACTERISTIC}\n\ns = ((\n"))


def test_errors_name_the_step_of_a_list():
    with pytest.raises(ParseError, match=r"^step 2: cannot read"):
        check_steps([CHARACTERISTIC, "s = (("])


def test_a_step_that_is_only_a_comment_is_an_error():
    with pytest.raises(ParseError, match=r"^step 2 is empty \(only a comment\)"):
        check_steps([CHARACTERISTIC, "  # nothing here"])


@pytest.mark.parametrize("text, message", [
    ("# only comments\n\n", "the derivation has no step"),
    (b"x = 1", "the steps must be given as text, got bytes"),
])
def test_read_steps_refuses_no_steps(text, message):
    with pytest.raises(SymvibTypeError, match=message):
        read_steps(text)
