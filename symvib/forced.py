"""Forced harmonic vibration: steady state, total response, nondimensional forms.

The model ``m x'' + c x' + k x = F(t)`` driven by ``F0 sin(ω t + ψ)`` (Eq. 29;
``cos`` and sums of harmonics by superposition) has the steady state
``x_p = X sin(ω t + ψ - φ)`` (Eq. 30) with

    X = F0 / sqrt((k - m ω²)² + (c ω)²)        (Eq. 31, 33)
    φ = atan2(c ω, k - m ω²)  in [0, π]         (Eq. 32, 34)

and in the frequency ratio r = ω/ωn and the damping ratio ζ

    X k / F0 = 1 / sqrt((1 - r²)² + (2 ζ r)²)    (Eq. 35)
    φ = atan2(2 ζ r, 1 - r²)                     (Eq. 36)

For the rotating unbalance F0 = m e ω² (Eq. 37), which gives Eqs. 38-41.
The total response adds the transient of the model's damping case, fitted so
that the sum meets the initial conditions; an undamped model driven at ω = ωn
gets the secular solution ``-F0 t cos(ωn t + ψ) / (2 m ωn)``. Every result is
substituted back into its equation (and initial conditions) before it is
returned.

Arranged to be evaluated (:mod:`symvib.numeric`): the curves in r write
1 - r² as (1 - r)(1 + r), exact in floating point near resonance, and the
all-case total response takes the transients that are finite and accurate at
every ζ (x0 damped_cos + (v0 + σ x0) damped_sinc), so that ``lambdify`` of any
of them is accurate and raises no warning.

"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import sympy as sp
from sympy.simplify.fu import TR8

from ._memo import Memo
from ._validate import constant, initial_conditions
from ._verify import is_identically_zero, solves, starts_at
from .curves import magnification_factor, phase_angle
from .damping import DampingCase, cases_to_build
from .errors import (
    ModelError,
    NonHarmonicForcingError,
    ResonanceError,
    VerificationError,
)
from .free import case_model, _free_response, stable_free_response
from .loads import FourierSeries, fourier_series
from .symbols import r as r_symbol
from .symbols import t
from .symbols import zeta as zeta_symbol

__all__ = ["HarmonicResponse", "SteadyState", "NondimensionalForm", "PeriodicSteadyState"]


# --- the forcing as harmonics -----------------------------------------------


@dataclass(frozen=True)
class _Harmonic:
    """One harmonic of the forcing, F0 sin(ω t + ψ)."""

    amplitude: sp.Expr
    frequency: sp.Expr
    phase: sp.Expr

    def force(self, frequency=None) -> sp.Expr:
        w = self.frequency if frequency is None else frequency
        return self.amplitude * sp.sin(w * t + self.phase)


def _sinusoid(dep: sp.Expr):
    """``(ω, ψ)`` with ``dep = sin(ω t + ψ)`` (``cos`` as ψ + π/2), or None."""
    if not isinstance(dep, (sp.sin, sp.cos)):
        return None
    arg = dep.args[0]
    w = sp.diff(arg, t)
    offset = sp.expand(arg - w * t)
    if w.has(t) or offset.has(t):
        return None
    return w, (offset if isinstance(dep, sp.sin) else offset + sp.pi / 2)


def _check_frequency(w: sp.Expr, term: sp.Expr) -> None:
    """Refuse a forcing frequency ω that is not a positive constant, or not known to be one.

    :func:`symvib._validate.constant` accepts an undecided sign; the steady
    state asks more, since its phase φ in [0, π] is the lag only for ω > 0.
    """
    constant(w, f"the frequency of the forcing term {term}", sign="positive")
    if not w.is_positive:
        raise ModelError(
            f"cannot tell that the frequency {w} of the forcing term {term} is positive "
            "(omega = 0 is a static load, omega < 0 a reversed one); declare its symbols "
            "positive=True"
        )


def _split_forcing(forcing: sp.Expr) -> tuple[sp.Expr, tuple[_Harmonic, ...]]:
    """The constant part of ``forcing`` and its harmonics, one per frequency."""
    static = sp.Integer(0)
    found: list[tuple[sp.Expr, sp.Expr, sp.Expr]] = []
    pending = [(term, None) for term in sp.Add.make_args(sp.expand(forcing))]
    while pending:
        term, origin = pending.pop(0)              # origin: the term it was rewritten from
        if not term.has(t):
            static += term
            continue
        coeff, dep = term.as_independent(t, as_Add=False)
        parsed = _sinusoid(dep)
        if parsed is None:
            linear = TR8(dep) if origin is None else dep    # products, powers to sums, once
            if linear != dep:
                pending += [(part, term) for part in sp.Add.make_args(sp.expand(coeff * linear))]
                continue
            raise NonHarmonicForcingError(term if origin is None else origin, forcing)
        _check_frequency(parsed[0], term)
        found.append((coeff, *parsed))
    harmonics = []
    for w in _distinct(w for _, w, _ in found):
        same = [(a, p) for a, w2, p in found if w2 == w]
        harmonics.append(_combine(same, w))
    return static, tuple(h for h in harmonics if not h.amplitude.is_zero)


def _distinct(values) -> list:
    seen: list = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return sorted(seen, key=lambda v: (not v.is_number, float(v) if v.is_number else 0, str(v)))


def _combine(terms, w) -> _Harmonic:
    """One harmonic from several of the same frequency (phasor sum), amplitude >= 0."""
    if len(terms) == 1:
        (amplitude, phase), = terms
    else:
        re = sp.simplify(sp.Add(*(a * sp.cos(p) for a, p in terms)))
        im = sp.simplify(sp.Add(*(a * sp.sin(p) for a, p in terms)))
        amplitude, phase = sp.sqrt(re**2 + im**2), sp.atan2(im, re)
    if amplitude.is_negative:                        # -F sin(θ) = F sin(θ ± π)
        amplitude = -amplitude
        phase = phase - sp.pi if phase.is_positive else phase + sp.pi
    return _Harmonic(amplitude, w, phase)


# --- steady state (Eqs. 30-34, 38-39) -----------------------------------------


@dataclass(frozen=True)
class HarmonicResponse:
    """The steady response X sin(ω t + ψ - φ) to one harmonic F0 sin(ω t + ψ).

    Attributes
    ----------
    force_amplitude, frequency, force_phase : expression
        F0 (>= 0 when its sign is known), ω > 0 and ψ of the force.
    amplitude : expression
        X = F0 / sqrt((k - m ω²)² + (c ω)²) (Eq. 31).
    phase : expression
        φ = atan2(c ω, k - m ω²), the lag behind the force, in [0, π] (Eq. 32).
    expression : expression
        x_p(t) (Eq. 30).
    """

    force_amplitude: sp.Expr
    frequency: sp.Expr
    force_phase: sp.Expr
    amplitude: sp.Expr
    phase: sp.Expr
    expression: sp.Expr

    @property
    def force(self) -> sp.Expr:
        """F0 sin(ω t + ψ)."""
        return self.force_amplitude * sp.sin(self.frequency * t + self.force_phase)

    def _repr_latex_(self) -> str:
        return (f"$\\displaystyle X = {sp.latex(self.amplitude)},\\quad "
                f"\\phi = {sp.latex(self.phase)}$")


@dataclass(frozen=True)
class NondimensionalForm:
    """A steady state in r = ω/ωn and ζ (Eqs. 35-36, 40-41).

    Attributes
    ----------
    static_deflection : expression
        F0/k, with ω written as r ωn (for the unbalance m e r²/M).
    magnification : expression
        X k/F0 = :func:`magnification_factor` (r, ζ) (Eq. 35).
    amplitude : expression
        X = static_deflection · magnification, in r and ζ.
    phase : expression
        φ = :func:`phase_angle` (r, ζ) (Eq. 36).
    values : dict
        ``{r: ω/ωn, ζ: c/c_c}`` in the model's parameters; substituting them
        gives back the dimensional forms.
    """

    static_deflection: sp.Expr
    magnification: sp.Expr
    amplitude: sp.Expr
    phase: sp.Expr
    values: dict = field(hash=False)

    def _repr_latex_(self) -> str:
        return (f"$\\displaystyle X = {sp.latex(self.amplitude)},\\quad "
                f"\\phi = {sp.latex(self.phase)}$")


@dataclass(frozen=True)
class SteadyState:
    """The steady-state response of a harmonically forced model (Eqs. 30-34).

    Attributes
    ----------
    model : SDOF
    components : tuple of HarmonicResponse
        One per forcing frequency, in increasing frequency.
    static : expression
        The static deflection F/k under the constant part of the forcing.
    condition : sympy boolean
        Where the result holds: ``True``, or for an undamped model whose
        frequency is symbolic, ω ≠ ωn.

    The single-harmonic attributes ``amplitude``, ``phase``, ``frequency``,
    ``force_amplitude`` and ``force_phase`` belong to the one harmonic
    component; ``expression`` is the sum x_p(t) of all.
    """

    model: object = field(repr=False)
    components: tuple[HarmonicResponse, ...]
    static: sp.Expr = sp.Integer(0)
    condition: sp.Basic = sp.true

    @property
    def expression(self) -> sp.Expr:
        """x_p(t) = F/k + Σ X sin(ω t + ψ - φ) (Eq. 30)."""
        return self.static + sp.Add(*(c.expression for c in self.components))

    def _only(self) -> HarmonicResponse:
        if len(self.components) != 1:
            raise ModelError(
                f"the forcing has {len(self.components)} harmonic components (frequencies "
                f"{[c.frequency for c in self.components]}); take one from .components"
            )
        return self.components[0]

    @property
    def amplitude(self) -> sp.Expr:
        """X (Eq. 31) of the single harmonic component."""
        return self._only().amplitude

    @property
    def phase(self) -> sp.Expr:
        """φ (Eq. 32), the lag behind the force in [0, π], of the single component."""
        return self._only().phase

    @property
    def frequency(self) -> sp.Expr:
        """ω of the single harmonic component."""
        return self._only().frequency

    @property
    def force_amplitude(self) -> sp.Expr:
        """F0 of the single harmonic component."""
        return self._only().force_amplitude

    @property
    def force_phase(self) -> sp.Expr:
        """ψ of the single harmonic component (F0 sin(ω t + ψ))."""
        return self._only().force_phase

    def _nondimensional(self, index: int | None = None) -> NondimensionalForm:
        """X and φ of a component in r = ω/ωn and ζ (Eqs. 35-36, 40-41).

        ``index`` picks the component; by default the only one.
        """
        part = self._only() if index is None else self.components[index]
        return _nondimensional(self.model, part)

    def _repr_latex_(self) -> str:
        x = sp.Symbol(f"{self.model.coordinate.func.__name__}_p")
        body = f"{sp.latex(x)}(t) = {sp.latex(self.expression)}"
        if len(self.components) == 1:
            body += (f",\\quad X = {sp.latex(self.amplitude)},"
                     f"\\quad \\phi = {sp.latex(self.phase)}")
        return f"$\\displaystyle {body}$"


def _loss_factor(model) -> sp.Expr:
    """β, the model's hysteretic loss factor (0 for a model without one)."""
    return getattr(model, "loss_factor", sp.Integer(0))


