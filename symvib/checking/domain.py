"""The domain of a comparison: assumptions, definitions, random points, values, tolerance.

Shared by :mod:`symvib.checking.compare` (deciding) and :mod:`symvib.checking.diagnose` (saying
how two results differ), which run in the worker process of
:mod:`symvib.checking.sandbox`:

* a symbol without assumptions is a positive physical parameter (``x_0``,
  ``v_0``, phases and constants ``A``, ``B`` are real; ``s`` stays complex);
* textbook symbols (ζ, ωn, ωd, r, c_c) are written in m, c, k when only one
  side uses them (:func:`align_definitions`);
* :class:`Sampler` draws exact rational points of the physical domain;
  :func:`exact_at` gives the exact value where it is a rational number;
  :func:`evaluate` computes a value to 40 digits -- more when the numbers
  written are large or small (:func:`working_digits`) --, each within half a
  second;
* :class:`Tolerance` says how far a value may be from the reference's.
"""

from __future__ import annotations

import contextvars
import functools
import math
import random
import re
import time
from dataclasses import dataclass, field

import mpmath
import numpy
import sympy as sp

from ..latex import display
from .budget import OutOfTime, budget, expired
from ..symbols import t as time_symbol

__all__ = [
    "Job", "Outcome", "Context", "Sides", "Points", "Sampler", "Tolerance", "DIGITS", "EXACT",
    "UNDEFINED", "DIAGNOSIS_POINTS", "DISPLAY", "physical", "substitute", "textbook",
    "align_definitions", "draw_sample", "evaluate", "Evaluator", "exact_at", "working_digits",
    "exact_bound",
    "differs", "is_real", "to_mpf", "show", "brief", "number_text", "numbers_text",
    "point_text", "point_pairs", "as_sympy", "definitions_text",
    "domain_text", "defined_label", "is_monomial", "join", "nested_context",
]

#: Digits of a numeric evaluation when the numbers written are of ordinary size.
DIGITS = 40
#: Digits of margin left for round-off: values computed to d digits are equal within 10^-(d-12).
_MARGIN = 12
#: Relative difference below which two exact values are equal at DIGITS (12 digits of margin).
EXACT = mpmath.mpf(10) ** -(DIGITS - _MARGIN)
#: The most digits an evaluation is given (numbers written with more digits are compared
#: exactly or not at all).
_MAX_DIGITS = 2000
#: Points compared, and how many random draws may be spent finding them.
_POINTS = 12
_DRAWS = 10 * _POINTS
#: Points the diagnosis evaluates its guesses at.
DIAGNOSIS_POINTS = 6
UNDEFINED = (sp.nan, sp.zoo, sp.oo, -sp.oo)
#: Names taken as real (of either sign) when declared without assumptions.
_REAL_NAMES = {"x_0", "v_0", "x0", "v0", "phi", "psi", "theta", "alpha", "varphi",
               "A", "B", "C", "D", "C_1", "C_2", "C1", "C2", "A_1", "A_2", "B_1", "B_2"}
_ANGLE_NAMES = {"phi", "psi", "theta", "alpha", "varphi"}
#: Names left complex: the characteristic-equation variable.
_COMPLEX_NAMES = {"s", "lambda"}


# --------------------------------------------------------------------------- job and outcome

@dataclass(frozen=True)
class Job:
    """What the worker compares; built by :func:`symvib.check`.

    ``decimals`` holds ``(placeholder, value, half_unit)`` for every decimal the
    student typed: the candidate holds the placeholder where the number stood.
    ``unplaced`` is the relative rounding of typed decimals that could not be
    located in the built expression. ``definitions`` are ``(symbol, value)``
    pairs (a model's ζ, ωn, ...), ``ode`` the equation of motion a response
    must satisfy, ``initial`` the targets ``(x(0), x'(0))``.
    """

    candidate: sp.Basic
    reference: sp.Basic
    timeout: float
    decimals: tuple = ()
    unplaced: float = 0.0
    tolerance: float | None = None
    domain: tuple = ()
    case: str | None = None
    definitions: tuple = ()
    ode: sp.Basic | None = None
    initial: tuple | None = None
    seed: int = 20261213


@dataclass(frozen=True)
class Outcome:
    """The worker's answer: a verdict without presentation."""

    equivalent: bool
    method: str
    explanation: str
    diagnosis: str | None = None
    point: tuple | None = None
    candidate_value: sp.Expr | None = None
    reference_value: sp.Expr | None = None


# --------------------------------------------------------------------------- display

