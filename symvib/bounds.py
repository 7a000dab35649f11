"""Size bounds on formulas: refuse what would hang or crash SymPy, before it is built.

:class:`Limits` holds the bounds :func:`symvib.parsing.parse` applies to what it
reads. The rest applies them: :class:`_Magnitudes` estimates the constants of a
formula at low precision, so that a power or function whose value would be huge
is refused before SymPy evaluates it; :func:`estimate_terms` bounds what fully
expanding an expression gives, without expanding it; :func:`require_terms` and
:func:`require_bounded` refuse a SymPy object given to a model, a model file or a
derivation that is beyond the bounds; :func:`guarded` and :func:`_boundary` turn
what Python or SymPy still raise on hostile input (``RecursionError``,
``OverflowError``, ...) into a :class:`~symvib.errors.SymvibError` naming it.
"""

from __future__ import annotations

import contextlib
import functools
import math
from dataclasses import dataclass

import mpmath
import sympy as sp

from .errors import ModelError, ParseError, SymvibError

__all__ = ["Limits", "estimate_terms", "require_terms", "require_bounded", "guarded",
           "MODEL_TERMS", "MODEL_NODES"]


@dataclass(frozen=True)
class Limits:
    """Bounds on what :func:`parse` accepts; the defaults suit any hand derivation.

    Every bound is checked before the work it protects, so that input beyond it
    is refused in well under a tenth of a second.
    """

    #: Characters of text.
    length: int = 4000
    #: Tokens (numbers, names, operators, LaTeX commands).
    tokens: int = 1200
    #: Nesting of brackets and braces.
    nesting: int = 40
    #: Nodes of the syntax tree (numbers, names, operations, calls).
    nodes: int = 2000
    #: Depth of the syntax tree (a chain like a + b + c counts once).
    depth: int = 100
    #: Digits of one number literal: as many as a number of ``number_bits`` has, so
    #: that what :func:`parse` builds, printed, reads back.
    digits: int = 300
    #: Decimal exponent of one literal (``1e-300`` .. ``1e300``).
    decimal_exponent: int = 300
    #: Magnitude of a numeric exponent's numerator and denominator.
    exponent: int = 1000
    #: Bits of any exact number built (larger ones make SymPy's roots slow).
    number_bits: int = 1000
    #: Terms that fully expanding any part of the result may produce.
    expanded_terms: int = 100_000
    #: Total order of one derivative.
    derivative_order: int = 4
    #: Characters of one name.
    name_length: int = 40
    #: Decimal exponent of the largest and (negated) of the smallest size of a nonzero
    #: number the formula holds or computes: ``exp(700)`` (about 1e304), ``exp(-700)``
    #: and ``1e-301`` are refused, so that the reciprocal of a number read is read too.
    magnitude: int = 300
    #: Size of the real part of a constant argument of exp, sinh, cosh, tanh, coth,
    #: and of the imaginary part of one of sin, cos, tan, cot, sec, csc: ``exp(-10^5)``
    #: and ``sin(10^5 i)`` are refused.
    function_argument: int = 10_000
    #: CPU seconds of the calling thread that building the SymPy objects may take, checked
    #: between nodes (CPU, not wall time: a busy machine does not turn a short formula away).
    seconds: float = 3.0


#: What SymPy or Python may raise on input past what they handle; :func:`_boundary`
#: reports these as a :class:`ParseError`.
_CRASHES = (RecursionError, MemoryError, ArithmeticError, ValueError, TypeError)


@contextlib.contextmanager
def _boundary(text: str):
    """Report a crash of SymPy or Python on hostile input as a ParseError naming it."""
    try:
        yield
    except SymvibError:
        raise
    except _CRASHES as error:
        detail = " ".join(str(error).split())[:100]
        raise ParseError(f"cannot read {text[:60]!r}{'...' * (len(text) > 60)}: it is beyond "
                         f"what can be evaluated safely ({type(error).__name__}: {detail})"
                         ) from None


# --------------------------------------------------------------------------- magnitudes

