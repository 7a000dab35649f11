"""The multi-degree-of-freedom model: frequencies, modes, modal model, responses, absorbers."""

import mpmath
import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from scipy import sparse
from scipy.integrate import solve_ivp

from symvib import coordinate, omega, t
from symvib.errors import (
    ModelError,
    NonHarmonicForcingError,
    NonlinearModelError,
    ResonanceError,
    SymvibTypeError,
    TimeVaryingModelError,
)
from symvib.absorber import den_hartog
from symvib.mdof import EXACT_LIMIT, MDOF
from symvib.mdof_numeric import ModalResponse, NumericMDOF, StateSpaceResponse

m1, m2, k1, k2, c, F0, w = sp.symbols("m_1 m_2 k_1 k_2 c F_0 w", positive=True)
CHAIN = MDOF([[m1, 0], [0, m2]], None, [[k1 + k2, -k2], [-k2, k2]])
VALUES = [{m1: 2, m2: 1, k1: 3, k2: 5}, {m1: sp.Rational(1, 3), m2: 7, k1: 1, k2: 2},
          {m1: 10, m2: sp.Rational(1, 10), k1: 4, k2: sp.Rational(1, 2)}]


def chain(n, masses=None, springs=None):
    """A fixed-free chain: M = diag(masses), K tridiagonal from the springs."""
    masses = masses or [1] * n
    springs = springs or [1] * n
    K = sp.zeros(n, n)
    for i, k in enumerate(springs):
        K[i, i] += k
        if i + 1 < n:
            K[i, i] += springs[i + 1]
            K[i, i + 1] = K[i + 1, i] = -springs[i + 1]
    return sp.diag(*masses), K


def exactly_zero(expr):
    """Zero exactly: each coefficient of the trigonometric/exponential factors is an
    algebraic number that rationalizing its denominators and expanding makes 0, or else
    whose minimal polynomial is X (numeric models; the first is a tenth of the cost)."""
    expr = sp.expand(expr)
    groups = {}
    for term in sp.Add.make_args(expr):
        functions = sp.Mul(*[f for f in sp.Mul.make_args(term) if f.has(t)])
        groups[functions] = groups.get(functions, 0) + term / functions
    X = sp.Symbol("X")
    return all(sp.expand(sp.radsimp(sp.expand(coefficient))) == 0
               or sp.minimal_polynomial(coefficient, X) == X for coefficient in groups.values())


# --- frequencies and modes ------------------------------------------------------

def test_two_dof_frequencies_are_the_roots_of_the_quadratic_in_omega_squared():
    """m1 m2 ω⁴ - (m1 k2 + m2 (k1 + k2)) ω² + k1 k2 = 0, the lower root first."""
    w1, w2 = CHAIN.natural_frequencies()
    b = (k1 + k2) / m1 + k2 / m2
    closed = [(b - sp.sqrt(b**2 - 4 * k1 * k2 / (m1 * m2))) / 2,
              (b + sp.sqrt(b**2 - 4 * k1 * k2 / (m1 * m2))) / 2]
    for values in VALUES:
        for got, want in zip((w1**2, w2**2), closed):
            assert abs(complex(sp.N(got.subs(values) - want.subs(values), 40))) < 1e-35
    assert sp.expand(CHAIN.frequency_equation().lhs
                     - (m1 * m2 * omega**4 - (m1 * k2 + m2 * (k1 + k2)) * omega**2 + k1 * k2)) == 0


def test_numeric_two_dof_frequencies_and_modes_are_exact():
    model = MDOF([[1, 0], [0, 1]], None, [[2, -1], [-1, 1]])
    w1, w2 = model.natural_frequencies()
    assert sp.simplify(w1**2 - (3 - sp.sqrt(5)) / 2) == 0
    assert sp.simplify(w2**2 - (3 + sp.sqrt(5)) / 2) == 0
    Phi = model.mode_shapes()
    for i, wi in enumerate((w1, w2)):     # ratio φ2/φ1 = (k1 + k2 - ω² m1)/k2
        assert sp.simplify(Phi[1, i] / Phi[0, i] - (2 - wi**2)) == 0
        assert Phi[0, i].is_positive                      # the sign convention
    assert (Phi.T * model.M * Phi).applyfunc(sp.radsimp).applyfunc(sp.simplify) == sp.eye(2)
    assert (Phi.T * model.K * Phi).applyfunc(sp.simplify) == sp.diag(w1**2, w2**2).applyfunc(
        sp.simplify)