_SHOWN_NAMES = {
    "omega_n": "ωn", "omega_d": "ωd", "omega": "ω", "zeta": "ζ", "phi": "φ", "psi": "ψ",
    "theta": "θ", "Delta": "Δ", "pi": "π", "tau_n": "τn", "lambda": "λ", "sigma": "σ",
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "mu": "μ",
}
_NAME = re.compile(r"\b[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*\b")
#: Definitions used to rewrite the candidate, shown back in its own symbols.
DISPLAY: contextvars.ContextVar = contextvars.ContextVar("symvib_check_display", default=())


def show(expr, *, limit: int = 120) -> str:
    """A short plain-text form for explanations: ``x0 cos(ωn t) + v0 sin(ωn t)/ωn``.

    Examples
    --------
    >>> import sympy as sp
    >>> show(sp.Symbol("x_0") * sp.exp(-sp.Symbol("zeta") * sp.Symbol("omega_n")))
    'x0 exp(-ωn ζ)'
    >>> show(sp.sqrt(sp.Abs(sp.Symbol("zeta")**2 - 1)))
    '√(|ζ^2 - 1|)'
    """

    if isinstance(expr, sp.core.relational.Relational) and expr.rel_op in ("==", "<", "<=",
                                                                          ">", ">=", "!="):
        op = {"==": "="}.get(expr.rel_op, expr.rel_op)
        text = f"{show(expr.lhs, limit=limit)} {op} {show(expr.rhs, limit=limit)}"
        return text if len(text) <= limit else text[:limit - 1] + "…"
    if isinstance(expr, sp.Basic) and DISPLAY.get():
        expr = _in_candidate_symbols(expr, DISPLAY.get())
    text = sp.sstr(display(expr) if isinstance(expr, sp.Basic) else expr)
    text = text.replace("**", "^").replace("*", " ")
    text = _NAME.sub(lambda m: _SHOWN_NAMES.get(m.group(), m.group().replace("_", "")
                                               if re.fullmatch(r"[A-Za-z]_\d", m.group())
                                               else m.group()), text)
    text = _bars(text.replace("sqrt", "√"))
    return text if len(text) <= limit else text[:limit - 1] + "…"


def _bars(text: str) -> str:
    """``Abs(ζ^2 - 1)`` written ``|ζ^2 - 1|``."""
    start = text.find("Abs(")
    while start >= 0:
        depth, end = 0, start + 3
        for end in range(start + 3, len(text)):
            depth += {"(": 1, ")": -1}.get(text[end], 0)
            if depth == 0:
                break
        if depth:
            return text
        text = f"{text[:start]}|{text[start + 4:end]}|{text[end + 1:]}"
        start = text.find("Abs(")
    return text


def _in_candidate_symbols(expr: sp.Basic, used) -> sp.Basic:
    """``expr`` written back in the textbook symbols the candidate used (ωn, ζ, ωd).

    The definitions used on the candidate are inverted (k = m ωn², c = 2 ζ ωn m),
    the result simplified briefly, and ωn sqrt(1 - ζ²) written ωd. For display only.
    """
    names = {s.name: s for s, _ in used}
    original = expr
    try:
        with budget(0.3):
            symbols = {s.name: s for s in expr.free_symbols if isinstance(s, sp.Symbol)}
            mass = symbols.get("M", symbols.get("m"))
            inverse = {}
            if "omega_n" in names and mass is not None and "k" in symbols:
                inverse[symbols["k"]] = mass * names["omega_n"] ** 2
            if "zeta" in names and "omega_n" in names and mass is not None and "c" in symbols:
                inverse[symbols["c"]] = 2 * names["zeta"] * names["omega_n"] * mass
            if inverse:
                expr = sp.simplify(expr.xreplace(inverse))
            if "omega_d" in names and "zeta" in names and "omega_n" in names:
                expr = expr.subs(sp.sqrt(1 - names["zeta"] ** 2),
                                 names["omega_d"] / names["omega_n"])
            for symbol, value in used:
                expr = expr.subs(value, symbol).subs(1 / value, 1 / symbol)
    except (OutOfTime, Exception):                  # a display nicety only
        return original
    return expr


def brief(expr) -> str:
    """The shorter of the two forms of ``expr``: ``1 - r^2``, not ``(1 - r)(1 + r)``."""
    return min(show(expr), show(sp.expand(expr)), key=len)


def number_text(value, digits: int = 4) -> str:
    if value is None:
        return "undefined (or too large to evaluate)"
    if isinstance(value, mpmath.mpc) and abs(value.imag) > EXACT * abs(value):
        return mpmath.nstr(value, digits)
    real = value.real if isinstance(value, mpmath.mpc) else value
    return mpmath.nstr(real, digits, strip_zeros=True)


