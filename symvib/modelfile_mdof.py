r"""Model files of several coordinates: the bodies of a :class:`~symvib.System` in TOML.

A file with ``coordinates = ["x_1", "x_2"]`` under ``[model]`` describes one
body per coordinate: ``mass`` (or ``inertia``, with ``angular = true``) is a
list of the same length, the body on each coordinate. Each ``[[forces]]``
entry says which body it acts on (``on = "x_1"``); a spring or damper between
two bodies adds ``to = "x_2"`` -- its deformation is then ``x_1 - x_2``, it is
listed once, and the system applies its reaction to the other body. The
initial conditions are lists, one value per coordinate. The rest -- symbols,
element kinds, equivalent stiffnesses, ``[derive] substitute`` -- reads as in
a file of one coordinate (:mod:`symvib.modelfile`, whose reader this module
is handed, so that both read a file the same way).

Examples
--------
>>> from symvib.modelfile import read_model
>>> model = read_model('''
... [model]
... coordinates = ["x_1", "x_2"]
... mass = ["m", "m"]
... [symbols]
... m = "positive"
... k = "positive"
... [[forces]]
... kind = "spring"
... stiffness = "k"
... on = "x_1"
... [[forces]]
... kind = "spring"
... stiffness = "k"
... on = "x_1"
... to = "x_2"
... ''')
>>> model.body.mdof().K
Matrix([
[2*k, -k],
[ -k,  k]])
"""

from __future__ import annotations

import keyword
from dataclasses import replace
from functools import partial
from pathlib import Path

import sympy as sp

from .body import FreeBody
from .errors import SymvibError
from .parsing import NAME
from .symbols import coordinate as make_coordinate
from .system import System

__all__ = ["COUPLING_KINDS", "MODEL_KEYS", "read_system"]

#: The keys of ``[model]`` in a file of several coordinates.
MODEL_KEYS = ("coordinates", "mass", "inertia", "title", "figure", "angular")
#: The element kinds that may join two bodies (``to = "x_2"``).
COUPLING_KINDS = ("spring", "damper", "torsional_spring", "torsional_damper")
_TOP = ("model", "symbols", "forces", "initial", "derive")
_MAX_COORDINATES = 100


def _coordinates(reader, model: dict) -> tuple:
    raw = model["coordinates"]
    where = "[model] coordinates"
    if not isinstance(raw, list) or not 2 <= len(raw) <= _MAX_COORDINATES:
        reader.fail(where, f"expected a list of 2 to {_MAX_COORDINATES} coordinate names such as "
                           "[\"x_1\", \"x_2\"]; a model of one coordinate writes coordinate = \"x\"")
    names = [reader.text(name, where, limit=40) for name in raw]
    for name in names:
        if not NAME.match(name) or name in ("t", "s", "pi") or keyword.iskeyword(name):
            reader.fail(where, f"expected names like x_1 or theta_1, got {name!r}")
    if len(set(names)) != len(names):
        reader.fail(where, f"the coordinates must be distinct, got {names}")
    angular = model.get("angular", False)
    if not isinstance(angular, bool):
        reader.fail("[model] angular", "expected true or false")
    return tuple(make_coordinate(name, angular=angular) for name in names), angular


def _masses(reader, model: dict, coordinates: tuple, angular: bool) -> list:
    given = [key for key in ("mass", "inertia") if key in model]
    if len(given) != 1:
        reader.fail("[model]", "give one list of masses, mass = [\"m_1\", \"m_2\"] (or inertia = "
                               "[...] for angles), one per coordinate")
    key = given[0]
    if key == "inertia" and not angular:
        reader.fail("[model] inertia", "a mass moment of inertia needs angular coordinates; "
                                       "write angular = true, or mass for translations")
    raw = model[key]
    if not isinstance(raw, list) or len(raw) != len(coordinates):
        reader.fail(f"[model] {key}", f"expected a list of {len(coordinates)} entries, the body "
                                      f"on each of the coordinates "
                                      f"{', '.join(str(x.func) for x in coordinates)}")
    return [reader.expression(m, f"[model] {key} #{i}") for i, m in enumerate(raw, 1)]


def _named(reader, raw, where: str, coordinates: tuple):
    names = {str(x.func): x for x in coordinates}
    if not isinstance(raw, str) or raw not in names:
        reader.fail(where, f"expected one of the coordinates {', '.join(names)}, got {raw!r}")
    return names[raw]


