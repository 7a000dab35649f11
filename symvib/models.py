"""The lecture note's standard systems: one registry, the shipped model files.

Each standard model *is* a model file shipped in ``symvib/examples`` (listed by
:func:`symvib.modelfile.examples`); :data:`MODELS` names them in the order of
the lecture note's figures, and the functions below read them. So the library
(``models.damped()``), ``symvib models``, ``symvib derive NAME`` and
``symvib check --model NAME`` speak of the same systems, and a system is added
by adding a file.

The files are the source, not this module, because a file holds all a model
has -- its symbols with their assumptions, numeric values, units and
descriptions, the initial conditions and the derivation's options -- and it is
what a user copies to write a model of their own. (So, against the layout's
sketch, this module comes after :mod:`symvib.modelfile` and imports it.)

Each body is the lecture note's, with positive symbols (x positive downward,
measured as the figure states); ``harmonic`` is Fig. 7 with numbers. The course
goes on with the pendulums (simple, compound, with a spring, inverted), a disc
on a shaft and springs in series, beyond the lecture note's figures: their
files ask for the linearization about an equilibrium ([derive]
linearize_about), so :meth:`StandardModel.build` gives the linear body, and
``linearized=False`` the body as written.

Examples
--------
>>> list(MODELS)
['undamped', 'damped', 'forced', 'harmonic', 'unbalance', 'absorber', 'chain_2dof', 'compound_pendulum', 'inverted_pendulum', 'pendulum_spring', 'quarter_car', 'shear_building', 'simple_pendulum', 'springs_series', 'torsional']
>>> damped().equation_of_motion()
Eq(m*Derivative(x(t), (t, 2)), -c*Derivative(x(t), t) + g*m - k*(Delta + x(t)))
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import sympy as sp

from .body import FreeBody
from .errors import ModelError, SymvibTypeError
from .forces import spring
from .modelfile import ModelFile, examples, load_model
from .symbols import coordinate, g, omega
from .system import System

__all__ = ["StandardModel", "MODELS", "get_model", "undamped", "damped", "forced", "harmonic",
           "unbalance", "simple_pendulum", "compound_pendulum", "pendulum_spring",
           "inverted_pendulum", "torsional", "springs_series",
           "chain_2dof", "absorber", "quarter_car", "shear_building",
           "m", "c", "k", "g", "Delta", "F0", "M", "e", "omega", "x", "theta"]

#: The symbols the standard model files declare (all positive), for building on them.
m, c, k = sp.symbols("m c k", positive=True)
Delta = sp.Symbol("Delta", positive=True)
F0 = sp.Symbol("F_0", positive=True)
M, e = sp.symbols("M e", positive=True)
#: The coordinate of the translational standard models.
x = coordinate("x")
#: The coordinate of the pendulums and the disc on a shaft.
theta = coordinate("theta", angular=True)


@cache
def _read(path: Path) -> ModelFile:
    """The model file at ``path``, read once (a ModelFile is immutable)."""
    return load_model(path)


@dataclass(frozen=True)
class StandardModel:
    """A standard system of the lecture note: a shipped model file, by name.

    Attributes
    ----------
    name : str
        The name ``symvib derive`` and ``symvib check --model`` take.
    path : Path
        The shipped model file.

    Examples
    --------
    >>> entry = get_model("unbalance")
    >>> entry.figure, entry.title, entry.path.name
    ('Fig. 10', 'Rotating unbalance', 'unbalance.toml')
    """

    name: str
    path: Path

    @property
    def model_file(self) -> ModelFile:
        """The model file, read (once) by :func:`symvib.modelfile.load_model`."""
        return _read(self.path)

    @property
    def title(self) -> str:
        """The file's [model] title."""
        return self.model_file.title

    @property
    def figure(self) -> str | None:
        """The lecture note's figure ("Fig. 3")."""
        return self.model_file.figure

    def build(self, *, linearized: bool = True) -> FreeBody:
        """Return the free body as the file derives it (its numbers substituted, if any).

        A file of several coordinates gives its :class:`~symvib.System`.

        A file that asks for a linearization ([derive] linearize_about) gives
        the linearized body; ``linearized=False`` the body as written.
        """
        return self.model_file.free_body(linearized=linearized)

    def free_body(self, *, substitute: bool | None = None, keep=(),
                  linearized: bool = True) -> FreeBody:
        """Return :meth:`ModelFile.free_body <symvib.modelfile.ModelFile.free_body>`."""
        return self.model_file.free_body(substitute=substitute, keep=keep,
                                         linearized=linearized)