def numbers_text(va, vb, digits: int = 4) -> tuple[str, str]:
    """Two values with as many digits as it takes to tell them apart (4 at least).

    Examples
    --------
    >>> with mpmath.workdps(15):
    ...     numbers_text(mpmath.mpf(10)**40 + 1, mpmath.mpf(10)**40)
    ('1.0e+40', '1.0e+40')
    >>> with mpmath.workdps(60):
    ...     numbers_text(mpmath.mpf(10)**40 + 1, mpmath.mpf(10)**40)
    ('10000000000000000000000000000000000000001.0', '10000000000000000000000000000000000000000.0')
    """
    shown = number_text(va, digits), number_text(vb, digits)
    limit = max(digits, mpmath.mp.dps)
    while shown[0] == shown[1] and digits < limit and va is not None and vb is not None \
            and va != vb:
        digits = min(limit, 2 * digits)
        shown = number_text(va, digits), number_text(vb, digits)
    return shown


def point_text(point: dict) -> str:
    parts = []
    for sym, value in sorted(point.items(), key=lambda item: item[0].name):
        name = show(sp.Symbol(sym.name))
        if value.is_Integer:
            parts.append(f"{name} = {value}")
        else:
            parts.append(f"{name} = {mpmath.nstr(to_mpf(value), 4)}")
    return ", ".join(parts)


# --------------------------------------------------------------------------- context

class Context:
    """Shared state of one comparison: the deadline, the domain, the time symbol."""

    def __init__(self, job: Job) -> None:
        self.job = job
        self.start = time.process_time()     # CPU time, as the stage budgets count it
        self.rng = random.Random(job.seed)
        self.domain = {name: (sp.Rational(lo), sp.Rational(hi)) for name, lo, hi in job.domain}
        self.case = job.case
        self.frozen: dict = {}
        self.decimal_values = {p: v for p, v, _ in job.decimals}

    def remaining(self) -> float:
        return self.job.timeout * 0.9 - (time.process_time() - self.start)

    def share(self, fraction: float) -> float:
        return max(0.05, min(self.remaining(), self.job.timeout * fraction))

    # coordinates and their derivatives become plain real numbers for sampling
    def freeze(self, expr: sp.Basic) -> sp.Basic:
        atoms = [a for a in sp.preorder_traversal(expr)
                 if isinstance(a, (sp.Derivative, sp.Subs)) or
                 isinstance(a, sp.core.function.AppliedUndef)]
        for atom in atoms:
            if atom not in self.frozen:
                self.frozen[atom] = sp.Dummy(show(atom), real=True)
        return expr.xreplace(self.frozen) if atoms else expr


# --------------------------------------------------------------------------- assumptions

def physical(*exprs: sp.Basic) -> tuple[list[sp.Basic], dict]:
    """The expressions with assumption-free symbols made positive (or real, by name)."""
    symbols = set().union(*(e.free_symbols for e in exprs))
    mapping = {}
    for sym in symbols:
        if isinstance(sym, sp.Dummy) or not isinstance(sym, sp.Symbol):
            continue
        if set(sym.assumptions0) - {"commutative"} or sym.name in _COMPLEX_NAMES:
            continue
        if sym.name in _REAL_NAMES:
            mapping[sym] = sp.Symbol(sym.name, real=True)
        else:
            mapping[sym] = sp.Symbol(sym.name, positive=True)
    return [substitute(e, mapping) for e in exprs], mapping


def substitute(expr: sp.Basic, mapping: dict) -> sp.Basic:
    """``expr.xreplace(mapping)``, keeping relations unevaluated (an ``Eq`` stays an ``Eq``)."""
    if not mapping:
        return expr
    if isinstance(expr, sp.core.relational.Relational):
        return type(expr)(substitute(expr.lhs, mapping), substitute(expr.rhs, mapping),
                          evaluate=False)
    if isinstance(expr, sp.Tuple):
        return sp.Tuple(*(substitute(e, mapping) for e in expr))
    return expr.xreplace(mapping)


def textbook(names: dict) -> dict:
    """Textbook definitions in the symbols at hand: {name: (value, needed names)}."""
    def sym(name):
        return names.get(name) or sp.Symbol(name, positive=True)

    mass = "M" if "M" in names else "m"
    m, c, k = sym(mass), sym("c"), sym("k")
    return {
        "omega_n": (sp.sqrt(k / m), {mass, "k"}),
        "zeta": (c / (2 * sp.sqrt(k * m)), {mass, "c", "k"}),
        "omega_d": (sym("omega_n") * sp.sqrt(1 - sym("zeta") ** 2), {"omega_n", "zeta"}),
        "r": (sym("omega") / sym("omega_n"), {"omega", "omega_n"}),
        "c_c": (2 * sp.sqrt(k * m), {mass, "k"}),
        "f_n": (sym("omega_n") / (2 * sp.pi), {"omega_n"}),
        "tau_n": (2 * sp.pi / sym("omega_n"), {"omega_n"}),
    }


