"""Numeric model files with units: decimals with their units in every derivation step, unit
systems converted exactly, out-of-range numbers refused, and the undamped model at resonance."""

from __future__ import annotations

import json
import math
import shutil
import subprocess

import pytest
import sympy as sp

from symvib.cli import main
from symvib.errors import ModelFileError, SymvibTypeError
from symvib.modelfile import example_path, load_model, read_model
from symvib.symbols import t

LBF_PER_IN = 0.45359237 * 9.80665 / 0.0254       # N/m in one lbf/in, by hand


def _model(symbols: str, *, forces: str = "", extra: str = "", mass: str = "m") -> str:
    return (f'[model]\ntitle = "A test model"\nmass = "{mass}"\n\n[symbols]\n{symbols}\n'
            '[[forces]]\nkind = "spring"\nstiffness = "k"\n' + forces + extra)


#: A machine on springs in US customary units, as an American textbook gives it: W = 386.09
#: lbf and g = 386.09 in/s², so m = W/g = 1 lbf·s²/in; k = 2000 lbf/in, c = 10 lbf·s/in, driven
#: by 50 lbf at 40 rad/s from rest.
US_CUSTOMARY = """[model]
title = "Machine on springs (US customary units)"
coordinate = "x"
mass = "W/g"

[symbols]
W = { value = "386.09 lbf", description = "weight of the machine" }
g = { value = 386.09, unit = "in/s^2", description = "gravitational acceleration" }
k = { value = 2000, unit = "lbf/in", description = "stiffness of the springs" }
c = { value = 10, unit = "lbf·s/in", description = "damping coefficient" }
F_0 = { value = 50, unit = "lbf", description = "force amplitude" }
omega = { value = 40, unit = "rad/s", description = "forcing frequency" }

[[forces]]
kind = "spring"
stiffness = "k"

[[forces]]
kind = "damper"
coefficient = "c"

[[forces]]
kind = "harmonic_force"
amplitude = "F_0"
frequency = "omega"

[initial]
x0 = 0
v0 = 0
"""


def _steps(derivation) -> dict:
    return {step.title: step for step in derivation}


def _decimal(step) -> float:
    return float(sp.re(step.approximation.value))


@pytest.fixture(scope="module")
def harmonic():
    return _steps(load_model(example_path("harmonic")).derive())


@pytest.mark.slow
def test_harmonic_results_have_units(harmonic):
    """Eqs. 7, 11, 12, 22, 31, 32 of the 4 kg, 400 N/m, 32 N·s/m model driven by 34 N at 5 rad/s."""
    shown = {title: step.approximation.text() for title, step in harmonic.items()
             if step.approximation is not None}
    assert shown["Natural frequency"] == "= 10 rad/s"
    assert shown["Natural frequency in hertz"] == "≈ 1.59155 Hz"
    assert shown["Natural period"] == "≈ 0.628319 s"
    assert shown["Critical damping"] == "= 80 N·s/m"
    assert shown["Damping ratio"] == "= 0.4"
    assert shown["Steady-state amplitude"] == "= 0.1 m"
    assert shown["Phase lag"] == "≈ 0.489957 rad (28.0725°)"
    assert shown["Damped natural frequency"] == "≈ 9.16515 rad/s"
    # the decimals are the exact values, rounded: fn = 10/(2π), τn = 2π/10, ωd = 2√21
    assert abs(_decimal(harmonic["Natural frequency in hertz"]) - 10 / (2 * math.pi)) < 5e-6
    assert abs(_decimal(harmonic["Natural period"]) - 2 * math.pi / 10) < 5e-7
    assert abs(_decimal(harmonic["Damped natural frequency"]) - 2 * math.sqrt(21)) < 5e-5


@pytest.mark.slow
def test_response_decimal_matches_the_exact_response(harmonic):
    step = harmonic["Total response, underdamped"]
    exact = sp.lambdify(t, step.relation.rhs)
    decimal = sp.lambdify(t, step.approximation.value)
    for when in (0.05, 0.3, 1.2):
        assert abs(exact(when) - decimal(when)) < 2e-6
    assert step.approximation.unit == "m"


