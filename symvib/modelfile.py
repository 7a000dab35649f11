r"""Model files: a free body, its parameters and what to derive, written in TOML.

A model file names the coordinate and the masses, declares every parameter
symbol (with its assumption, and optionally a numeric value and a unit), lists
the forces by element kind -- or as expressions -- and may give the initial
conditions and options for the derivation. :func:`load_model` reads one into a
:class:`ModelFile`, whose ``body`` is the :class:`~symvib.FreeBody`.

Nothing in a file is executed: TOML is read by the standard library's
``tomllib``, and every expression goes through :func:`symvib.parse` (never
``eval``) with the declared symbols. Symbol names must be plain identifiers
(letters and digits with ``_subscripts``, like ``omega_n`` or ``F_0``), because
they reach ``lambdify`` and LaTeX. A name that is not declared under
``[symbols]`` is refused rather than made up, so that a typo (``kk`` for ``k``)
is an error and not a silently different model.

Examples
--------
>>> model = read_model('''
... [model]
... mass = "m"
...
... [symbols]
... m = "positive"
... k = { assume = "positive", value = 100, unit = "N/m" }
...
... [[forces]]
... kind = "spring"
... stiffness = "k"
... ''')
>>> model.body.equation_of_motion()
Eq(m*Derivative(x(t), (t, 2)), -k*x(t))
>>> model.numeric_body.equation_of_motion()
Eq(m*Derivative(x(t), (t, 2)), -100*x(t))
>>> read_model('[model]\nmass = "m"\n[symbols]\nm = "positive"\n'
...            '[[forces]]\nkind = "sprung"', source="bad.toml")
Traceback (most recent call last):
...
symvib.errors.ModelFileError: bad.toml: [[forces]] #1: unknown kind 'sprung' (did you mean 'spring'?); the kinds are spring, damper, weight, harmonic_force, unbalance, base_motion, force, torsional_spring, torsional_damper, pendulum_gravity, moment, pulse, impulse, friction, support_motion, hysteretic_damping

A body on an angle reads as the figure does: ``angular = true`` (the coordinate
is ``theta`` unless named), the mass moment of inertia as ``inertia``, the
moments of torsional elements and of gravity on a pendulum, and the
linearization about an equilibrium asked for under ``[derive]``:

>>> model = read_model('''
... [model]
... coordinate = "theta"
... angular = true
... inertia = "m*l**2"
...
... [symbols]
... m = "positive"
... l = "positive"
... g = "positive"
...
... [[forces]]
... kind = "pendulum_gravity"
... mass = "m"
... length = "l"
...
... [derive]
... linearize_about = 0
... ''')
>>> model.body.equation_of_motion()
Eq(l**2*m*Derivative(theta(t), (t, 2)), -g*l*m*sin(theta(t)))
>>> model.free_body().sdof().natural_frequency
sqrt(g)/sqrt(l)

An equivalent stiffness is written as a table, built by :mod:`symvib.stiffness`:
``stiffness = { series = ["k_1", "k_2"] }``, ``{ parallel = [...] }`` (whose
entries may be tables again), or one of the beams, rods, shafts and coils,
``{ cantilever = { E = "E", I = "I", l = "l" } }`` (see :data:`STIFFNESSES`);
the derivation then shows the step "Equivalent stiffness".

Loads and damping beyond the viscous dashpot: ``kind = "pulse"`` (``shape`` one
of :data:`PULSES`, ``amplitude`` F0, ``duration`` t1, optional ``delay``),
``kind = "impulse"`` (``magnitude``, optional ``time``), ``kind =
"support_motion"`` (the support's ``acceleration`` a(t) acting on the relative
coordinate as −m a(t), with the ``mass`` m), ``kind = "friction"`` (dry
friction: ``friction_force``, or ``coefficient`` with ``normal_force``; derived
by its half cycles, :class:`~symvib.CoulombDamped`) and ``kind =
"hysteretic_damping"`` (``loss_factor`` β: the model's complex stiffness
k(1 + iβ), derived by its steady state):

>>> model = read_model('''
... [model]
... mass = "m"
... [symbols]
... m = "positive"
... k = "positive"
... mu = "positive"
... g = "positive"
... [[forces]]
... kind = "spring"
... stiffness = "k"
... [[forces]]
... kind = "friction"
... coefficient = "mu"
... normal_force = "m*g"
... ''')
>>> model.body.coulomb_damped().decay_per_cycle
4*g*m*mu/k
"""

