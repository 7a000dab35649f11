"""The free body: point masses on one coordinate and the forces on them.

Newton's second law, the static equilibrium, and the shift of origin that
removes the weight and the static spring force (seed Eqs. 5-6).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, field, replace

import sympy as sp
from sympy.core.assumptions import check_assumptions

from ._memo import Memo
from ._sympify import sympify_strict
from ._validate import constant, real
from .energy import _real_roots
from .errors import (ModelError, NoEquilibriumError, NonlinearModelError, SymvibError,
                     SymvibTypeError)
from .forces import Damper, Force, Friction, Spring, as_force
from .friction import CoulombDamped
from .latex import relation_latex
from .sdof import SDOF, _scaled_to_mass
from .symbols import is_coordinate, rate, t

__all__ = ["FreeBody"]


def _first_degree_solutions(balance: sp.Expr, unknown: sp.Symbol) -> list | None:
    """``sp.solve(balance, unknown, dict=True)`` for a balance a·unknown + b of the first
    degree (a nonzero, both free of the unknown), without solve: ``[{unknown: -b/a}]``, or
    ``[]`` when -b/a contradicts the unknown's assumptions (as solve drops it). None for
    any other balance. The static balance k Δ = m g is one; solve took 0.1-0.3 s for it.

    Examples
    --------
    >>> m, g, k, d = sp.symbols("m g k Delta", positive=True)
    >>> _first_degree_solutions(k * d - m * g, d)
    [{Delta: g*m/k}]
    >>> _first_degree_solutions(k * d + m * g, d), _first_degree_solutions(k * d**2 - m * g, d)
    ([], None)
    """
    if not balance.is_polynomial(unknown):
        return None
    polynomial = sp.Poly(balance, unknown)
    if polynomial.degree() != 1:
        return None
    a, b = polynomial.all_coeffs()
    if a.is_zero is not False:
        return None
    root = -b / a
    return [] if check_assumptions(root, **unknown.assumptions0) is False else [{unknown: root}]


def _is_monomial(value: sp.Expr) -> bool:
    """A rational number times powers of symbols (g m/k): what ``simplify`` leaves alone."""
    return all(f.is_Rational or f.is_Symbol or (f.is_Pow and f.base.is_Symbol
                                                 and f.exp.is_Integer)
               for f in sp.Mul.make_args(value))


def _rest_state(expr: sp.Expr, x: sp.Expr, position: sp.Expr) -> sp.Expr:
    """``expr`` with the body at rest at ``position``: derivatives 0, x -> position."""
    derivatives = sorted(expr.atoms(sp.Derivative), key=sp.count_ops, reverse=True)
    at_rest = expr.xreplace({d: 0 for d in derivatives if d.has(x)})
    return at_rest.xreplace({x: position})


def _shift(expr: sp.Expr, x: sp.Expr, value: sp.Expr) -> sp.Expr:
    """``expr`` with ``x -> x + value`` for a constant ``value``; ``x'``, ``x''`` unchanged."""
    keep = {d: d for d in expr.atoms(sp.Derivative) if d.expr == x}
    return expr.xreplace({**keep, x: x + value})


#: The first-order Taylor polynomials (and simplified rest balances) computed in this process,
#: by their arguments: reading a model file with ``linearize_about`` linearizes it (to check
#: the position), and a derivation of the same file linearizes it again -- 0.3 s for a
#: pendulum with a spring each time (a :class:`~symvib._memo.Memo`).
_LINEARIZED = Memo(512)
_remembered = _LINEARIZED.get_or


def _first_order(expr: sp.Expr, x: sp.Expr, about: sp.Expr) -> sp.Expr:
    """Taylor polynomial of first order of ``expr`` in (x − x_e, x'), x measured from x_e.

    The coefficients may depend on t (a time-varying load stays as it is). Computed once
    per process for each ``(expr, x, about)``.
    """
    return _remembered(("first order", expr, x, about),
                       lambda: _first_order_computed(expr, x, about))


def _first_order_computed(expr: sp.Expr, x: sp.Expr, about: sp.Expr) -> sp.Expr:
    """:func:`_first_order`, computed."""
    u, v = sp.Dummy("u", real=True), sp.Dummy("v", real=True)
    velocity = x.diff(t)
    derivatives = [d for d in expr.atoms(sp.Derivative) if d.expr == x and d != velocity]
    if derivatives:
        raise ModelError(
            f"a force holds {derivatives[0]}; forces may hold the coordinate and its velocity "
            "only (an acceleration belongs to the inertia)"
        )
    plain = expr.xreplace({velocity: v}).xreplace({x: about + u})
    origin = {u: 0, v: 0}
    terms = [sp.simplify(plain.subs(origin))]
    terms += [sp.simplify(sp.diff(plain, w).subs(origin)) * w for w in (u, v)]
    return sp.Add(*terms).xreplace({u: x, v: velocity})


