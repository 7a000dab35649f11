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
import re
from collections.abc import Iterable, Mapping
from typing import NamedTuple

import sympy as sp

# the bounds live in symvib.bounds; the names stay importable from here
from .bounds import (  # noqa: F401
    MODEL_NODES, MODEL_TERMS, Limits, _boundary, _check_growth, _check_power, _check_result,
    _Magnitudes, estimate_terms, guarded, require_bounded, require_terms,
)
from .errors import ParseError, SymvibTypeError
from .parsing_text import _UNICODE, _UNICODE_GREEK, _check_literal, _text_tree
# the vocabulary, the whitelist and the builder live in symvib.parsing_tree
from .parsing_tree import (  # noqa: F401
    _FUNCTIONS, _GREEK, _IMAGINARY, _INVERSE, _KEYWORD, _PRIME, _SPECIAL, _VAR_GREEK, NAME,
    _Builder, _check_tree,
)
from .symbols import t

__all__ = ["parse", "Limits"]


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


