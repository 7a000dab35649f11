"""The house in order: imports run one way, with no circles (module- and function-level)."""

import ast
import functools
from pathlib import Path

import pytest

import symvib

PACKAGE = Path(symvib.__file__).parent
#: symvib's modules that need an optional dependency: imported where they are used.
NEEDS_OPTIONAL = {"symvib.plots", "symvib.plots_common", "symvib.plots_free",
                  "symvib.plots_forced", "symvib.model_plots"}


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@functools.cache
def _tree(path: Path) -> ast.Module:
    """The syntax tree of a module of the package, parsed once for all the tests here."""
    return ast.parse(path.read_text(encoding="utf-8"))


@functools.cache
def _modules() -> frozenset[str]:
    return frozenset(_module_name(p) for p in PACKAGE.rglob("*.py"))


def _imports(path: Path):
    """(imported symvib module, line, at function level) for each import in ``path``."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    tree = _tree(path)
    functions = {id(n) for f in ast.walk(tree)
                 if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef)) for n in ast.walk(f)}
    modules = _modules()
    for node in ast.walk(tree):
        targets = []
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                root = ".".join(base + ([node.module] if node.module else []))
            else:
                root = node.module or ""
            targets = [root] + [f"{root}.{a.name}" for a in node.names]
        for target in targets:
            if target in modules and target != name:
                yield target, node.lineno, id(node) in functions


@functools.cache
def _graph() -> dict[str, dict[str, tuple[int, bool]]]:
    """``{module: {imported module: (line, at function level)}}``; callers copy to change it."""
    graph = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        name = _module_name(path)
        graph[name] = {}
        for target, line, local in _imports(path):
            graph[name].setdefault(target, (line, local))
    return graph


def test_the_package_imports_run_one_way():
    """No module reaches itself through the imports of others, function-level ones included."""
    # a package's __init__ re-exports its modules: an edge from a module to its own
    # package is not a use of them
    graph = {name: {target: edge for target, edge in edges.items()
                    if not name.startswith(target + ".")}
             for name, edges in _graph().items()}
    state, stack, circles = {}, [], []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for target in graph.get(node, {}):
            if state.get(target) == "open":
                circles.append(stack[stack.index(target):] + [target])
            elif target not in state:
                visit(target)
        stack.pop()
        state[node] = "done"

    for node in graph:
        if node not in state:
            visit(node)
    assert circles == [], "import circles: " + "; ".join(" -> ".join(c) for c in circles)


def test_no_function_level_import_of_a_sibling():
    """Imports inside functions are for optional dependencies only."""
    local = [f"{name} imports {target} at line {line}"
             for name, edges in _graph().items()
             for target, (line, inside) in edges.items()
             if inside and target not in NEEDS_OPTIONAL]
    assert local == []


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*.py")), ids=lambda p: p.name)
def test_module_all_lists_only_public_defined_names(path):
    """A module's ``__all__`` names what it defines or re-exports, and nothing private."""
    tree = _tree(path)
    listed = []
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets):
            listed = ast.literal_eval(node.value)
    private = [n for n in listed if n.startswith("_")]
    assert private == []
    module = __import__(_module_name(path), fromlist=["_"])
    assert [n for n in listed if not hasattr(module, n)] == []
