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


__all__ = ["damped_cos", "damped_sinc", "Evaluator", "evaluator", "model_evaluator"]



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
    kernel that is accurate and finite for every σ, ω >= 0.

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
# ζ ≤ 1 (d = σ² - ω² ≤ 0): trigonometric; ζ > 1: the slow root s1 = -ω²/(σ + β)
# and the difference of the exponentials through expm1. Physical σ ≥ 0.


def _np_trig(kind, s, nd, t):
    """``kind`` for d ≤ 0 (``nd`` = -d ≥ 0), numpy."""
    wd = np.sqrt(nd)
    decay = np.exp(-s * t)
    if kind == "cos":
        return decay * np.cos(wd * t)
    if wd.ndim == 0:
        return decay * (np.sin(wd * t) / wd if wd > 0 else t)
    oscillating = wd > 0
    safe = np.where(oscillating, wd, 1.0)
    return decay * np.where(oscillating, np.sin(wd * t) / safe, t)


def _np_hyperbolic(kind, s, w, d, t):
    """``kind`` for d > 0, numpy: no cancellation in s1, none in e^{s1 t} - e^{s2 t}."""
    beta = np.sqrt(d)
    total = s + beta                               # > 0: σ ≥ 0 and β > 0
    slow = -(w * w) / total                        # s1 = -σ + β, without cancellation
    if kind == "cos":
        return 0.5 * (np.exp(slow * t) + np.exp(-total * t))
    return -np.exp(slow * t) * np.expm1(-2.0 * beta * t) / (2.0 * beta)


def _np_kernel(kind, sigma, omega, t):
    s = np.asarray(sigma, dtype=float)
    w = np.asarray(omega, dtype=float)
    t = np.asarray(t, dtype=float)
    d = (s - w) * (s + w)
    under = d <= 0
    if under.ndim == 0 or under.all():
        if under.all():
            return _np_trig(kind, s, -d, t)
        return _np_hyperbolic(kind, s, w, d, t)
    if not under.any():
        return _np_hyperbolic(kind, s, w, d, t)
    shape = np.broadcast_shapes(s.shape, w.shape, t.shape)
    s_, w_, d_, t_, under_ = (np.broadcast_to(a, shape) for a in (s, w, d, t, under))
    over_ = ~under_
    out = np.empty(shape)
    out[under_] = _np_trig(kind, s_[under_], -d_[under_], t_[under_])
    out[over_] = _np_hyperbolic(kind, s_[over_], w_[over_], d_[over_], t_[over_])
    return out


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
    s = np.asarray(sigma, dtype=float)
    w = np.asarray(omega, dtype=float)
    d = (s - w) * (s + w)
    if d.ndim == 0:
        return _pair(s, w, d, np.asarray(t, dtype=float), a, b, bool(d <= 0))
    under = d <= 0
    if under.all() or not under.any():
        return _pair(s, w, d, np.asarray(t, dtype=float), a, b, bool(under.all()))
    shape = np.broadcast_shapes(s.shape, np.shape(t), np.shape(a), np.shape(b))
    s_, w_, d_, t_, a_, b_, under_ = (np.broadcast_to(x, shape)
                                      for x in (s, w, d, t, a, b, under))
    out = np.empty(shape)
    for mask, side in ((under_, True), (~under_, False)):
        out[mask] = _pair(s_[mask], w_[mask], d_[mask], t_[mask], a_[mask], b_[mask], side)
    return out


def _pair(s, w, d, t, a, b, trigonometric: bool):
    if trigonometric:
        wd = np.sqrt(-d)
        if wd.ndim == 0:
            wave = np.sin(wd * t) * (b / wd) if wd > 0 else t * b
        else:
            oscillating = wd > 0
            wave = np.where(oscillating, np.sin(wd * t) * (b / np.where(oscillating, wd, 1.0)),
                            t * b)
        return np.exp(-s * t) * (a * np.cos(wd * t) + wave)
    beta = np.sqrt(d)
    slow = -(w * w) / (s + beta)
    e = np.expm1(-2.0 * beta * t)
    return np.exp(slow * t) * (a * (1.0 + 0.5 * e) - e * (b / (2.0 * beta)))


