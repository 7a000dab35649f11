"""The energy route: Lagrange's equation from the kinetic and potential energies.

A model is given by its kinetic energy T, potential energy V, Rayleigh's
dissipation function D and the generalized force Q on one coordinate q(t).
Lagrange's equation

    d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q + ∂D/∂q̇ = Q

gives the equation of motion; for T = ½ m q̇², V = ½ k q², D = ½ c q̇² it is
the lecture note's m ẍ + c ẋ + k x = F(t) (Eq. 15). The equilibria, the
linearization about one of them, Rayleigh's frequency (T_max = V_max) and the
linear model :class:`~symvib.SDOF` follow.

With several coordinates (``EnergyModel(T, V, [x_1, x_2], forcing=[Q_1, Q_2])``)
Lagrange's equation holds for each, and the linear model is the
:class:`~symvib.MDOF` of :meth:`EnergyModel.mdof`, the same the Newton route
(:meth:`symvib.System.mdof`) gives; ``linearized(about=[…])`` expands a
nonlinear model (a double pendulum) about an equilibrium first. The list of
equilibria and Rayleigh's method stay with one coordinate.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from ._memo import Memo
from ._sympify import sympify_strict
from .errors import (
    ModelError,
    NoEquilibriumError,
    NonlinearModelError,
    SymvibError,
    SymvibTypeError,
    TimeVaryingModelError,
)
from .latex import relation_latex
from .mdof import MDOF
from .sdof import SDOF, _scaled_to_mass
from .symbols import is_coordinate, rate, t

__all__ = ["EnergyModel"]

#: expressions larger than this (SymPy's ``count_ops``) are not handed to the solver
_SOLVE_BOUND = 400
#: highest degree of a polynomial balance solved exactly, with symbolic / numeric coefficients
_SYMBOLIC_DEGREE, _NUMERIC_DEGREE = 4, 24

_T, _V, _D, _L, _Q = sp.symbols("T V D L Q")


# --- validation ---------------------------------------------------------------


def _evaluate_integrals(expr: sp.Expr, coords: tuple, what: str) -> sp.Expr:
    """``expr`` with every ``Integral`` over a distributed mass carried out.

    The integration variable must be a plain symbol, neither time nor a
    coordinate; an integral SymPy cannot evaluate is refused.
    """
    integrals = expr.atoms(sp.Integral)
    for integral in integrals:
        for variable in integral.variables:
            if variable == t or variable in coords or not isinstance(variable, sp.Symbol):
                raise ModelError(
                    f"{what} integrates over {variable}, which is "
                    + ("time" if variable == t else "not a plain symbol" if variable not in coords
                       else "the coordinate")
                    + "; integrate over a position along the body, a symbol such as y, "
                    "distinct from the coordinate and from t"
                )
    if not integrals:
        return expr
    done = expr.doit()
    left = done.atoms(sp.Integral)
    if left:
        raise ModelError(f"{what}: cannot evaluate the integral {next(iter(left))} exactly")
    return done


def _check_energy(expr: sp.Expr, coords: tuple, what: str, *, velocity: bool) -> None:
    """Refuse in ``expr`` anything but the coordinates (and, if ``velocity``, their rates)."""
    for d in expr.atoms(sp.Derivative):
        if not any(d.has(q) for q in coords):
            continue
        if d.expr not in coords or d.variables != (t,):
            raise ModelError(
                f"{what} holds {d}; energies may hold the coordinate and its first "
                "time derivative only (an acceleration belongs to the equation of motion)"
            )
        if not velocity:
            raise ModelError(
                f"{what} holds the velocity {d}; the potential energy depends on the "
                "position only (velocity-dependent effects go in the dissipation function "
                "or the kinetic energy)"
            )
    names = {q.func for q in coords}
    for f in expr.atoms(sp.core.function.AppliedUndef):
        if f in coords:
            continue
        if f.func in names:
            raise ModelError(
                f"{what} holds {f}, the coordinate at another time than t; energies hold "
                "the coordinate and its rate at the same time t"
            )
        raise ModelError(
            f"{what} holds {f}, an unknown function that is not the coordinate "
            f"{', '.join(map(str, coords))}; write a prescribed motion as an expression of t"
        )


def _rest(expr: sp.Expr, coords: tuple, positions: tuple) -> sp.Expr:
    """``expr`` at rest at ``positions``: accelerations and velocities 0, q -> position."""
    still = {rate(q, 2): 0 for q in coords} | {rate(q): 0 for q in coords}
    return expr.xreplace(still).xreplace(dict(zip(coords, positions)))


# --- Lagrange's equation, for any number of coordinates ----------------------


def _lagrange_terms(T, V, D, coords: tuple) -> tuple:
    """For each coordinate, (∂L/∂q̇, d/dt ∂L/∂q̇, ∂L/∂q, ∂D/∂q̇) with L = T − V.

    The partial derivatives are taken with each q̇ and q as a plain dummy, as
    L(q, q̇, t) is defined: SymPy's own derivative by q̇ or q(t) swaps in a
    dummy, differentiates and substitutes back for each one, several times
    the cost.
    """
    lagrangian, positions, rates = _plain(T - V, coords)
    dissipation = _plain(D, coords, positions, rates)[0]
    back = {**{v: rate(q) for q, v in zip(coords, rates)}, **dict(zip(positions, coords))}
    rows = []
    for u, v in zip(positions, rates):
        momentum = sp.diff(lagrangian, v).xreplace(back)
        rows.append((momentum, sp.diff(momentum, t), sp.diff(lagrangian, u).xreplace(back),
                     sp.diff(dissipation, v).xreplace(back)))
    return tuple(rows)


def _lagrange_equations(T, V, D, forces: tuple, coords: tuple) -> tuple:
    """``Eq(d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q + ∂D/∂q̇, Q)`` for each coordinate q."""
    return tuple(
        sp.Eq(change - dl_dq + dd_dv, force, evaluate=False)
        for (_, change, dl_dq, dd_dv), force in zip(_lagrange_terms(T, V, D, coords), forces)
    )


def _plain(expr: sp.Expr, coords: tuple, positions: tuple = (), rates: tuple = ()) -> tuple:
    """``expr`` with each q̇ and q as plain dummies (so that t shows only where explicit):
    ``positions`` and ``rates`` if given, else new ones."""
    positions = positions or tuple(sp.Dummy(f"u{i}") for i in range(len(coords)))
    rates = rates or tuple(sp.Dummy(f"v{i}") for i in range(len(coords)))
    plain = expr.xreplace({rate(q): v for q, v in zip(coords, rates)})
    return plain.xreplace(dict(zip(coords, positions))), positions, rates


def _second_order(expr: sp.Expr, coords: tuple, about: tuple) -> sp.Expr:
    """Taylor polynomial of ``expr`` of second order in (q − q_e, q̇) jointly, q measured from q_e.

    The constant term is dropped: it does not enter Lagrange's equation.
    """
    plain, shifted, rates = _plain(expr, coords)
    plain = plain.xreplace({u: q_e + u for u, q_e in zip(shifted, about)})
    variables = [*shifted, *rates]
    origin = {w: 0 for w in variables}
    polynomial = sp.Integer(0)
    gradient = [sp.diff(plain, w) for w in variables]
    for i, wi in enumerate(variables):
        polynomial += sp.simplify(gradient[i].subs(origin)) * wi
        for j in range(i, len(variables)):
            wj = variables[j]
            weight = sp.Rational(1, 2) if i == j else 1
            polynomial += weight * sp.simplify(sp.diff(gradient[i], wj).subs(origin)) * wi * wj
    back = {v: rate(q) for q, v in zip(coords, rates)}
    return sp.expand(polynomial).xreplace(back).xreplace(dict(zip(shifted, coords)))


def _linear_part(expr: sp.Expr, coords: tuple) -> sp.Expr:
    """The terms of ``expr`` of first degree in the coordinates alone, free of t."""
    plain, positions, rates = _plain(sp.expand(expr), coords)
    found = sp.Integer(0)
    for term in sp.Add.make_args(plain):
        if term.has(t, *rates) or not term.has(*positions):
            continue
        if sp.Poly(term, *positions).total_degree() == 1:
            found += term
    return found.xreplace(dict(zip(positions, coords)))


# --- equilibria of one coordinate ----------------------------------------------


def _decided_order(a: sp.Expr, b: sp.Expr) -> int:
    difference = a - b
    if difference.is_zero:
        return 0
    if difference.is_negative:
        return -1
    if difference.is_positive:
        return 1
    raise TypeError("undecided")


def _sorted(values: list) -> list:
    """``values`` in increasing order where their order is known, else in SymPy's order."""
    try:
        return sorted(values, key=functools.cmp_to_key(_decided_order))
    except TypeError:
        return sorted(values, key=sp.default_sort_key)


