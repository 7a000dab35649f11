"""Solve a design condition for the physically admissible values of one unknown.

A design problem asks the inverse question: not "what is the transmissibility
of this isolator" but "which stiffness gives a transmissibility of 0.1". The
condition is an equation in one unknown; :func:`solve_design` returns every
solution that is physically admissible, and says why it rejected the others:

1. real (a complex root is no design);
2. of the unknown's declared sign (``positive=True``: > 0,
   ``nonnegative=True``: >= 0, likewise ``negative``, ``nonpositive``,
   ``nonzero``, ``integer``);
3. inside the closed ``interval=(low, high)`` if one is given.

Exact first: the condition is solved over the reals with SymPy's
``solveset`` (a polynomial with rational coefficients by its real roots)
when that finishes within a time limit and the condition is neither larger
than :data:`MAX_EXACT_OPERATIONS` nor a polynomial with symbolic coefficients
of a degree beyond :data:`MAX_EXACT_DEGREE`; each exact solution is verified
by substitution. Otherwise (a transcendental condition such as
``x tan x = β``) the interval is sampled, every sign change bracketed and
refined to :data:`DIGITS` digits with mpmath, and each root verified by a
relative residual below 1e-25. Two admissible solutions are both returned,
in ascending order: never a silently chosen root.
"""

from __future__ import annotations

import functools
import itertools
import math

import mpmath
import sympy as sp

from ._sympify import sympify_strict
from ._verify import require_zero
from .checking.budget import OutOfTime, budget
from .errors import ModelError, SymvibTypeError, VerificationError

__all__ = [
    "NoSolutionError",
    "IndeterminateSolutionError",
    "MAX_EXACT_DEGREE",
    "MAX_EXACT_OPERATIONS",
    "DIGITS",
    "RESIDUAL",
    "SAMPLES",
    "solve_design",
]

#: A polynomial condition with symbolic coefficients of a higher degree is not attempted
#: exactly (nor one with numeric coefficients of a degree above 40).
MAX_EXACT_DEGREE = 8
_MAX_NUMERIC_POLYNOMIAL_DEGREE = 40
#: A condition with more operations than this is not attempted exactly.
MAX_EXACT_OPERATIONS = 600
#: Significant digits of a numeric solution.
DIGITS = 30
#: Points at which the numeric route samples the interval.
SAMPLES = 1000
#: Largest relative residual |f| / Σ|terms of f| a numeric solution may leave (absolute
#: for an f of a single term).
RESIDUAL = mpmath.mpf("1e-25")
_WORKING_DIGITS = 50
#: Around a local minimum of |f| the numeric route samples 64 times more finely, three times.
_SUBDIVISIONS = 64
_REFINEMENTS = 3

#: The sign (and integrality) assumptions a solution must share with the unknown.
_PREDICATES = ("positive", "nonnegative", "negative", "nonpositive", "nonzero", "integer")


class NoSolutionError(ModelError):
    """A design condition without a physically admissible solution.

    ``rejected`` holds ``(value, reason)`` for each root found and refused
    (complex, of the wrong sign, outside the interval, a discontinuity).
    """

    def __init__(self, message: str, rejected: tuple = ()) -> None:
        self.rejected = tuple(rejected)
        super().__init__(message)


class IndeterminateSolutionError(ModelError):
    """A design condition with solutions whose admissibility the assumptions do not decide.

    ``solutions`` holds the ones proven admissible, ``undecided`` holds
    ``(value, question)`` for the others.
    """

    def __init__(self, message: str, solutions: tuple = (), undecided: tuple = ()) -> None:
        self.solutions = tuple(solutions)
        self.undecided = tuple(undecided)
        super().__init__(message)


# --- the inputs ------------------------------------------------------------------


def _unknown(unknown) -> sp.Symbol:
    if not isinstance(unknown, sp.Symbol):
        raise SymvibTypeError(
            f"unknown must be a SymPy Symbol such as sp.Symbol('k', positive=True), "
            f"got {type(unknown).__name__} {unknown!r}"
        )
    return unknown


