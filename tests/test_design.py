"""solve_design: textbook design problems solved for their admissible unknown, each
checked against an answer derived here independently (by hand, or by mpmath and
scipy at a stated tolerance), and every refusal with its message."""

import math
import threading
import time

import mpmath
import pytest
import scipy.optimize
import sympy as sp

from symvib import (
    SDOF,
    FreeBody,
    ModelError,
    SymvibTypeError,
    VerificationError,
    coordinate,
    damping_ratio_from_decrement,
    displacement_transmissibility,
    logarithmic_decrement,
    magnification_factor,
    spring,
    stiffness,
)
from symvib.design import (
    DIGITS,
    IndeterminateSolutionError,
    NoSolutionError,
    solve_design,
)

m, w, k, k1, k2 = sp.symbols("m omega k k1 k2", positive=True)
r, x, zeta, wn = sp.symbols("r x zeta omega_n", positive=True)
a = sp.Symbol("a", positive=True)


# --- (a) the isolator for a transmissibility of 0.1 ------------------------------


def test_isolator_stiffness_for_a_transmissibility_of_one_tenth():
    """Undamped: T = 1/|1 - r²| = 0.1 has r² = 11 or r² = -9; only r² = 11 (r > √2,
    where T < 1) is a real positive r, so k = m ω²/11 (k = -m ω²/9 is refused)."""
    T = displacement_transmissibility(w / sp.sqrt(k / m), 0)
    (solution,) = solve_design(sp.Eq(T, 0.1), k)
    assert solution == m * w**2 / 11
    ratio = w / sp.sqrt(solution / m)
    assert ratio == sp.sqrt(11) and ratio > sp.sqrt(2)


def test_isolator_for_a_30_hz_machine_of_10_kg():
    T = displacement_transmissibility(60 * sp.pi / sp.sqrt(k / 10), 0)
    (solution,) = solve_design(sp.Eq(T, 0.1), k)
    assert solution == 36000 * sp.pi**2 / 11
    assert abs(float(solution) - 10 * (2 * mpmath.pi * 30) ** 2 / 11) < 1e-9


def test_frequency_ratio_for_a_transmissibility_of_one_tenth():
    (solution,) = solve_design(sp.Eq(displacement_transmissibility(r, 0), 0.1), r)
    assert solution == sp.sqrt(11)


def test_isolator_outside_the_interval_lists_each_rejected_root():
    """Asking for k > m ω²/2 (r < √2, where T > 1) leaves no isolator.

    T = 1/(|1 − r|(1 + r)) with the exact detuning: the branch 1 − r ≥ 0 gives
    r² = −9, where |1 − r| is not 1 − r, so only k = m ω²/11 is a root to reject.
    """
    T = displacement_transmissibility(w / sp.sqrt(k / m), 0)
    with pytest.raises(NoSolutionError, match=(
            r"no admissible solution of .* for k: k = m\*omega\*\*2/11: below the interval "
            r"\[m\*omega\*\*2/2, oo\]")) as raised:
        solve_design(sp.Eq(T, 0.1), k, interval=(m * w**2 / 2, sp.oo))
    assert [value for value, _ in raised.value.rejected] == [m * w**2 / 11]


# --- (b) ζ from a measured decay --------------------------------------------------


def test_damping_ratio_from_the_amplitude_ratio_over_five_cycles():
    """Peaks 10 mm then 2.5 mm five cycles later: δ = ln(4)/5 = 2πζ/sqrt(1 - ζ²) (Eq. 26),
    so ζ = δ/sqrt(4π² + δ²)."""
    delta = logarithmic_decrement(10, 2.5, cycles=5)
    (solution,) = solve_design(sp.Eq(delta, 2 * sp.pi * zeta / sp.sqrt(1 - zeta**2)), zeta)
    by_hand = (sp.log(4) / 5) / sp.sqrt(4 * sp.pi**2 + (sp.log(4) / 5) ** 2)
    assert sp.simplify(solution - by_hand) == 0
    assert sp.simplify(solution - damping_ratio_from_decrement(delta)) == 0
    with mpmath.workdps(40):
        numeric = mpmath.findroot(
            lambda z: 2 * mpmath.pi * z / mpmath.sqrt(1 - z**2) - mpmath.log(4) / 5, 0.05)
        assert abs(mpmath.mpf(str(sp.N(solution, 40))) - numeric) < mpmath.mpf(10) ** -35


