"""The package's structure, read from its source: no import cycles, no private name imported across
modules, and the package's own imports at module top (the layers themselves are import-linter's
contract in pyproject.toml, run by CI)."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "vibcli"


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _resolve(module: str, is_package: bool, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    base = module.split(".")
    if not is_package:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join([*base, node.module] if node.module else base)


def _type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or \
        (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imports(tree: ast.Module):
    """(node, at module top) for every import outside ``if TYPE_CHECKING:`` blocks."""
    def walk(nodes, top):
        for node in nodes:
            if isinstance(node, ast.If) and _type_checking(node):
                continue
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                yield node, top
            inner = not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)) and top
            for field in ("body", "orelse", "finalbody", "handlers"):
                children = getattr(node, field, None)
                if isinstance(children, list):
                    yield from walk(children, inner)
    yield from walk(tree.body, True)


def _modules() -> dict[str, tuple[Path, ast.Module]]:
    return {_module_name(p): (p, ast.parse(p.read_text(encoding="utf-8"))) for p in PACKAGE.rglob("*.py")}


def _own_imports():
    """(importing module, imported module, names, at module top, line) of the package's own imports."""
    modules = _modules()
    for name, (path, tree) in modules.items():
        is_package = path.name == "__init__.py"
        for node, top in _imports(tree):
            if isinstance(node, ast.ImportFrom):
                target = _resolve(name, is_package, node)
                if not target.startswith("vibcli"):
                    continue
                for alias in node.names:
                    sub = f"{target}.{alias.name}"
                    if sub in modules:  # ``from . import checks``: a module
                        yield name, sub, (), top, node.lineno
                    elif target in modules:
                        yield name, target, (alias.name,), top, node.lineno
            else:
                for alias in node.names:
                    if alias.name.startswith("vibcli"):
                        yield name, alias.name, (), top, node.lineno


def test_no_private_name_is_imported_across_modules():
    found = [f"{a}:{line} imports {b}.{n}" for a, b, names, _, line in _own_imports() for n in names
             if n.startswith("_") and not n.startswith("__") and a != b]
    assert not found, "private names imported across modules (make them public where they belong):\n" + \
        "\n".join(found)


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    cycles: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while not component or component[-1] != v:
                component.append(stack.pop())
                on.discard(component[-1])
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return cycles


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_the_modules_import_each_other_without_a_cycle():
    graph: dict[str, set[str]] = {}
    for a, b, _, _, _ in _own_imports():
        if a != b and not a.startswith(b + ".") and b != "vibcli":
            graph.setdefault(a, set()).add(b)
    cycles = _cycles(graph)
    assert not cycles, "import cycles: " + "; ".join(" <-> ".join(c) for c in cycles)


#: Imports of the package's own modules left inside functions, each with its reason.  A command's
#: optional figures and writers are loaded by name (vibcli.output.artifacts: FIGURES, KINDS), as the
#: subcommands are (vibcli.cli.app.COMMANDS), so no command module needs one.
LAZY = {
    "vibcli.io.signal_schema": "the table reader (io.tables), loaded for a load given as a table only",
    "vibcli.cli": "the group (app) loaded only when vib runs: `import vibcli.cli` stays cheap",
    "vibcli.cli.entry": "the console script: the group and the thread limits, loaded once BLAS's "
                        "environment is set",
    "vibcli.cli.options": "the reader's value grammar (io.values), for a --x or --v value with a unit "
                          "only: a plain vib modes loads no module of vibcli.io",
}


def test_the_package_imports_its_own_modules_at_module_top():
    """Lazy imports are for heavy third-party modules (scipy, sympy, pint, matplotlib, rich); the
    package's own modules are imported at the top, where the structure shows.  The command line's
    loader of one subcommand's module (importlib in vibcli/cli/app.py), the artifact registry's
    figures and writers and the package's PEP 562 ``__getattr__`` use importlib, not an import
    statement; LAZY lists the other exceptions."""
    found = [f"{a}:{line} imports {b}" for a, b, _, top, line in _own_imports()
             if not top and a not in LAZY and a != "vibcli.io"]
    assert not found, f"{len(found)} imports of the package's own modules inside functions:\n" + \
        "\n".join(found)


def _hidden_state(tree: ast.Module) -> list[tuple[int, str]]:
    """(line, what) of each ContextVar or thread-local in a module: its import or use."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, f"import {a.name}") for a in node.names if a.name == "contextvars"]
        elif isinstance(node, ast.ImportFrom) and node.module in ("contextvars", "threading"):
            found += [(node.lineno, f"from {node.module} import {a.name}") for a in node.names
                      if node.module == "contextvars" or a.name == "local"]
        elif isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and \
                (node.value.id, node.attr) in (("threading", "local"), ("contextvars", "ContextVar")):
            found.append((node.lineno, f"{node.value.id}.{node.attr}"))
    return found


def test_the_finder_of_hidden_state_finds_context_variables_and_thread_locals():
    tree = ast.parse("import contextvars\nfrom contextvars import ContextVar\nimport threading\n"
                     "state = threading.local()\nfrom threading import Lock\n")
    assert [line for line, _ in _hidden_state(tree)] == [1, 2, 4]


def test_no_state_is_hidden_in_context_variables_or_thread_locals():
    """What a call depends on is in its arguments: the reader's state (the system's kind, its notes,
    the files it read) is one :class:`vibcli.io.literals.Reading` passed down the readers, not a
    ContextVar set around them."""
    found = [f"{name}:{line}: {what}" for name, (_, tree) in sorted(_modules().items())
             for line, what in _hidden_state(tree)]
    assert not found, "state hidden in context variables or thread-locals:\n" + "\n".join(found)
