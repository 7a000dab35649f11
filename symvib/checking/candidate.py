"""Read a candidate for :func:`symvib.check`: text, LaTeX, SymPy or a Python function.

* text and LaTeX go through :func:`symvib.parse` (never ``eval``) with the
  reference's symbols, so each name takes the reference's assumptions; a ``±``
  (``\\pm``, ``+/-``) gives the two cases as a tuple;
* the decimals the student typed are found, with the half unit of their last
  digit, for the tolerance policy (:class:`symvib.checking.domain.Tolerance`);
* a Python function is called with the reference's symbols, its ``math`` and
  ``numpy`` functions mapped to SymPy's, and shown with latexify-py;
* names the reference spells differently are matched: ``x0`` to ``x_0``,
  ``wn`` to ``omega_n``.
"""

from __future__ import annotations

import inspect
import math
import re
import types

import sympy as sp

from .domain import substitute
from .._sympify import sympify_strict
from ..errors import SymvibError, SymvibTypeError
from ..parsing import parse
from ..symbols import omega, omega_d, omega_n, zeta

__all__ = ["read_candidate", "read_text", "as_basic", "names_of", "match_names",
           "with_assumptions", "place_decimals"]


def as_basic(value, what: str) -> sp.Basic:
    """A SymPy expression, relation or Tuple; floats made exact."""
    if isinstance(value, (list, tuple)):
        return sp.Tuple(*(as_basic(v, what) for v in value))
    if isinstance(value, (sp.core.relational.Relational, sp.Tuple)):
        floats = value.atoms(sp.Float)
        return value.xreplace({f: sp.Rational(repr(float(f))) for f in floats}) if floats \
            else value
    if hasattr(value, "expression") and not isinstance(value, sp.Basic):
        raise SymvibTypeError(f"{what} must be an expression; take .amplitude, .phase or "
                              f".expression of the {type(value).__name__}")
    return sympify_strict(value, what=what)


_PLUS_MINUS = re.compile(r"±|\\pm\b|\+/-")
_MINUS_PLUS = re.compile(r"∓|\\mp\b|-/\+")


def read_text(text: str, symbols=None, coordinate=None) -> tuple[sp.Basic, list]:
    """Parse ``text`` (a ± gives the two cases as a tuple); also the decimals typed."""
    if _PLUS_MINUS.search(text) or _MINUS_PLUS.search(text):
        cases = []
        for first, second in (("+", "-"), ("-", "+")):
            variant = _MINUS_PLUS.sub(second, _PLUS_MINUS.sub(first, text))
            cases.append(parse(variant, symbols=symbols, coordinate=coordinate))
        return sp.Tuple(*cases), _typed_decimals(text)
    return parse(text, symbols=symbols, coordinate=coordinate), _typed_decimals(text)


_DECIMAL = re.compile(r"(?<![\w.])(\d+\.\d*|\.\d+)(?:[eE]([+-]?\d+))?(?![\w.])"
                      r"|(?<![\w.])(\d+)[eE]([+-]?\d+)(?![\w.])")


def _typed_decimals(text: str) -> list:
    """``(value, half unit of the last digit)`` for each decimal literal in the text."""
    found = []
    latex = any(mark in text for mark in "\\{}$")
    for match in _DECIMAL.finditer(text):
        mantissa = match.group(1) or match.group(3)
        exponent = match.group(2) or match.group(4)
        if latex and exponent:
            continue
        if "." not in mantissa and not exponent:
            continue
        places = len(mantissa.split(".")[1]) if "." in mantissa else 0
        power = int(exponent or 0)
        value = sp.Rational(mantissa) * sp.Rational(10) ** power
        found.append((value, sp.Rational(1, 2) * sp.Rational(10) ** (power - places)))
    return found


#: Relative rounding granted to a float computed in Python (its arithmetic, not its digits).
_FLOAT_ROUNDING = sp.Rational(1, 10**12)


