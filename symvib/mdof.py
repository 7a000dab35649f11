"""The linear multi-degree-of-freedom model M x'' + C x' + K x = F(t).

Exact for small systems: the frequency equation det(K - ω² M) = 0, the natural
frequencies (the quadratic in ω² for two degrees of freedom, symbols allowed;
the characteristic polynomial's exact real roots for numeric matrices), the
mass-normalized mode shapes, the modal matrices, the free response by modal
superposition (each modal coordinate an SDOF of unit mass, Eqs. 10 and 25),
the harmonic steady state and the receptance matrix H(ω); Den Hartog's
optimal damped absorber derived from the fixed points of the main mass's
receptance (:mod:`symvib.absorber`). Numbers at scale: :class:`NumericMDOF`
(``MDOF.numeric``, :mod:`symvib.mdof_numeric`) on float or scipy.sparse
matrices, through ``scipy.linalg.eigh`` and ``scipy.sparse.linalg.eigsh``, and
numpy evaluators of the free response.

Conventions, stated once: each mode shape column is mass-normalized,
Φᵀ M Φ = I, and signed so that its first non-zero entry is positive (left as
derived when the symbols do not decide that sign); the natural frequencies
ascend; a coordinate's phase φ is its lag behind the force, x = X sin(ω t - φ).
"""

from __future__ import annotations

import functools
import random
from dataclasses import dataclass

import mpmath
import numpy as np
import sympy as sp

from ._budget import OutOfTime
from ._sympify import sympify_strict
from .errors import (
    ModelError,
    NonHarmonicForcingError,
    NonlinearModelError,
    ResonanceError,
    SymvibTypeError,
    TimeVaryingModelError,
    VerificationError,
)
from .mdof_numeric import ModalResponse, NumericMDOF, NumericModes, StateSpaceResponse
from .sdof import SDOF
from .symbols import coordinate as make_coordinate
from .symbols import is_coordinate, omega, t

__all__ = [
    "EXACT_LIMIT",
    "MDOF",
    "MDOFSteadyState",
    "ModalAnalysis",
    "ModalResponse",
    "NumericMDOF",
    "NumericModes",
    "StateSpaceResponse",
]

#: Largest number of degrees of freedom of a numeric model solved exactly.
EXACT_LIMIT = 8

_LAM = sp.Dummy("lambda")          # ω², the eigenvalue of K φ = λ M φ
_J = sp.Dummy("j")                 # the imaginary unit as a polynomial variable, j² = -1


# --- validation ------------------------------------------------------------

def _applied(expr) -> list:
    return [f for f in expr.atoms(sp.core.function.AppliedUndef)]


def _constant(value, what: str) -> sp.Expr:
    value = sympify_strict(value, what=what)
    if value.has(t):
        raise TimeVaryingModelError(f"{what} must be constant, got {value}, which depends on t")
    if _applied(value):
        raise ModelError(f"{what} must be a constant, got {value}, which holds {_applied(value)[0]}")
    if value.is_extended_real is False:
        raise ModelError(f"{what} must be real, got {value}")
    return value


def _rows(value, name: str) -> list:
    if hasattr(value, "toarray") and not isinstance(value, (np.ndarray, sp.MatrixBase)):
        raise SymvibTypeError(f"{name} is a sparse matrix; MDOF is exact, use "
                              "MDOF.numeric(M, K, C) for scipy.sparse matrices")
    if isinstance(value, (sp.MatrixBase, np.ndarray)):
        if len(value.shape) != 2:
            raise ModelError(f"{name} must be a square matrix, got an array of shape {value.shape}")
        return value.tolist()
    if isinstance(value, (list, tuple)) and all(isinstance(r, (list, tuple, np.ndarray))
                                                for r in value):
        return [list(r) for r in value]
    raise SymvibTypeError(f"{name} must be a matrix (a list of rows, a SymPy or numpy "
                          f"matrix), got {type(value).__name__} {value!r}")


def _matrix(value, name: str, size: int | None) -> sp.ImmutableMatrix:
    rows = _rows(value, name)
    n = len(rows)
    if n == 0 or any(len(r) != n for r in rows):
        shape = f"{n}×{len(rows[0])}" if n and len(set(map(len, rows))) == 1 else "ragged"
        raise ModelError(f"{name} must be a non-empty square matrix, got {shape} rows")
    if size is not None and n != size:
        raise ModelError(f"{name} must be {size}×{size} like M, got {n}×{n}")
    matrix = sp.ImmutableMatrix([[_constant(v, f"{name}[{i}, {j}]") for j, v in enumerate(r)]
                                 for i, r in enumerate(rows)])
    for i in range(n):
        for j in range(i + 1, n):
            gap = matrix[i, j] - matrix[j, i]
            if gap != 0 and sp.simplify(gap) != 0:
                raise ModelError(f"{name} must be symmetric, got {name}[{i}, {j}] = "
                                 f"{matrix[i, j]} but {name}[{j}, {i}] = {matrix[j, i]}")
    return matrix


def _check_positive_definite(M: sp.ImmutableMatrix) -> None:
    """Refuse an M whose leading principal minor is known to be non-positive.

    Numbers: the pivots of elimination (minorₖ / minorₖ₋₁) must be positive;
    symbols: each minor is refused when it is known to be non-positive.
    """
    if not M.free_symbols:
        work = sp.Matrix(M)
        for k in range(M.rows):
            pivot = work[k, k]
            if not pivot.is_positive:
                raise ModelError("the mass matrix M must be positive definite, but its leading "
                                 f"principal minor of order {k + 1} is not positive")
            for i in range(k + 1, M.rows):
                work[i, :] = work[i, :] - work[i, k] / pivot * work[k, :]
        return
    for k in range(M.rows):
        minor = M[:k + 1, :k + 1].det()
        if minor.is_nonpositive:
            raise ModelError("the mass matrix M must be positive definite, but its leading "
                             f"principal minor of order {k + 1} is {minor}")