# --- (c) ωn from a measured damped period -------------------------------------------


def test_natural_frequency_from_the_damped_period():
    """τd = 2π/ωd = 0.5 s with ζ = 0.2 (Eq. 25): ωn = 2π/(τd sqrt(1 - ζ²)) = 5√6 π/3."""
    model = SDOF(1, 2 * sp.Rational(1, 5) * wn, wn**2)
    (solution,) = solve_design(sp.Eq(2 * sp.pi / model.damped_frequency, 0.5), wn)
    by_hand = 2 * sp.pi / (sp.Rational(1, 2) * sp.sqrt(1 - sp.Rational(1, 25)))
    assert sp.simplify(solution - by_hand) == 0
    assert sp.simplify(solution - 5 * sp.sqrt(6) * sp.pi / 3) == 0


def test_natural_frequency_from_the_damped_period_with_symbolic_zeta_is_undecided():
    """With ζ only known positive, sqrt(1 - ζ²) may be imaginary: the root is not
    returned as if it were admissible."""
    tau = sp.Symbol("tau_d", positive=True)
    with pytest.raises(IndeterminateSolutionError, match=(
            r"cannot decide which solutions .* for omega_n are admissible: omega_n = "
            r"2\*pi/\(tau_d\*sqrt\(1 - zeta\*\*2\)\): is it real\?")) as raised:
        solve_design(sp.Eq(tau, 2 * sp.pi / (wn * sp.sqrt(1 - zeta**2))), wn)
    assert raised.value.solutions == ()
    assert len(raised.value.undecided) == 1


# --- (d) the series spring that halves fn ---------------------------------------------


@pytest.mark.parametrize(("first", "expected"), [(k1, k1 / 3), (3000, 1000), (1.5, 0.5)])
def test_a_series_spring_that_halves_the_natural_frequency(first, expected):
    x_ = coordinate("x")
    alone = FreeBody(m, x_, [spring(first, x_)]).sdof().natural_frequency
    both = FreeBody(m, x_, [spring(stiffness.series(first, k2), x_)]).sdof().natural_frequency
    (solution,) = solve_design(sp.Eq(both, alone / 2), k2)
    assert sp.simplify(solution - sp.nsimplify(expected)) == 0


# --- (e) two admissible frequency ratios --------------------------------------------


def test_magnification_factor_of_three_has_two_admissible_ratios_in_order():
    """Xk/F0 = 3 at ζ = 0.1 (Eq. 35): with u = r², (1 - u)² + 0.04 u = 1/9, so
    u² - 1.96 u + 8/9 = 0, two positive u below and above resonance; both returned."""
    solutions = solve_design(sp.Eq(magnification_factor(r, 0.1), 3), r)
    b, c = sp.Rational(196, 100), sp.Rational(8, 9)
    low = sp.sqrt((b - sp.sqrt(b**2 - 4 * c)) / 2)
    high = sp.sqrt((b + sp.sqrt(b**2 - 4 * c)) / 2)
    assert len(solutions) == 2
    assert sp.simplify(solutions[0] - low) == 0 and sp.simplify(solutions[1] - high) == 0
    assert solutions[0] < 1 < solutions[1]


def test_magnification_factor_above_the_peak_has_no_solution():
    """The peak of Eq. 35 at ζ = 0.1 is 1/(2ζ sqrt(1 - ζ²)) ≈ 5.03 < 6."""
    with pytest.raises(NoSolutionError, match=r"no admissible solution .* for r: "):
        solve_design(sp.Eq(magnification_factor(r, 0.1), 6), r)


# --- (f) transcendental conditions, by mpmath ------------------------------------------


def test_rod_with_a_tip_mass_fundamental_frequency_equation():
    """A fixed-free rod with a tip mass M: x tan x = m_rod/M with x = ω l/c (here 1/2).
    One root in (0, 3); the sign change across the pole at π/2 is no root."""
    (solution,) = solve_design(sp.Eq(x * sp.tan(x), 0.5), x, interval=(0, 3))
    assert isinstance(solution, sp.Float) and solution._prec >= 99
    reference = scipy.optimize.brentq(lambda v: v * math.tan(v) - 0.5, 1e-9, 1.5, xtol=1e-15)
    assert abs(float(solution) - reference) < 1e-14
    with mpmath.workdps(40):
        accurate = mpmath.findroot(lambda v: v * mpmath.tan(v) - mpmath.mpf(1) / 2, 0.65)
        assert abs(mpmath.mpf(str(solution)) - accurate) < mpmath.mpf(10) ** -(DIGITS - 1)


