"""Fast, accurate numeric evaluators of symvib's expressions, and the stable forms they rest on.

Design
------
The textbook formulas fail in floating point: the underdamped Eq. 25 has
sqrt(4km - c²), NaN above critical damping; its sin(ωd t)/ωd is 0/0 at ζ = 1;
the overdamped root s1 = (-c + sqrt(c² - 4km))/(2m) of Eq. 19 cancels
catastrophically for ζ >> 1, and the two exponentials A e^{s1 t} + B e^{s2 t}
of Eq. 27 cancel near ζ = 1 (A ≈ -B ≈ 1/sqrt(ζ - 1)). And ``sympy.lambdify``
prints a ``Piecewise`` as ``numpy.select``, which evaluates *every* branch at
every point, so one bad branch spoils the others with warnings.

symvib therefore writes the free response of every ζ with two entire functions
of σ = c/(2m) and ωn = sqrt(k/m) (SymPy ``Function`` subclasses):

    damped_cos(σ, ωn, t)  = e^{-σt} cosh(t sqrt(σ² - ωn²))            (= e^{-σt} cos ωd t)
    damped_sinc(σ, ωn, t) = e^{-σt} sinh(t sqrt(σ² - ωn²))/sqrt(σ² - ωn²)  (= e^{-σt} sin(ωd t)/ωd)

    x(t) = x0 damped_cos(σ, ωn, t) + (v0 + σ x0) damped_sinc(σ, ωn, t)

which is Eq. 25 for ζ < 1, Eq. 28 at ζ = 1 (where damped_sinc = t e^{-σt}) and
Eqs. 20, 27 for ζ > 1. They are closed under d/dt (d/dt damped_cos =
-σ damped_cos + (σ² - ωn²) damped_sinc, d/dt damped_sinc = damped_cos -
σ damped_sinc), so a response written with them is verified by substitution
as it stands; ``.rewrite(cos)`` / ``.rewrite(exp)`` give the textbook forms
(the tests prove them equal to Eqs. 25-28); with numbers for σ and ωn they
evaluate to those forms. Each carries its own printer methods
(``_numpycode``, ``_pythoncode``, ``_mpmathcode``, ``_jaxcode``,
``_cupycode``, ``_numexprcode``): *any* lambdify of them calls a kernel that
takes, per point, the side of ζ = 1 it is on, with

    ζ ≤ 1:  e^{-σt} cos(ωd t),  e^{-σt} sin(ωd t)/ωd  (t e^{-σt} where ωd = 0)
    ζ > 1:  s1 = -ωn²/(σ + β) (no cancellation), β = sqrt(σ² - ωn²),
            (e^{s1 t} + e^{-(σ+β) t})/2,  -e^{s1 t} expm1(-2βt)/(2β)

so each is finite and warning-free at every ζ ≥ 0 and accurate to a few ulps.
The all-case ``Piecewise`` of :meth:`SDOF.free_response` uses them in
its underdamped and overdamped branches (the critically damped and undamped
branches are the textbook ones, finite everywhere), so even ``numpy.select``
evaluating every branch stays exact and silent. The steady state in r and ζ is
written with (1 - r)(1 + r) for 1 - r² (exact near r = 1); see
:mod:`symvib.forced`.

:func:`evaluator` builds on ``sympy.lambdify`` (common subexpressions
eliminated) and adds speed, not accuracy: a ``Piecewise`` is printed lazily
(with scalar parameters only the branch that holds is computed, with arrays
every branch that some point needs); x0 damped_cos + b damped_sinc is one
kernel call sharing its exponential; scalar factors of a product with t are
grouped, ``t*(c/(2*m))``, so that each costs one pass over the array; And/Or
broadcast (SymPy's ``logical_and.reduce`` fails on conditions of different
shapes). So the all-case response costs what the hand-written formula of one
case does. A division by an exact zero, which in symvib's expressions happens
only at a true pole (the undamped resonance r = 1, ζ = 0), gives ±inf without
numpy's warning; NaN-producing operations and overflow still warn.
:func:`model_evaluator` (``SDOF.evaluator``) binds a numeric model's m, c, k
as parameters with defaults, so its numbers meet the stable form at call time
instead of selecting, when substituted, the textbook formula of one case.

Range
-----
The ``numpy`` and ``math`` evaluators refuse, with :class:`~symvib.errors.EvaluatorError`,
an argument that is not finite, or negative where its symbol is declared
non-negative or positive (a positive symbol's 0 is taken where the expression
is finite there, as c = 0 in a response built for c > 0; ωn = 0 in
v0 sin(ωn t)/ωn is refused), and a call in which a Python float overflows or
divides by zero (``1e300**2``, ``1/0.0``). Within that:

* the curves of :mod:`symvib.curves` in symbols r, ζ >= 0 (Eqs. 35, 36, 40,
  the transmissibility, its phase, Z/Y) are computed by kernels of
  :mod:`symvib.special` that square neither ζr nor r: finite and accurate to a
  few ulps for *every* finite r, ζ >= 0 (checked against mpmath from 1e-300
  to 1.7e308), +inf only at r = 1, ζ = 0 and where the true value exceeds the
  largest double (r = 1, ζ < 2.8e-309);
* the free response (damped_cos, damped_sinc) holds for 0 <= σ <= 1e307 and
  ωn = 0 or 1e-150 <= ωn <= 1e307 (σ = c/(2m) = ζωn and ωn = sqrt(k/m) as the
  expression computes them), so for every ζ >= 0 with ζωn <= 1e307, and
  finite t. Outside it, or where a value is not finite (e^{-σt} overflowing
  for t < 0, ωd t or v0 + σ x0 beyond the largest double), its kernels raise
  EvaluatorError, never return NaN;
* a division by an exact zero at a true pole (the undamped resonance) gives ±inf.

The ``mpmath``, ``jax`` and ``cupy`` backends are passed through without these
checks; ``numexpr``, ``jax`` and ``cupy`` use the overflow-free roots of the
free-response kernels, but not the curve kernels (nor does ``numba``).

Floating point still bounds what any evaluator can do: a phase ωd t is rounded
to the double nearest it, so far out in time (ωn t ~ 1e6) the error grows as
ε ωn t; and the dimensional amplitude F0/sqrt((k - mω²)² + (cω)²) inherits
the rounding of m ω² near resonance (relative error ε k/|k - mω²|), which the
nondimensional forms in r avoid.

Examples
--------
>>> import sympy as sp
>>> from symvib import t
>>> s, w = sp.symbols("sigma omega", positive=True)
>>> damped_cos(s, w, t).diff(t)
-sigma*damped_cos(sigma, omega, t) + (-omega**2 + sigma**2)*damped_sinc(sigma, omega, t)
>>> damped_sinc(1, 1, t)
t*exp(-t)
>>> f = evaluator(damped_sinc(s, w, t), [t, s, w])
>>> float(f(2.0, 1.0, 1.0))                       # ζ = 1 exactly: t e^{-t}
0.2706705664732254
"""

