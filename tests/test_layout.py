"""The package layout is the architecture (docs/architecture.md): one-way imports between subpackages.

Layers, lowest first: physics <- pipeline <- analysis <- rendering <- forensics. A module may import its own
layer and those below it, never one above; the physics imports none of the I/O and plotting libraries; no two
modules import each other, directly or through others (imports inside functions count too). Checked on the
source (ast), so a violating import fails here even if nothing executes it. Each check lists every offender.
"""
from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "sepipe"
SCRIPTS = ROOT / "workflow" / "scripts"
LAYERS = ["physics", "pipeline", "analysis", "rendering", "forensics"]
PHYSICS_FORBIDDEN = {"hydra", "omegaconf", "xarray", "pandas", "matplotlib", "yaml", "netCDF4"}
MAX_LINES = 330  # "about 300 lines at most" per module


def modules():
    return sorted(p for p in SRC.rglob("*.py") if "__pycache__" not in p.parts)


def scripts():
    return sorted(SCRIPTS.glob("*.py"))


def module_name(path: Path) -> str:
    parts = list(path.relative_to(SRC.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path, text: str | None = None) -> list[tuple[str, int]]:
    """(absolute module name, line) of every import in ``path`` (or in ``text`` as if it were that file),
    relative imports resolved against the file's package."""
    package = list(path.relative_to(SRC.parent).with_suffix("").parts[:-1]) if SRC in path.parents else []
    out = []
    for node in ast.walk(ast.parse(path.read_text() if text is None else text)):
        if isinstance(node, ast.Import):
            out += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
                if not node.module:  # from . import x: each name may be a module
                    out += [(f"{name}.{a.name}", node.lineno) for a in node.names]
                    continue
            else:
                name = node.module
                out += [(f"{name}.{a.name}", node.lineno) for a in node.names]  # from pkg import module
            out.append((name, node.lineno))
    return out


def layer_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "sepipe" and parts[1] in LAYERS else None


def test_imports_flow_one_way():
    bad = []
    for path in modules():
        own = layer_of(module_name(path))
        if own is None:  # the package's top level (public API) may import any layer
            continue
        bad += [f"{path.relative_to(SRC)}:{line} ({own}) imports {name}" for name, line in imports(path)
                if layer_of(name) and LAYERS.index(layer_of(name)) > LAYERS.index(own)]
    assert not bad, "upward imports:\n" + "\n".join(bad)


def test_the_physics_imports_no_io_or_plotting_library():
    bad = [f"{path.relative_to(SRC)}:{line} imports {name}" for path in modules()
           if layer_of(module_name(path)) == "physics"
           for name, line in imports(path) if name.split(".")[0] in PHYSICS_FORBIDDEN]
    assert not bad, "physics imports I/O or plotting libraries:\n" + "\n".join(bad)


def test_the_checker_sees_a_violation():
    """The import walk resolves relative imports: an upward import in a physics module would be found."""
    found = imports(SRC / "physics" / "discretization" / "model.py",
                    "from ...rendering import figures\nfrom .. import params\nimport pandas as pd\n")
    names = [n for n, _ in found]
    assert layer_of(names[0]) == "rendering" and "sepipe.physics.params" in names and "pandas" in names


def _graph():
    known = {module_name(p) for p in modules()}
    graph = {}
    for path in modules():
        deps = set()
        for name, _ in imports(path):
            while name and name not in known:  # a name imported from a module: its module
                name = name.rpartition(".")[0]
            if name and name != module_name(path) and not module_name(path).startswith(name + "."):
                deps.add(name)  # (a module importing its own package's __init__ is not a cycle)
        graph[module_name(path)] = deps
    return graph


def _cycles(graph):
    """Strongly connected components with more than one module (Tarjan, iterative)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        work = [(v, iter(sorted(graph.get(v, ()))))]
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        while work:
            node, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph.get(w, ())))))
                    break
                if w in on:
                    low[node] = min(low[node], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == node:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycles():
    cycles = _cycles(_graph())
    assert not cycles, "modules that import each other (directly or through others):\n" + \
        "\n".join(" <-> ".join(c) for c in cycles)


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_one_concern_per_module_stays_short():
    long = [f"{p.relative_to(ROOT)}: {n} lines" for p in modules() + scripts()
            if (n := len(p.read_text().splitlines())) > MAX_LINES]
    assert not long, f"modules over {MAX_LINES} lines (split them by concern):\n" + "\n".join(long)


def test_workflow_scripts_import_only_what_exists():
    """A rule's script imports sepipe modules that exist (a moved module cannot be left behind)."""
    known = {module_name(p) for p in modules()}
    bad = []
    for path in scripts():
        for name, line in imports(path):
            if name.startswith("sepipe") and name not in known and name.rpartition(".")[0] not in known:
                bad.append(f"{path.relative_to(ROOT)}:{line} imports {name}")
    assert not bad, "\n".join(bad)
