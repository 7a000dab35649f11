"""The teaching notebooks (issues 7 and 16): the lecture note as an executable course.

Every lesson in ``notebooks/src/`` is run top to bottom, in its student's and
its teacher's version, in a real Jupyter kernel of this Python (nbclient +
ipykernel, headless: MPLBACKEND=Agg), and fails the suite on any error. The
student's version, with its answer cells empty, shows "No answer yet."; the
teacher's, with the solutions, shows them graded correct. The stored notebooks
(``notebooks/*.ipynb``, ``notebooks/solutions/*.ipynb``) must be their sources,
executed in order, free of errors and tracebacks, and small enough to hand
out. Rebuild them with ``python notebooks/_build.py``.
"""

from __future__ import annotations

import ast
import copy
import importlib.util
import os
import sys
import time
from pathlib import Path

import pytest

# nbformat (through jsonschema, whose rfc3987_syntax builds its Lark parsers on import: 1.6 s
# of CPU) and IPython are imported by the tests that use them, not at collection, which
# every xdist worker and every run of any part of the suite pays.

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
LESSONS = [
    "01_harmonic_motion",
    "02_spring_mass_natural_frequency",
    "03_damped_free_vibration",
    "04_forced_vibration_resonance",
    "05_rotating_unbalance",
    "06_checking_a_hand_derivation",
    "07_symbols_to_numbers",
    "08_pendulum_linearization",
    "09_energy_method",
    "10_two_degrees_of_freedom",
]
#: Seconds one lesson may take to run, kernel start included.
NOTEBOOK_SECONDS = 60
#: Largest stored notebook, bytes.
MAX_SIZE = 400_000


def _load_build():
    spec = importlib.util.spec_from_file_location("symvib_notebook_build", NOTEBOOKS / "_build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


build = _load_build()
VERSIONS = build.VERSIONS


def _source(name: str) -> Path:
    return build.SOURCES / f"{name}.py"


def _cells(nb) -> list[tuple[str, str]]:
    return [(cell.cell_type, cell.source) for cell in nb.cells]


def _answers(nb) -> list[str]:
    """The plain-text verdicts shown by the answer cells (nbgrader's solution cells)."""
    return ["".join(output.get("data", {}).get("text/plain", "") for output in cell.outputs)
            for cell in nb.cells
            if cell.cell_type == "code" and cell.metadata.get("nbgrader", {}).get("solution")]


def test_the_course_follows_the_lecture_note():
    """One lesson per part of the lecture note, in its order, then its extensions (issue 16)."""
    assert [path.stem for path in build.sources()] == LESSONS


def _kernels_of_this_process() -> list[int]:
    """The kernels this process started: its children that run ipykernel or a kernel's
    shim, and the kernels forked by its kernel server (``_build.KernelServer``)."""
    server = build._server.process.pid if build._server is not None else None
    found = []
    for entry in Path("/proc").iterdir():
        try:
            parent = int((entry / "stat").read_text().rpartition(")")[2].split()[1])
            command = (entry / "cmdline").read_bytes()
        except (OSError, ValueError, IndexError):
            continue
        if parent == os.getpid() and (b"ipykernel" in command or b"_forked_kernel" in command) \
                and int(entry.name) != server or parent == server:
            found.append(int(entry.name))
    return found


LINUX = Path("/proc/self/stat").exists()


@pytest.fixture(scope="module")
def small_run():
    """One short notebook run in a fresh kernel, for the tests of the kernel itself (one
    kernel start for all): the notebook as executed, and this process's kernels before
    and after the run (Linux: read from /proc)."""
    import nbformat

    before = set(_kernels_of_this_process()) if LINUX else set()
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell(
        "print(sorted(name for name in dir() if not name.startswith('_')))"))
    nb.cells.append(nbformat.v4.new_code_cell(
        "import os, sys\nprint(sys.executable)\nprint(os.environ.get('MPLBACKEND'))\n"
        "print(os.getpid(), os.getppid(), 'sympy' in sys.modules)"))
    nb.cells.append(nbformat.v4.new_code_cell("1 + 1"))
    build.execute(nb, timeout=60)
    after = set(_kernels_of_this_process()) if LINUX else set()
    return nb, before, after