def test_rod_with_a_tip_mass_three_roots_ascending():
    solutions = solve_design(sp.Eq(x * sp.tan(x), 0.5), x, interval=(0, 7))
    brackets = [(1e-9, 1.5), (3.2, 4.7), (6.3, 7.8)]
    references = [scipy.optimize.brentq(lambda v: v * math.tan(v) - 0.5, lo, hi, xtol=1e-15)
                  for lo, hi in brackets]
    assert len(solutions) == 3 and list(solutions) == sorted(solutions)
    for solution, reference in zip(solutions, references):
        assert abs(float(solution) - reference) < 1e-13 * reference


def test_critically_damped_settling_to_two_percent():
    """x/x0 = (1 + u) e^(-u), u = ωn t, for the critically damped release from rest
    (Eq. 27); it falls to 2% at u = -1 - W₋₁(-1/(50 e)) (Lambert W)."""
    u = sp.Symbol("u", positive=True)
    (solution,) = solve_design(sp.Eq((1 + u) * sp.exp(-u), 0.02), u, interval=(0, 50))
    with mpmath.workdps(40):
        lambert = -1 - mpmath.lambertw(-1 / (50 * mpmath.e), -1).real
        assert abs(mpmath.mpf(str(solution)) - lambert) < mpmath.mpf(10) ** -(DIGITS - 2)


def test_a_close_pair_of_roots_within_one_sample_step_is_found():
    """(x tan x - 1/2)² = 10⁻⁶ has two roots 0.0011 apart, closer than the sampling step."""
    solutions = solve_design(sp.Eq((x * sp.tan(x) - sp.Rational(1, 2)) ** 2,
                                   sp.Rational(1, 10**6)), x, interval=(0, 1.5))
    references = [scipy.optimize.brentq(lambda v, s=s: v * math.tan(v) - 0.5 - s,
                                        0.5, 0.8, xtol=1e-15) for s in (-1e-3, 1e-3)]
    assert len(solutions) == 2
    for solution, reference in zip(solutions, references):
        assert abs(float(solution) - reference) < 1e-14


def test_a_root_where_the_condition_touches_zero_is_found():
    solutions = solve_design((x * sp.tan(x) - sp.Rational(1, 2)) ** 2, x, interval=(0, 1.5))
    with mpmath.workdps(40):
        reference = mpmath.findroot(lambda v: v * mpmath.tan(v) - mpmath.mpf(1) / 2, 0.65)
        assert len(solutions) == 1
        assert abs(mpmath.mpf(str(solutions[0])) - reference) < mpmath.mpf(10) ** -(DIGITS - 2)


def test_a_pole_is_rejected_and_reported():
    """tan x + x e^(-x) changes sign on (1, 2) only across the pole at π/2."""
    with pytest.raises(NoSolutionError, match=(
            r"no root in \[1\.0, 2\.0\] \(sampled at 1001 points\); rejected: x = 1\.5707963"
            r"\d*: a sign change without a root \(a discontinuity\)")):
        solve_design(sp.tan(x) + x * sp.exp(-x), x, interval=(1, 2))


def test_no_numeric_root_in_the_interval():
    with pytest.raises(NoSolutionError, match=r"no admissible solution of x\*tan\(x\) \+ 1 = 0 "
                                              r"for x: no root in \[1\.0, 1\.5\]"):
        solve_design(x * sp.tan(x) + 1, x, interval=(1, 1.5))


def test_a_periodic_condition_within_an_interval_is_exact():
    assert solve_design(sp.sin(x) - sp.Rational(1, 2), x, interval=(0, 10)) == (
        sp.pi / 6, 5 * sp.pi / 6, 13 * sp.pi / 6, 17 * sp.pi / 6)


# --- admissibility: sign, integrality, order ---------------------------------------


