"""The named mistakes of issue 14 item 5: factors on pure numbers, precedence, units, angles.

Each answer below is wrong by the factor named; the numbers are worked by hand:
ωn = sqrt(800/2) = 20 rad/s (Eq. 7), so fn = 20/(2π) = 3.183 Hz (Eq. 12);
sqrt(9.81/0.002) = 70.04 rad/s, 70.04/(2π) = 11.15, 2π·70.04 = 440.0.
"""

import pytest

from symvib import check

CASES = [
    # precedence: a/2*pi is (a/2)·π, π² times a/(2π)
    ("sqrt(k/m)/2*pi", "sqrt(k/m)/(2*pi)", "precedence", "order of operations"),
    ("1/2*pi*sqrt(k/m)", "sqrt(k/m)/(2*pi)", "precedence", "order of operations"),
    ("k/m*c", "k/(m*c)", "precedence", "a/(b*d)"),
    ("c/2*sqrt(k*m)", "c/(2*sqrt(k*m))", "precedence", "order of operations"),
    # Hz and rad/s, on numbers and on symbols
    ("11.1", "sqrt(9.81/0.002)", "Hz for rad/s", "1/(2π) times"),
    ("440", "sqrt(9.81/0.002)", "rad/s for Hz", "2π times"),
    ("62.8", "10", "rad/s for Hz", "2π times"),
    ("3.183", "20", "Hz for rad/s", "1/(2π) times"),
    ("sqrt(k/m)", "sqrt(k/m)/(2*pi)", "rad/s for Hz", "2π times"),
    # degrees, g, powers of ten, plain factors
    ("14.93", "atan2(160, 600)", "degrees for radians", "180/π times"),
    ("57.3*x", "x", "degrees for radians", "180/π times"),
    ("9.81*m", "m", "g factor", "g = 9.81"),
    ("196.2", "20", "g factor", "g = 9.81"),
    ("200.0", "20", "power of ten", "times 10^1"),
    ("0.02", "20", "power of ten", "divided by 10^3"),
    ("10", "20", "constant factor", "1/2 times"),
    ("-20.0", "20", "sign", "negative of the reference"),
    # ωn for ωd on a number, with the model's ζ = 1/5: ωd = 20 sqrt(0.96) = 19.60
    ("20.0", "20*sqrt(1 - (1/5)^2)", "omega_n for omega_d", "ωn where the damped"),
    # a missing factor, the arguments of atan2
    ("omega_n", "omega_n*sqrt(1 - zeta^2)", "factor", "missing the factor √(1 - ζ^2)"),
    ("atan2(1 - r^2, 2*zeta*r)", "atan2(2*zeta*r, 1 - r^2)", "atan2 arguments", "swapped"),
]


@pytest.mark.parametrize("candidate, reference, tag, phrase", CASES,
                         ids=[f"{c[2]}: {c[0]}" for c in CASES])
def test_the_mistake_is_named(candidate, reference, tag, phrase):
    options = {"definitions": {"zeta": "1/5"}} if tag == "omega_n for omega_d" else {}
    verdict = check(candidate, reference, **options)
    assert verdict.equivalent is False
    assert verdict.diagnosis == tag, verdict.explanation
    assert phrase in verdict.explanation


@pytest.mark.parametrize("candidate, reference", [
    ("11.15", "sqrt(9.81/0.002)/(2*pi)"), ("440.0", "2*pi*sqrt(9.81/0.002)"),
    ("sqrt(k/m)/(2*pi)", "sqrt(k/m)/2/pi"), ("0.5*sqrt(k/m)/pi", "sqrt(k/m)/(2*pi)"),
])
def test_the_same_numbers_written_right_are_accepted(candidate, reference):
    assert check(candidate, reference).equivalent


def test_a_truncated_decimal_is_not_a_factor_mistake():
    """9.16 for 2 sqrt(21) = 9.165: outside its rounding, and no factor is claimed."""
    verdict = check("9.16", "2*sqrt(21)")
    assert verdict.equivalent is False and verdict.diagnosis is None
    assert "more than the rounding of the decimals you typed allows" in verdict.explanation


def test_the_residual_shown_does_not_depend_on_the_machine_speed(monkeypatch):
    """Eq. 26 written with ωn for ωd leaves a residual in the equation of motion. SymPy's
    simplify has half a second for it; where it does not finish (a busy machine: lesson 6
    showed the residual in some runs and not in others), the tidied form is shown, and for
    this residual it is the same text."""
    import sympy as sp

    from symvib import omega_n, t, zeta
    from symvib.checking import diagnose
    from symvib.checking.budget import OutOfTime

    x0 = sp.Symbol("x_0", real=True)
    wrong = sp.exp(-zeta * omega_n * t) * (x0 * sp.cos(omega_n * t)
                                           + zeta * x0 / sp.sqrt(1 - zeta**2) * sp.sin(omega_n * t))
    residual = wrong.diff(t, 2) + 2 * zeta * omega_n * wrong.diff(t) + omega_n**2 * wrong
    simplified = diagnose._short(residual)
    assert simplified == ("-ωn^2 x0 ζ^2 (ζ sin(ωn t) + √(1 - ζ^2) cos(ωn t)) exp(-ωn t ζ)"
                          "/√(1 - ζ^2)")

    def out_of_time(expr):
        raise OutOfTime

    monkeypatch.setattr(sp, "simplify", out_of_time)
    assert diagnose._short(residual) == simplified
    monkeypatch.undo()
    assert sp.expand(residual - diagnose._tidied(residual)) == 0     # an identity, exactly
