"""The element kinds of a model file's ``[[forces]]``, and its equivalent-stiffness tables.

Each kind (``spring``, ``damper``, ``weight``, ``harmonic_force``, ``pulse``,
``friction``, ...) names its required and optional keys and how it builds its
forces (:mod:`symvib.forces`, :mod:`symvib.loads`) and attached masses from the
coordinate and the values read; :data:`KINDS` lists them. :data:`STIFFNESSES`
lists the equivalent stiffnesses (:mod:`symvib.stiffness`) a ``stiffness`` table
may name. The reader of the file (:mod:`symvib.modelfile_reader`) checks the keys.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import sympy as sp

from . import loads
from . import stiffness as equivalent
from .errors import ModelFileError
from .excitation import BaseExcitation
from .forces import (Force, damper, dry_friction, harmonic_force, spring, torsional_damper,
                     torsional_spring, weight)
from .symbols import is_angular, t

__all__ = ["KINDS", "STIFFNESSES", "PULSES"]


# --------------------------------------------------------------------------- element kinds

@dataclass(frozen=True)
class _Kind:
    """An element kind: its keys and how it builds forces and attached masses."""

    required: tuple[str, ...]
    optional: tuple[str, ...]
    build: Callable[..., tuple[list, list]]
    defaults: Mapping[str, str] = field(default_factory=dict)
    moving: tuple[str, ...] = ()     # keys whose expressions may hold x, x' and t
    labelled: bool = True
    words: tuple[str, ...] = ()      # keys whose values are words, not expressions


def _spring(x, v):
    return [spring(v["stiffness"], x, offset=v.get("offset", 0))], []


def _damper(x, v):
    return [damper(v["coefficient"], x)], []


def _weight(x, v):
    return [weight(v["mass"], v["g"])], []


def _harmonic_force(x, v):
    return [harmonic_force(v["amplitude"], v["frequency"], v.get("phase", 0))], []


def _unbalance(x, v):
    """The eccentric mass m at x + e sin(ω t), as in :func:`symvib.models.unbalance`."""
    for key, what in (("eccentricity", "eccentricity e"), ("speed", "speed omega")):
        value = v[key]
        if value.has(t) or value.has(x):
            raise ModelFileError(f"the {what} must be constant, got {value}")
    if v["speed"].is_positive is False:
        raise ModelFileError(f"the speed omega must be positive, got {v['speed']}")
    return [], [(v["mass"], x + v["eccentricity"] * sp.sin(v["speed"] * t))]


def _base_motion(x, v):
    """Spring and damper on x - y, y = Y sin(ω t), as :meth:`BaseExcitation.free_body`."""
    system = BaseExcitation(1, v.get("damping", 0), v["stiffness"], v["amplitude"],
                            v["frequency"], coordinate=x)
    forces = system.free_body().forces
    return list(forces if "damping" in v else forces[:1]), []


def _force(x, v):
    return [Force("force", v["expr"])], []


def _torsional_spring(x, v):
    _require_angular(x, "torsional_spring")
    return [torsional_spring(v["stiffness"], x, offset=v.get("offset", 0))], []


def _torsional_damper(x, v):
    _require_angular(x, "torsional_damper")
    return [torsional_damper(v["coefficient"], x)], []


def _pendulum_gravity(x, v):
    """The restoring moment of gravity on a pendulum, -m g l sin θ (θ from the downward vertical)."""
    _require_angular(x, "pendulum_gravity")
    return [Force("gravity", -v["mass"] * v["g"] * v["length"] * sp.sin(x))], []


def _moment(x, v):
    _require_angular(x, "moment")
    return [Force("moment", v["expr"])], []


#: The shapes of a ``pulse``: shape -> the load of :mod:`symvib.loads`.
PULSES = {"rectangular": loads.rectangular_pulse, "half_sine": loads.half_sine_pulse,
          "triangular": loads.triangular_pulse}


def _pulse(x, v):
    """A pulse of :mod:`symvib.loads` of height F0 and duration t1, starting at the delay."""
    shape = v["shape"]
    if shape not in PULSES:
        close = difflib.get_close_matches(shape, PULSES, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ModelFileError(f"unknown pulse shape {shape!r}{hint}; the shapes are "
                             f"{', '.join(PULSES)}")
    load = PULSES[shape](v["amplitude"], v["duration"])
    if "delay" in v:
        load = loads.delayed(load, v["delay"])
    return [Force(f"{shape.replace('_', '-')} pulse", load)], []


def _impulse(x, v):
    return [Force("impulse", loads.impulse(v["magnitude"], v.get("time", 0)))], []


def _friction(x, v):
    """Coulomb friction F = friction_force, or F = coefficient * normal_force."""
    given = [key for key in ("friction_force", "coefficient", "normal_force") if key in v]
    if given == ["friction_force"]:
        return [dry_friction(v["friction_force"], x)], []
    if given == ["coefficient", "normal_force"]:
        return [dry_friction(v["coefficient"] * v["normal_force"], x)], []
    raise ModelFileError("a friction takes friction_force = \"F\", or coefficient = \"mu\" "
                         f"with normal_force = \"m*g\"; got {', '.join(given) or 'neither'}")


def _support_motion(x, v):
    """The support's acceleration a(t) acting on the relative coordinate as -m a(t)."""
    return [Force("support acceleration", -v["mass"] * v["acceleration"])], []