def test_kernel_is_this_python_and_headless(small_run):
    """The kernel runs sys.executable whatever kernel specs are installed, with MPLBACKEND=Agg."""
    nb, _, _ = small_run
    executable, backend, _ = nb.cells[1].outputs[0].text.splitlines()
    assert os.path.samefile(executable, sys.executable)
    assert backend == "Agg"


def test_the_kernel_is_fresh(small_run):
    """Nothing but IPython's own names before the first cell: no cell ran before it, in
    particular none of another lesson (a forked kernel is a new process: see below)."""
    nb, _, _ = small_run
    assert nb.cells[0].outputs[0].text == "['In', 'Out', 'exit', 'get_ipython', 'open', 'quit']\n"
    assert nb.cells[0].execution_count == 1


@pytest.mark.skipif(not LINUX, reason="reads /proc (Linux)")
def test_a_run_leaves_no_kernel_behind(small_run):
    """nbclient keeps alive a kernel whose manager it is given: execute shuts it down (a
    whole-suite run had left one kernel per lesson running until the process ended)."""
    nb, before, after = small_run
    assert nb.cells[2].outputs[0]["data"]["text/plain"] == "2"
    assert after - before == set()
    pid = int(nb.cells[1].outputs[0].text.splitlines()[2].split()[0])
    assert not Path(f"/proc/{pid}").exists(), "the kernel that ran the notebook still runs"


@pytest.mark.skipif(not build._forked_kernel.available(), reason="forks kernels (Linux)")
def test_kernels_are_forked_from_the_kernel_server(small_run):
    """On Linux the kernel is a child of this process's kernel server, which has imported
    what the lessons import (SymPy among them) before forking it."""
    nb, _, _ = small_run
    _, parent, preloaded = nb.cells[1].outputs[0].text.splitlines()[2].split()
    assert int(parent) == build._server.process.pid
    assert preloaded == "True"


@pytest.mark.skipif(not build._forked_kernel.available(), reason="forks kernels (Linux)")
def test_an_immediate_shutdown_kills_the_forked_kernel(tmp_path):
    """jupyter_client's immediate shutdown kills the kernel it started, here the shim:
    the kernel server then kills the shim's kernel, which must not outlive it."""
    manager = build.kernel_manager(tmp_path)
    manager.start_kernel(cwd=str(tmp_path))
    client = manager.client()
    try:
        client.start_channels()
        client.wait_for_ready(timeout=60)
        reply = client.execute_interactive("import os; print(os.getpid())", timeout=60,
                                           output_hook=_collect(printed := []))
        assert reply["content"]["status"] == "ok"
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)
    pid = int("".join(printed))
    deadline = time.monotonic() + 10
    while Path(f"/proc/{pid}").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not Path(f"/proc/{pid}").exists()
    assert build._server.running()


def _collect(into: list):
    def hook(message):
        if message["msg_type"] == "stream":
            into.append(message["content"]["text"])
    return hook


def _is_answer(cell) -> bool:
    return cell.cell_type == "code" and cell.metadata.get("nbgrader", {}).get("solution", False)


def _both_versions(name: str):
    """The teacher's notebook with the student's version of each answer cell run just before
    the teacher's: one kernel runs every cell of both versions, each answer in its place."""
    student, teacher = (build.notebook(_source(name), version) for version in VERSIONS)
    stubs = {cell.id: cell for cell in student.cells if _is_answer(cell)}
    both = copy.deepcopy(teacher)
    both.cells = []
    for cell in teacher.cells:
        if cell.id in stubs:
            stub = copy.deepcopy(stubs[cell.id])
            stub.id = f"{cell.id}-student"
            both.cells.append(stub)
        both.cells.append(copy.deepcopy(cell))
    return student, teacher, both


