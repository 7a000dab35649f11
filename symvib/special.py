"""The stable special functions and kernels that symvib's evaluators rest on.

The textbook formulas of the free response fail in floating point (see
:mod:`symvib.numeric` for the whole story). symvib writes the free response of
every ζ with two entire functions of σ = c/(2m) and ωn = sqrt(k/m):

    damped_cos(σ, ωn, t)  = e^{-σt} cosh(t sqrt(σ² - ωn²))            (= e^{-σt} cos ωd t)
    damped_sinc(σ, ωn, t) = e^{-σt} sinh(t sqrt(σ² - ωn²))/sqrt(σ² - ωn²)  (= e^{-σt} sin(ωd t)/ωd)

They are SymPy ``Function`` subclasses, closed under d/dt, that rewrite to the
textbook forms (Eqs. 25-28) and print, for every lambdify backend, as a call to
one of the kernels below, which take per point the side of ζ = 1 it is on.
This module sits below the responses (:mod:`symvib.free` builds with these
functions) and below the evaluators (:mod:`symvib.numeric` prints them).

Examples
--------
>>> import sympy as sp
>>> from symvib import t
>>> s, w = sp.symbols("sigma omega", positive=True)
>>> damped_cos(s, w, t).diff(t)
-sigma*damped_cos(sigma, omega, t) + (-omega**2 + sigma**2)*damped_sinc(sigma, omega, t)
>>> damped_sinc(1, 1, t)
t*exp(-t)
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import sympy as sp
from sympy.core.logic import fuzzy_and


from .errors import EvaluatorError

__all__ = ["damped_cos", "damped_sinc"]


# --- the stable functions ------------------------------------------------------


def _textbook(kind: str, sigma: sp.Expr, omega: sp.Expr, t: sp.Expr, sign: int) -> sp.Expr:
    """The elementary form of damped_cos / damped_sinc on one side of ζ = 1.

    ``sign`` is that of σ² - ω²: -1 trigonometric (Eq. 25), 0 critical (Eq. 28),
    +1 the two exponentials of Eqs. 20, 27.
    """
    decay = sp.exp(-sigma * t)
    if sign == 0:
        return decay if kind == "cos" else t * decay
    if sign < 0:
        wd = sp.sqrt(sp.factor_terms(sp.together(omega**2 - sigma**2)))
        return decay * sp.cos(wd * t) if kind == "cos" else decay * sp.sin(wd * t) / wd
    beta = sp.sqrt(sp.factor_terms(sp.together(sigma**2 - omega**2)))
    slow, fast = sp.exp((-sigma + beta) * t), sp.exp((-sigma - beta) * t)
    return (slow + fast) / 2 if kind == "cos" else (slow - fast) / (2 * beta)


def _numeric_sign(sigma: sp.Expr, omega: sp.Expr):
    """The sign of σ² - ω² for numbers σ, ω >= 0 (None if undecided or not numbers)."""
    if not (sigma.is_number and omega.is_number):
        return None
    difference = sigma**2 - omega**2
    if difference.is_zero:
        return 0
    if difference.is_positive:
        return 1
    if difference.is_negative:
        return -1
    return None


class _DampedFunction(sp.Function):
    """Common part of :class:`damped_cos` and :class:`damped_sinc`."""

    nargs = 3
    _kind = ""
    _at_zero = sp.S.One

    @classmethod
    def eval(cls, sigma, omega, t):
        if t.is_zero:
            return cls._at_zero
        sign = _numeric_sign(sigma, omega)
        if sign is not None:
            return _textbook(cls._kind, sigma, omega, t, sign)
        return None

    def _eval_is_extended_real(self):
        return fuzzy_and(a.is_extended_real for a in self.args)

    def _eval_rewrite_as_cos(self, sigma, omega, t, **hints):
        return _textbook(self._kind, sigma, omega, t, -1)

    _eval_rewrite_as_sin = _eval_rewrite_as_cos

    def _eval_rewrite_as_exp(self, sigma, omega, t, **hints):
        return _textbook(self._kind, sigma, omega, t, 1)

    def _eval_rewrite_as_cosh(self, sigma, omega, t, **hints):
        beta = sp.sqrt(sp.factor_terms(sp.together(sigma**2 - omega**2)))
        if self._kind == "cos":
            return sp.exp(-sigma * t) * sp.cosh(beta * t)
        return sp.exp(-sigma * t) * sp.sinh(beta * t) / beta

    _eval_rewrite_as_sinh = _eval_rewrite_as_cosh

    def _eval_evalf(self, prec):
        values = [a.evalf(prec) for a in self.args]
        if not all(v.is_Number and v.is_extended_real for v in values):
            return self.func(*values)
        kernel = _KERNELS[(self._kind, "mpmath")]
        with mpmath.workprec(prec):
            result = kernel(*(mpmath.mpf(v) for v in values))
        return sp.Float(result, precision=prec)

    # --- printing for lambdify: each backend calls its kernel --------------

    def _call(self, printer, backend: str) -> str:
        name = printer._module_format(f"symvib.special.{type(self).__name__}_{backend}")
        return f"{name}({', '.join(printer._print(a) for a in self.args)})"

    def _numpycode(self, printer):
        return self._call(printer, "numpy")

    def _pythoncode(self, printer):
        return self._call(printer, "math")

    def _mpmathcode(self, printer):
        return self._call(printer, "mpmath")

    def _jaxcode(self, printer):
        return self._call(printer, "jax")

    def _cupycode(self, printer):
        return self._call(printer, "cupy")

    def _sympycode(self, printer):
        name = printer._module_format(f"symvib.special.{type(self).__name__}")
        return f"{name}({', '.join(printer._print(a) for a in self.args)})"

    def _numexprcode(self, printer):
        s, w, t = (f"({printer._print(a)})" for a in self.args)
        return _numexpr_source(self._kind, s, w, t)


class damped_cos(_DampedFunction):
    r"""e^{-σt} cos(ωd t), ωd = sqrt(ω² - σ²), continued to every σ >= 0 (cosh above ω).

    An entire function of σ² - ω²: e^{-σt} cosh(t sqrt(σ² - ω²)). At t = 0 it
    is 1; with numbers for σ and ω it evaluates to the elementary form of its
    side of critical damping (σ = ω). Printed for lambdify as a call of a
    kernel that is accurate and finite over ``FREE_RANGE`` (every ζ >= 0 with
    σ = ζω <= 1e307) and raises EvaluatorError outside it.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import t
    >>> damped_cos(0, 2, t)
    cos(2*t)
    >>> s, w = sp.symbols("sigma omega", positive=True)
    >>> damped_cos(s, w, t).rewrite(sp.exp)
    exp(t*(-sigma - sqrt(-omega**2 + sigma**2)))/2 + exp(t*(-sigma + sqrt(-omega**2 + sigma**2)))/2
    """

    _kind = "cos"
    _at_zero = sp.S.One

    def fdiff(self, argindex=3):
        s, w, t = self.args
        cos_, sinc_ = damped_cos(s, w, t), damped_sinc(s, w, t)
        if argindex == 3:
            return -s * cos_ + (s**2 - w**2) * sinc_
        if argindex == 1:
            return -t * cos_ + s * t * sinc_
        if argindex == 2:
            return -w * t * sinc_
        raise sp.ArgumentIndexError(self, argindex)


class damped_sinc(_DampedFunction):
    r"""e^{-σt} sin(ωd t)/ωd, ωd = sqrt(ω² - σ²), continued to every σ >= 0.

    An entire function of σ² - ω²: e^{-σt} sinh(t sqrt(σ² - ω²))/sqrt(σ² - ω²),
    equal to t e^{-σt} at σ = ω (critical damping) — the unit impulse response
    of x'' + 2σx' + ω²x = 0 times the mass. At t = 0 it is 0.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import t
    >>> damped_sinc(0, 2, t)
    sin(2*t)/2
    >>> s, w = sp.symbols("sigma omega", positive=True)
    >>> damped_sinc(s, w, t).rewrite(sp.cos)
    exp(-sigma*t)*sin(t*sqrt(omega**2 - sigma**2))/sqrt(omega**2 - sigma**2)
    """

    _kind = "sinc"
    _at_zero = sp.S.Zero

    def fdiff(self, argindex=3):
        s, w, t = self.args
        if argindex == 3:
            return damped_cos(s, w, t) - s * self
        return super().fdiff(argindex)


# --- kernels -------------------------------------------------------------------
#
# ζ ≤ 1 (σ ≤ ωn): trigonometric; ζ > 1: the slow root s1 = -ωn²/(σ + β) and the
# difference of the exponentials through expm1. σ² - ωn² is never formed (it
# overflows for σ or ωn above 1.3e154): its side is σ ≤ ωn, and its roots
# sqrt(ωn - σ) sqrt(ωn + σ), β = sqrt(σ - ωn) sqrt(σ + ωn). An exponent or a
# phase that overflows is harmless (e^{-∞} = 0) or makes the result non-finite,
# which the kernels refuse. The range is FREE_RANGE.

#: The largest σ = ζωn and ωn the free-response kernels take (σ + ωn stays finite).
LARGEST_RATE = 1e307
#: The smallest nonzero ωn they take (below, σ - ωn may be subnormal near ζ = 1).
SMALLEST_FREQUENCY = 1e-150
FREE_RANGE = (f"0 <= sigma <= {LARGEST_RATE:g} and omega_n = 0 or "
              f"{SMALLEST_FREQUENCY:g} <= omega_n <= {LARGEST_RATE:g}, with a finite result")


def _refuse(kernel: str, problem: str):
    raise EvaluatorError(
        f"{kernel}: {problem}; symvib's free-response kernels hold for {FREE_RANGE} "
        "(sigma = c/(2m) = zeta*omega_n, omega_n = sqrt(k/m), in double precision)"
    )


def _np_rates(kernel, sigma, omega):
    """σ, ωn as float arrays, refused outside the kernels' range."""
    s = np.asarray(sigma, dtype=float)
    w = np.asarray(omega, dtype=float)
    inside = ((s >= 0) & (s <= LARGEST_RATE) & ((w == 0) | (w >= SMALLEST_FREQUENCY))
              & (w <= LARGEST_RATE))
    if not inside.all():
        index = tuple(np.argwhere(~inside)[0]) if inside.ndim else ()
        s_, w_ = (float(np.broadcast_to(a, inside.shape)[index]) for a in (s, w))
        _refuse(kernel, f"sigma = {s_!r}, omega_n = {w_!r} is outside their range")
    return s, w


