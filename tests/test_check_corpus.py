"""A labelled corpus of student answers, graded by check() and by an independent oracle.

Issue 14 item 7. Half the answers are right in another form than the reference's,
half wrong with the mistake planted and named (the ``Verdict.diagnosis`` tag
expected). Whether an answer is right is decided here without ``check``: an
mpmath oracle evaluates both sides at random points of the physical domain at
50 digits (positive parameters, x0 and v0 of either sign, ζ on both sides of 1
unless the entry names the underdamped case), comparing tuples as sets at every
point; a number typed with decimals is right when it is within half a unit of
its last digit of the reference. The tests assert that the oracle agrees with
the labels, then that ``check`` accepts no wrong answer, rejects at most 1 % of
the right ones, and names the planted mistake for at least 85 % of the wrong ones.

The references are the lecture note's results (docs/theory.md): Eqs. 7, 11, 12,
19-28, 31-41; the numbers are a 2 kg mass on an 800 N/m spring with c = 16 N s/m
(ωn = 20 rad/s, ζ = 0.2) and a 2 mm static deflection (ωn = sqrt(9.81/0.002)).
"""

from __future__ import annotations

import functools
import random
import re
from dataclasses import dataclass, field

import mpmath
import pytest
import sympy as sp
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

from symvib import Verdict, check
from symvib.errors import CheckTimeout

POSITIVE = ("m c k omega_n zeta omega r F_0 t k_1 k_2 g L omega_d M e delta").split()
REAL = ("x_0", "v_0")
NAMES = {**{n: sp.Symbol(n, positive=True) for n in POSITIVE},
         **{n: sp.Symbol(n, real=True) for n in REAL}, "pi": sp.pi, "atan2": sp.atan2,
         "atan": sp.atan, "sqrt": sp.sqrt, "exp": sp.exp, "sin": sp.sin, "cos": sp.cos,
         "log": sp.log, "abs": sp.Abs, "Rational": sp.Rational}


@dataclass(frozen=True)
class Answer:
    """One labelled answer: ``tag`` is None for a right one, else the planted mistake."""

    candidate: str
    reference: str
    tag: str | None = None
    case: str | None = None
    options: dict = field(default_factory=dict, hash=False, compare=False)

    @property
    def right(self) -> bool:
        return self.tag is None


# --------------------------------------------------------------------------- references

#: name: (reference text, damping case the question asks for)
REFERENCES = {
    "wn": ("sqrt(k/m)", None),                                            # Eq. 7
    "fn": ("sqrt(k/m)/(2*pi)", None),                                     # Eq. 12
    "tau": ("2*pi*sqrt(m/k)", None),                                      # Eq. 11
    "cc": ("2*sqrt(k*m)", None),                                          # Eq. 22
    "zeta": ("c/(2*sqrt(k*m))", None),                                    # Eq. 23
    "wd": ("omega_n*sqrt(1 - zeta^2)", "underdamped"),                    # Eq. 25
    "X": ("F_0/sqrt((k - m*omega^2)^2 + (c*omega)^2)", None),             # Eq. 31
    "M": ("1/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", None),                    # Eq. 35
    "phi": ("atan2(2*zeta*r, 1 - r^2)", None),                            # Eq. 36
    "free": ("x_0*cos(omega_n*t) + v_0/omega_n*sin(omega_n*t)", None),    # Eq. 10
    "under": ("exp(-zeta*omega_n*t)*(x_0*cos(omega_n*sqrt(1 - zeta^2)*t) + (v_0 + "
              "zeta*omega_n*x_0)/(omega_n*sqrt(1 - zeta^2))*sin(omega_n*sqrt(1 - zeta^2)*t))",
              "underdamped"),                                             # Eq. 26
    "crit": ("(x_0 + (v_0 + omega_n*x_0)*t)*exp(-omega_n*t)", None),      # Eq. 28
    "unb": ("r^2/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", None),                # Eq. 40
    "tr": ("sqrt(1 + (2*zeta*r)^2)/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", None),
    "dec": ("2*pi*zeta/sqrt(1 - zeta^2)", "underdamped"),                 # log decrement
    "Q": ("1/(2*zeta)", None),
    "series": ("k_1*k_2/(k_1 + k_2)", None),
    "pend": ("sqrt(g/L)", None),
    "energy": ("k*x_0^2/2 + m*v_0^2/2", None),
    "roots": ("(-zeta*omega_n + omega_n*sqrt(zeta^2 - 1), -zeta*omega_n - omega_n*sqrt(zeta^2 - 1))",
              None),                                                      # Eq. 24
    "roots_mck": ("(-c/(2*m) + sqrt(c^2/(4*m^2) - k/m), -c/(2*m) - sqrt(c^2/(4*m^2) - k/m))",
                  None),                                                  # Eq. 19
    "Xk": ("F_0/k/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", None),               # Eq. 34
}