def _float_decimals(expr: sp.Basic) -> tuple[sp.Basic, list]:
    """Floats in a SymPy candidate: exact values of their shortest repr, with their half unit."""
    floats = expr.atoms(sp.Float)
    if not floats:
        return expr, []
    found, mapping = [], {}
    for f in floats:
        text = repr(float(f))
        exact = sp.Rational(text)
        mapping[f] = exact
        if exact.is_integer:            # 2.0 in code is the exact 2
            continue
        mantissa, _, exponent = text.lower().partition("e")
        places = len(mantissa.split(".")[1]) if "." in mantissa else 0
        half = sp.Rational(1, 2) * sp.Rational(10) ** (int(exponent or 0) - places)
        found.append((abs(exact), max(half, abs(exact) * _FLOAT_ROUNDING)))
    return _substitute(expr, mapping), found


def _substitute(expr, mapping):
    return substitute(expr, mapping)


def place_decimals(expr: sp.Basic, decimals: list) -> tuple[sp.Basic, tuple, float]:
    """Put a placeholder where each typed decimal stands; the rest as a relative rounding.

    A decimal typed twice (``cos(9.16 t) + 0.436 sin(9.16 t)``) gets one
    placeholder for both places. An integer-valued decimal (``70.0``, ``2.0 k``)
    is a decimal too, with the precision of its last digit: it is placed where
    it is the only number of its value, else counted as a relative rounding.

    Examples
    --------
    >>> import sympy as sp
    >>> k = sp.Symbol("k", positive=True)
    >>> expr, placed, unplaced = place_decimals(2 * k, [(sp.Integer(2), sp.Rational(1, 20))])
    >>> [(value, half) for _, value, half in placed], unplaced
    ([(2, 1/20)], 0.0)
    """
    placed, unplaced, seen = [], 0.0, set()
    for value, half in decimals:
        if value == 0 or (value, half) in seen:
            continue
        seen.add((value, half))
        if value.is_integer and _in_exponent(expr, value):
            continue                    # x^2.0 is x^2, and a 2 elsewhere is no decimal
        holder = sp.Dummy("d", positive=True)
        replaced = _replace_number(expr, value, holder)
        if replaced == expr and not value.is_integer:
            replaced = _replace_sum(expr, value, holder)     # 10^40 + 0.5 came out one number
        if replaced == expr or (value.is_integer and replaced.count(holder) != 1):
            if replaced != expr or not _in_exponent(expr, value):   # an exponent 0.5 is exact
                unplaced = max(unplaced, float(half / abs(value)))
            continue
        expr = replaced
        placed.append((holder, value, half))
    return expr, tuple(placed), unplaced


def _in_exponent(expr, value) -> bool:
    return any(p.exp in (value, -value) for p in expr.atoms(sp.Pow))


def _replace_sum(expr, value, holder):
    """``expr`` with a number N = integer + value, the decimal added to a larger integer, as
    integer + holder.

    SymPy adds the numbers of a sum as it reads them, so ``x + 10^40 + 0.5`` has no 0.5
    left to find; counting the decimal then as a relative rounding of the whole
    10^40 + 1/2 would let it stand for any number within 10^39 (a wrong answer accepted).
    Only a number whose integer part dominates the decimal is taken apart this way.
    """
    def visit(node):
        if node.is_Rational:
            rest = node - value
            if rest.is_Integer and rest != 0 and abs(node) > 10 * abs(value):
                return rest + holder
            rest = node + value
            if rest.is_Integer and rest != 0 and abs(node) > 10 * abs(value):
                return rest - holder
            return node
        if not node.args:
            return node
        if node.is_Pow:
            return sp.Pow(visit(node.base), node.exp)
        args = [visit(arg) for arg in node.args]
        return node if all(a is b for a, b in zip(args, node.args)) else node.func(*args)

    if isinstance(expr, sp.core.relational.Relational):
        return type(expr)(visit(expr.lhs), visit(expr.rhs), evaluate=False)
    return visit(expr)


def _replace_number(expr, value, holder):
    """``expr`` with ±value replaced by ±holder, except in exponents."""
    if isinstance(expr, sp.core.relational.Relational):
        return type(expr)(_replace_number(expr.lhs, value, holder),
                          _replace_number(expr.rhs, value, holder), evaluate=False)
    if isinstance(expr, sp.Tuple):
        return sp.Tuple(*(_replace_number(e, value, holder) for e in expr))
    if expr.is_Rational:
        return holder if expr == value else -holder if expr == -value else expr
    if not expr.args:
        return expr
    if expr.is_Pow:
        return sp.Pow(_replace_number(expr.base, value, holder), expr.exp)
    args = [_replace_number(arg, value, holder) for arg in expr.args]
    return expr if all(a is b for a, b in zip(args, expr.args)) else expr.func(*args)


