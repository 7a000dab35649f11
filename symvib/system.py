"""Several free bodies on several coordinates, coupled by their forces: to M, C, K.

A :class:`System` is a list of :class:`~symvib.FreeBody` objects, one per
coordinate. An element between two bodies -- ``spring(k_2, x_1 - x_2)``,
``damper(c_2, x_1 - x_2)`` -- is listed once, on either body: on the body it is
listed with it is the force written, and the System applies its reaction (the
same force, reversed: Newton's third law) to the other body. Each body's
equation of motion is then Newton's second law for it, and together they are
the linear model ``M x'' + C x' + K x = F(t)`` of :class:`~symvib.MDOF`,
measured from the static equilibrium when constant loads act.

Examples
--------
>>> import sympy as sp
>>> from symvib import FreeBody, coordinate, spring
>>> x1, x2 = coordinate("x_1"), coordinate("x_2")
>>> m, k = sp.symbols("m k", positive=True)
>>> chain = System([FreeBody(m, x1, [spring(k, x1), spring(k, x1 - x2)]),
...                 FreeBody(m, x2, [])])
>>> chain.mdof().K
Matrix([
[2*k, -k],
[ -k,  k]])
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import sympy as sp

from .body import FreeBody
from .errors import ModelError, NoEquilibriumError, SymvibTypeError
from .forces import Damper, Force, Spring
from .mdof import MDOF
from .symbols import rate, t

__all__ = ["System"]


def _others(force: Force, own: sp.Expr, coordinates: tuple) -> list:
    """The other bodies' coordinates the force involves."""
    return [x for x in coordinates if x != own and force.expr.has(x)]


@dataclass(frozen=True, init=False)
class System:
    """Several bodies, each on its own coordinate, coupled by the elements between them.

    Parameters
    ----------
    bodies : iterable of FreeBody
        One body per coordinate (distinct coordinates). A spring or damper on
        one body whose deformation involves another body's coordinate
        (``x_1 - x_2``) acts on both: list it once.

    Raises
    ------
    SymvibTypeError
        If ``bodies`` is not a sequence of FreeBody objects.
    ModelError
        If two bodies share a coordinate, a force involves a coordinate no body
        has, or a coupling element is listed on both bodies.
    """

    bodies: tuple[FreeBody, ...]

    def __init__(self, bodies: Iterable) -> None:
        if isinstance(bodies, (FreeBody, str)) or not isinstance(bodies, Iterable):
            raise SymvibTypeError(f"System takes a list of FreeBody objects, got {bodies!r}")
        bodies = tuple(bodies)
        if not bodies or not all(isinstance(b, FreeBody) for b in bodies):
            raise SymvibTypeError("System takes a non-empty list of FreeBody objects, got "
                                  f"{[type(b).__name__ for b in bodies]}")
        coordinates = [b.x for b in bodies]
        if len(set(coordinates)) != len(coordinates):
            raise ModelError(f"each body needs its own coordinate, got {coordinates}")
        known = set(coordinates)
        for body in bodies:
            for force in body.forces:
                found = {f for f in force.expr.atoms(sp.core.function.AppliedUndef)
                         if f.args == (t,)} - known
                if found:
                    raise ModelError(
                        f"the force {force.label!r} on the body on {body.x} involves "
                        f"{', '.join(map(str, sorted(found, key=str)))}, which no body of the "
                        "system has")
        object.__setattr__(self, "bodies", bodies)
        self._check_listed_once()

    @property
    def coordinates(self) -> tuple:
        """The coordinates, one per body, in the bodies' order."""
        return tuple(b.x for b in self.bodies)

    def _check_listed_once(self) -> None:
        for i, body in enumerate(self.bodies):
            for force in body.forces:
                for other in _others(force, body.x, self.coordinates):
                    j = self.coordinates.index(other)
                    if any(sp.expand(g.expr + force.expr) == 0 for g in self.bodies[j].forces):
                        raise ModelError(
                            f"the element {force.label!r} between {body.x} and {other} is listed "
                            "on both bodies; list it once: the system applies its reaction to "
                            "the other body")

    def forces_on(self, index: int) -> tuple[Force, ...]:
        """The forces on body ``index``: its own and the reactions of elements listed elsewhere."""
        own = self.bodies[index].x
        reactions = []
        for body in self.bodies:
            if body.x == own:
                continue
            for force in body.forces:
                if own in _others(force, body.x, self.coordinates):
                    if not isinstance(force, (Spring, Damper)):
                        continue        # a plain force is the force on its own body only
                    reactions.append(Force(f"{force.label} (reaction)", -force.expr))
        return self.bodies[index].forces + tuple(reactions)

    def free_bodies(self) -> tuple[FreeBody, ...]:
        """Each body with the reactions of the couplings added: its complete free-body diagram."""
        return tuple(FreeBody(b.mass, b.x, self.forces_on(i), b.attached)
                     for i, b in enumerate(self.bodies))

    def equations_of_motion(self) -> list:
        """Newton's second law for each body, ``Eq(m_i x_i'', ΣF_i)`` (Eq. 6 per body)."""
        return [body.equation_of_motion() for body in self.free_bodies()]

    def static_equilibrium(self) -> dict:
        """The positions ``{x_i: value}`` at which the bodies rest under the constant loads.

        Raises
        ------
        NoEquilibriumError
            If the balance at rest has no unique solution (a free rigid-body mode
            under a constant load, say).
        """
        unknowns = [sp.Dummy(str(x.func)) for x in self.coordinates]
        at_rest = {}
        for x in self.coordinates:
            at_rest[rate(x, 2)] = 0
            at_rest[rate(x)] = 0
        positions = dict(zip(self.coordinates, unknowns))
        balances = []
        for equation in self.equations_of_motion():
            expr = sp.expand((equation.lhs - equation.rhs).xreplace(at_rest).xreplace(positions))
            balances.append(expr.as_independent(t, as_Add=True)[0])   # time-varying loads out
        solution = sp.solve(balances, unknowns, dict=True)
        if len(solution) != 1 or set(solution[0]) != set(unknowns):
            raise NoEquilibriumError(
                "the constant loads have no unique static equilibrium: the balance at rest "
                f"{[sp.Eq(b, 0) for b in balances]} does not fix every coordinate")
        return {x: sp.simplify(solution[0][u]) for x, u in zip(self.coordinates, unknowns)}

    def has_constant_loads(self) -> bool:
        """Whether any body carries a load free of the coordinates and of t (a weight)."""
        for equation in self.equations_of_motion():
            if sp.expand(equation.rhs).as_independent(t, as_Add=True)[0] != 0:
                return True
        return False

    def mdof(self, *, about_equilibrium: bool = True) -> MDOF:
        """The linear model ``M x'' + C x' + K x = F(t)``, measured from static equilibrium.

        With constant loads (weights) and ``about_equilibrium``, each coordinate
        is measured from its static equilibrium position (Eqs. 5-6 per body), so
        the loads drop out; otherwise they stay in the forcing.
        """
        equations = self.equations_of_motion()
        if about_equilibrium and self.has_constant_loads():
            shift = {x: x + value for x, value in self.static_equilibrium().items()}
            keep = {}
            for x in self.coordinates:
                keep[rate(x)] = rate(x)
                keep[rate(x, 2)] = rate(x, 2)
            equations = [sp.Eq(e.lhs, sp.expand(e.rhs.xreplace({**keep, **shift})))
                         for e in equations]
        return MDOF.from_equations(equations, list(self.coordinates))
