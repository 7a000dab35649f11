"""The domain of a comparison: assumptions, definitions, random points, values, tolerance.

Shared by :mod:`symvib.checking.compare` (deciding) and :mod:`symvib.checking.diagnose` (saying
how two results differ), which run in the worker process of
:mod:`symvib.checking.sandbox`:

* a symbol without assumptions is a positive physical parameter (``x_0``,
  ``v_0``, phases and constants ``A``, ``B`` are real; ``s`` stays complex);
* textbook symbols (ζ, ωn, ωd, r, c_c) are written in m, c, k when only one
  side uses them (:func:`align_definitions`);
* :class:`Sampler` draws exact rational points of the physical domain;
  :func:`evaluate` computes a value to 40 digits, each within half a second;
* :class:`Tolerance` says how far a value may be from the reference's.
"""

from __future__ import annotations

import contextvars
import random
import re
import time
from dataclasses import dataclass, field

import mpmath
import sympy as sp

from ..latex import display
from .budget import OutOfTime, budget, expired
from ..symbols import t as time_symbol

__all__ = [
    "Job", "Outcome", "Context", "Sides", "Points", "Sampler", "Tolerance", "DIGITS", "EXACT",
    "UNDEFINED", "DIAGNOSIS_POINTS", "DISPLAY", "physical", "substitute", "textbook",
    "align_definitions", "draw_sample", "evaluate", "differs", "is_real", "to_mpf", "show",
    "brief", "number_text", "point_text", "point_pairs", "as_sympy", "definitions_text",
    "domain_text", "defined_label", "is_monomial", "join", "nested_context",
]

#: Digits of every numeric evaluation.
DIGITS = 40
#: Relative difference below which two exact values are equal (12 digits of margin).
EXACT = mpmath.mpf(10) ** -(DIGITS - 12)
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
    text = text.replace("sqrt", "√")
    return text if len(text) <= limit else text[:limit - 1] + "…"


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


def to_mpf(value: sp.Expr) -> mpmath.mpf:
    if value.is_Rational:
        return mpmath.mpf(value.p) / value.q
    number = value if value.is_Float else sp.N(value, DIGITS + 5)
    if number.is_Rational:
        return mpmath.mpf(number.p) / number.q
    return mpmath.mpf(number._mpf_)


#: Seconds one evaluation may take; a slower point (exp(exp(exp(...)))) counts as undefined.
_EVALUATION_SECONDS = 0.5


def evaluate(expr: sp.Basic, point: dict, digits: int = DIGITS):
    """``expr`` at ``point`` as an mpmath complex, or None where it is undefined (or too slow)."""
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
                return mpmath.mpc(to_mpf(re_part), to_mpf(im_part))
    except OutOfTime:
        if expired():                  # the enclosing budget ran out, not this evaluation
            raise
        return None
    except (ArithmeticError, TypeError, ValueError, AttributeError, RecursionError,
            NotImplementedError):
        return None


def is_real(value) -> bool:
    return abs(value.imag) <= EXACT * max(abs(value), mpmath.mpf(1e-300))


@dataclass
class Points:
    """The sample: points where the reference is defined, and its values there."""

    points: list
    reference: list
    scale: mpmath.mpf
    real: bool = True


def draw_sample(b: sp.Expr, ctx: Context, extra_symbols=()) -> Points:
    symbols = (b.free_symbols | set(extra_symbols)) - set(ctx.decimal_values)
    sampler = Sampler(symbols, ctx)
    real, complex_ = [], []
    constants = dict(ctx.decimal_values)
    if not symbols:
        value = evaluate(b, constants)
        found = [({}, value)] if value is not None else []
        return _finish(found, [], ctx)
    for _ in range(_DRAWS):
        if ctx.remaining() < 0.4 * ctx.job.timeout and (real or complex_):
            break
        point = sampler.draw()
        value = evaluate(b, {**point, **constants})
        if value is None:
            continue
        (real if is_real(value) else complex_).append((point, value))
        if len(real) >= _POINTS:
            break
    return _finish(real, complex_, ctx)


def _finish(real, complex_, ctx) -> Points:
    use_complex = len(real) < _POINTS // 2 and len(complex_) > len(real)
    chosen = (real + complex_)[:_POINTS] if use_complex else real
    values = [v for _, v in chosen]
    with mpmath.workdps(DIGITS + 10):
        sizes = sorted(abs(v) for v in values if v != 0)
        scale = sizes[len(sizes) // 2] if sizes else mpmath.mpf(1)
    return Points([p for p, _ in chosen], values, scale, not use_complex)


class Tolerance:
    """How far the candidate may be from the reference at a point.

    Exact candidates: 10^-28 relative to the larger of the two values and the
    reference's typical size. A decimal the student typed with its last digit
    in place 10^e stands for any number within h = 10^e / 2 of it; the
    candidate is accepted where it is within the first-order effect of those
    roundings, Σ |∂a/∂v_i| h_i (decimals that did not survive as numbers of
    their own count as a relative rounding h/|v|). ``tolerance=`` gives a
    relative tolerance instead.
    """

    def __init__(self, candidate: sp.Expr, ctx: Context) -> None:
        job = ctx.job
        self.ctx = ctx
        self.user = job.tolerance
        self.unplaced = job.unplaced
        present = [(p, h) for p, _, h in job.decimals if candidate.has(p)]
        self.slopes = [(sp.diff(candidate, p), h) for p, h in present]
        self.approximate = bool(self.user or self.unplaced or self.slopes)

    def allowed(self, point: dict, va, vb, scale):
        with mpmath.workdps(DIGITS + 10):
            size = max(abs(va), abs(vb), scale)
            bound = EXACT * size
            if self.user:
                return max(bound, mpmath.mpf(self.user) * max(abs(vb), scale))
            full = {**point, **self.ctx.decimal_values}
            rounding = mpmath.mpf(0)
            for slope, half in self.slopes:
                value = evaluate(slope, full)
                if value is not None:
                    rounding += abs(value) * to_mpf(half)
            if self.unplaced:
                rounding += mpmath.mpf(self.unplaced) * max(abs(va), abs(vb))
            return bound + rounding * (1 + mpmath.mpf(10) ** -9)


def differs(va, vb, allowed) -> bool:
    if va is None or vb is None:
        return va is not vb
    with mpmath.workdps(DIGITS + 10):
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


def as_sympy(value):
    if value is None:
        return None
    with mpmath.workdps(DIGITS):
        if is_real(value):
            return sp.Float(value.real, DIGITS)
        return sp.Float(value.real, DIGITS) + sp.I * sp.Float(value.imag, DIGITS)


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
