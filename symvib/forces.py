"""Forces on a body and the elements that produce them.

Convention, stated once for all of symvib: a force is the force *on the body*,
positive along the coordinate ``x`` (the lecture note takes x positive downward, so the
weight is ``+m g`` and a stretched spring pulls back with ``-k x``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ._sympify import sympify_strict
from ._validate import constant, real
from .errors import SymvibTypeError
from .symbols import g, is_coordinate, rate, t

__all__ = ["Force", "Spring", "Damper", "TorsionalSpring", "TorsionalDamper", "as_force",
           "spring", "damper", "torsional_spring", "torsional_damper", "is_torsional", "weight",
           "harmonic_force", "EquivalentStiffness", "Friction", "dry_friction"]

@dataclass(frozen=True)
class Force:
    """A labelled force acting on the body, positive along the coordinate.

    Parameters
    ----------
    label : str
        What the force is ("spring", "weight", ...), used in derivations.
    expr : sympy expression
        The force as a function of the coordinate, its derivatives and ``t``.

    Examples
    --------
    >>> import sympy as sp
    >>> Force("push", sp.Symbol("P"))
    Force(label='push', expr=P)
    """

    label: str
    expr: sp.Expr

    def __post_init__(self) -> None:
        if not isinstance(self.label, str) or not self.label:
            raise SymvibTypeError(f"a force's label must be a non-empty string, got {self.label!r}")
        object.__setattr__(self, "expr", real(self.expr, f"force {self.label!r}"))


@dataclass(frozen=True)
class EquivalentStiffness:
    """Where a spring's stiffness comes from: an element of :mod:`symvib.stiffness`.

    Built by :func:`symvib.equivalent_stiffness` (or a model file's stiffness
    table) and passed as the stiffness of :func:`spring` or
    :func:`torsional_spring`, so that the derivation shows the step
    "Equivalent stiffness": k = definition = formula (= value).

    Attributes
    ----------
    element : str
        The element, as a textbook names it ("springs in series", "cantilever").
    name : str
        The function of :mod:`symvib.stiffness` that gives it ("series").
    definition : Expr
        The relation the element defines, in its own symbols (``1/(1/k_1 + 1/k_2)``).
    formula : Expr
        The exact equivalent stiffness in those symbols (``k_1*k_2/(k_1 + k_2)``).
    values : tuple of (Symbol, Expr) pairs
        The numeric values substituted into the formula, if any.
    """

    element: str
    name: str
    definition: sp.Expr
    formula: sp.Expr
    values: tuple = ()

    @property
    def value(self) -> sp.Expr:
        """The stiffness the spring has: the formula with the values substituted."""
        return self.formula.xreplace(dict(self.values))

    def xreplace(self, values) -> "EquivalentStiffness":
        """The same element with more ``values`` substituted (the formula stays symbolic)."""
        used = {key: value for key, value in dict(values).items()
                if key in self.formula.free_symbols}
        if not used:
            return self
        return EquivalentStiffness(self.element, self.name, self.definition, self.formula,
                                   tuple({**dict(self.values), **used}.items()))


@dataclass(frozen=True)
class Spring(Force):
    """A linear spring's restoring force ``-k (x + offset)``; built by :func:`spring`."""

    stiffness: sp.Expr = field(default=sp.Integer(0), kw_only=True)
    offset: sp.Expr = field(default=sp.Integer(0), kw_only=True)
    equivalent: EquivalentStiffness | None = field(default=None, kw_only=True, compare=False)

    def __post_init__(self) -> None:
        super().__post_init__()
        stiffness = constant(self.stiffness, "spring stiffness k", sign="nonnegative",
                              hint=_AS_EXPRESSION)
        object.__setattr__(self, "stiffness", stiffness)
        object.__setattr__(self, "offset", real(self.offset, "spring offset"))


@dataclass(frozen=True)
class Damper(Force):
    """A viscous dashpot's force ``-c x'``; built by :func:`damper`."""

    coefficient: sp.Expr = field(default=sp.Integer(0), kw_only=True)

    def __post_init__(self) -> None:
        super().__post_init__()
        coefficient = constant(self.coefficient, "damping coefficient c", sign="nonnegative",
                                hint=_AS_EXPRESSION)
        object.__setattr__(self, "coefficient", coefficient)


@dataclass(frozen=True)
class TorsionalSpring(Spring):
    """A torsional spring's restoring moment ``-k_t (θ + offset)``; built by :func:`torsional_spring`."""


@dataclass(frozen=True)
class TorsionalDamper(Damper):
    """A torsional damper's moment ``-c_t θ'``; built by :func:`torsional_damper`."""


