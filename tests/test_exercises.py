"""Randomized exercises: each student's numbers, answers checked by hand, sheets, keys, grading."""

import csv
import math
import subprocess
import sys
from decimal import Decimal
from pathlib import Path

import pytest
import sympy as sp

import symvib
from symvib import exercises
from symvib.checking.candidate import read_text
from symvib.cli import _read_key, main
from symvib.errors import ParseError, SymvibTypeError, VerificationError
from symvib.exercises import Parameter, Part, Template, template

if sys.version_info >= (3, 11):
    import tomllib
else:                                   # pragma: no cover
    import tomli as tomllib

G = sp.Rational("9.81")
STUDENTS = [f"s{i:03d}" for i in range(1, 9)] + ["anna.k", "42"]
pi, sqrt = sp.pi, sp.sqrt


def si(tpl, student, seed=exercises.DEFAULT_SEED):
    """The drawn numbers in SI units, exact."""
    return tpl.parameters_si(student, seed=seed)


def floats(tpl, student):
    return {k: float(v) for k, v in si(tpl, student).items()}


def same(got: dict, expected: dict):
    """Equal to 45 of 60 digits: the hand formula and symvib's derivation agree exactly."""
    assert set(got) == set(expected)
    for name, value in expected.items():
        difference = sp.N(got[name] - value, 60)
        assert abs(difference) <= sp.Float("1e-45") * abs(sp.N(value, 60)), (name, got[name],
                                                                               value)


def ratio(v, mass="m", omega=None):
    return (v["omega"] if omega is None else omega) / sqrt(v["k"] / v[mass])


# --------------------------------------------------------------------------- the answers, by hand

@pytest.mark.parametrize("student", STUDENTS)
def test_harmonic_motion_by_hand(student):
    """Eqs. 1-4: x = A sin ωt, ẋ_max = A ω, ẍ_max = A ω², τ = 1/f."""
    tpl = template("harmonic_motion")
    v = si(tpl, student)
    w = 2 * pi * v["f"]
    same(tpl.answers(student), {"tau": 1 / v["f"], "v_max": v["A"] * w,
                                "a_max": v["A"] * w ** 2})


@pytest.mark.parametrize("student", STUDENTS)
def test_natural_frequency_by_hand(student):
    """Eqs. 7, 11, 12: ωn = sqrt(k/m), τn = 2π/ωn, fn = ωn/(2π)."""
    tpl = template("natural_frequency")
    v = si(tpl, student)
    wn = sqrt(v["k"] / v["m"])
    same(tpl.answers(student), {"omega_n": wn, "f_n": wn / (2 * pi), "tau_n": 2 * pi / wn})


@pytest.mark.parametrize("student", STUDENTS)
def test_static_deflection_by_hand(student):
    """Eq. 13: fn = sqrt(g/Δ)/(2π)."""
    tpl = template("static_deflection")
    v = si(tpl, student)
    wn = sqrt(G / v["delta"])
    same(tpl.answers(student), {"f_n": wn / (2 * pi), "omega_n": wn})


@pytest.mark.parametrize("student", STUDENTS)
def test_damped_free_vibration_by_hand(student):
    """c_c = 2 sqrt(km), ζ = c/c_c, ωd = ωn sqrt(1 - ζ²) (Eqs. 22, 23, 25)."""
    tpl = template("damped_free_vibration")
    v = si(tpl, student)
    cc = 2 * sqrt(v["k"] * v["m"])
    z = v["c"] / cc
    wd = sqrt(v["k"] / v["m"]) * sqrt(1 - z ** 2)
    assert 0.02 <= z <= 0.5
    same(tpl.answers(student), {"c_c": cc, "zeta": z, "omega_d": wd, "tau_d": 2 * pi / wd})


