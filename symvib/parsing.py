"""Text and LaTeX to SymPy, without ``eval``, within size and depth bounds.

A student types ``m x'' + c x' + k x = 0`` or pastes
``m\\ddot{x} + c\\dot{x} + kx = 0``; :func:`parse` turns either into the same
SymPy equation. Nothing of the text is ever executed: SymPy's ``sympify`` and
``parse_expr`` call ``eval`` and are never used. The pipeline:

1. *bounds*: length, number of tokens, bracket nesting, literal sizes -- checked
   by a linear scan before anything is parsed, so hostile sizes are refused at
   once;
2. *front end*: plain text is tokenized (implicit multiplication made explicit,
   ``^`` read as power, primes as derivatives) and parsed by Python's
   :func:`ast.parse` in ``eval`` mode; LaTeX is read by a small recursive-descent
   parser of the notation textbooks and SymPy's printer use. Both produce a
   Python :mod:`ast` tree;
3. *whitelist*: every node of that tree must be a number, a name, an arithmetic
   operator, a relation or a call of a known function; anything else (attribute
   access, subscripts, lambdas, comprehensions, keyword arguments, ...) is refused
   with a message naming it;
4. *builder*: SymPy objects are built directly from the tree, with each power
   and each number checked before SymPy computes it, and the result checked so
   that nothing in it can hang later in an obvious way (huge powers, products
   that expand to millions of terms). SymPy evaluates as it builds, and decides
   the sign of ``Abs(sin(exp(10**7)))`` by computing millions of digits; so each
   power and function is first applied to low-precision estimates of its
   constant arguments (:class:`_Magnitudes`) and refused past the size bounds
   of :class:`Limits`. These bounds hold in any thread and need no signal:
   a ``SIGALRM`` budget works only on the main thread, interrupts only between
   bytecodes, and may be swallowed by SymPy's own ``except Exception``; and
   :mod:`symvib.checking`, which holds the budget, imports this module. Building
   is also bounded by ``Limits.seconds`` of the thread's CPU time, checked between nodes. Whatever Python
   or SymPy still raises on hostile input (``RecursionError``, ``OverflowError``,
   ...) is reported as a :class:`~symvib.errors.ParseError`.

Why not SymPy's own LaTeX parser: ``parse_latex(..., backend="lark")`` (SymPy
1.14) evaluates while it builds, so ``9^{9^{9}}`` hangs inside it before any
bound can be applied; it returns a raw ``lark.Tree('_ambig', ...)`` for
``\\sin x + y`` and ``2\\sin x\\cos x``; it rejects half of symvib's own
:func:`~symvib.latex.relation_latex` output (implicit products after a power or
a square root, ``\\omega^{2} \\sin``, ``\\sqrt{k} t``, ``\\pi``, ``\\Delta``,
``\\operatorname{atan_{2}}``, ``\\frac{d^{2}}{d t^{2}} x``); its Earley parser
takes 1--3 s for 200--400 characters; and its symbols are named by ``lark``
tokens. The ANTLR backend needs antlr4 4.11 exactly.
"""

from __future__ import annotations

import ast
import contextlib
import functools
import keyword
import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from time import thread_time
from typing import NamedTuple

import mpmath
import sympy as sp

from .errors import ModelError, ParseError, SymvibError, SymvibTypeError
from .symbols import omega, omega_d, omega_n, r, s, t, zeta

__all__ = ["parse", "Limits"]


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