#: Other right forms of each reference, as a student writes them.
RIGHT_FORMS = {
    "wn": ["sqrt(k)/sqrt(m)", "(k/m)^(1/2)", "1/sqrt(m/k)", "sqrt(k*m)/m", "k/sqrt(k*m)"],
    "fn": ["1/(2*pi)*sqrt(k/m)", "sqrt(k)/(2*pi*sqrt(m))", "(k/m)^0.5/(2*pi)",
           "1/(2*pi*sqrt(m/k))", "sqrt(k/(4*pi^2*m))"],
    "tau": ["2*pi/sqrt(k/m)", "2*pi*sqrt(m)/sqrt(k)", "sqrt(4*pi^2*m/k)", "pi*sqrt(4*m/k)"],
    "cc": ["sqrt(4*k*m)", "2*m*sqrt(k/m)", "2*k/sqrt(k/m)", "2*sqrt(k)*sqrt(m)"],
    "zeta": ["c/sqrt(4*k*m)", "c/(2*m*sqrt(k/m))", "(c/2)/sqrt(k*m)", "c*sqrt(k*m)/(2*k*m)",
             "c/(2*k)*sqrt(k/m)"],
    "wd": ["sqrt(omega_n^2 - zeta^2*omega_n^2)", "omega_n*sqrt((1 - zeta)*(1 + zeta))",
           "sqrt(omega_n^2*(1 - zeta^2))", "omega_n*(1 - zeta^2)^(1/2)"],
    "X": ["F_0/sqrt(k^2 - 2*k*m*omega^2 + m^2*omega^4 + c^2*omega^2)",
          "(F_0/k)/sqrt((1 - m*omega^2/k)^2 + (c*omega/k)^2)",
          "F_0/sqrt((m*omega^2 - k)^2 + c^2*omega^2)",
          "F_0*((k - m*omega^2)^2 + (c*omega)^2)^(-1/2)"],
    "M": ["1/sqrt(1 - 2*r^2 + r^4 + 4*zeta^2*r^2)", "((1 - r^2)^2 + 4*zeta^2*r^2)^(-1/2)",
          "1/sqrt((r^2 - 1)^2 + (2*zeta*r)^2)", "1/sqrt((1 - r)^2*(1 + r)^2 + 4*zeta^2*r^2)"],
    "phi": ["atan2(2*zeta*r/(1 + r^2), (1 - r^2)/(1 + r^2))", "atan2(zeta*r, (1 - r^2)/2)",
            "atan2(4*zeta*r, 2 - 2*r^2)"],
    "free": ["v_0*sin(omega_n*t)/omega_n + x_0*cos(omega_n*t)",
             "x_0*cos(omega_n*t) + (v_0/omega_n)*sin(omega_n*t)",
             "(omega_n*x_0*cos(omega_n*t) + v_0*sin(omega_n*t))/omega_n",
             "x_0*cos(-omega_n*t) - v_0/omega_n*sin(-omega_n*t)"],
    "under": ["exp(-zeta*omega_n*t)*x_0*cos(omega_n*sqrt(1 - zeta^2)*t) + exp(-zeta*omega_n*t)"
              "*(v_0 + zeta*omega_n*x_0)/(omega_n*sqrt(1 - zeta^2))*sin(omega_n*sqrt(1 - zeta^2)*t)",
              "(x_0*cos(sqrt(omega_n^2 - zeta^2*omega_n^2)*t) + (v_0 + zeta*omega_n*x_0)*"
              "sin(sqrt(omega_n^2 - zeta^2*omega_n^2)*t)/sqrt(omega_n^2 - zeta^2*omega_n^2))"
              "/exp(zeta*omega_n*t)"],
    "crit": ["x_0*exp(-omega_n*t) + (v_0 + omega_n*x_0)*t*exp(-omega_n*t)",
             "(x_0 + v_0*t + omega_n*x_0*t)/exp(omega_n*t)",
             "exp(-omega_n*t)*(x_0*(1 + omega_n*t) + v_0*t)"],
    "unb": ["r^2/sqrt(1 - 2*r^2 + r^4 + 4*zeta^2*r^2)", "r^2*((1 - r^2)^2 + (2*zeta*r)^2)^(-1/2)",
            "1/sqrt(((1 - r^2)/r^2)^2 + (2*zeta/r)^2)"],
    "tr": ["sqrt((1 + 4*zeta^2*r^2)/((1 - r^2)^2 + 4*zeta^2*r^2))",
           "sqrt(1 + 4*zeta^2*r^2)/sqrt(1 - 2*r^2 + r^4 + 4*zeta^2*r^2)"],
    "dec": ["2*pi*zeta*(1 - zeta^2)^(-1/2)", "2*pi/sqrt(1/zeta^2 - 1)", "pi*zeta/sqrt((1 - zeta^2)/4)"],
    "Q": ["0.5/zeta", "zeta^(-1)/2", "1/zeta/2", "1/(zeta + zeta)"],
    "series": ["1/(1/k_1 + 1/k_2)", "k_2*k_1/(k_2 + k_1)", "k_1/(1 + k_1/k_2)",
               "k_2/(k_2/k_1 + 1)", "k_1 - k_1^2/(k_1 + k_2)"],
    "pend": ["sqrt(g)/sqrt(L)", "(g/L)^(1/2)", "sqrt(g*L)/L", "1/sqrt(L/g)", "g/sqrt(g*L)"],
    "energy": ["(k*x_0^2 + m*v_0^2)/2", "0.5*k*x_0^2 + 0.5*m*v_0^2", "1/2*m*v_0^2 + 1/2*k*x_0^2"],
    "roots": ["(-zeta*omega_n - omega_n*sqrt(zeta^2 - 1), -zeta*omega_n + omega_n*sqrt(zeta^2 - 1))",
              "(omega_n*(-zeta + sqrt(zeta^2 - 1)), omega_n*(-zeta - sqrt(zeta^2 - 1)))",
              "(-omega_n*(zeta - sqrt(zeta^2 - 1)), -omega_n*(zeta + sqrt(zeta^2 - 1)))"],
    "roots_mck": ["((-c + sqrt(c^2 - 4*k*m))/(2*m), (-c - sqrt(c^2 - 4*k*m))/(2*m))",
                  "(-c/(2*m) - sqrt(c^2/(4*m^2) - k/m), -c/(2*m) + sqrt(c^2/(4*m^2) - k/m))",
                  "(-c/(2*m) + sqrt(c^2 - 4*k*m)/(2*m), -c/(2*m) - sqrt(c^2 - 4*k*m)/(2*m))"],
    "Xk": ["F_0/(k*sqrt((1 - r^2)^2 + (2*zeta*r)^2))", "(F_0/k)*((1 - r^2)^2 + 4*zeta^2*r^2)^(-1/2)"],
}

