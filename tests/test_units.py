"""symvib.units (exact conversions, quantities, dimensions, decimals) and check() with units."""

from __future__ import annotations

import pytest
import sympy as sp

from symvib import check
from symvib.cli import _run_check_command, main
from symvib.errors import SymvibTypeError, UnitError
from symvib.symbols import t
from symvib.units import (SYSTEMS, Quantity, approximation, as_written, coherent_unit,
                          conversion_factor, decimal_of, dimension_key, dimension_name,
                          dimension_of, is_cycle_frequency, length_unit, parse_quantity,
                          parse_unit, same_dimension, split_quantity, standard_gravity,
                          system_for)

# the definitions, by hand: 1 lb = 0.45359237 kg, 1 in = 0.0254 m, g0 = 9.80665 m/s², 1 ft = 12 in
LB = sp.Rational("0.45359237")
INCH = sp.Rational("0.0254")
G0 = sp.Rational("9.80665")
LBF = LB * G0


@pytest.mark.parametrize("source, target, factor", [
    ("lbf/in", "N/m", LBF / INCH),
    ("lbf*s^2/in", "kg", LBF / INCH),
    ("lb", "lbf*s^2/in", LB * INCH / LBF),
    ("lbf·s/in", "N·s/m", LBF / INCH),
    ("psi", "Pa", LBF / INCH**2),
    ("slug", "kg", LBF / (12 * INCH)),
    ("Hz", "rad/s", 2 * sp.pi),            # a hertz is a cycle per second
    ("kHz", "rad/s", 2000 * sp.pi),
    ("rpm", "rad/s", sp.pi / 30),
    ("deg", "rad", sp.pi / 180),
    ("°", "rad", sp.pi / 180),
    ("kg m^2", "kg·m²", 1),
    ("N/mm", "N/m", 1000),
    ("m⁴", "mm^4", 10**12),
])
def test_conversion_factors_are_exact(source, target, factor):
    assert sp.simplify(conversion_factor(source, target) - factor) == 0


def test_standard_gravity_in_inches_is_386_09():
    g = standard_gravity("in/s^2")
    assert g == G0 / INCH
    assert round(float(g), 2) == 386.09
    assert standard_gravity() == G0
    assert standard_gravity("ft/s^2") == G0 / (12 * INCH)


@pytest.mark.parametrize("text, number, unit", [
    ("3.94 Hz", "3.94", "Hz"),
    ("2kg", "2", "kg"),
    ("-2.5e-3 m", "-2.5e-3", "m"),
    ("2*pi rad/s", "2*pi", "rad/s"),
    ("1/2 kg m^2", "1/2", "kg m^2"),
    ("0.5", "0.5", None),
    ("sqrt(k/m)", "sqrt(k/m)", None),
])
def test_split_quantity(text, number, unit):
    assert split_quantity(text) == (number, unit)


def test_parse_quantity_is_exact():
    assert parse_quantity("2 kg") == Quantity(sp.Integer(2), "kg")
    assert parse_quantity("386.09 in/s^2").value == sp.Rational(38609, 100)
    assert parse_quantity("2*pi rad/s").to("Hz").value == 1
    assert parse_quantity("50 lbf/in").to("N/m").value == 50 * LBF / INCH
    assert str(parse_quantity("2 N*s/m")) == "2 N·s/m"


@pytest.mark.parametrize("text, message", [
    ("1e400 kg", "decimal exponent beyond"),
    ("1e-400 kg", "decimal exponent beyond"),
    ("x kg", "expected a quantity such as"),
    ("2 kgg", "expected a quantity such as"),
])
def test_parse_quantity_refuses(text, message):
    with pytest.raises(UnitError, match=message):
        parse_quantity(text)


@pytest.mark.parametrize("unit, message", [
    (5, "a unit must be a string"),
    ("", "expected a unit of 1 to 60"),
    ("m" * 61, "expected a unit of 1 to 60"),
    ("kg; import os", "unknown unit"),
    ("lbz/in", "'lbz' is not a unit .pounds force are lbf"),
    ("furlongz", "unknown unit 'furlongz'"),
    ("N/", r"unknown unit 'N/'$"),          # pint's syntax error carries no arguments
    ("lbf/in/", r"unknown unit 'lbf/in/'$"),
])
def test_parse_unit_refuses(unit, message):
    with pytest.raises(UnitError, match=message):
        parse_unit(unit)


def test_split_quantity_needs_text():
    with pytest.raises(UnitError, match="a quantity must be a string"):
        split_quantity(2)


def test_conversion_between_kinds_is_refused():
    with pytest.raises(UnitError, match=r"cannot convert m \(a length\) to s \(a time\)"):
        conversion_factor("m", "s")
    with pytest.raises(UnitError, match="a stiffness"):
        conversion_factor("lb/in", "N/m")      # lb is a pound of mass: lb/in is not a stiffness


