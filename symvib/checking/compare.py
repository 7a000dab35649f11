"""Decide whether a candidate equals a reference, and say how it differs.

This is the part of :func:`symvib.check` that runs in the worker process of
:mod:`symvib.checking.sandbox`. It receives a :class:`Job` -- candidate and reference
already parsed, their names matched -- and returns an :class:`Outcome`:

1. *shapes*: a value against a value; ``x(t) = ...`` or ``X k/F0 = ...`` against
   a value compares the right side; relations against relations; tuples
   element by element, in any order;
2. *domain*: a symbol without assumptions is a positive physical parameter
   (``x_0``, ``v_0``, phases and constants ``A``, ``B`` are real); textbook
   symbols (ζ, ωn, ωd, r, c_c) are written in m, c, k when the other side uses
   those;
3. *numeric*: values at random points of the physical domain: compared
   exactly where both sides are rational numbers there (polynomials, rational
   functions), else evaluated to 40 digits plus the digits of the largest
   numbers written (:func:`symvib.checking.domain.working_digits`);
4. *exact*: simplification of the difference under those assumptions, within a
   share of the time limit (:func:`symvib.checking.budget.budget`), when the
   points agree or the difference may be the same nonzero number at all of
   them (a difference nonzero at a point of the domain cannot simplify to 0,
   nor one that varies to a number, so a wrong answer does not wait for
   it). A difference that simplifies to 0 is "exact"; to a nonzero number, it
   is final -- never rounded away -- unless the student typed decimals or a
   tolerance is given;
5. *diagnosis*: when they differ, the mistake a student most likely made
   (:mod:`symvib.checking.diagnose`).
"""

from __future__ import annotations

import itertools
from dataclasses import replace

import mpmath
import sympy as sp

from .diagnose import diagnose, explain
from .domain import (
    DIGITS, DISPLAY, UNDEFINED, Context, Evaluator, Job, Outcome, Sides, Tolerance,
    align_definitions, as_sympy, definitions_text, differs, domain_text,
    draw_sample, evaluate, exact_at, exact_bound, is_monomial, is_real, join, nested_context,
    numbers_text, physical, point_pairs, point_text, show, to_mpf, working_digits,
)
from .budget import OutOfTime, budget
from .._verify import _vanishes_termwise, is_identically_zero
from ..symbols import t as time_symbol

__all__ = ["compare"]


# --------------------------------------------------------------------------- exact stage

def _rewrites(d: sp.Expr):
    yield sp.expand(d)
    if d.has(sp.sinh, sp.cosh, sp.tanh, sp.exp):
        yield sp.expand(d.rewrite(sp.exp))
    if d.has(sp.sin, sp.cos, sp.tan):
        yield sp.expand_trig(d)
    if d.has(sp.atan, sp.atan2):
        yield d.rewrite(sp.atan)


def _cancels_when_rewritten(d: sp.Expr) -> bool:
    """Whether ``d`` is 0 by expansion and term-by-term cancellation after a rewrite, no simplify.

    Hyperbolic functions written as exponentials (Eq. 27's cosh and sinh against the
    exponentials of the roots), sines and cosines of sums expanded, the arguments of
    atan2 freed of common positive factors (:func:`_scaled_atan2`): each is an identity,
    and the grouping by transcendental factors with each coefficient over one denominator
    (:func:`symvib._verify.is_identically_zero`'s cheap stage) proves in a tenth of a second
    what ``simplify`` may not within its whole share of the time limit.
    """
    try:
        forms = []
        if d.has(sp.sinh, sp.cosh, sp.tanh):
            forms.append(d.rewrite(sp.exp))
        if d.has(sp.sin, sp.cos, sp.tan):
            forms.append(sp.expand_trig(d))
        if d.has(sp.atan2):
            forms.append(d.replace(lambda e: isinstance(e, sp.atan2), _scaled_atan2))
        return any(_vanishes_termwise(sp.expand(form)) for form in forms)
    except OutOfTime:
        raise
    except Exception:           # SymPy failing on an odd input: simplify may still decide
        return False


