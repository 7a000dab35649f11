"""The response to pulses, ramps, delayed loads and impulses, by the Laplace transform.

The textbook route: with X(s) the transform of x(t),

    X(s) = [F(s) + m (s x0 + v0) + c x0] / (m s² + c s + k),

and the load written by :func:`symvib.loads.decompose` as Σ gᵢ(t − aᵢ) H(t − aᵢ)
plus impulses Iⱼ δ(t − bⱼ), whose transform is Σ e^{−aᵢ s} Gᵢ(s) + Σ Iⱼ e^{−bⱼ s}.
By the shift theorem each e^{−a s} R(s) inverts to r(t − a) H(t − a), r the
inverse of the rational function R(s) = G(s)/(m s² + c s + k). Each r is
computed here by partial fractions in the Heaviside expansion form, the sum
of the residues of R(s) e^{st} at its poles, which are known: the roots of the
characteristic equation in the parameters of the damping case (−σ ± iωd,
±iωn, −ωn twice, −p and −q; Eqs. 19-28) and the poles of G (n!/(s − μ)^{n+1}
for each tⁿ e^{μt} of the load). A forcing pole equal to a characteristic
root (resonance) raises the pole's order; complex poles are taken in
conjugate pairs, 2 Re(residue), so the result is real.

SymPy's own ``inverse_laplace_transform`` is not used: on the half-sine pulse
with a damped system it takes seconds and returns unevaluated transforms.

The result is verified before it is returned: on each interval between the
load's break points it solves m x'' + c x' + k x = F(t); x is continuous at
each break and x' jumps there by I/m at an impulse I; and it meets x(0) = x0,
x'(0+) = v0 + I₀/m (an impulse at t = 0 counts whole). All of it is proved
piece by piece: each r(t − a) switched on at a break solves the equation with
the load piece switched on there, from r(0) = 0, r'(0) = I/m (the response
on an interval less that on the one before is the piece switched on between
them), on the coefficients of r (:func:`symvib._verify.solves`).

Also: the first peak, overshoot and settling time of a response (exact where
the response allows, else refined with mpmath), and the shock spectrum of a
pulse. The route itself is in :mod:`symvib.laplace`; its :func:`response` is
importable from here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp

from ._sympify import sympify_strict
from ._verify import is_identically_zero
from .damping import DampingCase
from .errors import ModelError
# the Laplace route lives in symvib.laplace; response stays importable from here
from .laplace import _solve, _terms, response
from .loads import decompose
from .numeric import evaluator
from .symbols import t

__all__ = ["Peak", "first_peak", "overshoot", "response", "settling_time", "shock_spectrum"]


# --- peaks of a response --------------------------------------------------------------


@dataclass(frozen=True)
class Peak:
    """A maximum of a response: its time and value (exact, or Floats refined to 1e-12)."""

    time: sp.Expr
    value: sp.Expr
    exact: bool


def _numeric_response(expr, what: str) -> sp.Expr:
    expr = expr.rhs if isinstance(expr, sp.Equality) else sympify_strict(expr, what=what)
    extra = expr.free_symbols - {t}
    if extra:
        raise ModelError(
            f"{what} needs a response with numbers for its parameters; it holds "
            f"{sorted(map(str, extra))} (substitute values first)"
        )
    return expr


def _rates(expr: sp.Expr) -> list:
    """|coefficients of t| in the arguments of exp, sin and cos: the response's time scales."""
    rates = []
    for f in expr.atoms(sp.exp, sp.sin, sp.cos):
        slope = sp.expand(f.args[0]).coeff(t)
        if slope != 0:
            rates.append(abs(complex(slope)))
    return rates


def _grid(expr: sp.Expr, breaks) -> tuple:
    """(step, horizon) for scanning ``expr``: ~50 points per shortest time scale."""
    rates = _rates(expr)
    last = float(breaks[-1])
    if not rates:
        return max(last, 1.0) / 400, 10 * max(last, 1.0)
    return 1 / (8 * max(rates)), last + 60 / min(rates)