def _condition(equation, x: sp.Symbol) -> tuple[sp.Expr, str]:
    """The condition as ``f = 0`` and as the user wrote it."""
    if isinstance(equation, sp.Equality):
        lhs = sympify_strict(equation.lhs, what="the left side of the design condition")
        rhs = sympify_strict(equation.rhs, what="the right side of the design condition")
        expr, shown = lhs - rhs, f"{lhs} = {rhs}"
    elif isinstance(equation, (sp.logic.boolalg.BooleanAtom, bool)):
        raise SymvibTypeError(
            f"the design condition evaluated to {equation} before it could be solved for {x} "
            "(SymPy decided it from its symbols' assumptions); pass lhs - rhs instead of "
            "Eq(lhs, rhs) to see the roots it rejects"
        )
    else:
        expr = sympify_strict(equation, what="the design condition")
        shown = f"{expr} = 0"
    if x not in expr.free_symbols:
        raise ModelError(f"the design condition {shown} does not involve the unknown {x}")
    return expr, shown


def _bound(value, what: str) -> sp.Expr:
    if value in (sp.oo, -sp.oo) or (isinstance(value, float) and math.isinf(value)):
        return sp.oo if value > 0 else -sp.oo
    bound = sympify_strict(value, what=what)
    if bound.is_extended_real is False:
        raise ModelError(f"{what} must be real, got {bound}")
    return bound


def _interval(interval) -> tuple[sp.Expr, sp.Expr]:
    if interval is None:
        return -sp.oo, sp.oo
    if not isinstance(interval, (tuple, list)) or len(interval) != 2:
        raise SymvibTypeError(f"interval must be a pair (low, high), got {interval!r}")
    low = _bound(interval[0], "the interval's low end")
    high = _bound(interval[1], "the interval's high end")
    unbounded = (low == -sp.oo or high == sp.oo) and low != high
    if not unbounded and (high - low).is_positive is not True:
        raise ModelError(f"interval must have low < high, got ({low}, {high})")
    return low, high


# --- the exact route -----------------------------------------------------------


def _rational_parts(f: sp.Expr, d: sp.Dummy):
    """(numerator, denominator) of ``f`` in lowest terms if it is a rational function of d."""
    numerator, denominator = sp.fraction(sp.together(f))
    if not (numerator.is_polynomial(d) and denominator.is_polynomial(d)):
        return None
    return sp.fraction(sp.cancel(numerator / denominator))


def _too_large_for_exact(f: sp.Expr, d: sp.Dummy, parts) -> bool:
    if sp.count_ops(f) > MAX_EXACT_OPERATIONS:
        return True
    if parts is None:
        return False
    numbers = parts[0].free_symbols == {d}
    return sp.degree(parts[0], d) > (_MAX_NUMERIC_POLYNOMIAL_DEGREE if numbers
                                     else MAX_EXACT_DEGREE)


def _polynomial_real_roots(parts, d):
    """The real roots of a rational condition with rational coefficients (fast), or None."""
    if parts is None or parts[0].free_symbols != {d} or not parts[1].free_symbols <= {d}:
        return None
    try:
        polynomial = sp.Poly(parts[0], d)
        if not polynomial.domain.is_QQ and not polynomial.domain.is_ZZ:
            return None
        return list(dict.fromkeys(sp.real_roots(polynomial)))
    except (sp.PolynomialError, NotImplementedError):
        return None


def _finite_elements(solutions: sp.Set, excluded: tuple = ()):
    """[(root, excluded points)] of a finite solution set, or None.

    The set may be intersected with the reals, or have points taken out (a
    ``Complement``, where the condition is undefined); each root carries the points
    taken out, which it must be shown to differ from.
    """
    if isinstance(solutions, sp.FiniteSet):
        return [(root, excluded) for root in solutions]
    if solutions is sp.S.EmptySet:
        return []
    if isinstance(solutions, sp.Intersection):
        finite = [a for a in solutions.args if isinstance(a, sp.FiniteSet)]
        if len(finite) == 1 and all(a.is_subset(sp.S.Reals) for a in solutions.args
                                    if a is not finite[0]):
            return _finite_elements(finite[0], excluded)
    if isinstance(solutions, sp.Complement) and isinstance(solutions.args[1], sp.FiniteSet):
        return _finite_elements(solutions.args[0], excluded + tuple(solutions.args[1]))
    return None


#: At most this many absolute values are split into their two signs.
_MAX_ABSOLUTE_VALUES = 3


def _holds(condition) -> bool | None:
    """Whether ``condition`` (an expression ≥ 0 is meant) holds: True, False or None."""
    if condition.is_nonnegative is not None:
        return bool(condition.is_nonnegative)
    simplified = sp.simplify(condition)
    return None if simplified.is_nonnegative is None else bool(simplified.is_nonnegative)