#: Wrong answers with the mistake a student makes, as (reference, candidate, tag).
WRONG_FORMS = [
    # precedence: a/2*pi for a/(2 pi)
    ("fn", "sqrt(k/m)/2*pi", "precedence"), ("fn", "1/2*pi*sqrt(k/m)", "precedence"),
    ("zeta", "c/2*sqrt(k*m)", "precedence"),
    ("Q", "1/2*zeta", "precedence"),
    # Hz and rad/s
    ("wn", "sqrt(k/m)/(2*pi)", "Hz for rad/s"), ("fn", "sqrt(k/m)", "rad/s for Hz"),
    ("fn", "2*pi*sqrt(k/m)", "constant factor"), ("tau", "sqrt(m/k)", "Hz for rad/s"),
    ("pend", "sqrt(g/L)/(2*pi)", "Hz for rad/s"),
    # factors and powers
    ("wn", "sqrt(m/k)", "factor"), ("wn", "k/m", "power"), ("wn", "sqrt(k/m)/2", "constant factor"),
    ("cc", "sqrt(k*m)", "constant factor"), ("cc", "4*sqrt(k*m)", "constant factor"),
    ("cc", "2*k*m", "factor"), ("zeta", "c/(2*k*m)", "factor"), ("zeta", "c/sqrt(k*m)", "constant factor"),
    ("zeta", "2*c/sqrt(k*m)", "constant factor"), ("tau", "pi*sqrt(m/k)", "constant factor"),
    ("tau", "2*pi*sqrt(k/m)", "factor"), ("pend", "sqrt(L/g)", "factor"), ("pend", "g/L", "power"),
    ("Q", "1/zeta", "constant factor"), ("Q", "2*zeta", "factor"),
    ("dec", "pi*zeta/sqrt(1 - zeta^2)", "constant factor"),
    ("energy", "k*x_0^2 + m*v_0^2", "constant factor"),
    # sign, terms
    ("wn", "-sqrt(k/m)", "sign"), ("phi", "-atan2(2*zeta*r, 1 - r^2)", "sign"),
    ("energy", "k*x_0^2/2 - m*v_0^2/2", "term sign"), ("energy", "k*x_0^2/2", "missing term"),
    ("energy", "m*v_0^2/2", "missing term"), ("energy", "k*x_0^2/2 + m*v_0^2/2 + m*x_0", "extra term"),
    ("free", "x_0*cos(omega_n*t) - v_0/omega_n*sin(omega_n*t)", "term sign"),
    ("free", "x_0*cos(omega_n*t)", "missing term"),
    ("free", "x_0*cos(omega_n*t) + v_0*sin(omega_n*t)", "part"),
    ("free", "x_0*sin(omega_n*t) + v_0/omega_n*cos(omega_n*t)", "sin/cos swapped"),
    ("free", "x_0*cos(omega_n*t) + v_0/omega_n*sin(omega_n*t) + x_0", "extra term"),
    ("crit", "(x_0 + (v_0 - omega_n*x_0)*t)*exp(-omega_n*t)", "term sign"),
    ("crit", "(x_0 + v_0*t)*exp(-omega_n*t)", "missing term"),
    ("crit", "(x_0 + (v_0 + omega_n*x_0)*t)*exp(omega_n*t)", "sign"),
    ("crit", "(x_0 + (v_0 + omega_n*x_0)*t)*exp(-2*omega_n*t)", "decay rate"),
    ("X", "F_0/sqrt((k - m*omega^2)^2 - (c*omega)^2)", "not real"),
    ("X", "F_0/((k - m*omega^2)^2 + (c*omega)^2)", "number"),
    ("X", "F_0/sqrt((k - m*omega)^2 + (c*omega)^2)", "part"),
    ("X", "F_0/sqrt((k + m*omega^2)^2 + (c*omega)^2)", "part"),
    ("X", "F_0*k/sqrt((k - m*omega^2)^2 + (c*omega)^2)", "factor"),
    ("M", "1/sqrt((1 - r^2)^2 + (zeta*r)^2)", "part"),
    ("M", "1/((1 - r^2)^2 + (2*zeta*r)^2)", "power"),
    ("M", "1/sqrt((1 - r)^2 + (2*zeta*r)^2)", "part"),
    ("M", "1/sqrt((1 + r^2)^2 + (2*zeta*r)^2)", "part"),
    ("phi", "atan(2*zeta*r/(1 - r^2))", "quadrant"), ("phi", "atan2(1 - r^2, 2*zeta*r)", "atan2 arguments"),
    ("phi", "atan2(2*zeta*r, 1 - r^2)*180/pi", "degrees for radians"),
    ("phi", "atan2(zeta*r, 1 - r^2)", "part"),
    ("unb", "r/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", "factor"),
    ("unb", "r^2/sqrt((1 - r^2)^2 + (zeta*r)^2)", "part"),
    ("tr", "1/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", "factor"),
    ("tr", "sqrt(1 + (zeta*r)^2)/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", "part"),
    ("wd", "omega_n*sqrt(1 + zeta^2)", "part"), ("wd", "omega_n*(1 - zeta^2)", "part"),
    ("wd", "omega_n*sqrt(zeta^2 - 1)", "not real"), ("wd", "omega_n", "factor"),
    ("dec", "2*pi*zeta", "factor"), ("dec", "2*pi*zeta/sqrt(1 + zeta^2)", "part"),
    ("series", "k_1 + k_2", "factor"), ("series", "k_1*k_2/(k_1 - k_2)", "part"),
    ("Xk", "F_0/sqrt((1 - r^2)^2 + (2*zeta*r)^2)", "factor"),
    ("Xk", "F_0/k/sqrt((1 - r)^2 + (2*zeta*r)^2)", "part"),
    ("under", "exp(-zeta*omega_n*t)*(x_0*cos(omega_n*t) + (v_0 + zeta*omega_n*x_0)/omega_n*"
              "sin(omega_n*t))", "omega_n for omega_d"),
    ("under", "exp(-zeta*omega_n*t)*(x_0*cos(omega_n*sqrt(1 - zeta^2)*t) + v_0/(omega_n*"
              "sqrt(1 - zeta^2))*sin(omega_n*sqrt(1 - zeta^2)*t))", "missing term"),
    ("under", "exp(zeta*omega_n*t)*(x_0*cos(omega_n*sqrt(1 - zeta^2)*t) + (v_0 + zeta*omega_n*x_0)"
              "/(omega_n*sqrt(1 - zeta^2))*sin(omega_n*sqrt(1 - zeta^2)*t))", "sign"),
    ("under", "exp(-zeta*omega_n*t)*(x_0*sin(omega_n*sqrt(1 - zeta^2)*t) + (v_0 + zeta*omega_n*x_0)"
              "/(omega_n*sqrt(1 - zeta^2))*cos(omega_n*sqrt(1 - zeta^2)*t))", "sin/cos swapped"),
    ("roots", "(-zeta*omega_n + omega_n*sqrt(abs(zeta^2 - 1)), -zeta*omega_n - omega_n*"
              "sqrt(abs(zeta^2 - 1)))", "part"),
    ("roots", "(zeta*omega_n + omega_n*sqrt(zeta^2 - 1), zeta*omega_n - omega_n*sqrt(zeta^2 - 1))",
     "term sign"),
    ("roots_mck", "(-c/(2*m) + sqrt(abs(c^2/(4*m^2) - k/m)), -c/(2*m) - sqrt(abs(c^2/(4*m^2) - "
                  "k/m)))", "part"),
    ("roots_mck", "(-c/m + sqrt(c^2/m^2 - 4*k/m), -c/m - sqrt(c^2/m^2 - 4*k/m))", "constant factor"),
    ("roots_mck", "(-c/(2*m) + sqrt(c^2/(4*m^2) + k/m), -c/(2*m) - sqrt(c^2/(4*m^2) + k/m))", "part"),
]

