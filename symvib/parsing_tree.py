"""The formula tree: what a formula may name and call, the whitelist, and the builder.

Both front ends of :func:`symvib.parsing.parse` (plain text,
:mod:`symvib.parsing_text`; LaTeX, :mod:`symvib.parsing_latex`) produce a Python
:mod:`ast` tree in the vocabulary below: names (:data:`NAME`, the Greek letters),
the known functions, and the internal spellings of primes, keywords and the
imaginary unit. :func:`_check_tree` refuses every node of that tree outside the
whitelist, with a message naming it; :class:`_Builder` then builds the SymPy
objects directly from the tree, checking each power and number before SymPy
computes it (:mod:`symvib.bounds`).
"""

from __future__ import annotations

import ast
import re
from time import thread_time

import sympy as sp

from .bounds import Limits, _check_power, _check_real_part, _Magnitudes
from .errors import ParseError
from .symbols import omega, omega_d, omega_n, r, s, zeta

__all__ = ["NAME"]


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