def _reachable(names: set, table: dict) -> set:
    """``names`` and every textbook symbol that can be written in them."""
    reach = set(names)
    grew = True
    while grew:
        grew = False
        for name, (_, needs) in table.items():
            if name not in reach and needs and needs <= reach:
                reach.add(name)
                grew = True
    return reach


def align_definitions(a: sp.Basic, b: sp.Basic, job: Job) -> tuple[sp.Basic, sp.Basic, list]:
    """Write textbook symbols in the other side's parameters where only one side uses them.

    Returns the two expressions and the definitions used, as ``(symbol, value, side)``.
    """
    used: list = []
    model = {s.name: (v, {x.name for x in v.free_symbols}) for s, v in job.definitions}
    for _ in range(6):
        names_a = {s.name: s for s in a.free_symbols if isinstance(s, sp.Symbol)}
        names_b = {s.name: s for s in b.free_symbols if isinstance(s, sp.Symbol)}
        table = {**textbook({**names_b, **names_a}), **model}
        changed = False
        for name, (value, needs) in table.items():
            for own, other, side in ((names_a, names_b, "a"), (names_b, names_a, "b")):
                reach = _reachable(set(other), table)
                if name in own and name not in other and needs and needs <= reach | (
                        set(own) - {name}) and needs & reach:
                    value = value.xreplace({s: other.get(s.name, own.get(s.name, s))
                                            for s in value.free_symbols})
                    if side == "a":
                        a = a.xreplace({own[name]: value})
                    else:
                        b = b.xreplace({own[name]: value})
                    used.append((own[name], value, side))
                    changed = True
                    break
            if changed:
                break
        if not changed:
            break
    return a, b, used


# --------------------------------------------------------------------------- sampling

class Sampler:
    """Random points of the physical domain, as exact rationals.

    Positive parameters in [0.25, 5]; t in (0, 6]; real symbols of either sign;
    ζ alternately below and above 1 (or within the damping case's range); r
    alternately below and above resonance; ``domain`` intervals as given. With
    m, c, k but no ζ, c is set to 2 ζ sqrt(k m) with ζ drawn the same way, so
    that both damping regimes (or the case's) are sampled.
    """

    def __init__(self, symbols, ctx: Context) -> None:
        self.symbols = sorted(symbols, key=lambda s: s.name)
        self.ctx = ctx
        self.count = 0
        names = {s.name for s in self.symbols}
        mass = "M" if "M" in names else "m"
        self.derived_c = ("zeta" not in names and {mass, "c", "k"} <= names
                          and "c" not in ctx.domain)
        self.mass = mass

    def _zeta_range(self, alternate: bool):
        case = self.ctx.case
        if case == "undamped":
            return None
        if case == "critically damped":
            return (sp.Integer(1), sp.Integer(1))
        if case == "underdamped" or (case is None and alternate):
            return (sp.Rational(1, 20), sp.Rational(19, 20))
        return (sp.Rational(21, 20), sp.Integer(3))

    def _uniform(self, lo, hi):
        if lo == hi:
            return lo
        return lo + (hi - lo) * sp.Rational(self.ctx.rng.randint(1, 99), 100)

    def value(self, sym: sp.Symbol, even: bool) -> sp.Expr:
        rng, name = self.ctx.rng, sym.name
        if name in self.ctx.domain:
            return self._uniform(*self.ctx.domain[name])
        if sym.is_integer:
            value = sp.Integer(rng.randint(1, 5))
            return value if sym.is_nonnegative or rng.random() < 0.5 else -value
        if name == time_symbol.name:
            return sp.Rational(rng.randint(1, 120), 20)
        if name == "zeta":
            span = self._zeta_range(even)
            return sp.Integer(0) if span is None else self._uniform(*span)
        if name == "r":
            return sp.Rational(rng.randint(1, 19), 20) if even else \
                sp.Rational(rng.randint(21, 80), 20)
        magnitude = sp.Rational(rng.randint(5, 100), 20)
        if sym.is_nonnegative or sym.is_positive:
            return magnitude
        if sym.is_nonpositive or sym.is_negative:
            return -magnitude
        if name in _ANGLE_NAMES:
            return sp.Rational(rng.choice([i for i in range(-60, 61) if i]), 20)
        return magnitude if rng.random() < 0.5 else -magnitude

    def draw(self) -> dict:
        even = self.count % 2 == 0
        self.count += 1
        point = {sym: self.value(sym, even) for sym in self.symbols}
        if self.derived_c:
            by_name = {s.name: s for s in self.symbols}
            span = self._zeta_range(even)
            ratio = sp.Integer(0) if span is None else self._uniform(*span)
            m, k = point[by_name[self.mass]], point[by_name["k"]]
            point[by_name["c"]] = 2 * ratio * sp.sqrt(k * m)
        return point


