"""Tests of symvib.plots: the seed's figures (Figs. 1, 4-6, 9, Eq. 40) and their data.

Beyond the axes, labels and lines of each figure, the numbers drawn are read
back from the ``Line2D`` objects and checked against the seed's formulas
(EQUATIONS.md): the Fig. 9 peak and the 90° phase at resonance (Eqs. 35-36),
the start and decay of the three free responses (Eqs. 26-28), the envelope of
Eq. 26, the unbalance limits of Eq. 40, and x = A sin ωt (Eq. 1).

The figures are plain ``matplotlib.figure.Figure`` objects, not registered
with pyplot, so nothing has to be closed and no backend is needed; Agg is set
all the same.
"""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

import symvib
from symvib import SymvibError, SymvibTypeError, plots
from symvib.plots import FIGURES, MatplotlibMissingError, PlotError, save_figure


def labelled(ax) -> dict:
    """``{label: (x, y)}`` of the axes' labelled lines (reference lines start with '_')."""
    return {line.get_label(): (np.asarray(line.get_xdata(), float),
                               np.asarray(line.get_ydata(), float))
            for line in ax.get_lines() if not line.get_label().startswith("_")}


def by_gid(ax, gid: str):
    (line,) = [line for line in ax.get_lines() if line.get_gid() == gid]
    return np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)


# --- the module and its optional dependency -----------------------------------------


def test_import_symvib_does_not_import_matplotlib():
    code = ("import sys, symvib, symvib.plots; "
            "assert 'matplotlib' not in sys.modules, 'matplotlib was imported'")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_plots_is_reachable_as_attribute_of_symvib():
    assert symvib.plots is plots
    with pytest.raises(AttributeError, match="has no attribute 'no_such_name'"):
        symvib.no_such_name


def test_missing_matplotlib_raises_clear_error(monkeypatch):
    for name in ("matplotlib", "matplotlib.figure", "matplotlib.axes"):
        monkeypatch.setitem(sys.modules, name, None)
    with pytest.raises(MatplotlibMissingError, match=r"pip install symvib\[plot\]") as info:
        plots.magnification()
    assert isinstance(info.value, SymvibError) and isinstance(info.value, ImportError)


def test_numbers_come_from_symvib_evaluators(monkeypatch):
    """Every curve is computed by symvib's own evaluator, accurate and silent for every zeta."""
    calls = []
    real = symvib.plots_common.evaluator

    def spy(expr, args):
        calls.append((expr, tuple(args)))
        return real(expr, args)

    monkeypatch.setattr(symvib.plots_common, "evaluator", spy)
    x, y = labelled(plots.magnification(zetas=[0.1], num=11).axes[0])[r"$\zeta = 0.1$"]
    assert calls and calls[0] == (symvib.magnification_factor(symvib.r, symvib.zeta),
                                  (symvib.r, symvib.zeta))
    assert_allclose(y, 1 / np.sqrt((1 - x**2) ** 2 + (0.2 * x) ** 2), rtol=1e-12)


# --- structure: axes, labels, lines ----------------------------------------------------

STRUCTURE = [
    # (figure, options, axes, xlabel of the last axes, ylabel of the first, labelled lines)
    ("free", {}, 1, r"$\omega_n t$", r"$x(t)$", 3),
    ("free", {"zetas": [0, 0.5, 1, 3]}, 1, r"$\omega_n t$", r"$x(t)$", 4),
    ("underdamped", {}, 1, r"$\omega_n t$", r"$x(t)$", 2),
    ("underdamped", {"show_envelope": False}, 1, r"$\omega_n t$", r"$x(t)$", 1),
    ("overdamped", {}, 1, r"$\omega_n t$", r"$x(t)$", 1),
    ("critical", {}, 1, r"$\omega_n t$", r"$x(t)$", 1),
    ("envelope", {}, 1, r"$\omega_n t$", r"$e^{-\zeta\omega_n t}$", 4),
    ("magnification", {}, 2, r"$\omega/\omega_n$", r"$X k/F_0$", 6),
    ("magnification", {"zetas": [0.1, 0.2], "xscale": "log"}, 2, r"$\omega/\omega_n$",
     r"$X k/F_0$", 2),
    ("unbalance", {}, 1, r"$\omega/\omega_n$", r"$M X/(m e)$", 6),
    ("harmonic", {}, 2, r"$\omega t$ (rad)", r"$x$", 0),
]


