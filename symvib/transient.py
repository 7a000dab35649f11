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
load's break points it is substituted into m x'' + c x' + k x = F(t); x is
continuous at each break and x' jumps there by I/m at an impulse I; and it
meets x(0) = x0, x'(0+) = v0 + I₀/m (an impulse at t = 0 counts whole).

Also: the first peak, overshoot and settling time of a response (exact where
the response allows, else refined with mpmath), and the shock spectrum of a
pulse.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp

from ._sympify import sympify_strict
from ._verify import is_identically_zero, require_zero
from ._validate import initial_conditions
from .damping import DampingCase, cases_to_build
from .errors import ModelError, UnsupportedForcingError
from .loads import Decomposition, decompose, known_sign
from .numeric import evaluator
from .symbols import t

__all__ = ["Peak", "first_peak", "overshoot", "response", "settling_time", "shock_spectrum"]

_s = sp.Dummy("s")


# --- the system in the parameters of its damping case -----------------------------


@dataclass(frozen=True)
class _System:
    """m and the characteristic roots {root: order}; ``back`` maps case parameters to m, c, k."""

    mass: sp.Expr
    damping: sp.Expr
    stiffness: sp.Expr
    roots: dict
    back: dict


def _system(m, c, k, case: DampingCase) -> _System:
    """The case's roots in positive dummies (σ, ωd, ωn, p, q), or in numbers for a numeric model."""
    positive = lambda name: sp.Dummy(name, positive=True)
    if case is DampingCase.UNDAMPED and k.is_zero:
        system = _System(m, sp.Integer(0), sp.Integer(0), {sp.Integer(0): 2}, {})
    elif case is DampingCase.UNDAMPED:
        w = positive("omega_n")
        system = _System(m, sp.Integer(0), m * w**2, {sp.I * w: 1, -sp.I * w: 1}, {w: sp.sqrt(k / m)})
    elif case is DampingCase.UNDERDAMPED:
        sigma, wd = positive("sigma"), positive("omega_d")
        system = _System(m, 2 * m * sigma, m * (sigma**2 + wd**2),
                         {-sigma + sp.I * wd: 1, -sigma - sp.I * wd: 1},
                         {sigma: c / (2 * m), wd: sp.sqrt(sp.factor_terms(4 * k * m - c**2)) / (2 * m)})
    elif case is DampingCase.CRITICALLY_DAMPED:
        w = positive("omega_n")
        system = _System(m, 2 * m * w, m * w**2, {-w: 2}, {w: sp.sqrt(k / m)})
    elif k.is_zero:
        q = positive("q")
        system = _System(m, m * q, sp.Integer(0), {sp.Integer(0): 1, -q: 1}, {q: c / m})
    else:
        if not k.is_positive:
            raise ModelError(f"cannot tell whether the stiffness {k} is zero or positive; "
                             "declare its symbols positive=True")
        p, q = positive("p"), positive("q")
        root = sp.sqrt(sp.factor_terms(c**2 - 4 * k * m))
        system = _System(m, m * (p + q), m * p * q, {-p: 1, -q: 1},
                         {p: (c - root) / (2 * m), q: (c + root) / (2 * m)})
    return system


# --- loads as sums of t^n e^{μ t} ---------------------------------------------------


def _exp_terms(g: sp.Expr, tau: sp.Symbol) -> list:
    """``g`` as [(coefficient, n, μ)], meaning Σ coefficient τⁿ e^{μτ}; else name the term."""
    terms = []
    for term in sp.Add.make_args(sp.expand(_to_exp(sp.expand(g)))):
        coefficient, power, rate = sp.Integer(1), 0, sp.Integer(0)
        for factor in sp.Mul.make_args(sp.powsimp(term, combine="exp")):
            base, exponent = factor.as_base_exp()
            if not factor.has(tau):
                coefficient *= factor
            elif base == tau and exponent.is_Integer and exponent > 0:
                power += int(exponent)
            elif isinstance(factor, sp.exp) and sp.expand(factor.args[0]).is_polynomial(tau) \
                    and sp.degree(factor.args[0], tau) == 1:
                argument = sp.expand(factor.args[0])
                slope = argument.coeff(tau)
                rate += slope
                coefficient *= sp.exp(sp.expand(argument - slope * tau))
            else:
                raise UnsupportedForcingError(
                    f"the load has the piece {g.xreplace({tau: t})}, whose term "
                    f"{term.xreplace({tau: t})} is not of the form t**n * exp(a*t) * (sin or cos)(b*t); "
                    "symvib inverts the Laplace transform of such pieces exactly (polynomials, "
                    "exponentials, sines and cosines, switched on and off by Heaviside)"
                )
        terms.append((coefficient, power, sp.expand(rate)))
    return terms


