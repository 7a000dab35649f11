"""Model files with a value of the wrong type anywhere: a ModelFileError that names the key.

Each shipped example is walked key by key -- every key of every table, every
entry of an array of tables, every key of a nested (inline) table -- and the
value there is replaced by one of each TOML type. ``read_model`` of the result
must either succeed or raise :class:`ModelFileError` whose message names the key;
never another exception (``TypeError: unhashable type: 'list'`` for
``m = { assume = [] }`` was one).
"""

import datetime
import math
import re

import pytest

from symvib.cli import main
from symvib.errors import ModelFileError
from symvib.modelfile import examples, read_model

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10 reads TOML with the tomli backport
    import tomli as tomllib

#: One value of each TOML type (and a few telling variants: empty, NaN, a declared name).
VALUES = [
    ("string", "zz"),
    ("string m", "m"),
    ("integer", 7),
    ("integer 0", 0),
    ("float", 2.5),
    ("float nan", math.nan),
    ("float -inf", -math.inf),
    ("boolean", True),
    ("array", []),
    ("array mixed", [1, "m", [True]]),
    ("inline table", {}),
    ("inline table nested", {"assume": [], "value": {"a": 1}}),
    ("datetime", datetime.datetime(1979, 5, 27, 7, 32, tzinfo=datetime.timezone.utc)),
    ("local date", datetime.date(1979, 5, 27)),
    ("local time", datetime.time(7, 32)),
]


# --------------------------------------------------------------------------- a tiny TOML writer

_BARE = re.compile(r"[A-Za-z0-9_-]+")


def _key(key: str) -> str:
    return key if _BARE.fullmatch(key) else _string(key)


def _string(text: str) -> str:
    escaped = text.replace("\\", "\\\\").replace('"', '\\"')
    return '"' + "".join(c if c.isprintable() else f"\\u{ord(c):04x}" for c in escaped) + '"'


def _value(value) -> str:
    """``value`` as an inline TOML value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return _string(value)
    if isinstance(value, (datetime.datetime, datetime.date, datetime.time)):
        return value.isoformat()
    if isinstance(value, list):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"not a TOML value: {value!r}")  # pragma: no cover


def dumps(data: dict) -> str:
    """The TOML text of ``data``: each top-level key on one line, its value inline."""
    return "".join(f"{_key(key)} = {_value(value)}\n" for key, value in data.items())


def test_the_writer_round_trips_every_shipped_example_and_every_value():
    for path in examples().values():
        data = tomllib.loads(path.read_text("utf-8"))
        assert tomllib.loads(dumps(data)) == data
    for _, value in VALUES:
        back = tomllib.loads(dumps({"v": value}))["v"]
        assert back == value or (isinstance(value, float) and math.isnan(back))


# --------------------------------------------------------------------------- the walk

def _places(data, path=()):
    """Every place a value sits: the path of keys and indices to it."""
    if isinstance(data, dict):
        for key, value in data.items():
            yield (*path, key)
            yield from _places(value, (*path, key))
    elif isinstance(data, list) and all(isinstance(v, dict) for v in data):
        for index, value in enumerate(data):
            yield (*path, index)
            yield from _places(value, (*path, index))


def _replaced(data, path, new):
    """A copy of ``data`` with the value at ``path`` replaced by ``new``."""
    if not path:
        return new
    head, rest = path[0], path[1:]
    if isinstance(data, dict):
        return {k: (_replaced(v, rest, new) if k == head else v) for k, v in data.items()}
    return [(_replaced(v, rest, new) if i == head else v) for i, v in enumerate(data)]


def _named(path) -> str:
    """What the message must hold to name the place: the key, or ``[[forces]] #2``."""
    if isinstance(path[-1], int):
        return f"[[{path[-2]}]] #{path[-1] + 1}"
    return path[-1]


def _shipped():
    return {name: tomllib.loads(path.read_text("utf-8")) for name, path in examples().items()}


SHIPPED = _shipped()


def test_the_walk_reaches_every_key_of_every_table():
    """The walk is not vacuous: it reaches nested inline tables and array-of-tables entries."""
    places = {f"{name}:{'.'.join(map(str, path))}"
              for name, data in SHIPPED.items() for path in _places(data)}
    assert {"damped:symbols.m.assume", "damped:forces.2.coefficient", "damped:forces.0",
            "harmonic:initial.x0", "harmonic:derive.substitute", "unbalance:model.mass",
            "damped:model", "harmonic:symbols.k.value", "simple_pendulum:model.angular",
            "simple_pendulum:model.inertia", "simple_pendulum:derive.linearize_about",
            "torsional:forces.0.stiffness.shaft.G", "springs_series:forces.0.stiffness.series",
            "pendulum_spring:forces.1.expr"} <= places
    assert len(places) == 556


def _outcome(data, path) -> str | None:
    """None if ``read_model`` reads the file or refuses it naming the key; else what went wrong."""
    try:
        read_model(dumps(data), source="mutant.toml")
    except ModelFileError as error:
        message = str(error)
        if not message.startswith("mutant.toml: ") or _named(path) not in message \
                or "\n" in message:
            return f"the message does not name {_named(path)!r}: {message}"
    except Exception as error:           # the defect this test is for
        return f"{type(error).__name__}: {error}"
    return None


