"""The course's problem templates, one per lesson topic, each solved by symvib.

Every ``_solve_*`` takes the drawn numbers in SI units and derives the answers
with symvib's own models (``SDOF``, ``BaseExcitation``, ``CoulombDamped``,
``EnergyModel``, ``MDOF``, ``symvib.stiffness``, the measurement functions);
nothing is typed in. Where a derivation is costly (a verified steady state, a
linearization), it is made once with symbols and evaluated at each student's
numbers by ``xreplace``. The ranges are those of textbook problems; draws near
resonance (|r - 1| < 0.1) or at an ambiguous count are refused and made again.
"""

from __future__ import annotations

import functools
import math

import sympy as sp

from .. import stiffness
from ..energy import EnergyModel
from ..errors import SymvibTypeError
from ..excitation import BaseExcitation
from ..friction import CoulombDamped
from ..harmonic import HarmonicMotion
from ..identification import damping_ratio_from_decrement, logarithmic_decrement
from ..mdof import MDOF
from ..sdof import SDOF, natural_frequency_from_deflection
from ..curves import unbalance_ratio
from ..symbols import coordinate, t
from ..symbols import zeta as zeta_symbol
from .core import Parameter, Part, Template

__all__ = ["TEMPLATES", "template", "template_names", "GRAVITY"]

#: g in m/s², as the problems state it.
GRAVITY = sp.Rational("9.81")
_MM = sp.Rational(1, 1000)
_G = ("g = 9.81 m/s²", r"g = 9.81\,\mathrm{m/s^{2}}")
_KN = 1000
_R = sp.Symbol("r", positive=True)


def _mass(low=1, high=20, name="m", what="the mass"):
    return Parameter(name, what, low, high, "kg")


def _stiffness(low=1, high=50, name="k", what="the stiffness"):
    return Parameter(name, what, low, high, "kN/m", scale=_KN, log=True)


def _zeta(low="0.02", high="0.5"):
    return Parameter("zeta", "the damping ratio", low, high)


def _away_from_resonance(v: dict, mass: str = "m", low=0.3, high=3.0) -> bool:
    """0.3 <= r <= 3 and |r - 1| >= 0.1 (a filter on the draw: floats are enough here)."""
    r = float(v["omega"]) / math.sqrt(float(v["k"] / v[mass]))
    return low <= r <= high and abs(r - 1) >= 0.1


# --------------------------------------------------------------------------- lesson 1

def _solve_harmonic(v: dict) -> dict:
    motion = HarmonicMotion(v["A"], 2 * sp.pi * v["f"])
    return {"tau": motion.period,
            "v_max": motion.velocity.subs(t, 0),                    # A ω cos 0
            "a_max": -motion.acceleration.subs(t, motion.period / 4)}  # -(-A ω² sin π/2)


HARMONIC = Template(
    "harmonic_motion", "Harmonic motion", "lesson 1: harmonic motion",
    ("A point vibrates harmonically, ", ("x = A sin(ωt)", r"x = A \sin \omega t"),
     ", with amplitude {A} at frequency {f}."),
    (Parameter("A", "the amplitude", 1, 50, "mm", scale=_MM),
     Parameter("f", "the frequency", "0.5", 50, "Hz", log=True)),
    (Part("tau", "the period", "s"), Part("v_max", "the largest velocity", "m/s"),
     Part("a_max", "the largest acceleration", "m/s^2")),
    _solve_harmonic)


# --------------------------------------------------------------------------- lesson 2

def _solve_natural(v: dict) -> dict:
    model = SDOF(v["m"], 0, v["k"])
    return {"omega_n": model.natural_frequency, "f_n": model.natural_frequency_hz,
            "tau_n": model.period}


NATURAL = Template(
    "natural_frequency", "Natural frequency", "lesson 2: undamped free vibration",
    "A mass {m} is held by a spring of stiffness {k} and vibrates freely without damping.",
    (_mass(), _stiffness()),
    (Part("omega_n", "the natural frequency", "rad/s"),
     Part("f_n", "the natural frequency", "Hz"), Part("tau_n", "the natural period", "s")),
    _solve_natural)