def test_symbolic_two_dof_modes_are_orthonormal():
    """Φᵀ M Φ = I and Φᵀ K Φ = diag(ω²) (checked by .modal(), again here at 40 digits)."""
    modal = CHAIN.modal()
    assert modal.mass == sp.eye(2) and modal.proportional
    Phi, (w1, w2) = modal.shapes, modal.frequencies
    for values in VALUES:
        P = Phi.subs(values)
        gap_m = (P.T * CHAIN.M.subs(values) * P - sp.eye(2)).evalf(40)
        gap_k = (P.T * CHAIN.K.subs(values) * P - sp.diag(w1**2, w2**2).subs(values)).evalf(40)
        assert max(abs(complex(g)) for g in list(gap_m) + list(gap_k)) < 1e-35
        ratio = (k1 + k2 - w1**2 * m1) / k2
        assert abs(complex(sp.N((P[1, 0] / P[0, 0] - ratio).subs(values), 30))) < 1e-25


@pytest.mark.parametrize("n", [3, 4])   # each an irreducible characteristic polynomial: CRootOf
def test_exact_chain_modes_agree_with_scipy_eigh(n):
    masses = [sp.Rational(i + 1, 2) for i in range(n)]
    springs = [3, 1, 2, 5, 1, 4][:n]
    M, K = chain(n, masses, springs)
    model = MDOF(M, None, K)
    frequencies = model.natural_frequencies()
    assert all(not isinstance(f, float) for f in frequencies)       # exact (CRootOf, radicals)
    lam, V = scipy.linalg.eigh(np.array(K.tolist(), float), np.array(M.tolist(), float))
    np.testing.assert_allclose([float(f) for f in frequencies], np.sqrt(lam), rtol=1e-10)
    Phi = np.array(model.mode_shapes().evalf(30).tolist(), dtype=float)
    np.testing.assert_allclose(Phi, V * np.sign(V[0]), atol=1e-10)
    modal = model.modal()
    assert modal.mass == sp.eye(n)
    assert modal.stiffness == sp.diag(*[f**2 for f in frequencies])


def test_large_numeric_model_falls_back_to_eigh_floats():
    M, K = chain(EXACT_LIMIT + 2)
    model = MDOF(M, None, K)
    frequencies = model.natural_frequencies()
    assert all(isinstance(f, float) for f in frequencies)
    lam = scipy.linalg.eigh(np.array(K.tolist(), float), np.array(M.tolist(), float),
                            eigvals_only=True)
    np.testing.assert_allclose(frequencies, np.sqrt(lam), rtol=1e-12)
    np.testing.assert_allclose(model.natural_frequencies(numeric=True), np.sqrt(lam), rtol=1e-12)


def test_repeated_frequency_gets_an_orthonormal_basis():
    model = MDOF(sp.eye(3), None, sp.diag(2, 2, 5))
    assert model.natural_frequencies() == (sp.sqrt(2), sp.sqrt(2), sp.sqrt(5))
    Phi = model.mode_shapes()
    assert Phi.T * Phi == sp.eye(3)


def test_symbolic_three_dof_chain_with_equal_masses():
    m, k = sp.symbols("m k", positive=True)
    M, _ = chain(3)
    model = MDOF(m * M, None, k * sp.Matrix([[2, -1, 0], [-1, 2, -1], [0, -1, 2]]))
    squares = [sp.simplify(f**2 * m / k) for f in model.natural_frequencies()]
    assert squares == [2 - sp.sqrt(2), 2, 2 + sp.sqrt(2)]


# --- numbers at scale -------------------------------------------------------------

