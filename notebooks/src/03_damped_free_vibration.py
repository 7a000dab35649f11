# %% [markdown]
# # 3. Viscously damped free vibration: the three cases
#
# *Lesson 3 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)) (Eqs. 14–28,
# Figs. 3–6).*
#
# Every real system loses energy to friction and other resistances. The simplest model
# is **viscous damping**: a dashpot whose force is proportional to the velocity,
# Fd = cẋ (Eq. 14). Adding it to the spring–mass system of lesson 2 (Fig. 3) gives
# m ẍ + c ẋ + kx = F(t) (Eq. 15). With F(t) = 0 the motion is *free damped vibration*,
# and whether it oscillates at all depends on how large c is. This lesson derives the
# characteristic equation, critical damping, the damping ratio ζ and the response in each
# of the three cases.

# %%
%matplotlib inline
import matplotlib as mpl
import sympy as sp
from IPython.display import Math, display

import symvib
from symvib import (DampingCase, FreeBody, SDOF, check, coordinate, damper, omega_n, plots, s,
                    spring, t, weight, zeta)
from symvib.derivation import derive
from symvib import interactive
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80


# %% [markdown]
# ## The equation of motion (Fig. 3, Eqs. 14–16)
#
# The free body carries the weight, the spring and the dashpot force −cẋ. Measured from
# the static equilibrium the weight drops out as in lesson 2, leaving the homogeneous
# equation m ẍ + c ẋ + kx = 0 (Eq. 16).

# %%
m, c, k, g, Delta = sp.symbols("m c k g Delta", positive=True)
x = coordinate("x")
body = FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta), damper(c, x)])
show(body.equation_of_motion(), eq=15)
model = body.sdof()
model

# %% [markdown]
# ## The characteristic equation (Eqs. 17–19)
#
# Try x = e^{st} (Eq. 17). Substituted into Eq. 16 it gives (ms² + cs + k)e^{st} = 0,
# which holds at every t only if ms² + cs + k = 0 — the **characteristic equation**
# (Eq. 18). Its two roots are Eq. 19.

# %%
trial = sp.factor(model.homogeneous_lhs().subs(x, sp.exp(s * t)).doit())
show(sp.Eq(trial, 0), eq=18)
show(model.characteristic_equation(), eq=18)
s1, s2 = model.characteristic_roots()
show(sp.Eq(sp.Symbol("s_1"), s1), eq=19)
show(sp.Eq(sp.Symbol("s_2"), s2), eq=19)

# %% [markdown]
# The general solution is x = A e^{s₁t} + B e^{s₂t} (Eq. 20), that is
# x = e^{−(c/2m)t}(A e^{+√((c/2m)² − k/m) t} + B e^{−√((c/2m)² − k/m) t}) (Eq. 21). The
# first factor simply decays; what the bracket does depends on the sign of the radicand
# (c/2m)² − k/m.

# %%
A, B = sp.symbols("A B")
show(sp.Eq(x, A * sp.exp(s1 * t) + B * sp.exp(s2 * t)), eq=21)
radicand = (c / (2 * m)) ** 2 - k / m
radicand

# %% [markdown]
# ## Critical damping and the damping ratio (Eqs. 22–25)
#
# Between oscillation and no oscillation lies the damping at which the radicand vanishes,
# the **critical damping** c_c = 2mωn = 2√(km) (Eq. 22). Any damping is then measured by
# the **damping ratio** ζ = c/c_c (Eq. 23), and with c/(2m) = ζωn the roots become
# s₁,₂ = (−ζ ± √(ζ² − 1))ωn (Eq. 24). For ζ < 1 they are complex, and the motion
# oscillates at the **damped frequency** ωd = ωn√(1 − ζ²) (Eq. 25).

# %%
c_c = sp.Symbol("c_c", positive=True)
critical = sp.solve(sp.Eq(radicand, 0), c)
show(sp.Eq(c_c, critical[0]), eq=22)
print(critical[0] == model.critical_damping)
show(sp.Eq(zeta, model.damping_ratio), eq=23)
r1, r2 = model.characteristic_roots(form="zeta")
show(sp.Eq(sp.Symbol("s_{1,2}"), r1), eq=24)
underdamped = SDOF(1, sp.Rational(1, 2), 1)          # ζ = 1/4: complex roots
show(sp.Tuple(*underdamped.characteristic_roots(form="zeta")), eq=25)
show(sp.Eq(sp.Symbol("omega_d"), SDOF(1, 2 * zeta * omega_n, omega_n**2).damped_frequency), eq=25)

# %% [markdown]
# With symbols alone symvib cannot tell which case a model is in; it says so, and states
# the conditions, rather than guess.