def _intervals(expr: sp.Expr):
    """[(lo, hi, piece)] with the Heaviside-free piece of ``expr`` on [lo, hi), hi = inf last."""
    d = decompose(expr)
    breaks = d.breaks
    return [(breaks[i], breaks[i + 1] if i + 1 < len(breaks) else sp.oo, d.on_interval(i))
            for i in range(len(breaks))]


def _single_frequency_root(derivative: sp.Expr, near: float):
    """An exact root of A(t) e^{αt}(P cos βt + Q sin βt) = 0 near ``near``, for constant P, Q."""
    groups: dict = {}
    for coefficient, dependent in _terms(derivative, t):
        groups[dependent] = groups.get(dependent, 0) + coefficient
    envelope, pair = None, {}
    for dependent, coefficient in groups.items():
        trig = [f for f in sp.Mul.make_args(dependent) if isinstance(f, (sp.sin, sp.cos))]
        rest = dependent / sp.Mul(*trig)
        if len(trig) != 1 or (envelope is not None and rest != envelope):
            return None
        envelope = rest
        pair[trig[0].func, sp.expand(trig[0].args[0] / t)] = coefficient
    betas = {beta for _, beta in pair}
    if len(betas) != 1 or envelope.has(t) and not isinstance(envelope, sp.exp):
        return None
    beta = betas.pop()
    P, Q = pair.get((sp.cos, beta), 0), pair.get((sp.sin, beta), 0)
    base = sp.pi / 2 if Q == 0 else sp.atan(-P / Q)                  # β t = base + n π
    n = round((float(beta) * near - float(base)) / math.pi)
    return (base + n * sp.pi) / beta


def _refine(function, lo: float, hi: float) -> mpmath.mpf:
    with mpmath.workdps(30):
        return mpmath.findroot(function, (mpmath.mpf(lo), mpmath.mpf(hi)), solver="anderson",
                               tol=1e-28)


def first_peak(expr) -> Peak:
    """Return the time and value of the first maximum of a response for t > 0.

    Parameters
    ----------
    expr : Eq or expression of t
        A response with numbers for its parameters, such as
        ``response(...)`` (Heaviside pieces allowed).

    Returns
    -------
    Peak
        Exact when x'(t) on the interval of the peak has one frequency,
        e^{αt}(P cos βt + Q sin βt) (a step or impulse response: t = π/ωd), or
        is a polynomial; else refined with mpmath to 1e-12 (``exact=False``).

    Raises
    ------
    ModelError
        If the response holds symbols other than t, or has no maximum within
        sixty of its slowest time scales.

    Examples
    --------
    >>> from symvib import SDOF
    >>> from symvib.excitation import step_response
    >>> first_peak(step_response(SDOF(1, 0, 4), 8))
    Peak(time=pi/2, value=4, exact=True)
    """
    expr = _numeric_response(expr, "first_peak")
    pieces = _intervals(expr)
    step, horizon = _grid(expr, [lo for lo, _, _ in pieces])
    slope_before = None
    for lo, hi, piece in pieces:
        derivative = piece.diff(t)
        f = evaluator(derivative, [t])
        end = min(float(hi), horizon)
        grid = np.linspace(float(lo), end, max(int((end - float(lo)) / step), 2) + 1)
        values = np.asarray(f(grid), dtype=float) * np.ones_like(grid)
        if slope_before is not None and slope_before > 0 and values[0] < 0:
            return Peak(lo, sp.nsimplify(piece.subs(t, lo)) if lo.is_Rational else piece.subs(t, lo),
                        True)
        down = np.nonzero((values[:-1] > 0) & (values[1:] <= 0))[0]
        if down.size:
            i = down[0]
            return _peak_at(piece, derivative, grid[i], grid[i + 1])
        slope_before = values[-1]
        if end >= horizon:
            break
    raise ModelError("the response has no maximum for t > 0 within the time scanned")