def _same(a: sp.Expr, b: sp.Expr, back: dict, generic: bool, found: list) -> bool:
    """Whether two poles are equal; undecided raises, or with ``generic`` counts as distinct."""
    difference = sp.expand(a - b)
    same = difference.is_zero
    if same is None and back:
        same = sp.simplify(difference.xreplace(back)).is_zero
    if same is None:
        same = sp.simplify(difference).is_zero
    if same is None:
        shown = difference.xreplace(back)
        if generic:
            found.append(sp.Eq(shown, 0))
            return False
        raise ModelError(
            f"cannot decide whether the load resonates with the system: whether {shown} = 0 "
            "(a pole of the load's transform at a root of the characteristic equation) is not "
            "known from the values or assumptions given; give numbers or assumptions"
        )
    return bool(same)


class _Poles:
    """Canonical poles: a root equal to a known one (decided) takes its spelling."""

    def __init__(self, system: _System, generic: bool) -> None:
        self.known = list(system.roots)
        self.back = system.back
        self.generic = generic
        self.undecided: list = []

    def canonical(self, root: sp.Expr) -> sp.Expr:
        for known in self.known:
            if known == root or _same(root, known, self.back, self.generic, self.undecided):
                return known
        self.known.append(root)
        return root


def _upper(root: sp.Expr) -> bool | None:
    """True above the real axis, None on it, False below (decided)."""
    return known_sign(sp.im(root), f"the imaginary part of the pole {root}")


def _inverse(terms: list) -> sp.Expr:
    """The inverse Laplace transform of Σ numer(s)/Π (s − q)^order over ``[(numer, {q: order})]``.

    The sum of the residues of R(s) e^{st} (Heaviside expansion); each complex
    pole above the real axis stands for its conjugate pair, 2 Re(residue).
    """
    orders: dict = {}
    for _, roots in terms:
        for q, n in roots.items():
            orders[q] = max(orders.get(q, 0), n)
    total = sp.Integer(0)
    for p, order in orders.items():
        upper = _upper(p)
        if upper is False:
            continue
        h = sp.Add(*(numer * (_s - p) ** (order - roots.get(p, 0))
                     / sp.Mul(*((_s - q) ** n for q, n in roots.items() if q != p))
                     for numer, roots in terms))
        residue = sp.Integer(0)
        for i in range(order):
            value = sp.diff(h, _s, i).subs(_s, p)
            residue += sp.binomial(order - 1, i) * value * t ** (order - 1 - i)
        residue = residue / sp.factorial(order - 1)
        if upper is None:
            total += sp.expand(residue) * sp.exp(p * t)
            continue
        alpha, beta = sp.re(p), sp.im(p)
        re_part, im_part = sp.expand_complex(sp.expand(residue)).as_real_imag()
        total += 2 * sp.exp(alpha * t) * (re_part * sp.cos(beta * t) - im_part * sp.sin(beta * t))
    return total


def _to_exp(expr: sp.Expr) -> sp.Expr:
    """sin, cos, sinh, cosh written with exp (and nothing else rewritten)."""
    i = sp.I
    return expr.replace(sp.sin, lambda a: (sp.exp(i * a) - sp.exp(-i * a)) / (2 * i)).replace(
        sp.cos, lambda a: (sp.exp(i * a) + sp.exp(-i * a)) / 2).replace(
        sp.sinh, lambda a: (sp.exp(a) - sp.exp(-a)) / 2).replace(
        sp.cosh, lambda a: (sp.exp(a) + sp.exp(-a)) / 2)


class _E(sp.Function):
    """exp held apart while expanding: ``expand`` would multiply e^{-x} into denominators."""


def _terms(expr: sp.Expr, var: sp.Symbol) -> list:
    """``expr`` expanded into [(coefficient, dependent)], dependent the product of the
    factors holding ``var`` (its exponentials merged into one), coefficient free of it."""
    held = expr.replace(sp.exp, lambda a: _E(sp.expand(a)))
    result = []
    for term in sp.Add.make_args(sp.expand(held)):
        coefficient, rate, dependent = sp.Integer(1), sp.Integer(0), sp.Integer(1)
        for factor in sp.Mul.make_args(term):
            base, exponent = factor.as_base_exp()
            if isinstance(base, _E) and base.has(var):
                argument = base.args[0]
                slope = argument.coeff(var)
                rate += slope * exponent
                coefficient *= sp.exp(sp.expand((argument - slope * var) * exponent))
            elif isinstance(base, _E):
                coefficient *= sp.exp(base.args[0] * exponent)
            elif factor.has(var):
                dependent *= factor.replace(_E, sp.exp)
            else:
                coefficient *= factor
        rate = sp.expand(rate)
        result.append((coefficient, dependent * sp.exp(rate * var)))
    return result