#: A private mpmath context for the estimates, so that the global precision is untouched.
_MP = mpmath.MPContext()
_MP.prec = 128
_REAL_PART_GROWS = frozenset({sp.exp, sp.sinh, sp.cosh, sp.tanh, sp.coth})
_IMAGINARY_PART_GROWS = frozenset({sp.sin, sp.cos, sp.tan, sp.cot, sp.sec, sp.csc})
_MPMATH = {
    **{getattr(sp, name): getattr(_MP, name) for name in (
        "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "acot",
        "sinh", "cosh", "tanh", "coth", "asinh", "acosh", "atanh", "exp", "re", "im",
        "arg", "floor")},
    sp.log: lambda x, base=None: _MP.log(x) if base is None else _MP.log(x) / _MP.log(base),
    sp.Abs: abs,
    sp.conjugate: _MP.conj,
    sp.sqrt: _MP.sqrt,
    sp.ceiling: _MP.ceil,
    sp.sign: lambda x: x / abs(x) if x else _MP.mpf(0),
    sp.atan2: lambda y, x: _MP.atan2(y, x) if _real(y) and _real(x) else None,
    sp.Max: lambda *xs: max(xs) if all(map(_real, xs)) else None,
    sp.Min: lambda *xs: min(xs) if all(map(_real, xs)) else None,
    sp.Add: lambda *xs: _MP.fsum(xs),
    sp.Mul: lambda *xs: _MP.fprod(xs),
    sp.Pow: _MP.power,
}
_UNKNOWN = object()


class _Magnitudes:
    """Estimates of the numbers in a formula, to refuse huge ones before SymPy evaluates.

    SymPy decides the sign of a number it builds by evaluating it: ``Abs(sin(exp(10**7)))``
    asks for the 4.3 million digits of ``exp(10**7)`` and hangs, ``sign(sin(exp(1e300)))``
    overflows mpmath's recursion. Each operation is therefore first applied to 128-bit
    mpmath estimates of its constant arguments, and refused when an argument or the
    result is beyond :class:`Limits` (``magnitude``, ``exponent``, ``function_argument``;
    the last keeps the estimates themselves cheap). The estimates are exact enough to
    refuse what is plainly huge or tiny; a difference that cancels (``sqrt(2)**2 - 2``)
    may read as anything up to 2^-128 of its terms, so a cancelling difference of numbers
    below 1e-260 may be refused although SymPy would make it 0.
    """

    def __init__(self, limits: Limits) -> None:
        self.limits = limits
        self.largest = _MP.mpf(10) ** limits.magnitude
        self.smallest = 1 / self.largest
        self.values: dict[sp.Basic, object] = {}

    def value(self, expr: sp.Basic):
        """The estimate of a constant ``expr``, or None for a non-number or an unknown one."""
        known = self.values.get(expr, _UNKNOWN)
        if known is _UNKNOWN:
            known = _atom_value(expr) if expr.is_Atom else self.apply(expr.func, expr.args)
            self.values[expr] = known
        return known

    def apply(self, func, args) -> object:
        """The estimate of ``func(*args)``, refused when it or an argument is beyond bounds."""
        values = [self.value(arg) for arg in args]
        if (func is sp.Pow and len(values) == 2 and values[1] is not None
                and not args[1].is_Rational):      # rational ones: _check_power, _check_result
            if abs(values[1]) > self.limits.exponent:
                raise ParseError(f"the exponent of {_shown(func, args)} is about {_about(values[1])}; at "
                                 f"most {self.limits.exponent} in size is accepted")
        if func in _REAL_PART_GROWS and values and values[0] is not None:
            self.bound_argument(func, args, "a real", _MP.re(values[0]))
        if func in _IMAGINARY_PART_GROWS and values and values[0] is not None:
            self.bound_argument(func, args, "an imaginary", _MP.im(values[0]))
        compute = _MPMATH.get(func)
        if compute is None or not values or any(v is None for v in values):
            return None
        try:
            result = compute(*values)
        except (ZeroDivisionError, ValueError, TypeError):
            return None                    # an undefined value: SymPy makes it zoo or nan
        if result is None or not _MP.isfinite(result):
            return None
        if result and not self.smallest <= abs(result) <= self.largest:
            raise ParseError(f"{_shown(func, args)} is about {_about(result)}; numbers from "
                             f"1e-{self.limits.magnitude} to 1e{self.limits.magnitude} in "
                             "size (and 0) are accepted")
        return result

    def bound_argument(self, func, args, part: str, value) -> None:
        if abs(value) > self.limits.function_argument:
            raise ParseError(f"the argument of {_shown(func, args)} has {part} part of "
                             f"about {_about(value)}; at most {self.limits.function_argument} "
                             "in size is accepted")

    def literal(self, value: sp.Rational, text: str) -> None:
        """Refuse a literal number beyond 1e±magnitude (0 is fine)."""
        if value and not sp.Rational(1, 10**self.limits.magnitude) <= abs(value) \
                <= 10**self.limits.magnitude:
            side = "above" if abs(value) > 1 else "below"
            raise ParseError(f"the number {text[:30]} is {side} 1e{'-' * (side == 'below')}"
                             f"{self.limits.magnitude} in size; numbers from "
                             f"1e-{self.limits.magnitude} to 1e{self.limits.magnitude} "
                             "(and 0) are accepted")