#: Generated mistakes: (template, tag), applied to every reference of the kinds listed.
GENERATED = [
    ("-({})", "sign", None), ("({})/2", "constant factor", None), ("({})^2", "power", ("wn", "fn", "cc", "zeta", "X", "M",
                                                               "unb", "tr", "dec", "pend", "Xk")),
    ("2*pi*({})", "rad/s for Hz", ("wn", "fn", "wd", "pend")),
    ("9.81*({})", "g factor", ("wn", "zeta", "X", "M", "pend", "series")),
    ("({})*180/pi", "degrees for radians", ("phi",)),
    ("10*({})", "power of ten", ("cc", "X", "series", "Xk")),
]

#: Generated right forms: algebra a student does on the reference.
REWRITES = [
    ("({})*m/m", ("wn", "fn", "tau", "zeta", "X", "series", "pend")),
    ("2*({})/2", ("M", "unb", "tr", "dec", "Q", "Xk", "energy", "cc")),
    ("({}) + 0*k", ("wn", "zeta", "cc")),
]

# --------------------------------------------------------------------------- numbers

#: name: (exact reference, hand value): m = 2 kg, k = 800 N/m, c = 16 N s/m; Δ = 2 mm.
NUMBERS = {
    "wn": ("sqrt(800/2)", 20.0),                                # 20 rad/s
    "fn": ("sqrt(800/2)/(2*pi)", 3.18309886),                   # Hz
    "tau": ("2*pi/sqrt(800/2)", 0.314159265),
    "cc": ("2*sqrt(800*2)", 80.0),
    "zeta": ("16/(2*sqrt(800*2))", 0.2),
    "wd": ("sqrt(800/2)*sqrt(1 - (1/5)^2)", 19.5959179),
    "wst": ("sqrt(9.81/0.002)", 70.0357052),                    # sqrt(g/Δ)
    "dec": ("2*pi*(1/5)/sqrt(1 - (1/5)^2)", 1.28254983),
    "X": ("100/sqrt((800 - 2*10^2)^2 + (16*10)^2)", 0.161039157),    # F0 = 100 N, ω = 10
    "phi": ("atan2(16*10, 800 - 2*10^2)", 0.260602391),
}


