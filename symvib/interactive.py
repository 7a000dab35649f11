"""The course in Jupyter: equations shown, exercises graded, figures with sliders.

Three things a lesson needs and that work the same in JupyterLab, in Voilà
and in a notebook stored with its outputs:

* :func:`show` displays a relation as the textbook writes it (ẋ, ẍ, ωn, ζ),
  tagged with its equation number in the lecture note (docs/theory.md);
* :class:`Exercise` holds a question and its reference answer; its
  :meth:`~Exercise.check` grades a student's answer with :func:`symvib.check`
  and shows the verdict and its explanation (an empty answer: "no answer yet").
  Displayed in a kernel with ipywidgets, it is an answer box and a button;
* :func:`free_response`, :func:`magnification`, :func:`unbalance` and
  :func:`transmissibility` are figures with sliders for ζ, r, x0 and v0,
  computed by symvib's evaluators. A slider move redraws only the curves
  (blitting over the fixed axes) and sends one JPEG: a few tens of
  milliseconds for 2000 points (benchmarks/bench_interactive.py). Where no
  kernel runs they are the same figure as a static image.

matplotlib, ipywidgets and IPython are imported where they are used, so
``import symvib.interactive`` needs none of them.

Examples
--------
>>> import sympy as sp
>>> from symvib import t
>>> x0, w = sp.symbols("x_0 omega_n", positive=True)
>>> exercise = Exercise("Write x(t) released from x0 at rest, undamped.",
...                     sp.Eq(sp.Function("x")(t), x0 * sp.cos(w * t)))
>>> print(exercise.check(""))
No answer yet.
>>> print(exercise.check("x(t) = x_0*cos(omega_n*t)").headline)
Correct: equivalent (exact)
"""

from __future__ import annotations

import base64
import html
import io
import re
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Mapping

import numpy as np
import sympy as sp

from .checking import Verdict, check
from .curves import (displacement_transmissibility, magnification_factor, phase_angle,
                     unbalance_ratio)
from .errors import SymvibError, SymvibTypeError
from .latex import relation_latex, relation_text
from .numeric import evaluator
from .sdof import SDOF
from .symbols import r as _r, t as _t, zeta as _zeta

__all__ = ["show", "Exercise", "Feedback", "Control", "InteractiveFigure", "free_response",
           "magnification", "unbalance", "transmissibility"]

_X0, _V0 = sp.symbols("x_0 v_0", real=True)


def show(obj: Any, *, eq: int | str | None = None) -> None:
    """Display ``obj`` in a notebook: a relation in textbook notation, else as IPython would.

    Parameters
    ----------
    obj : sympy object or anything IPython displays
        A relation or expression is shown as LaTeX with ẋ, ẍ for the
        coordinate's derivatives; any other object goes to IPython's display.
    eq : int or str, optional
        The equation number in the lecture note (docs/theory.md), shown as a tag.

    Notes
    -----
    Outside IPython a relation is printed as Unicode text.

    Examples
    --------
    >>> import sympy as sp
    >>> k, m, delta = sp.symbols("k m Delta", positive=True)
    >>> show(sp.Eq(k * delta, m * sp.Symbol("g")), eq=5)
    Δ⋅k = g⋅m    (Eq. 5)
    """
    try:
        from IPython import get_ipython
        from IPython.display import Math, display
    except ImportError:                                  # plain Python: text
        get_ipython = None
    shell = get_ipython() if get_ipython is not None else None
    if isinstance(obj, sp.Basic):
        if shell is None:
            print(relation_text(obj) + (f"    (Eq. {eq})" if eq is not None else ""))
            return
        tag = rf"\qquad\text{{(Eq. {eq})}}" if eq is not None else ""
        display(Math(relation_latex(obj) + tag))
    elif shell is None:
        print(obj)
    else:
        display(obj)


# --- exercises --------------------------------------------------------------------


