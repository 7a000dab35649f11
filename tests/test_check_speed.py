"""symvib.check: the stages that cost are skipped or reused, never at a verdict's price (issue 17).

A wrong answer skips the simplification it cannot pass (sampling comes first;
simplification still runs when the difference may be a nonzero number, so an
offset is still named exactly); a worker keeps the values it computed; the
residual of the equation of motion is the sum of its terms' values.
"""

import mpmath
import sympy as sp

from symvib import t
from symvib.checking import compare as compare_module
from symvib.checking import diagnose as diagnose_module
from symvib.checking import domain
from symvib.checking.compare import compare
from symvib.checking.domain import Job

m = sp.Symbol("m", positive=True)


def _counting_exact(monkeypatch) -> list:
    """Replace the exact stage by one that records its calls and then does its work."""
    calls = []
    original = compare_module._exact

    def counted(a, b, seconds):
        calls.append((a, b))
        return original(a, b, seconds)

    monkeypatch.setattr(compare_module, "_exact", counted)
    return calls


def test_a_wrong_answer_is_not_simplified(monkeypatch):
    calls = _counting_exact(monkeypatch)
    outcome = compare(Job(sp.sin(m) + m**3, sp.cos(m**2), timeout=5))
    assert not outcome.equivalent and outcome.method == "numeric sampling"
    assert calls == []
    point = dict(outcome.point)
    value = (sp.sin(m) + m**3).subs(m, point["m"])
    assert abs(sp.N(value, 30) - outcome.candidate_value) < 1e-25


def test_a_constant_difference_is_still_simplified_and_named(monkeypatch):
    """sin² m against -cos² m differs by exactly 1 at every point: the exact stage says so."""
    calls = _counting_exact(monkeypatch)
    outcome = compare(Job(sp.sin(m)**2, -sp.cos(m)**2, timeout=5))
    assert len(calls) == 1
    assert (outcome.equivalent, outcome.method, outcome.diagnosis) == (False, "exact", "offset")
    assert "by the constant 1" in outcome.explanation


def test_a_right_answer_is_still_proved_exactly(monkeypatch):
    calls = _counting_exact(monkeypatch)
    outcome = compare(Job(sp.sin(m)**2 + sp.cos(m)**2, sp.Integer(1), timeout=5))
    assert (outcome.equivalent, outcome.method) == (True, "exact")
    assert len(calls) == 1


def test_values_are_kept_but_undefined_ones_are_not():
    domain._VALUES.clear()
    expr, point = sp.exp(m) / (m - 2), {m: sp.Rational(3, 2)}
    first = domain.evaluate(expr, point)
    with mpmath.workdps(50):
        assert abs(first - mpmath.mpf(-2) * mpmath.exp(mpmath.mpf(3) / 2)) < mpmath.mpf(10)**-38
    assert len(domain._VALUES) == 1
    assert domain.evaluate(expr, point) is first
    assert domain.evaluate(expr, point, 60) is not first        # other digits: computed anew
    assert domain.evaluate(expr, {m: sp.Integer(2)}) is None
    assert len(domain._VALUES) == 2


def test_residual_sum_keeps_a_cancellation_exact():
    with mpmath.workdps(60):
        huge = mpmath.mpf(10) ** 30
        values = [mpmath.mpc(huge), mpmath.mpc(-huge), mpmath.mpc(1, 2)]
    assert diagnose_module._sum(values, 40) == mpmath.mpc(1, 2)
    assert diagnose_module._sum(values + [None], 40) is None


def test_residual_of_the_equation_of_motion_from_its_terms():
    """x = cos(t + 1) satisfies x'' + x = 0 but not x(0) = 1; x = t² + cos t leaves 2 + t²."""
    x = sp.Function("x")
    ode = sp.Eq(x(t).diff(t, 2) + x(t), 0)
    job = dict(timeout=5, ode=ode, initial=(sp.Integer(1), sp.Integer(0)))
    shifted = compare(Job(sp.Eq(x(t), sp.cos(t + 1)), sp.Eq(x(t), sp.cos(t)), **job))
    assert shifted.diagnosis is not None
    assert "satisfies the equation of motion but not the initial condition x(0) = 1" in \
        shifted.explanation
    wrong = compare(Job(sp.Eq(x(t), t**2 + sp.cos(t)), sp.Eq(x(t), sp.cos(t)), **job))
    assert not wrong.equivalent
    assert "does not satisfy the equation of motion" in wrong.explanation
    assert "substituting it leaves t^2 + 2" in wrong.explanation
