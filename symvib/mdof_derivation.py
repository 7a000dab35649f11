"""The derivation for several coordinates: free bodies (or energies) to modes and responses.

The steps a vibrations course takes for two and more degrees of freedom:
Newton's second law for each body (or Lagrange's equation for each
coordinate), the matrix form M x'' + C x' + K x = F(t) with M, C and K
written out, the frequency equation det(K - ω² M) = 0, the natural
frequencies and the mass-normalized mode shapes, their orthogonality, the
modal (normal-mode) coordinates and the decoupled modal equations, the free
response from the initial conditions, and, under harmonic forcing, the
steady-state amplitudes and the receptance H₁₁ with its anti-resonance.

Each step is a row ``(title, relation, justification, equation,
justification_latex)``; :func:`symvib.derive` makes them
:class:`~symvib.derivation.Step` objects, so the derivation renders as text,
LaTeX, Markdown, JSON and a PDF like the one of a single coordinate. Every
relation is checked before it is shown (the mode shapes against Φᵀ M Φ = I
and Φᵀ K Φ = diag(ω²), the free response by substitution into the equations
and the initial conditions, inside :class:`~symvib.MDOF`).

Examples
--------
>>> import sympy as sp
>>> from symvib import FreeBody, System, coordinate, spring
>>> x1, x2 = coordinate("x_1"), coordinate("x_2")
>>> chain = System([FreeBody(1, x1, [spring(2, x1), spring(1, x1 - x2)]), FreeBody(1, x2, [])])
>>> title, rows = mdof_rows(chain, x0=[1, 0], v0=[0, 0])
>>> [row[0] for row in rows][:4]
["Newton's second law, body 1", "Newton's second law, body 2", 'Matrix form', 'Mass matrix']
>>> next(row[1] for row in rows if row[0] == "Natural frequency 1")
Eq(omega_1, sqrt(2 - sqrt(2)))
"""

from __future__ import annotations

import sympy as sp

from .energy import EnergyModel
from .errors import ModelError, NonHarmonicForcingError, SymvibTypeError
from .latex import Prose
from .mdof import MDOF
from .symbols import is_angular, omega, t
from .system import System

__all__ = ["is_several", "mdof_rows", "several_initial"]

#: Largest model whose exact free response the derivation writes out.
_RESPONSE_LIMIT = 3
_M, _C, _K = sp.symbols("M C K")
#: Matrix relations of the prose, as (text, LaTeX).
_EOM = ("M ẍ + C ẋ + K x = F(t)", r"M \ddot{x} + C \dot{x} + K x = F(t)")
_FREE = ("M ẍ + C ẋ + K x = 0", r"M \ddot{x} + C \dot{x} + K x = 0")
_MODAL = ("x = Φ q", r"x = \Phi q")
_RECEPTANCE = ("H(ω) = (K − ω² M + iωC)⁻¹", r"H(\omega) = (K - \omega^{2} M + i \omega C)^{-1}")


def is_several(model) -> bool:
    """Whether ``model`` has several coordinates: a System, an MDOF, or such an EnergyModel."""
    return isinstance(model, (System, MDOF)) or (
        isinstance(model, EnergyModel) and isinstance(model.coordinate, tuple))


def several_initial(value, n: int, name: str):
    """``value`` as a list of n initial values, or None; one number is refused."""
    if value is None:
        return None
    if isinstance(value, sp.MatrixBase):
        value = list(value)
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ModelError(f"{name} must be a list of {n} values, one per coordinate, got {value!r}")
    return list(value)


def _row(title, relation, prose: Prose, equation=None) -> tuple:
    return (title, relation, prose.text, equation, prose.latex)