def _real(value) -> bool:
    return isinstance(value, _MP.mpf) or value.imag == 0


def _atom_value(expr: sp.Basic):
    if expr.is_Rational:
        return _MP.mpf(expr.p) / expr.q
    if expr.is_Float:
        return _MP.mpf(expr._mpf_)
    return {sp.pi: _MP.pi, sp.E: _MP.e, sp.EulerGamma: _MP.euler,
            sp.I: _MP.mpc(0, 1)}.get(expr)


def _about(value) -> str:
    """``2.2e+4`` for 22026.5: ``value`` (or its size, if complex) to two digits."""
    return _MP.nstr(value if _real(value) else abs(value), 2, min_fixed=0, max_fixed=0)


def _shown(func, args) -> str:
    text = f"{getattr(func, '__name__', func)}({', '.join(str(arg) for arg in args)})"
    return text if len(text) <= 60 else text[:57] + "..."


# --------------------------------------------------------------------------- result

def _check_result(result: sp.Basic, limits: Limits) -> None:
    """Refuse results that are undefined, or whose expansion or powers would be huge."""
    if result.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise ParseError(f"the formula is undefined or infinite ({result}); is there a "
                         "division by zero?")
    _check_growth(result, limits, 20 * limits.nodes)


def _check_growth(result: sp.Basic, limits: Limits, nodes: int) -> None:
    """Refuse results of more than ``nodes`` parts, or whose expansion or powers would be huge."""
    cap = limits.expanded_terms
    value = estimate_terms(result, cap=cap, nodes=nodes, exponent=limits.exponent)
    if value is None:
        raise ParseError("the formula grew too large while it was built")
    if value > cap:
        raise ParseError(f"expanding the formula would give more than {cap} terms; "
                         "it is too large")