def _scaled_atan2(e: sp.Expr) -> sp.Expr:
    """atan2(y, x) with the positive factors common to y and x divided out.

    atan2(a y, a x) = atan2(y, x) for a > 0 (the angle of a point does not change
    when it is scaled): ``atan2(2ζr/(1 + r²), (1 - r²)/(1 + r²))`` and
    ``atan2(4ζr, 2 - 2r²)`` are Eq. 36's ``atan2(2ζr, 1 - r²)``.
    """
    (ny, dy), (nx, dx) = (sp.together(a).as_numer_denom() for a in e.args)
    if not (dy.is_positive and dx.is_positive):
        return e
    ny, nx = sp.expand(ny * dx), sp.expand(nx * dy)
    common = sp.gcd(ny, nx)
    if common.is_positive:
        ny, nx = sp.cancel(ny / common), sp.cancel(nx / common)
    return sp.atan2(ny, nx)


def _nonzero_number(d: sp.Expr) -> bool:
    return d.is_number and d.is_zero is False and d.is_finite and not d.has(*UNDEFINED)


def _exact(a: sp.Expr, b: sp.Expr, seconds: float) -> tuple[bool | None, sp.Expr | None]:
    """``(True, 0)`` if the difference simplifies to 0, ``(False, d)`` if to a nonzero number d.

    ``(None, None)`` when simplification does not decide within ``seconds``.
    """
    d = a - b
    if d == 0:
        return True, sp.Integer(0)
    if _nonzero_number(d):               # 10^40 + 1 - 10^40: SymPy's arithmetic is exact
        return False, d
    try:
        with budget(seconds):
            if _cancels_when_rewritten(d) or is_identically_zero(d, numeric=False):
                return True, sp.Integer(0)
            for form in _rewrites(d):
                if form == 0 or sp.simplify(form) == 0:
                    return True, sp.Integer(0)
            simplified = sp.simplify(d)
            if _nonzero_number(simplified):
                return False, simplified
    except OutOfTime:
        return None, None
    except Exception:           # SymPy failing on an odd input: not a decision
        return None, None
    return None, None


# --------------------------------------------------------------------------- expressions

def _compare_values(a: sp.Expr, b: sp.Expr, ctx: Context, *, label=None,
                    context: str = "", time_response: bool = True) -> Outcome:
    """Compare two expressions: exact, then numeric, then diagnose."""
    a, b, used = align_definitions(a, b, ctx.job)
    with_defs = definitions_text(used)
    token = DISPLAY.set(tuple((sym, value) for sym, value, side in used if side == "a"))
    try:
        return _decide_values(a, b, ctx, used, with_defs, label, context, time_response)
    finally:
        DISPLAY.reset(token)


