"""Say how a candidate differs from its reference: the mistake a student most likely made.

Each finder tries one kind of mistake -- the negative of the reference, sin and
cos exchanged, the principal value of tan⁻¹ where atan2 belongs, ωn where ωd
belongs, a term missing or with the wrong sign or coefficient, an extra term,
a constant factor, a missing square root, a single differing part -- by
evaluating the guess at a few of the sample points. For a response x(t), the
equation of motion and the initial conditions are checked as well, so that
"it satisfies the ODE but not x(0) = x0" can be said. Runs in the worker.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath
import sympy as sp

from .domain import (
    DIAGNOSIS_POINTS, DIGITS, Context, Points, Sides, brief, defined_label, differs,
    evaluate, exact_bound, is_monomial, is_real, join, number_text, numbers_text, point_text,
    show, textbook, to_mpf,
)
from .budget import OutOfTime, budget
from .factors import named_factor
from .._verify import _clearly_nonzero
from ..symbols import t as time_symbol

__all__ = ["Finding", "diagnose", "explain"]


@dataclass(frozen=True)
class Finding:
    """A mistake found: its tag (``Verdict.diagnosis``) and the sentence that explains it."""

    tag: str
    message: str
    #: Whether the message already names a point (then no example point is added).
    pointed: bool = False


# --------------------------------------------------------------------------- diagnosis

class _Probe:
    """Evaluates guesses of the reference at a few points and compares them with the answer."""

    def __init__(self, sides: Sides, sample: Points, values, ctx: Context) -> None:
        self.ctx = ctx
        self.sides = sides
        count = min(DIAGNOSIS_POINTS, len(sample.points))
        self.indices = list(range(count))
        self.points = [{**sample.points[i], **ctx.decimal_values} for i in self.indices]
        self.answer = [values[i][0] for i in self.indices]
        self.allowed = [values[i][1] for i in self.indices]
        self.reference = [sample.reference[i] for i in self.indices]
        self.scale = sample.scale
        self.digits = sample.digits

    def values(self, expr):
        frozen = self.ctx.freeze(expr)
        return [evaluate(frozen, p, self.digits) for p in self.points]

    def matches(self, expr) -> bool:
        """Whether the guess gives the answer at every point (evaluated until one differs)."""
        if self.ctx.remaining() <= 0:
            raise OutOfTime
        frozen = self.ctx.freeze(expr)
        return all(not differs(va, evaluate(frozen, p, self.digits), allowed)
                   for va, p, allowed in zip(self.answer, self.points, self.allowed))

    def equal(self, x, y) -> bool:
        """Whether two subexpressions agree at the points (to 20 digits, or 4 if tolerant)."""
        if self.ctx.remaining() <= 0:
            raise OutOfTime
        if x.is_number and y.is_number and x != y:
            return False
        close = mpmath.mpf(10) ** (-4 if self.tolerant else -20)
        x, y = self.ctx.freeze(x), self.ctx.freeze(y)
        with mpmath.workdps(DIGITS + 10):
            for point in self.points:           # until a point tells them apart
                u = evaluate(x, point, self.digits)
                v = None if u is None else evaluate(y, point, self.digits)
                if u is None or v is None:
                    return False
                if abs(u - v) > close * max(abs(u), abs(v), 1e-30):
                    return False
        return True

    def constant_ratio(self, numerator, denominator):
        """The constant numerator/denominator over the points, or None."""
        ratios = []
        with mpmath.workdps(DIGITS + 10):
            for n, d, allowed in zip(numerator, denominator, self.allowed):
                if n is None or d is None:
                    return None
                if abs(d) <= allowed:
                    continue
                ratios.append(n / d)
            if len(ratios) < 2:
                return None
            spread = max(abs(q - ratios[0]) for q in ratios)
            tol = mpmath.mpf(10) ** -20 if not self.tolerant else mpmath.mpf(10) ** -3
            if spread > tol * max(1, abs(ratios[0])):
                return None
            return ratios[0]

    @property
    def tolerant(self) -> bool:
        return bool(self.ctx.job.decimals or self.ctx.job.tolerance or self.ctx.job.unplaced)


def _nice(value) -> sp.Expr | None:
    """A real ratio as a simple exact number (2, 1/2, 2π, 1/(2π), -1, ...), or None."""
    if value is None or not is_real(value):
        return None
    real = value.real
    for base in (sp.Integer(1), sp.pi, sp.pi**2, 1 / sp.pi):
        with mpmath.workdps(DIGITS):
            candidate = sp.nsimplify(sp.Float(real / to_mpf(base), 30), rational=True,
                                     tolerance=1e-12)
        if candidate.is_Rational and candidate.q <= 12 and abs(candidate.p) <= 24:
            return candidate * base
    return None


def _terms(expr: sp.Expr, depth: int = 0) -> list:
    """Additive terms of ``expr``, distributing a factor over one sum (without expanding)."""
    if isinstance(expr, sp.Add):
        return [t for arg in expr.args for t in _terms(arg, depth + 1)]
    if isinstance(expr, sp.Mul) and depth < 4:
        sums = [f for f in expr.args if isinstance(f, sp.Add)]
        if len(sums) == 1:
            rest = sp.Mul(*(f for f in expr.args if f is not sums[0]))
            return [rest * term for term in _terms(sums[0], depth + 1)]
    return [expr]


def _swap_trig(expr, target=None):
    def swap(e):
        return (sp.cos if isinstance(e, sp.sin) else sp.sin)(e.args[0])
    if target is not None:
        return expr.xreplace({target: swap(target)})
    return expr.replace(lambda e: isinstance(e, (sp.sin, sp.cos)), swap)


def _principal(expr):
    return expr.replace(lambda e: isinstance(e, sp.atan2),
                        lambda e: sp.atan(e.args[0] / e.args[1]))


_FINDERS = ()        # filled in below, once the finders are defined


def diagnose(sides, sample, values, differing, ctx, time_response) -> list:
    """At most two findings: the most specific mistake, then what else is wrong.

    The second is, for a response, the equation of motion or the initial
    conditions; else where the answer agrees (below resonance only, ...), or
    the symbols it has that the reference lacks.
    """
    probe = _Probe(sides, sample, values, ctx)
    args = (sides, probe, sample, values, differing, ctx)
    seconds = [_region, lambda *a: _extra_symbols(sides, ctx)]
    if time_response:
        seconds.insert(0, lambda *a: _solution_checks(sides, probe, ctx))
    findings: list = []
    try:
        with budget(max(0.05, ctx.remaining())):
            for finder in _FINDERS:
                found = _attempt(finder, args)
                if found:
                    findings.append(found)
                    break
            for finder in seconds:
                if len(findings) >= 2:
                    break
                found = _attempt(finder, args)
                if found and all(found.tag != f.tag for f in findings):
                    if findings and found.tag == "extra symbols" and \
                            findings[0].tag == "initial conditions":
                        continue
                    findings.append(found)
    except OutOfTime:
        pass
    return findings


def _attempt(finder, args):
    try:
        return finder(*args)
    except OutOfTime:
        raise
    except Exception:           # a guess that SymPy cannot evaluate is no diagnosis
        return None


def _undefined(sides, probe, sample, values, differing, ctx):
    for index in differing:
        va = values[index][0]
        if va is None:
            return Finding("undefined", "Your answer is undefined (a division by zero, an "
                            "infinite value, or too large to evaluate) at "
                            f"{point_text(sample.points[index])}, where the reference is "
                            "finite.", True)
        if is_real(sample.reference[index]) and not is_real(va):
            return Finding("not real", "Your answer is not real at "
                            f"{point_text(sample.points[index])}, where the reference is: "
                            "check the sign under a square root (1 - ζ² for a damped "
                            "oscillation, ζ² - 1 for an overdamped decay).", True)
    return None


def _negated(sides, probe, *_):
    if probe.matches(-sides.b):
        return Finding("sign", "Your answer has the wrong sign: it is the negative of the "
                        "reference. Check the overall sign (the direction of x, or of a force).")
    return None


def _quadrant(sides, probe, sample, values, differing, ctx):
    b = sides.b
    if not b.has(sp.atan2):
        return None
    pairs = [(e.args[0], e.args[1]) for e in b.atoms(sp.atan2)]
    y, x = pairs[0]
    message = ("The phase is in the wrong quadrant: tan⁻¹(y/x) gives the principal value, "
               "between -90° and 90°, but the phase lag lies between 0 and 180°. Use "
               f"atan2({brief(y)}, {brief(x)}), which adds π where {brief(x)} < 0 (above "
               "resonance).")
    if probe.matches(_principal(b)):
        return Finding("quadrant", message)
    with mpmath.workdps(DIGITS + 10):
        gaps = []
        for index in differing:
            va, vb = values[index][0], sample.reference[index]
            if va is None:
                return None
            gaps.append(abs(abs(va - vb) - mpmath.pi))
        if gaps and max(gaps) < mpmath.mpf(10) ** -10 * (1 + 100 * probe.tolerant):
            return Finding("quadrant", message)
    return None


def _sin_cos(sides, probe, *_):
    b = sides.b
    trig = list(b.atoms(sp.sin, sp.cos))
    if not trig:
        return None
    if probe.matches(_swap_trig(b)):
        return Finding("sin/cos swapped", "sin and cos are swapped: with sin and cos "
                        "exchanged, your answer is the reference. At t = 0 sin is 0 and cos is "
                        "1, so the x(0) term goes with cos.")
    if len(trig) > 1:
        for atom in sorted(trig, key=sp.default_sort_key):
            if probe.matches(_swap_trig(b, atom)):
                return Finding("sin/cos swapped",
                                f"sin and cos are swapped in {show(_swap_trig(atom))}: the "
                                f"reference has {show(atom)} there.")
    return None


def _branch(sides, probe, sample, values, differing, ctx):
    b = sides.b
    if not isinstance(b, sp.Piecewise):
        return None
    for expr, cond in b.args:
        holds = [i for i, p in enumerate(probe.points) if cond.xreplace(p) is sp.true]
        if len(holds) < 2:
            continue
        got = probe.values(expr)
        if all(not differs(probe.answer[i], got[i], probe.allowed[i]) for i in holds):
            return Finding("case", f"Your answer is the reference where {show(cond)}, but the "
                            "reference covers the other cases as well: say which case your "
                            "answer is for (case=...), or restrict the domain.")
    return None


def _named(sides, ctx, name):
    """The textbook quantity ``name`` (omega_n, omega_d, zeta) in the symbols of the sides."""
    names = {s.name: s for s in (sides.a.free_symbols | sides.b.free_symbols)
             if isinstance(s, sp.Symbol)}
    model = {s.name: v for s, v in ctx.job.definitions}
    if name in names:
        return names[name]
    if name in model:
        return model[name]
    table = textbook(names)
    if name == "omega_d":
        wn, z = _named(sides, ctx, "omega_n"), _named(sides, ctx, "zeta")
        return None if wn is None or z is None else wn * sp.sqrt(1 - z**2)
    value, needs = table.get(name, (None, set()))
    return value if value is not None and needs <= set(names) else None


def _oscillations(expr) -> list:
    found = []
    for f in expr.atoms(sp.sin, sp.cos):
        arg = f.args[0]
        if arg.has(time_symbol):
            w = sp.diff(arg, time_symbol)
            if not w.has(time_symbol):
                found.append(sp.Abs(w) if w.could_extract_minus_sign() else w)
    return found


def _rates(expr) -> list:
    found = []
    if expr.has(sp.sinh, sp.cosh, sp.tanh):
        expr = sp.powsimp(sp.expand(expr.rewrite(sp.exp)))
    for f in expr.atoms(sp.exp):
        arg = f.args[0]
        if arg.has(time_symbol):
            rate = sp.diff(arg, time_symbol)
            if not rate.has(time_symbol):
                found.append(rate)
    return found


def _distinct_values(exprs, point):
    out = []
    for e in exprs:
        v = evaluate(e, point)
        if v is None:
            continue
        if all(abs(v - w) > mpmath.mpf(10) ** -15 * max(1, abs(v)) for w in out):
            out.append(v)
    return out


def _frequency(sides, probe, sample, values, differing, ctx):
    fa, fb = _oscillations(sides.a), _oscillations(sides.b)
    if not fa or not fb:
        return None
    point = probe.points[0]
    with mpmath.workdps(DIGITS + 10):
        va = _distinct_values([ctx.freeze(e) for e in fa], point)
        vb = _distinct_values([ctx.freeze(e) for e in fb], point)
        if not va or not vb:
            return None
        same = len(va) == len(vb) and all(
            any(abs(x - y) <= mpmath.mpf(10) ** -12 * max(1, abs(y)) * (1 + 1e6 * probe.tolerant)
                for y in vb) for x in va)
        if same:
            return None
        wn, wd = _named(sides, ctx, "omega_n"), _named(sides, ctx, "omega_d")
        vn = evaluate(ctx.freeze(wn), point) if wn is not None else None
        vd = evaluate(ctx.freeze(wd), point) if wd is not None else None

        def near(x, y):
            return y is not None and abs(x - y) <= mpmath.mpf(10) ** -12 * max(1, abs(y)) * (
                1 + 1e6 * probe.tolerant)
        if vn is not None and vd is not None and all(near(x, vn) for x in va) and \
                all(near(y, vd) for y in vb):
            shown = show(wd)
            return Finding("omega_n for omega_d", "You used ωn where the damped frequency "
                            "belongs: a damped system oscillates at ωd = ωn √(1 - ζ²)"
                            + (f" = {shown}" if not isinstance(wd, sp.Symbol)
                               and shown.replace("^2", "²") != "ωn √(1 - ζ²)" else "")
                            + ", not at ωn.")
        if vn is not None and vd is not None and all(near(x, vd) for x in va) and \
                all(near(y, vn) for y in vb):
            return Finding("omega_d for omega_n", "You used the damped frequency ωd where ωn "
                            "belongs.")
    shown_a = ", ".join(sorted({show(e) for e in fa}))
    shown_b = ", ".join(sorted({show(e) for e in fb}))
    return Finding("frequency", f"The oscillation frequency is wrong: your sin/cos run at "
                    f"{shown_a}, the reference's at {shown_b}.")


def _decay(sides, probe, *_):
    ra, rb = _rates(sides.a), _rates(sides.b)
    if not ra or not rb:
        return None
    point = probe.points[0]
    with mpmath.workdps(DIGITS + 10):
        va = _distinct_values([probe.ctx.freeze(e) for e in ra], point)
        vb = _distinct_values([probe.ctx.freeze(e) for e in rb], point)
        if not va or not vb:
            return None
        close = mpmath.mpf(10) ** -12 * (1 + 1e6 * probe.tolerant)
        if len(va) == len(vb) and all(any(abs(x - y) <= close * max(1, abs(y)) for y in vb)
                                      for x in va):
            return None
        if all(any(abs(x + y) <= close * max(1, abs(y)) for y in vb) for x in va):
            return Finding("sign", "The exponential has the wrong sign: yours grows with t, "
                            "but a damped response decays, like e^(-ζ ωn t) = e^(-c t/(2m)).")
    return Finding("decay rate", "The exponential decay rate is wrong: you have "
                    + ", ".join(sorted({show(sp.exp(r * time_symbol)) for r in ra}))
                    + "; the reference has "
                    + ", ".join(sorted({show(sp.exp(r * time_symbol)) for r in rb})) + ".")


def _term_coefficients(sides, probe, *_):
    terms = _terms(sides.b)
    if len(terms) < 2 or len(terms) > 24:
        return None
    with mpmath.workdps(DIGITS + 10):
        difference = [None if va is None or vb is None else va - vb
                      for va, vb in zip(probe.answer, probe.reference)]
        if any(d is None for d in difference):
            return None
        for term in terms:
            got = probe.values(term)
            ratio = probe.constant_ratio(difference, got)
            if ratio is None:
                continue
            factor = _nice(ratio + 1)
            if factor is None or factor == 1:
                continue
            shown = show(term)
            if factor == 0:
                return Finding("missing term", f"You are missing the term {shown}.")
            if factor == -1:
                return Finding("term sign", f"The term {shown} has the wrong sign.")
            return Finding("term factor", f"The term {shown} has the wrong coefficient: yours "
                            f"is {show(factor)} times it.")
    return None


def _extra_term(sides, probe, *_):
    terms = _terms(sides.a)
    if len(terms) < 2 or len(terms) > 24:
        return None
    for term in terms:
        if probe.matches(sides.b + term):
            return Finding("extra term", f"Your answer has an extra term, {show(term)}: "
                            "without it, it is the reference.")
    return None


def _factor(sides, probe, *_):
    ratio = probe.constant_ratio(probe.answer, probe.reference)
    if ratio is not None:
        factor = _nice(ratio)
        if factor is not None and factor != 1 and factor != -1:
            return Finding("constant factor", f"Your answer is {show(factor)} times the "
                            "reference: a constant factor is wrong (a 2, 1/2 or 2π?).")
        if factor is None:
            return Finding("constant factor", "Your answer is a constant multiple "
                            f"({number_text(ratio)}) of the reference: a constant factor is wrong.")
    try:
        quotient = sp.factor(sp.cancel(sp.together(sides.a / sides.b)))
    except Exception:
        return None
    if quotient.free_symbols and is_monomial(quotient) and probe.matches(sides.b * quotient):
        misread = _precedence(quotient, sides.b)
        if misread is not None:
            return Finding("precedence", f"Your answer is {show(quotient)} times the reference: "
                            "check the order of operations -- a/b*d means (a/b)·d; to divide "
                            f"by b·d, write a/(b*d) (here d = {show(misread)}).")
        numer, denom = sp.fraction(quotient)
        if numer.is_number:
            return Finding("factor", f"Your answer is the reference divided by {show(denom)}: "
                            f"a factor {show(denom)} is missing in the numerator or extra in "
                            "the denominator.")
        return Finding("factor", f"Your answer is {show(quotient)} times the reference: a "
                        "factor is wrong (check the units of each side).")
    return None


def _named_factor(sides, probe, *_):
    """The answer is a named factor times the reference: 2π, g, 180/π, π² (precedence), ..."""
    zeta = next((v for s, v in probe.ctx.job.definitions
                 if s.name == "zeta" and getattr(v, "is_number", False)), None)
    number = not probe.ctx.freeze(sides.a).free_symbols
    found = named_factor(probe.answer, probe.reference, probe.allowed, sides.b,
                         None if zeta is None else sp.nsimplify(zeta), probe.digits,
                         _WHOLE_NUMBER if number else 0.0)
    return None if found is None else Finding(*found)


#: Relative slack of a named factor for a number typed without decimals (440 for 2π · 70.04).
_WHOLE_NUMBER = 5e-3


def _precedence(quotient, reference) -> sp.Expr | None:
    """The factor d of the reference's denominator with quotient = d²: a/b*d for a/(b d)."""
    _, denominator = sp.fraction(sp.together(reference))
    root = sp.sqrt(quotient)
    factors = sp.Mul.make_args(denominator)
    symbolic = sp.Mul(*[f for f in factors if not f.is_number])
    for factor in (*factors, symbolic):
        # √quotient = d needs quotient = d² everywhere: a point where they differ rules d
        # out without simplify (most factors of a denominator are not d)
        if factor.is_number or _clearly_nonzero(quotient - factor**2):
            continue
        if sp.simplify(root - factor) == 0:
            return factor
    return None