def names_of(reference: sp.Basic) -> tuple[dict, list]:
    """The reference's symbols by name, and its coordinates' names."""
    symbols = {s.name: s for s in reference.free_symbols if isinstance(s, sp.Symbol)}
    coordinates = sorted({f.func.__name__ for f in reference.atoms(sp.core.function.AppliedUndef)
                          if len(f.args) == 1})
    return symbols, coordinates


_SHARED = {sym.name: sym for sym in (omega, omega_d, omega_n, zeta)}
_ALIASES = {"wn": "omega_n", "wd": "omega_d", "w": "omega", "omegan": "omega_n",
            "omegad": "omega_d", "z": "zeta", "cc": "c_c"}


def match_names(candidate: sp.Basic, symbols: dict, assumptions: dict) -> sp.Basic:
    """The candidate with its symbols replaced by the reference's of the same name.

    A name the reference lacks is matched without underscores (``x0`` to ``x_0``)
    or through a common alias (``wn`` to ``omega_n``) when that is unambiguous.
    """
    loose = {}
    for name in symbols:
        loose.setdefault(name.replace("_", ""), []).append(name)
    mapping = {}
    own = {s.name for s in candidate.free_symbols if isinstance(s, sp.Symbol)}
    for sym in candidate.free_symbols:
        if not isinstance(sym, sp.Symbol) or isinstance(sym, sp.Dummy):
            continue
        target = symbols.get(sym.name)
        if target is None:
            options = loose.get(sym.name.replace("_", ""), [])
            alias = _ALIASES.get(sym.name)
            if len(options) == 1 and options[0] not in own:
                target = symbols[options[0]]
            elif alias is not None and alias not in own:
                target = symbols.get(alias) or _SHARED.get(alias) or sp.Symbol(alias, positive=True)
        if target is None and sym.name in assumptions:
            target = sp.Symbol(sym.name, **assumptions[sym.name])
        if target is not None and target != sym:
            mapping[sym] = target
    return _substitute(candidate, mapping)


def with_assumptions(expr: sp.Basic, assumptions: dict) -> sp.Basic:
    if not assumptions:
        return expr
    mapping = {s: sp.Symbol(s.name, **assumptions[s.name]) for s in expr.free_symbols
               if isinstance(s, sp.Symbol) and s.name in assumptions}
    return _substitute(expr, mapping)


# Python functions -------------------------------------------------------------

def _sympy_functions() -> dict:
    """Names in ``math`` and ``numpy`` and the SymPy function each stands for."""
    common = {
        "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "log": sp.log,
        "sqrt": sp.sqrt, "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh, "pi": sp.pi,
        "e": sp.E, "atan": sp.atan, "asin": sp.asin, "acos": sp.acos, "atan2": sp.atan2,
        "fabs": sp.Abs, "hypot": lambda a, b: sp.sqrt(a**2 + b**2), "pow": sp.Pow,
        "tau": 2 * sp.pi, "log10": lambda a: sp.log(a, 10), "asinh": sp.asinh,
        "acosh": sp.acosh, "atanh": sp.atanh,
    }
    numpy_only = {
        "arctan": sp.atan, "arcsin": sp.asin, "arccos": sp.acos, "arctan2": sp.atan2,
        "abs": sp.Abs, "absolute": sp.Abs, "power": sp.Pow, "square": lambda a: a**2,
        "sign": sp.sign, "arcsinh": sp.asinh, "arccosh": sp.acosh, "arctanh": sp.atanh,
        "cbrt": lambda a: sp.root(a, 3),
    }
    return {"math": common, "numpy": {**common, **numpy_only}}


class _SympyModule(types.SimpleNamespace):
    """``math`` or ``numpy`` as seen by a candidate function: SymPy's functions by their names."""

    def __getattr__(self, name):
        raise SymvibTypeError(f"the function uses {self._module}.{name}, which has no SymPy "
                              "counterpart symvib.check knows; write the formula with sin, "
                              "cos, exp, sqrt, log, atan2, ...")