def _hysteretic_damping(x, v):
    """No force: the loss factor is the model's (read by ``_Reader.read``)."""
    return [], []


def _require_angular(x, kind: str) -> None:
    if not is_angular(x):
        raise ModelFileError(
            f"a {kind} acts on an angle, but the coordinate {x} is not angular; write "
            "angular = true under [model]"
        )


#: The element kinds of ``[[forces]]``: kind -> (required keys, optional keys).
KINDS: dict[str, _Kind] = {
    "spring": _Kind(("stiffness",), ("offset",), _spring, moving=("offset",)),
    "damper": _Kind(("coefficient",), (), _damper),
    "weight": _Kind(("mass",), ("g",), _weight, defaults={"g": "g"}),
    "harmonic_force": _Kind(("amplitude", "frequency"), ("phase",), _harmonic_force),
    "unbalance": _Kind(("mass", "eccentricity", "speed"), (), _unbalance, labelled=False),
    "base_motion": _Kind(("amplitude", "frequency", "stiffness"), ("damping",), _base_motion,
                         labelled=False),
    "force": _Kind(("expr",), (), _force, moving=("expr",)),
    "torsional_spring": _Kind(("stiffness",), ("offset",), _torsional_spring, moving=("offset",)),
    "torsional_damper": _Kind(("coefficient",), (), _torsional_damper),
    "pendulum_gravity": _Kind(("mass", "length"), ("g",), _pendulum_gravity,
                              defaults={"g": "g"}),
    "moment": _Kind(("expr",), (), _moment, moving=("expr",)),
    "pulse": _Kind(("shape", "amplitude", "duration"), ("delay",), _pulse, words=("shape",)),
    "impulse": _Kind(("magnitude",), ("time",), _impulse),
    "friction": _Kind((), ("friction_force", "coefficient", "normal_force"), _friction),
    "support_motion": _Kind(("acceleration", "mass"), (), _support_motion,
                            moving=("acceleration",)),
    "hysteretic_damping": _Kind(("loss_factor",), (), _hysteretic_damping, labelled=False),
}

#: The kinds whose ``stiffness`` may be an equivalent-stiffness table.
_STIFFNESS_KEY = {"spring": "stiffness", "torsional_spring": "stiffness"}

#: The equivalent stiffnesses a table may name: name -> (function, required, optional keys);
#: ``series`` and ``parallel`` take an array of stiffnesses instead.
STIFFNESSES: dict[str, tuple[Callable, tuple[str, ...], tuple[str, ...]]] = {
    "series": (equivalent.series, (), ()),
    "parallel": (equivalent.parallel, (), ()),
    "cut_spring": (equivalent.cut_spring, ("k", "fraction"), ()),
    "cantilever": (equivalent.cantilever, ("E", "I", "l"), ()),
    "simply_supported": (equivalent.simply_supported, ("E", "I", "l"), ("a",)),
    "fixed_fixed": (equivalent.fixed_fixed, ("E", "I", "l"), ()),
    "axial_rod": (equivalent.axial_rod, ("E", "A", "l"), ()),
    "shaft": (equivalent.shaft, ("G", "J", "l"), ()),
    "helical_spring": (equivalent.helical_spring, ("G", "d", "D", "n"), ()),
}