def _missing_factor(sides, probe, *_):
    """One factor of the reference missing from the answer, or one too many in it."""
    for factor in sp.Mul.make_args(sides.b):
        if not factor.is_number and factor.free_symbols and probe.matches(sides.b / factor):
            return Finding("factor", f"Your answer is missing the factor {show(factor)}: "
                            "with it, it is the reference.")
    for factor in sp.Mul.make_args(sides.a):
        if not factor.is_number and factor.free_symbols and \
                probe.matches(sides.b * factor):
            return Finding("factor", f"Your answer has a factor {show(factor)} too many: "
                            "without it, it is the reference.")
    return None


def _atan2_arguments(sides, probe, *_):
    """atan2(x, y) for atan2(y, x): the arguments in the wrong order."""
    for call in sides.b.atoms(sp.atan2):
        swapped = sides.b.xreplace({call: sp.atan2(call.args[1], call.args[0])})
        if probe.matches(swapped):
            return Finding("atan2 arguments", f"The arguments of atan2 are swapped: it takes "
                            f"the sine-like part first, {show(call)}.")
    return None


def _power(sides, probe, *_):
    b = sides.b
    if probe.matches(b**2):
        return Finding("power", "Your answer is the square of the reference: is a square root "
                        "missing?")
    if probe.matches(sp.sqrt(b)):
        return Finding("power", "Your answer is the square root of the reference: should it "
                        "be squared?")
    return None


