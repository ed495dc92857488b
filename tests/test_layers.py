"""The house's floors: every import in granchain_ros points down (or sideways within a package), and no cycle.

Every import statement of every file is read with `ast` (module level, inside functions, under
`if TYPE_CHECKING:`), resolved to the granchain_ros module it names, and checked against LAYERS.
The floors are folders: each package named in LAYERS is a folder of granchain_ros, and granchain_ros/
itself holds no module but __init__.py (and __main__.py), so a loose module fails the walk.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "granchain_ros"

#: The floors, bottom first: a module may import from its own package and from floors below it,
#: never from a floor above it, and never from another package on its own floor. This list is the
#: one place the order is written.
LAYERS: list[tuple[str, ...]] = [
    ("granchain_ros", "base"),  # errors, validation, env, text files, YAML input, outputs, limits
    ("physics",),  # the ground floor: scenes, solvers, kernels, simulate
    ("analysis", "instruments", "io"),  # spectra and accuracy; instrument models and drivers; files
    ("viz",),  # views and figures
    ("nodes",),  # the rclpy node suite (thin wrappers over the floors below)
    ("studies",),  # sweeps on Dask, the stress cases, the paper report and regime map, benchmarks
    ("cli",),  # the granchain command
]


def _floor(module: str) -> tuple[int, str]:
    """(floor, package) of a granchain_ros module name."""
    parts = module.split(".")
    package = parts[1] if len(parts) > 1 and parts[1] != "__main__" else "granchain_ros"
    if package != "granchain_ros" and not (PACKAGE / package / "__init__.py").is_file():
        raise AssertionError(f"{module} is a loose module: granchain_ros/ holds only __init__.py (and __main__.py); "
                             f"every other module stands in its floor's folder")  # fmt: skip
    for i, floor in enumerate(LAYERS):
        if package in floor:
            return i, package
    raise AssertionError(f"{module} is on no floor: add {package!r} to LAYERS in {__file__}")


def _module_name(path: Path) -> str:
    parts = ("granchain_ros", *path.relative_to(PACKAGE).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _is_module(name: str) -> bool:
    rel = Path(*name.split(".")[1:])
    return (PACKAGE / rel).with_suffix(".py").is_file() or (PACKAGE / rel / "__init__.py").is_file()


def _imports(path: Path) -> list[tuple[int, str]]:
    """(line, granchain_ros module) of every import in `path`, relative ones resolved."""
    module = _module_name(path)
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names if a.name.split(".")[0] == "granchain_ros"]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "granchain_ros":
                continue
            for alias in node.names:  # `from pkg import submodule` imports the submodule
                candidate = f"{target}.{alias.name}"
                found.append((node.lineno, candidate if _is_module(candidate) else target))
    return found


def _graph() -> dict[str, list[tuple[int, str]]]:
    return {_module_name(p): _imports(p) for p in sorted(PACKAGE.rglob("*.py"))}


def test_every_import_points_down_a_floor_or_stays_in_its_package() -> None:
    upward = []
    for module, imports in _graph().items():
        floor, package = _floor(module)
        for line, target in imports:
            target_floor, target_package = _floor(target)
            if target_floor > floor or (target_floor == floor and target_package != package and floor > 0):
                upward.append(f"{module} (line {line}) imports {target}: {package} may not import {target_package}")
    assert not upward, "\n".join(upward)


def test_no_import_cycle() -> None:
    graph = {m: sorted({t for _, t in imports if t != m}) for m, imports in _graph().items()}
    # Tarjan's strongly connected components: a component of more than one module is a cycle.
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, []):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in graph:
        if v not in index:
            visit(v)
    assert not cycles, "import cycles: " + "; ".join(" <-> ".join(c) for c in cycles)


@pytest.mark.parametrize(
    "source, expected",
    [
        ("from ..instruments.vibrometer import VibrometerChannel\n", "granchain_ros.instruments.vibrometer"),
        ("def f():\n    from ..analysis import energy\n", "granchain_ros.analysis.energy"),
        ("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from ..nodes.chain import ChainNode\n",
         "granchain_ros.nodes.chain"),
    ],
)  # fmt: skip
def test_the_walk_sees_imports_at_module_level_in_functions_and_for_type_checking(tmp_path, monkeypatch, source,
                                                                                    expected) -> None:  # fmt: skip
    """The checker itself: an upward import planted in a physics module is found wherever it stands."""
    planted = PACKAGE / "physics" / "_planted_for_test.py"
    planted.write_text(source)
    try:
        assert expected in [t for _, t in _imports(planted)]
        with pytest.raises(AssertionError, match="physics may not import"):
            test_every_import_points_down_a_floor_or_stays_in_its_package()
    finally:
        planted.unlink()
