r"""Units: quantities such as ``"2 kg"`` and ``"3.94 Hz"``, exact conversions, dimensions.

symvib reads units through `pint <https://pint.readthedocs.io>`_, the units
library of the scientific Python ecosystem, imported only when a unit is first
read (``import symvib`` stays light). Everything here is exact: conversion
factors are rationals times a power of π, so a model written in lbf/in and lb
is converted without rounding.

Three decisions a vibrations course needs, stated once:

- **Hz is cycles per second.** pint (like SI) takes Hz as 1/s and the radian as
  a pure number, which would make 1 Hz = 1 rad/s. Here ``Hz`` means a turn per
  second, so 1 Hz = 2π rad/s, and ``rpm`` is a turn per minute.
- **g is the gram**, as in pint; the standard gravitational acceleration is
  :data:`STANDARD_GRAVITY`, 9.80665 m/s² = 386.09 in/s² (:func:`standard_gravity`).
- **A model has one coherent unit system** (:data:`SYSTEMS`): SI (m, kg, s, N),
  inch-pound-second (in, lbf, s; mass in lbf·s²/in) or foot-pound-second (ft,
  lbf, s; mass in slug), chosen from the units its file uses
  (:func:`system_for`). Values are converted into it before they are
  substituted, so the exact steps hold whatever units the file is written in.

Examples
--------
>>> parse_quantity("2 kg")
Quantity(value=2, unit='kg')
>>> parse_quantity("3.94 Hz").to("rad/s").value
197*pi/25
>>> conversion_factor("lbf/in", "N/m")
8896443230521/50800000000
>>> standard_gravity("in/s^2")
196133/508
>>> system_for(["lbf/in", "lb"]).name
'inch-pound-second'
"""

from __future__ import annotations

import functools
import re
import textwrap
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from fractions import Fraction

import mpmath
import sympy as sp

from .errors import ParseError, UnitError
from .latex import inline_text, relation_latex, relation_text, unit_latex, unit_text
from .parsing import parse
from .symbols import t

__all__ = ["Quantity", "UnitSystem", "Approximation", "SYSTEMS", "STANDARD_GRAVITY",
           "parse_unit", "parse_quantity", "split_quantity", "conversion_factor",
           "dimension", "same_dimension", "dimension_of", "dimension_name",
           "standard_gravity", "system_for", "coherent_unit", "is_cycle_frequency",
           "approximation", "decimal_of", "as_written", "dimension_key", "length_unit"]

#: The standard acceleration of gravity, exactly 9.80665 m/s² (386.0886 in/s²).
STANDARD_GRAVITY = sp.Rational("9.80665")

_MAX_UNIT = 60          # characters of a unit
_SUPERSCRIPT = {"\u2070": "0", "\u00b9": "1", "\u00b2": "2", "\u00b3": "3", "\u2074": "4",
                "\u2075": "5", "\u2076": "6", "\u2077": "7", "\u2078": "8", "\u2079": "9",
                "\u207b": "-"}
_POWER = re.compile("([\u2070\u00b9\u00b2\u00b3\u2074-\u2079\u207b]+)")
_HERTZ = re.compile(r"(?<![A-Za-z_])([kMG]?)Hz(?![A-Za-z_])")
_ALLOWED = re.compile(r"[A-Za-z0-9_ */().^\-\u00b5\u03bc\u00b0\u03a9]*")
_PREFIX = {"": "", "k": "kilo", "M": "mega", "G": "giga"}


@functools.cache
def _registry():
    """The one pint registry, exact (``Fraction`` magnitudes); pint is imported here."""
    try:
        import pint
    except ImportError as exc:                      # pragma: no cover - pint is a dependency
        raise UnitError("units need the pint package: pip install pint") from exc
    try:        # pint caches its parsed definitions on disk: 0.4 s instead of 2.4 s
        return pint.UnitRegistry(non_int_type=Fraction, autoconvert_offset_to_baseunit=True,
                                 cache_folder=":auto:")
    except Exception:       # pragma: no cover - no writable cache folder, or no platformdirs
        return pint.UnitRegistry(non_int_type=Fraction, autoconvert_offset_to_baseunit=True)