def _roots_without_absolute_values(f, d, x, low, high, shown, seconds):
    """The roots of ``f`` with each |u| split into u ≥ 0 and u < 0, or None.

    |1 − r²| written |1 − r|(1 + r) (the exact detuning of the transmissibility) is
    beyond ``solveset`` when r = ω sqrt(m/k); with the signs chosen each branch is
    algebraic. A root of a branch is kept where its sign choice holds, or where the
    assumptions leave that open and it satisfies the condition itself.
    """
    absolutes = sorted(f.atoms(sp.Abs), key=sp.default_sort_key)
    found = []
    for signs in itertools.product((1, -1), repeat=len(absolutes)):
        chosen = {a: sign * a.args[0] for a, sign in zip(absolutes, signs)}
        roots = _exact_roots(f.xreplace(chosen), d, x, low, high, shown, seconds)
        if roots is None:
            return None
        for root, excluded in roots:
            held = [_holds(value.xreplace({d: root})) for value in chosen.values()]
            if False in held:
                continue
            if None in held and not sp.simplify(f.xreplace({d: root})).is_zero:
                continue
            if all(not (root - other).is_zero for other, _ in found):
                found.append((root, excluded))
    return found


def _exact_roots(f, d, x, low, high, shown, seconds):
    """The real roots of ``f`` (all of them), or None where SymPy cannot give them in time."""
    if f.has(sp.Abs) and len(f.atoms(sp.Abs)) <= _MAX_ABSOLUTE_VALUES:
        try:
            split = _roots_without_absolute_values(f, d, x, low, high, shown, seconds)
        except ModelError:              # a branch holds on an interval: ask solveset whole
            split = None
        if split is not None:
            return split
    try:
        with budget(seconds):
            parts = _rational_parts(f, d)
            if _too_large_for_exact(f, d, parts):
                return None
            roots = _polynomial_real_roots(parts, d)
            if roots is not None:
                return [(root, ()) for root in roots]
            solutions = sp.solveset(f, d, sp.S.Reals)
            if (isinstance(solutions, (sp.ImageSet, sp.Union)) and low.is_finite
                    and high.is_finite):
                solutions = sp.solveset(f, d, sp.Interval(low, high))
    except (OutOfTime, NotImplementedError, ValueError, TypeError, AttributeError,
            ZeroDivisionError, RecursionError):
        return None
    roots = _finite_elements(solutions)
    if roots is not None:
        return roots
    if isinstance(solutions, sp.Interval) or (
            isinstance(solutions, sp.Union) and any(isinstance(a, sp.Interval)
                                                    for a in solutions.args)):
        raise ModelError(
            f"the design condition {shown} holds for every {x} in {solutions}: it does not "
            f"fix {x}"
        )
    if isinstance(solutions, (sp.ImageSet, sp.Union)) and not solutions.has(sp.ConditionSet):
        raise ModelError(
            f"the design condition {shown} has infinitely many solutions {solutions}; give "
            "interval=(low, high) to choose among them"
        )
    return None


def _complex_roots(f, d) -> list:
    """The non-real roots of a rational condition of degree 4 at most (for the report)."""
    try:
        with budget(1.0):
            parts = _rational_parts(f, d)
            if parts is None or sp.degree(parts[0], d) > 4:
                return []
            z = sp.Dummy(d.name)
            roots = sp.solveset(parts[0].xreplace({d: z}), z, sp.S.Complexes)
    except (OutOfTime, NotImplementedError, ValueError, TypeError, sp.PolynomialError):
        return []
    elements = [root for root, _ in _finite_elements(roots) or []]
    return sorted((root for root in elements if root.is_extended_real is False),
                  key=sp.default_sort_key)


def _is_real(root: sp.Expr):
    real = root.is_extended_real
    if real is None and root.is_number:
        value = sp.N(root, _WORKING_DIGITS)
        real = bool(abs(sp.im(value)) < sp.Float(10) ** (-_WORKING_DIGITS + 10))
    return real


def _judge(root, excluded, x, low, high):
    """(None, None) for an admissible root, else (kind, reason), kind "rejected" or "undecided"."""
    for point in excluded:
        same = (root - point).is_zero
        if same:
            return "rejected", "a point where the condition is undefined"
        if same is None:
            return "undecided", f"is it other than {point}, where the condition is undefined?"
    real = _is_real(root)
    if real is False:
        return "rejected", "complex"
    if real is None:
        return "undecided", "is it real?"
    for predicate in _PREDICATES:
        if getattr(x, f"is_{predicate}"):
            holds = getattr(root, f"is_{predicate}")
            if holds is False:
                return "rejected", f"not {predicate} ({x} is declared {predicate})"
            if holds is None:
                return "undecided", f"is it {predicate}?"
    for side, gap in (("below", root - low), ("above", high - root)):
        if gap.is_finite is False:
            continue
        inside = gap.is_nonnegative
        if inside is False:
            return "rejected", f"{side} the interval [{low}, {high}]"
        if inside is None:
            return "undecided", f"is it inside the interval [{low}, {high}]?"
    return None, None


