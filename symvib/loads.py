"""Forcing in time: pulses, ramps, delays, impulses, and periodic forces as Fourier series.

Every load is a plain SymPy expression of ``symvib.t``, built on ``Heaviside``
and ``DiracDelta``, so it can be the ``forcing`` of an ``SDOF`` and be printed,
differentiated and evaluated like any other expression.

Convention at a jump, stated once: a load switched on at t = a is written
``Heaviside(t - a, 1)``, which is 1 *at* t = a (SymPy's plain ``Heaviside(0)``
is 1/2). A pulse of duration t1 is therefore on over [0, t1) and off from
t1 on. The value at a single instant changes no response; it only fixes what
the expression prints and evaluates to there.

:func:`decompose` writes any such forcing as Σ gᵢ(t − aᵢ) H(t − aᵢ) plus
impulses Σ Iⱼ δ(t − bⱼ), the form the shift theorem of the Laplace transform
takes term by term (:mod:`symvib.transient`).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import mpmath
import sympy as sp

from ._memo import Memo
from ._sympify import sympify_strict
from ._verify import require_zero
from .errors import ModelError, SymvibTypeError, UnsupportedForcingError
from .symbols import t

__all__ = [
    "Decomposition",
    "FourierSeries",
    "decompose",
    "delayed",
    "fourier_series",
    "half_sine_pulse",
    "impulse",
    "is_switched",
    "known_sign",
    "ramp",
    "rectangular_pulse",
    "triangular_pulse",
]


# --- validation -------------------------------------------------------------------


def _amplitude(value, name: str) -> sp.Expr:
    value = sympify_strict(value, what=name)
    if value.has(t):
        raise ModelError(f"{name} must be a constant, got {value}, which depends on time t")
    if value.is_extended_real is False:
        raise ModelError(f"{name} must be real, got {value}")
    return value


def _duration(value, name: str) -> sp.Expr:
    """A duration known to be positive (a symbol needs ``positive=True``)."""
    value = _amplitude(value, name)
    if value.is_positive:
        return value
    if value.is_nonpositive:
        raise ModelError(f"{name} must be positive, got {value}")
    raise ModelError(
        f"{name} must be positive, got {value}, whose sign is not known; "
        "declare its symbols positive=True"
    )


def _start(value, name: str) -> sp.Expr:
    """A time known to be >= 0."""
    value = _amplitude(value, name)
    if value.is_nonnegative:
        return value
    if value.is_negative:
        raise ModelError(f"{name} must be >= 0, got {value}")
    raise ModelError(
        f"{name} must be >= 0, got {value}, whose sign is not known; "
        "declare its symbols nonnegative=True or positive=True"
    )


def _on(a) -> sp.Expr:
    """H(t - a), 1 at the jump: the load is on from t = a."""
    return sp.Heaviside(t - a, 1)


def _segments(pieces) -> sp.Expr:
    """Σ fᵢ(t) [H(t - aᵢ) - H(t - aᵢ₊₁)] over ``[(a0, f0), (a1, f1), ..., (an, None)]``."""
    total = sp.Integer(0)
    for (start, expr), (end, _) in itertools.pairwise(pieces):
        if expr is not None and sp.simplify(end - start) != 0:
            total += expr * (_on(start) - _on(end))
    return total


# --- the loads ----------------------------------------------------------------------


def rectangular_pulse(F0, t1) -> sp.Expr:
    """Return the rectangular pulse F0 for 0 <= t < t1, zero otherwise.

    Parameters
    ----------
    F0 : expression
        The force while the pulse lasts (real).
    t1 : expression
        The duration, positive.

    Returns
    -------
    Expr
        ``F0*(Heaviside(t, 1) - Heaviside(t - t1, 1))``: a step up at t = 0
        and a step down at t = t1.

    Raises
    ------
    ModelError
        If ``t1`` is not known to be positive, or ``F0`` depends on t.

    Examples
    --------
    >>> import sympy as sp
    >>> F0, t1 = sp.symbols("F_0 t_1", positive=True)
    >>> rectangular_pulse(F0, t1)
    F_0*(Heaviside(t, 1) - Heaviside(t - t_1, 1))
    >>> rectangular_pulse(2, 3).subs(t, 3)
    0
    """
    F0 = _amplitude(F0, "pulse amplitude F0")
    t1 = _duration(t1, "pulse duration t1")
    return F0 * (_on(0) - _on(t1))


def half_sine_pulse(F0, t1) -> sp.Expr:
    """Return the half-sine pulse F0 sin(π t/t1) for 0 <= t < t1, zero otherwise.

    Examples
    --------
    >>> import sympy as sp
    >>> F0, t1 = sp.symbols("F_0 t_1", positive=True)
    >>> half_sine_pulse(F0, t1)
    F_0*(Heaviside(t, 1) - Heaviside(t - t_1, 1))*sin(pi*t/t_1)
    """
    F0 = _amplitude(F0, "pulse amplitude F0")
    t1 = _duration(t1, "pulse duration t1")
    return F0 * sp.sin(sp.pi * t / t1) * (_on(0) - _on(t1))


def triangular_pulse(F0, t1, *, peak=None) -> sp.Expr:
    """Return a triangular pulse of duration t1 rising linearly to F0 at t = peak.

    Parameters
    ----------
    F0 : expression
        The peak force.
    t1 : expression
        The duration, positive.
    peak : expression, optional
        The time of the peak, 0 <= peak <= t1; t1/2 by default (the symmetric
        pulse). ``peak=0`` is the decaying blast load F0 (1 - t/t1), which
        jumps to F0 at t = 0; ``peak=t1`` rises to F0 and drops to zero.

    Returns
    -------
    Expr
        F0 t/peak on [0, peak), F0 (t1 - t)/(t1 - peak) on [peak, t1), zero
        elsewhere, written with ``Heaviside(t - a, 1)`` windows.

    Raises
    ------
    ModelError
        If ``t1`` is not positive or ``peak`` is not in [0, t1].

    Examples
    --------
    >>> triangular_pulse(2, 4)
    t*(Heaviside(t, 1) - Heaviside(t - 2, 1)) + (4 - t)*(-Heaviside(t - 4, 1) + Heaviside(t - 2, 1))
    >>> triangular_pulse(1, 2, peak=0)
    (1 - t/2)*(Heaviside(t, 1) - Heaviside(t - 2, 1))
    """
    F0 = _amplitude(F0, "pulse amplitude F0")
    t1 = _duration(t1, "pulse duration t1")
    tp = t1 / 2 if peak is None else _start(peak, "peak time")
    if (t1 - tp).is_negative:
        raise ModelError(f"peak time must lie in [0, t1] = [0, {t1}], got {tp}")
    rising = None if tp.is_zero else F0 * t / tp
    falling = None if (t1 - tp).is_zero else F0 * (t1 - t) / (t1 - tp)
    return _segments([(sp.Integer(0), rising), (tp, falling), (t1, None)])


def ramp(F0, t1) -> sp.Expr:
    """Return the ramp load rising linearly from 0 to F0 at t = t1, then held at F0.

    Examples
    --------
    >>> ramp(3, 2)
    3*t*Heaviside(t, 1)/2 - 3*(t - 2)*Heaviside(t - 2, 1)/2
    """
    F0 = _amplitude(F0, "ramp force F0")
    t1 = _duration(t1, "ramp rise time t1")
    return F0 / t1 * (t * _on(0) - (t - t1) * _on(t1))


def impulse(I, t0=0) -> sp.Expr:
    """Return the impulse I δ(t - t0): a momentum I delivered at t = t0 >= 0.

    At t0 = 0 the whole impulse counts in :func:`symvib.transient.response`:
    x'(0+) = v0 + I/m.

    Examples
    --------
    >>> impulse(20)
    20*DiracDelta(t)
    >>> impulse(10, 0.2)
    10*DiracDelta(t - 1/5)
    """
    I = _amplitude(I, "impulse I")
    t0 = _start(t0, "impulse time t0")
    return I * sp.DiracDelta(t - t0)


def delayed(f, t0) -> sp.Expr:
    """Return the load ``f`` applied t0 later: f(t - t0), zero before t0.

    A load already zero before t = 0 (built from :func:`rectangular_pulse`,
    :func:`impulse`, ...) is shifted as it is; any other (a constant, a
    sinusoid) is also switched on at t0 by ``Heaviside(t - t0, 1)``.

    Examples
    --------
    >>> import sympy as sp
    >>> delayed(rectangular_pulse(1, 2), 1)
    -Heaviside(t - 3, 1) + Heaviside(t - 1, 1)
    >>> delayed(5, 2)
    5*Heaviside(t - 2, 1)
    """
    f = sympify_strict(f, what="load f")
    t0 = _start(t0, "delay t0")
    shifted = f.subs(t, t - t0)
    return shifted if _causal(f) else shifted * _on(t0)


# --- decomposition into shifted pieces -------------------------------------------------


def known_sign(expr: sp.Expr, what: str):
    """True if expr > 0, False if expr < 0, None if it is zero; raise if undecided.

    Raises
    ------
    ModelError
        Naming ``what`` the sign is of, when neither the numbers nor the
        assumptions decide it.
    """
    for simplified in (False, True):            # simplify only what the assumptions leave open
        candidate = sp.simplify(expr) if simplified else expr
        if candidate.is_zero:
            return None
        if candidate.is_positive:
            return True
        if candidate.is_negative:
            return False
    raise ModelError(
        f"cannot decide the sign of {expr} ({what}) from the values or assumptions given; "
        "give numbers or declare the symbols positive=True"
    )


def _linear(arg: sp.Expr, name: str):
    """``arg`` as α t + β, (α, β); raise for anything else."""
    poly = sp.Poly(arg, t) if arg.is_polynomial(t) else None
    if poly is None or poly.degree() != 1:
        raise UnsupportedForcingError(
            f"the {name} {arg} is not linear in t; symvib handles jumps and impulses at fixed times"
        )
    alpha, beta = poly.all_coeffs()
    return alpha, beta


def _piecewise_indicator(cond) -> sp.Expr:
    """The condition (on t, linear, possibly an And/Or) as a sum of Heaviside products."""
    if cond is sp.true:
        return sp.Integer(1)
    if cond is sp.false:
        return sp.Integer(0)
    if isinstance(cond, sp.And):
        return sp.Mul(*(_piecewise_indicator(c) for c in cond.args))
    if isinstance(cond, sp.Not):
        return 1 - _piecewise_indicator(cond.args[0])
    if isinstance(cond, sp.Or):
        a, rest = cond.args[0], sp.Or(*cond.args[1:])
        ia, ir = _piecewise_indicator(a), _piecewise_indicator(rest)
        return ia + ir - ia * ir
    if isinstance(cond, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)):
        diff = cond.lhs - cond.rhs                       # the relation is diff < 0, ... , diff > 0
        alpha, beta = _linear(diff, "Piecewise condition")
        above = isinstance(cond, (sp.StrictGreaterThan, sp.GreaterThan))   # diff > 0
        positive = known_sign(alpha, "the slope of a Piecewise condition")
        rising = above == bool(positive)                  # holds for t past the break
        step = _on(-beta / alpha)
        return step if rising else 1 - step
    raise UnsupportedForcingError(
        f"the Piecewise condition {cond} is not an interval of t; write it with <, <=, >, >= "
        "on expressions linear in t"
    )


def _from_piecewise(expr: sp.Expr) -> sp.Expr:
    """``expr`` with each Piecewise in t rewritten with Heaviside windows."""
    def convert(pw):
        total, before = sp.Integer(0), sp.Integer(1)
        for value, cond in pw.args:
            holds = _piecewise_indicator(cond)
            total += value * holds * before
            before = before * (1 - holds)
        return total
    return expr.replace(lambda e: isinstance(e, sp.Piecewise) and e.has(t), convert)


def is_switched(forcing) -> bool:
    """Whether ``forcing`` holds a switch, an impulse or a ``Piecewise`` in t.

    Such a load is solved by :func:`symvib.transient.response` (the Laplace
    route), not by the harmonic steady state of :mod:`symvib.forced`.

    Examples
    --------
    >>> import sympy as sp
    >>> is_switched(rectangular_pulse(1, 2)), is_switched(impulse(3)), is_switched(sp.sin(t))
    (True, True, False)
    """
    forcing = sympify_strict(forcing, what="forcing")
    return forcing.has(sp.Heaviside, sp.DiracDelta) or any(
        p.has(t) for p in forcing.atoms(sp.Piecewise))


def _causal(f: sp.Expr) -> bool:
    """Whether every term of ``f`` holds a switch-on factor at a time >= 0."""
    for term in sp.Add.make_args(sp.expand(f)):
        starts = []
        for factor in sp.Mul.make_args(term):
            base = factor.base if factor.is_Pow and factor.exp.is_positive else factor
            if isinstance(base, (sp.Heaviside, sp.DiracDelta)):
                alpha, beta = _linear(base.args[0], "argument")
                if alpha.is_positive:
                    starts.append(-beta / alpha)
        if not any(a.is_nonnegative for a in starts):
            return False
    return True


@dataclass(frozen=True)
class Decomposition:
    """A load written as Σ gᵢ(t − aᵢ) H(t − aᵢ) + Σ Iⱼ δ(t − bⱼ), valid for t >= 0.

    Attributes
    ----------
    steps : tuple of (a, g)
        Switch-on times a >= 0 (ascending, distinct) and the expressions
        g(τ) switched on there, in the variable ``tau`` (τ = t - a).
    impulses : tuple of (b, I)
        Impulse times b >= 0 (ascending) and their impulses.
    tau : Symbol
        The local time of the pieces.
    """

    steps: tuple
    impulses: tuple
    tau: sp.Symbol

    @property
    def breaks(self) -> tuple:
        """The ascending times at which the load switches or strikes, 0 first."""
        times = [sp.Integer(0)] + [a for a, _ in self.steps] + [b for b, _ in self.impulses]
        return tuple(_sorted_distinct(times))

    def on_interval(self, index: int) -> sp.Expr:
        """The load, a function of t, between break ``index`` and the next."""
        start = self.breaks[index]
        return sp.Add(*(g.subs(self.tau, t - a) for a, g in self.steps
                        if known_sign(start - a, "break order") is not False))


def _sorted_distinct(times) -> list:
    result: list = []
    for time in times:
        if any(known_sign(time - known, "break order") is None for known in result):
            continue
        result.append(time)
    # insertion sort by decided comparisons (few breaks)
    ordered: list = []
    for time in result:
        index = 0
        while index < len(ordered) and known_sign(time - ordered[index], "break order"):
            index += 1
        ordered.insert(index, time)
    return ordered


def _switch(factor):
    """A Heaviside factor as (start a, rising): H(t - a) if rising, 1 - H(t - a) if not."""
    alpha, beta = _linear(factor.args[0], "Heaviside argument")
    rising = known_sign(alpha, "the slope of a Heaviside argument")
    return -beta / alpha, rising


def decompose(forcing) -> Decomposition:
    """Write a load as shifted pieces switched on by ``Heaviside`` and impulses, for t >= 0.

    Parameters
    ----------
    forcing : expression of t
        Sums of products of expressions of t with ``Heaviside`` of arguments
        linear in t, ``DiracDelta`` of such arguments, and ``Piecewise`` in t
        over intervals. Terms without a switch count from t = 0.

    Returns
    -------
    Decomposition
        What happens before t = 0 is dropped: a switch at a < 0 is on from 0,
        an impulse at b < 0 is already in the initial conditions.

    Raises
    ------
    UnsupportedForcingError
        For a Heaviside or DiracDelta of an argument not linear in t, or a
        derivative of DiracDelta.
    ModelError
        If the order of two break points is not known from the assumptions.

    Examples
    --------
    >>> d = decompose(rectangular_pulse(2, 3) + impulse(5, 1))
    >>> d.steps
    ((0, 2), (3, -2))
    >>> d.impulses
    ((1, 5),)
    >>> d.breaks
    (0, 1, 3)
    """
    forcing = sympify_strict(forcing, what="forcing")
    return _DECOMPOSED.get_or(forcing, lambda: _decompose_computed(forcing))


#: The decompositions of this process, by load: the Laplace route, the peaks, the shock
#: spectrum and the derivation each ask for the decomposition of the same load, and each
#: is checked on every interval (seconds for a long one). Bounded.
_DECOMPOSED = Memo(256)


def _decompose_computed(forcing: sp.Expr) -> Decomposition:
    """:func:`decompose`, computed."""
    forcing = _from_piecewise(forcing)
    tau = sp.Dummy("tau", real=True)
    steps: dict = {}
    impulses: dict = {}
    for term in sp.Add.make_args(sp.expand(forcing)):
        _add_term(term, steps, impulses)
    step_list = [(a, steps[a]) for a in _sorted_distinct(list(steps))]
    step_list = [(a, sp.expand(g.subs(t, tau + a))) for a, g in step_list]
    step_list = tuple((a, g) for a, g in step_list if g != 0)
    impulse_list = tuple((b, impulses[b]) for b in _sorted_distinct(list(impulses))
                         if impulses[b] != 0)
    result = Decomposition(step_list, impulse_list, tau)
    breaks = result.breaks
    for index, start in enumerate(breaks):
        inside = (start + breaks[index + 1]) / 2 if index + 1 < len(breaks) else start + 1
        require_zero(_value_inside(forcing, inside) - result.on_interval(index),
                     what=f"the load's pieces on the interval from t = {start}")
    return result


def _value_inside(forcing: sp.Expr, inside: sp.Expr) -> sp.Expr:
    """The forcing off its jumps and impulses: each switch at its value at t = ``inside``."""
    def level(h):
        above = known_sign(h.args[0].subs(t, inside), "a switch against an interval")
        return sp.Integer(1 if above else 0)
    return forcing.replace(sp.DiracDelta, lambda *args: sp.Integer(0)).replace(
        lambda e: isinstance(e, sp.Heaviside), level)


def _add_term(term, steps: dict, impulses: dict) -> None:
    """Add one product term to ``steps`` {a: g(t)} and ``impulses`` {b: I}."""
    switches, deltas, rest = [], [], sp.Integer(1)
    for factor in sp.Mul.make_args(term):
        base, power = factor.as_base_exp()
        if isinstance(base, sp.Heaviside) and power.is_Integer and power > 0:
            switches.append(_switch(base))
        elif isinstance(base, sp.DiracDelta):
            if len(base.args) > 1 and base.args[1] != 0 or power != 1:
                raise UnsupportedForcingError(
                    f"the load holds {factor}; symvib handles impulses DiracDelta(t - b), "
                    "not their derivatives or powers"
                )
            deltas.append(base)
        elif factor.has(sp.Heaviside, sp.DiracDelta):
            raise UnsupportedForcingError(
                f"the load holds {factor}; write switches as Heaviside(t - a) factors"
            )
        else:
            rest *= factor
    if len(deltas) > 1:
        raise UnsupportedForcingError(f"the load holds a product of impulses, {term}")
    # expand the product of switches: each falling switch is 1 - H(t - a)
    products = [(sp.Integer(1), [])]
    for start, rising in switches:
        if rising:
            products = [(c, on + [start]) for c, on in products]
        else:
            products = [(c, on) for c, on in products] + [(-c, on + [start]) for c, on in products]
    if deltas:
        alpha, beta = _linear(deltas[0].args[0], "DiracDelta argument")
        b = -beta / alpha
        if known_sign(b, "an impulse time") is False:
            return                                     # before t = 0: in the initial state
        weight = rest.subs(t, b) / abs(alpha)
        for c, on in products:
            if all(known_sign(b - a, "an impulse against a switch") is not False for a in on):
                impulses[b] = impulses.get(b, 0) + c * weight
        return
    for c, on in products:
        starts = [a if known_sign(a, "a switch time") else sp.Integer(0) for a in on]
        start = _sorted_distinct(starts)[-1] if starts else sp.Integer(0)
        steps[start] = steps.get(start, 0) + c * rest


# --- Fourier series -----------------------------------------------------------------


@dataclass(frozen=True)
class FourierSeries:
    """The truncated Fourier series of a periodic force f of period T.

    f(t) ≈ a0 + Σₙ [aₙ cos(n ω₀ t) + bₙ sin(n ω₀ t)], ω₀ = 2π/T, n = 1 … N.

    Attributes
    ----------
    period : Expr
        T.
    a0 : Expr
        The mean value (1/T) ∫₀ᵀ f dt (not its double, as some texts write it).
    a, b : tuple of Expr
        The cosine and sine coefficients a₁ … a_N, b₁ … b_N.
    expression : Expr
        The truncated series, a function of t.
    mean_square : Expr
        (1/T) ∫₀ᵀ f² dt.
    mean_square_error : Expr
        (1/T) ∫₀ᵀ (f − series)² dt = mean_square − a0² − ½ Σ (aₙ² + bₙ²) (Parseval).
    exact : bool
        Whether every integral was evaluated exactly; if not, those that were
        not are mpmath quadratures to 30 significant digits (Floats).
    """

    period: sp.Expr
    a0: sp.Expr
    a: tuple
    b: tuple
    expression: sp.Expr
    mean_square: sp.Expr
    mean_square_error: sp.Expr
    exact: bool

    @property
    def rms_error(self) -> sp.Expr:
        """The RMS truncation error, sqrt(mean_square_error)."""
        return sp.sqrt(self.mean_square_error)

    @property
    def fundamental(self) -> sp.Expr:
        """ω₀ = 2π/T."""
        return 2 * sp.pi / self.period


_ELEMENTARY = (sp.sin, sp.cos, sp.exp)


def _elementary(expr: sp.Expr) -> bool:
    """Whether ``expr`` is a polynomial in t, exp, sin, cos of linear arguments (integrable)."""
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.Function) and node.has(t):
            if not isinstance(node, _ELEMENTARY) or not node.args[0].is_polynomial(t) \
                    or sp.degree(node.args[0], t) > 1:
                return False
        elif node.is_Pow and node.has(t) and not (node.exp.is_Integer and node.exp > 0) \
                and not (node.base.is_number and node.base.is_positive and node.exp.is_polynomial(t)):
            return False
    return True


def _integral(expr: sp.Expr, lo: sp.Expr, hi: sp.Expr) -> tuple[sp.Expr, bool]:
    """∫ expr dt over [lo, hi]: exactly for elementary pieces, else mpmath at 30 digits."""
    if _elementary(expr):
        expanded = sp.expand(expr)
        antiderivative = sp.integrate(expanded, t)      # entire: F(hi) - F(lo), no limits
        if not antiderivative.has(sp.Integral, sp.Piecewise):
            value = antiderivative.subs(t, hi) - antiderivative.subs(t, lo)
        else:
            value = sp.integrate(expanded, (t, lo, hi))
        if not value.has(sp.Integral):
            return sp.simplify(value), True
    if (expr.free_symbols - {t}) or not (lo.is_number and hi.is_number):
        raise UnsupportedForcingError(
            f"the Fourier integral of {expr} over [{lo}, {hi}] does not evaluate in closed form, "
            "and it holds symbols, so it cannot be computed numerically"
        )
    function = sp.lambdify(t, expr, modules="mpmath")
    with mpmath.workdps(40):
        value = mpmath.quad(function, [mpmath.mpf(sp.N(lo, 50)), mpmath.mpf(sp.N(hi, 50))])
    return sp.Float(value, 30), False


def fourier_series(f, period, terms: int) -> FourierSeries:
    """Return the Fourier series of the periodic force given over one period, to N terms.

    Parameters
    ----------
    f : expression of t
        The force over one period [0, T): an expression, a ``Piecewise`` in
        t, or Heaviside windows (such as :func:`rectangular_pulse`).
    period : expression
        T, positive.
    terms : int
        N >= 1, the number of harmonics kept.

    Returns
    -------
    FourierSeries
        Coefficients exact where SymPy integrates the pieces of f (polynomials,
        exponentials, sines and cosines of t); otherwise mpmath quadratures to
        30 digits, and ``exact`` is False. The truncation error is stated as
        the mean square error through Parseval's identity.

    Raises
    ------
    ModelError
        If the period is not positive.
    SymvibTypeError
        If ``terms`` is not a positive integer.

    Examples
    --------
    A square wave, +1 on the first half period and -1 on the second:

    >>> import sympy as sp
    >>> wave = sp.Piecewise((1, t < sp.pi), (-1, True))
    >>> series = fourier_series(wave, 2 * sp.pi, 3)
    >>> series.a0, series.a, series.b
    (0, (0, 0, 0), (4/pi, 0, 4/(3*pi)))
    >>> series.mean_square_error
    1 - 80/(9*pi**2)
    """
    if isinstance(terms, bool) or not isinstance(terms, int) or terms < 1:
        raise SymvibTypeError(f"terms must be a positive integer, got {terms!r}")
    T = _duration(period, "period T")
    f = sympify_strict(f, what="periodic force f")
    d = decompose(f)
    if d.impulses:
        raise UnsupportedForcingError("a periodic train of impulses has no convergent Fourier series")
    edges = [b for b in d.breaks if known_sign(T - b, "a break against the period")] + [T]
    pieces = [(edges[i], edges[i + 1], d.on_interval(i)) for i in range(len(edges) - 1)]
    exact = True

    def mean(weight) -> sp.Expr:
        nonlocal exact
        total = sp.Integer(0)
        for lo, hi, piece in pieces:
            value, was_exact = _integral(piece * weight, lo, hi)
            exact = exact and was_exact
            total += value
        return sp.simplify(total / T)

    w0 = 2 * sp.pi / T
    a0 = mean(1)
    a = tuple(2 * mean(sp.cos(n * w0 * t)) for n in range(1, terms + 1))
    b = tuple(2 * mean(sp.sin(n * w0 * t)) for n in range(1, terms + 1))
    squares = sp.Integer(0)
    for lo, hi, piece in pieces:
        value, was_exact = _integral(piece**2, lo, hi)
        exact = exact and was_exact
        squares += value
    mean_square = sp.simplify(squares / T)
    expression = a0 + sp.Add(*(a[n - 1] * sp.cos(n * w0 * t) + b[n - 1] * sp.sin(n * w0 * t)
                               for n in range(1, terms + 1)))
    error = sp.simplify(mean_square - a0**2 - sp.Add(*(ai**2 + bi**2 for ai, bi in zip(a, b))) / 2)
    return FourierSeries(T, a0, a, b, expression, mean_square, error, exact)