def _np_finite(kernel, out, *arguments):
    """``out``, refused where it is not finite (an overflowing e^{-σt} for t < 0, ...)."""
    if np.all(np.isfinite(out)):
        return out
    shape = np.shape(out)
    index = tuple(np.argwhere(~np.isfinite(out))[0]) if shape else ()
    values = ", ".join(f"{name} = {float(np.broadcast_to(v, shape)[index])!r}"
                       for name, v in zip(("sigma", "omega_n", "t"), arguments))
    _refuse(kernel, f"the value at {values} is not finite in double precision")


def _np_trig(kind, s, w, t):
    """``kind`` for σ ≤ ωn, numpy."""
    wd = np.sqrt(w - s) * np.sqrt(w + s)
    decay = np.exp(-s * t)
    if kind == "cos":
        return decay * np.cos(wd * t)
    if wd.ndim == 0:
        return decay * (np.sin(wd * t) / wd if wd > 0 else t)
    oscillating = wd > 0
    safe = np.where(oscillating, wd, 1.0)
    return decay * np.where(oscillating, np.sin(wd * t) / safe, t)


def _np_hyperbolic(kind, s, w, t):
    """``kind`` for σ > ωn, numpy: no cancellation in s1, none in e^{s1 t} - e^{s2 t}."""
    beta = np.sqrt(s - w) * np.sqrt(s + w)
    total = s + beta                               # > 0: σ > ωn ≥ 0
    slow = -w * (w / total)                        # s1 = -σ + β, without cancellation
    if kind == "cos":
        return 0.5 * (np.exp(slow * t) + np.exp(-total * t))
    return -np.exp(slow * t) * (np.expm1(-2.0 * beta * t) / beta) * 0.5


