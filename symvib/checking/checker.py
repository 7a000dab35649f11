r"""Checking hand derivations: is a student's result right, and if not, how is it wrong?

:func:`check` compares a candidate -- a SymPy object, plain-text math, LaTeX,
or a Python function -- with a reference result and returns a :class:`Verdict`:
``.equivalent``, ``.method`` (how it was decided), ``.counterexample`` (a point
where the two differ, with both values) and ``.explanation`` (what to fix).
:func:`check_steps` finds the first step of a derivation that does not follow
from the one before.

The pipeline (the comparison itself is :mod:`symvib.checking.compare`):

1. *read*: text through :func:`symvib.parse` (never ``eval``; bounded), with the
   reference's symbols, so every name takes the reference's assumptions; a
   function is called with those symbols, its ``math``/``numpy`` calls mapped
   to SymPy's;
2. *decide*, in a worker process under a time, CPU and memory limit
   (:mod:`symvib.checking.sandbox`): random points of the physical domain at 40
   digits, and exact simplification under the assumptions where it can still decide
   (not for an answer that differs by varying amounts); relations as relations;
3. *diagnose*: sign, constant factor, missing or extra term, sin/cos swapped,
   ωn for ωd, the phase's quadrant, the equation of motion and the initial
   conditions.

Notes
-----
*Domain.* A symbol declared without assumptions is a positive physical
parameter (a mass, a stiffness, an amplitude); ``x_0``, ``v_0``, phases
(``phi``, ``psi``, ``theta``) and constants ``A``, ``B``, ``C_1``, ``C_2`` are
real of either sign; ``s`` stays complex. Declared assumptions are kept:
``real=True`` means both signs are sampled. Numeric points put positive
parameters in [0.25, 5], t in (0, 6], real symbols on both sides of 0, ζ and
r alternately below and above 1 (ζ within the damping case's range when there
is one; with m, c, k and no ζ, c is drawn as 2 ζ sqrt(k m) the same way), and
skip points where the reference is undefined. Where it is complex (the roots for
ζ < 1) both parts are compared; where a reference real elsewhere turns complex,
either square root of the negative number is taken (its conjugate counts).
``domain={"r": (0, 1)}`` narrows a symbol to an interval. Textbook symbols are
written in the other side's parameters when only one side uses them:
ωn = sqrt(k/m), ζ = c/(2 sqrt(k m)), ωd = ωn sqrt(1 - ζ²), r = ω/ωn,
c_c = 2 sqrt(k m) (a model's own values when the reference is a model's).

*Tolerance.* Exact answers must agree to 28 of 40 digits (so round-off never
decides). A decimal the student typed, with its last digit in the place
10^e, stands for any number within h = 10^e/2 of it (``0.0667`` for 1/15, but not
``0.0668``); the answer is accepted where it is within the first-order effect
of those roundings, Σ |∂answer/∂vᵢ| hᵢ (so ``0.5 sin(2t)`` is not
``0.6 sin(2t)``). Python floats count the same way, by their shortest repr,
with at least 10^-12 relative for their arithmetic; exponents such as ``0.5``
are exact. An exact match is tried first: ``2.0 x`` is ``2 x``.
``tolerance=0.01`` replaces the rule by a relative tolerance of 1 %.

*Limits.* Each check runs under ``timeout`` seconds (default
:data:`DEFAULT_TIMEOUT`) of the caller's wall time, waiting for a free worker
included, in one of ``os.cpu_count()`` worker processes, started on first use
(about 0.4 s, not counted) and reused (a trivial check then costs about a
millisecond), isolated from the working directory, with 1 GiB
of memory beyond its start-up size, a CPU limit and no file writes; when the
time is up it is killed, even inside SymPy's C code, and
:class:`~symvib.errors.CheckTimeout` is raised. Within the worker, exact
simplification gets a fifth of the time and each numeric value half a second,
so a slow simplification gives way to sampling (of the CPU time; a limit set by
``SYMVIB_CHECK_TIMEOUT`` for a loaded server is wall time only, the stages
divide at most the default 5 s of CPU: the same verdict as on an idle machine).
Text is refused with :class:`~symvib.errors.ParseError` before any work when it
is unsafe or oversized. A Python function candidate is called in the calling process (it
is the caller's own code) to build its expression; only what it returns is
compared in the worker.

Examples
--------
>>> import sympy as sp
>>> from symvib import SDOF
>>> m, k = sp.symbols("m k", positive=True)
>>> check("sqrt(k/m)", SDOF(m, 0, k).natural_frequency).method
'exact'
>>> verdict = check("x_0*sin(omega_n*t) + v_0/omega_n*cos(omega_n*t)",
...                 "x_0*cos(omega_n*t) + v_0/omega_n*sin(omega_n*t)")
>>> verdict.equivalent, verdict.diagnosis
(False, 'sin/cos swapped')
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace
from fractions import Fraction
from numbers import Real

import sympy as sp

from . import sandbox, sigfigs
from .candidate import (
    as_basic, match_names, names_of, place_decimals, read_candidate, read_text,
    with_assumptions,
)
from .compare import compare
from .units import check_quantity, reference_unit
from .verdict import Counterexample, StepsVerdict, Verdict
from .domain import Job, Outcome
from .._sympify import sympify_strict
from .._validate import initial_conditions
from ..body import FreeBody
from ..damping import DampingCase, as_case, _damping_case
from ..errors import (
    CheckTimeout, IndeterminateCaseError, ParseError, SymvibError, SymvibTypeError,
)
from ..free import case_model
from ..models import StandardModel
from ..parsing import NAME, guarded, parse
from ..sdof import SDOF
from ..symbols import omega_d, omega_n, r, t, zeta

__all__ = ["check", "check_steps", "read_steps", "reference_quantity", "QUANTITIES",
           "DEFAULT_TIMEOUT"]

#: Seconds a check may take by default (the environment variable ``SYMVIB_CHECK_TIMEOUT``
#: overrides it, for a busy course server: the limit is wall time, the stages inside a check
#: count CPU time, so under load a check needs more wall time for the same verdict; the
#: stages then still divide at most these seconds of CPU, see :func:`stage_seconds`).
DEFAULT_TIMEOUT = 5.0


def default_timeout() -> float:
    """The default time limit of a check: ``SYMVIB_CHECK_TIMEOUT`` if set, else 5 s."""
    text = os.environ.get("SYMVIB_CHECK_TIMEOUT")
    if text is None:
        return DEFAULT_TIMEOUT
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise SymvibTypeError(f"SYMVIB_CHECK_TIMEOUT must be a positive number of seconds, "
                              f"got {text!r}")
    return value


def stage_seconds(timeout, limit: float) -> float:
    """The CPU seconds the stages of a check divide, for ``timeout=`` and the limit it gives.

    An explicit ``timeout=`` is both the wall-time limit and the CPU the stages
    divide (a fifth for simplification, ...). The limit of ``SYMVIB_CHECK_TIMEOUT``
    is wall time for a loaded machine: the stages divide no more than
    :data:`DEFAULT_TIMEOUT` of CPU, so that a check gives the verdict it gives
    on an idle machine with the default limit, only later.

    Examples
    --------
    >>> stage_seconds(None, 20.0), stage_seconds(20.0, 20.0), stage_seconds(None, 2.0)
    (5.0, 20.0, 2.0)
    """
    return limit if timeout is not None else min(limit, DEFAULT_TIMEOUT)


# --------------------------------------------------------------------------- options

def _timeout(value) -> float:
    if isinstance(value, bool) or not isinstance(value, Real) or not math.isfinite(value) \
            or value <= 0:
        raise SymvibTypeError(f"timeout must be a positive number of seconds, got {value!r}")
    return float(value)


def _tolerance(value) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, Real) or not 0 < value < 1:
        raise SymvibTypeError("tolerance must be a relative tolerance between 0 and 1 "
                              f"(0.01 for 1 %), got {value!r}")
    return float(value)


_ASSUMPTION_WORDS = {"positive", "nonnegative", "negative", "nonpositive", "real", "integer",
                     "nonzero", "complex"}


def _assumptions(value) -> dict:
    """``{name: {assumption: True}}`` from ``{"x": "real"}`` or ``{x: {"real": True}}``."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise SymvibTypeError("assumptions must map names to an assumption like 'real' or a "
                              f"dict like {{'positive': True}}, got {value!r}")
    out = {}
    for key, spec in value.items():
        name = key.name if isinstance(key, sp.Symbol) else key
        if not isinstance(name, str) or not NAME.match(name):
            raise SymvibTypeError(f"assumptions: {key!r} is not a symbol or a name like omega_n")
        if isinstance(spec, str):
            if spec not in _ASSUMPTION_WORDS:
                raise SymvibTypeError(f"assumptions[{name!r}]: unknown assumption {spec!r}; "
                                      f"use one of {sorted(_ASSUMPTION_WORDS)}")
            spec = {} if spec == "complex" else {spec: True}
        if not isinstance(spec, Mapping) or not all(isinstance(k, str) for k in spec):
            raise SymvibTypeError(f"assumptions[{name!r}] must be a word like 'real' or a dict "
                                  f"like {{'positive': True}}, got {spec!r}")
        try:
            sp.Symbol(name, **spec)
        except (ValueError, TypeError, AttributeError) as error:
            raise SymvibTypeError(f"assumptions[{name!r}]: {error}") from None
        out[name] = dict(spec)
    return out