def _ascending(solutions: list) -> tuple:
    def order(a, b):
        below = (a - b).is_negative
        if below is None:
            return -1 if sp.default_sort_key(a) < sp.default_sort_key(b) else 1
        return -1 if below else (1 if (a - b).is_positive else 0)

    return tuple(sorted(solutions, key=functools.cmp_to_key(order)))


def _verify(f, d, root, *, what: str) -> None:
    """Substitute the root: exactly zero, or (a number such as a CRootOf) to 40 digits."""
    residual = f.xreplace({d: root})
    if residual.free_symbols or sp.expand(residual) == 0:
        require_zero(residual, what=what)
        return
    scale = sum(abs(sp.N(term, _WORKING_DIGITS)) for term in sp.Add.make_args(residual))
    if abs(sp.N(residual, _WORKING_DIGITS)) > sp.Float(10, _WORKING_DIGITS) ** -40 * scale:
        raise VerificationError(f"{what}: the residual {sp.N(residual, 5)} is not zero")


# --- the numeric route -----------------------------------------------------------


def _real_function(f, d):
    function = sp.lambdify(d, f, modules="mpmath")
    terms = [sp.lambdify(d, term, modules="mpmath") for term in sp.Add.make_args(f)]

    def value(point):
        """f(point) as a real mpf, or None where f is undefined or not real."""
        try:
            result = mpmath.mpmathify(function(point))
        except (ZeroDivisionError, ValueError, OverflowError, TypeError):
            return None
        if isinstance(result, mpmath.mpc):
            if abs(result.imag) > mpmath.mpf(10) ** (-_WORKING_DIGITS + 10) * (1 + abs(result)):
                return None
            result = result.real
        return result if mpmath.isfinite(result) else None

    def scale(point):
        """Σ |terms of f| at ``point``, 1 for a single term: what the residual is measured by."""
        if len(terms) == 1:
            return mpmath.mpf(1)
        return sum(abs(mpmath.mpmathify(term(point))) for term in terms)

    def slope(point):
        return mpmath.diff(lambda u: mpmath.re(function(u)), point)

    return value, scale, slope


def _grid(low, high) -> list:
    if low > 0 and high / low > 100:
        return [low * (high / low) ** (mpmath.mpf(i) / SAMPLES) for i in range(SAMPLES + 1)]
    return [low + (high - low) * mpmath.mpf(i) / SAMPLES for i in range(SAMPLES + 1)]


def _refine(value, a, b):
    """A root of ``value`` in the bracket [a, b], or None."""
    for solver in ("anderson", "illinois", "bisect"):
        try:
            root = mpmath.findroot(value, (a, b), solver=solver, verify=False, maxsteps=400)
        except (ZeroDivisionError, ValueError, TypeError, OverflowError):
            continue
        if a <= root <= b and value(root) is not None:
            return root
    return None


def _touch(value, slope, a, b, start):
    """A root in (a, b) where ``value`` touches zero without changing sign, or None.

    There the slope changes sign instead: its root, a simple one, is found to full
    precision (Newton's method on ``value`` itself would be slow and inaccurate there).
    """
    try:
        root = mpmath.findroot(slope, start, solver="secant", verify=False, maxsteps=100)
    except (ZeroDivisionError, ValueError, TypeError, OverflowError):
        return None
    if isinstance(root, mpmath.mpf) and a < root < b and value(root) is not None:
        return root
    return None


