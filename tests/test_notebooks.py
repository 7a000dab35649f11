"""The teaching notebooks (issue 7): the seed note as an executable course.

Every lesson in ``notebooks/src/`` is run top to bottom in a real Jupyter
kernel of this Python (nbclient + ipykernel, headless: MPLBACKEND=Agg), and
fails the suite on any error. The stored ``notebooks/*.ipynb`` must be their
sources, executed in order, free of errors and tracebacks, and small enough to
hand out. Rebuild them with ``python notebooks/_build.py``.
"""

from __future__ import annotations

import importlib.util
import os
import sys
import time
from pathlib import Path

import nbformat
import pytest

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
LESSONS = [
    "01_harmonic_motion",
    "02_spring_mass_natural_frequency",
    "03_damped_free_vibration",
    "04_forced_vibration_resonance",
    "05_rotating_unbalance",
    "06_checking_a_hand_derivation",
    "07_symbols_to_numbers",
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


def _source(name: str) -> Path:
    return build.SOURCES / f"{name}.py"


def _cells(nb) -> list[tuple[str, str]]:
    return [(cell.cell_type, cell.source) for cell in nb.cells]


def _exercise_output(nb) -> str:
    """The text printed by the code cells after the "## Exercise" heading."""
    start = next(i for i, cell in enumerate(nb.cells)
                 if cell.cell_type == "markdown" and cell.source.startswith("## Exercise"))
    return "".join(output.get("text", "") for cell in nb.cells[start:]
                   if cell.cell_type == "code" for output in cell.outputs)


def test_the_course_follows_the_seed_note():
    """One lesson per part of the seed note, in its order (issue 7)."""
    assert [path.stem for path in build.sources()] == LESSONS


def test_kernel_is_this_python_and_headless():
    """The kernel runs sys.executable whatever kernel specs are installed, with MPLBACKEND=Agg."""
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell(
        "import os, sys\nprint(sys.executable)\nprint(os.environ.get('MPLBACKEND'))"))
    build.execute(nb, timeout=60)
    executable, backend = nb.cells[0].outputs[0].text.splitlines()
    assert os.path.samefile(executable, sys.executable)
    assert backend == "Agg"


@pytest.mark.parametrize("name", LESSONS)
def test_notebook_runs_top_to_bottom(name):
    """Each lesson runs in a fresh kernel without an error, a traceback or stderr output,
    and its exercise shows a correct answer accepted and a wrong one rejected."""
    start = time.perf_counter()
    nb = build.execute(build.notebook(_source(name)))        # raises on any cell's error
    seconds = time.perf_counter() - start
    assert build.problems(nb) == []
    assert seconds < NOTEBOOK_SECONDS, f"{name} took {seconds:.0f} s"
    printed = _exercise_output(nb).split()
    assert "True" in printed and "False" in printed


@pytest.mark.parametrize("name", LESSONS)
def test_stored_notebook_is_its_source_freshly_executed(name):
    """notebooks/NAME.ipynb holds the source's cells, run in order 1..n, with no error."""
    path = NOTEBOOKS / f"{name}.ipynb"
    stored = nbformat.read(path, as_version=4)
    nbformat.validate(stored)
    assert _cells(stored) == _cells(build.notebook(_source(name))), (
        f"{path.name} is stale: run python notebooks/_build.py {name[:2]}")
    assert build.problems(stored) == []
    code = [cell for cell in stored.cells if cell.cell_type == "code"]
    assert all(cell.execution_count is not None for cell in code)
    assert path.stat().st_size < MAX_SIZE


@pytest.mark.parametrize("name", [n for n in LESSONS if not n.startswith("06")])
def test_stored_notebook_shows_figures_and_latex(name):
    """A teacher opening a lesson sees its figures (PNG) and its equations (LaTeX)."""
    stored = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    kinds = [kind for cell in stored.cells if cell.cell_type == "code"
             for output in cell.outputs for kind in output.get("data", {})]
    assert kinds.count("image/png") >= 1
    assert kinds.count("text/latex") >= 3


def test_problems_finds_errors_and_stale_counts():
    """The freshness check itself: an error output, stderr and counts out of order."""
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