#: Names are ASCII letters and digits, optionally with ``_subscripts``:
#: ``omega_n``, ``F_0``, ``c_c``, ``x_st``. They reach ``lambdify`` and LaTeX.
NAME = re.compile(r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*\Z")

_GREEK = (
    "alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi omicron "
    "pi rho sigma tau upsilon phi chi psi omega "
    "Gamma Delta Theta Lambda Xi Pi Sigma Upsilon Phi Psi Omega"
).split()
_VAR_GREEK = {"varepsilon": "epsilon", "vartheta": "theta", "varphi": "phi",
              "varrho": "rho", "varsigma": "sigma", "varkappa": "kappa"}
#: A single letter or Greek name, optionally subscripted: may multiply a bracket
#: (``m(g + a)``) and may be a coordinate (``x(t)``).
_SYMBOL_LIKE = re.compile(r"(?:[A-Za-z]|" + "|".join(_GREEK) + r")(?:_[A-Za-z0-9]+)?\Z")

#: Known functions: name -> (fewest arguments, most arguments, SymPy function).
_FUNCTIONS = {
    **{name: (1, 1, getattr(sp, name)) for name in (
        "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "acot",
        "sinh", "cosh", "tanh", "coth", "asinh", "acosh", "atanh", "exp", "sign", "Abs")},
    **{alias: (1, 1, getattr(sp, name)) for alias, name in (
        ("arcsin", "asin"), ("arccos", "acos"), ("arctan", "atan"), ("arccot", "acot"),
        ("arsinh", "asinh"), ("arcosh", "acosh"), ("artanh", "atanh"),
        ("sgn", "sign"), ("abs", "Abs"))},
    "log": (1, 2, sp.log),
    "ln": (1, 1, sp.log),
    "sqrt": (1, 1, None),
    "root": (2, 2, None),
    "atan2": (2, 2, sp.atan2),
    "arctan2": (2, 2, sp.atan2),
    "atan_2": (2, 2, sp.atan2),
}
#: Calls that are not plain functions: derivatives and the equation constructor.
_SPECIAL = {"diff", "Derivative", "Eq"}
_INVERSE = {"sin": "asin", "cos": "acos", "tan": "atan", "cot": "acot",
            "sinh": "asinh", "cosh": "acosh", "tanh": "atanh"}
#: The shared symbols of :mod:`symvib.symbols`, with their assumptions.
_DEFAULT_SYMBOLS = {sym.name: sym for sym in (s, zeta, omega_n, omega_d, omega, r)}

# Names the front ends use internally; the double underscore keeps them apart
# from every name a user can write (NAME forbids it).
_PRIME = "__p"             # x__p2 is x''
_KEYWORD = "__kw"          # lambda__kw is the name lambda
_IMAGINARY = "imaginary__unit"   # LaTeX \mathrm{i}
_ALIAS = re.compile(r"(?P<base>.+?)(?:__p(?P<order>\d+)|__kw)?\Z")
_DOTS = (("ddot", 2), ("dot", 1))

_RELATIONS = {ast.Eq: sp.Eq, ast.NotEq: sp.Ne, ast.Lt: sp.Lt, ast.LtE: sp.Le,
              ast.Gt: sp.Gt, ast.GtE: sp.Ge}


def parse(
    text: str,
    *,
    symbols: Mapping[str, sp.Basic] | Iterable[sp.Basic] | None = None,
    coordinate: str | sp.Basic | Iterable[str | sp.Basic] | None = None,
    latex: bool | None = None,
    imaginary_unit: str | None = "i",
    limits: Limits | None = None,
) -> sp.Basic:
    r"""Parse plain-text math or LaTeX into a SymPy expression, relation or tuple.

    Parameters
    ----------
    text : str
        A formula, e.g. ``"X*exp(-zeta*omega_n*t)*sin(omega_d*t + phi)"`` or
        ``r"X e^{-\zeta\omega_n t}\sin(\omega_d t + \phi)"``. ``=`` makes an
        equation (``Eq``); ``<``, ``<=``, ``>``, ``>=``, ``!=`` the other
        relations; commas at the top level a ``Tuple``.
    symbols : mapping or iterable, optional
        The symbols that names stand for, so that a candidate takes a
        reference's symbols with their assumptions: a mapping from name to
        ``Symbol`` (or to a coordinate ``x(t)``), or an iterable of them keyed by
        their own names, such as ``reference.free_symbols``.
    coordinate : str, applied function or iterable of them, optional
        The coordinates, e.g. ``"x"`` or ``symvib.coordinate("x")``: then ``x``,
        ``x(t)``, ``x'``, ``xdot``, ``\dot{x}``, ``diff(x, t)`` all mean ``x(t)``
        or its derivatives. A single-letter or Greek name written with a prime
        or a dot, called with ``(t)`` or a number (``x(0)``), or differentiated
        with respect to ``t`` is a coordinate without being listed; so are
        ``x`` and ``xdot`` written side by side.
    latex : bool, optional
        Read the text as LaTeX (True) or plain text (False); by default it is
        LaTeX when it holds a backslash, a brace or a ``$``.
    imaginary_unit : str or None, default "i"
        The name read as the imaginary unit (SymPy prints ``I`` as ``i``; the
        lecture note writes ``s = -zeta*omega_n ± i*omega_d``); ``"j"`` for electrical
        habits, ``None`` to make every name a symbol. LaTeX ``\mathrm{i}`` is
        always the imaginary unit.
    limits : Limits, optional
        Size bounds; see :class:`Limits`.

    Returns
    -------
    sympy.Basic
        An expression, a relation (``Eq`` and the like, unevaluated), or a
        ``Tuple`` of them.

    Raises
    ------
    ParseError
        For text that is not a formula, holds anything but numbers, names,
        arithmetic, relations and known functions, or exceeds the limits.
    SymvibTypeError
        For a ``text``, ``symbols`` or ``coordinate`` of the wrong type.

    Notes
    -----
    Names are symbols, as engineers use them: ``e`` (eccentricity), ``E``,
    ``I``, ``S``, ``N``, ``Q``, ``O``, ``beta``, ``gamma``, ``lambda``, ``zeta``,
    ``omega_n``. ``pi`` is π; Euler's number is written ``exp(...)`` -- in
    LaTeX also ``e^{...}`` and ``\mathrm{e}``, the textbook notation SymPy's
    printer uses, while a bare ``e`` stays a symbol. ``t``, ``s``, ``zeta``,
    ``omega_n``, ``omega_d``, ``omega`` and ``r`` are :mod:`symvib.symbols`'
    (time real, ζ nonnegative, frequencies positive) unless ``symbols`` says
    otherwise; other names are plain symbols. Floats are exact rationals of
    their decimal text (``0.1`` is ``1/10``).

    Implicit multiplication: in plain text a run of letters and digits is one
    name (``omega_n``, ``mg`` is the symbol ``mg``), and ``2x``, ``2 m``,
    ``k x``, ``2(x + 1)``, ``(a + b)(c + d)``, ``sin(x) cos(x)`` and, for a
    single-letter or Greek name, ``m(g + a)`` are products. In LaTeX every
    letter is a symbol (``kx`` is k·x) except commands, ``\mathrm{...}`` and the
    function names ``sin``, ``cos``, ... written without a backslash.

    Examples
    --------
    >>> parse("m*x'' + c*x' + k*x = 0")
    Eq(c*Derivative(x(t), t) + k*x(t) + m*Derivative(x(t), (t, 2)), 0)
    >>> parse(r"m\ddot{x} + c\dot{x} + kx = 0") == parse("m x'' + c x' + k x = 0")
    True
    >>> parse(r"\omega_n = \sqrt{\frac{k}{m}}")
    Eq(omega_n, sqrt(k/m))
    >>> parse("0.1*e + E*I + 2lambda")
    E*I + e/10 + 2*lambda
    >>> parse(r"X e^{-\zeta\omega_n t}", symbols={"X": sp.Symbol("X", positive=True)})
    X*exp(-omega_n*t*zeta)
    >>> parse("__import__('os').system('ls')")
    Traceback (most recent call last):
    ...
    symvib.errors.ParseError: the name '__import__' is not allowed: names are letters and digits with optional _subscripts, like omega_n or F_0
    """
    if not isinstance(text, str):
        raise SymvibTypeError(f"text must be a string, got {type(text).__name__} {text!r}")
    limits = Limits() if limits is None else limits
    if not isinstance(limits, Limits):
        raise SymvibTypeError(f"limits must be a symvib.parsing.Limits, got {limits!r}")
    if len(text) > limits.length:
        raise ParseError(f"the text is {len(text)} characters long; at most {limits.length} "
                         "are accepted")
    table, coordinates, time = _symbol_table(symbols, coordinate)
    if imaginary_unit is not None and not NAME.match(imaginary_unit):
        raise SymvibTypeError(f"imaginary_unit must be a name like 'i' or 'j', "
                              f"got {imaginary_unit!r}")
    if latex is None:
        latex = any(mark in text for mark in "\\{}$")
    with _boundary(text):
        tree = _latex_tree(text, limits) if latex else _text_tree(text, limits)
        _check_tree(tree, limits)
        builder = _Builder(table, coordinates, time, imaginary_unit, limits)
        builder.infer_coordinates(tree)
        result = builder.build_root(tree.body)
        _check_result(result, limits)
    return result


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


# --------------------------------------------------------------------------- options

def _symbol_table(symbols, coordinate):
    """Return (name -> Symbol, name -> coordinate x(t), time symbol) from the options."""
    table: dict[str, sp.Symbol] = {}
    coordinates: dict[str, sp.Basic] = {}
    if symbols is None:
        items = []
    elif isinstance(symbols, Mapping):
        items = list(symbols.items())
    elif isinstance(symbols, (str, bytes)) or not isinstance(symbols, Iterable):
        raise SymvibTypeError("symbols must be a mapping from names to SymPy symbols or an "
                              f"iterable of symbols, got {type(symbols).__name__} {symbols!r}")
    else:            # keyed by their own names; names nobody can type are left out
        items = [(name, value) for value in symbols
                 if NAME.match(name := _own_name(value))]
    for name, value in items:
        if not isinstance(name, str) or not NAME.match(name):
            raise SymvibTypeError(f"symbols: {name!r} is not a name like omega_n or F_0")
        if isinstance(value, sp.Symbol):
            table[name] = value
        elif _is_applied(value):
            coordinates[name] = value
        else:
            raise SymvibTypeError(f"symbols[{name!r}] must be a SymPy Symbol or a coordinate "
                                  f"like x(t), got {type(value).__name__} {value!r}")
    time = table.get("t")
    if time is None:
        args = {value.args[0] for value in coordinates.values()}
        time = args.pop() if len(args) == 1 and isinstance(next(iter(args)), sp.Symbol) else t
    if coordinate is not None:
        wanted = [coordinate] if isinstance(coordinate, (str, sp.Basic)) else coordinate
        if not isinstance(wanted, Iterable):
            raise SymvibTypeError("coordinate must be a name, a coordinate like x(t), or an "
                                  f"iterable of them, got {coordinate!r}")
        for value in wanted:
            if isinstance(value, str) and NAME.match(value):
                coordinates[value] = sp.Function(value)(time)
            elif _is_applied(value):
                coordinates[value.func.__name__] = value
            else:
                raise SymvibTypeError(f"coordinate must be a name like 'x' or a coordinate "
                                      f"like x(t), got {value!r}")
    return table, coordinates, time


def _is_applied(value) -> bool:
    return isinstance(value, sp.core.function.AppliedUndef) and len(value.args) == 1


def _own_name(value) -> str:
    if isinstance(value, sp.Symbol):
        return value.name
    if _is_applied(value):
        return value.func.__name__
    raise SymvibTypeError("symbols must hold SymPy symbols or coordinates like x(t), got "
                          f"{type(value).__name__} {value!r}")


# --------------------------------------------------------------------------- plain text

_TEXT_TOKEN = re.compile(r"""
    (?P<ws>\s+)
  | (?P<number>(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<name>[^\W\d]\w*)
  | (?P<op>\*\*|//|==|!=|<=|>=|:=|<<|>>|->|.)
""", re.VERBOSE | re.DOTALL)
_TEXT_REFUSED = {
    "'": "string literals are not allowed (a prime ' must follow a name, as in x'')",
    '"': "string literals are not allowed",
    "#": "comments (#) are not allowed",
    ";": "';' is not allowed: give one formula",
    ":": "lambda expressions, slices and dicts (':') are not allowed",
    "!": "factorials (!) are not supported",
    "\\": "backslashes are not allowed in plain text (is this LaTeX? pass latex=True)",
    "$": "'$' is not allowed in plain text (is this LaTeX? pass latex=True)",
    "`": "backticks are not allowed",
    "?": "'?' is not allowed",
    "->": "'->' is not allowed",
}
_TEXT_OPERATORS = {"+", "-", "*", "/", "**", "^", "=", "==", "!=", "<", "<=", ">", ">=", ",",
                   ".", "%", "@", "&", "|", "~", "//", ":=", "<<", ">>"}
_UNICODE = {"\u2212": "-", "\u00d7": "*", "\u00b7": "*", "\u22c5": "*", "\u00f7": "/",
            "\u00b2": "**2", "\u00b3": "**3", "\u2032": "'", "\u2033": "''"}
_UNICODE_GREEK = {
    "\u03b1": "alpha", "\u03b2": "beta", "\u03b3": "gamma", "\u03b4": "delta",
    "\u03b5": "epsilon", "\u03b6": "zeta", "\u03b7": "eta", "\u03b8": "theta",
    "\u03ba": "kappa", "\u03bb": "lambda", "\u03bc": "mu", "\u03bd": "nu", "\u03be": "xi",
    "\u03c0": "pi", "\u03c1": "rho", "\u03c3": "sigma", "\u03c4": "tau", "\u03c6": "phi",
    "\u03d5": "phi", "\u03c7": "chi", "\u03c8": "psi", "\u03c9": "omega", "\u0394": "Delta",
    "\u03a9": "Omega", "\u03a6": "Phi", "\u0398": "Theta",
}


def _text_tree(text: str, limits: Limits) -> ast.Expression:
    """Tokenize plain text, make its implicit products explicit, and ast.parse it."""
    source = _text_source(text, limits)
    try:
        tree = ast.parse(source, mode="eval")
    except SyntaxError as error:
        where = f" near {source[max(0, (error.offset or 1) - 6):(error.offset or 1) + 5]!r}"
        raise ParseError(f"cannot read {text!r} as a formula: {error.msg}{where}") from None
    except (RecursionError, MemoryError, ValueError, OverflowError):
        raise ParseError(f"cannot read {text!r} as a formula: it is too complex") from None
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant):
            node.literal = ast.get_source_segment(source, node)
    return tree