def _peak_at(piece, derivative, lo: float, hi: float) -> Peak:
    g = sp.lambdify(t, derivative, modules="mpmath")
    root = _refine(g, lo, hi)
    exact = None
    if derivative.is_polynomial(t):
        roots = [r for r in sp.Poly(derivative, t).real_roots() if abs(float(r) - float(root)) < 1e-9]
        exact = roots[0] if roots else None
    else:
        candidate = _single_frequency_root(derivative, float(root))
        if candidate is not None and abs(float(candidate) - float(root)) < 1e-9:
            exact = candidate
    if exact is not None:
        return Peak(sp.simplify(exact), sp.simplify(piece.subs(t, exact)), True)
    time = sp.Float(root, 30)
    return Peak(time, sp.Float(sp.N(piece.subs(t, time), 30), 30), False)


def _final_value(piece: sp.Expr) -> sp.Expr:
    """lim x(t), t → ∞, of the last piece: its constant terms, the rest decaying (checked)."""
    final = sp.Integer(0)
    for coefficient, dependent in _terms(piece, t):
        if dependent == 1:
            final += coefficient
            continue
        rates = [sp.expand(f.args[0]).coeff(t) for f in sp.Mul.make_args(dependent)
                 if isinstance(f, sp.exp)]
        if not rates or not sp.Add(*rates).is_negative:
            raise ModelError(f"the response does not settle: its term {coefficient * dependent} "
                             "does not decay")
    return sp.simplify(final)


def overshoot(expr) -> sp.Expr:
    """Return the overshoot (x_max − x_∞)/x_∞ of a step response, x_max its first peak.

    Exact where :func:`first_peak` is; for the underdamped step response it is
    exp(−ζπ/sqrt(1 − ζ²)).

    Raises
    ------
    ModelError
        If the response does not settle (undamped) or settles to zero.

    Examples
    --------
    >>> from symvib import SDOF
    >>> from symvib.excitation import step_response
    >>> overshoot(step_response(SDOF(1, 1, 1), 1))
    exp(-sqrt(3)*pi/3)
    """
    expr = _numeric_response(expr, "overshoot")
    final = _final_value(_intervals(expr)[-1][2])
    if final == 0:
        raise ModelError("the response settles to zero: the overshoot is relative to x_inf = 0")
    peak = first_peak(expr)
    return sp.simplify((peak.value - final) / final)


def settling_time(expr, band=0.02) -> sp.Expr:
    """Return the time after which the response stays within ``band`` of its final value.

    The last t at which |x(t) − x_∞| = band·|x_∞|, refined with mpmath to
    1e-12 (a Float). The textbook estimate 4/(ζωn) for 2 % is the time the
    envelope takes; the true settling time is at or before it.

    Raises
    ------
    ModelError
        If the response does not settle, settles to zero, or ``band`` is not
        in (0, 1).

    Examples
    --------
    >>> from symvib import SDOF
    >>> from symvib.excitation import step_response
    >>> round(float(settling_time(step_response(SDOF(1, 1, 1), 1))), 9)
    8.076348974
    """
    expr = _numeric_response(expr, "settling_time")
    band = sympify_strict(band, what="band")
    if not (band.is_number and 0 < band < 1):
        raise ModelError(f"band must be a number in (0, 1), got {band}")
    pieces = _intervals(expr)
    final = _final_value(pieces[-1][2])
    if final == 0:
        raise ModelError("the response settles to zero: the band is relative to x_inf = 0")
    tolerance = float(abs(band * final))
    last_lo, _, last = pieces[-1]
    bound = sp.Add(*(abs(complex(c)) * d.replace(sp.sin, lambda a: 1).replace(sp.cos, lambda a: 1)
                     for c, d in _terms(last - final, t)))
    bound_at = sp.lambdify(t, bound)
    horizon = float(last_lo) + 1.0
    while bound_at(horizon) >= tolerance:
        horizon *= 2
    step = _grid(expr, [lo for lo, _, _ in pieces])[0]
    found = None
    for lo, hi, piece in pieces:
        end = min(float(hi), horizon)
        if end <= float(lo):
            continue
        grid = np.linspace(float(lo), end, max(int((end - float(lo)) / step), 2) + 1)
        outside = np.abs(np.asarray(evaluator(piece - final, [t])(grid)) * np.ones_like(grid)) \
            >= tolerance
        hits = np.nonzero(outside)[0]
        if hits.size:
            found = (piece, grid, hits[-1])
    if found is None:
        return sp.Integer(0)
    piece, grid, i = found
    if i + 1 == grid.size:                          # leaves the band at a break
        return sp.Float(grid[i], 30)
    g = sp.lambdify(t, sp.Abs(piece - final) - abs(band * final), modules="mpmath")
    with mpmath.workdps(30):
        root = mpmath.findroot(g, (mpmath.mpf(grid[i]), mpmath.mpf(grid[i + 1])),
                               solver="anderson", tol=1e-28)
    return sp.Float(root, 30)


