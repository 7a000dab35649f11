# %% [markdown]
# # 10. Two degrees of freedom and the vibration absorber
#
# *Lesson 10 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)), beyond its
# single degree of freedom.*
#
# Two masses joined by springs need two coordinates, and Newton's law gives two coupled
# equations, M ẍ + C ẋ + K x = F(t) with mass, damping and stiffness *matrices*. Such a
# system has two natural frequencies, each with its **mode shape** — the ratio in which
# the masses move. Forced at a frequency, it can do something a single mass cannot: a
# small second mass tuned to the forcing holds the first one *still*. That is the
# **vibration absorber**, and Den Hartog's rule tunes its damping.

# %%
%matplotlib inline
import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from symvib import MDOF, FreeBody, System, coordinate, den_hartog, omega, spring, t
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80

# %% [markdown]
# ## Two masses, two coupled equations
#
# m₁ hangs on k₁ from the ground, and k₂ joins it to m₂. The spring k₂ stretches by
# x₁ − x₂ and acts on both masses, in opposite directions: it is listed once, and
# `System` puts it on both.

# %%
m1, m2, k1, k2 = sp.symbols("m_1 m_2 k_1 k_2", positive=True)
x1, x2 = coordinate("x_1"), coordinate("x_2")
chain = System([FreeBody(m1, x1, [spring(k1, x1), spring(k2, x1 - x2)]), FreeBody(m2, x2, [])])
for equation in chain.equations_of_motion():
    show(equation)
model = chain.mdof()
show(sp.Eq(sp.Symbol("M"), model.M, evaluate=False))
show(sp.Eq(sp.Symbol("K"), model.K, evaluate=False))

# %% [markdown]
# ## Natural frequencies and mode shapes
#
# Free vibration x = φ sin ωt needs det(K − ω²M) = 0, a quadratic in ω². With equal
# masses m and springs k the two roots are ω² = (3 ∓ √5)/2 · k/m: in the slow mode the
# masses swing together (the lower one 1.618 times as far), in the fast one against each
# other.

# %%
m, k = sp.symbols("m k", positive=True)
equal = MDOF(model.M.subs({m1: m, m2: m}), None, model.K.subs({k1: k, k2: k}))
slow, fast = equal.natural_frequencies()
show(sp.Eq(sp.Symbol("omega_1") ** 2, sp.radsimp(slow**2)))
show(sp.Eq(sp.Symbol("omega_2") ** 2, sp.radsimp(fast**2)))
shapes = equal.mode_shapes()
print("x2/x1 in each mode:", [sp.nsimplify(sp.radsimp(shapes[1, i] / shapes[0, i]))
                             for i in range(2)])

# %% [markdown]
# ## The undamped absorber
#
# A machine m on k is driven by F₀ sin ωt at its own natural frequency — resonance. Hang
# an absorber m_a on k_a from it, tuned so that k_a/m_a = k/m. The steady state of the main
# mass is then X₁ = 0 at ω = ωn: the absorber's spring pushes on the machine exactly
# against the force. The price: two new resonances, one on each side.

# %%
F0, m_a, k_a = sp.symbols("F_0 m_a k_a", positive=True)
absorber = MDOF([[m, 0], [0, m_a]], None, [[k + k_a, -k_a], [-k_a, k_a]],
                forcing=[F0 * sp.sin(omega * t), 0])
receptance = absorber.frf()[0, 0]
show(sp.Eq(sp.Symbol("X_1") / sp.Symbol("F_0"), sp.factor(receptance)))
tuned = receptance.subs(k_a, m_a * k / m)
print("X1 at omega = omega_n, tuned:", sp.simplify(tuned.subs(omega, sp.sqrt(k / m))))

# %% [markdown]
# ## Den Hartog's damped absorber
#
# Damping in the absorber lowers the two new peaks but spoils the zero. Every curve of
# |X₁| k/F₀, whatever the absorber's damping, passes through two fixed points; Den
# Hartog's optimum makes them equally high (tuning f = ω_a/ωn = 1/(1 + μ), μ = m_a/m) and
# the curve flat at them (ζ = √(3μ/(8(1 + μ)³))). `den_hartog` derives both.

# %%
tuning = den_hartog()
show(sp.Eq(sp.Symbol("f"), tuning.frequency_ratio))
show(sp.Eq(sp.Symbol("zeta"), tuning.damping_ratio))

# %% [markdown]
# The figure: the machine alone (μ = 0), with the undamped tuned absorber and with Den
# Hartog's optimal absorber, all for μ = 0.1, from the receptance of each model (g = ω/ωn,
# m = k = 1).

# %%
mu = 0.1
best = den_hartog(sp.Rational(1, 10))
f_opt, zeta_opt = float(best.frequency_ratio), float(best.damping_ratio)


def main_mass_amplitude(f_a, zeta_a, g):
    """|X1| k/F0 at g = ω/ωn, absorber μ m on μ f_a² k with c_a = 2 ζ_a μ m ωn (m = k = 1)."""
    c_a = 2 * zeta_a * mu
    absorbed = MDOF([[1, 0], [0, mu]], [[c_a, -c_a], [-c_a, c_a]],
                    [[1 + mu * f_a**2, -mu * f_a**2], [-mu * f_a**2, mu * f_a**2]])
    return np.abs(sp.lambdify(omega, absorbed.frf()[0, 0], "numpy")(g + 0j))


ratios = np.linspace(0.6, 1.4, 2000)
alone = 1 / np.abs(1 - ratios**2)
fig, ax = plt.subplots(figsize=(6.4, 3.6), layout="constrained")
ax.plot(ratios, alone, color="0.5", lw=1, label="machine alone")
ax.plot(ratios, main_mass_amplitude(1.0, 0.0, ratios), label="undamped absorber, f = 1")
ax.plot(ratios, main_mass_amplitude(f_opt, zeta_opt, ratios), lw=2,
        label=f"Den Hartog: f = {f_opt:.3f}, ζ = {zeta_opt:.3f}")
ax.set_ylim(0, 12)
ax.set_xlabel(r"$g = \omega/\omega_n$")
ax.set_ylabel(r"$|X_1|\, k / F_0$")
ax.set_title(r"A vibration absorber of mass ratio $\mu = 0.1$")
ax.grid(True, alpha=0.4)
ax.legend(loc="upper left", fontsize="small", frameon=False)
plt.show()
print(f"Den Hartog's peak: {main_mass_amplitude(f_opt, zeta_opt, ratios).max():.2f} "
      f"(√(1 + 2/μ) = {np.sqrt(1 + 2 / mu):.2f})")

# %% [markdown]
# ## Exercise
#
# For a mass ratio μ = m_a/m, what frequency ratio f = ω_a/ωn does Den Hartog's rule give
# the absorber? (Write it with `mu`.)
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
exercise = Exercise("Den Hartog's tuning f = ω_a/ωn for a mass ratio μ?",
                    tuning.frequency_ratio,
                    hint="The heavier the absorber, the lower it is tuned.")
exercise

# %%
### BEGIN SOLUTION
answer = "1/(1 + mu)"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* f = 1/(1 + μ): the equal-height condition on the two fixed points. A common
# mistake is to tune the absorber to the machine (f = 1), right only without damping:

# %% solution
exercise.check("1")
