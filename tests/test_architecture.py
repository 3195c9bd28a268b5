"""The package's structure, read from its imports: no cycles, and each physics domain sealed.

Every ``import`` and ``from ... import`` in ``shipwake_cli`` counts, at module
level or inside a function (a lazy import is still a dependency), and under
``TYPE_CHECKING`` too. Three rules:

1. No module imports itself through others (no cycle of modules).
2. No cycle of packages: ``cli``, ``pipeline``, ``io``, ``scenario``, ... and
   each physics domain (``physics.ocean``, ``physics.kelvin``, ...) as its own
   package, the modules at the root of ``shipwake_cli`` and of ``physics`` each
   their own. So the layers stay layers.
3. A physics domain's modules are private to it: code elsewhere in the
   package imports from ``shipwake_cli.physics.<domain>`` (its ``__init__``,
   which names its public functions in ``__all__``), never from one of its
   modules. Tests, benchmarks and docs scripts may look inside.

Plus: physics imports no I/O (no file format, no scenario, no pipeline).
"""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "shipwake_cli"
DOMAINS = ("ocean", "kelvin", "linear", "spray", "motion", "splat")
"""The subpackages of physics whose modules are private to them."""

NOT_IN_PHYSICS = (
    "shipwake_cli.io",
    "shipwake_cli.pipeline",
    "shipwake_cli.scenario",
    "shipwake_cli.cli",
    "shipwake_cli.preview",
    "shipwake_cli.hulls",
    "pxr",
    "OpenEXR",
    "trimesh",
    "ruamel",
)


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path: Path, name: str) -> list[list[str]]:
    """What each import statement of ``path`` (module ``name``) may name, absolute.

    ``import a.b`` gives ``[a.b]``; ``from a import b, c`` gives ``[a, a.b, a.c]``
    (``a.b`` is a module or a name in ``a``; :func:`import_graph` decides).
    """
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [[alias.name] for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
                package = package[: len(package) - node.level + 1]
                base = ".".join([*package, base] if base else package)
            found.append([base, *(f"{base}.{alias.name}" for alias in node.names)])
    return found


def import_graph(root: Path, package: str = PACKAGE) -> dict[str, set[str]]:
    """module -> the package's modules it imports.

    ``from a import b`` is an edge to the module ``a.b`` where there is one,
    else to ``a`` (a name defined in ``a`` or its ``__init__``).
    """
    files = {module_name(p, root): p for p in (root / package).rglob("*.py")}
    graph = {}
    for name, path in files.items():
        targets = set()
        for statement in imports_of(path, name):
            base, *names = statement
            if not names:
                targets.update(m for m in [base] if m in files)
                continue
            modules = [n for n in names if n in files]
            targets.update(modules)
            if len(modules) < len(names) and base in files:
                targets.add(base)
        targets.discard(name)
        graph[name] = targets
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected parts of more than one node (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in sorted(graph.get(node, ())):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            part = []
            while True:
                top = stack.pop()
                on_stack.discard(top)
                part.append(top)
                if top == node:
                    break
            if len(part) > 1:
                found.append(sorted(part))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def package_of(module: str) -> str:
    """The package a module counts in for rule 2."""
    parts = module.split(".")
    if len(parts) >= 3 and parts[1] == "physics" and parts[2] in DOMAINS:
        return ".".join(parts[:3])
    if len(parts) >= 2:
        return ".".join(parts[:2])
    return module


def package_graph(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for source, targets in graph.items():
        mine = package_of(source)
        out.setdefault(mine, set()).update(package_of(t) for t in targets if package_of(t) != mine)
    return out


def private_imports(graph: dict[str, set[str]]) -> list[str]:
    """``A imports B`` where B is a module of a physics domain and A is outside that domain."""
    bad = []
    for source, targets in graph.items():
        for target in targets:
            domain = package_of(target)
            sealed = domain.startswith(f"{PACKAGE}.physics.") and target != domain
            if sealed and package_of(source) != domain:
                bad.append(f"{source} imports {target} (use {domain})")
    return sorted(bad)


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    return import_graph(ROOT)


def test_no_module_imports_itself_through_others(graph):
    assert cycles(graph) == []


def test_no_cycle_of_packages(graph):
    packages = package_graph(graph)
    assert cycles(packages) == [], {p: sorted(t) for p, t in packages.items()}


def test_nothing_outside_a_physics_domain_imports_its_modules(graph):
    assert private_imports(graph) == []


def test_physics_imports_no_io():
    bad = []
    for path in (ROOT / PACKAGE / "physics").rglob("*.py"):
        name = module_name(path, ROOT)
        for statement in imports_of(path, name):
            if statement[0].startswith(NOT_IN_PHYSICS):
                bad.append(f"{name} imports {statement[0]}")
    assert bad == []


@pytest.mark.parametrize("domain", DOMAINS)
def test_each_domain_names_its_public_functions(domain):
    package = importlib.import_module(f"{PACKAGE}.physics.{domain}")
    names = getattr(package, "__all__", None)
    assert names, f"physics.{domain}.__init__ has no __all__"
    assert package.__doc__ and "Modules" in package.__doc__
    for public in names:
        assert hasattr(package, public), public
        assert not public.startswith("_"), public


def _write(root: Path, files: dict[str, str]) -> None:
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def test_the_checks_find_what_they_look_for(tmp_path):
    """A small package with a module cycle, a package cycle and a private import."""
    _write(
        tmp_path,
        {
            "shipwake_cli/__init__.py": "",
            "shipwake_cli/a.py": "from shipwake_cli import b\n",
            "shipwake_cli/b.py": "def f():\n    from shipwake_cli.a import x\n",
            "shipwake_cli/io/__init__.py": "",
            "shipwake_cli/io/w.py": "from shipwake_cli.pipeline.run import go\n",
            "shipwake_cli/pipeline/__init__.py": "",
            "shipwake_cli/pipeline/run.py": "from shipwake_cli.io import w\n"
            "from shipwake_cli.physics.ocean.tile import T\n",
            "shipwake_cli/physics/__init__.py": "",
            "shipwake_cli/physics/ocean/__init__.py": "from .tile import T\n",
            "shipwake_cli/physics/ocean/tile.py": "T = 1\n",
        },
    )
    graph = import_graph(tmp_path)
    assert ["shipwake_cli.a", "shipwake_cli.b"] in cycles(graph)
    assert graph["shipwake_cli.physics.ocean"] == {"shipwake_cli.physics.ocean.tile"}
    assert ["shipwake_cli.io", "shipwake_cli.pipeline"] in cycles(package_graph(graph))
    assert private_imports(graph) == [
        "shipwake_cli.pipeline.run imports shipwake_cli.physics.ocean.tile "
        "(use shipwake_cli.physics.ocean)"
    ]