# --- the shock spectrum ------------------------------------------------------------------


@dataclass(frozen=True)
class _Spectrum:
    """A pulse's response built once with ωn symbolic (m = 1, k = ωn², c = 2ζωn)."""

    duration: float
    peak_force: float
    forced: tuple            # ((lo, hi, numpy evaluator of x, of x', x, x'), ...)
    resonant: tuple          # ωn values at which a pole of the load meets the system's


_W = sp.Dummy("omega_n", positive=True)


def _pulse_case(zeta: sp.Expr) -> DampingCase:
    if zeta == 0:
        return DampingCase.UNDAMPED
    if zeta < 1:
        return DampingCase.UNDERDAMPED
    return DampingCase.CRITICALLY_DAMPED if zeta == 1 else DampingCase.OVERDAMPED


def _peak_force(pieces) -> float:
    """max |f| over the pulse, sampled and refined (a float: it only normalises)."""
    best = 0.0
    for lo, hi, piece in pieces:
        f = sp.lambdify(t, piece, "numpy")
        grid = np.linspace(float(lo), float(hi), 4001)
        values = np.abs(np.asarray(f(grid), dtype=float) * np.ones_like(grid))
        i = int(np.argmax(values))
        a, b = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
        best = max(best, float(values[i]))
        for _ in range(80):                              # golden section on |f|
            c, d = b - (b - a) / 1.618033988749895, a + (b - a) / 1.618033988749895
            if abs(f(c)) >= abs(f(d)):
                b = d
            else:
                a = c
        best = max(best, float(abs(f((a + b) / 2))))
    return best


@lru_cache(maxsize=32)
def _spectrum_model(pulse: sp.Expr, zeta: sp.Expr) -> _Spectrum:
    d = decompose(pulse)
    if d.impulses:
        raise ModelError("shock_spectrum takes a pulse of finite force; impulses have no duration")
    breaks = d.breaks
    if len(breaks) < 2 or not is_identically_zero(d.on_interval(len(breaks) - 1)):
        raise ModelError(f"the pulse {pulse} does not end: it must be zero after its last break")
    if not all(b.is_number for b in breaks) or (pulse.free_symbols - {t}):
        raise ModelError(f"the pulse must be given by numbers, got {pulse}")
    loads = [(breaks[i], breaks[i + 1], d.on_interval(i)) for i in range(len(breaks) - 1)]
    solution = _solve(sp.Integer(1), 2 * zeta * _W, _W**2, pulse, sp.Integer(0), sp.Integer(0),
                      _pulse_case(zeta), generic=True)
    resonant = []
    for condition in solution.undecided:
        resonant += [float(w) for w in sp.solve(condition, _W) if w.is_positive]
    forced = []
    for index, (lo, hi, _) in enumerate(loads):
        x = solution.on_interval(index)
        v = x.diff(t)
        forced.append((float(lo), float(hi), evaluator(x, [t, _W]), evaluator(v, [t, _W]), x, v))
    return _Spectrum(float(breaks[-1]), _peak_force(loads), tuple(forced), tuple(resonant))


def _mp_evaluator(expr: sp.Expr):
    """``expr`` in (t, ωn) evaluated in mpmath: built only for a ratio at a resonant ωn
    (again for each, from the lambdified functions :func:`symvib.numeric.evaluator` keeps)."""
    return evaluator(expr, [t, _W], modules="mpmath")


