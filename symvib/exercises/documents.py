"""Problem sheets, the answer key and the grading key of a class.

:func:`sheet_latex` writes each student's problem sheet (a page per student,
one LaTeX article that compiles with pdflatex), :func:`answer_key_latex` the
teacher's answer key for the whole class (each student's numbers and answers,
exact and to four figures), and :func:`grading_key` / :func:`grading_key_toml`
the key that :func:`symvib.grade` and ``symvib grade KEY.toml SUBMISSIONS.csv``
read: one question per part (``natural_frequency.omega_n``), each with a
reference per student. :func:`read_roster` reads the class list.
"""

from __future__ import annotations

import csv
import json
import math
import os
from collections.abc import Iterable, Mapping

import sympy as sp

from ..errors import SymvibTypeError
from ..latex import text_latex, unit_latex, unit_text
from .catalog import TEMPLATES, template
from .core import DEFAULT_SEED, Template, _student, symbol_latex

__all__ = ["sheet_latex", "sheet_text", "answer_key_latex", "grading_key", "grading_key_toml",
           "read_roster", "roster_ids", "question_ids", "approximate"]

_PREAMBLE = [
    r"\documentclass[11pt]{article}",
    r"\usepackage[T1]{fontenc}",
    r"\usepackage[utf8]{inputenc}",
    r"\usepackage{amsmath,amssymb}",
    r"\usepackage[margin=2.2cm]{geometry}",
    r"\renewcommand{\labelenumi}{(\alph{enumi})}",
    r"\setlength{\parindent}{0pt}",
    r"\setlength{\parskip}{0.6ex}",
    r"\pagestyle{plain}",
]
_LATEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                  "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
                  "^": r"\^{}"}


def _name_latex(text: str) -> str:
    """A student's name or id as LaTeX text: specials escaped, accented Latin letters kept."""
    return "".join(_LATEX_SPECIAL.get(ch, ch if ord(ch) < 0x180 and ch.isprintable() else "?")
                   for ch in text)


def _templates(templates) -> tuple:
    if templates is None:
        return tuple(TEMPLATES.values())
    if isinstance(templates, (str, Template)):
        templates = [templates]
    chosen = tuple(t if isinstance(t, Template) else template(t) for t in templates)
    if not chosen:
        raise SymvibTypeError("choose at least one template (or None for all of them)")
    names = [t.name for t in chosen]
    if len(set(names)) != len(names):
        raise SymvibTypeError(f"a template appears twice in {names}")
    return chosen


def roster_ids(students: str | int | Iterable | Mapping) -> dict:
    """``{student id: name}`` from ids, ``{id: name}`` or :func:`read_roster`'s result.

    Raises
    ------
    SymvibTypeError
        If there is no student, an id is empty, or an id appears twice.
    """
    if isinstance(students, (str, int)):
        students = [students]
    pairs = list(students.items()) if isinstance(students, Mapping) else \
        [(s, "") for s in students]
    out: dict = {}
    for student, name in pairs:
        student = _student(student)
        if student in out:
            raise SymvibTypeError(f"student {student!r} appears twice in the roster")
        out[student] = str(name or "")
    if not out:
        raise SymvibTypeError("the roster has no students")
    return out


def read_roster(path: str | os.PathLike) -> dict:
    """``{student id: name}`` from a CSV with a ``student`` column (and optionally ``name``).

    Raises
    ------
    SymvibTypeError
        If the file cannot be read, has no ``student`` column, or repeats an id.
    """
    try:
        with open(path, encoding="utf-8-sig", newline="") as handle:
            rows = list(csv.DictReader(handle))
    except OSError as error:
        raise SymvibTypeError(f"cannot read the roster {str(path)!r}: "
                              f"{error.strerror or error}") from None
    except (UnicodeDecodeError, csv.Error) as error:
        raise SymvibTypeError(f"the roster {str(path)!r} is not a CSV file: {error}") from None
    if not rows or "student" not in rows[0]:
        raise SymvibTypeError(f"the roster {str(path)!r} needs a header row with a 'student' "
                              "column (and optionally 'name') and a row per student")
    pairs = [((row.get("student") or "").strip(), (row.get("name") or "").strip())
             for row in rows if any((v or "").strip() for v in row.values())]
    if not all(student for student, _ in pairs):
        raise SymvibTypeError(f"the roster {str(path)!r} has a row without a student id")
    ids = [student for student, _ in pairs]
    repeated = sorted({s for s in ids if ids.count(s) > 1})
    if repeated:
        raise SymvibTypeError(f"student {repeated[0]!r} appears twice in the roster "
                              f"{str(path)!r}")
    return roster_ids(dict(pairs))