@pytest.mark.parametrize("n", [10, 60])
def test_numeric_modes_match_eigh_and_are_mass_normalized(n):
    rng = np.random.default_rng(n)
    M = np.diag(rng.uniform(0.5, 2.0, n))
    k = rng.uniform(0.5, 2.0, n)
    K = np.diag(k + np.append(k[1:], 0)) - np.diag(k[1:], 1) - np.diag(k[1:], -1)
    modes = MDOF.numeric(M, K).modes()
    lam = scipy.linalg.eigh(K, M, eigvals_only=True)
    np.testing.assert_allclose(modes.frequencies, np.sqrt(lam), rtol=1e-10)
    Phi = modes.shapes
    np.testing.assert_allclose(Phi.T @ M @ Phi, np.eye(n), atol=1e-10)
    np.testing.assert_allclose(Phi.T @ K @ Phi, np.diag(lam), atol=1e-10 * lam.max())


def test_sparse_shift_invert_gives_the_lowest_modes():
    n = 400
    K = sparse.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1]).tolil()
    K[n - 1, n - 1] = 1
    M = sparse.diags(np.linspace(1.0, 2.0, n))
    lowest = MDOF.numeric(M, K.tocsc()).modes(6)
    dense = MDOF.numeric(M.toarray(), K.toarray()).modes(6)
    np.testing.assert_allclose(lowest.frequencies, dense.frequencies, rtol=1e-10)
    np.testing.assert_allclose(lowest.shapes, dense.shapes, atol=1e-8)


# --- free response ------------------------------------------------------------------

def test_numeric_two_dof_free_response_is_exact():
    model = MDOF([[1, 0], [0, 2]], None, [[3, -1], [-1, 1]])
    x = [eq.rhs for eq in model.free_response([1, 0], [0, sp.Rational(1, 2)])]
    X = sp.Matrix(x)
    residual = model.M * X.diff(t, 2) + model.K * X
    assert all(exactly_zero(r) for r in residual)
    assert all(exactly_zero(a - b) for a, b in zip(X.subs(t, 0), [1, 0]))
    assert all(exactly_zero(a - b) for a, b in zip(X.diff(t).subs(t, 0), [0, sp.Rational(1, 2)]))


def _ivp(M, C, K, x0, v0, times):
    M, C, K = (np.array(A.tolist(), dtype=float) for A in (M, C, K))
    n = len(x0)
    Minv = np.linalg.inv(M)

    def rhs(_, y):
        return np.concatenate([y[n:], -Minv @ (K @ y[:n] + C @ y[n:])])

    return solve_ivp(rhs, (0, times[-1]), np.concatenate([x0, v0]).astype(float),
                     method="DOP853", t_eval=times, rtol=1e-12, atol=1e-14).y[:n]


def _at(times, expressions):
    """Each expression of t at each time, in mpmath at 30 digits (as exact as float(subs))."""
    functions = [sp.lambdify(t, e, "mpmath") for e in expressions]
    with mpmath.workdps(30):
        return np.array([[float(f(tt)) for tt in times] for f in functions])


@pytest.mark.parametrize("damping", [None, [[sp.Rational(3, 10), -sp.Rational(1, 10)],
                                            [-sp.Rational(1, 10), sp.Rational(1, 10)]]])
def test_two_dof_free_response_agrees_with_solve_ivp(damping):
    model = MDOF([[1, 0], [0, 2]], damping, [[3, -1], [-1, 1]])
    x0, v0 = [1, 0], [0, sp.Rational(1, 2)]
    response = model.free_response(x0, v0)
    times = np.linspace(0, 20, 41)
    got = _at(times, [eq.rhs for eq in response])
    want = _ivp(model.M, model.C, model.K, [1, 0], [0, 0.5], times)
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)
    numeric = model.to_numeric().free_response([1, 0], [0, 0.5])
    assert isinstance(numeric, ModalResponse)
    np.testing.assert_allclose(numeric(times), want, rtol=1e-10, atol=1e-10)