_GOLDEN = (math.sqrt(5) - 1) / 2


def _forced_maximum(piece, w, lo: float, hi: float, count: int):
    """max |x| over [lo, hi] for each ωn in ``w``: a grid, then golden sections (vectorized)."""
    grid = np.linspace(lo, hi, count)[:, None]
    values = np.abs(piece[2](grid, w[None, :]))
    index = np.argmax(values, axis=0)
    best = values[index, np.arange(w.size)]
    step = (hi - lo) / (count - 1)
    a = np.clip(lo + (index - 1) * step, lo, hi)
    b = np.clip(lo + (index + 1) * step, lo, hi)
    for _ in range(60):
        c, d = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
        left = np.abs(piece[2](c, w)) >= np.abs(piece[2](d, w))
        b = np.where(left, d, b)
        a = np.where(left, a, c)
    return np.maximum(best, np.abs(piece[2]((a + b) / 2, w)))


def _residual_maximum(x1, v1, w, zeta: float):
    """max |x| for τ >= 0 of the free response from x(0) = x1, x'(0) = v1 (analytic)."""
    if zeta == 0:
        return np.hypot(x1, v1 / w)
    sigma = zeta * w
    if zeta < 1:
        wd = w * math.sqrt(1 - zeta**2)
        # x' = e^{-στ}(v1 cos ωdτ − (ωn² x1 + σ v1)/ωd sin ωdτ): first zero at ωd τ* in [0, π)
        phase = np.mod(np.arctan2(v1 * wd, w**2 * x1 + sigma * v1), np.pi)
        tau = phase / wd
        b = (v1 + sigma * x1) / wd
        at = np.exp(-sigma * tau) * (x1 * np.cos(wd * tau) + b * np.sin(wd * tau))
        return np.maximum(np.abs(x1), np.abs(at))
    if zeta == 1:
        # x = (x1 + (v1 + ωn x1) τ) e^{−ωnτ}, x' = (v1 − ωn (v1 + ωn x1) τ) e^{−ωnτ}
        slope = v1 + w * x1
        with np.errstate(divide="ignore", invalid="ignore"):
            tau = np.where(slope * v1 > 0, v1 / (w * slope), 0.0)
        at = (x1 + slope * tau) * np.exp(-w * tau)
        return np.maximum(np.abs(x1), np.abs(at))
    beta = w * math.sqrt(zeta**2 - 1)
    r1, r2 = -w**2 / (sigma + beta), -(sigma + beta)            # r1 without cancellation
    a, b = (v1 - r2 * x1) / (r1 - r2), (r1 * x1 - v1) / (r1 - r2)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = -b * r2 / (a * r1)
        tau = np.where(ratio > 1, np.log(np.where(ratio > 1, ratio, 1.0)) / (r1 - r2), 0.0)
    at = a * np.exp(r1 * tau) + b * np.exp(r2 * tau)
    return np.maximum(np.abs(x1), np.abs(at))


def _mp_forced_maximum(piece, w: float, lo: float, hi: float, count: int) -> float:
    """As :func:`_forced_maximum` for one ωn, in mpmath at 40 digits (near resonance)."""
    with mpmath.workdps(40):
        W = mpmath.mpf(w)
        x = _mp_evaluator(piece[4])
        f = lambda u: abs(x(u, W))
        grid = [mpmath.mpf(lo) + (hi - lo) * mpmath.mpf(i) / (count - 1) for i in range(count)]
        values = [f(u) for u in grid]
        i = max(range(count), key=lambda j: values[j])
        a, b = grid[max(i - 1, 0)], grid[min(i + 1, count - 1)]
        for _ in range(70):
            c, d = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
            if f(c) >= f(d):
                b = d
            else:
                a = c
        return float(max(values[i], f((a + b) / 2)))