from __future__ import annotations

import ast
import builtins
import inspect
import itertools
import keyword
import linecache
import math
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from . import curves, special
from ._memo import Memo
from .errors import EvaluatorError, SymvibError, SymvibTypeError
from .forced import stable_response, _steady_state
from .free import stable_free_response
# the printers live in symvib.numeric_printers
from .numeric_printers import (
    _SETTINGS, _NumExprPrinter, _NumPyPrinter, _ScalarPrinter, _group_coefficients,
)
from .special import damped_cos, damped_sinc
from .symbols import t as time

__all__ = ["Evaluator", "evaluator"]


# --- evaluators -------------------------------------------------------------------


_BACKENDS = ("numpy", "math", "mpmath", "numexpr", "numba", "jax", "cupy")


def _temporaries(taken: set[str]):
    """Names u0, u1, ... for common subexpressions (another letter if those are taken)."""
    for letter in ("u", "w", "q", "h"):
        if not any(name.startswith(letter) and name[1:].isdigit() for name in taken):
            return sp.numbered_symbols(letter)
    return sp.numbered_symbols("_cse")


def _as_expression(expr) -> tuple[sp.Expr, str | None]:
    """``expr`` as an expression, and the function name it suggests (``x`` for Eq(x(t), ...))."""
    if isinstance(expr, sp.Equality):
        lhs = expr.lhs
        name = lhs.func.__name__ if isinstance(lhs, sp.core.function.AppliedUndef) else (
            lhs.name if isinstance(lhs, sp.Symbol) else None)
        return expr.rhs, name
    if isinstance(expr, sp.Basic) and isinstance(expr, sp.Expr):
        return expr, None
    if isinstance(expr, (int, float, complex)) and not isinstance(expr, bool):
        return sp.sympify(expr), None
    raise SymvibTypeError(
        f"expr must be a SymPy expression or an Eq(lhs, rhs), got {type(expr).__name__} {expr!r}"
    )


