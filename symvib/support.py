"""Support (base) motion given by its acceleration: m z'' + c z' + k z = −m a(t).

The support of a mass on a spring k and a dashpot c moves with acceleration
a(t); the motion of the mass relative to the support, z = x − y, obeys

    m z'' + c z' + k z = −m a(t),

the equation of motion (Eq. 15) with the inertia force −m a(t) of the
moving frame as its load. The absolute acceleration of the mass is
x'' = z'' + a = −(c z' + k z)/m, what an accelerometer on it reads.

Two kinds of acceleration:

* a symbolic a(t) — harmonic, a pulse or impulse of :mod:`symvib.loads`, any
  forcing :meth:`symvib.SDOF.response` accepts: :func:`support_motion` returns a
  :class:`SupportMotion`, whose ``model`` is the :class:`symvib.SDOF` in z and
  whose responses are exact and verified as that model's are;
* a sampled record (an earthquake accelerogram: times and accelerations,
  uniform or not) as an :class:`AccelerationRecord`: the response at the samples
  by the exact piecewise-linear recurrence (:class:`RecordedSupportMotion`),
  and the response spectrum of a record (:func:`response_spectrum`).

The recurrence. Between two samples the record is taken as linear, and for a
linear load the ODE has an exact solution; the state w = (z, z', u, u') with
u = −a obeys w' = M w with the constant matrix

    M = [[0, 1, 0, 0], [−k/m, −c/m, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]]

on each interval (u' the slope (u₁ − u₀)/h), so w(t + h) = exp(M h) w(t)
exactly (Van Loan's block form of the exponential). This is the
Nigam–Jennings recurrence (the same exact piecewise-linear solution),
computed from the matrix exponential rather than from its closed-form
coefficients because (i) it holds for every damping case, undamped,
critically and overdamped included (the closed forms are written for ζ < 1),
and (ii) it does not lose digits when ω h is small (the closed-form
coefficients subtract terms of order 1/(ω h)² and 1/(ω h)³ that nearly
cancel). The exponential is evaluated by scaling and squaring of its Taylor
series, batched over the intervals and the periods in numpy (one
exponential per distinct step length and period), so that ``import symvib``
needs no scipy.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from ._sympify import sympify_strict
from ._validate import constant
from .errors import ModelError, SymvibTypeError
from .sdof import SDOF
from .symbols import coordinate as make_coordinate
from .symbols import t

__all__ = [
    "AccelerationRecord",
    "RecordResponse",
    "RecordedSupportMotion",
    "ResponseSpectrum",
    "SupportMotion",
    "response_spectrum",
    "support_motion",
]


# --- a symbolic support acceleration ---------------------------------------------------


@dataclass(frozen=True)
class SupportMotion:
    """The relative motion z = x − y of a mass whose support accelerates as a(t).

    Attributes
    ----------
    model : SDOF
        ``SDOF(m, c, k, -m a(t), coordinate=z)``: m z'' + c z' + k z = −m a(t).
    acceleration : Expr
        a(t), the support's acceleration.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import t
    >>> motion = support_motion(1, 0, 4, 8 * sp.Heaviside(t, 1))
    >>> motion.model.equation_of_motion()
    Eq(4*z(t) + Derivative(z(t), (t, 2)), -8*Heaviside(t, 1))
    >>> motion.response(0, 0)
    Eq(z(t), 2*cos(2*t) - 2)
    >>> motion.absolute_acceleration(0, 0)
    8 - 8*cos(2*t)
    """

    model: SDOF
    acceleration: sp.Expr

    def response(self, z0=None, v0=None, case=None) -> sp.Equality:
        """``Eq(z(t), ...)``: the relative response with z(0) = z0, z'(0) = v0.

        That of :meth:`symvib.SDOF.response` for the model (harmonic forcing:
        transient plus steady state; pulses and impulses: the Laplace route of
        :mod:`symvib.transient`), verified there.
        """
        return self.model.response(z0, v0, case=case)

    def absolute_acceleration(self, z0=None, v0=None, case=None) -> sp.Expr:
        """x'' = z'' + a = −(c z' + k z)/m, from the relative response."""
        z = self.response(z0, v0, case=case).rhs
        m, c, k = self.model.mass, self.model.damping, self.model.stiffness
        return sp.expand(-(c * sp.diff(z, t) + k * z) / m)


# --- a sampled record ---------------------------------------------------------------


def _array(values, name: str) -> np.ndarray:
    if isinstance(values, (str, bytes, sp.Basic)):
        raise SymvibTypeError(f"{name} must be a 1-D array of numbers, got {values!r}")
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError) as error:
        raise SymvibTypeError(f"{name} must be a 1-D array of numbers, got {values!r}") from error
    if array.ndim != 1:
        raise ModelError(f"{name} must be one-dimensional, got an array of shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ModelError(f"{name} must be finite: it holds NaN or inf")
    array.setflags(write=False)
    return array


@dataclass(frozen=True)
class AccelerationRecord:
    """A sampled support acceleration: a(times[i]) = values[i], linear in between.

    Parameters
    ----------
    times : array_like
        Strictly increasing sample times (uniform or not), at least two.
    values : array_like
        The accelerations at those times, the same length.

    Examples
    --------
    >>> record = AccelerationRecord([0, 0.01, 0.02], [0, 1.5, -0.5])
    >>> record.times.tolist(), record.values.tolist()
    ([0.0, 0.01, 0.02], [0.0, 1.5, -0.5])
    """

    times: np.ndarray = field(compare=False)
    values: np.ndarray = field(compare=False)

    def __post_init__(self) -> None:
        times, values = _array(self.times, "times"), _array(self.values, "values")
        if times.size < 2:
            raise ModelError(f"a record needs at least two samples, got {times.size}")
        if times.shape != values.shape:
            raise ModelError(f"times and values must have the same length, got {times.size} "
                             f"and {values.size}")
        steps = np.diff(times)
        if np.any(steps <= 0):
            first = int(np.argmax(steps <= 0))
            raise ModelError(f"times must be strictly increasing; times[{first + 1}] = "
                             f"{times[first + 1]} follows times[{first}] = {times[first]}")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "values", values)