@pytest.mark.parametrize("student", STUDENTS)
def test_logarithmic_decrement_by_hand(student):
    """δ = ln(x1/x_{n+1})/n, ζ = δ/sqrt(4π² + δ²), c = ζ c_c."""
    tpl = template("logarithmic_decrement")
    v = si(tpl, student)
    delta = sp.log(v["x_1"] / v["x_n"]) / v["n"]
    z = delta / sqrt(4 * pi ** 2 + delta ** 2)
    assert v["x_n"] < v["x_1"]
    same(tpl.answers(student), {"delta": delta, "zeta": z,
                                "c": 2 * z * sqrt(v["k"] * v["m"])})


@pytest.mark.parametrize("student", STUDENTS)
def test_forced_response_by_hand(student):
    """Eqs. 35-36: X = (F0/k)/sqrt((1 - r²)² + (2ζr)²), φ = atan2(2ζr, 1 - r²);
    at r = 1, X = F0/(2ζk)."""
    tpl = template("forced_response")
    v = si(tpl, student)
    r, z, static = ratio(v), v["zeta"], v["F_0"] / v["k"]
    X = static / sqrt((1 - r ** 2) ** 2 + (2 * z * r) ** 2)
    same(tpl.answers(student), {"X": 1000 * X, "phi": sp.atan2(2 * z * r, 1 - r ** 2),
                                "X_res": 1000 * static / (2 * z)})


@pytest.mark.parametrize("student", STUDENTS)
def test_rotating_unbalance_by_hand(student):
    """Eq. 40: M X/(m0 e) = r²/sqrt((1 - r²)² + (2ζr)²), which tends to 1."""
    tpl = template("rotating_unbalance")
    v = si(tpl, student)
    r, z = ratio(v, "M", omega=2 * pi * v["N"] / 60), v["zeta"]
    high = v["m_0"] * v["e"] / v["M"]
    X = high * r ** 2 / sqrt((1 - r ** 2) ** 2 + (2 * z * r) ** 2)
    same(tpl.answers(student), {"X": 1000 * X, "X_inf": 1000 * high})


@pytest.mark.parametrize("student", STUDENTS)
def test_base_excitation_by_hand(student):
    """X/Y = sqrt(1 + (2ζr)²)/sqrt((1 - r²)² + (2ζr)²)."""
    tpl = template("base_excitation")
    v = si(tpl, student)
    r, z = ratio(v), v["zeta"]
    TR = sqrt(1 + (2 * z * r) ** 2) / sqrt((1 - r ** 2) ** 2 + (2 * z * r) ** 2)
    same(tpl.answers(student), {"T_R": TR, "X": 1000 * TR * v["Y"]})


@pytest.mark.parametrize("student", STUDENTS)
def test_pendulum_by_hand(student):
    """ωn = sqrt(g/l), τ = 2π sqrt(l/g)."""
    tpl = template("pendulum")
    v = si(tpl, student)
    same(tpl.answers(student), {"omega_n": sqrt(G / v["l"]), "tau_n": 2 * pi * sqrt(v["l"] / G)})


@pytest.mark.parametrize("student", STUDENTS)
def test_equivalent_springs_by_hand(student):
    """k_eq = k1 k2/(k1 + k2) + k3."""
    tpl = template("equivalent_springs")
    v = si(tpl, student)
    k = v["k_1"] * v["k_2"] / (v["k_1"] + v["k_2"]) + v["k_3"]
    assert tpl.answers(student)["k_eq"] == k / 1000            # rational: exactly
    same(tpl.answers(student), {"k_eq": k / 1000, "omega_n": sqrt(k / v["m"])})


@pytest.mark.parametrize("student", STUDENTS)
def test_cantilever_by_hand(student):
    """k = 3EI/l³ with I = bh³/12, E = 200 GPa; ωn = sqrt(k/m)."""
    tpl = template("cantilever")
    v = si(tpl, student)
    k = 3 * 200 * 10 ** 9 * (v["b"] * v["h"] ** 3 / 12) / v["l"] ** 3
    assert v["h"] < v["b"]
    same(tpl.answers(student), {"k": k / 1000, "omega_n": sqrt(k / v["m"])})