def _differing_part(a, b, same, depth=0):
    """The smallest pair of subexpressions where ``a`` and ``b`` differ, if only one does.

    Arguments are paired when ``same`` finds them equal (numerically), so that
    ``(1 - r**2)**2`` and ``(1 - r)**2*(1 + r)**2`` count as one part.
    """
    if a == b or depth > 12:
        return None
    if a.func != b.func or len(a.args) != len(b.args) or not a.args:
        return (a, b)
    if isinstance(a, (sp.Add, sp.Mul)):
        rest_b = list(b.args)
        rest_a = []
        for x in a.args:
            match = next((y for y in rest_b if y == x), None) or next(
                (y for y in rest_b if same(x, y)), None)
            if match is None:
                rest_a.append(x)
            else:
                rest_b.remove(match)
    else:
        pairs = [(x, y) for x, y in zip(a.args, b.args) if x != y and not same(x, y)]
        rest_a, rest_b = [x for x, _ in pairs], [y for _, y in pairs]
    if len(rest_a) == 1 and len(rest_b) == 1:
        return _differing_part(rest_a[0], rest_b[0], same, depth + 1) or (rest_a[0], rest_b[0])
    return (a, b)


def _structural(sides, probe, *_):
    a, b = sides.a, sides.b
    part = _differing_part(a, b, probe.equal)
    if part is None or part == (a, b):
        return None
    mine, theirs = part
    if mine.is_number and theirs.is_number:
        return Finding("number", f"The number {show(mine)} should be {show(theirs)} (in "
                        f"{brief(b)}).")
    return Finding("part", f"The part {show(mine)} should be {show(theirs)}: everything "
                    "else agrees with the reference.")