@pytest.mark.parametrize("name, options, n_axes, xlabel, ylabel, n_lines", STRUCTURE)
def test_figure_structure(name, options, n_axes, xlabel, ylabel, n_lines):
    from matplotlib.figure import Figure     # here, not at collection: 0.4 s of CPU

    fig = FIGURES[name].function(**options)
    assert isinstance(fig, Figure)
    assert len(fig.axes) == n_axes
    assert fig.axes[-1].get_xlabel() == xlabel
    assert fig.axes[0].get_ylabel() == ylabel
    assert len(labelled(fig.axes[0])) == n_lines
    titles = [ax.get_title() for ax in fig.axes] + [fig.get_suptitle()]
    assert any("Fig." in text or "Eq." in text or "Eqs." in text for text in titles)


@pytest.mark.parametrize("name, seed", [
    ("free", "Fig. 6"), ("underdamped", "Fig. 4"), ("overdamped", "Fig. 5"),
    ("critical", "Fig. 6"), ("magnification", "Fig. 9"), ("unbalance", "Eq. (40)"),
    ("harmonic", "Fig. 1"), ("envelope", "Eq. 26"),
])
def test_titles_name_the_seed_figure(name, seed):
    fig = FIGURES[name].function()
    assert seed in fig.get_suptitle() + " ".join(ax.get_title() for ax in fig.axes)


def test_fig9_has_phase_axis_in_degrees_0_to_180_with_legend():
    """Fig. 9: two axes, φ in degrees on [0, 180], ticks every 45°, a legend of ζ."""
    fig = plots.magnification()
    amplitude_ax, phase_ax = fig.axes
    assert phase_ax.get_ylabel() == r"$\phi$ (deg)"
    assert phase_ax.get_ylim() == (0.0, 180.0)
    assert_allclose(phase_ax.get_yticks(), [0, 45, 90, 135, 180])
    legend = [text.get_text() for text in amplitude_ax.get_legend().get_texts()]
    assert legend == [rf"$\zeta = {z:g}$" for z in plots.FORCED_ZETAS]
    assert len(labelled(phase_ax)) == len(plots.FORCED_ZETAS)


def test_log_frequency_axis():
    fig = plots.magnification(xscale="log")
    assert [ax.get_xscale() for ax in fig.axes] == ["log", "log"]
    x, _ = labelled(fig.axes[0])[r"$\zeta = 0.1$"]
    assert_allclose((x[0], x[-1]), (0.1, 10))


def test_registry_names_and_descriptions():
    assert list(FIGURES) == ["free", "underdamped", "overdamped", "critical", "magnification",
                             "unbalance", "harmonic", "envelope", "shock"]
    for name, spec in FIGURES.items():
        assert spec.name == name and spec.description and callable(spec.function)
        assert spec.damping in ("zetas", "zeta", None)


# --- Fig. 9 data (Eqs. 35-36) ------------------------------------------------------


@pytest.mark.parametrize("z", [0.05, 0.1, 0.2, 0.3, 0.5])
@pytest.mark.parametrize("num", [61, 1201])
def test_fig9_peak_position_and_height(z, num):
    """Eq. 35 peaks at r = sqrt(1 - 2ζ²) with height 1/(2ζ sqrt(1 - ζ²)).

    The exact peak is a grid point, so even a coarse grid shows it to rounding.
    """
    fig = plots.magnification(zetas=[z], num=num)
    x, y = labelled(fig.axes[0])[rf"$\zeta = {z:g}$"]
    i = int(np.argmax(y))
    assert_allclose(x[i], np.sqrt(1 - 2 * z**2), rtol=1e-12)
    assert_allclose(y[i], 1 / (2 * z * np.sqrt(1 - z**2)), rtol=1e-12)


def test_fig9_curves_match_eq35_everywhere():
    fig = plots.magnification(num=301)
    for z in plots.FORCED_ZETAS:
        x, y = labelled(fig.axes[0])[rf"$\zeta = {z:g}$"]
        assert_allclose(y, 1 / np.sqrt((1 - x**2) ** 2 + (2 * z * x) ** 2), rtol=1e-12)
        assert_allclose(y[0], 1.0)                                  # static deflection at r = 0


def test_fig9_overdamped_enough_curves_have_no_peak():
    """ζ >= 1/√2: the curve falls from 1 at r = 0."""
    fig = plots.magnification(zetas=[0.75, 1.0])
    for _, y in labelled(fig.axes[0]).values():
        assert np.all(np.diff(y) <= 0) and y[0] == 1.0