def _np_kernel(kind, sigma, omega, t):
    kernel = f"damped_{kind}"
    s, w = _np_rates(kernel, sigma, omega)
    t = np.asarray(t, dtype=float)
    under = s <= w
    with np.errstate(over="ignore", invalid="ignore"):
        if under.all():
            out = _np_trig(kind, s, w, t)
        elif not under.any():
            out = _np_hyperbolic(kind, s, w, t)
        else:
            shape = np.broadcast_shapes(s.shape, w.shape, t.shape)
            s_, w_, t_, under_ = (np.broadcast_to(a, shape) for a in (s, w, t, under))
            over_ = ~under_
            out = np.empty(shape)
            out[under_] = _np_trig(kind, s_[under_], w_[under_], t_[under_])
            out[over_] = _np_hyperbolic(kind, s_[over_], w_[over_], t_[over_])
    return _np_finite(kernel, out, s, w, t)


def damped_cos_numpy(sigma, omega, t):
    """numpy kernel of :class:`damped_cos`, broadcasting over all three arguments."""
    return _np_kernel("cos", sigma, omega, t)


def damped_sinc_numpy(sigma, omega, t):
    """numpy kernel of :class:`damped_sinc`, broadcasting over all three arguments."""
    return _np_kernel("sinc", sigma, omega, t)