def _resolve(args, expr: sp.Expr) -> list:
    """The argument symbols, in the order given; names resolve to the expression's symbols."""
    if isinstance(args, (sp.Symbol, str)):
        args = (args,)
    try:
        items = tuple(args)
    except TypeError:
        raise SymvibTypeError(
            f"args must be a sequence of symbols (or their names), got {args!r}"
        ) from None
    by_name = {s_.name: s_ for s_ in expr.free_symbols}
    found = []
    for item in items:
        if isinstance(item, str):
            item = by_name.get(item, time if item == time.name else sp.Symbol(item))
        if not isinstance(item, sp.Symbol):
            raise SymvibTypeError(
                f"args must be symbols (or their names), got {item!r} of type {type(item).__name__}"
            )
        if item in found:
            raise EvaluatorError(f"args names {item} twice; each argument must appear once")
        found.append(item)
    return found


def _as_arguments(args, expr: sp.Expr) -> tuple:
    """:func:`_resolve`, checking that every free symbol of ``expr`` is an argument."""
    found = _resolve(args, expr)
    missing = sorted(expr.free_symbols - set(found), key=str)
    if missing:
        raise EvaluatorError(
            f"the expression has free symbols {', '.join(map(str, missing))} that are not among "
            f"the arguments ({', '.join(map(str, found)) or 'none'}); add them to args or "
            "substitute values for them"
        )
    undefined = sorted(expr.atoms(sp.core.function.AppliedUndef, sp.Derivative), key=str)
    if undefined:
        raise EvaluatorError(
            f"the expression holds {undefined[0]}, which has no numeric value; evaluate the "
            "right-hand side of a response, or substitute for it"
        )
    return tuple(found)


def _parameter_names(symbols) -> list[str]:
    """Python names for the arguments: the symbol's own name where it is a valid one."""
    names, used = [], set()
    for i, s in enumerate(symbols):
        name = s.name if s.name.isidentifier() and not keyword.iskeyword(s.name) else ""
        if not name or name in used or name.startswith("_"):
            base = "".join(ch if ch.isalnum() or ch == "_" else "_" for ch in s.name).strip("_")
            name = base if base.isidentifier() and not keyword.iskeyword(base) else f"arg{i}"
            while name in used:
                name += "_"
        names.append(name)
        used.add(name)
    return names


def _global_names(source: str) -> set[str]:
    """The names a generated function reads that are not its own (module functions)."""
    tree = ast.parse(source)
    function = tree.body[0]
    local = {a.arg for a in function.args.args}
    local |= {n.id for n in ast.walk(function) if isinstance(n, ast.Name)
              and isinstance(n.ctx, ast.Store)}
    return {n.id for n in ast.walk(function) if isinstance(n, ast.Name)
            and isinstance(n.ctx, ast.Load)} - local


def _stable_curves(expr: sp.Expr) -> sp.Expr:
    """Each curve of :mod:`symvib.curves` in ``expr`` (r, ζ symbols >= 0) as its kernel's call.

    The curves square ζr and r² (overflow above 1e154) and take the root of a
    sum of squares (1/sqrt(0) at r = 1, ζ = 1e-300, where the amplitude is
    5e299); their kernels in :mod:`symvib.special` do neither. A curve is found
    by building it from the pairs of the expression's non-negative symbols
    (r first: a symbol whose 1 - r occurs), so only exact curves are replaced.
    """
    symbols = sorted((s_ for s_ in expr.free_symbols if s_.is_nonnegative), key=str)
    if len(symbols) < 2 or not expr.has(sp.atan2, sp.Pow):
        return expr
    nodes = set(sp.preorder_traversal(expr))
    for ratio in (s_ for s_ in symbols if 1 - s_ in nodes):
        for damping in (s_ for s_ in symbols if s_ != ratio):
            for kind, form in curves._evaluation_forms(ratio, damping):
                kernel = special.curve_kernel(sp.Symbol(kind), ratio, damping)
                if not form.is_Mul:
                    expr = expr.xreplace({form: kernel})
                    continue
                factors = set(form.args)
                expr = expr.replace(
                    lambda e, f=factors: e.is_Mul and f <= set(e.args),
                    lambda e, f=factors, k=kernel: sp.Mul(
                        *[a for a in e.args if a not in f], k))
    return expr


