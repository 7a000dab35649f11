"""symvib.interactive (issue 16): show, exercises graded by check, figures with sliders.

The figures' curves are compared with the lecture note's formulas written out
here with numpy (Eqs. 26, 27, 35, 36, 40 and the transmissibility), and the
blitted redraw of a slider move with a figure drawn whole at the same values.
"""

from __future__ import annotations

import io

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from symvib import SDOF, SymvibTypeError, omega_n, t, zeta
from symvib import interactive
from symvib.interactive import Control, Exercise, Feedback, show
from symvib.latex import relation_latex

x0 = sp.Symbol("x_0", real=True)
REFERENCE = SDOF(1, 2 * zeta * omega_n, omega_n**2).free_response(x0, 0, case="critically damped")


def _pixels(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=int)


# --- show ---------------------------------------------------------------------------


def test_show_prints_textbook_text_with_the_equation_number_outside_ipython(capsys):
    k, m = sp.symbols("k m", positive=True)
    show(sp.Eq(omega_n, sp.sqrt(k / m)), eq=7)
    assert capsys.readouterr().out.rstrip().endswith("(Eq. 7)")
    show("plain")
    assert capsys.readouterr().out == "plain\n"


def test_the_all_case_latex_reads_as_the_textbook_not_as_kernel_names():
    """Eq. 26 below ζ = 1 (sin, cos with √(1 − ζ²)), Eq. 27 above it (sinh, cosh)."""
    shown = relation_latex(SDOF(1, 2 * zeta * omega_n, omega_n**2).free_response(1, 0))
    assert "damped" not in shown
    branches = shown.split(r"\\")
    under = next(b for b in branches if r"\omega_{n} > \zeta \omega_{n}" in b)
    over = next(b for b in branches if r"\omega_{n} < \zeta \omega_{n}" in b)
    assert r"\sin{\left(\omega_{n} t \sqrt{1 - \zeta^{2}} \right)}" in under
    assert r"\sinh{\left(\omega_{n} t \sqrt{\zeta^{2} - 1} \right)}" in over
    assert r"\sin{" not in over and r"\sinh" not in under


# --- exercises ----------------------------------------------------------------------


def test_an_empty_answer_is_no_answer_yet_not_an_error():
    exercise = Exercise("Write x(t).", REFERENCE)
    for empty in ("", "   ", None, ...):
        feedback = exercise.check(empty)
        assert feedback.verdict is None and not feedback.correct
        assert str(feedback) == "No answer yet."
        assert "No answer yet." in feedback._repr_html_()


def test_a_correct_answer_is_graded_by_check_with_its_explanation():
    answer = "x(t) = x_0*(1 + omega_n*t)*exp(-omega_n*t)"
    feedback = Exercise("Write x(t).", REFERENCE).check(answer)
    assert feedback.correct and feedback.verdict.equivalent
    assert feedback.headline == f"Correct: {feedback.verdict.headline()}"
    assert feedback.verdict.explanation in str(feedback)
    assert "\u2714" in feedback._repr_html_()


def test_a_wrong_answer_gets_the_explanation_a_counterexample_and_the_hint():
    exercise = Exercise("Write x(t).", REFERENCE, hint="ẋ(0) = 0 fixes B.")
    feedback = exercise.check("x(t) = x_0*exp(-omega_n*t)")
    assert not feedback.correct and feedback.verdict is not None
    assert feedback.verdict.explanation.endswith("Hint: ẋ(0) = 0 fixes B.")
    page = feedback._repr_html_()
    assert "\u2718" in page and "Counterexample" in page and "Hint" in page


def test_an_unreadable_answer_says_why_and_does_not_raise():
    feedback = Exercise("Write x(t).", REFERENCE).check("x_0*(1 +")
    assert feedback.verdict is None and feedback.error.startswith("cannot read")
    assert str(feedback).startswith("Cannot read the answer. cannot read")


def test_check_options_reach_symvib_check():
    """A tolerance option: 3.14 is π as rounded to its digits, not within 1e-6."""
    assert Exercise("π?", sp.pi).check("3.14").correct
    assert not Exercise("π?", sp.pi, options={"tolerance": 1e-6}).check("3.14").correct


