"""Significant figures: ``check(..., significant_figures=3)``, as STACK's ``NumSigFigs``.

An answer checked for n significant figures must be one number written with n
significant figures whose value is the reference rounded to n significant
figures. Counting follows the usual rules (STACK's): leading zeros do not count,
zeros after the decimal point do (``70.0`` has 3), and trailing zeros of a whole
number are ambiguous (``700`` has 1 to 3, so it passes for 1, 2 or 3). A number
whose value is right but whose figures are not gets "right value, but give 3
significant figures"; a wrong value gets the ordinary verdict, so its mistake
(2π, g, a power of ten) is still named.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

import mpmath
import sympy as sp

from .verdict import Verdict
from ..errors import SymvibTypeError

__all__ = ["Typed", "read_number", "numeric_value", "judge", "wrong_value", "not_a_number",
           "figures_option"]

_NUMBER = re.compile(
    r"^\s*(?P<sign>[+-]?)\s*(?P<int>\d*)(?:\.(?P<frac>\d*))?\s*"
    r"(?:[eE]\s*(?P<e1>[+-]?\d+)|(?:\*|×|·|\\times|\\cdot)\s*10\s*(?:\^|\*\*)\s*"
    r"(?:\{\s*(?P<e2>[+-]?\d+)\s*\}|\(\s*(?P<e3>[+-]?\d+)\s*\)|(?P<e4>[+-]?\d+)))?\s*$")


@dataclass(frozen=True)
class Typed:
    """A number as typed: its exact value, its significant figures, its last place.

    ``low``/``high`` are the fewest and most significant figures it can be read
    with (they differ for trailing zeros of a whole number); ``last`` is the
    exponent of the place of its last digit, read with ``high`` figures.
    """

    value: Fraction
    low: int
    high: int
    last: int


def read_number(candidate) -> Typed | None:
    """The candidate as one typed number, or None when it is not one.

    Examples
    --------
    >>> read_number("70.0")
    Typed(value=Fraction(70, 1), low=3, high=3, last=-1)
    >>> read_number("7.00e1").high, read_number("700").low, read_number("700").high
    (3, 1, 3)
    >>> read_number("0.00452").high, read_number(r"4.52 \\times 10^{-3}").high
    (3, 3)
    >>> read_number("sqrt(4905)") is None
    True
    """
    if isinstance(candidate, bool):
        return None
    if isinstance(candidate, (int, float)):
        candidate = repr(candidate)
    if not isinstance(candidate, str) or len(candidate) > 200:
        return None
    match = _NUMBER.match(candidate.strip().strip("$"))
    if match is None:
        return None
    whole, fraction = match["int"] or "", match["frac"]
    if not (whole or fraction):
        return None
    exponent = int(next((match[g] for g in ("e1", "e2", "e3", "e4") if match[g]), "0"))
    digits = whole + (fraction or "")
    value = Fraction(int(digits), 10 ** len(fraction or "")) * Fraction(10) ** exponent
    if match["sign"] == "-":
        value = -value
    if fraction is not None:                     # a decimal point: every figure after it counts
        significant = digits.lstrip("0")
        count = len(significant) if significant else max(1, len(fraction))
        return Typed(value, count, count, exponent - len(fraction))
    significant = whole.lstrip("0") or "0"
    return Typed(value, len(significant.rstrip("0")) or 1, len(significant), exponent)


def numeric_value(reference: sp.Basic, digits: int = 50):
    """The reference as a real mpmath number to ``digits`` digits, or None (runs in the worker)."""
    if isinstance(reference, sp.Equality):
        reference = reference.rhs
    if not isinstance(reference, sp.Expr) or reference.free_symbols:
        return None
    number = sp.N(reference, digits)
    if not number.is_number or not number.is_real or not number.is_finite:
        return None
    with mpmath.workdps(digits):
        return mpmath.mpf(sp.Float(number, digits)._mpf_)


def figures_option(value) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= 30:
        raise SymvibTypeError("significant_figures must be a whole number from 1 to 30, got "
                              f"{value!r}")
    return value


def _rounded(value, figures: int, place: int):
    """``value`` rounded to the place 10^``place`` (halves away from zero), exactly."""
    unit = Fraction(10) ** place
    scaled = Fraction(value) / unit
    whole = int(abs(scaled) + Fraction(1, 2))
    return (whole if scaled >= 0 else -whole) * unit


def _fraction(value) -> Fraction:
    with mpmath.workdps(60):
        mantissa, exponent = mpmath.mpf(value).man_exp
    return Fraction(int(mantissa)) * Fraction(2) ** int(exponent)


def _place(value: Fraction, figures: int) -> int:
    """The exponent of the place of the ``figures``-th significant figure of ``value``."""
    magnitude = abs(value)
    if magnitude == 0:
        return -figures
    exponent = len(str(int(magnitude))) - 1 if magnitude >= 1 else \
        -len(str(int(1 / magnitude)))
    while Fraction(10) ** exponent > magnitude:
        exponent -= 1
    while Fraction(10) ** (exponent + 1) <= magnitude:
        exponent += 1
    return exponent - figures + 1


def judge(typed: Typed, reference, figures: int) -> Verdict | None:
    """The verdict for a typed number against the reference's value, or None for a wrong value.

    Examples
    --------
    >>> import mpmath
    >>> judge(read_number("70.0"), mpmath.sqrt(mpmath.mpf("9.81") / mpmath.mpf("0.002")),
    ...       3).equivalent
    True
    >>> judge(read_number("70.04"), mpmath.mpf("70.0357"), 3).explanation
    'Right value, but give 3 significant figures (your answer has 4).'
    >>> judge(read_number("70.1"), mpmath.mpf("70.0357"), 3) is None
    True
    """
    exact = _fraction(reference)
    place = _place(exact, figures)
    rounded_right = _rounded(typed.value, figures, place) == _rounded(exact, figures, place)
    own = abs(typed.value - exact) <= Fraction(10) ** typed.last / 2
    count_right = typed.low <= figures <= typed.high
    if count_right and not rounded_right:
        return None
    if count_right:
        return Verdict(True, "significant figures", f"Your answer is the reference rounded to "
                       f"{figures} significant figure{'s' if figures != 1 else ''}.")
    if rounded_right or own:
        has = str(typed.high) if typed.low == typed.high else f"{typed.low} to {typed.high}"
        return Verdict(False, "significant figures", f"Right value, but give {figures} "
                       f"significant figure{'s' if figures != 1 else ''} (your answer has "
                       f"{has}).", diagnosis="significant figures")
    return None


def wrong_value(verdict: Verdict, figures: int) -> Verdict:
    """The ordinary verdict of a wrong value, saying what was asked (never accepted)."""
    asked = f"{figures} significant figure{'s' if figures != 1 else ''}"
    if verdict.equivalent:
        return Verdict(False, "significant figures", f"Your answer is not the reference "
                       f"rounded to {asked}.", diagnosis="significant figures",
                       candidate=verdict.candidate, reference=verdict.reference)
    text = verdict.explanation
    return Verdict(False, verdict.method, f"Not the reference rounded to {asked}: "
                   f"{text[0].lower()}{text[1:]}", verdict.counterexample, verdict.diagnosis,
                   verdict.candidate, verdict.reference, verdict.candidate_latex)


def not_a_number(figures: int) -> Verdict:
    return Verdict(False, "significant figures", f"Give your answer as one number with "
                   f"{figures} significant figure{'s' if figures != 1 else ''} (like 70.0 or "
                   "7.00e1), not an expression.", diagnosis="significant figures")