def test_the_unknowns_sign_decides():
    y = sp.Symbol("y", nonnegative=True)
    assert solve_design(y**2 - y, y) == (0, 1)
    assert solve_design(x**2 - x, x) == (1,)
    z = sp.Symbol("z", real=True)
    assert solve_design(z**2 - 1, z) == (-1, 1)
    v = sp.Symbol("v", negative=True)
    assert solve_design(v**2 - 1, v) == (-1,)


def test_symbolic_solutions_in_ascending_order():
    assert solve_design(x**2 - 3 * a * x + 2 * a**2, x) == (a, 2 * a)


def test_an_integer_unknown():
    count = sp.Symbol("n", integer=True, positive=True)
    assert solve_design(sp.Eq(count**2, 9), count) == (3,)
    with pytest.raises(NoSolutionError, match=r"n = 3/2: not integer \(n is declared integer\)"):
        solve_design(2 * count - 3, count)
    with pytest.raises(SymvibTypeError, match=r"the design condition evaluated to False before "
                                              r"it could be solved for n .* pass lhs - rhs"):
        solve_design(sp.Eq(2 * count, 3), count)


def test_a_high_degree_polynomial_with_numbers_is_exact():
    (solution,) = solve_design(x**9 - x - 1, x)
    assert solution == sp.CRootOf(x**9 - x - 1, 0)


def test_complex_roots_are_listed_as_rejected():
    y = sp.Symbol("y", real=True)
    with pytest.raises(NoSolutionError, match=r"for y: y = -I: complex; y = I: complex$") as raised:
        solve_design(y**2 + 1, y)
    assert raised.value.rejected == ((-sp.I, "complex"), (sp.I, "complex"))


def test_a_negative_root_is_refused():
    with pytest.raises(NoSolutionError, match=r"^no admissible solution of x \+ 1 = 0 for x: "
                                              r"x = -1: not positive \(x is declared positive\)$"):
        solve_design(x + 1, x)


def test_no_real_root_in_an_interval():
    with pytest.raises(NoSolutionError, match=r"tan\(x\) = 0 for x: it has no root in \[1, 2\]"):
        solve_design(sp.tan(x), x, interval=(1, 2))


@pytest.mark.parametrize(("parameter", "question"), [
    (sp.Symbol("b"), "is it real"), (sp.Symbol("b", real=True, nonzero=True), "is it positive")])
def test_an_undecidable_root_is_named(parameter, question):
    with pytest.raises(IndeterminateSolutionError, match=rf"x = 1/b: {question}\?"):
        solve_design(parameter * x - 1, x)


def test_an_undecided_root_beside_a_proven_one():
    b = sp.Symbol("b", real=True)
    with pytest.raises(IndeterminateSolutionError, match=r"x = b: is it positive\?.*"
                                                         r"admissible: 1") as raised:
        solve_design((x - 1) * (x - b), x)
    assert raised.value.solutions == (1,)


def test_a_root_at_a_possible_pole_is_undecided():
    """(x - a)/(x - b) = 0 has the root a only if a differs from b."""
    b = sp.Symbol("b", positive=True)
    with pytest.raises(IndeterminateSolutionError, match=r"x = a: is it other than b, where the "
                                                         r"condition is undefined\?"):
        solve_design((x - a) / (x - b), x)
    assert solve_design((x - a) / (x - 2 * a), x) == (a,)


def test_interval_bounds_with_symbols():
    assert solve_design(x**2 - 3 * a * x + 2 * a**2, x, interval=(sp.Rational(3, 2) * a, sp.oo)
                        ) == (2 * a,)


# --- refusals ------------------------------------------------------------------------


def test_the_unknown_must_be_a_symbol():
    with pytest.raises(SymvibTypeError, match="unknown must be a SymPy Symbol"):
        solve_design(x - 1, "x")


def test_the_condition_must_involve_the_unknown():
    with pytest.raises(ModelError, match="the design condition a - 1 = 0 does not involve "
                                         "the unknown x"):
        solve_design(a - 1, x)


def test_a_condition_that_evaluated_to_a_boolean():
    with pytest.raises(SymvibTypeError, match="the design condition evaluated to True"):
        solve_design(sp.Eq(x, x), x)


def test_an_inequality_is_not_a_condition():
    with pytest.raises(SymvibTypeError, match="the design condition must be a number or a "
                                              "SymPy expression"):
        solve_design(x < 1, x)