def _offset(sides, probe, *_):
    with mpmath.workdps(DIGITS + 10):
        difference = [None if va is None or vb is None else va - vb
                      for va, vb in zip(probe.answer, probe.reference)]
        if any(d is None for d in difference) or len(difference) < 2:
            return None
        spread = max(abs(d - difference[0]) for d in difference)
        if spread <= max(probe.allowed) * 10 and abs(difference[0]) > max(probe.allowed):
            shown = _nice(difference[0])
            shown = None if shown == 0 else shown           # 10^-40 is no zero
            return Finding("offset", "Your answer differs from the reference by the constant "
                            f"{show(shown) if shown is not None else number_text(difference[0])}.")
    return None


def _region(sides, probe, sample, values, differing, ctx):
    if len(differing) == len(sample.points):
        return None
    by_name = {s.name: s for p in sample.points[:1] for s in p}
    tests = []
    if "r" in by_name:
        r = by_name["r"]
        tests.append((lambda p, r=r: p[r] < 1, "below resonance (r < 1)", "above it (r > 1)"))
    if "zeta" in by_name:
        z = by_name["zeta"]
        tests.append((lambda p, z=z: p[z] < 1, "for ζ < 1", "for ζ > 1"))
    mass = by_name.get("M", by_name.get("m"))
    if mass is not None and "k" in by_name and "omega" in by_name:
        k, w = by_name["k"], by_name["omega"]
        tests.append((lambda p, k=k, w=w, m=mass: p[k] - p[m] * p[w] ** 2 > 0,
                      "below resonance (k > m ω²)", "above it (k < m ω²)"))
    for name, sym in sorted(by_name.items()):
        if sym.is_real and not (sym.is_nonnegative or sym.is_nonpositive) and name != "t":
            tests.append((lambda p, sym=sym: p[sym] > 0, f"for {show(sym)} > 0",
                          f"for {show(sym)} < 0"))
    bad = set(differing)
    for test, below, above in tests:
        sides_of = [bool(test(p)) for p in sample.points]
        if all(sides_of[i] is False for i in bad) and all(
                sides_of[i] for i in range(len(sample.points)) if i not in bad):
            return Finding("region", f"Your answer agrees with the reference {below} but not "
                            f"{above}.")
        if all(sides_of[i] for i in bad) and all(
                not sides_of[i] for i in range(len(sample.points)) if i not in bad):
            return Finding("region", f"Your answer agrees with the reference "
                            f"{above.replace('above it', 'above resonance')} but not "
                            f"{below}.")
    return None