def _lambdify(symbols, names, expr, backend: str, cse, namespace=None):
    """``sympy.lambdify`` with safe parameter names; returns (function, source)."""
    if backend in ("numpy", "math"):
        expr = _stable_curves(expr)
    renamed = [sp.Symbol(n) for n in names]
    body = expr.xreplace(dict(zip(symbols, renamed)))
    if cse is True:
        taken = set(names)
        cse = lambda e: sp.cse(e, symbols=_temporaries(taken), list=False)  # noqa: E731
    printer = None
    modules = backend
    if backend == "numpy":
        printer = _NumPyPrinter(dict(_SETTINGS))
        array = renamed[symbols.index(time)] if time in symbols else (renamed[:1] or [None])[0]
        if array is not None:
            body = _group_coefficients(body, array)
    elif backend in ("math", "numba"):
        printer = _ScalarPrinter(dict(_SETTINGS))
        modules = [namespace or {}, "math"]
    elif backend == "numexpr":
        printer = _NumExprPrinter(dict(_SETTINGS))
        for function in (damped_cos, damped_sinc):
            body = body.replace(function, lambda *a, f=function: special._where_form(f._kind, *a))
    function = sp.lambdify(renamed, body, modules=modules, printer=printer, cse=cse)
    source = inspect.getsource(function)
    clash = set(names) & _global_names(source)
    if clash:                       # a parameter would shadow a function the code calls
        safe = [n + "_" if n in clash else n for n in names]
        return _lambdify(renamed, safe, body, backend, cse, namespace)
    return function, source


def _numba_ufunc(function, count: int):
    """``function`` (scalar, math) compiled by numba as a parallel ufunc of ``count`` floats."""
    import numba

    signature = numba.float64(*([numba.float64] * count))
    return numba.vectorize([signature], target="parallel")(function)


def _numba_namespace() -> dict:
    import numba

    return {name: numba.njit(cache=False)(getattr(special, name))
            for name in ("damped_cos_math", "damped_sinc_math", "sinc_math")}