def test_dimensions_and_names():
    assert same_dimension("Hz", "rad/s") and not same_dimension("m", "s")
    assert dimension_name("N·m·s/rad") == "a torsional damping coefficient"
    assert dimension_name("K") == "the dimension [temperature]"
    assert dimension_key("lbf/in") == dimension_key("N/m")
    assert is_cycle_frequency("Hz") and is_cycle_frequency("rpm")
    assert not is_cycle_frequency("rad/s")
    assert length_unit(["kg", "N/mm"]) == "mm" and length_unit(["kg"]) is None


def test_dimension_of_formulas():
    """Dimensional analysis: ωn = √(k/m) is a frequency, c_c = 2√(km) a damping, X = F0/k a length."""
    k, m, F0, w = sp.symbols("k m F_0 omega", positive=True)
    units = {k: "lbf/in", m: "lb", F0: "lbf", w: "rad/s"}
    assert dimension_of(sp.sqrt(k / m), units) == parse_unit("1/s").dimensionality
    assert dimension_of(2 * sp.sqrt(k * m), units) == parse_unit("N*s/m").dimensionality
    assert dimension_of(F0 / k * sp.sin(w * t), units) == parse_unit("m").dimensionality
    assert dimension_of(sp.Derivative(sp.Function("x")(t), t), {}) == \
        parse_unit("1/s").dimensionality


@pytest.mark.parametrize("expr, message", [
    ("k + m", "the terms k and m have different units"),
    ("sin(k)", "the argument k of sin is a stiffness"),
    ("k**m", "raises a dimensioned quantity to a power"),
])
def test_dimension_of_refuses(expr, message):
    k, m = sp.symbols("k m", positive=True)
    with pytest.raises(UnitError, match=message):
        dimension_of(sp.sympify(expr, locals={"k": k, "m": m}), {k: "N/m", m: "kg"})


@pytest.mark.parametrize("units, name", [
    (["kg", "N/m"], "SI"),
    (["lbf/in", "lb"], "inch-pound-second"),
    (["lbf", "in/s^2"], "inch-pound-second"),
    (["psi"], "inch-pound-second"),
    (["slug", "lbf/ft"], "foot-pound-second"),
    ([], "SI"),
])
def test_system_for(units, name):
    assert system_for(units).name == name


def test_coherent_units():
    si, ips = SYSTEMS["SI"], SYSTEMS["inch-pound-second"]
    assert coherent_unit("lbf·s/in", si) == "N*s/m"
    assert coherent_unit("N·s/m", ips) == "lbf*s/in"
    assert coherent_unit("kg", ips) == "lbf*s^2/in"
    assert coherent_unit("m^3", si) == "(m)^(3)"
    with pytest.raises(UnitError, match="no unit of SI for the dimension .temperature"):
        coherent_unit("K", si)


def test_approximation_text_and_latex():
    fn = approximation(5 / sp.pi, "Hz")
    assert fn.text() == "≈ 1.59155 Hz"
    assert fn.latex() == r"\approx 1.59155\,\mathrm{Hz}"
    assert abs(float(fn.value) - 5 / 3.141592653589793) < 5e-6
    assert approximation(sp.Rational(1, 10), "m").text() == "= 0.1 m"
    assert approximation(5 / sp.pi, "Hz", digits=3).text() == "≈ 1.59 Hz"
    phase = approximation(sp.atan(sp.Rational(8, 15)), "rad", angle=True)
    assert phase.text() == "≈ 0.489957 rad (28.0725°)"
    assert phase.latex().endswith(r"(28.0725^{\circ})")


def test_decimal_of_rounds_every_number():
    response = (-43 * sp.sqrt(21) * sp.sin(2 * sp.sqrt(21) * t) / 7140
                + 4 * sp.cos(2 * sp.sqrt(21) * t) / 85) * sp.exp(-4 * t)
    decimal = decimal_of(response, 6)
    floats = decimal.atoms(sp.Float)
    assert {str(abs(f)) for f in floats} == {"0.0275981", "9.16515", "0.0470588"}
    exact = sp.lambdify(t, response)
    approx = sp.lambdify(t, decimal)
    for when in (0.0, 0.1, 0.37):
        assert abs(exact(when) - approx(when)) < 1e-6
    assert decimal_of(-4 + 2 * sp.sqrt(21) * sp.I) == -4 + sp.Float("9.16515", "") * sp.I
    assert as_written(sp.Rational(38609, 100)) == sp.Float("386.09", "")
    assert as_written(sp.Rational(1, 3)) == sp.Rational(1, 3)


# --------------------------------------------------------------------------- check with units

OMEGA_N = sp.sqrt(613)          # 24.7588 rad/s, that is 3.94049 Hz


