"""Checking hand derivations: candidate reading, domain and sampling, comparison, diagnosis.

The pipeline, one module a stage: :mod:`.candidate` reads the student's answer
(text, LaTeX, SymPy or a function) with the reference's symbols;
:mod:`.domain` draws the sample points of the physical domain;
:mod:`.compare` decides, exactly first and then numerically, under the time
:mod:`.budget` of the worker process that :mod:`.sandbox` runs;
:mod:`.diagnose` names the mistake; :mod:`.verdict` holds the answer;
:mod:`.checker` is the public entry, :func:`check` and :func:`check_steps`;
:mod:`.grading` checks a whole class in parallel, :func:`grade`.
"""


from .._lazy import lazy as _lazily

#: Where each public name lives: loaded on first use, so that importing one stage
#: (say :mod:`.budget`, for the design solver) does not load the checker.
_HOMES = {
    **dict.fromkeys(["DEFAULT_TIMEOUT", "QUANTITIES", "check", "check_steps", "read_steps",
                     "reference_quantity"], "checker"),
    **dict.fromkeys(["GradeReport", "GradedAnswer", "QuestionSummary", "grade",
                     "written_parameters"], "grading"),
    **dict.fromkeys(["Counterexample", "StepsVerdict", "Verdict"], "verdict"),
}

__all__ = ["check", "check_steps", "read_steps", "reference_quantity", "Verdict", "StepsVerdict",
           "Counterexample", "QUANTITIES", "DEFAULT_TIMEOUT", "grade", "GradeReport",
           "GradedAnswer", "QuestionSummary"]


__getattr__, __dir__ = _lazily(__name__, _HOMES, __all__)
