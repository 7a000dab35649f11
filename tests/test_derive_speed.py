"""What makes ``derive`` fast without proving less (issue 17): the dsolve cross-check on
request, the equilibria and an MDOF model's modal analysis computed once per process, the
static balance of the first degree solved without sympy.solve, relations printed without
being evaluated, a ``symvib derive`` that loads neither the checker nor pint."""

import subprocess
import sys

import pytest
import sympy as sp

from symvib import MDOF, SDOF, DampingCase, Force, FreeBody, coordinate, derive, free, models, t
from symvib import energy, omega, spring, weight
from symvib._memo import Memo
from symvib.cli import main
from symvib.errors import NoEquilibriumError, SymvibTypeError, UnitError, VerificationError
from symvib.latex import relation_latex, relation_text
from symvib.unit_names import check_unit, system_of
from symvib.units import parse_unit

m, c, k = models.m, models.c, models.k
x = models.x
START = sp.Rational(1, 100)


def responses(derivation):
    return [s for s in derivation if s.title.startswith("Free response")]


def test_each_response_of_the_default_derivation_is_proved_in_its_step():
    """Without the cross-check each response still satisfies m x'' + c x' + k x = 0 and the
    initial conditions, substituted and simplified here, and its step says so (not dsolve)."""
    found = responses(derive(models.damped(), x0=START, v0=0))
    assert [s.title.split(",")[1].split("(")[0].strip() for s in found] == [
        "underdamped", "critically damped", "overdamped"]
    for step, damping in zip(found, [c, 2 * sp.sqrt(k * m), c]):    # ζ = 1: c = c_c
        response = step.relation.rhs
        residual = m * response.diff(t, 2) + damping * response.diff(t) + k * response
        assert sp.simplify(residual) == 0
        assert sp.simplify(response.subs(t, 0)) == START
        assert sp.simplify(response.diff(t).subs(t, 0)) == 0
        assert step.justification.endswith("checked in the equation of motion and the "
                                           "initial conditions.")
        assert "dsolve" not in step.justification


@pytest.mark.slow
def test_the_cross_check_compares_each_response_with_dsolve_and_says_so():
    """cross_check=True: the same responses, each also sympy.dsolve's (compared here too)."""
    plain = derive(models.damped(), x0=START, v0=0)
    checked = derive(models.damped(), x0=START, v0=0, cross_check=True)
    assert [s.relation for s in checked] == [s.relation for s in plain]
    cases = [DampingCase.UNDERDAMPED, DampingCase.CRITICALLY_DAMPED, DampingCase.OVERDAMPED]
    for step, case in zip(responses(checked), cases):
        theirs = SDOF(m, c, k).free_response(START, 0, case=case, method="dsolve").rhs
        assert sp.simplify(step.relation.rhs - theirs) == 0
        assert step.justification.endswith("initial conditions, and against dsolve.")


def test_an_unstable_model_is_cross_checked_too():
    """The growing response of k < 0 against dsolve: e^{2t}/2 + e^{-2t}/2 for x'' - 4x = 0."""
    d = derive(SDOF(1, 0, -4), x0=1, v0=0, cross_check=True)
    (step,) = responses(d)
    assert sp.simplify(step.relation.rhs - (sp.exp(2 * t) + sp.exp(-2 * t)) / 2) == 0
    assert step.justification.endswith("and against dsolve.")


@pytest.mark.parametrize("model, what", [(SDOF(1, 3, 1), "overdamped"),
                                         (SDOF(1, 0, -4), "unstable model")])
def test_a_disagreement_with_dsolve_is_not_returned(monkeypatch, model, what):
    """A dsolve route that differs from the characteristic one stops the derivation."""
    right = free._characteristic
    monkeypatch.setattr(free, "_verify", lambda *args: None)
    monkeypatch.setattr(free, "_dsolve", lambda model, x0, v0, case:
                        right(model, x0, v0, case, "standard") + sp.exp(-t) / 10**9)
    with pytest.raises(VerificationError, match=f"{what}: the characteristic and dsolve "
                                                "routes differ"):
        derive(model, x0=1, v0=0, cross_check=True)


def test_cross_check_is_true_or_false():
    with pytest.raises(SymvibTypeError, match="cross_check must be True or False, got 'yes'"):
        derive(SDOF(1, 3, 1), cross_check="yes")


def test_the_command_cross_checks_on_request(capsys):
    """symvib derive --cross-check: the steps say dsolve agreed; without it, they do not."""
    for option, said in ((), False), (("--cross-check",), True):
        assert main(["derive", "harmonic", "--x0", "1/100", "--v0", "0", *option]) == 0
        out = capsys.readouterr().out
        assert ("against dsolve" in out) is said
        assert "initial conditions" in out


@pytest.mark.slow
def test_the_derive_command_does_not_load_the_checker():
    """symvib derive never imports the checker, so it starts no worker process."""
    program = ("import sys; from symvib import cli; cli.main(['derive', 'damped', '-o', "
               "'/dev/null']); print(sorted(m for m in sys.modules if m in ("
               "'symvib.checking.checker', 'symvib.checking.sandbox', 'pint')))")
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True,
                          check=True, timeout=300)
    assert done.stdout.strip() == "[]"          # nor pint: damped.toml's units are SI


def test_check_quantities_are_read_when_the_option_is_given(capsys):
    """--quantity's choices come from the checker, loaded only then: a wrong one is named."""
    with pytest.raises(SystemExit) as exit_:
        main(["check", "1", "--model", "damped", "--quantity", "omega"])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "invalid choice: 'omega'" in err and "'natural_frequency'" in err


# --- the equilibria, solved once per process -------------------------------------------