def damped_pair_numpy(sigma, omega, t, a, b):
    """a damped_cos + b damped_sinc in one pass (one exponential): what symvib.evaluator calls.

    Above critical damping as e^{s1 t} (a (2 + E)/2 - b E/(2β)), E = expm1(-2βt) in
    [-1, 0]: both terms of one sign for a free response, so nothing cancels.
    """
    s, w = _np_rates("damped_pair", sigma, omega)
    t = np.asarray(t, dtype=float)
    under = s <= w
    with np.errstate(over="ignore", invalid="ignore"):
        if under.ndim == 0 or under.all() or not under.any():
            out = _pair(s, w, t, a, b, bool(under.all()))
        else:
            shape = np.broadcast_shapes(s.shape, w.shape, t.shape, np.shape(a), np.shape(b))
            s_, w_, t_, a_, b_, under_ = (np.broadcast_to(x, shape)
                                          for x in (s, w, t, a, b, under))
            out = np.empty(shape)
            for mask, side in ((under_, True), (~under_, False)):
                out[mask] = _pair(s_[mask], w_[mask], t_[mask], a_[mask], b_[mask], side)
    return _np_finite("damped_pair", out, s, w, t)


def _pair(s, w, t, a, b, trigonometric: bool):
    if trigonometric:
        wd = np.sqrt(w - s) * np.sqrt(w + s)
        if wd.ndim == 0:
            wave = np.sin(wd * t) * (b / wd) if wd > 0 else t * b
        else:
            oscillating = wd > 0
            wave = np.where(oscillating, np.sin(wd * t) * (b / np.where(oscillating, wd, 1.0)),
                            t * b)
        return np.exp(-s * t) * (a * np.cos(wd * t) + wave)
    beta = np.sqrt(s - w) * np.sqrt(s + w)
    slow = -w * (w / (s + beta))
    e = np.expm1(-2.0 * beta * t)
    return np.exp(slow * t) * (a * (1.0 + 0.5 * e) - e * (0.5 * (b / beta)))


_OUT_OF_RANGE = ("damped_cos_math / damped_sinc_math: sigma, omega_n or t outside the "
                 f"kernels' range, or a value not finite in double precision; they hold for "
                 f"{FREE_RANGE}")