def coulomb_by_hand(m, k, mu, x0):
    """Half cycle by half cycle: from rest at x the mass swings to 2 b sign(x) - x."""
    band = mu * m * G / k
    x, n = x0, 0
    while abs(x) > band:
        x = 2 * band * sp.sign(x) - x
        n += 1
    return {"decay": 4 * band * 1000, "n": n, "x_rest": 1000 * x,
            "t_stop": n * pi / sqrt(k / m)}


@pytest.mark.parametrize("student", STUDENTS)
def test_coulomb_friction_by_hand(student):
    """Dry friction: 4F/k lost per cycle, rest within |x| <= F/k, each half cycle π/ωn."""
    tpl = template("coulomb_friction")
    v = si(tpl, student)
    answers = tpl.answers(student)
    assert answers["n"].is_Integer and answers["n"] >= 1
    same(answers, coulomb_by_hand(v["m"], v["k"], v["mu"], v["x_0"]))


@pytest.mark.parametrize("student", STUDENTS)
def test_two_dof_by_hand(student):
    """det(K - λM) = m1 m2 λ² - (m1 k2 + m2 (k1 + k2)) λ + k1 k2 = 0, ω = sqrt(λ)."""
    tpl = template("two_dof")
    v = si(tpl, student)
    m1, m2, k1, k2 = v["m_1"], v["m_2"], v["k_1"], v["k_2"]
    b, c = m1 * k2 + m2 * (k1 + k2), k1 * k2
    root = sqrt(b ** 2 - 4 * m1 * m2 * c)
    same(tpl.answers(student), {"omega_1": sqrt((b - root) / (2 * m1 * m2)),
                                "omega_2": sqrt((b + root) / (2 * m1 * m2))})


def test_the_cached_derivations_are_the_models_own():
    """The steady states derived once and evaluated agree with a model built on the numbers."""
    tpl = template("forced_response")
    v = si(tpl, "s001")
    c = 2 * v["zeta"] * sqrt(v["k"] * v["m"])
    model = symvib.SDOF(v["m"], c, v["k"], forcing=v["F_0"] * sp.sin(v["omega"] * symvib.t))
    steady = model.steady_state()
    answers = tpl.answers("s001")
    assert sp.simplify(answers["X"] - 1000 * steady.amplitude) == 0
    same({"phi": answers["phi"]}, {"phi": steady.phase})
    base = template("base_excitation")
    v = si(base, "s001")
    c = 2 * v["zeta"] * sqrt(v["k"] * v["m"])
    motion = symvib.BaseExcitation(v["m"], c, v["k"], v["Y"], v["omega"]).absolute_motion()
    assert sp.simplify(base.answers("s001")["X"] - 1000 * motion.amplitude) == 0


def test_every_template_has_a_hand_check_here():
    tested = {name[len("test_"):-len("_by_hand")] for name in globals()
              if name.startswith("test_") and name.endswith("_by_hand")}
    assert tested == set(exercises.template_names())
    assert len(tested) >= 10


def test_the_answers_are_exact():
    """No float creeps in: every answer is an exact SymPy number (rationals, radicals, π, log)."""
    for tpl in exercises.TEMPLATES.values():
        for value in tpl.answers("s001").values():
            assert not value.atoms(sp.Float), (tpl.name, value)


# --------------------------------------------------------------------------- the draws

@pytest.mark.parametrize("name", exercises.template_names())
def test_a_student_always_gets_the_same_numbers(name):
    tpl = template(name)
    assert tpl.parameters("s001") == tpl.parameters("s001")
    assert tpl.parameters(7) == tpl.parameters("7") == tpl.parameters(" 7 ")
    assert tpl.answers("s001") == tpl.answers("s001")
    assert tpl.question("s001") == tpl.question("s001")


@pytest.mark.parametrize("name", exercises.template_names())
def test_different_students_and_seeds_get_different_numbers(name):
    tpl = template(name)
    draws = {tuple(sorted(tpl.parameters(s).items())) for s in STUDENTS}
    assert len(draws) >= len(STUDENTS) - 2          # a one-number problem may repeat once
    assert tpl.parameters("s001") != tpl.parameters("s002")
    assert tpl.parameters("s001", seed="ME370-2027") != tpl.parameters("s001")


