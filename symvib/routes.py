"""The derivation's steps beyond the lecture note's linear, harmonically forced model.

Each function returns rows ``(title, relation, prose, equation)`` that
:func:`symvib.derive` turns into numbered steps: the equivalent stiffness of a
spring that is a structural element, the linearization of a body about an
equilibrium, the Laplace route for pulses and impulses, the half cycles of dry
friction and the steady state of hysteretic damping. Every relation is
verified before it is returned.
"""

from __future__ import annotations

import re

import sympy as sp

from ._verify import require_zero
from .body import FreeBody
from .errors import SymvibError, UnsupportedForcingError
from .equivalent import ELEMENTS
from .forces import Spring, TorsionalSpring
from .friction import CoulombDamped
from .latex import Prose
from .loads import decompose
from .symbols import is_angular, omega, omega_n, s, t
from .symbols import r as r_symbol

__all__ = ["equivalent_rows", "linearization_rows", "load_rows", "coulomb_rows",
           "hysteretic_rows"]


# --- equivalent stiffness -------------------------------------------------------------



def equivalent_rows(body: FreeBody) -> list[tuple]:
    """The step "Equivalent stiffness" for each spring built from an element.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate, equivalent_stiffness, spring
    >>> k1, k2, m = sp.symbols("k_1 k_2 m", positive=True)
    >>> x = coordinate("x")
    >>> body = FreeBody(m, x, [spring(equivalent_stiffness("series", k1, k2), x)])
    >>> (title, relation, prose, eq), = equivalent_rows(body)
    >>> relation
    Eq(k_eq, k_1*k_2/(k_1 + k_2))
    >>> prose.text.split(" (")[0]
    'Springs in series carry the same force and their deflections add, so the reciprocal stiffnesses add, 1/k_eq = 1/k₂ + 1/k₁'

    """
    springs = [f for f in body.forces if isinstance(f, Spring) and f.equivalent is not None]
    rows = []
    for index, force in enumerate(springs, 1):
        record = force.equivalent
        require_zero(sp.simplify(record.definition - record.formula),
                     what="derivation step 'Equivalent stiffness'")
        require_zero(record.value - force.stiffness, what="derivation step 'Equivalent stiffness'")
        torsional = isinstance(force, TorsionalSpring)
        name = "k_eq" + (str(index) if len(springs) > 1 else "")
        k_eq = sp.Symbol(name)
        parts = [f"{ELEMENTS[record.name][1]}"]
        if record.definition != record.formula:
            rule = (sp.Eq(1 / k_eq, 1 / record.definition, evaluate=False)
                    if record.name == "series" else sp.Eq(k_eq, record.definition,
                                                          evaluate=False))
            parts += [", ", rule]
        parts.append(f" (symvib.stiffness.{record.name}); the {force.label} of the free body "
                     f"has this {'torsional ' if torsional else ''}stiffness.")
        title = "Equivalent stiffness" + (f", {force.label}" if len(springs) > 1 else "")
        rows.append((title, sp.Eq(k_eq, record.formula, evaluate=False), Prose(*parts), None))
        if record.values:
            parts = ["With "]
            for i, (symbol, value) in enumerate(record.values):
                parts += [", " if i else "", sp.Eq(symbol, value, evaluate=False)]
            rows.append((f"{title}, value", sp.Eq(k_eq, record.value, evaluate=False),
                         Prose(*parts, "."), None))
    return rows


# --- linearization --------------------------------------------------------------------

def linearization_rows(body: FreeBody) -> list[tuple]:
    """The equilibria, the first-order Taylor expansion of each nonlinear force and the
    coordinate measured from the equilibrium, for a body made by :meth:`FreeBody.linearized`.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import coordinate
    >>> m, g, l = sp.symbols("m g l", positive=True)
    >>> theta = coordinate("theta", angular=True)
    >>> pendulum = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
    >>> [row[0] for row in linearization_rows(pendulum.linearized())]
    ['Equilibria', 'Linearized F1']
    """
    if body.linearized_from is None:
        return []
    original, about = body.linearized_from
    x = body.x
    name = x.func.__name__
    x_e = sp.Symbol(f"{name}_e")
    rows = []
    try:
        found = original.equilibria()
    except SymvibError:
        found = [about]
    balance = sp.Eq(original.net_force().subs(x.diff(t), 0).subs(x, x_e), 0)
    listed = [sp.Eq(x_e, p, evaluate=False) for p in found]
    rows.append(("Equilibria", listed[0] if len(listed) == 1 else sp.Tuple(*listed),
                 Prose("At rest, with ", x.diff(t), " = 0, the body stays where ", balance,
                       ": these are its equilibrium positions."), None))
    plain = sp.Symbol(name)          # the displayed coordinate, for the order of the remainder
    for before, after in zip(original.forces, body.forces):
        if before.label != after.label:
            continue
        shifted = before.expr.xreplace({x: x + about})
        if sp.expand(shifted - after.expr) == 0:
            continue
        u = sp.Dummy("u")
        error = (shifted - after.expr).subs(x.diff(t), 0).xreplace({x: u})
        require_zero(error.subs(u, 0), what=f"linearization of {before.label}")
        require_zero(sp.diff(error, u).subs(u, 0), what=f"linearization of {before.label}")
        written = before.expr.xreplace({x: sp.Add(x_e, x, evaluate=False)})
        load = "M" if is_angular(x) else "F"
        label = before.label if re.fullmatch(r"F\d+", before.label) else \
            f"{load}_{before.label.replace(' ', '_')}"
        rows.append((f"Linearized {before.label}", sp.Eq(sp.Symbol(label), after.expr),
                     Prose("Measure ", x, " from the equilibrium ",
                           sp.Eq(x_e, about, evaluate=False), " and keep the first-order term "
                           "of the Taylor expansion, for small motions about it: ",
                           sp.Eq(written, shifted, evaluate=False), " becomes ", after.expr,
                           ", the remainder of order ", plain**2, "."), None))
    return rows


