"""The import graph of ``sections`` and ``stripcore``: no circles, no upward imports.

Source of truth: docs/design.md (the rule of which package may import which) and the
layout rules of the package split: ``sections`` never imports ``stripcore``; ``sections.geometry``
is a leaf; in ``stripcore`` the hull and strip-theory packages do not reach up into the spectral,
file or command-line packages, and the spectral package does not reach into files or the CLI.

Every module file is parsed with :mod:`ast` (nothing is imported), and every ``import`` and
``from ... import`` statement counts: at module level, inside functions and methods, under
``if TYPE_CHECKING:``; absolute and relative. ``from pkg import name`` is an edge to the module
``pkg.name`` when that is a module file of the project, else to ``pkg`` (so
``from . import __version__`` in a module ``pkg/mod.py`` is the edge ``pkg.mod -> pkg``).
The parent packages that Python imports implicitly before a submodule are not edges; a module
importing itself is not an edge.
"""
from __future__ import annotations

import ast
from collections import deque
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("sections", "stripcore")

#: Edges exempt from every rule below, ``(importer, imported): reason``. An entry that no longer
#: matches an import of the tree fails :func:`test_allow_list_is_current`. One edge is exempt:
ALLOWED_EDGES: dict[tuple[str, str], str] = {
    # the public names sections.frank.benchmark / print_benchmark, resolved lazily by the package's
    # module __getattr__ (only when asked for) to the benchmark that lives in sections.bench
    ("sections.frank", "sections.bench"): "lazy alias of the benchmark in sections.bench",
}

#: Layering inside ``stripcore``: ``(package, forbidden targets)``. A rule applies when ``package``
#: is a package directory; each forbidden target covers the module or
#: package of that name and everything below it.
STRIPCORE_LAYERS = [
    ("stripcore.hull", ("stripcore.spectral", "stripcore.io", "stripcore.cli")),
    ("stripcore.strip", ("stripcore.spectral", "stripcore.io", "stripcore.cli")),
    ("stripcore.spectral", ("stripcore.io", "stripcore.cli")),
]


# --------------------------------------------------------------------------- the graph
def module_files(root, packages):
    """Map every module name of ``packages`` under ``root`` to its file (``__init__.py`` is the package)."""
    out = {}
    for pkg in packages:
        for path in sorted((Path(root) / pkg).rglob("*.py")):
            if "__pycache__" in path.parts:
                continue
            parts = list(path.relative_to(root).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = path
    return out


def _resolve(name, modules):
    """The longest dotted prefix of ``name`` that is a project module, or None."""
    parts = name.split(".")
    for k in range(len(parts), 0, -1):
        cand = ".".join(parts[:k])
        if cand in modules:
            return cand
    return None


def imports_of(name, path, modules):
    """Project modules imported by module ``name`` (file ``path``): {target: [line, ...]}."""
    tree = ast.parse(Path(path).read_text(encoding="utf-8"), filename=str(path))
    is_package = Path(path).name == "__init__.py"
    package = name if is_package else name.rpartition(".")[0]
    found = {}

    def add(target, line):
        if target is not None and target != name:
            lines = found.setdefault(target, [])
            if line not in lines:
                lines.append(line)

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                add(_resolve(alias.name, modules), node.lineno)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base_parts = package.split(".") if package else []
                if node.level - 1 > len(base_parts):
                    raise ValueError(f"{path}:{node.lineno}: relative import beyond the top-level package")
                base_parts = base_parts[:len(base_parts) - (node.level - 1)]
                if node.module:
                    base_parts += node.module.split(".")
                base = ".".join(base_parts)
            else:
                base = node.module
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                add(sub if alias.name != "*" and sub in modules else _resolve(base, modules), node.lineno)
    return found


def import_graph(root=ROOT, packages=PACKAGES):
    """{importer: {imported: [(file, line), ...]}} over every module of ``packages`` under ``root``."""
    modules = module_files(root, packages)
    graph = {}
    for name, path in modules.items():
        rel = path.relative_to(root).as_posix()
        graph[name] = {t: [(rel, ln) for ln in lines] for t, lines in imports_of(name, path, modules).items()}
    return graph


def without_allowed(graph, allowed=ALLOWED_EDGES):
    return {a: {b: w for b, w in targets.items() if (a, b) not in allowed} for a, targets in graph.items()}


def strongly_connected(graph):
    """Strongly connected components with more than one module (Tarjan, iterative)."""
    index, low, on_stack, stack, comps = {}, {}, set(), [], []
    counter = 0
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = counter
        counter += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in graph:
                    continue
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    comps.append(sorted(comp))
    return sorted(comps)


def _shortest_cycle_through(graph, start, members):
    """Shortest path start -> ... -> start inside ``members`` (BFS), as a list of modules."""
    prev = {start: None}
    queue = deque([start])
    while queue:
        v = queue.popleft()
        for w in sorted(graph[v]):
            if w == start:
                path = [v]
                while prev[path[-1]] is not None:
                    path.append(prev[path[-1]])
                return path[::-1] + [start]
            if w in members and w not in prev:
                prev[w] = v
                queue.append(w)
    return None


def find_cycles(graph):
    """Import circles: for every module on a circle the shortest circle through it, deduplicated.

    Returns
    -------
    list of list of str
        Each circle as ``[a, b, ..., a]``, rotated to start at its smallest module.
    """
    cycles = []
    for comp in strongly_connected(graph):
        members = set(comp)
        seen = set()
        for m in comp:
            c = _shortest_cycle_through(graph, m, members)
            body = c[:-1]
            k = body.index(min(body))
            c = body[k:] + body[:k] + [body[k]]
            if tuple(c) not in seen:
                seen.add(tuple(c))
                cycles.append(c)
    return cycles


def describe(cycle, graph):
    """``a -> b -> a`` followed by the file:line of every edge."""
    where = [f"{a} -> {b} at {', '.join(f'{f}:{ln}' for f, ln in graph[a][b])}" for a, b in zip(cycle, cycle[1:])]
    return " -> ".join(cycle) + "\n      " + "\n      ".join(where)


def _under(name, prefix):
    return name == prefix or name.startswith(prefix + ".")


def forbidden_edges(graph, sources, targets):
    """Edges from a module under any of ``sources`` to a module under any of ``targets``, as text."""
    return [f"{a} -> {b} at {', '.join(f'{f}:{ln}' for f, ln in where)}"
            for a in sorted(graph) if any(_under(a, s) for s in sources)
            for b, where in sorted(graph[a].items()) if any(_under(b, t) for t in targets)]


@pytest.fixture(scope="module")
def graph():
    return without_allowed(import_graph())


# --------------------------------------------------------------------------- the checker can fail
def _write(root, files):
    for rel, text in files.items():
        p = Path(root) / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)