def _names(code: str) -> tuple[set[str], set[str]]:
    """The names a cell binds and the names it reads (IPython's magics turned into Python)."""
    from IPython.core.inputtransformer2 import TransformerManager

    tree = ast.parse(TransformerManager().transform_cell(code))
    bound, read = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            (read if isinstance(node.ctx, ast.Load) else bound).add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            bound.add(node.name)
        elif isinstance(node, ast.alias):
            bound.add((node.asname or node.name).split(".")[0])
    return bound, read


def _teacher_only_names(teacher) -> set[str]:
    """What the teacher's notebook binds that the student's does not run: the solutions
    (``### BEGIN SOLUTION`` regions) and the cells tagged ``solution``."""
    names = set()
    for cell in teacher.cells:
        if cell.cell_type != "code":
            continue
        if "solution" in cell.metadata.get("tags", []):
            names |= _names(cell.source)[0]
        elif _is_answer(cell):
            region = cell.source.split(build.BEGIN, 1)[1].split(build.END, 1)[0]
            names |= _names(region)[0]
    return names


@pytest.mark.slow
@pytest.mark.parametrize("name", LESSONS)
def test_notebook_runs_top_to_bottom(name):
    """Each lesson runs in a fresh kernel without an error, a traceback or stderr output;
    the student's empty answers show "No answer yet.", the teacher's are graded correct.

    Both versions share one kernel (half the kernels and lesson runs): the teacher's cells
    in order, each answer cell preceded by the student's. That runs every cell of the
    student's notebook, with the same state before it as in the student's own run, because
    no cell of the student's reads a name that only the teacher's cells bind (checked
    here), and an empty answer is graded without changing the exercise.
    """
    student, teacher, both = _both_versions(name)
    run_by_student = [cell.source for cell in both.cells
                      if cell.cell_type == "code" and "solution" not in cell.metadata.get(
                          "tags", []) and not (_is_answer(cell) and build.BEGIN in cell.source)]
    assert run_by_student == [cell.source for cell in student.cells if cell.cell_type == "code"]
    teacher_only = _teacher_only_names(teacher)
    for cell in student.cells:
        if cell.cell_type == "code" and not _is_answer(cell):
            read = _names(cell.source)[1] & teacher_only
            assert not read, f"{name}: a student's cell reads {read}, set only by solutions"
    start = time.perf_counter()
    both = build.execute(both)                                     # raises on any cell's error
    seconds = time.perf_counter() - start
    assert build.problems(both) == []
    assert seconds < NOTEBOOK_SECONDS, f"{name} took {seconds:.0f} s"
    answers = _answers(both)
    assert answers, f"{name} has no answer cell"
    assert len(answers) == 2 * len([cell for cell in student.cells if _is_answer(cell)])
    for index, answer in enumerate(answers):
        expected = "No answer yet." if index % 2 == 0 else "Correct: equivalent"
        assert answer.startswith(expected), answers


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", LESSONS)
def test_stored_notebook_is_its_source_freshly_executed(name, version):
    """The stored notebook holds the source's cells, run in order 1..n, with no error."""
    import nbformat

    path = build.target(_source(name), version)
    stored = nbformat.read(path, as_version=4)
    nbformat.validate(stored)
    assert _cells(stored) == _cells(build.notebook(_source(name), version)), (
        f"{path.name} is stale: run python notebooks/_build.py {name[:2]}")
    assert build.problems(stored) == []
    code = [cell for cell in stored.cells if cell.cell_type == "code"]
    assert all(cell.execution_count is not None for cell in code)
    assert path.stat().st_size < MAX_SIZE


@pytest.mark.parametrize("name", [n for n in LESSONS if not n.startswith("06")])
def test_stored_notebook_shows_figures_and_latex(name):
    """A student opening a lesson sees its figures (PNG) and its equations (LaTeX)."""
    import nbformat

    stored = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    kinds = [kind for cell in stored.cells if cell.cell_type == "code"
             for output in cell.outputs for kind in output.get("data", {})]
    assert kinds.count("image/png") >= 1
    assert kinds.count("text/latex") >= 3


