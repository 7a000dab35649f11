"""Named factors between an answer and its reference: 2π, g, 180/π, a power of ten, ...

Used by :mod:`symvib.checking.diagnose` for answers whose ratio to the reference
is one number -- pure numbers included, where there is only one point to
compare at. A factor is named when the answer is that factor times the
reference within the rounding of what the student typed, at every point:

* ``precedence``: the square of a number in the reference's denominator
  (``sqrt(k/m)/2*pi`` is (sqrt(k/m)/2)·π, π² times sqrt(k/m)/(2π));
* ``Hz for rad/s`` (1/(2π): f where ω belongs) and ``rad/s for Hz`` (2π);
* ``degrees for radians`` (180/π) and ``radians for degrees`` (π/180);
* ``g factor`` (g = 9.81 or 9.80665 m/s², or 1/g: a weight for a mass);
* ``omega_n for omega_d`` (1/sqrt(1 - ζ²)) and ``omega_d for omega_n`` (sqrt(1 - ζ²)),
  with a model's numeric ζ;
* ``power of ten`` (10^±1 ... 10^±9: a unit prefix, mm for m);
* ``constant factor`` (2, 1/2, 4, 1/4, π, 1/π, sqrt 2, 1/sqrt 2, ...).

Runs in the worker.
"""

from __future__ import annotations

import mpmath
import sympy as sp

__all__ = ["named_factor", "FACTOR_TAGS"]

#: The tags this module names (documented in :class:`symvib.checking.verdict.Verdict`).
FACTOR_TAGS = ("precedence", "Hz for rad/s", "rad/s for Hz", "degrees for radians",
               "radians for degrees", "g factor", "omega_n for omega_d", "omega_d for omega_n",
               "power of ten", "constant factor")

_PLAIN = (2, sp.Rational(1, 2), 4, sp.Rational(1, 4), sp.pi, 1 / sp.pi, sp.sqrt(2),
          1 / sp.sqrt(2), 3, sp.Rational(1, 3), 2 * sp.pi ** 2, sp.pi / 2, 2 / sp.pi)


def _denominator_numbers(reference: sp.Expr) -> tuple[list, sp.Expr]:
    """Irrational numbers that divide the reference (π in sqrt(k/m)/(2π)), and the whole."""
    try:
        _, denominator = sp.fraction(sp.together(reference))
    except Exception:            # a reference SymPy cannot put over one denominator
        return [], sp.Integer(1)
    numeric = sp.Mul(*[f for f in sp.Mul.make_args(denominator) if f.is_number])
    found = [f for f in sp.Mul.make_args(numeric) if not f.is_Rational and f.is_positive]
    return found, numeric


def _table(reference: sp.Expr, zeta_value) -> list:
    """``(factor, tag, message)`` in the order they are tried."""
    rows = []
    found, whole = _denominator_numbers(reference)
    for d in found:
        rows.append((d ** 2, "precedence",
                     f"Your answer is {_shown(d ** 2)} times the reference: check the order of "
                     f"operations -- a/2*pi is (a/2)·π, not a/(2π); to divide by "
                     f"{_shown(whole)}, write a/({_typed(whole)})."))
    rows += [
        (1 / (2 * sp.pi), "Hz for rad/s", "Your answer is 1/(2π) times the reference: a "
         "frequency in Hz where rad/s belongs? (ω = 2π f)"),
        (2 * sp.pi, "rad/s for Hz", "Your answer is 2π times the reference: a frequency in "
         "rad/s where Hz belongs? (f = ω/(2π))"),
        (180 / sp.pi, "degrees for radians", "Your answer is 180/π times the reference: an "
         "angle in degrees where radians belong?"),
        (sp.pi / 180, "radians for degrees", "Your answer is π/180 times the reference: an "
         "angle in radians where degrees belong?"),
    ]
    for g in (sp.Rational(981, 100), sp.Rational(980665, 100000), sp.Rational(98, 10)):
        shown = str(float(g))
        rows.append((g, "g factor", f"Your answer is g = {shown} times the reference: a "
                     "weight used for a mass (or g where none belongs)?"))
        rows.append((1 / g, "g factor", f"Your answer is the reference divided by g = "
                     f"{shown}: a mass used for a weight (or a g too many)?"))
    if zeta_value is not None and 0 < zeta_value < 1:
        root = sp.sqrt(1 - zeta_value ** 2)
        rows.append((1 / root, "omega_n for omega_d", "Your answer is 1/√(1 - ζ²) times the "
                     "reference: ωn where the damped frequency ωd = ωn √(1 - ζ²) belongs?"))
        rows.append((root, "omega_d for omega_n", "Your answer is √(1 - ζ²) times the "
                     "reference: the damped frequency ωd where ωn belongs?"))
    for power in range(1, 10):
        for factor, word in ((sp.Integer(10) ** power, "times"),
                             (sp.Rational(1, 10 ** power), "divided by")):
            rows.append((factor, "power of ten", f"Your answer is the reference {word} "
                         f"10^{power}: a unit prefix (mm for m, g for kg) or a misplaced "
                         "decimal point?"))
    for factor in _PLAIN:
        rows.append((factor, "constant factor", f"Your answer is {_shown(factor)} times the "
                     "reference: a constant factor is wrong (a 2, 1/2 or 2π?)."))
    return rows


def _shown(value) -> str:
    return sp.sstr(value).replace("**", "^").replace("*", " ").replace("sqrt", "√") \
        .replace("pi", "π")


def _typed(value) -> str:
    return sp.sstr(value).replace("**", "^")


def named_factor(answers, references, allowed, reference: sp.Expr, zeta_value=None,
                 digits: int = 40, relative: float = 0.0):
    """``(tag, message)`` for the first factor f with answer = f · reference at every point.

    ``allowed`` is the slack at each point (the rounding of the typed decimals,
    or round-off), ``relative`` a relative slack on top (for a whole number
    typed, 440 for 2π · 70.04: a diagnosis, not a verdict); a point where the reference is 0 or a value is undefined
    stops the search (no factor is told from a zero).

    Examples
    --------
    >>> import mpmath, sympy as sp
    >>> wn = mpmath.sqrt(4905)
    >>> named_factor([mpmath.mpf("11.1")], [wn], [mpmath.mpf("0.05")], 3 * sp.sqrt(545))[0]
    'Hz for rad/s'
    >>> k, m = sp.symbols("k m", positive=True)
    >>> named_factor([mpmath.pi**2], [mpmath.mpf(1)], [mpmath.mpf(10)**-12],
    ...              sp.sqrt(k/m)/(2*sp.pi))[0]
    'precedence'
    """
    points = [(a, b, s) for a, b, s in zip(answers, references, allowed)]
    if not points or any(a is None or b is None or b == 0 for a, b, _ in points):
        return None
    with mpmath.workdps(digits + 10):
        slack = [s * (1 + mpmath.mpf(10) ** -6) + (mpmath.mpf(10) ** -(digits - 12) +
                                                     mpmath.mpf(relative)) *
                 max(abs(a), abs(b)) for a, b, s in points]
        for factor, tag, message in _table(reference, zeta_value):
            value = mpmath.mpf(sp.N(factor, digits + 10)._mpf_)
            if all(abs(a - value * b) <= e for (a, b, _), e in zip(points, slack)):
                return tag, message
    return None