def test_three_dof_crootof_free_response_agrees_with_solve_ivp():
    model = MDOF(sp.diag(1, 2, 3), None, [[3, -1, 0], [-1, 3, -2], [0, -2, 2]])
    response = model.free_response([1, 0, 0], [0, 0, 1])
    assert response[0].rhs.has(sp.CRootOf)
    times = np.linspace(0, 10, 11)
    values = [eq.rhs.xreplace({r: r.evalf(30) for r in eq.rhs.atoms(sp.CRootOf)})
              for eq in response]
    got = _at(times, values)
    want = _ivp(model.M, model.C, model.K, [1, 0, 0], [0, 0, 1], times)
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)


def test_symbolic_two_dof_free_response_satisfies_the_equations():
    """Verified inside free_response; here again at 40 digits at fixed values."""
    x0 = sp.Symbol("a", real=True)
    response = CHAIN.free_response([x0, 0], [0, 0])
    X = sp.Matrix([eq.rhs for eq in response])
    residual = CHAIN.M * X.diff(t, 2) + CHAIN.K * X
    for values in VALUES:
        point = {**values, x0: sp.Rational(3, 7), t: sp.Rational(13, 10)}
        assert max(abs(complex(sp.N(r.subs(point), 40))) for r in residual) < 1e-30
        assert abs(complex(sp.N(X[0].subs({**point, t: 0}), 40)) - 3 / 7) < 1e-30


def test_non_proportional_damping_goes_through_the_state_space():
    model = MDOF([[1, 0], [0, 2]], [[1, 0], [0, 0]], [[3, -1], [-1, 1]])
    assert not model.is_proportionally_damped()
    with pytest.raises(ModelError, match="not proportional.*to_numeric"):
        model.free_response([1, 0], [0, 0])
    response = model.to_numeric().free_response([1, 0], [0, 0.5])
    assert isinstance(response, StateSpaceResponse)
    times = np.linspace(0, 20, 41)
    want = _ivp(model.M, model.C, model.K, [1, 0], [0, 0.5], times)
    np.testing.assert_allclose(response(times), want, rtol=1e-10, atol=1e-10)


def test_modal_model_decouples_proportional_damping():
    C = sp.Rational(1, 10) * CHAIN.M + sp.Rational(1, 50) * CHAIN.K       # Rayleigh damping
    model = MDOF(CHAIN.M, C, CHAIN.K)
    modal = model.modal()
    assert modal.proportional
    for i, wi in enumerate(modal.frequencies):
        want = (sp.Rational(1, 10) + sp.Rational(1, 50) * wi**2) / (2 * wi)
        assert abs(complex(sp.N((modal.damping_ratios[i] - want).subs(VALUES[0]), 30))) < 1e-25
    for i, wi in enumerate(modal.frequencies):       # 2ζω = α + βω² exactly, in a line
        assert sp.expand(modal.damping[i, i] - (sp.Rational(1, 10)
                                                + sp.Rational(1, 50) * wi**2)) == 0
        assert sp.count_ops(modal.damping[i, i]) <= 40, modal.damping[i, i]    # it was 379
    q1, q2 = modal.modal_coordinates
    assert modal.transformation()[0].rhs == modal.shapes[0, 0] * q1 + modal.shapes[0, 1] * q2
    assert modal.equations()[0].lhs == (q1.diff(t, 2) + modal.damping[0, 0] * q1.diff(t)
                                        + modal.stiffness[0, 0] * q1)


def test_rayleigh_damping_is_recognised_only_when_exact_and_unique():
    """C = αM + βK is read off exactly; other damping, or M ∝ K, takes Φᵀ C Φ as it stands."""
    from symvib.mdof import _rayleigh

    alpha, beta = sp.Symbol("alpha", positive=True), sp.Rational(1, 50)
    assert _rayleigh(CHAIN.M, alpha * CHAIN.M + beta * CHAIN.K, CHAIN.K) == (alpha, beta)
    assert _rayleigh(CHAIN.M, sp.zeros(2), CHAIN.K) == (0, 0)
    assert _rayleigh(CHAIN.M, sp.Matrix([[c, -c], [-c, c]]), CHAIN.K) is None
    assert _rayleigh(sp.eye(2), sp.eye(2), 2 * sp.eye(2)) is None          # M ∝ K


