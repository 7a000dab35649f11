"""Grading a class: every student's answer to every question, checked in parallel.

:func:`grade` takes the answers (``{student: {question: answer text}}``) and a
key (``{question: reference}``) and returns a :class:`GradeReport`: one
:class:`GradedAnswer` per answer -- its :class:`~symvib.checking.verdict.Verdict`,
or the message that says why it could not be read -- a
:class:`QuestionSummary` per question, and ``.to_csv()``, ``.to_json()``,
``.summary()``.

*Parallelism.* Each answer is one call of :func:`~symvib.checking.checker.check`,
which sends its comparison to a worker process of a
:class:`~symvib.checking.sandbox.Pool`; :func:`grade` makes the calls from a
thread pool of ``workers`` threads, so that every worker is busy and no check
waits for a free one (waiting would count against its timeout). Up to
``os.cpu_count()`` workers they are the shared pool's, which :func:`check` uses
too (started once per process: a second class, or a class graded after a check,
starts no process); more get a pool of their own for the class. With
``scheduler=`` (an address ``"tcp://host:port"`` or a ``dask.distributed.Client``)
the checks run as tasks of a dask cluster instead, each in the shared pool of
the dask worker's machine (``pip install symvib[grade]``).

*Robustness.* An answer that cannot be read, or whose check times out, is
recorded with its error message; it never stops the rest of the class.

*Resuming.* ``previous=`` takes an earlier report (or the path of the JSON or
CSV file it wrote): the answers it graded with the same text against the same
reference are taken from it, not checked again (a timed-out answer is checked
again).
"""

from __future__ import annotations

import collections
import csv
import io
import json
import os
from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path

import sympy as sp

from . import sandbox
from .candidate import read_text
from .checker import _is_model, _timeout, check, default_timeout, reference_quantity
from .verdict import Counterexample, Verdict
from ..errors import CheckTimeout, ParseError, SymvibError, SymvibTypeError
from ..parsing import guarded

__all__ = ["grade", "GradeReport", "GradedAnswer", "QuestionSummary", "STATUSES"]

#: What became of an answer.
STATUSES = ("right", "wrong", "unreadable", "unanswered")

#: The options a key entry may give besides its reference, passed on to :func:`check`.
_OPTIONS = ("quantity", "x0", "v0", "case", "assumptions", "domain", "definitions", "ode",
            "tolerance", "significant_figures")

_CSV_FIELDS = ("student", "question", "answer", "status", "method", "diagnosis",
               "explanation", "error", "reference")


@dataclass(frozen=True)
class GradedAnswer:
    """One student's answer to one question and what the check made of it.

    Attributes
    ----------
    student, question, answer : str
        Who, which question, and the text as submitted.
    verdict : Verdict or None
        The check's verdict; None when the answer was unreadable or empty.
    error : str or None
        Why the answer could not be checked (a parse error, a time limit).
    timed_out : bool
        True when the error is the time limit (such an answer is checked again
        when grading resumes).
    reference : str
        The key's reference for the question as SymPy text (with the key's
        options): grading resumes from this answer only under the same key.
    """

    student: str
    question: str
    answer: str
    verdict: Verdict | None = None
    error: str | None = None
    timed_out: bool = False
    reference: str = ""

    @property
    def status(self) -> str:
        """One of :data:`STATUSES`."""
        if self.verdict is not None:
            return "right" if self.verdict.equivalent else "wrong"
        return "unreadable" if self.error is not None else "unanswered"

    def to_dict(self) -> dict:
        """JSON-ready: the fields, the status, and the verdict as its ``to_dict()``."""
        return {"student": self.student, "question": self.question, "answer": self.answer,
                "status": self.status, "error": self.error, "timed_out": self.timed_out,
                "reference": self.reference,
                "verdict": None if self.verdict is None else self.verdict.to_dict()}

    @classmethod
    def from_dict(cls, data: Mapping) -> GradedAnswer:
        """The answer back from :meth:`to_dict` (or a CSV row of :meth:`GradeReport.to_csv`)."""
        try:
            verdict = data.get("verdict")
            if verdict is None and data.get("status") in ("right", "wrong"):
                verdict = {"equivalent": data["status"] == "right", "method": data["method"],
                           "explanation": data["explanation"],
                           "diagnosis": data.get("diagnosis") or None}
            return cls(str(data["student"]), str(data["question"]), str(data["answer"]),
                       None if verdict is None else _verdict(verdict),
                       data.get("error") or None,
                       data.get("timed_out") in (True, "true", "True"),
                       str(data.get("reference") or ""))
        except (KeyError, TypeError, AttributeError, ValueError, sp.SympifyError) as error:
            raise SymvibTypeError(f"a graded answer of an earlier report cannot be read: "
                                  f"{type(error).__name__}: {error}") from None


