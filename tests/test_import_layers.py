"""The subpackages of autotamp import one way: no import cycle between them, not even a late one.

Every module under ``src/autotamp`` is parsed (imports at any depth, inside functions too) into a
graph between the top-level units (``autotamp.stl``, ``autotamp.world``, ..., ``autotamp.verify``);
cycles inside one unit are that unit's business.
"""

from __future__ import annotations

import ast
from collections import defaultdict
from collections.abc import Callable, Mapping
from pathlib import Path

import pytest

SOURCE = Path(__file__).resolve().parents[1] / "src" / "autotamp"

KNOWN_CYCLES: Mapping[frozenset[str], str] = {
    frozenset({"stl", "world"}): (
        "stl's monitor, states and explain read autotamp.world geometry and scenarios, while "
        "world.files uses stl.lexer and stl.check and world.describe uses stl.printer"
    ),
}
"""Cycles that exist today and are waiting for a fix; each must stay exactly this set of units."""

Graph = Mapping[str, Mapping[str, list[str]]]
"""unit -> imported unit -> the import sites (``module:line``)."""


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(SOURCE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imported(node: ast.Import | ast.ImportFrom, module: str, is_package: bool) -> list[str]:
    """The absolute names an import statement of ``module`` reaches."""
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    if node.level:
        package = module.split(".") if is_package else module.split(".")[:-1]
        base = package[: len(package) - node.level + 1]
        target = ".".join([*base, node.module] if node.module else base)
    else:
        target = node.module or ""
    if target == "autotamp":
        return [f"autotamp.{alias.name}" for alias in node.names]
    return [target]


def _unit(name: str) -> str | None:
    """The top-level unit of an ``autotamp`` module name (None: the root package or not ours)."""
    parts = name.split(".")
    return parts[1] if parts[0] == "autotamp" and len(parts) > 1 else None


def import_graph(unit_of: Callable[[str], str | None] | None = None) -> Graph:
    """Which unit imports which, from the source of every module under ``src/autotamp``.

    ``unit_of`` names a module's unit (None: not counted); by default the top-level subpackage.
    """
    unit_of = unit_of or _unit
    graph: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for path in sorted(SOURCE.rglob("*.py")):
        module = _module_name(path)
        source = unit_of(module)
        if source is None:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
            if not isinstance(node, ast.Import | ast.ImportFrom):
                continue
            for name in _imported(node, module, path.name == "__init__.py"):
                target = unit_of(name)
                if target is not None and target != source:
                    graph[source][target].append(f"{module}:{node.lineno}")
    return graph


def _planner_module(name: str) -> str | None:
    """The module of ``autotamp.planner`` that ``name`` is or lies in (the back ends count as one;
    the package itself, which only re-exports, is left out)."""
    parts = name.split(".")
    if parts[:2] != ["autotamp", "planner"] or len(parts) < 3:
        return None
    return parts[2]


def strongly_connected(graph: Graph) -> list[frozenset[str]]:
    """The units that reach each other (Tarjan), only groups of two or more."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    groups: list[frozenset[str]] = []

    def visit(unit: str) -> None:
        index[unit] = low[unit] = len(index)
        stack.append(unit)
        for other in graph.get(unit, {}):
            if other not in index:
                visit(other)
                low[unit] = min(low[unit], low[other])
            elif other in stack:
                low[unit] = min(low[unit], index[other])
        if low[unit] == index[unit]:
            group = []
            while not group or group[-1] != unit:
                group.append(stack.pop())
            if len(group) > 1:
                groups.append(frozenset(group))

    for unit in sorted(graph):
        if unit not in index:
            visit(unit)
    return groups


def _cycle_in(group: frozenset[str], graph: Graph) -> list[str]:
    """One cycle through the units of ``group``, as a path that ends where it starts."""
    start = min(group)
    path = [start]
    seen = {start}

    def walk(unit: str) -> bool:
        for other in sorted(graph.get(unit, {})):
            if other == start:
                path.append(start)
                return True
            if other in group and other not in seen:
                seen.add(other)
                path.append(other)
                if walk(other):
                    return True
                path.pop()
        return False

    walk(start)
    return path


def describe(group: frozenset[str], graph: Graph) -> str:
    """A cycle of ``group`` and the first import sites of each of its steps."""
    cycle = _cycle_in(group, graph)
    steps = [
        f"  {a} -> {b}: {', '.join(graph[a][b][:3])}{' ...' if len(graph[a][b]) > 3 else ''}"
        for a, b in zip(cycle, cycle[1:])
    ]
    return " -> ".join(cycle) + "\n" + "\n".join(steps)


def _imports(graph: Graph, unit: str, of: set[str]) -> dict[str, list[str]]:
    """Where ``unit`` imports any of the units ``of``."""
    return {target: sites for target, sites in graph.get(unit, {}).items() if target in of}


def test_the_graph_sees_the_imports_it_should():
    graph = import_graph()
    assert any(site.startswith("autotamp.evaluate.methods:") for site in graph["evaluate"]["baselines"])
    assert any(site.startswith("autotamp.baselines.") for site in graph["baselines"]["methods"])


def test_a_cycle_is_reported_with_its_import_sites():
    graph = {"a": {"b": ["autotamp.a.x:1"]}, "b": {"c": ["autotamp.b.y:2"]}, "c": {"a": ["autotamp.c.z:3"]}}
    assert strongly_connected(graph) == [frozenset("abc")]
    assert describe(frozenset("abc"), graph).splitlines() == [
        "a -> b -> c -> a",
        "  a -> b: autotamp.a.x:1",
        "  b -> c: autotamp.b.y:2",
        "  c -> a: autotamp.c.z:3",
    ]


def test_the_subpackages_import_one_way():
    graph = import_graph()
    unknown = [group for group in strongly_connected(graph) if group not in KNOWN_CYCLES]
    assert not unknown, "import cycles between subpackages:\n" + "\n".join(
        describe(group, graph) for group in unknown
    )


def test_the_planner_modules_import_one_way():
    """The search (solve), its diagnosis and the tries they share import one way: no cycle, not even a late one."""
    graph = import_graph(_planner_module)
    assert "diagnose" in graph["solve"] and "tries" in graph["diagnose"]
    cycles = strongly_connected(graph)
    assert not cycles, "import cycles between modules of autotamp.planner:\n" + "\n".join(
        describe(group, graph) for group in cycles
    )


def test_the_method_interface_sits_below_the_baselines_and_the_evaluation():
    graph = import_graph()
    assert not _imports(graph, "methods", {"baselines", "evaluate", "cli"})
    assert not _imports(graph, "baselines", {"evaluate", "cli"})


@pytest.mark.parametrize(
    "units",
    [
        pytest.param(units, marks=pytest.mark.xfail(strict=True, reason=reason), id="-".join(sorted(units)))
        for units, reason in KNOWN_CYCLES.items()
    ],
)
def test_a_known_cycle_is_gone(units: frozenset[str]):
    graph = import_graph()
    assert units not in strongly_connected(graph), describe(units, graph)
