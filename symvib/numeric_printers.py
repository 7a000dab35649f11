"""The code printers behind :func:`symvib.numeric.evaluator`: SymPy to numpy, math and numexpr.

SymPy's own printers, with what symvib's evaluators need: a ``Piecewise`` printed
so that only the branch taken is evaluated at each point, the special functions
of :mod:`symvib.special` printed as their kernels, and array coefficients
grouped (:class:`_Coefficient`) so that an expression of many parameters prints
as a few array operations.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.lambdarepr import NumExprPrinter
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from .special import damped_cos, damped_sinc

__all__ = []


# --- printers --------------------------------------------------------------------


class _Coefficient(sp.Function):
    """A product of scalar factors, kept together so that it is computed before the array."""

    nargs = 1


def _group_coefficients(expr: sp.Expr, array: sp.Symbol) -> sp.Expr:
    """Each product ``c*t/(2*m)`` as ``t*(c/(2*m))``: one array operation, not three.

    numpy evaluates a product left to right; with t an array and the rest
    scalars, every factor after t costs a pass over the array. Grouping the
    scalar factors (and letting cse share them) makes the evaluator of a
    formula as fast as the same formula written by hand.
    """
    def group(e):
        varying = [a for a in e.args if a.has(array)]
        fixed = [a for a in e.args if not a.has(array)]
        if not varying or len(fixed) < 2:
            return e
        return sp.Mul(*varying, _Coefficient(sp.Mul(*fixed)))

    return expr.replace(lambda e: e.is_Mul, group)


class _NumPyPrinter(NumPyPrinter):
    """lambdify's numpy printer, with a lazy ``Piecewise``, and And/Or of any shapes.

    (SymPy prints ``And(a, b)`` as ``logical_and.reduce((a, b))``, which fails
    when a and b have different shapes, as a condition on c and one on ω do.)
    """

    def _print_Integer(self, expr):
        """An integer beyond a double's exact range as the double it becomes: numpy's ufuncs
        take no Python int of more than 64 bits (sqrt(10**30 + 7) failed with a TypeError)."""
        if abs(expr.p) > 2**53:
            return repr(float(expr.p))
        return super()._print_Integer(expr)

    def _print__Coefficient(self, expr):
        return f"({self._print(expr.args[0])})"

    def _print_Add(self, expr):
        """a damped_cos(p) + b damped_sinc(p) as one kernel call (one exponential, not two)."""
        pairs = {}
        for term in expr.args:
            coefficient, functions = term.as_independent(damped_cos, damped_sinc, as_Add=False)
            if isinstance(functions, (damped_cos, damped_sinc)):
                pairs.setdefault(functions.args, {})[type(functions)] = (term, coefficient)
        fused, used = [], set()
        for args, found in pairs.items():
            if len(found) == 2:
                (cos_term, a), (sinc_term, b) = found[damped_cos], found[damped_sinc]
                used |= {cos_term, sinc_term}
                name = self._module_format("symvib.special.damped_pair_numpy")
                fused.append(f"{name}({', '.join(self._print(x) for x in (*args, a, b))})")
        if not fused:
            return super()._print_Add(expr)
        rest = [term for term in expr.args if term not in used]
        return " + ".join(fused + ([f"({self._print(sp.Add(*rest))})"] if rest else []))

    def _print_And(self, expr):
        return self._nested(expr, "logical_and")

    def _print_Or(self, expr):
        return self._nested(expr, "logical_or")

    def _nested(self, expr, name):
        function = self._module_format(f"{self._module}.{name}")
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"{function}({code}, {self._print(arg)})"
        return code

    def _print_Piecewise(self, expr):
        pairs = ", ".join(
            f"({self._print(cond)}, lambda: ({self._print(value)}))" for value, cond in expr.args
        )
        return f"{self._module_format('symvib.special.piecewise_numpy')}({pairs})"


class _ScalarPrinter(PythonCodePrinter):
    """lambdify's ``math`` printer, with sinc, and NaN (not None) where no case holds."""

    def _print_sinc(self, expr):
        return f"{self._module_format('symvib.special.sinc_math')}({self._print(expr.args[0])})"

    def _print_Piecewise(self, expr):
        code = super()._print_Piecewise(expr)
        if code.endswith(" else None)"):
            code = code[: -len(" else None)")] + f" else {self._module_format('math.nan')})"
        return code


class _NumExprPrinter(NumExprPrinter):
    """lambdify's numexpr printer: sinc, expm1, &/|/~, names of common subexpressions."""

    def doprint(self, expr, *args, **kwargs):
        if isinstance(expr, sp.Symbol):            # the left side of ``u0 = evaluate(...)``
            return expr.name
        return super().doprint(expr, *args, **kwargs)

    def _print_And(self, expr):
        return "(" + " & ".join(f"({self._print(a)})" for a in expr.args) + ")"

    def _print_Or(self, expr):
        return "(" + " | ".join(f"({self._print(a)})" for a in expr.args) + ")"

    def _print_Not(self, expr):
        return f"(~({self._print(expr.args[0])}))"

    def _print_Piecewise(self, expr):
        if expr.args[-1].cond is not sp.true:      # NaN where no case holds, made in the VM
            some = sorted(expr.free_symbols, key=str)
            nan = f"sqrt(-1 + 0*{self._print(some[0])})" if some else "sqrt(-1.0)"
            expr = sp.Piecewise(*expr.args, (sp.Symbol(nan), True))
        return super()._print_Piecewise(expr)

    def _print_sinc(self, expr):
        x = f"({self._print(expr.args[0])})"
        return f"where({x} == 0, 1, sin({x})/where({x} == 0, 1, {x}))"

    def _print_expm1(self, expr):
        return f"expm1({self._print(expr.args[0])})"


_SETTINGS = {"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": True,
             "user_functions": {}}