def _column(value, name: str, n: int, check) -> sp.ImmutableMatrix:
    if isinstance(value, (sp.MatrixBase, np.ndarray)):
        value = list(np.asarray(value.tolist(), dtype=object).reshape(-1)) \
            if 1 in tuple(value.shape) or len(value.shape) == 1 else None
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ModelError(f"{name} must be a column of {n} entries, one per coordinate, got {value!r}")
    return sp.ImmutableMatrix([check(v, f"{name}[{i}]") for i, v in enumerate(value)])


def _force(value, what: str) -> sp.Expr:
    value = sympify_strict(value, what=what)
    if _applied(value):
        raise ModelError(f"{what} must be a function of t only, got {value}, which holds "
                         f"{_applied(value)[0]}; move that term to the left side")
    return value


def _initial(value, what: str) -> sp.Expr:
    value = _constant(value, what)
    if t.name in {str(s_) for s_ in value.free_symbols}:
        raise ModelError(f"{what} must be a constant (the value at t = 0), got {value}")
    return value


def _vanishes(expr, *, points: int = 6, digits: int = 40) -> bool:
    """Whether ``expr`` is zero: numerically with mpmath, else exactly by expansion.

    The numeric route evaluates ``expr`` at ``digits + 20`` working digits at
    ``points`` random points, every symbol (t included) a positive rational,
    and asks |value| < 10^-(digits/2); a ``CRootOf`` enters as its 60-digit
    value. It comes first: the residuals of modal expressions (nested radicals,
    ``CRootOf``) are zero by their numbers and not by expansion, which cost a
    second a residual to learn. An expression whose numbers do not vanish (an
    e^t that grows past the digits at the random points) is then expanded: 0
    that way is zero too. ``simplify`` is skipped: it is slow on the nested
    radicals and ``CRootOf`` of modal expressions. So is the expansion of an
    expression holding a ``CRootOf``: it proves little there (``expand`` knows
    nothing of the root's minimal polynomial: Φᵀ M Φ = I vanished by expansion
    in no entry of the chains of 3 and 4 masses).
    """
    expr = sp.sympify(expr)
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        return False
    if expr == 0:
        return True
    try:
        if _numerically_zero(expr, points, digits):
            return True
        failure = None
    except (ArithmeticError, ValueError, TypeError) as error:   # a pole at a random point
        failure = error
    if not expr.has(sp.CRootOf) and sp.expand(expr) == 0:
        return True
    if failure is not None:
        raise failure
    return False