def test_problems_finds_errors_and_stale_counts():
    """The freshness check itself: an error output, stderr and counts out of order."""
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("1", execution_count=2),
                nbformat.v4.new_code_cell("2", execution_count=1)]
    nb.cells[0].outputs = [nbformat.v4.new_output("error", ename="ValueError", evalue="bad",
                                                  traceback=[])]
    nb.cells[1].outputs = [nbformat.v4.new_output("stream", name="stderr", text="Traceback")]
    found = build.problems(nb)
    assert any("error ValueError" in line for line in found)
    assert any("stderr" in line for line in found)
    assert any("execution count 2, expected 1" in line for line in found)


def test_parse_reads_the_percent_format(tmp_path):
    """``# %%`` starts a code cell, ``# %% [markdown]`` a Markdown cell of comment lines."""
    source = tmp_path / "01_x.py"
    source.write_text("# %% [markdown]\n# # Title\n#\n# text\n\n# %%\nx = 1\n\n\n# %%\nx\n")
    assert build.parse(source) == [("markdown", "# Title\n\ntext"), ("code", "x = 1"),
                                   ("code", "x")]
    source.write_text("# %% [markdown]\nnot a comment\n")
    with pytest.raises(ValueError, match="must start with '# '"):
        build.parse(source)


@pytest.mark.parametrize("name", ["03_damped_free_vibration", "04_forced_vibration_resonance",
                                  "05_rotating_unbalance"])
def test_interactive_figures_are_stored_as_pictures_too(name):
    """A slider figure's output carries the widget and the PNG: without a kernel the picture."""
    import nbformat

    stored = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    figures = [output["data"] for cell in stored.cells if cell.cell_type == "code"
               and "interactive." in cell.source for output in cell.outputs
               if "application/vnd.jupyter.widget-view+json" in output.get("data", {})]
    assert figures and all("image/png" in data for data in figures)


def test_no_lesson_redefines_show_or_speaks_of_the_seed():
    """show() is symvib.interactive's; the source is "the lecture note" (docs/theory.md)."""
    for path in build.sources():
        text = path.read_text(encoding="utf-8")
        assert "def show(" not in text and "symvib.latex" not in text, path.name
        assert "seed" not in text.lower(), path.name
        assert "../docs/theory.md" in text, path.name


def test_student_and_teacher_versions_come_from_one_source(tmp_path):
    """The solution becomes the stub for the student; teacher-only cells are left out."""
    source = tmp_path / "01_x.py"
    source.write_text("# %%\nx = 1\n\n# %%\n### BEGIN SOLUTION\nanswer = \"k/m\"\n"
                      "### END SOLUTION\nexercise.check(answer)\n\n"
                      "# %% [markdown] solution\n# *Answer.* k/m\n")
    student, teacher = (build.notebook(source, v) for v in ("student", "teacher"))
    assert _cells(student) == [("code", "x = 1"),
                               ("code", build.STUB + "\nexercise.check(answer)")]
    assert _cells(teacher) == [("code", "x = 1"),
                               ("code", "### BEGIN SOLUTION\nanswer = \"k/m\"\n"
                                        "### END SOLUTION\nexercise.check(answer)"),
                               ("markdown", "*Answer.* k/m")]
    assert teacher.cells[1].metadata["nbgrader"]["solution"] is True
    assert teacher.cells[2].metadata["tags"] == ["solution"]
    assert [c.id for c in student.cells] == [c.id for c in teacher.cells[:2]]


@pytest.mark.parametrize("text, match", [
    ("### BEGIN SOLUTION\nanswer = 1", "is never closed"),
    ("### END SOLUTION", "without '### BEGIN SOLUTION'"),
    ("### BEGIN SOLUTION\n### BEGIN SOLUTION", "inside a solution"),
    ("### BEGIN SOLUTION\nx = 1\n### END SOLUTION", "a solution must set answer"),
])
def test_a_malformed_solution_is_refused(text, match):
    with pytest.raises(ValueError, match=match):
        build.student_code(text)


def test_an_unknown_version_is_refused(tmp_path):
    source = tmp_path / "01_x.py"
    source.write_text("# %%\nx = 1\n")
    with pytest.raises(ValueError, match="version must be one of"):
        build.notebook(source, "grader")