@pytest.mark.parametrize("xscale", ["linear", "log"])
def test_fig9_phase_passes_90_degrees_at_resonance_within_0_180(xscale):
    """Eq. 36 with atan2: 0 at r = 0, 90° at r = 1, rising towards 180°."""
    fig = plots.magnification(xscale=xscale)
    for z in plots.FORCED_ZETAS:
        x, phi = labelled(fig.axes[1])[rf"$\zeta = {z:g}$"]
        assert np.all((phi >= 0) & (phi <= 180))
        assert np.all(np.diff(phi) >= 0)
        (at_one,) = np.flatnonzero(x == 1.0)
        assert_allclose(phi[at_one], 90.0, rtol=1e-12)
        assert_allclose(np.tan(np.radians(phi[x != 1])),
                        2 * z * x[x != 1] / (1 - x[x != 1] ** 2), rtol=1e-8)


def test_fig9_undamped_curve_has_a_gap_at_resonance():
    """ζ = 0: Eq. 35 is unbounded at r = 1; the curve is broken there, without warnings."""
    fig = plots.magnification(zetas=[0, 0.1])
    for ax in fig.axes:
        x, y = labelled(ax)[r"$\zeta = 0$"]
        assert np.isnan(y[x == 1.0]).all() and np.isfinite(y[x != 1.0]).all()
    x, phi = labelled(fig.axes[1])[r"$\zeta = 0$"]
    assert_allclose(phi[x < 1], 0.0) and assert_allclose(phi[x > 1], 180.0)
    top = fig.axes[0].get_ylim()[1]
    assert 1 / (2 * 0.1 * np.sqrt(1 - 0.01)) < top < 6                # scaled to the damped peak


# --- the unbalance curve (Eq. 40) --------------------------------------------------


@pytest.mark.parametrize("z", [0.05, 0.1, 0.2, 0.5, 1.0])
def test_unbalance_is_one_over_two_zeta_at_resonance_and_tends_to_one(z):
    fig = plots.unbalance(zetas=[z], ratio=(0, 100), num=4001)
    x, y = labelled(fig.axes[0])[rf"$\zeta = {z:g}$"]
    (at_one,) = np.flatnonzero(x == 1.0)
    assert_allclose(y[at_one], 1 / (2 * z), rtol=1e-12)
    assert y[0] == 0.0
    assert abs(y[-1] - 1) < 1e-3
    assert_allclose(y, x**2 / np.sqrt((1 - x**2) ** 2 + (2 * z * x) ** 2), rtol=1e-12)


def test_unbalance_peak_lies_above_resonance():
    """The true peak of Eq. 40 is at r = 1/sqrt(1 - 2ζ²) (worked example, Fig. 11)."""
    z = 0.1
    x, y = labelled(plots.unbalance(zetas=[z]).axes[0])[r"$\zeta = 0.1$"]
    i = int(np.argmax(y))
    assert_allclose(x[i], 1 / np.sqrt(1 - 2 * z**2), rtol=1e-12)
    assert_allclose(y[i], 1 / (2 * z * np.sqrt(1 - z**2)), rtol=1e-12)


# --- free vibration (Figs. 4-6, Eqs. 26-28) --------------------------------------------


@pytest.mark.parametrize("x0", [1, 0.5, -2])
def test_fig6_curves_start_at_x0_and_decay(x0):
    fig = plots.damping_cases(x0=x0)
    curves = labelled(fig.axes[0])
    assert list(curves) == [r"$\zeta = 0.2$ (underdamped)", r"$\zeta = 1$ (critically damped)",
                            r"$\zeta = 2$ (overdamped)"]
    for label, (tau, x) in curves.items():
        assert tau[0] == 0.0
        assert_allclose(x[0], x0, rtol=1e-12)
        half = len(x) // 2
        assert np.max(np.abs(x[half:])) < np.max(np.abs(x[:half]))
        assert abs(x[-1]) < 0.05 * abs(x0)
        crosses = np.any(np.sign(x[1:]) != np.sign(x[0]))
        assert crosses == ("underdamped" in label), label


