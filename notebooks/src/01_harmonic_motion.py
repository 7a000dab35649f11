# %% [markdown]
# # 1. Harmonic motion
#
# *Lesson 1 of the symvib course on the lecture note "Theory of Vibrations" ([theory page](../docs/theory.md)) (Eqs. 1–4, Fig. 1).*
#
# Oscillatory motion may repeat itself regularly, like the balance wheel of a watch, or
# irregularly, like an earthquake. Motion that repeats itself in equal intervals of time
# τ is **periodic**: τ is the **period** and its reciprocal f = 1/τ the **frequency**.
# The simplest periodic motion is **harmonic motion**: the projection, on a straight
# line, of a point p that moves round a circle of radius A at the constant angular speed
# ω of the line o–p (Fig. 1).
#
# In this lesson symvib derives, exactly, the displacement, velocity and acceleration of
# harmonic motion and the phases between them.

# %%
%matplotlib inline
import matplotlib as mpl
import sympy as sp
from IPython.display import display

from symvib import check, coordinate, plots, t
from symvib.harmonic import HarmonicMotion
from symvib.interactive import Exercise, show

mpl.rcParams["figure.dpi"] = 80


# %% [markdown]
# ## The projection of a rotating point (Fig. 1, Eq. 1)
#
# With the angle of o–p measured as ωt, the projection of p is x = A sin ωt (Eq. 1).
# `HarmonicMotion(A, ω)` is that motion; it shows itself with its period.

# %%
A, omega = sp.symbols("A omega", positive=True)
x = coordinate("x")
motion = HarmonicMotion(A, omega)
motion

# %%
show(sp.Eq(x, motion.displacement), eq=1)

# %%
plots.harmonic_motion(amplitude=1, omega=1, angle=sp.pi / 3)

# %% [markdown]
# ## Period and frequency (Eq. 2)
#
# The motion repeats itself when ωt has grown by 2π radians, so the period is τ = 2π/ω
# (seconds) and the frequency f = 1/τ = ω/(2π) (cycles per second, Hz). ω, in radians
# per second, is the **angular frequency**.

# %%
tau, f = sp.symbols("tau f", positive=True)
show(sp.Eq(tau, motion.period), eq=2)
show(sp.Eq(f, motion.frequency), eq=2)
# the motion does repeat itself after one period:
sp.simplify(motion.displacement.subs(t, t + motion.period) - motion.displacement)

# %% [markdown]
# ## Velocity and acceleration (Eqs. 3–4)
#
# Differentiating Eq. 1 gives the velocity and the acceleration. Written as sines, the
# velocity **leads** the displacement by 90° and the acceleration leads it by 180°:
# the acceleration is always opposite to the displacement, ẍ = −ω²x.

# %%
show(sp.Eq(x.diff(t), motion.velocity), eq=3)
show(sp.Eq(x.diff(t), omega * motion.shifted(motion.velocity_lead)), eq=3)
show(sp.Eq(x.diff(t, 2), motion.acceleration), eq=4)
show(sp.Eq(x.diff(t, 2), omega**2 * motion.shifted(motion.acceleration_lead)), eq=4)

# %%
print("velocity leads by", motion.velocity_lead, "rad; acceleration leads by",
      motion.acceleration_lead, "rad")
# Eq. 4 in one line: the acceleration is -omega^2 times the displacement
sp.simplify(motion.acceleration + omega**2 * motion.displacement) == 0

# %% [markdown]
# The same figure drawn at another instant: at ωt = 2π/3 the point p is past the top of
# the circle and the projection is on its way back down.

# %%
plots.harmonic_motion(amplitude=1, omega=1, angle=2 * sp.pi / 3, cycles=2)

# %% [markdown]
# ## In numbers
#
# A body vibrates harmonically with an amplitude of 2 mm at 50 Hz. Its angular
# frequency is ω = 2πf, and the largest velocity and acceleration are ωA and ω²A.

# %%
f_value = 50                                    # Hz
A_value = sp.Rational(2, 1000)                  # m
omega_value = 2 * sp.pi * f_value
numeric = HarmonicMotion(A_value, omega_value)
peak_velocity = omega_value * A_value           # m/s
peak_acceleration = omega_value**2 * A_value    # m/s²
display(numeric)
print(f"period {float(numeric.period) * 1000:.1f} ms, peak velocity {float(peak_velocity):.3f} m/s, "
      f"peak acceleration {float(peak_acceleration):.1f} m/s² = {float(peak_acceleration) / 9.81:.1f} g")

# %% [markdown]
# ## Try it: move the point round the circle
#
# With `ipywidgets` installed, a slider turns the line o–p; without it the lesson runs on
# unchanged.

# %%
try:
    import ipywidgets as widgets
except ImportError:
    print("ipywidgets is not installed: no slider (pip install ipywidgets to get one).")
else:
    widgets.interact(lambda angle: display(plots.harmonic_motion(angle=angle)),
                     angle=widgets.FloatSlider(value=1.0, min=0.0, max=6.28, step=0.05,
                                               description="ωt"))

# %% [markdown]
# ## Exercise
#
# Write the largest acceleration of the harmonic motion x = A sin ωt in terms of the
# amplitude A and the frequency f in hertz.
#
# Type your answer between the quotes of `answer = ""` (plain text such as `sqrt(k/m)`,
# or LaTeX) and run the cell: `symvib.check` grades it and explains its verdict. In
# JupyterLab or Voilà the box below the question does the same.

# %%
exercise = Exercise("The largest acceleration of x = A sin ωt, in terms of A and f (Hz)?",
                    (omega**2 * A).subs(omega, 2 * sp.pi * f),
                    hint="Eq. 4 gives the largest acceleration ω²A, Eq. 2 gives ω from f.")
exercise

# %%
### BEGIN SOLUTION
answer = "4*pi^2*f^2*A"
### END SOLUTION
exercise.check(answer)

# %% [markdown] solution
# *Answer.* From Eq. 4 the largest acceleration is ω²A, and from Eq. 2 ω = 2πf, so it
# is 4π²f²A. A common mistake, and what the check says of it:

# %% solution
show(sp.Eq(sp.Symbol("a_max"), exercise.reference))
exercise.check("2*pi*f^2*A")         # forgot to square 2π
