"""Tests of the cheap exact stage of symvib._verify: responses proved on their coefficients.

Every acceptance is checked against an independent full substitution
(``sympy.checkodesol`` or the substituted residual, expanded), and every wrong
answer (a coefficient, a rate or a frequency off) must be refused: the stage
is a proof, not a sample.
"""

import pytest
import sympy as sp

import symvib._verify as verify
from symvib import SDOF, VerificationError, t
from symvib._verify import require_solution, solves, starts_at
from symvib.special import damped_cos, damped_sinc

m, c, k, F0, w = sp.symbols("m c k F_0 omega", positive=True)
x0, v0 = sp.symbols("x_0 v_0", real=True)
x = sp.Function("x")
root = sp.sqrt(4 * k * m - c**2)
UNDERDAMPED = sp.exp(-c * t / (2 * m)) * (x0 * sp.cos(root * t / (2 * m))
                                           + (2 * m * v0 + c * x0) / root * sp.sin(root * t / (2 * m)))
wn = sp.sqrt(k / m)
CRITICAL = (x0 + (v0 + wn * x0) * t) * sp.exp(-wn * t)
beta = sp.sqrt(c**2 - 4 * k * m)
OVERDAMPED = ((2 * m * v0 + (c + beta) * x0) / (2 * beta) * sp.exp((-c + beta) * t / (2 * m))
              - (2 * m * v0 + (c - beta) * x0) / (2 * beta) * sp.exp((-c - beta) * t / (2 * m)))
SIGMA = c / (2 * m)
STABLE = x0 * damped_cos(SIGMA, wn, t) + (v0 + SIGMA * x0) * damped_sinc(SIGMA, wn, t)


CASES = pytest.mark.parametrize("expr, damping", [
    (UNDERDAMPED, c), (CRITICAL, 2 * sp.sqrt(k * m)), (OVERDAMPED, c), (STABLE, c),
], ids=["underdamped", "critical", "overdamped", "stable"])


class _NoSimplify:
    """SymPy as seen by symvib._verify, with ``simplify`` and ``diff`` forbidden."""

    def __getattr__(self, name):
        if name in ("simplify", "diff"):
            raise AssertionError(f"{name} was called")
        return getattr(sp, name)


def _checkodesol(expr, damping=c):
    """The full substitution: m x'' + c x' + k x = 0, the residual expanded (or over one
    denominator) to zero, else by SymPy's checkodesol."""
    velocity = expr.diff(t)
    residual = sp.expand(m * velocity.diff(t) + damping * velocity + k * expr)
    if residual == 0 or sp.cancel(residual) == 0:
        return True
    ode = sp.Eq(m * x(t).diff(t, 2) + damping * x(t).diff(t) + k * x(t), 0)
    return sp.checkodesol(ode, sp.Eq(x(t), expr), solve_for_func=False)[0]


@CASES
def test_free_responses_are_proved_without_simplify(monkeypatch, expr, damping):
    """Eqs. 25, 27, 28 and the stable form: proved on the coefficients, and SymPy agrees."""
    monkeypatch.setattr(verify, "sp", _NoSimplify())
    assert solves(expr, (k, damping, m))
    assert starts_at(expr, x0, v0)
    require_solution(expr, (k, damping, m), x0=x0, v0=v0, what="free response")
    monkeypatch.undo()
    if expr is not STABLE:                      # checkodesol cannot differentiate damped_cos
        assert _checkodesol(expr, damping)


@CASES
def test_wrong_answers_are_never_proved(expr, damping):
    """A wrong rate, frequency or coefficient is refused; so are wrong initial values."""
    for bad in (expr.xreplace({m: 2 * m}), expr * (1 + t), expr + sp.exp(-t),
                expr.xreplace({k: k + 1})):
        assert not solves(bad, (k, damping, m))
    assert solves(expr.subs(x0, x0 + 1), (k, damping, m))              # another solution ...
    assert not starts_at(expr.subs(x0, x0 + 1), x0, v0)               # ... from elsewhere
    assert not starts_at(expr, x0 + 1, v0) and not starts_at(expr, x0, 2 * v0)