def _domain(value) -> tuple:
    if value is None:
        return ()
    if not isinstance(value, Mapping):
        raise SymvibTypeError("domain must map names to intervals (low, high), like "
                              f"{{'r': (0, 1)}}, got {value!r}")
    out = []
    for key, interval in value.items():
        name = key.name if isinstance(key, sp.Symbol) else key
        if not isinstance(name, str) or not NAME.match(name):
            raise SymvibTypeError(f"domain: {key!r} is not a symbol or a name like omega_n")
        try:
            low, high = (sp.Rational(str(Fraction(str(v)))) if isinstance(v, (Real, str))
                         else sympify_strict(v, what=f"domain[{name!r}]") for v in interval)
        except (TypeError, ValueError, SymvibError):
            raise SymvibTypeError(f"domain[{name!r}] must be an interval (low, high) of "
                                  f"numbers, got {interval!r}") from None
        if not (low.is_Rational and high.is_Rational) or not low < high:
            raise SymvibTypeError(f"domain[{name!r}] must be an interval (low, high) with "
                                  f"low < high, got {interval!r}")
        out.append((name, low, high))
    return tuple(out)


def _case(value) -> str | None:
    return None if value is None else as_case(value).value


def _definitions(value) -> tuple:
    if value is None:
        return ()
    if not isinstance(value, Mapping):
        raise SymvibTypeError("definitions must map symbols (or names) to expressions, like "
                              f"{{'omega_d': omega_n*sqrt(1 - zeta**2)}}, got {value!r}")
    out = []
    for key, expr in value.items():
        symbol = key if isinstance(key, sp.Symbol) else sp.Symbol(key, positive=True) \
            if isinstance(key, str) and NAME.match(key) else None
        if symbol is None:
            raise SymvibTypeError(f"definitions: {key!r} is not a symbol or a name")
        if isinstance(expr, str):
            expr = parse(expr)
        out.append((symbol, sympify_strict(expr, what=f"definitions[{symbol.name!r}]")))
    return tuple(out)