def _tidy(expr: sp.Expr, var: sp.Symbol) -> sp.Expr:
    """Each coefficient of the time-dependent factors over one factored denominator."""
    groups: dict = {}
    for coefficient, dependent in _terms(expr, var):
        groups[dependent] = groups.get(dependent, 0) + coefficient
    return sp.Add(*(sp.factor(sp.cancel(sp.together(coefficient))) * dependent
                    for dependent, coefficient in groups.items()))


# --- the response ------------------------------------------------------------------------


@dataclass(frozen=True)
class _Solution:
    """The pieces y_a(τ) switched on at each break a (model parameters), and their checks."""

    pieces: tuple            # ((a, y_a(τ)), ...), a ascending, a = 0 first (initial state in it)
    decomposition: Decomposition
    undecided: tuple         # generic mode: the resonance conditions assumed false

    @property
    def tau(self):
        return self.decomposition.tau

    def on_interval(self, index: int) -> sp.Expr:
        """x(t) between break ``index`` and the next, without Heaviside factors."""
        breaks = self.decomposition.breaks
        start = breaks[index]
        return sp.Add(*(y.subs(self.tau, t - a) for a, y in self.pieces
                        if (start - a).is_nonnegative or sp.simplify(start - a).is_nonnegative))

    def expression(self) -> sp.Expr:
        total = sp.Integer(0)
        for a, y in self.pieces:
            shifted = y.subs(self.tau, t - a)
            total += shifted if a == 0 else shifted * sp.Heaviside(t - a, 1)
        return total


def _real_symbols(*exprs) -> dict:
    found = set().union(*(e.free_symbols for e in exprs)) - {t}
    return {s_: sp.Dummy(s_.name, real=True) for s_ in found if not s_.is_extended_real}


def _solve(m, c, k, forcing, x0, v0, case: DampingCase, *, generic: bool = False) -> _Solution:
    """The verified response of one damping case, as shifted pieces."""
    real = _real_symbols(m, c, k, forcing, x0, v0)
    m, c, k, forcing, x0, v0 = (e.xreplace(real) for e in (m, c, k, forcing, x0, v0))
    d = decompose(forcing)
    tau = d.tau
    system = _system(m, c, k, case)
    poles = _Poles(system, generic)
    base = {q: n for q, n in system.roots.items()}
    groups: dict = {}                 # shift a -> [(numer, roots)]
    loads: dict = {}                  # shift a -> the load piece rebuilt from its exp terms
    for a, g in d.steps:
        for coefficient, n, rate in _exp_terms(g, tau):
            mu = poles.canonical(rate)
            roots = dict(base)
            roots[mu] = roots.get(mu, 0) + n + 1
            groups.setdefault(a, []).append((coefficient * sp.factorial(n) / m, roots))
            loads[a] = loads.get(a, 0) + coefficient * tau**n * sp.exp(mu * tau)
    impulses = dict(d.impulses)
    for b, strength in d.impulses:
        groups.setdefault(b, []).append((strength / m, dict(base)))
    initial = (m * (_s * x0 + v0) + system.damping * x0) / m
    groups.setdefault(sp.Integer(0), []).append((initial, dict(base)))
    shifts = [b for b in d.breaks if b in groups]
    raw = {a: _tidy(_inverse(groups[a]), t).xreplace({t: tau}) for a in shifts}
    _verify(system, d, raw, loads, impulses, x0, v0)
    pieces = []
    for a in shifts:
        y = _tidy(raw[a].xreplace(system.back), tau) if system.back else _tidy(raw[a], tau)
        pieces.append((a, y))
    to_user = {dummy: symbol for symbol, dummy in real.items()}
    pieces = tuple((a.xreplace(to_user), y.xreplace(to_user)) for a, y in pieces)
    decomposition = decompose(forcing.xreplace(to_user)) if real else d
    if real:
        pieces = tuple((a, y.xreplace({tau: decomposition.tau})) for a, y in pieces)
    return _Solution(pieces, decomposition, tuple(poles.undecided))


def _exp_zero(expr: sp.Expr, what: str) -> None:
    """Require ``expr`` = 0, written as Σ cₙ,λ tⁿ e^{λt}: each coefficient cancels to zero.

    Exact and fast for the exponential polynomials of this module; a coefficient
    that does not cancel is handed to :func:`symvib._verify.require_zero`
    (simplification, then a high-precision numeric check).
    """
    groups: dict = {}
    for coefficient, dependent in _terms(_to_exp(expr), t):
        groups[dependent] = groups.get(dependent, 0) + coefficient
    for dependent, coefficient in groups.items():
        if sp.cancel(sp.together(coefficient)) != 0:
            require_zero(coefficient, what=f"{what} (the coefficient of {dependent})")