def _factor_roots(factor: sp.Expr, u: sp.Symbol, domain: sp.Set, shown: str, period) -> list:
    """The roots of one factor of the balance in ``domain``, or a NoEquilibriumError."""
    try:
        solutions = sp.solveset(factor, u, domain=domain)
    except (NotImplementedError, ValueError, TypeError):
        solutions = None
    if isinstance(solutions, sp.Interval) or solutions == domain:
        raise NoEquilibriumError(
            f"every position is an equilibrium: {shown} vanishes identically (neutral "
            "equilibrium, nothing restores the coordinate)"
        )
    if isinstance(solutions, sp.FiniteSet) or solutions == sp.S.EmptySet:
        return list(solutions)
    within = "" if period is None else f" in one period {domain}"
    if isinstance(solutions, sp.ConditionSet) and solutions.condition.has(u) is False:
        reason = (f"they depend on whether {solutions.condition} holds; give the symbols "
                  "values or assumptions that decide it")
    else:
        reason = (f"SymPy finds {solutions}" if solutions is not None else "SymPy cannot solve it")
        reason += "; give the symbols values, or linearize about a known equilibrium"
    raise NoEquilibriumError(
        f"cannot list the equilibria exactly: for {sp.sstr(factor)} = 0{within}, {reason}"
    )