def _body_rows(system: System) -> list:
    rows = []
    for index, body in enumerate(system.free_bodies(), 1):
        x = body.x
        turning = is_angular(x)
        labels = ", ".join(f.label for f in body.forces) or "no force of its own"
        what = "moments" if turning else "forces"
        rows.append(_row(
            f"Newton's second law{' for rotation' if turning else ''}, body {index}",
            body.equation_of_motion(),
            Prose(f"The {'inertia' if turning else 'mass'} ", body.total_mass, " times ",
                  x.diff(t, 2), f" equals the sum of the {what} on it ({labels}), each positive "
                  "along ", x, "; an element between two bodies acts on both, its reaction "
                  "reversed on the other body."),
            "Eq. 6"))
    if system.has_constant_loads():
        rest = system.static_equilibrium()
        rows.append(_row("Static equilibrium",
                         sp.Eq(sp.Matrix(list(rest)), sp.Matrix(list(rest.values())),
                               evaluate=False),
                         Prose("At rest the constant loads balance; measure each coordinate from "
                               "its static equilibrium, and they drop out."), "Eq. 5"))
    return rows


def _energy_rows(model: EnergyModel) -> list:
    T, V, D = model.energies
    rows = [_row("Kinetic energy", sp.Eq(sp.Symbol("T"), T, evaluate=False),
                 Prose("The kinetic energy of the moving masses.")),
            _row("Potential energy", sp.Eq(sp.Symbol("V"), V, evaluate=False),
                 Prose("The energy stored in the springs and by gravity."))]
    if D != 0:
        rows.append(_row("Dissipation function", sp.Eq(sp.Symbol("D"), D, evaluate=False),
                         Prose("Rayleigh's dissipation function of the dampers.")))
    for i, (q, equation) in enumerate(zip(model.coordinates, model.equations_of_motion()), 1):
        rows.append(_row(f"Lagrange's equation, coordinate {i}", equation,
                         Prose("d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q + ∂D/∂q̇ = Q for q = ", q, ".")))
    return rows


def _matrix_rows(model: MDOF) -> list:
    x = sp.ImmutableMatrix(model.coordinates)
    terms = [sp.MatMul(model.M, x.diff(t, 2), evaluate=False)]
    if model.C != sp.zeros(model.size, model.size):
        terms.append(sp.MatMul(model.C, x.diff(t), evaluate=False))
    terms.append(sp.MatMul(model.K, x, evaluate=False))
    rows = [_row("Matrix form", sp.Eq(sp.MatAdd(*terms, evaluate=False), model.forcing,
                                      evaluate=False),
                 Prose("Collect the equations by the accelerations, velocities and "
                       "displacements: ", _EOM, "."), "Eq. 15"),
            _row("Mass matrix", sp.Eq(_M, model.M, evaluate=False),
                 Prose("The coefficients of the accelerations, row i from the equation of "
                       "coordinate i; symmetric."))]
    if model.C != sp.zeros(model.size, model.size):
        rows.append(_row("Damping matrix", sp.Eq(_C, model.C, evaluate=False),
                         Prose("The coefficients of the velocities.")))
    rows.append(_row("Stiffness matrix", sp.Eq(_K, model.K, evaluate=False),
                     Prose("The coefficients of the displacements; symmetric, each coupling "
                           "spring off the diagonal with a minus sign.")))
    return rows


def _shown(value: sp.Expr) -> sp.Expr:
    """An exact frequency, or its ten-digit value where it is a root of a cubic or higher."""
    return value.evalf(10) if value.has(sp.CRootOf) else value


