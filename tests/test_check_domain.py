"""check() samples the whole domain the assumptions allow (issue 14 item 1).

Where the reference is complex -- the characteristic roots for ζ < 1 (Eq. 24), ωd for
ζ > 1 (Eq. 25) -- the answer is compared there too, real and imaginary parts, so an
answer that is right only where the reference is real is rejected.
"""

import mpmath
import pytest
import sympy as sp

from symvib import check, models
from symvib.checking.domain import Context, Job, draw_sample
from symvib.cli import main

ROOTS = "-c/(2*m) ± sqrt(c^2/(4*m^2) - k/m)"                         # Eq. 19
ROOTS_ZETA = "-zeta*omega_n ± omega_n*sqrt(zeta^2 - 1)"             # Eq. 24


def test_the_sample_holds_points_on_both_sides_of_critical_damping():
    m, c, k = sp.symbols("m c k", positive=True)
    root = -c / (2 * m) + sp.sqrt(c**2 / (4 * m**2) - k / m)
    ctx = Context(Job(root, root, timeout=5))
    with mpmath.workdps(50):
        sample = draw_sample(root, ctx)
    ratios = [p[c] / (2 * sp.sqrt(p[k] * p[m])) for p in sample.points]
    assert len(sample.points) == 12
    assert any(z < 1 for z in ratios) and any(z > 1 for z in ratios)
    complex_ = [v for v in sample.reference if abs(v.imag) > 0]
    assert 0 < len(complex_) < 12 and not sample.real


@pytest.mark.parametrize("candidate, reference", [
    ("-c/(2*m) ± sqrt(abs(c^2/(4*m^2) - k/m))", ROOTS),
    ("-zeta*omega_n ± omega_n*sqrt(abs(zeta^2 - 1))", ROOTS_ZETA),
    ("-zeta*omega_n ± omega_n*sqrt(abs(zeta^2 - 1))", ROOTS),
    ("omega_n*sqrt(abs(1 - zeta^2))", "omega_n*sqrt(1 - zeta^2)"),
    ("-zeta*omega_n + i*omega_n*sqrt(1 - zeta^2)", "-zeta*omega_n + omega_n*sqrt(zeta^2 - 1)"),
])
def test_an_answer_right_only_where_the_reference_is_real_is_rejected(candidate, reference):
    verdict = check(candidate, reference, timeout=20)
    assert verdict.equivalent is False, verdict.explanation
    assert verdict.diagnosis == "part"


def test_the_model_roots_without_a_case_reject_the_absolute_value():
    verdict = check("-zeta*omega_n ± omega_n*sqrt(abs(zeta^2 - 1))", models.damped(),
                    quantity="characteristic_roots", timeout=20)
    assert verdict.equivalent is False
    assert verdict.diagnosis == "part" and "|ζ^2 - 1|" in verdict.explanation
    assert verdict.counterexample.reference.as_real_imag()[1] != 0     # ζ < 1 there


@pytest.mark.parametrize("candidate, reference", [
    (ROOTS, ROOTS),
    (ROOTS_ZETA, ROOTS),
    ("-zeta*omega_n ± i*omega_n*sqrt(1 - zeta^2)", ROOTS_ZETA),       # the same pair
    ("-c/(2*m) ± i*sqrt(k/m - c^2/(4*m^2))", ROOTS),
    ("-c/(2*m) ± sqrt(c^2 - 4*k*m)/(2*m)", ROOTS),
    # which square root of a negative number: a convention where the reference turns complex
    ("2*pi*sqrt(1/(omega_n^2*(1 - zeta^2)))", "2*pi/(omega_n*sqrt(1 - zeta^2))"),
    ("sqrt(k/m - c^2/(4*m^2))", "omega_n*sqrt(1 - zeta^2)"),
])
def test_right_forms_stay_accepted_on_both_sides(candidate, reference):
    verdict = check(candidate, reference, timeout=20)
    assert verdict.equivalent is True, verdict.explanation


def test_a_reference_complex_everywhere_keeps_its_sign_of_i():
    """A receptance 1/(k - m ω² + i c ω): its conjugate is the other sign convention."""
    verdict = check("1/(k - m*omega^2 - i*c*omega)", "1/(k - m*omega^2 + i*c*omega)",
                    timeout=20)
    assert verdict.equivalent is False


def test_a_complex_answer_where_the_reference_is_real_is_named():
    verdict = check("omega_n*sqrt(zeta^2 - 1)", "omega_n*sqrt(1 - zeta^2)",
                    case="underdamped", timeout=20)
    assert verdict.equivalent is False and verdict.diagnosis == "not real"


def test_a_steps_file_error_names_its_line(tmp_path, capsys):
    steps = tmp_path / "steps.txt"
    steps.write_text("# the characteristic equation\nm*s^2 + c*s + k = 0   # Eq. 18\n\n"
                     "s = -c/(2*m) + sqrt(c^2/(4*m^2) - k/m\n", encoding="utf-8")
    assert main(["check", "--steps", str(steps)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("symvib: error: line 4: cannot read")


def test_a_steps_file_with_comments_follows(tmp_path, capsys):
    steps = tmp_path / "steps.txt"
    steps.write_text("# the characteristic equation\nm*s^2 + c*s + k = 0   # Eq. 18\n"
                     "s = -c/(2*m) +- sqrt(c^2/(4*m^2) - k/m)   # Eq. 19\n", encoding="utf-8")
    assert main(["check", "--steps", str(steps), "--timeout", "20"]) == 0
    assert "step 2: follows" in capsys.readouterr().out