#: The roots (or the NoEquilibriumError message) of the balances solved in this process, by
#: the balance in a standard Dummy of the coordinate's name: a periodic balance costs
#: periodicity() and solveset() half a second (a pendulum with a spring), and a derivation
#: asks for the same one each time it is run.
_SOLVED = Memo(256)


def _real_roots(balance: sp.Expr, u: sp.Symbol, shown: str) -> list:
    """All real roots of ``balance`` in ``u``, exactly; one period's worth when it is periodic.

    Solved once per process for each balance (:data:`_SOLVED`): ``u`` is replaced by a
    Dummy of the same name and assumptions, so that the messages read the same.
    """
    standard = sp.Dummy(u.name, dummy_index=-1, **u.assumptions0)   # equal to all others
    key = (balance.xreplace({u: standard}), shown, tuple(sorted(u.assumptions0.items())))

    def solved():
        try:
            return tuple(_solved_roots(balance, u, shown))
        except NoEquilibriumError as exc:        # kept as its message: no equilibrium is final
            return str(exc)

    found = _SOLVED.get_or(key, solved)
    if isinstance(found, str):
        raise NoEquilibriumError(found)
    return list(found)


def _solved_roots(balance: sp.Expr, u: sp.Symbol, shown: str) -> list:
    """:func:`_real_roots`, computed."""
    if sp.count_ops(balance) > _SOLVE_BOUND:
        raise NoEquilibriumError(
            f"the equilibrium condition {shown} = 0 is too large to solve exactly "
            f"(more than {_SOLVE_BOUND} operations)"
        )
    if balance.is_polynomial(u):
        polynomial = sp.Poly(balance, u)
        if polynomial.domain.is_ZZ or polynomial.domain.is_QQ:   # isolated exactly, quickly
            if polynomial.degree() > _NUMERIC_DEGREE:
                raise NoEquilibriumError(
                    f"the equilibrium condition is a polynomial of degree {polynomial.degree()},"
                    f" above the {_NUMERIC_DEGREE} solved exactly here"
                )
            return list(dict.fromkeys(sp.real_roots(polynomial)))
        if polynomial.degree() > _SYMBOLIC_DEGREE:
            raise NoEquilibriumError(
                f"the equilibrium condition is a polynomial of degree {polynomial.degree()} "
                f"with symbolic coefficients, above the {_SYMBOLIC_DEGREE} solved exactly "
                "here; give the symbols values"
            )
    period = sp.periodicity(balance, u) if balance.has(u) else None
    if period is not None and period.is_positive is not True:
        raise NoEquilibriumError(
            f"the equilibrium condition {shown} = 0 is periodic with the period {period}, "
            "not known to be positive; give the symbols assumptions (positive=True)"
        )
    domain = sp.S.Reals if period is None else sp.Interval(-period / 2, period / 2,
                                                           left_open=True)
    roots = []
    try:
        factors = [f for f, _ in sp.factor_list(balance)[1]]
    except sp.PolynomialError:
        factors = [balance]
    for factor in factors:
        if not factor.has(u):
            continue
        roots += _factor_roots(factor, u, domain, shown, period)
    roots = list(dict.fromkeys(roots))
    undecided = [root for root in roots if root.is_extended_real is not True]
    if undecided:
        raise NoEquilibriumError(
            f"cannot decide whether the solution {undecided[0]} of {shown} = 0 is real; give "
            "the symbols assumptions"
        )
    return _sorted(roots)