@dataclass(frozen=True)
class Feedback:
    """A student's answer to an :class:`Exercise` and what the check made of it.

    Attributes
    ----------
    answer : str or sympy object
        The answer as given ("" when none was given yet).
    verdict : Verdict or None
        The verdict of :func:`symvib.check`; None for no answer or an unreadable one.
    error : str or None
        Why the answer could not be read (a :class:`SymvibError`'s message).
    """

    answer: Any
    verdict: Verdict | None = None
    error: str | None = None

    @property
    def correct(self) -> bool:
        """True when the answer is equivalent to the reference."""
        return self.verdict is not None and self.verdict.equivalent

    @property
    def headline(self) -> str:
        """One line: "No answer yet.", "Correct: …", "Not yet: …" or "Cannot read …"."""
        if self.error is not None:
            return "Cannot read the answer."
        if self.verdict is None:
            return "No answer yet."
        return f"{'Correct' if self.correct else 'Not yet'}: {self.verdict.headline()}"

    def __str__(self) -> str:
        if self.error is not None:
            return f"{self.headline} {self.error}"
        if self.verdict is None:
            return self.headline
        return f"{self.headline}\n{self.verdict.explanation}"

    def _repr_pretty_(self, printer, cycle: bool) -> None:     # IPython's text/plain
        printer.text(str(self))

    def _repr_html_(self) -> str:
        graded = self.verdict is not None
        color = "#57606a" if not graded else "#1a7f37" if self.correct else "#b3261e"
        mark = "" if not graded else "\u2714 " if self.correct else "\u2718 "
        text = f'<b style="color:{color}">{mark}{html.escape(self.headline)}</b>'
        if self.error is not None:
            text += f" {html.escape(self.error)}"
        elif self.verdict is None:
            text += " Type your answer (plain text such as <code>x_0*cos(omega_n*t)</code>, or" \
                    " LaTeX) and check it."
        else:
            text += f" {html.escape(self.verdict.explanation)}"
            text += f"<br>$$ {self.verdict._math()} $$"
            if self.verdict.counterexample is not None:
                text += f"<br>Counterexample: {html.escape(str(self.verdict.counterexample))}"
        return f'<div class="symvib-feedback">{text}</div>'


#: Seconds a student's answer may take to check (symvib.check's own default is 5): a
#: classroom server shared by many kernels must not time out a right answer.
CHECK_SECONDS = 30


@dataclass(frozen=True)
class Exercise:
    """A question with a reference answer that :func:`symvib.check` grades.

    Parameters
    ----------
    question : str
        The question, as Markdown.
    reference : sympy object
        The expected answer (a relation such as ``Eq(x(t), ...)`` or an expression).
    hint : str, optional
        Shown, with the verdict, to an answer that is not yet right.
    options : mapping, optional
        Keyword options for :func:`symvib.check` (``assumptions``, ``tolerance``, ...);
        ``timeout`` is :data:`CHECK_SECONDS` unless given.

    Examples
    --------
    >>> import sympy as sp
    >>> k, m = sp.symbols("k m", positive=True)
    >>> exercise = Exercise("What is ωn?", sp.sqrt(k / m), hint="Eq. 7")
    >>> exercise.check("sqrt(k/m)").correct
    True
    >>> print(exercise.check("k/m"))          # doctest: +ELLIPSIS
    Not yet: not equivalent (...)
    ...
    """

    question: str
    reference: sp.Basic
    hint: str | None = None
    options: Mapping = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.question, str):
            raise SymvibTypeError(f"question must be a str, got {type(self.question).__name__}")
        if not isinstance(self.reference, sp.Basic):
            raise SymvibTypeError("reference must be a sympy expression or relation, got "
                                  f"{type(self.reference).__name__}")

    def check(self, answer) -> Feedback:
        """Grade ``answer`` against the reference; an empty answer gives "no answer yet".

        An answer that cannot be read (a typo, an unknown name) gives feedback
        that says why, instead of an error: the student's cell keeps running.
        """
        if answer is None or (isinstance(answer, str) and not answer.strip()) or answer is ...:
            return Feedback(answer="")
        try:
            verdict = check(answer, self.reference,
                            **{"timeout": CHECK_SECONDS, **dict(self.options)})
        except SymvibError as error:
            return Feedback(answer=answer, error=str(error))
        if not verdict.equivalent and self.hint:
            verdict = _with_hint(verdict, self.hint)
        return Feedback(answer=answer, verdict=verdict)

    def widget(self):
        """Return the answer box, a "Check" button and the verdict below them (ipywidgets)."""
        import ipywidgets as widgets

        box = widgets.Text(placeholder="your answer, e.g. x(t) = x_0*cos(omega_n*t)",
                           layout=widgets.Layout(width="32em"), continuous_update=False)
        button = widgets.Button(description="Check", button_style="primary")
        out = widgets.HTMLMath(value=self.check("")._repr_html_())

        def grade(*_):
            out.value = self.check(box.value)._repr_html_()

        button.on_click(grade)
        box.observe(grade, names="value")                 # Enter in the box checks too
        return widgets.VBox([widgets.HTMLMath(value=_markdown_html(self.question)),
                             widgets.HBox([box, button]), out],
                            _dom_classes=["symvib-exercise"])

    def _repr_mimebundle_(self, include=None, exclude=None):
        bundle = {"text/markdown": self.question, "text/plain": self.question}
        if _kernel_with_widgets():
            view = self.widget()._repr_mimebundle_()
            view.pop("text/plain", None)                 # the question, not "VBox(...)"
            bundle.update(view)
        return bundle