def _text_source(text: str, limits: Limits) -> str:
    """Return Python source for ``text``: ``^`` as ``**``, ``=`` as ``==``, products explicit."""
    for char, replacement in _UNICODE.items():
        text = text.replace(char, replacement)
    for char, name in _UNICODE_GREEK.items():
        text = re.sub(char + r"(_?)", lambda m, name=name: f" {name}{m.group(1) or ' '}", text)
    out: list[str] = []
    previous = None          # kind of the last emitted token: "operand", "name", "number", ...
    depth = 0
    position = 0
    spaced = False
    for match in _TEXT_TOKEN.finditer(text):
        kind, value, position = match.lastgroup, match.group(), match.start()
        if kind == "ws":
            spaced = True
            continue
        if len(out) > limits.tokens:
            raise ParseError(f"the text has more than {limits.tokens} tokens; it is too long")
        if kind == "number":
            _check_literal(value, limits)
            if previous in ("name", "operand"):
                out.append("*")
            out.append(value)
            previous = "number"
        elif kind == "name":
            if keyword.iskeyword(value) and value != "lambda":
                out.append(value)          # keeps Python's meaning; the whitelist names it
                previous = "keyword"
                spaced = False
                continue
            if not NAME.match(value):
                raise ParseError(f"the name {value!r} is not allowed: names are letters and "
                                 "digits with optional _subscripts, like omega_n or F_0")
            if len(value) > limits.name_length:
                raise ParseError(f"the name {value[:20]!r}... is longer than "
                                 f"{limits.name_length} characters")
            if previous in ("name", "number", "operand"):
                out.append("*")
            out.append(value + _KEYWORD if value == "lambda" else value)
            previous = "name"
        elif value == "'" and previous == "name" and not spaced:
            base = out[-1].removesuffix(_KEYWORD)
            order = 1
            if _PRIME in base:
                base, order = base.split(_PRIME)[0], int(base.split(_PRIME)[1]) + 1
            out[-1] = f"{base}{_PRIME}{order}"
        elif value in _TEXT_REFUSED:
            raise ParseError(f"{_TEXT_REFUSED[value]} (at position {position})")
        elif value in "([{":
            depth += 1
            if depth > limits.nesting:
                raise ParseError(f"brackets are nested more than {limits.nesting} deep")
            if value == "(" and previous in ("number", "operand"):
                out.append("*")
            out.append(value)
            previous = "open"
        elif value in ")]}":
            depth -= 1
            out.append(value)
            previous = "operand" if value == ")" else "close"
        elif value in _TEXT_OPERATORS:
            out.append({"^": "**", "=": "=="}.get(value, value))
            previous = "operator"
        else:
            raise ParseError(f"unexpected character {value!r} at position {position}")
        spaced = False
    return " ".join(out)


def _check_literal(text: str, limits: Limits) -> None:
    mantissa, _, exponent = text.lower().partition("e")
    digits = len(mantissa.replace(".", "").lstrip("0"))
    if digits > limits.digits:
        raise ParseError(f"the number {text[:20]}... has {digits} digits; at most "
                         f"{limits.digits} are accepted")
    if exponent and (len(exponent) > 6 or abs(int(exponent)) > limits.decimal_exponent):
        raise ParseError(f"the number {text[:30]} has a decimal exponent beyond "
                         f"±{limits.decimal_exponent}")


# --------------------------------------------------------------------------- LaTeX

class _Tok(NamedTuple):
    kind: str     # "num", "letter", "cmd", "text", "func", "op", "end"
    value: str
    pos: int


_LATEX_TOKEN = re.compile(r"""
    (?P<ws>\s+)
  | (?P<text>\\(?:mathrm|mathit|text|textrm|textit|operatorname|mathbf|boldsymbol|mathsf)
        \s*\{(?P<content>[^{}]*(?:\{[^{}]*\}[^{}]*)*)\})
  | (?P<cmd>\\[a-zA-Z]+)
  | (?P<sym>\\[^a-zA-Z])
  | (?P<num>\d+(?:\.\d+)?|\.\d+)
  | (?P<word>[a-zA-Z]+)
  | (?P<op>.)
""", re.VERBOSE | re.DOTALL)
_LATEX_DROPPED = {
    "left", "right", "big", "Big", "bigg", "Bigg", "bigl", "bigr", "Bigl", "Bigr", "biggl",
    "biggr", "Biggl", "Biggr", "bigm", "Bigm", "quad", "qquad", "displaystyle",
    "textstyle", "limits", "nolimits", "thinspace", "medspace", "thickspace", "negthinspace",
}
_LATEX_OPS = {"cdot": "*", "times": "*", "ast": "*", "div": "/", "ne": "!=", "neq": "!=",
              "le": "<=", "leq": "<=", "leqslant": "<=", "ge": ">=", "geq": ">=",
              "geqslant": ">=", "lt": "<", "gt": ">", "lvert": "left|", "rvert": "right|", "vert": "|",
              "lbrace": "(", "rbrace": ")", "prime": "'"}
_LATEX_FUNCTIONS = {
    "sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "coth", "exp", "log",
    "ln", "arcsin", "arccos", "arctan", "arccot", "arsinh", "arcosh", "artanh", "sgn",
}
_LATEX_WORDS = {"sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "exp", "log",
                "ln", "sqrt", "asin", "acos", "atan", "arcsin", "arccos", "arctan"}
_ACCENTS = {"dot": 1, "ddot": 2, "dddot": 3, "hat": "hat", "bar": "bar", "tilde": "tilde",
            "overline": "bar", "widehat": "hat", "widetilde": "tilde"}
