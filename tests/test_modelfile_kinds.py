"""Model-file kinds for loads and dry friction: pulse, impulse, friction, support_motion,
each read, derived and checked against an independent answer (by hand or solve_ivp)."""

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from symvib import loads, support_motion, t
from symvib.cli import main
from symvib.errors import ModelFileError
from symvib.modelfile import read_model

HEAD = """
[model]
mass = "m"
[symbols]
m = { value = 5 }
c = { value = 10 }
k = { value = 2000 }
[[forces]]
kind = "spring"
stiffness = "k"
[[forces]]
kind = "damper"
coefficient = "c"
"""


def _step(derivation, start):
    found = [step for step in derivation if step.title.startswith(start)]
    assert found, f"no step {start!r} in {[s.title for s in derivation]}"
    return found[0]


def _numeric(expr):
    """A numpy function of t for a response holding Heaviside(t - a, 1) and Piecewise."""
    return sp.lambdify(t, expr, modules=[{"Heaviside": lambda z, h=1: np.heaviside(z, h)},
                                         "numpy"])


# --- pulses -------------------------------------------------------------------------------

PULSE = HEAD + """
[[forces]]
kind = "pulse"
shape = "rectangular"
amplitude = 100
duration = 0.1
delay = 0.05
"""


def test_a_rectangular_pulse_with_a_delay_agrees_with_solve_ivp():
    """F0 = 100 N on from 0.05 s to 0.15 s, m = 5, c = 10, k = 2000, from rest: the Laplace
    route's x(t) against solve_ivp (rtol 1e-11) interval by interval."""
    model = read_model(PULSE)
    derivation = model.derive(x0=0, v0=0)
    load = _step(derivation, "Load").relation.rhs
    assert load == loads.delayed(loads.rectangular_pulse(100, sp.Rational(1, 10)),
                                 sp.Rational(1, 20))
    response = _step(derivation, "Total response").relation.rhs
    x = _numeric(response)

    def rhs(_, y, force):
        return [y[1], (force - 10 * y[1] - 2000 * y[0]) / 5]

    y, times, values = [0.0, 0.0], [], []
    for start, stop, force in ((0, 0.05, 0), (0.05, 0.15, 100), (0.15, 0.6, 0)):
        grid = np.linspace(start, stop, 60)
        sol = solve_ivp(rhs, (start, stop), y, args=(force,), t_eval=grid, rtol=1e-11,
                        atol=1e-14, method="DOP853")
        y = sol.y[:, -1]
        times.append(grid[1:-1])
        values.append(sol.y[0, 1:-1])
    times, values = np.concatenate(times), np.concatenate(values)
    np.testing.assert_allclose(x(times), values, rtol=0, atol=1e-11 * np.max(np.abs(values)) * 10)
    assert np.max(np.abs(values)) > 0.05         # the pulse moved the mass: 2 F0/k peak = 0.1


@pytest.mark.parametrize("shape, build", [
    ("half_sine", loads.half_sine_pulse), ("triangular", loads.triangular_pulse),
])
def test_each_pulse_shape_is_the_load_of_symvib_loads(shape, build):
    model = read_model(PULSE.replace('"rectangular"', f'"{shape}"').replace(
        "delay = 0.05\n", ""))
    (force,) = [f for f in model.body.forces if "pulse" in f.label]
    assert force.expr == build(100, sp.Rational(1, 10))
    response = _step(model.derive(x0=0, v0=0), "Total response").relation.rhs
    residual = (5 * response.diff(t, 2) + 10 * response.diff(t) + 2000 * response
                - force.expr).subs(t, sp.Rational(1, 30))      # inside the pulse
    assert abs(float(residual.doit())) < 1e-9


def test_an_unknown_pulse_shape_is_named():
    with pytest.raises(ModelFileError, match="unknown pulse shape 'half-sine' .*half_sine"):
        read_model(PULSE.replace('"rectangular"', '"half-sine"'))


def test_a_pulse_shape_is_a_word():
    with pytest.raises(ModelFileError, match=r"\(pulse\) shape: expected a string, got an "
                                             r"integer 3"):
        read_model(PULSE.replace('"rectangular"', "3"))


def test_a_pulse_needs_its_shape():
    with pytest.raises(ModelFileError, match="shape"):
        read_model(PULSE.replace('shape = "rectangular"\n', ""))


