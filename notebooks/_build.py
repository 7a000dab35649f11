"""Build the teaching notebooks from their sources and store them executed.

Each lesson is written as a plain Python file in ``notebooks/src/`` in the
"percent" format (``# %%`` starts a code cell, ``# %% [markdown]`` a Markdown
cell whose lines are comments), so that a lesson reads and diffs as text.
This script turns every source into ``notebooks/NAME.ipynb``, runs it top to
bottom in a fresh Jupyter kernel of *this* Python (headless: MPLBACKEND=Agg)
and writes it with its outputs, so a teacher sees the results on opening it::

    python notebooks/_build.py                 # every lesson
    python notebooks/_build.py 03 05           # the lessons whose names start so

``tests/test_notebooks.py`` uses the same functions: it runs every source and
checks that the stored notebooks are their sources, freshly executed.
"""

from __future__ import annotations

import json
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SOURCES = HERE / "src"
KERNEL_NAME = "symvib-notebooks"
#: Seconds one cell may run before the notebook fails.
CELL_TIMEOUT = 120

_CELL = re.compile(r"^# %%(?P<markdown> \[markdown\])?[ \t]*$")


def sources() -> list[Path]:
    """The lesson sources, in the order of the seed note (01_..., 02_..., ...)."""
    return sorted(SOURCES.glob("[0-9][0-9]_*.py"))


def parse(path: Path) -> list[tuple[str, str]]:
    """Read a percent-format source as ``[(kind, text), ...]``, kind "markdown" or "code"."""
    cells: list[tuple[str, list[str]]] = []
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        match = _CELL.match(line)
        if match:
            cells.append(("markdown" if match["markdown"] else "code", []))
        elif cells:
            cells[-1][1].append(line)
        elif line.strip() and not line.startswith("#"):
            raise ValueError(f"{path}: code before the first '# %%' marker: {line!r}")
    out = []
    for kind, lines in cells:
        if kind == "markdown":
            bad = [l for l in lines if l and not (l == "#" or l.startswith("# "))]
            if bad:
                raise ValueError(f"{path}: a Markdown line must start with '# ': {bad[0]!r}")
            lines = [l[2:] for l in lines]
        text = "\n".join(lines).strip("\n")
        if text:
            out.append((kind, text))
    return out


def notebook(path: Path):
    """The unexecuted notebook of a source, with stable cell ids."""
    import nbformat

    nb = nbformat.v4.new_notebook()
    stem = Path(path).stem
    for number, (kind, text) in enumerate(parse(path), 1):
        make = nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell
        nb.cells.append(make(text, id=f"{stem[:2]}-{number:02d}"))
    nb.metadata = {
        "kernelspec": {"name": "python3", "display_name": "Python 3 (ipykernel)",
                       "language": "python"},
        "language_info": {"name": "python"},
    }
    return nb


def kernel_manager(folder: Path):
    """A kernel manager for a kernel of this very Python, headless.

    The kernel spec is written to ``folder`` rather than looked up, so that
    the kernel runs ``sys.executable`` whatever kernel specs are installed (a
    fresh virtual environment, a user-wide "python3" pointing elsewhere).
    """
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager

    spec = folder / KERNEL_NAME
    spec.mkdir(parents=True, exist_ok=True)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}",
                 "--HistoryManager.enabled=False"],
        "display_name": "Python 3 (symvib notebooks)",
        "language": "python",
        "env": {"MPLBACKEND": "Agg", "PYDEVD_DISABLE_FILE_VALIDATION": "1"},
    }))
    specs = KernelSpecManager(kernel_dirs=[str(folder)])
    return KernelManager(kernel_name=KERNEL_NAME, kernel_spec_manager=specs)


def execute(nb, *, timeout: int = CELL_TIMEOUT):
    """Run ``nb`` top to bottom in a fresh kernel (cwd: notebooks/); raise on any error."""
    from nbclient import NotebookClient

    folder = Path(tempfile.mkdtemp(prefix="symvib-kernel-"))
    try:
        client = NotebookClient(nb, km=kernel_manager(folder), timeout=timeout,
                                record_timing=False, allow_errors=False,
                                resources={"metadata": {"path": str(HERE)}})
        client.execute()
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)",
                                 "language": "python"}
    return nb


def problems(nb) -> list[str]:
    """What keeps an executed notebook from being handed out: errors, stderr, stale counts."""
    found = []
    count = 0
    for index, cell in enumerate(nb.cells, 1):
        if cell.cell_type != "code":
            continue
        count += 1
        if cell.execution_count != count:
            found.append(f"cell {index}: execution count {cell.execution_count}, "
                         f"expected {count} (not run top to bottom)")
        for output in cell.get("outputs", []):
            if output.output_type == "error":
                found.append(f"cell {index}: error {output.ename}: {output.evalue}")
            elif output.output_type == "stream" and output.name == "stderr":
                found.append(f"cell {index}: stderr: {output.text[:200]!r}")
            elif output.get("execution_count") not in (None, cell.execution_count):
                found.append(f"cell {index}: an output of another run")
    return found


def build(path: Path) -> tuple[Path, float]:
    """Write ``notebooks/NAME.ipynb`` for one source, executed; return it and the seconds."""
    import nbformat

    start = time.perf_counter()
    nb = execute(notebook(path))
    seconds = time.perf_counter() - start
    found = problems(nb)
    if found:
        raise RuntimeError(f"{path.name}: " + "; ".join(found))
    target = HERE / f"{Path(path).stem}.ipynb"
    nbformat.validate(nb)
    nbformat.write(nb, target)
    return target, seconds


def main(argv: list[str]) -> int:
    chosen = [p for p in sources() if not argv or any(p.stem.startswith(a) for a in argv)]
    if not chosen:
        print(f"no lesson matches {argv}", file=sys.stderr)
        return 2
    for path in chosen:
        target, seconds = build(path)
        size = target.stat().st_size / 1024
        print(f"{target.name:45s} {seconds:5.1f} s {size:7.0f} KB")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
