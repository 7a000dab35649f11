"""The plain-text front end of :func:`symvib.parsing.parse`: text to a Python ast tree.

``m x'' + c x' + k x = 0`` is tokenized with a linear scan that bounds its size
(:class:`~symvib.bounds.Limits`), its implicit products are made explicit, ``^``
is read as a power and primes as derivatives (:data:`~symvib.parsing_tree._PRIME`),
and the result is read by :func:`ast.parse` in ``eval`` mode. Nothing is executed;
the tree is then checked and built by :mod:`symvib.parsing_tree`.
"""

from __future__ import annotations

import ast
import keyword
import re

from .bounds import Limits
from .errors import ParseError
from .parsing_tree import _KEYWORD, _PRIME, NAME

__all__ = []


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
