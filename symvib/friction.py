"""Dry (Coulomb) friction and the equivalent viscous damping of any dissipation.

A mass on a spring sliding on a dry surface obeys m x'' + k x = -F sign(x'),
F = μ N the kinetic friction force. The lecture note's models are viscous; this
is the other damping a course meets. On each half cycle the sign of x' is
fixed, the equation is linear, and its solution is a cosine about the shifted
center -F sign(x')/k; the amplitude drops by 2F/k per half cycle and the mass
sticks as soon as it comes to rest inside the dead band |x| <= F/k, where the
spring cannot overcome static friction (taken equal to the kinetic one).

:func:`equivalent_viscous_damping` gives the dashpot c_eq = ΔW/(π ω X²) that
dissipates the same energy per cycle of harmonic motion; the Coulomb and
hysteretic cases are its examples.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

import sympy as sp

from ._sympify import sympify_strict
from ._validate import constant
from ._validate import coordinate as checked_coordinate
from ._verify import require_zero
from .errors import ModelError, SymvibTypeError, VerificationError
from .symbols import omega_n, t

__all__ = ["CoulombDamped", "HalfCycle", "equivalent_viscous_damping", "MAX_HALF_CYCLES"]

#: The default bound on the number of half cycles a free response may have.
MAX_HALF_CYCLES = 10_000


class HalfCycle(NamedTuple):
    """One half cycle of a Coulomb-damped free response, in exact terms.

    On ``start <= t < end`` the mass moves one way and
    ``x = center + (x_i - center) cos(ωn (t - start)) + (v_i/ωn) sin(ωn (t - start))``,
    a cosine of ``amplitude`` sqrt((x_i - center)² + (v_i/ωn)²) about ``center``
    = -F sign(x')/k.
    """

    start: sp.Expr
    end: sp.Expr
    center: sp.Expr
    amplitude: sp.Expr


class _Motion(NamedTuple):
    """The free motion in closed form: the first half cycle, then ``count`` from rest.

    The first half cycle starts from the general state (x0, v0) and ends at
    rest at ``first_stop``. Each later one starts at rest at
    ``side_j (magnitude - 2 j F/k)``, j = 0 .. count-1, with ``side_j`` alternating
    from ``side``, lasts π/ωn and loses 2F/k of |x|. No list is built here,
    so the stop and the rest position cost the same for any count.
    """

    first: HalfCycle | None       # None: at rest inside the dead band, it never moves
    x0: sp.Expr
    v0: sp.Expr
    count: int
    side: int
    magnitude: sp.Expr
    band: sp.Expr
    half_period: sp.Expr
    rest: sp.Expr

    @property
    def stop_time(self) -> sp.Expr:
        if self.first is None:
            return sp.Integer(0)
        return self.first.end + self.count * self.half_period

    def later(self):
        """Each later half cycle, as (HalfCycle, start position)."""
        side, start, amplitude = self.side, self.first.end, self.magnitude - self.band
        offset = self.first.end - self.half_period          # 0 when the motion starts at rest
        for j in range(self.count):
            end = (j + 2) * self.half_period
            end = end + offset if offset else end
            yield (HalfCycle(start, end, side * self.band, amplitude),
                   side * (amplitude + self.band))
            side, start, amplitude = -side, end, amplitude - 2 * self.band


def _sign_of(expr: sp.Expr, what: str) -> int:
    """-1, 0 or 1: the sign of ``expr``, or a ModelError when the assumptions do not decide it."""
    if expr.is_zero:
        return 0
    for value, holds in ((1, expr.is_positive), (-1, expr.is_negative)):
        if holds:
            return value
    simple = sp.simplify(expr)
    if simple.is_zero:
        return 0
    for value, holds in ((1, simple.is_positive), (-1, simple.is_negative)):
        if holds:
            return value
    raise ModelError(
        f"cannot decide the sign of {what} = {simple} from the values or assumptions given; "
        "give numbers, or symbols with assumptions (positive=True) that decide it"
    )


def _real(value, what: str) -> sp.Expr:
    expr = sympify_strict(value, what=what)
    if expr.is_extended_real is False:
        raise ModelError(f"{what} must be real, got {expr}")
    if expr.has(t) or expr.atoms(sp.core.function.AppliedUndef):
        raise ModelError(f"{what} must be a constant, got {expr}")
    return expr


@lru_cache(maxsize=64)
def _motion(band: sp.Expr, wn: sp.Expr, x0: sp.Expr, v0: sp.Expr, limit: int) -> _Motion:
    """The free motion from (x0, v0) to the stop, for the dead band ``band`` = F/k."""
    half_period = sp.pi / wn
    direction = _sign_of(v0, "the initial velocity v0")
    if direction == 0:
        outside = _sign_of(sp.Abs(x0) - band, "|x0| - F/k")
        if outside <= 0:                     # at rest inside the dead band: it never moves
            return _Motion(None, x0, v0, 0, 0, sp.Integer(0), band, half_period, x0)
        direction = -_sign_of(x0, "x0")      # the spring pulls it back toward x = 0
    center = -direction * band
    radius = sp.sqrt((x0 - center) ** 2 + (v0 / wn) ** 2)
    # the first half cycle ends where x' first vanishes, at x = center + direction*radius
    first = HalfCycle(sp.Integer(0), sp.atan2(sp.Abs(v0) / wn, direction * (x0 - center)) / wn,
                      center, radius)
    stop = center + direction * radius
    if _sign_of(sp.Abs(stop) - band, "|x| - F/k at the end of the first half cycle") <= 0:
        return _Motion(first, x0, v0, 0, 0, sp.Integer(0), band, half_period, _tidy(stop))
    side = _sign_of(stop, "the position where the mass first comes to rest")
    magnitude = side * stop
    ratio = sp.simplify((magnitude - band) / (2 * band))
    if not ratio.is_number or ratio.is_extended_real is False:
        raise ModelError(
            "cannot count the half cycles: (|x1| - F/k)/(2F/k) = "
            f"{ratio} is not a number, with x1 = {_tidy(stop)} the position where the "
            "mass first comes to rest; give x0, v0 as numbers or as multiples of F/k"
        )
    count = int(sp.ceiling(ratio))
    if count + 1 > limit:
        raise ModelError(
            f"the free response has {count + 1} half cycles, more than the limit of {limit} "
            "(max_half_cycles): the friction force is tiny beside the spring force k*x0"
        )
    final_side = side if count % 2 == 0 else -side
    return _Motion(first, x0, v0, count, side, magnitude, band, half_period,
                   _tidy(final_side * (magnitude - 2 * band * count)))


def _tidy(expr: sp.Expr) -> sp.Expr:
    return expr if expr.is_number else sp.simplify(expr)


@dataclass(frozen=True)
class CoulombDamped:
    """A mass on a spring with dry friction: m x'' + k x = -F sign(x').

    Parameters
    ----------
    mass, stiffness : expression
        m > 0 and k > 0; floats are taken as exact rationals.
    friction_force : expression
        F = μ N > 0, the kinetic friction force (see :meth:`from_friction_coefficient`).
    coordinate : applied function, optional
        The coordinate, ``x(t)`` by default.

    Raises
    ------
    ModelError
        If a parameter is not known to be positive (named in the message).

    Examples
    --------
    >>> import sympy as sp
    >>> m, k, F = sp.symbols("m k F", positive=True)
    >>> model = CoulombDamped(m, k, F)
    >>> model.decay_per_cycle
    4*F/k
    >>> model.equation_of_motion()
    Eq(k*x(t) + m*Derivative(x(t), (t, 2)), -F*sign(Derivative(x(t), t)))
    >>> model.rest_position(10*F/k, 0), model.stop_time(10*F/k, 0)
    (0, 5*pi*sqrt(m)/sqrt(k))
    """

    mass: sp.Expr
    stiffness: sp.Expr
    friction_force: sp.Expr
    coordinate: sp.Expr | None = None

    def __post_init__(self) -> None:
        x = checked_coordinate(self.coordinate)
        object.__setattr__(self, "coordinate", x)
        for name in ("mass", "stiffness", "friction_force"):
            value = sympify_strict(getattr(self, name), what=name)
            if value.has(t) or value.atoms(sp.core.function.AppliedUndef):
                raise ModelError(f"{name} must be a constant, got {value}")
            object.__setattr__(self, name, constant(value, name, sign="positive", decided=True))

    @classmethod
    def from_friction_coefficient(cls, mass, stiffness, coefficient, normal_force,
                                  **options) -> "CoulombDamped":
        """Build the model with F = μ N from the coefficient of friction and the normal force.

        Examples
        --------
        >>> import sympy as sp
        >>> m, k, mu, g = sp.symbols("m k mu g", positive=True)
        >>> CoulombDamped.from_friction_coefficient(m, k, mu, m*g).friction_force
        g*m*mu
        """
        mu = constant(coefficient, "coefficient of friction mu", sign="positive", decided=True)
        normal = constant(normal_force, "normal_force", sign="positive", decided=True)
        return cls(mass, stiffness, mu * normal, **options)

    # --- the textbook's quantities ------------------------------------------

    @property
    def natural_frequency(self) -> sp.Expr:
        """ωn = sqrt(k/m), the frequency of every half cycle (friction does not change it)."""
        return sp.sqrt(self.stiffness / self.mass)

    @property
    def dead_band(self) -> sp.Expr:
        """F/k: the mass sticks when it stops with |x| <= F/k."""
        return self.friction_force / self.stiffness

    @property
    def decay_per_cycle(self) -> sp.Expr:
        """4F/k, the amplitude lost in each full cycle (2F/k per half cycle)."""
        return 4 * self.friction_force / self.stiffness

    def equation_of_motion(self) -> sp.Equality:
        """``Eq(m x'' + k x, -F sign(x'))``."""
        x = self.coordinate
        return sp.Eq(self.mass * x.diff(t, 2) + self.stiffness * x,
                     -self.friction_force * sp.sign(x.diff(t)))

    # --- the free response ---------------------------------------------------

    def _motion(self, x0, v0, max_half_cycles: int) -> _Motion:
        if isinstance(max_half_cycles, bool) or not isinstance(max_half_cycles, int):
            raise SymvibTypeError(f"max_half_cycles must be an integer, got {max_half_cycles!r}")
        if max_half_cycles < 1:
            raise ModelError(f"max_half_cycles must be at least 1, got {max_half_cycles}")
        return _motion(self.dead_band, self.natural_frequency,
                       _real(x0, "x0"), _real(v0, "v0"), max_half_cycles)

    def half_cycles(self, x0, v0=0, *, max_half_cycles: int = MAX_HALF_CYCLES
                    ) -> tuple[HalfCycle, ...]:
        """Return each half cycle of the free response as (start, end, center, amplitude).

        Empty when the mass starts at rest inside the dead band |x0| <= F/k.

        Raises
        ------
        ModelError
            If the count of half cycles exceeds ``max_half_cycles``, or the
            assumptions do not decide a sign or the count.

        Examples
        --------
        >>> model = CoulombDamped(1, 4, 1)          # ωn = 2, F/k = 1/4
        >>> for cycle in model.half_cycles(1):
        ...     print(cycle)
        HalfCycle(start=0, end=pi/2, center=1/4, amplitude=3/4)
        HalfCycle(start=pi/2, end=pi, center=-1/4, amplitude=1/4)
        """
        motion = self._motion(x0, v0, max_half_cycles)
        if motion.first is None:
            return ()
        return (motion.first,) + tuple(cycle for cycle, _ in motion.later())

    def stop_time(self, x0, v0=0, *, max_half_cycles: int = MAX_HALF_CYCLES) -> sp.Expr:
        """Return the time at which the mass comes to rest for good (0 if it never moves).

        Examples
        --------
        >>> CoulombDamped(1, 4, 1).stop_time(1)
        pi
        """
        return self._motion(x0, v0, max_half_cycles).stop_time

    def rest_position(self, x0, v0=0, *, max_half_cycles: int = MAX_HALF_CYCLES) -> sp.Expr:
        """Return where the mass sticks, inside the dead band |x| <= F/k.

        Examples
        --------
        >>> CoulombDamped(1, 4, 1).rest_position(1)
        0
        >>> CoulombDamped(1, 4, 1).rest_position(1, 2)
        7/4 - sqrt(41)/4
        """
        return self._motion(x0, v0, max_half_cycles).rest

    def free_response(self, x0, v0=0, *, max_half_cycles: int = MAX_HALF_CYCLES
                      ) -> sp.Equality:
        """Return ``Eq(x(t), Piecewise(...))``, exact per half cycle up to the stop.

        Parameters
        ----------
        x0, v0 : expression
            The initial displacement and velocity.
        max_half_cycles : int
            Refuse a response with more half cycles than this (10,000 by default).

        Returns
        -------
        Equality
            ``x(t)`` is, on each half cycle [t_i, t_{i+1}),
            ``c_i + (x_i - c_i) cos(ωn (t - t_i)) + (v_i/ωn) sin(ωn (t - t_i))`` with
            the center c_i = ∓F/k opposite to the motion, and the rest position
            from the stop on; a constant if the mass never moves. Each piece is
            checked in its equation m x'' + k x = ∓F, and x and x' are checked
            continuous at every switch.

        Raises
        ------
        ModelError
            If the count of half cycles exceeds ``max_half_cycles`` or cannot be decided.

        Examples
        --------
        >>> CoulombDamped(1, 4, 1).free_response(1)
        Eq(x(t), Piecewise((3*cos(2*t)/4 + 1/4, t < pi/2), (cos(2*t)/4 - 1/4, t < pi), (0, True)))
        >>> CoulombDamped(1, 4, 1).free_response(1/5)
        Eq(x(t), 1/5)
        """
        motion = self._motion(x0, v0, max_half_cycles)
        x = self.coordinate
        if motion.first is None:
            return sp.Eq(x, motion.rest)
        wn, first = self.natural_frequency, motion.first
        residual = self._residual
        # the first half cycle, from the general state (x0, v0)
        piece = (first.center + (motion.x0 - first.center) * sp.cos(wn * t)
                 + motion.v0 / wn * sp.sin(wn * t))
        require_zero(residual(piece, first.center), what="the first half cycle")
        stop = motion.rest if motion.count == 0 else motion.side * motion.magnitude
        for order, value in ((0, stop), (1, 0)):
            require_zero(piece.diff(t, order).subs(t, first.end) - value,
                         what="the end of the first half cycle")
        pieces = [(piece, sp.StrictLessThan(t, first.end, evaluate=False))]
        if motion.count:
            # every later half cycle is c_j + side*A_j*cos(ωn t - θ), θ = ωn t_1: a cosine
            # about its center (checked once, generically) that is (-1)^j at its start
            # t_1 + jπ/ωn, where x' vanishes (checked once for an integer j)
            theta = wn * first.end
            shared = sp.cos(wn * t - theta)
            center, amplitude = sp.Dummy("c"), sp.Dummy("A")
            require_zero(residual(center + amplitude * shared, center),
                         what="a later half cycle")
            j = sp.Dummy("j", integer=True)
            switch = first.end + j * motion.half_period
            # expanded, the phase at the switch is j π (no simplify needed)
            require_zero(sp.expand_trig(sp.expand(shared.subs(t, switch))) - (-1) ** j,
                         what="the phase at a switch")
            require_zero(sp.expand(shared.diff(t).subs(t, switch)), what="x' at a switch")
            # each later half cycle starts at rest where the one before stopped and
            # loses 2F/k: from rest at X about c, x = c + (X - c) cos(ωn τ) stops at 2c - X
            X = sp.Dummy("X")
            require_zero((center + (X - center) * sp.cos(wn * t)).subs(t, motion.half_period)
                         - (2 * center - X), what="the stop of a later half cycle")
            for cycle, _ in motion.later():
                pieces.append((cycle.center + motion.side * cycle.amplitude * shared,
                               sp.StrictLessThan(t, cycle.end, evaluate=False)))
            last = pieces[-1][0]
            for order, value in ((0, motion.rest), (1, 0)):
                require_zero(last.diff(t, order).subs(t, motion.stop_time) - value,
                             what="the stop of the Coulomb-damped response")
        band = self.dead_band
        if _sign_of(sp.Abs(motion.rest) - band, "|rest position| - F/k") > 0:
            raise VerificationError("the Coulomb-damped response stops outside the dead band")
        return sp.Eq(x, sp.Piecewise(*pieces, (motion.rest, True), evaluate=False),
                     evaluate=False)

    def _residual(self, piece: sp.Expr, center: sp.Expr) -> sp.Expr:
        """m x'' + k x - k c: zero where x' has one sign and -F sign(x') = k c."""
        return self.mass * piece.diff(t, 2) + self.stiffness * piece - self.stiffness * center

    def steps(self) -> list[tuple[str, sp.Basic, str, str | None]]:
        """The derivation as ``(title, relation, justification, equation)`` rows.

        Rows in the field order of :class:`symvib.derivation.Step`: the
        equation of motion, one half cycle's solution (checked in its
        equation), the decay per cycle, and the stop condition.

        Examples
        --------
        >>> [row[0] for row in CoulombDamped(1, 4, 1).steps()]  # doctest: +NORMALIZE_WHITESPACE
        ['Equation of motion', 'Natural frequency', 'One half cycle', 'Decay per half cycle',
         'Decay per cycle', 'Stop condition']
        """
        x, F, k, m = self.coordinate, self.friction_force, self.stiffness, self.mass
        name = x.func.__name__
        start, t_i = sp.Symbol(f"{name}_i", positive=True), sp.Symbol("t_i", nonnegative=True)
        band = self.dead_band
        half = band + (start - band) * sp.cos(omega_n * (t - t_i))
        require_zero((m * half.diff(t, 2) + k * half - F).subs(omega_n, self.natural_frequency),
                     what="derivation step 'One half cycle'")
        following = half.subs(t, t_i + sp.pi / omega_n)
        require_zero(following - (2 * band - start), what="derivation step 'Decay per half cycle'")
        loss = sp.Symbol(f"Delta{name}")
        return [
            ("Equation of motion", self.equation_of_motion(),
             "Newton's second law with the spring and dry friction F = μN, which opposes "
             "the velocity", None),
            ("Natural frequency", sp.Eq(omega_n, self.natural_frequency, evaluate=False),
             "ωn² = k/m: friction does not change the frequency of a half cycle", "Eq. 7"),
            ("One half cycle", sp.Eq(x, half, evaluate=False),
             f"moving from rest at {name}_i > F/k toward 0, x' < 0 and m x'' + k x = F: "
             "a cosine about the shifted center F/k", None),
            ("Decay per half cycle",
             sp.Eq(x.subs(t, t_i + sp.pi / omega_n), 2 * band - start, evaluate=False),
             f"after π/ωn the mass stops at 2F/k − {name}_i: the amplitude drops by 2F/k", None),
            ("Decay per cycle", sp.Eq(loss, self.decay_per_cycle, evaluate=False),
             "two half cycles: a linear (not exponential) decay, 4F/k per cycle", None),
            ("Stop condition",
             sp.And(sp.Eq(x.diff(t), 0), sp.Le(sp.Abs(x), band)),
             "the mass sticks where it comes to rest with |k x| <= F: the spring cannot "
             "overcome static friction", None),
        ]


def equivalent_viscous_damping(energy_per_cycle, omega, amplitude) -> sp.Expr:
    """Return c_eq = ΔW/(π ω X²), the dashpot that dissipates ΔW per cycle at X sin(ω t).

    Parameters
    ----------
    energy_per_cycle : expression
        ΔW >= 0, the energy dissipated in one cycle of harmonic motion.
    omega : expression
        ω > 0, the frequency of that motion.
    amplitude : expression
        X > 0, its amplitude.

    Raises
    ------
    ModelError
        If ΔW is negative or ω or X is not positive (named).

    Notes
    -----
    A dashpot c moving as X sin(ω t) dissipates ∮ c x' dx = π c ω X² per cycle;
    c_eq matches that to ΔW.

    Examples
    --------
    Coulomb friction dissipates 4 F X per cycle:

    >>> import sympy as sp
    >>> F, X, w, beta, k = sp.symbols("F X omega beta k", positive=True)
    >>> equivalent_viscous_damping(4*F*X, w, X)
    4*F/(pi*X*omega)

    hysteretic damping π β k X²:

    >>> equivalent_viscous_damping(sp.pi*beta*k*X**2, w, X)
    beta*k/omega
    """
    work = constant(energy_per_cycle, "energy_per_cycle", sign="nonnegative", decided=True)
    w = constant(omega, "omega", sign="positive", decided=True)
    X = constant(amplitude, "amplitude", sign="positive", decided=True)
    return work / (sp.pi * w * X**2)