# --- impulses -----------------------------------------------------------------------------

IMPULSES = HEAD + """
[[forces]]
kind = "impulse"
magnitude = 20
[[forces]]
kind = "impulse"
magnitude = 10
time = 0.2
"""


def test_two_impulses_count_the_one_at_t_0_whole():
    """20 N·s at 0 and 10 N·s at 0.2 s on m = 5, c = 10, k = 2000: x(0.1) = 0.1649 m, the
    impulse response I/(m ωd) e^{-ζωn t} sin ωd t by hand (ωn = 20, ζ = 0.05)."""
    derivation = read_model(IMPULSES).derive(x0=0, v0=0)
    response = _step(derivation, "Total response").relation.rhs
    wd = math.sqrt(399)
    by_hand = 20 / (5 * wd) * math.exp(-0.1) * math.sin(wd * 0.1)
    assert float(response.subs(t, sp.Rational(1, 10))) == pytest.approx(by_hand, rel=1e-12)
    assert round(by_hand, 4) == 0.1649
    later = by_hand = (20 / (5 * wd) * math.exp(-0.3) * math.sin(wd * 0.3)
                       + 10 / (5 * wd) * math.exp(-0.1) * math.sin(wd * 0.1))
    assert float(response.subs(t, sp.Rational(3, 10))) == pytest.approx(later, rel=1e-12)
    laplace = _step(derivation, "Laplace transform").relation.rhs
    s = sp.Symbol("s")
    assert sp.simplify(laplace - (20 + 10 * sp.exp(-s / 5)) / (5 * s**2 + 10 * s + 2000)) == 0


# --- dry friction -------------------------------------------------------------------------

RAO = """
[model]
title = "Block on a rough surface (Rao)"
mass = "m"
[symbols]
m = { value = 1, unit = "kg" }
k = { value = "25*pi**2", unit = "N/m" }
mu = { value = 0.1132 }
g = { value = 9.81, unit = "m/s²" }
[[forces]]
kind = "spring"
stiffness = "k"
[[forces]]
kind = "friction"
coefficient = "mu"
normal_force = "m*g"
[initial]
x0 = 0.1
v0 = 0
"""


def test_rao_coulomb_block_from_10_cm_to_1_cm_in_five_cycles():
    """Rao: five cycles in 2 s (ωn = 5π) take the block from 10 cm to 1 cm, so
    μ = 0.09 k/(20 m g) = 0.1132; with that μ the derived motion is at 1 cm after 2 s."""
    mu_by_hand = 0.09 * 25 * math.pi**2 / (20 * 9.81)
    assert round(mu_by_hand, 4) == 0.1132
    derivation = read_model(RAO).derive()
    assert derivation.title == "Derivation for the free body with dry friction"
    decay = _step(derivation, "Decay per cycle").relation.rhs
    assert float(decay) == pytest.approx(4 * 0.1132 * 9.81 / (25 * math.pi**2), rel=1e-14)
    response = _step(derivation, "Free response").relation.rhs
    assert float(response.subs(t, 2)) == pytest.approx(0.1 - 5 * float(decay), rel=1e-12)
    assert float(response.subs(t, 2)) == pytest.approx(0.01, abs=1e-4)


def test_rao_coulomb_block_agrees_with_solve_ivp_across_the_stick_events():
    """m x'' + k x = -F sign(x') stepped by solve_ivp (rtol 1e-11) from reversal to reversal
    (events x' = 0), stopping when |k x| <= F."""
    derivation = read_model(RAO).derive()
    x = _numeric(_step(derivation, "Free response").relation.rhs)
    stop = float(_step(derivation, "Stop time").relation.rhs)
    rest = float(_step(derivation, "Rest position").relation.rhs)
    k, F = 25 * math.pi**2, 0.1132 * 9.81
    y, start, times, values = np.array([0.1, 0.0]), 0.0, [], []
    while abs(k * y[0]) > F:
        direction = -np.sign(y[0])                    # from rest the spring pulls back
        reversal = lambda _, z: z[1]                  # noqa: E731
        reversal.terminal, reversal.direction = True, -direction

        def rhs(_, z, d=direction):
            return [z[1], (-k * z[0] - F * d)]
        sol = solve_ivp(rhs, (start, start + 1.0), y, events=reversal, rtol=1e-11, atol=1e-14,
                        dense_output=True, method="DOP853")
        end = sol.t_events[0][0]
        grid = np.linspace(start, end, 30)[1:-1]
        times.append(grid)
        values.append(sol.sol(grid)[0])
        y, start = np.array([sol.y_events[0][0][0], 0.0]), end
    np.testing.assert_allclose(x(np.concatenate(times)), np.concatenate(values), atol=1e-10)
    assert stop == pytest.approx(start, rel=1e-9)
    assert rest == pytest.approx(y[0], abs=1e-10)