def _numerically_zero(expr, points: int, digits: int) -> bool:
    expr = expr.xreplace({r_: r_.evalf(60) for r_ in expr.atoms(sp.CRootOf)})
    symbols = sorted(expr.free_symbols, key=str)
    rng = random.Random(20261216)
    with mpmath.workdps(digits + 20):
        for _ in range(points):
            point = [mpmath.mpf(rng.randint(1, 400)) / rng.randint(1, 100) for _ in symbols]
            value = _evaluate(expr, dict(zip(symbols, point)))
            if not mpmath.isfinite(value) or abs(value) > mpmath.mpf(10) ** (-digits // 2):
                return False
    return True


#: The functions :func:`_evaluate` knows, as mpmath spells them.
_MPMATH = {sp.sin: mpmath.sin, sp.cos: mpmath.cos, sp.exp: mpmath.exp, sp.log: mpmath.log,
           sp.tan: mpmath.tan, sp.sinh: mpmath.sinh, sp.cosh: mpmath.cosh,
           sp.atan: mpmath.atan, sp.Abs: abs}


def _evaluate(expr, point: dict):
    """``expr`` at ``point`` (symbol -> mpf) in mpmath, each shared subexpression once.

    What ``lambdify(symbols, expr, "mpmath")`` computes, without printing and
    compiling the expression first (most of the cost for a residual evaluated
    at six points); an expression with anything else goes through ``lambdify``.
    """
    seen: dict = {}

    def value(node):
        if node in seen:
            return seen[node]
        if node.is_Symbol:
            out = point[node]
        elif node.is_Integer:
            out = mpmath.mpf(int(node))
        elif node.is_Rational:
            out = mpmath.mpf(int(node.p)) / mpmath.mpf(int(node.q))
        elif node.is_Float:
            out = mpmath.mpf(node._mpf_)
        elif node is sp.pi:
            out = +mpmath.pi
        elif node is sp.E:
            out = mpmath.e + 0
        elif node is sp.I:
            out = mpmath.mpc(0, 1)
        elif node.is_Add:
            out = mpmath.fsum(value(a) for a in node.args)
        elif node.is_Mul:
            out = mpmath.fprod(value(a) for a in node.args)
        elif node.is_Pow:
            base, exponent = value(node.base), node.exp
            if exponent is sp.S.Half:
                out = mpmath.sqrt(base)
            elif exponent.is_Integer:
                out = base ** int(exponent)
            else:
                out = base ** value(exponent)
        elif node.func in _MPMATH and len(node.args) == 1:
            out = _MPMATH[node.func](value(node.args[0]))
        else:
            raise _Unknown
        seen[node] = out
        return out

    try:
        return value(expr)
    except _Unknown:
        symbols = list(point)
        return sp.lambdify(symbols, expr, "mpmath")(*point.values())


class _Unknown(Exception):
    """A node :func:`_evaluate` leaves to ``lambdify``."""


def _require_zero(expr, *, what: str) -> None:
    if not _vanishes(expr):
        raise VerificationError(f"{what}: the residual {expr} is not zero")


def _remembered(method):
    """``method`` of a model (immutable, hashable), computed once per process for each of the
    last 32 models: a derivation asks again for what it derived (the quarter car's modal
    analysis and receptance took 0.3 s every time); the results are immutable too."""
    return functools.lru_cache(maxsize=32)(method)


def _tidy(expr: sp.Expr) -> sp.Expr:
    expr = sp.expand(expr)
    if expr.free_symbols or expr.has(sp.CRootOf):
        return sp.factor_terms(sp.cancel(expr)) if expr.free_symbols else expr
    return sp.radsimp(expr)


def _tidy_quotient(a: sp.Expr, b: sp.Expr) -> sp.Expr:
    """``_tidy(a / b)``, but with symbols the quotient is cancelled as it stands.

    ``cancel`` of the expanded quotient of a damping and a frequency (a sum of
    26 terms over nested radicals) took a second; of the quotient itself 0.1 s,
    to the same result on the models compared.
    """
    quotient = a / b
    if sp.expand(quotient).free_symbols:
        return sp.factor_terms(sp.cancel(quotient))
    return _tidy(quotient)


# --- the exact model ---------------------------------------------------------

@dataclass(frozen=True)
class MDOF:
    """The linear model ``M x'' + C x' + K x = F(t)`` on n coordinates.

    Parameters
    ----------
    M, C, K : matrix
        n×n mass, damping and stiffness matrices (lists of rows, SymPy or
        numpy matrices), symmetric and real, M positive definite where that
        is decidable; floats are taken as exact rationals. ``C`` may be
        ``None`` or 0 for an undamped model.
    forcing : column, optional
        F(t), one expression of t per coordinate; zeros by default.
    coordinates : sequence, optional
        The coordinates as applied functions; ``x_1(t) … x_n(t)`` by default.

    Examples
    --------
    >>> import sympy as sp
    >>> m, k = sp.symbols("m k", positive=True)
    >>> model = MDOF([[m, 0], [0, m]], None, [[2*k, -k], [-k, 2*k]])
    >>> model.natural_frequencies()
    (sqrt(k)/sqrt(m), sqrt(3)*sqrt(k)/sqrt(m))
    >>> model.frequency_equation()
    Eq(3*k**2 - 4*k*m*omega**2 + m**2*omega**4, 0)
    >>> model.mode_shapes()
    Matrix([
    [sqrt(2)/(2*sqrt(m)),  sqrt(2)/(2*sqrt(m))],
    [sqrt(2)/(2*sqrt(m)), -sqrt(2)/(2*sqrt(m))]])
    """

    M: sp.ImmutableMatrix
    C: sp.ImmutableMatrix | None
    K: sp.ImmutableMatrix
    forcing: sp.ImmutableMatrix | None = None
    coordinates: tuple | None = None

    def __post_init__(self) -> None:
        M = _matrix(self.M, "M", None)
        n = M.rows
        _check_positive_definite(M)
        K = _matrix(self.K, "K", n)
        zero_c = self.C is None or (not isinstance(self.C, (list, tuple, np.ndarray, sp.MatrixBase))
                                    and not hasattr(self.C, "toarray") and self.C == 0)
        C = sp.ImmutableMatrix.zeros(n, n) if zero_c else _matrix(self.C, "C", n)
        forcing = sp.ImmutableMatrix.zeros(n, 1) if self.forcing is None else \
            _column(self.forcing, "forcing", n, _force)
        if self.coordinates is None:
            coordinates = tuple(make_coordinate(f"x_{i + 1}") for i in range(n))
        else:
            coordinates = tuple(self.coordinates) if isinstance(self.coordinates, (list, tuple)) \
                else None
            if coordinates is None or len(coordinates) != n:
                raise ModelError(f"coordinates must be a sequence of {n} coordinates, got "
                                 f"{self.coordinates!r}")
            bad = [x for x in coordinates if not is_coordinate(x)]
            if bad:
                raise SymvibTypeError(f"coordinates must be applied functions of t such as "
                                      f"symvib.coordinate('x_1'), got {bad[0]!r}")
            if len(set(coordinates)) != n:
                raise ModelError(f"coordinates must be distinct, got {coordinates}")
        for name, value in (("M", M), ("C", C), ("K", K), ("forcing", forcing),
                            ("coordinates", coordinates)):
            object.__setattr__(self, name, value)

    # --- construction ---------------------------------------------------

    @classmethod
    def from_equations(cls, equations, coordinates) -> MDOF:
        """Read M, C, K and F(t) from n linear equations of motion in n coordinates.

        Equation i is row i: its coefficient of x_j'' is M[i, j] (the row's
        sign is chosen so that M[i, i] is positive). Write each equation as
        Newton's second law for its own mass, not divided by it, so that M and
        K come out symmetric.

        Examples
        --------
        >>> import sympy as sp
        >>> from symvib import coordinate, t
        >>> x1, x2 = coordinate("x_1"), coordinate("x_2")
        >>> m, k, F = sp.symbols("m k F", positive=True)
        >>> eqs = [sp.Eq(m*x1.diff(t, 2), -k*x1 - k*(x1 - x2) + F*sp.sin(t)),
        ...        sp.Eq(m*x2.diff(t, 2), -k*(x2 - x1))]
        >>> model = MDOF.from_equations(eqs, [x1, x2])
        >>> model.K, model.forcing.T
        (Matrix([
        [2*k, -k],
        [ -k,  k]]), Matrix([[F*sin(t), 0]]))
        """
        coordinates = list(coordinates) if isinstance(coordinates, (list, tuple)) else None
        if not coordinates or not all(is_coordinate(x) for x in coordinates):
            raise SymvibTypeError("coordinates must be a list of applied functions of t such as "
                                  "symvib.coordinate('x_1')")
        if not isinstance(equations, (list, tuple)) or len(equations) != len(coordinates):
            raise ModelError(f"equations must be a list of {len(coordinates)} equations, one per "
                             f"coordinate, got {equations!r}")
        n = len(coordinates)
        acc = [sp.Dummy(f"a{i}") for i in range(n)]
        vel = [sp.Dummy(f"v{i}") for i in range(n)]
        pos = [sp.Dummy(f"u{i}") for i in range(n)]
        names = acc + vel + pos
        back = dict(zip(names, [x.diff(t, 2) for x in coordinates] + [x.diff(t) for x in coordinates]
                        + coordinates))
        M, C, K, F = (sp.zeros(n, n), sp.zeros(n, n), sp.zeros(n, n), [0] * n)
        for i, eq in enumerate(equations):
            if isinstance(eq, sp.Equality):
                expr = eq.lhs - eq.rhs
            elif isinstance(eq, sp.Expr):
                expr = eq
            else:
                raise SymvibTypeError(f"equation {i} must be a SymPy Eq or an expression equal to "
                                      f"zero, got {type(eq).__name__} {eq!r}")
            expr = sympify_strict(expr, what=f"equation {i}")
            expr = expr.replace(lambda a: isinstance(a, sp.Derivative), lambda d: d.doit())
            plain = expr
            for x, a, v, u in zip(coordinates, acc, vel, pos):
                plain = plain.xreplace({x.diff(t, 2): a}).xreplace({x.diff(t): v}).xreplace({x: u})
            left = [a for a in _applied(plain) if any(a.func == x.func for x in coordinates)]
            derivatives = [d for d in plain.atoms(sp.Derivative) if _applied(d)]
            if left or derivatives:
                raise ModelError(f"equation {i} holds {(left or derivatives)[0]}: symvib handles the "
                                 "coordinates at time t and their first two derivatives")
            rest = []
            for term in sp.Add.make_args(sp.expand(plain)):
                if not term.has(*names):
                    rest.append(term)
                    continue
                poly = term.as_poly(*names)
                if poly is None or poly.total_degree() != 1:
                    raise NonlinearModelError(term.xreplace(back))
                (monomial, coeff), = poly.terms()
                var = names[monomial.index(1)]
                if coeff.has(t):
                    raise TimeVaryingModelError(f"the coefficient {coeff} of {back[var]} in "
                                                f"equation {i} depends on t")
                j = names.index(var)
                (M, C, K)[j // n][i, j % n] += coeff
            F[i] = -sp.Add(*rest)
            if M[i, i].could_extract_minus_sign() or M[i, i].is_negative:
                M[i, :], C[i, :], K[i, :], F[i] = -M[i, :], -C[i, :], -K[i, :], -F[i]
        M, C, K = (A.applyfunc(sp.factor_terms) for A in (M, C, K))
        try:
            return cls(M, C, K, F, coordinates=coordinates)
        except ModelError as error:
            if "symmetric" not in str(error):
                raise
            raise ModelError(f"{error}; write each equation as Newton's second law for its own "
                             "mass (not divided by the mass)") from None

    @classmethod
    def numeric(cls, M, K, C=None) -> NumericMDOF:
        """The float model on numpy or scipy.sparse matrices, skipping the exact path."""
        return NumericMDOF(M, K, C)

    def to_numeric(self, values=None) -> NumericMDOF:
        """This model's matrices as floats (``values`` gives numbers for its symbols)."""
        mats = [A.subs(values or {}) for A in (self.M, self.K, self.C)]
        left = set().union(*(A.free_symbols for A in mats))
        if left:
            raise ModelError(f"the model has symbols {sorted(map(str, left))}; give values=... "
                             "for a numeric model")
        return NumericMDOF(*(np.array(A.evalf(17).tolist(), dtype=float) for A in mats))

    # --- the model --------------------------------------------------------

    @property
    def size(self) -> int:
        """n, the number of degrees of freedom."""
        return self.M.rows

    @property
    def free_symbols(self) -> set:
        """The symbols of the matrices and the forcing (not t)."""
        return set().union(*(A.free_symbols for A in (self.M, self.C, self.K, self.forcing))) - {t}

    def equations_of_motion(self) -> list:
        """``[Eq(Σ_j M_ij x_j'' + C_ij x_j' + K_ij x_j, F_i), …]``, one per coordinate."""
        x = sp.Matrix(self.coordinates)
        lhs = self.M * x.diff(t, 2) + self.C * x.diff(t) + self.K * x
        return [sp.Eq(lhs[i], self.forcing[i], evaluate=False) for i in range(self.size)]

    def frequency_equation(self) -> sp.Equality:
        """``Eq(det(K - ω² M), 0)``, the frequency (characteristic) equation, with ``symvib.omega``."""
        det = (self.K - omega**2 * self.M).det(method="berkowitz")
        return sp.Eq(sp.collect(sp.expand(det), omega), 0)

    # --- eigenproblem K φ = λ M φ ---------------------------------------------

    def _eigen(self) -> tuple:
        """((λ, factor or None, multiplicity), …) ascending, exact; None if out of reach."""
        n, M, K = self.size, self.M, self.K
        if n == 1:
            return ((K[0, 0] / M[0, 0], None, 1),)
        if n == 2:
            p = M[0, 0] * K[1, 1] + M[1, 1] * K[0, 0] - 2 * M[0, 1] * K[0, 1]
            a, c = M.det(), K.det()
            disc = sp.factor_terms(sp.expand(p**2 - 4 * a * c))
            if disc.is_zero:
                return ((p / (2 * a), None, 2),)
            root = sp.sqrt(disc)
            return ((sp.factor_terms((p - root) / (2 * a)), None, 1),
                    (sp.factor_terms((p + root) / (2 * a)), None, 1))
        symbolic = self.free_symbols - {t} or M.free_symbols or K.free_symbols
        if not symbolic and n > EXACT_LIMIT:     # before the determinant: 1 s at n = 10
            return None
        poly = sp.Poly((K - _LAM * M).det(method="berkowitz"), _LAM)
        if symbolic:
            return self._symbolic_eigen(poly)
        found = []
        for factor, mult in poly.factor_list()[1]:
            for root in factor.real_roots():
                found.append((root, factor if factor.degree() > 2 else None, mult))
        found = sorted(set(found), key=lambda item: item[0])
        if sum(item[2] for item in found) != n:
            raise ModelError("the frequency equation has complex roots: M and K do not form a "
                             "symmetric definite pair")
        return tuple(found)

    def _symbolic_eigen(self, poly) -> tuple:
        roots = []
        for factor, mult in poly.factor_list()[1]:
            if factor.degree() > 2:
                raise ModelError(
                    f"the frequency equation of this symbolic {self.size}-DOF model has a factor of "
                    f"degree {factor.degree()} in ω²; give numbers (or .natural_frequencies("
                    "numeric=True) with values) for its frequencies")
            coeffs = factor.all_coeffs()
            if factor.degree() == 1:
                roots.append((-coeffs[1] / coeffs[0], mult))
                continue
            a, b, c = coeffs
            root = sp.sqrt(sp.factor_terms(sp.expand(b**2 - 4 * a * c)))
            low, high = (-b - root) / (2 * a), (-b + root) / (2 * a)
            if a.is_negative:
                low, high = high, low
            elif not a.is_positive:
                raise ModelError(f"cannot order the roots of {factor.as_expr()} = 0 in ω²: the sign "
                                 f"of {a} is not known")
            roots += [(sp.factor_terms(low), mult), (sp.factor_terms(high), mult)]
        order = sorted(range(len(roots)), key=lambda i: sum(
            1 for j in range(len(roots)) if j != i and _less(roots[j][0], roots[i][0], j, i)))
        return tuple((roots[i][0], None, roots[i][1]) for i in order)

    def natural_frequencies(self, *, numeric: bool = False) -> tuple:
        """The natural frequencies ω₁ ≤ … ≤ ωₙ, the roots of det(K - ω² M) = 0.

        Exact for two degrees of freedom (symbols allowed: ω² = (p ∓ sqrt(p² -
        4 det M det K))/(2 det M), the minus sign the lower mode), for symbolic
        models whose frequency equation factors into quadratics in ω², and for
        numeric matrices up to ``EXACT_LIMIT`` coordinates (SymPy's exact real
        roots: radicals or ``CRootOf``). Otherwise, or with ``numeric=True``,
        floats from ``scipy.linalg.eigh(K, M)``.
        """
        eigen = None if numeric else self._eigen()
        if eigen is None:
            return tuple(float(w) for w in self.to_numeric().modes().frequencies)
        numbers = not (self.M.free_symbols or self.K.free_symbols)
        return tuple(sp.expand(sp.sqrt(lam)) if numbers else sp.sqrt(lam)   # expand: one spelling
                     for lam, _, mult in eigen for _ in range(mult))

    def numeric_modes(self, k: int | None = None, values=None) -> NumericModes:
        """The lowest ``k`` (default all) modes as floats, through :meth:`NumericMDOF.modes`."""
        return self.to_numeric(values).modes(k)

    def mode_shapes(self, *, numeric: bool = False):
        """Φ, the mass-normalized mode shapes as columns (Φᵀ M Φ = I), in the frequencies' order.

        Each column is the cofactor vector of a row of K - ωᵢ² M (a null
        vector when ωᵢ is simple; repeated frequencies get an M-orthonormal
        basis of the null space), divided by sqrt(φᵀ M φ), and signed so that
        its first non-zero entry is positive. Floats (a numpy array) where
        :meth:`natural_frequencies` gives floats.
        """
        eigen = None if numeric else self._eigen()
        if eigen is None:
            return self.to_numeric().modes().shapes
        columns = []
        for lam, factor, mult in eigen:
            columns += self._shapes_at(lam, factor, mult)
        return sp.ImmutableMatrix.hstack(*columns)

    def _shapes_at(self, lam, factor, mult) -> list:
        A = self.K - _LAM * self.M
        n = self.size
        if mult == 1:
            for row in reversed(range(n)):
                vec = [(-1) ** (row + j) * A.minor_submatrix(row, j).det(method="berkowitz")
                       if n > 1 else sp.Integer(1) for j in range(n)]
                if factor is not None:         # exact in Q[λ]/(factor): canonical polynomials
                    vec = [sp.rem(sp.Poly(v, _LAM), factor) for v in vec]
                    column = sp.Matrix([v.as_expr() for v in vec])
                    norm2 = sp.rem(sp.Poly(sp.expand((column.T * self.M * column)[0]), _LAM),
                                   factor).as_expr().subs(_LAM, lam)
                    vec = [v.as_expr().subs(_LAM, lam) for v in vec]
                else:
                    vec = [_tidy(v.subs(_LAM, lam)) for v in vec]
                    norm2 = _tidy((sp.Matrix(vec).T * self.M * sp.Matrix(vec))[0])
                if not all(_vanishes(v) for v in vec):
                    return [_signed(sp.Matrix(vec) / sp.sqrt(norm2))]
        basis = (self.K - lam * self.M).applyfunc(_tidy).nullspace(simplify=True)
        out = []
        for v in basis:
            for u in out:
                v = v - (u.T * self.M * v)[0] * u
            v = v.applyfunc(_tidy)
            out.append(_signed(v / sp.sqrt(_tidy((v.T * self.M * v)[0]))))
        return out

    # --- modal analysis -----------------------------------------------------------

    def is_proportionally_damped(self) -> bool:
        """Caughey's condition C M⁻¹ K = K M⁻¹ C (real, classical normal modes)."""
        Minv = self.M.inv()
        gap = self.C * Minv * self.K - self.K * Minv * self.C
        return all(_vanishes(g) for g in gap)

    @_remembered
    def modal(self) -> ModalAnalysis:
        """The modal matrices Φᵀ M Φ = I, Φᵀ K Φ = diag(ωᵢ²), Φᵀ C Φ, and the modal coordinates."""
        frequencies = self.natural_frequencies()
        Phi = self.mode_shapes()
        if isinstance(Phi, np.ndarray):
            raise ModelError(f"the exact modal analysis is out of reach for this {self.size}-DOF "
                             "model; use .numeric_modes()")
        n = self.size
        expected_mass = sp.eye(n)
        expected_stiffness = sp.diag(*[w**2 for w in frequencies])
        mass = _checked(Phi.T * self.M * Phi, expected_mass, "Φᵀ M Φ = I")
        stiffness = _checked(Phi.T * self.K * Phi, expected_stiffness, "Φᵀ K Φ = diag(ω²)")
        proportional = self.is_proportionally_damped()
        rayleigh = _rayleigh(self.M, self.C, self.K)
        if rayleigh is not None:        # Φᵀ (αM + βK) Φ = α I + β diag(ω²), by the two above
            raw = rayleigh[0] * expected_mass + rayleigh[1] * expected_stiffness
        else:
            raw = Phi.T * self.C * Phi
        damping = raw.applyfunc(lambda e: sp.Integer(0) if _vanishes(e) else _tidy(e))
        if proportional and any(damping[i, j] != 0 for i in range(n) for j in range(n) if i != j):
            raise ModelError("the damping is proportional but Φᵀ C Φ is not diagonal")
        ratios = tuple(_tidy_quotient(damping[i, i], 2 * w) if not w.is_zero else None
                       for i, w in enumerate(frequencies)) if proportional else None
        q = tuple(make_coordinate(f"q_{i + 1}") for i in range(n))
        return ModalAnalysis(frequencies, sp.ImmutableMatrix(Phi), sp.ImmutableMatrix(mass),
                             sp.ImmutableMatrix(stiffness), sp.ImmutableMatrix(damping),
                             proportional, ratios, q, self.coordinates,
                             sp.ImmutableMatrix((Phi.T * self.forcing).applyfunc(sp.expand)))

    # --- responses ------------------------------------------------------------------

    def free_response(self, x0, v0, *, case=None) -> list:
        """``[Eq(xᵢ(t), …)]`` from x(0) = x0, x'(0) = v0, by modal superposition.

        Undamped and proportionally damped models: q(0) = Φᵀ M x0,
        q'(0) = Φᵀ M v0, each qᵢ the free response of ``SDOF(1, 2ζᵢωᵢ, ωᵢ²)``
        (Eqs. 10, 25-28; ``case`` passed on), and x = Φ q. The result is
        substituted into M x'' + C x' + K x = 0 and the initial conditions
        (:func:`_vanishes`: exact expansion first, else mpmath values at 60
        working digits at 6 random points, every symbol and t positive).

        Raises
        ------
        ModelError
            For non-proportional damping: its modes are the complex ones of the
            2n-dimensional state space; ``.to_numeric().free_response(x0, v0)``
            evaluates that response numerically.
        """
        n = self.size
        x0 = _column(x0, "x0", n, _initial)
        v0 = _column(v0, "v0", n, _initial)
        modal = self.modal()
        if not modal.proportional:
            raise ModelError("the damping is not proportional (C M⁻¹ K ≠ K M⁻¹ C), so the modes are "
                             "complex: use .to_numeric().free_response(x0, v0) for the state-space "
                             "response")
        Phi = modal.shapes
        q0 = (Phi.T * self.M * x0).applyfunc(_tidy)
        qd0 = (Phi.T * self.M * v0).applyfunc(_tidy)
        q = [_modal_free(w, modal.damping[i, i], q0[i], qd0[i], case)
             for i, w in enumerate(modal.frequencies)]
        x = Phi * sp.Matrix(q)
        self._verify_free(x, x0, v0)
        return [sp.Eq(xi, x[i]) for i, xi in enumerate(self.coordinates)]

    def _verify_free(self, x, x0, v0) -> None:
        # x'' as the derivative of x': x.diff(t, 2) also tidies its result (SymPy's
        # factor_terms(signsimp(...)) of a second derivative), seconds on CRootOf responses
        velocity = x.diff(t)
        residual = self.M * velocity.diff(t) + self.C * velocity + self.K * x
        for i in range(self.size):
            _require_zero(residual[i], what=f"free response, equation {i + 1}")
            _require_zero(x[i].xreplace({t: 0}) - x0[i], what=f"free response, x_{i + 1}(0)")
            _require_zero(velocity[i].xreplace({t: 0}) - v0[i],
                          what=f"free response, x_{i + 1}'(0)")

    def _harmonic(self):
        """(F0 column, ω) of a forcing F0 sin(ω t), one frequency."""
        amplitudes, frequency = [], None
        for i, f in enumerate(self.forcing):
            amplitude = sp.Integer(0)
            for term in sp.Add.make_args(sp.expand(f)):
                if term == 0:
                    continue
                sines = [a for a in sp.Mul.make_args(term) if isinstance(a, sp.sin)]
                w = sp.cancel(sines[0].args[0] / t) if len(sines) == 1 else None
                coeff = term / sines[0] if w is not None else None
                if w is None or w.has(t) or coeff.has(t) or (frequency is not None and
                                                             sp.simplify(w - frequency) != 0):
                    raise NonHarmonicForcingError(term, f)
                frequency = w
                amplitude += coeff
            amplitudes.append(amplitude)
        if frequency is None:
            raise ModelError("the model has no forcing; give forcing=[F1*sin(w*t), …]")
        if frequency.is_positive is False:
            raise ModelError(f"the forcing frequency must be positive, got {frequency}")
        return sp.Matrix(amplitudes), frequency

    @_remembered
    def steady_state(self) -> MDOFSteadyState:
        """The steady state under F(t) = F0 sin(ω t): X = (K - ω² M + i ω C)⁻¹ F0.

        Coordinate i moves as Re(Xᵢ) sin ωt + Im(Xᵢ) cos ωt = |Xᵢ| sin(ωt - φᵢ),
        φᵢ = atan2(-Im Xᵢ, Re Xᵢ) in (-π, π]; verified by substitution.

        Raises
        ------
        NonHarmonicForcingError
            For a term that is not F0 sin(ω t) with the one frequency.
        ResonanceError
            For an undamped model driven at a natural frequency.
        """
        F0, w = self._harmonic()
        Z = self.K - w**2 * self.M + _J * w * self.C
        det = _complex_parts((Z).det(method="berkowitz"))
        if _vanishes(det[0]) and _vanishes(det[1]):
            raise ResonanceError(f"det(K - ω² M + iωC) = 0 at ω = {w}: the model is driven at a "
                                 "natural frequency with no damping, and has no steady state")
        numerators = [_complex_parts(e) for e in Z.adjugate(method="berkowitz") * F0]
        size2 = det[0]**2 + det[1]**2
        re = [sp.factor((nr * det[0] + ni * det[1]) / size2) for nr, ni in numerators]
        im = [sp.factor((ni * det[0] - nr * det[1]) / size2) for nr, ni in numerators]
        X = sp.ImmutableMatrix([a + sp.I * b for a, b in zip(re, im)])
        amplitudes = tuple(sp.factor(sp.sqrt(sp.factor(nr**2 + ni**2)) / sp.sqrt(sp.factor(size2)))
                           for nr, ni in numerators)
        phases = tuple(sp.atan2(-b, a) for a, b in zip(re, im))
        x = sp.Matrix([a * sp.sin(w * t) + b * sp.cos(w * t) for a, b in zip(re, im)])
        velocity = x.diff(t)          # not x.diff(t, 2): see _verify_free
        residual = self.M * velocity.diff(t) + self.C * velocity + self.K * x - F0 * sp.sin(w * t)
        for i in range(self.size):
            _require_zero(residual[i], what=f"steady state, equation {i + 1}")
        return MDOFSteadyState(w, sp.ImmutableMatrix(F0), X, amplitudes, phases,
                               tuple(sp.Eq(xi, x[i]) for i, xi in enumerate(self.coordinates)))

    @_remembered
    def frf(self) -> sp.ImmutableMatrix:
        """The receptance H(ω) = (K - ω² M + i ω C)⁻¹, in ``symvib.omega``.

        Examples
        --------
        >>> import sympy as sp
        >>> m1, m2, k1, k2 = sp.symbols("m_1 m_2 k_1 k_2", positive=True)
        >>> absorber = MDOF([[m1, 0], [0, m2]], None, [[k1 + k2, -k2], [-k2, k2]])
        >>> sp.numer(absorber.frf()[0, 0])     # the main mass stands still at ω² = k2/m2
        k_2 - m_2*omega**2
        """
        Z = self.K - omega**2 * self.M + sp.I * omega * self.C
        det = sp.factor(sp.expand(Z.det(method="berkowitz")))
        adj = Z.adjugate(method="berkowitz")
        return sp.ImmutableMatrix(adj.applyfunc(lambda e: sp.factor(sp.expand(e)) / det))


def _modal_free(frequency, damping, q0, qd0, case) -> sp.Expr:
    """qᵢ(t) of ``SDOF(1, 2ζᵢωᵢ, ωᵢ²)`` from q0, q̇0 (Eqs. 10, 25-28).

    Solved (and verified by :class:`SDOF`) with positive symbols for ωᵢ and
    2ζᵢωᵢ and real ones for q0, q̇0, whose values (radicals, ``CRootOf``) are
    put in afterwards: verifying the SDOF's response with radical initial
    values took 0.5 s a mode, and the response x = Φ q is verified whole in
    the model's equations anyway. The damping case is decided from the values
    unless ``case`` is given.
    """
    w_, c_, q0_, qd0_ = _MODE_SYMBOLS
    if case is None:
        if damping.is_zero:
            case = "undamped"
        else:
            gap = damping**2 - 4 * frequency**2
            case = next((name for name, holds in (("underdamped", gap.is_negative),
                                                  ("overdamped", gap.is_positive),
                                                  ("critically_damped", gap.is_zero)) if holds),
                        None)
    mode = SDOF(1, 0 if damping.is_zero else c_, 0 if frequency.is_zero else w_**2)
    return mode.free_response(q0_, qd0_, case=case).rhs.xreplace(
        {w_: frequency, c_: damping, q0_: q0, qd0_: qd0})


#: ωᵢ, 2ζᵢωᵢ, qᵢ(0), qᵢ'(0) of :func:`_modal_free`, the same for every mode.
_MODE_SYMBOLS = (sp.Dummy("omega", positive=True), sp.Dummy("c", positive=True),
                 sp.Dummy("q_0", real=True), sp.Dummy("qd_0", real=True))


def _less(a, b, i, j) -> bool:
    """Whether a < b (ties broken by position); ModelError when undecidable."""
    gap = sp.simplify(b - a)
    if gap.is_positive:
        return True
    if gap.is_negative:
        return False
    if gap.is_zero:
        return i < j
    raise ModelError(f"cannot order the natural frequencies: the sign of {gap} is not known; "
                     "give the symbols values or assumptions")


def _signed(v: sp.Matrix) -> sp.Matrix:
    """The column with its first non-zero entry positive (as derived when undecidable)."""
    for entry in v:
        if entry.is_zero:
            continue
        if entry.is_negative:
            return -v
        return v
    return v


def _rayleigh(M, C, K) -> tuple | None:
    """``(α, β)`` when C = α M + β K exactly (Rayleigh damping), else None.

    Then Φᵀ C Φ = α I + β diag(ωᵢ²) follows from Φᵀ M Φ = I and Φᵀ K Φ = diag(ωᵢ²)
    without multiplying the mode shapes out: 2ζᵢωᵢ = α + β ωᵢ², in a line rather than
    a page of nested radicals (and 0.4 s rather than 2 s for the symbolic 2-DOF chain).
    α and β are taken only when unique and when C - αM - βK cancels to 0 exactly.
    """
    alpha, beta = sp.Dummy("alpha"), sp.Dummy("beta")
    try:
        solutions = sp.linsolve(list(C - alpha * M - beta * K), [alpha, beta])
    except OutOfTime:                   # the caller's time limit: not a failure of SymPy's
        raise
    except Exception:                   # SymPy failing on an odd entry: no shortcut
        return None
    if not isinstance(solutions, sp.FiniteSet) or len(solutions) != 1:
        return None
    a, b = next(iter(solutions))
    if (a.free_symbols | b.free_symbols) & {alpha, beta}:
        return None                     # M ∝ K: no unique pair
    if any(sp.cancel(sp.expand(e)) != 0 for e in C - a * M - b * K):
        return None                     # not exactly Rayleigh (a nan or zoo included)
    return a, b


def _checked(got, expected, what: str) -> sp.Matrix:
    for g, e in zip(got, expected):
        _require_zero(g - e, what=what)
    return sp.Matrix(expected)


def _complex_parts(expr) -> tuple:
    """(real, imaginary) of a polynomial in j = i, with the symbols taken as real."""
    poly = sp.Poly(sp.expand(expr), _J)
    reduced = sp.rem(poly, sp.Poly(_J**2 + 1, _J)).as_expr()
    return sp.expand(reduced.coeff(_J, 0)), sp.expand(reduced.coeff(_J, 1))


@dataclass(frozen=True)
class ModalAnalysis:
    """The modal model: frequencies, mass-normalized Φ, modal matrices, coordinates q = Φ⁻¹ x.

    ``mass`` is Φᵀ M Φ = I, ``stiffness`` Φᵀ K Φ = diag(ωᵢ²) (both verified),
    ``damping`` Φᵀ C Φ (diagonal, 2ζᵢωᵢ, when ``proportional``), ``forcing``
    the modal forces Φᵀ F(t).
    """

    frequencies: tuple
    shapes: sp.ImmutableMatrix
    mass: sp.ImmutableMatrix
    stiffness: sp.ImmutableMatrix
    damping: sp.ImmutableMatrix
    proportional: bool
    damping_ratios: tuple | None
    modal_coordinates: tuple
    coordinates: tuple
    forcing: sp.ImmutableMatrix

    def transformation(self) -> list:
        """``[Eq(xᵢ(t), Σⱼ Φᵢⱼ qⱼ(t))]``, the normal-mode coordinates."""
        q = sp.Matrix(self.modal_coordinates)
        return [sp.Eq(x, (self.shapes * q)[i]) for i, x in enumerate(self.coordinates)]

    def equations(self) -> list:
        """The decoupled ``Eq(qᵢ'' + 2ζᵢωᵢ qᵢ' + ωᵢ² qᵢ, (Φᵀ F)ᵢ)`` (proportional damping)."""
        if not self.proportional:
            raise ModelError("the damping is not proportional: Φᵀ C Φ does not decouple")
        return [sp.Eq(q.diff(t, 2) + self.damping[i, i] * q.diff(t) + self.stiffness[i, i] * q,
                      self.forcing[i]) for i, q in enumerate(self.modal_coordinates)]


@dataclass(frozen=True)
class MDOFSteadyState:
    """The harmonic steady state of an MDOF model: X = (K - ω² M + iωC)⁻¹ F0."""

    frequency: sp.Expr
    force_amplitudes: sp.ImmutableMatrix
    complex_amplitudes: sp.ImmutableMatrix
    amplitudes: tuple
    phases: tuple
    expressions: tuple