def test_a_check_gets_the_classroom_time_limit_unless_told_otherwise(monkeypatch):
    seen = []
    monkeypatch.setattr(interactive, "check", lambda *a, **kw: seen.append(kw) or
                        interactive.Verdict(True, "exact", "fine"))
    Exercise("π?", sp.pi).check("pi")
    Exercise("π?", sp.pi, options={"timeout": 2, "tolerance": 1e-3}).check("pi")
    assert seen == [{"timeout": interactive.CHECK_SECONDS}, {"timeout": 2, "tolerance": 1e-3}]


@pytest.mark.parametrize("question, reference, match", [
    (3, sp.pi, "question must be a str, got int"),
    ("π?", 3.14, "reference must be a sympy expression or relation, got float"),
])
def test_exercise_refuses_bad_arguments(question, reference, match):
    with pytest.raises(SymvibTypeError, match=match):
        Exercise(question, reference)


def test_the_exercise_widget_grades_what_is_typed_when_the_button_is_clicked():
    pytest.importorskip("ipywidgets")
    exercise = Exercise("Write x(t).", REFERENCE)
    _, row, out = exercise.widget().children
    box, button = row.children
    assert "No answer yet." in out.value
    box.value = "x(t) = x_0*exp(-omega_n*t)"          # Enter (value committed) checks it
    assert "Not yet" in out.value
    box.value = "x(t) = x_0*(1 + omega_n*t)*exp(-omega_n*t)"
    out.value = ""
    button.click()
    assert "Correct" in out.value


def test_outside_a_kernel_an_exercise_is_its_question_and_a_figure_its_picture():
    bundle = Exercise("Write **x(t)**.", REFERENCE)._repr_mimebundle_()
    assert bundle == {"text/markdown": "Write **x(t)**.", "text/plain": "Write **x(t)**."}
    figure = interactive.unbalance()
    bundle = figure._repr_mimebundle_()
    assert set(bundle) == {"image/png", "text/plain"}
    assert bundle["text/plain"] == "<InteractiveFigure: zeta = 0.2, r = 1>"


def test_feedback_of_no_verdict_is_not_correct():
    assert not Feedback(answer="").correct


def test_ipython_shows_feedback_as_its_text():
    from IPython.lib.pretty import pretty

    feedback = Exercise("π?", sp.pi).check("pi")
    assert pretty(feedback) == str(feedback) == "Correct: equivalent (exact)\n" + \
        feedback.verdict.explanation


# --- figures ------------------------------------------------------------------------


def _ydata(figure, axes=0):
    return figure.figure.axes[axes].lines[0].get_ydata()


@pytest.mark.parametrize("z, a, b", [(0.1, 1.0, 0.0), (0.1, 0.5, -1.0), (0.0, 0.0, 1.0)])
def test_free_response_figure_is_eq_26_underdamped(z, a, b):
    """x = e^{-ζτ}(x0 cos ωdτ + (v0 + ζ x0)/ωd sin ωdτ), ωd = √(1 − ζ²), τ = ωn t."""
    figure = interactive.free_response(zeta=z, x0=a, v0=b)
    tau = figure.figure.axes[0].lines[0].get_xdata()
    wd = np.sqrt(1 - z**2)
    expected = np.exp(-z * tau) * (a * np.cos(wd * tau) + (b + z * a) / wd * np.sin(wd * tau))
    assert tau.shape == (interactive.POINTS,)
    assert_allclose(_ydata(figure), expected, rtol=1e-10, atol=1e-12)


def test_free_response_figure_follows_the_sliders_into_the_overdamped_case():
    """Eq. 27: x = A e^{s1 τ} + B e^{s2 τ}, s1,2 = −ζ ± √(ζ² − 1), A + B = x0, s1 A + s2 B = v0."""
    figure = interactive.free_response()
    figure.update(zeta=2.0, x0=1.0, v0=0.5)
    tau = figure.figure.axes[0].lines[0].get_xdata()
    s1, s2 = -2 + np.sqrt(3), -2 - np.sqrt(3)
    a, b = np.linalg.solve([[1, 1], [s1, s2]], [1.0, 0.5])
    assert_allclose(_ydata(figure), a * np.exp(s1 * tau) + b * np.exp(s2 * tau), rtol=1e-10)
    assert figure.values == {"zeta": 2.0, "x0": 1.0, "v0": 0.5}