# --- forced response -------------------------------------------------------------------

def test_undamped_absorber_main_mass_stands_still_at_the_absorber_frequency():
    absorber = MDOF(CHAIN.M, None, CHAIN.K, forcing=[F0 * sp.sin(w * t), 0])
    H = absorber.frf()
    assert sp.simplify(H[0, 0].subs(omega, sp.sqrt(k2 / m2))) == 0
    assert sp.simplify(H[1, 0].subs(omega, sp.sqrt(k2 / m2)) + 1 / k2) == 0
    tuned = absorber.steady_state()
    X = tuned.complex_amplitudes.subs(w, sp.sqrt(k2 / m2)).applyfunc(sp.simplify)
    assert X == sp.Matrix([0, -F0 / k2])


def test_damped_steady_state_matches_the_complex_solve():
    model = MDOF(CHAIN.M, [[c, -c], [-c, c]], CHAIN.K, forcing=[F0 * sp.sin(w * t), 0])
    state = model.steady_state()
    values = {**VALUES[0], c: sp.Rational(1, 3), F0: 2, w: sp.Rational(3, 2)}
    Z = np.array((model.K - w**2 * model.M + sp.I * w * model.C).subs(values).tolist(), complex)
    X = np.linalg.solve(Z, [2, 0])
    got = np.array([complex(v) for v in state.complex_amplitudes.subs(values)])
    np.testing.assert_allclose(got, X, rtol=1e-12)
    np.testing.assert_allclose([float(a.subs(values)) for a in state.amplitudes], abs(X),
                               rtol=1e-12)
    np.testing.assert_allclose([float(p.subs(values)) for p in state.phases], -np.angle(X),
                               rtol=1e-12)
    H = np.array(model.frf().subs(values).subs(omega, sp.Rational(3, 2)).tolist(), complex)
    np.testing.assert_allclose(H, np.linalg.inv(Z), rtol=1e-12)


def test_den_hartog_optimum_is_derived_from_equal_fixed_points():
    mu = sp.Symbol("mu", positive=True)
    tuning = den_hartog(mu)
    assert sp.simplify(tuning.frequency_ratio - 1 / (1 + mu)) == 0
    assert sp.simplify(tuning.damping_ratio**2 - 3 * mu / (8 * (1 + mu) ** 3)) == 0
    assert sp.simplify(tuning.height**2 - (1 + 2 / mu)) == 0
    s_ = sp.sqrt(mu / (mu + 2))
    for got, sign in zip(tuning.fixed_point_damping, (-1, 1)):         # Brock's ζ_P², ζ_Q²
        assert sp.simplify(got - mu * (3 + sign * s_) / (8 * (1 + mu) ** 3)) == 0
    f, G, z = tuning.symbols
    curve = tuning.receptance_squared.subs(f, tuning.frequency_ratio)
    for value in (sp.Rational(1, 20), sp.Rational(1, 4), 1):
        heights = [curve.subs({mu: value, G: g**2}) for g in tuning.fixed_points]
        heights = [h.subs(mu, value) for h in heights]
        for zeta_value in (sp.Rational(1, 100), sp.Rational(1, 5), 3):    # ζ-independent
            a, b = (sp.N(h.subs(z, zeta_value), 40) for h in heights)
            assert abs(a - b) < 1e-30
            assert abs(a - sp.N(tuning.height.subs(mu, value) ** 2, 40)) < 1e-30


def test_den_hartog_for_a_number():
    tuning = den_hartog(sp.Rational(1, 4))
    assert tuning.frequency_ratio == sp.Rational(4, 5)
    assert tuning.damping_ratio == sp.sqrt(sp.Rational(3, 4) / (8 * sp.Rational(5, 4) ** 3))
    assert tuning.height == 3


# --- construction -------------------------------------------------------------------------

