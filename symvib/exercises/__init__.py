"""Exercises for a class: problem templates with each student's own numbers, graded by symvib.

``template(name)`` gives a :class:`Template`; for a student id it draws the
student's numbers (:meth:`~Template.parameters`), writes the problem
(:meth:`~Template.question`), derives the answers with symvib
(:meth:`~Template.answers`) and checks an answer against them
(:meth:`~Template.check`, a :class:`~symvib.Verdict`). :mod:`.documents`
writes the problem sheets and the answer key (LaTeX) and the grading key that
``symvib grade`` reads.

Examples
--------
>>> from symvib import exercises
>>> tpl = exercises.template("natural_frequency")
>>> numbers = tpl.parameters("s001")
>>> sorted(numbers)
['k', 'm']
>>> answer = tpl.answers("s001")["omega_n"]
>>> bool(tpl.check("s001", "omega_n", f"{float(answer):.4g}"))
True
"""

from .._lazy import lazy as _lazily

#: Where each public name lives: loaded on first use, so that a program that imports the
#: package without using it (the ``symvib`` command, for ``derive``) does not load them.
_HOMES = {
    **dict.fromkeys(["DEFAULT_SEED", "FORMATS", "MAX_ATTEMPTS", "Parameter", "Part", "Template",
                     "number_text", "symbol_latex"], "core"),
    **dict.fromkeys(["GRAVITY", "TEMPLATES", "template", "template_names"], "catalog"),
    **dict.fromkeys(["answer_key_latex", "approximate", "grading_key", "grading_key_toml",
                     "question_ids", "read_roster", "roster_ids", "sheet_latex", "sheet_text"],
                    "documents"),
}

__all__ = ["template", "template_names", "TEMPLATES", "Template", "Parameter", "Part",
           "DEFAULT_SEED", "MAX_ATTEMPTS", "GRAVITY", "number_text",
           "symbol_latex", "FORMATS",
           "sheet_latex", "sheet_text", "answer_key_latex", "grading_key", "grading_key_toml",
           "read_roster", "roster_ids", "question_ids", "approximate"]


__getattr__, __dir__ = _lazily(__name__, _HOMES, __all__)