def _solution_checks(sides, probe, ctx):
    """For a response x(t): the equation of motion and the initial conditions."""
    a, b = sides.a, sides.b
    if not (a.has(time_symbol) or b.has(time_symbol)):
        return None
    job = ctx.job
    if job.ode is None and job.initial is None and not isinstance(
            sides.label, sp.core.function.AppliedUndef):
        return None
    x_name = sides.label.func.__name__ if isinstance(
        sides.label, sp.core.function.AppliedUndef) else "x"
    satisfies = None
    if job.ode is not None:
        coordinate = next(iter(f for f in job.ode.atoms(sp.core.function.AppliedUndef)
                               if f.args == (time_symbol,)), None)
        if coordinate is not None:
            x_name = coordinate.func.__name__
            residual = (job.ode.lhs - job.ode.rhs).subs(coordinate, a).doit()
            satisfies = _numerically_zero(residual, probe)
            if not satisfies:
                shown = _short(residual)
                return Finding("equation of motion", "Your answer does not satisfy the "
                                f"equation of motion {show(job.ode)}"
                                + (f": substituting it leaves {shown}" if shown else "")
                                + ".")
    if job.initial is not None:
        targets = job.initial
    else:
        targets = (b.subs(time_symbol, 0), sp.diff(b, time_symbol).subs(time_symbol, 0))
    got = (a.subs(time_symbol, 0), sp.diff(a, time_symbol).subs(time_symbol, 0))
    for order, (have, want) in enumerate(zip(got, targets)):
        name = f"{x_name}{chr(39) * order}(0)"
        if not _numerically_zero(have - want, probe, constant=True):
            shown = _short(have)
            prefix = "Your answer satisfies the equation of motion but not" if satisfies \
                else "Your answer does not meet"
            return Finding("initial conditions", f"{prefix} the initial condition {name} = "
                            f"{show(want)}" + (f": it gives {name} = {shown}" if shown else "")
                            + ".")
    return None