_LATEX_REFUSED = {
    "int": "integrals are not supported", "iint": "integrals are not supported",
    "oint": "integrals are not supported", "sum": "sums (\\sum) are not supported",
    "prod": "products (\\prod) are not supported", "lim": "limits (\\lim) are not supported",
    "infty": "infinity (\\infty) is not a value symvib accepts",
    "binom": "binomial coefficients are not supported",
    "partial": "partial derivatives are not supported; write \\frac{d}{dt}",
    "begin": "LaTeX environments (\\begin{...}) are not supported: give one formula",
    "end": "LaTeX environments (\\end{...}) are not supported: give one formula",
    "max": "\\max is not supported", "min": "\\min is not supported",
    "pm": "\\pm gives two values: write the two cases separately",
    "mp": "\\mp gives two values: write the two cases separately",
    "approx": "\\approx is not a relation symvib checks: write =",
    "equiv": "\\equiv is not a relation symvib checks: write =",
    "to": "limits (\\to) are not supported", "det": "determinants are not supported",
    "nabla": "\\nabla is not supported", "cdots": "'...' is not a formula",
    "ldots": "'...' is not a formula", "dots": "'...' is not a formula",
}


def _latex_tokens(text: str, limits: Limits) -> list[_Tok]:
    """Split LaTeX into tokens, dropping spacing and sizing, bounding count and nesting."""
    text = text.strip()
    for opening, closing in (("$$", "$$"), ("$", "$"), ("\\[", "\\]"), ("\\(", "\\)")):
        if text.startswith(opening) and text.endswith(closing) and len(text) >= 2 * len(opening):
            text = text[len(opening):len(text) - len(closing)].strip()
            break
    text = text.rstrip(".,;").rstrip()
    for char, name in _UNICODE_GREEK.items():
        text = text.replace(char, f"\\{name} ")
    for char, replacement in _UNICODE.items():
        text = text.replace(char, replacement.replace("**", "^"))
    tokens: list[_Tok] = []
    depth = 0
    drop_dot = False
    side = None          # "left" or "right" just before: \left| opens, \right| closes
    for match in _LATEX_TOKEN.finditer(text):
        kind, value, pos = match.lastgroup, match.group(), match.start()
        if len(tokens) > limits.tokens:
            raise ParseError(f"the text has more than {limits.tokens} tokens; it is too long")
        if kind == "ws":
            continue
        if drop_dot and value == ".":
            drop_dot = side = None
            continue
        drop_dot = False
        sized, side, count = side, None, len(tokens)
        if kind == "text":
            tokens.append(_Tok("text", re.sub(r"[{}\s]", "", match.group("content")), pos))
        elif kind == "cmd":
            name = value[1:]
            if name in _LATEX_DROPPED:
                drop_dot = name in ("left", "right") or name.startswith(("big", "Big"))
                side = name if name in ("left", "right") else None
            elif name in _LATEX_OPS:
                tokens.append(_Tok("op", _LATEX_OPS[name], pos))
            elif name in _LATEX_REFUSED:
                raise ParseError(f"{_LATEX_REFUSED[name]} (at position {pos})")
            else:
                tokens.append(_Tok("cmd", name, pos))
        elif kind == "sym":
            if value in ("\\{", "\\}"):
                tokens.append(_Tok("op", "(" if value == "\\{" else ")", pos))
            elif value == "\\\\":
                raise ParseError(f"line breaks (\\\\) are not allowed: give one formula "
                                 f"(at position {pos})")
            elif value not in ("\\,", "\\:", "\\;", "\\!", "\\ ", "\\>"):
                raise ParseError(f"unexpected LaTeX {value!r} at position {pos}")
        elif kind == "num":
            _check_literal(value, limits)
            tokens.append(_Tok("num", value, pos))
        elif kind == "word":
            if value in _LATEX_WORDS:
                tokens.append(_Tok("func", value, pos))
            elif value == "pi":
                tokens.append(_Tok("cmd", "pi", pos))
            else:
                tokens.extend(_Tok("letter", letter, pos + i) for i, letter in enumerate(value))
        elif value in "~&":
            continue
        elif value in "\"`":
            raise ParseError(f"string literals are not allowed (at position {pos})")
        elif value in "+-*/^_{}()[]|,=<>!'":
            if value in "([{":
                depth += 1
                if depth > limits.nesting:
                    raise ParseError(f"brackets are nested more than {limits.nesting} deep")
            elif value in ")]}":
                depth -= 1
            tokens.append(_Tok("op", value, pos))
        else:
            raise ParseError(f"unexpected character {value!r} at position {pos}")
        if sized and len(tokens) == count + 1 and tokens[-1][:2] == ("op", "|"):
            tokens[-1] = _Tok("op", f"{sized}|", tokens[-1].pos)     # nests: |\left|x\right||
    return _merge_relations(tokens) + [_Tok("end", "", len(text))]


def _merge_relations(tokens: list[_Tok]) -> list[_Tok]:
    """Join ``<`` ``=`` into ``<=`` (and ``>=``, ``!=``) as typed in plain LaTeX."""
    merged: list[_Tok] = []
    for tok in tokens:
        if (tok.kind == "op" and tok.value == "=" and merged and merged[-1].kind == "op"
                and merged[-1].value in ("<", ">", "!")):
            merged[-1] = _Tok("op", merged[-1].value + "=", merged[-1].pos)
        else:
            merged.append(tok)
    return merged


def _latex_tree(text: str, limits: Limits) -> ast.Expression:
    return ast.Expression(body=_LatexParser(_latex_tokens(text, limits), limits).parse())


class _Backtrack(Exception):
    """Internal: the tokens are not a Leibniz derivative; read them as a fraction."""


def _number(literal: str) -> ast.Constant:
    node = ast.Constant(value=0)
    node.literal = literal
    return node


def _call(name: str, *args: ast.AST) -> ast.Call:
    return ast.Call(func=ast.Name(id=name, ctx=ast.Load()), args=list(args), keywords=[])


def _binop(left: ast.AST, op: ast.operator, right: ast.AST) -> ast.BinOp:
    return ast.BinOp(left=left, op=op, right=right)


