"""Checks that a derived expression really is zero, before it is returned.

Exact first: expansion; then a term-by-term check in which equal radicals are
written alike and each coefficient of the transcendental factors (``exp``,
``sin``, ``cos``, ...) is brought over one denominator; then simplification.
Where SymPy cannot decide, a high-precision numeric check at random points of
the physical domain. A result that fails raises
:class:`~symvib.errors.VerificationError` instead of being returned.

Before all of that, the cheap exact stage for what the responses are made of:
an expression Σ cᵢ tⁿⁱ e^{aᵢ t} cos(bᵢ t) (or sin, or the stable damped_cos,
damped_sinc of :mod:`symvib.special`) with t-free cᵢ, aᵢ, bᵢ is read into its
coefficients per basis function; it is zero when each coefficient is, and each
is an algebraic expression that expansion over one denominator decides. A
response is verified the same way (:func:`require_solution`): the derivatives
of such a sum are sums of the same basis functions, computed on the
coefficients, so that m x'' + c x' + k x - F is a polynomial identity in the
coefficients and x(0), x'(0) are read off. Each step is an identity, so all
zero is a proof; anything else is inconclusive and goes to the full check.
"""

from __future__ import annotations

import random
from collections import defaultdict

import mpmath
import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyRing

from ._budget import OutOfTime, budget, expired
from .errors import VerificationError
from .special import damped_cos, damped_sinc
from .symbols import t

__all__ = ["is_identically_zero", "require_solution", "require_zero", "solves", "starts_at"]

_UNDEFINED = (sp.nan, sp.zoo, sp.oo, -sp.oo)
#: CPU seconds :func:`_clearly_nonzero` gives one evaluation. A witness is only a shortcut: an
#: expression that slow to evaluate at a point (``exp(exp(exp(exp(x))))`` at 40 digits) is
#: left to the stages after it, instead of holding the whole check's time here.
_WITNESS_SECONDS = 0.2