def damped_cos_math(sigma, omega, t):
    """Scalar kernel of :class:`damped_cos` (``math``; numba compiles it as it is)."""
    if not (0.0 <= sigma <= LARGEST_RATE
            and (omega == 0.0 or SMALLEST_FREQUENCY <= omega <= LARGEST_RATE)):
        raise EvaluatorError(_OUT_OF_RANGE)
    if sigma <= omega:
        phase = math.sqrt(omega - sigma) * math.sqrt(omega + sigma) * t
        decay = -sigma * t
        if not (math.isfinite(phase) and decay < 709.0):
            raise EvaluatorError(_OUT_OF_RANGE)
        return math.exp(decay) * math.cos(phase)
    beta = math.sqrt(sigma - omega) * math.sqrt(sigma + omega)
    total = sigma + beta
    slow, fast = -omega * (omega / total) * t, -total * t
    if not (slow < 709.0 and fast < 709.0):
        raise EvaluatorError(_OUT_OF_RANGE)
    return 0.5 * (math.exp(slow) + math.exp(fast))


def damped_sinc_math(sigma, omega, t):
    """Scalar kernel of :class:`damped_sinc` (``math``; numba compiles it as it is)."""
    if not (0.0 <= sigma <= LARGEST_RATE
            and (omega == 0.0 or SMALLEST_FREQUENCY <= omega <= LARGEST_RATE)):
        raise EvaluatorError(_OUT_OF_RANGE)
    if sigma <= omega:
        wd = math.sqrt(omega - sigma) * math.sqrt(omega + sigma)
        phase, decay = wd * t, -sigma * t
        if not (math.isfinite(phase) and decay < 709.0):
            raise EvaluatorError(_OUT_OF_RANGE)
        wave = math.sin(phase) / wd if wd > 0.0 else t
        return math.exp(decay) * wave
    beta = math.sqrt(sigma - omega) * math.sqrt(sigma + omega)
    slow, spread = -omega * (omega / (sigma + beta)) * t, -2.0 * beta * t
    if not (slow < 709.0 and spread < 709.0):
        raise EvaluatorError(_OUT_OF_RANGE)
    return -math.exp(slow) * (math.expm1(spread) / beta) * 0.5


def damped_cos_mpmath(sigma, omega, t):
    """mpmath kernel of :class:`damped_cos`, at the working precision."""
    sigma, omega, t = (mpmath.mpf(a) for a in (sigma, omega, t))
    d = (sigma - omega) * (sigma + omega)
    if d <= 0:
        return mpmath.exp(-sigma * t) * mpmath.cos(mpmath.sqrt(-d) * t)
    total = sigma + mpmath.sqrt(d)
    return (mpmath.exp(-(omega**2) / total * t) + mpmath.exp(-total * t)) / 2


def damped_sinc_mpmath(sigma, omega, t):
    """mpmath kernel of :class:`damped_sinc`, at the working precision."""
    sigma, omega, t = (mpmath.mpf(a) for a in (sigma, omega, t))
    d = (sigma - omega) * (sigma + omega)
    if d <= 0:
        wd = mpmath.sqrt(-d)
        wave = mpmath.sin(wd * t) / wd if wd > 0 else t
        return mpmath.exp(-sigma * t) * wave
    beta = mpmath.sqrt(d)
    slow = -(omega**2) / (sigma + beta)
    return -mpmath.exp(slow * t) * mpmath.expm1(-2 * beta * t) / (2 * beta)


# --- kernels of the curves in r and ζ (symvib.curves) --------------------------
#
# Every curve is a modulus or an argument of P = 1 - r² + 2iζr (times 1 + 2iζr or
# r²). Written as P = 2 q² (a + ib) with q = max(r, 1),
#
#     a = ((1 - r)/q)((1 + r)/q)/2 in [-1/2, 1/2],   b = ζ min(r, 1/r),
#
# no intermediate overflows for any finite r, ζ >= 0 (the textbook form squares
# ζr and r²), 1 - r is exact near r = 1 (the one detuning), and |a + ib| is
# hypot(a, b), which neither overflows nor underflows (at r = 1, ζ = 1e-300 the
# amplitude is 5e299, not 1/sqrt(0)). With g = 1/(2q²) and m = r/q:
#
#     1/|P| = g/h,   r²/|P| = m² (1/2)/h,   |1 + 2iζr|/|P| = hypot(g, b)/h,   h = hypot(a, b)
#     arg P = atan2(b, a),   arg(P/(1 + 2iζr)) = atan2(b m²/2, a g + b²)
#
# (the last, whose b² could overflow, over max(b, 1) below r = 1 and over
# max(ζ, 1)/r above, where g may underflow: there atan2(ζ/2, (a/2 + ζ²)/r)).