def test_checker_finds_a_planted_cycle(tmp_path):
    """Source of truth: two modules written here that import each other (one import inside a function),
    and a submodule importing its own package's ``__init__`` which imports it back."""
    _write(tmp_path, {
        "pkga/__init__.py": "",
        "pkga/one.py": "def f():\n    from . import two\n    return two\n",
        "pkga/two.py": "from .one import f\n",
        "pkgb/__init__.py": "from .core import run\n__version__ = '1'\n",
        "pkgb/core.py": "from . import __version__\n\ndef run():\n    return __version__\n",
    })
    g = import_graph(tmp_path, ("pkga", "pkgb"))
    assert g["pkga.one"] == {"pkga.two": [("pkga/one.py", 2)]}
    assert g["pkga.two"] == {"pkga.one": [("pkga/two.py", 1)]}
    assert g["pkgb.core"] == {"pkgb": [("pkgb/core.py", 1)]}
    assert find_cycles(g) == [["pkga.one", "pkga.two", "pkga.one"], ["pkgb", "pkgb.core", "pkgb"]]
    assert describe(["pkga.one", "pkga.two", "pkga.one"], g).startswith("pkga.one -> pkga.two -> pkga.one")


def test_checker_resolution_rules(tmp_path):
    """Source of truth: Python's import semantics. ``from pkg import name`` is the submodule when one
    exists, else the package; ``import pkg.sub.mod`` is one edge (the parents Python imports
    implicitly are not edges), so a package importing its grandchild is no circle; ``from .. import``
    climbs one package; non-project imports are ignored."""
    _write(tmp_path, {
        "pkgc/__init__.py": "import pkgc.sub.leaf\nimport numpy\n",
        "pkgc/sub/__init__.py": "",
        "pkgc/sub/leaf.py": "import os\n",
        "pkgc/sub/up.py": "from .. import other, VALUE\nfrom pkgc.sub import leaf\nfrom .leaf import *\n",
        "pkgc/other.py": "",
    })
    g = import_graph(tmp_path, ("pkgc",))
    assert g["pkgc"] == {"pkgc.sub.leaf": [("pkgc/__init__.py", 1)]}
    assert set(g["pkgc.sub.up"]) == {"pkgc.other", "pkgc", "pkgc.sub.leaf"}
    assert g["pkgc.sub.up"]["pkgc.sub.leaf"] == [("pkgc/sub/up.py", 2), ("pkgc/sub/up.py", 3)]
    assert g["pkgc.sub.leaf"] == {}
    assert find_cycles(g) == []
    assert forbidden_edges(g, ["pkgc.sub"], ["pkgc.other"]) == ["pkgc.sub.up -> pkgc.other at pkgc/sub/up.py:1"]


# --------------------------------------------------------------------------- the project
def test_allow_list_is_current():
    """Source of truth: this file. Every exempt edge is still an import of the tree (no stale exemption)."""
    g = import_graph()
    stale = [f"{a} -> {b}" for a, b in ALLOWED_EDGES if b not in g.get(a, {})]
    assert not stale, "allowed edges that no module imports any more: " + ", ".join(stale)


def test_no_import_cycles(graph):
    """Source of truth: docs/design.md (no import circles, imports inside functions included)."""
    cycles = find_cycles(graph)
    assert not cycles, f"{len(cycles)} import circle(s):\n  " + "\n  ".join(describe(c, graph) for c in cycles)


def test_sections_never_imports_stripcore(graph):
    """Source of truth: docs/design.md (``sections`` is the lower layer; it knows nothing of ``stripcore``)."""
    bad = forbidden_edges(graph, ["sections"], ["stripcore"])
    assert not bad, "sections imports stripcore:\n  " + "\n  ".join(bad)


def test_geometry_is_a_leaf(graph):
    """Source of truth: docs/design.md (``sections.geometry`` imports no project module)."""
    bad = forbidden_edges(graph, ["sections.geometry"], PACKAGES)
    assert not bad, "sections.geometry imports project modules:\n  " + "\n  ".join(bad)


@pytest.mark.parametrize("package,targets", STRIPCORE_LAYERS, ids=[p for p, _ in STRIPCORE_LAYERS])
def test_stripcore_layers(graph, package, targets):
    """Source of truth: docs/design.md (the pipeline hull -> strip theory -> spectral statistics ->
    files/CLI; a package imports only packages before it)."""
    if not (ROOT / Path(*package.split(".")) / "__init__.py").is_file():
        pytest.skip(f"{package} is not a package in this tree")
    bad = forbidden_edges(graph, [package], targets)
    assert not bad, f"{package} imports {', '.join(targets)}:\n  " + "\n  ".join(bad)