from __future__ import annotations

import difflib
import keyword
import math
import os
import re
import sys
from collections.abc import Mapping
from dataclasses import replace
from functools import partial
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10 reads TOML with the tomli backport
    import tomli as tomllib

import sympy as sp

from ._budget import UNTRUSTED_SECONDS, limited, untrusted
from ._memo import Memo
from ._sympify import sympify_strict
from .body import FreeBody
from .errors import (ModelError, ModelFileError, ParseError, SymvibError, SymvibTypeError,
                     UnitError)
from .equivalent import equivalent_stiffness
# the element kinds live in symvib.modelfile_kinds; the names stay importable from here
from .modelfile_kinds import (  # noqa: F401
    KINDS, PULSES, STIFFNESSES, _STIFFNESS_KEY, _hysteretic_damping,
)
from .modelfile_mdof import read_system
# the objects a file is read into live in symvib.modelfile_model
from .modelfile_model import ModelFile, Parameter
from .parsing import _FUNCTIONS, _SPECIAL, NAME, Limits, parse, require_terms
from .symbols import coordinate as make_coordinate
from .symbols import t
from .unit_names import check_unit, system_of
from .units import coherent_unit, conversion_factor, split_quantity

__all__ = ["ModelFile", "Parameter", "load_model", "read_model", "examples", "example_path",
           "ASSUMPTIONS", "KINDS", "STIFFNESSES"]

#: The assumptions a parameter symbol may take, and what each means to SymPy.
ASSUMPTIONS: dict[str, dict[str, bool]] = {
    "positive": {"positive": True},
    "nonnegative": {"nonnegative": True},
    "real": {"real": True},
}

_EXAMPLES = Path(__file__).with_name("examples")
#: What parse read of a text with the file's symbols and coordinate (a file read again, or
#: files that share their expressions, parse each once; parse is a fifth of a read).
_PARSED = Memo(2048)
_MAX_BYTES = 256 * 1024        # a model file is a page of text, not a data set
_MAX_ITEMS = 100               # symbols, forces, attached masses, masses
_MAX_TEXT = 200                # characters of a title, label, unit or description
_MAX_DEPTH = 4                 # nesting of equivalent-stiffness tables
_RESERVED = {"t": "t is time", "s": "s is the variable of the characteristic equation",
             "pi": "pi is the number π"}


# --------------------------------------------------------------------------- reading

def load_model(path) -> ModelFile:
    """Read the model file at ``path``.

    Parameters
    ----------
    path : str or path-like
        A TOML file (at most 256 KiB, UTF-8).

    Returns
    -------
    ModelFile

    Raises
    ------
    ModelFileError
        If the file cannot be read, is not TOML (the line and column are named),
        or holds an unknown key or kind, a missing key, an undeclared symbol, or
        an unsafe or unparsable expression.

    Examples
    --------
    >>> load_model(example_path("damped")).heading()
    'Viscously damped spring-mass system (Fig. 3)'
    >>> load_model("no/such/model.toml")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelFileError: cannot read the model file 'no/such/model.toml': No such file or directory
    """
    if not isinstance(path, (str, bytes, os.PathLike)):   # an int is a file descriptor
        raise SymvibTypeError(f"path must be a str or a path-like object, got "
                              f"{type(path).__name__} {path!r:.60}")
    name = str(path)
    try:
        with open(path, "rb") as handle:
            data = handle.read(_MAX_BYTES + 1)
    except ValueError as exc:                       # a NUL in the path
        raise ModelFileError(f"cannot read the model file {name!r:.80}: {exc}") from None
    except OSError as exc:
        raise ModelFileError(f"cannot read the model file {name!r}: "
                             f"{exc.strerror or exc}") from None
    if len(data) > _MAX_BYTES:
        raise ModelFileError(f"{name}: the file is larger than {_MAX_BYTES // 1024} KiB; "
                             "a model file is a page of TOML")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelFileError(f"{name}: the file is not UTF-8 text (byte {exc.start})") from None
    return read_model(text, source=name)