class _LatexParser:
    """Recursive descent over LaTeX tokens, producing a Python ``ast`` expression.

    Grammar (``*`` is implicit or explicit multiplication)::

        list     := relation ("," relation)*
        relation := expr (relop expr)?
        expr     := ("+"|"-")? term (("+"|"-") term)*
        term     := factor (("*"|"/")? factor)*
        factor   := primary ("^" script)?
        primary  := number | name [call] | group | \\frac | \\sqrt | |expr| | function
    """

    def __init__(self, tokens: list[_Tok], limits: Limits) -> None:
        self.tokens = tokens
        self.i = 0
        self.depth = 0
        self.in_abs = 0
        self.limits = limits

    # tokens
    def peek(self, ahead: int = 0) -> _Tok:
        return self.tokens[min(self.i + ahead, len(self.tokens) - 1)]

    def take(self) -> _Tok:
        tok = self.peek()
        self.i += 1
        return tok

    def at(self, value: str, kind: str = "op") -> bool:
        tok = self.peek()
        return tok.kind == kind and tok.value == value

    def expect(self, value: str) -> None:
        if not self.at(value):
            self.fail(f"expected '{value}'")
        self.i += 1

    def fail(self, message: str, tok: _Tok | None = None):
        tok = tok or self.peek()
        found = "the end" if tok.kind == "end" else repr(("\\" if tok.kind == "cmd" else "")
                                                         + tok.value)
        raise ParseError(f"cannot read the LaTeX: {message}, found {found} at position {tok.pos}")

    def take_digit(self) -> ast.Constant:
        """Take one digit of a number token (``x^23`` is x²·3, ``\\frac12`` is 1/2)."""
        tok = self.take()
        if len(tok.value) > 1:
            self.i -= 1
            self.tokens[self.i] = _Tok("num", tok.value[1:], tok.pos + 1)
        return _number(tok.value[0])

    # grammar
    def parse(self) -> ast.AST:
        items = self.parse_list()
        if self.peek().kind != "end":
            self.fail("unexpected token")
        return items[0] if len(items) == 1 else ast.Tuple(elts=items, ctx=ast.Load())

    def parse_list(self) -> list[ast.AST]:
        items = [self.parse_relation()]
        while self.at(","):
            self.take()
            items.append(self.parse_relation())
        return items

    def parse_relation(self) -> ast.AST:
        left = self.parse_expr()
        ops = {"=": ast.Eq, "!=": ast.NotEq, "<": ast.Lt, "<=": ast.LtE, ">": ast.Gt,
               ">=": ast.GtE}
        tok = self.peek()
        if tok.kind != "op" or tok.value not in ops:
            return left
        self.take()
        right = self.parse_expr()
        if self.peek().kind == "op" and self.peek().value in ops:
            self.fail("chained relations like a = b = c are not supported")
        return ast.Compare(left=left, ops=[ops[tok.value]()], comparators=[right])

    def parse_expr(self) -> ast.AST:
        self.depth += 1
        if self.depth > self.limits.nesting:
            raise ParseError(f"the formula is nested more than {self.limits.nesting} deep")
        negative = False
        while self.peek().kind == "op" and self.peek().value in "+-":
            negative ^= self.take().value == "-"
        node = self.parse_term()
        if negative:
            node = ast.UnaryOp(op=ast.USub(), operand=node)
        while self.peek().kind == "op" and self.peek().value in "+-":
            op = ast.Add() if self.take().value == "+" else ast.Sub()
            negative = False                      # a - -b, a + -b, as plain text reads them
            while self.peek().kind == "op" and self.peek().value in "+-":
                negative ^= self.take().value == "-"
            term = self.parse_term()
            node = _binop(node, op, ast.UnaryOp(op=ast.USub(), operand=term) if negative
                          else term)
        self.depth -= 1
        return node

    def parse_term(self) -> ast.AST:
        node = self.parse_factor()
        while True:
            if self.at("*") or self.at("/"):
                op = ast.Mult() if self.take().value == "*" else ast.Div()
                node = _binop(node, op, self.parse_signed_factor())
            elif self.starts_factor():
                node = _binop(node, ast.Mult(), self.parse_factor())
            else:
                return node

    def parse_signed_factor(self) -> ast.AST:
        negative = False
        while self.peek().kind == "op" and self.peek().value in "+-":
            negative ^= self.take().value == "-"
        node = self.parse_factor()
        return ast.UnaryOp(op=ast.USub(), operand=node) if negative else node

    def starts_factor(self, functions: bool = True) -> bool:
        tok = self.peek()
        if tok.kind in ("num", "letter"):
            return True
        if tok.kind == "func":
            return functions
        if tok.kind == "text":
            return functions or _text_function(tok.value) is None
        if tok.kind == "cmd":
            if tok.value in _LATEX_FUNCTIONS:
                return functions
            return True
        if tok.kind == "op":
            return tok.value in ("(", "[", "{", "left|") or (tok.value == "|" and not self.in_abs)
        return False

    def parse_factor(self) -> ast.AST:
        start = self.peek()
        base = self.parse_primary()
        if self.at("!"):
            self.fail("factorials (!) are not supported")
        if not self.at("^"):
            return base
        self.take()
        exponent = self.parse_script()
        if self.at("^"):
            self.fail("double superscript: write x^{a b} or {x^{a}}^{b}")
        euler = (start.kind == "letter" and start.value == "e"
                 and isinstance(base, ast.Name) and base.id == "e")
        if euler or (start.kind == "text" and start.value == "e"):
            return _call("exp", exponent)
        if isinstance(base, ast.Name) and self.at("{") and self.peek(1).kind == "op" \
                and self.peek(1).value == "(":             # SymPy prints x(t)**2 as
            save = self.i                                  # x^{2}{\left(t \right)}
            self.take()
            args = self.parse_arguments()
            if self.at("}"):
                self.take()
                base = ast.Call(func=base, args=args, keywords=[])
            else:
                self.i = save
        return _binop(base, ast.Pow(), exponent)

    def parse_script(self) -> ast.AST:
        """The argument of ``^`` or of ``\\frac``: a braced group or a single token."""
        tok = self.peek()
        if self.at("{"):
            self.take()
            node = self.parse_expr()
            self.expect("}")
            return node
        if tok.kind == "num":
            return self.take_digit()
        if tok.kind == "letter" or (tok.kind == "cmd" and (tok.value in _GREEK
                                                           or tok.value in _VAR_GREEK)):
            return self.parse_name()
        self.fail("write a power or fraction argument in braces, as x^{-1}")

    def parse_primary(self) -> ast.AST:
        tok = self.peek()
        if tok.kind == "num":
            self.take()
            return _number(tok.value)
        if tok.kind == "op":
            closing = {"(": ")", "[": "]", "{": "}"}.get(tok.value)
            if closing:
                return self.parse_group(closing)
            if tok.value == "left|":
                self.take()
                outer, self.in_abs = self.in_abs, 0
                node = self.parse_expr()
                self.in_abs = outer
                self.expect("right|")
                return _call("Abs", node)
            if tok.value == "|" and not self.in_abs:
                self.take()
                self.in_abs += 1
                node = self.parse_expr()
                self.in_abs -= 1
                self.expect("|")
                return _call("Abs", node)
            if tok.value == "'":
                self.fail("a prime ' must follow a name, as in x''")
            if tok.value == "_":
                self.fail("a subscript must follow a name, as in x_{0}")
            self.fail("unexpected operator")
        if tok.kind == "func":
            self.take()
            return self.parse_function(tok.value)
        if tok.kind == "text":
            function = _text_function(tok.value)
            if self.peek(1).kind == "op" and self.peek(1).value == "_":
                save = self.i                   # SymPy prints atan2 as \operatorname{atan}_{2}
                self.i += 2
                function = _text_function(f"{tok.value}_{self.parse_subscript()}")
                self.i = save if function is None else self.i - 1
            if function:
                self.take()
                return self.parse_function(function)
            if tok.value == "e":
                self.take()
                return _call("exp", _number("1"))
            if tok.value == "i":
                self.take()
                return ast.Name(id=_IMAGINARY, ctx=ast.Load())
            return self.parse_named()
        if tok.kind == "cmd":
            name = tok.value
            if name in ("frac", "dfrac", "tfrac"):
                return self.parse_frac()
            if name == "sqrt":
                return self.parse_sqrt()
            if name in _LATEX_FUNCTIONS:
                self.take()
                return self.parse_function(name)
            if name == "pi":
                self.take()
                return ast.Name(id="pi", ctx=ast.Load())
            if name in _GREEK or name in _VAR_GREEK or name in _ACCENTS:
                return self.parse_named()
            self.fail(f"unknown LaTeX command \\{name}")
        if tok.kind == "letter":
            return self.parse_named()
        self.fail("expected a number, a name or a bracket")

    def parse_group(self, closing: str) -> ast.AST:
        self.take()
        items = self.parse_list()
        self.expect(closing)
        return items[0] if len(items) == 1 else ast.Tuple(elts=items, ctx=ast.Load())

    def parse_named(self) -> ast.AST:
        """A name, and its arguments when a parenthesis follows: x(t), \\dot{x}(0), f(a, b)."""
        name = self.parse_name()
        if self.at("("):
            return ast.Call(func=name, args=self.parse_arguments(), keywords=[])
        if self.at("{") and self.peek(1).kind == "op" and self.peek(1).value == "(":
            save = self.i
            self.take()
            args = self.parse_arguments()
            if self.at("}"):                # SymPy prints x(t) as x{\left(t \right)}
                self.take()
                return ast.Call(func=name, args=args, keywords=[])
            self.i = save
        return name

    def parse_arguments(self) -> list[ast.AST]:
        node = self.parse_group(")" if self.at("(") else "}")
        return list(node.elts) if isinstance(node, ast.Tuple) else [node]

    def parse_name(self) -> ast.Name:
        """A symbol: letter or Greek letter, accents, subscript and primes -> ast.Name."""
        tok = self.take()
        accent = None
        if tok.kind == "cmd" and tok.value in _ACCENTS:
            accent = _ACCENTS[tok.value]
            if self.at("{"):
                self.take()
                inner = self.parse_name_base(self.take())
                self.expect("}")
            else:
                inner = self.parse_name_base(self.take())
            base = inner
        else:
            base = self.parse_name_base(tok)
        primes = self.parse_primes()
        subscript = None
        if self.at("_"):
            self.take()
            subscript = self.parse_subscript()
            primes += self.parse_primes()
        order = primes
        if isinstance(accent, int) and subscript is None:
            order += accent
        elif accent is not None:
            base += {1: "dot", 2: "ddot", 3: "dddot"}.get(accent, accent)
        name = base if subscript is None else f"{base}_{subscript}"
        return ast.Name(id=f"{name}{_PRIME}{order}" if order else name, ctx=ast.Load())

    def parse_name_base(self, tok: _Tok) -> str:
        if tok.kind == "letter":
            return tok.value
        if tok.kind == "cmd" and tok.value in _GREEK:
            return tok.value
        if tok.kind == "cmd" and tok.value in _VAR_GREEK:
            return _VAR_GREEK[tok.value]
        if tok.kind == "text":
            return tok.value
        self.fail("expected a letter or a Greek letter", tok)

    def parse_primes(self) -> int:
        count = 0
        while True:
            if self.at("'"):
                self.take()
                count += 1
            elif (self.at("^") and self.peek(1).kind == "op" and self.peek(1).value == "{"
                  and self.peek(2).kind == "op" and self.peek(2).value == "'"):
                self.i += 2
                while self.at("'"):
                    self.take()
                    count += 1
                self.expect("}")
            elif self.at("^") and self.peek(1).kind == "op" and self.peek(1).value == "'":
                self.i += 1
            else:
                return count

    def parse_subscript(self) -> str:
        if self.peek().kind == "num":
            return self.take_digit().literal
        if not self.at("{"):
            return self.parse_name_base(self.take())
        self.take()
        parts = []
        while not self.at("}"):
            tok = self.take()
            if tok.kind in ("num", "letter", "text", "func") or (
                    tok.kind == "cmd" and (tok.value in _GREEK or tok.value in _VAR_GREEK)):
                parts.append(_VAR_GREEK.get(tok.value, tok.value))
            else:
                self.fail("a subscript may hold only letters and digits, as in x_{st}", tok)
        self.take()
        if not parts:
            self.fail("empty subscript")
        return "".join(parts)

    def parse_frac(self) -> ast.AST:
        self.take()
        save = self.i
        try:
            target, variable, order = self.parse_leibniz()
        except (_Backtrack, ParseError):
            self.i = save
        else:
            if target is None:              # the operator d/dt applied to what follows
                target = self.parse_factor()
            return _call("diff", target, variable, _number(str(order)))
        numerator = self.parse_script()
        denominator = self.parse_script()
        return _binop(numerator, ast.Div(), denominator)

    def at_differential(self) -> bool:
        tok = self.peek()
        return tok.value == "d" and tok.kind in ("letter", "text")

    def parse_leibniz(self) -> tuple[ast.AST | None, ast.Name, int]:
        """Read ``{d}{dt}`` or ``{d^{2}x}{dt^{2}}`` as (target, variable, order), or backtrack."""
        if not self.at("{"):
            raise _Backtrack
        self.take()
        if not self.at_differential():
            raise _Backtrack
        self.take()
        order = self.parse_order()
        target = None if self.at("}") else self.parse_name()
        self.expect("}")
        self.expect("{")
        if not self.at_differential():
            raise _Backtrack
        self.take()
        variable = self.parse_name()
        if self.parse_order() != order or not self.at("}"):
            raise _Backtrack
        self.take()
        return target, variable, order

    def parse_order(self) -> int:
        if not self.at("^"):
            return 1
        self.take()
        if self.at("{"):
            self.take()
            tok = self.take()
            self.expect("}")
        else:
            tok = self.take()
        if tok.kind != "num" or not tok.value.isdigit():
            raise _Backtrack
        return int(tok.value)

    def parse_sqrt(self) -> ast.AST:
        self.take()
        if self.at("["):
            self.take()
            index = self.parse_expr()
            self.expect("]")
            return _call("root", self.parse_script(), index)
        return _call("sqrt", self.parse_script())

    def parse_function(self, name: str) -> ast.AST:
        """``\\sin^{2} x``, ``\\sin^{-1}(x)``, ``\\log_{10} x``, ``\\sin{\\left(x \\right)}``."""
        name = {"arcsin": "asin", "arccos": "acos", "arctan": "atan", "arccot": "acot",
                "arsinh": "asinh", "arcosh": "acosh", "artanh": "atanh", "sgn": "sign"}.get(
            name, name)
        base = None
        if name == "log" and self.at("_"):
            self.take()
            base = self.parse_script()
        power = None
        if self.at("^"):
            self.take()
            power = self.parse_script()
        if power is not None and _is_minus_one(power) and name in _INVERSE:
            name, power = _INVERSE[name], None
        if self.at("(") or self.at("{"):
            args = self.parse_arguments()
        else:
            self.depth += 1
            if self.depth > self.limits.nesting:
                raise ParseError(f"the formula is nested more than {self.limits.nesting} deep")
            arg = self.parse_factor()
            while self.starts_factor(functions=False):
                arg = _binop(arg, ast.Mult(), self.parse_factor())
            self.depth -= 1
            args = [arg]
        node = _call(name, *args, *([base] if base is not None else []))
        return _binop(node, ast.Pow(), power) if power is not None else node