@dataclass(frozen=True)
class Evaluator:
    """A fast numeric function of an expression, built by ``sympy.lambdify``.

    Call it with the arguments in the order given to :func:`evaluator`
    (positionally or by name); values broadcast as numpy arrays do, and the
    result has the broadcast shape of all of them.

    Attributes
    ----------
    expr : sympy.Expr
        The expression evaluated.
    args : tuple of Symbol
        The arguments, in order.
    parameters : tuple of str
        Their Python names (the symbols' names where those are valid).
    defaults : dict
        Values of the trailing parameters that have one (``SDOF.evaluator``
        binds a model's numbers this way; pass them to override).
    name : str
        The function's name (``x`` for a response ``Eq(x(t), ...)``).
    backend : str
        ``"numpy"`` (default), ``"math"``, ``"mpmath"``, ``"numexpr"``,
        ``"numba"``, ``"jax"`` or ``"cupy"``.
    source : str
        The code lambdify generated.
    """

    expr: sp.Expr
    args: tuple
    parameters: tuple
    name: str
    backend: str
    source: str = field(repr=False)
    defaults: dict = field(default_factory=dict, repr=False, compare=False)
    _function: object = field(default=None, repr=False, compare=False)
    _cse: object = field(default=True, repr=False, compare=False)
    _shapes: dict = field(default_factory=dict, repr=False, compare=False)
    _domains: tuple = field(default=(), repr=False, compare=False)

    @property
    def __signature__(self) -> inspect.Signature:
        kind = inspect.Parameter.POSITIONAL_OR_KEYWORD
        return inspect.Signature([
            inspect.Parameter(n, kind, default=self.defaults.get(n, inspect.Parameter.empty))
            for n in self.parameters
        ])

    def _values(self, positional, named) -> list:
        if len(positional) > len(self.parameters):
            raise SymvibTypeError(
                f"{self.name}() takes {len(self.parameters)} arguments "
                f"({', '.join(self.parameters)}), got {len(positional)}"
            )
        values = dict(zip(self.parameters, positional))
        for key, value in named.items():
            if key not in self.parameters:
                raise SymvibTypeError(
                    f"{self.name}() has no parameter {key!r}; its parameters are "
                    f"{', '.join(self.parameters)}"
                )
            if key in values:
                raise SymvibTypeError(f"{self.name}() got two values for {key!r}")
            values[key] = value
        missing = [n for n in self.parameters if n not in values and n not in self.defaults]
        if missing:
            raise SymvibTypeError(
                f"{self.name}() is missing a value for {', '.join(missing)}; its parameters are "
                f"({', '.join(self.parameters)})"
            )
        return [values[n] if n in values else self.defaults[n] for n in self.parameters]

    def __call__(self, *positional, **named):
        if named or len(positional) != len(self.parameters):
            values = self._values(positional, named)
        else:
            values = positional
        if self.backend in ("mpmath", "jax", "cupy"):       # their own number types
            return self._function(*values)
        values = [v if type(v) is float or (type(v) is np.ndarray and v.dtype.kind == "f")
                  else _as_array(v, n) for v, n in zip(values, self.parameters)]
        shape = self._shape(tuple([getattr(v, "shape", ()) for v in values]))
        if self.backend == "math":
            if shape:
                raise EvaluatorError(
                    f"the 'math' backend of {self.name}() takes scalars, got shape {shape}; "
                    "use modules='numpy' for arrays"
                )
            values = [float(v) if np.isrealobj(v) else complex(v) for v in values]
        boundary = [name for value, name, domain in zip(values, self.parameters, self._domains)
                    if _check_domain(value, name, domain)]
        try:
            if boundary:                          # judged below by the result
                with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                    result = np.asarray(self._function(*values))
            else:
                with np.errstate(divide="ignore"):    # x/0 only at true poles: ±inf, silently
                    result = np.asarray(self._function(*values))
        except SymvibError:
            raise
        except (ArithmeticError, ValueError) as error:   # Python floats: 1e300**2, 1/0.0, ...
            raise self._failure(boundary, f"{type(error).__name__}: {error}") from None
        if boundary and not np.isfinite(result).all():
            raise self._failure(boundary, "the value is not finite")
        if result.shape != shape:
            result = np.broadcast_to(result, shape).copy()
        return result[()] if result.ndim == 0 else result

    def _failure(self, boundary: list, reason: str) -> EvaluatorError:
        if boundary:
            return EvaluatorError(
                f"{self.name}() has no value at {' and '.join(f'{n} = 0' for n in boundary)} "
                f"({reason}): its symbol is declared positive and the expression is not "
                "finite there; give values > 0"
            )
        return EvaluatorError(
            f"{self.name}() cannot be evaluated in double precision at these values ({reason}): "
            "an intermediate value leaves the range of a double; see 'Range' in symvib.numeric"
        )

    def _shape(self, shapes: tuple) -> tuple:
        """The broadcast shape of the arguments (remembered per combination of shapes)."""
        known = self._shapes.get(shapes)
        if known is not None:
            return known
        try:
            shape = np.broadcast_shapes(*shapes)
        except ValueError:
            listed = ", ".join(f"{n} {s_}" for n, s_ in zip(self.parameters, shapes))
            raise EvaluatorError(
                f"the arguments of {self.name}() do not broadcast together (shapes: {listed}); "
                "give each the same shape, or shapes that broadcast, e.g. t[:, None] as a "
                "column against a row of parameter values"
            ) from None
        if len(self._shapes) < 64:
            self._shapes[shapes] = shape
        return shape

    @property
    def latex(self) -> str:
        """The evaluator's code as LaTeX, rendered by latexify-py (Greek names, real name)."""
        return _latexify(self)

    def _repr_latex_(self) -> str:
        return f"$\\displaystyle {self.latex}$"


def _domain(symbol: sp.Symbol) -> str:
    """What the values of an argument must be: its symbol's sign, and finite."""
    if symbol.is_positive:
        return "positive"
    if symbol.is_nonnegative:
        return "nonnegative"
    return "finite"


