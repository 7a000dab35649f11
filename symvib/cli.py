"""The ``symvib`` command: a thin front end over the library.

``symvib derive [MODEL.toml | NAME]`` prints the derivation of a model file or
of a shipped example (the lecture note's damped spring-mass system of Fig. 3 by
default), as text, LaTeX, Markdown or JSON, or compiles it to a PDF;
``symvib models`` lists the shipped examples. Errors on bad input print one
line on stderr and exit with status 2, never a traceback.

Each subcommand is one ``_add_<name>(commands)`` function that adds its
subparser and sets ``run``, the function that carries it out; to add a
command, write such a function and list it in :data:`COMMANDS`.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import textwrap
from collections.abc import Callable
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:                                   # pragma: no cover
    import tomli as tomllib

import sympy as sp

# the package symvib.checking loads the checker on first use of one of its names (and the
# checker starts its worker process): symvib derive, models and plot never load it
from . import checking, exercises
from .decimals import DEFAULT_DIGITS, quantity_unit
from .errors import ModelError, SymvibError, SymvibTypeError
from .latex import inline_text, parameter_latex, unit_text
from .modelfile import ModelFile, example_path, load_model
from .units import as_written, split_quantity
from .models import MODELS
from .parsing import guarded
from .system import System

__all__ = ["main", "COMMANDS"]

_FORMATS = ("text", "latex", "markdown", "json")
_DEFAULT_MODEL = "damped"
_PDFLATEX_TIMEOUT = 120


class _Failure(Exception):
    """A failure of the command itself (a file it cannot write, pdflatex), for one line."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line on stderr, exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


#: A decimal (``0.01``, ``-2.5e-3``) or a fraction (``1/2``) on the command line.
_NUMBER = re.compile(r"\s*(?P<decimal>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*\Z"
                     r"|\s*(?P<p>[-+]?\d+)\s*/\s*(?P<q>\d+)\s*\Z")
#: Bounds on a number option: ``|value| <= 1e300``, ``>= 1e-300`` unless 0, at most
#: 300 digits (those of ``parse``); beyond them ``Fraction`` builds huge integers.
_MAGNITUDE = 300
_DIGITS = 300


def _number(text: str) -> Fraction:
    """An exact number from a decimal or fraction literal (never ``eval``), within bounds."""
    match = _NUMBER.match(text)
    if match is None:
        raise argparse.ArgumentTypeError(f"expected a number such as 0.01 or 1/2, got {text!r}")
    beyond = argparse.ArgumentTypeError(
        f"the number {text.strip()[:30]} is beyond the bounds: numbers from "
        f"1e-{_MAGNITUDE} to 1e{_MAGNITUDE} in size (and 0) are accepted")
    parts = [match["decimal"]] if match["decimal"] else [match["p"], match["q"]]
    for part in parts:
        try:
            digits = Decimal(part).as_tuple().digits
        except InvalidOperation:            # an exponent past what decimal holds
            raise beyond from None
        if len(digits) > _DIGITS:
            raise argparse.ArgumentTypeError(f"the number {text.strip()[:20]}... has "
                                             f"{len(digits)} digits; at most {_DIGITS} are "
                                             "accepted")
    if match["decimal"]:
        size = Decimal(match["decimal"]).copy_abs()     # no context: no Overflow
        if not size:
            return Fraction(0)
        if not Decimal(f"1e-{_MAGNITUDE}") <= size <= Decimal(f"1e{_MAGNITUDE}"):
            raise beyond
        return Fraction(Decimal(match["decimal"]))
    if int(match["q"]) == 0:
        raise argparse.ArgumentTypeError(f"{text.strip()} divides by zero")
    value = Fraction(int(match["p"]), int(match["q"]))
    if value and not Fraction(1, 10**_MAGNITUDE) <= abs(value) <= 10**_MAGNITUDE:
        raise beyond
    return value