def test_a_condition_that_holds_on_an_interval():
    y = sp.Symbol("y", real=True)
    with pytest.raises(ModelError, match=r"holds for every y in Interval\(0, oo\): it does "
                                         r"not fix y"):
        solve_design(sp.Abs(y) - y, y)


def test_infinitely_many_solutions_need_an_interval():
    with pytest.raises(ModelError, match=r"has infinitely many solutions .*; give "
                                         r"interval=\(low, high\)"):
        solve_design(sp.sin(x) - sp.Rational(1, 2), x)


def test_the_numeric_route_needs_a_finite_interval():
    with pytest.raises(ModelError, match=r"cannot solve the design condition x\*exp\(x\) - 1 = 0 "
                                         r"for x exactly; a numeric search needs a finite "
                                         r"interval=\(low, high\) of numbers, got \[0, oo\]"):
        solve_design(x * sp.exp(x) - 1, x)


def test_the_numeric_route_needs_numbers():
    with pytest.raises(ModelError, match="a numeric search needs numbers for a"):
        solve_design(a * x * sp.exp(x) - 1, x, interval=(0, 1))


def test_a_symbolic_polynomial_beyond_the_degree_limit_is_not_attempted_exactly():
    with pytest.raises(ModelError, match="cannot solve the design condition a\\*x\\*\\*9 - 1 = 0 "
                                         "for x exactly, and a numeric search needs numbers "
                                         "for a"):
        solve_design(a * x**9 - 1, x)


@pytest.mark.parametrize(("interval", "error", "message"), [
    ((2, 1), ModelError, r"interval must have low < high, got \(2, 1\)"),
    ((1, 1), ModelError, r"interval must have low < high, got \(1, 1\)"),
    ((1,), SymvibTypeError, r"interval must be a pair \(low, high\), got \(1,\)"),
    ("0..1", SymvibTypeError, r"interval must be a pair"),
    (("a", 1), SymvibTypeError, r"the interval's low end must be a number"),
    ((0, sp.I), ModelError, r"the interval's high end must be real, got I"),
])
def test_a_bad_interval(interval, error, message):
    with pytest.raises(error, match=message):
        solve_design(x - 1, x, interval=interval)


def test_an_infinite_float_bound_is_accepted():
    assert solve_design(x - 1, x, interval=(float("-inf"), float("inf"))) == (1,)


# --- verification and the time bound ---------------------------------------------------


def test_an_exact_solution_that_fails_substitution_is_never_returned(monkeypatch):
    monkeypatch.setattr(sp, "solveset", lambda *args, **kwargs: sp.FiniteSet(2))
    with pytest.raises(VerificationError, match=r"the solution x = 2 of sqrt\(x\) - 3 = 0"):
        solve_design(sp.sqrt(x) - 3, x)


def test_a_polynomial_root_that_fails_substitution_is_never_returned(monkeypatch):
    monkeypatch.setattr(sp, "real_roots", lambda *args, **kwargs: [sp.Integer(2)])
    with pytest.raises(VerificationError, match=r"the solution x = 2 of x\*\*5 - x - 1 = 0: "
                                                r"the residual 29\.0* is not zero"):
        solve_design(x**5 - x - 1, x)


def test_a_slow_exact_route_gives_way_to_the_numeric_one(monkeypatch):
    def slow(*args, **kwargs):
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:        # busy, as SymPy is: budgets count CPU time
            pass
        raise AssertionError("the time limit did not stop the exact route")

    monkeypatch.setattr(sp, "solveset", slow)
    (solution,) = solve_design(sp.sqrt(x) - 3, x, interval=(0, 20), time_limit=0.2)
    assert abs(solution - 9) < sp.Float(10) ** -(DIGITS - 2)


def test_off_the_main_thread_the_exact_route_still_runs():
    """Off the main thread budget() uses its watcher instead of SIGPROF: the exact route
    runs there too, and the answer is the same."""
    results = []
    condition = sp.Eq(magnification_factor(r, 0.1), 3)
    worker = threading.Thread(target=lambda: results.append(solve_design(condition, r)))
    worker.start()
    worker.join(timeout=120)
    assert not worker.is_alive()
    assert results == [solve_design(condition, r)]