def _check_domain(value, name: str, domain: str) -> bool:
    """Refuse a value that is not finite, or negative where its symbol is declared >= 0 or > 0.

    Returns whether a positive symbol's value is 0: the boundary of its domain,
    where the caller accepts the result only if it is finite (c = 0 in a
    response built for c > 0 is its limit; ωn = 0 in v0 sin(ωn t)/ωn is not).
    """
    if type(value) is float:
        if math.isfinite(value) and (domain == "finite" or value >= 0):
            return domain == "positive" and value == 0
        bad = value
    else:
        array = np.asarray(value)
        inside = np.isfinite(array)
        if domain != "finite" and array.dtype.kind != "c":
            inside &= array >= 0
        if inside.all():
            return domain == "positive" and array.dtype.kind != "c" and not array.all()
        bad = array[~inside].flat[0] if array.ndim else array[()]
    bad = complex(bad) if np.iscomplexobj(bad) else float(bad)
    if not math.isfinite(abs(bad)):
        raise EvaluatorError(f"{name} must be finite, got {bad!r}")
    word = "positive" if domain == "positive" else "non-negative"
    raise EvaluatorError(
        f"{name} must be >= 0 (its symbol is declared {word}, and the expression holds only "
        f"there), got {bad!r}"
    )


def _as_array(value, name: str):
    if isinstance(value, (str, bytes)) or isinstance(value, sp.Basic) and not value.is_number:
        raise SymvibTypeError(f"{name} must be a number or an array of numbers, got {value!r}")
    if isinstance(value, sp.Basic):
        value = complex(value) if value.is_extended_real is False else float(value)
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        raise EvaluatorError(
            f"{name} must be a number or a rectangular array of numbers, got {value!r}"
        ) from None
    if array.dtype.kind in "biu":
        return array.astype(float)
    if array.dtype.kind not in "fc":
        raise SymvibTypeError(
            f"{name} must be a number or an array of numbers, got an array of {array.dtype}"
        )
    return array


def evaluator(expr, args, *, name: str | None = None, modules: str = "numpy",
              cse=True) -> Evaluator:
    """Return a fast numeric function of ``expr`` in the arguments ``args``.

    Parameters
    ----------
    expr : sympy.Expr or Eq
        The expression (for ``Eq(x(t), rhs)``, the right side; the function is
        then named ``x``).
    args : sequence of Symbol or str
        The arguments, in order; every free symbol of ``expr`` must be one.
        A name resolves to the expression's symbol of that name.
    name : str, optional
        The function's name (for ``.latex``); ``x`` for a response, else ``f``.
    modules : str
        ``"numpy"`` (default: vectorized, lazy ``Piecewise``), ``"math"``
        (scalars), ``"mpmath"``, ``"numexpr"`` or ``"numba"`` (compiled,
        multi-threaded, for large arrays; each if installed), ``"jax"`` or
        ``"cupy"`` (passed through to lambdify).
    cse : bool or callable
        Common-subexpression elimination, as for ``sympy.lambdify``.

    Returns
    -------
    Evaluator
        Broadcasts over every argument: scalars, 1-D time arrays, grids (t as
        a column, ζ as a row, ...).

    Raises
    ------
    EvaluatorError
        For free symbols of ``expr`` missing from ``args``, an argument named
        twice, or (when called) arguments that do not broadcast together,
        values outside the range stated in the module docstring ("Range": not
        finite, negative for a symbol declared >= 0, ...), or a call whose
        double-precision arithmetic overflows.
    SymvibTypeError
        For an ``expr`` or ``args`` of the wrong type, an unknown backend, or
        (when called) a wrong number of arguments or non-numeric values.

    Notes
    -----
    The expressions symvib returns are arranged to be evaluated as they are
    (see the module docstring); this function adds nothing to their
    accuracy, only speed: the lazy ``Piecewise`` and, by choice, a compiled
    backend.

    Examples
    --------
    >>> import numpy as np
    >>> import sympy as sp
    >>> from symvib import SDOF, t
    >>> m, c, k = sp.symbols("m c k", positive=True)
    >>> x = SDOF(m, c, k).free_response(1, 0)        # the Piecewise over the cases
    >>> f = evaluator(x, [t, m, c, k])
    >>> f.parameters
    ('t', 'm', 'c', 'k')
    >>> f(np.linspace(0, 1, 3)[:, None], 1.0, np.array([0.5, 2.0, 5.0]), 1.0).shape
    (3, 3)
    """
    body, suggested = _as_expression(expr)
    if modules not in _BACKENDS:
        raise SymvibTypeError(f"modules must be one of {_BACKENDS}, got {modules!r}")
    symbols = _as_arguments(args, body)
    names = _parameter_names(symbols)
    function_name = name or suggested or "f"
    if not function_name.isidentifier() or keyword.iskeyword(function_name):
        raise SymvibTypeError(f"name must be a Python identifier, got {function_name!r}")
    return _build(body, symbols, names, function_name, modules, cse, {})