@pytest.mark.slow
def test_us_customary_model_in_inches_and_pounds():
    """The machine on springs: m = W/g = 1 lbf·s²/in; X = F0/√((k − mω²)² + (cω)²),
    by hand 50/√(400² + 400²) = √2/16 in."""
    model = read_model(US_CUSTOMARY)
    steps = _steps(model.derive())
    assert steps["Steady-state amplitude"].relation.rhs == sp.sqrt(2) / 16
    assert steps["Steady-state amplitude"].approximation.text() == "≈ 0.0883883 in"
    assert steps["Critical damping"].approximation.text() == "≈ 89.4427 lbf·s/in"
    assert steps["Natural frequency"].approximation.text() == "≈ 44.7214 rad/s"
    assert abs(_decimal(steps["Natural frequency in hertz"]) - math.sqrt(2000) / (2 * math.pi)) \
        < 5e-5


@pytest.mark.slow
def test_pounds_mass_are_converted_into_the_inch_system():
    """m = 2 lb on k = 10 lbf/in: ωn = √(k/m) with both in SI, by hand."""
    text = _model('m = { value = "2 lb" }\nk = { value = 10, unit = "lbf/in" }\n')
    model = read_model(text)
    wn = _steps(model.derive())["Natural frequency"]
    by_hand = math.sqrt(10 * LBF_PER_IN / (2 * 0.45359237))
    assert abs(float(wn.relation.rhs) - by_hand) < 1e-9 * by_hand
    assert wn.approximation.unit == "rad/s"
    assert model.parameters[0].unit == "lb" and model.parameters[0].value == 2


@pytest.mark.slow
def test_grams_and_millimetres_are_converted_into_si():
    """m = 500 g on 2 N/mm, F0 = 1 N at 10 rad/s: ωn = √(2000/0.5) = 20√10 rad/s and
    X = 1/(2000 − 0.5·100) m = 0.512821 mm, shown in the file's length unit."""
    text = _model('m = { value = "500 g" }\nk = { value = 2, unit = "N/mm" }\n'
                  'F_0 = { value = 1, unit = "N" }\nomega = { value = 10, unit = "rad/s" }\n',
                  forces='[[forces]]\nkind = "harmonic_force"\namplitude = "F_0"\n'
                         'frequency = "omega"\n')
    steps = _steps(read_model(text).derive())
    assert steps["Natural frequency"].relation.rhs == 20 * sp.sqrt(10)
    amplitude = steps["Steady-state amplitude"]
    assert amplitude.relation.rhs == sp.Rational(1, 1950)
    assert amplitude.approximation.unit == "mm"
    assert abs(_decimal(amplitude) - 1000 / 1950) < 5e-7


@pytest.mark.slow
def test_a_forcing_frequency_in_hertz_is_cycles_per_second():
    text = _model('m = { value = 1, unit = "kg" }\nk = { value = 100, unit = "N/m" }\n'
                  'F_0 = { value = 1, unit = "N" }\nomega = { value = "2 Hz" }\n',
                  forces='[[forces]]\nkind = "harmonic_force"\namplitude = "F_0"\n'
                         'frequency = "omega"\n')
    model = read_model(text)
    assert model.values[sp.Symbol("omega", positive=True)] == 4 * sp.pi
    eom = model.free_body().equation_of_motion()
    assert eom.rhs.has(sp.sin(4 * sp.pi * t))


@pytest.mark.slow
def test_torsional_model_speaks_its_own_units():
    text = ('[model]\ncoordinate = "theta"\nangular = true\ninertia = "J"\n[symbols]\n'
            'J = { value = 2, unit = "kg m^2" }\nk_t = { value = 800, unit = "N·m/rad" }\n'
            'c_t = { value = 8, unit = "N·m·s/rad" }\n'
            '[[forces]]\nkind = "torsional_spring"\nstiffness = "k_t"\n'
            '[[forces]]\nkind = "torsional_damper"\ncoefficient = "c_t"\n'
            '[initial]\nx0 = "1/10"\nv0 = 0\n')
    steps = _steps(read_model(text).derive())
    assert steps["Natural frequency"].approximation.text() == "= 20 rad/s"
    assert steps["Critical damping"].approximation.text() == "= 80 N·m·s/rad"
    assert steps["Free response, underdamped"].approximation.unit == "rad"