def _solve_deflection(v: dict) -> dict:
    f_n = natural_frequency_from_deflection(v["delta"], g=GRAVITY)
    return {"f_n": f_n, "omega_n": 2 * sp.pi * f_n}


DEFLECTION = Template(
    "static_deflection", "Natural frequency from the static deflection",
    "lesson 2: undamped free vibration",
    ("A machine set on its springs compresses them by {delta} under its own weight. Take ",
     _G, "."),
    (Parameter("delta", "the static deflection", "0.5", 40, "mm", scale=_MM, log=True),),
    (Part("f_n", "the natural frequency", "Hz"),
     Part("omega_n", "the natural frequency", "rad/s")),
    _solve_deflection)


# --------------------------------------------------------------------------- lesson 3

def _solve_damped(v: dict) -> dict:
    model = SDOF(v["m"], v["c"], v["k"])
    return {"c_c": model.critical_damping, "zeta": model.damping_ratio,
            "omega_d": model.damped_frequency, "tau_d": 2 * sp.pi / model.damped_frequency}


def _moderately_damped(v: dict) -> bool:
    return 0.02 <= float(v["c"]) / (2 * math.sqrt(float(v["k"] * v["m"]))) <= 0.5


DAMPED = Template(
    "damped_free_vibration", "Damped free vibration", "lesson 3: damped free vibration",
    "A mass {m} on a spring of stiffness {k} is damped by a dashpot of coefficient {c}.",
    (_mass(), _stiffness(), Parameter("c", "the damping coefficient", 5, 1000, "N s/m",
                                      log=True)),
    (Part("c_c", "the critical damping coefficient", "N s/m"),
     Part("zeta", "the damping ratio"), Part("omega_d", "the damped natural frequency", "rad/s"),
     Part("tau_d", "the damped period", "s")),
    _solve_damped, _moderately_damped)


def _solve_decrement(v: dict) -> dict:
    delta = logarithmic_decrement(v["x_1"], v["x_n"], cycles=int(v["n"]))
    zeta = damping_ratio_from_decrement(delta)
    return {"delta": delta, "zeta": zeta,
            "c": zeta * SDOF(v["m"], 0, v["k"]).critical_damping}


def _decaying(v: dict) -> bool:
    ratio = float(v["x_n"] / v["x_1"])
    return 0.05 <= ratio <= 0.8


DECREMENT = Template(
    "logarithmic_decrement", "Logarithmic decrement", "lesson 3: damped free vibration",
    "A record of the free vibration of a mass {m} on a spring of stiffness {k} shows a "
    "peak of {x_1} and, {n} cycles later, a peak of {x_n}.",
    (_mass(), _stiffness(), Parameter("x_1", "the first peak", 5, 50, "mm", scale=_MM),
     Parameter("n", "the number of cycles", 2, 8, step=1),
     Parameter("x_n", "the later peak", 1, 40, "mm", scale=_MM)),
    (Part("delta", "the logarithmic decrement"), Part("zeta", "the damping ratio"),
     Part("c", "the damping coefficient", "N s/m")),
    _solve_decrement, _decaying)


# --------------------------------------------------------------------------- lesson 4

#: The symbols of the derivations made once and evaluated at each student's numbers.
_m, _c, _k, _F0, _w, _Y, _me, _l = sp.symbols("m c k F_0 omega Y m_e l", positive=True)


@functools.cache
def _harmonic_steady_state() -> tuple:
    """X and φ of m x'' + c x' + k x = F0 sin ωt, derived (and verified) once by symvib."""
    steady = SDOF(_m, _c, _k, forcing=_F0 * sp.sin(_w * t)).steady_state()
    return steady.amplitude, steady.phase


def _solve_forced(v: dict) -> dict:
    amplitude, phase = _harmonic_steady_state()
    k, m = v["k"], v["m"]
    values = {_m: m, _k: k, _c: 2 * v["zeta"] * sp.sqrt(k * m), _F0: v["F_0"]}
    omega_n = SDOF(m, 0, k).natural_frequency
    return {"X": amplitude.xreplace({**values, _w: v["omega"]}),
            "phi": phase.xreplace({**values, _w: v["omega"]}),
            "X_res": amplitude.xreplace({**values, _w: omega_n})}