def _mode_rows(model: MDOF) -> list:
    n = model.size
    matrix = sp.ImmutableMatrix(model.K - omega**2 * model.M)
    rows = [_row("Frequency equation", sp.Eq(sp.Determinant(matrix), 0, evaluate=False),
                 Prose("Seek x = φ sin ωt with F = 0: (K − ω² M) φ = 0 has a non-zero φ only "
                       "where its determinant vanishes.")),
            _row("Frequency equation, expanded", model.frequency_equation(),
                 Prose(f"A polynomial of degree {n} in ", omega**2, "."))]
    frequencies = model.natural_frequencies()
    exact = not any(isinstance(w, float) for w in frequencies)
    if not exact:
        raise ModelError(f"the exact modes of this {n}-DOF model are out of reach; "
                         "give numbers for its symbols")
    cubic = any(w.has(sp.CRootOf) for w in frequencies)
    for i, w in enumerate(frequencies, 1):
        rows.append(_row(f"Natural frequency {i}", sp.Eq(sp.Symbol(f"omega_{i}"), _shown(w),
                                                         evaluate=False),
                         Prose(f"The {'lowest' if i == 1 else 'next'} root in ", omega**2,
                               ", its positive square root"
                               + (" (to ten digits; the exact value is a root of the "
                                  "frequency equation)" if w.has(sp.CRootOf) else "")
                               + "."), "Eq. 7" if n == 1 else None))
    modal = model.modal()
    Phi = modal.shapes
    undamped = "" if modal.proportional else \
        ", a mode of the undamped system (this damping does not decouple the modes)"
    for i in range(n):
        column = Phi[:, i].applyfunc(_shown) if cubic else Phi[:, i]
        plain = all(v.is_Rational or v.is_Float or v.free_symbols for v in column)
        digits = "" if plain else "; to four significant digits (" + ", ".join(
            f"{float(v):.4g}" for v in column) + ")"
        rows.append(_row(f"Mode shape {i + 1}", sp.Eq(sp.Symbol(f"phi_{i + 1}"), column,
                                                      evaluate=False),
                         Prose("A null vector of K − ω² M at ", sp.Symbol(f"omega_{i + 1}"),
                               ", scaled so that ", ("φᵀ M φ = 1", r"\phi^{T} M \phi = 1"),
                               f" (mass-normalized){undamped}{digits}.")))
    Phi_, M_, K_ = (sp.MatrixSymbol(name, n, n) for name in ("Phi", "M", "K"))
    rows += [
        _row("Orthogonality, mass", sp.Eq(Phi_.T * M_ * Phi_, modal.mass, evaluate=False),
             Prose("The mode shapes are orthogonal through M (verified).")),
        _row("Orthogonality, stiffness",
             sp.Eq(Phi_.T * K_ * Phi_, modal.stiffness.applyfunc(_shown) if cubic
                   else modal.stiffness, evaluate=False),
             Prose("The mode shapes are orthogonal through K too, which they turn into the "
                   "diagonal matrix of the ", omega**2, " (verified)."))]
    q = sp.ImmutableMatrix(modal.modal_coordinates)
    rows.append(_row("Modal coordinates", sp.Eq(sp.ImmutableMatrix(model.coordinates),
                                                sp.MatMul(Phi_, q, evaluate=False),
                                                evaluate=False),
                     Prose("Write the motion as a sum of the modes, ", _MODAL, ": each modal "
                           "coordinate moves on its own.")))
    if modal.proportional and not cubic:
        for i, equation in enumerate(modal.equations(), 1):
            rows.append(_row(f"Modal equation {i}", equation,
                             Prose("Multiply ", _EOM, " by ", ("Φᵀ", r"\Phi^{T}"),
                                   ": a single degree of freedom of "
                                   "unit mass, ", sp.Symbol(f"omega_{i}"), " its natural "
                                   "frequency."), "Eq. 15"))
    return rows


def _response_rows(model: MDOF, x0, v0) -> list:
    symbolic = model.M.free_symbols | model.C.free_symbols | model.K.free_symbols
    forced = any(f != 0 for f in model.forcing)
    if (symbolic or forced) and x0 is None:
        return []          # in symbols, pages long; forced, the steady state is the point
    if model.size > _RESPONSE_LIMIT or not model.is_proportionally_damped():
        return []
    n = model.size
    x0 = x0 if x0 is not None else [sp.Symbol(f"x_{i + 1},0") for i in range(n)]
    v0 = v0 if v0 is not None else [sp.Symbol(f"v_{i + 1},0") for i in range(n)]
    if any(sp.sympify(v).has(sp.CRootOf) for v in model.natural_frequencies()):
        return []
    # each modal coordinate is Eq. 10's undamped response, or a damped one of Eqs. 25-28
    cited = "Eq. 10" if all(c == 0 for c in model.C) else "Eqs. 25-28"
    rows = []
    for i, equation in enumerate(model.free_response(x0, v0), 1):
        rows.append(_row(f"Free response, coordinate {i}", equation,
                         Prose("Each modal coordinate from ",
                               ("q(0) = Φᵀ M x(0)", r"q(0) = \Phi^{T} M x(0)"), " and ",
                               ("q̇(0) = Φᵀ M ẋ(0)", r"\dot{q}(0) = \Phi^{T} M \dot{x}(0)"),
                               ", then ", _MODAL, "; substituted into ", _FREE, " and the "
                               "initial conditions (verified)."), cited))
    return rows


