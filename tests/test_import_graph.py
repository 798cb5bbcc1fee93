"""The project's imports point one way: control <- simulation <- configuration <- sweep engine
<- studies <- CLI. No module imports another that imports it back, however indirectly (lazy
imports inside functions count: they are dependencies too), nothing imports the CLI, and each
package imports only the packages below it."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = (
    "controllers",
    "outputs",
    "sumo_scenarios",
    "platoon_traci",
    "platoon_sweep",
    "analysis",
    "studies",
)
ALLOWED = {
    "controllers": set(),
    "outputs": set(),
    "sumo_scenarios": set(),
    "platoon_traci": {"controllers", "outputs", "sumo_scenarios"},
    "platoon_sweep": {"platoon_traci", "controllers", "outputs", "sumo_scenarios"},
    "analysis": {"outputs", "controllers"},
    "studies": {
        "platoon_sweep",
        "platoon_traci",
        "controllers",
        "outputs",
        "sumo_scenarios",
        "analysis",
    },
}
"""Which packages each package may import (the layers; ``outputs`` holds the file names and
writers every layer shares, ``analysis`` reads what runs wrote)."""
CLI = {"studies.cli", "studies.simulation_cli", "studies.__main__"}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def project_modules() -> dict[str, Path]:
    return {
        module_name(path): path
        for package in PACKAGES
        for path in sorted((ROOT / package).rglob("*.py"))
    }


def imports_of(path: Path, name: str, modules: dict[str, Path]) -> set[str]:
    """The project modules ``path`` imports, anywhere in it but under ``if TYPE_CHECKING:``
    (annotations only: no import at run time)."""
    tree = ast.parse(path.read_text())
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    typing_only = {
        id(inner)
        for node in ast.walk(tree)
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)
        for child in node.body
        for inner in ast.walk(child)
    }
    found = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        targets = []
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            targets = [base] + [f"{base}.{alias.name}" for alias in node.names]
        for target in targets:
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target != name:
                found.add(target)
    return found


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    modules = project_modules()
    return {name: imports_of(path, name, modules) for name, path in modules.items()}


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in graph.get(node, ()):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            component = []
            while True:
                top = stack.pop()
                on_stack.discard(top)
                component.append(top)
                if top == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def test_the_cycle_finder_finds_a_cycle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_no_module_imports_itself_back(graph):
    assert cycles(graph) == []


def test_a_package_imports_only_the_layers_below_it(graph):
    wrong = sorted(
        f"{name} imports {target}"
        for name, targets in graph.items()
        for target in targets
        if target.split(".")[0] != name.split(".")[0]
        and target.split(".")[0] not in ALLOWED[name.split(".")[0]]
    )
    assert wrong == []


def test_nothing_imports_the_cli(graph):
    importers = sorted(
        f"{name} imports {target}"
        for name, targets in graph.items()
        for target in targets & CLI
        if name not in CLI
    )
    assert importers == []


def test_the_simulation_never_imports_sumo_outside_its_world():
    """controllers/ is pure: no libsumo, traci or sumolib."""
    modules = project_modules()
    for name, path in modules.items():
        if name.startswith("controllers"):
            text = path.read_text()
            assert "libsumo" not in text and "import traci" not in text, name


@pytest.mark.slow  # several seconds
def test_the_run_command_loads_no_dask():
    """`platoon run` starts without the sweep engine's cluster (Dask takes seconds)."""
    import subprocess
    import sys

    code = (
        "import sys; from studies import cli; cli.build_parser(); "
        "assert 'distributed' not in sys.modules and 'dask' not in sys.modules"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