def question_ids(templates: Iterable | None = None) -> tuple:
    """The grading ids of the parts, ``template.part``, in the order of the sheet.

    Examples
    --------
    >>> question_ids(["pendulum"])
    ('pendulum.omega_n', 'pendulum.tau_n')
    """
    return tuple(f"{t.name}.{p.name}" for t in _templates(templates) for p in t.parts)


def approximate(value, digits: int = 4) -> str:
    """``value`` to ``digits`` significant figures as plain text, without an exponent
    for everyday sizes: ``24.40``, ``0.004130``, ``1.2e-07``.

    Examples
    --------
    >>> import sympy as sp
    >>> approximate(50 * sp.sqrt(105) / 21), approximate(sp.Rational(413, 100000))
    ('24.40', '0.004130')
    """
    number = float(sp.N(value, digits + 10))
    if number == 0:
        return "0"
    exponent = math.floor(math.log10(abs(number)))
    if -4 <= exponent < 6:
        return f"{number:.{max(digits - 1 - exponent, 0)}f}"
    return f"{number:.{digits - 1}e}"


def _approximate_latex(value) -> str:
    shown = approximate(value)
    if "e" in shown:
        mantissa, exponent = shown.split("e")
        return f"{mantissa}\\times 10^{{{int(exponent)}}}"
    return shown


# --------------------------------------------------------------------------- sheets

def sheet_text(student_id: str | int, templates: Iterable | None = None, *,
               seed: str = DEFAULT_SEED) -> str:
    """The student's problem sheet as plain text (for a terminal or an e-mail)."""
    chosen = _templates(templates)
    student = _student(student_id)
    within = ", ".join(f"{100 * tol:g} %" for tol in sorted({t.tolerance for t in chosen}))
    blocks = [f"Problem sheet for student {student}",
              "Answer each part with a number in the unit asked (or an exact expression); "
              f"answers within {within} are accepted. Submit under the answer ids shown."]
    blocks += [f"Problem {i}. " + t.question(student, seed=seed)
               for i, t in enumerate(chosen, 1)]
    return "\n\n".join(blocks)


def _instructions(chosen) -> str:
    tolerances = sorted({t.tolerance for t in chosen})
    shown = ", ".join(f"{100 * tol:g}\\,\\%" for tol in tolerances)
    return (r"Answer each part with a number in the unit asked, to at least three "
            r"significant figures (or an exact expression); an answer within "
            f"{shown} of the exact value is accepted. Hand in your answers under the "
            r"ids at the right, one column each (\texttt{student} first).")


def sheet_latex(students, templates: Iterable | None = None, *,
                seed: str = DEFAULT_SEED, title: str = "Problem sheet") -> str:
    r"""The problem sheets of ``students`` (an id, ids, or ``{id: name}``), a page each.

    Returns
    -------
    str
        A complete LaTeX article; it compiles with pdflatex.

    Examples
    --------
    >>> source = sheet_latex("s001", ["pendulum"])
    >>> source.startswith(r"\documentclass") and r"\end{document}" in source
    True
    """
    chosen, roster = _templates(templates), roster_ids(students)
    lines = [*_PREAMBLE, r"\begin{document}"]
    for number, (student, name) in enumerate(roster.items()):
        if number:
            lines.append(r"\newpage")
        who = _name_latex(student) + (f" --- {_name_latex(name)}" if name else "")
        lines += [f"{{\\Large\\bfseries {text_latex(title)}}}\\hfill student {who}", "",
                  r"\medskip", _instructions(chosen), ""]
        for index, tpl in enumerate(chosen, 1):
            lines += [f"\\subsection*{{{index}. {text_latex(tpl.title)}}}",
                      tpl.question(student, seed=seed, format="latex"), ""]
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- answers

def _answer_latex(part, value) -> str:
    symbol = sp.Symbol(part.name if part.symbol is None else part.symbol or part.name)
    exact = sp.latex(value)
    unit = f"\\,{unit_latex(part.unit)}" if part.unit else ""
    approx = str(value) if value.is_Integer else _approximate_latex(value)
    shown = f"{symbol_latex(symbol)} = "
    if not value.is_Integer and len(exact) <= 60:
        shown += f"{exact} \\approx "
    return f"${shown}{approx}{unit}$"