# --------------------------------------------------------------------------- references

#: The quantities :func:`reference_quantity` knows, with what each is.
QUANTITIES: dict[str, str] = {
    "equation_of_motion": "m x'' + c x' + k x = F(t) (Eq. 15)",
    "standard_form": "x'' + 2 ζ ωn x' + ωn² x = F(t)/m (Eq. 8)",
    "characteristic_equation": "m s² + c s + k = 0 (Eq. 18)",
    "characteristic_roots": "the two roots s1, s2 (Eqs. 19, 24)",
    "natural_frequency": "ωn = sqrt(k/m) (Eq. 7)",
    "natural_frequency_hz": "fn = ωn/(2π) (Eq. 12)",
    "period": "τn = 2π sqrt(m/k) (Eq. 11)",
    "critical_damping": "c_c = 2 sqrt(k m) (Eq. 22)",
    "damping_ratio": "ζ = c/c_c (Eq. 23)",
    "damped_frequency": "ωd = ωn sqrt(1 - ζ²) (Eq. 25)",
    "free_response": "x(t) with x(0) = x0, x'(0) = v0 (Eqs. 10, 26-28)",
    "steady_state": "x_p(t) = X sin(ωt - φ) (Eq. 30)",
    "steady_state_amplitude": "X (Eqs. 31, 38)",
    "steady_state_phase": "φ, in [0, π] (Eqs. 32, 39)",
    "magnification_factor": "X k/F0 in r and ζ (Eq. 35)",
    "phase_angle": "φ in r and ζ (Eqs. 36, 41)",
    "response": "the total response, transient plus steady state",
}


@dataclass(frozen=True)
class _Reference:
    value: sp.Basic
    ode: sp.Basic | None = None
    initial: tuple | None = None
    definitions: tuple = ()
    case: str | None = None


def _sdof(model):
    if isinstance(model, SDOF):
        return model
    if isinstance(model, StandardModel):
        return model.build().sdof()
    if isinstance(model, FreeBody):
        return model.sdof()
    free_body = getattr(model, "free_body", None)        # a symvib.modelfile.ModelFile
    if callable(free_body):
        return free_body().sdof()
    raise SymvibTypeError("the model must be an SDOF, a FreeBody, a standard model or a "
                          f"model file, got {type(model).__name__}")


def _is_model(value) -> bool:
    return isinstance(value, (SDOF, FreeBody, StandardModel)) or callable(
        getattr(value, "free_body", None))