def _scan(value, slope, is_root, grid, depth: int = 0) -> list:
    """The roots of ``value`` on ``grid``: at each sign change, and at each local minimum of
    its magnitude, where the grid around it is sampled again more finely (a close pair of
    roots, or a root where it touches zero)."""
    values = [value(point) for point in grid]
    roots = [point for point, v in zip(grid, values) if v == 0]
    for i, (a, b) in enumerate(itertools.pairwise(grid)):
        fa, fb = values[i], values[i + 1]
        if fa is not None and fb is not None and fa * fb < 0:
            root = _refine(value, a, b)
            if root is not None:
                roots.append(root)
    for i in range(1, len(grid) - 1):
        before, here, after = values[i - 1], values[i], values[i + 1]
        if (before is None or here is None or after is None or here == 0
                or before * here <= 0 or here * after <= 0
                or not abs(here) < min(abs(before), abs(after))):
            continue
        if depth < _REFINEMENTS:
            step = (grid[i + 1] - grid[i - 1]) / _SUBDIVISIONS
            roots += _scan(value, slope, is_root,
                           [grid[i - 1] + step * j for j in range(_SUBDIVISIONS + 1)], depth + 1)
        else:
            root = _touch(value, slope, grid[i - 1], grid[i + 1], grid[i])
            if root is not None and is_root(root):
                roots.append(root)
    return roots


def _numeric_candidates(value, slope, is_root, grid) -> list:
    unique = []
    for root in sorted(_scan(value, slope, is_root, grid)):
        if not unique or abs(root - unique[-1]) > mpmath.mpf(10) ** -(DIGITS - 5) * (1 + abs(root)):
            unique.append(root)
    return unique


def _numeric_solutions(f, d, x, low, high, shown):
    others = sorted(map(str, f.free_symbols - {d}))
    if others:
        raise ModelError(
            f"cannot solve the design condition {shown} for {x} exactly, and a numeric "
            f"search needs numbers for {', '.join(others)}"
        )
    if x.is_nonnegative:
        low = sp.Max(low, 0)
    if x.is_nonpositive:
        high = sp.Min(high, 0)
    if not (low.is_finite and high.is_finite and low.is_number and high.is_number):
        raise ModelError(
            f"cannot solve the design condition {shown} for {x} exactly; a numeric search "
            f"needs a finite interval=(low, high) of numbers, got [{low}, {high}]"
        )
    value, scale, slope = _real_function(f, d)

    def is_root(point):
        return abs(value(point)) <= RESIDUAL * scale(point)

    solutions, rejected = [], []
    with mpmath.workdps(_WORKING_DIGITS):
        lo, hi = mpmath.mpf(sp.N(low, _WORKING_DIGITS)), mpmath.mpf(sp.N(high, _WORKING_DIGITS))
        for root in _numeric_candidates(value, slope, is_root, _grid(lo, hi)):
            number = sp.Float(root, DIGITS)
            if not is_root(root):
                residual = mpmath.nstr(abs(value(root)), 3)
                reason = f"a sign change without a root (a discontinuity): the residual is {residual}"
                rejected.append((number, reason))
            elif x.is_integer and abs(root - mpmath.nint(root)) > RESIDUAL * (1 + abs(root)):
                rejected.append((number, f"not integer ({x} is declared integer)"))
            elif x.is_nonzero and root == 0:
                rejected.append((number, f"zero ({x} is declared nonzero)"))
            else:
                solutions.append(sp.Integer(int(mpmath.nint(root))) if x.is_integer else number)
    return solutions, rejected, (lo, hi)


# --- the design problem ----------------------------------------------------------


def _shown_roots(x, pairs) -> str:
    return "; ".join(f"{x} = {value}: {reason}" for value, reason in pairs)