def spring_pendulum(name: str) -> FreeBody:
    m_, g, l, k_, a = sp.symbols("m g l k a", positive=True)
    q = coordinate(name, angular=True)
    return FreeBody(m_ * l**2, q, [-m_ * g * l * sp.sin(q),
                                   -k_ * a**2 * sp.sin(q) * sp.cos(q)])


def test_a_balance_solved_again_gives_the_same_roots_and_errors(monkeypatch):
    """The second time, the stored answer: the roots, or the same error, in the caller's
    coordinate (a balance in phi is not reported in theta)."""
    monkeypatch.setattr(energy, "_SOLVED", Memo(energy._SOLVED.size))
    m_, g, l = sp.symbols("m g l", positive=True)
    theta = coordinate("theta", angular=True)
    pendulum = FreeBody(m_ * l**2, theta, [-m_ * g * l * sp.sin(theta)])
    assert pendulum.equilibria() == [0, sp.pi]
    assert pendulum.equilibria() == [0, sp.pi]
    assert len(energy._SOLVED) == 1
    for name in ("theta", "phi", "theta"):
        with pytest.raises(NoEquilibriumError,
                           match=rf"for a\*\*2\*k\*cos\({name}\(t\)\) \+ g\*l\*m = 0 in one "
                                 r"period Interval.Lopen\(-pi, pi\), they depend on whether"):
            spring_pendulum(name).equilibria()
    assert len(energy._SOLVED) == 3


def test_the_store_is_bounded(monkeypatch):
    """Past its size the store starts again, so that a long session does not grow it."""
    monkeypatch.setattr(energy, "_SOLVED", Memo(2))
    u = coordinate("u")
    for n in range(1, 4):
        assert FreeBody(1, u, [-u + n]).equilibria() == [n]
    assert len(energy._SOLVED) == 1


def test_pendulum_spring_derives_the_same_the_second_time():
    first, second = derive(models.pendulum_spring()), derive(models.pendulum_spring())
    assert [s.relation for s in first] == [s.relation for s in second]
    equilibria = next(s for s in first if s.title == "Equilibria")
    assert equilibria.relation == sp.Eq(sp.Symbol("theta_e"), 0)


# --- the static balance of the first degree ---------------------------------------------


def test_a_static_balance_of_the_first_degree_is_solved_as_solve_would():
    """k Δ = m g + F: Δ = (m g + F)/k; with the root against Δ's sign, no solution (solve
    drops a root that contradicts the unknown's assumptions)."""
    m_, g, k_, F, d = sp.symbols("m g k F Delta", positive=True)
    q = coordinate("x")
    body = FreeBody(m_, q, [weight(m_, g), Force("load", F), spring(k_, q, offset=d)])
    ((unknown, value),) = body.static_equilibrium().items()
    assert unknown == d and sp.simplify(value - (m_ * g + F) / k_) == 0
    lifted = FreeBody(m_, q, [Force("lift", -m_ * g), spring(k_, q, offset=d)])
    with pytest.raises(NoEquilibriumError, match="has no real solution for Delta"):
        lifted.static_equilibrium()


# --- units without pint -----------------------------------------------------------------


@pytest.mark.parametrize("unit", ["kg", "N/m", "N·s/m", "m/s²", "rad/s", "kg·m²", "kN/m", "t",
                                  "m⁴", "Pa", "Hz", "kg m^2", "m s^-2", "N*s/m", "GPa", "J/s",
                                  "lbf/in", "slug", "kg/N/m/s/m/m"])
def test_a_unit_recognized_without_pint_is_one_pint_reads(unit):
    assert check_unit(unit) == unit
    parse_unit(unit)                                  # pint agrees: no UnitError


@pytest.mark.parametrize("unit", ["lbz/in", "kgs", "", "m" * 61, "sm/s", "kg m^^2"])
def test_a_unit_pint_refuses_is_refused(unit):
    with pytest.raises(UnitError):
        parse_unit(unit)
    with pytest.raises(UnitError):
        check_unit(unit)


def test_the_unit_system_of_si_units_and_of_us_ones():
    assert system_of(["kg", "N·s/m", "m/s²"]).name == "SI"
    assert system_of(["kg", "lbf/in"]).name == "inch-pound-second"


# --- printing relations as written ------------------------------------------------------


def test_a_relation_is_printed_as_written_not_decided():
    """display() keeps a relation unevaluated: x = x stays a relation (it printed "True"),
    and a tuple of them too."""
    same = sp.Eq(x, x, evaluate=False)
    assert relation_text(same) == "x = x"
    assert relation_latex(sp.Tuple(same, sp.Eq(x.diff(t), 0, evaluate=False))) == \
        r"\left( x = x, \  \dot{x} = 0\right)"


# --- the modal analysis, the steady state and the receptance, once per model ------------


def test_an_mdof_model_is_analysed_once_and_answers_alike():
    """An equal model (built again) gets the stored modal analysis, steady state and
    receptance; another model its own."""
    first, again = models.quarter_car().mdof(), models.quarter_car().mdof()
    assert first == again and first is not again
    for name in ("modal", "steady_state", "frf"):
        assert getattr(first, name)() is getattr(again, name)()
    other = MDOF([[1, 0], [0, 1]], None, [[2, -1], [-1, 1]], forcing=[sp.sin(3 * t), 0])
    H = other.frf()
    assert H is not first.frf()
    Z = sp.Matrix([[2 - omega**2, -1], [-1, 1 - omega**2]])
    assert sp.simplify(H - Z.inv()) == sp.zeros(2, 2)               # worked here by hand
    steady = other.steady_state()
    assert [sp.nsimplify(a) for a in steady.amplitudes] == [sp.Rational(8, 55),
                                                              sp.Rational(1, 55)]
