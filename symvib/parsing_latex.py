"""The LaTeX front end of :func:`symvib.parsing.parse`: LaTeX to a Python ast tree.

``m\\ddot{x} + c\\dot{x} + kx = 0`` is tokenized with a linear scan that bounds
its size (:class:`~symvib.bounds.Limits`) and read by a small recursive-descent
parser (:class:`_LatexParser`) of the notation textbooks and SymPy's printer use:
``\\frac``, ``\\sqrt``, accents for derivatives, ``\\left( \\right)``, implicit
products, functions with and without a backslash. It produces the same kind of
tree as the plain-text reader (:mod:`symvib.parsing_text`), checked and built by
:mod:`symvib.parsing_tree`; nothing is evaluated while it reads.
"""

from __future__ import annotations

import ast
import re
from typing import NamedTuple

from .bounds import Limits
from .errors import ParseError
from .parsing_text import _UNICODE, _UNICODE_GREEK, _check_literal
from .parsing_tree import _FUNCTIONS, _GREEK, _IMAGINARY, _INVERSE, _PRIME, _VAR_GREEK

__all__ = []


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