def _decide_values(a, b, ctx, used, with_defs, label, context, time_response) -> Outcome:
    exact_a = a.xreplace(ctx.decimal_values)
    sides = Sides(exact_a, b, ctx.freeze(a), ctx.freeze(b), used, label)
    accepted = Outcome(True, "exact", join(context, "Your answer simplifies to the "
                                                   f"reference{with_defs}."))
    decided, offset = _exact_at_once(exact_a, b)
    if decided is False and _discounted(a, ctx):
        decided = None
    if decided is True:
        return accepted
    digits = working_digits(sides.a_frozen, sides.b_frozen, ctx=ctx)
    sample = draw_sample(sides.b_frozen, ctx, sides.a_frozen.free_symbols, digits=digits)
    if decided is None and not sample.points:
        decided, offset = _simplified(exact_a, b, a, ctx)
        if decided is True:
            return accepted
    if not sample.points:
        return Outcome(False, "exact" if decided is False else "undecided",
                       "The reference is undefined at every point tried, so the answer could "
                       "not be compared numerically." if decided is None else
                       join(context, _offset_text(offset)), "undefined" if decided is None
                       else "offset")
    tolerance = Tolerance(sides.a_frozen, ctx, digits)
    values, differing = [], []
    reserve = 0.2 if decided is None else 0.0     # the exact stage's share, should it run
    answer = Evaluator(sides.a_frozen, digits)    # not tried further once it is too slow
    with mpmath.workdps(digits + 10):
        for index, (point, vb) in enumerate(zip(sample.points, sample.reference)):
            if differing and ctx.remaining() < (0.3 + reserve) * ctx.job.timeout:
                del sample.points[index:], sample.reference[index:]     # enough to answer
                break
            full = {**point, **ctx.decimal_values}
            va = answer(full)
            allowed = tolerance.allowed(point, va if va is not None else vb, vb, sample.scale)
            if _differ_at(sides, point, full, tolerance, va, vb, allowed, sample.scale, digits) \
                    and not (_conjugate_allowed(sample, index) and va is not None
                             and not differs(va, mpmath.conj(vb), allowed)):
                differing.append(index)
            values.append((va, allowed))
        if not differing and tolerance.approximate:
            targets = [mpmath.conj(vb) if _conjugate_allowed(sample, i) and va is not None
                       and abs(va - mpmath.conj(vb)) < abs(va - vb) else vb
                       for i, ((va, _), vb) in enumerate(zip(values, sample.reference))]
            worst = tolerance.fits(sample.points, targets, sample.scale)
            differing = [] if worst is None else [worst]
    if decided is None and (not differing or _constant_difference(values, sample, digits)) \
            and not (_discounted(a, ctx) and _typed_values_differ(values, sample, digits)):
        decided, offset = _simplified(exact_a, b, a, ctx)
        if decided is True:
            return accepted
    if decided is False:
        outcome = _offset_outcome(offset, sample, values, differing, context, digits)
        if not sides.b_frozen.free_symbols and differing and ctx.remaining() > 0.1:
            with mpmath.workdps(digits + 10):        # a number: its factor says more
                findings = diagnose(sides, sample, values, differing, ctx, time_response)
            if findings and findings[0].tag != "offset":
                return replace(outcome, explanation=join(context, findings[0].message),
                               diagnosis=findings[0].tag)
        return outcome
    if not differing:
        how = "numeric sampling"
        if tolerance.approximate:
            how += " (within rounding)" if not tolerance.user else \
                f" (within a relative tolerance of {tolerance.user:g})"
        where = domain_text(sample, ctx)
        at = f" at {len(sample.points)} random points{where}" if sample.points[0] else ""
        return Outcome(True, how, join(context, "Your answer agrees with the reference"
                       f"{at}"
                       + (", within the rounding of the decimals you typed"
                          if tolerance.approximate and not tolerance.user else "")
                       + f"{with_defs}."))
    first = differing[0]
    point = sample.points[first]
    va = values[first][0]
    with mpmath.workdps(digits + 10):
        findings = diagnose(sides, sample, values, differing, ctx, time_response) \
            if ctx.remaining() > 0.1 else []
        explanation = explain(findings, point, va, sample.reference[first], context, label)
    if tolerance.approximate and not tolerance.user and not findings:
        explanation = explanation[:-1] + ": more than the rounding of the decimals you typed " \
            "allows."
    return Outcome(False, "exact" if decided is False else "numeric sampling", explanation,
                   findings[0].tag if findings else None, point_pairs(point),
                   as_sympy(va, digits), as_sympy(sample.reference[first], digits))


def _exact_at_once(a: sp.Expr, b: sp.Expr) -> tuple[bool | None, sp.Expr | None]:
    """What :func:`_exact` decides before simplifying: ``a - b`` is 0, or a nonzero number."""
    d = a - b
    if d == 0:
        return True, sp.Integer(0)
    if _nonzero_number(d):               # 10^40 + 1 - 10^40: SymPy's arithmetic is exact
        return False, d
    return None, None


def _simplified(exact_a, b, a, ctx) -> tuple[bool | None, sp.Expr | None]:
    """The exact stage (:func:`_exact`), a nonzero number discounted for typed decimals."""
    decided, offset = _exact(exact_a, b, ctx.share(0.2))
    return (None, None) if decided is False and _discounted(a, ctx) else (decided, offset)