def test_the_curves_are_eqs_35_36_40_and_the_transmissibility():
    z = 0.3
    mag = interactive.magnification(zeta=z)
    grid = mag.figure.axes[0].lines[0].get_xdata()
    den = np.sqrt((1 - grid**2) ** 2 + (2 * z * grid) ** 2)
    assert_allclose(_ydata(mag, 0), 1 / den, rtol=1e-12)
    assert_allclose(_ydata(mag, 1), np.degrees(np.arctan2(2 * z * grid, 1 - grid**2)),
                    rtol=1e-12, atol=1e-12)
    assert_allclose(_ydata(interactive.unbalance(zeta=z)), grid**2 / den, rtol=1e-12)
    assert_allclose(_ydata(interactive.transmissibility(zeta=z)),
                    np.sqrt(1 + (2 * z * grid) ** 2) / den, rtol=1e-12)


def test_the_marker_sits_on_the_curve_at_the_slider_r():
    figure = interactive.magnification(zeta=0.25)
    figure.update(r=2.0)
    marker = figure.figure.axes[0].lines[1]
    assert list(marker.get_xdata()) == [2.0]
    assert marker.get_ydata()[0] == pytest.approx(1 / np.sqrt(9 + 1), rel=1e-12)
    assert figure.figure.axes[0].texts[0].get_text() == "ζ = 0.25, r = 2.00: X k/F0 = 0.316"


@pytest.mark.parametrize("make, values", [
    (interactive.free_response, {"zeta": 0.7, "v0": 1.0}),
    (interactive.free_response, {"x0": 0.01}),                       # the axes rescale
    (interactive.magnification, {"zeta": 0.05, "r": 0.5}),
    (interactive.transmissibility, {"zeta": 1.5, "r": 2.5}),
])
def test_a_blitted_redraw_is_the_figure_drawn_whole_at_the_same_values(make, values):
    moved = make()
    moved.update(zeta=0.5)
    moved.update(**values)
    fresh = make(**{**moved.values})
    assert np.abs(_pixels(moved.png()) - _pixels(fresh.png())).max() == 0


def test_a_slider_move_redraws_the_picture():
    pytest.importorskip("ipywidgets")
    figure = interactive.free_response()
    sliders, image = figure.widget().children
    names = [s.description for s in sliders.children]
    assert names == ["ζ", "x0", "v0"]
    before = image.value
    assert image.format == "png" and before == figure.png()
    sliders.children[0].value = 1.2
    assert figure.values["zeta"] == 1.2 and image.format == "jpeg"
    assert image.value[:3] == b"\xff\xd8\xff"                # a JPEG
    error = np.abs(_pixels(image.value) - _pixels(figure.png()))
    assert error.mean() < 1.0 and np.abs(_pixels(before) - _pixels(figure.png())).mean() > 1


@pytest.mark.parametrize("values, match", [
    ({"omega": 1.0}, r"no control named 'omega'; the controls are zeta, x0, v0"),
    ({"zeta": -0.1}, r"zeta must be a number in \[0.0, 3.0\], got -0.1"),
    ({"x0": "1"}, r"x0 must be a number in \[-2.0, 2.0\], got '1'"),
])
def test_update_refuses_unknown_controls_and_values_out_of_range(values, match):
    with pytest.raises(SymvibTypeError, match=match):
        interactive.free_response().update(**values)


def test_a_control_starts_inside_its_range():
    with pytest.raises(SymvibTypeError, match=r"control 'zeta': value 5 is outside \[0, 3\]"):
        Control("zeta", "ζ", 0, 3, 0.1, 5)


def test_in_a_kernel_with_widgets_the_bundle_holds_the_widget_and_the_picture(monkeypatch):
    """The widget view for live front ends; the PNG and the question's text for static ones."""
    pytest.importorskip("ipywidgets")
    monkeypatch.setattr(interactive, "_kernel_with_widgets", lambda: True)
    view = "application/vnd.jupyter.widget-view+json"
    bundle = Exercise("Write **x(t)**.", REFERENCE)._repr_mimebundle_()
    assert set(bundle) == {view, "text/markdown", "text/plain"}
    assert bundle["text/plain"] == "Write **x(t)**."
    bundle = interactive.transmissibility()._repr_mimebundle_()
    assert set(bundle) == {view, "image/png", "text/plain"}
    assert bundle["text/plain"] == "<InteractiveFigure: zeta = 0.2, r = 1>"