def _model_reference(model, name: str, x0=None, v0=None, case=None) -> _Reference:
    if not isinstance(name, str) or name not in QUANTITIES:
        raise SymvibTypeError(f"quantity must be one of {', '.join(QUANTITIES)}; got {name!r}")

    sdof = _sdof(model)
    case = None if case is None else as_case(case)
    decided = case
    if decided is None:
        try:
            decided = _damping_case(sdof)
        except IndeterminateCaseError:
            decided = None
    x0, v0 = initial_conditions(*(None if value is None else _expression(value, what)
                                  for value, what in ((x0, "x0"), (v0, "v0"))))
    x = sdof.coordinate
    definitions = _model_definitions(sdof, decided)
    ode = initial = None
    if name == "free_response":
        value = sdof.free_response(x0, v0, case=case)
        exact = case_model(sdof, decided) if decided is not None else sdof
        ode, initial = sp.Eq(exact.homogeneous_lhs(), 0, evaluate=False), (x0, v0)
    elif name == "response":
        value = sdof.response(x0, v0, case=case)
        ode, initial = sdof.equation_of_motion(), (x0, v0)
    elif name == "steady_state":
        value = sp.Eq(sp.Symbol(f"{x.func.__name__}_p"), sdof.steady_state().expression,
                      evaluate=False)
        ode = sdof.equation_of_motion()
    elif name == "steady_state_amplitude":
        value = sdof.steady_state().amplitude
    elif name == "steady_state_phase":
        value = sdof.steady_state().phase
    elif name in ("magnification_factor", "phase_angle"):
        form = sdof.nondimensional_steady_state()
        value = form.magnification if name == "magnification_factor" else form.phase
    elif name == "characteristic_roots":
        value = sp.Tuple(*sdof.characteristic_roots())
    else:
        value = getattr(sdof, name)
        value = value() if callable(value) else value
    return _Reference(value, ode, initial, definitions,
                      None if decided is None else decided.value)


def _model_definitions(sdof, case) -> tuple:
    out = [(zeta, sdof.damping_ratio), (omega_n, sdof.natural_frequency)] \
        if not sdof.stiffness.is_zero else []
    if out:
        out.append((omega_d, sdof.damped_frequency))
        out.append((sp.Symbol("c_c", positive=True), sdof.critical_damping))
    frequencies = [f for f in sdof.forcing.atoms(sp.sin, sp.cos)]
    if out and len(frequencies) == 1:
        w = sp.diff(frequencies[0].args[0], t)
        if w.is_Symbol:
            out.append((r, w / sdof.natural_frequency))
    if case is DampingCase.CRITICALLY_DAMPED and sdof.damping.is_Symbol:
        out.append((sdof.damping, sdof.critical_damping))
    return tuple(out)


def reference_quantity(model, name: str, *, x0=None, v0=None, case=None) -> sp.Basic:
    """Return the model's quantity ``name`` as a reference for :func:`check`.

    Parameters
    ----------
    model : SDOF, FreeBody, standard model or model file
    name : str
        One of :data:`QUANTITIES`: ``"natural_frequency"``, ``"free_response"``,
        ``"steady_state_amplitude"``, ``"steady_state_phase"``, ...
    x0, v0 : expression, optional
        Initial conditions for ``free_response`` and ``response`` (symbols
        ``x_0``, ``v_0`` if omitted).
    case : DampingCase or str, optional
        The damping case, for a model that does not decide it.

    Returns
    -------
    sympy object
        An expression, an equation (``Eq(x(t), ...)`` for a response) or a
        tuple (the characteristic roots).

    Raises
    ------
    SymvibTypeError
        For an unknown quantity or model type.
    ModelError
        As the model raises it (a quantity it does not have, a case it contradicts).

    Examples
    --------
    >>> from symvib import models
    >>> reference_quantity(models.forced(), "steady_state_amplitude")
    F_0/sqrt(c**2*omega**2 + (k - m*omega**2)**2)
    >>> reference_quantity(models.damped(), "critical_damping")
    2*sqrt(k)*sqrt(m)
    """
    return _model_reference(model, name, x0, v0, case).value


def _expression(value, what: str) -> sp.Expr:
    if isinstance(value, str):
        return parse(value)
    return sympify_strict(value, what=what)


#: References already read or derived (a class checks one reference many times): text and
#: SymPy objects by their text or srepr, models by identity (they are immutable; the dict
#: holds them, so an id is not reused).
_TEXT_REFERENCES: dict = {}
_MODEL_REFERENCES: dict = {}
_CACHED = 128


