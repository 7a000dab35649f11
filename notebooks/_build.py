"""Build the teaching notebooks from their sources and store them executed.

Each lesson is written as a plain Python file in ``notebooks/src/`` in the
"percent" format (``# %%`` starts a code cell, ``# %% [markdown]`` a Markdown
cell whose lines are comments), so that a lesson reads and diffs as text.
This script turns every source into two notebooks, runs each top to bottom in
a fresh Jupyter kernel of *this* Python (headless: MPLBACKEND=Agg) and writes
it with its outputs, so that it opens with its results:

* ``notebooks/NAME.ipynb``, the student's version: each exercise's answer cell
  holds ``answer = ""  # YOUR ANSWER HERE`` (executed, it shows "No answer
  yet."), and the teacher's cells are left out;
* ``notebooks/solutions/NAME.ipynb``, the teacher's version: the solutions in
  nbgrader's markers and cell metadata, so nbgrader can take it as its source.

In a source, a solution is written as nbgrader writes one, and must set
``answer``; a cell only for the teacher (a worked answer, a common mistake)
has ``solution`` after its marker::

    # %%
    ### BEGIN SOLUTION
    answer = "1/(2*zeta)"
    ### END SOLUTION
    exercise.check(answer)

    # %% [markdown] solution
    # *Answer.* At r = 1 ...

Run it as::

    python notebooks/_build.py                 # every lesson
    python notebooks/_build.py 03 05           # the lessons whose names start so

``tests/test_notebooks.py`` uses the same functions: it runs every source and
checks that the stored notebooks are their sources, freshly executed.
"""

from __future__ import annotations