#: The standard models, ``{name: StandardModel}``, in the lecture note's figure order.
MODELS: dict[str, StandardModel] = {name: StandardModel(name, path)
                                    for name, path in examples().items()}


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
    >>> get_model("dampd")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: no standard model named 'dampd' (did you mean 'damped'?); the standard models are undamped, damped, forced, harmonic, unbalance, absorber, chain_2dof, compound_pendulum, inverted_pendulum, pendulum_spring, quarter_car, shear_building, simple_pendulum, springs_series, torsional (see symvib models)
    """
    if not isinstance(name, str):
        raise SymvibTypeError(f"a model name must be a string, got {type(name).__name__} {name!r}")
    if name not in MODELS:
        close = [n for n in MODELS if n.lower() == name.lower()] or \
            difflib.get_close_matches(name, MODELS, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ModelError(f"no standard model named {name!r}{hint}; the standard models are "
                         f"{', '.join(MODELS)} (see symvib models)")
    return MODELS[name]


def undamped() -> FreeBody:
    """Fig. 2: mass on a spring under its weight; Δ is the static deflection (Eqs. 5-6).

    Examples
    --------
    >>> undamped().sdof()
    SDOF(mass=m, damping=0, stiffness=k, forcing=0, coordinate=x(t))
    """
    return MODELS["undamped"].build()


def damped() -> FreeBody:
    """Fig. 3: mass, spring and viscous dashpot, hanging under its weight (Eq. 16)."""
    return MODELS["damped"].build()


def forced() -> FreeBody:
    """Fig. 7: the damped system driven by F0 sin ωt, x from equilibrium (Eq. 29)."""
    return MODELS["forced"].build()


def harmonic() -> FreeBody:
    """Fig. 7 with numbers: 4 kg, 32 N·s/m, 400 N/m, driven by 34 sin 5t N (Eqs. 29-31).

    Examples
    --------
    >>> harmonic().sdof().steady_state().amplitude
    1/10
    """
    return MODELS["harmonic"].build()


def unbalance() -> FreeBody:
    """Fig. 10: machine of total mass M with an eccentric mass m at e turning at ω (Eq. 37).

    The non-rotating mass M - m sits at x, the eccentric mass at x + e sin ωt.
    """
    return MODELS["unbalance"].build()


def simple_pendulum(*, linearized: bool = True) -> FreeBody:
    """The simple pendulum, J = m l², moment -m g l sin θ; linearized about θ = 0.

    Examples
    --------
    >>> simple_pendulum(linearized=False).equation_of_motion()
    Eq(l**2*m*Derivative(theta(t), (t, 2)), -g*l*m*sin(theta(t)))
    >>> simple_pendulum().sdof().natural_frequency
    sqrt(g)/sqrt(l)
    """
    return MODELS["simple_pendulum"].build(linearized=linearized)


def compound_pendulum(*, linearized: bool = True) -> FreeBody:
    """A rigid body on a pivot, J_O = J_G + m d² (parallel axes); linearized about θ = 0.

    Examples
    --------
    >>> compound_pendulum().sdof().natural_frequency
    sqrt(d)*sqrt(g)*sqrt(m)/sqrt(J_G + d**2*m)
    """
    return MODELS["compound_pendulum"].build(linearized=linearized)


def pendulum_spring(*, linearized: bool = True) -> FreeBody:
    """The simple pendulum with a horizontal spring k at a from the pivot; about θ = 0.

    Examples
    --------
    >>> pendulum_spring().sdof().stiffness
    a**2*k + g*l*m
    """
    return MODELS["pendulum_spring"].build(linearized=linearized)


def inverted_pendulum(*, linearized: bool = True) -> FreeBody:
    """The pendulum upright, linearized about θ = π: a negative stiffness, unstable.

    Examples
    --------
    >>> inverted_pendulum().sdof().stability()
    <Stability.UNSTABLE: 'unstable'>
    """
    return MODELS["inverted_pendulum"].build(linearized=linearized)


def torsional() -> FreeBody:
    """A disc (J = m R²/2) on a shaft of torsional stiffness G J_p / l.

    Examples
    --------
    >>> torsional().forces[0].stiffness
    G*J_p/l
    >>> torsional().sdof().natural_frequency
    sqrt(2)*sqrt(G)*sqrt(J_p)/(R*sqrt(l)*sqrt(m))
    """
    return MODELS["torsional"].build()


def springs_series() -> FreeBody:
    """A mass on two springs in series, k = k_1 k_2 / (k_1 + k_2).

    Examples
    --------
    >>> springs_series().forces[0].stiffness
    k_1*k_2/(k_1 + k_2)
    >>> springs_series().sdof().natural_frequency
    sqrt(k_1)*sqrt(k_2)/(sqrt(m)*sqrt(k_1 + k_2))
    """
    return MODELS["springs_series"].build()


# --- several degrees of freedom ---------------------------------------------------------

def chain_2dof() -> System:
    """Two masses m between two walls on three springs k: ωᵢ = sqrt(k/m), sqrt(3k/m).

    Examples
    --------
    >>> chain_2dof().mdof().natural_frequencies()
    (10, 10*sqrt(3))
    """
    return MODELS["chain_2dof"].build()


def absorber() -> System:
    """The undamped vibration absorber tuned to its drive: the main mass stands still.

    Examples
    --------
    >>> absorber().mdof().steady_state().amplitudes
    (0, 1/10)
    """
    return MODELS["absorber"].build()


def quarter_car() -> System:
    """A quarter car: sprung mass on the suspension, unsprung mass on the tyre, road input."""
    return MODELS["quarter_car"].build()


def shear_building(storeys: int | None = None, *, mass=m, stiffness=k) -> System:
    """A shear building: ``storeys`` rigid floors of ``mass`` on columns of ``stiffness``.

    Without ``storeys``, the shipped file (three storeys, with its numbers);
    otherwise floor i on coordinate x_i, storey i the spring between floors i-1
    and i (the ground for the first), in the given symbols or numbers.

    Raises
    ------
    ModelError
        If ``storeys`` is not a whole number from 1 to 1000.

    Examples
    --------
    >>> shear_building(2).mdof().K
    Matrix([
    [2*k, -k],
    [ -k,  k]])
    """
    if storeys is None:
        return MODELS["shear_building"].build()
    if isinstance(storeys, bool) or not isinstance(storeys, int) or not 1 <= storeys <= 1000:
        raise ModelError(f"storeys must be a whole number from 1 to 1000, got {storeys!r}")
    floors = [coordinate(f"x_{i}") for i in range(1, storeys + 1)]
    below = [0, *floors[:-1]]
    return System([FreeBody(mass, x, [spring(stiffness, x - under)])
                   for x, under in zip(floors, below)])