@pytest.mark.parametrize("answer, equivalent, diagnosis", [
    ("24.76 rad/s", True, None),
    ("3.94 Hz", True, None),                 # converted: 3.94 Hz = 24.756 rad/s
    ("0.02476 krad/s", True, None),
    ("3.941 Hz", False, None),               # 3.94049 is outside 3.941 ± 0.0005
    ("24.76 Hz", False, "Hz for rad/s"),
    ("3.94 rad/s", False, "Hz for rad/s"),
    ("3.94", False, "Hz for rad/s"),
    ("24.76", False, "missing unit"),
    ("155.6 rad/s", False, "2pi factor"),
    ("24.76 m", False, "unit"),
])
def test_check_a_frequency_with_units(answer, equivalent, diagnosis):
    verdict = check(answer, OMEGA_N, unit="rad/s")
    assert verdict.equivalent is equivalent
    assert verdict.diagnosis == diagnosis


@pytest.mark.parametrize("answer, equivalent, diagnosis", [
    ("0.49 rad", True, None),
    ("28.07 deg", True, None),
    ("28.07°", True, None),
    ("28.07 rad", False, "degrees for radians"),
    ("0.49 deg", False, "degrees for radians"),
    ("28.07", False, "degrees for radians"),
    ("0.49", False, "missing unit"),
])
def test_check_an_angle_with_units(answer, equivalent, diagnosis):
    verdict = check(answer, sp.atan(sp.Rational(8, 15)), unit="rad")
    assert verdict.equivalent is equivalent
    assert verdict.diagnosis == diagnosis


@pytest.mark.parametrize("answer, equivalent, diagnosis", [
    ("0.1 m", True, None), ("100 mm", True, None), ("3.94 in", True, None),
    ("0.1 mm", False, "unit"), ("0.1 s", False, "unit"),
])
def test_check_against_a_reference_written_with_its_unit(answer, equivalent, diagnosis):
    verdict = check(answer, "0.1 m")
    assert (verdict.equivalent, verdict.diagnosis) == (equivalent, diagnosis)


def test_check_with_units_explains():
    assert "converted to Hz" in check("3.94 Hz", OMEGA_N, unit="rad/s").explanation
    wrong = check("3.94", OMEGA_N, unit="rad/s")
    assert "1 Hz = 2π rad/s" in wrong.explanation and "24.76 rad/s" in wrong.explanation


def test_a_symbolic_answer_is_checked_as_usual_with_a_unit():
    k, m = sp.symbols("k m", positive=True)
    assert check("sqrt(k/m)", sp.sqrt(k / m), unit="rad/s").equivalent
    assert check("sqrt(m/k)", sp.sqrt(k / m), unit="rad/s").diagnosis != "missing unit"


def test_check_unit_must_be_a_unit():
    with pytest.raises(SymvibTypeError, match="unit must be a string"):
        check("3.94 Hz", OMEGA_N, unit=5)
    with pytest.raises(UnitError, match="unknown unit 'hertzz'"):
        check("3.94 Hz", OMEGA_N, unit="hertzz")


def test_command_check_with_a_unit():
    text, status = _run_check_command("3.94 Hz", "sqrt(613)", unit="rad/s")
    assert status == 0 and "converted to Hz" in text
    text, status = _run_check_command("3.94", "sqrt(613)", unit="rad/s")
    assert status == 1 and "hertz and radians per second are confused" in text


def test_command_check_takes_the_unit_of_a_model_quantity():
    """harmonic: ωn = 10 rad/s = 1.59155 Hz; X = 0.1 m."""
    assert _run_check_command("1.59 Hz", None, model_path="harmonic",
                              quantity="natural_frequency")[1] == 0
    text, status = _run_check_command("1.59 rad/s", None, model_path="harmonic",
                                      quantity="natural_frequency")
    assert status == 1 and "the answer is 10 rad/s" in text
    assert _run_check_command("100 mm", None, model_path="harmonic",
                              quantity="steady_state_amplitude")[1] == 0
    assert _run_check_command("10", None, model_path="harmonic",
                              quantity="natural_frequency")[1] == 0      # no unit: as before


def test_command_line_check_unit_option(capsys):
    """``symvib check --unit``, through main() (tests/test_cli.py runs the real process)."""
    status = main(["check", "24.76 Hz", "sqrt(613)", "--unit", "rad/s", "--format", "json"])
    out, err = capsys.readouterr()
    assert status == 1, err
    assert '"diagnosis": "Hz for rad/s"' in out
    status = main(["check", "3 Hz", "2", "--unit", "furlongz"])
    out, err = capsys.readouterr()
    assert status == 2 and err.count("\n") == 1 and "furlongz" in err and out == ""


def test_a_text_reference_is_a_quantity_only_beside_an_answer_with_a_unit():
    """'2 m' alone may be twice the mass: it is read as 2 metres only when the answer has a
    unit too; a Quantity reference always has its unit."""
    assert check("2*m", "2 m").equivalent                     # the mass m, as before
    assert check("200 cm", "2 m").equivalent                  # lengths, converted
    assert check("2", parse_quantity("2 m")).diagnosis == "missing unit"
    assert check("6.56 ft", parse_quantity("2 m")).equivalent
