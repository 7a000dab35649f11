"""Figures of several DOF: the data drawn against independent numpy answers."""

import numpy as np
import pytest
import scipy.linalg
import sympy as sp

pytest.importorskip("matplotlib")

from symvib import MDOF, ModelError, SymvibTypeError, models       # noqa: E402
from symvib.mdof_plots import den_hartog_fixed_points, mode_shapes, receptances  # noqa: E402


def _matrices(model):
    return (np.array(model.M, dtype=float), np.array(model.C, dtype=float),
            np.array(model.K, dtype=float))


def test_mode_shapes_draw_the_building_displaced_by_each_mode():
    building = models.shear_building().mdof()
    M, _, K = _matrices(building)
    lam, Phi = scipy.linalg.eigh(K, M)
    fig = mode_shapes(building)
    assert len(fig.axes) == 3
    for j, ax in enumerate(fig.axes):
        drawn = ax.lines[1].get_xdata()
        expected = Phi[:, j] / np.abs(Phi[:, j]).max()
        expected = expected * np.sign(expected[0])
        np.testing.assert_allclose(drawn, np.concatenate([[0.0], expected]), atol=1e-12)
        assert f"{np.sqrt(lam[j]):.4g}" in ax.get_title()


def test_the_receptances_and_the_absorbers_anti_resonance():
    """|H_i1| drawn equals the solve of (K − ω² M) X = e₁; the anti-resonance at sqrt(k₂/m₂)."""
    absorber = models.absorber().mdof()
    M, C, K = _matrices(absorber)
    fig = receptances(absorber, num=400)
    ax = fig.axes[0]
    w = ax.lines[0].get_xdata()
    regular = np.array([abs(np.linalg.det(K - v**2 * M)) > 1e-6 for v in w])
    assert regular.sum() >= len(w) - 2          # the grid may land on a natural frequency
    solved = np.array([np.linalg.solve(K - v**2 * M + 1j * v * C, [1.0, 0.0]) for v in w[regular]])
    for i in range(2):
        np.testing.assert_allclose(ax.lines[i].get_ydata()[regular], np.abs(solved[:, i]),
                                   rtol=1e-9)
    anti = [line for line in ax.lines if "anti-resonance" in str(line.get_label())]
    assert len(anti) == 1 and anti[0].get_xdata()[0] == pytest.approx(np.sqrt(100 / 1), rel=1e-12)


def test_a_damped_model_draws_no_anti_resonance_and_the_road_acts_on_the_wheel():
    car = models.quarter_car().mdof()
    M, C, K = _matrices(car)
    fig = receptances(car, force_on=1, num=300)
    ax = fig.axes[0]
    assert not [line for line in ax.lines if "anti-resonance" in str(line.get_label())]
    w = ax.lines[0].get_xdata()
    solved = np.array([np.linalg.solve(K - v**2 * M + 1j * v * C, [0.0, 1.0]) for v in w])
    np.testing.assert_allclose(ax.lines[0].get_ydata(), np.abs(solved[:, 0]), rtol=1e-9)
    assert ax.lines[0].get_label() == "$|H_{12}|$, $x_{s}$"
    with pytest.raises(ModelError, match=r"force_on must be a coordinate index in 0\.\.1, got 2"):
        receptances(car, force_on=2)


def test_den_hartogs_fixed_points_are_equally_high_at_the_optimum():
    """Textbook closed forms, μ = 1/20: g²_{P,Q} = (1 ∓ sqrt(μ/(2+μ)))/(1+μ), height sqrt(1+2/μ).

    Every damping ratio's curve, solved with numpy, passes through both at that height.
    """
    mu = 1 / 20
    fig = den_hartog_fixed_points(sp.Rational(1, 20))
    ax = fig.axes[0]
    points = [line for line in ax.lines if line.get_marker() == "o"][0]
    g_closed = np.sqrt((1 + np.array([-1, 1]) * np.sqrt(mu / (2 + mu))) / (1 + mu))
    height = np.sqrt(1 + 2 / mu)
    np.testing.assert_allclose(points.get_xdata(), g_closed, rtol=1e-12)
    np.testing.assert_allclose(points.get_ydata(), [height, height], rtol=1e-12)
    f = 1 / (1 + mu)
    for zeta in (0.0, 0.05, 0.3, 10.0, np.sqrt(3 * mu / (8 * (1 + mu)**3))):
        for g in g_closed:
            # unit m, k: main mass 1 on 1, absorber mu on mu f², damper 2 ζ μ f... per ω_n
            c = 2 * zeta * mu
            K = np.array([[1 + mu * f**2, -mu * f**2], [-mu * f**2, mu * f**2]])
            C = np.array([[c, -c], [-c, c]])
            M = np.diag([1, mu])
            X = np.linalg.solve(K - g**2 * M + 1j * g * C, [1.0, 0.0])
            assert abs(X[0]) == pytest.approx(height, rel=1e-9)


def test_figures_refuse_what_they_cannot_draw():
    m, k = sp.symbols("m k", positive=True)
    with pytest.raises(ModelError, match=r"the figure needs numbers: give values=\.\.\. for k, m"):
        mode_shapes(MDOF([[m, 0], [0, m]], None, [[2 * k, -k], [-k, k]]))
    with pytest.raises(SymvibTypeError, match=r"expected a System or an MDOF, got int"):
        receptances(3)
    with pytest.raises(ModelError, match=r"modes must be a number of modes in 1\.\.2, got 3"):
        mode_shapes(models.chain_2dof(), modes=3)
    fig = mode_shapes(MDOF([[m, 0], [0, m]], None, [[2 * k, -k], [-k, k]]),
                      values={m: 1, k: 4}, modes=1, building=False)
    assert len(fig.axes) == 1
