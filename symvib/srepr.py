"""Read SymPy's ``srepr`` text back, without ``eval``.

``sympy.srepr`` is the exact, lossless text of a SymPy object (the JSON form of
a derivation stores it); ``eval`` of it would run any code the text holds.
:func:`from_srepr` reads it with Python's ``ast`` and rebuilds only the SymPy
classes, functions, constants and assumptions named below, within the same
bounds as :func:`symvib.parse`.
"""

from __future__ import annotations

import ast
import re

import sympy as sp
from sympy.core.assumptions import _assume_defined
from sympy.functions.elementary.piecewise import ExprCondPair

from .bounds import (Limits, _boundary, _check_growth, _check_power, _check_real_part,
                     _Magnitudes)
from .errors import ParseError, SymvibTypeError
from .parsing_tree import NAME

__all__ = ["from_srepr"]


#: The SymPy classes and functions :func:`from_srepr` rebuilds; no other name is looked up.
_SREPR_CLASSES = {name: getattr(sp, name) for name in (
    "Symbol", "Function", "Integer", "Rational", "Float", "Add", "Mul", "Pow", "Tuple",
    "Derivative", "Integral", "Subs", "Piecewise", "And", "Or", "Not",
    "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "acot", "atan2",
    "sinh", "cosh", "tanh", "coth", "asinh", "acosh", "atanh", "exp", "log", "sqrt", "Abs",
    "sign", "re", "im", "arg", "conjugate", "Heaviside", "DiracDelta", "Max", "Min",
    "floor", "ceiling")}
_SREPR_CLASSES["ExprCondPair"] = ExprCondPair
#: Relations are rebuilt as written (``Eq(a, a)`` stays an equation, not ``True``).
_SREPR_RELATIONS = {"Equality": sp.Eq, "Unequality": sp.Ne, "StrictLessThan": sp.Lt,
                    "LessThan": sp.Le, "StrictGreaterThan": sp.Gt, "GreaterThan": sp.Ge}
_SREPR_CONSTANTS = {"pi": sp.pi, "E": sp.E, "I": sp.I, "oo": sp.oo, "zoo": sp.zoo,
                    "nan": sp.nan, "true": sp.true, "false": sp.false,
                    "EulerGamma": sp.EulerGamma}
#: Argument counts of the classes whose last positional parameter is ``evaluate``
#: (``Pow(b, e, False)`` would skip the power bound and hang later, on ``.doit()``).
_SREPR_ARITY = {"Pow": (2,), "sqrt": (1,)}
_SREPR_ASSUMPTIONS = frozenset(_assume_defined)
_SREPR_FLOAT = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?\Z")
#: Bounds on srepr text: it is far more verbose than the formula it stands for.
_SREPR_LENGTH = 500_000
_SREPR_NODES = 100_000
_SREPR_DEPTH = 150