def _sig(value: float, figures: int) -> str:
    return mpmath.nstr(mpmath.mpf(value), figures, strip_zeros=False, min_fixed=-4, max_fixed=8)


def _numbers() -> list[Answer]:
    out = []
    for name, (exact, value) in NUMBERS.items():
        zeta = {"definitions": {"zeta": "1/5"}} if name == "wd" else {}
        for figures in (2, 3, 4, 5, 6, 7):
            text = _sig(value, figures)
            if not text.endswith("."):               # "20." is no decimal a student types
                out.append(Answer(text, exact, options=zeta))
        out.append(Answer(f"{value:.4e}", exact, options=zeta))
        out.append(Answer(exact.replace("sqrt(800/2)", "20") if "sqrt(800/2)" in exact
                          else f"({exact})*1", exact))
        wrong = [(f"{_sig(value * 2 * 3.14159265358979, 4)}", "rad/s for Hz"),
                 (f"{_sig(value / (2 * 3.14159265358979), 4)}", "Hz for rad/s"),
                 (f"{_sig(value * 10, 4)}", "power of ten"), (f"{_sig(-value, 4)}", "sign"),
                 (f"{_sig(value / 2, 4)}", "constant factor"),
                 (f"{_sig(value * 9.81, 4)}", "g factor"),
                 (f"{_sig(value ** 2, 4)}", "power")]
        if name == "phi":
            wrong.append((_sig(value * 180 / 3.14159265358979, 4), "degrees for radians"))
        if name == "wd":
            wrong.append(("20.0", "omega_n for omega_d"))
        out += [Answer(text, exact, tag, options=zeta) for text, tag in wrong]
    # pure numbers with a factor in them, as typed on a calculator
    out += [Answer("62.83", "10", "rad/s for Hz"), Answer("6.283", "1", "rad/s for Hz"),
            Answer("0.1592", "1", "Hz for rad/s"), Answer("4.905", "9.81", "constant factor"),
            Answer("441", "sqrt(9.81/0.002)", "rad/s for Hz"),
            Answer("11.1", "sqrt(9.81/0.002)", "Hz for rad/s"),
            Answer("70.0", "sqrt(9.81/0.002)"), Answer("70.04", "sqrt(9.81/0.002)"),
            Answer("1.0", "1.04"), Answer("57.3", "1", "degrees for radians")]
    return out