def estimate_terms(expr: sp.Basic, *, cap: float = math.inf, nodes: int = 40_000,
                   exponent: int | None = None) -> float | None:
    """An upper estimate of the terms that fully expanding ``expr`` gives, without expanding it.

    A sum counts the terms of its parts, a product their product, a power of a
    sum the terms of the multinomial expansion; anything else as its largest
    argument. This is the bound that :func:`parse` applies to what it reads
    (:attr:`Limits.expanded_terms`); the model (:meth:`symvib.SDOF.from_equation`),
    the model file and the derivation apply it, with their own caps, to what
    they are given before they expand anything.

    Parameters
    ----------
    expr : sympy.Basic
        The expression, as built (nothing of it is evaluated).
    cap : float, optional
        Stop at the first part whose estimate exceeds ``cap`` and return that estimate.
    nodes : int, default 40000
        Parts of the tree walked at most; beyond them the answer is ``None``.
    exponent : int, optional
        Refuse a rational exponent of more than this in size (:class:`ParseError`).

    Returns
    -------
    float or None
        The estimate (at most about 1e304), or ``None`` for a tree of more than ``nodes`` parts.

    Examples
    --------
    >>> a, b, c, x = sp.symbols("a b c x")
    >>> estimate_terms(sp.Pow(a + b + c, 2, evaluate=False) * x)
    6.0
    >>> estimate_terms((a + b) * (a + c) + x)
    5.0
    """
    order: list[sp.Basic] = []
    stack = [expr]
    while stack:
        node = stack.pop()
        order.append(node)
        if len(order) > nodes:
            return None
        stack.extend(node.args)
    terms: dict[sp.Basic, float] = {}
    value = 1.0
    for node in reversed(order):
        if node in terms:
            continue
        counts = [terms.get(arg, 1.0) for arg in node.args]
        if isinstance(node, sp.Add):
            value = sum(counts)
        elif isinstance(node, sp.Mul):
            value = math.prod(counts)
        elif isinstance(node, sp.Pow) and node.exp.is_Rational:
            if exponent is not None and abs(node.exp.p) > exponent:
                raise ParseError(f"the power {node} has an exponent beyond {exponent}")
            value = _expanded_power_terms(counts[0], abs(node.exp.p) // node.exp.q)
        else:
            value = max(counts, default=1.0)
        value = min(value, 1e304)
        if value > cap:
            return value
        terms[node] = value
    return terms.get(expr, value)


#: Terms that a model's equation of motion, or one expression of a model file, may
#: expand to: a derivation by hand has a few; the model and the derivation slow down
#: steeply past a few dozen (a 56-term stiffness takes a derivation over 40 s).
MODEL_TERMS = 100
#: Parts of a SymPy expression :func:`require_terms` walks at most.
MODEL_NODES = 40_000


def require_terms(expr: sp.Basic, what: str, *, cap: int = MODEL_TERMS,
                  error: type[SymvibError] = ModelError) -> None:
    """Refuse ``expr`` if fully expanding it would give more than ``cap`` terms.

    The estimate (:func:`estimate_terms`) is made on the expression as built,
    before anything expands it, so that ``(a + b + ... + j)**9`` (48620 terms)
    is refused in milliseconds.

    Raises
    ------
    ModelError
        (or ``error``) naming ``what``, the estimate and the bound.

    Examples
    --------
    >>> a, b, c, d, e = sp.symbols("a b c d e")
    >>> require_terms((a + b + c + d + e)**5, "the stiffness")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: the stiffness would expand to about 126 terms; at most 100 are accepted (the bound on the size of a model)
    """
    value = estimate_terms(expr, cap=cap, nodes=MODEL_NODES)
    if value is None:
        raise error(f"{what} has more than {MODEL_NODES} parts; at most {MODEL_NODES} are "
                    "accepted (the bound on the size of a model)")
    if value > cap:
        shown = f"{round(value)}" if value < 1e15 else f"{value:.3g}"
        raise error(f"{what} would expand to about {shown} terms; at most {cap} are "
                    "accepted (the bound on the size of a model)")


def require_bounded(expr: sp.Basic, what: str, *, error: type[SymvibError] = ModelError,
                    limits: Limits | None = None) -> sp.Basic:
    """Refuse a SymPy object given to an entry point that is beyond :func:`parse`'s bounds.

    What :func:`parse` and :func:`~symvib.from_srepr` build is bounded as it is
    built; a SymPy object made by the caller is checked here, before any work on
    it: at most :data:`MODEL_NODES` parts nested at most ``limits.depth`` deep,
    exact numbers of at most ``limits.number_bits`` bits, rational exponents of
    at most ``limits.exponent``, and constants (``exp(exp(15))``) within
    ``limits.magnitude`` and ``limits.function_argument``, estimated as parse
    estimates them. The walk itself is iterative, so a deep tree is refused,
    not a ``RecursionError``.

    Returns
    -------
    sympy.Basic
        ``expr``, unchanged.

    Raises
    ------
    ModelError
        (or ``error``) naming ``what`` and the bound.

    Examples
    --------
    >>> require_bounded(sp.Symbol("m") * sp.Integer(10)**400, "the mass")
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: the mass holds a number of 1330 bits; at most 1000 are accepted (the bound on an exact number)
    """
    limits = Limits() if limits is None else limits
    if not isinstance(expr, sp.Basic):
        return expr
    stack, order = [(expr, 0)], []
    while stack:
        node, depth = stack.pop()
        if len(order) >= MODEL_NODES:
            raise error(f"{what} has more than {MODEL_NODES} parts; at most {MODEL_NODES} are "
                        "accepted (the bound on the size of a model)")
        if depth > limits.depth:
            raise error(f"{what} is nested more than {limits.depth} deep; at most "
                        f"{limits.depth} is accepted (the bound on nesting)")
        order.append(node)
        stack.extend((arg, depth + 1) for arg in node.args)
    try:
        for node in order:
            if node.is_Rational:
                bits = node.p.bit_length() + node.q.bit_length()
                if bits > limits.number_bits:
                    raise ParseError(f"{what} holds a number of {bits} bits; at most "
                                     f"{limits.number_bits} are accepted (the bound on an exact "
                                     "number)")
            elif isinstance(node, sp.Pow):
                _check_power(*node.args, limits)
        _Magnitudes(limits).value(expr)
    except ParseError as exc:
        message = str(exc)
        raise error(message if message.startswith(what) else f"{what}: {message}") from None
    return expr


#: Crashes of Python or SymPy on input past what they handle: deep recursion, overflow,
#: memory, and integers of more than 4300 digits converted to text.
_BEYOND = (RecursionError, OverflowError, MemoryError)


def guarded(what: str, error: type[SymvibError] = ModelError):
    """Decorate a public function so that a crash on extreme input is a SymvibError.

    ``RecursionError``, ``OverflowError``, ``MemoryError`` and the ``ValueError``
    of an integer too long to print, raised by Python or SymPy on input beyond
    what they handle, become ``error`` naming ``what`` and the crash; other
    exceptions pass (they are defects, and the command reports them as such).

    Examples
    --------
    >>> @guarded("deriving")
    ... def huge(n):
    ...     return float(n)
    >>> huge(10**400)
    Traceback (most recent call last):
    ...
    symvib.errors.ModelError: deriving: the input is beyond what can be evaluated safely (OverflowError: int too large to convert to float)
    """
    def decorate(function):
        @functools.wraps(function)
        def boundary(*args, **kwargs):
            try:
                return function(*args, **kwargs)
            except SymvibError:
                raise
            except (*_BEYOND, ValueError) as exc:
                if not isinstance(exc, _BEYOND) and "integer string conversion" not in str(exc):
                    raise
                detail = " ".join(str(exc).split())[:100]
                raise error(f"{what}: the input is beyond what can be evaluated safely "
                            f"({type(exc).__name__}: {detail})") from None
        return boundary
    return decorate


def _expanded_power_terms(base_terms: float, power: int) -> float:
    """Terms of the multinomial expansion of a sum of ``base_terms`` terms to ``power``."""
    if base_terms <= 1 or power <= 1:
        return base_terms
    n = base_terms
    log_terms = math.lgamma(power + n) - math.lgamma(power + 1) - math.lgamma(n)
    return math.exp(min(log_terms, 700.0))


#: Degree of the powers of symbols not known to be real in the argument of an exp under Abs.
_REAL_PART_DEGREE = 100


def _check_real_part(arg: sp.Basic) -> None:
    """Refuse ``Abs`` of an ``exp`` of a high power of a symbol not known to be real.

    SymPy writes ``Abs(exp(z))`` as ``exp(re(z))`` and expands the real part of
    ``c**n`` binomially: ``Abs(exp(c**200))`` takes 2 s, ``c**852`` minutes (found by
    the long fuzz run).
    """
    for power in arg.atoms(sp.exp):
        degree = sum(abs(p.exp.p) for p in power.args[0].atoms(sp.Pow)
                     if p.exp.is_Integer and p.base.is_extended_real is not True)
        if degree > _REAL_PART_DEGREE:
            raise ParseError(f"the absolute value of {str(power)[:60]} is refused: its real part "
                             f"would expand powers of degree {degree} of a symbol not known to "
                             f"be real; at most {_REAL_PART_DEGREE} (the bound on a real part)")


def _check_power(base: sp.Basic, exponent: sp.Basic, limits: Limits) -> None:
    """Refuse ``base**exponent`` before SymPy computes it, when it would be huge."""
    if exponent.is_Rational:
        if abs(exponent.p) > limits.exponent or exponent.q > limits.exponent:
            raise ParseError(f"the exponent {exponent} is too large: at most "
                             f"{limits.exponent} in size is accepted")
        if base.is_Rational and base != 0:
            bits = base.p.bit_length() + base.q.bit_length()
            if bits * abs(exponent.p) > limits.number_bits:
                raise ParseError(f"{base}**{exponent} is a number of more than "
                                 f"{limits.number_bits} bits; it is too large")