CURVES = ("magnification", "unbalance", "transmissibility", "phase", "transmissibility_phase")


def curve_numpy(kind: str, r, zeta):
    """numpy kernel of the curve ``kind`` (one of ``CURVES``) at r, ζ >= 0, broadcasting.

    Accurate to a few ulps and finite wherever the true value is a finite
    double, for every finite r, ζ >= 0; +inf at the undamped resonance.
    """
    if np.ndim(r) == 0 and np.ndim(zeta) == 0:
        return curve_math(kind, float(r), float(zeta))
    r = np.asarray(r, dtype=float)
    zeta = np.asarray(zeta, dtype=float)
    fast = _fast_curve(kind, r, zeta)
    if fast is not None:
        return fast
    q = np.maximum(r, 1.0)
    m = np.minimum(r, 1.0)                            # r below r = 1, 1 above
    a = ((1 - r) / q) * ((1 + r) / q) * 0.5
    b = zeta * (m / q)                                # ζr below, ζ/r above
    if kind == "phase":
        return np.arctan2(b, a)
    if kind == "transmissibility_phase":
        return _np_lag(r, zeta, a, b, m, r > 1)
    h = np.hypot(a, b)
    with np.errstate(divide="ignore"):                # h = 0 only at r = 1, ζ = 0: +inf
        if kind == "magnification":
            return (0.5 / q) / q / h
        if kind == "unbalance":
            return (m * m * 0.5) / h
        return np.hypot((0.5 / q) / q, b) / h


def _fast_curve(kind: str, r, zeta):
    """The curve as written, on the exact detuning (1 - r)(1 + r), or None outside its range.

    Accurate to a few ulps where nothing can overflow or underflow: r, ζ ≤ 1e70
    and, near resonance (|1 - r²| < 1e-150), ζ zero or above 1e-150 -- every r,
    ζ of a real frequency sweep, the undamped resonance included (+inf, the
    truth). The bounds are read off r and ζ themselves, which in a broadcast
    grid are its edges, so the formula costs what the hand-written one does;
    the scaled kernel takes the rest.
    """
    if kind in ("phase", "transmissibility_phase"):
        return None
    if not (r.size and zeta.size) or not (r.max() <= 1e70 and zeta.max() <= 1e70):
        return None                                    # NaN fails these too
    d = (1 - r) * (1 + r)
    near = np.abs(d) < 1e-150
    if near.any():
        if (d[near] != 0).any():                       # (1 - r²)² would underflow
            return None
        if ((zeta > 0) & (zeta < 1e-150)).any():       # and so would (2ζr)² at r = 1
            return None
    with np.errstate(divide="ignore"):                 # h2 = 0 only at r = 1, ζ = 0: +inf
        if kind == "magnification":                    # written so numpy reuses its temporaries
            return 1 / np.sqrt(d**2 + (2 * zeta * r) ** 2)
        if kind == "unbalance":
            return r**2 / np.sqrt(d**2 + (2 * zeta * r) ** 2)
        bb = (2 * zeta * r) ** 2
        return np.sqrt((1 + bb) / (d**2 + bb))


def _np_lag(r, zeta, a, b, m, high):
    """arg(P/(1 + 2iζr)): over max(b, 1) below r = 1, over r max(ζ, 1)/r² above."""
    scale = np.maximum(b, 1.0)
    below = np.arctan2((b / scale) * (0.5 * m * m), a * 0.5 / scale + b * (b / scale))
    if not high.any():
        return below
    scale = np.maximum(zeta, 1.0)
    safe = np.where(high, r, 1.0)
    above = np.arctan2((zeta / scale) * 0.5, (a * 0.5 / scale + zeta * (zeta / scale)) / safe)
    return np.where(high, above, below)


