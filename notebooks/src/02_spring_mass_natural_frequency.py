# %% [markdown]
# # 2. The spring–mass system: static equilibrium and natural frequency
#
# *Lesson 2 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)) (Eqs. 5–13, Fig. 2).*
#
# The basic vibration model is a mass, a massless spring and a damper. The spring obeys
# Hooke's law, F = kx with the stiffness k in N/m; the viscous damper, F = cẋ with c in
# N·s/m. This lesson takes the **undamped** system of Fig. 2: a mass m hanging on a
# spring, moving only vertically. One coordinate x describes its motion — it has **one
# degree of freedom** — and x is taken positive **downward**, so forces, velocities and
# accelerations are positive downward too.
#
# We write the free-body diagram as symvib data, let it apply Newton's second law, find
# the static equilibrium, and derive the natural frequency.

# %%
%matplotlib inline
import matplotlib as mpl
import sympy as sp

import symvib
from symvib import FreeBody, check, coordinate, omega_n, plots, spring, t, weight
from symvib.derivation import derive
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80


# %% [markdown]
# ## The free body (Fig. 2)
#
# Two forces act on the mass: its weight w = mg, downward, and the spring force. In the
# static equilibrium position the spring is already stretched by Δ, so at a displacement
# x below that position it is stretched by Δ + x and pulls up with k(Δ + x).
# `spring(k, x, offset=Δ)` is that force, −k(x + Δ).

# %%
m, k, g, Delta = sp.symbols("m k g Delta", positive=True)
x = coordinate("x")
body = FreeBody(m, x, [weight(m, g), spring(k, x, offset=Delta)])
for force in body.forces:
    show(sp.Eq(sp.Symbol(rf"F_\text{{{force.label}}}"), force.expr))

# %% [markdown]
# ## Newton's second law and the static equilibrium (Eqs. 5–6)
#
# Mass times acceleration equals the sum of the forces: m ẍ = w − k(Δ + x). At rest in
# the equilibrium position (x = 0, ẍ = 0) the spring force balances the weight,
# kΔ = w (Eq. 5), which fixes the static deflection Δ.

# %%
show(body.equation_of_motion(), eq=6)
equilibrium = body.static_equilibrium()
show(sp.Eq(Delta, equilibrium[Delta]), eq=5)

# %% [markdown]
# Measuring x from the static equilibrium position removes both the weight and the
# static spring force kΔ from the equation of motion: what is left is the spring force
# due to the displacement x alone (Eq. 6).

# %%
about = body.about_equilibrium()
show(about.equation_of_motion(), eq=6)
model = body.sdof()
model

# %% [markdown]
# ## Natural frequency (Eqs. 7–8)
#
# With ωn² = k/m (Eq. 7) the equation becomes ẍ + ωn² x = 0 (Eq. 8): a homogeneous
# second-order linear equation whose solutions are harmonic.

# %%
show(sp.Eq(omega_n, model.natural_frequency), eq=7)
show(model.standard_form(symbolic=True), eq=8)

# %% [markdown]
# ## The general solution and the initial conditions (Eqs. 9–10)
#
# The general solution has two constants, x = A sin ωn t + B cos ωn t (Eq. 9). SymPy's
# `dsolve` finds it; `checkodesol` confirms it.

# %%
A, B = sp.symbols("A B", real=True)
general = sp.dsolve(model.standard_form(symbolic=True), x)
C1, C2 = sorted(general.free_symbols - {t, omega_n}, key=str)
general = general.subs({C1: A, C2: B})
show(general, eq=9)
sp.checkodesol(model.standard_form(symbolic=True), general)

# %% [markdown]
# The constants follow from the initial displacement x(0) and velocity ẋ(0): B = x(0)
# and A = ẋ(0)/ωn (Eq. 10). symvib's free response is built from the characteristic
# roots and checked in the equation and in both initial conditions before it is returned.

# %%
x0, v0 = sp.symbols("x_0 v_0", real=True)
response = symvib.SDOF(1, 0, omega_n**2).free_response(x0, v0)
show(response, eq=10)
show(model.free_response(x0, v0))

# %% [markdown]
# ## Natural period and frequency (Eqs. 11–13)
#
# One oscillation takes ωn τn = 2π, so τn = 2π√(m/k) (Eq. 11) and fn = (1/2π)√(k/m)
# (Eq. 12). With k = w/Δ = mg/Δ from Eq. 5 the natural frequency depends only on the
# static deflection: fn = (1/2π)√(g/Δ) (Eq. 13). Both depend only on the mass and the
# stiffness — properties of the system, not of how it was set moving.

# %%
tau_n, f_n = sp.symbols("tau_n f_n", positive=True)
show(sp.Eq(tau_n, model.period), eq=11)
show(sp.Eq(f_n, model.natural_frequency_hz), eq=12)
k_from_deflection = sp.solve(sp.Eq(Delta, equilibrium[Delta]), k)[0]
f_deflection = sp.simplify(model.natural_frequency_hz.subs(k, k_from_deflection))
show(sp.Eq(f_n, f_deflection), eq=13)
f_deflection == symvib.natural_frequency_from_deflection(Delta)

# %% [markdown]
# In numbers: a machine that sags Δ = 5 mm on its mounts vibrates freely at about 7 Hz,
# whatever its mass.

# %%
fn_value = symvib.natural_frequency_from_deflection(sp.Rational(5, 1000), g=sp.Float(9.81))
print(f"f_n = {float(fn_value):.2f} Hz, period {1000 / float(fn_value):.0f} ms")

# %% [markdown]
# The motion of Eq. 10 from x(0) at rest: a harmonic oscillation that never decays
# (ζ = 0 in the figures of the next lesson). Time is in units of 1/ωn.

# %%
plots.damping_cases(zetas=[0])

# %% [markdown]
# ## The whole derivation
#
# `derive` performs every step above in order, each checked, with its justification and
# the lecture note's equation number (docs/theory.md).

# %%
derivation = derive(body, x0=x0, v0=v0)
derivation

# %% [markdown]
# ## Exercise
#
# A spring scale stretches by Δ under its load. Write its natural frequency fn in hertz in
# terms of Δ and g (names in your answer, `g` and `Delta`, take the reference's symbols).
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
exercise = Exercise("The natural frequency fn (Hz) of a spring scale that stretches by Δ?",
                    symvib.natural_frequency_from_deflection(Delta),
                    hint="k Δ = m g at rest (Eq. 5), and fn = ωn/(2π).")
exercise

# %%
### BEGIN SOLUTION
answer = "sqrt(g/Delta)/(2*pi)"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* Eq. 13, fn = √(g/Δ)/(2π). A common mistake:

# %% solution
show(sp.Eq(f_n, exercise.reference), eq=13)
exercise.check("sqrt(Delta/g)/(2*pi)")      # upside down