# %%
for case, condition in model.case_conditions().items():
    if condition is not sp.false:         # a spring and a damper: never undamped
        display(Math(rf"\text{{{case.value}:}}\quad {sp.latex(condition)}"))
try:
    model.damping_case()
except symvib.IndeterminateCaseError as error:
    print(error)
print(model.damping_case({"m": 1, "c": 1, "k": 4}), model.damping_case({"m": 1, "c": 4, "k": 4}),
      model.damping_case({"m": 1, "c": 10, "k": 4}))

# %% [markdown]
# ## The three cases (Eqs. 26–28)
#
# Divide Eq. 16 by m and write it with ζ and ωn: ẍ + 2ζωn ẋ + ωn² x = 0. From x(0) = x₀
# at rest:
#
# * **ζ < 1, underdamped** (Fig. 4): x = X e^{−ζωn t} sin(√(1 − ζ²) ωn t + φ) — a
#   sinusoid of frequency ωd inside a decaying envelope (Eq. 26);
# * **ζ > 1, overdamped** (Fig. 5): two real, negative exponentials, no oscillation (Eq. 27);
# * **ζ = 1, critically damped** (Fig. 6): x = (A + Bt)e^{−ωn t} (Eq. 28).
#
# Each response is checked by substitution into the equation and the initial
# conditions; here it is also compared with SymPy's `dsolve`.

# %%
x0 = sp.Symbol("x_0", real=True)
textbook = SDOF(1, 2 * zeta * omega_n, omega_n**2)
show(textbook.standard_form(symbolic=True), eq=16)
show(textbook.free_response(x0, 0, case="underdamped", form="amplitude_phase"), eq=26)
show(textbook.free_response(x0, 0, case="underdamped"), eq=26)
show(textbook.free_response(x0, 0, case="overdamped"), eq=27)
show(textbook.free_response(x0, 0, case="critically damped"), eq=28)

# %%
for case in (DampingCase.UNDERDAMPED, DampingCase.CRITICALLY_DAMPED, DampingCase.OVERDAMPED):
    by_roots = textbook.free_response(x0, 0, case=case).rhs
    by_dsolve = textbook.free_response(x0, 0, case=case, method="dsolve").rhs
    print(f"{case.value:18s} characteristic roots == dsolve:",
          sp.simplify(by_roots - by_dsolve) == 0)

# %% [markdown]
# ## Figures 4, 5 and 6
#
# Time is nondimensional, ωn t, and every curve starts from x(0) = 1 at rest. The
# underdamped response stays inside its envelope ±X e^{−ζωn t}; the overdamped one creeps
# back without crossing zero; the critically damped one returns fastest without
# overshooting.

# %%
plots.underdamped(zeta=0.1)

# %%
plots.overdamped(zeta=2)

# %%
plots.critically_damped()

# %%
plots.damping_cases()

# %% [markdown]
# How fast the oscillation dies out is set by ζωn alone: the envelope falls to 1/e at
# ωn t = 1/ζ.

# %%
plots.envelope()

# %% [markdown]
# ## A numeric model, derived step by step
#
# With numbers the case is decided and `derive` goes straight to it: m = 1 kg,
# c = 1 N·s/m, k = 4 N/m from x(0) = 1 cm at rest is underdamped, ζ = 1/4.

# %%
derive(SDOF(1, 1, 4), x0=sp.Rational(1, 100), v0=0)

# %% [markdown]
# ## Try it: move ζ, x₀ and v₀
#
# The free response of ẍ + 2ζωn ẋ + ωn² x = 0, computed by symvib's evaluator of the
# all-case response (one formula for every ζ). Move ζ through 1 and watch the oscillation
# stop; give the mass a push v₀ and see the overdamped one overshoot once. Where no
# Python runs (a stored notebook) it is the figure at its starting values.

# %%
interactive.free_response(zeta=0.2)

# %% [markdown]
# ## Exercise
#
# A critically damped system (ζ = 1) is released from x(0) = x₀ at rest. Write x(t)
# (as `x(t) = ...`, with `x_0`, `omega_n` and `t`); the check compares functions of time.
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
exercise = Exercise("x(t) of a critically damped system released from x₀ at rest?",
                    textbook.free_response(x0, 0, case="critically damped"),
                    hint="Eq. 28: x = (A + B t) e^{−ωn t}; ẋ(0) = 0 fixes B.")
exercise

# %%
### BEGIN SOLUTION
answer = "x(t) = x_0*(1 + omega_n*t)*exp(-omega_n*t)"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* Eq. 28 with A = x₀ and, from ẋ(0) = 0, B = ωn x₀:
# x = x₀(1 + ωn t)e^{−ωn t}. A common mistake:

# %% solution
show(exercise.reference, eq=28)
exercise.check("x(t) = x_0*exp(-omega_n*t)")   # forgot the B t term