def _quadrature(model, w: sp.Expr) -> sp.Expr:
    """c ω + β k: the imaginary part of the dynamic stiffness k(1 + iβ) − m ω² + i c ω."""
    return model.damping * w + _loss_factor(model) * model.stiffness


def _undamped(model):
    """Whether the model has neither a dashpot nor a loss factor (True, False or None)."""
    beta = _loss_factor(model)
    return model.damping.is_zero if beta.is_zero else (False if beta.is_positive else None)


def _response_to(harmonic: _Harmonic, model) -> HarmonicResponse:
    m, k = model.mass, model.stiffness
    F0, w, psi = harmonic.amplitude, harmonic.frequency, harmonic.phase
    detuning = k - m * w**2
    quadrature = _quadrature(model, w)                                 # c ω (+ β k, hysteretic)
    amplitude = F0 / sp.sqrt(detuning**2 + quadrature**2)             # Eq. 31
    phase = sp.atan2(quadrature, detuning)                             # Eq. 32, in [0, π]
    if _undamped(model) and detuning.is_zero is None:                  # undamped, ω ≠ ωn
        expression = F0 / detuning * sp.sin(w * t + psi)
    else:
        expression = amplitude * sp.sin(w * t + psi - phase)          # Eq. 30
    return HarmonicResponse(F0, w, psi, amplitude, phase, expression)