def damped_cos_math(sigma, omega, t):
    """Scalar kernel of :class:`damped_cos` (``math``; numba compiles it as it is)."""
    d = (sigma - omega) * (sigma + omega)
    if d <= 0.0:
        return math.exp(-sigma * t) * math.cos(math.sqrt(-d) * t)
    beta = math.sqrt(d)
    total = sigma + beta
    return 0.5 * (math.exp(-(omega * omega) / total * t) + math.exp(-total * t))


def damped_sinc_math(sigma, omega, t):
    """Scalar kernel of :class:`damped_sinc` (``math``; numba compiles it as it is)."""
    d = (sigma - omega) * (sigma + omega)
    if d <= 0.0:
        wd = math.sqrt(-d)
        wave = math.sin(wd * t) / wd if wd > 0.0 else t
        return math.exp(-sigma * t) * wave
    beta = math.sqrt(d)
    slow = -(omega * omega) / (sigma + beta)
    return -math.exp(slow * t) * math.expm1(-2.0 * beta * t) / (2.0 * beta)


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


def _xp_kernel(xp, kind, s, w, t):
    """Array-module kernel without in-place updates (JAX, CuPy): both sides, then where."""
    d = (s - w) * (s + w)
    under = d <= 0
    wd = xp.sqrt(xp.where(under, -d, 0.0))
    beta = xp.sqrt(xp.where(under, 0.0, d))
    total = xp.where(under, 1.0, s + beta)
    slow = xp.where(under, 0.0, -(w * w) / total)
    decay = xp.exp(-s * t)
    if kind == "cos":
        return xp.where(under, decay * xp.cos(wd * t),
                        0.5 * (xp.exp(slow * t) + xp.exp(-total * t)))
    safe_wd = xp.where(wd > 0, wd, 1.0)
    safe_beta = xp.where(under, 1.0, beta)
    trig = decay * xp.where(wd > 0, xp.sin(wd * t) / safe_wd, t)
    hyperbolic = -xp.exp(slow * t) * xp.expm1(-2.0 * safe_beta * t) / (2.0 * safe_beta)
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
    d = f"(({s} - {w})*({s} + {w}))"
    under = f"({d} <= 0)"
    wd = f"sqrt(where({under}, -{d}, 0))"
    beta = f"sqrt(where({under}, 0, {d}))"
    total = f"where({under}, 1, {s} + {beta})"
    slow = f"where({under}, 0, -({w})**2/{total})"
    decay = f"exp(-{s}*{t})"
    if kind == "cos":
        return (f"where({under}, {decay}*cos({wd}*{t}), "
                f"0.5*(exp({slow}*{t}) + exp(-{total}*{t})))")
    safe_wd = f"where({wd} > 0, {wd}, 1)"
    safe_beta = f"where({under}, 1, {beta})"
    trig = f"{decay}*where({wd} > 0, sin({wd}*{t})/{safe_wd}, {t})"
    hyperbolic = f"-exp({slow}*{t})*expm1(-2*{safe_beta}*{t})/(2*{safe_beta})"
    return f"where({under}, {trig}, {hyperbolic})"


def _where_form(kind: str, s: sp.Expr, w: sp.Expr, t: sp.Expr) -> sp.Expr:
    """The kernel as a SymPy expression of ``Piecewise`` (printed ``where``) for numexpr.

    Both sides computed with safe arguments, so that common subexpressions are
    shared (lambdify's cse) instead of repeated in numexpr's text.
    """
    from sympy.codegen.cfunctions import expm1

    d = (s - w) * (s + w)
    under, over = d <= 0, d > 0
    wd = sp.sqrt(sp.Piecewise((-d, under), (0, True)))
    beta = sp.sqrt(sp.Piecewise((d, over), (0, True)))
    total = sp.Piecewise((s + beta, over), (1, True))
    slow = -w**2 / total
    decay = sp.exp(-s * t)
    if kind == "cos":
        return sp.Piecewise((decay * sp.cos(wd * t), under),
                            ((sp.exp(slow * t) + sp.exp(-total * t)) / 2, True))
    oscillating = wd > 0
    wave = sp.Piecewise((sp.sin(wd * t) / sp.Piecewise((wd, oscillating), (1, True)), oscillating),
                        (t, True))
    safe_beta = sp.Piecewise((beta, over), (1, True))
    return sp.Piecewise((decay * wave, under),
                        (-sp.exp(slow * t) * expm1(-2 * safe_beta * t) / (2 * safe_beta), True))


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


