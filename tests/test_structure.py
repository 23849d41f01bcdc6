"""The package's shape, checked from its code: imports only point down the layers (so no package cycle),
no private name is imported across modules, no module is over 400 lines and no function over 60 lines
(the compiled kernels excepted)."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "adrrt_sumo"

# low to high: a module may import from its own package and from packages of a lower rank only. The data
# flow reads from the names: network -> route -> obstacles -> maneuver / decision -> planner -> trajectory
# -> sim (SUMO) -> metrics -> report, with the foundation types at the bottom and the sweeps and CLI on top.
RANKS = {
    "errors": 0, "geometry": 0,
    "files": 1, "sumo_home": 1, "lifeline": 1, "lane_path": 1,
    "planning_problem": 2, "network": 2, "sumo_config": 2,
    "route": 3,
    "obstacles": 4,
    "planner": 5,
    "maneuver": 6, "decision": 6,
    "trajectory": 7,
    "metrics": 8, "scenario": 8, "scenario_catalog": 8,
    "report": 9,
    "sim": 10,
    "sweep": 11,
    "api": 12, "commands": 12, "cli": 13,
}
MAX_MODULE_LINES = 400
MAX_FUNCTION_LINES = 60
COMPILED = ("planner/kernels/",)  # numba kernels: one function a loop nest, by design


def modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE)
        if "_data" in rel.parts:
            continue
        yield rel, ast.parse(path.read_text(), str(path))


def unit(rel: Path) -> str:
    """The layer a module belongs to: its package, or its own name for a top-level module."""
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


def imported(tree: ast.AST):
    """(module imported, names imported from it) for every import of the package, at any depth."""
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("adrrt_sumo"):
            yield node.module, [a.name for a in node.names]
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("adrrt_sumo"):
                    yield a.name, []


def test_every_package_and_top_level_module_has_a_rank():
    units = {unit(rel) for rel, _ in modules() if rel.name != "__init__.py" or len(rel.parts) > 1}
    assert units - set(RANKS) == set(), "give new packages a rank in RANKS"


def test_imports_only_point_down_the_layers():
    wrong = []
    for rel, tree in modules():
        me = unit(rel)
        for module, _ in imported(tree):
            parts = module.split(".")
            if len(parts) < 2:
                continue
            other = parts[1]
            if other != me and RANKS.get(other, -1) >= RANKS.get(me, -1):
                wrong.append(f"{rel} imports {module}")
    assert wrong == []


def test_no_private_name_crosses_a_module():
    wrong = []
    for rel, tree in modules():
        for module, names in imported(tree):
            if any(p.startswith("_") and p != "__init__" for p in module.split(".")[1:]):
                wrong.append(f"{rel} imports the private module {module}")
            wrong += [f"{rel} imports {module}.{n}" for n in names if n.startswith("_")]
    assert wrong == []


@pytest.mark.parametrize("limit", [MAX_MODULE_LINES])
def test_no_module_is_too_long(limit):
    long = [f"{rel}: {len((PACKAGE / rel).read_text().splitlines())}" for rel, _ in modules()
            if len((PACKAGE / rel).read_text().splitlines()) > limit]
    assert long == []


def test_no_function_is_too_long():
    long = []
    for rel, tree in modules():
        if any(str(rel).startswith(c) for c in COMPILED):
            continue
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_FUNCTION_LINES:
                    long.append(f"{rel}:{node.name} {n}")
    assert long == []