def _namespace_value(value, tables):
    import numpy

    modules = {"math": math, "numpy": numpy}
    for key, module in modules.items():
        if value is module:
            return _SympyModule(_module=key, **tables[key])
    for key, module in modules.items():
        for name, replacement in tables[key].items():
            if getattr(module, name, None) is value and callable(value):
                return replacement
    return value


def _from_function(function, symbols: dict, assumptions: dict) -> tuple[sp.Basic, str | None]:
    """Call ``function`` (a def or lambda) with the reference's symbols, math/numpy as SymPy."""
    tables = _sympy_functions()
    names = set(function.__code__.co_names)
    for const in function.__code__.co_consts:
        if isinstance(const, types.CodeType):
            names |= set(const.co_names)
    namespace = dict(function.__globals__)
    for name in names & set(namespace):
        namespace[name] = _namespace_value(namespace[name], tables)
    closure = None
    if function.__closure__:
        closure = tuple(types.CellType(_namespace_value(cell.cell_contents, tables))
                        for cell in function.__closure__)
    wrapped = types.FunctionType(function.__code__, namespace, function.__name__,
                                 function.__defaults__, closure)
    wrapped.__kwdefaults__ = function.__kwdefaults__
    arguments = {}
    for parameter in inspect.signature(function).parameters.values():
        if parameter.kind in (parameter.VAR_POSITIONAL, parameter.VAR_KEYWORD):
            raise SymvibTypeError(f"the function {function.__name__} takes *args or **kwargs; "
                                  "name each argument after a symbol of the reference")
        probe = match_names(sp.Symbol(parameter.name), symbols, assumptions)
        if probe.name not in symbols and parameter.default is not parameter.empty:
            continue
        arguments[parameter.name] = probe
    try:
        result = wrapped(**arguments)
    except SymvibError:
        raise
    except TypeError as error:
        if "truth value" in str(error) or "relational" in str(error).lower():
            raise SymvibTypeError(f"the function {function.__name__} branches on its arguments "
                                  "(an if or a comparison), so it cannot be called with "
                                  "symbols; write it as one formula") from None
        raise SymvibTypeError(f"calling {function.__name__} with the symbols "
                              f"{', '.join(arguments)} failed: {error}") from None
    except Exception as error:
        raise SymvibTypeError(f"calling {function.__name__} with the symbols "
                              f"{', '.join(arguments)} failed: {type(error).__name__}: "
                              f"{error}") from None
    if isinstance(result, (list, tuple)):
        result = sp.Tuple(*result)
    if not isinstance(result, sp.Basic):
        result = sympify_strict(result, what=f"the value of {function.__name__}")
    return result, _function_latex(function)


def _function_latex(function) -> str | None:
    try:
        import latexify

        return str(latexify.get_latex(function, use_math_symbols=True))
    except Exception:                  # no source (a lambda, the REPL) or unsupported syntax
        return None


def read_candidate(candidate, symbols: dict, coordinates: list, assumptions: dict):
    """``(expression, decimals, latex)`` of the candidate, its names matched."""
    if isinstance(candidate, str):
        expr, decimals = read_text(candidate, symbols=symbols.values(),
                                    coordinate=coordinates or None)
        expr = match_names(expr, symbols, assumptions)
        return expr, decimals, None
    if isinstance(candidate, types.FunctionType):
        expr, latex = _from_function(candidate, symbols, assumptions)
        expr = match_names(expr, symbols, assumptions)
        expr, decimals = _float_decimals(expr)
        return expr, decimals, latex
    if callable(candidate) and not isinstance(candidate, sp.Basic):
        raise SymvibTypeError("a candidate function must be a Python function (def or lambda), "
                              f"got {type(candidate).__name__}")
    if isinstance(candidate, (list, tuple)):
        candidate = sp.Tuple(*candidate)
    if not isinstance(candidate, sp.Basic):
        if isinstance(candidate, float):
            candidate = sp.Float(candidate)
        else:
            candidate = sympify_strict(candidate, what="candidate")
    expr = match_names(candidate, symbols, assumptions)
    expr, decimals = _float_decimals(expr)
    return expr, decimals, None
