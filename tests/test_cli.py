"""The ``symvib`` command: its arguments, output, files and exit status.

Each command runs in this process through :func:`symvib.cli.main`, with standard output
and error captured and the exit status (``SystemExit`` included: argparse's usage errors,
``--help``, ``--version``) returned as a shell would see it; a fresh Python per command
(a SymPy import and a checker worker each) cost a sixth of the suite. The few things only
a real process shows -- ``python -m symvib.cli`` as the entry point, the status the shell
gets, a cold start with nothing imported, and that its output is the in-process output --
are the subprocess tests at the end (slow).
"""

import json
import os
import subprocess
import sys
from dataclasses import dataclass

import pytest
import sympy as sp

from symvib import Stability, models
from symvib.checking import sandbox
from symvib.cli import main
from symvib.derivation import derive
from symvib.modelfile import example_path, load_model
from symvib.system import System
from symvib.srepr import from_srepr

SPRING_MASS = """
[model]
title = "Mass on a spring"
mass = "m"

[symbols]
m = { assume = "positive", value = 2, unit = "kg" }
k = { assume = "positive", value = 50, unit = "N/m" }

[[forces]]
kind = "spring"
stiffness = "k"

[initial]
x0 = 0.01
"""


@dataclass(frozen=True)
class Done:
    """What a shell sees of one command: exit status, standard output and error."""

    returncode: int
    stdout: str
    stderr: str


def _not_a_terminal(*_args):
    raise OSError("not a terminal")     # what os.get_terminal_size says of a pipe


@pytest.fixture
def run(capsys, monkeypatch):
    """``run(*args, cwd=None, env=None)``: ``symvib ARGS`` in this process, as :class:`Done`.

    Standard output is not a terminal (as in a pipe), ``COLUMNS`` is unset unless ``env``
    sets it, and ``cwd`` and ``env`` hold for the one command. A stop of the checker's
    worker would only make the next check in this process start one again: it is recorded
    here instead, and :func:`test_no_command_stops_the_checkers_worker` tests there is none.
    """
    stops = []
    monkeypatch.setattr(sandbox, "shutdown", lambda: stops.append(True))
    monkeypatch.setattr(os, "get_terminal_size", _not_a_terminal)
    monkeypatch.delenv("COLUMNS", raising=False)

    def command(*args, cwd=None, env=None):
        with monkeypatch.context() as scope:
            if cwd is not None:
                scope.chdir(cwd)
            for name, value in (env or {}).items():
                scope.setenv(name, value)
            capsys.readouterr()
            try:
                status = main(list(args))
            except SystemExit as exc:           # argparse: usage errors, --help, --version
                status = 0 if exc.code is None else exc.code
            out, err = capsys.readouterr()
        return Done(status, out, err)

    command.stops = stops
    return command


