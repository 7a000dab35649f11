# %% [markdown]
# # 7. From symbols to numbers: evaluators, sweeps and speed
#
# *Lesson 7 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)).*
#
# A closed-form response is also the fastest and most accurate way to compute numbers.
# `symvib.evaluator(expr, args)` turns any symvib expression into a numpy function (built
# by SymPy's `lambdify`) that broadcasts over every argument: a time axis as a column
# against a row of damping ratios gives a whole family of curves in one call.
# `SDOF.evaluator(...)` does the same for a model's free, steady-state or total response,
# with the model's numbers bound as defaults.
#
# symvib arranges the expressions it returns so that they stay accurate for every ζ —
# exactly critical, just above or below it, or ζ ≫ 1 — where the textbook formulas
# divide 0 by 0 or lose digits. This lesson uses that for parameter sweeps, then
# compares speed and accuracy with integrating the equation of motion numerically
# (`scipy.integrate.solve_ivp`).

# %%
%matplotlib inline
import time
import timeit

import matplotlib as mpl
import matplotlib.pyplot as plt
import mpmath
import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

import symvib
from symvib import SDOF, check, omega_n, r, t, zeta
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80


# %% [markdown]
# ## An evaluator of the free response for every ζ
#
# Written in ζ and ωn, the model ẍ + 2ζωn ẋ + ωn² x = 0 does not decide its damping
# case, so its free response from x(0) = 1 at rest is a `Piecewise` over the cases
# (Eqs. 10, 26–28). Its underdamped and overdamped branches are written with two
# functions, `damped_cos` and `damped_sinc`, that are Eq. 25 below ζ = 1 and Eq. 27 above
# it and are finite at ζ = 1. Displayed, each branch reads as the textbook writes it: sin
# and cos of ωd t below ζ = 1, sinh and cosh above (`.rewrite(sp.cos)` gives the same).

# %%
model = SDOF(1, 2 * zeta * omega_n, omega_n**2)
show(model.standard_form(symbolic=True), eq=16)
response = model.free_response(1, 0)
show(response)
x = symvib.evaluator(response, [t, zeta, omega_n])
x.parameters

# %% [markdown]
# The evaluator shows itself as the code it runs, typeset by latexify-py:

# %%
x

# %% [markdown]
# ## A sweep over ζ in one call
#
# Time as a column, ζ as a row: one call gives a (time × ζ) array, here 2001 × 7, with
# ζ exactly 1 among them and no floating-point warning anywhere.

# %%
times = np.linspace(0, 20, 2001)
zetas = np.array([0.0, 0.1, 0.3, 0.7, 1.0, 2.0, 5.0])
curves = x(times[:, None], zetas[None, :], 1.0)
print(curves.shape, "all finite:", bool(np.isfinite(curves).all()))
fig, ax = plt.subplots(figsize=(6.4, 3.6))
for column, z in zip(curves.T, zetas):
    ax.plot(times, column, label=rf"$\zeta = {z:g}$")
ax.axhline(0, color="0.6", linewidth=0.6)
ax.set_xlabel(r"$\omega_n t$")
ax.set_ylabel(r"$x/x(0)$")
ax.set_title("Free response for seven damping ratios, one evaluator call")
ax.legend(ncols=2, frameon=False)
plt.show()

# %% [markdown]
# ## Accurate at every ζ
#
# Against the exact value at 50 digits (mpmath), at ωn t = 3: symvib's evaluator is
# correct to about machine precision at and around ζ = 1 and for ζ ≫ 1. The textbook
# formula of one case, evaluated as written, gives NaN at ζ = 1 (0/0) and on the wrong
# side of it (the square root of a negative number), and loses digits for ζ ≫ 1.

# %%
mpmath.mp.dps = 50


def exact(tau, z):
    """x(t) from x(0) = 1 at rest, ωn = 1, at 50 digits."""
    tau, z = mpmath.mpf(tau), mpmath.mpf(z)
    if z == 1:
        return (1 + tau) * mpmath.exp(-tau)
    root = mpmath.sqrt(z**2 - 1) if z > 1 else mpmath.sqrt(1 - z**2)
    if z > 1:
        return mpmath.exp(-z * tau) * (mpmath.cosh(root * tau) + z / root * mpmath.sinh(root * tau))
    return mpmath.exp(-z * tau) * (mpmath.cos(root * tau) + z / root * mpmath.sin(root * tau))


textbook_over = sp.lambdify([t, zeta, omega_n], model.free_response(1, 0, case="overdamped").rhs)
textbook_under = sp.lambdify([t, zeta, omega_n], model.free_response(1, 0, case="underdamped").rhs)
print(f"{'zeta':>10s} {'symvib error':>14s} {'textbook error':>15s}")
for label, z in (("0.5", 0.5), ("1 - 1e-12", 1 - 1e-12), ("1", 1.0), ("1 + 1e-12", 1 + 1e-12),
                 ("2", 2.0), ("1e4", 1e4), ("1e8", 1e8)):
    reference = exact(3.0, z)
    ours = float(abs((x(3.0, z, 1.0) - reference) / reference))
    textbook = textbook_under if z < 1 else textbook_over
    with np.errstate(all="ignore"):
        theirs = float(abs((textbook(np.float64(3.0), z, 1.0) - reference) / reference))
    print(f"{label:>10s} {ours:14.1e} {theirs:15.1e}")