# --- pulses and impulses --------------------------------------------------------------

def load_rows(model, x0=None, v0=None) -> list[tuple]:
    """The load's pieces and the Laplace transform of the equation of motion.

    Examples
    --------
    >>> from symvib import SDOF
    >>> from symvib.loads import rectangular_pulse
    >>> [row[0] for row in load_rows(SDOF(1, 0, 4, rectangular_pulse(8, 1)))]
    ['Load', 'Laplace transform']
    """
    x, m, c, k = model.coordinate, model.mass, model.damping, model.stiffness
    pieces = decompose(model.forcing)
    tau = pieces.tau
    transform = sp.Integer(0)
    for start, piece in pieces.steps:
        transform += sp.exp(-start * s) * sp.laplace_transform(piece, tau, s, noconds=True)
    for at, size in pieces.impulses:
        transform += size * sp.exp(-at * s)
    transform = sp.simplify(transform)
    name = x.func.__name__
    upper = sp.Function(name.capitalize() if name.islower() else name + "_L")(s)
    x0 = sp.Symbol(f"{name}_0") if x0 is None else x0
    v0 = sp.Symbol("v_0") if v0 is None else v0
    load = sp.Function("F")(t)
    breaks = ", ".join(str(b) for b in pieces.breaks)
    rows = [("Load", sp.Eq(load, model.forcing, evaluate=False),
             Prose("The load switches at t = ", (breaks, breaks),
                   ": written with the unit step H(t − a), which is 1 from t = a on, and the "
                   "impulse δ(t − b)."), None),
            ("Laplace transform",
             sp.Eq(upper, (transform + m * (s * x0 + v0) + c * x0) / (m * s**2 + c * s + k),
                   evaluate=False),
             Prose("Transform the equation of motion with ", sp.Eq(sp.Symbol(f"{name}(0)"), x0),
                   " and ", sp.Eq(sp.Symbol(f"{name}'(0)"), v0), ": each switch at a brings the factor ",
                   sp.exp(-sp.Symbol("a") * s), " (the shift theorem), each impulse I at b the "
                   "term ", sp.Symbol("I") * sp.exp(-sp.Symbol("b") * s), "."), None)]
    return rows


# --- dry friction ---------------------------------------------------------------------

def coulomb_rows(model: CoulombDamped, x0, v0) -> list[tuple]:
    """The half-cycle derivation of :meth:`CoulombDamped.steps`, then the response up to the
    stop when the initial conditions decide the count of half cycles."""
    x = model.coordinate
    name = x.func.__name__
    F, k, m = sp.symbols("F k m", positive=True)
    start, v = sp.Symbol(f"{name}_i"), x.diff(t)
    prose = {
        "Equation of motion": Prose("Newton's second law with the spring and dry friction ",
                                    ("F = μN", r"F = \mu N"), ", which opposes the "
                                    "velocity ", v, "."),
        "Natural frequency": Prose("Friction does not change the frequency of a half cycle, ",
                                   sp.Eq(omega_n**2, k / m, evaluate=False), "."),
        "One half cycle": Prose("Moving from rest at ", sp.Gt(start, F / k, evaluate=False),
                                " toward 0, ", sp.Lt(v, 0, evaluate=False), " and ",
                                sp.Eq(m * x.diff(t, 2) + k * x, F, evaluate=False),
                                ": a cosine about the shifted center ", F / k, "."),
        "Decay per half cycle": Prose("After half a period, ", sp.pi / omega_n, ", the mass "
                                      "stops at ", 2 * F / k - start, ": the amplitude drops "
                                      "by ", 2 * F / k, "."),
        "Decay per cycle": Prose("Two half cycles: a linear, not exponential, decay of ",
                                 4 * F / k, " per cycle."),
        "Stop condition": Prose("The mass sticks where it comes to rest with ",
                                ("|k x| ≤ F", r"|k x| \le F"), ": the spring "
                                "cannot overcome the friction."),
    }
    loss = sp.Symbol(f"Delta_{name}")
    rows = []
    for title, relation, text, equation in model.steps():
        if title == "Decay per cycle":
            relation = sp.Eq(loss, relation.rhs, evaluate=False)
        rows.append((title, relation, prose.get(title) or Prose(text + "."), equation))
    try:
        response = model.free_response(x0, v0)
        stop, rest = model.stop_time(x0, v0), model.rest_position(x0, v0)
        count = len(model.half_cycles(x0, v0))
    except SymvibError:
        return rows                     # undecided by symbols: the half cycles stand
    rows += [
        ("Free response, half cycle by half cycle", response,
         Prose("From ", x, "(0) = ", x0, " and ", x.diff(t), "(0) = ", v0, f": {count} half "
               "cycles, each checked in its equation, the displacement and velocity "
               "continuous at every reversal."), None),
        ("Stop time", sp.Eq(sp.Symbol("t_s"), stop, evaluate=False),
         Prose("The mass comes to rest inside the dead band ", sp.Abs(x) <= model.dead_band,
               " and stays there."), None),
        ("Rest position", sp.Eq(sp.Symbol(f"{x.func.__name__}_s"), rest, evaluate=False),
         Prose("Where it stops: the spring force there is too small to overcome friction."),
         None),
    ]
    return rows