# --- the coordinates and their generalized forces -------------------------------


def _coordinates(given) -> tuple:
    """One coordinate, or a sequence of distinct ones, as a tuple."""
    several = isinstance(given, (tuple, list))
    coords = tuple(given) if several else (given,)
    if several and not coords:
        raise SymvibTypeError("coordinate must be a coordinate or a non-empty list of them, got []")
    for q in coords:
        if not is_coordinate(q):
            raise SymvibTypeError(
                "coordinate must be an applied function of t such as "
                f"symvib.coordinate('x'), got {q!r}"
            )
    if len(set(coords)) != len(coords):
        raise ModelError(f"the coordinates must be distinct, got {list(coords)}")
    return coords


def _generalized_forces(given, coords: tuple):
    """Q(t), or (Q_1(t), …) for several coordinates, each free of the coordinates."""
    several = len(coords) > 1 or isinstance(given, (tuple, list))
    if several and not isinstance(given, (tuple, list)):
        if sympify_strict(given, what="the generalized force") != 0:
            raise ModelError(
                f"a model of {len(coords)} coordinates takes one generalized force per "
                f"coordinate, forcing=[Q_1, …, Q_{len(coords)}], got {given}"
            )
        given = [0] * len(coords)
    forces = tuple(given) if several else (given,)
    if len(forces) != len(coords):
        raise ModelError(f"forcing must hold {len(coords)} generalized forces, one per "
                         f"coordinate, got {len(forces)}")
    checked = []
    for force in forces:
        force = sympify_strict(force, what="the generalized force")
        involved = [q for q in coords if force.has(q) or force.has(q.func)]
        if involved:
            raise ModelError(
                f"the generalized force must be a function of t only, got {force}, which "
                f"involves {involved[0]}; put a conservative force in the potential energy "
                "and a viscous one in the dissipation function"
            )
        checked.append(force)
    return tuple(checked) if several else checked[0]


# --- the model -----------------------------------------------------------------