def _pint_syntax(unit: str) -> str:
    """``"N·s/m"`` -> ``"N*s/m"``, ``"m⁴"`` -> ``"m**4"``, ``"Hz"`` -> ``"(turn/s)"``."""
    text = unit.strip().replace("\u00b7", "*").replace("\u22c5", "*").replace("\u2212", "-")
    text = text.replace("\u00b0", "deg ").replace("\u03bc", "u").replace("\u00b5", "u")
    text = text.replace("\u03a9", "ohm")
    text = _POWER.sub(lambda m: "**" + "".join(_SUPERSCRIPT[c] for c in m[1]), text)
    text = text.replace("^", "**")
    return _HERTZ.sub(lambda m: f"({_PREFIX[m[1]]}turn/s)", text)


def parse_unit(unit: str):
    """Return the pint unit of ``unit`` (``"N/m"``, ``"lbf·s/in"``, ``"kg m^2"``, ``"Hz"``).

    Raises
    ------
    UnitError
        If ``unit`` is not a string of at most 60 characters that pint reads as a unit.

    Examples
    --------
    >>> parse_unit("N·s/m") == parse_unit("N*s/m")
    True
    >>> parse_unit("lbz/in")
    Traceback (most recent call last):
    ...
    symvib.errors.UnitError: unknown unit 'lbz/in': 'lbz' is not a unit (pounds force are lbf, pounds mass lb)
    """
    if not isinstance(unit, str):
        raise UnitError(f"a unit must be a string such as \"N/m\", got {type(unit).__name__}")
    if not unit.strip() or len(unit) > _MAX_UNIT:
        raise UnitError(f"expected a unit of 1 to {_MAX_UNIT} characters, got {unit[:40]!r}")
    text = _pint_syntax(unit)
    if not _ALLOWED.fullmatch(text) or "***" in text:
        raise UnitError(f"unknown unit {unit!r}: use names such as kg, N/m, lbf/in, "
                        "N·s/m, kg m^2 or rad/s")
    registry = _registry()
    try:
        parsed = registry.parse_units(text)
    except Exception as exc:    # pint raises its UndefinedUnitError, or a syntax error
        name = getattr(exc, "unit_names", None) or (getattr(exc, "args", None) or [""])[0]
        name = name[0] if isinstance(name, (list, tuple)) and name else name
        hint = (" (pounds force are lbf, pounds mass lb)" if str(name).startswith("lb")
                else "")
        detail = f": {name!r} is not a unit{hint}" if isinstance(name, str) and name else ""
        raise UnitError(f"unknown unit {unit!r}{detail}") from None
    return parsed


def dimension(unit: str):
    """Return the dimension of ``unit``: a pint container, ``[length] / [time]`` and so on.

    Angles are pure numbers (rad, deg, turn), so rad/s and Hz are both 1/[time].

    Examples
    --------
    >>> dimension("lbf/in") == dimension("N/m")
    True
    """
    return parse_unit(unit).dimensionality


def same_dimension(a: str, b: str) -> bool:
    """Whether the units ``a`` and ``b`` measure the same kind of quantity.

    Examples
    --------
    >>> same_dimension("Hz", "rad/s"), same_dimension("m", "s")
    (True, False)
    """
    return dimension(a) == dimension(b)


_PINT_PI = Fraction("3.1415926535897932384626433832795028841971693993751")


def _exact(factor) -> sp.Expr:
    """A pint factor as SymPy: a rational times π**n (pint's π has 50 digits)."""
    factor = Fraction(factor)
    best = None
    for n in (0, 1, -1, 2, -2):
        q = factor / _PINT_PI**n
        if best is None or q.denominator < best[0].denominator:
            best = (q, n)
    q, n = best
    return sp.Rational(q.numerator, q.denominator) * sp.pi**n