def _verdict(data: Mapping) -> Verdict:
    counterexample = None
    if data.get("counterexample"):
        raw = data["counterexample"]
        counterexample = Counterexample(
            tuple((name, sp.Float(value, 15)) for name, value in raw["point"].items()),
            *(None if raw[side] == "undefined" else sp.Float(raw[side], 15)
              for side in ("candidate", "reference")))
    return Verdict(bool(data["equivalent"]), str(data["method"]), str(data["explanation"]),
                   counterexample, data.get("diagnosis"))


@dataclass(frozen=True)
class QuestionSummary:
    """How the class did on one question.

    Attributes
    ----------
    question : str
    right, wrong, unreadable, unanswered : int
        The number of answers of each status.
    diagnosis : str or None
        The most common diagnosis among the wrong answers (None if none was named).
    diagnosis_count : int
        How many wrong answers had it.
    """

    question: str
    right: int
    wrong: int
    unreadable: int
    unanswered: int
    diagnosis: str | None
    diagnosis_count: int = 0

    def to_dict(self) -> dict:
        """JSON-ready fields."""
        return {"question": self.question, "right": self.right, "wrong": self.wrong,
                "unreadable": self.unreadable, "unanswered": self.unanswered,
                "diagnosis": self.diagnosis, "diagnosis_count": self.diagnosis_count}


@dataclass(frozen=True)
class GradeReport:
    """The graded answers of a class, in the order of the students, then the questions.

    Attributes
    ----------
    answers : tuple of GradedAnswer
    questions : tuple of str
        The key's questions, in its order.
    reused : int
        How many answers were taken from the earlier report, not checked again.
    """

    answers: tuple
    questions: tuple
    reused: int = field(default=0, compare=False)

    def __getitem__(self, student_question: tuple) -> GradedAnswer:
        """The graded answer of ``(student, question)``."""
        for answer in self.answers:
            if (answer.student, answer.question) == tuple(student_question):
                return answer
        raise KeyError(student_question)

    @property
    def students(self) -> tuple:
        """The students, in the order of the submissions."""
        return tuple(dict.fromkeys(a.student for a in self.answers))

    def per_question(self) -> tuple:
        """A :class:`QuestionSummary` per question of the key."""
        out = []
        for question in self.questions:
            mine = [a for a in self.answers if a.question == question]
            counts = collections.Counter(a.status for a in mine)
            diagnoses = collections.Counter(a.verdict.diagnosis for a in mine
                                            if a.status == "wrong" and a.verdict.diagnosis)
            common = diagnoses.most_common(1)
            out.append(QuestionSummary(question, counts["right"], counts["wrong"],
                                       counts["unreadable"], counts["unanswered"],
                                       common[0][0] if common else None,
                                       common[0][1] if common else 0))
        return tuple(out)

    def score(self, student: str) -> int:
        """The number of questions ``student`` answered right."""
        return sum(a.status == "right" for a in self.answers if a.student == student)

    def to_csv(self) -> str:
        """One row per answer: student, question, answer, status, method, diagnosis, ..."""
        out = io.StringIO()
        writer = csv.DictWriter(out, fieldnames=_CSV_FIELDS, lineterminator="\n")
        writer.writeheader()
        for a in self.answers:
            v = a.verdict
            none = v is None
            writer.writerow({"student": a.student, "question": a.question, "answer": a.answer,
                             "status": a.status, "method": "" if none else v.method,
                             "diagnosis": "" if none else v.diagnosis or "",
                             "explanation": "" if none else v.explanation,
                             "error": a.error or "", "reference": a.reference})
        return out.getvalue()

    def to_json(self) -> str:
        """The answers (each with its verdict) and the per-question summary, as JSON."""
        return json.dumps({"questions": [q.to_dict() for q in self.per_question()],
                           "answers": [a.to_dict() for a in self.answers]}, indent=2)

    def summary(self) -> str:
        """Readable text: a line per question, then each student's score."""
        lines = [", ".join((_count(len(self.students), "student"),
                            _count(len(self.questions), "question")))]
        for q in self.per_question():
            line = (f"{q.question}: {q.right} right, {q.wrong} wrong, "
                    f"{q.unreadable} unreadable")
            if q.unanswered:
                line += f", {q.unanswered} unanswered"
            if q.diagnosis:
                line += f"; most common mistake: {q.diagnosis} ({q.diagnosis_count})"
            lines.append(line)
        for student in self.students:
            lines.append(f"{student}: {self.score(student)}/{len(self.questions)}")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.summary()

    @classmethod
    def from_json(cls, text: str) -> GradeReport:
        """The report back from :meth:`to_json`."""
        try:
            data = json.loads(text)
            questions = tuple(q["question"] for q in data["questions"])
            answers = tuple(GradedAnswer.from_dict(a) for a in data["answers"])
        except (ValueError, KeyError, TypeError) as error:
            raise SymvibTypeError(f"an earlier report cannot be read as JSON: "
                                  f"{type(error).__name__}: {error}") from None
        return cls(answers, questions)

    @classmethod
    def from_csv(cls, text: str) -> GradeReport:
        """The report back from :meth:`to_csv` (without the counterexamples)."""
        rows = list(csv.DictReader(io.StringIO(text)))
        if rows and not set(_CSV_FIELDS) <= set(rows[0]):
            raise SymvibTypeError("an earlier report in CSV needs the columns "
                                  f"{', '.join(_CSV_FIELDS)}; got {', '.join(rows[0])}")
        answers = tuple(GradedAnswer.from_dict(row) for row in rows)
        return cls(answers, tuple(dict.fromkeys(a.question for a in answers)))

    @classmethod
    def load(cls, path) -> GradeReport:
        """Read a report that :meth:`to_json` or :meth:`to_csv` wrote to ``path``."""
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as error:
            raise SymvibTypeError(f"cannot read the earlier report {str(path)!r}: "
                                  f"{error.strerror or error}") from None
        return cls.from_json(text) if text.lstrip().startswith("{") else cls.from_csv(text)


