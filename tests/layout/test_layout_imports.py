"""The house's layers: the library (shared/sandgen) never imports the services, and no module
imports itself back through others. The import graph is read from the sources with `ast`, function-level
imports included (an import inside a function still ties the two modules together). The benchmarks have
one home, services/bench: services/api holds the HTTP app alone."""

from __future__ import annotations

import ast
import inspect
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SOURCE_ROOTS = {"sandgen": ROOT / "shared", "services": ROOT}


def _modules() -> dict[str, Path]:
    """Dotted module name -> file, for every module of the library and the services."""
    found = {}
    for top, base in SOURCE_ROOTS.items():
        for path in sorted((base / top).rglob("*.py")):
            parts = list(path.relative_to(base).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            found[".".join(parts)] = path
    return found


def _imported(node: ast.AST, module: str, is_package: bool, known: set[str]) -> list[str]:
    """Known modules one import statement names (the most specific one of each name)."""
    names = []
    if isinstance(node, ast.Import):
        names = [alias.name for alias in node.names]
    elif isinstance(node, ast.ImportFrom):
        if node.level:
            package = module.split(".") if is_package else module.split(".")[:-1]
            base = ".".join(package[: len(package) - node.level + 1] + ([node.module] if node.module else []))
        else:
            base = node.module or ""
        names = [f"{base}.{alias.name}" for alias in node.names] + [base]
    targets = []
    for name in names:
        while name and name not in known:
            name = name.rpartition(".")[0]
        if name and name != module:
            targets.append(name)
    return targets


def import_graph() -> dict[str, set[str]]:
    modules = _modules()
    known = set(modules)
    graph = {}
    for name, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        is_package = path.name == "__init__.py"
        graph[name] = {t for node in ast.walk(tree) for t in _imported(node, name, is_package, known)}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan's algorithm)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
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
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_graph_is_read():
    graph = import_graph()
    assert "sandgen.geometry.metrics" in graph and "services.api.app" in graph
    assert "sandgen.catalog.models" in graph["sandgen.catalog.jobs"]


def test_the_library_never_imports_the_services():
    offending = sorted(f"{m} -> {t}" for m, targets in import_graph().items() if m.startswith("sandgen")
                       for t in targets if t.startswith("services"))
    assert offending == []


def test_no_import_circles():
    assert cycles(import_graph()) == []


def test_the_benchmarks_live_in_services_bench_alone():
    modules = import_graph()
    benches = sorted(m for m in modules if "bench" in m and not (m == "services.bench" or m.startswith("services.bench.")))
    assert benches == []
    assert {"services.bench.catalog", "services.bench.fidelity", "services.bench.model_memory"} <= set(modules)


def test_the_model_registry_is_the_librarys_and_the_model_cache_the_workers():
    """One registry (sandgen.model.registry) that the settings, the API and the CLI read, and one cache
    of loaded models (services.worker.model_cache) that the batches sample from."""
    graph = import_graph()
    readers = sorted(m for m, targets in graph.items() if "sandgen.model.registry" in targets)
    assert {"sandgen.config", "services.api.routes.models", "services.cli.models"} <= set(readers)
    assert "services.worker.model_cache" in graph["services.worker.generation"]
    assert not any("model_cache" in t for m, targets in graph.items() if m.startswith("sandgen") for t in targets)


def test_every_bench_command_runs_a_body_from_services_bench():
    """Each `sandgen bench NAME` command parses and prints; what it measures is imported from services.bench."""
    from services.cli.main import bench_app

    commands = {}
    for command in bench_app.registered_commands:
        tree = ast.parse(textwrap.dedent(inspect.getsource(command.callback)))
        commands[command.name or command.callback.__name__] = {
            node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module}
    assert len(commands) >= 15
    assert [name for name, imported in commands.items()
            if not any(m.startswith("services.bench.") for m in imported)] == []


def test_a_circle_is_found():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