import atexit
import contextlib
import importlib.util
import json
import os
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _beside(name: str):
    """The module ``name``.py of this folder, loaded by its path (this folder is no package)."""
    spec = importlib.util.spec_from_file_location(f"symvib_notebooks_{name}", HERE / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_forked_kernel = _beside("_forked_kernel")

SOURCES = HERE / "src"
SOLUTIONS = HERE / "solutions"
VERSIONS = ("student", "teacher")
BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
#: What a student's answer cell holds in place of the solution.
STUB = 'answer = ""  # YOUR ANSWER HERE'
KERNEL_NAME = "symvib-notebooks"
#: Seconds one cell may run before the notebook fails.
CELL_TIMEOUT = 120

_CELL = re.compile(r"^# %%(?P<markdown> \[markdown\])?(?P<solution> solution)?[ \t]*$")


def sources() -> list[Path]:
    """The lesson sources, in the order of the lecture note (01_..., 02_..., ...)."""
    return sorted(SOURCES.glob("[0-9][0-9]_*.py"))


def parse(path: Path, *, teacher: bool = False) -> list[tuple[str, str]]:
    """Read a percent-format source as ``[(kind, text), ...]``, kind "markdown" or "code".

    Cells marked ``solution`` are the teacher's only (kind "markdown solution" or
    "code solution"); without ``teacher`` they are left out.
    """
    cells: list[tuple[str, list[str]]] = []
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        match = _CELL.match(line)
        if match:
            kind = "markdown" if match["markdown"] else "code"
            cells.append((kind + " solution" if match["solution"] else kind, []))
        elif cells:
            cells[-1][1].append(line)
        elif line.strip() and not line.startswith("#"):
            raise ValueError(f"{path}: code before the first '# %%' marker: {line!r}")
    out = []
    for kind, lines in cells:
        if kind.startswith("markdown"):
            bad = [l for l in lines if l and not (l == "#" or l.startswith("# "))]
            if bad:
                raise ValueError(f"{path}: a Markdown line must start with '# ': {bad[0]!r}")
            lines = [l[2:] for l in lines]
        text = "\n".join(lines).strip("\n")
        if text:
            out.append((kind, text))
    return [(kind, text) for kind, text in out if teacher or not kind.endswith(" solution")]


def student_code(text: str, where: str = "a cell") -> str:
    """``text`` with each nbgrader solution region replaced by :data:`STUB`."""
    out, inside = [], None
    for line in text.splitlines():
        if line.strip() == BEGIN:
            if inside is not None:
                raise ValueError(f"{where}: {BEGIN!r} inside a solution")
            inside = []
        elif line.strip() == END:
            if inside is None:
                raise ValueError(f"{where}: {END!r} without {BEGIN!r}")
            if not any(re.match(r"(answer\s*=|def answer\()", l.strip()) for l in inside):
                raise ValueError(f"{where}: a solution must set answer")
            out.append(STUB)
            inside = None
        elif inside is not None:
            inside.append(line)
        else:
            out.append(line)
    if inside is not None:
        raise ValueError(f"{where}: {BEGIN!r} is never closed by {END!r}")
    return "\n".join(out)


def notebook(path: Path, version: str = "student"):
    """The unexecuted notebook of a source in one version, with stable cell ids."""
    import nbformat

    if version not in VERSIONS:
        raise ValueError(f"version must be one of {VERSIONS}, got {version!r}")
    teacher = version == "teacher"
    nb = nbformat.v4.new_notebook()
    stem = Path(path).stem
    answers = 0
    for number, (kind, text) in enumerate(parse(path, teacher=True), 1):
        if kind.endswith(" solution") and not teacher:
            continue
        cell_id = f"{stem[:2]}-{number:02d}"
        if kind.startswith("markdown"):
            if teacher:                               # one folder deeper: solutions/
                text = text.replace("](../", "](../../")
            cell = nbformat.v4.new_markdown_cell(text, id=cell_id)
        elif BEGIN in text:
            answers += 1
            student = student_code(text, f"{Path(path).name}, cell {number}")
            cell = nbformat.v4.new_code_cell(text if teacher else student, id=cell_id)
            cell.metadata["nbgrader"] = {"grade": False, "solution": True, "locked": False,
                                         "grade_id": f"{stem[:2]}-answer-{answers}",
                                         "schema_version": 3}
        else:
            cell = nbformat.v4.new_code_cell(text, id=cell_id)
        if kind.endswith(" solution"):
            cell.metadata["tags"] = ["solution"]
        nb.cells.append(cell)
    nb.metadata = {
        "kernelspec": {"name": "python3", "display_name": "Python 3 (ipykernel)",
                       "language": "python"},
        "language_info": {"name": "python"},
    }
    return nb


#: The kernel's environment, added to this process's.
KERNEL_ENV = {"MPLBACKEND": "Agg", "PYDEVD_DISABLE_FILE_VALIDATION": "1"}
KERNEL_ARGS = ["-f", "{connection_file}", "--HistoryManager.enabled=False"]


class KernelServer:
    """The process that forks this process's kernels (``_forked_kernel``), started once."""

    def __init__(self) -> None:
        self.folder = Path(tempfile.mkdtemp(prefix="symvib-kernels-"))
        self.address = str(self.folder / "server")
        self.log = self.folder / "server.log"
        with self.log.open("wb") as log:
            self.process = subprocess.Popen(
                [sys.executable, str(HERE / "_forked_kernel.py"), "serve", self.address],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=log, cwd=HERE,
                env={**os.environ, **KERNEL_ENV}, start_new_session=True)
        ready, _, _ = select.select([self.process.stdout], [], [], SERVER_TIMEOUT)
        if not ready or self.process.stdout.readline() != b"ready\n":
            self.process.kill()
            self.process.wait()
            told = self.log.read_text(errors="replace")[-3000:]
            self.stop()
            raise RuntimeError(f"the kernel server did not start:\n{told}")

    def running(self) -> bool:
        return self.process.poll() is None

    def kernels(self) -> list[int]:
        """The pids of the kernels it runs: its children (read from /proc)."""
        found = []
        for entry in Path("/proc").glob("[0-9]*"):
            with contextlib.suppress(OSError, ValueError, IndexError):
                stat = (entry / "stat").read_text().rpartition(")")[2].split()
                if int(stat[1]) == self.process.pid and stat[0] != "Z":
                    found.append(int(entry.name))
        return found

    def wait_for_kernels(self, timeout: float = 10) -> None:
        """Wait until none of its kernels runs (at most ``timeout`` seconds)."""
        deadline = time.monotonic() + timeout
        while self.kernels() and time.monotonic() < deadline:
            time.sleep(0.005)

    def stop(self) -> None:
        """Close its stdin (its signal to kill its kernels and end), reap it, remove its folder."""
        with contextlib.suppress(OSError):
            self.process.stdin.close()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.process.stdout.close()
        shutil.rmtree(self.folder, ignore_errors=True)


#: Seconds the kernel server may take to import what it preloads.
SERVER_TIMEOUT = 60
_server: KernelServer | None = None


def kernel_server() -> KernelServer | None:
    """This process's kernel server, started if need be; None where kernels cannot be forked."""
    global _server
    if not _forked_kernel.available():
        return None
    if _server is None or not _server.running():
        if _server is None:
            atexit.register(lambda: _server is not None and _server.stop())
        else:
            _server.stop()
        _server = KernelServer()
    return _server


def kernel_manager(folder: Path):
    """A kernel manager for a kernel of this very Python, headless.

    The kernel spec is written to ``folder`` rather than looked up, so that
    the kernel runs ``sys.executable`` whatever kernel specs are installed (a
    fresh virtual environment, a user-wide "python3" pointing elsewhere). On
    Linux the kernel is forked from this process's :class:`KernelServer`,
    which has imported what every lesson imports: the same fresh kernel, 1.8 s
    of CPU sooner.
    """
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager

    server = kernel_server()
    if server is None:
        argv, env = [sys.executable, "-m", "ipykernel_launcher"], KERNEL_ENV
    else:
        argv = [sys.executable, "-I", "-S", str(HERE / "_forked_kernel.py")]
        env = {**KERNEL_ENV, _forked_kernel.ADDRESS: server.address}
    spec = folder / KERNEL_NAME
    spec.mkdir(parents=True, exist_ok=True)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [*argv, *KERNEL_ARGS],
        "display_name": "Python 3 (symvib notebooks)",
        "language": "python",
        "env": env,
    }))
    specs = KernelSpecManager(kernel_dirs=[str(folder)])
    return KernelManager(kernel_name=KERNEL_NAME, kernel_spec_manager=specs)