def _significant(value: sp.Rational) -> int:
    digits = Decimal(value.p) / Decimal(value.q)
    return len(digits.normalize().as_tuple().digits)


@pytest.mark.parametrize("name", exercises.template_names())
def test_the_numbers_stay_in_their_ranges_and_are_round(name):
    tpl = template(name)
    for i in range(60):
        values = tpl.parameters(f"range-{i}")
        for p in tpl.givens:
            value = values[p.name]
            assert p.low <= Decimal(value.p) / Decimal(value.q) <= p.high, (p.name, value)
            if p.step is None:
                assert _significant(value) <= p.digits, (p.name, value)
            else:
                assert (value / sp.Rational(str(p.step))).is_Integer
        si_values = tpl.parameters_si(f"range-{i}")
        assert tpl.admissible is None or tpl.admissible(si_values)


@pytest.mark.parametrize("name", ["forced_response", "base_excitation", "rotating_unbalance"])
def test_no_draw_sits_at_resonance(name):
    tpl = template(name)
    for i in range(60):
        v = floats(tpl, f"r-{i}")
        mass = "M" if "M" in v else "m"
        omega = 2 * math.pi * v["N"] / 60 if "N" in v else v["omega"]
        r = omega / math.sqrt(v["k"] / v[mass])
        assert 0.3 <= r <= 3 and abs(r - 1) >= 0.1


def test_damping_ratios_are_physical():
    for i in range(60):
        for name in ("forced_response", "base_excitation", "rotating_unbalance"):
            assert 0.02 <= floats(template(name), f"z-{i}")["zeta"] <= 0.5


def test_the_coulomb_count_is_never_ambiguous():
    tpl = template("coulomb_friction")
    for i in range(60):
        v = floats(tpl, f"c-{i}")
        band = v["mu"] * v["m"] * 9.81 / v["k"]
        count = (v["x_0"] - band) / (2 * band)
        assert 1 <= count <= 20 and 0.1 <= count % 1 <= 0.9


def test_parameter_draws_round_to_significant_figures_or_steps():
    p = Parameter("m", "the mass", 1, 20, "kg")
    assert p.draw(0.0) == 1 and p.draw(0.999999999) == 20
    assert p.draw(0.5) == 10             # 1 + 0.5 * 19 = 10.5: 2 figures, half to even
    assert p.draw(0.55) == 11            # 11.45 -> 11
    assert p.draw(0.1) == sp.Rational(29, 10)   # 2.9
    whole = Parameter("n", "cycles", 2, 8, step=1)
    assert {whole.draw(u / 100) for u in range(100)} == set(range(2, 9))
    assert Parameter("z", "ratio", "0.02", "0.5").draw(0.1) == sp.Rational("0.068")


# --------------------------------------------------------------------------- the text

def test_the_question_prints_numbers_units_and_answer_ids():
    tpl = template("natural_frequency")
    v = tpl.parameters("s001")
    text = tpl.question("s001")
    assert f"m = {exercises.number_text(v['m'])} kg" in text
    assert f"k = {exercises.number_text(v['k'])} kN/m" in text
    assert "ωₙ, in rad/s" in text and "[answer natural_frequency.omega_n]" in text
    latex = tpl.question("s001", format="latex")
    assert rf"$m = {exercises.number_text(v['m'])}\,\mathrm{{kg}}$" in latex
    assert r"$\omega_{n}$, in $\mathrm{rad/s}$" in latex
    assert r"\texttt{natural\_frequency.omega\_n}" in latex


