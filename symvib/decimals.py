"""Decimals with units for the steps of a numeric model's derivation.

A model file that gives numbers gets every result of its derivation also as a
decimal (6 significant figures by default) in its unit: ωn in rad/s, fn in Hz,
τn in s, c_c in the damping unit of the model's system (N·s/m, lbf·s/in,
N·m·s/rad), X and the responses in the length unit of the file (or rad for an
angle), φ in rad and degrees. The unit of each result follows from the units
the file declares by dimensional analysis (:func:`symvib.units.dimension_of`):
the terms of the equation of motion are checked to share one unit first, so a
stiffness in lb/in (a mass per length) with a mass in kg is refused with the
terms named rather than given a wrong number.

Examples
--------
>>> from symvib.modelfile import example_path, load_model
>>> derivation = load_model(example_path("harmonic")).derive()
>>> [(step.title, step.approximation.text()) for step in derivation
...  if step.title in ("Natural frequency in hertz", "Steady-state amplitude")]
[('Natural frequency in hertz', '≈ 1.59155 Hz'), ('Steady-state amplitude', '= 0.1 m')]
"""

from __future__ import annotations

import re
from dataclasses import replace

import sympy as sp

from .derivation import Derivation
from .errors import ModelFileError, SymvibError, SymvibTypeError, UnitError
from .symbols import is_angular, t
from .units import (Approximation, approximation, decimal_of, coherent_unit, conversion_factor, dimension,
                    dimension_key, dimension_of, length_unit, system_for)

__all__ = ["with_decimals", "quantity_unit", "DEFAULT_DIGITS", "check_digits"]

#: Significant figures of the decimals, unless ``digits`` says otherwise.
DEFAULT_DIGITS = 6
_MAX_DIGITS = 30

#: Results by the name of their symbol: (unit role, whether it is an angle).
#: The equivalent stiffness of a spring built from elements (symvib.routes): k_eq, k_eq1, ...
_EQUIVALENT = re.compile(r"k_eq\d*")
_ROLES = {
    "omega_n": "rad/s", "omega_d": "rad/s", "omega": "rad/s", "f_n": "Hz", "tau_n": "s",
    "c_c": "damping", "zeta": "", "delta": "", "Q": "", "X": "coordinate",
    "phi": "rad", "s_1": "1/s", "s_2": "1/s",
}


def check_digits(digits) -> int:
    """Return ``digits`` if it is a whole number of significant figures from 1 to 30.

    Raises
    ------
    SymvibTypeError
        Otherwise.

    Examples
    --------
    >>> check_digits(3)
    3
    >>> check_digits(0)
    Traceback (most recent call last):
    ...
    symvib.errors.SymvibTypeError: digits must be a whole number from 1 to 30, got 0
    """
    if isinstance(digits, bool) or not isinstance(digits, int) or not 1 <= digits <= _MAX_DIGITS:
        raise SymvibTypeError(f"digits must be a whole number from 1 to {_MAX_DIGITS}, "
                              f"got {digits!r}")
    return digits


class _Units:
    """The units of a model file's results: its system, coordinate and damping units."""

    def __init__(self, model, units: dict) -> None:
        self.units = units
        self.system = system_for(units.values())
        body = model.free_body(substitute=False)
        self.angular = is_angular(body.x)
        self.length = length_unit(units.values()) or self.system.length
        coordinate = "rad" if self.angular else self.system.length
        sdof = body.sdof()
        x = sdof.coordinate
        known = {**units, x: coordinate}
        try:
            dimension_of(sdof.equation_of_motion(), known)
        except UnitError as exc:
            raise ModelFileError(f"{model.source}: the units of [symbols] do not agree in the "
                                 f"equation of motion: {exc}") from None
        self.written = {}       # dimension -> a unit the file writes for it, if coherent
        for unit in units.values():
            self.written.setdefault(dimension_key(unit), unit)
        # c_c = 2 m ωn: the body's own inertia over a time (the SDOF may be multiplied
        # through, m = W/g giving W ẍ + g c ẋ + g k x = g F)
        self.damping = dimension_of(body.total_mass / t, known)
        # an equivalent stiffness k_eq: the inertia over a time squared (N/m, N·m/rad)
        self.stiffness = dimension_of(body.total_mass / t**2, known)
        self.static = {}
        try:
            if body.has_constant_loads():
                for unknown, value in body.static_equilibrium().items():
                    self.static[unknown] = dimension_of(value, known)
        except SymvibError:
            pass

    def named(self, dims) -> str:
        """The unit a textbook writes for a dimension: the file's own spelling when it is
        coherent (``N·m·s/rad``), else the system's."""
        unit = coherent_unit(dims, self.system)
        written = self.written.get(dimension_key(dims))
        if written is not None and unit and conversion_factor(written, unit) == 1:
            return written
        return unit

    def of(self, lhs, title: str) -> tuple[str, sp.Expr, bool]:
        """``(display unit, factor from the system's unit, angle?)`` of a result."""
        name = getattr(lhs, "name", None) or getattr(getattr(lhs, "func", None), "__name__", "")
        role = _ROLES.get(name)
        if title == "Static equilibrium" and lhs in self.static:
            return self._shown(self.static[lhs])
        if _EQUIVALENT.fullmatch(name or ""):
            return self.named(self.stiffness), sp.Integer(1), False
        if role == "coordinate" or role is None:
            return self._coordinate()
        if role == "damping":
            return self.named(self.damping), sp.Integer(1), False
        return role, sp.Integer(1), role == "rad"

    def _coordinate(self):
        if self.angular:
            return "rad", sp.Integer(1), False
        return self.length, conversion_factor(self.system.length, self.length), False

    def _shown(self, dims):
        if dims == dimension("m") and not self.angular:
            return self._coordinate()
        return self.named(dims), sp.Integer(1), False


