"""Model files: TOML to a FreeBody, with declared symbols and safe expressions."""

import json
from pathlib import Path

import pytest
import sympy as sp

import _shipped

from symvib import (SDOF, BaseExcitation, Force, FreeBody, ModelError, NonlinearModelError,
                    SymvibError, coordinate, damper, harmonic_force, models, spring, t, weight)
from symvib.errors import ModelFileError
from symvib.system import System
from symvib.latex import relation_latex
from symvib.modelfile import (ModelFile, Parameter, example_path, examples, load_model,
                              read_model)
from symvib.parsing import parse
from symvib.srepr import from_srepr
from symvib.symbols import is_angular

x = coordinate("x")
m, c, k, g, F0, w, Y, e, M, Delta = sp.symbols("m c k g F_0 omega Y e M Delta", positive=True)
cn = sp.Symbol("c", nonnegative=True)          # c in HEAD

HEAD = """
[model]
mass = "m"

[symbols]
m = "positive"
k = "positive"
c = "nonnegative"
"""


def model(text: str, source: str = "m.toml") -> ModelFile:
    return read_model(text, source=source)


# --------------------------------------------------------------------------- shipped examples

@pytest.mark.parametrize("name, expected", [
    ("undamped", FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta)])),
    ("damped", FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta), damper(c, x)])),
    ("forced", FreeBody(m, x, [spring(k, x), damper(c, x), harmonic_force(F0, w)])),
    ("unbalance", FreeBody(M - m, x, [spring(k, x), damper(c, x)],
                           attached=[(m, x + e * sp.sin(w * t))])),
])
def test_each_symbolic_example_file_builds_the_seed_model(name, expected):
    """Figs. 2, 3, 7, 10 (Eqs. 5, 16, 29, 37): the shipped file builds the lecture note's
    FreeBody exactly, with no numbers; symvib.models reads the same file."""
    loaded = load_model(example_path(name))
    assert loaded.body == expected == models.get_model(name).build()
    assert (loaded.title, loaded.figure) == (models.get_model(name).title,
                                             models.get_model(name).figure)
    assert loaded.numeric_body == loaded.body and loaded.values == {}
    assert loaded.free_body(keep=["m"]) is loaded.body


def test_harmonic_example_is_a_numeric_spring_mass_damper():
    """Eqs. 29-31: 4 kg, 32 N s/m, 400 N/m, 34 sin 5t: ζ = 2/5 and X = 34/340 = 1/10 m."""
    loaded = load_model(example_path("harmonic"))
    assert loaded.body == models.forced()
    assert loaded.numeric_body == FreeBody(4, x, [spring(400, x), damper(32, x),
                                                  harmonic_force(34, 5)])
    assert loaded.values == {m: 4, c: 32, k: 400, F0: 34, w: 5}
    assert [p.unit for p in loaded.parameters] == ["kg", "N·s/m", "N/m", "N", "rad/s"]
    assert (loaded.x0, loaded.v0, loaded.substitute) == (0, 0, True)
    steps = {step.title: step.relation for step in loaded.derive()}
    assert steps["Damping case"].rhs == sp.Rational(2, 5)                          # Eq. 23
    assert steps["Steady-state amplitude"].rhs == sp.Rational(1, 10)               # Eq. 31
    total = steps["Total response, underdamped"]
    assert total.rhs.subs(t, 0) == 0 and total.rhs.diff(t).subs(t, 0) == 0


def test_examples_are_listed_in_figure_order_and_installed_as_package_data():
    found = examples()
    assert list(found) == ["undamped", "damped", "forced", "harmonic", "unbalance",
                           "absorber", "chain_2dof", "compound_pendulum", "inverted_pendulum",
                           "pendulum_spring", "quarter_car", "shear_building",
                           "simple_pendulum", "springs_series", "torsional"]
    assert all(path.is_file() and path.parent.name == "examples" for path in found.values())


@pytest.fixture(scope="module")
def shipped_derivations():
    # one coordinate: parse and from_srepr do not read the matrices of several (test_mdof_*)
    return [(name, _shipped.file_derivation(name)) for name, path in examples().items()
            if not isinstance(load_model(path).body, System)]