@pytest.mark.parametrize("z, formula", [
    (0.2, lambda tau: np.exp(-0.2 * tau) * (np.cos(np.sqrt(0.96) * tau)
                                             + 0.2 / np.sqrt(0.96) * np.sin(np.sqrt(0.96) * tau))),
    (1, lambda tau: (1 + tau) * np.exp(-tau)),
    (2, lambda tau: ((2 + np.sqrt(3)) * np.exp((-2 + np.sqrt(3)) * tau)
                     - (2 - np.sqrt(3)) * np.exp((-2 - np.sqrt(3)) * tau)) / (2 * np.sqrt(3))),
])
def test_fig6_curves_match_eqs_26_to_28(z, formula):
    """x(0) = 1, ẋ(0) = 0, ωn = 1: Eq. 26 (ζ = 0.2), Eq. 28 (ζ = 1), Eq. 27 (ζ = 2)."""
    fig = plots.damping_cases(zetas=[z])
    ((tau, x),) = labelled(fig.axes[0]).values()
    assert_allclose(x, formula(tau), rtol=1e-10, atol=1e-14)


def test_fig6_with_initial_velocity():
    """x(0) = 0, ẋ(0) = 1: every curve leaves the origin with unit slope."""
    fig = plots.damping_cases(x0=0, v0=1, t_max=1, num=100001)
    for tau, x in labelled(fig.axes[0]).values():
        assert x[0] == 0.0
        assert_allclose((x[1] - x[0]) / (tau[1] - tau[0]), 1.0, rtol=1e-4)


@pytest.mark.parametrize("z", [0.02, 0.1, 0.5, 0.9])
def test_fig4_envelope_bounds_the_underdamped_response(z):
    """|x| <= X e^{-ζωn t} (Eq. 26), touching it once a half period."""
    ax = plots.underdamped(zeta=z).axes[0]
    tau, x = labelled(ax)[r"$x(t)$"]
    _, upper = labelled(ax)[r"$\pm X e^{-\zeta\omega_n t}$"]
    lower = [line for line in ax.get_lines() if line.get_label() == "_nolegend_"][0]
    assert_allclose(lower.get_ydata(), -upper)
    assert np.all(np.abs(x) <= upper * (1 + 1e-12))
    assert np.max(np.abs(x) / upper) > 0.999
    assert_allclose(upper, upper[0] * np.exp(-z * tau), rtol=1e-12)
    assert_allclose(upper[0], 1 / np.sqrt(1 - z**2), rtol=1e-12)    # X for x0 = 1, v0 = 0
    assert tau[-1] >= 4 / z - 1e-9                                  # long enough to decay


def test_fig5_and_critical_start_at_x0_and_stay_positive():
    for fig in (plots.overdamped(), plots.overdamped(zeta=5), plots.critically_damped()):
        ((tau, x),) = labelled(fig.axes[0]).values()
        assert_allclose(x[0], 1.0, rtol=1e-15)
        assert np.all(x > 0) and np.all(np.diff(x) < 0)


def test_time_axis_options():
    fig = plots.damping_cases(t_max=12, num=241)
    for tau, _ in labelled(fig.axes[0]).values():
        assert len(tau) == 241 and tau[-1] == 12.0
    assert fig.axes[0].get_xlim() == (0.0, 12.0)


def test_envelope_figure_is_exp_minus_zeta_t():
    fig = plots.envelope(zetas=[0, 0.1, 0.5])
    curves = labelled(fig.axes[0])
    for z in (0, 0.1, 0.5):
        tau, y = curves[rf"$\zeta = {z:g}$"]
        assert_allclose(y, np.exp(-z * tau), rtol=1e-12)


# --- Fig. 1 (Eq. 1) ----------------------------------------------------------------


@pytest.mark.parametrize("A, w, angle, cycles", [(1, 1, np.pi / 3, 1), (2, 3, 4.0, 2),
                                                  (0.5, 10, 0, 1)])
def test_fig1_trace_is_a_sin_wt_and_the_phasor_projects_onto_it(A, w, angle, cycles):
    fig = plots.harmonic_motion(amplitude=A, omega=w, angle=angle, cycles=cycles)
    circle_ax, trace_ax = fig.axes
    wt, x = by_gid(trace_ax, "trace")
    assert_allclose((wt[0], wt[-1]), (0, 2 * np.pi * cycles))
    assert_allclose(x, A * np.sin(wt), atol=1e-12 * A)
    cx, cy = by_gid(circle_ax, "circle")
    assert_allclose(np.hypot(cx, cy), A)
    px, py = by_gid(circle_ax, "phasor")
    assert_allclose((px[1], py[1]), (A * np.cos(angle), A * np.sin(angle)), atol=1e-12)
    point = by_gid(trace_ax, "point")
    assert_allclose((point[0][0], point[1][0]), (angle, py[1]), atol=1e-12)
    assert circle_ax.get_ylim() == trace_ax.get_ylim()
    assert [label.get_text() for label in trace_ax.get_xticklabels()][:3] == [
        "$0$", r"$\pi/2$", r"$\pi$"]


