"""Numbers at scale for M x'' + C x' + K x = 0: float and scipy.sparse matrices.

``scipy.linalg.eigh`` (generalized, symmetric) for dense models and
``scipy.sparse.linalg.eigsh`` (shift-invert) for the lowest modes of large
sparse ones; the free response evaluated in numpy by modal superposition, or
through the complex modes of the state space for general damping. The exact
model :class:`symvib.MDOF` hands its matrices here through ``to_numeric``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import ModelError, SymvibTypeError
from .special import damped_pair_numpy

__all__ = ["ModalResponse", "NumericMDOF", "NumericModes", "StateSpaceResponse"]


def _float_matrix(value, name: str, n: int | None):
    from scipy import sparse

    if value is None:
        return None
    if sparse.issparse(value):
        A = sparse.csc_matrix(value, dtype=float)
        data = A.data
    else:
        try:
            A = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise SymvibTypeError(f"{name} must be a matrix of numbers, got {value!r}") from None
        data = A
    if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] == 0:
        raise ModelError(f"{name} must be a non-empty square matrix, got shape {A.shape}")
    if n is not None and A.shape[0] != n:
        raise ModelError(f"{name} must be {n}×{n} like M, got {A.shape[0]}×{A.shape[1]}")
    if not np.all(np.isfinite(data)):
        raise ModelError(f"{name} must be finite, got NaN or inf entries")
    gap = abs(A - A.T)
    scale = abs(A).max()
    if gap.max() > 1e-12 * scale:
        raise ModelError(f"{name} must be symmetric, got |{name} - {name}ᵀ| up to {gap.max():.3g}")
    return A


@dataclass(frozen=True, eq=False)
class NumericMDOF:
    """M x'' + C x' + K x = 0 on float matrices: numpy arrays or scipy.sparse.

    Examples
    --------
    >>> model = NumericMDOF([[1.0, 0.0], [0.0, 1.0]], [[2.0, -1.0], [-1.0, 2.0]])
    >>> [round(float(w**2), 12) for w in model.modes().frequencies]
    [1.0, 3.0]
    """

    M: object
    K: object
    C: object = None

    def __post_init__(self) -> None:
        M = _float_matrix(self.M, "M", None)
        n = M.shape[0]
        object.__setattr__(self, "M", M)
        object.__setattr__(self, "K", _float_matrix(self.K, "K", n))
        object.__setattr__(self, "C", _float_matrix(self.C, "C", n))

    @property
    def size(self) -> int:
        return self.M.shape[0]

    @property
    def is_sparse(self) -> bool:
        return not isinstance(self.K, np.ndarray) or not isinstance(self.M, np.ndarray)

    def modes(self, k: int | None = None, *, sigma: float = 0.0) -> NumericModes:
        """The lowest ``k`` modes (all by default), mass-normalized, signed like the exact ones.

        Dense: ``scipy.linalg.eigh(K, M)`` (``subset_by_index`` for k). Sparse:
        ``scipy.sparse.linalg.eigsh(K, k, M, sigma=sigma)``, shift-invert
        about ``sigma`` (0: the lowest modes), k < n required.
        """
        import scipy.linalg
        from scipy.sparse.linalg import eigsh

        n = self.size
        if k is not None and (not isinstance(k, (int, np.integer)) or not 0 < k <= n):
            raise ModelError(f"k must be a number of modes in 1..{n}, got {k!r}")
        if self.is_sparse:
            if k is None or k >= n:
                raise ModelError(f"a sparse model needs k < n = {n} modes (eigsh); convert to "
                                 "dense for all of them")
            lam, Phi = eigsh(self.K, k, M=self.M, sigma=sigma, which="LM")
            order = np.argsort(lam)
            lam, Phi = lam[order], Phi[:, order]
            Phi = Phi / np.sqrt(np.einsum("ij,ij->j", Phi, self.M @ Phi))
        else:
            subset = None if k is None else [0, k - 1]
            try:
                lam, Phi = scipy.linalg.eigh(self.K, self.M, subset_by_index=subset,
                                             check_finite=False)
            except np.linalg.LinAlgError as error:
                raise ModelError(f"the mass matrix M must be positive definite ({error})") from None
        tol = 1e-9 * max(abs(lam).max(), 1e-300)
        if lam.min() < -tol:
            raise ModelError(f"K is not positive semi-definite: ω² = {lam.min():.6g} < 0, an "
                             "unstable mode")
        first = np.argmax(np.abs(Phi) > 1e-8 * np.abs(Phi).max(axis=0), axis=0)
        Phi = Phi * np.sign(Phi[first, np.arange(Phi.shape[1])])
        return NumericModes(np.sqrt(np.clip(lam, 0.0, None)), Phi)

    def free_response(self, x0, v0, *, modes: int | None = None):
        """A numpy evaluator ``f(times) -> x`` (shape n × len(times)) from x(0) = x0, x'(0) = v0.

        Undamped or proportionally damped (Φᵀ C Φ diagonal to 1e-10): modal
        superposition x = Φ q, qᵢ = q0 damped_cos + (q̇0 + σq0) damped_sinc,
        σᵢ = (Φᵀ C Φ)ᵢᵢ/2 (:class:`ModalResponse`; ``modes`` truncates to the
        lowest ones). Otherwise the complex modes of the state space
        y' = [[0, I], [-M⁻¹K, -M⁻¹C]] y (``scipy.linalg.eig``,
        :class:`StateSpaceResponse`).
        """
        n = self.size
        x0 = np.asarray(x0, dtype=float).reshape(-1)
        v0 = np.asarray(v0, dtype=float).reshape(-1)
        if x0.shape != (n,) or v0.shape != (n,):
            raise ModelError(f"x0 and v0 must have {n} entries, got {x0.size} and {v0.size}")
        found = self.modes(modes) if modes is not None or not self.is_sparse else None
        if found is None:
            raise ModelError("a sparse model's free response needs modes=k (the lowest k modes)")
        Phi, w = found.shapes, found.frequencies
        sigma = np.zeros_like(w)
        if self.C is not None:
            modal = Phi.T @ (self.C @ Phi)
            off = modal - np.diag(np.diag(modal))
            if np.abs(off).max() > 1e-10 * max(np.abs(modal).max(), 1e-300):
                return StateSpaceResponse.build(self, x0, v0)
            sigma = np.diag(modal) / 2
        q0, qd0 = Phi.T @ (self.M @ x0), Phi.T @ (self.M @ v0)
        return ModalResponse(Phi, w, sigma, q0, qd0 + sigma * q0)


@dataclass(frozen=True, eq=False)
class NumericModes:
    """Float natural frequencies (ascending, rad/s) and mass-normalized mode shapes (columns)."""

    frequencies: np.ndarray
    shapes: np.ndarray


@dataclass(frozen=True, eq=False)
class ModalResponse:
    """x(t) = Φ q(t), qᵢ = a damped_cos(σᵢ, ωᵢ, t) + b damped_sinc(σᵢ, ωᵢ, t), in numpy."""

    shapes: np.ndarray
    frequencies: np.ndarray
    decay_rates: np.ndarray
    a: np.ndarray
    b: np.ndarray

    def __call__(self, times) -> np.ndarray:
        times = np.asarray(times, dtype=float)
        if not self.decay_rates.any() and self.frequencies.all():       # undamped: Eq. 10
            phase = self.frequencies[:, None] * times.reshape(1, -1)
            q = self.a[:, None] * np.cos(phase) + (self.b / self.frequencies)[:, None] * np.sin(phase)
            return (self.shapes @ q).reshape((self.shapes.shape[0],) + times.shape)
        q = damped_pair_numpy(self.decay_rates[:, None], self.frequencies[:, None],
                              times.reshape(1, -1), self.a[:, None], self.b[:, None])
        return (self.shapes @ q).reshape((self.shapes.shape[0],) + times.shape)


@dataclass(frozen=True, eq=False)
class StateSpaceResponse:
    """x(t) = Re Σⱼ ψⱼ cⱼ e^{sⱼ t}, the complex modes of the first-order form (general damping)."""

    eigenvalues: np.ndarray
    vectors: np.ndarray
    coefficients: np.ndarray

    @classmethod
    def build(cls, model: NumericMDOF, x0, v0) -> StateSpaceResponse:
        import scipy.linalg

        n = model.size
        dense = [A.toarray() if hasattr(A, "toarray") else A for A in (model.M, model.K, model.C)]
        Minv = np.linalg.inv(dense[0])
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ dense[1], -Minv @ dense[2]]])
        s_, psi = scipy.linalg.eig(A)
        coefficients = np.linalg.solve(psi, np.concatenate([x0, v0]).astype(complex))
        return cls(s_, psi[:n], coefficients)

    def __call__(self, times) -> np.ndarray:
        times = np.asarray(times, dtype=float)
        modal = self.coefficients[:, None] * np.exp(self.eigenvalues[:, None] * times.reshape(1, -1))
        return (self.vectors @ modal).real.reshape((self.vectors.shape[0],) + times.shape)