def write(tmp_path, text, name="model.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


# --------------------------------------------------------------------------- derive

def test_derive_default_prints_the_fig3_derivation(run):
    """`symvib derive` with no model prints the damped system (Fig. 3) in full."""
    done = run("derive")
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert out.startswith("Viscously damped spring-mass system (Fig. 3)\n\nDerivation for")
    for title in ("Newton's second law", "Static equilibrium", "Standard form",
                  "Natural frequency", "Damping ratio", "Characteristic equation",
                  "Characteristic roots", "Damping case, underdamped",
                  "Damping case, overdamped", "Free response, underdamped",
                  "Free response, critically damped", "Free response, overdamped"):
        assert title in out
    assert "Derivative(" not in out.split("\n1.")[1].split("\n2.")[0].split("\n", 2)[2]
    assert done.stderr == ""


def test_derive_with_numbers_decides_the_case(run):
    done = run("derive", "damped", "--x0", "1/100", "--v0", "0")
    assert done.returncode == 0, done.stderr
    assert "Damping case, critically damped" in done.stdout
    assert "x(0) = 1/100" in done.stdout


@pytest.fixture(scope="module")
def undamped():
    return derive(models.undamped())


@pytest.mark.parametrize("fmt, marker", [
    ("text", "Undamped spring-mass system with weight (Fig. 2)\n"),
    ("latex", "\\documentclass"),
    ("markdown", "# Undamped spring-mass system with weight (Fig. 2)\n"),
    ("json", '"steps"'),
])
def test_derive_formats(fmt, marker, undamped, run):
    """Every format carries the title and figure; latex is the whole document."""
    done = run("derive", "undamped", "--format", fmt)
    assert done.returncode == 0, done.stderr
    assert marker in done.stdout
    if fmt == "text":
        assert done.stdout.strip().endswith(undamped.to_text(width=80).strip())
    elif fmt == "latex":
        assert done.stdout.strip() == load_model(example_path("undamped")).to_document(
            undamped).strip()
    elif fmt == "markdown":
        assert done.stdout.startswith(marker)
        assert r"- $k$ (in $\mathrm{N/m}$), spring stiffness" in done.stdout
        assert done.stdout.strip().endswith(undamped.to_markdown().split("\n", 1)[1].strip())
    else:
        saved = json.loads(done.stdout)
        assert saved["model"]["title"] == "Undamped spring-mass system with weight"
        assert saved["model"]["figure"] == "Fig. 2"
        assert saved["model"]["parameters"][0] == {
            "name": "m", "latex": "m", "value": None, "unit": "kg", "description": "mass"}
        steps = saved["steps"]
        assert [s["title"] for s in steps] == [s.title for s in undamped]
        assert steps[0]["title"] == "Forces on the free body"
        for saved, step in zip(steps, undamped):       # srepr read back without eval
            assert from_srepr(saved["srepr"]) == step.relation, step.title


def test_latex_fragment_is_the_align_block(undamped, run):
    done = run("derive", "undamped", "--format", "latex", "--fragment")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == undamped.to_latex()


def test_fragment_needs_the_latex_format(run):
    done = run("derive", "undamped", "--fragment")
    assert done.returncode == 2
    assert done.stderr == "symvib: error: --fragment goes with --format latex\n"


def test_text_fits_the_terminal(run):
    """Not a terminal: 80 columns; COLUMNS sets the width, long results broken."""
    for columns, env in ((80, {}), (60, {"COLUMNS": "60"})):
        done = run("derive", "unbalance", env=env)
        assert done.returncode == 0, done.stderr
        assert max(len(line) for line in done.stdout.splitlines()) <= columns


def test_derive_a_model_file_with_numbers(tmp_path, run):
    """ωn = sqrt(50/2) = 5 (Eq. 7); x(0) = 0.01 from [initial] is exact, 1/100."""
    done = run("derive", write(tmp_path, SPRING_MASS))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[:3] == ["Mass on a spring", "", "with m = 2 kg, k = 50 N/m"]
    assert "x(0) = 1/100" in done.stdout and "ωₙ = 5" in done.stdout


def test_derive_the_shipped_harmonic_example(run):
    done = run("derive", "harmonic", "--format", "markdown")
    assert done.returncode == 0, done.stderr
    assert "Steady-state amplitude" in done.stdout and "X = \\frac{1}{10}" in done.stdout


def test_derive_writes_to_a_file(tmp_path, run):
    target = tmp_path / "out.md"
    done = run("derive", "undamped", "--format", "markdown", "-o", str(target))
    assert done.returncode == 0, done.stderr
    assert done.stdout == ""
    assert "Newton's second law" in target.read_text()


def test_pdf_is_compiled_with_pdflatex(pdflatex, tmp_path, run):
    """`--pdf -o notes` writes notes.pdf, from the to_document() LaTeX."""
    done = run("derive", write(tmp_path, SPRING_MASS, "spring.toml"), "--pdf", "-o", "notes",
               cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "wrote notes.pdf"
    pdf = tmp_path / "notes.pdf"
    assert pdf.read_bytes().startswith(b"%PDF") and pdf.stat().st_size > 1000
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.pdf", "spring.toml"]


def test_pdf_with_a_tex_output_keeps_both(pdflatex, tmp_path, run):
    """`-o bar.tex --pdf` writes bar.tex (the document) and bar.pdf, not bar.tex.pdf."""
    done = run("derive", "undamped", "--pdf", "-o", "bar.tex", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "wrote bar.tex and bar.pdf"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bar.pdf", "bar.tex"]
    assert (tmp_path / "bar.tex").read_text().startswith("\\documentclass")
    assert (tmp_path / "bar.pdf").read_bytes().startswith(b"%PDF")


def test_pdf_is_named_after_the_model_by_default(pdflatex, tmp_path, run):
    done = run("derive", "harmonic", "--pdf", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "harmonic.pdf").read_bytes().startswith(b"%PDF")


def test_pdf_without_pdflatex_says_so_in_one_line(tmp_path, run):
    env = {"PATH": str(tmp_path)}          # an empty directory: no pdflatex
    done = run("derive", "--pdf", cwd=tmp_path, env=env)
    assert done.returncode == 2
    assert done.stderr == ("symvib: error: --pdf needs pdflatex, which is not installed "
                           "(Debian: apt install texlive-latex-base texlive-latex-recommended)\n")
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- models, help

def test_models_lists_the_shipped_examples(run):
    done = run("models")
    assert done.returncode == 0, done.stderr
    rows = [line.split() for line in done.stdout.splitlines()]
    assert [row[0] for row in rows] == ["undamped", "damped", "forced", "harmonic", "unbalance",
                                        "absorber", "chain_2dof", "compound_pendulum",
                                        "inverted_pendulum", "pendulum_spring", "quarter_car",
                                        "shear_building", "simple_pendulum", "springs_series",
                                        "torsional"]
    assert rows[1][1:3] == ["Fig.", "3"]
    assert "Viscously damped spring-mass system" in done.stdout.splitlines()[1]
    assert [row[-1] for row in rows] == [str(example_path(row[0])) for row in rows]


def _in_process(run, *args):
    """``symvib ARGS``: (status, stdout, stderr)."""
    done = run(*args)
    return done.returncode, done.stdout, done.stderr


def test_every_listed_model_works_in_every_subcommand(run):
    """Each name `symvib models` lists is a name `symvib derive` and `symvib check --model`
    take (once, `harmonic` was listed but refused by check): one registry."""
    status, out, err = _in_process(run, "models")
    names = [line.split()[0] for line in out.splitlines()]
    assert status == 0 and err == "" and names == list(models.MODELS)
    for name in names:
        entry = models.get_model(name)
        status, out, err = _in_process(run, "derive", name)
        assert (status, err) == (0, ""), name
        assert out.startswith(f"{entry.model_file.heading()}\n\n")
        body = entry.build()
        if isinstance(body, System):              # several coordinates: derived, not checked
            status, out, err = _in_process(run, "check", "1", "--model", name,
                                           "--quantity", "natural_frequency")
            assert status == 2 and "check --model takes a model of one coordinate" in err
            continue
        linear = body.sdof()
        omega_n = sp.sstr(linear.natural_frequency)                         # Eq. 7
        if linear.stability() is Stability.UNSTABLE:    # the inverted pendulum: no ωn to check
            status, out, err = _in_process(run, "check", omega_n, "--model", name,
                                           "--quantity", "natural_frequency")
            assert status == 2 and "the model is unstable" in err, (name, err)
            continue
        for candidate, verdict in ((omega_n, 0), (f"2*({omega_n})", 1)):
            status, out, err = _in_process(run, "check", candidate, "--model", name,
                                           "--quantity", "natural_frequency")
            assert (status, err) == (verdict, ""), (name, candidate, out, err)


TORSION = """
[model]
title = "Disc on a shaft"
coordinate = "theta"
mass = "J"

[symbols]
J = { value = 2, unit = "kg m^2" }
k_t = { value = 50, unit = "N m/rad" }

[[forces]]
kind = "force"
expr = "-k_t*theta"

[initial]
x0 = "1/100"
v0 = 0
"""


@pytest.mark.parametrize("candidate, quantity, status", [
    ("sqrt(k_t/J)", "natural_frequency", 0),       # the symbolic answer, in the declared names
    (r"\sqrt{\frac{k_t}{J}}", "natural_frequency", 0),
    ("5", "natural_frequency", 0),                 # the number
    ("sqrt(k_t/2)", "natural_frequency", 0),       # half and half
    ("sqrt(J/k_t)", "natural_frequency", 1),
    ("sqrt(2*k_t/J)", "natural_frequency", 1),
    ("k_t/10", "natural_frequency", 1),            # right at the file's numbers, wrong in k_t
    ("6", "natural_frequency", 1),
    ("2*pi*sqrt(J/k_t)", "period", 0),             # Eq. 11
    ("1/100*cos(sqrt(k_t/J)*t)", "free_response", 0),     # Eq. 10, x0 from the file
    ("1/100*cos(5*t)", "free_response", 0),
    ("1/100*cos(sqrt(k_t/J)*t) + sin(t)", "free_response", 1),
])
def test_check_with_a_numeric_model_file_takes_symbolic_answers(candidate, quantity, status,
                                                              tmp_path, run):
    """Issue 14: with a file whose symbols have values, an answer written in the declared
    symbols is compared with the reference in those symbols (the file's values for the
    rest), not refused because "the reference does not contain J, k_t"."""
    path = write(tmp_path, TORSION)
    got, out, err = _in_process(run, "check", candidate, "--model", path,
                                "--quantity", quantity)
    assert (got, err) == (status, ""), out
    assert "which the reference does not" not in out


@pytest.mark.parametrize("candidate, status", [
    ("F_0/sqrt((k - m*omega^2)^2 + (c*omega)^2)", 0),      # Eq. 31, symbolic
    ("F_0/sqrt((400 - 4*omega^2)^2 + (32*omega)^2)", 0),
    ("0.1", 0),
    ("1/10", 0),
    ("F_0/sqrt((k - m*omega^2)^2)", 1),
    ("0.2", 1),
])
def test_check_the_harmonic_example_symbolically_and_with_numbers(candidate, status, run):
    """Eq. 31 for the shipped harmonic example (X = 1/10 m): the formula or the number."""
    got, out, err = _in_process(run, "check", candidate, "--model", "harmonic",
                                "--quantity", "steady_state_amplitude")
    assert (got, err) == (status, ""), out


@pytest.mark.parametrize("args, message", [
    (("derive", "harmonik"), "symvib: error: no model file or shipped example named "
     "'harmonik'; the examples are undamped, damped, forced, harmonic, unbalance, "
     "absorber, chain_2dof, compound_pendulum, inverted_pendulum, pendulum_spring, "
     "quarter_car, shear_building, simple_pendulum, springs_series, "
     "torsional (see symvib models)\n"),
    (("check", "1", "--model", "harmonik", "--quantity", "period"),
     "symvib: error: no model file or shipped example named 'harmonik'; the examples are "
     "undamped, damped, forced, harmonic, unbalance, absorber, chain_2dof, compound_pendulum, "
     "inverted_pendulum, pendulum_spring, quarter_car, shear_building, simple_pendulum, "
     "springs_series, torsional (see symvib models)\n"),
    (("check", "1", "--model", "no/such.toml", "--quantity", "period"),
     "symvib: error: cannot read the model file 'no/such.toml': No such file or directory\n"),
])
def test_an_unknown_model_name_is_one_line_exit_2(args, message, run):
    assert _in_process(run, *args) == (2, "", message)


@pytest.mark.parametrize("args, expected", [
    ((), ["derive", "models", "--version"]),
    (("derive",), ["MODEL.toml | NAME", "--format", "--pdf", "--x0", "--v0", "-o FILE"]),
    (("models",), ["List the shipped example model files"]),
])
def test_help(args, expected, run):
    done = run(*args, "--help")
    assert done.returncode == 0 and done.stderr == ""
    for text in expected:
        assert text in done.stdout


def test_version(run):
    done = run("--version")
    assert done.returncode == 0
    assert done.stdout.startswith("symvib ") and done.stdout.count("\n") == 1


# --------------------------------------------------------------------------- errors

HEAD = '[model]\nmass = "m"\n[symbols]\nm = "positive"\nk = "positive"\n'
ERRORS = [
    # (model file text or None, arguments, the message)
    (None, ("derive", "missing.toml"),
     "symvib: error: cannot read the model file 'missing.toml': No such file or directory"),
    (None, ("derive", "nope"), "symvib: error: no model file or shipped example named 'nope'"),
    ('[model]\nmass = "m\n', ("derive", "{file}"),
     "symvib: error: {file}, line 2, column 10: invalid TOML: Illegal character '\\n'"),
    (HEAD + '[[forces]]\nkind = "spring"\nstiffnes = "k"\n', ("derive", "{file}"),
     "symvib: error: {file}: [[forces]] #1 (spring): unknown key 'stiffnes' (did you mean "
     "'stiffness'?); the keys of a spring are kind, stiffness, offset, label"),
    (HEAD + '[[forces]]\nkind = "sprung"\n', ("derive", "{file}"),
     "symvib: error: {file}: [[forces]] #1: unknown kind 'sprung' (did you mean 'spring'?)"),
    (HEAD + '[[forces]]\nkind = "damper"\n', ("derive", "{file}"),
     "symvib: error: {file}: [[forces]] #1 (damper): missing the required key 'coefficient'"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "__import__(\'os\').system(\'touch pwned\')"\n',
     ("derive", "{file}"), "expr: cannot use \"__import__('os').system('touch pwned')\": "
     "the name '__import__' is not allowed"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "-k*(x"\n', ("derive", "{file}"),
     "symvib: error: {file}: [[forces]] #1 (force) expr: cannot use '-k*(x': cannot read"),
    (HEAD + '[[forces]]\nkind = "spring"\nstiffness = "kk"\n', ("derive", "{file}"),
     "stiffness: the symbol 'kk' is not declared; declare it under [symbols]"),
    (HEAD + '[[forces]]\nkind = "force"\nexpr = "-k*x**3"\n', ("derive", "{file}"),
     "symvib: error: {file}: the equation of motion is nonlinear: the term k*x(t)**3 is not "
     "linear in the coordinate and its derivatives"),
    (HEAD + '[[forces]]\nkind = "spring"\nstiffness = "k"\n', ("derive", "{file}", "-o",
     "no/such/dir/out.txt"), "symvib: error: cannot write 'no/such/dir/out.txt': No such file "
     "or directory"),
    (None, ("derive", "--format", "pdf"), "symvib derive: error: argument --format: invalid "
     "choice: 'pdf'"),
    (None, ("derive", "--pdf", "--format", "json"), "symvib derive: error: argument --format: "
     "not allowed with argument --pdf"),
    (None, ("derive", "--x0", "__import__('os')"), "symvib derive: error: argument --x0: "
     "expected a number such as 0.01 or 1/2, got \"__import__('os')\""),
    (None, (), "symvib: error: the following arguments are required: COMMAND"),
    (None, ("plot",), "symvib plot: error: the following arguments are required: NAME"),
    (None, ("frobnicate",), "symvib: error: argument COMMAND: invalid choice: 'frobnicate'"),
]


@pytest.mark.parametrize("index", range(len(ERRORS)),
                         ids=[f"error-{i}" for i in range(len(ERRORS))])
def test_errors_are_one_line_on_stderr_and_exit_2(index, run, tmp_path):
    """Each in its own directory: the planted expression would write ``pwned`` there."""
    text, args, message = ERRORS[index]
    where = tmp_path
    file = write(where, text) if text is not None else ""
    done = run(*(a.format(file=file) for a in args), cwd=where)
    stdout, stderr, status = done.stdout, done.stderr, done.returncode
    assert status == 2, stderr
    assert message.format(file=file) in stderr
    assert len(stderr.splitlines()) == 1 and stderr.endswith("\n")
    assert "Traceback" not in stderr and stdout == ""
    assert not (where / "pwned").exists()


@pytest.mark.parametrize("name, suffix, magic", [
    ("magnification", ".png", b"\x89PNG"),
    ("free", ".svg", b"<?xml"),
    ("unbalance", ".pdf", b"%PDF"),
])
def test_plot_writes_the_figure(name, suffix, magic, tmp_path, run):
    """`symvib plot NAME -o FILE` writes the seed figure in the format of the suffix."""
    target = tmp_path / f"figure{suffix}"
    done = run("plot", name, "-o", str(target), "--zeta", "0.1", "--zeta", "0.3")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"wrote {target}"
    assert target.read_bytes().startswith(magic)


def test_plot_defaults_to_name_png(tmp_path, run):
    done = run("plot", "harmonic", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "harmonic.png").stat().st_size > 1000


@pytest.mark.parametrize("args, message", [
    (("plot", "nope"), "no figure, model file or shipped model named 'nope'"),
    (("plot", "free", "-o", "x.gif"), "the file type '.gif' is not one of .png, .svg, .pdf"),
    (("plot", "underdamped", "--zeta", "0.1", "--zeta", "0.2"),
     "figure 'underdamped' takes one damping ratio, got 2"),
    (("plot", "harmonic", "--zeta", "0.1"), "harmonic"),
    (("plot", "free", "--zeta", "abc"), "expected a number"),
])
def test_plot_errors_are_one_line_exit_2(args, message, tmp_path, run):
    done = run(*args, cwd=tmp_path)
    assert done.returncode == 2
    assert message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("args, status, first_line", [
    (("check", "sqrt(k/m)", "--model", "damped", "--quantity", "natural_frequency"), 0,
     "equivalent (exact)"),
    (("check", "x0*cos(omega_n*t)", "x0*cos(omega_n*t) + v0/omega_n*sin(omega_n*t)"), 1,
     "not equivalent (numeric sampling)"),
    (("check", "\\frac{c}{2\\sqrt{k m}}", "c/(2*sqrt(k*m))"), 0, "equivalent (exact)"),
])
def test_check_exit_status_says_the_verdict(args, status, first_line, run):
    """`symvib check`: 0 equivalent, 1 not equivalent (Eqs. 7, 10, 23)."""
    done = run(*args)
    assert done.returncode == status, done.stderr
    assert done.stdout.splitlines()[0] == first_line


def test_check_json_names_the_quadrant_mistake(run):
    done = run("check", "atan(2*zeta*r/(1-r^2))", "atan2(2*zeta*r, 1-r^2)", "--format", "json")
    assert done.returncode == 1
    verdict = json.loads(done.stdout)
    assert verdict["equivalent"] is False and verdict["diagnosis"] == "quadrant"


def test_check_steps_reports_the_first_wrong_step(tmp_path, run):
    steps = tmp_path / "steps.txt"
    steps.write_text("m*s^2 + c*s + k = 0\ns^2 + c/m*s + k/m = 0\ns^2 + c/m*s - k/m = 0\n")
    done = run("check", "--steps", str(steps))
    assert done.returncode == 1
    assert "step 3: does NOT follow" in done.stdout and "wrong sign" in done.stdout


@pytest.mark.parametrize("args, message", [
    (("check",), "symvib: error: give the candidate answer to check"),
    (("check", "__import__('os')", "x"), "the name '__import__' is not allowed"),
    (("check", "x", "--model", "damped", "--quantity", "nope"), "invalid choice: 'nope'"),
])
def test_check_errors_are_one_line_exit_2(args, message, run):
    done = run(*args)
    assert done.returncode == 2
    assert message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr


def test_no_command_stops_the_checkers_worker(run, tmp_path):
    """``symvib derive`` never imports the checker (tests/test_derive_speed.py), so there is
    no worker to stop; a check in the same process keeps its worker for the next check."""
    assert run("models").returncode == 0
    assert run("check", "sqrt(k/m)", "sqrt(k/m)").returncode == 0
    assert run("derive", "undamped", "-o", str(tmp_path / "out.txt")).returncode == 0
    assert run("check", "sqrt(k/m)", "sqrt(m/k)").returncode == 1
    assert run.stops == []


# --------------------------------------------------------------------------- a real process

def _subprocess(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "symvib.cli", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


@pytest.mark.slow
def test_the_module_entry_point_prints_what_main_prints(run, tmp_path):
    """``python -m symvib.cli``, cold: exit 0, nothing on stderr, and exactly the output of
    the in-process run the other tests use; nothing written to the working directory."""
    args = ("derive", "damped", "--x0", "1/100", "--v0", "0")
    done = _subprocess(*args, cwd=tmp_path)
    assert (done.returncode, done.stderr) == (0, "")
    assert "Damping case, critically damped" in done.stdout
    assert done.stdout == run(*args).stdout
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_the_shell_sees_the_exit_status(tmp_path):
    """0 for --version, 2 for a usage error and for bad input, 1 for "not equivalent" from
    a fresh process whose checker worker starts cold (Eq. 10)."""
    done = _subprocess("--version")
    assert done.returncode == 0 and done.stdout.startswith("symvib ")
    assert done.stdout.count("\n") == 1
    done = _subprocess("frobnicate")
    assert done.returncode == 2 and "invalid choice: 'frobnicate'" in done.stderr
    done = _subprocess("derive", "nope", cwd=tmp_path)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.startswith("symvib: error: no model file or shipped example named 'nope'")
    done = _subprocess("check", "x0*cos(omega_n*t)",
                       "x0*cos(omega_n*t) + v0/omega_n*sin(omega_n*t)")
    assert done.returncode == 1, done.stderr
    assert done.stdout.splitlines()[0] == "not equivalent (numeric sampling)"