def test_fig1_circle_is_round_and_on_the_trace_scale():
    """The default figure places the circle's square axes beside the trace at the same height."""
    fig = plots.harmonic_motion()
    circle_ax, trace_ax = fig.axes
    a, b = circle_ax.get_position(), trace_ax.get_position()
    width, height = fig.get_size_inches()
    assert_allclose(a.width * width, a.height * height)
    assert (a.y0, a.height) == (b.y0, b.height)


# --- drawing into given axes ------------------------------------------------------------


@pytest.mark.parametrize("name", ["free", "underdamped", "overdamped", "critical", "unbalance",
                                  "envelope"])
def test_draw_into_existing_axes(name):
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.add_subplot()
    assert FIGURES[name].function(ax=ax) is fig
    assert fig.axes == [ax] and labelled(ax)


@pytest.mark.parametrize("name", ["magnification", "harmonic"])
def test_draw_into_existing_axes_pair(name):
    from matplotlib.figure import Figure

    fig = Figure()
    pair = fig.subplots(1, 2)
    assert FIGURES[name].function(axes=list(pair)) is fig
    assert len(fig.axes) == 2 and all(ax.get_lines() for ax in pair)


# --- save_figure --------------------------------------------------------------------

MAGIC = {".png": b"\x89PNG", ".pdf": b"%PDF", ".svg": b"<svg"}


SAVES = [(name, ".png") for name in FIGURES] + [
    (name, suffix) for name in ("free", "magnification", "harmonic") for suffix in (".svg", ".pdf")]


@pytest.mark.parametrize("name, suffix", SAVES)
def test_save_figure_writes_the_file(tmp_path, name, suffix):
    out = save_figure(name, tmp_path / f"{name}{suffix}")
    assert out == tmp_path / f"{name}{suffix}"
    data = out.read_bytes()
    assert len(data) > 1000 and MAGIC[suffix] in data[:400]


def test_save_figure_passes_zetas_and_options(tmp_path):
    out = save_figure("underdamped", str(tmp_path / "fig4.PNG"), zetas=[0.3], t_max=10)
    assert out.stat().st_size > 0
    save_figure("magnification", tmp_path / "fig9.pdf", zetas=(0.1, 0.2), xscale="log")
    assert (tmp_path / "fig9.pdf").read_bytes().startswith(b"%PDF")


# --- errors -----------------------------------------------------------------------