def test_from_equations_reads_the_matrices():
    x1, x2 = coordinate("x_1"), coordinate("x_2")
    eqs = [sp.Eq(m1 * x1.diff(t, 2), -k1 * x1 - k2 * (x1 - x2) - c * (x1 - x2).diff(t)
                 + F0 * sp.sin(w * t)),
           sp.Eq(-k2 * (x2 - x1) - c * (x2 - x1).diff(t), m2 * x2.diff(t, 2))]
    model = MDOF.from_equations(eqs, [x1, x2])
    assert model == MDOF(CHAIN.M, [[c, -c], [-c, c]], CHAIN.K, [F0 * sp.sin(w * t), 0])
    assert MDOF.from_equations(model.equations_of_motion(), [x1, x2]) == model


def test_floats_and_numpy_are_taken_exactly():
    model = MDOF(np.eye(2), np.array([[0.1, 0.0], [0.0, 0.2]]), [[2.5, -1], [-1, 1]])
    assert model.C == sp.ImmutableMatrix([[sp.Rational(1, 10), 0], [0, sp.Rational(1, 5)]])
    assert model.K[0, 0] == sp.Rational(5, 2)
    assert model.coordinates == (coordinate("x_1"), coordinate("x_2"))


@pytest.mark.parametrize("M, C, K, match", [
    ([[1, 0], [0, 1]], None, [[1, 0, 0]], "K must be a non-empty square matrix"),
    ([[1, 0], [0, 1]], None, [[1]], r"K must be 2×2 like M, got 1×1"),
    ([[1, 0], [0, 1]], None, [[2, -1], [0, 1]], r"K must be symmetric, got K\[0, 1\] = -1"),
    ([[1, 0], [0, 1]], [[1, 2], [3, 1]], [[2, -1], [-1, 1]], "C must be symmetric"),
    ([[1, 0], [0, -1]], None, [[2, -1], [-1, 1]], "positive definite.*order 2"),
    ([[m1, 0], [0, -m2]], None, [[2, -1], [-1, 1]], "positive definite.*order 2 is -m_1"),
    ([[1, 0], [0, 1]], None, [[2, sp.I], [sp.I, 1]], r"K\[0, 1\] must be real"),
    ([[1, 0], [0, float("nan")]], None, [[2, -1], [-1, 1]], "must be finite"),
])
def test_bad_matrices_raise_model_error(M, C, K, match):
    with pytest.raises(ModelError, match=match):
        MDOF(M, C, K)


def test_bad_inputs_are_named():
    with pytest.raises(SymvibTypeError, match="must be a number or a SymPy expression"):
        MDOF([["m", 0], [0, 1]], None, [[1, 0], [0, 1]])
    with pytest.raises(SymvibTypeError, match="K must be a matrix"):
        MDOF([[1]], None, 5)
    with pytest.raises(SymvibTypeError, match="MDOF.numeric"):
        MDOF(sparse.identity(2), None, sparse.identity(2))
    with pytest.raises(TimeVaryingModelError, match=r"K\[0, 0\] must be constant"):
        MDOF([[1]], None, [[1 + t]])
    with pytest.raises(ModelError, match="forcing must be a column of 2 entries"):
        MDOF(sp.eye(2), None, sp.eye(2), forcing=[1])
    with pytest.raises(ModelError, match=r"forcing\[0\] must be a function of t only"):
        MDOF(sp.eye(2), None, sp.eye(2), forcing=[coordinate("x_1"), 0])
    with pytest.raises(SymvibTypeError, match="coordinates must be applied functions"):
        MDOF(sp.eye(2), None, sp.eye(2), coordinates=["x", "y"])
    with pytest.raises(ModelError, match="coordinates must be distinct"):
        MDOF(sp.eye(2), None, sp.eye(2), coordinates=[coordinate("x")] * 2)
    with pytest.raises(ModelError, match="coordinates must be a sequence of 2"):
        MDOF(sp.eye(2), None, sp.eye(2), coordinates=[coordinate("x")])
    with pytest.raises(ModelError, match=r"x0\[1\] must be constant"):
        MDOF(sp.eye(2), None, sp.eye(2)).free_response([0, t], [0, 0])
    with pytest.raises(ModelError, match="has symbols"):
        CHAIN.to_numeric()