def _reference(reference, quantity, x0, v0, case) -> _Reference:
    """The reference read or derived, from the cache when it was before."""
    try:
        options = tuple(sp.srepr(v) if isinstance(v, sp.Basic) else v
                        for v in (quantity, x0, v0, case))
        hash(options)
    except TypeError:
        return _new_reference(reference, quantity, x0, v0, case)
    if _is_model(reference):
        _, cache = _MODEL_REFERENCES.setdefault(id(reference), (reference, {}))
        key = options
    elif isinstance(reference, (str, sp.Basic)):
        cache = _TEXT_REFERENCES
        key = (type(reference), sp.srepr(reference) if isinstance(reference, sp.Basic)
               else reference, options)
    else:
        return _new_reference(reference, quantity, x0, v0, case)
    if key not in cache:
        for full in (_TEXT_REFERENCES, _MODEL_REFERENCES):
            if len(full) >= _CACHED:
                full.clear()
        cache[key] = _new_reference(reference, quantity, x0, v0, case)
    return cache[key]


def _new_reference(reference, quantity, x0, v0, case) -> _Reference:
    if _is_model(reference):
        if quantity is None:
            raise SymvibTypeError("a model as the reference needs quantity=..., one of "
                                  f"{', '.join(QUANTITIES)}")
        return _model_reference(reference, quantity, x0, v0, case)
    if quantity is not None or x0 is not None or v0 is not None:
        raise SymvibTypeError("quantity=, x0= and v0= go with a model as the reference "
                              f"(an SDOF or FreeBody), got {type(reference).__name__}")
    if isinstance(reference, str):
        return _Reference(read_text(reference)[0], case=_case(case))
    return _Reference(as_basic(reference, "reference"), case=_case(case))


# --------------------------------------------------------------------------- check

@guarded("checking the answer", ParseError)
def check(candidate, reference, *, quantity: str | None = None, x0=None, v0=None, case=None,
          assumptions: Mapping | None = None, domain: Mapping | None = None,
          definitions: Mapping | None = None, ode=None, tolerance: float | None = None,
          timeout: float | None = None, pool: sandbox.Pool | None = None,
          unit: str | None = None, significant_figures: int | None = None) -> Verdict:
    r"""Check a candidate result against a reference and say how it differs.

    Parameters
    ----------
    candidate : str, sympy object, Python function, or a tuple of them
        Plain-text math or LaTeX (read by :func:`symvib.parse`; ``±`` gives the
        two cases), a SymPy expression or equation, or a function whose
        arguments are named after the reference's symbols.
    reference : sympy object, str, or a model
        The right result. A model (``SDOF``, ``FreeBody``, a standard model or
        a model file) with ``quantity=`` stands for that quantity of it.
    quantity : str, optional
        With a model: one of :data:`QUANTITIES` (``"free_response"``,
        ``"steady_state_amplitude"``, ...); see :func:`reference_quantity`.
    x0, v0 : expression, optional
        Initial conditions of a model's response.
    case : DampingCase or str, optional
        The damping case: the model's response for that case, and ζ sampled
        within its range.
    assumptions : dict, optional
        ``{name: "real" | "positive" | ... | {"real": True}}``, applied to both
        sides.
    domain : dict, optional
        ``{name: (low, high)}`` intervals for the numeric points.
    definitions : dict, optional
        Extra ``{symbol: value}`` to write a symbol in others (ζ, ωn, ωd, r and
        c_c are known).
    ode : Eq, optional
        The equation of motion a response candidate must satisfy (known for a
        model's responses).
    tolerance : float, optional
        A relative tolerance for numeric answers, replacing the rounding rule.
    timeout : float
        Seconds the check may take (default :func:`default_timeout`: 5 s, or
        ``SYMVIB_CHECK_TIMEOUT``, whose extra wall time gives the stages no more
        CPU than 5 s would: :func:`stage_seconds`).
    significant_figures : int, optional
        Require one number written with this many significant figures whose
        value is the reference's rounded to them (STACK's ``NumSigFigs``; see
        :mod:`symvib.checking.sigfigs`): a right value with other figures gets
        "right value, but give 3 significant figures".
    pool : symvib.checking.sandbox.Pool, optional
        The worker processes that run the comparison (the shared pool of
        ``os.cpu_count()`` workers by default); :func:`symvib.grade` passes its own.
    unit : str, optional
        The reference's unit (``"rad/s"``); a :class:`symvib.units.Quantity`
        reference gives it too, and so does a text reference written with its
        unit (``"24.76 rad/s"``) beside a candidate written with one. A numeric
        candidate must then carry a unit of the same kind (``"3.94 Hz"``),
        converted exactly; unit mistakes are named (:mod:`symvib.checking.units`).

    Returns
    -------
    Verdict

    Raises
    ------
    ParseError
        For text that is not a formula, is unsafe, or is too large.
    SymvibTypeError
        For options or candidates of the wrong kind.
    CheckTimeout
        When the comparison takes longer than ``timeout`` (the worker is stopped).

    Notes
    -----
    See the module notes for the sampling domain and the tolerance policy.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> m, c, k = sp.symbols("m c k", positive=True)
    >>> bool(check(r"2\sqrt{k m}", SDOF(m, c, k).critical_damping))
    True
    >>> check("x", "sqrt(x^2)").equivalent
    True
    >>> check("x", sp.sqrt(sp.Symbol("x", real=True)**2)).equivalent
    False
    >>> check("atan(2*zeta*r/(1 - r^2))", "atan2(2*zeta*r, 1 - r^2)").diagnosis
    'quadrant'
    """
    reference, unit = reference_unit(reference, unit, candidate)
    if unit is not None:
        def plain(answer, value):
            return check(answer, value, quantity=quantity, x0=x0, v0=v0, case=case,
                         assumptions=assumptions, domain=domain, definitions=definitions,
                         ode=ode, tolerance=tolerance, timeout=timeout, pool=pool)
        if quantity is not None:
            reference = _reference(reference, quantity, x0, v0, case).value
            quantity = x0 = v0 = None
        return check_quantity(candidate, reference, unit, compare=plain)
    limit = _timeout(default_timeout() if timeout is None else timeout)
    stages = stage_seconds(timeout, limit)
    timeout = limit
    tolerance = _tolerance(tolerance)
    assumed = _assumptions(assumptions)
    ref = _reference(reference, quantity, x0, v0, case)
    reference_value = with_assumptions(ref.value, assumed)
    symbols, coordinates = names_of(reference_value)
    expr, decimals, latex = read_candidate(candidate, symbols, coordinates, assumed)
    expr = with_assumptions(expr, assumed)
    figures = sigfigs.figures_option(significant_figures)
    verdict = None if figures is None else _figures_verdict(candidate, reference_value,
                                                             figures, timeout, pool)
    if verdict is not None:
        return replace(verdict, candidate=expr, reference=reference_value)
    decided = _decide(expr, reference_value, decimals, latex, ref, timeout=timeout,
                      stages=stages, tolerance=tolerance, domain=_domain(domain),
                      case=ref.case or _case(case), definitions=ref.definitions +
                      _definitions(definitions), ode=_ode(ode, ref), pool=pool)
    return decided if figures is None else sigfigs.wrong_value(decided, figures)