class _Version(argparse.Action):
    """``--version``: the installed version, looked up (importlib.metadata) only when asked."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, **_):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS,
                         help="show the version and exit")

    def __call__(self, parser, namespace, values, option_string=None):
        print(f"symvib {_version()}")                 # on stdout, as argparse's version
        parser.exit()


def _version() -> str:
    from importlib import metadata      # standard library; 20 ms that only --version needs

    try:
        return metadata.version("symvib")
    except metadata.PackageNotFoundError:   # pragma: no cover - run from a source tree
        return "unknown"


# --------------------------------------------------------------------------- derive

def _add_derive(commands) -> None:
    d = commands.add_parser(
        "derive", help="derive a model step by step",
        description="Derive a model step by step: from the forces on the free body to the "
                    "free and forced response.")
    d.add_argument("model", nargs="?", default=_DEFAULT_MODEL, metavar="MODEL.toml | NAME",
                   help="a model file, or a shipped example "
                        f"({', '.join(MODELS)}); default: {_DEFAULT_MODEL} (Fig. 3)")
    d.add_argument("--x0", type=_number, help="initial displacement (a number)")
    d.add_argument("--v0", type=_number, help="initial velocity (a number)")
    d.add_argument("--digits", type=int, default=DEFAULT_DIGITS, metavar="N",
                   help="significant figures of the decimals (with units) that a numeric "
                        f"model's results also get (1 to 30; default {DEFAULT_DIGITS})")
    d.add_argument("--cross-check", action="store_true",
                   help="also solve each free response with sympy.dsolve and require the "
                        "same result (about a second per damping case); without it each "
                        "response is checked in the equation of motion and the initial "
                        "conditions")
    output = d.add_mutually_exclusive_group()
    output.add_argument("--format", choices=_FORMATS, default="text",
                        help="text (default, wrapped to the terminal), latex (the whole "
                             "document; --fragment for the align block alone), markdown or json")
    output.add_argument("--pdf", action="store_true",
                        help="compile the LaTeX document with pdflatex into FILE.pdf "
                             "(-o FILE; default: the model's name); -o FILE.tex keeps the "
                             "LaTeX source as FILE.tex beside FILE.pdf")
    d.add_argument("--fragment", action="store_true",
                   help="with --format latex: only the align environment of the steps")
    d.add_argument("-o", "--output", metavar="FILE",
                   help="write to FILE instead of standard output")
    d.set_defaults(run=_derive)


def _model(argument: str) -> ModelFile:
    """The model a ``MODEL.toml | NAME`` argument names: a file, or a standard model.

    ``derive`` and ``check --model`` both read their argument here, so every name
    ``symvib models`` lists works in both. A shipped example is read once per
    process (:attr:`symvib.models.StandardModel.model_file`; a ModelFile is
    immutable), a file every time.
    """
    path = Path(argument)
    if argument.endswith(".toml") or "/" in argument or os.sep in argument or path.is_file():
        return load_model(path)
    example_path(argument)                  # its error names the shipped examples
    return MODELS[argument].model_file


def _derive(args) -> int:
    if args.fragment and args.format != "latex":
        raise _Failure("--fragment goes with --format latex")
    pdflatex = _pdflatex() if args.pdf else None
    model = _model(args.model)
    try:
        derivation = model.derive(x0=args.x0, v0=args.v0, digits=args.digits,
                                  cross_check=args.cross_check)
    except SymvibError as exc:
        raise _Failure(f"{args.model}: {exc}") from exc
    if args.pdf:
        target, source = _pdf_targets(args.output, Path(model.source).stem)
        document = model.to_document(derivation)
        _compile(pdflatex, document, target)
        if source is not None:
            _write(document.rstrip("\n"), str(source))
        print(f"wrote {source} and {target}" if source is not None else f"wrote {target}")
        return 0
    if args.format == "text":
        values = [_parameter_text(p) for p in model.parameters if p.value is not None]
        width = max(shutil.get_terminal_size((80, 24)).columns, 40)
        numbers = "\n".join(textwrap.wrap(f"with {', '.join(values)}", width)) + "\n\n" \
            if values and model.substitute else ""
        text = f"{model.heading()}\n\n{numbers}{derivation.to_text()}"
    elif args.format == "latex":
        text = derivation.to_latex() if args.fragment else model.to_document(derivation)
    elif args.format == "markdown":
        text = derivation.to_markdown(
            heading=model.heading(),
            parameters=[parameter_latex(p.symbol, None if p.value is None else
                                        as_written(p.value), p.unit, p.description)
                        for p in model.parameters])
    else:
        text = _json(model, derivation)
    _write(text.rstrip("\n"), args.output)
    return 0


def _parameter_text(parameter) -> str:
    """``k = 50 N/m``, the name and unit as a textbook prints them (``F₀``, ``kg·m²``)."""
    unit = f" {unit_text(parameter.unit)}" if parameter.unit else ""
    value = as_written(parameter.value)
    shown = format(float(parameter.value), ".15g") if value.is_Float else sp.sstr(value)
    if value.is_Mul and any(isinstance(a, sp.Pow) and a.base == 10 for a in value.args):
        mantissa, power = value.args                 # 8·10¹⁰, as as_written writes it
        shown = f"{mantissa}\u00b710{str(power.exp).translate(_UP)}"
    return f"{inline_text(parameter.symbol)} = {shown}{unit}"


_UP = str.maketrans("0123456789-", "\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207b")


def _json(model: ModelFile, derivation) -> str:
    """The derivation's JSON under the model's title, figure and parameters."""
    steps = json.loads(derivation.to_json())
    return json.dumps({
        "model": {
            "title": model.title, "figure": model.figure,
            "parameters": [
                {"name": p.symbol.name, "latex": parameter_latex(p.symbol).strip("$"),
                 "value": None if p.value is None else str(p.value),
                 "unit": p.unit, "description": p.description}
                for p in model.parameters],
        },
        **steps,
    }, indent=2, ensure_ascii=False)


def _pdf_targets(output: str | None, stem: str) -> tuple[Path, Path | None]:
    """The PDF to write and the LaTeX source to keep (for ``-o FILE.tex``), or None."""
    target = Path(output) if output else Path(f"{stem}.pdf")
    if target.suffix.lower() == ".tex":
        return target.with_suffix(".pdf"), target
    if target.suffix.lower() == ".pdf":
        return target, None
    return target.with_name(target.name + ".pdf"), None


def _pdflatex() -> str:
    found = shutil.which("pdflatex")
    if found is None:
        raise _Failure("--pdf needs pdflatex, which is not installed (Debian: apt install "
                       "texlive-latex-base texlive-latex-recommended)")
    return found


def _compile(pdflatex: str, source: str, target: Path) -> None:
    """Run pdflatex on ``source`` in a temporary directory; copy the PDF to ``target``."""
    with tempfile.TemporaryDirectory(prefix="symvib-") as work:
        (Path(work) / "derivation.tex").write_text(source, encoding="utf-8")
        try:
            done = subprocess.run(
                [pdflatex, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
                 "derivation.tex"],
                cwd=work, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                errors="replace", timeout=_PDFLATEX_TIMEOUT)
        except subprocess.TimeoutExpired:
            raise _Failure(f"pdflatex did not finish within {_PDFLATEX_TIMEOUT} s") from None
        pdf = Path(work) / "derivation.pdf"
        if done.returncode != 0 or not pdf.is_file():
            first = next((line for line in done.stdout.splitlines() if line.startswith("!")),
                         f"exit status {done.returncode}")
            raise _Failure(f"pdflatex could not compile the document: {first.lstrip('! ')}")
        try:
            shutil.copyfile(pdf, target)
        except OSError as exc:
            raise _Failure(f"cannot write {str(target)!r}: {exc.strerror or exc}") from None


def _write(text: str, output: str | None) -> None:
    if not output:
        print(text)
        return
    try:
        with open(output, "w", encoding="utf-8") as handle:
            handle.write(text + "\n")
    except OSError as exc:
        raise _Failure(f"cannot write {output!r}: {exc.strerror or exc}") from None


# --------------------------------------------------------------------------- models

def _add_models(commands) -> None:
    m = commands.add_parser(
        "models", help="list the shipped example models",
        description="List the shipped example model files: name, figure of the lecture note, "
                    "title and path. Pass a name to 'symvib derive' or 'symvib check "
                    "--model'.")
    m.set_defaults(run=_models)


def _models(_args) -> int:
    rows = [(name, entry.figure or "-", entry.title, str(entry.path))
            for name, entry in MODELS.items()]
    widths = [max(len(row[i]) for row in rows) for i in range(3)]
    for row in rows:
        print("  ".join(f"{cell:<{w}}" for cell, w in zip(row, widths)) + "  " + row[3])
    return 0


# --------------------------------------------------------------------------- check

def _add_check(commands) -> None:
    c = commands.add_parser(
        "check", help="check a hand derivation or result",
        description="Check a result (text or LaTeX) against a reference, or against a "
                    "model's quantity, or every step of a derivation file. Exit status: "
                    "0 equivalent, 1 not equivalent, 2 error.")
    c.add_argument("candidate", nargs="?", metavar="CANDIDATE",
                   help="the answer to check, as text or LaTeX (omit with --steps)")
    c.add_argument("reference", nargs="?", metavar="REFERENCE",
                   help="the right result, as text or LaTeX (or use --model and --quantity)")
    c.add_argument("--model", metavar="MODEL.toml | NAME",
                   help="a model file or shipped example whose quantity is the reference")
    c.add_argument("--quantity", choices=_Quantities(), metavar="QUANTITY",
                   help="with --model: one of %(choices)s")
    c.add_argument("--steps", metavar="FILE",
                   help="a derivation, one step per line: report the first that does not follow")
    c.add_argument("--x0", help="initial displacement of a response quantity")
    c.add_argument("--v0", help="initial velocity of a response quantity")
    c.add_argument("--case", help="damping case of a response quantity")
    c.add_argument("--timeout", type=float, default=None, metavar="SECONDS",
                   help="time limit per check")
    c.add_argument("--unit", metavar="UNIT",
                   help="the reference's unit (rad/s, Hz, m, lbf/in, ...): a numeric answer "
                        "must then give a unit of the same kind, such as \"3.94 Hz\"")
    c.add_argument("--sig-figs", type=int, default=None, metavar="N",
                   help="require one number with N significant figures (STACK's NumSigFigs)")
    c.add_argument("--format", choices=("text", "json"), default="text")
    c.set_defaults(run=_check)


class _Quantities:
    """The choices of ``check --quantity``, :data:`symvib.checking.QUANTITIES`, read when
    the option is given or the help printed: building the parser does not load the checker."""

    def __contains__(self, name) -> bool:
        return name in checking.QUANTITIES

    def __iter__(self):
        return iter(checking.QUANTITIES)


def _check(args) -> int:
    options = {} if args.timeout is None else {"timeout": args.timeout}
    if args.unit is not None:
        options["unit"] = args.unit
    if args.sig_figs is not None:
        options["significant_figures"] = args.sig_figs
    text, status = _run_check_command(
        args.candidate, args.reference, model_path=args.model, quantity=args.quantity,
        steps_path=args.steps, fmt=args.format, x0=args.x0, v0=args.v0, case=args.case,
        **options)
    print(text)
    return status


def _run_check_command(candidate: str | None, reference: str | None, *, model_path=None,
                      quantity: str | None = None, steps_path=None, fmt: str = "text",
                      x0: str | None = None, v0: str | None = None, case: str | None = None,
                      timeout: float | None = None, unit: str | None = None,
                      significant_figures: int | None = None) -> tuple[str, int]:
    """Run ``symvib check`` and return ``(output, exit status)``.

    Parameters
    ----------
    candidate : str or None
        The answer as text or LaTeX (None with ``steps_path``).
    reference : str or None
        The right result as text or LaTeX; or None with ``model_path`` and
        ``quantity``.
    model_path : str, optional
        A model file (``.toml``, read by :func:`symvib.modelfile.load_model`) or
        the name of a standard model (``damped``, ``harmonic``, ...; see
        :data:`symvib.models.MODELS`). Its numeric values are substituted into
        the reference, except for the parameters the candidate writes as symbols.
    quantity : str, optional
        With a model: one of :data:`QUANTITIES`.
    steps_path : str, optional
        A file with one step of a derivation per line (blank lines and lines
        starting with ``#`` or ``%`` are skipped); checked with :func:`check_steps`.
    fmt : {"text", "json"}
    x0, v0, case : str, optional
        Initial conditions and damping case of a model's response.
    timeout : float
        Seconds per check.
    unit : str, optional
        The reference's unit; the answer then gives its own (``"3.94 Hz"``).
    significant_figures : int, optional
        Require one number with this many significant figures (``--sig-figs``).

    Returns
    -------
    (str, int)
        The report, and 0 if equivalent (every step follows), 1 if not.

    Raises
    ------
    SymvibError
        For bad input (the command prints it and exits with status 2).

    Examples
    --------
    >>> text, status = _run_check_command("sqrt(k/m)", None, model_path="damped",
    ...                                   quantity="natural_frequency")
    >>> status, text.splitlines()[0]
    (0, 'equivalent (exact)')
    """
    if fmt not in ("text", "json"):
        raise SymvibTypeError(f"format must be 'text' or 'json', got {fmt!r}")
    if steps_path is not None:
        if candidate is not None:
            raise SymvibTypeError("give either a candidate or a steps file, not both")
        if reference is not None or model_path is not None:
            raise SymvibTypeError("a steps file is checked on its own: drop the reference "
                                  "and --model")
        result = checking.check_steps(_read_steps(steps_path), timeout=timeout)
        output = result.to_text() if fmt == "text" else json.dumps(result.to_dict(), indent=2)
        return output, 0 if result.follows else 1
    if candidate is None:
        raise SymvibTypeError("give the candidate answer to check")
    if model_path is not None:
        if reference is not None:
            raise SymvibTypeError("give either a reference or --model with --quantity, not both")
        if quantity is None:
            raise SymvibTypeError("--model needs --quantity, one of "
                                  f"{', '.join(checking.QUANTITIES)}")
        model = _model(str(model_path))
        if isinstance(model.body, System):        # several coordinates: symvib.modelfile_mdof
            raise ModelError(f"check --model takes a model of one coordinate; {model_path} has "
                             f"{len(model.body.coordinates)}: symvib derive {model_path} "
                             "derives its frequencies and modes")
        if unit is None and split_quantity(candidate)[1] is not None:
            unit = quantity_unit(model, quantity)       # "3.94 Hz" against the file's units
        keep = _written(candidate, model)
        initial = model.initial_conditions(keep=keep)
        x0 = x0 if x0 is not None else initial[0]
        v0 = v0 if v0 is not None else initial[1]
        verdict = checking.check(candidate, model.free_body(keep=keep), quantity=quantity,
                                 x0=x0, v0=v0, case=case, timeout=timeout, unit=unit,
                                 significant_figures=significant_figures)
    else:
        if reference is None:
            raise SymvibTypeError("give a reference, or --model with --quantity")
        if quantity is not None or x0 is not None or v0 is not None:
            raise SymvibTypeError("--quantity, --x0 and --v0 go with --model")
        verdict = checking.check(candidate, reference, case=case, timeout=timeout, unit=unit,
                                 significant_figures=significant_figures)
    output = verdict.to_text() if fmt == "text" else json.dumps(verdict.to_dict(), indent=2)
    return output, 0 if verdict.equivalent else 1


def _read_steps(path) -> dict:
    """The steps file as :func:`read_steps` reads it, so that errors name the line."""
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read(256 * 1024 + 1)
    except OSError as error:
        raise SymvibTypeError(f"cannot read the steps file {str(path)!r}: "
                              f"{error.strerror or error}") from None
    if len(text) > 256 * 1024:
        raise SymvibTypeError(f"the steps file {str(path)!r} is larger than 256 KiB")
    return checking.read_steps(text)


def _written(candidate: str, model: ModelFile) -> set[str]:
    """The parameters with numeric values that the candidate writes as symbols
    (:func:`symvib.checking.grading.written_parameters`)."""
    return checking.written_parameters(candidate, model)


# --------------------------------------------------------------------------- grade

def _add_grade(commands) -> None:
    g = commands.add_parser(
        "grade", help="check a class's answers against a key",
        description="Check every student's answer to every question against the key, in "
                    "parallel. KEY.toml has a table per question: [questions.q1] with "
                    "reference = \"sqrt(k/m)\", or model = \"damped\" (a shipped example or "
                    "a model file) and quantity = \"natural_frequency\". SUBMISSIONS.csv has "
                    "a 'student' column and a column per question. A question may instead give each "
                    "student's own reference in a [questions.q1.students] table (the key "
                    "'symvib exercises key' writes).")
    g.add_argument("key", metavar="KEY.toml", help="the questions and their references")
    g.add_argument("submissions", metavar="SUBMISSIONS.csv",
                   help="one row per student: a 'student' column, a column per question")
    g.add_argument("--format", choices=("text", "csv", "json"), default="text")
    g.add_argument("-o", "--output", metavar="FILE", help="write the report to FILE")
    g.add_argument("--workers", type=int, default=None, metavar="N",
                   help="worker processes (default: the number of cores)")
    g.add_argument("--timeout", type=float, default=None, metavar="SECONDS",
                   help="time limit per answer (default 5, or SYMVIB_CHECK_TIMEOUT)")
    g.add_argument("--resume", metavar="REPORT", help="an earlier JSON or CSV report: its "
                   "answers are not checked again")
    g.set_defaults(run=_grade)


_KEY_OPTIONS = ("reference", "model", "quantity", "x0", "v0", "case", "tolerance",
                "significant_figures")


def _read_key(path: str) -> dict:
    """The key of a KEY.toml, as :func:`symvib.grade` takes it."""
    try:
        with open(path, "rb") as handle:
            data = tomllib.load(handle)
    except OSError as error:
        raise SymvibTypeError(f"cannot read the key {path!r}: {error.strerror or error}") \
            from None
    except tomllib.TOMLDecodeError as error:
        raise SymvibTypeError(f"the key {path!r} is not TOML: {error}") from None
    questions = data.get("questions")
    if not isinstance(questions, dict) or not questions or set(data) != {"questions"}:
        raise SymvibTypeError(f"the key {path!r} must hold only [questions.<id>] tables, "
                              "each with reference = \"...\" or model = and quantity =")
    key = {}
    for question, entry in questions.items():
        where = f"{path}: [questions.{question}]"
        if isinstance(entry, dict) and "students" in entry:
            key[question] = _per_student(where, entry)
            continue
        if not isinstance(entry, dict) or set(entry) - set(_KEY_OPTIONS) \
                or ("reference" in entry) == ("model" in entry):
            raise SymvibTypeError(f"{where} must give reference = \"...\" or model = with "
                                  f"quantity =, and only {', '.join(_KEY_OPTIONS)}")
        if not all(isinstance(v, (str, int, float)) and not isinstance(v, bool)
                   for v in entry.values()):
            raise SymvibTypeError(f"{where}: every value must be text or a number")
        entry = dict(entry)
        if "model" in entry:
            model = str(entry["model"])
            if not os.path.isabs(model) and model.endswith(".toml"):
                model = os.path.join(os.path.dirname(path), model)
            try:
                entry["model"] = _model(model)
            except SymvibError as error:
                raise type(error)(f"{where}: {error}") from None
        key[question] = entry
    return key


def _per_student(where: str, entry: dict) -> dict:
    """A [questions.<id>] entry with a .students table: each student's own reference."""
    students = entry["students"]
    if not isinstance(students, dict) or not students or set(entry) - {"students", "tolerance"}:
        raise SymvibTypeError(f"{where}: a [...students] table maps student ids to their "
                              "references; beside it only tolerance = is allowed")
    values = [*students.values(), *(v for k, v in entry.items() if k != "students")]
    if not all(isinstance(v, (str, int, float)) and not isinstance(v, bool) for v in values):
        raise SymvibTypeError(f"{where}: every reference and option must be text or a number")
    return dict(entry)


def _read_submissions(path: str) -> dict:
    """``{student: {question: answer}}`` from a CSV with a 'student' column."""
    try:
        with open(path, encoding="utf-8-sig", newline="") as handle:
            rows = list(csv.reader(handle))
    except OSError as error:
        raise SymvibTypeError(f"cannot read the submissions {path!r}: "
                              f"{error.strerror or error}") from None
    except (UnicodeDecodeError, csv.Error) as error:
        raise SymvibTypeError(f"the submissions {path!r} are not a CSV file: {error}") from None
    if not rows or "student" not in rows[0]:
        raise SymvibTypeError(f"the submissions {path!r} need a header row with a 'student' "
                              "column and a column per question")
    header = rows[0]
    submissions: dict = {}
    for line, row in enumerate(rows[1:], start=2):
        if not any(cell.strip() for cell in row):
            continue
        if len(row) != len(header):
            raise SymvibTypeError(f"{path}, line {line}: {len(row)} cells, the header has "
                                  f"{len(header)}")
        answers = dict(zip(header, row))
        student = answers.pop("student").strip()
        if not student or student in submissions:
            raise SymvibTypeError(f"{path}, line {line}: "
                                  + ("no student id" if not student else
                                     f"student {student!r} appears twice"))
        submissions[student] = answers
    return submissions


def _grade(args) -> int:
    if args.workers is not None and args.workers < 1:
        raise SymvibTypeError(f"--workers must be at least 1, got {args.workers}")
    key = _read_key(args.key)
    report = checking.grade(_read_submissions(args.submissions), key, workers=args.workers,
                            timeout=args.timeout, previous=args.resume)
    text = {"text": report.summary, "csv": report.to_csv, "json": report.to_json}[
        args.format]()
    _write(text.rstrip("\n"), args.output)
    return 0


# --------------------------------------------------------------------------- plot

def _add_plot(commands) -> None:
    from .model_plots import RESPONSES
    from .plots import FIGURES, PULSES

    listing = "; ".join(f"{name}: {spec.description}" for name, spec in FIGURES.items())
    p = commands.add_parser(
        "plot", help="draw a figure of the lecture note, or of a model file",
        description=f"Draw a figure of the lecture note and write it to a file. Figures: "
                    f"{listing}. Or draw a model file (or a shipped model, see symvib models) "
                    f"with its numbers: --response {'|'.join(RESPONSES)}.")
    p.add_argument("name", metavar="NAME",
                   help=f"the figure ({', '.join(FIGURES)}), or MODEL.toml, or a shipped model "
                        "(with --response, a name is a model's)")
    p.add_argument("-o", "--output", metavar="FILE",
                   help="the file to write, .png, .svg or .pdf (default: NAME.png)")
    p.add_argument("--zeta", type=_number, action="append", metavar="ZETA",
                   help="a damping ratio; repeat for several (default: the figure's own)")
    p.add_argument("--response", choices=list(RESPONSES),
                   help="for a model: " + "; ".join(f"{k}: {v}" for k, v in RESPONSES.items())
                   + " (default: free)")
    p.add_argument("--pulse", choices=list(PULSES),
                   help="for the shock figure: the pulse (default: half_sine)")
    p.set_defaults(run=_plot)


@guarded("plotting the figure")
def _plot(args) -> int:
    from .model_plots import model_figure
    from .plots import FIGURES, PlotError, save_figure

    if args.name in FIGURES and args.response is None:
        options = {} if args.pulse is None else {"pulse": args.pulse}
        zetas = None if args.zeta is None else [float(z) for z in args.zeta]
        target = save_figure(args.name, args.output or f"{args.name}.png", zetas=zetas,
                             **options)
        print(f"wrote {target}")
        return 0
    if args.zeta is not None or args.pulse is not None:
        raise PlotError("--zeta and --pulse are for the figures of the lecture note; a model "
                        "file's damping is its own")
    path = Path(args.name)
    if path.suffix.lower() != ".toml" and not path.exists():
        try:
            path = example_path(args.name)
        except SymvibError:             # no shipped model of that name (ModelFileError)
            raise PlotError(f"no figure, model file or shipped model named {args.name!r}; the "
                            f"figures are {', '.join(FIGURES)}, the models: symvib models"
                            ) from None
    response = args.response or "free"
    target = Path(args.output or f"{path.stem}-{response}.png")
    if target.suffix.lower() not in (".png", ".svg", ".pdf"):
        raise PlotError(f"cannot write {str(target)!r}: the file type must be .png, .svg or .pdf")
    figure = model_figure(load_model(path), response=response)
    figure.savefig(target, format=target.suffix[1:].lower(), dpi=150)
    print(f"wrote {target}")
    return 0


# --------------------------------------------------------------------------- exercises

def _add_exercises(commands) -> None:
    e = commands.add_parser(
        "exercises", help="problem sheets with each student's numbers, their answer key and "
                          "grading key",
        description="Randomized exercises: every student gets their own numbers (drawn from "
                    "the course seed and the student id), the answers are derived by symvib. "
                    "'list' shows the templates; 'sheet' writes problem sheets, 'answers' the "
                    "teacher's answer key, 'key' the KEY.toml that 'symvib grade' reads.")
    actions = e.add_subparsers(dest="action", required=True, metavar="ACTION")
    actions.add_parser("list", help="the templates, their lessons and answer ids")
    for action, what in (("sheet", "the students' problem sheets (text, LaTeX or PDF)"),
                         ("answers", "the answer key of the class (LaTeX or PDF)"),
                         ("key", "the grading key, KEY.toml for 'symvib grade'")):
        a = actions.add_parser(action, help=what)
        who = a.add_mutually_exclusive_group(required=True)
        who.add_argument("--student", action="append", metavar="ID", help="a student id; "
                         "repeat for several")
        who.add_argument("--roster", metavar="ROSTER.csv", help="the class: a 'student' "
                         "column (and optionally 'name')")
        a.add_argument("--template", action="append", metavar="NAME",
                       help="a template (repeat for several; default: all, in lesson order)")
        a.add_argument("--seed", default=None, metavar="TEXT",
                       help="the course seed (default 'symvib'); the same for sheet and key")
        a.add_argument("-o", "--output", metavar="FILE", help="the file to write (.pdf compiles "
                       "with pdflatex, .tex keeps the LaTeX; default: standard output)")
        if action == "sheet":
            a.add_argument("--format", choices=("text", "latex"), default=None,
                           help="on standard output: text (default) or latex")
    e.set_defaults(run=_exercises)


def _exercises(args) -> int:
    if args.action == "list":
        for tpl in exercises.TEMPLATES.values():
            print(f"{tpl.name}: {tpl.title} ({tpl.lesson}); answers "
                  + ", ".join(f"{tpl.name}.{part.name}" for part in tpl.parts))
        return 0
    students = exercises.read_roster(args.roster) if args.roster else args.student
    options = {"seed": exercises.DEFAULT_SEED if args.seed is None else args.seed}
    templates = args.template
    if args.action == "key":
        _write(exercises.grading_key_toml(students, templates, **options).rstrip("\n"),
               args.output)
        return 0
    suffix = Path(args.output).suffix.lower() if args.output else ""
    as_text = args.action == "sheet" and suffix not in (".tex", ".pdf") \
        and (args.format or "text") == "text"
    if as_text:
        roster = exercises.roster_ids(students)
        text = "\n\n\f".join(exercises.sheet_text(student, templates, **options)
                               for student in roster)
        _write(text, args.output)
        return 0
    make = exercises.sheet_latex if args.action == "sheet" else exercises.answer_key_latex
    source = make(students, templates, **options)
    if suffix != ".pdf":
        _write(source.rstrip("\n"), args.output)
        return 0
    _compile(_pdflatex(), source, Path(args.output))
    print(f"wrote {args.output}")
    return 0


# --------------------------------------------------------------------------- main

#: The subcommands, each a function that adds its subparser (and its ``run``).
COMMANDS: list[Callable] = [_add_derive, _add_models, _add_check, _add_plot, _add_grade,
                            _add_exercises]


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="symvib", description="Symbolic derivations for mechanical vibration.")
    parser.add_argument("--version", action=_Version)
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add in COMMANDS:
        add(commands)
    return parser


def _one_line(message: object) -> str:
    return " ".join(str(message).split())


def main(argv: list[str] | None = None) -> int:
    """Run the command; return the exit status: 0, 2 for bad input, 1 for a defect."""
    args = _parser().parse_args(argv)
    try:
        return args.run(args)
    except (SymvibError, _Failure) as exc:
        print(f"symvib: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except BrokenPipeError:           # the reader went away (symvib derive | head)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except OSError as exc:
        print(f"symvib: error: {_one_line(exc.strerror or exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("symvib: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:          # a defect in symvib: still one line, and a distinct status
        print(f"symvib: internal error: {type(exc).__name__}: {_one_line(exc)} "
              "(please report it, with the model file)", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
