"""The response to pulses, ramps, delayed loads and impulses, by the Laplace transform.

:func:`response` solves m x'' + c x' + k x = F(t) for a load that
:func:`symvib.loads.decompose` writes as shifted sums of tⁿ e^{μt} and impulses,
inverting each term by the residues of R(s) e^{st} at its known poles, and
verifies the result before it returns it; :mod:`symvib.transient` describes the
route and builds the peaks and the shock spectrum on it.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._memo import Memo
from ._sympify import sympify_strict
from ._validate import initial_conditions
from ._verify import require_zero, solves, starts_at
from .damping import DampingCase, cases_to_build
from .errors import ModelError, UnsupportedForcingError
from .loads import Decomposition, decompose, known_sign
from .symbols import t

__all__ = ["response"]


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
            else:                                   # _E may sit in a denominator
                coefficient *= factor.replace(_E, sp.exp)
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


#: The verified solutions of this process, by their arguments: the response of a model is
#: asked for again by the quantities built on it (a support's absolute acceleration, the
#: peaks), and solving and verifying it costs seconds. Bounded; a failure is not kept.
_SOLVED = Memo(128)


def _solve(m, c, k, forcing, x0, v0, case: DampingCase, *, generic: bool = False) -> _Solution:
    """The verified response of one damping case, as shifted pieces; solved once per process
    for each set of arguments (:data:`_SOLVED`)."""
    return _SOLVED.get_or((m, c, k, forcing, x0, v0, case, generic),
                          lambda: _solve_computed(m, c, k, forcing, x0, v0, case,
                                                  generic=generic))


def _solve_computed(m, c, k, forcing, x0, v0, case: DampingCase, *,
                    generic: bool = False) -> _Solution:
    """:func:`_solve`, computed."""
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
    """Each piece solves the equation of motion from its start; then so does their sum.

    The piece y_a(τ) switched on at a solves m y'' + c y' + k y = g_a(τ) (its load
    piece) from y_a(0) = 0, y_a'(0) = I_a/m (the piece at 0 from x0 and v0 + I_0/m).
    That is the same as the ODE on each interval, continuity of x and the jump of x'
    by I/m at each break: the response on an interval less the response on the one
    before is the piece switched on between them. Each piece is proved on its
    coefficients (:func:`symvib._verify.solves`, written with exponentials as its load
    is); what that does not prove, :func:`_exp_zero` checks on the substituted residual.
    """
    m, c, k = system.mass, system.damping, system.stiffness
    for a, piece in raw.items():
        y = _to_exp(piece.xreplace({d.tau: t}))
        load = sp.sympify(loads.get(a, 0)).xreplace({d.tau: t})
        jump = impulses.get(a, 0) / m
        y0, y1 = (x0, v0 + jump) if a == 0 else (sp.Integer(0), jump)
        where = f"the piece switched on at t = {a}"
        if not solves(y, (k, c, m), load):
            _exp_zero(m * y.diff(t, 2) + c * y.diff(t) + k * y - load,
                      f"{where}: in the equation of motion")
        if not starts_at(y, y0, y1):
            _exp_zero(y.subs(t, 0) - y0, f"{where}: its value at the start")
            _exp_zero(y.diff(t).subs(t, 0) - y1, f"{where}: its slope at the start")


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