def _detuned(harmonic: _Harmonic, model):
    """Whether k - m ω² is nonzero: True, False (ω = ωn) or None (undecided)."""
    detuning = model.stiffness - model.mass * harmonic.frequency**2
    if detuning.is_zero is None and sp.cancel(sp.expand(detuning)) == 0:
        return False
    return None if detuning.is_zero is None else not detuning.is_zero


def _resonance_condition(harmonic: _Harmonic, model) -> sp.Basic:
    return sp.Eq(harmonic.frequency, model.natural_frequency)


def _static(load: sp.Expr, model) -> sp.Expr:
    if load == 0:
        return sp.Integer(0)
    if model.stiffness.is_zero:
        raise ModelError(
            f"the constant force {load} on a model without a spring (k = 0) has no static "
            "steady state: the mass drifts away; use SDOF.response()"
        )
    return load / model.stiffness


#: The residuals proved zero in this process by the general check, what the cheap proof
#: on the coefficients (symvib._verify.solves) leaves to it: a steady state is verified
#: harmonic by harmonic, and the same harmonic's residual comes again when its steady
#: state is asked for alone. Only proofs are kept; a residual that is not zero is checked
#: each time.
_PROVED = Memo(256)


def _require_zero(expr: sp.Expr, *, what: str) -> None:
    """Raise VerificationError unless ``expr`` vanishes.

    Exact first: the sines and cosines expanded into those of single angles and
    the whole brought over one denominator, whose numerator must expand to 0;
    for the beats form (``sinc``) in half angles. Then symvib's general check.
    Each residual is proved once per process (:data:`_PROVED`).
    """
    if expr != 0:
        _PROVED.get_or(expr, lambda: _require_zero_computed(expr, what=what) or True)