def _number_digits(number: sp.Rational) -> float:
    """Decimal digits of the larger of |p| and q: what tells ``p/q`` from its neighbours."""
    return max(abs(number.p), number.q).bit_length() * 0.30103


def _size(expr: sp.Basic, symbol: float) -> float:
    """Decimal digits below which a relative difference may hide in ``expr`` (generously).

    A term can reach 10^size at the sample points, or carry a number written
    with ``size`` digits (10^15, 1/10^30): 10^40 + 1 and 10^40 agree to 40
    digits, (x - 10^15)^2 + 1 and (x - 10^15)^2 to 30. Numbers count their
    digits, a symbol ``symbol`` digits (the size of its values); sums take the
    largest part, products add their parts' sizes, a power multiplies its
    base's by the exponent, a function doubles its arguments' (the second
    order of its series: cos(x/10^30) and 1 differ by 10^-60 x²/2). Higher
    orders are not counted: exp(x/10^30) and 1 + x/10^30 + x²/(2·10^60) agree
    to 90 digits, beyond this estimate.
    """
    if expr.is_Rational:
        return _number_digits(expr)
    if expr.is_Float:
        return _number_digits(sp.Rational(expr))
    if not expr.args:
        return symbol if expr.free_symbols else 1.0
    if expr.is_Pow:
        base = _size(expr.base, symbol)
        power = expr.exp
        if power.is_Rational:
            return min(_MAX_DIGITS, max(1, abs(power)) * base + _number_digits(power))
        return min(_MAX_DIGITS, base * (1 + _size(power, symbol)))
    parts = [_size(arg, symbol) for arg in expr.args if isinstance(arg, sp.Basic)]
    if not parts:
        return 1.0
    if expr.is_Add:
        return max(parts) + math.log10(len(parts))
    if expr.is_Mul:
        return min(_MAX_DIGITS, sum(parts))
    return min(_MAX_DIGITS, 2 * sum(parts))     # cos(x/10^30) - 1 is of order 10^-60


#: Digits of a size that 40-digit values resolve with room to spare (a relative 10^-20).
_RESOLVED = DIGITS - 20


def working_digits(*exprs: sp.Basic, ctx: Context | None = None) -> int:
    """Digits to evaluate ``exprs`` to: 40, or 20 more than the digits a difference may hide in.

    40 digits cannot tell 10^40 from 10^40 + 1: the digits of the numbers
    written (:func:`_size`) raise the precision, up to 2000 digits. Symbols count
    the digits of their largest sample value (6, or the domain's bounds).

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x", positive=True)
    >>> working_digits(x**2 + 3*x + 1), working_digits(x + 10**40), working_digits(x**100)
    (40, 61, 100)
    """
    largest = 6.0
    if ctx is not None:
        for lo, hi in ctx.domain.values():
            for bound in (lo, hi):
                if bound != 0:
                    largest = max(largest, abs(float(bound)), 1 / abs(float(bound)))
    symbol = math.log10(largest)
    size = max((_size(e, symbol) for e in exprs), default=0.0)
    return int(min(_MAX_DIGITS, DIGITS + max(0, math.ceil(size) - _RESOLVED)))


def exact_bound(digits: int = DIGITS) -> mpmath.mpf:
    """The relative difference below which two values computed to ``digits`` digits are equal."""
    with mpmath.workdps(digits + 10):
        return mpmath.mpf(10) ** -(digits - _MARGIN)


def to_mpf(value: sp.Expr, digits: int = DIGITS) -> mpmath.mpf:
    if value.is_Rational:
        return mpmath.mpf(value.p) / value.q
    number = value if value.is_Float else sp.N(value, digits + 5)
    if number.is_Rational:
        return mpmath.mpf(number.p) / number.q
    return mpmath.mpf(number._mpf_)


#: Seconds one evaluation may take; a slower point (exp(exp(exp(...)))) counts as undefined.
_EVALUATION_SECONDS = 0.5


def exact_at(expr: sp.Basic, point: dict):
    """``expr`` at ``point`` when SymPy's exact arithmetic makes it a rational number, else None.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x", positive=True)
    >>> exact_at(x**2 + 10**40, {x: sp.Rational(1, 2)})
    40000000000000000000000000000000000000001/4
    >>> exact_at(sp.exp(x), {x: sp.Rational(1, 2)}) is None
    True
    """
    try:
        with budget(_EVALUATION_SECONDS):
            value = expr.xreplace(point)
    except OutOfTime:
        if expired():
            raise
        return None
    except (ArithmeticError, TypeError, ValueError, AttributeError, RecursionError,
            NotImplementedError):
        return None
    return value if isinstance(value, sp.Basic) and value.is_Rational else None