def test_from_equations_refuses_what_is_not_a_linear_model():
    x1, x2 = coordinate("x_1"), coordinate("x_2")
    with pytest.raises(NonlinearModelError, match=r"x_1\(t\)\*\*3"):
        MDOF.from_equations([x1.diff(t, 2) + x1**3, x2.diff(t, 2) + x2], [x1, x2])
    with pytest.raises(ModelError, match="symmetric.*Newton's second law"):
        MDOF.from_equations([x1.diff(t, 2) + 2 * x1 - x2, 2 * x2.diff(t, 2) + x2 - x1 / 2],
                            [x1, x2])
    with pytest.raises(TimeVaryingModelError, match="depends on t"):
        MDOF.from_equations([x1.diff(t, 2) + t * x1, x2.diff(t, 2) + x2], [x1, x2])
    with pytest.raises(ModelError, match="list of 2 equations"):
        MDOF.from_equations([x1.diff(t, 2)], [x1, x2])
    with pytest.raises(SymvibTypeError, match="coordinates must be a list"):
        MDOF.from_equations([x1.diff(t, 2)], ["x"])
    with pytest.raises(ModelError, match=r"holds x_2\(t - 1\)"):
        MDOF.from_equations([x1.diff(t, 2) + x1, x2.diff(t, 2) + x2.subs(t, t - 1)], [x1, x2])


def test_forced_response_errors():
    with pytest.raises(ModelError, match="no forcing"):
        CHAIN.steady_state()
    with pytest.raises(NonHarmonicForcingError, match="not harmonic"):
        MDOF(CHAIN.M, None, CHAIN.K, forcing=[F0 * sp.exp(-t), 0]).steady_state()
    with pytest.raises(NonHarmonicForcingError, match="not harmonic"):
        MDOF(CHAIN.M, None, CHAIN.K, forcing=[sp.sin(t), sp.sin(2 * t)]).steady_state()
    with pytest.raises(ResonanceError, match="natural frequency"):
        MDOF(sp.eye(2), None, sp.diag(1, 4), forcing=[sp.sin(2 * t), 0]).steady_state()
    with pytest.raises(ModelError, match="factor of degree 3"):
        MDOF(sp.diag(m1, m2, m1), None, sp.Matrix([[k1 + k2, -k2, 0], [-k2, 2 * k2, -k2],
                                                   [0, -k2, k2]])).natural_frequencies()


def test_numeric_model_errors():
    with pytest.raises(ModelError, match="K must be symmetric"):
        NumericMDOF(np.eye(2), [[2.0, -1.0], [0.0, 1.0]])
    with pytest.raises(ModelError, match="M must be finite"):
        NumericMDOF([[np.inf, 0], [0, 1]], np.eye(2))
    with pytest.raises(ModelError, match="C must be 2×2"):
        NumericMDOF(np.eye(2), np.eye(2), np.eye(3))
    with pytest.raises(SymvibTypeError, match="matrix of numbers"):
        NumericMDOF([["a", 0], [0, 1]], np.eye(2))
    with pytest.raises(ModelError, match="positive definite"):
        NumericMDOF(-np.eye(2), np.eye(2)).modes()
    with pytest.raises(ModelError, match="not positive semi-definite"):
        NumericMDOF(np.eye(2), -np.eye(2)).modes()
    with pytest.raises(ModelError, match="k must be a number of modes in 1..2"):
        NumericMDOF(np.eye(2), np.eye(2)).modes(3)
    with pytest.raises(ModelError, match="sparse model needs k < n"):
        NumericMDOF(sparse.identity(3), sparse.identity(3)).modes()
    with pytest.raises(ModelError, match="needs modes=k"):
        NumericMDOF(sparse.identity(3), sparse.identity(3)).free_response([1, 0, 0], [0, 0, 0])
    with pytest.raises(ModelError, match="x0 and v0 must have 2 entries"):
        NumericMDOF(np.eye(2), np.eye(2)).free_response([1], [0, 0])
