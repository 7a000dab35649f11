# %% [markdown]
# # 8. The pendulum: equilibria, linearization and stability
#
# *Lesson 8 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)) (Eqs. 7–10
# for the linear model it leads to).*
#
# The lecture note's spring–mass system is linear from the start. Most real systems are
# not: a pendulum's restoring moment is −m g l sin θ. Its small oscillations are still
# those of lesson 2, once the equation of motion is **linearized** about an equilibrium:
# every force is replaced by its first-order Taylor expansion there. About the hanging
# position that gives a stable oscillator with ωn = √(g/l); about the inverted position a
# *negative* stiffness — an unstable model whose free response grows.

# %%
%matplotlib inline
import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

import symvib
from symvib import FreeBody, Stability, coordinate, t, torsional_spring
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80

# %% [markdown]
# ## The equation of motion and the equilibria
#
# A point mass m on a massless rod of length l, turned by θ from the downward vertical.
# About the pivot its mass moment of inertia is J = m l², and the weight's moment is
# −m g l sin θ. Newton's second law for rotation, J θ̈ = ΣM, is nonlinear in θ. At rest
# (θ̈ = θ̇ = 0) the moment vanishes at θ = 0 (hanging) and θ = π (inverted).

# %%
m, g, l = sp.symbols("m g l", positive=True)
theta = coordinate("theta", angular=True)
pendulum = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta)])
show(pendulum.equation_of_motion())
pendulum.equilibria()

# %% [markdown]
# ## Linearized about the hanging position
#
# sin θ ≈ θ near θ = 0, so J θ̈ = −m g l θ: the model of lesson 2 with the stiffness
# k = m g l and the mass J = m l², and ωn = √(k/J) = √(g/l) (Eq. 7). Without damping it is
# *marginally* stable: it oscillates for ever without growing.

# %%
hanging = pendulum.linearized()
show(hanging.equation_of_motion())
small = hanging.sdof()
show(sp.Eq(symvib.omega_n, small.natural_frequency), eq=7)
print(small.stability())

# %% [markdown]
# ## Linearized about the inverted position
#
# Measured from θ = π, sin(π + φ) ≈ −φ: the moment *pushes away* from the equilibrium,
# a negative stiffness −m g l. symvib accepts the model and says it is unstable; its free
# response from a small tilt θ₀ grows like cosh(√(g/l) t).

# %%
inverted = pendulum.linearized(about=sp.pi)
show(inverted.equation_of_motion())
upside_down = inverted.sdof()
print(upside_down.stability())
theta_0 = sp.Symbol("theta_0", positive=True)
show(upside_down.free_response(theta_0, 0))

# %% [markdown]
# ## How far does the linear model hold?
#
# The linear model's period does not depend on the amplitude; the pendulum's does. Below,
# the nonlinear equation integrated numerically (scipy's `solve_ivp`) against the
# linearized response θ₀ cos(ωn t) (the same curve of θ/θ₀ at every amplitude), for a
# small and a large swing, with g/l = 1. At 10° the two lie on top of each other; at 120°
# the pendulum lags well behind. The inverted
# model's response (right) leaves any small neighbourhood of θ = π.

# %%
linear = symvib.evaluator(small.free_response(theta_0, 0).subs({g: 1, l: 1}), [t, theta_0])
times = np.linspace(0, 20, 2000)
fig, (left, right) = plt.subplots(1, 2, figsize=(9.6, 3.4), layout="constrained")
for degrees, color in ((10, "C0"), (120, "C3")):
    amplitude = np.radians(degrees)
    swing = solve_ivp(lambda _, y: [y[1], -np.sin(y[0])], (0, 20), [amplitude, 0],
                      t_eval=times, rtol=1e-10, atol=1e-12)
    left.plot(times, swing.y[0] / amplitude, color=color, lw=1.8, label=f"nonlinear, {degrees}°")
left.plot(times, linear(times, 1.0), "--", color="k", lw=1, label="linearized, any θ₀")
left.set_xlabel(r"$\sqrt{g/l}\; t$")
left.set_ylabel(r"$\theta / \theta_0$")
left.set_title("Hanging: small and large swings")
left.set_ylim(-1.2, 1.9)
left.legend(loc="upper center", ncols=2, fontsize="small", frameon=False)
grows = symvib.evaluator(upside_down.free_response(theta_0, 0).subs({g: 1, l: 1}), [t, theta_0])
short = np.linspace(0, 4, 400)
right.plot(short, grows(short, 0.01), color="C2")
right.set_xlabel(r"$\sqrt{g/l}\; t$")
right.set_ylabel(r"$\theta - \pi$ (rad)")
right.set_title(r"Inverted: a tilt of 0.01 rad grows")
for ax in (left, right):
    ax.grid(True, alpha=0.4)
plt.show()

# %% [markdown]
# The period of the nonlinear pendulum, from its energy, is 4 K(sin²(θ₀/2))/ωn with K the
# complete elliptic integral: 0.2 % longer than 2π/ωn at 10°, 37 % longer at 120°.

# %%
from scipy.special import ellipk

for degrees in (10, 60, 120):
    ratio = 4 * ellipk(np.sin(np.radians(degrees) / 2) ** 2) / (2 * np.pi)
    print(f"θ0 = {degrees:3d}°: period / (2π/ωn) = {ratio:.4f}")

# %% [markdown]
# ## Exercise
#
# A torsional spring k_t at the pivot also resists the turn (a moment −k_t θ). Write the
# natural frequency ωn of the small oscillations about the hanging position, in terms of
# m, g, l and `k_t`.
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
k_t = sp.Symbol("k_t", positive=True)
sprung = FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta), torsional_spring(k_t, theta)])
exercise = Exercise("ωn of the pendulum with a torsional spring k_t at its pivot?",
                    sprung.linearized().sdof().natural_frequency,
                    hint="The two stiffnesses add: m g l + k_t; the mass is J = m l².")
exercise

# %%
### BEGIN SOLUTION
answer = "sqrt((m*g*l + k_t)/(m*l^2))"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* Linearized, J θ̈ = −(m g l + k_t) θ, so ωn = √((m g l + k_t)/(m l²)). A
# common mistake is to leave out the gravity stiffness:

# %% solution
show(sprung.linearized().equation_of_motion())
exercise.check("sqrt(k_t/(m*l^2))")