@pytest.mark.parametrize("kind, inertia, stiffness, shown", [
    ("spring", 'mass = "m"\n', "N/m", "= 2400 N/m"),
    ("torsional_spring", 'angular = true\ninertia = "m"\n', "N·m/rad", "= 2400 N·m/rad"),
])
def test_an_equivalent_stiffness_is_shown_in_units_of_stiffness(kind, inertia, stiffness, shown):
    """k_eq = k + k = 2400 is a stiffness, not a displacement (it was shown as "2400 m")."""
    mass_unit = "kg m^2" if kind == "torsional_spring" else "kg"
    text = (f'[model]\n{inertia}[symbols]\nm = {{ value = 3, unit = "{mass_unit}" }}\n'
            f'k = {{ value = 1200, unit = "{stiffness}" }}\n'
            f'[[forces]]\nkind = "{kind}"\nstiffness = {{ parallel = ["k", "k"] }}\n')
    steps = _steps(read_model(text).derive())
    assert steps["Equivalent stiffness, value"].approximation.text() == shown


def test_units_that_do_not_agree_are_refused():
    """lb is a pound of mass: k in lb/in is not a stiffness, and the terms are named."""
    text = _model('m = { value = 1, unit = "kg" }\nk = { value = 10, unit = "lb/in" }\n')
    with pytest.raises(ModelFileError, match=r"do not agree in the equation of motion: the "
                                             r"terms .* have different units"):
        read_model(text, source="bad.toml").derive()


@pytest.mark.parametrize("symbols, message", [
    ('m = { value = 1, unit = "kgg" }\nk = "positive"\n', r"\[symbols\] m unit: unknown unit 'kgg'"),
    ('m = { value = "2 m", unit = "kg" }\nk = "positive"\n',
     r"'2 m' is not in the declared unit kg: cannot convert m \(a length\)"),
    ('m = { value = 1e301 }\nk = "positive"\n', r"the number 1e\+301 is beyond the bounds"),
    ('m = { value = 1e-301 }\nk = "positive"\n', r"the number 1e-301 is beyond the bounds"),
    ('m = { value = "1e400" }\nk = "positive"\n', "decimal exponent beyond"),
    ('m = { value = "1e301 kg" }\nk = "positive"\n', "decimal exponent beyond"),
    ('m = { value = 1' + "0" * 60 + ' }\nk = "positive"\n', "more than 50 digits"),
    ('m = { value = 300, unit = "K" }\nk = "positive"\n',
     r"\[symbols\]: m = 300 K: no unit of SI for the dimension \[temperature\]"),
])
def test_bad_values_and_units_are_refused(symbols, message):
    with pytest.raises(ModelFileError, match=message):
        read_model(_model(symbols), source="bad.toml")


def test_a_value_with_its_unit_takes_the_declared_unit():
    model = read_model(_model('m = { value = "2 lb", unit = "kg" }\nk = "positive"\n'))
    assert model.parameters[0].value == 2 * sp.Rational("0.45359237")
    assert model.parameters[0].unit == "kg"


@pytest.mark.parametrize("digits", [0, 31, 2.5, True])
def test_digits_out_of_range(digits):
    with pytest.raises(SymvibTypeError, match="digits must be a whole number from 1 to 30"):
        load_model(example_path("harmonic")).derive(digits=digits)