def _with_hint(verdict: Verdict, hint: str) -> Verdict:
    return replace(verdict, explanation=f"{verdict.explanation} Hint: {hint}")


def _markdown_html(text: str) -> str:
    """The question for an HTML widget: escaped, **bold** kept, paragraphs kept."""
    shown = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", html.escape(text))
    return "<p>" + shown.replace("\n\n", "</p><p>") + "</p>"


def _kernel_with_widgets() -> bool:
    """True in a running IPython kernel with ipywidgets installed (not a plain shell)."""
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    if shell is None or getattr(shell, "kernel", None) is None:
        return False                     # not a kernel: ipywidgets is not even imported
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        return False
    return True


# --- figures with sliders ---------------------------------------------------------


@dataclass(frozen=True)
class Control:
    """One slider of an :class:`InteractiveFigure`: its name, label, range and start."""

    name: str
    label: str
    low: float
    high: float
    step: float
    value: float

    def __post_init__(self) -> None:
        if not self.low <= self.value <= self.high:
            raise SymvibTypeError(f"control {self.name!r}: value {self.value!r} is outside "
                                  f"[{self.low}, {self.high}]")


#: Points of every curve: the issue's "2000 points".
POINTS = 2000
#: Resolution of the figures, dots per inch (as the lessons' static figures).
DPI = 80


class InteractiveFigure:
    """A matplotlib figure whose curves follow sliders; a static PNG where no kernel runs.

    Built by :func:`free_response`, :func:`magnification`, :func:`unbalance`
    and :func:`transmissibility`. ``update(**values)`` recomputes the curves
    with symvib's evaluators and redraws only them over the stored axes
    (blitting); ``png()`` is the picture as it stands. Displayed in a kernel
    with ipywidgets it is the sliders over the picture; elsewhere the picture.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
    controls : tuple of Control
    values : dict
        The current value of each control.
    """

    def __init__(self, figure, controls, draw: Callable[[dict], bool], artists) -> None:
        self.figure = figure
        self.controls = tuple(controls)
        self.values = {c.name: c.value for c in self.controls}
        self._draw, self._artists = draw, tuple(artists)
        for artist in self._artists:
            artist.set_animated(True)
        self._background = None
        self.update()

    def update(self, **values) -> None:
        """Set some controls (by name) and redraw; a value outside its range is refused.

        Raises
        ------
        SymvibTypeError
            For a name that is not one of the figure's controls, or a value
            that is not a number within the control's range.
        """
        ranges = {c.name: c for c in self.controls}
        for name, value in values.items():
            if name not in ranges:
                raise SymvibTypeError(f"no control named {name!r}; the controls are "
                                      f"{', '.join(ranges)}")
            control = ranges[name]
            if not isinstance(value, (int, float, np.floating, np.integer)) or not (
                    control.low <= value <= control.high):
                raise SymvibTypeError(f"{name} must be a number in [{control.low}, "
                                      f"{control.high}], got {value!r}")
        self.values.update({name: float(value) for name, value in values.items()})
        rescaled = self._draw(self.values)
        canvas = self.figure.canvas
        if rescaled or self._background is None:
            canvas.draw()                                # the axes, without the curves
            self._background = canvas.copy_from_bbox(self.figure.bbox)
        else:
            canvas.restore_region(self._background)
        for artist in self._artists:
            self.figure.draw_artist(artist)

    def png(self) -> bytes:
        """Return the figure as it stands as PNG bytes (stored, and shown without a kernel)."""
        return self._encode("png")

    def redraw(self, **values) -> bytes:
        """What a slider move runs: update the curves and encode the picture as JPEG.

        JPEG (quality 92) because PIL encodes it some twenty times faster than
        PNG at this size, which keeps a move within its budget; the picture
        stored in the notebook stays PNG.
        """
        self.update(**values)
        return self._encode("jpeg")

    def _encode(self, kind: str) -> bytes:
        from PIL import Image

        canvas = self.figure.canvas
        width, height = canvas.get_width_height(physical=True)
        image = Image.frombuffer("RGBA", (width, height), canvas.buffer_rgba()).convert("RGB")
        out = io.BytesIO()
        image.save(out, format=kind, **({"quality": 92} if kind == "jpeg" else {}))
        return out.getvalue()

    def widget(self):
        """Return the sliders over the picture (ipywidgets); each move redraws."""
        import ipywidgets as widgets

        width = self.figure.canvas.get_width_height()[0]
        image = widgets.Image(value=self.png(), format="png", width=width)
        sliders = []
        for control in self.controls:
            slider = widgets.FloatSlider(value=self.values[control.name], min=control.low,
                                         max=control.high, step=control.step,
                                         description=control.label, continuous_update=True,
                                         readout_format=".2f")
            slider.observe(lambda change, name=control.name: _show_frame(
                image, self.redraw(**{name: change["new"]})), names="value")
            sliders.append(slider)
        return widgets.VBox([widgets.HBox(sliders, layout=widgets.Layout(flex_flow="row wrap")),
                             image], _dom_classes=["symvib-figure"])

    def _repr_png_(self) -> bytes:
        return self.png()

    def _repr_mimebundle_(self, include=None, exclude=None):
        shown = ", ".join(f"{c.name} = {self.values[c.name]:g}" for c in self.controls)
        bundle = {"image/png": base64.b64encode(self.png()).decode("ascii"),
                  "text/plain": f"<InteractiveFigure: {shown}>"}
        if _kernel_with_widgets():
            view = self.widget()._repr_mimebundle_()
            view.pop("text/plain", None)
            bundle.update(view)
        return bundle


