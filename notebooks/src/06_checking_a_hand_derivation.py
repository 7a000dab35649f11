# %% [markdown]
# # 6. Checking a hand derivation
#
# *Lesson 6 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)).*
#
# The earlier lessons let symvib derive; this one turns it round. A student derives a
# result by hand, and symvib says whether it is right, how it decided, and — when it is
# not — where the mistake probably is. `symvib.check(candidate, reference)` judges one
# answer; `symvib.check_steps(steps)` walks through a derivation and finds the **first
# step that does not follow from the one before**.
#
# How a check decides: first exactly, by simplifying the difference under the symbols'
# assumptions (a symbol the student did not declare is a positive physical parameter);
# when that does not settle it, at random points of the physical domain, evaluated to 40
# digits. A wrong answer comes with a counterexample and, where one can be found, the
# kind of mistake: a sign, a factor 2, a missing term, sin for cos, ωn for ωd, the
# quadrant of a phase, an initial condition.

# %%
import math

import sympy as sp
from IPython.display import display

from symvib import SDOF, check, check_steps, models, omega_n, zeta
from symvib.interactive import Exercise, show


# %% [markdown]
# ## One answer, four ways to write it
#
# The reference is the natural frequency of the lecture note's damped system, ωn = √(k/m)
# (Eq. 7). A student may type it as plain text, as LaTeX, build it in SymPy, or write a
# Python function; names in the answer take the reference's symbols.

# %%
model = models.damped().sdof()
reference = model.natural_frequency
show(sp.Eq(omega_n, reference), eq=7)

# %%
display(check("sqrt(k/m)", reference))
display(check(r"\sqrt{\frac{k}{m}}", reference))
k, m = sp.symbols("k m", positive=True)
display(check(sp.sqrt(k) / sp.sqrt(m), reference))


def natural_frequency(k, m):
    return math.sqrt(k / m)


check(natural_frequency, reference)

# %% [markdown]
# The reference can also be named: a model and the quantity wanted of it.

# %%
verdict = check("c/(2*sqrt(k*m))", models.damped(), quantity="damping_ratio")
print(verdict.headline())

# %% [markdown]
# ## Typical mistakes and what symvib says about them
#
# **The quadrant of the phase.** tan⁻¹ gives the principal value, between −90° and 90°;
# the phase lag of Eq. 32 runs from 0 to 180°.

# %%
verdict = check("atan(c*omega/(k - m*omega^2))", models.forced(),
                quantity="steady_state_phase")
print(verdict.diagnosis)
print(verdict.explanation)
verdict

# %% [markdown]
# **ωn for ωd.** The underdamped response oscillates at the damped frequency
# ωd = ωn√(1 − ζ²) (Eqs. 25–26). An answer written with ωn also fails the equation of
# motion, and the check says so.

# %%
textbook = SDOF(1, 2 * zeta * omega_n, omega_n**2)
verdict = check(
    "x(t) = exp(-zeta*omega_n*t)*(x_0*cos(omega_n*t) + zeta*x_0/sqrt(1 - zeta^2)*sin(omega_n*t))",
    textbook, quantity="free_response", x0="x_0", v0=0, case="underdamped", timeout=30)
print(verdict.diagnosis)
print(verdict.explanation)
print(verdict.counterexample)

# %% [markdown]
# ## A derivation, step by step
#
# A student makes the steady-state amplitude nondimensional (Eqs. 31 → 33 → 35): divide
# numerator and denominator by k, then write mω²/k = r² and cω/k = 2ζr. Each step is
# checked against the step before it. ζ = c/(2√(km)) is known to the checker; here the
# frequency ratio is given too, r = ω√(m/k).

# %%
definitions = {"r": "omega*sqrt(m/k)"}
correct = [
    "X = F_0/sqrt((k - m*omega^2)^2 + (c*omega)^2)",                # Eq. 31
    "X = (F_0/k)/sqrt((1 - m*omega^2/k)^2 + (c*omega/k)^2)",        # Eq. 33
    "X*k/F_0 = 1/sqrt((1 - r^2)^2 + (2*zeta*r)^2)",                 # Eq. 35
]
result = check_steps(correct, definitions=definitions)
print(result.follows)
result

# %% [markdown]
# Now the same derivation with a slip: in the second step the student divides (cω)² by
# k only in the first term under the root. The third step happens to be right again,
# but the derivation is broken at step 2, and that is where symvib points.

# %%
slipped = [
    "X = F_0/sqrt((k - m*omega^2)^2 + (c*omega)^2)",
    "X = (F_0/k)/sqrt((1 - m*omega^2/k)^2 + (c*omega)^2)",          # forgot /k
    "X*k/F_0 = 1/sqrt((1 - r^2)^2 + (2*zeta*r)^2)",
]
result = check_steps(slipped, definitions=definitions)
print("first wrong step:", result.index + 1)
print(result.explanation)
result

# %% [markdown]
# Relations are compared as relations: an equation multiplied through by a nonzero
# factor, or rearranged, still follows. Here the critical damping of Eq. 22, from the
# vanishing radicand of Eq. 19.

# %%
check_steps(["(c/(2*m))^2 - k/m = 0",
             "c^2 = 4*m*k",
             "c = 2*sqrt(k*m)"])

# %% [markdown]
# ## Exercise
#
# A student works out the damping ratio ζ = c/c_c of the damped spring–mass system by
# hand, in a hurry:
#
# 1. (c_c/2m)² = k/m  (the radicand of Eq. 19 vanishes)
# 2. c_c = √(km)
# 3. ζ = c/√(km)
#
# Find the wrong step with `check_steps`, then write the right ζ in terms of c, k and m,
# and its value for m = 2 kg, k = 50 N/m, c = 4 N·s/m.
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
result = check_steps(["(c_c/(2*m))^2 = k/m",
                      "c_c = sqrt(k*m)",
                      "zeta = c/sqrt(k*m)"])
print("first wrong step:", result.index + 1)
print(result.explanation)

# %%
exercise = Exercise("ζ = c/c_c in terms of c, k and m?", model.damping_ratio,
                    hint="c_c = 2m ωn (Eq. 22).")
exercise

# %%
### BEGIN SOLUTION
answer = "c/(2*sqrt(k*m))"
### END SOLUTION
exercise.check(answer)

# %%
numeric = Exercise("ζ for m = 2 kg, k = 50 N/m, c = 4 N·s/m?", SDOF(2, 4, 50).damping_ratio)
numeric

# %%
### BEGIN SOLUTION
answer = "4/20"
### END SOLUTION
numeric.check(answer)

# %% [markdown] solution
# *Answer.* Step 2: the square root of (c_c/2m)² = k/m is c_c = 2m√(k/m) = 2√(km)
# (Eq. 22), so ζ = c/(2√(km)) (Eq. 23) — here 4/20 = 0.2, not 0.4. The student's step 3,
# checked:

# %% solution
show(sp.Eq(zeta, model.damping_ratio), eq=23)
show(sp.Eq(sp.Symbol("c_c"), SDOF(2, 4, 50).critical_damping), eq=22)
exercise.check("c/sqrt(k*m)")