#: Values already computed in this worker, by expression, point and digits: grading a class
#: checks many answers against one reference at the same points (the sample is drawn from
#: the job's seed), and the diagnosis tries the same guesses of it. Only defined values are
#: kept (None may be an evaluation out of time).
_VALUES: dict = {}
_KEPT_VALUES = 20000


def evaluate(expr: sp.Basic, point: dict, digits: int = DIGITS):
    """``expr`` at ``point`` as an mpmath complex, or None where it is undefined (or too slow)."""
    value = _value(expr, point, digits)
    return None if value is _SLOW else value


#: What :func:`_evaluate` returns for an evaluation that ran out of its own time.
_SLOW = object()
#: Points at which an answer may run out of its evaluation time before :class:`Evaluator`
#: stops trying it at the rest of the sample.
_SLOW_POINTS = 2


class Evaluator:
    """One expression's values, point after point, as :func:`evaluate` gives them.

    Once it has run out of its evaluation time (:data:`_EVALUATION_SECONDS`) at
    :data:`_SLOW_POINTS` points, it is too large to evaluate (``exp(exp(exp(exp(x))))``):
    it is undefined at the rest of the sample without half a second spent at each.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x", positive=True)
    >>> values = Evaluator(x**2, DIGITS)
    >>> values({x: sp.Integer(3)})
    mpc(real='9.0', imag='0.0')
    >>> values.slow
    0
    """

    def __init__(self, expr: sp.Basic, digits: int = DIGITS) -> None:
        self.expr = expr
        self.digits = digits
        self.slow = 0

    def __call__(self, point: dict):
        if self.slow >= _SLOW_POINTS:
            return None
        value = _value(self.expr, point, self.digits)
        if value is _SLOW:
            self.slow += 1
            return None
        return value


def _value(expr: sp.Basic, point: dict, digits: int):
    """:func:`evaluate`'s value, or :data:`_SLOW`; defined values are kept in :data:`_VALUES`."""
    try:
        key = (expr, frozenset(point.items()), digits)
        known = _VALUES.get(key)
    except TypeError:                   # an unhashable value in the point: not kept
        return _evaluate(expr, point, digits)
    if known is None:
        known = _evaluate(expr, point, digits)
        if known is not None and known is not _SLOW:
            if len(_VALUES) >= _KEPT_VALUES:
                _VALUES.clear()
            _VALUES[key] = known
    return known


def _evaluate(expr: sp.Basic, point: dict, digits: int):
    try:
        with budget(_EVALUATION_SECONDS):
            value = expr.xreplace(point)
            if value.has(*UNDEFINED):
                return None
            number = value.evalf(digits)
            if not number.is_number or number.has(*UNDEFINED):
                return None
            re_part, im_part = number.as_real_imag()
            with mpmath.workdps(digits + 10):
                return mpmath.mpc(to_mpf(re_part, digits), to_mpf(im_part, digits))
    except OutOfTime:
        if expired():                  # the enclosing budget ran out, not this evaluation
            raise
        return _SLOW
    except (ArithmeticError, TypeError, ValueError, AttributeError, RecursionError,
            NotImplementedError):
        return None


def is_real(value) -> bool:
    return abs(value.imag) <= EXACT * max(abs(value), mpmath.mpf(1e-300))


@dataclass
class Points:
    """The sample: points where the reference is defined, its values there, their digits.

    ``real`` says whether the reference is real at every point.
    """

    points: list
    reference: list
    scale: mpmath.mpf
    real: bool = True
    digits: int = DIGITS


def draw_sample(b: sp.Expr, ctx: Context, extra_symbols=(), *, digits: int = DIGITS) -> Points:
    """Points where the reference is defined, real or complex there (compared in both parts:
    ``sqrt(abs(ζ² - 1))`` is told from ``sqrt(ζ² - 1)``, complex for ζ < 1), in the order drawn.
    """
    symbols = (b.free_symbols | set(extra_symbols)) - set(ctx.decimal_values)
    sampler = Sampler(symbols, ctx)
    found = []
    constants = dict(ctx.decimal_values)
    if not symbols:
        value = evaluate(b, constants, digits)
        return _finish([({}, value)] if value is not None else [], digits)
    for _ in range(_DRAWS):
        if ctx.remaining() < 0.4 * ctx.job.timeout and found:
            break
        point = sampler.draw()
        value = evaluate(b, {**point, **constants}, digits)
        if value is None:
            continue
        found.append((point, value))
        if len(found) >= _POINTS:
            break
    return _finish(found, digits)