def _numeric_zero(expr: sp.Expr, *, points: int = 6, digits: int = 40) -> bool:
    """Whether ``expr`` vanishes at random positive points, to ``digits`` digits.

    Points where the expression is undefined (``nan``, an infinity) are
    skipped, but ``points`` defined ones are needed: an expression undefined
    everywhere is not zero.
    """
    symbols = sorted(expr.free_symbols, key=str)
    rng = random.Random(20261213)
    checked = 0
    with mpmath.workdps(digits + 10):
        for _ in range(4 * points):
            point = {s_: sp.Rational(rng.randint(1, 400), rng.randint(1, 100)) for s_ in symbols}
            value = sp.N(expr.xreplace(point), digits)
            if value.has(*_UNDEFINED):
                continue
            if not value.is_number or abs(complex(value)) > 10 ** (-digits // 2):
                return False
            checked += 1
            if checked == points:
                return True
    return False


def _clearly_nonzero(expr: sp.Expr, *, digits: int = 40) -> bool:
    """Whether ``expr`` is far from zero at the first of the points of
    :func:`_numeric_zero` where it is a number: a witness that it is not zero.

    Only where every symbol may take that positive rational value (none known
    to be an integer, irrational or not positive); False is inconclusive, and so
    is an evaluation that runs out of :data:`_WITNESS_SECONDS`.
    """
    symbols = sorted(expr.free_symbols, key=str)
    if any(s.is_positive is False or s.is_integer or s.is_rational is False for s in symbols):
        return False
    rng = random.Random(20261213)
    with mpmath.workdps(digits + 10):
        for _ in range(4):
            point = {s_: sp.Rational(rng.randint(1, 400), rng.randint(1, 100)) for s_ in symbols}
            try:
                with budget(_WITNESS_SECONDS):
                    value = sp.N(expr.xreplace(point), digits)
            except OutOfTime:
                if expired():                   # the caller's budget ran out, not this one
                    raise
                return False
            if value.has(*_UNDEFINED):
                continue
            return value.is_number and abs(complex(value)) > 10 ** (-digits // 2)
    return False


def _factored_radicals(expr: sp.Expr) -> sp.Expr:
    """``expr`` with the base of every radical of a sum factored.

    SymPy spells one radical in several ways (``sqrt(4*k*m - 4*k*m*zeta**2)``
    and ``2*sqrt(k)*sqrt(m)*sqrt(1 - zeta**2)``); factoring the base and letting
    SymPy take out the factors it may (those known to be positive) writes them
    alike. Each rewrite is an identity.
    """
    return expr.replace(
        lambda e: e.is_Pow and e.exp.is_Rational and not e.exp.is_Integer and e.base.is_Add,
        lambda e: sp.Pow(sp.factor(e.base), e.exp),
    )


def _vanishes_termwise(expanded: sp.Expr) -> bool:
    """Whether each coefficient of the transcendental factors of ``expanded`` is zero.

    The terms are grouped by their product of function factors (``exp(...)``,
    ``sin(...)``, ...); each group's algebraic coefficient is put over one
    denominator and its numerator expanded. All zero proves ``expanded`` zero;
    anything else is inconclusive (equal factors may be spelled differently).
    """
    groups = defaultdict(list)
    for term in sp.Add.make_args(_factored_radicals(expanded)):
        functions = [f for f in sp.Mul.make_args(term) if f.atoms(sp.Function)]
        groups[sp.Mul(*functions)].append(sp.Mul(*(f for f in sp.Mul.make_args(term)
                                                    if f not in functions)))
    for coefficients in groups.values():
        numerator = sp.numer(sp.together(sp.Add(*coefficients)))
        if sp.expand(_factored_radicals(sp.expand(numerator))) != 0:
            return False
    return True


# --- sums of exponentials, sines and cosines times powers of t ------------------
#
# A structure is {key: coefficient}, the coefficients free of t, a key
# (family, n, p, q, kind) standing for tⁿ times:
#   ("trig", n, a, b, "cos" | "sin"):     e^{a t} cos(b t) or e^{a t} sin(b t) (b = 0: e^{a t})
#   ("damped", n, σ, ω, "cos" | "sinc"):  damped_cos(σ, ω, t) or damped_sinc(σ, ω, t)

_ONE = ("trig", 0, sp.S.Zero, sp.S.Zero, "cos")
_DAMPED = {damped_cos: "cos", damped_sinc: "sinc"}
_MAX_POWER = 6


def _linear(u: sp.Expr):
    """``(slope, rest)`` with u = slope·t + rest, both free of t; None if u is not."""
    rest, dependent = u.as_independent(t, as_Add=True)
    slope = sp.S.Zero
    for term in sp.Add.make_args(dependent):
        coefficient, factor = term.as_independent(t, as_Add=False)
        if factor != t:
            return None
        slope += coefficient
    return slope, rest


def _accumulate(into: dict, key, value) -> None:
    into[key] = into[key] + value if key in into else value


def _sinusoid(kind: str, u: sp.Expr):
    """cos u or sin u for u = b t + φ: cos φ cos bt ∓ sin φ sin bt, with b written positive."""
    parts = _linear(u)
    if parts is None:
        return None
    b, phase = parts
    sign = 1
    if b.could_extract_minus_sign():
        b, sign = -b, -1                          # cos(-bt) = cos bt, sin(-bt) = -sin bt
    cos_key, sin_key = ("trig", 0, sp.S.Zero, b, "cos"), ("trig", 0, sp.S.Zero, b, "sin")
    if kind == "cos":
        return {cos_key: sp.cos(phase), sin_key: -sign * sp.sin(phase)}
    return {sin_key: sign * sp.cos(phase), cos_key: sp.sin(phase)}


def _product_key(one, other):
    """The key of the product of two basis functions, or None if it is not one."""
    if one[0] == "damped":
        one, other = other, one
    family, n, p, q, kind = other
    if one[0] == "damped":                        # a product of two damped functions
        return None
    if one[2:] == _ONE[2:]:                       # tⁿ times anything
        return family, n + one[1], p, q, kind
    if family == "damped":
        return None
    if q == 0:                                    # tⁿ e^{at} times tᵐ e^{a't} (cos, sin)
        return "trig", n + one[1], p + one[2], one[3], one[4]
    if one[3] == 0:
        return "trig", n + one[1], p + one[2], q, kind
    return None                                   # a product of sinusoids


def _product(one: dict, other: dict):
    result = {}
    for key, value in one.items():
        for key2, value2 in other.items():
            combined = _product_key(key, key2)
            if combined is None:
                return None
            _accumulate(result, combined, value * value2)
    return result


def _structure(expr: sp.Expr):
    """``expr`` as ``{key: coefficient}`` (see above), or None if it is not such a sum."""
    if not expr.has(t):
        return {_ONE: expr}
    if expr == t:
        return {("trig", 1, sp.S.Zero, sp.S.Zero, "cos"): sp.S.One}
    if expr.is_Add:
        result = {}
        for term in expr.args:
            part = _structure(term)
            if part is None:
                return None
            for key, value in part.items():
                _accumulate(result, key, value)
        return result
    if expr.is_Mul:
        coefficient, dependent = expr.as_independent(t, as_Add=False)
        result = {_ONE: coefficient}
        for factor in sp.Mul.make_args(dependent):
            part = _structure(factor)
            result = None if part is None else _product(result, part)
            if result is None:
                return None
        return result
    if expr.is_Pow:
        if not (expr.exp.is_Integer and 0 < expr.exp <= _MAX_POWER):
            return None
        base = _structure(expr.base)
        result = base
        for _ in range(int(expr.exp) - 1):
            result = None if result is None else _product(result, base)
        return result
    if isinstance(expr, sp.exp):
        parts = _linear(expr.args[0])
        return None if parts is None else {("trig", 0, parts[0], sp.S.Zero, "cos"): sp.exp(parts[1])}
    if isinstance(expr, (sp.cos, sp.sin)):
        return _sinusoid("cos" if isinstance(expr, sp.cos) else "sin", expr.args[0])
    if type(expr) in _DAMPED:
        sigma, omega, time = expr.args
        if time != t or sigma.has(t) or omega.has(t):
            return None
        return {("damped", 0, sigma, omega, _DAMPED[type(expr)]): sp.S.One}
    return None


def _derivative(structure: dict, lift) -> dict:
    """d/dt of a structure: (tⁿ f)' = n tⁿ⁻¹ f + tⁿ f', each f' a sum of the same family.

    (e^{at} cos bt)' = a e^{at} cos bt - b e^{at} sin bt, (e^{at} sin bt)' = a e^{at} sin bt
    + b e^{at} cos bt; damped_cos' = -σ damped_cos + (σ² - ω²) damped_sinc, damped_sinc' =
    damped_cos - σ damped_sinc (their ``fdiff``). ``lift`` turns a, b, σ, ω into the
    values' arithmetic.
    """
    result = {}
    for (family, n, p, q, kind), value in structure.items():
        if n:
            _accumulate(result, (family, n - 1, p, q, kind), value * n)
        same = (family, n, p, q, kind)
        if family == "trig":
            if p != 0:                               # (written zero: no term; else the rule)
                _accumulate(result, same, lift(p) * value)
            if q != 0:
                other = "sin" if kind == "cos" else "cos"
                _accumulate(result, (family, n, p, q, other),
                            lift(q) * value * (-1 if kind == "cos" else 1))
        elif kind == "cos":
            _accumulate(result, same, lift(p) * value * -1)
            _accumulate(result, (family, n, p, q, "sinc"),
                        (lift(p) * lift(p) - lift(q) * lift(q)) * value)
        else:
            _accumulate(result, (family, n, p, q, "cos"), value)
            _accumulate(result, same, lift(p) * value * -1)
    return result


def _at_zero(structure: dict, zero):
    """The value at t = 0: e^0 cos 0 = damped_cos(σ, ω, 0) = 1, sin 0 = damped_sinc(.., 0) = 0."""
    total = zero
    for (_, n, _, _, kind), value in structure.items():
        if n == 0 and kind == "cos":
            total = total + value
    return total


def _cos_sin(angle: sp.Expr) -> tuple:
    """cos and sin of ``angle``, a sum taken apart by the addition formulas term by term
    (no multiple angles: cos 40ψ stays as it is)."""
    if not angle.is_Add:
        return sp.cos(angle), sp.sin(angle)
    head, tail = angle.as_two_terms()
    (c1, s1), (c2, s2) = (sp.cos(head), sp.sin(head)), _cos_sin(tail)
    return c1 * c2 - s1 * s2, s1 * c2 + c1 * s2


def _canonical(expr: sp.Expr) -> sp.Expr:
    """``expr`` with the cosines and sines of sums apart and its radicals of fractions split.

    A phase ψ - φ, φ = atan(a/b) or atan2(y, x): cos(ψ - φ) = cos ψ cos φ + sin ψ sin φ,
    where SymPy writes cos(atan(a/b)) = 1/√(a²/b² + 1) and cos(atan2(y, x)) = x/√(x² + y²),
    the radicals of the amplitude beside it. A radical of a fraction, B^(p/2) for
    B = N/D with D > 0, becomes N^(p/2)/√D^p with N expanded: √(a²/b² + 1) is
    √(a² + b²)/|b| (SymPy knows |b| for numbers). Each rewrite is an identity
    (√(N/D) = √N/√D for any N when D > 0); a D of unknown sign is left alone.
    """
    def split(power):
        numerator, denominator = power.base.as_numer_denom()
        if denominator == 1 or not denominator.is_positive:
            return power
        return sp.Pow(sp.expand(numerator), power.exp) * sp.sqrt(denominator) ** -power.exp.p

    expr = expr.replace(lambda e: isinstance(e, (sp.cos, sp.sin)) and e.args[0].is_Add,
                        lambda e: _cos_sin(e.args[0])[isinstance(e, sp.sin)])
    return expr.replace(
        lambda e: e.is_Pow and e.exp.is_Rational and e.exp.q == 2 and e.base.is_Add, split)


class _NotRational(Exception):
    """An expression that is not rational in the variables of an :class:`_Algebra`."""


class _Fraction:
    """numerator/denominator, polynomials of one ring, never reduced (no gcd: cheap)."""

    __slots__ = ("num", "den")

    def __init__(self, num, den):
        self.num, self.den = num, den

    def __add__(self, other):
        if self.den == other.den:
            return _Fraction(self.num + other.num, self.den)
        return _Fraction(self.num * other.den + other.num * self.den, self.den * other.den)

    def __mul__(self, other):
        if isinstance(other, int):
            return _Fraction(self.num * other, self.den)
        return _Fraction(self.num * other.num, self.den * other.den)

    def __sub__(self, other):
        return self + other * -1


#: trial division of an integer under a square root by the primes below this (the rest is
#: one factor)
_TRIAL = 10**5


def _split_integer(n: int) -> dict[int, int]:
    """``{factor: power}`` with product ``n`` > 1: its primes below :data:`_TRIAL`, and the rest.

    Trial division alone, with no primality test of what remains: any split whose
    product is ``n`` keeps √n = Π √fᵖ an identity, and a finer one only finds more
    proofs. factorint's rho, p-1 and ECM stages (even with a limit) spent 8 s on the
    600 digits of c² - 4mk for c = 1e300, its final primality test a second more.
    """
    factors: dict[int, int] = defaultdict(int)
    for prime in sp.sieve.primerange(2, _TRIAL):
        if prime * prime > n:
            break
        while n % prime == 0:
            factors[prime] += 1
            n //= prime
    if n > 1:
        factors[n] += 1
    return factors


class _Algebra:
    """The t-free expressions given as fractions over the rationals, with square roots.

    Every square root √D becomes a variable r with r² = D (of an integer D > 1,
    the product of those of its factors, as SymPy writes √3 √19289 as √57867),
    every other function value (e^{…}, cos φ, π, …) a variable of its own; a
    fraction is zero when its numerator, each r² replaced by D, is the zero
    polynomial (a proof; the converse need not hold). The expressions are first
    written :func:`_canonical`. Raises :class:`_NotRational` for a float, a root
    other than a square root, or a root inside a root.
    """

    def __init__(self, exprs):
        self._written = {}
        exprs = [self._canonical(e) for e in exprs]
        if any(e.has(sp.Float) for e in exprs):
            raise _NotRational("a float")
        atoms = set().union(*(e.atoms(sp.Function, sp.NumberSymbol) for e in exprs))
        self.opaque = {f: sp.Dummy() for f in atoms}
        self.radicals, roots = {}, {}
        for e in exprs:
            for power in self._opaque_free(e).atoms(sp.Pow):
                if power.exp.is_Integer:
                    continue
                if not (power.exp.is_Rational and power.exp.q == 2) or any(
                        not b.exp.is_Integer for b in power.base.atoms(sp.Pow)):
                    raise _NotRational(power)
                if power.base.is_Integer and power.base > 1:    # √(3·19289) = √3 √19289
                    factors = _split_integer(int(power.base))
                    self.radicals[power] = sp.Mul(*(
                        roots.setdefault(sp.Integer(prime), sp.Dummy()) ** (times * power.exp.p)
                        for prime, times in factors.items()))
                else:
                    root = roots.setdefault(power.base, sp.Dummy())
                    self.radicals[power] = root**power.exp.p
            if e.has(sp.I):
                self.radicals[sp.I] = roots.setdefault(sp.Integer(-1), sp.Dummy())
        symbols = set().union(*(self._plain(e).free_symbols for e in exprs), roots.values(),
                              *(base.free_symbols for base in roots))
        gens = sorted(symbols, key=sp.default_sort_key) or [sp.Dummy()]
        self.ring = PolyRing(gens, QQ)
        self.index = {g: i for i, g in enumerate(gens)}
        self.zero = _Fraction(self.ring.zero, self.ring.one)
        self._lifted = {}
        self.squares = [(self.index[r], self.lift(base)) for base, r in roots.items()]

    def _canonical(self, expr):
        """``expr`` written :func:`_canonical`, once per expression."""
        if expr not in self._written:
            self._written[expr] = _canonical(sp.sympify(expr))
        return self._written[expr]

    def _opaque_free(self, expr):
        return expr.xreplace(self.opaque) if self.opaque else expr

    def _plain(self, expr):
        expr = self._opaque_free(expr)
        return expr.xreplace(self.radicals) if self.radicals else expr

    def lift(self, expr) -> _Fraction:
        if expr not in self._lifted:
            self._lifted[expr] = self._fraction(self._plain(self._canonical(expr)))
        return self._lifted[expr]

    def _fraction(self, expr) -> _Fraction:
        if expr.is_Rational:
            return _Fraction(self.ring(QQ(expr.p, expr.q)), self.ring.one)
        if expr in self.index:
            return _Fraction(self.ring.gens[self.index[expr]], self.ring.one)
        if expr.is_Add or expr.is_Mul:
            parts = [self._fraction(a) for a in expr.args]
            total = parts[0]
            for part in parts[1:]:
                total = total * part if expr.is_Mul else total + part
            return total
        if expr.is_Pow and expr.exp.is_Integer:
            base, power = self._fraction(expr.base), int(expr.exp)
            if power < 0:
                base, power = _Fraction(base.den, base.num), -power
            return _Fraction(base.num**power, base.den**power)
        raise _NotRational(expr)

    def is_zero(self, value: _Fraction) -> bool:
        numerator = value.num
        for index, square in self.squares:
            parts = defaultdict(dict)                    # r^(2j + e) -> D^j r^e, e in {0, 1}
            for monom, coefficient in numerator.terms():
                reduced = monom[:index] + (monom[index] % 2,) + monom[index + 1:]
                parts[monom[index] // 2][reduced] = coefficient
            top = max(parts, default=0)                  # times den(D)^top: stays a polynomial
            numerator = sum((self.ring.from_dict(p) * square.num**j * square.den ** (top - j)
                             for j, p in parts.items()), self.ring.zero)
        return not numerator


def _lifted(structures, others=()):
    """The algebra of the structures' coefficients, parameters and ``others``, and the
    structures with their coefficients lifted into it; None where not rational."""
    exprs = list(others)
    for structure in structures:
        for (_, _, p, q, _), value in structure.items():
            exprs += [p, q, value]
    try:
        algebra = _Algebra(exprs)
        return algebra, [{key: algebra.lift(v) for key, v in s.items()} for s in structures]
    except _NotRational:
        return None, None


def _structure_vanishes(expr: sp.Expr) -> bool:
    """Whether every coefficient of ``expr`` as a structure is zero; False is inconclusive."""
    structure = _structure(expr)
    if structure is None:
        return False
    algebra, lifted = _lifted([structure])
    return algebra is not None and all(algebra.is_zero(v) for v in lifted[0].values())


def solves(expr: sp.Expr, coefficients, forcing=0) -> bool:
    """Whether ``expr`` provably solves Σⱼ ``coefficients[j]`` x⁽ʲ⁾ = ``forcing``, cheaply.

    The coefficients are free of t, from x up. True is a proof on the
    coefficients of ``expr`` (see the module notes); False means only that
    ``expr`` is not such a sum or its coefficients did not cancel: the caller
    checks the substituted residual instead.

    Examples
    --------
    >>> import sympy as sp
    >>> k, m = sp.symbols("k m", positive=True)
    >>> solves(sp.sin(sp.sqrt(k / m) * t), (k, 0, m))
    True
    >>> solves(sp.sin(t), (k, 0, m))
    False
    """
    proof = _Proof(expr, coefficients, forcing)
    return proof.ready and all(proof.algebra.is_zero(v) for v in proof.residual().values())


def starts_at(expr: sp.Expr, x0, v0) -> bool:
    """Whether ``expr`` provably has x(0) = ``x0`` and x'(0) = ``v0``, cheaply (as :func:`solves`).

    Examples
    --------
    >>> import sympy as sp
    >>> w = sp.Symbol("omega", positive=True)
    >>> starts_at(sp.cos(w * t) + sp.sin(w * t) / w, 1, 1), starts_at(sp.cos(w * t), 1, 1)
    (True, False)
    """
    proof = _Proof(expr, (), 0, (x0, v0))
    return proof.ready and proof.starts(0, x0) and proof.starts(1, v0)


class _Proof:
    """``expr``, the coefficients and the forcing lifted into one :class:`_Algebra`."""

    def __init__(self, expr, coefficients, forcing, starts=()):
        expr, forcing = sp.sympify(expr), sp.sympify(forcing)
        coefficients = [sp.sympify(a) for a in coefficients]
        starts = [sp.sympify(v) for v in starts]
        self.ready = False
        if any(a.has(t) for a in coefficients + starts):
            return
        known, driving = _structure(expr), _structure(forcing)
        if known is None or driving is None:
            return
        self.algebra, lifted = _lifted([known, driving], coefficients + starts)
        if self.algebra is not None:
            self.ready = True
            self.known, self.driving = lifted
            self.coefficients = [self.algebra.lift(a) for a in coefficients]

    def residual(self) -> dict:
        """Σⱼ coefficients[j] D^j expr - forcing, per basis function."""
        residual, power = {}, self.known
        for j, coefficient in enumerate(self.coefficients):
            if j:
                power = _derivative(power, self.algebra.lift)
            for key, value in power.items():
                _accumulate(residual, key, coefficient * value)
        for key, value in self.driving.items():
            _accumulate(residual, key, value * -1)
        return residual

    def starts(self, order: int, value) -> bool:
        """Whether the ``order``-th derivative at t = 0 is ``value``."""
        at = _derivative(self.known, self.algebra.lift) if order else self.known
        return self.algebra.is_zero(_at_zero(at, self.algebra.zero) - self.algebra.lift(value))


def require_solution(expr: sp.Expr, coefficients, forcing=0, *, x0=None, v0=None,
                     what: str) -> None:
    """Raise :class:`VerificationError` unless ``expr`` solves the equation and the initial values.

    The equation is Σⱼ ``coefficients[j]`` x⁽ʲ⁾ = ``forcing`` (coefficients free of t,
    from x up); ``x0``, ``v0``: x(0), x'(0), not checked when None. Proved by
    :func:`solves` and :func:`starts_at` where they can, else by
    :func:`require_zero` on the substituted residual and initial values.

    Examples
    --------
    >>> import sympy as sp
    >>> m, k = sp.symbols("m k", positive=True)
    >>> w = sp.sqrt(k / m)
    >>> require_solution(sp.cos(w * t) + sp.sin(w * t) / w, (k, 0, m), x0=1, v0=1, what="x")
    >>> require_solution(sp.cos(t), (k, 0, m), what="x")
    Traceback (most recent call last):
    ...
    symvib.errors.VerificationError: x in the equation of motion: the residual (k - m)*cos(t) is not zero
    """
    expr = sp.sympify(expr)
    starts = [v for v in (x0, v0) if v is not None]
    proof = _Proof(expr, coefficients, forcing, starts)
    if not (proof.ready and all(proof.algebra.is_zero(v) for v in proof.residual().values())):
        residual = sp.Add(*(a * sp.diff(expr, t, j) for j, a in enumerate(coefficients)))
        require_zero(residual - forcing, what=f"{what} in the equation of motion")
    for order, value, where in ((0, x0, "x(0)"), (1, v0, "x'(0)")):
        if value is not None and not (proof.ready and proof.starts(order, value)):
            start = sp.diff(expr, t, order).subs(t, 0)
            require_zero(start - value, what=f"{what} at {where}")


def is_identically_zero(expr: sp.Expr, *, numeric: bool = True) -> bool:
    """Whether ``expr`` is zero: exactly if SymPy can tell, else numerically.

    An expression holding ``nan`` or an infinity is never zero.

    Examples
    --------
    >>> import sympy as sp
    >>> k, m, zeta, t = sp.symbols("k m zeta t", positive=True)
    >>> w = sp.sqrt(4*k*m - 4*k*m*zeta**2) / (2*m)
    >>> is_identically_zero(sp.sin(w*t) - sp.sin(sp.sqrt(k/m)*sp.sqrt(1 - zeta**2)*t))
    True
    >>> is_identically_zero(sp.nan)
    False
    """
    expr = sp.sympify(expr)
    if expr.has(*_UNDEFINED):
        return False
    if expr == 0 or (expr.has(t) and _structure_vanishes(expr)):
        return True
    expanded = sp.expand(expr)
    if expanded == 0 or _vanishes_termwise(expanded):
        return True
    if _clearly_nonzero(expanded):                  # no simplify can make it zero
        return False
    if sp.simplify(expanded) == 0:
        return True
    return numeric and _numeric_zero(expanded)


def require_zero(expr: sp.Expr, *, what: str) -> None:
    """Raise :class:`VerificationError` unless ``expr`` is identically zero."""
    if not is_identically_zero(expr):
        raise VerificationError(f"{what}: the residual {sp.simplify(expr)} is not zero")
