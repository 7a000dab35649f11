# %% [markdown]
# # 4. Forced harmonic vibration and resonance
#
# *Lesson 4 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)) (Eqs. 29–36,
# Figs. 7–9).*
#
# Harmonic excitation is common in engineering — rotating machinery is the classic
# source — and understanding it is the key to more general excitation. Here the damped
# spring–mass system is driven by a force F₀ sin ωt (Fig. 7): m ẍ + c ẋ + kx = F₀ sin ωt
# (Eq. 29). Its solution has two parts: the **complementary function**, a damped free
# vibration that dies out, and the **particular integral**, a **steady-state**
# oscillation at the forcing frequency ω. This lesson derives the steady-state amplitude
# and phase, writes them in the frequency ratio r = ω/ωn and the damping ratio ζ, and
# shows what happens at **resonance**, ω = ωn.

# %%
%matplotlib inline
import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import display

import symvib
from symvib import (FreeBody, SDOF, check, coordinate, damper, harmonic_force, omega, plots,
                    r, spring, t, zeta)
from symvib import interactive
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80


# %% [markdown]
# ## The equation of motion (Fig. 7, Eq. 29)

# %%
m, c, k, F0 = sp.symbols("m c k F_0", positive=True)
x = coordinate("x")
body = FreeBody(m, x, [spring(k, x), damper(c, x), harmonic_force(F0, omega)])
show(body.equation_of_motion(), eq=29)
model = body.sdof()
model

# %% [markdown]
# ## The steady state (Eqs. 30–32)
#
# Assume x = X sin(ωt − φ) (Eq. 30): X is the amplitude and φ the phase by which the
# displacement lags the force. Substituting into Eq. 29 — or reading the vector diagram
# of Fig. 8, where the spring, damping and inertia forces are 90° apart — gives the
# amplitude (Eq. 31) and the phase (Eq. 32). The phase runs from 0 through 90° at
# resonance to 180°, so symvib writes it with the two-argument arctangent, never the
# principal value of tan⁻¹.

# %%
steady = model.steady_state()
steady

# %%
X, phi = sp.symbols("X phi", positive=True)
show(sp.Eq(x, X * sp.sin(omega * t - phi)), eq=30)
show(sp.Eq(X, steady.amplitude), eq=31)
show(sp.Eq(phi, steady.phase), eq=32)
# substituted back into Eq. 29, nothing is left over:
residual = model.homogeneous_lhs().subs(x, steady.expression).doit() - model.forcing
sp.simplify(sp.expand_trig(residual))

# %% [markdown]
# ## Nondimensional form (Eqs. 33–36)
#
# Dividing numerator and denominator by k (Eqs. 33–34), and writing ωn = √(k/m),
# c_c = 2mωn, ζ = c/c_c and cω/k = 2ζ(ω/ωn), the amplitude and phase depend only on the
# frequency ratio r = ω/ωn and the damping ratio ζ (Eqs. 35–36). X k/F₀ is the
# **magnification factor**: how many times the static deflection F₀/k the amplitude is.
# (symvib writes 1 − r² as (1 − r)(1 + r), which is exact in floating point near r = 1.)

# %%
eq33 = (F0 / k) / sp.sqrt((1 - m * omega**2 / k) ** 2 + (c * omega / k) ** 2)
show(sp.Eq(X, eq33), eq=33)
print("Eq. 33 == Eq. 31:", sp.simplify(eq33 - steady.amplitude) == 0)
show(sp.Eq(sp.tan(phi), (c * omega / k) / (1 - m * omega**2 / k)), eq=34)
nondimensional = model.nondimensional_steady_state()
show(sp.Eq(r, nondimensional.values[r]))
show(sp.Eq(zeta, nondimensional.values[zeta]), eq=23)
show(sp.Eq(X * k / F0, symvib.magnification_factor(r, zeta)), eq=35)
show(sp.Eq(phi, symvib.phase_angle(r, zeta)), eq=36)
print("Eq. 35 gives back Eq. 31:",
      sp.simplify(nondimensional.amplitude.subs(nondimensional.values) - steady.amplitude) == 0)

# %% [markdown]
# ## Fig. 9 and resonance
#
# The curves of Eqs. 35 and 36 for several ζ. At r = 0 the amplitude is the static
# deflection (X k/F₀ = 1) and the force and displacement are in phase; far above
# resonance the amplitude falls to zero and the displacement is opposite to the force
# (φ → 180°). At r = 1 the phase is exactly 90° and X k/F₀ = 1/(2ζ) for every ζ:
# damping alone limits the amplitude at resonance.

# %%
plots.magnification()

# %%
z = sp.Symbol("zeta", positive=True)
print("at r = 0:", symvib.magnification_factor(0, z), "  phase", symvib.phase_angle(0, z))
print("at r = 1:", symvib.magnification_factor(1, z), "  phase", symvib.phase_angle(1, z))
print("r -> oo :", sp.limit(symvib.magnification_factor(r, z), r, sp.oo))
far = symvib.phase_angle(50, sp.Rational(1, 10))
print(f"at r = 50, zeta = 0.1: phase {float(sp.deg(far)):.2f} degrees")