def _discounted(a, ctx) -> bool:
    """Whether a nonzero exact difference is no verdict: it may be the typed rounding."""
    return _has_decimals(a, ctx) or bool(ctx.job.tolerance)


def _constant_difference(values, sample, digits) -> bool:
    """Whether the answer may differ from the reference by a constant at every point.

    Only then can simplification still decide something once the points differ
    (a difference that is a nonzero number: "offset"); a difference that
    varies, or vanishes at some point, is not a number, and an expression that
    is nonzero at a point of the domain does not simplify to 0. So a wrong
    answer skips the simplification (a fifth of the time limit) it cannot pass.
    Where the conjugate of a complex reference counts (either square root),
    the difference is still taken from the reference's own value: a difference
    that is a number is that number there too.
    """
    if any(va is None for va, _ in values):
        return True                     # undefined somewhere: let simplification say
    with mpmath.workdps(digits + 10):
        gaps = [va - vb for (va, _), vb in zip(values, sample.reference)]
        loose = mpmath.mpf(10) ** -6
        return all(abs(g - gaps[0]) <= loose * max(abs(gaps[0]), abs(vb), sample.scale)
                   for g, vb in zip(gaps, sample.reference))


def _typed_values_differ(values, sample, digits) -> bool:
    """Whether the answer, with its decimals as typed, is not the reference at some point.

    Then the exact stage cannot decide an answer with typed decimals (or a
    tolerance): the difference is not 0 there, so it does not simplify to 0, and
    a nonzero number would be discounted (:func:`_discounted`) -- ``9.165`` for
    ``2 sqrt(21)`` is judged by its rounding alone, without a futile simplify.
    The margin, 10^-(d-20) relative, is far beyond the round-off of d digits.
    """
    with mpmath.workdps(digits + 10):
        margin = mpmath.mpf(10) ** -(digits - 20)
        return any(va is not None and abs(va - vb) > margin * max(abs(va), abs(vb),
                                                                  sample.scale)
                   for (va, _), vb in zip(values, sample.reference))


def _conjugate_allowed(sample, index: int) -> bool:
    """Whether the conjugate of the reference's value at point ``index`` counts as equal.

    Where a reference that is real elsewhere turns complex (ωd = ωn sqrt(1 - ζ²)
    for ζ > 1), which square root of a negative number is meant is a convention:
    ``1/sqrt(1 - ζ²)`` and ``sqrt(1/(1 - ζ²))`` are both right. A reference that
    is complex everywhere (a phasor) keeps its sign of i.
    """
    return not is_real(sample.reference[index]) and any(is_real(v) for v in sample.reference)


def _differ_at(sides, point, full, tolerance, va, vb, allowed, scale, digits) -> bool:
    """Whether the two sides differ at the point: exactly where both are rational there."""
    exact_a, exact_b = exact_at(sides.a_frozen, full), exact_at(sides.b_frozen, point)
    if exact_a is not None and exact_b is not None:
        if not tolerance.approximate:
            return exact_a != exact_b
        return abs(to_mpf(exact_a - exact_b)) > allowed
    return differs(va, vb, allowed) and not _confirmed_equal(sides, full, tolerance, va, vb,
                                                             scale, digits)


def _offset_text(offset) -> str:
    return f"Your answer differs from the reference by the constant {show(offset)}."


def _offset_outcome(offset, sample, values, differing, context, digits) -> Outcome:
    """Not equivalent: the difference is the exact nonzero number ``offset``."""
    first = differing[0] if differing else 0
    point, va, vb = sample.points[first], values[first][0], sample.reference[first]
    with mpmath.workdps(digits + 10):
        explanation = explain([], point, va, vb, "", None)
    example = explanation[explanation.index(":") + 2:-1] if ":" in explanation else ""
    return Outcome(False, "exact", join(context, _offset_text(offset)[:-1]
                                        + (f" (for example, {example})." if example else ".")),
                   "offset", point_pairs(point), as_sympy(va, digits), as_sympy(vb, digits))


def _has_decimals(a, ctx) -> bool:
    return any(a.has(p) for p in ctx.decimal_values) or bool(ctx.job.unplaced)