def solve_design(equation, unknown, *, interval=None, time_limit: float = 5.0) -> tuple:
    """Return the physically admissible solutions of a design condition, ascending.

    Parameters
    ----------
    equation : Eq or expression
        The condition, ``Eq(lhs, rhs)`` or an expression equal to zero, such as
        ``Eq(displacement_transmissibility(r, zeta), 0.1)``. Floats are taken
        as the exact rationals of their decimal form.
    unknown : Symbol
        What to solve for; its assumptions (``positive=True``, ...) state
        which solutions are physical.
    interval : (low, high), optional
        A closed interval the solution must lie in (either end may be
        ``sympy.oo``); needed for a condition SymPy cannot solve exactly.
    time_limit : float
        CPU seconds the exact route may take before the numeric one is used,
        in any thread (:func:`symvib._budget.budget`); the degree and size
        limits keep the exact route short as well.

    Returns
    -------
    tuple
        Every admissible solution, in ascending order (where the assumptions
        do not order two symbolic solutions, in SymPy's canonical order):
        exact expressions, or Floats of :data:`DIGITS` digits from the
        numeric route.

    Raises
    ------
    NoSolutionError
        If no root is admissible; the message lists the roots rejected and why
        (complex, not positive, outside the interval, a discontinuity).
    IndeterminateSolutionError
        If the assumptions on the other symbols do not decide whether a root
        is admissible (the message names the root and the open question).
    ModelError
        If the condition does not involve the unknown, holds on a whole
        interval, has infinitely many solutions and no finite interval is
        given, or cannot be solved exactly and has symbols other than the
        unknown or no finite interval for the numeric search.
    SymvibTypeError
        If the unknown is not a Symbol, or the condition is not an equation
        or expression.
    VerificationError
        If an exact solution fails its substitution check (a defect).

    Notes
    -----
    With symbols other than the unknown the exact route alone applies:
    admissibility is decided from their assumptions, and a root that may
    coincide with a point where the condition is undefined (a pole of a
    rational condition) is undecided until shown to differ from it. The numeric route
    finds the roots where the condition changes sign between two of
    :data:`SAMPLES` sample points (geometrically spaced for an interval of
    positive numbers spanning more than a factor of 100), and the roots
    where it touches zero at a sampled local minimum of its magnitude; two
    roots closer together than the sampling step, with no sample between
    them, can be missed. A sign change across a pole is reported as
    rejected, not returned.

    Examples
    --------
    The isolator stiffness that transmits a tenth of a base motion at ω
    (undamped, so r = ω/ωn must exceed √2):

    >>> import sympy as sp
    >>> from symvib import displacement_transmissibility
    >>> m, w, k = sp.symbols("m omega k", positive=True)
    >>> T = displacement_transmissibility(w / sp.sqrt(k / m), 0)
    >>> solve_design(sp.Eq(T, 0.1), k)
    (m*omega**2/11,)

    Two admissible frequency ratios at which the magnification factor is 3:

    >>> from symvib import magnification_factor
    >>> r = sp.Symbol("r", positive=True)
    >>> solve_design(sp.Eq(magnification_factor(r, 0.1), 3), r)
    (sqrt(49/50 - sqrt(1609)/150), sqrt(sqrt(1609)/150 + 49/50))

    A transcendental condition, solved numerically in the stated interval:

    >>> x = sp.Symbol("x", positive=True)
    >>> solve_design(sp.Eq(x * sp.tan(x), 0.5), x, interval=(0, 1.5))
    (0.653271187094403101114363915962,)

    A negative root is refused, and the error says so:

    >>> solve_design(x + 1, x)
    Traceback (most recent call last):
    ...
    symvib.design.NoSolutionError: no admissible solution of x + 1 = 0 for x: x = -1: not positive (x is declared positive)
    """
    x = _unknown(unknown)
    expr, shown = _condition(equation, x)
    low, high = _interval(interval)
    d = sp.Dummy(x.name, real=True)
    f = expr.xreplace({x: d})
    roots = _exact_roots(f, d, x, low, high, shown, time_limit)
    if roots is None:
        solutions, rejected, (lo, hi) = _numeric_solutions(f, d, x, low, high, shown)
        if not solutions:
            found = f"; rejected: {_shown_roots(x, rejected)}" if rejected else ""
            raise NoSolutionError(
                f"no admissible solution of {shown} for {x}: no root in "
                f"[{mpmath.nstr(lo, 15)}, {mpmath.nstr(hi, 15)}] (sampled at {SAMPLES + 1} "
                f"points){found}", rejected)
        return tuple(sorted(solutions))
    solutions, rejected, undecided = [], [], []
    for root, excluded in roots:
        kind, reason = _judge(root, excluded, x, low, high)
        if kind is None:
            _verify(f, d, root, what=f"the solution {x} = {root} of {shown}")
            solutions.append(root)
        else:
            (rejected if kind == "rejected" else undecided).append((root, reason))
    rejected += [(root, "complex") for root in _complex_roots(f, d)]
    if undecided:
        proven = f"; admissible: {', '.join(map(str, solutions))}" if solutions else ""
        raise IndeterminateSolutionError(
            f"cannot decide which solutions of {shown} for {x} are admissible: "
            f"{_shown_roots(x, undecided)} (the assumptions on the other symbols do not "
            f"decide; give them numbers or assumptions){proven}",
            _ascending(solutions), undecided)
    if not solutions:
        where = f"root in [{low}, {high}]" if interval is not None else "real root"
        found = _shown_roots(x, rejected) if rejected else f"it has no {where}"
        raise NoSolutionError(f"no admissible solution of {shown} for {x}: {found}", rejected)
    return _ascending(solutions)
