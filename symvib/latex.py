"""Notation: how relations look in text and LaTeX (ẋ, ẍ, x for x(t), ω_n, ζ)."""

from __future__ import annotations

import sympy as sp

from .symbols import t

__all__ = ["display", "relation_latex"]


def display(expr: sp.Basic) -> sp.Basic:
    """Replace ``x(t)`` and its time derivatives by the symbols x, ẋ, ẍ for display."""
    functions = {f for f in expr.atoms(sp.core.function.AppliedUndef) if f.args == (t,)}
    mapping = {}
    for f in functions:
        name = f.func.__name__
        mapping[f.diff(t, 2)] = sp.Symbol(name + "\u0308")
        mapping[f.diff(t)] = sp.Symbol(name + "\u0307")
    shown = expr.xreplace({d: v for d, v in mapping.items() if d.is_Derivative})
    return shown.xreplace({f: sp.Symbol(f.func.__name__) for f in functions})


def relation_latex(expr: sp.Basic) -> str:
    """LaTeX of a relation in textbook notation: \\dot{x}, \\ddot{x}, x."""
    functions = {f for f in expr.atoms(sp.core.function.AppliedUndef) if f.args == (t,)}
    names = {}
    for f in functions:
        name = f.func.__name__
        names[f.diff(t, 2)] = sp.Symbol(f"\\ddot{{{name}}}")
        names[f.diff(t)] = sp.Symbol(f"\\dot{{{name}}}")
    shown = expr.xreplace(names).xreplace({f: sp.Symbol(f.func.__name__) for f in functions})
    return sp.latex(shown)