def _coordinate(derivation):
    """The coordinate the derivation's relations hold, angular or not."""
    for step in derivation:
        for f in step.relation.atoms(sp.core.function.AppliedUndef):
            return f
    return coordinate("x")  # pragma: no cover


def test_latex_round_trip_holds_for_every_step_of_every_shipped_model(shipped_derivations):
    """symvib.parse(relation_latex(step.relation)) == step.relation, for every step."""
    count = 0
    for name, derivation in shipped_derivations:
        for step in derivation:
            relation = step.relation
            latex = relation_latex(relation)
            assert parse(latex, symbols=relation.free_symbols,
                         coordinate=_coordinate(derivation)) == relation, \
                (name, step.title, latex)
            count += 1
    assert count > 80


def test_json_reloads_to_equal_relations_for_every_shipped_model(shipped_derivations):
    """Each step's srepr in to_json() reads back, without eval, to the same relation."""
    for name, derivation in shipped_derivations:
        saved = json.loads(derivation.to_json())["steps"]
        assert len(saved) == len(derivation)
        q = _coordinate(derivation)
        # srepr does not carry an angular coordinate's flag: theta(t) reads back plain
        plain = {q: coordinate(q.func.__name__)} if is_angular(q) else {}
        for step, entry in zip(derivation, saved):
            assert from_srepr(entry["srepr"]) == step.relation.xreplace(plain), (name, step.title)


# --------------------------------------------------------------------------- good files

SPRING = '[[forces]]\nkind = "spring"\nstiffness = "k"\n'
GOOD = [
    # the smallest model: a mass on a spring
    (HEAD + SPRING, FreeBody(m, x, [spring(k, x)])),
    # every element kind by name, with the defaults (g, phase 0, offset 0)
    (HEAD + '[symbols.g]\nassume = "positive"\n' + """
[[forces]]
kind = "weight"
mass = "m"
[[forces]]
kind = "spring"
stiffness = "k"
offset = "m*g/k"
[[forces]]
kind = "damper"
coefficient = "c"
""", FreeBody(m, x, [weight(m, g), spring(k, x, offset=m * g / k), damper(cn, x)])),
    (HEAD + 'F_0 = "positive"\nomega = "positive"\nphi = "real"\n' + SPRING + """
[[forces]]
kind = "harmonic_force"
amplitude = "F_0"
frequency = "omega"
phase = "phi"
""", FreeBody(m, x, [spring(k, x), harmonic_force(F0, w, sp.Symbol("phi", real=True))])),
    # numbers are exact: a TOML float 0.5 is 1/2; the string "1/4" is 1/4
    (HEAD + '[[forces]]\nkind = "spring"\nstiffness = 0.5\n[[forces]]\nkind = "damper"\n'
     'coefficient = "1/4"\n', FreeBody(m, x, [spring(sp.Rational(1, 2), x),
                                               damper(sp.Rational(1, 4), x)])),
    # expressions with their labels, in plain text and in LaTeX
    (HEAD + """
[[forces]]
kind = "force"
label = "drag"
expr = "-c*x' - k*x"
[[forces]]
kind = "spring"
label = "soft spring"
stiffness = '\\frac{k}{2}'
""", FreeBody(m, x, [Force("drag", -cn * x.diff(t) - k * x),
                     spring(k / 2, x).__class__("soft spring", -k / 2 * x, stiffness=k / 2)])),
    # several masses, and another coordinate name
    ('[model]\ncoordinate = "q"\nmass = "m_1 + m_2"\n[symbols]\nm_1 = "positive"\n'
     'm_2 = "positive"\nk = "positive"\n' + SPRING,
     FreeBody(sp.Symbol("m_1", positive=True) + sp.Symbol("m_2", positive=True),
              coordinate("q"), [spring(k, coordinate("q"))])),
    # the unbalance element is the attached mass of models.unbalance (Eq. 37) ...
    ('[model]\nmass = "M - m"\n[symbols]\nM = "positive"\nm = "positive"\ne = "positive"\n'
     'c = "positive"\nk = "positive"\nomega = "positive"\n' + SPRING
     + '[[forces]]\nkind = "damper"\ncoefficient = "c"\n'
     + '[[forces]]\nkind = "unbalance"\nmass = "m"\neccentricity = "e"\nspeed = "omega"\n',
     models.unbalance()),
    # ... which [[attached]] also writes out
    ('[model]\nmass = "M - m"\n[symbols]\nM = "positive"\nm = "positive"\ne = "positive"\n'
     'c = "positive"\nk = "positive"\nomega = "positive"\n' + SPRING
     + '[[forces]]\nkind = "damper"\ncoefficient = "c"\n'
     + '[[attached]]\nmass = "m"\nposition = "x + e*sin(omega*t)"\n', models.unbalance()),
    # base motion: spring and damper on x - y, as BaseExcitation (seed's base excitation)
    (HEAD + 'Y = "positive"\nomega = "positive"\n[[forces]]\nkind = "base_motion"\n'
     'amplitude = "Y"\nfrequency = "omega"\nstiffness = "k"\ndamping = "c"\n',
     BaseExcitation(m, cn, k, Y, w).free_body()),
    (HEAD + 'Y = "positive"\nomega = "positive"\n[[forces]]\nkind = "base_motion"\n'
     'amplitude = "Y"\nfrequency = "omega"\nstiffness = "k"\n',
     FreeBody(m, x, [Force("spring on x - y", -k * (x - Y * sp.sin(w * t)))])),
    # engineering names are symbols: e, E, I, lambda
    ('[model]\nmass = "m"\n[symbols]\nm = "positive"\nE = "positive"\nI = "positive"\n'
     'lambda = "positive"\n[[forces]]\nkind = "spring"\nstiffness = "lambda*E*I"\n',
     FreeBody(m, x, [spring(sp.Mul(*sp.symbols("lambda E I", positive=True)), x)])),
]


