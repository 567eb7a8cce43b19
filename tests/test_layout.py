"""The package layout is the architecture (docs/architecture.md): one-way imports between subpackages.

Layers, lowest first: physics <- pipeline <- analysis <- rendering <- forensics. A module may import its own
layer and those below it, never one above; the physics imports none of the I/O and plotting libraries.
Checked on the source (ast), so a violating import fails here even if nothing executes it.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "sepipe"
LAYERS = ["physics", "pipeline", "analysis", "rendering", "forensics"]
PHYSICS_FORBIDDEN = {"hydra", "omegaconf", "xarray", "pandas", "matplotlib", "yaml", "netCDF4"}
MAX_LINES = 330  # "about 300 lines at most" per module


def modules():
    return sorted(p for p in SRC.rglob("*.py") if "__pycache__" not in p.parts)


def imports(path: Path, text: str | None = None) -> list[tuple[str, int]]:
    """(absolute module name, line) of every import in ``path`` (or in ``text`` as if it were that file),
    relative imports resolved against the file's package."""
    package = list(path.relative_to(SRC.parent).with_suffix("").parts[:-1])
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
            out.append((name, node.lineno))
    return out


def layer_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "sepipe" and parts[1] in LAYERS else None


@pytest.mark.parametrize("path", modules(), ids=lambda p: str(p.relative_to(SRC)))
def test_imports_flow_one_way(path):
    own = layer_of("sepipe." + ".".join(path.relative_to(SRC).with_suffix("").parts))
    if own is None:  # the package's top level (public API) may import any layer
        return
    bad = [f"line {line}: {name}" for name, line in imports(path)
           if layer_of(name) and LAYERS.index(layer_of(name)) > LAYERS.index(own)]
    if own == "physics":
        bad += [f"line {line}: {name}" for name, line in imports(path) if name.split(".")[0] in PHYSICS_FORBIDDEN]
    assert not bad, f"{path.relative_to(SRC)} ({own}) imports upward or forbidden: {bad}"


def test_the_checker_sees_a_violation():
    """The import walk resolves relative imports: an upward import in a physics module would be found."""
    found = imports(SRC / "physics" / "discretization" / "model.py",
                    "from ...rendering import figures\nfrom .. import params\nimport pandas as pd\n")
    names = [n for n, _ in found]
    assert layer_of(names[0]) == "rendering" and "sepipe.physics.params" in names and "pandas" in names


@pytest.mark.parametrize("path", modules(), ids=lambda p: str(p.relative_to(SRC)))
def test_one_concern_per_module_stays_short(path):
    n = len(path.read_text().splitlines())
    assert n <= MAX_LINES, f"{path.relative_to(SRC)} has {n} lines (split it by concern)"