def _element(reader, index: int, raw: dict, coordinates: tuple):
    where = f"[[forces]] #{index}"
    if "on" not in raw:
        reader.fail(where, "missing the required key 'on', the coordinate of the body the "
                           f"element acts on (one of {', '.join(str(x.func) for x in coordinates)})")
    on = _named(reader, raw["on"], f"{where} on", coordinates)
    to = _named(reader, raw["to"], f"{where} to", coordinates) if "to" in raw else None
    if to is not None and raw.get("kind") not in COUPLING_KINDS:
        reader.fail(f"{where} to", f"only a {', '.join(COUPLING_KINDS)} joins two bodies; "
                                   f"got kind {raw.get('kind')!r}")
    if to == on:
        reader.fail(f"{where} to", f"the element joins {on.func} to itself; give another body")
    reader.x = on              # a force's expression may hold its own body's coordinate
    parts = reader.element(index, {k: v for k, v in raw.items() if k not in ("on", "to")})
    return (on, to, *parts)


def _initial(reader, data: dict, n: int) -> tuple:
    reader.keys(data, "[initial]", (), ("x0", "v0"))
    found = []
    for key in ("x0", "v0"):
        if key not in data:
            found.append(None)
            continue
        raw = data[key]
        if not isinstance(raw, list) or len(raw) != n:
            reader.fail(f"[initial] {key}", f"expected a list of {n} values, one per coordinate")
        found.append(sp.ImmutableMatrix([reader.expression(v, f"[initial] {key} #{i}")
                                         for i, v in enumerate(raw, 1)]))
    return tuple(found)


def _assemble(reader, coordinates, masses, elements, values) -> System:
    bodies = {x: [] for x in coordinates}
    pairs = {x: [] for x in coordinates}
    for on, to, where, spec, label, parts in elements:
        parts = {key: value.xreplace(values) for key, value in parts.items()}
        try:
            built, more = spec.build(on if to is None else on - to, parts)
        except SymvibError as exc:
            reader.fail(where, str(exc))
        bodies[on] += [replace(f, label=label) for f in built] if label is not None else built
        pairs[on] += more
    try:
        return System([FreeBody(m.xreplace(values), x, bodies[x], pairs[x])
                       for m, x in zip(masses, coordinates)])
    except SymvibError as exc:
        reader.fail("[model]", str(exc) + (" (with the numeric values substituted)"
                                           if values else ""))


def read_system(reader, data: dict) -> dict:
    """Read a file of several coordinates into the fields of a :class:`~symvib.modelfile.ModelFile`.

    ``reader`` is the :mod:`symvib.modelfile` reader of this file (its
    symbols, expressions, element kinds and errors); ``body`` and
    ``numeric_body`` of the result are :class:`~symvib.System` objects, and
    ``x0``, ``v0`` columns of one value per coordinate.

    Raises
    ------
    ModelFileError
        For an unknown key, a list of masses not one per coordinate, an
        element without ``on`` or with a ``to`` it cannot take, initial
        conditions not one per coordinate, or ``[derive] linearize_about``.
    """
    for key in data:
        if key not in _TOP:
            reader.fail(f"[{key}]", f"unknown table or key {key!r}; a model file of several "
                                    f"coordinates holds {', '.join(f'[{k}]' for k in _TOP)}")
    model = data["model"]
    reader.keys(model, "[model]", ("coordinates",), MODEL_KEYS,
                what="[model] of several coordinates")
    coordinates, angular = _coordinates(reader, model)
    reader.x = coordinates[0]
    title = reader.text(model.get("title", f"Model {Path(reader.source).name}"), "[model] title")
    figure = reader.text(model["figure"], "[model] figure", limit=40) if "figure" in model else None
    parameters = reader.symbols(data.get("symbols", {}))
    clash = sorted({p.symbol.name for p in parameters} & {str(x.func) for x in coordinates})
    if clash:
        reader.fail(f"[symbols] {clash[0]}", f"the name {clash[0]!r} is reserved (it is a "
                                             "coordinate); choose another")
    values = {p.symbol: p.value for p in parameters if p.value is not None}
    masses = _masses(reader, model, coordinates, angular)
    elements = [_element(reader, i, raw, coordinates)
                for i, raw in enumerate(reader.items(data, "forces"), 1)]
    reader.x = coordinates[0]
    x0, v0 = _initial(reader, data.get("initial", {}), len(coordinates))
    substitute, about = reader.derive_options(data.get("derive", {}))
    if about is not None:
        reader.fail("[derive] linearize_about", "a model of several coordinates is linear as "
                                                "written; linearize_about is for one coordinate")
    assemble = partial(_assemble, reader, coordinates, masses, elements)
    body = assemble({})
    return dict(title=title, figure=figure, source=reader.source, body=body,
                numeric_body=assemble(values) if values else body, parameters=parameters,
                x0=x0, v0=v0, substitute=substitute, linearize_about=None, _assemble=assemble)