def answer_key_latex(students, templates: Iterable | None = None, *,
                     seed: str = DEFAULT_SEED, title: str = "Answer key") -> str:
    r"""The teacher's answer key: each student's numbers and answers (exact and ≈).

    Returns
    -------
    str
        A complete LaTeX article; it compiles with pdflatex.

    Examples
    --------
    >>> key = answer_key_latex(["s001", "s002"], ["pendulum"])
    >>> key.count(r"\subsection*{Student")
    2
    """
    chosen, roster = _templates(templates), roster_ids(students)
    lines = [*_PREAMBLE, r"\begin{document}",
             f"{{\\Large\\bfseries {text_latex(title)}}}\\hfill course seed "
             f"\\texttt{{{_name_latex(seed)}}}", "",
             f"{len(roster)} student{'s' if len(roster) != 1 else ''}, "
             f"{len(chosen)} problem{'s' if len(chosen) != 1 else ''}. Every answer is "
             r"derived by symvib from the student's own numbers; the exact value is the "
             r"reference the grading key holds.", ""]
    for student, name in roster.items():
        who = _name_latex(student) + (f" --- {_name_latex(name)}" if name else "")
        lines += [f"\\subsection*{{Student {who}}}",
                  r"\begin{list}{}{\setlength{\leftmargin}{1.6em}}"]
        for index, tpl in enumerate(chosen, 1):
            values = tpl.parameters(student, seed=seed)
            given = ", ".join(p.latex(values[p.name]) for p in tpl.givens)
            answers = tpl.answers(student, seed=seed)
            parts = "; ".join(f"({chr(97 + i)}) {_answer_latex(part, answers[part.name])}"
                              for i, part in enumerate(tpl.parts))
            lines.append(f"\\item[{index}.] \\textbf{{{text_latex(tpl.title)}}} ({given}): "
                         f"{parts}.")
        lines.append(r"\end{list}")
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- grading key

def grading_key(students, templates: Iterable | None = None, *,
                seed: str = DEFAULT_SEED) -> dict:
    """The key :func:`symvib.grade` takes: ``{"template.part": {"students": {id: value},
    "tolerance": ...}}``, each reference exact.

    Examples
    --------
    >>> key = grading_key(["s001", "s002"], ["natural_frequency"])
    >>> sorted(key)
    ['natural_frequency.f_n', 'natural_frequency.omega_n', 'natural_frequency.tau_n']
    >>> sorted(key["natural_frequency.omega_n"]["students"])
    ['s001', 's002']
    """
    chosen, roster = _templates(templates), roster_ids(students)
    key: dict = {}
    for tpl in chosen:
        answers = {student: tpl.answers(student, seed=seed) for student in roster}
        for part in tpl.parts:
            key[f"{tpl.name}.{part.name}"] = {
                "students": {s: answers[s][part.name] for s in roster},
                "tolerance": tpl.tolerance}
    return key


def _toml_string(text: str) -> str:
    return json.dumps(text, ensure_ascii=True)     # a JSON string is a TOML basic string


def grading_key_toml(students, templates: Iterable | None = None, *,
                     seed: str = DEFAULT_SEED) -> str:
    """The grading key as the KEY.toml ``symvib grade`` reads (references as SymPy text).

    Examples
    --------
    >>> print(grading_key_toml(["s001"], ["pendulum"]).splitlines()[3])
    [questions."pendulum.omega_n"]
    """
    chosen, roster = _templates(templates), roster_ids(students)
    key = grading_key(roster, chosen, seed=seed)
    lines = [f"# symvib grading key: {len(roster)} students, templates "
             f"{', '.join(t.name for t in chosen)}",
             f"# course seed {_toml_string(seed)}; answers in the units the sheet asks for",
             ""]
    for question, entry in key.items():
        part = template(question.split(".")[0]).part(question.split(".", 1)[1])
        unit = f" ({unit_text(part.unit)})" if part.unit else ""
        lines += [f"[questions.{_toml_string(question)}]",
                  f"# {part.description.replace('{}', '').strip()}{unit}",
                  f"tolerance = {entry['tolerance']!r}", "",
                  f"[questions.{_toml_string(question)}.students]"]
        lines += [f"{_toml_string(s)} = {_toml_string(sp.sstr(v))}"
                  for s, v in entry["students"].items()]
        lines.append("")
    return "\n".join(lines)