def from_srepr(text: str, *, limits: Limits | None = None) -> sp.Basic:
    """Rebuild a SymPy object from its ``srepr`` text, without ``eval``.

    This reads back the ``srepr`` of :meth:`Derivation.to_json`. The text is
    parsed by :func:`ast.parse` and walked against a whitelist: calls of known
    SymPy classes and functions (``Symbol``, ``Integer``, ``Add``, ``sin``,
    ``Derivative``, ``Equality``, ...) with number and string arguments,
    ``Function('x')(...)``, assumption keywords such as ``positive=True``, and
    the constants ``pi``, ``E``, ``I``, ``oo``. Anything else -- attribute
    access, other names, lambdas, subscripts -- raises a :class:`ParseError`
    naming it; numbers, powers and derivative orders are bounded as in
    :func:`parse`, and every class is applied to estimates of its constant
    arguments before SymPy evaluates it, so ``Abs(sin(exp(Integer(10**7))))``
    is refused at once. ``Pow`` takes exactly two arguments: a third,
    ``evaluate=False``, would skip the bounds.

    Parameters
    ----------
    text : str
        What :func:`sympy.srepr` printed.
    limits : Limits, optional
        Bounds on numbers, exponents, names and derivative orders.

    Returns
    -------
    sympy.Basic
        An object equal to the one printed; relations keep both sides as printed.

    Raises
    ------
    ParseError
        For text outside the whitelist, or beyond the bounds.
    SymvibTypeError
        If ``text`` is not a string.

    Examples
    --------
    >>> from symvib import coordinate, t
    >>> k = sp.Symbol("k", positive=True)
    >>> relation = sp.Eq(coordinate("x").diff(t, 2), -k * coordinate("x"))
    >>> from_srepr(sp.srepr(relation)) == relation
    True
    >>> from_srepr("Symbol('k').__class__")
    Traceback (most recent call last):
    ...
    symvib.errors.ParseError: srepr text may not hold an attribute access (.__class__)
    """
    if not isinstance(text, str):
        raise SymvibTypeError(f"text must be a string, got {type(text).__name__} {text!r}")
    limits = Limits() if limits is None else limits
    if len(text) > _SREPR_LENGTH:
        raise ParseError(f"the srepr text is {len(text)} characters long; at most "
                         f"{_SREPR_LENGTH} are accepted")
    if text.count("(") > _SREPR_NODES:
        raise ParseError(f"the srepr text has more than {_SREPR_NODES} calls")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as error:
        raise ParseError(f"cannot read the srepr text: {error.msg}") from None
    except (RecursionError, MemoryError, ValueError, OverflowError):
        raise ParseError("cannot read the srepr text: it is too complex") from None
    count = 0
    stack = [(tree.body, 1)]
    while stack:
        node, depth = stack.pop()
        count += 1
        if count > _SREPR_NODES or depth > _SREPR_DEPTH:
            raise ParseError(f"the srepr text is too large or nested too deep (at most "
                             f"{_SREPR_NODES} parts, {_SREPR_DEPTH} levels)")
        stack.extend((child, depth + 1) for child in ast.iter_child_nodes(node))
    with _boundary(text):
        result = _SreprReader(limits).build(tree.body)
        _check_growth(result, limits, _SREPR_NODES)
    return result