def _confirmed_equal(sides, full, tolerance, va, vb, scale, digits=DIGITS) -> bool:
    """Whether a small difference vanishes at twice the precision (round-off, not a mistake)."""
    if va is None or vb is None or tolerance.approximate:
        return False
    with mpmath.workdps(digits + 10):
        if abs(va - vb) > mpmath.mpf(10) ** -8 * max(abs(va), abs(vb), scale):
            return False
    high_a = evaluate(sides.a_frozen, full, 2 * digits)
    high_b = evaluate(sides.b_frozen, full, 2 * digits)
    if high_a is None or high_b is None:
        return False
    with mpmath.workdps(2 * digits + 10):
        return abs(high_a - high_b) <= exact_bound(2 * digits) * max(
            abs(high_a), abs(high_b), scale)


# --------------------------------------------------------------------------- relations

def _side(relation) -> tuple[sp.Expr, str]:
    """``lhs - rhs`` and the relation's kind: '=', '<' or '<=' (``>`` read as ``<``)."""
    if isinstance(relation, sp.Equality):
        return relation.lhs - relation.rhs, "="
    if isinstance(relation, (sp.StrictLessThan, sp.LessThan)):
        return relation.lhs - relation.rhs, "<" if relation.rel_op == "<" else "<="
    return relation.rhs - relation.lhs, "<" if relation.rel_op == ">" else "<="


def _unknown(f, g, reference):
    """The variable to solve both relations for."""
    coordinates = [d for d in g.atoms(sp.Derivative) if isinstance(d.expr,
                                                                    sp.core.function.AppliedUndef)]
    if coordinates:
        return max(coordinates, key=lambda d: d.derivative_count)
    applied = [x for x in g.atoms(sp.core.function.AppliedUndef)]
    if applied:
        return applied[0]
    common = f.free_symbols & g.free_symbols
    for side in (reference.lhs, reference.rhs):
        inner = side.base if side.is_Pow else side
        if isinstance(inner, sp.Symbol) and inner in common:
            return inner
        if isinstance(side, sp.Function) and len(side.free_symbols) == 1 and \
                side.free_symbols <= common:
            return next(iter(side.free_symbols))
    for name in ("s", "X", "phi"):
        for sym in common:
            if sym.name == name:
                return sym
    return None


def _compare_relations(c, r, ctx) -> Outcome:
    f, kind_f = _side(c)
    g, kind_g = _side(r)
    if kind_f != kind_g:
        return Outcome(False, "relation", f"Your answer is a relation with "
                       f"'{kind_f}', the reference one with '{kind_g}'.", "relation")
    f, g, used = align_definitions(f, g, ctx.job)
    f_exact = f.xreplace(ctx.decimal_values)
    factor = _exact_factor(f_exact, g, kind_f, ctx)
    if factor is not None:
        how = "with the terms moved across" if factor in (1, -1) else \
            f"multiplied by {show(factor)}"
        return Outcome(True, "relation", f"Your equation is the reference's, "
                       f"{how}{definitions_text(used)}.")
    if kind_f == "=":
        u = _unknown(f, g, r)
        if u is not None:
            solved = _solved(f, g, u, ctx)
            if solved is not None and solved.equivalent:
                return solved
            normalized = _normalized(f_exact, g, u)
            if normalized is not None:
                (nf, ng), leading = normalized
                outcome = _compare_values(nf, ng, ctx, time_response=False,
                                          context="with both sides divided by the "
                                          f"coefficient of {show(leading)}")
                if outcome.equivalent:
                    return Outcome(True, "relation", "Your equation is the reference's, "
                                   "multiplied by a factor (the coefficients of "
                                   f"{show(leading)} differ){definitions_text(used)}.")
                if outcome.diagnosis is not None or solved is None:
                    return _with_method(outcome, "relation")
            if solved is not None:
                return solved
    return _proportional(f, g, kind_f, ctx)