def _text_function(content: str) -> str | None:
    """The function an ``\\operatorname{...}``/``\\mathrm{...}`` names, if any."""
    name = content.replace("{", "").replace("}", "")
    return name if name in _FUNCTIONS else None


def _is_minus_one(node: ast.AST) -> bool:
    return (isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub)
            and isinstance(node.operand, ast.Constant)
            and getattr(node.operand, "literal", None) == "1")


# --------------------------------------------------------------------------- whitelist

_ALLOWED = (ast.Expression, ast.Constant, ast.Name, ast.Load, ast.UnaryOp, ast.UAdd,
            ast.USub, ast.BinOp, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.Compare,
            ast.Eq, ast.NotEq, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.Call, ast.Tuple)
_REFUSED_NODES = {
    ast.Attribute: "attribute access (.name) is not allowed",
    ast.Subscript: "subscripts ([...]) are not allowed; write x_0 for a subscripted name",
    ast.Slice: "slices are not allowed",
    ast.Lambda: "lambda expressions are not allowed",
    ast.ListComp: "comprehensions are not allowed",
    ast.SetComp: "comprehensions are not allowed",
    ast.DictComp: "comprehensions are not allowed",
    ast.GeneratorExp: "comprehensions (generator expressions) are not allowed",
    ast.comprehension: "comprehensions are not allowed",
    ast.Starred: "starred arguments (*args) are not allowed",
    ast.keyword: "keyword arguments (name=value) are not allowed",
    ast.NamedExpr: "assignment expressions (:=) are not allowed",
    ast.IfExp: "conditional expressions (if/else) are not allowed",
    ast.BoolOp: "logical operators (and/or) are not allowed",
    ast.Not: "logical operators (not) are not allowed",
    ast.JoinedStr: "f-strings are not allowed",
    ast.FormattedValue: "f-strings are not allowed",
    ast.List: "lists are not allowed",
    ast.Set: "sets are not allowed",
    ast.Dict: "dicts are not allowed",
    ast.Await: "await is not allowed",
    ast.Yield: "yield is not allowed",
    ast.YieldFrom: "yield is not allowed",
    ast.Invert: "bitwise operators (~) are not allowed",
    ast.BitAnd: "bitwise operators (&) are not allowed",
    ast.BitOr: "bitwise operators (|) are not allowed",
    ast.BitXor: "bitwise operators are not allowed",
    ast.LShift: "shift operators (<<) are not allowed",
    ast.RShift: "shift operators (>>) are not allowed",
    ast.Mod: "the remainder operator % is not supported",
    ast.FloorDiv: "floor division // is not supported",
    ast.MatMult: "the matrix product @ is not supported",
    ast.In: "membership tests (in) are not allowed",
    ast.NotIn: "membership tests (not in) are not allowed",
    ast.Is: "identity tests (is) are not allowed",
    ast.IsNot: "identity tests (is not) are not allowed",
}