def read_model(text: str, *, source: str = "<model>") -> ModelFile:
    """Read a model from the TOML ``text``; ``source`` names it in error messages.

    See :func:`load_model` and the README's "Model files" for the format.

    Raises
    ------
    ModelFileError
        As :func:`load_model`.

    Examples
    --------
    >>> read_model('[model]\\nmass = "m"\\nk = 1', source="m.toml")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelFileError: m.toml: [model]: unknown key 'k'; the keys of [model] are mass, coordinate, title, figure, angular, inertia
    >>> read_model('[model]\\nmass = m\\n', source="m.toml")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelFileError: m.toml, line 2, column 8: invalid TOML: Invalid value
    """
    if not isinstance(text, str):
        raise ModelFileError(f"{source}: a model file's text must be a string, "
                             f"got {type(text).__name__}")
    with untrusted():          # linearizing a body may solve for its equilibria: bounded too
        try:
            return _read(text, source)
        except ModelError as exc:
            if not str(exc).startswith(_READING):
                raise
            raise ModelFileError(f"{source}: {exc}") from None


_READING = "reading the model file"


@limited(UNTRUSTED_SECONDS, _READING)
def _read(text: str, source: str) -> ModelFile:
    """The file read, under the CPU-time bound of input from outside the program."""
    return _Reader(source).read(_toml(text, source))


_TOML_PLACE = re.compile(r"(?s)(?P<message>.*) \(at (?:line (?P<line>\d+), column "
                         r"(?P<column>\d+)|(?P<end>end of document))\)")


def _toml(text: str, source: str) -> dict:
    """``tomllib.loads(text)``, with a syntax error as a ModelFileError naming line and column."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        found = _TOML_PLACE.fullmatch(str(exc))
        if found is None:
            raise ModelFileError(f"{source}: invalid TOML: {exc}") from None
        if found["end"]:
            place = f"line {text.count(chr(10)) + 1} (the end of the file)"
        else:
            place = f"line {found['line']}, column {found['column']}"
        raise ModelFileError(f"{source}, {place}: invalid TOML: {found['message']}") from None
    except (ValueError, RecursionError, MemoryError) as exc:     # huge integers, deep nesting
        raise ModelFileError(f"{source}: invalid TOML: {exc}") from None


_TOP = ("model", "symbols", "forces", "attached", "initial", "derive")
_MODEL_KEYS = ((), ("mass", "coordinate", "title", "figure", "angular", "inertia"))
_SYMBOL_KEYS = ("assume", "value", "unit", "description")
_ATTACHED_KEYS = (("mass", "position"), ())
_INITIAL_KEYS = ((), ("x0", "v0"))
_DERIVE_KEYS = ((), ("substitute", "linearize_about"))
_TOML_TYPES = {bool: "a boolean", int: "an integer", float: "a number", str: "a string",
               list: "an array", dict: "a table"}


def _kind_of(value) -> str:
    """How TOML spells ``value``'s type, with the value: "a boolean true", "an array"."""
    if isinstance(value, bool):
        return f"a boolean {str(value).lower()}"
    for kind, name in _TOML_TYPES.items():
        if isinstance(value, kind):
            return f"{name} {value!r}" if kind in (int, float, str) else name
    return f"a date or time {value!s}"