def _figures_verdict(candidate, reference, figures: int, timeout: float, pool):
    """The significant-figures verdict; None when the value is wrong (the check says how)."""
    typed = sigfigs.read_number(candidate)
    if typed is None:
        return sigfigs.not_a_number(figures)
    value = sandbox.run(sigfigs.numeric_value, reference, timeout=timeout, pool=pool)
    if value is None:
        raise SymvibTypeError("significant_figures= needs a reference that is a number (a "
                              f"model's values substituted), got {sp.sstr(reference)}")
    return sigfigs.judge(typed, value, figures)


def _ode(value, ref: _Reference):
    if value is None:
        return ref.ode
    if not isinstance(value, sp.Equality):
        if isinstance(value, str):
            value = parse(value, coordinate="x")
        if not isinstance(value, sp.Equality):
            raise SymvibTypeError(f"ode must be an equation Eq(lhs, rhs) in x(t), got {value!r}")
    return value


def _decide(expr, reference, decimals, latex, ref, *, timeout, stages, tolerance, domain,
            case, definitions, ode, pool=None) -> Verdict:
    placed, holders, unplaced = place_decimals(expr, decimals)
    job = Job(placed, reference, stages, decimals=holders, unplaced=unplaced,
              tolerance=tolerance, domain=domain, case=case, definitions=definitions,
              ode=ode, initial=ref.initial)
    outcome: Outcome = sandbox.run(compare, job, timeout=timeout, pool=pool)
    counterexample = None if outcome.point is None else Counterexample(
        outcome.point, outcome.candidate_value, outcome.reference_value)
    return Verdict(outcome.equivalent, outcome.method, outcome.explanation, counterexample,
                   outcome.diagnosis, expr, reference, latex)


# --------------------------------------------------------------------------- steps

