# %% [markdown]
# # 5. Rotating unbalance and the worked example
#
# *Lesson 5 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)) (Eqs. 37–41,
# Figs. 10–11).*
#
# Unbalance in rotating machines is a common source of vibration. A machine of total
# mass M, constrained to move vertically on a spring k and a damper c, carries an
# eccentric mass m at eccentricity e turning at ω (Fig. 10). With x the displacement of
# the non-rotating mass M − m from the static equilibrium, the eccentric mass is at
# x + e sin ωt. This lesson derives the equation of motion from that free body, finds
# that it is the forced vibration of lesson 4 with F₀ = meω², and solves the lecture note's
# worked example: finding the damping factor from two amplitude readings (Fig. 11).

# %%
%matplotlib inline
import matplotlib as mpl
import sympy as sp

import symvib
from symvib import FreeBody, check, coordinate, damper, omega, plots, r, spring, t, zeta
from symvib import interactive
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80


# %% [markdown]
# ## The free body (Fig. 10, Eq. 37)
#
# Newton's law takes each mass with its own acceleration:
# (M − m) ẍ + m d²/dt²(x + e sin ωt) = −kx − cẋ. The eccentric mass is `attached` to the
# body at its own position; symvib differentiates it and collects the terms. The
# inertia of the eccentric mass moves to the right side as the exciting force meω² sin ωt
# (Eq. 37) — Eq. 29 with F₀ replaced by meω².

# %%
M, m, k, c, e = sp.symbols("M m k c e", positive=True)
x = coordinate("x")
body = FreeBody(M - m, x, [spring(k, x), damper(c, x)],
                attached=[(m, x + e * sp.sin(omega * t))])
show(body.equation_of_motion())
model = body.sdof()
model

# %% [markdown]
# ## The steady state (Eqs. 38–41)
#
# From lesson 4 with F₀ = meω² and the total mass M: the amplitude (Eq. 38) and phase
# (Eq. 39), and in r = ω/ωn and ζ (ωn = √(k/M), ζ = c/(2√(kM))) the nondimensional
# amplitude M X/(m e) (Eq. 40) and the same phase as Eq. 36 (Eq. 41).

# %%
steady = model.steady_state()
X, phi = sp.symbols("X phi", positive=True)
show(sp.Eq(X, steady.amplitude), eq=38)
show(sp.Eq(sp.tan(phi), c * omega / (k - M * omega**2)), eq=39)
show(sp.Eq(phi, steady.phase), eq=39)

# %%
nondimensional = model.nondimensional_steady_state()
show(sp.Eq(r, nondimensional.values[r]))
show(sp.Eq(zeta, nondimensional.values[zeta]))
ratio = sp.simplify(nondimensional.amplitude * M / (m * e))
show(sp.Eq(M * X / (m * e), ratio), eq=40)
print("Eq. 40 == symvib.unbalance_ratio:", sp.simplify(ratio - symvib.unbalance_ratio(r, zeta)) == 0)
show(sp.Eq(phi, nondimensional.phase), eq=41)

# %% [markdown]
# ## The unbalance curve
#
# At low speed the exciting force meω² is small and so is the amplitude. At r = 1,
# M X/(m e) = 1/(2ζ). Far above resonance the amplitude tends to me/M for every ζ: the
# machine's centre of mass then stays still while the machine moves opposite to the
# eccentric mass.

# %%
plots.unbalance()

# %%
z = sp.Symbol("zeta", positive=True)
print("at r = 1: ", symvib.unbalance_ratio(1, z))
print("r -> oo :", sp.limit(symvib.unbalance_ratio(r, z), r, sp.oo))
symvib.unbalance_peak(zeta)          # the true peak lies a little above r = 1

# %% [markdown]
# ## Try it: move ζ and r
#
# Eq. 40 at one ζ, with the running speed r = ω/ωn marked. Light damping gives a tall,
# narrow peak; at any ζ the curve tends to 1 far above resonance.

# %%
interactive.unbalance(zeta=0.1, r=1.0)

# %% [markdown]
# ## The worked example (Fig. 11)
#
# *A counter-rotating eccentric-weight exciter is used to produce the forced oscillation
# of a spring-supported mass. By varying the speed of rotation, a resonant amplitude of
# 0.60 cm was recorded. When the speed was increased considerably beyond the resonant
# frequency, the amplitude appeared to approach a fixed value of 0.08 cm. Determine the
# damping factor of the system.*
#
# The lecture note reads both numbers from Eq. 40: at resonance (taken at ω = ωn) the amplitude
# is X_res = (me/M)/(2ζ); far above it, X_high = me/M. Two equations, two unknowns.

# %%
X_res, X_high = sp.symbols("X_res X_high", positive=True)
equations = [sp.Eq(X_res, m * e / M * symvib.unbalance_ratio(1, z)),
             sp.Eq(X_high, m * e / M * sp.limit(symvib.unbalance_ratio(r, z), r, sp.oo))]
for equation in equations:
    show(equation, eq=40)
solution, = sp.solve(equations, [z, e], dict=True)
show(sp.Eq(zeta, solution[z]))
zeta_note = solution[z].subs({X_res: sp.Rational(60, 100), X_high: sp.Rational(8, 100)})
print(f"zeta = {zeta_note} = {float(zeta_note):.4f}")

# %% [markdown]
# `symvib.damping_ratio_from_unbalance` does the same from the two readings:

# %%
symvib.damping_ratio_from_unbalance(0.60, 0.08)

# %% [markdown]
# ### How much does the lecture note's shortcut matter?
#
# The largest amplitude of Eq. 40 is not at r = 1 but at r = 1/√(1 − 2ζ²), where it is
# 1/(2ζ√(1 − ζ²)). A resonant amplitude read at the true peak gives a slightly larger ζ.
# With `exact_peak=True` symvib solves that equation exactly and reports both readings:
# here the difference is about 0.2 % — the lecture note's reading is well within the accuracy of
# the measurement.

# %%
reading = symvib.damping_ratio_from_unbalance(0.60, 0.08, exact_peak=True)
reading

# %%
print(f"exact peak: zeta = {float(reading.zeta):.5f} at r = {float(reading.peak_ratio):.4f}; "
      f"lecture note: zeta = {float(reading.reading_at_resonance):.5f}; "
      f"change {100 * float(reading.relative_change):.2f} %")
plots.unbalance(zetas=[float(reading.zeta)], ratio=(0, 4))

# %% [markdown]
# ## Exercise
#
# The same exciter on another machine gives 1.5 mm at resonance and 0.25 mm far above
# it. What is ζ? (A number, or an expression of the two readings such as `0.5/3`.)
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
exercise = Exercise("ζ from 1.5 mm at resonance and 0.25 mm far above it?",
                    symvib.damping_ratio_from_unbalance(1.5, 0.25),
                    hint="Far above resonance M X/(m e) → 1; at resonance it is 1/(2ζ).")
exercise

# %%
### BEGIN SOLUTION
answer = "0.25/(2*1.5)"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* ζ = X_high/(2 X_res) = 0.25/3 = 1/12 ≈ 0.083. Decimals typed by the student
# are taken as the exact numbers they write. A common mistake:

# %% solution
exercise.check("1.5/(2*0.25)")     # the readings swapped
