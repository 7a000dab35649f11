"""Excitations beyond the lecture note's harmonic force: base motion, steps, impulses, any F(t).

* Base excitation y(t) = Y sin ωt, the spring and damper acting on x - y:
  absolute and relative motion, displacement and force transmissibility.
* The frequency and value of the peak of the transmissibility (those of
  Eqs. 35 and 40 are :func:`symvib.magnification_peak`, :func:`symvib.unbalance_peak`).
* The step and impulse responses in every damping case, and the response to a
  general forcing by the convolution (Duhamel) integral.

Every response is substituted back into its equation of motion and initial
conditions before it is returned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from ._sympify import sympify_strict
from ._validate import constant, initial_conditions
from ._validate import coordinate as checked_coordinate
from ._verify import require_solution, require_zero
from .body import FreeBody
from .damping import DampingCase, cases_to_build
from .errors import (
    ModelError,
    ResonanceError,
    SymvibTypeError,
    UnsupportedForcingError,
)
from .forces import Force
from .free import case_model, _free_response, stable_free_response
from .latex import relation_latex
from .loads import decompose, is_switched
from .sdof import SDOF
from .symbols import t
from .transient import response as transient_response

__all__ = [
    "BaseExcitationResponse",
    "BaseExcitation",
    "step_response",
    "impulse_response",
    "duhamel_response",
]


# --- base excitation: the model ---------------------------------------------------


@dataclass(frozen=True)
class BaseExcitationResponse:
    """The steady response ``amplitude * sin(ω t - phase)`` to base motion ``Y sin ωt``.

    Attributes
    ----------
    amplitude : Expr
        The amplitude (X or Z).
    phase : Expr
        The lag behind the reference ``Y sin ωt``, in [0, π].
    expression : Expr
        ``amplitude * sin(omega*t - phase)``.
    """

    amplitude: sp.Expr
    phase: sp.Expr
    expression: sp.Expr

    def _repr_latex_(self) -> str:
        return (f"$\\displaystyle {sp.latex(self.expression)},\\quad "
                f"\\text{{amplitude}} = {sp.latex(self.amplitude)},\\quad "
                f"\\phi = {sp.latex(self.phase)}$")


@dataclass(frozen=True)
class BaseExcitation:
    """A mass on a spring and damper whose base moves as y(t) = Y sin ωt.

    Parameters
    ----------
    mass, damping, stiffness : expression
        m > 0, c >= 0, k > 0; floats are taken as exact rationals.
    amplitude : expression
        Y, the amplitude of the base motion.
    frequency : expression
        ω > 0, its angular frequency.
    coordinate : applied function, optional
        The absolute coordinate of the mass, ``x(t)`` by default.

    Examples
    --------
    >>> import sympy as sp
    >>> m, c, k, Y, w = sp.symbols("m c k Y omega", positive=True)
    >>> system = BaseExcitation(m, c, k, Y, w)
    >>> [force.expr for force in system.free_body().forces]
    [-k*(-Y*sin(omega*t) + x(t)), -c*(-Y*omega*cos(omega*t) + Derivative(x(t), t))]
    >>> system.sdof().forcing
    Y*c*omega*cos(omega*t) + Y*k*sin(omega*t)
    """

    mass: sp.Expr
    damping: sp.Expr
    stiffness: sp.Expr
    amplitude: sp.Expr
    frequency: sp.Expr
    coordinate: sp.Expr | None = None

    def __post_init__(self) -> None:
        x = checked_coordinate(self.coordinate)
        object.__setattr__(self, "coordinate", x)
        names = (("mass", "mass", "positive"), ("damping", "damping", "nonnegative"),
                 ("stiffness", "stiffness", "positive"),
                 ("amplitude", "base amplitude Y", "nonnegative"),
                 ("frequency", "base frequency omega", "positive"))
        for name, what, sign in names:
            object.__setattr__(self, name, constant(getattr(self, name), what, sign=sign))

    def _repr_latex_(self) -> str:
        """The equation of motion m ẍ = -k (x - y) - c (ẋ - ẏ), with y = Y sin ωt."""
        x, y = self.coordinate, sp.Function("y")(t)
        eom = sp.Eq(self.mass * x.diff(t, 2),
                    -self.stiffness * (x - y) - self.damping * (x.diff(t) - y.diff(t)))
        return (f"$\\displaystyle {relation_latex(eom)},\\quad "
                f"y = {sp.latex(self.base_motion)}$")

    @property
    def base_motion(self) -> sp.Expr:
        """y(t) = Y sin ωt."""
        return self.amplitude * sp.sin(self.frequency * t)

    def free_body(self) -> FreeBody:
        """Return the free body: spring -k(x - y) and damper -c(x' - y') on the mass."""
        x, y = self.coordinate, self.base_motion
        return FreeBody(self.mass, x, [
            Force("spring on x - y", -self.stiffness * (x - y)),
            Force("damper on x' - y'", -self.damping * (x.diff(t) - y.diff(t))),
        ])

    def sdof(self):
        """Return ``SDOF(m, c, k, k Y sin ωt + c Y ω cos ωt)``."""
        return self.free_body().sdof()

    def _denominator(self) -> sp.Expr:
        m, c, k, w = self.mass, self.damping, self.stiffness, self.frequency
        squared = (k - m * w**2) ** 2 + (c * w) ** 2
        if squared.is_zero or sp.simplify(squared) == 0:
            raise ResonanceError(
                f"an undamped base excitation at resonance (omega = {w} = sqrt(k/m)) has no "
                "steady state: the response grows without bound"
            )
        return sp.sqrt(squared)

    def absolute_motion(self) -> BaseExcitationResponse:
        """Return the steady motion of the mass, x = X sin(ωt - φ), φ the lag behind y.

        Notes
        -----
        X = Y sqrt(k² + (cω)²)/sqrt((k - mω²)² + (cω)²), which is
        Y times :func:`displacement_transmissibility`, and
        φ = atan2(c m ω³, k (k - mω²) + (cω)²). Verified in the equation of motion.

        Raises
        ------
        ResonanceError
            Undamped at ω = sqrt(k/m), where no steady state exists.

        Examples
        --------
        >>> BaseExcitation(1, 0, 4, 1, 1).absolute_motion()
        BaseExcitationResponse(amplitude=4/3, phase=0, expression=4*sin(t)/3)
        """
        m, c, k, w, Y = self.mass, self.damping, self.stiffness, self.frequency, self.amplitude
        amplitude = Y * sp.sqrt(k**2 + (c * w) ** 2) / self._denominator()
        phase = sp.atan2(c * m * w**3, k * (k - m * w**2) + (c * w) ** 2)
        return self._checked(amplitude, phase, relative=False)

    def relative_motion(self) -> BaseExcitationResponse:
        """Return the steady relative motion z = x - y = Z sin(ωt - φ).

        Notes
        -----
        m z'' + c z' + k z = m ω² Y sin ωt, so Z = m ω² Y/sqrt((k - mω²)² + (cω)²),
        Y times :func:`relative_motion_ratio`, and φ = atan2(cω, k - mω²).

        Raises
        ------
        ResonanceError
            Undamped at ω = sqrt(k/m), where no steady state exists.

        Examples
        --------
        >>> BaseExcitation(1, 0, 4, 1, 1).relative_motion()
        BaseExcitationResponse(amplitude=1/3, phase=0, expression=sin(t)/3)
        """
        m, c, k, w, Y = self.mass, self.damping, self.stiffness, self.frequency, self.amplitude
        amplitude = m * w**2 * Y / self._denominator()
        phase = sp.atan2(c * w, k - m * w**2)
        return self._checked(amplitude, phase, relative=True)

    def _checked(self, amplitude, phase, *, relative: bool) -> BaseExcitationResponse:
        w = self.frequency
        expression = amplitude * sp.sin(w * t - phase)
        x = expression + self.base_motion if relative else expression
        model = self.sdof()
        residual = model.homogeneous_lhs().subs(model.coordinate, x).doit() - model.forcing
        what = "relative" if relative else "absolute"
        for label, at in (("sin", sp.pi / (2 * w)), ("cos", sp.Integer(0))):
            require_zero(residual.subs(t, at),
                         what=f"{what} base-excitation steady state ({label} part)")
        return BaseExcitationResponse(amplitude, phase, expression)


# --- step, impulse and convolution responses ------------------------------------


def _per_case(model, case, build) -> sp.Expr:
    """``build(case, False)`` for the model's case, or a Piecewise of ``build(c, True)``.

    The second argument asks for the stable branches of
    :func:`symvib.free.stable_free_response` (damped_cos, damped_sinc): the
    all-case ``Piecewise`` is evaluated branch by branch everywhere by
    ``numpy.select``, so each branch must be finite at every ζ; a case given or
    decided keeps the textbook formula.
    """
    cases = cases_to_build(model, case)
    if cases[0][1] is sp.true:
        return build(cases[0][0], False)
    return sp.Piecewise(*[(build(c, True), cond) for c, cond in cases])


def _free(model, x0, v0, case: DampingCase, stable: bool) -> sp.Expr:
    """The free response of ``case``: the stable form or the textbook one."""
    if stable:
        return stable_free_response(model, x0, v0, case=case)
    return _free_response(model, x0, v0, case=case).rhs


def _verify_response(model, case, expr, forcing, x0, v0, what) -> None:
    """``expr`` solves the case's m x'' + c x' + k x = F from x0, v0: proved on its
    coefficients where it can (:func:`symvib._verify.require_solution`), else substituted."""
    exact = case_model(model, case)
    require_solution(expr, (exact.stiffness, exact.damping, exact.mass), forcing, x0=x0, v0=v0,
                     what=f"{case.value} {what}")


def step_response(model, magnitude=None, *, case=None) -> sp.Equality:
    """Return the response to a constant force F0 applied at t = 0 from rest.

    Parameters
    ----------
    model : SDOF
        Its own forcing is ignored; k must be positive.
    magnitude : expression, optional
        F0; the symbol ``F_0`` if omitted.
    case : DampingCase or str, optional
        As for :meth:`SDOF.free_response`: decided from the model if omitted,
        a ``Piecewise`` over the cases if the model does not decide it.

    Returns
    -------
    Equality
        ``Eq(x(t), F0/k + x_free(t))`` with x(0) = 0, x'(0) = 0; the free part
        starts from x0 = -F0/k. Verified by substitution.

    Raises
    ------
    ModelError
        If the stiffness is zero (no static deflection to settle to).

    Examples
    --------
    >>> from symvib import SDOF
    >>> step_response(SDOF(1, 0, 4), 8)
    Eq(x(t), 2 - 2*cos(2*t))
    """
    f0 = sp.Symbol("F_0", real=True) if magnitude is None else constant(magnitude,
                                                                         "step magnitude F0")
    model._require_viscous("the step response")
    if model.stiffness.is_zero:
        raise ModelError("the step response needs a positive stiffness k, got k = 0")
    static = f0 / model.stiffness

    def build(c: DampingCase, stable: bool) -> sp.Expr:
        expr = static + _free(model, -static, 0, c, stable)
        _verify_response(model, c, expr, f0, 0, 0, "step response")
        return expr

    return sp.Eq(model.coordinate, _per_case(model, case, build))


def impulse_response(model, impulse=1, *, case=None) -> sp.Equality:
    """Return the response to an impulse Î at t = 0 from rest: x(0) = 0, x'(0) = Î/m.

    Parameters
    ----------
    model : SDOF
        Its own forcing is ignored.
    impulse : expression
        Î, the impulse ∫F dt delivered at t = 0 (1 by default).
    case : DampingCase or str, optional
        As for :meth:`SDOF.free_response`.

    Returns
    -------
    Equality
        ``Eq(x(t), Î h(t))``, the free response from x(0) = 0, x'(0) = Î/m,
        verified by substitution. With Î = 1 this is h(t), the kernel of
        :func:`duhamel_response`.

    Raises
    ------
    ModelError
        If ``impulse`` depends on time or ``case`` contradicts the model.

    Examples
    --------
    >>> from symvib import SDOF
    >>> impulse_response(SDOF(1, 2, 1))
    Eq(x(t), t*exp(-t))
    """
    model._require_viscous("the impulse response")
    impulse = sp.Integer(1) if impulse is None else constant(impulse, "impulse")
    v0 = impulse / model.mass

    def build(c: DampingCase, stable: bool) -> sp.Expr:
        expr = _free(model, 0, v0, c, stable)
        _verify_response(model, c, expr, 0, 0, v0, "impulse response")
        return expr

    return sp.Eq(model.coordinate, _per_case(model, case, build))


def _distributed(expr: sp.Expr) -> list:
    """The terms of ``expr`` multiplied out, denominators left alone (unlike ``expand``)."""
    if expr.is_Add:
        return [term for arg in expr.args for term in _distributed(arg)]
    factors = []
    if expr.is_Mul:
        factors = list(expr.args)
    elif expr.is_Pow and expr.exp.is_Integer and expr.exp > 1 and expr.base.is_Add:
        factors = [expr.base] * int(expr.exp)
    if not factors:
        return [expr]
    terms = [sp.Integer(1)]
    for factor in factors:
        terms = [a * b for a in terms for b in _distributed(factor)]
    return terms


def _exp_polynomial_terms(expr: sp.Expr, var: sp.Symbol, *, what: str) -> list:
    """``expr`` as ``[(coefficient, n, λ), ...]``, meaning Σ coefficient · var^n · e^{λ var}.

    Raises :class:`UnsupportedForcingError` naming the first term that is not
    of that form.
    """
    terms = []
    for term in _distributed(expr.rewrite(sp.exp)):
        coefficient, dependent = term.as_independent(var, as_Add=False)
        power, rate = 0, sp.Integer(0)
        for factor in sp.Mul.make_args(sp.powsimp(dependent, combine="exp")):
            base, exponent = factor.as_base_exp()
            if base == var and exponent.is_Integer and exponent > 0:
                power += int(exponent)
                continue
            if isinstance(factor, sp.exp):
                argument = sp.expand(factor.args[0])
                slope = argument.coeff(var)
                offset = sp.expand(argument - slope * var)
                if not slope.has(var) and not offset.has(var):
                    rate += slope
                    coefficient *= sp.exp(offset)
                    continue
            if factor.has(var):
                raise UnsupportedForcingError(
                    f"{what} has the term {term.xreplace({var: t})}, which is not of the form "
                    "t**n * exp(a*t) * (sin or cos)(b*t); the convolution integral is evaluated "
                    "exactly for sums of such terms only (pass unevaluated=True for the Integral)"
                )
            coefficient *= factor
        terms.append((coefficient, power, sp.expand(rate)))
    return terms


def _is_zero(rate: sp.Expr, back: dict) -> bool:
    """Whether an exponent is zero; undecided raises :class:`ModelError`.

    Decided in the case's own parameters first (a decay rate σ > 0, ...), then
    in the model's (so a forcing at exactly sqrt(k/m) is seen to resonate).
    """
    zero = rate.is_zero
    if zero is None and back:
        zero = sp.simplify(rate.xreplace(back)).is_zero
    if zero is None:
        zero = sp.simplify(rate).is_zero
    if zero is None:
        shown = rate.xreplace(back) if back else rate
        raise ModelError(
            f"cannot decide whether the forcing resonates with the system: whether {shown} = 0 "
            "is not known from the values or assumptions given; give numbers or assumptions"
        )
    return zero


def _moment(n: int, rate: sp.Expr, back: dict) -> list:
    """∫_0^t τ^n e^{rate τ} dτ as ``[(coefficient, power of t, exponent), ...]``."""
    if _is_zero(rate, back):
        return [(sp.Rational(1, n + 1), n + 1, sp.Integer(0))]
    falling = [sp.Integer(math.factorial(n) // math.factorial(n - j)) for j in range(n + 1)]
    terms = [((-1) ** j * falling[j] / rate ** (j + 1), n - j, rate) for j in range(n + 1)]
    return terms + [(-((-1) ** n) * falling[n] / rate ** (n + 1), 0, sp.Integer(0))]


def _real_form(terms: dict) -> sp.Expr:
    """The real part of Σ A t^p e^{(α + iβ) t} over ``{(p, α + iβ): A}``, as exp, cos, sin."""
    parts: dict = {}
    for (power, exponent), amplitude in terms.items():
        alpha, beta = (sp.expand(part) for part in exponent.as_real_imag())
        re_a, im_a = sp.expand_complex(amplitude).as_real_imag()
        if beta.could_extract_minus_sign():
            beta, im_a = -beta, -im_a
        cos_part, sin_part = parts.get((power, alpha, beta), (0, 0))
        parts[(power, alpha, beta)] = (cos_part + re_a, sin_part - im_a)
    total = sp.Integer(0)
    for (power, alpha, beta), (cos_part, sin_part) in parts.items():
        envelope = t**power * sp.exp(alpha * t)
        total += sp.factor(sp.cancel(cos_part)) * envelope * sp.cos(beta * t)
        total += sp.factor(sp.cancel(sin_part)) * envelope * sp.sin(beta * t)
    return total


def _tidy(expr: sp.Expr) -> sp.Expr:
    """Each coefficient of the time-dependent factors of ``expr`` over one factored denominator."""
    groups: dict = {}
    for term in sp.Add.make_args(expr):
        dependent = sp.Mul(*(f for f in sp.Mul.make_args(term) if f.has(t)))
        groups[dependent] = groups.get(dependent, 0) + term / dependent
    return sp.Add(*(sp.factor(sp.cancel(sp.together(sp.expand(coefficient)))) * dependent
                    for dependent, coefficient in groups.items()))


def _real_symbols(*exprs) -> dict:
    """``{symbol: real dummy}`` for the symbols not known to be real."""
    found = set().union(*(e.free_symbols for e in exprs)) - {t}
    return {s_: sp.Dummy(s_.name, real=True) for s_ in found if not s_.is_extended_real}


def _convolution(forcing: sp.Expr, kernel: sp.Expr, back: dict) -> sp.Expr:
    """∫_0^t F(τ) h(t - τ) dτ, exactly, for exponential-polynomial F."""
    tau = sp.Dummy("tau", real=True)
    _exp_polynomial_terms(forcing.subs(t, tau), tau, what="the forcing")   # names a bad term
    integrand = forcing.subs(t, tau) * kernel.subs(t, t - tau)
    collected: dict = {}
    for coefficient, n, rate in _exp_polynomial_terms(integrand, tau, what="the integrand"):
        for amplitude, power, exponent in _exp_polynomial_terms(coefficient, t, what="the kernel"):
            for a_j, p_j, rate_j in _moment(n, rate, back):
                key = (power + p_j, sp.expand(exponent + rate_j))
                collected[key] = collected.get(key, 0) + amplitude * a_j
    return _real_form(collected)


def _kernel(model, case: DampingCase) -> tuple:
    """``(h, model_h, back)``: the unit impulse response in the case's own parameters.

    For a model given by numbers, h is :func:`impulse_response` and ``back`` is
    empty. Otherwise h is written in positive parameters of the case (decay
    rate σ, frequencies ωn, ωd, decay rates p, q of the overdamped modes), so
    that SymPy sees the structure of the roots; ``model_h`` is the model in
    those parameters and ``back`` maps them to the model's.
    """
    m, c, k = model.mass, model.damping, model.stiffness
    if not (m.free_symbols | c.free_symbols | k.free_symbols):
        return impulse_response(model, 1, case=case).rhs, case_model(model, case), {}
    x = model.coordinate
    if case is DampingCase.UNDAMPED and k.is_zero:
        return t / m, SDOF(m, 0, 0, coordinate=x), {}
    if case in (DampingCase.UNDAMPED, DampingCase.CRITICALLY_DAMPED):
        wn = sp.Dummy("omega_n", positive=True)
        back = {wn: model.natural_frequency}
        if case is DampingCase.UNDAMPED:
            return sp.sin(wn * t) / (m * wn), SDOF(m, 0, m * wn**2, coordinate=x), back
        return t * sp.exp(-wn * t) / m, SDOF(m, 2 * m * wn, m * wn**2, coordinate=x), back
    if case is DampingCase.UNDERDAMPED:
        sigma, wd = sp.Dummy("sigma", positive=True), sp.Dummy("omega_d", positive=True)
        back = {sigma: c / (2 * m), wd: sp.sqrt(4 * k * m - c**2) / (2 * m)}
        h = sp.exp(-sigma * t) * sp.sin(wd * t) / (m * wd)
        return h, SDOF(m, 2 * m * sigma, m * (sigma**2 + wd**2), coordinate=x), back
    slow = sp.Dummy("p", **({"positive": True} if k.is_positive else {"nonnegative": True}))
    fast = sp.Dummy("q", positive=True)
    root = sp.sqrt(c**2 - 4 * k * m)
    back = {slow: (c - root) / (2 * m), fast: (c + root) / (2 * m)}
    h = (sp.exp(-slow * t) - sp.exp(-fast * t)) / (m * (fast - slow))
    return h, SDOF(m, m * (slow + fast), m * slow * fast, coordinate=x), back


def _impulse_at_zero(forcing: sp.Expr) -> tuple:
    """``(I, rest)``: the impulse I struck at t = 0 and the forcing without it.

    I is read by :func:`symvib.loads.decompose` (so ``DiracDelta(2*t)`` counts
    1/2); ``rest`` is the forcing with each ``DiracDelta`` that strikes at
    t = 0 removed.
    """
    strength = sp.Add(*(value for b, value in decompose(forcing).impulses if b == 0))

    def strikes_at_zero(e) -> bool:
        return isinstance(e, sp.DiracDelta) and sp.simplify(e.args[0].subs(t, 0)) == 0

    return strength, forcing.replace(strikes_at_zero, lambda e: sp.Integer(0))


def duhamel_response(model, forcing=None, x0=0, v0=0, *, case=None,
                     unevaluated: bool = False) -> sp.Equality:
    """Return x(t) = x_free(t) + ∫_0^t F(τ) h(t - τ) dτ, the convolution (Duhamel) integral.

    Parameters
    ----------
    model : SDOF
    forcing : expression, optional
        F(t) for t >= 0; the model's own forcing if omitted.
    x0, v0 : expression
        Initial displacement and velocity (from rest by default).
    case : DampingCase or str, optional
        As for :meth:`SDOF.free_response`.
    unevaluated : bool
        Return the integral as an unevaluated ``sympy.Integral`` (any forcing,
        not verified) instead of evaluating it. An impulse I δ(t) at t = 0 is
        taken out of the integral as I h(t), counted whole: SymPy's
        ``Heaviside(0) = 1/2`` would count it by half at the lower limit.

    Returns
    -------
    Equality
        ``Eq(x(t), ...)``; h is :func:`impulse_response` with Î = 1. When
        evaluated, the result is verified in the equation of motion and the
        initial conditions. A switched forcing (``Heaviside``, ``DiracDelta``,
        a ``Piecewise`` in t: the loads of :mod:`symvib.loads`) is evaluated
        by :func:`symvib.transient.response`, the exact and verified Laplace
        route, which is what the convolution integral equals; an impulse at
        t = 0 counts whole there (x'(0+) = v0 + I/m).

    Raises
    ------
    UnsupportedForcingError
        If the integral is to be evaluated and F(t) is not a sum of terms
        t^n e^{at} (sin or cos)(bt) (polynomials, exponentials, harmonics and
        their products), the terms whose integral symvib evaluates exactly
        and in bounded time. Nothing is left silently unevaluated.
    ModelError
        If the forcing depends on the coordinate, or whether it resonates with
        the system (a forcing exponent equal to a characteristic root) is
        undecided.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> duhamel_response(SDOF(1, 0, 1), 1)
    Eq(x(t), 1 - cos(t))
    >>> duhamel_response(SDOF(1, 0, 1), sp.cos(t))
    Eq(x(t), t*sin(t)/2)
    """
    if not isinstance(unevaluated, bool):
        raise SymvibTypeError(f"unevaluated must be True or False, got {unevaluated!r}")
    x = model.coordinate
    forcing = model.forcing if forcing is None else sympify_strict(forcing, what="forcing")
    if forcing.has(x):
        raise ModelError(
            f"forcing must be a function of t only, got {forcing}, which depends on {x}"
        )
    x0, v0 = initial_conditions(x0, v0)
    model._require_viscous("the convolution (Duhamel) response")

    if unevaluated:
        at_zero, rest = _impulse_at_zero(forcing) if is_switched(forcing) else (0, forcing)

        def build(c: DampingCase, stable: bool) -> sp.Expr:
            tau = sp.Symbol("tau", real=True)
            if tau in forcing.free_symbols | model.free_symbols:
                tau = sp.Dummy("tau", real=True)
            kernel = _free(model, 0, 1 / model.mass, c, stable)              # h(t)
            free = _free(model, x0, v0, c, stable) if (x0, v0) != (0, 0) else 0
            struck = at_zero * kernel                     # I δ(t) at t = 0, counted whole
            return free + struck + sp.Integral(rest.subs(t, tau) * kernel.subs(t, t - tau),
                                               (tau, 0, t))

        return sp.Eq(x, _per_case(model, case, build))

    if is_switched(forcing):
        return transient_response(model.replace(forcing=forcing), x0, v0, case=case)

    real = _real_symbols(forcing, x0, v0, model.mass, model.damping, model.stiffness)
    to_user = {d: s_ for s_, d in real.items()}
    real_model = model.subs(real) if real else model
    real_forcing, rx0, rv0 = (e.xreplace(real) for e in (forcing, x0, v0))
    parameters = set().union(*(getattr(real_model, name).free_symbols
                               for name in ("mass", "damping", "stiffness")))

    def build(c: DampingCase, stable: bool) -> sp.Expr:
        kernel, kernel_model, back = _kernel(real_model, c)
        forced = _convolution(real_forcing, kernel, back)
        if real_forcing.free_symbols & parameters:
            forced = _tidy(forced.xreplace(back))                  # verified in the model's terms
            _verify_response(real_model, c, forced, real_forcing, 0, 0, "convolution integral")
        else:                                                     # in the case's own terms
            _verify_response(kernel_model, c, forced, real_forcing, 0, 0, "convolution integral")
            forced = _tidy(forced.xreplace(back))
        if (rx0, rv0) != (0, 0):
            forced += _free(real_model, rx0, rv0, c, stable)
        return forced

    return sp.Eq(x, _per_case(real_model, case, build).xreplace(to_user))