def test_markdown_for_a_notebook_cell():
    markdown = template("harmonic_motion").question("s001", format="markdown")
    v = template("harmonic_motion").parameters("s001")
    assert markdown.startswith("**Harmonic motion**")
    assert rf"$A = {exercises.number_text(v['A'])}\,\mathrm{{mm}}$" in markdown
    assert r"- (b) the largest velocity $v_{\mathrm{max}}$, in $\mathrm{m/s}$ (answer " \
           "`harmonic_motion.v_max`)" in markdown


def test_statement_math_is_set_as_math():
    latex = template("forced_response").question("s001", format="latex")
    assert r"$x = X \sin(\omega t - \phi)$" in latex and "F_0 sin" not in latex
    assert "x = X sin(ωt − φ)" in template("forced_response").question("s001")


def test_number_text_is_plain_decimal():
    assert [exercises.number_text(v) for v in (sp.Rational(7, 200), 2500, sp.Rational(1, 2))] \
        == ["0.035", "2500", "0.5"]


def test_approximate_keeps_four_figures():
    assert exercises.approximate(sp.pi) == "3.142"
    assert exercises.approximate(sp.Rational(1, 3) * 10 ** -6) == "3.333e-07"
    assert exercises.approximate(0) == "0"


# --------------------------------------------------------------------------- checking

def test_check_accepts_the_students_own_answer_and_refuses_a_neighbours():
    tpl = template("pendulum")
    mine = tpl.answers("s001")["tau_n"]
    other = tpl.answers("s005")["tau_n"]
    assert abs(float(mine / other) - 1) > 0.02
    verdict = tpl.check("s001", "tau_n", exercises.approximate(mine))
    assert isinstance(verdict, symvib.Verdict) and verdict.equivalent
    assert not tpl.check("s001", "tau_n", exercises.approximate(other)).equivalent
    assert tpl.check("s001", "tau_n", str(mine)).method.startswith("exact")


def test_check_allows_one_percent():
    tpl = template("natural_frequency")
    wn = float(tpl.answers("s003")["omega_n"])
    assert tpl.check("s003", "omega_n", f"{wn * 1.008:.5g}").equivalent
    assert not tpl.check("s003", "omega_n", f"{wn * 1.02:.5g}").equivalent


@pytest.mark.parametrize("answer", [None, "", "  "])
def test_no_answer_yet_is_a_verdict_not_an_error(answer):
    verdict = template("pendulum").check("s001", "tau_n", answer)
    assert not verdict and verdict.method == "unanswered"
    assert verdict.explanation == ("No answer yet: type the period τₙ in s, as a number or an "
                                   "exact expression.")


def test_check_names_a_missing_part_and_an_unreadable_answer():
    tpl = template("pendulum")
    with pytest.raises(SymvibTypeError, match="no part 'omega'; its parts are omega_n, tau_n"):
        tpl.check("s001", "omega", "1")
    with pytest.raises(ParseError):
        tpl.check("s001", "omega_n", "import os")


# --------------------------------------------------------------------------- bad input

def test_unknown_template_lists_the_templates():
    with pytest.raises(SymvibTypeError, match="no exercise template 'pendullum'.*pendulum"):
        template("pendullum")


@pytest.mark.parametrize("student", ["", "   ", None, True, 1.5])
def test_a_student_id_must_be_text(student):
    with pytest.raises(SymvibTypeError, match="student id must be nonempty text"):
        template("pendulum").parameters(student)


def test_the_seed_must_be_text():
    with pytest.raises(SymvibTypeError, match="course seed must be text"):
        template("pendulum").parameters("s001", seed=3)


def test_question_format_is_text_latex_or_markdown():
    with pytest.raises(SymvibTypeError, match="format must be one of 'text', 'latex', 'markdown'"):
        template("pendulum").question("s001", format="html")


def test_parameter_ranges_are_checked():
    with pytest.raises(SymvibTypeError, match="low < high"):
        Parameter("m", "mass", 5, 5)
    with pytest.raises(SymvibTypeError, match="low > 0 for a logarithmic"):
        Parameter("m", "mass", 0, 5, log=True)
    with pytest.raises(SymvibTypeError, match="digits must be a whole number"):
        Parameter("m", "mass", 1, 5, digits=0)