FORCED = Template(
    "forced_response", "Forced response and resonance", "lesson 4: harmonic forcing",
    ("A mass {m} on a spring of stiffness {k}, with damping ratio {zeta}, is driven by the "
     "force ", ("F₀ sin(ωt)", r"F_0 \sin \omega t"), " with {F_0} and {omega}. The steady "
     "state is ", ("x = X sin(ωt − φ)", r"x = X \sin(\omega t - \phi)"), "."),
    (_mass(), _stiffness(), _zeta(), Parameter("F_0", "the force amplitude", 10, 500, "N"),
     Parameter("omega", "the forcing frequency", 5, 300, "rad/s", log=True)),
    (Part("X", "the steady-state amplitude", "mm", _MM), Part("phi", "the phase lag", "rad"),
     Part("X_res", "the amplitude {} if the force were at the natural frequency", "mm", _MM)),
    _solve_forced, lambda v: _away_from_resonance(v) and 0.2 <= 1000 * v["F_0"] / v["k"] <= 20)


@functools.cache
def _unbalance_steady_state() -> sp.Expr:
    """X of M x'' + c x' + k x = m e ω² sin ωt (Eqs. 37-38), derived once by symvib."""
    return SDOF(_m, _c, _k, forcing=_me * _w ** 2 * sp.sin(_w * t)).steady_state().amplitude


@functools.cache
def _high_speed_ratio() -> sp.Expr:
    """MX/(m0 e) = r²/sqrt((1 - r²)² + (2ζr)²) -> 1 as r -> ∞ (Eq. 40)."""
    return sp.limit(unbalance_ratio(_R, zeta_symbol), _R, sp.oo)


def _solve_unbalance(v: dict) -> dict:
    omega = 2 * sp.pi * v["N"] / 60
    imbalance = v["m_0"] * v["e"]
    values = {_m: v["M"], _k: v["k"], _c: 2 * v["zeta"] * sp.sqrt(v["k"] * v["M"]),
              _me: imbalance, _w: omega}
    return {"X": _unbalance_steady_state().xreplace(values),
            "X_inf": imbalance / v["M"] * _high_speed_ratio()}


def _unbalance_admissible(v: dict) -> bool:
    omega = 2 * sp.pi * v["N"] / 60
    return (_away_from_resonance({**v, "omega": omega}, mass="M")
            and v["m_0"] <= v["M"] / 10)


UNBALANCE = Template(
    "rotating_unbalance", "Rotating unbalance", "lesson 5: rotating unbalance",
    "A machine of total mass {M} runs at {N} on mounts of stiffness {k} and damping ratio "
    "{zeta}. Its rotor carries an unbalanced mass {m_0} at an eccentricity {e}.",
    (Parameter("M", "the machine mass", 20, 500, "kg", log=True),
     Parameter("N", "the speed", 300, 3000, "rpm", log=True),
     _stiffness(50, 5000), _zeta("0.02", "0.3"),
     Parameter("m_0", "the unbalanced mass", "0.1", 5, "kg", log=True),
     Parameter("e", "the eccentricity", 5, 100, "mm", scale=_MM, log=True)),
    (Part("X", "the steady-state amplitude", "mm", _MM),
     Part("X_inf", "the amplitude it tends to at very high speed", "mm", _MM, symbol="")),
    _solve_unbalance, _unbalance_admissible)


@functools.cache
def _base_amplitude() -> sp.Expr:
    """X of the mass on a base moving as Y sin ωt, derived once by symvib."""
    return BaseExcitation(_m, _c, _k, _Y, _w).absolute_motion().amplitude


def _solve_base(v: dict) -> dict:
    values = {_m: v["m"], _k: v["k"], _c: 2 * v["zeta"] * sp.sqrt(v["k"] * v["m"]),
              _Y: v["Y"], _w: v["omega"]}
    amplitude = _base_amplitude().xreplace(values)
    return {"T_R": amplitude / v["Y"], "X": amplitude}