def _forced_rows(model: MDOF) -> list:
    if all(f == 0 for f in model.forcing):
        return []
    try:
        state = model.steady_state()
    except NonHarmonicForcingError:
        return []
    rows = []
    for i, (x, amplitude) in enumerate(zip(model.coordinates, state.amplitudes), 1):
        rows.append(_row(f"Steady-state amplitude, coordinate {i}",
                         sp.Eq(sp.Symbol(f"X_{i}"), amplitude, evaluate=False),
                         Prose(_RECEPTANCE, " times F₀ under F₀ sin ωt, its modulus "
                               "(verified by substitution)."), "Eq. 30"))
    H = model.frf()
    numerator = sp.numer(sp.together(H[0, 0]))
    rows.append(_row("Receptance of the first coordinate",
                     sp.Eq(sp.Symbol("H_11"), H[0, 0], evaluate=False),
                     Prose(_RECEPTANCE, ": the amplitude of ", model.coordinates[0],
                           " per unit force on it.")))
    if model.C == sp.zeros(model.size, model.size) and numerator.has(omega):
        zeros = [z for z in sp.solve(numerator, omega) if z.is_positive is not False]
        if len(zeros) == 1:
            rows.append(_row("Anti-resonance", sp.Eq(sp.Symbol("omega_a"), zeros[0],
                                                     evaluate=False),
                             Prose("The numerator of ", sp.Symbol("H_11"), " vanishes: driven "
                                   "at this frequency the first mass stands still (the undamped "
                                   "vibration absorber).")))
    return rows


def mdof_rows(model, *, x0=None, v0=None) -> tuple:
    """Return ``(title, rows)``: the derivation of a model of several coordinates.

    Parameters
    ----------
    model : System, MDOF, or EnergyModel of several coordinates
    x0, v0 : list, optional
        The initial displacements and velocities, one per coordinate (symbols
        x_{i,0} and v_{i,0} when omitted for numeric matrices; a symbolic
        model's free response is written only for given x0). The free response
        is written for undamped and proportionally damped models of up to
        three coordinates whose frequencies are radicals.

    Raises
    ------
    SymvibTypeError
        If ``model`` is none of those.
    ModelError
        If the initial conditions are not one per coordinate, or the exact
        modes are out of reach (a symbolic model of three or more coordinates
        whose frequency equation does not factor).
    """
    if isinstance(model, System):
        title, rows, mdof = "Derivation for the system of free bodies", _body_rows(model), \
            model.mdof()
    elif isinstance(model, EnergyModel) and is_several(model):
        title, rows, mdof = "Derivation from the energies", _energy_rows(model), model.mdof()
    elif isinstance(model, MDOF):
        title, rows, mdof = "Derivation for the model", [], model
    else:
        raise SymvibTypeError(f"mdof_rows needs a System, an MDOF or an EnergyModel of several "
                              f"coordinates, got {type(model).__name__}")
    x0 = several_initial(x0, mdof.size, "x0")
    v0 = several_initial(v0, mdof.size, "v0")
    rows += _matrix_rows(mdof)
    rows += _mode_rows(mdof)
    rows += _response_rows(mdof, x0, v0)
    rows += _forced_rows(mdof)
    return title, rows