# --- hysteretic damping ---------------------------------------------------------------

def hysteretic_rows(model) -> list[tuple]:
    """The complex-stiffness equation, the steady state and the equivalent viscous damping.

    Examples
    --------
    >>> import sympy as sp
    >>> from symvib import SDOF
    >>> rows = hysteretic_rows(SDOF(1, 0, 400, 10 * sp.sin(20 * sp.Symbol("t", real=True)),
    ...                             loss_factor=sp.Rational(1, 20)))
    >>> [row[0] for row in rows]  # doctest: +NORMALIZE_WHITESPACE
    ['Equation of motion, hysteretic', 'Steady-state amplitude', 'Phase lag',
     'Equivalent viscous damping']
    """
    x, m, k, beta = model.coordinate, model.mass, model.stiffness, model.loss_factor
    state = model.steady_state()
    if len(state.components) != 1:
        raise UnsupportedForcingError(
            f"the hysteretic derivation takes one harmonic force, got {model.forcing}")
    component = state.components[0]
    F0, w = component.force_amplitude, component.frequency
    lhs = m * x.diff(t, 2) + k * (1 + sp.I * beta) * x
    X, phi, c_eq = sp.Symbol("X"), sp.Symbol("phi"), sp.Symbol("c_eq")
    F0_, k_, beta_ = sp.symbols("F_0 k beta", positive=True)
    printed = F0_ / (k_ * sp.sqrt((1 - r_symbol**2)**2 + beta_**2))
    ratio = w / sp.sqrt(k / m)
    require_zero(sp.simplify(printed.subs({F0_: F0, k_: k, beta_: beta, r_symbol: ratio})
                             - component.amplitude),
                 what="derivation step 'Steady-state amplitude'")
    lag = sp.atan2(beta_, 1 - r_symbol**2).subs({beta_: beta, r_symbol: ratio})
    require_zero(sp.simplify(sp.tan(lag) - sp.tan(component.phase)) if lag != component.phase
                 else 0, what="derivation step 'Phase lag'")
    given = [] if beta.free_symbols else [" with the loss factor ",
                                          sp.Eq(beta_, beta, evaluate=False)]
    return [
        ("Equation of motion, hysteretic", sp.Eq(lhs, model.forcing, evaluate=False),
         Prose("Structural damping dissipates an energy per cycle that does not depend on the "
               "frequency: for harmonic motion it acts as the complex stiffness ",
               ("k(1 + iβ)", r"k(1 + i\beta)"), *given, "."), None),
        ("Steady-state amplitude", sp.Eq(X, component.amplitude, evaluate=False),
         Prose("Substitute the harmonic motion: ", sp.Eq(X, printed, evaluate=False),
               " in the frequency ratio ", sp.Eq(r_symbol, omega / sp.Symbol("omega_n"),
                                                 evaluate=False), "."), None),
        ("Phase lag", sp.Eq(phi, component.phase, evaluate=False),
         Prose("The lag behind the force, ", sp.Eq(sp.tan(phi), beta_ / (1 - r_symbol**2),
                                                   evaluate=False),
               ", taken between 0 and π."), None),
        ("Equivalent viscous damping", sp.Eq(c_eq, beta * k / w, evaluate=False),
         Prose("The dashpot that dissipates the same energy per cycle, π β k X², at the "
               "driving frequency: ", sp.Eq(c_eq, beta_ * k_ / omega, evaluate=False), "."),
         None),
    ]