ERRORS = [
    (lambda: save_figure("bode", "x.png"), PlotError,
     r"no figure named 'bode'; choose one of free, underdamped"),
    (lambda: save_figure("free", "x.jpg"), PlotError, r"file type '\.jpg' is not one of \.png"),
    (lambda: save_figure("free", "figure"), PlotError, r"file type '\(none\)'"),
    (lambda: save_figure("free", 3), SymvibTypeError, "path must be a file name"),
    (lambda: save_figure("harmonic", "x.png", zetas=[0.1]), PlotError,
     "figure 'harmonic' takes no damping ratio"),
    (lambda: save_figure("underdamped", "x.png", zetas=[0.1, 0.2]), PlotError,
     "figure 'underdamped' takes one damping ratio, got 2"),
    (lambda: save_figure("critical", "x.png", zeta=0.5), PlotError,
     "figure 'critical' has no option zeta; it takes x0, v0, t_max, num"),
    (lambda: plots.magnification(zetas=[-0.1]), PlotError, "damping ratio zeta must be >= 0"),
    (lambda: plots.magnification(zetas=0.1), PlotError, "zetas must be a sequence"),
    (lambda: plots.magnification(zetas=[]), PlotError, "zetas must hold 1 to 12"),
    (lambda: plots.magnification(zetas=["0.1"]), PlotError, "got the string '0.1'"),
    (lambda: plots.magnification(zetas=[sp.Symbol("z")]), PlotError, "must be a real number"),
    (lambda: plots.magnification(zetas=[float("nan")]), PlotError, "must be finite"),
    (lambda: plots.magnification(xscale="symlog"), PlotError, "xscale must be 'linear' or 'log'"),
    (lambda: plots.magnification(ratio=(0, 3), xscale="log"), PlotError,
     "a log frequency axis needs ratio with low > 0"),
    (lambda: plots.magnification(ratio=(2, 1)), PlotError, "low < high"),
    (lambda: plots.unbalance(ratio=3), PlotError, r"ratio must be a pair \(low, high\)"),
    (lambda: plots.unbalance(num=1), PlotError, "num must be an integer number of points"),
    (lambda: plots.unbalance(ylim=5), PlotError, r"ylim must be a pair \(low, high\)"),
    (lambda: plots.underdamped(zeta=1), PlotError,
     r"underdamped\(\) draws the underdamped case \(0 < zeta < 1\), got zeta = 1, which is "
     "critically damped"),
    (lambda: plots.underdamped(zeta=0), PlotError, "which is undamped"),
    (lambda: plots.overdamped(zeta=0.5), PlotError, r"overdamped\(\) draws .* \(zeta > 1\)"),
    (lambda: plots.envelope(zetas=[0.1, 1]), PlotError, "0 <= zeta < 1; got 1"),
    (lambda: plots.damping_cases(t_max=0), PlotError, "t_max must be > 0"),
    (lambda: plots.damping_cases(x0=sp.I), PlotError, "x0 must be a real number"),
    (lambda: plots.harmonic_motion(amplitude=0), PlotError, "amplitude A must be > 0"),
    (lambda: plots.harmonic_motion(cycles=0), PlotError, "cycles must be an integer from 1 to 8"),
    (lambda: plots.harmonic_motion(angle=7), PlotError, r"angle omega\*t must be <= 2\*pi"),
    (lambda: plots.underdamped(ax="axes"), SymvibTypeError, "ax must be a matplotlib Axes"),
    (lambda: plots.magnification(axes=[None]), SymvibTypeError, "axes must be a pair"),
]


@pytest.mark.parametrize("call, error, message", ERRORS)
def test_errors(call, error, message):
    with pytest.raises(error, match=message) as info:
        call()
    assert isinstance(info.value, SymvibError)


def test_plot_error_is_a_value_error():
    assert issubclass(PlotError, ValueError) and issubclass(PlotError, SymvibError)
    assert issubclass(MatplotlibMissingError, ImportError)


# --- titles say what is drawn; legends off the data (issue 16) --------------------------

from symvib import DampingCase  # noqa: E402
from symvib.cli import main  # noqa: E402
from symvib.model_plots import model_figure  # noqa: E402
from symvib.modelfile import read_model  # noqa: E402