def _toy(**changes):
    options = dict(name="toy", title="Toy", lesson="none", statement="A mass {m}.",
                   givens=(Parameter("m", "the mass", 1, 2, "kg"),),
                   parts=(Part("w", "the answer"),), solve=lambda v: {"w": v["m"]})
    return Template(**{**options, **changes})


def test_a_statement_may_name_only_its_parameters():
    with pytest.raises(SymvibTypeError, match="statement names 'k', not a parameter"):
        _toy(statement="A spring {k}.")


def test_ranges_that_admit_nothing_are_reported():
    with pytest.raises(VerificationError, match="no admissible draw in 500 attempts"):
        _toy(admissible=lambda v: False).parameters("s001")


def test_an_answer_that_is_not_a_number_is_a_defect():
    with pytest.raises(VerificationError, match="the answer w is m, not a finite real"):
        _toy(solve=lambda v: {"w": sp.Symbol("m")}).answers("s001")
    with pytest.raises(VerificationError, match="not a finite real number"):
        _toy(solve=lambda v: {"w": sp.sqrt(-v["m"])}).answers("s001")


def test_template_lists_are_checked():
    with pytest.raises(SymvibTypeError, match="at least one template"):
        exercises.sheet_latex("s001", [])
    with pytest.raises(SymvibTypeError, match="appears twice"):
        exercises.grading_key("s001", ["pendulum", "pendulum"])


