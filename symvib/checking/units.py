r"""Checking answers with units: ``"3.94 Hz"`` against ωn in rad/s.

When the reference has a unit -- written in it (``"24.76 rad/s"``) or given
as ``unit=`` -- a numeric answer must carry a unit of the same kind. The
reference is converted to the answer's unit (exactly, through
:mod:`symvib.units`, where Hz counts cycles: 1 Hz = 2π rad/s) and the typed
number is checked against it, so the rounding rule still applies to the
digits the student typed. When the answer is wrong, the usual unit mistakes
are named:

``"unit"``
    a unit of another kind (a length for a frequency), or the right number
    under another unit of the same kind (0.1 mm for 0.1 m);
``"missing unit"``
    the right number without a unit;
``"Hz for rad/s"``
    hertz and radians per second confused: the number in Hz labelled rad/s
    (or given bare), or the number in rad/s labelled Hz, either way round;
``"degrees for radians"``
    an angle's number in degrees given as radians, or the other way round;
``"2pi factor"``
    the number off by a factor 2π in the right unit.

A symbolic answer (``sqrt(k/m)``) carries its unit in its symbols and is
checked as usual.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import sympy as sp

from ..errors import SymvibTypeError
from ..parsing import parse
from ..units import (Quantity, as_written, conversion_factor, dimension_name, is_cycle_frequency, parse_unit,
                     same_dimension, split_quantity)
from .verdict import Verdict

__all__ = ["check_quantity", "reference_unit", "UNIT_DIAGNOSES"]

#: The diagnoses of unit mistakes, as :class:`Verdict` names them.
UNIT_DIAGNOSES = ("unit", "missing unit", "Hz for rad/s", "degrees for radians", "2pi factor")


def reference_unit(reference, unit: str | None, candidate=None) -> tuple[object, str | None]:
    """The reference without its unit, and the unit: from ``unit=``, a :class:`Quantity`,
    or written in a text reference when the candidate's text carries a unit too.

    A text reference such as ``"2 m"`` is read as a quantity only beside a candidate
    with a unit: alone, ``m`` is as likely the mass as the metre.

    Examples
    --------
    >>> reference_unit("24.76 rad/s", None, "3.94 Hz")
    ('24.76', 'rad/s')
    >>> reference_unit("2 m", None, "2*m")
    ('2 m', None)
    >>> reference_unit(Quantity(sp.Integer(5), "m"), None)
    (5, 'm')
    >>> reference_unit("sqrt(k/m)", "rad/s")
    ('sqrt(k/m)', 'rad/s')
    """
    if unit is not None:
        if not isinstance(unit, str):
            raise SymvibTypeError(f"unit must be a string such as \"rad/s\", got "
                                  f"{type(unit).__name__}")
        parse_unit(unit)
    if isinstance(reference, Quantity):
        if unit is None:
            return reference.value, reference.unit or None
        return reference.to(unit).value, unit
    if not isinstance(reference, str) or _read(candidate)[1] is None:
        return reference, unit
    number, written = split_quantity(reference)
    if written is None or not _is_number(number):
        return reference, unit
    if unit is None or written == unit:
        return number, written
    return sp.sympify(parse(number, symbols={})) * conversion_factor(written, unit), unit


def _is_number(text: str) -> bool:
    try:
        value = parse(text, symbols={})
    except Exception:           # not a number: the candidate is read by check() itself
        return False
    return isinstance(value, sp.Expr) and value.is_number


def _read(candidate) -> tuple[object, str | None]:
    """The candidate's number (as typed) and its unit, or the candidate and None."""
    if not isinstance(candidate, str):
        return candidate, None
    number, unit = split_quantity(candidate)
    if unit is not None and _is_number(number):
        return number, unit
    return candidate, None