def _legend_clear_of_axes(fig):
    """The legend's box lies wholly below the axes' box (display coordinates)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    ax = fig.axes[0]
    legend = ax.get_legend().get_window_extent(renderer)
    box = ax.get_window_extent(renderer)
    return legend.y1 <= box.y0 and legend.x0 >= 0 and legend.x1 <= fig.bbox.x1


@pytest.mark.parametrize("zetas, title", [
    (None, "the three damping cases"),
    ([0, 0.5], "Free response: undamped and underdamped (Eqs. 10, 26)"),
    ([0.1, 0.3], "Free response: underdamped, two damping ratios (Eq. 26)"),
    ([2], "Free response: overdamped (Eq. 27)"),
    ([0, 0.2, 1, 2], "The four damping cases"),
])
def test_the_free_figure_title_describes_the_curves_drawn(zetas, title):
    """`plot free --zeta 0 --zeta 0.5` draws two curves: the title must not say three."""
    fig = plots.damping_cases(zetas=zetas, num=200)
    shown = fig.axes[0].get_title()
    assert title in shown
    if zetas is not None and len(zetas) != 3:
        assert "three" not in shown
    assert _legend_clear_of_axes(fig)


def test_free_title_cites_each_case_equation():
    assert plots.free_title([DampingCase.CRITICALLY_DAMPED]) == \
        "Free response: critically damped (Eq. 28)"


# --- the shock spectrum ---------------------------------------------------------------

def test_shock_spectrum_of_a_rectangular_pulse_is_the_textbook_curve():
    """Undamped rectangular pulse: 2 sin(π t1/τn) for t1/τn <= 1/2, then 2 (by hand)."""
    fig = plots.shock_spectrum(pulse="rectangular", zetas=[0], num=101)
    ax = fig.axes[0]
    (x, y), = labelled(ax).values()
    by_hand = np.where(x <= 0.5, 2 * np.sin(np.pi * np.minimum(x, 0.5)), 2.0)
    assert_allclose(y, by_hand, rtol=0, atol=1e-9)
    assert ax.get_title() == "Shock spectrum of a rectangular pulse"
    assert _legend_clear_of_axes(fig)


def test_shock_spectrum_of_a_short_half_sine_is_its_residual_amplitude():
    """Undamped half-sine, t1 < τn/2: the peak is after the pulse,
    4 τ cos(π τ)/(1 − 4 τ²) with τ = t1/τn (the residual amplitude, by hand)."""
    fig = plots.shock_spectrum(pulse="half_sine", zetas=[0], ratio=(0.05, 0.4), num=36)
    (x, y), = labelled(fig.axes[0]).values()
    assert_allclose(y, 4 * x * np.cos(np.pi * x) / (1 - 4 * x**2), rtol=1e-9)


@pytest.mark.parametrize("call, message", [
    (lambda: plots.shock_spectrum(pulse="square"), "no pulse named 'square'"),
    (lambda: plots.shock_spectrum(ratio=(2, 1)), "ratio high must be > 2"),
    (lambda: plots.shock_spectrum(ratio=3), "ratio must be a pair"),
    (lambda: plots.shock_spectrum(zetas=[-1]), "damping ratio zeta must be >= 0"),
])
def test_shock_spectrum_errors(call, message):
    with pytest.raises(PlotError, match=message):
        call()


# --- a model of one's own (symvib plot MODEL.toml --response ...) ------------------------

DISC = """
[model]
title = "Disc on a shaft"
coordinate = "theta"
angular = true
inertia = "J"
[symbols]
J = { value = 0.5 }
c_t = { value = 0.8 }
k_t = { value = 160 }
M_0 = { value = 3 }
[[forces]]
kind = "torsional_spring"
stiffness = "k_t"
[[forces]]
kind = "torsional_damper"
coefficient = "c_t"
[[forces]]
kind = "moment"
expr = "M_0*sin(12*t)"
[initial]
x0 = 0.05
v0 = 0
"""


def test_a_rotation_is_drawn_in_the_words_of_rotation():
    """θ (rad), the moment, k_t and J: never x and force for a disc on a shaft."""
    model = read_model(DISC)
    free, forced, curve = (model_figure(model, response=r)
                           for r in ("free", "forced", "magnification"))
    assert free.axes[0].get_ylabel() == forced.axes[0].get_ylabel() == r"$\theta(t)$ (rad)"
    assert "moment" in forced.axes[0].get_title()
    assert curve.axes[0].get_ylabel() == r"$\Theta\,k_t/M_0$"
    assert "moment" in curve.axes[0].get_title()
    (label, _), = [(k, v) for k, v in labelled(curve.axes[0]).items() if "zeta" in k]
    assert r"\sqrt{k_t/J}" in label
    for fig in (free, forced, curve):
        assert _legend_clear_of_axes(fig)


def test_the_forced_figure_of_a_model_file_agrees_with_solve_ivp():
    """J θ'' + c_t θ' + k_t θ = M0 sin 12t from θ(0) = 0.05: the drawn curve against solve_ivp
    (rtol 1e-11)."""
    from scipy.integrate import solve_ivp

    fig = model_figure(read_model(DISC), response="forced", num=400)
    (times, values), = labelled(fig.axes[0]).values()
    sol = solve_ivp(lambda s, y: [y[1], (3 * np.sin(12 * s) - 0.8 * y[1] - 160 * y[0]) / 0.5],
                    (0, times[-1]), [0.05, 0.0], t_eval=times, rtol=1e-11, atol=1e-14,
                    method="DOP853")
    assert_allclose(values, sol.y[0], rtol=0, atol=1e-9)


def test_the_magnification_figure_marks_the_models_driving_frequency():
    """ωn = sqrt(160/0.5) = 17.89 rad/s, so the model's r = 12/17.89 = 0.671; ζ = 0.8/(2
    sqrt(160·0.5)) = 0.0447; the curve is Eq. 35 at that ζ."""
    ax = model_figure(read_model(DISC), response="magnification", num=301).axes[0]
    lines = labelled(ax)
    (marker,) = [v for k, v in lines.items() if "model" in k]
    assert marker[0][0] == pytest.approx(12 / np.sqrt(320), rel=1e-12)
    (r, X), = [v for k, v in lines.items() if "zeta" in k]
    z = 0.8 / (2 * np.sqrt(80))
    assert_allclose(X, 1 / np.sqrt((1 - r**2) ** 2 + (2 * z * r) ** 2), rtol=1e-12)


RAO = """
[model]
title = "Block on a rough surface"
mass = "m"
[symbols]
m = { value = 1 }
k = { value = "25*pi**2" }
F = { value = 1.110492 }
[[forces]]
kind = "spring"
stiffness = "k"
[[forces]]
kind = "friction"
friction_force = "F"
[initial]
x0 = 0.1
"""


def test_dry_friction_is_drawn_to_its_stop_with_the_dead_band():
    """Rao's block: 10 cm to about 1 cm in 5 cycles (2 s), then at rest inside |x| <= F/k."""
    fig = model_figure(read_model(RAO))
    ax = fig.axes[0]
    (times, values), = [v for k, v in labelled(ax).items() if "free" in k]
    at_two = np.interp(2.0, times, values)
    assert at_two == pytest.approx(0.1 - 5 * 4 * 1.110492 / (25 * np.pi**2), abs=1e-6)
    band = 1.110492 / (25 * np.pi**2)
    assert abs(values[-1]) <= band and np.all(values[times > 2.3] == values[-1])
    assert _legend_clear_of_axes(fig)