def _normalized(f, g, u):
    """``(f/a, g/b)`` with a, b the coefficients of the highest power of ``u``, and that power."""
    try:
        if isinstance(u, sp.Symbol):
            pf, pg = sp.Poly(sp.expand(f), u), sp.Poly(sp.expand(g), u)
            if pf.degree() != pg.degree() or pf.degree() < 1:
                return None
            leading = u ** pg.degree()
            lf, lg = pf.LC(), pg.LC()
        else:
            lf, lg = sp.expand(f).coeff(u), sp.expand(g).coeff(u)
            leading = u
        if lf == 0 or lg == 0 or lf.has(u) or lg.has(u):
            return None
        return (sp.expand(f / lf), sp.expand(g / lg)), leading
    except Exception:
        return None


def _exact_factor(f, g, kind, ctx):
    if g == 0:
        return None
    try:
        with budget(ctx.share(0.2)):
            ratio = sp.cancel(sp.together(f / g))
            if ratio.has(sp.Derivative, sp.core.function.AppliedUndef):
                ratio = sp.simplify(ratio)
            ok = ratio.is_positive if kind != "=" else (ratio.is_zero is False and
                                                        ratio.is_finite)
            if ok and not ratio.has(sp.Derivative, sp.core.function.AppliedUndef):
                return ratio
    except (OutOfTime, Exception):
        return None
    return None


def _solved(f, g, u, ctx) -> Outcome | None:
    """Solve both relations for ``u`` and compare the solutions."""
    try:
        with budget(ctx.share(0.25)):
            target = sp.Dummy("u", **({"positive": True} if getattr(u, "is_positive", False)
                                      else {}))
            sf = sp.solve(f.xreplace(ctx.decimal_values).xreplace({u: target}), target)
            sg = sp.solve(g.xreplace({u: target}), target)
    except (OutOfTime, Exception):
        return None
    if not sg or not sf or len(sf) > 4 or len(sg) > 4:
        return None
    shown = show(u)
    if len(sf) != len(sg):
        return Outcome(False, f"relation (solved for {shown})", f"Solved for {shown}, your "
                       f"equation has {len(sf)} solution(s), the reference {len(sg)}.",
                       "relation")
    return _compare_tuples(tuple(sf), tuple(sg), ctx, context=f"solved for {shown}",
                           method=f"relation (solved for {shown})")


def _proportional(f, g, kind, ctx) -> Outcome:
    ff, gg = ctx.freeze(f), ctx.freeze(g)
    digits = working_digits(ff, gg, ctx=ctx)
    sample = draw_sample(gg, ctx, ff.free_symbols, digits=digits)
    typed = bool(ctx.job.decimals or ctx.job.unplaced)
    ratios, exact, first_bad = [], [], None
    with mpmath.workdps(digits + 10):
        zero, spread = exact_bound(digits), mpmath.mpf(10) ** -(digits - 20)
        for point, vg in zip(sample.points, sample.reference):
            full = {**point, **ctx.decimal_values}
            vf = evaluate(ff, full, digits)
            if vf is None:
                first_bad = first_bad or (point, vf, vg)
                continue
            if abs(vg) <= zero * sample.scale:
                if abs(vf) > zero * max(abs(vf), sample.scale):
                    first_bad = first_bad or (point, vf, vg)
                continue
            ratios.append((point, vf, vg, vf / vg))
            ef, eg = (None, None) if typed else (exact_at(ff, full), exact_at(gg, point))
            exact.append(ef / eg if ef is not None and eg is not None and eg != 0 else None)
        if ratios and first_bad is None:
            base = ratios[0][3]
            if all(q is not None for q in exact):       # rational at every point: exactly
                same = all(q == exact[0] for q in exact)
            else:
                same = all(abs(q - base) <= spread * max(1, abs(base)) for *_, q in ratios)
            if kind != "=":
                same = all(q.real > 0 for *_, q in ratios)
            if same and base != 0:
                return Outcome(True, "relation (numeric sampling)", "At "
                               f"{len(ratios)} random points your relation's two sides differ "
                               "by the reference's times the same nonzero factor.")
            first_bad = next(((p, vf, vg) for (p, vf, vg, q), e in zip(ratios, exact)
                              if (q.real <= 0 if kind != "=" else
                                  (e != exact[0] if e is not None and exact[0] is not None
                                   else abs(q - base) > spread * max(1, abs(base))))), None)
            first_bad = first_bad or ratios[-1][:3]
    point, vf, vg = first_bad or (ratios[0][:3] if ratios else ({}, None, None))
    with mpmath.workdps(digits + 10):
        shown_f, shown_g = numbers_text(vf, vg)
    return Outcome(False, "relation (numeric sampling)", "Your relation is not "
                   "the reference's rearranged or multiplied by a nonzero factor: "
                   + (f"at {point_text(point)} " if point else "")
                   + f"its left minus right side is {shown_f}, the reference's "
                   f"{shown_g}.", "relation", point_pairs(point) if point else None,
                   as_sympy(vf, digits), as_sympy(vg, digits))