def curve_math(kind: str, r: float, zeta: float) -> float:
    """Scalar kernel of the curve ``kind`` (``math``), as :func:`curve_numpy`."""
    if r > 1.0:
        a = ((1.0 - r) / r) * ((1.0 + r) / r) * 0.5
        b = zeta / r
        g, m = (0.5 / r) / r, 1.0
    else:
        a, b, g, m = (1.0 - r) * (1.0 + r) * 0.5, zeta * r, 0.5, r
    if kind == "phase":
        return math.atan2(b, a)
    if kind == "transmissibility_phase":
        if r > 1.0:
            scale = max(zeta, 1.0)
            return math.atan2((zeta / scale) * 0.5, (a * 0.5 / scale + zeta * (zeta / scale)) / r)
        scale = max(b, 1.0)
        return math.atan2((b / scale) * (0.5 * r * r), a * 0.5 / scale + b * (b / scale))
    h = math.hypot(a, b)
    if h == 0.0:                                      # r = 1, ζ = 0: the undamped resonance
        return math.inf
    if kind == "magnification":
        return g / h
    if kind == "unbalance":
        return (0.5 / h) * m * m
    return math.hypot(g, b) / h


class curve_kernel(sp.Function):
    """A curve of :mod:`symvib.curves` at (r, ζ), as an evaluator computes it: by its kernel.

    ``curve_kernel(kind, r, zeta)``, ``kind`` a Symbol named as in ``CURVES``.
    Only :mod:`symvib.numeric` builds it, in place of the curve's expression,
    just before printing; it is never part of a result symvib returns.
    """

    nargs = 3

    def _call(self, printer, backend: str) -> str:
        kind, r, zeta = self.args
        name = printer._module_format(f"symvib.special.curve_{backend}")
        return f"{name}({kind.name!r}, {printer._print(r)}, {printer._print(zeta)})"

    def _numpycode(self, printer):
        return self._call(printer, "numpy")

    def _pythoncode(self, printer):
        return self._call(printer, "math")


def _xp_kernel(xp, kind, s, w, t):
    """Array-module kernel without in-place updates (JAX, CuPy): both sides, then where.

    As the numpy kernel: the side is σ <= ωn and the roots are products of
    square roots (σ² - ωn² is never formed); no range check (traced arrays).
    """
    under = s <= w
    wd = xp.sqrt(xp.where(under, w - s, 0.0)) * xp.sqrt(xp.where(under, w + s, 0.0))
    beta = xp.sqrt(xp.where(under, 0.0, s - w)) * xp.sqrt(xp.where(under, 0.0, s + w))
    total = xp.where(under, 1.0, s + beta)
    slow = xp.where(under, 0.0, -w * (w / total))
    decay = xp.exp(-s * t)
    if kind == "cos":
        return xp.where(under, decay * xp.cos(wd * t),
                        0.5 * (xp.exp(slow * t) + xp.exp(-total * t)))
    safe_wd = xp.where(wd > 0, wd, 1.0)
    safe_beta = xp.where(under, 1.0, beta)
    trig = decay * xp.where(wd > 0, xp.sin(wd * t) / safe_wd, t)
    hyperbolic = -xp.exp(slow * t) * (xp.expm1(-2.0 * safe_beta * t) / safe_beta) * 0.5
    return xp.where(under, trig, hyperbolic)


def _module(name):
    import importlib

    return importlib.import_module(name)


def damped_cos_jax(sigma, omega, t):
    """JAX kernel of :class:`damped_cos`."""
    return _xp_kernel(_module("jax.numpy"), "cos", sigma, omega, t)


def damped_sinc_jax(sigma, omega, t):
    """JAX kernel of :class:`damped_sinc`."""
    return _xp_kernel(_module("jax.numpy"), "sinc", sigma, omega, t)


def damped_cos_cupy(sigma, omega, t):
    """CuPy kernel of :class:`damped_cos`."""
    return _xp_kernel(_module("cupy"), "cos", sigma, omega, t)


def damped_sinc_cupy(sigma, omega, t):
    """CuPy kernel of :class:`damped_sinc`."""
    return _xp_kernel(_module("cupy"), "sinc", sigma, omega, t)