def _require_zero_computed(expr: sp.Expr, *, what: str) -> None:
    """:func:`_require_zero`, proved."""
    if expr.has(sp.sinc):
        if _vanishes_as_trig_polynomial(expr.replace(sp.sinc, lambda u: sp.sin(u) / u), half=True):
            return
    elif _vanishes_as_trig_polynomial(expr):
        return
    if not is_identically_zero(expr.replace(sp.sinc, lambda u: sp.sin(u) / u)):
        raise VerificationError(f"{what}: the residual {sp.expand(expr)} is not zero")


def _vanishes_as_trig_polynomial(expr: sp.Expr, *, half: bool = False) -> bool:
    """Whether the numerator of ``expr``, trig-expanded, is the zero polynomial.

    With ``half``, t = 2τ first, so that every angle of the beats form is a
    whole multiple of ωτ, ωnτ or ψ, and cos² = 1 − sin² makes the polynomial
    in the sines and cosines canonical.
    """
    if half:
        expr = expr.xreplace({t: 2 * sp.Dummy("tau", positive=True)})
    expanded = sp.expand(sp.expand_trig(sp.expand(expr)))
    if expanded == 0:
        return True
    numerator = sp.expand(sp.numer(sp.together(expanded)))
    if half:
        numerator = sp.expand(numerator.replace(
            lambda e: e.is_Pow and isinstance(e.base, sp.cos) and e.exp.is_Integer and e.exp >= 2,
            lambda e: sp.cos(e.base.args[0]) ** (e.exp % 2)
            * (1 - sp.sin(e.base.args[0]) ** 2) ** (e.exp // 2),
        ))
    return numerator == 0


def _require_solution(model, expr: sp.Expr, force: sp.Expr, frequency=None, *, what: str):
    """Raise VerificationError unless m x'' + c x' + k x = F (c + β k/ω if hysteretic).

    Proved on the coefficients of ``expr`` (:func:`symvib._verify.solves`) where it
    can be, else on the substituted residual.
    """
    beta = _loss_factor(model)
    damping = model.damping if beta.is_zero else model.damping + beta * model.stiffness / frequency
    if not solves(expr, (model.stiffness, damping, model.mass), force):
        _require_zero(_residual(model, expr, force, frequency), what=what)


def _residual(model, expr: sp.Expr, force: sp.Expr, frequency=None) -> sp.Expr:
    """m x'' + c x' + k x − F; hysteretic at ``frequency`` ω: c + β k/ω for c."""
    m, c, k = model.mass, model.damping, model.stiffness
    beta = _loss_factor(model)
    if not beta.is_zero:
        c = c + beta * k / frequency           # the loss per cycle π β k X² as a dashpot at ω
    return m * sp.diff(expr, t, 2) + c * sp.diff(expr, t) + k * expr - force


def _check_complex_amplitude(model, part: HarmonicResponse) -> None:
    """(k(1 + iβ) − m ω² + i c ω) X e^{−iφ} = F0: the phasor equation, exactly."""
    m, c, k, w = model.mass, model.damping, model.stiffness, part.frequency
    dynamic = k * (1 + sp.I * _loss_factor(model)) - m * w**2 + sp.I * c * w
    residual = dynamic * part.amplitude * (sp.cos(part.phase) - sp.I * sp.sin(part.phase))
    for piece in sp.expand_complex(residual - part.force_amplitude).as_real_imag():
        _require_zero(piece, what=f"the complex amplitude {part.amplitude} at the lag "
                                  f"{part.phase} in the phasor equation")


def _check_decomposition(model, static, harmonics) -> None:
    rebuilt = static + sp.Add(*(h.force() for h in harmonics))
    _require_zero(rebuilt - model.forcing, what="the harmonics of the forcing")


def _steady_state(model) -> SteadyState:
    """Return the steady-state response to harmonic forcing (Eqs. 30-34).

    Parameters
    ----------
    model : SDOF
        Forcing: a constant plus terms ``F0 sin(ω t + ψ)`` or ``F0 cos(ω t + ψ)``
        (products and powers of sines are rewritten as sums first).

    Returns
    -------
    SteadyState
        ``.amplitude`` X, ``.phase`` φ in [0, π], ``.expression`` x_p(t).

    Raises
    ------
    NonHarmonicForcingError
        For a forcing term that is not a sinusoid of ω t + ψ, named.
    ResonanceError
        For an undamped model driven at its natural frequency.
    ModelError
        For a frequency that is not known to be positive, a constant force
        without a spring, or a complex forcing.
    VerificationError
        If the result does not satisfy the equation of motion.

    Notes
    -----
    X = F0 / sqrt((k - m ω²)² + (c ω)²) (Eq. 31), φ = atan2(c ω, k - m ω²)
    (Eq. 32, the lecture note's tan φ = c ω/(k - m ω²) read in [0, π]), and
    x_p = X sin(ω t + ψ - φ) (Eq. 30). A negative F0 becomes F0 > 0 with ψ
    shifted by π. With an undamped model and a symbolic ω, the result holds for
    ω ≠ ωn (see ``condition``) and ``expression`` is written
    F0 sin(ω t + ψ)/(k - m ω²).

    Hysteretic damping (a loss factor β, the complex stiffness k(1 + iβ)):
    X = F0 / sqrt((k - m ω²)² + (c ω + β k)²) and φ = atan2(c ω + β k, k - m ω²),
    without a dashpot X = F0/(k sqrt((1 - r²)² + β²)), φ = atan2(β, 1 - r²);
    verified in the phasor equation (k(1 + iβ) − m ω² + i c ω) X e^{−iφ} = F0
    and in the equation of motion with the dashpot c + β k/ω of the same loss
    per cycle.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF, t
    >>> m, c, k, F0, w = sp.symbols("m c k F_0 omega", positive=True)
    >>> ss = _steady_state(SDOF(m, c, k, F0 * sp.sin(w * t)))
    >>> ss.amplitude
    F_0/sqrt(c**2*omega**2 + (k - m*omega**2)**2)
    >>> ss.phase
    atan2(c*omega, k - m*omega**2)
    >>> _steady_state(SDOF(1, 0, 4, 3 * sp.cos(t))).expression
    cos(t)
    """
    static, harmonics = _split_forcing(model.forcing)
    _check_decomposition(model, static, harmonics)
    conditions = []
    parts = []
    hysteretic = not _loss_factor(model).is_zero
    for h in harmonics:
        undamped, detuned = _undamped(model), _detuned(h, model)
        if undamped and detuned is False:
            raise ResonanceError(
                f"the undamped model is driven at its natural frequency omega = "
                f"{h.frequency} = omega_n: there is no steady state, the amplitude grows "
                f"without bound (x = -F0 t cos(omega_n t + psi)/(2 m omega_n)); use "
                "SDOF.response()"
            )
        if undamped is not False and detuned is not True:
            cond = sp.Ne(h.frequency, model.natural_frequency)
            conditions.append(cond if undamped else sp.Or(sp.Ne(model.damping, 0), cond))
        part = _response_to(h, model)
        _require_solution(model, part.expression, h.force(), h.frequency,
                          what=f"the steady state {part.expression} in the equation of motion")
        if hysteretic:
            _check_complex_amplitude(model, part)
        parts.append(part)
    return SteadyState(model, tuple(parts), _static(static, model), sp.And(*conditions))


@dataclass(frozen=True)
class PeriodicSteadyState:
    """The steady state under a periodic force: the sum of its harmonics' steady states.

    Attributes
    ----------
    series : symvib.loads.FourierSeries
        The force's truncated Fourier series, with its truncation error
        (``mean_square_error``, ``rms_error``: Parseval's identity).
    state : SteadyState
        The steady state of the truncated series, one component per harmonic
        (Eqs. 30-32 each) and the mean load's static deflection.
    """

    series: FourierSeries
    state: SteadyState

    @property
    def expression(self) -> sp.Expr:
        """x_p(t), the sum over the harmonics kept."""
        return self.state.expression

    def _repr_latex_(self) -> str:
        return (f"$\\displaystyle x_p(t) = {sp.latex(self.expression)}$ "
                f"(first {len(self.series.a)} harmonics; RMS error of the force "
                f"{sp.latex(sp.N(self.series.rms_error, 6))})")


def _periodic_steady_state(model, f, period, terms: int) -> PeriodicSteadyState:
    """The steady state under the periodic force ``f`` (one period given), to ``terms`` harmonics.

    The force is expanded by :func:`symvib.loads.fourier_series`; each harmonic's
    steady state is Eqs. 30-32 and the mean load's is its static deflection; the
    sum is checked in the equation of motion as every steady state is. The model's
    own forcing is not used: ``f`` is the force.
    """
    series = fourier_series(f, period, terms)
    return PeriodicSteadyState(series, _steady_state(model.replace(forcing=series.expression)))


def _nondimensional(model, part: HarmonicResponse) -> NondimensionalForm:
    wn, k = model.natural_frequency, model.stiffness
    if k.is_zero:
        raise ModelError(
            "the model has no spring (k = 0): the natural frequency is zero and the "
            "frequency ratio r = omega/omega_n is undefined"
        )
    w = part.frequency
    static = part.force_amplitude / k
    if isinstance(w, sp.Symbol):
        static = sp.simplify(static.xreplace({w: r_symbol * wn}))
    beta = _loss_factor(model)
    if beta.is_zero:
        magnification = magnification_factor(r_symbol, zeta_symbol)
        phase = phase_angle(r_symbol, zeta_symbol)
    else:                          # hysteretic: X k/F0 = 1/sqrt((1 - r²)² + (2ζr + β)²)
        quadrature = beta if model.damping.is_zero else 2 * zeta_symbol * r_symbol + beta
        detuning = (1 - r_symbol) * (1 + r_symbol)
        magnification = 1 / sp.sqrt(detuning**2 + quadrature**2)
        phase = sp.atan2(quadrature, detuning)
    return NondimensionalForm(static, magnification, static * magnification, phase,
                              {r_symbol: w / wn, zeta_symbol: model.damping_ratio})


def _nondimensional_steady_state(model, index: int | None = None) -> NondimensionalForm:
    """Return the model's steady X and φ in r = ω/ωn and ζ (Eqs. 35-36, 40-41).

    Parameters
    ----------
    model : SDOF
        Harmonically forced, with k > 0.
    index : int, optional
        Which harmonic component, when the forcing has several.

    Returns
    -------
    NondimensionalForm

    Raises
    ------
    ModelError
        If k = 0 (no natural frequency), or several components and no ``index``.

    Notes
    -----
    X = (F0/k) / sqrt((1 - r²)² + (2ζr)²) (Eq. 35), φ = atan2(2ζr, 1 - r²)
    (Eq. 36); for the rotating unbalance F0/k = (m e/M) r², so
    M X/(m e) = r²/sqrt(...) (Eq. 40).

    Examples
    --------
    >>> from symvib import models
    >>> form = _nondimensional_steady_state(models.unbalance().sdof())
    >>> form.static_deflection
    e*m*r**2/M
    >>> form.amplitude
    e*m*r**2/(M*sqrt(4*r**2*zeta**2 + (1 - r)**2*(r + 1)**2))
    """
    return _steady_state(model)._nondimensional(index)


# --- total response -----------------------------------------------------------


def _particular_options(harmonic: _Harmonic, model) -> list[tuple[sp.Expr, sp.Expr, sp.Basic]]:
    """``[(x_p, force, condition)]`` for one harmonic: regular, secular, or both."""
    F0, psi = harmonic.amplitude, harmonic.phase
    wn = model.natural_frequency
    secular = (-F0 * t * sp.cos(wn * t + psi) / (2 * model.mass * wn),
               harmonic.force(wn), _resonance_condition(harmonic, model))
    detuned = _detuned(harmonic, model) if model.damping.is_zero else True
    if detuned is False:
        return [secular[:2] + (sp.true,)]
    if detuned:
        return [(_response_to(harmonic, model).expression, harmonic.force(), sp.true)]
    return [secular, (_beats(harmonic, model), harmonic.force(), sp.true)]


def _beats(harmonic: _Harmonic, model) -> sp.Expr:
    """The undamped zero-state response to F0 sin(ω t + ψ), finite at every ω.

    F0/(m(ωn² − ω²)) [sin(ωt + ψ) − sin ψ cos ωn t − (ω/ωn) cos ψ sin ωn t], with
    the factor ωn − ω cancelled through sin a − sin b = 2 cos((a+b)/2) sin((a−b)/2):
    F0/(m(ω + ωn)) [−t cos((ω + ωn)t/2 + ψ) sinc((ω − ωn)t/2) + cos ψ sin(ωn t)/ωn].
    At ω = ωn it is the secular solution; near it, evaluators lose no digits.
    """
    F0, w, psi = harmonic.amplitude, harmonic.frequency, harmonic.phase
    wn = model.natural_frequency
    beat = -t * sp.cos((w + wn) * t / 2 + psi) * sp.sinc((w - wn) * t / 2)
    return F0 / (model.mass * (w + wn)) * (beat + sp.cos(psi) * sp.sin(wn * t) / wn)


def _static_particular(load: sp.Expr, model) -> sp.Expr:
    """A particular solution for a constant load, also without a spring."""
    if load == 0 or not model.stiffness.is_zero:
        return _static(load, model)
    if model.damping.is_zero:
        return load * t**2 / (2 * model.mass)
    return load * t / model.damping


def _initial(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """``(expr, d expr/dt)`` at t = 0.

    ``sinc(u)`` (u ∝ t, in the beats form) is replaced by 1 − u²/6 first: the
    two agree to O(t⁴), so value and slope at t = 0 are exact.
    """
    smooth = expr.replace(sp.sinc, lambda u: 1 - u**2 / 6)
    return smooth.subs(t, 0), sp.diff(smooth, t).subs(t, 0)


def _case_branches(model, x0, v0, case: DampingCase,
                   stable: bool = False) -> list[tuple[sp.Expr, sp.Basic]]:
    exact = case_model(model, case)
    static, harmonics = _split_forcing(model.forcing)
    _check_decomposition(model, static, harmonics)
    a, b = sp.Dummy("a", real=True), sp.Dummy("b", real=True)
    if stable:                                  # finite and accurate at every ζ (free.py)
        homogeneous = stable_free_response(model, a, b, case=case)
    else:
        homogeneous = _free_response(model, a, b, case=case).rhs      # verified in free.py
    fixed = _static_particular(static, exact)
    branches = []
    for combo in itertools.product(*(_particular_options(h, exact) for h in harmonics)):
        particular = fixed + sp.Add(*(p for p, _, _ in combo))
        force = static + sp.Add(*(f for _, f, _ in combo))
        condition = sp.And(*(cond for _, _, cond in combo))
        p0, p1 = _initial(particular)
        start = {a: x0 - p0, b: v0 - p1}
        total = homogeneous.xreplace(start) + particular
        what = f"{case.value} forced response"
        # m h'' + c h' + k h = 0 for every a, b (checked in free.py), so the total
        # satisfies the equation of motion exactly when its particular part does.
        _require_solution(exact, particular, force,
                          what=f"{what}: the particular solution in the equation of motion")
        if not starts_at(total, x0, v0):
            at_zero, slope = _initial(total)
            _require_zero(at_zero - x0, what=f"{what} at x(0)")
            _require_zero(slope - v0, what=f"{what} at x'(0)")
        branches.append((total, condition))
    return branches


def _response(model, x0=None, v0=None, *, case=None) -> sp.Equality:
    """Return the total response ``Eq(x(t), transient + steady state)``.

    Parameters
    ----------
    model : SDOF
        Forcing as for :func:`steady_state`.
    x0, v0 : expression, optional
        Initial displacement and velocity of the total response; symbols
        ``x_0``, ``v_0`` if omitted.
    case : DampingCase or str, optional
        The damping case; decided from the model if omitted. When the model
        does not decide it, the result is a ``Piecewise`` over the cases,
        whose underdamped and overdamped transients are the stable formula of
        :meth:`SDOF.free_response` (finite and accurate at every ζ).

    Returns
    -------
    sympy.Equality
        The transient of the damping case (Eqs. 10, 26-28) with constants fitted
        so that the sum meets x(0) = x0, x'(0) = v0, plus the steady state
        (Eq. 30). An undamped model at ω = ωn gets the secular term
        ``-F0 t cos(ωn t + ψ)/(2 m ωn)``; with a symbolic ω, a ``Piecewise``
        whose first branch is ω = ωn and whose other branch is written in
        beats (with ``sinc((ω − ωn) t/2)``), finite and accurate at and near
        ω = ωn.

    Notes
    -----
    The homogeneous solution comes from :meth:`SDOF.free_response`
    (verified there for arbitrary initial conditions); the particular solution
    of each branch is substituted into the equation of motion and the total
    into both initial conditions before the result is returned.

    Raises
    ------
    NonHarmonicForcingError, ModelError
        As for :func:`steady_state`; also if ``case`` contradicts the model.
    VerificationError
        If a branch does not satisfy its equation or initial conditions.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF, t
    >>> _response(SDOF(1, 0, 1, sp.sin(t)), 0, 0)
    Eq(x(t), -t*cos(t)/2 + sin(t)/2)
    >>> _response(SDOF(1, 0, 4, 3 * sp.sin(t)), 0, 0)
    Eq(x(t), sin(t) - sin(2*t)/2)
    """
    return sp.Eq(model.coordinate, _total(model, x0, v0, case, stable=None), evaluate=False)


def stable_response(model, x0=None, v0=None) -> sp.Expr:
    """Return the total response arranged to be evaluated at every ζ, decided or not.

    As :func:`response`, but the transient of a case decided by the symbols'
    assumptions is also the stable one of :func:`symvib.free.stable_free_response`.
    Used by :meth:`SDOF.evaluator`.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF, t
    >>> stable_response(SDOF(1, 0, 4, 3 * sp.sin(t)), 0, 0)
    sin(t) - sin(2*t)/2
    """
    return _total(model, x0, v0, None, stable=True)


def _total(model, x0, v0, case, *, stable) -> sp.Expr:
    """The total response; ``stable=None``: stable transients only in an all-case Piecewise."""
    x0, v0 = initial_conditions(x0, v0)
    cases = cases_to_build(model, case)
    if stable is None:
        stable = len(cases) > 1
    branches = []
    for c, cond in cases:
        branches += [(expr, sp.And(cond, sub))
                     for expr, sub in _case_branches(model, x0, v0, c, stable)]
    if len(branches) == 1 and branches[0][1] is sp.true:
        return branches[0][0]
    return sp.Piecewise(*branches)