def _algebra(reference: str) -> list[str]:
    """The reference expanded, factored and put over one denominator, as SymPy prints them."""
    expr = _read(reference)
    forms = []
    for rewrite in (sp.expand, sp.factor, sp.together, sp.powdenest):
        try:
            text = sp.sstr(rewrite(expr))
        except Exception:           # a rewrite SymPy cannot do on this expression
            continue
        if text not in forms and sp.sstr(expr) != text:
            forms.append(text)
    return forms


@functools.cache
def corpus() -> tuple[Answer, ...]:
    """The labelled corpus (the same every run), built on first use, not at collection."""
    out = []
    for name, forms in RIGHT_FORMS.items():
        reference, case = REFERENCES[name]
        out += [Answer(form, reference, case=case) for form in forms]
    for name, (reference, case) in REFERENCES.items():
        out += [Answer(form, reference, case=case) for form in _algebra(reference)]
    for template, names in REWRITES:
        for name in names:
            reference, case = REFERENCES[name]
            out.append(Answer(template.format(reference), reference, case=case))
    for name, candidate, tag in WRONG_FORMS:
        reference, case = REFERENCES[name]
        out.append(Answer(candidate, reference, tag, case=case))
    for template, tag, names in GENERATED:
        for name, (reference, case) in REFERENCES.items():
            if name in ("roots", "roots_mck") or (names is not None and name not in names):
                continue
            out.append(Answer(template.format(reference), reference, tag, case=case))
    seen, unique = set(), []
    for answer in out + _numbers():          # a form the algebra and a student both wrote
        if (answer.candidate, answer.reference) not in seen:
            seen.add((answer.candidate, answer.reference))
            unique.append(answer)
    return tuple(unique)


