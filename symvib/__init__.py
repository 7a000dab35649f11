"""symvib: a symbolic derivation engine for mechanical vibration."""

from .body import FreeBody
from .damping import DampingCase
from .errors import (
    IndeterminateCaseError,
    ModelError,
    NoEquilibriumError,
    NonlinearModelError,
    SymvibError,
    SymvibTypeError,
    TimeVaryingModelError,
    VerificationError,
)
from .forces import Force, damper, harmonic_force, spring, weight
from .sdof import SDOF, natural_frequency_from_deflection
from .symbols import coordinate, omega, omega_d, omega_n, r, s, t, zeta

__all__ = [
    "t", "s", "zeta", "omega_n", "omega_d", "omega", "r", "coordinate",
    "Force", "spring", "damper", "weight", "harmonic_force",
    "FreeBody", "SDOF", "natural_frequency_from_deflection", "DampingCase",
    "SymvibError", "SymvibTypeError", "ModelError", "NonlinearModelError",
    "TimeVaryingModelError", "NoEquilibriumError", "IndeterminateCaseError",
    "VerificationError",
]