@dataclass(frozen=True)
class RecordResponse:
    """The response to a record at its samples (numpy arrays, one value per sample).

    Attributes
    ----------
    times : ndarray
    displacement : ndarray
        z, the displacement relative to the support.
    velocity : ndarray
        z'.
    absolute_acceleration : ndarray
        x'' = z'' + a = −(c z' + k z)/m.
    """

    times: np.ndarray = field(compare=False)
    displacement: np.ndarray = field(compare=False)
    velocity: np.ndarray = field(compare=False)
    absolute_acceleration: np.ndarray = field(compare=False)


def _expm(M: np.ndarray) -> np.ndarray:
    """exp(M) for a stack of small matrices (…, n, n): Taylor series, scaling and squaring.

    Scaled so that the norm is at most 1/2, the series to 18 terms leaves a
    truncation error below 1e-21 of the scaled exponential.
    """
    norm = np.max(np.sum(np.abs(M), axis=-2), axis=-1)             # the 1-norm of each
    squarings = np.maximum(0, np.ceil(np.log2(np.maximum(norm, 1e-300) / 0.5))).astype(int)
    scaled = M / (2.0 ** squarings)[..., None, None]
    identity = np.broadcast_to(np.eye(M.shape[-1]), M.shape)
    result, term = identity.copy(), identity.copy()
    for n in range(1, 19):
        term = term @ scaled / n
        result = result + term
    for step in range(int(squarings.max(initial=0))):
        again = squarings > step
        result[again] = result[again] @ result[again]
    return result


def _propagators(m: float, c, k, steps: np.ndarray) -> np.ndarray:
    """exp(M h) for each (c, k) pair and step h: shape (len(c), len(steps), 4, 4)."""
    c, k = np.atleast_1d(c), np.atleast_1d(k)
    M = np.zeros((c.size, 4, 4))
    M[:, 0, 1] = 1.0
    M[:, 1, 0] = -k / m
    M[:, 1, 1] = -c / m
    M[:, 1, 2] = 1.0
    M[:, 2, 3] = 1.0
    return _expm(M[:, None] * steps[None, :, None, None])