def _numerically_zero(expr, probe, constant=False) -> bool:
    frozen = probe.ctx.freeze(expr)
    terms = sp.Add.make_args(frozen)
    for point in probe.points:
        sizes = [evaluate(t, point, probe.digits) for t in terms]
        value = _sum(sizes, probe.digits) if len(terms) > 1 else sizes[0]
        if value is None:       # a term undefined where the sum may not be: the sum itself
            value = evaluate(frozen, point, probe.digits)
        if value is None:
            return False
        size = max([abs(s) for s in sizes if s is not None] + [probe.scale])
        with mpmath.workdps(probe.digits + 10):
            slack = exact_bound(probe.digits) if not probe.tolerant else mpmath.mpf(10) ** -4
            if abs(value) > slack * size:
                return False
    return True


def _sum(values, digits: int):
    """The sum of the terms' values, or None if one is undefined.

    Each value is good to ``digits`` digits of its own size, so the sum is good to
    about 10^-digits of the largest term: far below the 10^-(digits - 12) of it
    by which :func:`_numerically_zero` tells zero. Evaluating the whole sum
    instead makes SymPy raise its precision again and again to resolve a zero.
    """
    if any(v is None for v in values):
        return None
    with mpmath.workdps(digits + 10):
        return mpmath.fsum(values)