#: The generated function and its source by their exact inputs: a figure, a slider or a
#: check builds the evaluator of the same expression again (a curve per redraw, a case per
#: damping ratio), and sympy's printing and compiling is pure (the numba kernels are left out).
_LAMBDIFIED = Memo(256)


def _build(body, symbols, names, function_name, backend, cse, defaults) -> Evaluator:
    if backend == "numba":
        try:
            namespace = _numba_namespace()
        except ImportError:
            raise SymvibTypeError(
                "modules='numba' needs numba, which is not installed (pip install numba)"
            ) from None
        scalar, source = _lambdify(symbols, names, body, "math", cse, namespace)
        function = _numba_ufunc(scalar, len(symbols)) if symbols else scalar
    else:
        if backend == "numexpr":
            try:
                import numexpr  # noqa: F401
            except ImportError:
                raise SymvibTypeError(
                    "modules='numexpr' needs numexpr, which is not installed (pip install numexpr)"
                ) from None
        if isinstance(cse, bool):
            key = (tuple(symbols), tuple(names), body, backend, cse)
            function, source = _LAMBDIFIED.get_or(
                key, lambda: _lambdify(symbols, names, body, backend, cse))
        else:                                     # a callable cse: not a key to trust
            function, source = _lambdify(symbols, names, body, backend, cse)
    return Evaluator(body, tuple(symbols), tuple(names), function_name, backend, source,
                     dict(defaults), function, cse, _domains=tuple(map(_domain, symbols)))


# --- LaTeX through latexify-py -----------------------------------------------------


def _latexify(ev: Evaluator) -> str:
    """Render the evaluator's scalar code (the same formula, ``math`` module) by latexify."""
    import latexify

    names = list(ev.parameters)
    symbols = [sp.Symbol(n) for n in names]
    body = ev.expr.xreplace(dict(zip(ev.args, symbols)))
    _, source = _lambdify(symbols, names, body, "math", ev._cse)
    source = source.replace("def _lambdifygenerated(", f"def {ev.name}(", 1)
    filename = f"<symvib-evaluator-{ev.name}-{next(_COUNTER)}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    namespace: dict = {}
    exec(compile(source, filename, "exec"), namespace)        # noqa: S102 - our own code
    function = namespace[ev.name]
    kernels = {f"{cls}_math": cls for cls in ("damped_cos", "damped_sinc")}
    kernels["sinc_math"] = "sinc"
    rendered = latexify.get_latex(function, use_math_symbols=True, identifiers=kernels)
    return _tidy_identifiers(rendered, source)


_COUNTER = itertools.count(1)


def _tidy_identifiers(rendered: str, source: str) -> str:
    r"""Subscripts and Greek letters for names latexify writes as ``\mathrm{omega\_n}``."""
    tree = ast.parse(source)
    called = {n.func.id for n in ast.walk(tree) if isinstance(n, ast.Call)
              and isinstance(n.func, ast.Name)}
    names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    names |= {a.arg for a in ast.walk(tree) if isinstance(a, ast.arg)}
    for name in sorted(names - called, key=len, reverse=True):
        if len(name) == 1 or name in dir(builtins):
            continue
        plain = "\\mathrm{" + name.replace("_", r"\_") + "}"
        rendered = rendered.replace(plain, _symbol_latex(name))
    return rendered