def _numexpr_source(kind: str, s: str, w: str, t: str) -> str:
    """numexpr's text of the kernel: both sides with safe arguments, joined by where."""
    under = f"({s} <= {w})"
    wd = f"(sqrt(where({under}, {w} - {s}, 0))*sqrt(where({under}, {w} + {s}, 0)))"
    beta = f"(sqrt(where({under}, 0, {s} - {w}))*sqrt(where({under}, 0, {s} + {w})))"
    total = f"where({under}, 1, {s} + {beta})"
    slow = f"where({under}, 0, -{w}*({w}/{total}))"
    decay = f"exp(-{s}*{t})"
    if kind == "cos":
        return (f"where({under}, {decay}*cos({wd}*{t}), "
                f"0.5*(exp({slow}*{t}) + exp(-{total}*{t})))")
    safe_wd = f"where({wd} > 0, {wd}, 1)"
    safe_beta = f"where({under}, 1, {beta})"
    trig = f"{decay}*where({wd} > 0, sin({wd}*{t})/{safe_wd}, {t})"
    hyperbolic = f"-exp({slow}*{t})*(expm1(-2*{safe_beta}*{t})/{safe_beta})*0.5"
    return f"where({under}, {trig}, {hyperbolic})"


def _where_form(kind: str, s: sp.Expr, w: sp.Expr, t: sp.Expr) -> sp.Expr:
    """The kernel as a SymPy expression of ``Piecewise`` (printed ``where``) for numexpr.

    Both sides computed with safe arguments, so that common subexpressions are
    shared (lambdify's cse) instead of repeated in numexpr's text.
    """
    from sympy.codegen.cfunctions import expm1

    under, over = s <= w, s > w
    wd = sp.sqrt(sp.Piecewise((w - s, under), (0, True))) * sp.sqrt(
        sp.Piecewise((w + s, under), (0, True)))
    beta = sp.sqrt(sp.Piecewise((s - w, over), (0, True))) * sp.sqrt(
        sp.Piecewise((s + w, over), (0, True)))
    total = sp.Piecewise((s + beta, over), (1, True))
    slow = -w * (w / total)
    decay = sp.exp(-s * t)
    if kind == "cos":
        return sp.Piecewise((decay * sp.cos(wd * t), under),
                            ((sp.exp(slow * t) + sp.exp(-total * t)) / 2, True))
    oscillating = wd > 0
    wave = sp.Piecewise((sp.sin(wd * t) / sp.Piecewise((wd, oscillating), (1, True)), oscillating),
                        (t, True))
    safe_beta = sp.Piecewise((beta, over), (1, True))
    return sp.Piecewise((decay * wave, under),
                        (-sp.exp(slow * t) * (expm1(-2 * safe_beta * t) / safe_beta) / 2, True))


_KERNELS = {
    ("cos", "mpmath"): damped_cos_mpmath,
    ("sinc", "mpmath"): damped_sinc_mpmath,
    ("cos", "math"): damped_cos_math,
    ("sinc", "math"): damped_sinc_math,
}


def sinc_math(x):
    """sin(x)/x, 1 at 0 (scalar, for the ``math`` printer and numba)."""
    return math.sin(x) / x if x != 0.0 else 1.0


def piecewise_numpy(*pairs):
    """``Piecewise`` with lazy branches: ``pairs`` of (condition, thunk of the branch).

    With scalar conditions only the first branch that holds is computed; with
    arrays, every branch that holds somewhere, combined as ``numpy.select``
    does (NaN where no condition holds).
    """
    chosen, left = [], np.asarray(True)
    for condition, branch in pairs:
        condition = np.asarray(condition, dtype=bool)
        hit = condition & left
        if hit.any():
            if hit.ndim == 0 and not chosen:
                return branch()
            chosen.append((hit, branch()))
        left = left & ~condition
        if not left.any():
            break
    if not chosen:
        return np.nan
    return np.select([c for c, _ in chosen], [v for _, v in chosen], default=np.nan)


