"""The seed note's standard systems, ready-made, shared by tests, docs and the CLI.

Each entry builds a :class:`~symvib.FreeBody` with positive symbols, as the
seed draws it (x positive downward, measured as the figure states).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from .body import FreeBody
from .errors import ModelError, SymvibTypeError
from .forces import damper, harmonic_force, spring, weight
from .symbols import coordinate, omega, t

__all__ = ["StandardModel", "MODELS", "get_model", "undamped", "damped", "forced", "unbalance"]

m, c, k, g = sp.symbols("m c k g", positive=True)
Delta = sp.Symbol("Delta", positive=True)
F0 = sp.Symbol("F_0", positive=True)
M, e = sp.symbols("M e", positive=True)
x = coordinate("x")


def undamped() -> FreeBody:
    """Fig. 2: mass on a spring under its weight; Δ is the static deflection (Eqs. 5-6)."""
    return FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta)])


def damped() -> FreeBody:
    """Fig. 3: mass, spring and viscous dashpot, hanging under its weight (Eq. 16)."""
    return FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta), damper(c, x)])


def forced() -> FreeBody:
    """Fig. 7: the damped system driven by F0 sin ωt, x from equilibrium (Eq. 29)."""
    return FreeBody(m, x, [spring(k, x), damper(c, x), harmonic_force(F0, omega)])


def unbalance() -> FreeBody:
    """Fig. 10: machine of total mass M with an eccentric mass m at e turning at ω (Eq. 37).

    The non-rotating mass M - m sits at x, the eccentric mass at x + e sin ωt.
    """
    return FreeBody(M - m, x, [spring(k, x), damper(c, x)],
                    attached=[(m, x + e * sp.sin(omega * t))])


@dataclass(frozen=True)
class StandardModel:
    """A named system of the seed note."""

    name: str
    figure: str
    title: str
    build: Callable[[], FreeBody]


MODELS: dict[str, StandardModel] = {
    entry.name: entry
    for entry in (
        StandardModel("undamped", "Fig. 2", "Undamped spring-mass system with weight", undamped),
        StandardModel("damped", "Fig. 3", "Viscously damped spring-mass system", damped),
        StandardModel("forced", "Fig. 7", "Damped system with harmonic excitation", forced),
        StandardModel("unbalance", "Fig. 10", "Rotating unbalance", unbalance),
    )
}


def get_model(name: str) -> StandardModel:
    """Return the standard model called ``name`` (see :data:`MODELS`).

    Raises
    ------
    SymvibTypeError
        If ``name`` is not a string.
    ModelError
        If there is no standard model of that name.

    Examples
    --------
    >>> get_model("unbalance").figure
    'Fig. 10'
    """
    if not isinstance(name, str):
        raise SymvibTypeError(f"a model name must be a string, got {type(name).__name__} {name!r}")
    if name not in MODELS:
        raise ModelError(f"no standard model named {name!r}; choose one of {sorted(MODELS)}")
    return MODELS[name]