def _count(number: int, noun: str) -> str:
    return f"{number} {noun}" + ("" if number == 1 else "s")


# --------------------------------------------------------------------------- the key

def _question(question, entry) -> tuple:
    """``(reference, options)`` for :func:`check`, validated once for the whole class."""
    if isinstance(entry, Mapping):
        unknown = set(entry) - {"reference", "model", *_OPTIONS}
        if unknown or ("reference" in entry) == ("model" in entry):
            raise SymvibTypeError(
                f"key[{question!r}] must give either 'reference' or 'model' (with "
                f"'quantity'), and only the options {', '.join(_OPTIONS)}; got "
                f"{sorted(entry)}")
        options = {k: v for k, v in entry.items() if k in _OPTIONS}
        reference = entry.get("reference", entry.get("model"))
    else:
        reference, options = entry, {}
    try:
        if _is_model(reference):
            if "quantity" not in options:
                raise SymvibTypeError(f"key[{question!r}]: a model needs a 'quantity'")
            value = reference_quantity(reference, options["quantity"], x0=options.get("x0"),
                                       v0=options.get("v0"), case=options.get("case"))
        elif isinstance(reference, str):
            value = reference = read_text(reference)[0]
        else:
            value = reference
    except SymvibError as error:
        raise type(error)(f"key[{question!r}]: {error}") from None
    shown = sp.sstr(value) if isinstance(value, sp.Basic) else repr(value)
    extra = ", ".join(f"{k}={v!r}" for k, v in sorted(options.items()) if k != "quantity")
    return reference, options, shown + (f" ({extra})" if extra else "")


def _prepare(question, entry):
    """``_question`` of an entry, or ``{student: _question}`` for ``{"students": {...}}``."""
    if not (isinstance(entry, Mapping) and "students" in entry):
        return _question(question, entry)
    students = entry["students"]
    if not isinstance(students, Mapping) or not students or {"reference", "model"} & set(entry):
        raise SymvibTypeError(f"key[{question!r}]['students'] must map student ids to their "
                              "own references, in place of 'reference' or 'model'")
    options = {k: v for k, v in entry.items() if k != "students"}
    return {str(student): _question(question, {"reference": reference, **options})
            for student, reference in students.items()}


def _reference_of(prepared: dict, student: str, question: str) -> tuple:
    entry = prepared[question]
    if not isinstance(entry, dict):
        return entry
    if student not in entry:
        raise SymvibTypeError(f"key[{question!r}] has references per student but none for "
                              f"student {student!r}; make the key for the whole roster")
    return entry[student]