# %% [markdown]
# ## A model's evaluator and a sweep of its damping
#
# `SDOF.evaluator` binds a numeric model's m, c and k as defaults; pass any of them to
# override it. Here m = 2 kg, c = 4 N·s/m, k = 50 N/m (ζ = 0.2) released from 1 cm, and
# the same system with the damping swept from light to well above critical
# (c_c = 20 N·s/m).

# %%
machine = SDOF(2, 4, 50)
x_machine = machine.evaluator(x0=sp.Rational(1, 100), v0=0)
print(x_machine.parameters, x_machine.defaults)
seconds = np.linspace(0, 3, 601)
dampings = np.array([1.0, 4.0, 10.0, 20.0, 40.0])
family = x_machine(seconds[:, None], c=dampings[None, :])
fig, ax = plt.subplots(figsize=(6.4, 3.4))
for column, cv in zip(family.T, dampings):
    ax.plot(seconds, 100 * column, label=rf"$c = {cv:g}$, $\zeta = {cv / 20:g}$")
ax.set_xlabel("t (s)")
ax.set_ylabel("x (cm)")
ax.legend(frameon=False, fontsize=8)
plt.show()

# %% [markdown]
# ## Sweeping the magnification factor (Eq. 35)
#
# The same works for the steady state. On a fine grid of r for several ζ, the numerical
# maximum of X k/F₀ lands on symvib's exact peak, r = √(1 − 2ζ²) with height
# 1/(2ζ√(1 − ζ²)).

# %%
magnification = symvib.evaluator(symvib.magnification_factor(r, zeta), [r, zeta])
ratios = np.linspace(0, 2, 200_001)
for z in (0.05, 0.1, 0.2, 0.4):
    values = magnification(ratios, z)
    peak = symvib.magnification_peak(sp.nsimplify(z))
    print(f"zeta = {z}: grid max at r = {ratios[values.argmax()]:.5f} height {values.max():.6f};"
          f"  exact r = {float(peak.ratio):.5f} height {float(peak.value):.6f}")

# %% [markdown]
# ## Speed and accuracy against `solve_ivp`
#
# The numerical alternative integrates m ẍ + c ẋ + kx = 0 step by step. With tight
# tolerances it agrees with the closed form to about 1e-10 — and takes far longer. Both
# compute the lightly damped system (ζ = 0.1) on 2001 points of 0 ≤ ωn t ≤ 50; then a
# sweep of 40 damping values, one broadcast evaluator call against 40 integrations.
# (Timings depend on the machine; the ratios are what matter.)

# %%
light = SDOF(1, sp.Rational(1, 5), 1)
x_light = light.evaluator(x0=1, v0=0)
grid = np.linspace(0, 50, 2001)


def equation_of_motion(tau, state, c=0.2):
    position, velocity = state
    return [velocity, -c * velocity - position]


def integrate(c=0.2):
    return solve_ivp(equation_of_motion, (0, 50), [1.0, 0.0], t_eval=grid, args=(c,),
                     method="DOP853", rtol=1e-10, atol=1e-12).y[0]


repeats = 200
closed_form = timeit.timeit(lambda: x_light(grid), number=repeats) / repeats
start = time.perf_counter()
numerical = integrate()
integration = time.perf_counter() - start
error = np.max(np.abs(numerical - x_light(grid)))
print(f"one response: solve_ivp takes {integration / closed_form:,.0f} times as long as the "
      f"evaluator; largest difference {error:.1e}")

sweep = np.linspace(0.05, 4.0, 40)
start = time.perf_counter()
closed_sweep = x_light(grid[:, None], c=sweep[None, :])
closed_time = time.perf_counter() - start
start = time.perf_counter()
integrated_sweep = np.column_stack([integrate(cv) for cv in sweep])
integrated_time = time.perf_counter() - start
print(f"40-value sweep: solve_ivp takes {integrated_time / closed_time:,.0f} times as long; "
      f"largest difference {np.max(np.abs(integrated_sweep - closed_sweep)):.1e}")

# %% [markdown]
# ## Exercise
#
# Write a Python function `answer(t, x_0, omega_n)` for the critically damped response
# from x(0) = x₀ at rest (Eq. 28), as you would for a numeric code; `symvib.check` reads
# a function too: it calls it with the reference's symbols and compares what it returns.
# (A text answer is accepted as well.)

# %%
exercise = Exercise("A Python function for x(t) of the critically damped system from x₀ at rest?",
                    model.free_response(sp.Symbol("x_0", real=True), 0,
                                        case="critically damped").rhs,
                    hint="x = x₀(1 + ωn t)e^{−ωn t} (Eq. 28).")
exercise

# %%
### BEGIN SOLUTION
def answer(t, x_0, omega_n):
    return x_0 * (1 + omega_n * t) * np.exp(-omega_n * t)
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* The function above. A sign slip, and what the check says of it:

# %% solution
def critical_response_wrong(t, x_0, omega_n):
    return x_0 * (1 - omega_n * t) * np.exp(-omega_n * t)


exercise.check(critical_response_wrong)