_MATRICES = 200_000        # at most this many 4 × 4 propagators at once (25 MB)


def _march(m: float, c, k, record: AccelerationRecord, z0, v0) -> tuple:
    """z and z' at the samples, shape (len(c), len(times)): the exact recurrence."""
    times, u = record.times, -record.values                   # the load per unit mass, −a
    steps = np.diff(times)
    distinct, which = np.unique(steps, return_inverse=True)
    c, k = np.broadcast_arrays(np.atleast_1d(np.asarray(c, float)),
                               np.atleast_1d(np.asarray(k, float)))
    chunk = max(1, _MATRICES // distinct.size)               # bound the memory of the E stack
    if c.size > chunk:
        parts = [_march(m, c[i:i + chunk], k[i:i + chunk], record, z0, v0)
                 for i in range(0, c.size, chunk)]
        return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    E = _propagators(m, c, k, distinct)                         # (P, distinct, 4, 4)
    slopes = np.diff(u) / steps
    P = E.shape[0]
    z = np.empty((P, times.size))
    v = np.empty((P, times.size))
    z[:, 0], v[:, 0] = z0, v0
    for i, j in enumerate(which):
        e = E[:, j]
        z[:, i + 1] = (e[:, 0, 0] * z[:, i] + e[:, 0, 1] * v[:, i]
                       + e[:, 0, 2] * u[i] + e[:, 0, 3] * slopes[i])
        v[:, i + 1] = (e[:, 1, 0] * z[:, i] + e[:, 1, 1] * v[:, i]
                       + e[:, 1, 2] * u[i] + e[:, 1, 3] * slopes[i])
    return z, v


def _number(value: sp.Expr, name: str) -> float:
    if value.free_symbols:
        raise ModelError(f"a recorded support acceleration needs a numeric {name}, got {value}; "
                         "substitute values first")
    return float(value)


@dataclass(frozen=True)
class RecordedSupportMotion:
    """A mass on k and c whose support follows an :class:`AccelerationRecord`.

    Attributes
    ----------
    model : SDOF
        ``SDOF(m, c, k, coordinate=z)``, numeric; its load is −m a(t) of the record.
    record : AccelerationRecord

    Examples
    --------
    >>> record = AccelerationRecord([0, 1, 2], [0, 1, 1])
    >>> result = support_motion(1, 0, 1, record).response()
    >>> [round(float(v), 12) for v in result.displacement]   # z(1) = sin(1) - 1
    [0.0, -0.158529015192, -0.932173557982]
    """

    model: SDOF
    record: AccelerationRecord = field(compare=False)

    def response(self, z0=0, v0=0) -> RecordResponse:
        """z, z' and the absolute acceleration at the record's samples.

        The exact solution for the record linear between samples (see the
        module docstring), from z(times[0]) = z0, z'(times[0]) = v0.
        """
        z0 = float(constant(z0, "z0"))
        v0 = float(constant(v0, "v0"))
        m, c, k = (_number(getattr(self.model, n), n) for n in ("mass", "damping", "stiffness"))
        z, v = _march(m, c, k, self.record, z0, v0)
        z, v = z[0], v[0]
        return RecordResponse(self.record.times, z, v, -(c * v + k * z) / m)


def support_motion(mass, damping, stiffness, acceleration, *, coordinate=None):
    """Return the relative-coordinate model m z'' + c z' + k z = −m a(t) of a moving support.

    Parameters
    ----------
    mass, damping, stiffness : expression
        m > 0, c and k as for :class:`symvib.SDOF`.
    acceleration : expression or AccelerationRecord
        a(t), the support's acceleration: an expression of t (any forcing
        :meth:`symvib.SDOF.response` accepts), or a sampled record.
    coordinate : applied function, optional
        The relative coordinate, ``z(t)`` by default.

    Returns
    -------
    SupportMotion or RecordedSupportMotion
        For an expression, the exact symbolic route; for a record, the
        piecewise-linear exact recurrence (numpy arrays). Both have
        ``.model`` and ``.response(z0, v0)``.

    Raises
    ------
    ModelError
        For a bad model (as :class:`symvib.SDOF`), an acceleration that depends
        on the coordinate, or a record with a symbolic model.
    SymvibTypeError
        For an acceleration that is neither (a string, a bare array: wrap it
        as ``AccelerationRecord(times, values)``).

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import t
    >>> support_motion(2, 0, 8, 3 * sp.sin(t)).model.forcing
    -6*sin(t)
    """
    z = make_coordinate("z") if coordinate is None else coordinate
    if isinstance(acceleration, AccelerationRecord):
        model = SDOF(mass, damping, stiffness, coordinate=z)
        for name in ("mass", "damping", "stiffness"):
            _number(getattr(model, name), name)
        return RecordedSupportMotion(model, acceleration)
    if isinstance(acceleration, (np.ndarray, list, tuple)):
        raise SymvibTypeError(
            "a sampled acceleration must be given as AccelerationRecord(times, values), "
            f"got a bare {type(acceleration).__name__}"
        )
    a = sympify_strict(acceleration, what="support acceleration a(t)")
    model = SDOF(mass, damping, stiffness, -sp.sympify(mass) * a, coordinate=z)
    return SupportMotion(model, a)


# --- the response spectrum of a record ------------------------------------------------


@dataclass(frozen=True)
class ResponseSpectrum:
    """The peak responses of SDOF systems of one damping ratio to a record, per period.

    Attributes
    ----------
    periods : ndarray
        τn = 2π/ωn.
    zeta : float
    displacement : ndarray
        Sd = max |z| over the samples, from rest.
    pseudo_velocity : ndarray
        ωn Sd.
    pseudo_acceleration : ndarray
        ωn² Sd.
    """

    periods: np.ndarray = field(compare=False)
    zeta: float
    displacement: np.ndarray = field(compare=False)
    pseudo_velocity: np.ndarray = field(compare=False)
    pseudo_acceleration: np.ndarray = field(compare=False)


def response_spectrum(record: AccelerationRecord, periods, zeta=0.05) -> ResponseSpectrum:
    """Return the displacement and pseudo-acceleration spectra of a record.

    Parameters
    ----------
    record : AccelerationRecord
    periods : array_like
        Natural periods τn > 0 (Eq. 11).
    zeta : float
        The damping ratio ζ >= 0 of every oscillator (Eq. 23), 5 % by default.

    Returns
    -------
    ResponseSpectrum
        Sd(τn) = max |z| at the samples of z'' + 2ζωn z' + ωn² z = −a(t) from
        rest, ωn Sd and ωn² Sd; all periods marched at once (vectorized).

    Notes
    -----
    The peak is taken at the samples; between samples it can be larger by
    O((ωn h)²) relative, so keep h well below τn/10 (resample the record
    linearly otherwise: the response to the linear record is unchanged).

    Examples
    --------
    A step of the support acceleration, a = 1 from t = 0, doubles the static
    z = a/ωn² of an undamped oscillator: ωn² max|z| = 2 at every period.

    >>> record = AccelerationRecord(np.linspace(0, 2, 201), np.ones(201))
    >>> spectrum = response_spectrum(record, [0.5, 1.0], zeta=0)
    >>> spectrum.pseudo_acceleration.round(12).tolist()
    [2.0, 2.0]
    """
    if not isinstance(record, AccelerationRecord):
        raise SymvibTypeError(f"record must be an AccelerationRecord, got {record!r}")
    periods = _array(periods, "periods")
    if periods.size == 0 or np.any(periods <= 0):
        raise ModelError("periods must be positive (and at least one)")
    z = float(constant(zeta, "damping ratio zeta", sign="nonnegative"))
    wn = 2 * np.pi / periods
    disp, _ = _march(1.0, 2 * z * wn, wn**2, record, 0.0, 0.0)
    peak = np.max(np.abs(disp), axis=1)
    return ResponseSpectrum(periods, z, peak, wn * peak, wn**2 * peak)
