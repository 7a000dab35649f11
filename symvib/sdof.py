"""The linear single-degree-of-freedom model m x'' + c x' + k x = F(t) (Eq. 15).

Identification from an equation of motion, the textbook's quantities
(ωn, fn, τn, c_c, ζ, ωd), the standard form, and the characteristic equation.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import sympy as sp

from ._sympify import sympify_strict
from ._validate import constant, real
from ._validate import coordinate as checked_coordinate
from .damping import DampingCase, Stability, _case_conditions, _damping_case, _stability
from .errors import (
    IndeterminateCaseError,
    ModelError,
    NonlinearModelError,
    SymvibTypeError,
    TimeVaryingModelError,
)
from .forced import _nondimensional_steady_state, _periodic_steady_state, _response, _steady_state
from .free import _free_response
from .latex import relation_latex
from .loads import is_switched
from ._budget import limited
from .numeric import _model_evaluator
from .parsing import guarded, require_bounded, require_terms
from .symbols import g, is_coordinate, omega_n, s, t, zeta
from .transient import response as transient_response

__all__ = ["SDOF", "natural_frequency_from_deflection"]

#: CPU seconds :meth:`SDOF.from_equation` may take (an equation near the 100-term bound takes
#: 0.4; :func:`symvib.time_limit` gives more); past it a ModelError names the bound.
FROM_EQUATION_SECONDS = 5


def natural_frequency_from_deflection(delta, g=g) -> sp.Expr:
    """Return fn = (1/2π) sqrt(g/Δ) from the static deflection Δ (Eq. 13).

    Examples
    --------
    >>> import sympy as sp
    >>> natural_frequency_from_deflection(sp.Symbol("Delta", positive=True))
    sqrt(g)/(2*pi*sqrt(Delta))
    """
    delta = constant(delta, "static deflection", sign="positive")
    g = constant(g, "gravity g", sign="positive")
    return sp.sqrt(g / delta) / (2 * sp.pi)


def _uses_coordinate(expr: sp.Expr, x: sp.Expr) -> bool:
    """Whether ``expr`` involves the coordinate: x(t), or x at another time such as x(t - 1)."""
    return expr.has(x) or any(f.func == x.func for f in expr.atoms(sp.core.function.AppliedUndef))


def _coefficient(value, name: str, x: sp.Expr, *, sign: str) -> sp.Expr:
    """``value`` as a coefficient of the model, checked by :func:`symvib._validate.constant`.

    A coefficient on the coordinate or one varying in time is refused first, with
    the errors of those kinds (the model would not be linear with constant coefficients).
    """
    value = sympify_strict(value, what=name)
    if _uses_coordinate(value, x):
        raise NonlinearModelError(value, f"{name} must not depend on {x}, got {value}")
    if value.has(t):
        raise TimeVaryingModelError(
            f"{name} must be constant, got {value}, which depends on t (time-varying "
            "coefficients are not a linear constant-coefficient model)"
        )
    return constant(value, name, sign=sign)


@dataclass(frozen=True)
class SDOF:
    """The linear model ``m x'' + c x' + k x = F(t)`` (Eq. 15).

    Parameters
    ----------
    mass, damping, stiffness : expression
        m > 0; c and k real, of either sign (c > 0, k > 0 is a stable model; a
        negative one is unstable, see :meth:`stability`); floats are taken as
        exact rationals.
    forcing : expression
        F(t), the external force; 0 for free vibration.
    coordinate : applied function, optional
        The coordinate, ``x(t)`` by default.
    loss_factor : expression, keyword-only
        β >= 0, the loss factor of hysteretic (structural) damping: the
        complex stiffness k(1 + iβ), defined for harmonic motion only. Its
        steady state is :meth:`steady_state`; a time-domain response
        (:meth:`free_response`, :meth:`response`) raises
        :class:`~symvib.errors.ModelError` (see :meth:`equivalent_viscous`).
        0 (viscous damping only) by default.

    Examples
    --------
    >>> import sympy as sp
    >>> m, c, k = sp.symbols("m c k", positive=True)
    >>> model = SDOF(m, c, k)
    >>> model.natural_frequency
    sqrt(k)/sqrt(m)
    >>> model.damping_ratio
    c/(2*sqrt(k)*sqrt(m))
    >>> model.characteristic_equation()
    Eq(c*s + k + m*s**2, 0)
    """

    mass: sp.Expr
    damping: sp.Expr
    stiffness: sp.Expr
    forcing: sp.Expr = sp.Integer(0)
    coordinate: sp.Expr | None = None
    loss_factor: sp.Expr = dataclasses.field(default=sp.Integer(0), kw_only=True)

    def __post_init__(self) -> None:
        x = checked_coordinate(self.coordinate)
        object.__setattr__(self, "coordinate", x)
        for name, sign in (("mass", "positive"), ("damping", None), ("stiffness", None)):
            object.__setattr__(self, name, _coefficient(getattr(self, name), name, x, sign=sign))
        forcing = sympify_strict(self.forcing, what="forcing")
        if _uses_coordinate(forcing, x):
            raise ModelError(
                f"forcing must be a function of t only, got {forcing}, which involves the "
                f"coordinate {x.func}; "
                "move that term to the left side of the equation"
            )
        object.__setattr__(self, "forcing", real(forcing, "forcing"))
        object.__setattr__(self, "loss_factor",
                           _coefficient(self.loss_factor, "loss factor beta", x,
                                        sign="nonnegative"))

    def __repr__(self) -> str:
        """The fields as ``dataclasses`` writes them; the loss factor only when it is not 0."""
        shown = ", ".join(f"{f.name}={getattr(self, f.name)!r}" for f in dataclasses.fields(self)
                          if f.name != "loss_factor" or self.hysteretic)
        return f"SDOF({shown})"

    # --- construction ---------------------------------------------------

    @classmethod
    @guarded("identifying m, c and k in the equation")
    @limited(FROM_EQUATION_SECONDS, "identifying m, c and k in the equation")
    def from_equation(cls, equation, x) -> "SDOF":
        """Identify m, c, k and F(t) in a linear constant-coefficient equation.

        The equation may be arranged in any way: terms on both sides, scaled,
        unexpanded (``m*(x'' + 2*zeta*wn*x' + wn**2*x) = F``). Symbolic
        denominators of the coefficients are cleared, so
        ``x'' + (c/m) x' + (k/m) x = 0`` gives back m, c and k; when every
        coefficient is symbolic, a numeric factor of them all and an overall
        sign are removed (``2*(m x'' + c x' + k x) = 2 F`` gives m, c, k).
        Plain numbers are kept as written: ``2 x'' + 4 x' + 6 x = 8`` is
        m = 2, c = 4, k = 6.

        Raises
        ------
        NonlinearModelError
            For a term such as ``k*x**3``, ``sin(x)`` or ``x*x'`` (named).
        TimeVaryingModelError
            If a coefficient depends on t.
        ModelError
            If there is no x'' term, a derivative above the second, x at another
            time than t (``x(t - 1)``, ``x(0)``), or unphysical coefficients.

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> x = coordinate("x")
        >>> m, c, k, F0, w = sp.symbols("m c k F_0 omega", positive=True)
        >>> eq = sp.Eq(x.diff(t, 2) + c/m*x.diff(t) + k/m*x, F0/m*sp.sin(w*t))
        >>> SDOF.from_equation(eq, x)
        SDOF(mass=m, damping=c, stiffness=k, forcing=F_0*sin(omega*t), coordinate=x(t))
        """
        if not is_coordinate(x):
            raise SymvibTypeError(f"x must be the coordinate as an applied function of t, got {x!r}")
        if isinstance(equation, sp.Equality):
            require_bounded(equation, "the equation of motion")      # before lhs - rhs
            expr = equation.lhs - equation.rhs
        elif isinstance(equation, sp.Expr):
            expr = equation
        else:
            raise SymvibTypeError(
                f"equation must be a SymPy Eq or an expression equal to zero, got "
                f"{type(equation).__name__} {equation!r}"
            )
        expr = sympify_strict(require_bounded(expr, "the equation of motion"),
                              what="equation of motion")
        # carry out derivatives written unevaluated, such as d/dt (x + Δ) or d²/dt² (m x)
        expr = expr.replace(lambda a: isinstance(a, sp.Derivative) and a.has(x), lambda d: d.doit())
        acc, vel, pos = sp.Dummy("a"), sp.Dummy("v"), sp.Dummy("u")
        back = {acc: x.diff(t, 2), vel: x.diff(t), pos: x}
        for d in expr.atoms(sp.Derivative):
            if d.expr == x and (d.variables != (t,) * len(d.variables) or len(d.variables) > 2):
                raise ModelError(
                    f"the equation holds {d}; a single-degree-of-freedom model is of "
                    "second order in time"
                )
        elsewhere = [a for a in expr.atoms(sp.core.function.AppliedUndef, sp.Subs)
                     if a != x and _uses_coordinate(a, x)]
        if elsewhere:
            raise ModelError(
                f"the equation holds {elsewhere[0]}, the coordinate at another time than t; "
                f"symvib handles {x} and its derivatives at the same time t"
            )
        plain = expr.xreplace({x.diff(t, 2): acc}).xreplace({x.diff(t): vel}).xreplace({x: pos})
        require_terms(plain, "the equation of motion")      # before sp.expand
        coeffs = {acc: sp.Integer(0), vel: sp.Integer(0), pos: sp.Integer(0)}
        rest = []
        for term in sp.Add.make_args(sp.expand(plain)):
            if not term.has(acc, vel, pos):
                rest.append(term)
                continue
            poly = term.as_poly(acc, vel, pos)
            if poly is None or poly.total_degree() != 1:
                raise NonlinearModelError(term.xreplace(back))
            (monomial, coeff), = poly.terms()
            var = (acc, vel, pos)[monomial.index(1)]
            if coeff.has(t):
                raise TimeVaryingModelError(
                    f"the coefficient {coeff} of {back[var]} depends on t; symvib handles "
                    "constant coefficients"
                )
            coeffs[var] += coeff
        ma, cv, ku = (sp.factor_terms(coeffs[v]) for v in (acc, vel, pos))
        forcing = -sp.Add(*rest)
        if ma == 0 or (ma.is_zero is not False and sp.simplify(ma) == 0):
            raise ModelError(
                f"the equation has no {x.diff(t, 2)} term: it is not a second-order "
                "equation of motion"
            )
        ma, cv, ku, forcing = _normalize(ma, cv, ku, forcing)
        return cls(ma, cv, ku, forcing, coordinate=x)

    def replace(self, **changes) -> "SDOF":
        """Return a copy with some fields changed (``dataclasses.replace``)."""
        return dataclasses.replace(self, **changes)

    def subs(self, values) -> "SDOF":
        """Return the model with values for its symbols (keys: symbols or names).

        As with SymPy's ``subs``, a symbol the model does not hold changes
        nothing; an unknown name raises :class:`~symvib.errors.ModelError`.
        """
        mapping = _value_map(self, values)
        return self.replace(**{
            name: getattr(self, name).subs(mapping)
            for name in ("mass", "damping", "stiffness", "forcing", "loss_factor")
        })

    @property
    def free_symbols(self) -> set:
        """The symbols of the model's parameters and forcing (not t)."""
        found = set()
        for value in (self.mass, self.damping, self.stiffness, self.forcing, self.loss_factor):
            found |= value.free_symbols
        return found - {t}

    # --- quantities (Eqs. 7, 11-12, 22-25) ------------------------------

    @property
    def natural_frequency(self) -> sp.Expr:
        """ωn = sqrt(k/m), rad/s (Eq. 7)."""
        return sp.sqrt(self.stiffness / self.mass)

    @property
    def natural_frequency_hz(self) -> sp.Expr:
        """fn = ωn/(2π) = (1/2π) sqrt(k/m), Hz (Eq. 12)."""
        return self.natural_frequency / (2 * sp.pi)

    @property
    def period(self) -> sp.Expr:
        """τn = 2π sqrt(m/k) (Eq. 11)."""
        self._require_stiffness("the natural period is undefined: the stiffness is zero")
        return 2 * sp.pi * sp.sqrt(self.mass / self.stiffness)

    @property
    def critical_damping(self) -> sp.Expr:
        """c_c = 2 m ωn = 2 sqrt(k m) (Eq. 22)."""
        return 2 * sp.sqrt(self.stiffness * self.mass)

    @property
    def damping_ratio(self) -> sp.Expr:
        """ζ = c/c_c (Eq. 23)."""
        self._require_stiffness("the damping ratio is undefined: the stiffness is zero (c_c = 0)")
        return self.damping / self.critical_damping

    @property
    def damped_frequency(self) -> sp.Expr:
        """ωd = ωn sqrt(1 - ζ**2) (Eq. 25); real in the underdamped case."""
        self._require_stiffness("the damped frequency is undefined: the stiffness is zero")
        return self.natural_frequency * sp.sqrt(1 - self.damping_ratio**2)

    @property
    def hysteretic(self) -> bool:
        """Whether the model has hysteretic damping (a loss factor not known to be 0)."""
        return not self.loss_factor.is_zero

    def equivalent_viscous(self, frequency) -> "SDOF":
        """The viscous model that dissipates what the hysteretic one does at ``frequency``.

        c_eq = c + β k/ω, the dashpot dissipating π β k X² per cycle of
        X sin(ω t) (:func:`symvib.equivalent_viscous_damping`), and no loss
        factor: a time-domain model valid near that one frequency only.

        Examples
        --------
        >>> SDOF(1, 0, 400, loss_factor=0.05).equivalent_viscous(20)
        SDOF(mass=1, damping=1, stiffness=400, forcing=0, coordinate=x(t))
        """
        w = constant(frequency, "frequency omega", sign="positive")
        return self.replace(damping=self.damping + self.loss_factor * self.stiffness / w,
                            loss_factor=sp.Integer(0))

    def _require_viscous(self, what: str) -> None:
        """Refuse a time-domain response of a hysteretic model."""
        if self.hysteretic:
            raise ModelError(
                f"{what} of a hysteretic model (loss factor beta = {self.loss_factor}) is "
                "ill-posed in the time domain: the complex stiffness k(1 + i beta) is defined "
                "for harmonic motion only; use steady_state(), or "
                "equivalent_viscous(omega) for the viscous model at a stated frequency"
            )

    def _require_stiffness(self, message: str) -> None:
        if self.stiffness.is_zero:
            raise ModelError(message)

    def symbol_values(self) -> dict:
        """``{ζ: ..., ωn: ...}``: the textbook symbols in this model's parameters."""
        return {zeta: self.damping_ratio, omega_n: self.natural_frequency}

    # --- equations --------------------------------------------------------

    def homogeneous_lhs(self) -> sp.Expr:
        """``m x'' + c x' + k x``, the left side of Eqs. 15-16."""
        x = self.coordinate
        return self.mass * x.diff(t, 2) + self.damping * x.diff(t) + self.stiffness * x

    def equation_of_motion(self) -> sp.Equality:
        """``Eq(m x'' + c x' + k x, F(t))`` (Eq. 15)."""
        return sp.Eq(self.homogeneous_lhs(), self.forcing, evaluate=False)

    def standard_form(self, *, symbolic: bool = False) -> sp.Equality:
        """``Eq(x'' + 2ζωn x' + ωn² x, F(t)/m)`` (Eq. 8 when undamped).

        Written with the model's own parameters (2ζωn = c/m, ωn² = k/m) by
        default; with ``symbolic=True`` in the symbols ζ and ωn (without the
        ζ term when c = 0, as Eq. 8).

        Raises
        ------
        ModelError
            For ``symbolic=True`` when the stiffness is zero (ζ is undefined).
        """
        x = self.coordinate
        m, c, k = self.mass, self.damping, self.stiffness
        if symbolic:
            self._require_stiffness("the standard form has no zeta, omega_n symbols: the "
                                    "stiffness is zero, so zeta = c/c_c is undefined")
            damping_term = 0 if c.is_zero else 2 * zeta * omega_n * x.diff(t)
            lhs = x.diff(t, 2) + damping_term + omega_n**2 * x
        else:
            lhs = x.diff(t, 2) + c / m * x.diff(t) + k / m * x
        return sp.Eq(lhs, self.forcing / m, evaluate=False)

    def characteristic_equation(self) -> sp.Equality:
        """``Eq(m s² + c s + k, 0)``, from the trial solution x = e^{st} (Eqs. 17-18)."""
        return sp.Eq(self.mass * s**2 + self.damping * s + self.stiffness, 0, evaluate=False)

    def characteristic_roots(self, *, form: str = "parameters") -> tuple:
        """The roots (s1, s2) of the characteristic equation.

        ``form="parameters"``: s = -c/(2m) ± sqrt((c/2m)² - k/m) (Eq. 19);
        ``form="zeta"``: s = (-ζ ± sqrt(ζ² - 1)) ωn (Eq. 24) in the symbols ζ,
        ωn, written (-ζ ± i sqrt(1 - ζ²)) ωn when the model is underdamped (Eq. 25).

        Raises
        ------
        ModelError
            For ``form="zeta"`` when the stiffness is zero (ζ is undefined).
        """
        if form == "parameters":
            m, c, k = self.mass, self.damping, self.stiffness
            root = sp.sqrt((c / (2 * m)) ** 2 - k / m)
            return (-c / (2 * m) + root, -c / (2 * m) - root)
        if form == "zeta":
            self._require_stiffness("the roots have no zeta form: the stiffness is zero, so "
                                    "zeta = c/c_c is undefined")
            try:
                underdamped = self.damping_case() is DampingCase.UNDERDAMPED
            except IndeterminateCaseError:  # undecided case: the general form
                underdamped = False
            root = sp.I * sp.sqrt(1 - zeta**2) if underdamped else sp.sqrt(zeta**2 - 1)
            return ((-zeta + root) * omega_n, (-zeta - root) * omega_n)
        raise SymvibTypeError(f"form must be 'parameters' or 'zeta', got {form!r}")

    # --- damping case and free response -----------------------------------

    def damping_case(self, values=None) -> DampingCase:
        """The damping case, decided from ``values`` or from assumptions.

        Decided from the sign of c² − 4mk (Eq. 18), i.e. ζ against 1 (Eq. 23):
        from ``values`` (numbers for the model's symbols, by symbol or name) or from
        the symbols' assumptions; :class:`~symvib.errors.IndeterminateCaseError`
        states the conditions when neither decides, and an unstable model raises
        :class:`~symvib.errors.UnstableModelError` (see :meth:`stability`).
        """
        return _damping_case(self, values)

    def stability(self, values=None) -> Stability:
        """Whether the free vibration decays, stays bounded or grows (see :mod:`symvib.damping`).

        A negative stiffness (the linearized inverted pendulum) or damping
        (self-excited vibration) is an unstable model: accepted, its free
        response derived (it grows), but it has no damping case.
        """
        return _stability(self, values)

    def case_conditions(self) -> dict:
        """``{DampingCase: condition}``, each in the model's own parameters (Eq. 22)."""
        return _case_conditions(self)

    def free_response(self, x0=None, v0=None, case=None, method: str = "characteristic",
                      *, form: str = "standard") -> sp.Equality:
        """The free response ``Eq(x(t), ...)``, x(0) = x0, x'(0) = v0 (Eqs. 9-28).

        ``method="characteristic"`` builds it from the roots of Eq. 18,
        ``"dsolve"`` through ``sympy.dsolve``; both are verified by substitution.
        With the case undecided, a ``Piecewise`` over the cases the assumptions
        allow; ``form="amplitude_phase"`` gives Eq. 26 for the underdamped case.
        A hysteretic model raises :class:`~symvib.errors.ModelError`."""
        self._require_viscous("the free response")
        return _free_response(self, x0, v0, case=case, method=method, form=form)

    # --- forced response (symvib.forced) ---

    def steady_state(self):
        """The harmonic steady state (Eqs. 30-34): X, φ and x_p = X sin(ωt − φ), verified in the
        equation of motion; one component per harmonic of the forcing."""
        return _steady_state(self)

    def response(self, x0=None, v0=None, case=None) -> sp.Equality:
        """The total response ``Eq(x(t), ...)``, meeting x(0) = x0, x'(0) = v0.

        Harmonic forcing (and constant loads): transient plus steady state,
        in :mod:`symvib.forced`. Pulses, ramps, delayed loads and
        impulses (:mod:`symvib.loads`, any ``Heaviside``/``DiracDelta`` forcing):
        the Laplace route of :func:`symvib.transient.response`, an impulse at
        t = 0 counted whole. A hysteretic model raises
        :class:`~symvib.errors.ModelError` (see :meth:`equivalent_viscous`).
        """
        self._require_viscous("the total response")
        if is_switched(self.forcing):
            return transient_response(self, x0, v0, case=case)
        return _response(self, x0, v0, case=case)

    def periodic_steady_state(self, f, period, terms: int):
        """The steady state under a periodic force ``f`` given over one period, to ``terms`` harmonics.

        The sum of the harmonics' steady states (Eqs. 30-32) of the force's
        Fourier series (:func:`symvib.loads.fourier_series`), with the series and
        its truncation error; see :class:`symvib.forced.PeriodicSteadyState`.
        """
        return _periodic_steady_state(self, f, period, terms)

    def nondimensional_steady_state(self, index=None):
        """X and φ in r = ω/ωn and ζ (Eqs. 35-36, 40-41)."""
        return _nondimensional_steady_state(self, index)

    # --- numeric evaluators (symvib.numeric) ---

    def evaluator(self, _response: str = "free", args=None, *, x0=None, v0=None,
                  modules: str = "numpy", cse=True):
        """A fast numeric function of the free, steady-state or total response.

        Stable at every ζ, with the numeric parameters bound (and overridable);
        the numbers of a numeric model become parameters with
        defaults, so the stable all-case form is evaluated (see :mod:`symvib.numeric`).
        """
        if _response != "steady_state":
            self._require_viscous(f"the {_response} response")
        return _model_evaluator(self, _response, args, x0=x0, v0=v0, modules=modules, cse=cse)

    # --- display ------------------------------------------------------------

    def _repr_latex_(self) -> str:
        """The equation of motion as the textbook writes it: m ẍ + c ẋ + k x = F(t) (Eq. 15)."""
        x = self.coordinate
        terms = []
        for coefficient, term in ((self.mass, x.diff(t, 2)), (self.damping, x.diff(t)),
                                  (self.stiffness, x)):
            if coefficient.is_zero:
                continue
            shown = relation_latex(term)
            if coefficient != 1:
                value = sp.latex(coefficient)
                if isinstance(coefficient, sp.Add):
                    value = f"\\left({value}\\right)"
                shown = f"{value} {shown}"
            terms.append(shown)
        if self.hysteretic and not self.stiffness.is_zero:   # k x shown as k(1 + iβ) x
            stiffness = sp.latex(self.stiffness) if self.stiffness != 1 else ""
            beta = sp.latex(sp.I * self.loss_factor)
            terms[-1] = f"{stiffness} \\left(1 + {beta}\\right) {relation_latex(x)}".lstrip()
        return f"$\\displaystyle {' + '.join(terms)} = {sp.latex(self.forcing)}$"


def _normalize(ma, cv, ku, forcing):
    """Clear symbolic denominators, a shared numeric factor and a leading minus sign.

    Numeric denominators and factors are left alone unless every coefficient is
    symbolic: in ``2 x'' + 4 x' + 6 x = 8`` the numbers are the parameters.
    """
    # symbolic part of each denominator: x'' + c/(2 m) x' gives m, not 2 m
    dens = [sp.fraction(sp.together(v))[1].as_content_primitive()[1] for v in (ma, cv, ku)]
    common = sp.lcm_list(dens)
    values = [ma, cv, ku]
    if common != 1:
        values = [sp.cancel(v * common) for v in values]
        forcing = sp.expand(forcing * common)
    nonzero = [v for v in values if v != 0]
    content = values[0].as_content_primitive()[0]
    if content != 1 and not any(v.is_number for v in nonzero) and all(
        (v.as_content_primitive()[0] / content).is_integer for v in nonzero
    ):
        values = [v / content for v in values]
        forcing = sp.expand(forcing / content)
    if values[0].could_extract_minus_sign() or values[0].is_negative:
        values = [-v for v in values]
        forcing = -forcing
    values = [sp.factor_terms(v) for v in values]
    return (*values, forcing)


def _value_map(model, values) -> dict:
    """``values`` with names resolved to the model's symbols and numbers made exact."""
    if not isinstance(values, dict):
        raise SymvibTypeError(f"values must be a dict of symbol -> value, got {values!r}")
    by_name = {str(sym): sym for sym in model.free_symbols}
    mapping = {}
    for key, value in values.items():
        if isinstance(key, str):
            if key not in by_name:
                raise ModelError(f"the model has no symbol named {key!r}; it has {sorted(by_name)}")
            key = by_name[key]
        elif not isinstance(key, sp.Symbol):
            raise SymvibTypeError(f"values keys must be symbols or names, got {key!r}")
        mapping[key] = sympify_strict(value, what=f"value of {key}")
    return mapping


def _scaled_to_mass(model: "SDOF", mass: sp.Expr) -> "SDOF":
    """Return ``model`` scaled so its mass is ``mass`` (W/g stays W/g, not W).

    ``SDOF.from_equation`` clears symbolic denominators (it cannot know which
    coefficient is the mass); a body or an energy model knows its mass, and
    c, k, F must be its own for c_c = 2 sqrt(m k) and the static deflection to hold.
    """
    factor = sp.cancel(mass / model.mass)
    if factor == 1 or factor.has(t) or factor.atoms(sp.core.function.AppliedUndef):
        return model
    return dataclasses.replace(model, mass=mass, damping=sp.cancel(model.damping * factor),
                               stiffness=sp.cancel(model.stiffness * factor),
                               forcing=sp.expand(model.forcing * factor))