class _SreprReader:
    """Build SymPy objects from a whitelisted srepr tree."""

    def __init__(self, limits: Limits) -> None:
        self.limits = limits
        self.magnitudes = _Magnitudes(limits)

    def refuse(self, what: str):
        raise ParseError(f"srepr text may not hold {what}")

    def build(self, node: ast.AST) -> sp.Basic:
        if isinstance(node, ast.Call):
            return self.call(node)
        if isinstance(node, ast.Name):
            if node.id not in _SREPR_CONSTANTS:
                self.refuse(f"the name {node.id!r}")
            return _SREPR_CONSTANTS[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            value = self.build(node.operand)
            return -value if isinstance(node.op, ast.USub) else value
        if isinstance(node, ast.Constant) and type(node.value) is int:
            return self.integer(node.value)
        if isinstance(node, ast.Attribute):
            self.refuse(f"an attribute access (.{node.attr})")
        if isinstance(node, ast.Constant):
            self.refuse(f"the literal {node.value!r} here")
        self.refuse(f"{type(node).__name__} (only calls of SymPy classes)")

    def integer(self, value: int) -> sp.Integer:
        if value.bit_length() > self.limits.number_bits:
            raise ParseError(f"an integer of more than {self.limits.number_bits} bits is too large")
        return self.number(sp.Integer(value))

    def number(self, value: sp.Number) -> sp.Number:
        self.magnitudes.literal(value, str(value))
        return value

    def int_argument(self, node: ast.AST) -> int:
        sign = 1
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            sign, node = -1, node.operand
        if not (isinstance(node, ast.Constant) and type(node.value) is int):
            self.refuse(f"{ast.unparse(node)[:40]!r} where an integer belongs")
        return int(self.integer(sign * node.value))

    def name_argument(self, node: ast.Call, what: str) -> str:
        if len(node.args) != 1 or not (isinstance(node.args[0], ast.Constant)
                                       and isinstance(node.args[0].value, str)):
            self.refuse(f"a {what} without a single name in quotes")
        name = node.args[0].value
        if not NAME.match(name) or len(name) > self.limits.name_length:
            raise ParseError(f"the name {name[:40]!r} is not allowed: names are letters and "
                             "digits with optional _subscripts, like omega_n or F_0")
        return name

    def assumptions(self, node: ast.Call) -> dict:
        found = {}
        for item in node.keywords:
            if item.arg not in _SREPR_ASSUMPTIONS or not (
                    isinstance(item.value, ast.Constant) and isinstance(item.value.value, bool)):
                self.refuse(f"the keyword {item.arg}=... (only assumptions such as positive=True)")
            found[item.arg] = item.value.value
        return found

    def call(self, node: ast.Call) -> sp.Basic:
        func = node.func
        if isinstance(func, ast.Call):            # Function('x')(Symbol('t'))
            if not (isinstance(func.func, ast.Name) and func.func.id == "Function"):
                self.refuse("a call of anything but Function('name')")
            function = sp.Function(self.name_argument(func, "Function"), **self.assumptions(func))
            if node.keywords:
                self.refuse("keywords in a function call")
            return function(*(self.build(arg) for arg in node.args))
        if not isinstance(func, ast.Name):
            return self.build(func)               # names the attribute access or the node
        name = func.id
        if name == "Symbol":
            return sp.Symbol(self.name_argument(node, "Symbol"), **self.assumptions(node))
        if name == "Function":
            self.refuse("Function('name') without its arguments")
        if name == "Float":
            return self.float(node)
        if node.keywords:
            self.refuse(f"keywords in {name}(...)")
        if name in ("Integer", "Rational"):
            numbers = [self.int_argument(arg) for arg in node.args]
            if not 1 <= len(numbers) <= 2 or (name == "Integer" and len(numbers) != 1):
                self.refuse(f"{name} with {len(numbers)} arguments")
            if len(numbers) == 2 and numbers[1] == 0:
                raise ParseError("Rational(p, 0) is not a number")
            return self.number(sp.Rational(*numbers))
        if name not in _SREPR_CLASSES and name not in _SREPR_RELATIONS:
            self.refuse(f"a call of {name!r} (not a SymPy class symvib reads back)")
        args = [self.build(arg) for arg in node.args]
        if name in _SREPR_RELATIONS:
            if len(args) != 2:
                self.refuse(f"{name} with {len(args)} sides")
            return _SREPR_RELATIONS[name](*args, evaluate=False)
        if len(args) not in _SREPR_ARITY.get(name, range(len(args) + 1)):
            self.refuse(f"{name} with {len(args)} arguments")   # Pow(b, e, False): unevaluated
        if name == "Pow":
            return self.power(*args)
        if name == "Derivative":
            order = sum(int(v[1]) if isinstance(v, sp.Tuple) and len(v) == 2
                        and v[1].is_Integer else 1 for v in args[1:])
            if order > self.limits.derivative_order:
                raise ParseError(f"a derivative of order {order} is beyond the "
                                 f"{self.limits.derivative_order} accepted")
        self.magnitudes.apply(_SREPR_CLASSES[name], args)
        if name == "Abs" and args:
            _check_real_part(args[0])
        try:
            return _SREPR_CLASSES[name](*args)
        except (TypeError, ValueError) as error:
            raise ParseError(f"cannot rebuild {name}(...): {error}") from None

    def power(self, base: sp.Basic, exponent: sp.Basic) -> sp.Basic:
        _check_power(base, exponent, self.limits)
        self.magnitudes.apply(sp.Pow, (base, exponent))
        return sp.Pow(base, exponent)

    def float(self, node: ast.Call) -> sp.Float:
        if len(node.args) != 1 or not (isinstance(node.args[0], ast.Constant)
                                       and isinstance(node.args[0].value, str)
                                       and _SREPR_FLOAT.match(node.args[0].value)):
            self.refuse("a Float without its decimal digits in quotes")
        digits = node.args[0].value
        if len(digits) > 4 * self.limits.digits:
            raise ParseError(f"the Float {digits[:20]}... has too many digits")
        mantissa, _, exponent = digits.lower().partition("e")
        if exponent and abs(int(exponent)) > self.limits.decimal_exponent:
            raise ParseError(f"the Float {digits} is beyond 1e{self.limits.decimal_exponent}")
        precision = 53
        for item in node.keywords:
            if item.arg != "precision":
                self.refuse(f"the keyword {item.arg}=... in Float(...)")
            precision = self.int_argument(item.value)
        if not 1 <= precision <= 4 * self.limits.number_bits:
            raise ParseError(f"a Float precision of {precision} bits is out of range")
        self.magnitudes.literal(sp.Rational(digits), digits)     # as written, not as rounded
        return sp.Float(digits, precision=precision)
