"""CPU seconds of symvib.derive, cold and warm, against its time limits (issue 18 item 1).

Run from the repository root:

    python benchmarks/derive_cpu.py            # every shipped model and the larger ones
    python benchmarks/derive_cpu.py unbalance  # one case

Each case runs in a fresh process: *cold* is the first derivation there (SymPy's
caches empty, after ``import symvib``), *warm* the same model built and derived
again. The numbers decide the bounds: ``derive`` called from Python gets
``symvib.derivation.DERIVE_SECONDS``, a model file's derivation (the command,
``ModelFile.derive``) ``symvib._budget.UNTRUSTED_SECONDS``; the larger models
run under ``symvib.time_limit(120)`` so that their whole time is measured.
"""

from __future__ import annotations

import subprocess
import sys
import time

#: The cases beyond the shipped models: name -> the expression that builds the model.
LARGER = {
    "two springs, dampers, unbalances": "_two_of_each()",
    "harmonic pair, symbolic x0, v0": "SDOF(m, c, k, F0*sp.cos(w*t) + a*sp.sin(2*w*t))",
    "rectangular pulse": "SDOF(m, c, k, F0*(sp.Heaviside(t) - sp.Heaviside(t - T)))",
    "impulse": "SDOF(m, c, k, F0*sp.DiracDelta(t))",
    "shear building, 5 storeys, numeric": "models.shear_building(5, mass=1, stiffness=100)",
    "shear building, 6 storeys, numeric": "models.shear_building(6, mass=1, stiffness=100)",
}

_CASE = '''
import sys, time
import sympy as sp
from symvib import SDOF, derive, models, time_limit
from symvib.body import FreeBody
from symvib.forces import damper, spring
from symvib.symbols import coordinate, t
m, c, k, F0, w, a, b, T = sp.symbols("m c k F_0 omega a b T", positive=True)

def _two_of_each():
    M, m1, m2, e1, e2, c1, c2, k1, k2, w1, w2 = sp.symbols(
        "M m_1 m_2 e_1 e_2 c_1 c_2 k_1 k_2 omega_1 omega_2", positive=True)
    x = coordinate("x")
    return FreeBody(M - m1 - m2, x, [spring(k1, x), spring(k2, x), damper(c1, x),
                                     damper(c2, x)],
                    attached=[(m1, x + e1*sp.sin(w1*t)), (m2, x + e2*sp.sin(w2*t))])

def build():
    name = sys.argv[1]
    return models.MODELS[name].build() if name in models.MODELS else eval(sys.argv[2])

times = []
for _ in range(2):
    model = build()
    started = time.process_time()
    with time_limit(120):
        try:
            derive(model)
            outcome = "ok"
        except Exception as error:
            outcome = type(error).__name__
    times.append(time.process_time() - started)
print(f"{times[0]:.2f} {times[1]:.2f} {outcome}")
'''


def main(argv: list[str]) -> int:
    from symvib.models import MODELS

    cases = {name: "" for name in MODELS} | LARGER
    if argv:
        cases = {name: cases[name] for name in argv}
    print(f"{'model':38s} {'cold s':>7s} {'warm s':>7s}")
    for name, build in cases.items():
        started = time.monotonic()
        answer = subprocess.run([sys.executable, "-c", _CASE, name, build], text=True,
                                capture_output=True, timeout=600)
        if answer.returncode:
            print(f"{name:38s} failed: {answer.stderr.strip().splitlines()[-1]}")
            continue
        cold, warm, outcome = answer.stdout.split()
        note = "" if outcome == "ok" else f"  ({outcome})"
        print(f"{name:38s} {cold:>7s} {warm:>7s}{note}   [{time.monotonic() - started:.0f} s wall]",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