def conversion_factor(source: str, target: str) -> sp.Expr:
    """Return the exact factor that turns a value in ``source`` into one in ``target``.

    Raises
    ------
    UnitError
        If either is not a unit, or they measure different things (named).

    Examples
    --------
    >>> conversion_factor("Hz", "rad/s"), conversion_factor("deg", "rad")
    (2*pi, pi/180)
    >>> conversion_factor("lb", "kg")
    45359237/100000000
    >>> conversion_factor("m", "s")
    Traceback (most recent call last):
    ...
    symvib.errors.UnitError: cannot convert m (a length) to s (a time)
    """
    a, b = parse_unit(source), parse_unit(target)
    if a.dimensionality != b.dimensionality:
        raise UnitError(f"cannot convert {unit_text(source)} ({dimension_name(source)}) to "
                        f"{unit_text(target)} ({dimension_name(target)})")
    registry = _registry()
    return _exact(registry.Quantity(Fraction(1), a).to(b).magnitude)


def _key(dims) -> tuple:
    """A dimension as a sorted tuple ``(("[length]", 1), ("[time]", -2))`` (pint cannot print
    the exact exponents of this registry)."""
    return tuple(sorted((name, Fraction(power)) for name, power in dict(dims).items() if power))


def dimension_key(dims) -> tuple:
    """A dimension (a pint container or a unit string) as a hashable, comparable key.

    Examples
    --------
    >>> dimension_key("N/m")
    (('[mass]', Fraction(1, 1)), ('[time]', Fraction(-2, 1)))
    """
    return _key(dimension(dims) if isinstance(dims, str) else dims)


def length_unit(units: Iterable[str]) -> str | None:
    """The first unit of length that ``units`` name (``"mm"`` in ``"N/mm"``), or None.

    Examples
    --------
    >>> length_unit(["kg", "N/mm"]), length_unit(["lbf/in"]), length_unit(["kg"])
    ('mm', 'in', None)
    """
    registry = _registry()
    length = registry.parse_units("m").dimensionality
    for unit in units:
        for name in parse_unit(unit)._units:
            if registry.parse_units(name).dimensionality == length:
                return registry.get_symbol(name)
    return None


def _D(L=0, M=0, T=0) -> tuple:
    return tuple(sorted((n, Fraction(p)) for n, p in
                        (("[length]", L), ("[mass]", M), ("[time]", T)) if p))


_NAMES = {       # a dimension -> what a textbook calls it
    _D(): "a pure number or an angle",
    _D(L=1): "a length", _D(M=1): "a mass", _D(T=1): "a time",
    _D(T=-1): "a frequency", _D(L=1, T=-1): "a velocity",
    _D(L=1, T=-2): "an acceleration",
    _D(L=1, M=1, T=-2): "a force",
    _D(M=1, T=-2): "a stiffness (force per length)",
    _D(M=1, T=-1): "a damping coefficient (force per velocity)",
    _D(L=2, M=1, T=-2): "a moment or energy",
    _D(L=2, M=1): "a mass moment of inertia",
    _D(L=2, M=1, T=-1): "a torsional damping coefficient",
    _D(L=-1, M=1, T=-2): "a pressure or modulus",
    _D(L=4): "a second moment of area", _D(L=2): "an area",
}


def dimension_name(unit) -> str:
    """What a unit (or a dimension) measures, in words: ``"a stiffness (force per length)"``.

    Examples
    --------
    >>> dimension_name("lbf/in"), dimension_name("rad/s")
    ('a stiffness (force per length)', 'a frequency')
    """
    dims = dimension(unit) if isinstance(unit, str) else unit
    key = _key(dims)
    shown = " ".join(f"{n}^{p}" if p != 1 else n for n, p in key)
    return _NAMES.get(key, f"the dimension {shown}")