def test_require_solution_names_what_fails():
    """The equation, x(0) or x'(0): each failure raises VerificationError naming it."""
    with pytest.raises(VerificationError, match=r"free in the equation of motion: the residual"):
        require_solution(UNDERDAMPED.xreplace({m: 2 * m}), (k, c, m), what="free")
    with pytest.raises(VerificationError, match=r"free at x\(0\): the residual .* is not zero"):
        require_solution(UNDERDAMPED, (k, c, m), x0=x0 + 1, v0=v0, what="free")
    with pytest.raises(VerificationError, match=r"free at x'\(0\): the residual .* is not zero"):
        require_solution(UNDERDAMPED, (k, c, m), x0=x0, v0=v0 + 1, what="free")


def test_the_harmonic_steady_state_is_proved():
    """X sin(ωt − φ), Eqs. 30-32: m x'' + c x' + k x = F0 sin ωt on the coefficients."""
    amplitude = F0 / sp.sqrt((k - m * w**2) ** 2 + (c * w) ** 2)
    particular = amplitude * sp.sin(w * t - sp.atan2(c * w, k - m * w**2))
    assert solves(particular, (k, c, m), F0 * sp.sin(w * t))
    assert not solves(particular, (k, c, m), F0 * sp.cos(w * t))
    assert not solves(2 * particular, (k, c, m), F0 * sp.sin(w * t))
    residual = m * particular.diff(t, 2) + c * particular.diff(t) + k * particular
    assert sp.simplify(sp.expand_trig(residual) - F0 * sp.sin(w * t)) == 0


def test_square_roots_in_any_power_and_the_imaginary_unit():
    """√D, 1/√D, D^{3/2} are one variable r with r² = D; i is a root of −1."""
    d = 4 * k * m - c**2
    assert verify._structure_vanishes(sp.exp(-t) * (sp.sqrt(d) ** 3 / d - 1 / sp.sqrt(d) * d))
    assert verify._structure_vanishes(sp.exp(sp.I * w * t) * (sp.I**2 + 1))
    assert not verify._structure_vanishes(sp.exp(-t) * (sp.sqrt(d) - sp.sqrt(d + 1)))


def test_what_is_not_recognised_falls_back_to_the_full_check():
    """sinc, a product of sinusoids, a float: not proved here, still proved (or refused) in full."""
    for expr in (sp.sin(w * t) * sp.cos(w * t), sp.sinc(w * t), sp.Float(0.5) * sp.sin(wn * t)):
        assert not solves(expr, (k, 0, m))
    require_solution(sp.sin(wn * t) * sp.cos(wn * t), (4 * k, 0, m), what="double angle")
    with pytest.raises(VerificationError, match="double angle in the equation of motion"):
        require_solution(sp.sin(wn * t) * sp.cos(wn * t), (k, 0, m), what="double angle")


def test_sdof_responses_use_the_cheap_stage(monkeypatch):
    """SDOF.free_response and .response are verified without simplify on the residual."""
    monkeypatch.setattr(verify, "sp", _NoSimplify())
    free = SDOF(m, c, k).free_response(x0, v0, case="underdamped").rhs
    total = SDOF(m, c, k, F0 * sp.sin(w * t)).response(x0, v0, case="underdamped").rhs
    monkeypatch.undo()
    assert _checkodesol(free)
    # the total in full at exact numbers (checkodesol of the symbolic one takes minutes, and
    # of this one a minute): substituted into 2 x'' + 3/5 x' + 7 x = 3 sin(5t/3) and the
    # residual expanded (sin(5t/3 - atan(9/13)) into sin, cos of 5t/3) to exactly 0
    values = {m: 2, c: sp.Rational(3, 5), k: 7, F0: 3, w: sp.Rational(5, 3)}
    number = total.subs(values)
    residual = (2 * number.diff(t, 2) + sp.Rational(3, 5) * number.diff(t) + 7 * number
                - 3 * sp.sin(sp.Rational(5, 3) * t))
    assert sp.expand(sp.expand_trig(residual)) == 0 or sp.simplify(residual) == 0
    assert sp.simplify(number.subs(t, 0) - x0) == 0
    assert sp.simplify(number.diff(t).subs(t, 0) - v0) == 0