@pytest.mark.parametrize("name", list(SHIPPED))
@pytest.mark.parametrize("kind, value", VALUES, ids=[kind for kind, _ in VALUES])
def test_a_value_of_any_type_anywhere_is_read_or_refused_naming_the_key(name, kind, value):
    """Every place of the file in turn holds ``value``: read, or a ModelFileError naming it."""
    data = SHIPPED[name]
    wrong = {".".join(map(str, path)): problem for path in _places(data)
             if (problem := _outcome(_replaced(data, path, value), path)) is not None}
    assert wrong == {}


@pytest.mark.parametrize("text, match", [
    ('[model]\nmass = "m"\n[symbols]\nm = { assume = [] }\n',
     r"^bad\.toml: \[symbols\] m assume: expected one of positive, nonnegative, real "
     r"\(a string\), got an array$"),
    ('[model]\nmass = "m"\n[symbols]\nm = { assume = {} }\n',
     r"^bad\.toml: \[symbols\] m assume: expected one of positive, nonnegative, real "
     r"\(a string\), got a table$"),
    ('[model]\nmass = "m"\n[symbols]\nm = 1979-05-27\n',
     r"^bad\.toml: \[symbols\] m: expected an assumption such as \"positive\" or a table "
     r"such as \{ assume = \"positive\", value = 2 \}, got a date or time 1979-05-27$"),
    ('[model]\nmass = "m"\n[symbols]\nm = "positive"\n[[forces]]\nkind = []\n',
     r"^bad\.toml: \[\[forces\]\] #1 kind: expected one of spring, damper, weight, "
     r"harmonic_force, unbalance, base_motion, force, torsional_spring, torsional_damper, "
     r"pendulum_gravity, moment, pulse, impulse, friction, support_motion, hysteretic_damping "
     r"\(a string\), got an array$"),
    ('[model]\nmass = "m"\n[symbols]\nm = "positive"\n[[forces]]\nkind = {}\n',
     r"^bad\.toml: \[\[forces\]\] #1 kind: expected one of spring, damper, weight, "
     r"harmonic_force, unbalance, base_motion, force, torsional_spring, torsional_damper, "
     r"pendulum_gravity, moment, pulse, impulse, friction, support_motion, hysteretic_damping "
     r"\(a string\), got a table$"),
    ('[model]\nmass = "m"\n[symbols]\nm = "positive"\n[[forces]]\nkind = 3\n',
     r"^bad\.toml: \[\[forces\]\] #1 kind: expected one of spring, damper, weight, "
     r"harmonic_force, unbalance, base_motion, force, torsional_spring, torsional_damper, "
     r"pendulum_gravity, moment, pulse, impulse, friction, support_motion, hysteretic_damping "
     r"\(a string\), got an integer 3$"),
    ('[model]\nmass = "m"\n[symbols]\nm = "positive"\n[derive]\nsubstitute = "yes"\n',
     r"^bad\.toml: \[derive\] substitute: expected true or false, got a string 'yes'$"),
    ('[model]\nmass = "m"\n[symbols]\nm = "positiv"\n',
     r"^bad\.toml: \[symbols\] m: unknown assumption 'positiv' \(did you mean 'positive'\?\); "
     r"choose one of positive, nonnegative, real$"),
    ('[model]\nmass = "m"\n[symbols]\nm = { assume = "real " }\n',
     r"^bad\.toml: \[symbols\] m assume: unknown assumption 'real ' \(did you mean 'real'\?\)"),
    ('[model]\nmass = "m"\n[symbols]\nm = "positive"\n[[forces]]\nkind = "spring"\n'
     'stiffness = "m"\n[[forces]]\n[[forces]]\n',
     r"^bad\.toml: \[\[forces\]\] #2: missing the required key 'kind'"),
    ('forces = [{ kind = "spring", stiffness = 1 }, 1]\n[model]\nmass = 1\n',
     r"^bad\.toml: \[\[forces\]\] #2: expected a table, got an integer 1$"),
    ('attached = ["m"]\n[model]\nmass = 1\n',
     r"^bad\.toml: \[\[attached\]\] #1: expected a table, got a string 'm'$"),
    ('model = 3\n', r"^bad\.toml: \[model\]: expected a table, got an integer 3$"),
    ('[model]\nmass = []\n',
     r"^bad\.toml: \[model\] mass: expected one mass or a list of 1 to 100 masses$"),
    ('[model]\nmass = [[]]\n',
     r"^bad\.toml: \[model\] mass: expected an expression \(a string such as \"k\" or a "
     r"number\), got an array$"),
    ('[model]\nmass = {}\n',
     r"^bad\.toml: \[model\] mass: expected an expression \(a string such as \"k\" or a "
     r"number\), got a table$"),
])
def test_wrong_types_are_refused_with_the_key_named(text, match):
    """The mutants that once escaped as TypeError, each with its whole message."""
    with pytest.raises(ModelFileError, match=match):
        read_model(text, source="bad.toml")


@pytest.mark.parametrize("text", [
    '[model]\nmass = "m"\n[symbols]\nm = { assume = [] }\n',
    '[model]\nmass = "m"\n[symbols]\nm = "positive"\n[[forces]]\nkind = {}\n',
    '[model]\nmass = 1979-05-27T07:32:00Z\n',
    '[model]\nmass = "m"\n[symbols]\nm = "positive"\n[initial]\nx0 = [1]\n',
    'model = 3\n',
])
def test_derive_of_such_a_file_prints_one_line_and_exits_2(text, tmp_path, capsys):
    """`symvib derive bad.toml`: one line on stderr naming the file, exit status 2."""
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    assert main(["derive", str(path)]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err.startswith(f"symvib: error: {path}: ") and err.count("\n") == 1, err
    assert "internal error" not in err