#: Operations above which a residual is not simplified for display: SymPy does not finish
#: within the half second (and the result would not be short anyway).
_SHORT_OPS = 150


def _short(expr, limit=80) -> str | None:
    """``expr`` simplified for display, if it is short; None otherwise.

    SymPy's simplify has half a second of CPU; when it does not finish (a slower
    or busier machine), :func:`_tidied` has a fifth of one, so that the text a
    student reads does not depend on the machine's speed.
    """
    if sp.count_ops(expr) > _SHORT_OPS:
        return None
    simple = expr
    for tidy, seconds in ((sp.simplify, 0.5), (_tidied, 0.2)):
        try:
            with budget(seconds):
                simple = tidy(expr)
            break
        except (OutOfTime, Exception):
            continue
    text = show(simple, limit=1000)
    return text if len(text) <= limit else None


def _tidied(expr):
    """The terms over one denominator, common factors taken out: simplify's own result for
    most residuals (Eq. 26 with ωn for ωd: the same text, in 30 ms rather than 0.3 s)."""
    return sp.factor_terms(sp.cancel(sp.expand(expr)))


def _extra_symbols(sides, ctx):
    own = {s.name for s in sides.a.free_symbols if isinstance(s, sp.Symbol)}
    other = {s.name for s in sides.b.free_symbols if isinstance(s, sp.Symbol)}
    extra = sorted(own - other - {p.name for p in ctx.decimal_values})
    if not extra:
        return None
    listed = ", ".join(show(sp.Symbol(n)) for n in extra)
    return Finding("extra symbols", f"Your answer contains {listed}, which the reference "
                    "does not" + ("; are they constants that the initial conditions should fix?"
                                  if sides.b.has(time_symbol) else "."))


def explain(findings, point, va, vb, context, label) -> str:
    shown_a, shown_b = numbers_text(va, vb)
    where = (f"at {point_text(point)}: " if point else "") + \
        f"your answer is {shown_a}, the reference {shown_b}"
    if not findings:
        return join(context, f"Your answer differs from the reference{defined_label(label)}: "
                     f"{where}.")
    first = findings[0].message
    if len(findings) > 1:
        return join(context, f"{first} {findings[1].message}")
    if findings[0].pointed:
        return join(context, first)
    return join(context, f"{first} (For example, {where}.)")


_FINDERS = (_undefined, _negated, _quadrant, _sin_cos, _branch, _frequency, _term_coefficients,
            _extra_term, _power, _named_factor, _factor, _missing_factor, _atan2_arguments,
            _offset, _decay, _structural)
