"""symvib: a symbolic derivation engine for mechanical vibration.

The names below follow the data flow: symbols and forces, the free body, the
linear model and its damping case, the free and forced responses, numbers,
derivations, parsing and checking. ``symvib.plots`` (matplotlib) and
``symvib.identify`` (scipy) load on first use, so ``import symvib`` imports
neither matplotlib nor scipy; so do the derivations, the readers of text and
model files (TOML) and the checker (:data:`_LAZY`): ``import symvib`` costs
little more than ``import sympy, numpy``.
"""

from ._lazy import lazy as _lazily
from .errors import (
    CheckTimeout,
    EvaluatorError,
    IndeterminateCaseError,
    IndeterminateStabilityError,
    ModelError,
    ModelFileError,
    NoEquilibriumError,
    NonHarmonicForcingError,
    NonlinearModelError,
    ParseError,
    ResonanceError,
    SymvibError,
    SymvibTypeError,
    TimeVaryingModelError,
    UnstableModelError,
    UnsupportedForcingError,
    VerificationError,
)
from .symbols import coordinate, omega, omega_d, omega_n, r, s, t, zeta
from .forces import (
    Force, damper, dry_friction, harmonic_force, spring, torsional_damper, torsional_spring, weight,
)
from .harmonic import HarmonicMotion
from .body import FreeBody
from .energy import EnergyModel
from .damping import DampingCase, Stability
from .sdof import SDOF, natural_frequency_from_deflection
from .forced import SteadyState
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
from .curves import (
    displacement_transmissibility,
    force_transmissibility,
    magnification_factor,
    magnification_peak,
    peak_of_transmissibility,
    phase_angle,
    relative_motion_phase,
    relative_motion_ratio,
    transmissibility_phase,
    unbalance_peak,
    unbalance_ratio,
)
from .excitation import (
    BaseExcitation,
    BaseExcitationResponse,
    duhamel_response,
    impulse_response,
    step_response,
)
from .transient import Peak, first_peak, overshoot, settling_time, shock_spectrum
from .friction import CoulombDamped, HalfCycle, equivalent_viscous_damping
from .mdof import MDOF
from .mdof_numeric import NumericMDOF
from .absorber import den_hartog
from .system import System
from .numeric import Evaluator, evaluator
from . import loads, stiffness
from .design import IndeterminateSolutionError, NoSolutionError, solve_design
from .support import (
    AccelerationRecord, RecordResponse, ResponseSpectrum, response_spectrum, support_motion,
)
from .equivalent import equivalent_stiffness

__all__ = [
    # symbols and forces
    "t", "s", "zeta", "omega_n", "omega_d", "omega", "r", "coordinate",
    "Force", "spring", "damper", "torsional_spring", "torsional_damper", "weight",
    "harmonic_force", "HarmonicMotion", "dry_friction", "equivalent_stiffness",
    # the free body and the linear model
    "FreeBody", "EnergyModel", "SDOF", "natural_frequency_from_deflection", "DampingCase", "Stability",
    # forced response and measurements
    "SteadyState", "magnification_factor", "phase_angle", "unbalance_ratio",
    "magnification_peak", "unbalance_peak",
    "damping_ratio_from_unbalance", "UnbalancePeakReading", "logarithmic_decrement",
    "damping_ratio_from_decrement", "decrement_from_damping_ratio", "half_power_frequencies",
    "damping_ratio_from_bandwidth", "quality_factor", "quality_factor_from_bandwidth",
    "BaseExcitation", "BaseExcitationResponse", "displacement_transmissibility",
    "force_transmissibility", "transmissibility_phase", "relative_motion_ratio",
    "relative_motion_phase", "peak_of_transmissibility", "step_response", "impulse_response",
    "duhamel_response",
    # loads in time, their responses and peaks
    "loads", "shock_spectrum", "first_peak", "overshoot", "settling_time", "Peak",
    # several degrees of freedom
    "System", "MDOF", "NumericMDOF", "den_hartog",
    # dry friction and equivalent damping
    "CoulombDamped", "HalfCycle", "equivalent_viscous_damping",
    # design and equivalent stiffness
    "stiffness", "solve_design", "NoSolutionError", "IndeterminateSolutionError",
    # support motion and earthquake records
    "support_motion", "AccelerationRecord", "RecordResponse", "response_spectrum",
    "ResponseSpectrum",
    # numbers, derivations, text, checking
    "evaluator", "Evaluator", "derive", "Derivation", "Step", "parse", "from_srepr",
    "load_model", "check", "check_steps", "grade", "GradeReport", "Verdict", "StepsVerdict",
    "Counterexample", "time_limit",
    # errors
    "SymvibError", "SymvibTypeError", "ModelError", "NonlinearModelError",
    "TimeVaryingModelError", "NoEquilibriumError", "IndeterminateCaseError",
    "IndeterminateStabilityError", "UnstableModelError",
    "VerificationError", "NonHarmonicForcingError", "ResonanceError",
    "UnsupportedForcingError", "ParseError", "EvaluatorError", "ModelFileError",
    "CheckTimeout",
]


#: The public names loaded on first use, and their modules.
_LAZY = {
    **dict.fromkeys(["Derivation", "Step", "derive"], "derivation"),
    "parse": "parsing", "from_srepr": "srepr", "load_model": "modelfile",
    "time_limit": "_budget",
    **dict.fromkeys(["Counterexample", "GradeReport", "StepsVerdict", "Verdict", "check",
                     "check_steps", "grade"], "checking"),
}


# symvib.plots, symvib.identify, symvib.exercises and the names of _LAZY load on first use
__getattr__, __dir__ = _lazily(__name__, _LAZY, __all__,
                               modules=("plots", "identify", "exercises"))
