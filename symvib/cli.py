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
from collections.abc import Callable
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from importlib import metadata
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:                                   # pragma: no cover
    import tomli as tomllib

from .checking import QUANTITIES, check, check_steps, grade, sandbox
from .checking.candidate import read_text
from .errors import SymvibError, SymvibTypeError
from .latex import inline_text, parameter_latex, unit_text
from .modelfile import ModelFile, example_path, load_model
from .models import MODELS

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


def _version() -> str:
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
    ``symvib models`` lists works in both.
    """
    path = Path(argument)
    if argument.endswith(".toml") or "/" in argument or os.sep in argument or path.is_file():
        return load_model(path)
    return load_model(example_path(argument))


def _derive(args) -> int:
    if args.fragment and args.format != "latex":
        raise _Failure("--fragment goes with --format latex")
    pdflatex = _pdflatex() if args.pdf else None
    model = _model(args.model)
    try:
        derivation = model.derive(x0=args.x0, v0=args.v0)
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
        numbers = f"with {', '.join(values)}\n\n" if values and model.substitute else ""
        text = f"{model.heading()}\n\n{numbers}{derivation.to_text()}"
    elif args.format == "latex":
        text = derivation.to_latex() if args.fragment else model.to_document(derivation)
    elif args.format == "markdown":
        text = derivation.to_markdown(
            heading=model.heading(),
            parameters=[parameter_latex(p.symbol, p.value, p.unit, p.description)
                        for p in model.parameters])
    else:
        text = _json(model, derivation)
    _write(text.rstrip("\n"), args.output)
    return 0


def _parameter_text(parameter) -> str:
    """``k = 50 N/m``, the name and unit as a textbook prints them (``F₀``, ``kg·m²``)."""
    unit = f" {unit_text(parameter.unit)}" if parameter.unit else ""
    return f"{inline_text(parameter.symbol)} = {parameter.value}{unit}"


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
    c.add_argument("--quantity", choices=list(QUANTITIES), metavar="QUANTITY",
                   help=f"with --model: one of {', '.join(QUANTITIES)}")
    c.add_argument("--steps", metavar="FILE",
                   help="a derivation, one step per line: report the first that does not follow")
    c.add_argument("--x0", help="initial displacement of a response quantity")
    c.add_argument("--v0", help="initial velocity of a response quantity")
    c.add_argument("--case", help="damping case of a response quantity")
    c.add_argument("--timeout", type=float, default=None, metavar="SECONDS",
                   help="time limit per check")
    c.add_argument("--format", choices=("text", "json"), default="text")
    c.set_defaults(run=_check)


def _check(args) -> int:
    options = {} if args.timeout is None else {"timeout": args.timeout}
    text, status = _run_check_command(
        args.candidate, args.reference, model_path=args.model, quantity=args.quantity,
        steps_path=args.steps, fmt=args.format, x0=args.x0, v0=args.v0, case=args.case,
        **options)
    print(text)
    return status


def _run_check_command(candidate: str | None, reference: str | None, *, model_path=None,
                      quantity: str | None = None, steps_path=None, fmt: str = "text",
                      x0: str | None = None, v0: str | None = None, case: str | None = None,
                      timeout: float | None = None) -> tuple[str, int]:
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
        result = check_steps(_read_steps(steps_path), timeout=timeout)
        output = result.to_text() if fmt == "text" else json.dumps(result.to_dict(), indent=2)
        return output, 0 if result.follows else 1
    if candidate is None:
        raise SymvibTypeError("give the candidate answer to check")
    if model_path is not None:
        if reference is not None:
            raise SymvibTypeError("give either a reference or --model with --quantity, not both")
        if quantity is None:
            raise SymvibTypeError(f"--model needs --quantity, one of {', '.join(QUANTITIES)}")
        model = _model(str(model_path))
        keep = _written(candidate, model)
        initial = model.initial_conditions(keep=keep)
        x0 = x0 if x0 is not None else initial[0]
        v0 = v0 if v0 is not None else initial[1]
        verdict = check(candidate, model.free_body(keep=keep), quantity=quantity, x0=x0,
                        v0=v0, case=case, timeout=timeout)
    else:
        if reference is None:
            raise SymvibTypeError("give a reference, or --model with --quantity")
        if quantity is not None or x0 is not None or v0 is not None:
            raise SymvibTypeError("--quantity, --x0 and --v0 go with --model")
        verdict = check(candidate, reference, case=case, timeout=timeout)
    output = verdict.to_text() if fmt == "text" else json.dumps(verdict.to_dict(), indent=2)
    return output, 0 if verdict.equivalent else 1


def _read_steps(path) -> list[str]:
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read(256 * 1024 + 1)
    except OSError as error:
        raise SymvibTypeError(f"cannot read the steps file {str(path)!r}: "
                              f"{error.strerror or error}") from None
    if len(text) > 256 * 1024:
        raise SymvibTypeError(f"the steps file {str(path)!r} is larger than 256 KiB")
    return [line.strip() for line in text.splitlines()
            if line.strip() and not line.lstrip().startswith(("#", "%"))]


def _written(candidate: str, model: ModelFile) -> set[str]:
    """The parameters with numeric values that the candidate writes as symbols.

    A model file's numbers are substituted into the reference, except for these:
    ``sqrt(k_t/J)`` is compared with the symbolic ωn of a file that gives J and
    k_t values, ``5`` with the number, ``sqrt(k_t/2)`` with the reference in k_t.
    """
    valued = {symbol.name for symbol in model.substituted()}
    if not valued:
        return set()
    try:
        expr, _ = read_text(candidate, symbols=[p.symbol for p in model.parameters],
                            coordinate=model.body.x)
    except SymvibError:          # check() reads it again and says what is wrong with it
        return set()
    return {symbol.name for symbol in expr.free_symbols} & valued


# --------------------------------------------------------------------------- grade

def _add_grade(commands) -> None:
    g = commands.add_parser(
        "grade", help="check a class's answers against a key",
        description="Check every student's answer to every question against the key, in "
                    "parallel. KEY.toml has a table per question: [questions.q1] with "
                    "reference = \"sqrt(k/m)\", or model = \"damped\" (a shipped example or "
                    "a model file) and quantity = \"natural_frequency\". SUBMISSIONS.csv has "
                    "a 'student' column and a column per question.")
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


_KEY_OPTIONS = ("reference", "model", "quantity", "x0", "v0", "case", "tolerance")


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
    report = grade(_read_submissions(args.submissions), key, workers=args.workers,
                   timeout=args.timeout, previous=args.resume)
    text = {"text": report.summary, "csv": report.to_csv, "json": report.to_json}[
        args.format]()
    _write(text.rstrip("\n"), args.output)
    return 0


# --------------------------------------------------------------------------- plot

def _add_plot(commands) -> None:
    from .plots import FIGURES

    listing = "; ".join(f"{name}: {spec.description}" for name, spec in FIGURES.items())
    p = commands.add_parser(
        "plot", help="draw a figure of the lecture note",
        description=f"Draw a figure of the lecture note and write it to a file. Figures: {listing}.")
    p.add_argument("name", choices=list(FIGURES), metavar="NAME",
                   help=f"the figure: {', '.join(FIGURES)}")
    p.add_argument("-o", "--output", metavar="FILE",
                   help="the file to write, .png, .svg or .pdf (default: NAME.png)")
    p.add_argument("--zeta", type=_number, action="append", metavar="ZETA",
                   help="a damping ratio; repeat for several (default: the figure's own)")
    p.set_defaults(run=_plot)


def _plot(args) -> int:
    from .plots import save_figure

    zetas = None if args.zeta is None else [float(z) for z in args.zeta]
    target = save_figure(args.name, args.output or f"{args.name}.png", zetas=zetas)
    print(f"wrote {target}")
    return 0


# --------------------------------------------------------------------------- main

#: The subcommands, each a function that adds its subparser (and its ``run``).
COMMANDS: list[Callable] = [_add_derive, _add_models, _add_check, _add_plot, _add_grade]


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="symvib", description="Symbolic derivations for mechanical vibration.")
    parser.add_argument("--version", action="version", version=f"symvib {_version()}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add in COMMANDS:
        add(commands)
    return parser


def _one_line(message: object) -> str:
    return " ".join(str(message).split())


def main(argv: list[str] | None = None) -> int:
    """Run the command; return the exit status: 0, 2 for bad input, 1 for a defect."""
    args = _parser().parse_args(argv)
    if args.run not in (_check, _grade):      # the worker the checker started is not needed
        sandbox.shutdown()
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
