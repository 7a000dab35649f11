"""symvib: a symbolic derivation engine for mechanical vibration."""

from .body import FreeBody
from .damping import DampingCase
from .errors import (
    IndeterminateCaseError,
    ModelError,
    NoEquilibriumError,
    NonHarmonicForcingError,
    NonlinearModelError,
    ResonanceError,
    SymvibError,
    SymvibTypeError,
    TimeVaryingModelError,
    VerificationError,
)
from .forced import (
    SteadyState,
    magnification_factor,
    magnification_peak,
    phase_angle,
    unbalance_peak,
    unbalance_ratio,
)
from .forces import Force, damper, harmonic_force, spring, weight
from .parsing import ParseError, parse
from .sdof import SDOF, natural_frequency_from_deflection
from .symbols import coordinate, omega, omega_d, omega_n, r, s, t, zeta
from .errors import UnsupportedForcingError
from .excitation import (
    BaseExcitation,
    BaseExcitationResponse,
    displacement_transmissibility,
    duhamel_response,
    force_transmissibility,
    impulse_response,
    peak_of_transmissibility,
    relative_motion_phase,
    relative_motion_ratio,
    step_response,
    transmissibility_phase,
)
from .identification import (
    UnbalancePeakReading,
    damping_ratio_from_bandwidth,
    damping_ratio_from_decrement,
    damping_ratio_from_unbalance,
    decrement_from_damping_ratio,
    half_power_frequencies,
    logarithmic_decrement,
    quality_factor,
    quality_factor_from_bandwidth,
)

__all__ = [
    "t", "s", "zeta", "omega_n", "omega_d", "omega", "r", "coordinate",
    "Force", "spring", "damper", "weight", "harmonic_force",
    "FreeBody", "SDOF", "natural_frequency_from_deflection", "DampingCase",
    "SymvibError", "SymvibTypeError", "ModelError", "NonlinearModelError",
    "TimeVaryingModelError", "NoEquilibriumError", "IndeterminateCaseError",
    "VerificationError",
    "SteadyState", "magnification_factor", "phase_angle", "unbalance_ratio",
    "magnification_peak", "unbalance_peak", "NonHarmonicForcingError", "ResonanceError",
    "damping_ratio_from_unbalance", "UnbalancePeakReading", "logarithmic_decrement",
    "damping_ratio_from_decrement", "decrement_from_damping_ratio", "half_power_frequencies",
    "damping_ratio_from_bandwidth", "quality_factor", "quality_factor_from_bandwidth",
    "BaseExcitation", "BaseExcitationResponse", "displacement_transmissibility",
    "force_transmissibility", "transmissibility_phase", "relative_motion_ratio",
    "relative_motion_phase", "peak_of_transmissibility", "step_response", "impulse_response",
    "duhamel_response", "UnsupportedForcingError",
    "parse", "ParseError",
]