@pytest.mark.slow
@pytest.mark.parametrize("value", ["1e301", "1e-301"])
def test_command_refuses_out_of_range_values_in_one_line(tmp_path, capsys, value):
    path = tmp_path / "big.toml"
    path.write_text(_model(f'm = {{ value = {value} }}\nk = "positive"\n'), encoding="utf-8")
    assert main(["derive", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "beyond the bounds" in err


@pytest.mark.slow
def test_command_digits_option(capsys):
    assert main(["derive", "harmonic", "--digits", "3"]) == 0
    out = capsys.readouterr().out
    assert "≈ 1.59 Hz" in out and "≈ 0.628 s" in out
    assert max(len(line) for line in out.splitlines()) <= 80


# --------------------------------------------------------------------------- resonance

RESONANT = _model('m = { value = 1, unit = "kg" }\nk = { value = 4, unit = "N/m" }\n'
                  'F_0 = { value = 1, unit = "N" }\nomega = { value = 2, unit = "rad/s" }\n',
                  forces='[[forces]]\nkind = "harmonic_force"\namplitude = "F_0"\n'
                         'frequency = "omega"\n', extra='[initial]\nx0 = "1/100"\nv0 = 0\n')


@pytest.mark.slow
def test_undamped_resonance_is_derived_through_the_secular_response():
    """ẍ + 4x = sin 2t: by hand x_p = −t cos(2t)/4, the textbook's −F0 t cos(ωn t)/(2 m ωn)."""
    steps = _steps(read_model(RESONANT).derive())
    secular = steps["Response at resonance (secular)"]
    x_p = secular.relation.rhs
    assert sp.simplify(x_p - (-t * sp.cos(2 * t) / 4)) == 0
    assert sp.simplify(x_p.diff(t, 2) + 4 * x_p - sp.sin(2 * t)) == 0
    assert "driven at its natural frequency" in secular.justification
    total = steps["Total response, undamped"].relation.rhs
    assert sp.simplify(total.diff(t, 2) + 4 * total - sp.sin(2 * t)) == 0
    assert total.subs(t, 0) == sp.Rational(1, 100) and total.diff(t).subs(t, 0) == 0
    assert "secular response" in steps["Total response, undamped"].justification


@pytest.mark.slow
def test_command_derives_the_resonant_model(tmp_path, capsys):
    path = tmp_path / "resonant.toml"
    path.write_text(RESONANT, encoding="utf-8")
    assert main(["derive", str(path)]) == 0
    assert "Response at resonance (secular)" in capsys.readouterr().out


# --------------------------------------------------------------------------- formats

@pytest.mark.slow
def test_json_and_latex_carry_decimals_and_units(capsys):
    assert main(["derive", "harmonic", "--format", "json"]) == 0
    steps = {s["title"]: s for s in json.loads(capsys.readouterr().out)["steps"]}
    assert steps["Natural frequency in hertz"]["unit"] == "Hz"
    assert steps["Natural frequency in hertz"]["decimal"] == "1.59155"
    assert main(["derive", "harmonic", "--format", "latex"]) == 0
    assert r"\approx 1.59155\,\mathrm{Hz}" in capsys.readouterr().out


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("pdflatex") is None or shutil.which("pdftotext") is None,
                    reason="needs pdflatex and pdftotext (texlive, poppler-utils)")
def test_pdf_of_a_us_customary_model_shows_units(tmp_path):
    target = tmp_path / "us.pdf"
    source = tmp_path / "us.toml"
    source.write_text(US_CUSTOMARY, encoding="utf-8")
    assert main(["derive", str(source), "--pdf", "-o", str(target)]) == 0
    text = subprocess.run(["pdftotext", str(target), "-"], capture_output=True, text=True,
                          check=True).stdout
    for shown in ("44.7214 rad/s", "7.11763 Hz", "lbf", "0.0883883 in"):
        assert shown in " ".join(text.split()), shown


@pytest.mark.slow
def test_values_without_units_get_plain_decimals():
    """m = 4, k = 100 with no units: ωn = 5 and fn = 5/(2π) = 0.795775, as pure numbers."""
    text = _model('m = { value = 4 }\nk = { value = 100 }\n')
    steps = _steps(read_model(text).derive())
    assert steps["Natural frequency"].approximation.text() == "= 5"
    assert steps["Natural frequency in hertz"].approximation.text() == "≈ 0.795775"


def test_a_symbolic_model_has_no_decimals():
    steps = load_model(example_path("damped")).derive()
    assert all(step.approximation is None for step in steps)