BASE = Template(
    "base_excitation", "Base excitation and transmissibility", "lesson 6: base excitation",
    ("An instrument of mass {m} sits on a mount of stiffness {k} and damping ratio {zeta}. "
     "The floor moves as ", ("y = Y sin(ωt)", r"y = Y \sin \omega t"), " with {Y} and "
     "{omega}."),
    (_mass(), _stiffness(), _zeta("0.02", "0.3"),
     Parameter("Y", "the base amplitude", "0.5", 10, "mm", scale=_MM),
     Parameter("omega", "the base frequency", 5, 300, "rad/s", log=True)),
    (Part("T_R", "the displacement transmissibility {}, the amplitude ratio X/Y"),
     Part("X", "the amplitude of the instrument", "mm", _MM)),
    _solve_base, _away_from_resonance)


# --------------------------------------------------------------------------- lesson 7

@functools.cache
def _pendulum() -> SDOF:
    """The linearized pendulum of length l, from its energies (Lagrange), derived once."""
    theta = coordinate("theta", angular=True)
    m = sp.Symbol("m", positive=True)         # the bob's mass: it cancels
    model = EnergyModel(m * _l ** 2 * theta.diff(t) ** 2 / 2,
                        m * GRAVITY * _l * (1 - sp.cos(theta)), theta)
    return model.linearized(about=0).sdof()


def _solve_pendulum(v: dict) -> dict:
    linear = _pendulum()
    return {"omega_n": linear.natural_frequency.xreplace({_l: v["l"]}),
            "tau_n": linear.period.xreplace({_l: v["l"]})}


PENDULUM = Template(
    "pendulum", "Simple pendulum", "lesson 7: the pendulum and the energy method",
    ("A small bob hangs on a light string of length {l} and swings through small angles. "
     "Take ", _G, "."),
    (Parameter("l", "the length", "0.2", "2.5", "m", log=True),),
    (Part("omega_n", "the natural frequency", "rad/s"), Part("tau_n", "the period", "s")),
    _solve_pendulum)


def _solve_springs(v: dict) -> dict:
    k_eq = stiffness.parallel(stiffness.series(v["k_1"], v["k_2"]), v["k_3"])
    return {"k_eq": k_eq, "omega_n": SDOF(v["m"], 0, k_eq).natural_frequency}


SPRINGS = Template(
    "equivalent_springs", "Equivalent stiffness", "lesson 8: equivalent springs",
    "A mass {m} is held by two springs in series, {k_1} and {k_2}, and, in parallel with "
    "that pair, a third spring {k_3}.",
    (_mass(), _stiffness(name="k_1"), _stiffness(name="k_2"), _stiffness(name="k_3")),
    (Part("k_eq", "the equivalent stiffness", "kN/m", _KN),
     Part("omega_n", "the natural frequency", "rad/s")),
    _solve_springs)


def _solve_cantilever(v: dict) -> dict:
    second_moment = v["b"] * v["h"] ** 3 / 12
    k = stiffness.cantilever(_STEEL, second_moment, v["l"])
    return {"k": k, "omega_n": SDOF(v["m"], 0, k).natural_frequency}


#: Young's modulus of steel, as the problem states it (Pa).
_STEEL = 200 * 10 ** 9

CANTILEVER = Template(
    "cantilever", "A mass on a cantilever", "lesson 8: equivalent springs",
    ("A mass {m} sits at the free end of a steel cantilever of length {l} with a rectangular "
     "section {b} wide and {h} deep, loaded across its depth (",
     ("I = bh³/12", r"I = b h^{3}/12"), "). Take ",
     ("E = 200 GPa", r"E = 200\,\mathrm{GPa}"), " and neglect the beam's own mass."),
    (_mass(5, 100), Parameter("l", "the length", "0.3", 2, "m"),
     Parameter("b", "the width", 20, 100, "mm", scale=_MM),
     Parameter("h", "the depth", 5, 30, "mm", scale=_MM)),
    (Part("k", "the stiffness at the tip", "kN/m", _KN),
     Part("omega_n", "the natural frequency", "rad/s")),
    _solve_cantilever, lambda v: v["h"] < v["b"])