def _check_tree(tree: ast.Expression, limits: Limits) -> None:
    """Refuse every node outside the whitelist; bound the node count and the depth."""
    stack = [(tree, 0)]
    count = 0
    while stack:
        node, depth = stack.pop()
        if not isinstance(node, (ast.expr_context, ast.operator, ast.unaryop, ast.cmpop)):
            count += 1
        if count > limits.nodes:
            raise ParseError(f"the formula has more than {limits.nodes} parts; it is too large")
        if depth > limits.depth:
            raise ParseError(f"the formula is nested more than {limits.depth} deep")
        if not isinstance(node, _ALLOWED):
            message = _REFUSED_NODES.get(type(node))
            raise ParseError(message or f"{type(node).__name__} is not allowed in a formula")
        if isinstance(node, ast.Constant):
            _check_constant(node)
        elif isinstance(node, ast.Call) and not isinstance(node.func, ast.Name):
            if isinstance(node.func, ast.Attribute):
                raise ParseError(_REFUSED_NODES[ast.Attribute])
            raise ParseError("only named functions like sin(x) can be called")
        elif isinstance(node, ast.Compare) and len(node.ops) > 1:
            raise ParseError("chained relations like a = b = c are not supported")
        for child in ast.iter_child_nodes(node):
            same_chain = (isinstance(node, ast.BinOp) and child is node.left
                          and isinstance(child, ast.BinOp) and _chain(child.op) == _chain(node.op))
            stack.append((child, depth if same_chain else depth + 1))


def _chain(op: ast.operator) -> str:
    return {ast.Add: "+", ast.Sub: "+", ast.Mult: "*", ast.Div: "*"}.get(type(op), "")


def _check_constant(node: ast.Constant) -> None:
    """Numbers only (the tokenizers refuse strings; ``2j`` reads as 2*j)."""
    value = node.value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParseError(f"{value!r} is not a number and not allowed in a formula")


# --------------------------------------------------------------------------- builder

