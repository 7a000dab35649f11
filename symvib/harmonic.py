"""Harmonic motion x = A sin ωt and its derivatives (Eqs. 1-4, Fig. 1)."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._sympify import sympify_strict
from .errors import ModelError
from .symbols import t

__all__ = ["HarmonicMotion"]


@dataclass(frozen=True)
class HarmonicMotion:
    """The harmonic motion ``x = A sin(ω t)``: the projection of a point moving
    round a circle of radius A at angular speed ω (Fig. 1, Eq. 1).

    Parameters
    ----------
    amplitude : expression
        A, nonzero and constant.
    omega : expression
        ω > 0, constant.

    Raises
    ------
    SymvibTypeError
        If a value is a string or not an expression.
    ModelError
        If A is zero, ω is not positive, a value depends on t, or is NaN or infinite.

    Examples
    --------
    >>> import sympy as sp
    >>> A, w = sp.symbols("A omega", positive=True)
    >>> motion = HarmonicMotion(A, w)
    >>> motion.velocity
    A*omega*cos(omega*t)
    >>> motion.velocity_lead, motion.acceleration_lead
    (pi/2, pi)
    >>> motion.period, motion.frequency
    (2*pi/omega, omega/(2*pi))
    """

    amplitude: sp.Expr
    omega: sp.Expr

    def __post_init__(self) -> None:
        amplitude = sympify_strict(self.amplitude, what="amplitude A")
        omega = sympify_strict(self.omega, what="angular frequency omega")
        for name, value in (("amplitude A", amplitude), ("angular frequency omega", omega)):
            if value.has(t):
                raise ModelError(f"{name} must be constant, got {value}, which depends on t")
        if amplitude.is_zero:
            raise ModelError("amplitude A must be nonzero, got 0 (a body at rest has no phase)")
        if omega.is_nonpositive or omega.is_extended_real is False:
            raise ModelError(f"angular frequency omega must be positive, got {omega}")
        object.__setattr__(self, "amplitude", amplitude)
        object.__setattr__(self, "omega", omega)

    @property
    def displacement(self) -> sp.Expr:
        """x = A sin ωt (Eq. 1)."""
        return self.amplitude * sp.sin(self.omega * t)

    @property
    def velocity(self) -> sp.Expr:
        """ẋ = ωA cos ωt (Eq. 3)."""
        return sp.diff(self.displacement, t)

    @property
    def acceleration(self) -> sp.Expr:
        """ẍ = -ω²A sin ωt = -ω² x (Eq. 4)."""
        return sp.diff(self.displacement, t, 2)

    @property
    def period(self) -> sp.Expr:
        """τ = 2π/ω (Eq. 2)."""
        return 2 * sp.pi / self.omega

    @property
    def frequency(self) -> sp.Expr:
        """f = 1/τ = ω/(2π) (Eq. 2)."""
        return 1 / self.period

    def shifted(self, lead) -> sp.Expr:
        """``A sin(ωt + lead)``, unevaluated, as Eqs. 3-4 write it."""
        lead = sympify_strict(lead, what="phase lead")
        return self.amplitude * sp.sin(sp.Add(self.omega * t, lead, evaluate=False), evaluate=False)

    @property
    def velocity_lead(self) -> sp.Expr:
        """The phase by which the velocity leads the displacement: π/2 (Eq. 3)."""
        return self._lead(self.velocity / self.omega)

    @property
    def acceleration_lead(self) -> sp.Expr:
        """The phase by which the acceleration leads the displacement: π (Eq. 4)."""
        return self._lead(self.acceleration / self.omega**2)

    def _repr_latex_(self) -> str:
        """x = A sin ωt with its period τ = 2π/ω (Eqs. 1-2)."""
        return (f"$\\displaystyle x = {sp.latex(self.displacement)},\\quad "
                f"\\tau = {sp.latex(self.period)}$")

    def _lead(self, signal: sp.Expr) -> sp.Expr:
        """The lead φ in [0, 2π) with ``signal = A sin(ωt + φ)``, found and checked."""
        wt = self.omega * t
        cos_part = sp.simplify(signal.subs(t, 0) / self.amplitude)                   # sin φ
        sin_part = sp.simplify(signal.subs(t, sp.pi / (2 * self.omega)) / self.amplitude)  # cos φ
        lead = sp.atan2(cos_part, sin_part) % (2 * sp.pi)
        if sp.simplify(sp.expand_trig(self.amplitude * sp.sin(wt + lead)) - signal) != 0:
            raise ModelError(f"{signal} is not a harmonic of {self.displacement}")
        return lead