# --------------------------------------------------------------------------- lesson 9

def _coulomb(v: dict) -> CoulombDamped:
    return CoulombDamped.from_friction_coefficient(v["m"], v["k"], v["mu"], v["m"] * GRAVITY)


def _solve_coulomb(v: dict) -> dict:
    model = _coulomb(v)
    return {"decay": model.decay_per_cycle, "n": len(model.half_cycles(v["x_0"])),
            "x_rest": model.rest_position(v["x_0"]), "t_stop": model.stop_time(v["x_0"])}


def _clear_count(v: dict) -> bool:
    """Some motion, at most 20 half cycles, and x0 not near a change of their count."""
    band = v["mu"] * v["m"] * GRAVITY / v["k"]
    count = float((v["x_0"] - band) / (2 * band))
    return 1 <= count <= 20 and 0.1 <= count % 1 <= 0.9


COULOMB = Template(
    "coulomb_friction", "Dry friction", "lesson 9: Coulomb damping",
    ("A block of mass {m} on a spring of stiffness {k} slides on a floor with coefficient "
     "of friction {mu}. It is pulled to {x_0} from the unstretched position and let go "
     "from rest. Take ", _G, "."),
    (_mass(), _stiffness(0.5, 10), Parameter("mu", "the coefficient of friction", "0.05", "0.4"),
     Parameter("x_0", "the initial displacement", 10, 100, "mm", scale=_MM)),
    (Part("decay", "the loss of amplitude per cycle", "mm", _MM, symbol="Delta"),
     Part("n", "the number {} of half cycles before it stops"),
     Part("x_rest", "the position {} where it stops (positive on the starting side)", "mm", _MM,
          symbol="x_r"),
     Part("t_stop", "the time {} at which it stops", "s", symbol="t_s")),
    _solve_coulomb, _clear_count)


# --------------------------------------------------------------------------- lesson 10

def _solve_two_dof(v: dict) -> dict:
    K = [[v["k_1"] + v["k_2"], -v["k_2"]], [-v["k_2"], v["k_2"]]]
    model = MDOF([[v["m_1"], 0], [0, v["m_2"]]], [[0, 0], [0, 0]], K)
    low, high = sorted(model.natural_frequencies(), key=float)
    return {"omega_1": low, "omega_2": high}


TWO_DOF = Template(
    "two_dof", "Two degrees of freedom", "lesson 10: two degrees of freedom",
    "A spring {k_1} joins the wall to a mass {m_1}; a spring {k_2} joins that mass to a "
    "second mass {m_2}, which is otherwise free. There is no damping.",
    (_mass(name="m_1", what="the first mass"), _mass(name="m_2", what="the second mass"),
     _stiffness(name="k_1"), _stiffness(name="k_2")),
    (Part("omega_1", "the lower natural frequency", "rad/s"),
     Part("omega_2", "the higher natural frequency", "rad/s")),
    _solve_two_dof)


#: Every template, by name, in the order of the lessons.
TEMPLATES = {tpl.name: tpl for tpl in (HARMONIC, NATURAL, DEFLECTION, DAMPED, DECREMENT,
                                       FORCED, UNBALANCE, BASE, PENDULUM, SPRINGS, CANTILEVER,
                                       COULOMB, TWO_DOF)}


def template_names() -> tuple:
    """The names of the templates, in the order of the lessons.

    Examples
    --------
    >>> template_names()[:3]
    ('harmonic_motion', 'natural_frequency', 'static_deflection')
    """
    return tuple(TEMPLATES)


def template(name: str) -> Template:
    """The template called ``name``.

    Raises
    ------
    SymvibTypeError
        If there is no such template (the message lists them).

    Examples
    --------
    >>> tpl = template("pendulum")
    >>> [part.name for part in tpl.parts]
    ['omega_n', 'tau_n']
    """
    if not isinstance(name, str) or name not in TEMPLATES:
        raise SymvibTypeError(f"there is no exercise template {name!r}; the templates are "
                              f"{', '.join(TEMPLATES)}")
    return TEMPLATES[name]