def test_rosters_are_checked(tmp_path):
    with pytest.raises(SymvibTypeError, match="'s1' appears twice in the roster"):
        exercises.roster_ids(["s1", "s1"])
    with pytest.raises(SymvibTypeError, match="the roster has no students"):
        exercises.roster_ids([])
    with pytest.raises(SymvibTypeError, match="cannot read the roster"):
        exercises.read_roster(tmp_path / "none.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("id,name\ns1,Ann\n", encoding="utf-8")
    with pytest.raises(SymvibTypeError, match="needs a header row with a 'student' column"):
        exercises.read_roster(bad)
    bad.write_text("student,name\ns1,Ann\n,Bob\n", encoding="utf-8")
    with pytest.raises(SymvibTypeError, match="a row without a student id"):
        exercises.read_roster(bad)
    bad.write_text("student,name\ns1,Ann\ns1,Bob\n", encoding="utf-8")
    with pytest.raises(SymvibTypeError, match="'s1' appears twice in the roster"):
        exercises.read_roster(bad)
    bad.write_bytes(b"student\n\xff\xfe\n")
    with pytest.raises(SymvibTypeError, match="is not a CSV file"):
        exercises.read_roster(bad)


def test_read_roster_keeps_names_and_skips_blank_lines(tmp_path):
    path = tmp_path / "roster.csv"
    path.write_text("student,name\ns1,Ann Müller\n\ns2,\n", encoding="utf-8")
    assert exercises.read_roster(path) == {"s1": "Ann Müller", "s2": ""}


# --------------------------------------------------------------------------- keys and grading

def test_the_grading_key_holds_each_students_exact_answers():
    key = exercises.grading_key(["s001", "s002"])
    assert list(key) == list(exercises.question_ids())
    entry = key["two_dof.omega_1"]
    assert entry["tolerance"] == 0.01
    assert entry["students"]["s002"] == template("two_dof").answers("s002")["omega_1"]


def test_the_toml_key_reads_back_to_the_same_references(tmp_path):
    students = ["s001", "s002", "anna.k"]
    path = tmp_path / "key.toml"
    path.write_text(exercises.grading_key_toml(students), encoding="utf-8")
    read = _read_key(str(path))
    expected = exercises.grading_key(students)
    assert list(read) == list(expected)
    for question, entry in expected.items():
        for student, value in entry["students"].items():
            text = read[question]["students"][student]
            assert sp.simplify(read_text(text)[0] - value) == 0, (question, student, text)


def test_a_toml_students_table_is_checked(tmp_path):
    path = tmp_path / "key.toml"
    path.write_text('[questions.q]\nmodel = "damped"\n[questions.q.students]\ns1 = "1"\n',
                    encoding="utf-8")
    with pytest.raises(SymvibTypeError, match="beside it only tolerance = is allowed"):
        _read_key(str(path))
    path.write_text('[questions.q.students]\ns1 = true\n', encoding="utf-8")
    with pytest.raises(SymvibTypeError, match="must be text or a number"):
        _read_key(str(path))


def test_grade_refuses_a_bad_students_table_and_a_student_not_in_it():
    with pytest.raises(SymvibTypeError, match=r"\['students'\] must map student ids"):
        symvib.grade({"a": {"q": "1"}}, {"q": {"students": {}}}, workers=1)
    with pytest.raises(SymvibTypeError, match=r"\['students'\] must map student ids"):
        symvib.grade({"a": {"q": "1"}}, {"q": {"students": {"a": "1"}, "reference": "1"}},
                     workers=1)
    with pytest.raises(SymvibTypeError, match="none for student 'b'; make the key for the"):
        symvib.grade({"b": {"q": "1"}}, {"q": {"students": {"a": "1"}}}, workers=1)


def _answers(student, templates, factor=1):
    out = {}
    for name in templates:
        for part, value in template(name).answers(student).items():
            out[f"{name}.{part}"] = exercises.approximate(value * factor)
    return out


@pytest.mark.slow
def test_a_synthetic_class_is_graded_end_to_end(tmp_path):
    """The TOML key as `symvib grade` reads it: right answers accepted, wrong ones refused."""
    names = ["natural_frequency", "forced_response", "coulomb_friction", "two_dof"]
    students = ["s001", "s002", "s003"]
    path = tmp_path / "key.toml"
    path.write_text(exercises.grading_key_toml(students, names), encoding="utf-8")
    submissions = {"s001": _answers("s001", names),
                   "s002": _answers("s002", names, factor=sp.Rational(105, 100)),
                   # s003 copies s001's numbers: wrong for s003's own problem
                   "s003": _answers("s001", names)}
    report = symvib.grade(submissions, _read_key(str(path)), workers=1)
    questions = exercises.question_ids(names)
    assert report.score("s001") == len(questions)
    assert report.score("s002") == 0
    assert all(report["s002", q].status == "wrong" for q in questions)
    copied = [q for q in questions if report["s003", q].status == "right"]
    same = [f"{name}.{part}" for name in names for part, value in template(name).answers(
        "s001").items() if abs(float(value / template(name).answers("s003")[part]) - 1) < 0.01]
    assert copied == same and len(same) <= 1, copied     # only where the numbers agree
    assert report["s001", "two_dof.omega_1"].verdict.equivalent


# --------------------------------------------------------------------------- documents

def test_sheet_and_key_documents_have_a_section_per_problem_and_student():
    sheet = exercises.sheet_latex({"s001": "Ann & Bob_1", "s002": ""})
    assert sheet.count(r"\subsection*{") == 2 * len(exercises.TEMPLATES)
    assert sheet.count(r"\newpage") == 1 and r"Ann \& Bob\_1" in sheet
    key = exercises.answer_key_latex(["s001", "s002"], ["pendulum", "coulomb_friction"])
    n = template("coulomb_friction").answers("s002")["n"]
    assert f"$n = {n}$" in key
    tau = template("pendulum").answers("s001")["tau_n"]
    assert exercises.approximate(tau) in key


def test_sheet_text_numbers_the_problems():
    text = exercises.sheet_text("s001", ["pendulum", "two_dof"])
    assert "Problem 1. Simple pendulum" in text and "Problem 2. Two degrees" in text


def _compile(pdflatex, source: str, where: Path, stem: str) -> Path:
    (where / f"{stem}.tex").write_text(source, encoding="utf-8")
    done = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error",
                           "-no-shell-escape", f"{stem}.tex"], cwd=where,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:]
    return where / f"{stem}.pdf"