def as_force(value, *, index: int = 0) -> Force:
    """Return ``value`` as a :class:`Force`; a plain expression gets a generic label."""
    if isinstance(value, Force):
        return value
    if isinstance(value, (sp.core.relational.Relational, str, bool)) or not (
        isinstance(value, (sp.Basic, int, float)) or hasattr(value, "__float__")
    ):
        raise SymvibTypeError(
            f"force #{index + 1} must be a Force or a SymPy expression, got "
            f"{type(value).__name__} {value!r}"
        )
    return Force(f"F{index + 1}", value)


_AS_EXPRESSION = "; write a nonlinear or time-varying force as a plain expression"


def _is_deformation(x) -> bool:
    """A coordinate, or a linear combination of coordinates such as x_1 - x_2 (a coupling)."""
    if is_coordinate(x):
        return True
    if not isinstance(x, sp.Expr) or isinstance(x, (sp.Number, sp.Symbol)):
        return False
    coordinates = [f for f in x.atoms(sp.core.function.AppliedUndef) if is_coordinate(f)]
    if not coordinates or x.atoms(sp.Derivative):
        return False
    rest = x.xreplace({f: 0 for f in coordinates})
    # d/dx_i through a symbol standing for x_i(t), which is how SymPy differentiates with
    # respect to a function: 2 ms a coupling spring that way, a tenth of it this way
    standing = {f: sp.Dummy() for f in coordinates}
    plain = x.xreplace(standing)
    try:
        slopes = [plain.diff(s_) for s_ in standing.values()]
    except (TypeError, ValueError):
        return False
    linear = all(t not in slope.free_symbols and not slope.has(*standing.values())
                 for slope in slopes)
    return linear and not rest.has(t)


def _require_coordinate(x, what: str) -> None:
    if what in ("spring", "damper", "torsional_spring", "torsional_damper") and \
            _is_deformation(x):
        return
    if not is_coordinate(x):
        raise SymvibTypeError(
            f"{what} needs the coordinate as an applied function of t such as "
            f"symvib.coordinate('x'), got {x!r}"
        )


def spring(k, x, offset=0) -> Spring:
    """Return the restoring force ``-k (x + offset)`` of a linear spring.

    Parameters
    ----------
    k : expression or EquivalentStiffness
        Stiffness (Hooke's law, F = k x, N/m); an :class:`EquivalentStiffness`
        (:func:`symvib.equivalent_stiffness`) gives its value and is shown in
        the derivation.
    x : applied function or expression
        The coordinate ``x(t)``, or the spring's deformation between two bodies
        such as ``x_1 - x_2`` (a coupling spring of a :class:`symvib.System`:
        listed on one body, it pulls the other with the reaction).
    offset : expression
        The spring's extension when ``x = 0``; with ``x`` measured from the
        unstretched length it is 0, from the static equilibrium it is the
        static deflection Δ (Eq. 5). It may depend on t (a moving support).

    Raises
    ------
    SymvibTypeError
        If ``x`` is not a coordinate, or a value is a string or not an expression.
    ModelError
        If ``k`` is negative, depends on t or ``x``, or is NaN or infinite.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> k, Delta = sp.symbols("k Delta", positive=True)
    >>> spring(k, coordinate("x"), offset=Delta).expr
    -k*(Delta + x(t))
    """
    _require_coordinate(x, "spring")
    k, equivalent = _stiffness_of(k)
    k = constant(k, "spring stiffness k", sign="nonnegative", hint=_AS_EXPRESSION)
    offset = real(offset, "spring offset")
    return Spring("spring", -k * (x + offset), stiffness=k, offset=offset, equivalent=equivalent)


def _stiffness_of(k) -> tuple:
    """``(stiffness, EquivalentStiffness or None)`` of a spring's ``k``."""
    return (k.value, k) if isinstance(k, EquivalentStiffness) else (k, None)


def damper(c, x) -> Damper:
    """Return the viscous damping force ``-c x'`` (Eq. 14: F_d = c x').

    Raises
    ------
    SymvibTypeError
        If ``x`` is not a coordinate, or ``c`` is a string or not an expression.
    ModelError
        If ``c`` is negative, depends on t or ``x``, or is NaN or infinite.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> damper(sp.Symbol("c"), coordinate("x")).expr
    -c*Derivative(x(t), t)
    """
    _require_coordinate(x, "damper")
    c = constant(c, "damping coefficient c", sign="nonnegative", hint=_AS_EXPRESSION)
    return Damper("damper", -c * rate(x), coefficient=c)


