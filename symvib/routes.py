"""The derivation's steps beyond the lecture note's linear, harmonically forced model.

Each function returns rows ``(title, relation, prose, equation)`` that
:func:`symvib.derive` turns into numbered steps: the equivalent stiffness of a
spring that is a structural element, the linearization of a body about an
equilibrium, the Laplace route for pulses and impulses, the half cycles of dry
friction and the steady state of hysteretic damping. Every relation is
verified before it is returned.
"""

from __future__ import annotations

import sympy as sp

from ._verify import require_zero
from .body import FreeBody
from .errors import SymvibError
from .equivalent import ELEMENTS
from .forces import Spring, TorsionalSpring
from .friction import CoulombDamped
from .latex import Prose
from .loads import decompose
from .symbols import omega, s, t
from .symbols import r as r_symbol

__all__ = ["Chain", "equivalent_rows", "linearization_rows", "load_rows", "coulomb_rows",
           "hysteretic_rows"]


# --- equivalent stiffness -------------------------------------------------------------

class Chain(sp.Basic):
    """Equal expressions ``a = b = c``, printed so; SymPy's ``Eq`` holds two sides only
    (and ``Eq(expr, Eq(...))`` evaluates to False).

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> print(Chain(a, 2 * b / 2, b + 0))
    a = b
    >>> sp.latex(Chain(a, 1 / (1 / b)))
    'a = b'
    """

    def __new__(cls, *parts):
        shown = [sp.sympify(parts[0])]
        for part in map(sp.sympify, parts[1:]):
            if part != shown[-1]:
                shown.append(part)
        return super().__new__(cls, *shown)

    @property
    def lhs(self) -> sp.Basic:
        return self.args[0]

    @property
    def rhs(self) -> sp.Basic:
        return self.args[-1]

    def _latex(self, printer) -> str:
        return " = ".join(printer._print(part) for part in self.args)

    def _sympystr(self, printer) -> str:
        return " = ".join(printer._print(part) for part in self.args)

    def _pretty(self, printer):
        from sympy.printing.pretty.stringpict import prettyForm
        form = printer._print(self.args[0])
        for part in self.args[1:]:
            form = prettyForm(*form.right(" = ", printer._print(part)))
        return form


_chain = Chain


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
    >>> print(relation)
    k_eq = 1/(1/k_2 + 1/k_1) = k_1*k_2/(k_1 + k_2)
    """
    springs = [f for f in body.forces if isinstance(f, Spring) and f.equivalent is not None]
    rows = []
    for index, force in enumerate(springs, 1):
        record = force.equivalent
        require_zero(sp.simplify(record.definition - record.formula),
                     what="derivation step 'Equivalent stiffness'")
        require_zero(record.value - force.stiffness, what="derivation step 'Equivalent stiffness'")
        torsional = isinstance(force, TorsionalSpring)
        name = ("k_t,eq" if torsional else "k_eq") + (str(index) if len(springs) > 1 else "")
        k_eq = sp.Symbol(name)
        relation = _chain(k_eq, record.definition, record.formula, record.value)
        parts = [f"{ELEMENTS[record.name][1]} (symvib.stiffness.{record.name})"]
        if record.values:
            parts += [", with "]
            for i, (symbol, value) in enumerate(record.values):
                parts += [", " if i else "", sp.Eq(symbol, value, evaluate=False)]
        parts.append(f"; the {force.label} of the free body has this "
                     f"{'torsional ' if torsional else ''}stiffness.")
        title = "Equivalent stiffness" + (f", {force.label}" if len(springs) > 1 else "")
        rows.append((title, relation, Prose(*parts), None))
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
    rows.append(("Equilibria", sp.Tuple(*(sp.Eq(x_e, p, evaluate=False) for p in found)),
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
        rows.append((f"Linearized {before.label}",
                     _chain(written, shifted.xreplace({x_e: about}), after.expr + sp.O(plain**2)),
                     Prose("Measure ", x, " from the equilibrium ", sp.Eq(x_e, about,
                                                                          evaluate=False),
                           " and keep the first-order term of the Taylor expansion: small "
                           "motions about the equilibrium."), None))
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
    rows = [(title, relation, Prose((text[0].upper() if text[0].isascii() else text[0])
                                    + text[1:] + "."), equation)
            for title, relation, text, equation in model.steps()]
    try:
        response = model.free_response(x0, v0)
        stop, rest = model.stop_time(x0, v0), model.rest_position(x0, v0)
        count = len(model.half_cycles(x0, v0))
    except SymvibError:
        return rows                     # undecided by symbols: the half cycles stand
    x = model.coordinate
    rows += [
        ("Free response, half cycle by half cycle", response,
         Prose(f"From ", x, f"(0) = ", x0, " and ", x.diff(t), "(0) = ", v0, f": {count} half "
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
    component = state.components[0] if hasattr(state, "components") else state
    w = component.frequency if hasattr(component, "frequency") else omega
    lhs = m * x.diff(t, 2) + k * (1 + sp.I * beta) * x
    X, phi = sp.Symbol("X"), sp.Symbol("phi")
    printed = sp.Symbol("F_0") / (k * sp.sqrt((1 - r_symbol**2)**2 + beta**2))
    c_eq = sp.Symbol("c_eq")
    return [
        ("Equation of motion, hysteretic", sp.Eq(lhs, model.forcing, evaluate=False),
         Prose("Structural damping dissipates the same energy per cycle at every frequency: "
               "the complex stiffness k(1 + iβ) with the loss factor ", sp.Eq(
                   sp.Symbol("beta"), beta, evaluate=False), ", for harmonic motion only."),
         None),
        ("Steady-state amplitude", sp.Eq(X, state.amplitude, evaluate=False),
         Prose("With the force amplitude F₀, ", sp.Eq(X, printed, evaluate=False),
               ", r the frequency ratio."), None),
        ("Phase lag", sp.Eq(phi, state.phase, evaluate=False),
         Prose("tan φ = β/(1 − r²), independent of the damping's frequency."), None),
        ("Equivalent viscous damping", sp.Eq(c_eq, beta * k / w, evaluate=False),
         Prose("The dashpot that dissipates the same energy π β k X² per cycle at the "
               "driving frequency, ", sp.Eq(c_eq, sp.Symbol("beta") * sp.Symbol("k") / omega,
                                           evaluate=False), "."), None),
    ]