def execute(nb, *, timeout: int = CELL_TIMEOUT):
    """Run ``nb`` top to bottom in a fresh kernel (cwd: notebooks/); raise on any error."""
    from nbclient import NotebookClient

    folder = Path(tempfile.mkdtemp(prefix="symvib-kernel-"))
    manager = kernel_manager(folder)
    try:
        client = NotebookClient(nb, km=manager, timeout=timeout,
                                record_timing=False, allow_errors=False,
                                resources={"metadata": {"path": str(HERE)}})
        client.execute()
    finally:
        if manager.has_kernel:       # nbclient keeps alive a kernel whose manager it was given
            manager.shutdown_kernel(now=True)
            if _server is not None:  # which has killed the kernel of the killed shim, or will
                _server.wait_for_kernels()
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


def target(path: Path, version: str = "student") -> Path:
    """Where a source's notebook of that version is stored."""
    folder = SOLUTIONS if version == "teacher" else HERE
    return folder / f"{Path(path).stem}.ipynb"


def build(path: Path, version: str = "student") -> tuple[Path, float]:
    """Write one version of a source's notebook, executed; return its path and the seconds."""
    import nbformat

    start = time.perf_counter()
    nb = execute(notebook(path, version))
    seconds = time.perf_counter() - start
    found = problems(nb)
    if found:
        raise RuntimeError(f"{path.name} ({version}): " + "; ".join(found))
    stored = target(path, version)
    stored.parent.mkdir(exist_ok=True)
    nbformat.validate(nb)
    nbformat.write(nb, stored)
    return stored, seconds


def main(argv: list[str]) -> int:
    chosen = [p for p in sources() if not argv or any(p.stem.startswith(a) for a in argv)]
    if not chosen:
        print(f"no lesson matches {argv}", file=sys.stderr)
        return 2
    for path in chosen:
        for version in VERSIONS:
            stored, seconds = build(path, version)
            size = stored.stat().st_size / 1024
            print(f"{str(stored.relative_to(HERE)):50s} {seconds:5.1f} s {size:7.0f} KB")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