# --------------------------------------------------------------------------- the oracle

_TRANSFORMS = standard_transformations + (convert_xor,)
_DECIMAL = re.compile(r"(?<![\w.])(\d+)\.(\d+)(?![\w.])")


def _read(text: str) -> sp.Basic:
    expr = parse_expr(text, local_dict=dict(NAMES), transformations=_TRANSFORMS, evaluate=True)
    return sp.Tuple(*expr) if isinstance(expr, tuple) else expr


def _exact_decimals(text: str) -> sp.Basic:
    """The text read with its decimals as the exact rationals typed (0.5 is 1/2)."""
    return _read(_DECIMAL.sub(lambda m: f"Rational({int(m[1] + m[2])}, {10 ** len(m[2])})",
                              text))


def _point(symbols, rng: random.Random, case: str | None) -> dict:
    point = {}
    for s in symbols:
        if s.name in REAL:
            value = rng.uniform(-3, 3)
        elif s.name == "zeta":
            value = rng.uniform(0.05, 0.95) if case == "underdamped" else rng.choice(
                [rng.uniform(0.05, 0.95), rng.uniform(1.05, 3)])
        elif s.name == "r":
            value = rng.uniform(0.05, 4)
        elif s.name == "t":
            value = rng.uniform(0.05, 6)
        else:
            value = rng.uniform(0.2, 5)
        point[s] = mpmath.mpf(value)
    return point


def _functions(expr, symbols) -> list:
    """One mpmath function of ``symbols`` per part of ``expr`` (compiled once, called per point)."""
    parts = list(expr) if isinstance(expr, sp.Tuple) else [expr]
    return [sp.lambdify(symbols, part, "mpmath") for part in parts]


def _values(functions, point) -> list:
    return [mpmath.mpc(function(*point.values())) for function in functions]


@functools.cache
def oracle(answer: Answer, points: int = 12) -> bool:
    """Whether the answer is right, decided without check: values at 50 digits.

    Pure (its points are drawn from the answer's own seed), so computed once per answer
    and shared by the tests that ask.
    """
    number = re.fullmatch(r"-?(\d+)\.(\d+)(?:e([+-]?\d+))?", answer.candidate.strip())
    if number:                      # within half a unit of its last digit
        whole, fraction, exponent = number[1], number[2], int(number[3] or 0)
        typed = sp.Rational(int(whole + fraction), 10 ** len(fraction)) * \
            sp.Integer(10) ** exponent * (-1 if answer.candidate.strip()[0] == "-" else 1)
        half = sp.Integer(10) ** (exponent - len(fraction)) / 2
        with mpmath.workdps(50):
            return abs(mpmath.mpf(sp.N(typed - _exact_decimals(answer.reference), 50))) <= \
                mpmath.mpf(sp.N(half, 50))
    candidate, reference = _exact_decimals(answer.candidate), _exact_decimals(answer.reference)
    rng = random.Random(hash(answer.candidate + answer.reference) % 2**32)
    symbols = sorted(candidate.free_symbols | reference.free_symbols, key=lambda s: s.name)
    with mpmath.workdps(50):
        functions = _functions(candidate, symbols), _functions(reference, symbols)
        for _ in range(points):
            point = _point(symbols, rng, answer.case)
            try:
                a, b = _values(functions[0], point), _values(functions[1], point)
            except (ZeroDivisionError, ValueError):
                continue
            if len(a) != len(b):
                return False
            for x in a:
                match = next((y for y in b if abs(x - y) <= mpmath.mpf(10) ** -35 *
                              max(1, abs(y))), None)
                if match is None:
                    return False
                b.remove(match)
    return True


