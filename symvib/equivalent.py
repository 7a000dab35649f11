"""A spring's stiffness that remembers the element it comes from.

:mod:`symvib.stiffness` returns plain expressions (``3*E*I/l**3``), which is
what a model needs. A derivation needs more: the element, the relation that
defines it and the formula, so that it can show the step a textbook shows
before Newton's law, "the equivalent stiffness of the two springs in series is
k = 1/(1/k₁ + 1/k₂) = k₁k₂/(k₁ + k₂) = 200 N/m". :func:`equivalent_stiffness`
builds that record (:class:`~symvib.forces.EquivalentStiffness`); pass it as
the stiffness of :func:`symvib.spring` or :func:`symvib.torsional_spring`.
"""

from __future__ import annotations

import sympy as sp

from . import stiffness
from .errors import SymvibTypeError
from .forces import EquivalentStiffness

__all__ = ["equivalent_stiffness", "ELEMENTS"]

#: name -> (the element as a textbook names it, the sentence that justifies its formula)
ELEMENTS: dict[str, tuple[str, str]] = {
    "series": ("springs in series",
               "Springs in series carry the same force and their deflections add, so the "
               "reciprocal stiffnesses add"),
    "parallel": ("springs in parallel",
                 "Springs in parallel share the same deflection and their forces add, so the "
                 "stiffnesses add"),
    "cut_spring": ("a cut spring",
                   "A piece of a uniform spring is stiffer in inverse proportion to its share of "
                   "the length: the whole spring is its pieces in series"),
    "cantilever": ("a cantilever beam",
                   "A cantilever under a tip load P deflects by P l³/(3 E I) at the tip"),
    "simply_supported": ("a simply supported beam",
                         "A simply supported beam under a load P at a from one support deflects "
                         "by P a² (l − a)²/(3 E I l) under the load (P l³/(48 E I) at midspan)"),
    "fixed_fixed": ("a beam clamped at both ends",
                    "A beam clamped at both ends under a midspan load P deflects by "
                    "P l³/(192 E I) there"),
    "axial_rod": ("an axial rod", "A rod under an axial load P stretches by P l/(E A)"),
    "shaft": ("a shaft in torsion", "A shaft under a torque T twists by T l/(G J)"),
    "helical_spring": ("a helical spring",
                       "A close-coiled helical spring under an axial load P deflects by "
                       "8 P D³ n/(G d⁴)"),
}


def _formula(part) -> sp.Expr:
    return part.formula if isinstance(part, EquivalentStiffness) else part


def equivalent_stiffness(name: str, *k, **parts) -> EquivalentStiffness:
    """Return the stiffness of an element of :mod:`symvib.stiffness`, with where it comes from.

    Parameters
    ----------
    name : str
        One of :data:`ELEMENTS`: ``"series"``, ``"parallel"``, ``"cut_spring"``,
        ``"cantilever"``, ``"simply_supported"``, ``"fixed_fixed"``,
        ``"axial_rod"``, ``"shaft"``, ``"helical_spring"``.
    *k : expression or EquivalentStiffness
        The stiffnesses of ``series`` and ``parallel`` (an element may hold
        elements: springs in parallel, in series with a third).
    **parts : expression
        The arguments of the other elements by name, as the functions of
        :mod:`symvib.stiffness` take them (``E=..., I=..., l=...``).

    Returns
    -------
    EquivalentStiffness
        ``.formula`` is what :mod:`symvib.stiffness` returns, ``.definition``
        the relation it comes from; usable as the stiffness of a spring.

    Raises
    ------
    SymvibTypeError
        For an unknown element, or arguments it does not take.
    ModelError
        For a value the element refuses (see :mod:`symvib.stiffness`).

    Examples
    --------
    >>> import sympy as sp
    >>> k1, k2 = sp.symbols("k_1 k_2", positive=True)
    >>> eq = equivalent_stiffness("series", k1, k2)
    >>> eq.definition, eq.formula
    (1/(1/k_2 + 1/k_1), k_1*k_2/(k_1 + k_2))
    >>> eq.xreplace({k1: 300, k2: 600}).value
    200
    >>> E, I, l = sp.symbols("E I l", positive=True)
    >>> equivalent_stiffness("cantilever", E=E, I=I, l=l).formula
    3*E*I/l**3
    """
    if name not in ELEMENTS:
        raise SymvibTypeError(f"unknown element {name!r}; the elements are {', '.join(ELEMENTS)}")
    build = getattr(stiffness, name)
    combined = name in ("series", "parallel")
    if combined and parts or not combined and k:
        form = "stiffnesses as arguments" if combined else "its parts by name (E=..., l=...)"
        raise SymvibTypeError(f"equivalent_stiffness({name!r}, ...) takes {form}")
    values: dict = {}
    for part in k:
        if isinstance(part, EquivalentStiffness):
            values.update(dict(part.values))
    plain = [_formula(part) for part in k]
    try:
        formula = build(*plain) if combined else build(**parts)
    except TypeError as exc:
        if isinstance(exc, SymvibTypeError):
            raise
        raise SymvibTypeError(f"stiffness.{name}: {exc}") from None
    if name == "series":
        definition = 1 / sp.Add(*(1 / sp.sympify(p) for p in plain), evaluate=False)
    elif name == "parallel":
        definition = sp.Add(*plain, evaluate=False)
    elif name == "cut_spring":
        definition = sp.Mul(sp.sympify(parts["k"]), 1 / sp.sympify(parts["fraction"]),
                            evaluate=False)
    else:
        definition = formula
    return EquivalentStiffness(ELEMENTS[name][0], name, definition, formula,
                               tuple(values.items()))