def _verify(system: _System, d: Decomposition, raw: dict, loads: dict, impulses: dict,
            x0, v0) -> None:
    """The ODE on each interval, continuity of x, the jump of x' by I/m, the initial state."""
    m, c, k = system.mass, system.damping, system.stiffness
    tau = d.tau
    breaks = d.breaks
    previous = None
    for index, start in enumerate(breaks):
        active = [a for a in raw if (start - a).is_nonnegative or sp.simplify(start - a).is_nonnegative]
        x = sp.Add(*(raw[a].xreplace({tau: t - a}) for a in active))
        load = sp.Add(*(loads[a].xreplace({tau: t - a}) for a in active if a in loads))
        residual = m * x.diff(t, 2) + c * x.diff(t) + k * x - load
        where = f"the response between t = {start} and the next break"
        _exp_zero(residual, f"{where}: in the equation of motion")
        jump = impulses.get(start, 0) / m
        if previous is None:
            _exp_zero(x.subs(t, 0) - x0, "the response at x(0)")
            _exp_zero(x.diff(t).subs(t, 0) - v0 - jump, "the response at x'(0+)")
        else:
            _exp_zero((x - previous).subs(t, start), f"continuity of x at t = {start}")
            _exp_zero((x - previous).diff(t).subs(t, start) - jump,
                      f"the jump of x' at t = {start}")
        previous = x


def response(model, x0=None, v0=None, *, case=None) -> sp.Equality:
    """Return the exact total response x(t), t >= 0, to pulses, ramps, delays and impulses.

    Parameters
    ----------
    model : SDOF
        Any object with ``mass``, ``damping``, ``stiffness``, ``forcing`` and
        ``coordinate`` as :class:`symvib.SDOF` has; its forcing is a load of
        :mod:`symvib.loads` or any sum of pieces t^n e^{at} (sin or cos)(bt)
        switched by ``Heaviside`` (or a ``Piecewise`` in t), plus impulses
        ``DiracDelta(t - b)``.
    x0, v0 : expression, optional
        x(0) and x'(0-), before any impulse at t = 0; the symbols ``x_0``,
        ``v_0`` if omitted, as in :meth:`SDOF.response`.
    case : DampingCase or str, optional
        The damping case; decided from the model if omitted. When the model does
        not decide it, the result is a ``Piecewise`` over the cases its
        assumptions allow (:func:`symvib.damping.cases_to_build`).

    Returns
    -------
    Equality
        ``Eq(x(t), Σ y_a(t - a) Heaviside(t - a, 1))``, the pieces switched
        on at the load's break points (the one at t = 0 without the factor).

    Raises
    ------
    UnsupportedForcingError
        For a load piece outside the forms above (named).
    ModelError
        If the order of the break points, or whether the load resonates, is
        undecided; or ``case`` contradicts the model.
    VerificationError
        If the result fails its checks (see the module docstring).

    Notes
    -----
    X(s) = [F(s) + m(s x0 + v0) + c x0]/(m s² + c s + k), inverted piece by
    piece with the shift theorem (Eqs. 15, 19-28 give the roots).

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> from symvib.loads import impulse, rectangular_pulse
    >>> response(SDOF(1, 0, 4, rectangular_pulse(8, 1)), 0, 0)
    Eq(x(t), (2*cos(2*t - 2) - 2)*Heaviside(t - 1, 1) - 2*cos(2*t) + 2)
    >>> response(SDOF(1, 2, 1, impulse(3)), 0, 0)
    Eq(x(t), 3*t*exp(-t))
    """
    forcing = sympify_strict(model.forcing, what="forcing")
    if forcing.has(model.coordinate):
        raise ModelError(f"forcing must be a function of t only, got {forcing}")
    x0, v0 = initial_conditions(x0, v0)
    cases = cases_to_build(model, case)
    built = [(_solve(model.mass, model.damping, model.stiffness, forcing, x0, v0, c).expression(),
              condition) for c, condition in cases]
    if len(built) == 1:
        return sp.Eq(model.coordinate, built[0][0])
    return sp.Eq(model.coordinate, sp.Piecewise(*built))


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
    forced: tuple            # ((lo, hi, numpy evaluator of x, of x', mpmath x, mpmath x'), ...)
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
        forced.append((float(lo), float(hi), evaluator(x, [t, _W]), evaluator(v, [t, _W]),
                       evaluator(x, [t, _W], modules="mpmath"),
                       evaluator(v, [t, _W], modules="mpmath")))
    return _Spectrum(float(breaks[-1]), _peak_force(loads), tuple(forced), tuple(resonant))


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
        f = lambda u: abs(piece[4](u, W))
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
                x1m, v1m = last[4](mpmath.mpf(t1), W), last[5](mpmath.mpf(t1), W)
            residual = _residual_maximum(np.array(float(x1m)), np.array(float(v1m)),
                                         np.array(float(near)), float(zeta))
            peaks[i] = max(best, float(residual))
    return ratios.copy(), peaks * w**2 / model.peak_force