@pytest.mark.parametrize("text, expected", GOOD, ids=[f"good-{i}" for i in range(len(GOOD))])
def test_a_model_file_builds_its_free_body(text, expected):
    assert model(text).body == expected


def test_symbols_take_their_assumptions_values_and_units():
    loaded = model(HEAD.replace('k = "positive"', 'k = { value = 100, unit = "N/m", '
                                'description = "stiffness" }') + SPRING)
    kp = sp.Symbol("k", positive=True)
    assert loaded.parameters[1] == Parameter(kp, "positive", sp.Integer(100), "N/m", "stiffness")
    assert [p.symbol for p in loaded.parameters] == [m, kp, cn]
    assert loaded.numeric_body == FreeBody(m, x, [spring(100, x)])
    assert loaded.free_body(substitute=False) == loaded.body


def test_substitute_false_keeps_the_symbols():
    text = (HEAD.replace('m = "positive"', 'm = { value = 2 }') + SPRING
            + '[initial]\nx0 = "1/100"\n[derive]\nsubstitute = false\n')
    loaded = model(text)
    assert loaded.substitute is False and loaded.x0 == sp.Rational(1, 100) and loaded.v0 is None
    assert loaded.derive()[1].relation == sp.Eq(m * x.diff(t, 2), -k * x)
    assert loaded.derive(substitute=True)[1].relation == sp.Eq(2 * x.diff(t, 2), -k * x)
    assert r"\section*{Parameters} (kept as symbols)" in loaded.to_document()


def test_keep_leaves_the_named_parameters_symbolic_and_substitutes_the_rest():
    """free_body(keep=...): the body a symbolic answer in those parameters is compared with;
    the initial conditions take the same values."""
    text = (HEAD.replace('m = "positive"', 'm = { value = 2 }')
            .replace('k = "positive"', 'k = { value = 50 }') + SPRING
            + '[initial]\nx0 = "k/1000"\nv0 = "m"\n')
    loaded = model(text)
    kp = sp.Symbol("k", positive=True)
    assert loaded.substituted() == {m: 2, kp: 50}
    assert loaded.substituted(keep=["k"]) == loaded.substituted(keep=[kp]) == {m: 2}
    assert loaded.substituted(substitute=False, keep=["k"]) == {}
    assert loaded.free_body() is loaded.numeric_body
    assert loaded.free_body(keep=["m", "k"]) is loaded.body
    assert loaded.free_body(keep=["k"]) == FreeBody(2, x, [spring(kp, x)])
    assert loaded.free_body(keep=["m"]) == FreeBody(m, x, [spring(50, x)])
    assert loaded.free_body(keep=["zz", "m"]) == FreeBody(m, x, [spring(50, x)])
    assert loaded.initial_conditions() == (sp.Rational(1, 20), 2)
    assert loaded.initial_conditions(keep=["k"]) == (kp / 1000, 2)
    assert loaded.initial_conditions(substitute=False) == (kp / 1000, m)