# --------------------------------------------------------------------------- shapes

def _is_label(side: sp.Basic) -> bool:
    return isinstance(side, (sp.Symbol, sp.Subs, sp.Derivative)) or (
        isinstance(side, sp.core.function.AppliedUndef))


def _is_monomial_label(side: sp.Basic, others: set) -> bool:
    return (isinstance(side, (sp.Mul, sp.Pow)) and is_monomial(side)
            and bool(side.free_symbols) and not (side.free_symbols & others))


def _compare_any(c: sp.Basic, r: sp.Basic, ctx: Context, context: str = "") -> Outcome:
    if isinstance(c, sp.Tuple) or isinstance(r, sp.Tuple):
        cs = tuple(c) if isinstance(c, sp.Tuple) else (c,)
        rs = tuple(r) if isinstance(r, sp.Tuple) else (r,)
        return _compare_tuples(cs, rs, ctx)
    c_rel, r_rel = isinstance(c, sp.core.relational.Relational), \
        isinstance(r, sp.core.relational.Relational)
    if c_rel and r_rel:
        if isinstance(c, sp.Equality) and isinstance(r, sp.Equality):
            for cl, cr in ((c.lhs, c.rhs), (c.rhs, c.lhs)):
                if cl == r.lhs and cl.free_symbols and (_is_label(cl) or is_monomial(cl)):
                    return _compare_values(cr, r.rhs, ctx, label=cl, context=context)
        return _compare_relations(c, r, ctx)
    if r_rel and isinstance(r, sp.Equality):
        for label, value in ((r.lhs, r.rhs), (r.rhs, r.lhs)):
            if _is_label(label) or _is_monomial_label(label, value.free_symbols):
                return _compare_values(c, value, ctx, label=label, context=context)
        return _compare_relations(sp.Eq(c, 0), r, ctx)
    if c_rel and isinstance(c, sp.Equality):
        others = r.free_symbols
        for label, value in ((c.lhs, c.rhs), (c.rhs, c.lhs)):
            if _is_label(label) and not label.free_symbols <= others - {time_symbol}:
                return _compare_values(value, r, ctx, label=label, context=context)
        if len(_extra(c, r, ctx)) == 1:
            return _satisfied(c, r, ctx, context)
        for label, value in ((c.lhs, c.rhs), (c.rhs, c.lhs)):
            if _is_monomial_label(label, others):
                return _compare_values(value, r, ctx, label=label, context=context)
        return _satisfied(c, r, ctx, context)
    if c_rel or r_rel:
        return Outcome(False, "relation", "One is an inequality, the other a value.",
                       "relation")
    return _compare_values(c, r, ctx, context=context)


def _extra(c, value, ctx) -> list:
    return [s for s in c.free_symbols - value.free_symbols if isinstance(s, sp.Symbol)
            and s not in ctx.decimal_values]