class _Reader:
    """Turn the TOML data of one file into a ModelFile, naming the place of each error."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.table: dict[str, sp.Symbol] = {}
        self.x: sp.Expr = make_coordinate("x")
        self.inertia = "mass"

    def fail(self, where: str, problem: str):
        raise ModelFileError(f"{self.source}: {where}: {problem}")

    # structure
    def keys(self, data, where: str, required, optional, what: str | None = None) -> None:
        if not isinstance(data, dict):
            self.fail(where, f"expected a table, got {_kind_of(data)}")
        allowed = (*required, *optional)
        for key in data:
            if key not in allowed:
                close = difflib.get_close_matches(key, allowed, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                self.fail(where, f"unknown key {key!r}{hint}; the keys of {what or where} are "
                                 f"{', '.join(allowed) or 'none'}")
        for key in required:
            if key not in data:
                self.fail(where, f"missing the required key {key!r}")

    def text(self, value, where: str, *, limit: int = _MAX_TEXT) -> str:
        if not isinstance(value, str):
            self.fail(where, f"expected a string, got {_kind_of(value)}")
        if not value.isprintable() or len(value) > limit:
            self.fail(where, f"expected one line of at most {limit} printable characters, "
                             f"got {value[:40]!r}")
        return value

    def items(self, data, key: str, limit: int = _MAX_ITEMS) -> list:
        value = data.get(key, [])
        if isinstance(value, dict):
            self.fail(f"[{key}]", f"write each entry as [[{key}]] (an array of tables), "
                                  f"not as one table [{key}]")
        if not isinstance(value, list):
            self.fail(key, f"expected an array of tables [[{key}]], got {_kind_of(value)}")
        if len(value) > limit:
            self.fail(f"[[{key}]]", f"{len(value)} entries; at most {limit} are accepted")
        for index, entry in enumerate(value, 1):
            if not isinstance(entry, dict):
                self.fail(f"[[{key}]] #{index}", f"expected a table, got {_kind_of(entry)}")
        return value

    # expressions
    def expression(self, raw, where: str, *, moving: bool = False) -> sp.Expr:
        """Parse ``raw`` (a string or a number) with the declared symbols and check its names."""
        if isinstance(raw, bool) or not isinstance(raw, (str, int, float)):
            self.fail(where, f"expected an expression (a string such as \"k\" or a number), "
                             f"got {_kind_of(raw)}")
        value = self.parsed(raw, where, self.table)
        if not isinstance(value, sp.Expr):
            self.fail(where, f"expected an expression, got the relation {value}")
        try:
            require_terms(value, "the expression")
        except SymvibError as exc:
            self.fail(where, str(exc))
        undeclared = sorted(s.name for s in value.free_symbols
                            if s != t and s not in self.table.values())
        if undeclared:
            declared = ", ".join(self.table) or "none"
            names = ", ".join(repr(n) for n in undeclared)
            self.fail(where, f"{'the symbol' if len(undeclared) == 1 else 'the symbols'} "
                             f"{names} {'is' if len(undeclared) == 1 else 'are'} not declared; "
                             f"declare {'it' if len(undeclared) == 1 else 'them'} under "
                             f"[symbols], e.g. {undeclared[0]} = \"positive\" "
                             f"(declared: {declared})"
                             + (f"; the coordinate ([model] coordinate) is {self.x.func.__name__}"
                                if self.x.func.__name__ != "x" else ""))
        applied = value.atoms(sp.core.function.AppliedUndef)
        others = sorted({str(f) for f in applied} - {str(self.x)})
        if others:
            self.fail(where, f"{others[0]} is not the model's coordinate {self.x}; a model file "
                             "has one coordinate ([model] coordinate)")
        if not moving and (value.has(self.x) or value.has(t)):
            self.fail(where, f"expected a constant, got {value}, which depends on "
                             f"{self.x if value.has(self.x) else 't'}")
        return value

    def parsed(self, raw, where: str, table: Mapping) -> sp.Basic:
        """``raw`` read by :func:`symvib.parse` with ``table``, or a TOML number made exact."""
        if isinstance(raw, int) and len(str(abs(raw))) > 50:
            self.fail(where, "an integer of more than 50 digits is not accepted")
        bound = Limits().magnitude          # the bounds of parse, for TOML's own floats
        if isinstance(raw, float) and raw and math.isfinite(raw) and not \
                10.0**-bound <= abs(raw) <= 10.0**bound:
            self.fail(where, f"the number {raw!r} is beyond the bounds: sizes from 1e-{bound} "
                             f"to 1e{bound} (and 0) are accepted")
        try:
            if isinstance(raw, str):
                return _PARSED.get_or((raw, tuple(table.items()), self.x), lambda: parse(
                    raw, symbols=table, coordinate=self.x, imaginary_unit=None))
            return sympify_strict(raw, what="the value")
        except ParseError as exc:
            self.fail(where, f"cannot use {raw!r}: {exc}")
        except SymvibError as exc:
            self.fail(where, str(exc))

    def unit(self, raw, where: str) -> str:
        """A unit, read by :func:`symvib.units.parse_unit`: ``"N/m"``, ``"lbf/in"``, ``"kg m^2"``
        (the common SI ones without loading pint, :func:`symvib.unit_names.check_unit`)."""
        text = self.text(raw, where, limit=40)
        try:
            check_unit(text)
        except UnitError as exc:
            self.fail(where, str(exc))
        return text

    def quantity(self, raw, where: str, unit: str | None) -> tuple:
        """A value, with its unit if written in it (``"2 kg"``): ``(value, unit)``.

        A value with a unit is converted to the declared ``unit``, if one is declared.
        """
        written = split_quantity(raw)[1] if isinstance(raw, str) else None
        if written is None:
            return self.number(raw, where), unit
        number = raw.strip()[: len(raw.strip()) - len(written)].strip()
        value = self.number(number, where)
        if unit is None:
            return value, written
        try:
            return value * conversion_factor(written, unit), unit
        except UnitError as exc:
            self.fail(where, f"{raw!r} is not in the declared unit {unit}: {exc}")

    def number(self, raw, where: str) -> sp.Expr:
        """A numeric value: a TOML number, or a string such as "1/2" or "2*pi"."""
        if isinstance(raw, bool) or not isinstance(raw, (str, int, float)):
            self.fail(where, f"expected a number (such as 2.5 or \"1/2\"), got {_kind_of(raw)}")
        value = self.parsed(raw, where, {})
        if not isinstance(value, sp.Expr) or not value.is_number:
            self.fail(where, f"expected a number such as 2.5, \"1/2\" or \"2*pi\", got {raw!r}")
        if not (value.is_extended_real and value.is_finite):
            self.fail(where, f"expected a finite real number, got {value}")
        return value

    # tables
    def read(self, data: dict) -> ModelFile:
        if isinstance(data.get("model"), dict) and "coordinates" in data["model"]:
            return ModelFile(**read_system(self, data))      # symvib.modelfile_mdof
        for key in data:
            if key not in _TOP:
                close = difflib.get_close_matches(key, _TOP, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                self.fail(f"[{key}]" if isinstance(data[key], dict) else key,
                          f"unknown table or key {key!r}{hint}; a model file holds "
                          f"{', '.join(f'[{k}]' for k in _TOP)}")
        if "model" not in data:
            self.fail("[model]", "missing the table [model] (with at least mass = \"m\")")
        model = data["model"]
        self.keys(model, "[model]", *_MODEL_KEYS)
        angular = model.get("angular", False)
        if not isinstance(angular, bool):
            self.fail("[model] angular", f"expected true or false, got {_kind_of(angular)}")
        name = "theta" if angular else "x"
        if "coordinate" in model:
            name = self.text(model["coordinate"], "[model] coordinate", limit=40)
            if not NAME.match(name) or name in _RESERVED or keyword.iskeyword(name):
                self.fail("[model] coordinate", f"expected a name like x or theta, got {name!r}")
        self.x = make_coordinate(name, angular=angular)
        inertia = self.inertia_key(model, angular)
        self.inertia = inertia
        title = self.text(model.get("title", f"Model {Path(self.source).name}"), "[model] title")
        figure = self.text(model["figure"], "[model] figure", limit=40) \
            if "figure" in model else None
        parameters = self.symbols(data.get("symbols", {}))
        try:
            parameters = _in_system(parameters)
        except UnitError as exc:
            self.fail("[symbols]", str(exc))
        values = {p.symbol: p.value if p.system_value is None else p.system_value
                  for p in parameters if p.value is not None}

        raw_mass = model[inertia]
        masses = raw_mass if isinstance(raw_mass, list) else [raw_mass]
        if not masses or len(masses) > _MAX_ITEMS:
            self.fail(f"[model] {inertia}", f"expected one {inertia} or a list of 1 to 100 "
                      + ("masses" if inertia == "mass" else "inertias"))
        if len(masses) > 1:      # never summed silently: one rigid body, or several coordinates
            self.fail(f"[model] {inertia}", f"a list of {len(masses)} on the one coordinate "
                      f"{self.x}; for one rigid body write their sum ({inertia} = "
                      f"\"{' + '.join(map(str, masses))}\"), for a body on each coordinate "
                      f"write coordinates = [\"x_1\", \"x_2\", ...] (symvib.modelfile_mdof)")
        mass = [self.expression(m, f"[model] {inertia}") for m in masses]
        elements = [self.element(i, raw) for i, raw in enumerate(self.items(data, "forces"), 1)]
        hysteretic = [parts["loss_factor"] for _, spec, _, parts in elements
                      if spec.build is _hysteretic_damping]
        if len(hysteretic) > 1:
            self.fail("[[forces]]", "give hysteretic_damping once: the loss factor is the "
                                    "model's")
        attached = [self.attached(i, raw) for i, raw in enumerate(self.items(data, "attached"), 1)]
        x0, v0 = self.initial(data.get("initial", {}))
        substitute, about = self.derive_options(data.get("derive", {}))

        assemble = partial(self.assemble, mass, elements, attached)
        body = assemble({})
        numeric = assemble(values) if values else body
        if about is not None:
            for each, given in ((body, {}), (numeric, values)):
                try:
                    each.linearized(about=about.xreplace(given))
                except SymvibError as exc:
                    self.fail("[derive] linearize_about", _with_values(exc, given)
                              + self.unbalanced(elements, about.xreplace(given), given))
        return ModelFile(title, figure, self.source, body, numeric, parameters, x0, v0,
                         substitute, about, hysteretic[0] if hysteretic else None, assemble)

    def unbalanced(self, elements, about: sp.Expr, values: Mapping) -> str:
        """The elements whose loads do not vanish at rest at ``about``, with their keys."""
        x, named = self.x, []
        for where, spec, _, parts in elements:
            try:
                built, _ = spec.build(x, {k: v if isinstance(v, str) else v.xreplace(values)
                                          for k, v in parts.items()})
            except SymvibError:
                continue
            rest = sp.Add(*(f.expr for f in built)).subs(x.diff(t), 0).subs(x, about)
            if sp.simplify(sp.expand(rest).as_independent(t, as_Add=True)[0]) != 0:
                named.append(f"{where} from its {', '.join(parts)}")
        return f"; the loads at rest there come from {'; '.join(named)}" if named else ""

    def inertia_key(self, model: dict, angular: bool) -> str:
        """``"mass"`` or ``"inertia"``: the one of them [model] gives."""
        given = [key for key in ("mass", "inertia") if key in model]
        if not given:
            self.fail("[model]", "missing the required key 'mass'"
                      + (" (or 'inertia', the mass moment of inertia about the axis)"
                         if angular else ""))
        if len(given) == 2:
            self.fail("[model] inertia", "give either mass or inertia, not both")
        if given == ["inertia"] and not angular:
            self.fail("[model] inertia", "a mass moment of inertia needs an angular coordinate; "
                                         "write angular = true, or mass for a translation")
        return given[0]

    def symbols(self, data) -> tuple[Parameter, ...]:
        if not isinstance(data, dict):
            self.fail("[symbols]", f"expected a table of name = assumption, got {_kind_of(data)}")
        if len(data) > _MAX_ITEMS:
            self.fail("[symbols]", f"{len(data)} symbols; at most {_MAX_ITEMS} are accepted")
        declared = []
        for name, spec in data.items():
            where = f"[symbols] {name}"
            self.check_name(name, where)
            if isinstance(spec, str):
                spec, said = {"assume": spec}, where
            elif isinstance(spec, dict):
                said = f"{where} assume"
            else:
                self.fail(where, "expected an assumption such as \"positive\" or a table such "
                                 "as { assume = \"positive\", value = 2 }, got "
                                 f"{_kind_of(spec)}")
            self.keys(spec, where, (), _SYMBOL_KEYS, what="a symbol")
            assumption = spec.get("assume", "positive")
            if not isinstance(assumption, str):
                self.fail(said, f"expected one of {', '.join(ASSUMPTIONS)} (a string), got "
                                f"{_kind_of(assumption)}")
            if assumption not in ASSUMPTIONS:
                close = difflib.get_close_matches(assumption, ASSUMPTIONS, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                self.fail(said, f"unknown assumption {assumption!r}{hint}; choose one of "
                                f"{', '.join(ASSUMPTIONS)}")
            symbol = sp.Symbol(name, **ASSUMPTIONS[assumption])
            unit = self.unit(spec["unit"], f"{where} unit") if "unit" in spec else None
            value, unit = self.quantity(spec["value"], f"{where} value", unit) \
                if "value" in spec else (None, unit)
            if value is not None:
                holds = {"positive": value.is_positive, "nonnegative": value.is_nonnegative,
                         "real": value.is_real}[assumption]
                if not holds:
                    self.fail(where, f"the value {value} contradicts the assumption {assumption}")
            note = self.text(spec["description"], f"{where} description") \
                if "description" in spec else None
            declared.append(Parameter(symbol, assumption, value, unit, note))
            self.table[name] = symbol
        return tuple(declared)

    def check_name(self, name: str, where: str) -> None:
        coordinate = self.x.func.__name__
        if not NAME.match(name) or len(name) > 40:
            self.fail(where, f"{name!r} is not a symbol name: use letters and digits with "
                             "optional _subscripts, like omega_n or F_0 (at most 40 characters)")
        reason = _RESERVED.get(name)
        if reason is None and (name in _FUNCTIONS or name in _SPECIAL):
            reason = f"{name} is a function"
        if reason is None and keyword.iskeyword(name) and name != "lambda":
            reason = f"{name} is a Python keyword"
        if reason is None and name in (coordinate, coordinate + "dot", coordinate + "ddot"):
            reason = f"{name} is the coordinate{' or its derivative' * (name != coordinate)}"
        if reason:
            self.fail(where, f"the name {name!r} is reserved ({reason}); choose another")

    def element(self, index: int, raw: dict):
        where = f"[[forces]] #{index}"
        if "kind" not in raw:
            self.fail(where, f"missing the required key 'kind' (one of {', '.join(KINDS)})")
        kind = raw["kind"]
        if not isinstance(kind, str):
            self.fail(f"{where} kind", f"expected one of {', '.join(KINDS)} (a string), got "
                                       f"{_kind_of(kind)}")
        if kind not in KINDS:
            close = difflib.get_close_matches(kind, KINDS, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            self.fail(where, f"unknown kind {kind!r}{hint}; the kinds are {', '.join(KINDS)}")
        spec = KINDS[kind]
        where = f"{where} ({kind})"
        optional = (*spec.optional, "label") if spec.labelled else spec.optional
        self.keys(raw, where, ("kind", *spec.required), optional, what=f"a {kind}")
        label = self.text(raw["label"], f"{where} label") if "label" in raw else None
        values = {}
        for key in (*spec.required, *spec.optional):
            if key in raw and key in spec.words:
                values[key] = self.text(raw[key], f"{where} {key}", limit=40)
            elif key in raw and isinstance(raw[key], dict) and _STIFFNESS_KEY.get(kind) == key:
                values[key] = self.stiffness(raw[key], f"{where} {key}")
            elif key in raw:
                values[key] = self.expression(raw[key], f"{where} {key}",
                                              moving=key in spec.moving)
            elif key in spec.defaults:
                values[key] = self.expression(spec.defaults[key],
                                              f"{where} {key} (by default {spec.defaults[key]})")
        return where, spec, label, values

    def stiffness(self, raw, where: str, depth: int = 1):
        """An equivalent stiffness: a constant expression, or a table naming one of
        :data:`STIFFNESSES` and its parts, built by :mod:`symvib.stiffness` and kept as
        an :class:`~symvib.forces.EquivalentStiffness` for the derivation's step."""
        if not isinstance(raw, dict):
            return self.expression(raw, where)
        if depth > _MAX_DEPTH:
            self.fail(where, f"stiffness tables nested deeper than {_MAX_DEPTH} levels")
        if len(raw) != 1:
            self.fail(where, "expected a table of one equivalent stiffness such as "
                             "{ series = [\"k_1\", \"k_2\"] }, got "
                             + (f"the keys {', '.join(raw)}" if raw else "an empty table")
                             + f"; the stiffnesses are {', '.join(STIFFNESSES)}")
        (name, parts), = raw.items()
        if name not in STIFFNESSES:
            close = difflib.get_close_matches(name, STIFFNESSES, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            self.fail(where, f"unknown equivalent stiffness {name!r}{hint}; the stiffnesses are "
                             f"{', '.join(STIFFNESSES)}")
        build, required, optional = STIFFNESSES[name]
        where = f"{where} {name}"
        if not required:
            if not isinstance(parts, list) or len(parts) < 2 or len(parts) > _MAX_ITEMS:
                self.fail(where, f"expected an array of 2 to {_MAX_ITEMS} stiffnesses such as "
                                 f"[\"k_1\", \"k_2\"], got {_kind_of(parts)}")
            args = [self.stiffness(part, f"{where} #{i}", depth + 1)
                    for i, part in enumerate(parts, 1)]
            values = {}
        else:
            self.keys(parts, where, required, optional, what=f"a {name}")
            values = {key: self.expression(parts[key], f"{where} {key}")
                      for key in (*required, *optional) if key in parts}
            args = []
        try:
            return equivalent_stiffness(name, *args, **values)
        except SymvibError as exc:
            self.fail(where, str(exc))

    def attached(self, index: int, raw: dict):
        where = f"[[attached]] #{index}"
        self.keys(raw, where, *_ATTACHED_KEYS, what="an attached mass")
        return where, (self.expression(raw["mass"], f"{where} mass"),
                       self.expression(raw["position"], f"{where} position", moving=True))

    def initial(self, data):
        self.keys(data, "[initial]", *_INITIAL_KEYS)
        return tuple(self.expression(data[key], f"[initial] {key}") if key in data else None
                     for key in ("x0", "v0"))

    def derive_options(self, data) -> tuple:
        self.keys(data, "[derive]", *_DERIVE_KEYS)
        substitute = data.get("substitute", True)
        if not isinstance(substitute, bool):
            self.fail("[derive] substitute", f"expected true or false, got {_kind_of(substitute)}")
        about = self.expression(data["linearize_about"], "[derive] linearize_about") \
            if "linearize_about" in data else None
        return substitute, about

    # building
    def assemble(self, mass, elements, attached, values) -> FreeBody:
        """The FreeBody of the parsed parts, with ``values`` substituted."""
        x = self.x
        forces, pairs = [], []
        for where, spec, label, parts in elements:
            parts = {key: value if isinstance(value, str) else value.xreplace(values)
                     for key, value in parts.items()}
            try:
                built, more = spec.build(x, parts)
                if label is not None:
                    built = [replace(force, label=label) for force in built]
            except SymvibError as exc:
                self.fail(where, _with_values(exc, values))
            forces += built
            pairs += more
        for where, (m, position) in attached:
            pairs.append((m.xreplace(values), position.xreplace(values)))
        try:
            return FreeBody([m.xreplace(values) for m in mass] if len(mass) > 1
                            else mass[0].xreplace(values), x, forces, pairs)
        except SymvibError as exc:
            self.fail("[model]" if self.inertia == "mass" else "[model] inertia",
                      _with_values(exc, values))


def _in_system(parameters: tuple) -> tuple:
    """The parameters with ``system_value`` set: each value with a unit in the model's
    coherent unit system (SI unless the file is written in US customary units)."""
    system = system_of(p.unit for p in parameters if p.unit)
    converted = []
    for p in parameters:
        if p.value is not None and p.unit:
            try:
                target = coherent_unit(p.unit, system) or "dimensionless"
            except UnitError as exc:
                raise UnitError(f"{p.symbol.name} = {p.value} {p.unit}: {exc}") from None
            p = replace(p, system_value=p.value * conversion_factor(p.unit, target))
        converted.append(p)
    return tuple(converted)


def _with_values(exc: Exception, values: Mapping) -> str:
    return f"{exc}" + (" (with the numeric values substituted)" if values else "")


# --------------------------------------------------------------------------- shipped examples

def examples() -> dict[str, Path]:
    """Return the shipped example files, ``{name: path}``, in the lecture note's figure order.

    Examples
    --------
    >>> list(examples())[:5]
    ['undamped', 'damped', 'forced', 'harmonic', 'unbalance']
    """
    def order(path: Path):
        figure = re.search(r'^figure\s*=\s*"Fig\. (\d+)"', path.read_text("utf-8"), re.M)
        return (int(figure[1]) if figure else 10**6, path.stem)

    return {path.stem: path for path in sorted(_EXAMPLES.glob("*.toml"), key=order)}


def example_path(name: str) -> Path:
    """Return the path of the shipped example ``name`` (see :func:`examples`).

    Raises
    ------
    ModelFileError
        If there is no shipped example of that name.

    Examples
    --------
    >>> example_path("unbalance").name
    'unbalance.toml'
    >>> example_path("nope")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelFileError: no model file or shipped example named 'nope'; the examples are undamped, damped, forced, harmonic, unbalance, absorber, chain_2dof, compound_pendulum, inverted_pendulum, pendulum_spring, quarter_car, shear_building, simple_pendulum, springs_series, torsional (see symvib models)
    """
    found = examples()
    if not isinstance(name, str) or name not in found:
        raise ModelFileError(f"no model file or shipped example named {name!r}; the examples "
                             f"are {', '.join(found)} (see symvib models)")
    return found[name]