class _Builder:
    """Build SymPy objects from a whitelisted tree, checking each power and number."""

    def __init__(self, table, coordinates, time, imaginary_unit, limits: Limits) -> None:
        self.table = table
        self.coordinates = dict(coordinates)
        self.time = time
        self.imaginary_unit = imaginary_unit
        self.limits = limits
        self.magnitudes = _Magnitudes(limits)
        self.deadline = thread_time() + limits.seconds

    # coordinates the text implies
    def infer_coordinates(self, tree: ast.Expression) -> None:
        """Make a coordinate of every name written x', \\dot{x}, x(t), x(0) or diff(x, t)."""
        names = set()
        implied = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Name):
                base, order = _decode(node.id)
                names.add(base)
                if order:
                    implied.add(base)
            elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                base, _ = _decode(node.func.id)
                args = node.args
                at_instant = len(args) == 1 and (_is_time(args[0], self.time)
                                                 or _is_numeral(args[0]))
                if at_instant and base not in _FUNCTIONS and base not in _SPECIAL:
                    implied.add(base)
                if base in ("diff", "Derivative") and args and isinstance(args[0], ast.Name):
                    if any(_is_time(arg, self.time) for arg in args[1:]) or len(args) == 1:
                        implied.add(_decode(args[0].id)[0])
        for name in names:
            for suffix, _ in _DOTS:
                stem = name[:-len(suffix)]
                if name.endswith(suffix) and stem in names and name not in self.table:
                    implied.add(stem)
                    break
        for base in implied - set(self.coordinates) - {self.time.name, "pi", self.imaginary_unit}:
            if _SYMBOL_LIKE.match(base) or base in self.table:
                self.coordinates[base] = sp.Function(base)(self.time)

    # nodes
    def build_root(self, node: ast.AST) -> sp.Basic:
        if isinstance(node, ast.Tuple):
            return sp.Tuple(*(self.build_relation(item) for item in node.elts))
        return self.build_relation(node)

    def build_relation(self, node: ast.AST) -> sp.Basic:
        if isinstance(node, ast.Compare):
            relation = _RELATIONS[type(node.ops[0])]
            return relation(self.expr(node.left), self.expr(node.comparators[0]),
                            evaluate=False)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and \
                node.func.id == "Eq":
            if len(node.args) != 2:
                raise ParseError(f"Eq takes 2 arguments (left and right side), got "
                                 f"{len(node.args)}")
            return sp.Eq(self.expr(node.args[0]), self.expr(node.args[1]), evaluate=False)
        return self.expr(node)

    def expr(self, node: ast.AST) -> sp.Expr:
        """Build an expression (not a relation or a tuple)."""
        if thread_time() > self.deadline:
            raise ParseError(f"building the formula took more than {self.limits.seconds} s "
                             "of CPU time; it is too large")
        if isinstance(node, (ast.Compare, ast.Tuple)) or (
                isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id == "Eq"):
            what = "a tuple (a, b)" if isinstance(node, ast.Tuple) else "a relation"
            raise ParseError(f"{what} cannot be part of an expression; relations and "
                             "tuples belong at the top level")
        if isinstance(node, ast.Constant):
            return self.number(node.literal)
        if isinstance(node, ast.Name):
            return self.name(node.id)
        if isinstance(node, ast.UnaryOp):
            value = self.expr(node.operand)
            return -value if isinstance(node.op, ast.USub) else value
        if isinstance(node, ast.BinOp):
            return self.binop(node)
        return self.call(node)          # the whitelist leaves nothing else

    def binop(self, node: ast.BinOp) -> sp.Expr:
        kind = _chain(node.op)
        if not kind:                                   # Pow
            if isinstance(node.left, ast.Call) and self.is_product(node.left):
                factor, group = node.left.func.id, node.left.args[0]    # m(g + a)^2
                return self.checked(self.name(factor)
                                    * self.power(self.expr(group), self.expr(node.right)))
            return self.power(self.expr(node.left), self.expr(node.right))
        operands = []
        while isinstance(node, ast.BinOp) and _chain(node.op) == kind:
            operands.append((node.op, node.right))
            node = node.left
        if kind == "*":          # a/(b c) is a b^-1 c^-1: no b*(c + d) distributed first
            operands = [pair for op, right in operands for pair in _factors(right, op)]
        result = [self.expr(node)]
        for op, right in reversed(operands):
            value = self.expr(right)
            if isinstance(op, ast.Sub):
                value = -value
            elif isinstance(op, ast.Div):
                value = self.power(value, sp.Integer(-1))
            result.append(value)
        built = self.checked(sp.Add(*result) if kind == "+" else sp.Mul(*result))
        self.magnitudes.value(built)       # sums and products never evaluate a sign
        return built

    def number(self, literal: str) -> sp.Rational:
        mantissa, _, exponent = literal.lower().partition("e")
        whole, _, fraction = mantissa.partition(".")
        value = sp.Rational(int(whole + fraction or "0"), 10 ** len(fraction))
        if exponent:
            value *= sp.Rational(10) ** int(exponent)
        self.magnitudes.literal(value, literal)
        return self.checked(value)

    def name(self, raw: str) -> sp.Expr:
        if raw == _IMAGINARY:
            return sp.I
        base, order = _decode(raw)
        self.check_name(base)
        if order:
            return self.derivative_of(base, order)
        if base in self.coordinates:
            return self.coordinates[base]
        if base in self.table:
            return self.table[base]
        for suffix, dots in _DOTS:
            stem = base[:-len(suffix)]
            if base.endswith(suffix) and stem in self.coordinates:
                return self.derivative_of(stem, dots)
        if base == "pi":
            return sp.pi
        if base == self.imaginary_unit:
            return sp.I
        if base in _FUNCTIONS or base in _SPECIAL:
            raise ParseError(f"{base} is a function: write {base}(...)")
        if base == self.time.name:
            return self.time
        return _DEFAULT_SYMBOLS.get(base) or sp.Symbol(base)

    def check_name(self, base: str) -> None:
        if not NAME.match(base):
            raise ParseError(f"the name {base!r} is not allowed: names are letters and digits "
                             "with optional _subscripts, like omega_n or F_0")
        if len(base) > self.limits.name_length:
            raise ParseError(f"the name {base[:20]!r}... is longer than "
                             f"{self.limits.name_length} characters")

    def derivative_of(self, base: str, order: int) -> sp.Expr:
        if order > self.limits.derivative_order:
            raise ParseError(f"a derivative of order {order} is beyond the "
                             f"{self.limits.derivative_order} accepted")
        if base not in self.coordinates:
            raise ParseError(f"{base} is not a coordinate, so {base}' has no meaning; pass "
                             f"coordinate={base!r}")
        return sp.Derivative(self.coordinates[base], (self.time, order))

    def power(self, base: sp.Expr, exponent: sp.Expr) -> sp.Expr:
        """``base**exponent``, refused before SymPy computes it when it would be huge."""
        _check_power(base, exponent, self.limits)
        self.magnitudes.apply(sp.Pow, (base, exponent))
        return self.checked(sp.Pow(base, exponent))

    def checked(self, value: sp.Expr) -> sp.Expr:
        """Refuse a built value whose exact numbers are too large to keep working with."""
        for part in (value, *value.args):
            if part.is_Rational and (part.p.bit_length() + part.q.bit_length()
                                     > self.limits.number_bits):
                raise ParseError(f"a number of more than {self.limits.number_bits} bits came "
                                 "out of the formula; it is too large")
        return value

    def call(self, node: ast.Call) -> sp.Expr:
        raw = node.func.id
        for arg in node.args:               # plain text reads f(x=1) as f(x == 1)
            if (isinstance(arg, ast.Compare) and isinstance(arg.ops[0], ast.Eq)
                    and isinstance(arg.left, ast.Name)):
                raise ParseError(f"keyword arguments (name=value) are not allowed, got "
                                 f"{_decode(arg.left.id)[0]}=... in {_decode(raw)[0]}(...)")
        base, order = _decode(raw)
        if base in ("diff", "Derivative") and not order:
            return self.derivative(node)
        if not order and base in _FUNCTIONS and base not in self.table:
            return self.function(base, [self.expr(arg) for arg in node.args])
        self.check_name(base)
        if base in self.coordinates or order:
            if len(node.args) != 1:
                raise ParseError(f"the coordinate {base} takes one argument, as in {base}(t); "
                                 f"got {len(node.args)}")
            value = self.name(raw)
            argument = self.expr(node.args[0])
            if argument == self.time:
                return value
            if argument.is_number or self.is_instant(argument):     # x(0), x'(t_1)
                return value.subs(self.time, argument)
            return self.checked(value * argument)                    # \ddot{x} (M - m)
        if self.is_product(node):
            return self.checked(self.name(raw) * self.expr(node.args[0]))   # m(g + a)
        known = ", ".join(sorted(set(_FUNCTIONS) | {"diff"}))
        raise ParseError(f"{base}() is not a known function; the known ones are {known}")

    def is_product(self, node: ast.Call) -> bool:
        """Whether a call ``m(g + a)`` is a product: a symbol's name, not a coordinate's."""
        base, order = _decode(node.func.id)
        return (not order and len(node.args) == 1 and base not in self.coordinates
                and base not in _SPECIAL and (base in self.table or (
                    base not in _FUNCTIONS and _SYMBOL_LIKE.match(base) is not None)))

    def is_instant(self, value: sp.Expr) -> bool:
        """Whether ``value`` names an instant, like t_0 or t_1."""
        return isinstance(value, sp.Symbol) and value.name.startswith(self.time.name + "_")

    def function(self, name: str, args: list[sp.Expr]) -> sp.Expr:
        fewest, most, function = _FUNCTIONS[name]
        if not fewest <= len(args) <= most:
            count = str(fewest) if fewest == most else f"{fewest} or {most}"
            raise ParseError(f"{name} takes {count} argument{'s' * (most > 1)}, got {len(args)}")
        if name == "sqrt":
            return self.power(args[0], sp.Rational(1, 2))
        if name == "root":
            index = args[1]
            if not index.is_Integer or index == 0:
                raise ParseError(f"the root index must be a nonzero integer, got {index}")
            return self.power(args[0], self.power(index, sp.Integer(-1)))
        self.magnitudes.apply(function, args)
        if function is sp.Abs:
            _check_real_part(args[0])
        return self.checked(function(*args))

    def derivative(self, node: ast.Call) -> sp.Expr:
        """diff(x, t), diff(x, t, 2), diff(x(t), t, t), Derivative(x(t), (t, 2))."""
        if not node.args:
            raise ParseError("diff needs what to differentiate, as in diff(x, t)")
        target = self.expr(node.args[0])
        variables: list[list] = []
        for arg in node.args[1:]:
            if isinstance(arg, ast.Tuple):
                if len(arg.elts) != 2:
                    raise ParseError("write a derivative's variable and order as (t, 2)")
                variables.append([self.variable(arg.elts[0]), self.order(arg.elts[1])])
            elif isinstance(arg, ast.Constant):
                if not variables:
                    raise ParseError("diff: an order must follow a variable, as in diff(x, t, 2)")
                variables[-1][1] += self.order(arg) - 1
            else:
                variables.append([self.variable(arg), 1])
        if not variables:
            variables = [[self.time, 1]]
        total = sum(count for _, count in variables)
        if total > self.limits.derivative_order:
            raise ParseError(f"a derivative of order {total} is beyond the "
                             f"{self.limits.derivative_order} accepted")
        if not isinstance(target, (sp.core.function.AppliedUndef, sp.Derivative)):
            size = sum(1 for _ in sp.preorder_traversal(target))
            if size ** total > self.limits.expanded_terms:
                raise ParseError(f"differentiating an expression of {size} parts {total} "
                                 "times would be too large; differentiate step by step")
        return self.checked(sp.diff(target, *(tuple(pair) for pair in variables)))

    def variable(self, node: ast.AST) -> sp.Symbol:
        value = self.expr(node)
        if not isinstance(value, sp.Symbol):
            raise ParseError(f"a derivative is taken with respect to a symbol, got {value}")
        return value

    def order(self, node: ast.AST) -> int:
        value = self.expr(node)
        if not value.is_Integer or value < 1:
            raise ParseError(f"a derivative's order must be a positive integer, got {value}")
        if value > self.limits.derivative_order:
            raise ParseError(f"a derivative of order {value} is beyond the "
                             f"{self.limits.derivative_order} accepted")
        return int(value)


def _decode(raw: str) -> tuple[str, int]:
    """``x__p2`` -> (``x``, 2); ``lambda__kw`` -> (``lambda``, 0); ``m`` -> (``m``, 0)."""
    match = _ALIAS.match(raw)
    return match.group("base"), int(match.group("order") or 0)


def _factors(node: ast.AST, op: ast.operator) -> list[tuple[ast.operator, ast.AST]]:
    """The factors of ``op node`` in a product, right to left: ``/ (b*c)`` is ``/ c, / b``."""
    if not (isinstance(node, ast.BinOp) and _chain(node.op) == "*"):
        return [(op, node)]
    inverse = isinstance(op, ast.Div)
    right_op = node.op if not inverse else (ast.Mult() if isinstance(node.op, ast.Div)
                                            else ast.Div())
    return _factors(node.right, right_op) + _factors(node.left, op)


def _is_numeral(node: ast.AST) -> bool:
    """Whether ``node`` is a number written with digits and arithmetic: 0, 1/2, -0.5."""
    return all(isinstance(part, (ast.Constant, ast.BinOp, ast.UnaryOp, ast.operator,
                                 ast.unaryop)) for part in ast.walk(node))


def _is_time(node: ast.AST, time: sp.Symbol) -> bool:
    return isinstance(node, ast.Name) and node.id == time.name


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