#: The disc with a negative stiffness moment, as an inverted pendulum's linearization has.
UNSTABLE = DISC.replace('kind = "torsional_spring"\nstiffness = "k_t"',
                        'kind = "moment"\nexpr = "-k_t*theta"').replace(
    "k_t = { value = 160 }", 'k_t = { assume = "real", value = -160 }')


@pytest.mark.parametrize("text, response, message", [
    (DISC.replace("k_t = { value = 160 }", 'k_t = "positive"'), "free",
     "Disc on a shaft: k_t has no value"),
    (DISC.replace('expr = "M_0*sin(12*t)"', 'expr = "0"'), "forced", "has no load"),
    (DISC, "steady", "no response 'steady'"),
    (RAO, "forced", "dry friction has a free response only"),
    (UNSTABLE, "magnification", "is unstable"),
    (DISC.replace("k_t = { value = 160 }", "k_t = { assume = \"real\", value = 0 }"),
     "free", "it has no k_t"),
])
def test_model_figure_errors(text, response, message):
    """Each refusal names the model and the reason."""
    with pytest.raises(PlotError, match=message):
        model_figure(read_model(text), response=response)


def test_an_unstable_model_is_drawn_growing():
    """k_t = -160 (an inverted pendulum's sign): θ grows like cosh(sqrt(320) t) from rest."""
    text = UNSTABLE.replace("c_t = { value = 0.8 }", "c_t = { assume = \"nonnegative\", value = 0 }")
    fig = model_figure(read_model(text), response="free", t_max=0.2, num=50)
    (times, values), = labelled(fig.axes[0]).values()
    assert_allclose(values, 0.05 * np.cosh(np.sqrt(320) * times), rtol=1e-12)


def test_symvib_plot_draws_a_model_file(tmp_path, capsys):
    path = tmp_path / "disc.toml"
    path.write_text(DISC, encoding="utf-8")
    target = tmp_path / "disc.png"
    assert main(["plot", str(path), "--response", "magnification", "-o", str(target)]) == 0
    assert target.read_bytes().startswith(b"\x89PNG")
    assert main(["plot", str(path), "--zeta", "0.1"]) == 2
    assert "a model file's damping is its own" in capsys.readouterr().err


def test_symvib_plot_draws_a_shipped_model_and_a_figure_of_the_same_name(tmp_path):
    """`harmonic` is Fig. 1 and a shipped model: --response picks the model."""
    model, figure = tmp_path / "model.png", tmp_path / "figure.png"
    assert main(["plot", "harmonic", "--response", "forced", "-o", str(model)]) == 0
    assert main(["plot", "harmonic", "-o", str(figure)]) == 0
    assert model.stat().st_size > 1000 and figure.stat().st_size > 1000
    assert model.read_bytes() != figure.read_bytes()