def _show_frame(image, frame: bytes) -> None:
    """Put a slider move's JPEG into the Image widget (its first picture was a PNG)."""
    with image.hold_sync():
        image.format = "jpeg"
        image.value = frame


def _figure(rows: int = 1, *, height: float = 3.4):
    """A Figure on its own Agg canvas (not pyplot's: nothing is shown behind our back)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=(6.4, height), dpi=DPI, layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    for ax in axes:
        ax.grid(True, alpha=0.4)
    return figure, axes


def _case(z: float) -> str:
    return ("undamped" if z == 0 else "underdamped" if z < 1
            else "critically damped" if z == 1 else "overdamped")


def free_response(*, zeta: float = 0.1, x0: float = 1.0, v0: float = 0.0,
                  duration: float = 30.0, num: int = POINTS) -> InteractiveFigure:
    """Return the free response x(ωn t) with sliders for ζ, x0 and v0 (Eqs. 10, 26-28).

    Computed by the evaluator of the all-case free response of
    ẍ + 2ζωn ẋ + ωn² x = 0 (ωn = 1: time is ωn t, v0 is in units of x ωn).

    Examples
    --------
    >>> figure = free_response(zeta=0.2)
    >>> figure.update(zeta=1.5, v0=1.0)
    >>> figure.png()[:4] == b"\\x89PNG"
    True
    """
    function = _free_evaluator()
    tau = np.linspace(0.0, float(duration), int(num))
    figure, (ax,) = _figure()
    line, = ax.plot(tau, tau * 0, lw=1.6, color="C0")
    label = ax.text(0.98, 0.95, "", transform=ax.transAxes, ha="right", va="top")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set_xlim(tau[0], tau[-1])
    ax.set_xlabel(r"$\omega_n t$")
    ax.set_ylabel(r"$x$")
    ax.set_title("Free vibration: move ζ, x0, v0")

    def draw(values: dict) -> bool:
        x = function(tau, values["zeta"], values["x0"], values["v0"])
        line.set_ydata(x)
        label.set_text(f"ζ = {values['zeta']:.2f}: {_case(values['zeta'])}")
        return _fit_limits(ax, float(np.max(np.abs(x))))

    controls = [Control("zeta", "ζ", 0.0, 3.0, 0.01, zeta),
                Control("x0", "x0", -2.0, 2.0, 0.05, x0),
                Control("v0", "v0", -2.0, 2.0, 0.05, v0)]
    return InteractiveFigure(figure, controls, draw, [line, label])


def _fit_limits(ax, peak: float) -> bool:
    """Keep ±1.25 peak in view; change the limits (True) only when far off."""
    peak = max(peak, 1e-3)
    high = ax.get_ylim()[1]
    if not 1.05 * peak <= high <= 4 * peak:
        ax.set_ylim(-1.25 * peak, 1.25 * peak)
        return True
    return False


def _ratio_figure(curves, title: str, zeta: float, r: float, r_max: float,
                  num: int) -> InteractiveFigure:
    """Curves of r at one ζ, each with a marker at the slider's r and its value."""
    grid = np.linspace(0.0, float(r_max), int(num))
    figure, axes = _figure(len(curves), height=2.2 + 1.6 * len(curves))
    artists, parts = [], []
    for ax, (ylabel, short, function, top, scale) in zip(axes, curves):
        line, = ax.plot(grid, grid * 0, lw=1.6, color="C0")
        point, = ax.plot([r], [0.0], "o", color="C3")
        readout = ax.text(0.98, 0.92, "", transform=ax.transAxes, ha="right", va="top")
        ax.set_ylim(0, top)
        ax.set_ylabel(ylabel)
        artists += [line, point, readout]
        parts.append((line, point, readout, short, function, scale))
    axes[0].set_title(title)
    axes[-1].set_xlim(0, r_max)
    axes[-1].set_xlabel(r"$r = \omega/\omega_n$")

    def draw(values: dict) -> bool:
        z, at = values["zeta"], values["r"]
        where = f"ζ = {z:.2f}, r = {at:.2f}: "            # once: text is slow to draw
        for line, point, readout, short, function, scale in parts:
            line.set_ydata(scale * function(grid, z))
            value = scale * float(function(at, z))
            point.set_data([at], [value])
            readout.set_text(f"{where}{short} = {value:.3g}")
            where = ""
        return False

    controls = [Control("zeta", "ζ", 0.01, 2.0, 0.01, zeta),
                Control("r", "r", 0.0, float(r_max), 0.01, r)]
    return InteractiveFigure(figure, controls, draw, artists)


