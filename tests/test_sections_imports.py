"""The import graph of the ``sections`` package: no circles, no upward imports.

The truth is the source itself: every ``import``/``from ... import`` of every
module under ``sections/``, including those inside functions, parsed with
:mod:`ast` (docs/design.md, "which package may import which").
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[1] / "sections"


def _modules():
    """``dotted name -> path`` of every module of the package (a package is its ``__init__``)."""
    out = {}
    for path in ROOT.rglob("*.py"):
        parts = path.relative_to(ROOT.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _imports(name, path, modules):
    """Dotted names imported by one module: of the project where they resolve, else as written."""
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package
                for _ in range(node.level - 1):
                    base = base.rsplit(".", 1)[0]
                target = f"{base}.{node.module}" if node.module else base
            else:
                target = node.module
            for alias in node.names:
                full = f"{target}.{alias.name}"
                found.add(full if full in modules else target)
    return found


def _graph():
    modules = _modules()
    return {name: _imports(name, path, modules) for name, path in modules.items()}, modules


def _cycle(graph, modules):
    """One import circle among the project's modules (a list of names), or None."""
    state = {}

    def visit(node, stack):
        state[node] = "open"
        for dep in sorted(d for d in graph[node] if d in modules and d != node):
            if state.get(dep) == "open":
                return stack[stack.index(dep):] + [dep]
            if dep not in state:
                found = visit(dep, stack + [dep])
                if found:
                    return found
        state[node] = "done"
        return None

    for start in sorted(graph):
        if start not in state:
            found = visit(start, [start])
            if found:
                return found
    return None


def test_the_package_is_parsed():
    graph, modules = _graph()
    assert {"sections", "sections.geometry", "sections.radiation", "sections.solution"} <= set(modules)
    assert "sections.lewis" in graph["sections.conformal"]          # the parser sees imports


def test_no_import_circle_in_sections():
    graph, modules = _graph()
    cycle = _cycle(graph, modules)
    assert cycle is None, "import circle: " + " -> ".join(cycle)


def test_sections_never_imports_stripcore():
    graph, _ = _graph()
    bad = {name: sorted(d for d in deps if d.split(".")[0] == "stripcore") for name, deps in graph.items()}
    assert not any(bad.values()), {k: v for k, v in bad.items() if v}


@pytest.mark.parametrize("name, allowed", [
    ("sections.geometry", {"sections.errors"}),     # offsets and particulars: no route, no mapping
    ("sections.errors", set()),
    ("sections.solution", set()),
])
def test_leaf_modules_import_nothing_of_the_project(name, allowed):
    graph, _ = _graph()
    project = {d for d in graph[name] if d.split(".")[0] in ("sections", "stripcore")}
    assert project <= allowed, f"{name} imports {sorted(project - allowed)}"
