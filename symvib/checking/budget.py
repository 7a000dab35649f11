"""The worker-side time budget, :mod:`symvib._budget` under the checker's name.

The budget moved to the package level so that the model and the derivation,
which the checker imports, can bound their heavy steps with it; the checker's
stages import it from here as before.
"""

from .._budget import OutOfTime, budget, expired

__all__ = ["OutOfTime", "budget", "expired"]