def magnification(*, zeta: float = 0.2, r: float = 1.0, r_max: float = 3.0,
                  num: int = POINTS) -> InteractiveFigure:
    """Return the magnification X k/F0 and the phase φ against r, sliders ζ, r (Eqs. 35, 36).

    Examples
    --------
    >>> figure = magnification(zeta=0.1)
    >>> figure.update(r=2.0)
    >>> sorted(figure.values.items())
    [('r', 2.0), ('zeta', 0.1)]
    """
    return _ratio_figure([(r"$X k / F_0$", "X k/F0", _curve_evaluator("magnification"), 6.0, 1.0),
                          (r"$\phi$ (degrees)", "φ (°)", _curve_evaluator("phase"), 180.0,
                           180.0 / np.pi)],
                         "Forced vibration: magnification and phase", zeta, r, r_max, num)


def unbalance(*, zeta: float = 0.2, r: float = 1.0, r_max: float = 3.0,
              num: int = POINTS) -> InteractiveFigure:
    """Return the rotating-unbalance curve M X/(m e) against r, sliders ζ and r (Eq. 40).

    Examples
    --------
    >>> unbalance().values
    {'zeta': 0.2, 'r': 1.0}
    """
    curve = (r"$M X / (m e)$", "M X/(m e)", _curve_evaluator("unbalance"), 6.0, 1.0)
    return _ratio_figure([curve],
                         "Rotating unbalance", zeta, r, r_max, num)


def transmissibility(*, zeta: float = 0.2, r: float = 1.0, r_max: float = 3.0,
                     num: int = POINTS) -> InteractiveFigure:
    """Return the transmissibility X/Y against r, sliders ζ and r; isolation past r = √2.

    Examples
    --------
    >>> transmissibility(zeta=0.05).values["zeta"]
    0.05
    """
    figure = _ratio_figure([(r"$X / Y$", "X/Y", _curve_evaluator("transmissibility"), 6.0, 1.0)],
                           "Transmissibility (base motion)", zeta, r, r_max, num)
    ax = figure.figure.axes[0]
    ax.axhline(1.0, color="0.3", lw=0.8)
    ax.axvline(np.sqrt(2.0), color="0.3", lw=0.8, ls="--")
    figure._background = None                            # the new lines belong to the axes
    figure.update()
    return figure


_EVALUATORS: dict = {}


def _free_evaluator():
    """The evaluator of x(t; ζ, x0, v0) for ωn = 1, all cases in one (built once)."""
    if "free" not in _EVALUATORS:
        model = SDOF(1, 2 * _zeta, 1)
        _EVALUATORS["free"] = evaluator(model.free_response(_X0, _V0), [_t, _zeta, _X0, _V0])
    return _EVALUATORS["free"]


_CURVES = {"magnification": magnification_factor, "phase": phase_angle,
           "unbalance": unbalance_ratio, "transmissibility": displacement_transmissibility}


def _curve_evaluator(name: str):
    """The evaluator of one curve in (r, ζ) (built once)."""
    if name not in _EVALUATORS:
        _EVALUATORS[name] = evaluator(_CURVES[name](_r, _zeta), [_r, _zeta])
    return _EVALUATORS[name]