def shock_spectrum(pulse, zeta, ratios) -> tuple:
    """Return the shock spectrum of a pulse: max |x| k/F0 against t1/τn, for damping ratio ζ.

    Parameters
    ----------
    pulse : expression of t
        A pulse given by numbers, zero from its end t1 on (a load of
        :mod:`symvib.loads`: :func:`~symvib.loads.rectangular_pulse`, ...).
        F0 is its largest |force|.
    zeta : number
        ζ >= 0, the same for every system of the spectrum.
    ratios : array_like
        t1/τn > 0 (τn = 2π/ωn), one system per value.

    Returns
    -------
    (ndarray, ndarray)
        The ratios and the peak response max over t >= 0 of |x(t)|, divided by
        the static deflection F0/k, of each system starting from rest.

    Raises
    ------
    ModelError
        For a pulse that does not end, holds symbols or impulses, a negative
        ζ, or a ratio that is not positive and finite.

    Notes
    -----
    The response x(t; ωn) is built once, exactly, with ωn a symbol (m = 1,
    k = ωn², c = 2ζωn) by :func:`response`'s Laplace route, and evaluated
    with :func:`symvib.evaluator`: the forced era [0, t1] by a grid over each
    interval of the pulse (32 points per natural period) refined by golden
    sections, the residual (free) era by its analytic maximum from x(t1),
    x'(t1) (the amplitude sqrt(x1² + (v1/ωn)²) when undamped; the first
    stationary point of the decaying free response otherwise). Where a pole of
    the pulse's transform meets a natural root (a half-sine with t1/τn = 1/2,
    undamped) the closed form is 0/0 in floating point; such ratios (within
    1e-6) are evaluated in mpmath at 40 digits, just off the pole.

    Examples
    --------
    >>> import numpy as np
    >>> from symvib.loads import rectangular_pulse
    >>> ratios, peaks = shock_spectrum(rectangular_pulse(1, 1), 0, np.array([0.25, 1.0]))
    >>> bool(np.allclose(peaks, [np.sqrt(2), 2.0], rtol=0, atol=1e-12))
    True
    """
    pulse = sympify_strict(pulse, what="pulse")
    zeta = sympify_strict(zeta, what="damping ratio zeta")
    if not (zeta.is_number and zeta.is_extended_real and zeta >= 0):
        raise ModelError(f"damping ratio zeta must be a number >= 0, got {zeta}")
    ratios = np.asarray(ratios, dtype=float)
    if ratios.ndim != 1 or not np.all(np.isfinite(ratios)) or not np.all(ratios > 0):
        raise ModelError("ratios must be a 1-D array of positive finite values t1/tau_n")
    model = _spectrum_model(pulse, zeta)
    t1 = model.duration
    w = 2 * np.pi * ratios / t1
    forced = np.zeros_like(w)
    with np.errstate(invalid="ignore", over="ignore"):    # 0/0 at a resonant ratio: redone below
        for piece in model.forced:
            lo, hi = piece[0], piece[1]
            count = int(32 * ratios.max() * (hi - lo) / t1) + 64
            forced = np.maximum(forced, _forced_maximum(piece, w, lo, hi, count))
        last = model.forced[-1]
        x1, v1 = last[2](t1, w), last[3](t1, w)
        peaks = np.maximum(forced, _residual_maximum(x1, v1, w, float(zeta)))
    for resonant in model.resonant:
        for i in np.nonzero(np.abs(w / resonant - 1) < 1e-6)[0]:
            near = w[i] if abs(w[i] / resonant - 1) > 1e-25 else resonant * (1 + 1e-25)
            best = 0.0
            for piece in model.forced:
                count = int(32 * ratios[i] * (piece[1] - piece[0]) / t1) + 64
                best = max(best, _mp_forced_maximum(piece, near, piece[0], piece[1], count))
            with mpmath.workdps(40):
                W = mpmath.mpf(near)
                x1m = _mp_evaluator(last[4])(mpmath.mpf(t1), W)
                v1m = _mp_evaluator(last[5])(mpmath.mpf(t1), W)
            residual = _residual_maximum(np.array(float(x1m)), np.array(float(v1m)),
                                         np.array(float(near)), float(zeta))
            peaks[i] = max(best, float(residual))
    return ratios.copy(), peaks * w**2 / model.peak_force