# %% [markdown]
# The true peak of the magnification factor lies a little *below* r = 1, at
# r = √(1 − 2ζ²), with the height 1/(2ζ√(1 − ζ²)); curves with ζ ≥ 1/√2 have no peak at
# all.

# %%
peak = symvib.magnification_peak(zeta)
peak

# %%
tenth = symvib.magnification_peak(sp.Rational(1, 10))
print(f"zeta = 0.1: peak at r = {float(tenth.ratio):.4f}, height {float(tenth.value):.4f} "
      f"(1/(2 zeta) = {1 / (2 * 0.1):.4f})")

# %% [markdown]
# ## Transient plus steady state
#
# The total response adds the free vibration needed to meet the initial conditions.
# Driven from rest just below resonance (r = 0.9), the free vibration at ωn and the
# steady state at ω drift in and out of phase: the two add, then cancel, once every
# **beat period** 2π/(ωn − ω) = 2π/0.1 ≈ 63 in ωn t. Without damping (top) the beats go
# on for ever, inside the envelope √(1 + r² − 2r cos((1 − r)ωn t))/(1 − r²); with light
# damping (ζ = 0.01, bottom) the free part decays like e^{−ζωn t} and the beats fade into
# the steady state.

# %%
forcing = sp.sin(sp.Rational(9, 10) * t)
undamped = SDOF(1, 0, 1, forcing).response(0, 0)
damped = SDOF(1, sp.Rational(1, 50), 1, forcing)
show(undamped)
times = np.linspace(0, 200, 2000)
ratio = 0.9
beat_envelope = np.sqrt(1 + ratio**2 - 2 * ratio * np.cos((1 - ratio) * times)) / (1 - ratio**2)
fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 4.6), sharex=True, layout="constrained")
top.plot(times, symvib.evaluator(undamped, [t])(times), lw=0.8, label="total response")
top.plot(times, beat_envelope, "--", color="C3", lw=1.2, label="beat envelope")
top.plot(times, -beat_envelope, "--", color="C3", lw=1.2)
top.set_title(r"Beats: forced from rest, $\omega/\omega_n = 0.9$, $\zeta = 0$")
bottom.plot(times, symvib.evaluator(damped.response(0, 0), [t])(times), lw=0.8,
            label="total response")
bottom.plot(times, symvib.evaluator(damped.steady_state().expression, [t])(times), "--",
            color="0.3", lw=1.2, label="steady state")
bottom.set_title(r"$\zeta = 0.01$: the beats fade into the steady state")
bottom.set_xlabel(r"$\omega_n t$")
for ax in (top, bottom):
    ax.set_ylabel(r"$x\, k/F_0$")
    ax.set_ylim(-12, 17)
    ax.grid(True, alpha=0.4)
    ax.legend(loc="upper center", ncols=2, fontsize="small", frameon=False)
plt.show()

# %% [markdown]
# Without damping, forcing at exactly ω = ωn has no steady state: the amplitude grows
# linearly in time. symvib returns that secular solution rather than dividing by zero.

# %%
omega_n_value = sp.sqrt(k / m)
show(SDOF(m, 0, k, F0 * sp.sin(omega_n_value * t)).response(0, 0))

# %% [markdown]
# ## Try it: move ζ and r in Fig. 9
#
# The magnification factor (Eq. 35) and the phase (Eq. 36) at one ζ, with the operating
# point at r = ω/ωn marked and read out. Lower ζ and the peak near r = 1 grows like
# 1/(2ζ); the phase passes 90° at r = 1 whatever ζ is.

# %%
interactive.magnification(zeta=0.1)

# %% [markdown]
# ## Isolation: the transmissibility
#
# A machine on a base that moves as y = Y sin ωt moves as X sin(ωt − ψ) with
# X/Y = √(1 + (2ζr)²)/√((1 − r²)² + (2ζr)²) (`symvib.displacement_transmissibility`).
# Every curve passes through X/Y = 1 at r = √2 (dashed): isolation needs r > √2, and
# there *more* damping transmits *more*.

# %%
show(sp.Eq(sp.Symbol("X") / sp.Symbol("Y"), symvib.displacement_transmissibility(r, zeta)))
interactive.transmissibility(zeta=0.1, r=2.0)

# %% [markdown]
# ## Exercise
#
# What is the magnification factor X k/F₀ at resonance, ω = ωn? (Write it with `zeta`.)
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
exercise = Exercise("The magnification factor X k/F₀ at resonance, ω = ωn?",
                    symvib.magnification_factor(1, zeta),
                    hint="Put r = 1 in Eq. 35.")
exercise

# %%
### BEGIN SOLUTION
answer = "1/(2*zeta)"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* At r = 1 the first term under the root of Eq. 35 vanishes, leaving
# 1/√((2ζ)²) = 1/(2ζ). A common mistake:

# %% solution
show(sp.Eq(X * k / F0, exercise.reference), eq=35)
exercise.check("1/zeta")            # lost the factor 2 of 2ζr