def torsional_spring(k_t, theta, offset=0) -> Spring:
    """Return the restoring moment ``-k_t (theta + offset)`` of a torsional spring.

    The moment on the body about its axis, positive along the angle θ; a shaft
    of torsional stiffness k_t = G J/l (:func:`symvib.stiffness.shaft`) is one.

    Parameters
    ----------
    k_t : expression or EquivalentStiffness
        Torsional stiffness (N·m/rad), or the element that gives it.
    theta : applied function
        The angle θ(t), best made by ``symvib.coordinate("theta", angular=True)``.
    offset : expression
        The spring's twist when θ = 0.

    Raises
    ------
    SymvibTypeError
        If ``theta`` is not a coordinate.
    ModelError
        If ``k_t`` is negative, depends on t or θ, or is not real.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> k_t = sp.Symbol("k_t", positive=True)
    >>> moment = torsional_spring(k_t, coordinate("theta", angular=True))
    >>> moment.label, moment.expr
    ('torsional spring', -k_t*theta(t))
    """
    _require_coordinate(theta, "torsional_spring")
    k_t, equivalent = _stiffness_of(k_t)
    k_t = constant(k_t, "torsional stiffness k_t", sign="nonnegative", hint=_AS_EXPRESSION)
    offset = sympify_strict(offset, what="torsional spring offset")
    return TorsionalSpring("torsional spring", -k_t * (theta + offset), stiffness=k_t,
                           offset=offset, equivalent=equivalent)


def torsional_damper(c_t, theta) -> Damper:
    """Return the viscous damping moment ``-c_t theta'`` of a torsional damper.

    Raises
    ------
    SymvibTypeError
        If ``theta`` is not a coordinate.
    ModelError
        If ``c_t`` is negative, depends on t or θ, or is not real.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> torsional_damper(sp.Symbol("c_t"), coordinate("theta", angular=True)).expr
    -c_t*Derivative(theta(t), t)
    """
    _require_coordinate(theta, "torsional_damper")
    c_t = constant(c_t, "torsional damping coefficient c_t", sign="nonnegative",
                   hint=_AS_EXPRESSION)
    return TorsionalDamper("torsional damper", -c_t * rate(theta), coefficient=c_t)


@dataclass(frozen=True)
class Friction(Force):
    """Dry (Coulomb) friction ``-F sign(x')``, opposing the velocity; built by :func:`dry_friction`."""

    friction_force: sp.Expr = field(default=sp.Integer(0), kw_only=True)

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "friction_force", constant(
            self.friction_force, "friction force F", sign="positive", hint=_AS_EXPRESSION))


def dry_friction(F, x) -> Friction:
    """Return the dry-friction force ``-F sign(x')`` of a body sliding on a surface.

    Kinetic (Coulomb) friction of magnitude F = μ N opposes the velocity and
    does not depend on its size. A body with this force is not linear: its
    model is :class:`symvib.CoulombDamped` (:meth:`FreeBody.coulomb_damped
    <symvib.FreeBody.coulomb_damped>`; :func:`symvib.derive` takes that route).

    Parameters
    ----------
    F : expression
        The friction force F = μ N > 0 (``mu * m * g`` on a horizontal surface).
    x : applied function
        The coordinate ``x(t)``.

    Raises
    ------
    SymvibTypeError
        If ``x`` is not a coordinate.
    ModelError
        If ``F`` is not positive or depends on t or ``x``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> mu, m, g = sp.symbols("mu m g", positive=True)
    >>> dry_friction(mu * m * g, coordinate("x")).expr
    -g*m*mu*sign(Derivative(x(t), t))
    """
    _require_coordinate(x, "dry_friction")
    F = constant(F, "friction force F", sign="positive", hint=_AS_EXPRESSION)
    return Friction("friction", -F * sp.sign(rate(x)), friction_force=F)


def is_torsional(force) -> bool:
    """Whether ``force`` is the moment of a torsional element (spring or damper)."""
    return isinstance(force, (TorsionalSpring, TorsionalDamper))


def weight(m, g=g) -> Force:
    """Return the weight ``m g`` (x positive downward; Eq. 5: w = m g).

    Raises
    ------
    ModelError
        If ``m`` is not positive or not constant.

    Examples
    --------
    >>> import sympy as sp
    >>> weight(sp.Symbol("m")).expr
    g*m
    """
    m = constant(m, "mass", sign="positive")
    return Force("weight", m * sympify_strict(g, what="gravity g"))


def harmonic_force(F0, omega, phase=0) -> Force:
    """Return the harmonic force ``F0 sin(omega t + phase)`` (Eq. 29).

    Raises
    ------
    ModelError
        If ``omega`` is not positive, or a value depends on t or is NaN or infinite.

    Examples
    --------
    >>> import sympy as sp
    >>> F0, w = sp.symbols("F_0 omega", positive=True)
    >>> harmonic_force(F0, w).expr
    F_0*sin(omega*t)
    """
    F0 = constant(F0, "force amplitude F0")
    omega = constant(omega, "forcing frequency omega", sign="positive")
    phase = constant(phase, "forcing phase")
    return Force("harmonic force", F0 * sp.sin(omega * t + phase))
