"""Rich display in Jupyter (issue 7): every public result object shows itself as LaTeX.

Exact strings for the objects whose ``_repr_latex_`` lives beside them here
(the model SDOF, Eq. 15; harmonic motion, Eqs. 1-2; the worked example's
exact-peak reading, Fig. 11; base excitation), and for every public result
object a well-formed ``$...$`` that Jupyter renders as math.
"""

from functools import cache

import pytest
import sympy as sp

import symvib
from symvib import SDOF, BaseExcitation, models
from symvib.derivation import derive
from symvib.harmonic import HarmonicMotion

m, c, k, M, e, F0, A, w, Y = sp.symbols("m c k M e F_0 A omega Y", positive=True)


@pytest.mark.parametrize("model, expected", [
    (SDOF(m, c, k), r"m \ddot{x} + c \dot{x} + k x = 0"),                                 # Eq. 16
    (SDOF(m, 0, k), r"m \ddot{x} + k x = 0"),                                              # Eq. 6
    (SDOF(M - m, c, k), r"\left(M - m\right) \ddot{x} + c \dot{x} + k x = 0"),
    (SDOF(1, 2, 0), r"\ddot{x} + 2 \dot{x} = 0"),
    (SDOF(2, 0, sp.Rational(1, 2), 3), r"2 \ddot{x} + \frac{1}{2} x = 3"),
    (models.forced().sdof(),                                                               # Eq. 29
     r"m \ddot{x} + c \dot{x} + k x = F_{0} \sin{\left(\omega t \right)}"),
    (models.unbalance().sdof(),                                                            # Eq. 37
     r"M \ddot{x} + c \dot{x} + k x = e m \omega^{2} \sin{\left(\omega t \right)}"),
    (SDOF(m, c, k, coordinate=symvib.coordinate("y")), r"m \ddot{y} + c \dot{y} + k y = 0"),
])
def test_sdof_shows_its_equation_of_motion(model, expected):
    """SDOF displays m ẍ + c ẋ + k x = F(t) in the textbook's order (Eq. 15)."""
    assert model._repr_latex_() == f"$\\displaystyle {expected}$"


def test_harmonic_motion_shows_displacement_and_period():
    """x = A sin ωt and τ = 2π/ω (Eqs. 1-2)."""
    assert HarmonicMotion(A, w)._repr_latex_() == (
        r"$\displaystyle x = A \sin{\left(\omega t \right)},\quad \tau = \frac{2 \pi}{\omega}$")


def test_unbalance_reading_shows_both_readings_with_decimals():
    """The worked example (Fig. 11): exact ζ with its decimal value beside the reading at
    r = 1 of the lecture note, 1/15."""
    shown = symvib.damping_ratio_from_unbalance(0.60, 0.08, exact_peak=True)._repr_latex_()
    assert shown.startswith(r"$\displaystyle \zeta = \frac{- \sqrt{195} + \sqrt{255}}{30}"
                            r" \approx 0.06682,\quad \zeta_{r = 1} = \frac{1}{15},")
    assert r"\approx 0.00224" in shown and r"r_{\text{peak}} = " in shown


def test_base_excitation_shows_its_equation_and_response():
    system = BaseExcitation(m, c, k, Y, w)
    assert system._repr_latex_() == (
        r"$\displaystyle m \ddot{x} = - c \left(\dot{x} - \dot{y}\right) - k \left(x - y\right),"
        r"\quad y = Y \sin{\left(\omega t \right)}$")
    motion = BaseExcitation(1, 0, 4, 1, 1).relative_motion()
    assert motion._repr_latex_() == (
        r"$\displaystyle \frac{\sin{\left(t \right)}}{3},\quad \text{amplitude} = \frac{1}{3},"
        r"\quad \phi = 0$")


def _balanced(text: str) -> bool:
    depth = 0
    plain = text.replace(r"\{", "").replace(r"\}", "")
    for char in plain:
        depth += {"{": 1, "}": -1}.get(char, 0)
        if depth < 0:
            return False
    return depth == 0


@cache
def _results():
    forced = models.forced().sdof()
    steady = forced.steady_state()
    from symvib.checking import check

    return {
        "SDOF": forced,
        "HarmonicMotion": HarmonicMotion(A, w),
        "Derivation": derive(SDOF(1, 1, 4), x0=1, v0=0),
        "SteadyState": steady,
        "HarmonicResponse": steady.components[0],
        "NondimensionalForm": forced.nondimensional_steady_state(),
        "ResonancePeak": symvib.magnification_peak(sp.Rational(1, 10)),
        "UnbalancePeakReading": symvib.damping_ratio_from_unbalance(0.6, 0.08, exact_peak=True),
        "BaseExcitation": BaseExcitation(m, c, k, Y, w),
        "BaseExcitationResponse": BaseExcitation(m, c, k, Y, w).absolute_motion(),
        "Evaluator": symvib.evaluator(SDOF(1, 1, 4).free_response(1, 0), ["t"]),
        "Verdict": check("sqrt(k/m)", SDOF(m, c, k).natural_frequency),
    }


RESULTS = ["SDOF", "HarmonicMotion", "Derivation", "SteadyState", "HarmonicResponse",
           "NondimensionalForm", "ResonancePeak", "UnbalancePeakReading", "BaseExcitation",
           "BaseExcitationResponse", "Evaluator", "Verdict"]


def test_the_table_names_every_result():
    assert sorted(_results()) == sorted(RESULTS)


@pytest.mark.parametrize("name", RESULTS)
def test_every_result_object_shows_itself_as_latex(name):
    """What Jupyter renders: one ``$\\displaystyle ...$`` with balanced braces."""
    shown = _results()[name]._repr_latex_()
    assert shown.startswith("$\\displaystyle ") and shown.endswith("$")
    assert shown.count("$") == 2
    assert _balanced(shown)


def test_derivation_latex_has_no_labels_to_collide():
    """A page of two derivations (or one shown twice) is one MathJax document: no \\label."""
    shown = derive(models.undamped())._repr_latex_()
    assert "\\label" not in shown
    assert shown.startswith("$\\displaystyle \\begin{aligned}") and shown.endswith("\\end{aligned}$")
    assert "\\label{eq:step1}" in derive(models.undamped()).to_latex()    # pdflatex keeps them


def test_free_body_step_and_check_results_show_latex():
    """FreeBody (Newton, Eq. 6), a derivation Step, StepsVerdict and Counterexample display as math."""
    body = models.undamped()
    assert body._repr_latex_() == r"$\displaystyle m \ddot{x} = g m - k \left(\Delta + x\right)$"
    step = derive(body)[2]
    assert step._repr_latex_() == r"$\displaystyle \Delta = \frac{g m}{k}$"
    steps = symvib.check_steps(["m*s^2 + c*s + k = 0", "s^2 + c/m*s - k/m = 0"])
    shown = steps._repr_latex_()
    assert shown.startswith(r"$\displaystyle \begin{array}{rll} 1.\ &") and "does not follow" in shown
    verdict = symvib.check("2*x", "3*x")
    point = verdict.counterexample._repr_latex_()
    assert point.startswith("$\\displaystyle x = ") and "\\text{yours }" in point