def _submissions(submissions, questions) -> list:
    if not isinstance(submissions, Mapping):
        raise SymvibTypeError("submissions must map student ids to {question: answer}, got "
                              f"{type(submissions).__name__}")
    jobs = []
    for student, answers in submissions.items():
        if not isinstance(answers, Mapping):
            raise SymvibTypeError(f"submissions[{student!r}] must map questions to answers, "
                                  f"got {type(answers).__name__}")
        extra = [q for q in answers if q not in questions]
        if extra:
            raise SymvibTypeError(f"student {student!r} answers {extra[0]!r}, which the key "
                                  f"does not have (it has {', '.join(questions)})")
        for question in questions:
            answer = answers.get(question)
            jobs.append((str(student), question, "" if answer is None else str(answer)))
    return jobs


# --------------------------------------------------------------------------- grading

def written_parameters(answer: str, model) -> set[str]:
    """The parameters a model file gives values for that ``answer`` writes as symbols.

    A model file's numbers are substituted into the reference, except for these:
    ``sqrt(k_t/J)`` is compared with the symbolic ωn of a file that gives J and
    k_t values, ``5`` with the number, ``sqrt(k_t/2)`` with the reference in k_t.
    """
    valued = {symbol.name for symbol in model.substituted()}
    if not valued:
        return set()
    try:
        expr, _ = read_text(answer, symbols=[p.symbol for p in model.parameters],
                            coordinate=model.body.x)
    except SymvibError:          # check() reads it again and says what is wrong with it
        return set()
    return {symbol.name for symbol in expr.free_symbols} & valued


def _is_model_file(reference) -> bool:
    return all(callable(getattr(reference, name, None))
               for name in ("free_body", "substituted", "initial_conditions"))


def _for_answer(answer: str, reference, options: dict) -> tuple:
    """A model file's reference in the symbols ``answer`` writes (as ``check --model`` does)."""
    if not _is_model_file(reference):
        return reference, options
    keep = written_parameters(answer, reference)
    x0, v0 = reference.initial_conditions(keep=keep)
    options = {"x0": x0, "v0": v0, **{k: v for k, v in options.items() if v is not None}}
    return reference.free_body(keep=keep), options


def _grade_one(student: str, question: str, answer: str, reference, options: dict,
               timeout: float | None, pool=None) -> GradedAnswer:
    """Check one answer; any error becomes the answer's error message, never the caller's."""
    if not answer.strip():
        return GradedAnswer(student, question, answer)
    try:
        reference, options = _for_answer(answer, reference, options)
        verdict = check(answer, reference, timeout=timeout, pool=pool, **options)
    except CheckTimeout as error:
        return GradedAnswer(student, question, answer, error=str(error), timed_out=True)
    except SymvibError as error:
        return GradedAnswer(student, question, answer, error=str(error))
    except Exception as error:          # a defect: recorded, and the class goes on
        return GradedAnswer(student, question, answer,
                            error=f"internal error: {type(error).__name__}: {error}")
    return GradedAnswer(student, question, answer, verdict)


#: The most worker processes grade starts on one machine (each holds a Python and SymPy).
MAX_WORKERS = 64


def _workers(value) -> int:
    if value is None:
        return os.cpu_count() or 1
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise SymvibTypeError(f"workers must be a positive whole number, got {value!r}")
    if value > MAX_WORKERS:
        raise SymvibTypeError(f"workers must be at most {MAX_WORKERS} (one worker process "
                              f"each), got {value}; use a dask scheduler beyond one machine")
    return value


def _previous(value) -> dict:
    if value is None:
        return {}
    report = value if isinstance(value, GradeReport) else GradeReport.load(value)
    return {(a.student, a.question, a.answer, a.reference): a for a in report.answers
            if not a.timed_out}