@dataclass(frozen=True)
class Quantity:
    """An exact value with its unit: ``Quantity(2, "kg")``.

    Attributes
    ----------
    value : Expr
        The exact value (a rational, or an expression such as ``2*pi``).
    unit : str
        The unit as written (``"lbf/in"``); ``""`` for a pure number.
    """

    value: sp.Expr
    unit: str

    def to(self, unit: str) -> "Quantity":
        """The same quantity in ``unit``, exactly.

        Examples
        --------
        >>> Quantity(sp.Integer(50), "lbf/in").to("N/m").value
        8896443230521/1016000000
        """
        factor = conversion_factor(self.unit or "dimensionless", unit or "dimensionless")
        return Quantity(self.value * factor, unit)

    def __str__(self) -> str:
        return f"{self.value} {unit_text(self.unit)}".strip()


_NUMBER = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([A-Za-z\u00b5\u03bc"
                     r"\u00b0\u03a9(].*)?\Z")


def split_quantity(text: str) -> tuple[str, str | None]:
    """Split ``"3.94 Hz"`` into the number and the unit: ``("3.94", "Hz")``.

    The unit is what follows the number: after a decimal literal directly
    (``"2kg"``), or after the first space at which the rest reads as a unit
    and the start as a number (``"2*pi rad/s"``, ``"1/2 kg m^2"``). Without a
    unit, ``(text, None)``.

    Examples
    --------
    >>> split_quantity("3.94 Hz"), split_quantity("2*pi rad/s"), split_quantity("0.5")
    (('3.94', 'Hz'), ('2*pi', 'rad/s'), ('0.5', None))
    """
    if not isinstance(text, str):
        raise UnitError(f"a quantity must be a string such as \"2 kg\", got "
                        f"{type(text).__name__}")
    match = _NUMBER.match(text)
    if match and match[2]:
        try:
            parse_unit(match[2])
            return match[1], match[2].strip()
        except UnitError:
            pass
    elif match:
        return match[1], None
    words = text.split()
    for i in range(1, len(words)):
        number, unit = " ".join(words[:i]), " ".join(words[i:])
        try:
            parse_unit(unit)
            value = parse(number, symbols={})
        except (UnitError, ParseError):
            continue
        if isinstance(value, sp.Expr) and value.is_number:
            return number, unit
    return text.strip(), None


def parse_quantity(text: str) -> Quantity:
    """Read a quantity, ``"2 kg"``, ``"386.09 in/s^2"``, ``"1/2 kg m^2"`` (never ``eval``).

    The number is read by :func:`symvib.parse`, within its bounds (at most 300
    digits, sizes from 1e-300 to 1e300), exactly: ``0.1`` is 1/10.

    Raises
    ------
    UnitError
        If there is no number, the number is beyond the bounds, or the unit is unknown.

    Examples
    --------
    >>> parse_quantity("386.09 in/s^2")
    Quantity(value=38609/100, unit='in/s^2')
    >>> parse_quantity("1e400 kg")
    Traceback (most recent call last):
    ...
    symvib.errors.UnitError: cannot read the quantity '1e400 kg': the number 1e400 has a decimal exponent beyond ±300
    """
    number, unit = split_quantity(text)
    try:
        value = parse(number, symbols={})
    except ParseError as exc:
        raise UnitError(f"cannot read the quantity {text!r}: {exc}") from None
    if not isinstance(value, sp.Expr) or not value.is_number or value.is_real is False:
        raise UnitError(f"expected a quantity such as \"2 kg\" (a real number and a unit), "
                        f"got {text!r}")
    if unit is not None:
        parse_unit(unit)
    return Quantity(value, unit or "")


def standard_gravity(unit: str = "m/s^2") -> sp.Expr:
    """Return the standard gravitational acceleration g in ``unit``, exactly.

    Examples
    --------
    >>> standard_gravity(), standard_gravity("ft/s^2")
    (196133/20000, 196133/6096)
    >>> float(standard_gravity("in/s^2"))
    386.08858267716533
    """
    return STANDARD_GRAVITY * conversion_factor("m/s^2", unit)


# --------------------------------------------------------------------------- unit systems

@dataclass(frozen=True)
class UnitSystem:
    """A coherent system of units: the units of length, mass, time and force.

    Every other unit of the system is a product of powers of these; in it,
    ``k/m`` is in 1/s² and ``F0/k`` is a length, with no conversion factor.
    """

    name: str
    length: str
    mass: str
    time: str
    force: str
    #: Preferred names of derived units: dimension -> unit.
    names: tuple[tuple[str, str], ...] = ()


def _names(L: str, F: str, mass: str, pressure: str) -> tuple:
    inertia = "kg*m^2" if mass == "kg" else f"{F}*{L}*s^2"
    return ((_D(L=1), L), (_D(M=1), mass), (_D(T=1), "s"), (_D(T=-1), "rad/s"),
            (_D(L=1, T=-1), f"{L}/s"), (_D(L=1, T=-2), f"{L}/s^2"),
            (_D(L=1, M=1, T=-2), F), (_D(M=1, T=-2), f"{F}/{L}"),
            (_D(M=1, T=-1), f"{F}*s/{L}"), (_D(L=2, M=1, T=-2), f"{F}*{L}"),
            (_D(L=2, M=1), inertia), (_D(L=2, M=1, T=-1), f"{F}*{L}*s"),
            (_D(L=-1, M=1, T=-2), pressure), (_D(L=2), f"{L}^2"), (_D(L=4), f"{L}^4"),
            (_D(), ""))


#: The coherent unit systems a model may be written in.
SYSTEMS: dict[str, UnitSystem] = {
    "SI": UnitSystem("SI", "m", "kg", "s", "N", _names("m", "N", "kg", "Pa")),
    "inch-pound-second": UnitSystem("inch-pound-second", "in", "lbf*s^2/in", "s", "lbf",
                                    _names("in", "lbf", "lbf*s^2/in", "psi")),
    "foot-pound-second": UnitSystem("foot-pound-second", "ft", "slug", "s", "lbf",
                                    _names("ft", "lbf", "slug", "lbf/ft^2")),
}

_INCH = {"inch", "psi", "kip", "ksi", "mil", "thou"}
_FOOT = {"foot", "slug", "yard", "mile"}
_US = {"force_pound", "pound", "pound_force_per_square_inch", "ounce", "kip"}


def system_for(units: Iterable[str]) -> UnitSystem:
    """The coherent system of a model written in ``units``: SI unless they are US customary.

    The first unit of a US length (inch or foot, psi, slug) decides between
    inch-pound-second and foot-pound-second; pounds alone give inch-pound-second.

    Examples
    --------
    >>> system_for(["kg", "N/m"]).name, system_for(["slug", "lbf/ft"]).name
    ('SI', 'foot-pound-second')
    """
    us = False
    for unit in units:
        names = set(parse_unit(unit)._units)
        if names & _FOOT:
            return SYSTEMS["foot-pound-second"]
        if names & _INCH:
            return SYSTEMS["inch-pound-second"]
        us = us or bool(names & _US)
    return SYSTEMS["inch-pound-second" if us else "SI"]


def coherent_unit(dims, system: UnitSystem) -> str:
    """The unit of ``system`` for a dimension (a unit string or a pint dimension).

    Examples
    --------
    >>> coherent_unit("lbf/in", SYSTEMS["SI"]), coherent_unit("kg", SYSTEMS["inch-pound-second"])
    ('N/m', 'lbf*s^2/in')
    """
    dims = dimension(dims) if isinstance(dims, str) else dims
    named = dict(system.names).get(_key(dims))
    if named is not None:
        return named
    parts = []
    for base, power in _key(dims):
        unit = {"[length]": system.length, "[time]": "s", "[mass]": system.mass}.get(base)
        if unit is None:
            raise UnitError(f"no unit of {system.name} for the dimension {base}")
        parts.append(f"({unit})" + ("" if power == 1 else f"^({power})"))
    return "*".join(parts)


def is_cycle_frequency(unit: str) -> bool:
    """Whether ``unit`` counts cycles (Hz, rpm) rather than radians (rad/s).

    Examples
    --------
    >>> is_cycle_frequency("Hz"), is_cycle_frequency("rpm"), is_cycle_frequency("rad/s")
    (True, True, False)
    """
    return bool(_HERTZ.search(unit)) or "rpm" in unit or "turn" in unit or "rev" in unit \
        or "cycle" in unit


# --------------------------------------------------------------------------- dimensional analysis

def dimension_of(expr: sp.Basic, units: Mapping) -> object:
    """The dimension of ``expr`` given the unit of each symbol (``{k: "N/m", ...}``).

    Symbols not in ``units`` are pure numbers, except time ``t``. Terms of a sum
    must have one dimension, and the arguments of sin, cos, exp, atan2, ...
    none.

    Raises
    ------
    UnitError
        If a sum mixes dimensions (the terms are named) or a function gets a
        dimensioned argument.

    Examples
    --------
    >>> k, m = sp.symbols("k m", positive=True)
    >>> dimension_name(dimension_of(sp.sqrt(k / m), {k: "N/m", m: "kg"}))
    'a frequency'
    >>> dimension_of(k + m, {k: "N/m", m: "kg"})
    Traceback (most recent call last):
    ...
    symvib.errors.UnitError: the terms k and m have different units: N/m (a stiffness (force per length)) and kg (a mass)
    """
    registry = _registry()
    none = registry.parse_units("dimensionless").dimensionality
    cache = {}

    def walk(e):
        if e in cache:
            return cache[e]
        if e.is_number:
            found = none
        elif isinstance(e, sp.Symbol):
            found = dimension(units[e]) if e in units else (
                registry.parse_units("s").dimensionality if e == t else none)
        elif isinstance(e, sp.core.function.AppliedUndef):
            found = dimension(units[e]) if e in units else none
        elif isinstance(e, sp.Derivative):
            found = walk(e.expr) / registry.parse_units("s").dimensionality ** sum(
                n for _, n in e.variable_count)
        elif e.is_Add or isinstance(e, (sp.Equality, sp.Max, sp.Min)):
            dims = [(a, walk(a)) for a in e.args if a != 0] or [(e, none)]   # 0 has any unit
            for a, d in dims[1:]:
                if d != dims[0][1]:
                    raise UnitError(f"the terms {inline_text(dims[0][0])} and {inline_text(a)} "
                                    f"have different units: {_unit_of(dims[0][1])} "
                                    f"({dimension_name(dims[0][1])}) and {_unit_of(d)} "
                                    f"({dimension_name(d)})")
            found = dims[0][1]
        elif e.is_Mul:
            found = none
            for a in e.args:
                found = found * walk(a)
        elif e.is_Pow:
            base, power = walk(e.base), e.exp
            if base == none:
                found = none
            elif power.is_Rational:
                found = base ** Fraction(int(power.p), int(power.q))
            else:
                raise UnitError(f"{inline_text(e)} raises a dimensioned quantity to a "
                                "power that is not a number")
        elif isinstance(e, (sp.Abs, sp.sign, sp.re, sp.im, sp.Piecewise)):
            found = walk(e.args[0] if not isinstance(e, sp.Piecewise) else e.args[0][0])
        elif isinstance(e, sp.Function):
            for a in e.args:
                if walk(a) != none:
                    raise UnitError(f"the argument {inline_text(a)} of {type(e).__name__} "
                                    f"is {dimension_name(walk(a))}, not a pure number")
            found = none
        else:
            found = none
        cache[e] = found
        return found

    return walk(sp.sympify(expr))


def _unit_of(dims) -> str:
    return unit_text(coherent_unit(dims, SYSTEMS["SI"]) or "1")


# --------------------------------------------------------------------------- decimals

@dataclass(frozen=True)
class Approximation:
    """A result as a decimal with its unit: ``≈ 1.59155 Hz``.

    Attributes
    ----------
    value : Basic
        The decimal (a Float, or an expression of Floats such as a response).
    unit : str
        The unit it is in, as written for display (``"rad/s"``, ``"N*s/m"``); ``""``
        for a pure number.
    exact : bool
        Whether the decimal is the exact value (``= 10 rad/s``, not ``≈``).
    also : tuple of (Basic, str)
        The same value in other units (a phase also in degrees).
    """

    value: sp.Basic
    unit: str = ""
    exact: bool = False
    also: tuple = ()

    def _numbers(self) -> tuple[str, str] | None:
        """A tuple of (complex) numbers as text and LaTeX, real part first: ``-4 + 9.17i``."""
        if not isinstance(self.value, sp.Tuple) or not all(v.is_number for v in self.value):
            return None
        parts = [_complex(v) for v in self.value]
        return (f"({', '.join(p[0] for p in parts)})",
                f"\\left({', '.join(p[1] for p in parts)}\\right)")

    @property
    def sign(self) -> str:
        return "=" if self.exact else "\u2248"

    def text(self, width: int = 80) -> str:
        """``"≈ 1.59155 Hz"``, the number and unit as Unicode text (lines broken to ``width``)."""
        more = "".join(f" ({inline_text(v)}{_glue(u)})" for v, u in self.also)
        tail = f"{_glue(self.unit)}{more}"
        numbers = self._numbers()
        if numbers is not None:
            return f"{self.sign} {numbers[0]}{tail}"
        lines = relation_text(self.value, width=10**4).splitlines()
        if len(lines) == 1 and len(lines[0]) + len(tail) + 2 <= width:
            return f"{self.sign} {lines[0]}{tail}"
        return "\n".join(textwrap.wrap(f"{self.sign} {inline_text(self.value)}{tail}", width,
                                        subsequent_indent="  ", break_on_hyphens=False))

    def latex(self) -> str:
        r"""``"\approx 1.59155\,\mathrm{Hz}"``, for a displayed equation."""
        sign = "=" if self.exact else r"\approx"
        unit = f"\\,{unit_latex(self.unit)}" if self.unit else ""
        more = "".join(f"\\ ({relation_latex(v)}{_unit_tex(u)})" for v, u in self.also)
        numbers = self._numbers()
        shown = relation_latex(self.value) if numbers is None else numbers[1]
        return f"{sign} {shown}{unit}{more}"


def _complex(value: sp.Expr) -> tuple[str, str]:
    """``-4 + 9.16515i`` as a textbook writes a complex number, real part first."""
    re_part, im_part = value.as_real_imag()
    if im_part == 0:
        return sp.sstr(re_part), sp.latex(re_part)
    sign = "-" if im_part < 0 else "+"
    size = sp.sstr(abs(im_part))
    if re_part == 0:
        lead = "-" if sign == "-" else ""
        return f"{lead}{size}\u2148", f"{lead}{size} i"
    return (f"{sp.sstr(re_part)} {sign} {size}\u2148", f"{sp.latex(re_part)} {sign} {size} i")


def _glue(unit: str) -> str:
    if not unit:
        return ""
    return unit if unit == "\u00b0" else " " + unit_text(unit)


def _unit_tex(unit: str) -> str:
    return "^{\\circ}" if unit == "\u00b0" else f"\\,{unit_latex(unit)}"


def approximation(value: sp.Basic, unit: str = "", *, digits: int = 6,
                  angle: bool = False) -> Approximation:
    """The decimal of an exact ``value`` to ``digits`` significant figures, with ``unit``.

    Every number in ``value`` (a response has many) is rounded to ``digits``
    figures; ``angle`` adds the value in degrees (for a value in radians).

    Examples
    --------
    >>> approximation(5 / sp.pi, "Hz").text()
    '≈ 1.59155 Hz'
    >>> approximation(sp.Rational(1, 10), "m").text()
    '= 0.1 m'
    >>> approximation(sp.atan(sp.Rational(8, 15)), "rad", angle=True, digits=4).text()
    '≈ 0.4900 rad (28.07°)'
    >>> print(approximation(sp.sin(5 * t - sp.atan(sp.Rational(8, 15))) / 10, "m").text())
    ≈ 0.1⋅sin(5⋅t - 0.489957) m
    """
    value = sp.sympify(value)
    decimal = decimal_of(value, digits)
    exact = value.is_Rational and _terminates(value, digits)
    also = ((decimal_of(value * 180 / sp.pi, digits), "\u00b0"),) if angle else ()
    return Approximation(decimal, unit, bool(exact), also)


def decimal_of(value: sp.Basic, digits: int = 6) -> sp.Basic:
    """``value`` with each of its numbers as a decimal of ``digits`` significant figures.

    Examples
    --------
    >>> decimal_of(sp.sqrt(21) * t + sp.Rational(1, 4), 3)
    4.58*t + 0.25
    >>> decimal_of(-4 + 2 * sp.sqrt(21) * sp.I)
    -4 + 9.16515*I
    """
    value = sp.sympify(value)
    if value.is_number:
        if value.is_Integer:
            return value
        if value.is_Rational:
            return _float(value, digits)
        re_part, im_part = (sp.nsimplify(p) if p.is_Rational else p
                            for p in sp.expand_complex(value).as_real_imag())
        return _float(re_part, digits) + _float(im_part, digits) * sp.I
    if not value.args or isinstance(value, (sp.Symbol, sp.core.function.AppliedUndef)):
        return value
    if value.is_Add or value.is_Mul:
        numbers = [a for a in value.args if a.is_number]
        others = [decimal_of(a, digits) for a in value.args if not a.is_number]
        number = decimal_of(value.func(*numbers), digits) if numbers else None
        return value.func(*([number] if number is not None else []), *others)
    return value.func(*(decimal_of(a, digits) for a in value.args))


def as_written(value: sp.Expr) -> sp.Expr:
    r"""``value`` as a short decimal when it is one exactly (38609/100 -> 386.09), else itself.

    Examples
    --------
    >>> as_written(sp.Rational(38609, 100)), as_written(sp.Rational(1, 3))
    (386.09, 1/3)
    >>> print(sp.latex(as_written(sp.Integer(80 * 10**9))))
    8 \cdot 10^{10}
    """
    value = sp.sympify(value)
    if value.is_Integer and abs(value) >= 10**6 and str(value).endswith("000"):
        digits = str(abs(value))                         # 8·10¹⁰ Pa, not 80000000000 Pa
        mantissa = sp.Integer(int(value) // 10**(len(digits) - len(digits.rstrip("0"))))
        power = len(digits) - len(digits.rstrip("0"))
        return sp.Mul(mantissa, sp.Pow(10, power, evaluate=False), evaluate=False)
    if value.is_Rational and not value.is_Integer and _terminates(value, 15):
        return _float(value, 15)
    return value


def _float(x, digits: int) -> sp.Expr:
    """A real number as a Float of ``digits`` figures (trailing zeros kept, since they are
    significant), or exactly when it is short: 10, 0.25."""
    if x.is_Rational and _terminates(x, digits):
        return x if x.is_Integer else sp.Float(str(sp.N(x, 40)).rstrip("0"), "")
    x = sp.N(x, digits + 10)
    if x == 0:
        return sp.Integer(0)
    return sp.Float(mpmath.nstr(mpmath.mpf(x._mpf_), digits, strip_zeros=False), "")


def _terminates(value: sp.Rational, digits: int) -> bool:
    """Whether a rational is short as a decimal: 10, 1/10, 0.125 (to ``digits`` figures)."""
    q = int(value.q)
    for prime in (2, 5):
        while q % prime == 0:
            q //= prime
    return q == 1 and len(str(sp.N(value, 30)).rstrip("0").replace("-", "")
                          .replace(".", "").lstrip("0")) <= digits