# --------------------------------------------------------------------------- the tests

def __getattr__(name: str):
    """``CORPUS``, the labelled corpus, built when first asked for (benchmarks/bench_check.py)."""
    if name == "CORPUS":
        return corpus()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def test_the_corpus_is_large_and_balanced():
    answers = corpus()
    right = [a for a in answers if a.right]
    assert len(answers) >= 300
    assert 0.4 <= len(right) / len(answers) <= 0.6
    assert len(set((a.candidate, a.reference) for a in answers)) == len(answers)


def test_the_oracle_agrees_with_the_labels():
    disagree = [a for a in corpus() if oracle(a) != a.right]
    assert disagree == []


def test_the_oracle_tells_a_wrong_answer():
    assert not oracle(Answer("sqrt(abs(1 - zeta^2))", "sqrt(1 - zeta^2)"))
    assert oracle(Answer("(k, m)", "(m, k)"))
    assert not oracle(Answer("(k, k)", "(m, k)"))
    assert not oracle(Answer("9.16", "2*sqrt(21)"))
    assert oracle(Answer("9.165", "2*sqrt(21)"))


def _grade(answer: Answer):
    try:
        return check(answer.candidate, answer.reference, case=answer.case, timeout=60,
                     **answer.options)
    except CheckTimeout as error:                  # never an accept
        return Verdict(False, "timeout", str(error))


@pytest.mark.slow
def test_the_checker_on_the_corpus():
    """No wrong answer accepted, at most 1 % of the right ones rejected, the planted mistake
    named for 85 % of the wrong ones.

    One test for the three, on one grading of the corpus: as three tests sharing a module
    fixture, xdist graded it again on each worker (and after each switch of module) that ran
    one of them. The worst failure is asserted first.
    """
    graded = [(answer, _grade(answer)) for answer in corpus()]
    accepted = [(a.candidate, a.reference) for a, v in graded if v.equivalent and not oracle(a)]
    assert accepted == [], "wrong answers accepted"

    right = [(a, v) for a, v in graded if oracle(a)]
    rejected = [(a.candidate, a.reference, v.explanation) for a, v in right if not v.equivalent]
    assert len(rejected) <= 0.01 * len(right), rejected

    wrong = [(a, v) for a, v in graded if not a.right]
    named = [a for a, v in wrong if v.diagnosis == a.tag]
    missed = [(a.candidate, a.tag, v.diagnosis) for a, v in wrong if v.diagnosis != a.tag]
    assert len(named) >= 0.85 * len(wrong), missed


def test_every_diagnosis_tag_is_documented():
    """Each tag the checker can give is in Verdict's docstring (issue 14 item 5)."""
    from pathlib import Path

    import symvib.checking as package
    from symvib.checking.factors import FACTOR_TAGS

    folder = Path(package.__file__).parent
    text = "".join((folder / name).read_text(encoding="utf-8")
                   for name in ("diagnose.py", "compare.py", "sigfigs.py"))
    tags = set(re.findall(r'Finding\("([^"]+)"', text)) | set(FACTOR_TAGS) | set(
        re.findall(r'diagnosis="([^"]+)"', text)) | {"relation", "structure"}
    documented = set(re.findall(r'``"([^"]+)"``', Verdict.__doc__))
    assert len(tags) >= 30
    assert tags - documented == set()