def read_steps(text: str) -> dict:
    r"""Read a derivation written one step per line, as ``{line number: step}``.

    Blank lines and lines that start with ``#`` or ``%`` are skipped; a ``#``
    after a step starts a comment (``\#`` does not). The result goes straight
    to :func:`check_steps`, whose errors then name the line.

    Parameters
    ----------
    text : str
        The file's text.

    Returns
    -------
    dict
        ``{line number (from 1): step text}``, in order.

    Raises
    ------
    SymvibTypeError
        If ``text`` is not a string, or holds no step.

    Examples
    --------
    >>> read_steps("# the characteristic equation\nm*s^2 + c*s + k = 0\n\n"
    ...            "s = -c/(2*m) +- sqrt(c^2/(4*m^2) - k/m)  # Eq. 19\n")
    {2: 'm*s^2 + c*s + k = 0', 4: 's = -c/(2*m) +- sqrt(c^2/(4*m^2) - k/m)'}
    """
    if not isinstance(text, str):
        raise SymvibTypeError(f"the steps must be given as text, got {type(text).__name__}")
    steps = {}
    for number, line in enumerate(text.splitlines(), start=1):
        if line.lstrip().startswith(("#", "%")):
            continue
        line = _COMMENT.sub("", line).strip()
        if line:
            steps[number] = line
    if not steps:
        raise SymvibTypeError("the derivation has no step: every line is blank or a comment")
    return steps


_COMMENT = re.compile(r"(?<!\\)#.*$")
_PLUS_MINUS_TEXT = re.compile(r"\+\s*-(?!/)")


def _step_text(text: str) -> str:
    """A step's text for the parser: its comment dropped, ``+-`` read as ``±``."""
    return _PLUS_MINUS_TEXT.sub("±", _COMMENT.sub("", text)).strip()


@guarded("checking the steps", ParseError)
def check_steps(steps: Iterable, **options) -> StepsVerdict:
    r"""Find the first step of a derivation that does not follow from the one before.

    A step that solves an equation of the step before may give one of its
    roots (``s = -c/(2*m) + sqrt(c^2/(4*m^2) - k/m)`` after ``m*s^2 + c*s + k = 0``,
    Eq. 19), or both with ``±``, ``\pm``, ``+/-`` or ``+-``; a root is
    accepted as one of the roots, a value that is not a root is not.

    Parameters
    ----------
    steps : iterable of str or sympy objects, or dict
        The derivation, in order: expressions or equations, as text, LaTeX or
        SymPy. Each is read with the symbols of the steps before it; a ``#``
        starts a comment. A dict ``{line number: step}``, as
        :func:`read_steps` returns, makes the errors name the lines.
    **options
        As for :func:`check` (``assumptions``, ``domain``, ``definitions``,
        ``case``, ``tolerance``, ``timeout`` -- the limit for each step).

    Returns
    -------
    StepsVerdict
        ``follows``; for the first step that does not follow its ``index``
        (from 0), the two steps and the :class:`Verdict`.

    Raises
    ------
    SymvibTypeError
        For fewer than two steps, or an option :func:`check` does not take.
    ParseError
        For a step that is not a formula (the message names the step, or its line).
    CheckTimeout
        When a step's comparison takes longer than the time limit.

    Examples
    --------
    >>> result = check_steps(["X = F_0/sqrt((k - m*omega^2)^2 + (c*omega)^2)",
    ...                       "X = (F_0/k)/sqrt((1 - m*omega^2/k)^2 + (c*omega/k)^2)",
    ...                       "X = (F_0/k)/sqrt((1 - m*omega^2/k)^2 + (c*omega)^2)"])
    >>> result.follows, result.index
    (False, 2)
    >>> result = check_steps(["m*s^2 + c*s + k = 0",
    ...                       "s = -c/(2*m) + sqrt(c^2/(4*m^2) - k/m)"])
    >>> result.follows, result.verdicts[0].method
    (True, 'root (solved for s)')
    """
    allowed = {"assumptions", "domain", "definitions", "case", "tolerance", "timeout", "ode"}
    unknown = set(options) - allowed
    if unknown:
        raise SymvibTypeError(f"check_steps takes the options {sorted(allowed)}; got "
                              f"{sorted(unknown)}")
    if isinstance(steps, (str, bytes)) or not isinstance(steps, Iterable):
        raise SymvibTypeError("steps must be a list of steps (text or SymPy objects), got "
                              f"{type(steps).__name__}")
    if isinstance(steps, Mapping):
        places = [f"line {number}" for number in steps]
        steps = list(steps.values())
    else:
        steps = list(steps)
        places = [f"step {number}" for number in range(1, len(steps) + 1)]
    if len(steps) < 2:
        raise SymvibTypeError(f"a derivation needs at least two steps, got {len(steps)}")
    read: list = []
    verdicts: list = []
    for index, step in enumerate(steps):
        current = _read_step(step, read, options, places[index])
        read.append(current)
        if index == 0:
            continue
        try:
            verdict = _root_step(current, read[index - 1], index, options)
            if verdict is None:
                verdict = check(current, read[index - 1], **options)
        except CheckTimeout as error:
            raise CheckTimeout(f"{places[index]}: {error}") from None
        verdicts.append(verdict)
        if not verdict.equivalent:
            return StepsVerdict(False, tuple(read), tuple(verdicts), index, read[index - 1],
                                current, verdict)
    return StepsVerdict(True, tuple(read), tuple(verdicts))