def test_friction_given_as_a_force():
    model = read_model(RAO.replace('coefficient = "mu"\nnormal_force = "m*g"',
                                   'friction_force = "mu*m*g"'))
    assert model.numeric_body.coulomb_damped().friction_force == sp.Rational(1132 * 981, 10**6)


@pytest.mark.parametrize("keys", ['coefficient = "mu"', "", 'friction_force = 1\ncoefficient = "mu"'])
def test_friction_needs_a_force_or_a_coefficient_and_a_normal_force(keys):
    text = RAO.replace('coefficient = "mu"\nnormal_force = "m*g"', keys)
    with pytest.raises(ModelFileError, match="a friction takes friction_force"):
        read_model(text)


def test_symvib_derive_reads_a_friction_file(tmp_path, capsys):
    path = tmp_path / "rao.toml"
    path.write_text(RAO, encoding="utf-8")
    assert main(["derive", str(path)]) == 0
    out = capsys.readouterr().out
    assert "Decay per cycle" in out and "Stop time" in out


# --- support motion -----------------------------------------------------------------------

def test_a_support_acceleration_is_the_relative_coordinate_model():
    """m z'' + c z' + k z = -m a(t) (Rao ch. 4): the same model as symvib.support_motion."""
    text = HEAD.replace('[symbols]', '[symbols]\nA = { value = 3 }') + """
[[forces]]
kind = "support_motion"
acceleration = "A*sin(10*t)"
mass = "m"
"""
    body = read_model(text).numeric_body
    reference = support_motion(5, 10, 2000, 3 * sp.sin(10 * t))
    assert body.sdof().forcing == -15 * sp.sin(10 * t) == reference.model.forcing


# --- hysteretic damping -------------------------------------------------------------------

HYSTERETIC = """
[model]
mass = "m"
[symbols]
m = { value = 1 }
k = { value = 400 }
beta = { value = 0.05 }
[[forces]]
kind = "spring"
stiffness = "k"
[[forces]]
kind = "hysteretic_damping"
loss_factor = "beta"
[[forces]]
kind = "harmonic_force"
amplitude = 10
frequency = 20
"""


def test_hysteretic_damping_in_a_model_file_derives_the_textbook_steady_state():
    """k(1 + iβ), F0 = 10 at ω = ωn = 20: X = F0/(k β) = 10/(400·0.05) = 1/2 (by hand)."""
    model = read_model(HYSTERETIC)
    assert model.loss_factor == sp.Symbol("beta", positive=True)
    assert model.body.forces[0].expr == -sp.Symbol("k", positive=True) * model.body.x
    derivation = model.derive()
    assert derivation.title == "Derivation for the hysteretic model"
    assert _step(derivation, "Steady-state amplitude").relation.rhs == sp.Rational(1, 2)
    kept = model.derive(substitute=False)
    beta, k, m = sp.symbols("beta k m", positive=True)
    amplitude = _step(kept, "Steady-state amplitude").relation.rhs
    assert sp.simplify(amplitude - 10 / sp.sqrt((k - 400 * m)**2 + (beta * k)**2)) == 0


def test_hysteretic_damping_is_given_once():
    text = HYSTERETIC + '[[forces]]\nkind = "hysteretic_damping"\nloss_factor = "beta"\n'
    with pytest.raises(ModelFileError, match="give hysteretic_damping once"):
        read_model(text)


def test_a_hysteretic_model_file_is_not_drawn():
    from symvib.model_plots import model_figure
    from symvib.plots import PlotError
    with pytest.raises(PlotError, match="hysteretic damping, defined for harmonic motion only"):
        model_figure(read_model(HYSTERETIC), response="magnification")