def test_the_sheet_and_the_answer_key_compile(pdflatex, tmp_path):
    roster = {"s001": "Ann Müller", "s002": "Zoë O'Brien", "42": ""}
    sheet = _compile(pdflatex, exercises.sheet_latex(roster), tmp_path, "sheet")
    key = _compile(pdflatex, exercises.answer_key_latex(roster), tmp_path, "key")
    assert sheet.stat().st_size > 10_000 and key.stat().st_size > 10_000


# --------------------------------------------------------------------------- the command

def test_exercises_list(capsys):
    assert main(["exercises", "list"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == len(exercises.TEMPLATES)
    assert out[-1].startswith("two_dof: Two degrees of freedom") and "two_dof.omega_2" in out[-1]


def test_exercises_sheet_on_standard_output(capsys):
    assert main(["exercises", "sheet", "--student", "s001", "--template", "pendulum"]) == 0
    assert capsys.readouterr().out.strip() == exercises.sheet_text("s001", ["pendulum"])
    assert main(["exercises", "sheet", "--student", "s001", "--template", "pendulum",
                 "--format", "latex", "--seed", "x"]) == 0
    assert capsys.readouterr().out == exercises.sheet_latex("s001", ["pendulum"], seed="x")


def test_exercises_key_and_answers_from_a_roster(tmp_path, capsys):
    roster = tmp_path / "roster.csv"
    roster.write_text("student,name\ns1,Ann\ns2,Bob\n", encoding="utf-8")
    key = tmp_path / "key.toml"
    assert main(["exercises", "key", "--roster", str(roster), "-o", str(key),
                 "--template", "two_dof"]) == 0
    data = tomllib.loads(key.read_text(encoding="utf-8"))
    assert set(data["questions"]["two_dof.omega_2"]["students"]) == {"s1", "s2"}
    tex = tmp_path / "answers.tex"
    assert main(["exercises", "answers", "--roster", str(roster), "-o", str(tex)]) == 0
    assert tex.read_text(encoding="utf-8").rstrip("\n") == \
        exercises.answer_key_latex({"s1": "Ann", "s2": "Bob"}).rstrip("\n")


def test_exercises_errors_are_one_line(capsys):
    assert main(["exercises", "sheet", "--student", "s1", "--template", "nope"]) == 2
    assert "no exercise template 'nope'" in capsys.readouterr().err


@pytest.mark.slow
def test_the_command_writes_a_pdf_and_grades_the_class(pdflatex, tmp_path, capsys,
                                                       monkeypatch):
    """As a teacher would, in the class's folder: roster -> sheets.pdf, key.toml -> symvib
    grade (the commands through main(), in this process; tests/test_cli.py runs a real one)."""
    roster = tmp_path / "roster.csv"
    roster.write_text("student\ns1\ns2\n", encoding="utf-8")
    monkeypatch.chdir(tmp_path)

    def run(*args):
        capsys.readouterr()
        status = main(list(args))
        out, err = capsys.readouterr()
        return subprocess.CompletedProcess(args, status, out, err)

    done = run("exercises", "sheet", "--roster", "roster.csv", "-o", "sheets.pdf")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "sheets.pdf").read_bytes().startswith(b"%PDF")
    names = ["pendulum", "equivalent_springs"]
    done = run("exercises", "key", "--roster", "roster.csv", "--template", names[0],
               "--template", names[1], "-o", "key.toml")
    assert done.returncode == 0, done.stderr
    questions = exercises.question_ids(names)
    with open(tmp_path / "answers.csv", "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["student", *questions])
        writer.writerow(["s1", *(_answers("s1", names)[q] for q in questions)])
        writer.writerow(["s2", *(_answers("s1", names)[q] for q in questions)])
    done = run("grade", "key.toml", "answers.csv", "--workers", "1")
    assert done.returncode == 0, done.stderr
    assert f"s1: {len(questions)}/{len(questions)}" in done.stdout
    assert f"s2: 0/{len(questions)}" in done.stdout