def _symbol_latex(name: str) -> str:
    r"""SymPy's LaTeX of a name: omega_n -> \omega_{n}, x_0 -> x_{0}, u3 -> u_{3}."""
    head = name.rstrip("0123456789")
    if head != name and head and "_" not in name:
        name = f"{head}_{name[len(head):]}"
    return sp.latex(sp.Symbol(name))


# --- evaluators of a model's responses (SDOF.evaluator) ---------------------------


_RESPONSES = ("free", "steady_state", "total")


def _model_evaluator(model, response: str = "free", args=None, *, x0=None, v0=None,
                    modules: str = "numpy", cse=True) -> Evaluator:
    """Return an evaluator of a model's free, steady-state or total response.

    Parameters
    ----------
    model : SDOF
    response : {"free", "steady_state", "total"}
        The free response (Eqs. 10, 25-28), the steady state x_p(t)
        (Eq. 30), or the total response (transient plus steady state).
    args : sequence of Symbol or str, optional
        The arguments, in order; by default t and then the response's other
        symbols by name. The model's numeric mass, damping and stiffness are
        bound as trailing parameters ``m``, ``c``, ``k`` with those values as
        defaults (pass them to override, e.g. to sweep c).
    x0, v0 : expression, optional
        Initial conditions (symbols x_0, v_0, hence arguments, if omitted).
    modules, cse
        As for :func:`evaluator`.

    Returns
    -------
    Evaluator
        Built from the stable arrangement for every ζ, whether or not the
        model's case is decided: the parameters are evaluated as numbers at
        call time, never substituted into the textbook formula of one case.

    Raises
    ------
    SymvibTypeError
        For an unknown ``response``.

    Examples
    --------
    >>> from symvib import SDOF
    >>> f = SDOF(1, 2000, 1).evaluator(x0=1, v0=0)     # ζ = 1000
    >>> f.parameters
    ('t', 'm', 'c', 'k')
    >>> round(float(f(1000.0)), 12)     # exact: 0.60653073552902...
    0.606530735529
    >>> import sympy as sp
    >>> from symvib import t
    >>> textbook = sp.lambdify(t, SDOF(1, 2000, 1).free_response(1, 0).rhs)
    >>> round(float(textbook(1000.0)), 12)    # Eq. 27 as printed: s1 cancels
    0.606530735572
    """
    if response not in _RESPONSES:
        raise SymvibTypeError(f"response must be one of {_RESPONSES}, got {response!r}")
    generic, defaults = _generic(model)
    if response == "free":
        expr = stable_free_response(generic, x0, v0)
    elif response == "steady_state":
        expr = _steady_state(generic).expression
    else:
        expr = stable_response(generic, x0, v0)
    if args is None:
        others = expr.free_symbols - {time} - set(defaults)
        args = (time, *sorted(others, key=lambda s_: s_.name))
    given = _resolve(args, expr)
    symbols = _as_arguments(given + [s_ for s_ in defaults if s_ not in given], expr)
    names = _parameter_names(symbols)
    values = {names[symbols.index(s_)]: value for s_, value in defaults.items()
              if s_ not in given}
    return _build(expr, symbols, names, model.coordinate.func.__name__, modules, cse, values)


def _generic(model):
    """A numeric model with its nonzero m, c, k as positive symbols, and their values.

    Substituted into a formula, numbers would decide its case and give the
    textbook form of that case (Eq. 27 cancels for ζ >> 1); as arguments they
    meet the stable all-case form. A model with symbols keeps its numbers.
    """
    if any(getattr(model, f).free_symbols for f in ("mass", "damping", "stiffness")):
        return model, {}
    if model.damping.is_negative or model.stiffness.is_negative:    # unstable: its one form
        return model, {}
    taken = {s_.name for s_ in model.free_symbols}
    changes, defaults = {}, {}
    for field_name, short in (("mass", "m"), ("damping", "c"), ("stiffness", "k")):
        value = getattr(model, field_name)
        if value.is_number and not value.is_zero:
            label = short
            while label in taken:
                label += "_"
            taken.add(label)
            symbol = (sp.Dummy(label, nonnegative=True) if field_name == "damping"
                      else sp.Dummy(label, positive=True))     # c may be swept down to 0
            changes[field_name] = symbol
            defaults[symbol] = float(value)
    return model.replace(**changes), defaults