def _constant_part(expr: sp.Expr, x: sp.Expr) -> sp.Expr:
    """The part of ``expr`` free of the coordinate, its derivatives and time."""
    return sp.expand(expr).as_independent(x, t, as_Add=True)[0]


@dataclass(frozen=True, init=False)
class FreeBody:
    """Point masses on one coordinate ``x`` and the forces acting on them.

    Parameters
    ----------
    mass : expression or sequence of expressions
        The mass (or masses) moving with ``x`` itself.
    x : applied function
        The coordinate ``x(t)``, from :func:`symvib.coordinate`.
    forces : iterable of Force or expressions
        The forces on the body, positive along ``x``; plain expressions are
        accepted and labelled ``F1``, ``F2``, ...
    attached : iterable of (mass, position) pairs
        Further point masses whose position is an expression of ``x(t)`` and
        ``t``; the eccentric mass of a rotating unbalance sits at
        ``x + e*sin(omega*t)`` (Eq. 37).

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate, spring, weight
    >>> m, k, g, Delta = sp.symbols("m k g Delta", positive=True)
    >>> x = coordinate("x")
    >>> body = FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta)])
    >>> body.equation_of_motion()
    Eq(m*Derivative(x(t), (t, 2)), g*m - k*(Delta + x(t)))
    >>> body.static_equilibrium()
    {Delta: g*m/k}
    >>> body.about_equilibrium().equation_of_motion()
    Eq(m*Derivative(x(t), (t, 2)), -k*x(t))
    """

    mass: sp.Expr
    x: sp.Expr
    forces: tuple[Force, ...]
    attached: tuple[tuple[sp.Expr, sp.Expr], ...]
    #: ``(body as written, equilibrium)`` of a body made by :meth:`linearized`, else None
    linearized_from: tuple | None = field(default=None, compare=False, repr=False)

    def __init__(self, mass, x, forces: Iterable = (), attached: Iterable = ()) -> None:
        if not is_coordinate(x):
            raise SymvibTypeError(
                f"FreeBody needs the coordinate as an applied function of t such as "
                f"symvib.coordinate('x'), got {x!r}"
            )
        if isinstance(mass, (list, tuple)):
            if not mass:
                raise ModelError("FreeBody needs at least one mass, got an empty sequence")
            mass = sp.Add(*(constant(mi, f"mass #{i + 1}", sign="positive")
                            for i, mi in enumerate(mass)))
        mass = constant(mass, "mass", sign="positive")
        if isinstance(forces, str):
            raise SymvibTypeError(
                f"forces must be an iterable of forces, got the string {forces!r}; "
                "parse text with symvib.parse(...) first"
            )
        if isinstance(forces, (Force, sp.Basic, int, float)):
            forces = [forces]
        try:
            forces = tuple(as_force(f, index=i) for i, f in enumerate(forces))
        except TypeError as exc:
            if isinstance(exc, SymvibTypeError):
                raise
            raise SymvibTypeError(f"forces must be an iterable of forces, got {forces!r}") from None
        if isinstance(attached, (str, sp.Basic)) or not isinstance(attached, Iterable):
            raise SymvibTypeError(
                f"attached must be an iterable of (mass, position) pairs, got {attached!r}"
            )
        pairs = []
        for i, pair in enumerate(attached):
            if not (isinstance(pair, (tuple, list)) and len(pair) == 2):
                raise SymvibTypeError(
                    f"attached mass #{i + 1} must be a (mass, position) pair such as "
                    f"(m, x + e*sin(omega*t)), got {pair!r}; attached takes a list of pairs"
                )
            m_i = constant(pair[0], f"attached mass #{i + 1}", sign="positive")
            p_i = real(pair[1], f"position of attached mass #{i + 1}")
            pairs.append((m_i, p_i))
        object.__setattr__(self, "mass", mass)
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "forces", forces)
        object.__setattr__(self, "attached", tuple(pairs))
        object.__setattr__(self, "linearized_from", None)

    def _repr_latex_(self) -> str:
        """Newton's second law of the body, in textbook notation."""
        return f"$\\displaystyle {relation_latex(self.equation_of_motion())}$"

    @property
    def total_mass(self) -> sp.Expr:
        """The mass of the body and all attached masses (M in Eq. 37)."""
        return sp.Add(self.mass, *(m for m, _ in self.attached))

    def net_force(self) -> sp.Expr:
        """Return the sum of the forces on the body, ΣF."""
        return sp.Add(*(f.expr for f in self.forces))

    def equation_of_motion(self) -> sp.Equality:
        """Return Newton's second law, ``Eq(Σ m_i p_i'', ΣF)`` (Eqs. 6, 15, 37).

        The left side holds one term per mass, its position differentiated
        twice; the right side the forces as given.
        """
        x = self.x
        inertia = sp.Add(
            self.mass * rate(x, 2),
            *(m * sp.diff(p, t, 2) for m, p in self.attached),
        )
        return sp.Eq(inertia, self.net_force(), evaluate=False)

    def _static_balance(self, position: sp.Expr) -> sp.Expr:
        """ΣF − Σ m a with the body at rest at ``position``, time-varying loads dropped."""
        eom = self.equation_of_motion()
        net = _rest_state(eom.rhs - eom.lhs, self.x, position)
        return sp.expand(net).as_independent(t, as_Add=True)[0]

    def _offset_unknowns(self) -> list[sp.Symbol]:
        found = []
        for f in self.forces:
            if isinstance(f, Spring) and isinstance(f.offset, sp.Symbol) and f.offset not in found:
                found.append(f.offset)
        return found

    def static_equilibrium(self, *, solve_for=None) -> dict:
        """Solve the balance of the constant loads at rest (Eq. 5: k Δ = m g).

        With one spring whose ``offset`` is a symbol (the static deflection Δ),
        return ``{Δ: value}``, so that ``x`` is measured from the static
        equilibrium. Otherwise return the equilibrium position,
        ``{x(t): value}``. ``solve_for`` picks the unknown explicitly: an
        offset symbol or the coordinate.

        Raises
        ------
        NoEquilibriumError
            If constant loads act with nothing to balance them, or the balance
            has no unique solution, or does not involve ``solve_for``.
        SymvibTypeError
            If ``solve_for`` is neither a symbol nor the coordinate.
        """
        x = self.x
        offsets = self._offset_unknowns()
        if solve_for is None:
            solve_for = offsets[0] if len(offsets) == 1 else x
        if solve_for != x and not isinstance(solve_for, sp.Symbol):
            raise SymvibTypeError(f"solve_for must be a symbol or the coordinate {x}, got {solve_for!r}")
        position = sp.Dummy("x_e", real=True)
        unknown = position if solve_for == x else solve_for
        balance = self._static_balance(position if solve_for == x else sp.Integer(0))
        shown = balance.xreplace({position: x})
        if balance == 0 and unknown is position:
            return {x: sp.Integer(0)}
        if not balance.has(unknown):
            if unknown is position:
                raise NoEquilibriumError(
                    f"no static equilibrium: the constant load {balance} is not balanced by any "
                    f"force that depends on {x} (is there a spring?)"
                )
            raise NoEquilibriumError(
                f"the static balance {shown} = 0 does not involve {solve_for}, so it does not "
                f"fix {solve_for}"
            )
        solutions = _first_degree_solutions(balance, unknown)
        try:
            if solutions is None:
                solutions = sp.solve(balance, unknown, dict=True)
        except NotImplementedError:
            raise NoEquilibriumError(
                f"cannot solve the static balance {shown} = 0 for {solve_for}"
            ) from None
        if not solutions:
            raise NoEquilibriumError(
                f"the static balance {shown} = 0 has no real solution for {solve_for}"
            )
        if len(solutions) > 1:
            found = ", ".join(str(sol[unknown]) for sol in solutions)
            raise NoEquilibriumError(
                f"the static balance {shown} = 0 has no unique solution for {solve_for} "
                f"(found {found})"
            )
        value = solutions[0][unknown]
        return {solve_for: value if _is_monomial(value) else sp.simplify(value)}

    def about_equilibrium(self) -> "FreeBody":
        """Return the body with ``x`` measured from its static equilibrium (Eq. 6).

        The weight and the static spring force cancel and drop out of the
        forces: for the seed's Fig. 2 system, ``m x'' = -k x``.
        """
        x = self.x
        (unknown, value), = self.static_equilibrium().items()

        def move(expr: sp.Expr) -> sp.Expr:
            return _shift(expr, x, value) if unknown == x else expr.subs(unknown, value)

        moved = [(f, move(f.expr)) for f in self.forces]
        constants = [_constant_part(expr, x) for _, expr in moved]
        residual = sp.simplify(sp.Add(*constants))
        if residual != 0:
            raise NoEquilibriumError(
                f"cannot measure {x} from the static equilibrium: the constant forces there "
                f"sum to {residual}, not 0 (is an attached mass accelerating steadily?)"
            )
        forces = []
        for (force, expr), const in zip(moved, constants):
            remaining = sp.expand(expr) - const if const != 0 else expr
            if remaining == 0:
                continue
            if remaining == force.expr:
                forces.append(force)
            elif isinstance(force, Spring) and force.stiffness != 0:
                k = force.stiffness
                offset = sp.expand(-remaining / k - x)
                forces.append(replace(force, expr=-k * (x + offset), offset=offset))
            else:
                forces.append(Force(force.label, remaining))
        attached = [(m, move(p)) for m, p in self.attached]
        return FreeBody(self.mass, x, forces, attached)

    def equilibria(self) -> list:
        """Return the equilibrium positions of the coordinate, exact and sorted.

        An equilibrium x_e keeps the body at rest: the forces balance with
        x = x_e, x' = x'' = 0 and the time-varying loads left out. For a
        periodic balance the positions in one period, -P/2 < x ≤ P/2, are
        listed (a pendulum: 0 and π). The polynomial balances solved exactly
        are bounded in degree as for :meth:`symvib.EnergyModel.equilibria`.

        Raises
        ------
        NoEquilibriumError
            If there is no equilibrium, every position is one, or SymPy cannot
            list them exactly (the condition is named).

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, spring, weight
        >>> m, g, l, k = sp.symbols("m g l k", positive=True)
        >>> theta = coordinate("theta", angular=True)
        >>> FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)]).equilibria()
        [0, pi]
        >>> x = coordinate("x")
        >>> FreeBody(m, x, [weight(m, g), spring(k, x)]).equilibria()
        [g*m/k]
        """
        x = self.x
        u = sp.Dummy(str(x.func), real=True)
        balance = sp.expand(self._static_balance(u))
        shown = sp.sstr(balance.xreplace({u: x}))
        if not balance.has(u):
            if balance.is_zero:
                raise NoEquilibriumError(
                    f"every position is an equilibrium: no force restores {x} (neutral "
                    "equilibrium)"
                )
            raise NoEquilibriumError(
                f"no equilibrium: the constant load {balance} is not balanced by any force "
                f"that depends on {x}"
            )
        try:
            roots = _real_roots(balance, u, shown)
        except NoEquilibriumError as exc:      # the solver's messages speak of the dummy
            dummy = re.compile(rf"(?<![\w.]){re.escape(sp.sstr(u))}(?!\w)")
            raise NoEquilibriumError(dummy.sub(sp.sstr(x), str(exc))) from None
        if not roots:
            raise NoEquilibriumError(
                f"no equilibrium: the balance at rest {shown} = 0 has no real solution"
            )
        return roots

    def linearized(self, about=0) -> "FreeBody":
        """Return the body linearized about the equilibrium x = x_e, measured from it.

        Every force is replaced by its Taylor polynomial of first order in
        (x − x_e) and x', and the coordinate's origin is moved to x_e: the new
        x is the displacement from the equilibrium. A spring keeps its kind,
        its offset grown by x_e. The pendulum's ``-m g l sin θ`` becomes
        ``-m g l θ`` about 0 (ωn² = g/l, Eq. 7 with k = m g l, J = m l²) and
        ``+m g l θ`` about π, an unstable model.

        Raises
        ------
        NoEquilibriumError
            If ``about`` is not an equilibrium (the equilibria are listed).
        ModelError
            If ``about`` is not a constant position.

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate
        >>> m, g, l = sp.symbols("m g l", positive=True)
        >>> theta = coordinate("theta", angular=True)
        >>> pendulum = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
        >>> pendulum.linearized().equation_of_motion()
        Eq(l**2*m*Derivative(theta(t), (t, 2)), -g*l*m*theta(t))
        >>> pendulum.linearized().sdof().natural_frequency
        sqrt(g)/sqrt(l)
        >>> pendulum.linearized(about=sp.pi).sdof().stiffness
        -g*l*m
        """
        x = self.x
        x_e = sympify_strict(about, what="the equilibrium to linearize about")
        if x_e.has(t) or x_e.has(x.func) or x_e.atoms(sp.core.function.AppliedUndef):
            raise ModelError(f"about must be a constant position, got {x_e}")
        balance = self._static_balance(x_e)
        residual = _remembered(("rest", balance), lambda: sp.simplify(balance))
        if residual != 0:
            try:
                known = f"; the equilibria are {self.equilibria()}"
            except SymvibError:
                known = ""
            raise NoEquilibriumError(
                f"{x} = {x_e} is not an equilibrium: the forces at rest there sum to "
                f"{residual}, not 0{known}"
            )
        forces = []
        for force in self.forces:
            expr = _first_order(force.expr, x, x_e)
            shifted = _shift(force.expr, x, x_e)
            if isinstance(force, Damper) and expr == force.expr:
                forces.append(force)
            elif isinstance(force, Spring) and sp.expand(expr - shifted) == 0:
                forces.append(replace(force, expr=shifted, offset=force.offset + x_e))
            elif expr != 0:
                forces.append(Force(force.label, expr))
        attached = [(m, _shift(p, x, x_e)) for m, p in self.attached]
        body = FreeBody(self.mass, x, forces, attached)
        object.__setattr__(body, "linearized_from", (self, x_e))   # for the derivation's steps
        return body

    def coulomb_damped(self) -> CoulombDamped:
        """Return the dry-friction model :class:`~symvib.CoulombDamped` of this body.

        The body holds one or more :func:`symvib.friction` elements, springs
        and constant loads (measured from the static equilibrium as for
        :meth:`sdof`); their friction forces add.

        Raises
        ------
        ModelError
            If the body has no friction element, or holds viscous damping or a
            time-varying load besides it (the model of the half cycles is m x'' + k x = ∓F).

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, dry_friction, spring
        >>> m, k, mu, g = sp.symbols("m k mu g", positive=True)
        >>> x = coordinate("x")
        >>> body = FreeBody(m, x, [spring(k, x), dry_friction(mu * m * g, x)])
        >>> body.coulomb_damped().decay_per_cycle
        4*g*m*mu/k
        """
        dry = [f for f in self.forces if isinstance(f, Friction)]
        if not dry:
            raise ModelError("the body has no friction element (symvib.dry_friction); its linear "
                             "model is sdof()")
        others = [f for f in self.forces if not isinstance(f, Friction)]
        linear = FreeBody(self.mass, self.x, others, self.attached).sdof()
        for value, what in ((linear.damping, "viscous damping"), (linear.forcing, "a load")):
            if value != 0:
                raise ModelError(
                    f"a body with dry friction is modelled without {what} (found {value}): "
                    "CoulombDamped solves m x'' + k x = -F sign(x') only"
                )
        return CoulombDamped(linear.mass, linear.stiffness,
                             sp.Add(*(f.friction_force for f in dry)), coordinate=self.x)

    def has_constant_loads(self) -> bool:
        """Whether constant loads act at ``x = 0`` at rest (weight, preload)."""
        return self._static_balance(sp.Integer(0)) != 0

    def sdof(self, *, about_equilibrium: bool = True):
        """Return the linear model :class:`~symvib.SDOF` of this body.

        By default ``x`` is first measured from the static equilibrium, so the
        weight drops out (Eq. 6); pass ``about_equilibrium=False`` to keep the
        constant loads in the forcing.

        Raises
        ------
        NonlinearModelError
            If a force is not linear in ``x``, ``x'`` (the term is named); dry
            friction is named with the way to its model, :meth:`coulomb_damped`.
        NoEquilibriumError
            If constant loads act with no static equilibrium to measure from.
        """
        dry = next((f for f in self.forces if isinstance(f, Friction)), None)
        if dry is not None:
            raise NonlinearModelError(
                dry.expr, f"dry friction {dry.expr} is not linear: the body's model is "
                "coulomb_damped() (symvib.CoulombDamped), which derive() takes")
        model = SDOF.from_equation(self.equation_of_motion(), self.x)   # names a nonlinear term
        if not (about_equilibrium and self.has_constant_loads()):
            return _scaled_to_mass(model, self.total_mass)
        body = self
        if about_equilibrium and self.has_constant_loads():
            try:
                body = self.about_equilibrium()
            except NoEquilibriumError as exc:
                raise NoEquilibriumError(
                    f"{exc}; pass about_equilibrium=False to keep the constant loads in the forcing"
                ) from None
        return _scaled_to_mass(SDOF.from_equation(body.equation_of_motion(), self.x), self.total_mass)