def _finish(found, digits) -> Points:
    values = [v for _, v in found]
    with mpmath.workdps(digits + 10):
        sizes = sorted(abs(v) for v in values if v != 0)
        scale = sizes[len(sizes) // 2] if sizes else mpmath.mpf(1)
    return Points([p for p, _ in found], values, scale, all(is_real(v) for v in values),
                  digits)


class Tolerance:
    """How far the candidate may be from the reference at a point.

    Exact candidates: 10^-28 relative to the larger of the two values and the
    reference's typical size, when evaluated to 40 digits (10^-(d-12) for d
    digits: :func:`working_digits`). A decimal the student typed with its last digit
    in place 10^e stands for any number within h = 10^e / 2 of it; the
    candidate is accepted where it is within the first-order effect of those
    roundings, Σ |∂a/∂v_i| h_i (decimals that did not survive as numbers of
    their own count as a relative rounding h/|v|). The allowances of several
    decimals must be one choice at every point: :meth:`fits` asks for values
    v_i + δ_i, |δ_i| <= h_i, that give the reference at all the points, so that a
    loose 0.01 cannot cover a truncated 9.16. ``tolerance=`` gives a relative
    tolerance instead.
    """

    def __init__(self, candidate: sp.Expr, ctx: Context, digits: int = DIGITS) -> None:
        job = ctx.job
        self.ctx = ctx
        self.digits = digits
        self.user = job.tolerance
        self.unplaced = job.unplaced
        self.candidate = candidate
        self.present = [(p, h) for p, _, h in job.decimals if candidate.has(p)]
        self.slopes = [(sp.diff(candidate, p), h) for p, h in self.present]
        self.approximate = bool(self.user or self.unplaced or self.slopes)

    def allowed(self, point: dict, va, vb, scale):
        with mpmath.workdps(self.digits + 10):
            size = max(abs(va), abs(vb), scale)
            bound = exact_bound(self.digits) * size
            if self.user:
                return max(bound, mpmath.mpf(self.user) * max(abs(vb), scale))
            full = {**point, **self.ctx.decimal_values}
            rounding = mpmath.mpf(0)
            for slope, half in self.slopes:
                value = evaluate(slope, full, self.digits)
                if value is not None:
                    rounding += abs(value) * to_mpf(half)
            if self.unplaced:
                rounding += mpmath.mpf(self.unplaced) * max(abs(va), abs(vb))
            return bound + rounding * (1 + mpmath.mpf(10) ** -9)


    def fits(self, points: list, references: list, scale) -> int | None:
        """The point no single choice of the typed decimals (within their rounding) explains.

        None when one choice gives the reference at every point, to a relative
        10^-9 (or when the question does not apply: no placed decimals, a
        relative rounding of merged decimals, a tolerance given, a value
        undefined). Solved by Gauss-Newton steps on the decimals scaled to
        [-1, 1], each a least-squares step within the bounds.
        """
        if self.user or self.unplaced or not self.present or not points:
            return None
        holders = [p for p, _ in self.present]
        centre = [self.ctx.decimal_values[p] for p in holders]
        halves = [h for _, h in self.present]
        try:
            with budget(max(0.05, min(2.0, self.ctx.remaining() / 4))):
                compiled = self._compiled(holders, points[0])
                rows = [self._row(point, vb, compiled, scale) for point, vb in
                        zip(points, references)]
                return _fitted(rows, centre, halves, self.digits)
        except OutOfTime:
            if expired():
                raise
            return None
        except (ArithmeticError, TypeError, ValueError, ZeroDivisionError):
            return None

    def _compiled(self, holders: list, point: dict):
        """``(symbols, functions)``: the candidate and its slopes as mpmath functions of the
        decimals and then the point's symbols, compiled once for all the points."""
        symbols = [s for s in point if s not in holders]
        functions = [sp.lambdify(holders + symbols, e, "mpmath")
                     for e in [self.candidate, *(s for s, _ in self.slopes)]]
        return symbols, functions

    def _row(self, point, vb, compiled, scale):
        """The candidate and its slopes at ``point`` as mpmath functions of the decimals."""
        symbols, functions = compiled
        with mpmath.workdps(self.digits + 10):
            at = [to_mpf(sp.sympify(point[s]), self.digits + 10) for s in symbols]
            size = max(abs(vb), scale)
        return [functools.partial(_at_point, f, at) for f in functions], vb, size


def _at_point(function, at: list, *decimals):
    """``function(*decimals, *at)``: a compiled function of the decimals at one point."""
    return function(*decimals, *at)


#: Relative residual below which one choice of the typed decimals gives the reference.
_FIT = 1e-9


def _fitted(rows, centre, halves, digits) -> int | None:
    """Index of the worst point when no decimals within [v - h, v + h] fit every row, else None."""
    n = len(centre)
    u = numpy.zeros(n)
    worst = None
    for _ in range(8):
        residual, jacobian = [], []
        with mpmath.workdps(digits + 10):
            args = [mpmath.mpf(c.p) / c.q + to_mpf(h) * mpmath.mpf(float(x))
                    for c, h, x in zip(centre, halves, u)]
            for functions, vb, size in rows:
                value = mpmath.mpc(functions[0](*args))
                r = (value - vb) / size
                slopes = [mpmath.mpc(f(*args)) * to_mpf(h) / size
                          for f, h in zip(functions[1:], halves)]
                residual += [float(r.real), float(r.imag)]
                jacobian += [[float(s.real) for s in slopes], [float(s.imag) for s in slopes]]
        residual, jacobian = numpy.array(residual), numpy.array(jacobian)
        errors = numpy.abs(residual[0::2]) + numpy.abs(residual[1::2])
        worst = int(numpy.argmax(errors))
        if errors[worst] <= _FIT:
            return None
        u = numpy.clip(u + _bounded_step(jacobian, -residual, -1 - u, 1 - u), -1, 1)
    return worst


def _bounded_step(jacobian, target, lower, upper):
    """A least-squares step within [lower, upper]: variables that leave it are held at the bound."""
    step = numpy.zeros(jacobian.shape[1])
    free = numpy.ones(jacobian.shape[1], dtype=bool)
    for _ in range(jacobian.shape[1] + 1):
        fixed = ~free
        rest = target - jacobian[:, fixed] @ step[fixed]
        if free.any():
            step[free] = numpy.linalg.lstsq(jacobian[:, free], rest, rcond=None)[0]
        outside = free & ((step < lower) | (step > upper))
        if not outside.any():
            break
        step = numpy.clip(step, lower, upper)
        free &= ~outside
    return numpy.clip(step, lower, upper)


def differs(va, vb, allowed) -> bool:
    if va is None or vb is None:
        return va is not vb
    with mpmath.workdps(DIGITS + 10):          # va - vb is rounded, not truncated: exact enough
        return abs(va - vb) > allowed


# --------------------------------------------------------------------------- shared helpers

@dataclass
class Sides:
    """A candidate value and a reference value being compared, with what they carry."""

    a: sp.Expr
    b: sp.Expr
    a_frozen: sp.Expr
    b_frozen: sp.Expr
    used: list = field(default_factory=list)
    label: sp.Basic | None = None


def defined_label(label) -> str:
    return f" for {show(label)}" if label is not None else ""


def definitions_text(used) -> str:
    if not used:
        return ""
    return " (with " + ", ".join(f"{show(s)} = {show(v)}" for s, v, _ in used) + ")"


def domain_text(sample: Points, ctx: Context) -> str:
    symbols = {s.name for p in sample.points[:1] for s in p}
    parts = []
    if "r" in symbols:
        parts.append("r below and above 1")
    if "zeta" in symbols and ctx.case is None:
        parts.append("ζ below and above 1")
    if time_symbol.name in symbols:
        parts.append("t > 0")
    if ctx.case:
        parts.append(f"the {ctx.case} case")
    positive = sorted(show(s) for p in sample.points[:1] for s in p
                      if s.is_positive and s.name not in ("r", "zeta", "t"))
    if positive:
        parts.insert(0, ", ".join(positive[:6]) + " > 0")
    return f" ({'; '.join(parts)})" if parts else ""


def point_pairs(point: dict) -> tuple:
    return tuple(sorted(((s.name, v) for s, v in point.items()), key=lambda p: p[0]))


def as_sympy(value, digits: int = DIGITS):
    if value is None:
        return None
    with mpmath.workdps(digits):
        if is_real(value):
            return sp.Float(value.real, digits)
        return sp.Float(value.real, digits) + sp.I * sp.Float(value.imag, digits)


def is_monomial(expr) -> bool:
    return all(f.is_number or f.is_Symbol or (f.is_Pow and f.base.is_Symbol and f.exp.is_number)
               for f in sp.Mul.make_args(expr))


def join(context: str, message: str) -> str:
    """``"Solved for s: you are missing ..."`` from a context and a sentence."""
    if not context:
        return message
    return f"{context[0].upper()}{context[1:]}: {message[0].lower()}{message[1:]}"


def nested_context(outer: str, inner: str) -> str:
    return f"{outer}, {inner}" if outer else inner