def _read_step(step, previous: list, options: dict, place: str) -> sp.Basic:
    symbols: dict = {}
    coordinates: set = set()
    for earlier in previous:
        more, coords = names_of(earlier)
        symbols.update(more)
        coordinates |= set(coords)
    if isinstance(step, str):
        text = _step_text(step)
        if not text:
            raise ParseError(f"{place} is empty (only a comment)")
        try:
            expr, _ = read_text(text, symbols=symbols.values(),
                                coordinate=sorted(coordinates) or None)
        except ParseError as error:
            raise ParseError(f"{place}: {error}") from None
        return match_names(expr, symbols, _assumptions(options.get("assumptions")))
    return match_names(as_basic(step, "step"), symbols, {})


def _solutions(equation: sp.Equality, unknown: sp.Symbol) -> list:
    """The solutions of ``equation`` for ``unknown`` (run in a worker: solve may be slow)."""
    return list(dict.fromkeys(sp.solve(equation, unknown)))


def _as_roots(step) -> tuple | None:
    """``(unknown, (value, ...))`` for ``s = a`` or ``(s = a, s = b)``; None otherwise."""
    parts = step.args if isinstance(step, sp.Tuple) else (step,)
    if not parts or not all(isinstance(p, sp.Equality) and p.lhs.is_Symbol for p in parts):
        return None
    unknown = parts[0].lhs
    if any(p.lhs != unknown or p.rhs.has(unknown) for p in parts):
        return None
    return unknown, tuple(p.rhs for p in parts)


def _root_step(step, previous, index: int, options: dict) -> Verdict | None:
    """The verdict on a step that gives roots of the previous equation; None if it does not.

    ``previous`` must be a polynomial equation of degree two or more in the
    unknown the step solves for (Eq. 18 solved in Eq. 19); each value is
    checked against each solution.
    """
    found = _as_roots(step)
    if found is None or not isinstance(previous, sp.Equality):
        return None
    unknown, values = found
    poly = (previous.lhs - previous.rhs).as_poly(unknown)
    if poly is None or poly.degree() < 2:
        return None
    timeout = options.get("timeout")
    timeout = _timeout(default_timeout() if timeout is None else timeout)
    solutions = sandbox.run(_solutions, previous, unknown, timeout=timeout)
    if len(values) > len(solutions) or not solutions:
        return None
    options = {k: v for k, v in options.items() if k != "ode"}
    name = sp.sstr(unknown)
    method = f"root (solved for {name})"
    matched, last = [], None
    for value in values:
        for number, solution in enumerate(solutions):
            last = check(value, solution, **options)
            if last.equivalent:
                matched.append(number)
                break
        else:
            shown = " and ".join(f"{name} = {sp.sstr(s)}" for s in solutions)
            which = "" if len(values) == 1 else f"your value {name} = {sp.sstr(value)} "
            return Verdict(False, method,
                           f"{which or f'{name} = {sp.sstr(value)} '}is not a root of step "
                           f"{index}: it does not satisfy it. Its roots are {shown}.",
                           last.counterexample, "not a root", step, previous)
    others = [s for n, s in enumerate(solutions) if n not in matched]
    if len(values) == 1:
        rest = "" if not others else " The other " + ("is" if len(others) == 1 else "are") \
            + " " + " and ".join(f"{name} = {sp.sstr(s)}" for s in others) + "."
        return Verdict(True, method, f"{name} = {sp.sstr(values[0])} is one of the roots of "
                                     f"step {index}.{rest}", None, None, step, previous)
    if others:
        shown = " and ".join(f"{name} = {sp.sstr(s)}" for s in others)
        return Verdict(False, method, f"your values are roots of step {index}, but not all "
                                      f"of them: {shown} is missing.", None, "missing root",
                       step, previous)
    return Verdict(True, method, f"these are the {len(values)} roots of step {index}.", None,
                   None, step, previous)


# The first check should not wait for a worker to import SymPy: one starts now, in the
# background (the caller goes on; a check finds it ready or waits only for the rest).
sandbox.warm_up()
