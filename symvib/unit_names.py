"""The units a model file declares most often, recognized without loading pint.

Reading a model file checks each declared unit; through pint
(:func:`symvib.units.parse_unit`) the first check costs its registry, about
0.4 s, although deriving a model with symbols never converts a unit. A unit
made of the SI names below (kg, N/m, N·s/m, m/s², kg·m², rad/s) — each a
name pint defines, multiplied, divided and raised to whole powers — is
accepted as it is; any other goes to pint, which accepts it or says why not.
"""

from __future__ import annotations

import re

from .units import _MAX_UNIT, SYSTEMS, UnitSystem, _pint_syntax, parse_unit, system_for

__all__ = ["check_unit", "system_of"]

#: SI names, and their prefixed forms, that pint defines as written.
_NAMES = ("kg", "g", "t", "m", "mm", "cm", "km", "s", "ms", "N", "kN", "MN", "Pa", "kPa", "MPa",
          "GPa", "J", "W", "rad")
_FACTOR = rf"(?:{'|'.join(_NAMES)}|\(turn/s\))(?:\*\*-?[1-9])?"      # Hz reads (turn/s)
_KNOWN = re.compile(rf"{_FACTOR}(?:\s*[*/]\s*{_FACTOR}|\s+{_FACTOR})*")


def _known(unit) -> bool:
    return isinstance(unit, str) and 0 < len(unit) <= _MAX_UNIT \
        and _KNOWN.fullmatch(_pint_syntax(unit)) is not None


def check_unit(unit: str) -> str:
    """Return ``unit`` if it is a unit, as :func:`symvib.units.parse_unit` decides.

    Raises
    ------
    UnitError
        If it is not (the message is parse_unit's).

    Examples
    --------
    >>> check_unit("N·s/m"), check_unit("kg m^2"), check_unit("lbf/in")
    ('N·s/m', 'kg m^2', 'lbf/in')
    >>> check_unit("lbz/in")
    Traceback (most recent call last):
    ...
    symvib.errors.UnitError: unknown unit 'lbz/in': 'lbz' is not a unit (pounds force are lbf, pounds mass lb)
    """
    if not _known(unit):
        parse_unit(unit)
    return unit


def system_of(units) -> UnitSystem:
    """:func:`symvib.units.system_for` ``units``: SI, without pint, when each is an SI unit
    of :func:`check_unit`'s.

    Examples
    --------
    >>> system_of(["kg", "N/m"]).name, system_of(["slug", "lbf/ft"]).name
    ('SI', 'foot-pound-second')
    """
    units = list(units)
    return SYSTEMS["SI"] if all(_known(u) for u in units) else system_for(units)