@dataclass(frozen=True)
class EnergyModel:
    """A model described by its energies, for Lagrange's equation.

    Parameters
    ----------
    kinetic : expression
        The kinetic energy T(q, q̇, t); it may hold an ``Integral`` over a
        distributed mass, carried out when the model is built.
    potential : expression
        The potential energy V(q, t), a function of the position only.
    coordinate : applied function, or a list of them
        The generalized coordinate q(t), from :func:`symvib.coordinate`; a
        list ``[q_1, …, q_n]`` for several (then ``forcing`` is a list too).
    dissipation : expression
        Rayleigh's dissipation function D(q, q̇, t), ½ c q̇² for a viscous damper.
    forcing : expression, or a list of them
        The generalized force Q(t) of the loads not held in V or D, a function
        of t only; one per coordinate for several.

    Notes
    -----
    T, V and D may depend on t explicitly (a moving support, a rotating
    unbalance): Lagrange's equation holds for them as written. The
    equilibria need a model whose coefficients do not change in time.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate, t
    >>> m, g, l = sp.symbols("m g l", positive=True)
    >>> theta = coordinate("theta")
    >>> pendulum = EnergyModel(m * l**2 * theta.diff(t)**2 / 2,
    ...                        m * g * l * (1 - sp.cos(theta)), theta)
    >>> pendulum.equation_of_motion()
    Eq(g*l*m*sin(theta(t)) + l**2*m*Derivative(theta(t), (t, 2)), 0)
    >>> pendulum.equilibria()
    [0, pi]
    >>> pendulum.linearized().potential
    g*l*m*theta(t)**2/2
    >>> pendulum.linearized().sdof().natural_frequency
    sqrt(g)/sqrt(l)
    """

    kinetic: sp.Expr
    potential: sp.Expr
    coordinate: sp.Expr
    dissipation: sp.Expr = 0
    forcing: sp.Expr = 0

    def __post_init__(self) -> None:
        coords = _coordinates(self.coordinate)
        if isinstance(self.coordinate, (tuple, list)):
            object.__setattr__(self, "coordinate", coords)
        evaluated = {}
        for name, what, velocity in (("kinetic", "the kinetic energy", True),
                                     ("potential", "the potential energy", False),
                                     ("dissipation", "the dissipation function", True)):
            value = sympify_strict(getattr(self, name), what=what)
            object.__setattr__(self, name, value)
            done = _evaluate_integrals(value, coords, what)
            # carry out derivatives written unevaluated, such as d/dt (x**2)
            done = done.replace(lambda a: isinstance(a, sp.Derivative) and a.expr not in coords,
                                lambda d: d.doit())
            _check_energy(done, coords, what, velocity=velocity)
            evaluated[name] = done
        object.__setattr__(self, "forcing", _generalized_forces(self.forcing, coords))
        for q in coords:
            mass = sp.diff(evaluated["kinetic"], rate(q), 2)
            if mass == 0:
                raise ModelError(
                    f"the kinetic energy {evaluated['kinetic']} does not hold the square of the "
                    f"velocity {rate(q)}, so the model has no inertia"
                )
            if mass.is_nonpositive:
                raise ModelError(f"the kinetic energy must be positive, but d²T/d{q}'² is {mass}")
        object.__setattr__(self, "_energies", (evaluated["kinetic"], evaluated["potential"],
                                               evaluated["dissipation"]))

    # --- what the model is made of ----------------------------------------

    @property
    def coordinates(self) -> tuple:
        """The generalized coordinates, ``(q,)`` or ``(q_1, …, q_n)``."""
        return self.coordinate if isinstance(self.coordinate, tuple) else (self.coordinate,)

    @property
    def forces(self) -> tuple:
        """The generalized forces, one per coordinate."""
        return self.forcing if isinstance(self.forcing, tuple) else (self.forcing,)

    def _single(self, what: str) -> None:
        """Refuse ``what`` for a model of several coordinates."""
        if len(self.coordinates) > 1 or isinstance(self.coordinate, tuple):
            raise ModelError(
                f"{what} is for one coordinate; this model has {len(self.coordinates)} "
                f"({', '.join(map(str, self.coordinates))}): use .equations_of_motion() "
                "and .mdof()"
            )

    @property
    def energies(self) -> tuple:
        """``(T, V, D)`` with every integral carried out."""
        return self._energies

    def _terms(self):
        T, V, D = self.energies
        return _lagrange_terms(T, V, D, self.coordinates)[0]

    # --- Lagrange's equation ------------------------------------------------

    def equation_of_motion(self) -> sp.Equality:
        """Return Lagrange's equation ``Eq(d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q + ∂D/∂q̇, Q)``.

        The left side is the sum of the four terms as differentiated; the right
        side the generalized force. For T = ½ m ẋ², V = ½ k x², D = ½ c ẋ² it
        is m ẍ + c ẋ + k x = F(t) (Eq. 15).

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> m, c, k = sp.symbols("m c k", positive=True)
        >>> x = coordinate("x")
        >>> v = x.diff(t)
        >>> EnergyModel(m * v**2 / 2, k * x**2 / 2, x, dissipation=c * v**2 / 2).equation_of_motion()
        Eq(c*Derivative(x(t), t) + k*x(t) + m*Derivative(x(t), (t, 2)), 0)
        """
        self._single("equation_of_motion()")
        return self.equations_of_motion()[0]

    def equations_of_motion(self) -> list:
        """Return Lagrange's equation for each coordinate, in the coordinates' order.

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> m, k = sp.symbols("m k", positive=True)
        >>> x1, x2 = coordinate("x_1"), coordinate("x_2")
        >>> T = m * (x1.diff(t)**2 + x2.diff(t)**2) / 2
        >>> V = k * x1**2 / 2 + k * (x2 - x1)**2 / 2
        >>> chain = EnergyModel(T, V, [x1, x2])
        >>> chain.equations_of_motion()[1]
        Eq(k*(-2*x_1(t) + 2*x_2(t))/2 + m*Derivative(x_2(t), (t, 2)), 0)
        >>> chain.mdof().K
        Matrix([
        [2*k, -k],
        [ -k,  k]])
        """
        T, V, D = self.energies
        return list(_lagrange_equations(T, V, D, self.forces, self.coordinates))

    def mdof(self) -> MDOF:
        """Return the linear model :class:`~symvib.MDOF` of Lagrange's equations.

        Raises
        ------
        NonlinearModelError
            If an equation is not linear in the coordinates and their rates.
        """
        return MDOF.from_equations(self.equations_of_motion(), list(self.coordinates))

    def _static_balance(self, position: sp.Expr) -> sp.Expr:
        """The equation of motion at rest at ``position``, less the constant generalized force.

        Time-varying loads are dropped; a balance whose dependence on the
        position changes in time raises :class:`TimeVaryingModelError`.
        """
        eom, u = self.equation_of_motion(), sp.Dummy("u", real=True)
        at_rest = sp.expand(_rest(eom.lhs - eom.rhs, self.coordinates, (u,)))
        steady, varying = at_rest.as_independent(t, as_Add=True)
        if varying.has(u):
            shown = varying.xreplace({u: self.coordinate})
            raise TimeVaryingModelError(
                f"the model has no fixed equilibria: at rest its balance holds {shown}, which "
                "depends on both the position and t"
            )
        return steady.xreplace({u: position})

    def equilibria(self) -> list:
        """Return the equilibrium positions of the coordinate, exact and sorted.

        An equilibrium q_e keeps the body at rest: the equation of motion holds
        with q = q_e, q̇ = q̈ = 0 and the constant part of the generalized force
        (∂V/∂q = Q₀ when T depends on q̇ only). For a periodic balance the
        positions in one period, -P/2 < q ≤ P/2, are listed (a pendulum: 0 and π).

        Raises
        ------
        NoEquilibriumError
            If every position is an equilibrium, or SymPy cannot list the
            solutions exactly (the condition is named).
        TimeVaryingModelError
            If the balance at rest depends on the position and on t.

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> m, k, g = sp.symbols("m k g", positive=True)
        >>> x = coordinate("x")
        >>> EnergyModel(m * x.diff(t)**2 / 2, k * x**2 / 2 - m * g * x, x).equilibria()
        [g*m/k]
        """
        self._single("equilibria()")
        q = self.coordinate
        u = sp.Dummy(str(q.func), real=True)
        balance = self._static_balance(u)
        shown = sp.sstr(balance.xreplace({u: q}))
        if not balance.has(u):
            if balance.is_zero:
                raise NoEquilibriumError(
                    f"every position is an equilibrium: nothing restores {q} (neutral "
                    "equilibrium)"
                )
            if balance.is_zero is False:
                return []
        return [root.xreplace({u: q}) for root in _real_roots(balance, u, shown)]

    def linearized(self, about=0) -> EnergyModel:
        """Return the model expanded to second order about the equilibrium q = q_e.

        T, V and D are replaced by their Taylor polynomials of second order in
        (q − q_e, q̇), and the coordinate is measured from q_e, so the equation
        of motion is linear. The constant part of the generalized force, which
        the equilibrium balances, is folded into the potential (−Q₀ q) and, with
        the linear terms that cancel at the equilibrium, drops out.

        Raises
        ------
        NoEquilibriumError
            If ``about`` is not an equilibrium (the residual is named).

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> m, k, k3 = sp.symbols("m k k_3", positive=True)
        >>> x = coordinate("x")
        >>> duffing = EnergyModel(m * x.diff(t)**2 / 2, -k * x**2 / 2 + k3 * x**4 / 4, x)
        >>> duffing.equilibria()
        [-sqrt(k)/sqrt(k_3), 0, sqrt(k)/sqrt(k_3)]
        >>> duffing.linearized(about=sp.sqrt(k / k3)).potential
        k*x(t)**2
        """
        if isinstance(self.coordinate, tuple):
            return self._linearized_several(about)
        q = self.coordinate
        q_e = sympify_strict(about, what="the equilibrium to linearize about")
        if q_e.has(t) or q_e.has(q.func):
            raise ModelError(f"about must be a constant position, got {q_e}")
        residual = sp.simplify(self._static_balance(q_e))
        if residual != 0:
            try:
                known = f"; the equilibria are {self.equilibria()}"
            except SymvibError:
                known = ""
            raise NoEquilibriumError(
                f"{q} = {q_e} is not an equilibrium: the balance at rest there is {residual}, "
                f"not 0{known}"
            )
        T, V, D = self.energies
        steady = sp.expand(self.forcing).as_independent(t, as_Add=True)[0]
        coords, about_e = self.coordinates, (q_e,)
        T2 = _second_order(T, coords, about_e)
        V2 = _second_order(V - steady * q, coords, about_e)
        D2 = _second_order(D, coords, about_e)
        linear_T, linear_V = _linear_part(T2, coords), _linear_part(V2, coords)
        if sp.simplify(linear_V - linear_T) == 0:   # the balance at q_e, written in T and V
            T2, V2 = sp.expand(T2 - linear_T), sp.expand(V2 - linear_V)
        return EnergyModel(T2, V2, q, dissipation=D2, forcing=sp.expand(self.forcing - steady))

    def _linearized_several(self, about) -> EnergyModel:
        """:meth:`linearized` for several coordinates, ``about`` one position per coordinate."""
        coords = self.coordinates
        about = [0] * len(coords) if about == 0 else about
        if not isinstance(about, (list, tuple)) or len(about) != len(coords):
            raise ModelError(f"about must hold {len(coords)} positions, one per coordinate, "
                             f"got {about!r}")
        about = tuple(sympify_strict(a, what="the equilibrium to linearize about") for a in about)
        if any(a.has(t) or any(a.has(q.func) for q in coords) for a in about):
            raise ModelError(f"about must hold constant positions, got {list(about)}")
        for q, equation in zip(coords, self.equations_of_motion()):
            at_rest = sp.expand(_rest(equation.lhs - equation.rhs, coords, about))
            residual = sp.simplify(at_rest.as_independent(t, as_Add=True)[0])
            if residual != 0:
                raise NoEquilibriumError(f"{list(about)} is not an equilibrium: the balance of "
                                         f"{q} at rest there is {residual}, not 0")
        steady = [sp.expand(f).as_independent(t, as_Add=True)[0] for f in self.forces]
        T, V, D = self.energies
        T2, V2, D2 = (_second_order(e, coords, about) for e in
                      (T, V - sum(f * q for f, q in zip(steady, coords)), D))
        linear_T, linear_V = _linear_part(T2, coords), _linear_part(V2, coords)
        if sp.simplify(linear_V - linear_T) == 0:
            T2, V2 = sp.expand(T2 - linear_T), sp.expand(V2 - linear_V)
        return EnergyModel(T2, V2, list(coords), dissipation=D2,
                           forcing=[sp.expand(f - f0) for f, f0 in zip(self.forces, steady)])

    def sdof(self) -> SDOF:
        """Return the linear model :class:`~symvib.SDOF` of the equation of motion.

        Raises
        ------
        NonlinearModelError
            If the equation of motion is not linear (the term is named); use
            :meth:`linearized` first.

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> m, k = sp.symbols("m k", positive=True)
        >>> x = coordinate("x")
        >>> EnergyModel(3 * m * x.diff(t)**2 / 4, k * x**2 / 2, x).sdof()  # a rolling cylinder
        SDOF(mass=3*m/2, damping=0, stiffness=k, forcing=0, coordinate=x(t))
        """
        self._single("sdof()")
        try:
            model = SDOF.from_equation(self.equation_of_motion(), self.coordinate)
        except NonlinearModelError as exc:
            raise NonlinearModelError(
                exc.term,
                f"{exc}; linearize about an equilibrium first: "
                "EnergyModel.linearized(about=...), the equilibria from .equilibria()",
            ) from None
        velocity = sp.Dummy("v")
        inertia = sp.diff(self.kinetic.subs(self.coordinate.diff(t), velocity), velocity, 2).doit()
        return _scaled_to_mass(model, inertia)     # d2T/dq'2: W/g stays W/g

    def effective_mass(self, about=0) -> sp.Expr:
        """Return m_eff = ∂²T/∂q̇² of the model linearized about ``about``.

        For a spring of mass m_s under a mass m it is m + m_s/3.

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> m, m_s, k, l = sp.symbols("m m_s k l", positive=True)
        >>> x, y = coordinate("x"), sp.Symbol("y")
        >>> T = m * x.diff(t)**2 / 2 + sp.Integral(m_s / l * (y / l * x.diff(t))**2 / 2, (y, 0, l))
        >>> EnergyModel(T, k * x**2 / 2, x).effective_mass()
        m + m_s/3
        """
        T2 = self.linearized(about).energies[0]
        return sp.expand(sp.diff(T2, rate(self.coordinate), 2))

    def effective_stiffness(self, about=0) -> sp.Expr:
        """Return k_eff = ∂²V/∂q² of the model linearized about ``about`` (m g l for a pendulum)."""
        V2 = self.linearized(about).energies[1]
        return sp.diff(V2, self.coordinate, 2)

    def rayleigh_frequency(self, about=0) -> sp.Expr:
        """Return ωn from T_max = V_max for q = A sin ωn t (Rayleigh's method).

        The model is first linearized about ``about``; for T = ½ m_eff q̇² and
        V = ½ k_eff q² the kinetic energy is greatest at q = 0, q̇ = A ωn, the
        potential at q = A, and T_max = V_max gives ωn = sqrt(k_eff/m_eff)
        (Eq. 7). Damping does not enter.

        Raises
        ------
        ModelError
            If the linearized T holds q or t, or V holds t (no single harmonic
            motion), or V has a maximum at ``about`` (no oscillation).

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> m, k = sp.symbols("m k", positive=True)
        >>> x = coordinate("x")
        >>> EnergyModel(3 * m * x.diff(t)**2 / 4, k * x**2 / 2, x).rayleigh_frequency()
        sqrt(6)*sqrt(k)/(3*sqrt(m))
        """
        self._single("rayleigh_frequency()")
        model = self.linearized(about)
        q = model.coordinate
        T2, V2, _ = model.energies
        plain_T, (u,), _ = _plain(T2, (q,))
        plain_V, _, _ = _plain(V2, (q,))
        if plain_T.has(u, t) or plain_V.has(t):
            raise ModelError(
                f"Rayleigh's method needs T = m_eff*{q.func}'**2/2 and V = k_eff*{q.func}**2/2 "
                f"after linearization, got T = {T2} and V = {V2}"
            )
        amplitude = sp.Dummy("A", positive=True)
        t_max = T2.xreplace({rate(q): amplitude})        # T at q = 0, q' = A ωn, per ωn²
        v_max = V2.xreplace({q: amplitude})
        if v_max.is_nonpositive:
            raise ModelError(
                f"the potential energy {V2} has no minimum at {q} = {sympify_strict(about, what='about')}: "
                "the equilibrium is unstable and there is no oscillation (T_max = V_max has "
                "no real frequency)"
            )
        return sp.sqrt(sp.cancel(v_max / t_max))

    # --- derivation and display ---------------------------------------------

    def steps(self) -> list:
        """Return the derivation as rows (title, relation, justification, equation).

        The rows are T, V, D, the Lagrangian, its derivatives ∂L/∂q̇,
        d/dt ∂L/∂q̇ and ∂L/∂q, ∂D/∂q̇ and the equation of motion, each relation
        a true SymPy identity (the derivatives written out unevaluated on the
        left). ``Step(*row)`` of :mod:`symvib.derivation` builds each step.
        """
        self._single("steps()")
        q, v = self.coordinate, rate(self.coordinate)
        T, V, D = self.energies
        lagrangian = T - V
        momentum, change, dl_dq, dd_dv = self._terms()
        rows = [("Kinetic energy", sp.Eq(_T, self.kinetic, evaluate=False),
                 "the kinetic energy of the moving masses", None)]
        if T != self.kinetic:
            rows.append(("Kinetic energy, integrated", sp.Eq(_T, T, evaluate=False),
                         "the integral over the distributed mass carried out", None))
        rows += [
            ("Potential energy", sp.Eq(_V, self.potential, evaluate=False),
             "the energy stored in the springs and by gravity", None),
            ("Dissipation function", sp.Eq(_D, self.dissipation, evaluate=False),
             "Rayleigh's dissipation function of the dampers" if D != 0 else "no damping", None),
            ("Lagrangian", sp.Eq(_L, lagrangian, evaluate=False), "L = T − V", None),
            ("Generalized momentum ∂L/∂q̇", sp.Eq(sp.Derivative(lagrangian, v), momentum,
                                                        evaluate=False),
             "differentiate L by the velocity", None),
            ("Its rate d/dt ∂L/∂q̇", sp.Eq(sp.Derivative(momentum, t), change,
                                                   evaluate=False),
             "differentiate in time", None),
            ("Derivative ∂L/∂q", sp.Eq(sp.Derivative(lagrangian, q), dl_dq, evaluate=False),
             "differentiate L by the coordinate, the velocity held fixed", None),
        ]
        if D != 0:
            rows.append(("Damping term ∂D/∂q̇",
                         sp.Eq(sp.Derivative(D, v), dd_dv, evaluate=False),
                         "differentiate D by the velocity", None))
        try:
            self.sdof()
            cite = "Eq. 15"
        except SymvibError:
            cite = None
        rows.append(("Lagrange's equation", self.equation_of_motion(),
                     "d/dt ∂L/∂q̇ − ∂L/∂q + ∂D/∂q̇ = Q, with Q the generalized force", cite))
        return rows

    def _repr_latex_(self) -> str:
        """T, V (and D, Q where present) in textbook notation."""
        parts = [relation_latex(sp.Eq(_T, self.kinetic, evaluate=False)),
                 relation_latex(sp.Eq(_V, self.potential, evaluate=False))]
        if self.dissipation != 0:
            parts.append(relation_latex(sp.Eq(_D, self.dissipation, evaluate=False)))
        several = len(self.forces) > 1
        for i, force in enumerate(self.forces, 1):
            if force != 0:
                name = sp.Symbol(f"Q_{i}") if several else _Q
                parts.append(relation_latex(sp.Eq(name, force, evaluate=False)))
        return "$\\displaystyle " + ", \\quad ".join(parts) + "$"
