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
measured as the figure states); ``harmonic`` is Fig. 7 with numbers.

Examples
--------
>>> list(MODELS)
['undamped', 'damped', 'forced', 'harmonic', 'unbalance']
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
from .modelfile import ModelFile, examples, load_model
from .symbols import coordinate, g, omega

__all__ = ["StandardModel", "MODELS", "get_model", "undamped", "damped", "forced", "harmonic",
           "unbalance", "m", "c", "k", "g", "Delta", "F0", "M", "e", "omega", "x"]

#: The symbols the standard model files declare (all positive), for building on them.
m, c, k = sp.symbols("m c k", positive=True)
Delta = sp.Symbol("Delta", positive=True)
F0 = sp.Symbol("F_0", positive=True)
M, e = sp.symbols("M e", positive=True)
#: The coordinate of every standard model.
x = coordinate("x")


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

    def build(self) -> FreeBody:
        """Return the free body as the file derives it (its numbers substituted, if any)."""
        return self.model_file.free_body()

    def free_body(self, *, substitute: bool | None = None, keep=()) -> FreeBody:
        """Return :meth:`ModelFile.free_body <symvib.modelfile.ModelFile.free_body>`."""
        return self.model_file.free_body(substitute=substitute, keep=keep)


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
    symvib.errors.ModelError: no standard model named 'dampd' (did you mean 'damped'?); the standard models are undamped, damped, forced, harmonic, unbalance (see symvib models)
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