def check_quantity(candidate, reference, unit: str, *,
                   compare: Callable[[object, object], Verdict]) -> Verdict:
    """Check ``candidate`` (``"3.94 Hz"``) against ``reference`` in ``unit``.

    Parameters
    ----------
    candidate : str or sympy object
        The answer; a number followed by its unit, or a symbolic result.
    reference : sympy object or str
        The right value, in ``unit``.
    unit : str
        The reference's unit (``"rad/s"``).
    compare : callable
        ``compare(candidate, reference) -> Verdict``, the checker without units
        (:func:`symvib.check` with the caller's options).

    Returns
    -------
    Verdict
        With a diagnosis of :data:`UNIT_DIAGNOSES` when a unit mistake explains the
        difference.

    Raises
    ------
    UnitError
        For a unit that cannot be read.
    """
    number, given = _read(candidate)
    shown = f"the reference in {unit}"
    if given is None:
        verdict = compare(candidate, reference)
        if not _numeric(verdict.candidate):
            return verdict
        if verdict.equivalent:
            return _wrong(verdict, "missing unit",
                          f"The number is right in {unit}, but give its unit ({unit}).")
        return _confusions(verdict, number, reference, unit, unit, compare, bare=True)
    if not same_dimension(given, unit):
        verdict = compare(number, reference)
        return _wrong(verdict, "unit", f"The answer is in {given}, {dimension_name(given)}, "
                                       f"but the result is {dimension_name(unit)} (in {unit}).")
    factor = conversion_factor(unit, given)
    verdict = compare(number, sp.sympify(reference) * factor)
    if verdict.equivalent:
        if factor == 1:
            return verdict
        return replace(verdict, explanation=f"{verdict.explanation} (compared with {shown} "
                                            f"converted to {given})".replace(". (", " ("))
    return _confusions(verdict, number, reference, unit, given, compare, bare=False)


def _numeric(value) -> bool:
    return isinstance(value, sp.Expr) and value.is_number


def _wrong(verdict: Verdict, diagnosis: str, explanation: str) -> Verdict:
    return replace(verdict, equivalent=False, diagnosis=diagnosis, explanation=explanation,
                   method=f"{verdict.method}, units")


def _confusions(verdict: Verdict, number, reference, unit: str, given: str, compare,
                *, bare: bool) -> Verdict:
    """The unit mistake that explains a wrong number, or ``verdict`` as it is.

    ``given`` is the answer's unit (the reference's ``unit`` for a bare number).
    """
    reference = sp.sympify(reference)
    said = "given without a unit" if bare else f"labelled {given}"
    right = f"{_n(reference * conversion_factor(unit, given))} {given}"
    swaps = []
    if same_dimension(unit, "rad/s"):
        swaps.append(("rad/s" if is_cycle_frequency(given) else "Hz", "Hz for rad/s",
                      "hertz and radians per second are confused (1 Hz = 2π rad/s)"))
    if _is_angle(unit) or _is_angle(given):
        swaps.append(("rad" if conversion_factor(given, "rad") != 1 else "deg",
                      "degrees for radians", "degrees and radians are confused"))
    for counterpart, diagnosis, why in swaps:
        if compare(number, reference * conversion_factor(unit, counterpart)).equivalent:
            return _wrong(verdict, diagnosis, f"The number is the value in {counterpart}, "
                                              f"{said}: {why}; the answer is {right}.")
    if not bare and conversion_factor(unit, given) != 1 and compare(number, reference).equivalent:
        return _wrong(verdict, "unit", f"The number is the value in {unit}, but the answer "
                                       f"says {given}; in {given} it is {right}.")
    scale = conversion_factor(unit, given)
    for factor, how in ((2 * sp.pi, "2π times"), (1 / (2 * sp.pi), "1/(2π) times")):
        if compare(number, reference * scale * factor).equivalent:
            return _wrong(verdict, "2pi factor", f"The number is {how} the right value "
                                                 f"{right}: a factor 2π is wrong.")
    return verdict


def _is_angle(unit: str) -> bool:
    """Whether ``unit`` names an angle (rad, deg, °, turn)."""
    if not unit.strip() or not same_dimension(unit, "rad"):
        return False
    names = set(parse_unit(unit)._units)
    return bool(names & {"radian", "degree", "turn", "arcminute", "arcsecond", "gradian"})


def _n(value) -> str:
    """A value as a student writes it: 10, 0.1, or 4 significant figures (24.76)."""
    value = sp.nsimplify(sp.sympify(value)) if sp.sympify(value).is_Float else sp.sympify(value)
    if value.is_Rational:
        written = as_written(value)
        if written != value or value.is_Integer:
            return sp.sstr(written)
    return sp.sstr(sp.N(value, 4))