def _numeric(expr) -> bool:
    return isinstance(expr, sp.Expr) and expr.free_symbols <= {t} and not expr.has(
        sp.core.function.AppliedUndef)


def _approximate(step, units: _Units | None, digits: int) -> Approximation | None:
    relation = step.relation
    if isinstance(relation, sp.Tuple) and all(isinstance(r, sp.Equality) for r in relation):
        if not all(_numeric(r.rhs) for r in relation):
            return None
        value = sp.Tuple(*(decimal_of(r.rhs, digits) for r in relation))
        return Approximation(value, "1/s" if units else "")
    if not isinstance(relation, sp.Equality) or not _numeric(relation.rhs):
        return None
    lhs, rhs = relation.lhs, relation.rhs
    if not (isinstance(lhs, (sp.Symbol, sp.core.function.AppliedUndef))) or rhs == 0:
        return None
    if units is None:
        return approximation(rhs, "", digits=digits, angle=getattr(lhs, "name", "") == "phi")
    unit, factor, angle = units.of(lhs, step.title)
    return approximation(rhs * factor, unit, digits=digits, angle=angle)


def with_decimals(derivation: Derivation, model, *, digits: int = DEFAULT_DIGITS) -> Derivation:
    """Return ``derivation`` with each numeric result also as a decimal with its unit.

    Parameters
    ----------
    derivation : Derivation
        The derivation of ``model`` with its numbers substituted.
    model : ModelFile
        The model file; its parameters' units give the units of the results
        (when every parameter that has a value also has a unit; otherwise the
        decimals have none).
    digits : int
        Significant figures, 1 to 30.

    Raises
    ------
    ModelFileError
        If the units of the parameters do not agree in the equation of motion.
    SymvibTypeError
        For ``digits`` out of range.
    """
    digits = check_digits(digits)
    valued = [p for p in model.parameters if p.value is not None]
    units = None
    if valued and all(p.unit for p in valued):
        units = _Units(model, {p.symbol: p.unit for p in model.parameters if p.unit})
    steps = tuple(replace(step, approximation=_approximate(step, units, digits))
                  for step in derivation.steps)
    return replace(derivation, steps=steps)


#: The unit of each quantity ``symvib check --model`` takes, by role (see :class:`_Units`).
_QUANTITY_ROLES = {"natural_frequency": "rad/s", "damped_frequency": "rad/s",
                   "natural_frequency_hz": "Hz", "period": "s", "critical_damping": "damping",
                   "steady_state_amplitude": "length", "steady_state_phase": "rad"}


def quantity_unit(model, quantity: str) -> str | None:
    """The unit of a model file's ``quantity`` in the model's system, or None.

    None when the quantity has no single unit (a response, an equation, ζ) or
    the file does not give a unit for every parameter with a value.

    Examples
    --------
    >>> from symvib.modelfile import example_path, load_model
    >>> model = load_model(example_path("harmonic"))
    >>> quantity_unit(model, "natural_frequency_hz"), quantity_unit(model, "critical_damping")
    ('Hz', 'N·s/m')
    >>> quantity_unit(model, "steady_state_amplitude"), quantity_unit(model, "response")
    ('m', None)
    """
    role = _QUANTITY_ROLES.get(quantity)
    valued = [p for p in model.parameters if p.value is not None]
    if role is None or not valued or not all(p.unit for p in valued):
        return None
    units = _Units(model, {p.symbol: p.unit for p in model.parameters if p.unit})
    if role == "damping":
        return units.named(units.damping)
    if role == "length":
        return "rad" if units.angular else units.system.length
    return role