def test_the_document_lists_the_parameters_and_the_title():
    source = load_model(example_path("harmonic")).to_document()
    assert r"\title{Spring-mass-damper driven by a harmonic force (Fig. 7)}" in source
    assert r"\item $k = 400\,\mathrm{N/m}$, spring stiffness" in source     # units upright
    assert source.index(r"\section*{Parameters}") < source.index(r"\section*{Free body}")


def test_a_nonlinear_model_loads_and_derive_names_the_term():
    loaded = model(HEAD + '[[forces]]\nkind = "force"\nexpr = "-k*x**3"\n')
    with pytest.raises(NonlinearModelError, match=r"the term k\*x\(t\)\*\*3 is not linear"):
        loaded.derive()


# --------------------------------------------------------------------------- bad files

BAD = [
    # TOML syntax: line and column
    ('[model]\nmass = m\n', r"^m\.toml, line 2, column 8: invalid TOML: Invalid value$"),
    ('[model]\nmass = "m"\n[model]\n', r"line 3, column 7: invalid TOML: Cannot declare"),
    ('[model]\nmass = ', r"line 2 \(the end of the file\): invalid TOML"),
    # structure: unknown tables and keys, with what is allowed
    (HEAD + '[forcing]\nkind = "spring"\n', r"\[forcing\]: unknown table or key 'forcing' "
     r"\(did you mean 'forces'\?\); a model file holds \[model\], \[symbols\]"),
    ('[model]\nmass = "m"\nmas = 1\n', r"\[model\]: unknown key 'mas' \(did you mean 'mass'\?\); "
     r"the keys of \[model\] are mass, coordinate, title, figure"),
    (HEAD + '[[forces]]\nkind = "spring"\nstifness = "k"\n', r"\[\[forces\]\] #1 \(spring\): "
     r"unknown key 'stifness' \(did you mean 'stiffness'\?\); the keys of a spring are kind, "
     r"stiffness, offset, label"),
    (HEAD + '[[forces]]\nkind = "base_motion"\nlabel = "base"\n', r"unknown key 'label'"),
    (HEAD + '[[forces]]\nkind = "sprung"\n', r"\[\[forces\]\] #1: unknown kind 'sprung' \(did "
     r"you mean 'spring'\?\); the kinds are spring, damper, weight, harmonic_force, unbalance, "
     r"base_motion, force, torsional_spring, torsional_damper, pendulum_gravity, moment, "
     r"pulse, impulse, friction, support_motion, hysteretic_damping$"),
    (HEAD + '[[forces]]\nkind = 3\n', r"\[\[forces\]\] #1 kind: expected one of spring, damper, "
     r"weight, harmonic_force, unbalance, base_motion, force, torsional_spring, torsional_damper, "
     r"pendulum_gravity, moment, pulse, impulse, friction, support_motion, hysteretic_damping "
     r"\(a string\), got an integer 3$"),
    (HEAD + '[[forces]]\nstiffness = "k"\n', r"#1: missing the required key 'kind' \(one of "),
    (HEAD + '[[forces]]\nkind = "damper"\n', r"\(damper\): missing the required key "
     r"'coefficient'$"),
    ('[symbols]\nm = "positive"\n', r"\[model\]: missing the table \[model\]"),
    ('[model]\ntitle = "no mass"\n', r"\[model\]: missing the required key 'mass'"),
    (HEAD + '[forces]\nkind = "spring"\n', r"write each entry as \[\[forces\]\]"),
    ('model = 1\n', r"\[model\]: expected a table, got an integer 1"),
    # symbols: strict names, reserved names, assumptions, values
    (HEAD + '"__class__" = "positive"\n', r"\[symbols\] __class__: '__class__' is not a symbol "
     r"name: use letters and digits"),
    (HEAD + '"a b" = "positive"\n', r"'a b' is not a symbol name"),
    (HEAD + '"k}\\\\def" = "positive"\n', r"is not a symbol name"),
    (HEAD + 't = "positive"\n', r"the name 't' is reserved \(t is time\)"),
    (HEAD + 'sin = "positive"\n', r"the name 'sin' is reserved \(sin is a function\)"),
    (HEAD + 'x = "positive"\n', r"the name 'x' is reserved \(x is the coordinate\)"),
    (HEAD + 'xdot = "positive"\n', r"reserved \(xdot is the coordinate or its derivative\)"),
    (HEAD + 'if = "positive"\n', r"reserved \(if is a Python keyword\)"),
    (HEAD + 'F = "complex"\n', r"\[symbols\] F: unknown assumption 'complex'; choose one of "
     r"positive, nonnegative, real"),
    (HEAD + 'F = { assume = "positive", value = -1 }\n', r"the value -1 contradicts the "
     r"assumption positive"),
    (HEAD + 'F = { value = "k" }\n', r"\[symbols\] F value: expected a number such as 2.5"),
    (HEAD + 'F = { value = 1e400 }\n', r"F value: the value must be finite, got inf"),
    (HEAD + 'F = { value = 1, units = "N" }\n', r"unknown key 'units' \(did you mean 'unit'\?\)"),
    (HEAD + 'F = { unit = "N\\n" }\n', r"F unit: expected one line of at most 40 printable"),
    ('[model]\ncoordinate = "__x"\nmass = 1\n', r"\[model\] coordinate: expected a name"),
    # expressions: declared symbols only, never eval, one coordinate, constants where due
    (HEAD + '[[forces]]\nkind = "spring"\nstiffness = "kk"\n', r"\[\[forces\]\] #1 \(spring\) "
     r"stiffness: the symbol 'kk' is not declared; declare it under \[symbols\], e\.g\. "
     r'kk = "positive" \(declared: m, k, c\)'),
    (HEAD + '[[forces]]\nkind = "weight"\nmass = "m"\n', r"\(weight\) g \(by default g\): the "
     r"symbol 'g' is not declared"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "__import__(\'os\').system(\'touch pwned\')"\n',
     r"expr: cannot use .*: the name '__import__' is not allowed"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "k.real"\n', r"attribute access"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "(lambda: 1)()"\n', r"expr: cannot use"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "-k*"\n', r"expr: cannot use '-k\*': cannot "
     r"read"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "9**9**9"\n', r"expr: cannot use '9\*\*9\*\*9'"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "-k*x = 0"\n', r"expected an expression, got "
     r"the relation"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "-k*y\'"\n', r"y\(t\) is not the model's "
     r"coordinate x\(t\)"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = true\n', r"expr: expected an expression \(a "
     r"string such as \"k\" or a number\), got a boolean true"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = ' + "9" * 60 + '\n', r"more than 50 digits"),
    (HEAD + '[[forces]]\nkind = "spring"\nstiffness = "k*x"\n', r"stiffness: expected a "
     r"constant, got k\*x\(t\), which depends on x\(t\)"),
    (HEAD + '[[forces]]\nkind = "spring"\nstiffness = "-k"\n', r"\(spring\): spring stiffness "
     r"k must be non-negative, got -k"),
    ('[model]\nmass = "-m"\n[symbols]\nm = "positive"\n', r"\[model\]: mass must be positive"),
    (HEAD + '[[forces]]\nkind = "force"\nlabel = "' + "a" * 300 + '"\nexpr = "1"\n',
     r"label: expected one line of at most 200"),
    (HEAD + '[initial]\nx0 = "t"\n', r"\[initial\] x0: expected a constant, got t"),
    (HEAD + '[initial]\nx1 = 0\n', r"\[initial\]: unknown key 'x1'"),
    (HEAD + '[derive]\nsubstitute = "yes"\n', r"\[derive\] substitute: expected true or false"),
    (HEAD + '[[forces]]\nkind = "unbalance"\nmass = "m"\neccentricity = "k"\nspeed = "-k"\n',
     r"\(unbalance\): the speed omega must be positive, got -k"),
    (HEAD.replace('k = "positive"', 'k = { value = -1, assume = "real" }') + SPRING,
     r"#1 \(spring\): spring stiffness k must be non-negative, got -1 \(with the numeric "
     r"values substituted\)"),
]


@pytest.mark.parametrize("text, message", BAD, ids=[f"bad-{i}" for i in range(len(BAD))])
def test_a_bad_model_file_is_refused_with_a_message_naming_the_place(text, message, tmp_path,
                                                                     monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ModelFileError, match=message) as raised:
        model(text)
    assert str(raised.value).startswith("m.toml")
    assert "\n" not in str(raised.value)
    assert not (tmp_path / "pwned").exists()


def test_model_file_error_is_a_model_error_and_a_value_error():
    assert issubclass(ModelFileError, ModelError) and issubclass(ModelFileError, ValueError)
    assert issubclass(ModelFileError, SymvibError)


def test_load_model_reads_a_file(tmp_path):
    path = tmp_path / "spring.toml"
    path.write_text(HEAD + SPRING, encoding="utf-8")
    loaded = load_model(path)
    assert loaded.body == FreeBody(m, x, [spring(k, x)])
    assert loaded.source == str(path) and loaded.title == "Model spring.toml"


@pytest.mark.parametrize("content, message", [
    (None, r"cannot read the model file '.*missing\.toml': No such file or directory$"),
    ("dir", r"cannot read the model file '.*dir\.toml': Is a directory$"),
    (b"\xff\xfe[model]", r"dir\.toml: the file is not UTF-8 text \(byte 0\)$"),
    (b"# " + b"x" * 300_000, r"the file is larger than 256 KiB"),
])
def test_load_model_errors(content, message, tmp_path):
    path = tmp_path / ("missing.toml" if content is None else "dir.toml")
    if content == "dir":
        path.mkdir()
    elif content is not None:
        path.write_bytes(content)
    with pytest.raises(ModelFileError, match=message):
        load_model(path)


def test_an_unknown_example_is_named():
    with pytest.raises(ModelFileError, match=r"no model file or shipped example named 'nope'; "
                       r"the examples are undamped, damped, forced, harmonic, unbalance, "
                       r"absorber, chain_2dof, compound_pendulum, "):
        example_path("nope")


def test_the_readme_example_is_the_shipped_harmonic_example():
    """The README's "Model files" example builds the shipped harmonic model."""
    readme = (Path(__file__).parents[1] / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Model files", 1)[1]
    text = section.split("```toml\n", 1)[1].split("```", 1)[0]
    shown, shipped = read_model(text), load_model(example_path("harmonic"))
    assert (shown.body, shown.numeric_body, shown.values, shown.x0, shown.v0) == \
        (shipped.body, shipped.numeric_body, shipped.values, shipped.x0, shipped.v0)


# --------------------------------------------------------------------------- angles, stiffness tables

ANGLE = """
[model]
coordinate = "theta"
angular = true
inertia = "J"

[symbols]
J = "positive"
m = "positive"
l = "positive"
g = "positive"
k = "positive"
k_2 = "positive"
E = "positive"
I = "positive"
c = "positive"
"""
th = coordinate("theta", angular=True)
J, l, k2, E, I = sp.symbols("J l k_2 E I", positive=True)


def test_an_angular_model_reads_as_the_figure_with_moments_and_torsional_elements():
    """angular = true, inertia, torsional spring and damper, gravity on a pendulum, a moment."""
    loaded = model(ANGLE + '[[forces]]\nkind = "pendulum_gravity"\nmass = "m"\nlength = "l"\n'
                   '[[forces]]\nkind = "torsional_spring"\nstiffness = "k"\noffset = "0"\n'
                   '[[forces]]\nkind = "torsional_damper"\ncoefficient = "c"\n'
                   '[[forces]]\nkind = "moment"\nexpr = "-k_2*theta**3"\n'
                   '[derive]\nlinearize_about = 0\n')
    body = loaded.body
    assert body.x == th and body.mass == J
    assert [type(f).__name__ for f in body.forces] == ["Force", "TorsionalSpring",
                                                       "TorsionalDamper", "Force"]
    assert [f.label for f in body.forces] == ["gravity", "torsional spring", "torsional damper",
                                              "moment"]
    assert body.net_force() == -m * g * l * sp.sin(th) - k * th - c * th.diff(t) - k2 * th**3
    assert loaded.linearize_about == 0
    assert loaded.free_body(linearized=False) == body
    assert loaded.free_body().sdof() == SDOF(J, c, m * g * l + k, coordinate=th)


def test_angular_without_a_name_is_theta_and_mass_still_reads():
    loaded = model('[model]\nangular = true\nmass = "m"\n[symbols]\nm = "positive"\n')
    assert loaded.body.x == th


@pytest.mark.parametrize("stiffness, expected", [
    ('{ series = ["k", "k_2"] }', k * k2 / (k + k2)),
    ('{ parallel = ["k", "k_2", 3] }', k + k2 + 3),
    ('{ cantilever = { E = "E", I = "I", l = "l" } }', 3 * E * I / l**3),
    ('{ simply_supported = { E = "E", I = "I", l = "l" } }', 48 * E * I / l**3),
    ('{ fixed_fixed = { E = "E", I = "I", l = "l" } }', 192 * E * I / l**3),
    ('{ series = [{ cantilever = { E = "E", I = "I", l = "l" } }, "k"] }',
     sp.simplify(1 / (l**3 / (3 * E * I) + 1 / k))),
    ('{ cut_spring = { k = "k", fraction = "1/2" } }', 2 * k),
])
def test_an_equivalent_stiffness_table_builds_through_symvib_stiffness(stiffness, expected):
    loaded = model(ANGLE.replace('angular = true\ninertia = "J"', 'mass = "m"')
                   .replace('coordinate = "theta"', 'coordinate = "x"')
                   + f'[[forces]]\nkind = "spring"\nstiffness = {stiffness}\n')
    assert sp.simplify(loaded.body.forces[0].stiffness - expected) == 0
    assert sp.simplify(loaded.body.sdof().natural_frequency**2 - expected / m) == 0


def test_a_shaft_is_a_torsional_spring_table():
    G, Jp = sp.symbols("G J_p", positive=True)
    loaded = model(ANGLE + 'G = "positive"\nJ_p = "positive"\n'
                   '[[forces]]\nkind = "torsional_spring"\n'
                   'stiffness = { shaft = { G = "G", J = "J_p", l = "l" } }\n')
    assert loaded.body.forces[0].stiffness == G * Jp / l


SPRING_X = ANGLE.replace('angular = true\ninertia = "J"', 'mass = "m"').replace(
    'coordinate = "theta"', 'coordinate = "x"') + '[[forces]]\nkind = "spring"\n'

BAD_ANGULAR = [
    (ANGLE.replace("angular = true", 'angular = "yes"'),
     r"^m\.toml: \[model\] angular: expected true or false, got a string 'yes'$"),
    (ANGLE.replace('inertia = "J"', 'inertia = "J"\nmass = "m"'),
     r"^m\.toml: \[model\] inertia: give either mass or inertia, not both$"),
    (ANGLE.replace("angular = true\n", ""),
     r"^m\.toml: \[model\] inertia: a mass moment of inertia needs an angular coordinate"),
    (ANGLE.replace('inertia = "J"\n', ""),
     r"^m\.toml: \[model\]: missing the required key 'mass' \(or 'inertia', the mass moment"),
    (ANGLE.replace('inertia = "J"', 'inertia = []'),
     r"^m\.toml: \[model\] inertia: expected one inertia or a list of 1 to 100 inertias$"),
    (ANGLE.replace('inertia = "J"', 'inertia = 0'),
     r"^m\.toml: \[model\] inertia: mass must be positive, got 0$"),
    (SPRING_X.replace('kind = "spring"', 'kind = "torsional_spring"') + 'stiffness = "k"\n',
     r"^m\.toml: \[\[forces\]\] #1 \(torsional_spring\): a torsional_spring acts on an angle, "
     r"but the coordinate x\(t\) is not angular; write angular = true under \[model\]$"),
    (SPRING_X.replace('kind = "spring"', 'kind = "pendulum_gravity"\nmass = "m"\nlength = "l"'),
     r"\(pendulum_gravity\): a pendulum_gravity acts on an angle"),
    (SPRING_X.replace('kind = "spring"', 'kind = "moment"\nexpr = "1"'),
     r"\(moment\): a moment acts on an angle"),
    (SPRING_X.replace('kind = "spring"', 'kind = "torsional_damper"\ncoefficient = "c"'),
     r"\(torsional_damper\): a torsional_damper acts on an angle"),
    (ANGLE + '[[forces]]\nkind = "pendulum_gravity"\nmass = "m"\nlength = "l"\n'
             '[derive]\nlinearize_about = 1\n',
     r"^m\.toml: \[derive\] linearize_about: theta\(t\) = 1 is not an equilibrium: the forces "
     r"at rest there sum to -g\*l\*m\*sin\(1\), not 0; the equilibria are \[0, pi\]; the loads "
     r"at rest there come from \[\[forces\]\] #1 \(pendulum_gravity\) from its mass, length, g$"),
    (ANGLE + '[derive]\nlinearize_about = "t"\n',
     r"^m\.toml: \[derive\] linearize_about: expected a constant, got t"),
    (SPRING_X + 'stiffness = { serie = ["k", "k_2"] }\n',
     r"^m\.toml: \[\[forces\]\] #1 \(spring\) stiffness: unknown equivalent stiffness 'serie' "
     r"\(did you mean 'series'\?\); the stiffnesses are series, parallel, cut_spring, "
     r"cantilever, simply_supported, fixed_fixed, axial_rod, shaft, helical_spring$"),
    (SPRING_X + 'stiffness = {}\n',
     r"stiffness: expected a table of one equivalent stiffness such as \{ series = "
     r"\[\"k_1\", \"k_2\"\] \}, got an empty table"),
    (SPRING_X + 'stiffness = { series = ["k"], parallel = ["k"] }\n',
     r"stiffness: expected a table of one equivalent stiffness .*, got the keys series, "
     r"parallel"),
    (SPRING_X + 'stiffness = { series = ["k"] }\n',
     r"stiffness series: expected an array of 2 to 100 stiffnesses such as \[\"k_1\", "
     r"\"k_2\"\], got an array$"),
    (SPRING_X + 'stiffness = { series = "k" }\n',
     r"stiffness series: expected an array of 2 to 100 stiffnesses"),
    (SPRING_X + 'stiffness = { series = ["k", "kk"] }\n',
     r"stiffness series #2: the symbol 'kk' is not declared"),
    (SPRING_X + 'stiffness = { cantilever = { E = "E", I = "I" } }\n',
     r"stiffness cantilever: missing the required key 'l'$"),
    (SPRING_X + 'stiffness = { cantilever = { E = "E", I = "I", l = "l", L = 1 } }\n',
     r"stiffness cantilever: unknown key 'L'; the keys of a "
     r"cantilever are E, I, l$"),
    (SPRING_X + 'stiffness = { cantilever = { E = "E", I = "I", l = "x" } }\n',
     r"stiffness cantilever l: expected a constant, got x\(t\)"),
    (SPRING_X + 'stiffness = { cantilever = { E = "E", I = "I", l = "-1" } }\n',
     r"^m\.toml: \[\[forces\]\] #1 \(spring\) stiffness cantilever: "),
    (SPRING_X + 'stiffness = ' + '{ series = [' * 5 + '"k", "k"' + '] }, "k"' * 4 + '] }\n',
     r"stiffness tables nested deeper than 4 levels"),
]


@pytest.mark.parametrize("text, message", BAD_ANGULAR,
                         ids=[f"bad-angular-{i}" for i in range(len(BAD_ANGULAR))])
def test_a_bad_angular_or_stiffness_entry_is_refused_naming_the_key(text, message):
    with pytest.raises(ModelFileError, match=message) as raised:
        model(text)
    assert "\n" not in str(raised.value)
