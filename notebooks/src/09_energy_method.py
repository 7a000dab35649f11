# %% [markdown]
# # 9. The energy method: Lagrange's equation and Rayleigh's frequency
#
# *Lesson 9 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)) (Eqs. 7–10
# for the natural frequency it finds).*
#
# Drawing every force on a free body is one route to the equation of motion. The other
# needs only the energies: the kinetic energy T, the potential energy V and, for viscous
# damping, Rayleigh's dissipation function D. **Lagrange's equation**
#
# d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q + ∂D/∂q̇ = Q
#
# gives the same equation of motion as Newton's law, and for a conservative system
# **Rayleigh's method** — the largest kinetic energy equals the largest potential energy
# for q = A sin ωn t — gives ωn directly. It shines where the forces are awkward and the
# energies easy: a spring's own mass, a rolling body, a pendulum.

# %%
%matplotlib inline
import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from scipy.optimize import brentq

from symvib import EnergyModel, FreeBody, coordinate, damper, spring, t
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80

# %% [markdown]
# ## The spring–mass–damper from its energies
#
# T = ½ m ẋ², V = ½ k x², D = ½ c ẋ²: Lagrange's equation is m ẍ + c ẋ + k x = 0
# (Eq. 16), the equation lesson 3 drew from the free body.

# %%
m, c, k = sp.symbols("m c k", positive=True)
x = coordinate("x")
xd = x.diff(t)
energies = EnergyModel(m * xd**2 / 2, k * x**2 / 2, x, dissipation=c * xd**2 / 2)
show(energies.equation_of_motion(), eq=16)
newton = FreeBody(m, x, [spring(k, x), damper(c, x)]).sdof()
print("the same model as Newton's:", energies.sdof() == newton)

# %% [markdown]
# ## Rayleigh's method
#
# With x = A sin ωn t the kinetic energy is greatest, ½ m A² ωn², as the mass passes
# x = 0, and the potential energy greatest, ½ k A², at the extreme. Without damping no
# energy is lost, so the two are equal: ωn² = k/m (Eq. 7).

# %%
frictionless = EnergyModel(m * xd**2 / 2, k * x**2 / 2, x)
show(sp.Eq(sp.Symbol("omega_n"), frictionless.rayleigh_frequency()), eq=7)

# %% [markdown]
# ## A spring with its own mass: m + m_s/3
#
# A spring of mass m_s and length l moves with the mass: a point at a distance y from the
# fixed end moves, in Rayleigh's assumption, as (y/l) ẋ. Its kinetic energy is the
# integral over the spring, and symvib carries it out: the spring adds a third of its
# mass, ωn = √(k/(m + m_s/3)).

# %%
m_s, length, y = sp.symbols("m_s l y", positive=True)
kinetic = m * xd**2 / 2 + sp.Integral(m_s / length * (y / length * xd) ** 2 / 2, (y, 0, length))
massive = EnergyModel(kinetic, k * x**2 / 2, x)
show(sp.Eq(sp.Symbol("T"), kinetic))
show(sp.Eq(sp.Symbol("m_eff"), massive.effective_mass()))
rayleigh = massive.rayleigh_frequency()
show(sp.Eq(sp.Symbol("omega_n"), rayleigh))

# %% [markdown]
# How good is a third? The spring is really a rod with waves in it; its exact lowest
# frequency ω = β√(k/m_s) solves β tan β = m_s/m. The figure compares the exact value
# with Rayleigh's m + m_s/3 and with the massless spring: Rayleigh's estimate stays within
# 1 % of the exact one up to m_s = m, while ignoring the spring's mass is 16 % off there.

# %%
mass_ratios = np.linspace(1e-3, 2, 400)
exact = np.array([brentq(lambda b: b * np.tan(b) - mu, 1e-9, np.pi / 2 - 1e-12) / np.sqrt(mu)
                  for mu in mass_ratios])                    # ω / √(k/m)
estimate = 1 / np.sqrt(1 + mass_ratios / 3)
fig, ax = plt.subplots(figsize=(6.4, 3.4), layout="constrained")
ax.plot(mass_ratios, exact, label=r"exact: $\beta \tan\beta = m_s/m$", lw=2)
ax.plot(mass_ratios, estimate, "--", label=r"Rayleigh: $m + m_s/3$")
ax.plot(mass_ratios, np.ones_like(mass_ratios), ":", color="0.3", label="massless spring")
ax.set_xlabel(r"$m_s / m$")
ax.set_ylabel(r"$\omega_n / \sqrt{k/m}$")
ax.set_title("The spring's own mass")
ax.grid(True, alpha=0.4)
ax.legend(loc="lower left", frameon=False)
plt.show()
at_one = exact[np.argmin(abs(mass_ratios - 1))]
print(f"m_s = m: exact {at_one:.4f}, Rayleigh {1 / np.sqrt(4 / 3):.4f}, massless 1")

# %% [markdown]
# ## The pendulum by energy
#
# T = ½ m l² θ̇², V = m g l (1 − cos θ): the same equilibria as the free body of lesson 8,
# and after linearization V ≈ ½ m g l θ², so ωn = √(g/l).

# %%
g = sp.Symbol("g", positive=True)
theta = coordinate("theta", angular=True)
swing = EnergyModel(m * length**2 * theta.diff(t) ** 2 / 2,
                    m * g * length * (1 - sp.cos(theta)), theta)
show(swing.equation_of_motion())
print("equilibria:", swing.equilibria())
show(sp.Eq(sp.Symbol("V"), swing.linearized().potential))
show(sp.Eq(sp.Symbol("omega_n"), swing.rayleigh_frequency()), eq=7)

# %% [markdown]
# ## Exercise
#
# A solid cylinder of mass m and radius R rolls without slipping on a floor; a spring k
# holds its centre, which is at x. Its kinetic energy is that of the centre plus the
# spin: ½ m ẋ² + ½ (½ m R²)(ẋ/R)² = ¾ m ẋ². Write ωn (in terms of k and m).
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
rolling = EnergyModel(3 * m * xd**2 / 4, k * x**2 / 2, x)
exercise = Exercise("ωn of a solid cylinder rolling on a spring k?",
                    rolling.rayleigh_frequency(),
                    hint="Rayleigh: ¾ m A² ωn² = ½ k A².")
exercise

# %%
### BEGIN SOLUTION
answer = "sqrt(2*k/(3*m))"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* T_max = ¾ m A² ωn² = V_max = ½ k A², so ωn = √(2k/(3m)). A common mistake
# forgets the spin:

# %% solution
show(rolling.equation_of_motion())
exercise.check("sqrt(k/m)")