@guarded("grading the answers", ParseError)
def grade(submissions: Mapping, key: Mapping, *, workers: int | None = None,
          timeout: float | None = None, previous=None, scheduler=None) -> GradeReport:
    """Check every student's answer to every question, in parallel.

    Parameters
    ----------
    submissions : dict
        ``{student: {question: answer text}}``; a question a student left out
        (or an empty answer) is "unanswered".
    key : dict
        ``{question: reference}``: a reference as :func:`check` takes it (text,
        LaTeX, a SymPy object), or a dict ``{"model": model, "quantity": name}``
        (with optional ``x0``, ``v0``, ``case``, ``assumptions``, ``domain``,
        ``definitions``, ``ode``, ``tolerance``, ``significant_figures``), or
        ``{"reference": ..., options}``, or ``{"students": {student: reference},
        options}`` when each student has numbers of their own (the key
        :mod:`symvib.exercises` writes).
    workers : int, optional
        Checks at once: threads, each feeding a worker process (``os.cpu_count()``
        by default: the shared pool's; more start a pool of their own).
    timeout : float, optional
        Seconds each answer's check may take (by default :func:`check`'s, on the
        machine that runs it: 5 s, or ``SYMVIB_CHECK_TIMEOUT``, which adds wall
        time but no CPU for the stages, :func:`~symvib.checking.checker.stage_seconds`).
    previous : GradeReport or path, optional
        An earlier report, or the JSON or CSV file it was written to: its
        answers with the same text, graded against the same reference, are
        reused, not checked again (timed-out ones are checked again).
    scheduler : str or dask.distributed.Client, optional
        Run the checks on a dask cluster (``"tcp://host:port"`` or a client).

    Returns
    -------
    GradeReport

    Raises
    ------
    SymvibTypeError
        For submissions or a key of the wrong shape, an answer to a question
        the key does not have, bad options, or a key with references per
        student that has none for a student who submitted.
    ParseError
        For a reference in the key that is not a formula (the answers' own
        errors are recorded in the report instead).

    Examples
    --------
    >>> report = grade({"ann": {"wn": "sqrt(k/m)"}, "bob": {"wn": "sqrt(m/k)"}},
    ...                {"wn": "sqrt(k/m)"}, workers=1)
    >>> report["ann", "wn"].status, report["bob", "wn"].status
    ('right', 'wrong')
    >>> print(report.summary())
    2 students, 1 question
    wn: 1 right, 1 wrong, 0 unreadable; most common mistake: factor (1)
    ann: 1/1
    bob: 0/1
    """
    _timeout(default_timeout() if timeout is None else timeout)   # refused now, not per answer
    size = _workers(workers)
    if not isinstance(key, Mapping) or not key:
        raise SymvibTypeError(f"key must map question ids to references, got {key!r}")
    questions = tuple(str(q) for q in key)
    prepared = {str(q): _prepare(q, entry) for q, entry in key.items()}
    jobs = _submissions(submissions, questions)
    done = _previous(previous)
    references = {job: _reference_of(prepared, job[0], job[1]) for job in jobs}
    shown = {job: references[job][2] for job in jobs}
    todo = [job for job in jobs if (*job, shown[job]) not in done]
    if scheduler is not None:
        results = _on_dask(scheduler, todo, references, timeout)
    else:
        results = _on_threads(size, todo, references, timeout)
    graded = {job: replace(result, reference=shown[job]) for job, result in zip(todo, results)}
    answers = tuple(graded[job] if job in graded else done[(*job, shown[job])]
                    for job in jobs)
    return GradeReport(answers, questions, reused=len(jobs) - len(todo))


def _on_threads(size: int, todo: list, references: dict, timeout: float | None) -> list:
    if not todo:
        return []
    if size <= (os.cpu_count() or 1):     # the shared pool's workers are enough: no new process
        sandbox.start()              # all its workers import SymPy at once, before the clock runs
        return _fed(size, todo, references, timeout, None)
    with sandbox.Pool(size) as pool:
        pool.start()
        return _fed(size, todo, references, timeout, pool)


def _fed(size: int, todo: list, references: dict, timeout: float | None, pool) -> list:
    """The answers checked from ``size`` threads, each job in a worker of ``pool``."""
    with ThreadPoolExecutor(max_workers=size, thread_name_prefix="symvib-grade") as threads:
        futures = [threads.submit(_grade_one, *job, *references[job][:2], timeout, pool)
                   for job in todo]
        return [future.result() for future in futures]


def _on_dask(scheduler, todo: list, references: dict, timeout: float | None) -> list:
    if not isinstance(scheduler, str) and not callable(getattr(scheduler, "submit", None)):
        raise SymvibTypeError("scheduler must be a dask scheduler address like "
                              f"'tcp://host:8786' or a dask Client, got {scheduler!r}")
    try:
        from dask.distributed import Client
    except ImportError:
        raise SymvibTypeError("scheduler= needs dask.distributed: pip install "
                              "'symvib[grade]' (or dask distributed)") from None
    client = scheduler if isinstance(scheduler, Client) else None
    if client is None:
        if not isinstance(scheduler, str):
            raise SymvibTypeError("scheduler must be a dask scheduler address like "
                                  f"'tcp://host:8786' or a dask Client, got {scheduler!r}")
        client = Client(scheduler)
    try:
        futures = [client.submit(_grade_one, *job, *references[job][:2], timeout, pure=False)
                   for job in todo]
        return client.gather(futures)
    finally:
        if client is not scheduler:
            client.close()