def _satisfied(c, value, ctx, context) -> Outcome:
    """A relation in one symbol the reference lacks (``tan φ = ...``) against a value of it."""
    extra = _extra(c, value, ctx)
    if len(extra) != 1:
        return _compare_relations(c, sp.Eq(value, 0), ctx)
    q = extra[0]
    f = (c.lhs - c.rhs).xreplace({q: value})
    outcome = _compare_values(f, sp.Integer(0), ctx, context=context, time_response=False)
    name = show(q)
    if outcome.equivalent:
        note = ""
        if c.has(sp.tan, sp.cot):
            note = (f" Note that it holds for {name} ± π too: as a formula for {name}, take "
                    f"{name} = {show(value)}.")
        return Outcome(True, f"relation (satisfied by the reference {name})",
                       f"Your relation holds for the reference {name} = "
                       f"{show(value)}.{note}")
    try:
        with budget(ctx.share(0.2)):
            solutions = sp.solve(c.lhs - c.rhs, q)
    except (OutOfTime, Exception):
        solutions = []
    if len(solutions) == 1:
        return _compare_values(solutions[0], value, ctx,
                               context=nested_context(context, f"solved for {name}"),
                               time_response=False)
    return Outcome(False, outcome.method, f"Your relation does not hold for "
                   f"the reference {name} = {show(value)}.", "relation", outcome.point,
                   outcome.candidate_value, outcome.reference_value)


def _compare_tuples(cs, rs, ctx, *, context: str = "", method: str | None = None) -> Outcome:
    if len(cs) != len(rs):
        return Outcome(False, "structure", join(context, f"Your answer has {len(cs)} "
                       f"part(s), the reference {len(rs)}."), "structure")
    if len(cs) == 1:
        outcome = _compare_any(cs[0], rs[0], ctx, context)
        return outcome if method is None else _with_method(outcome, method)
    orders = list(itertools.permutations(range(len(cs)))) if len(cs) <= 4 else \
        [tuple(range(len(cs)))]
    best = None
    for order in orders:
        outcomes = []
        for i, j in enumerate(order):
            outcomes.append(_compare_any(cs[j], rs[i], ctx, context))
            if not outcomes[-1].equivalent:
                break
        good = sum(o.equivalent for o in outcomes)
        if good == len(cs):
            methods = sorted({o.method for o in outcomes})
            shuffled = "" if order == tuple(range(len(cs))) else " (in another order)"
            return Outcome(True, method or ", ".join(methods),
                           join(context, f"Each of the {len(cs)} parts agrees with the "
                                 f"reference's{shuffled}."))
        if best is None or good > best[0]:
            best = (good, outcomes[-1], len(outcomes))
        if ctx.remaining() <= 0:
            break
    _, failed, position = best
    return Outcome(False, method or failed.method,
                   join(f"part {position} of {len(cs)}", failed.explanation), failed.diagnosis,
                   failed.point, failed.candidate_value, failed.reference_value)


def _with_method(outcome: Outcome, method: str) -> Outcome:
    return replace(outcome, method=method)


# --------------------------------------------------------------------------- entry point

def compare(job: Job) -> Outcome:
    """Compare ``job.candidate`` with ``job.reference`` (runs in the worker).

    Examples
    --------
    >>> import sympy as sp
    >>> m = sp.Symbol("m", positive=True)
    >>> compare(Job(sp.sqrt(m**2), m, timeout=5)).method
    'exact'
    """
    ctx = Context(job)
    (candidate, reference), _ = physical(job.candidate, job.reference)
    ode = job.ode
    if ode is not None:
        (ode,), _ = physical(ode)
    job = _replace_job(job, candidate, reference, ode)
    ctx.job = job
    with mpmath.workdps(DIGITS + 10):
        return _compare_any(candidate, reference, ctx)


def _replace_job(job, candidate, reference, ode) -> Job:
    """The job with its definitions and initial conditions in the compared symbols."""
    symbols = {s.name: s for s in (candidate.free_symbols | reference.free_symbols)
               if isinstance(s, sp.Symbol)}

    def same_names(expr):
        expr = sp.sympify(expr)
        return expr.xreplace({s: symbols.get(s.name, s) for s in expr.free_symbols
                              if isinstance(s, sp.Symbol)})

    definitions = tuple((symbols.get(s.name, s), same_names(v)) for s, v in job.definitions)
    initial = None if job.initial is None else tuple(same_names(v) for v in job.initial)
    return replace(job, candidate=candidate, reference=reference, ode=ode,
                   definitions=definitions, initial=initial)
