"""The import direction of the packages (docs/architecture.md, "Layers"), read from the source.

Every ``import`` of the package is found by walking each module's syntax tree, so the imports
inside functions count as much as those at the top: a package may import only from packages of
an earlier layer, or of its own layer without a cycle between packages.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import networkx as nx

PACKAGE = Path(__file__).resolve().parent.parent / "sra_aug"

#: The layers, lowest first. ``sim`` compiles and simulates resolved models; the ``scenario`` stage
#: prepares them (overrides, fault values, neutral elision) and calls sim. ``studio`` is a front
#: end below ``cli``: the studio uses the packages, the CLI's ``sra studio`` starts it.
LAYERS = (
    ("units", "errors", "expr", "atomic", "gcpause", "import_window"),
    ("library",),
    ("netlist",),
    ("sim",),
    ("rules",),
    ("scenario",),
    ("analysis",),
    ("sweep", "scale"),
    ("report",),
    ("studio",),
    ("cli",),
)
RANK = {name: i for i, layer in enumerate(LAYERS) for name in layer}

#: (importing module, imported package) pairs allowed against the layers, each with its reason.
KNOWN_EXCEPTIONS: dict[tuple[str, str], str] = {}


def _package_of(module: str) -> str | None:
    """The first-level package of ``sra_aug.<package>...``; None outside sra_aug or for the root
    module itself (``sra_aug.__version__``)."""
    parts = module.split(".")
    return parts[1] if parts[0] == "sra_aug" and len(parts) > 1 else None


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@functools.cache
def imports() -> list[tuple[str, str, int, str]]:
    """(module, imported sra_aug module, line, package of the module) for every import statement."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = _module_name(path)
        home = _package_of(module)
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                assert not node.level, f"{path}:{node.lineno}: a relative import (the project imports absolutely)"
                targets = [node.module]
                if targets == ["sra_aug"]:  # from sra_aug import expr (not: import __version__)
                    targets = [f"sra_aug.{a.name}" for a in node.names
                               if (PACKAGE / a.name).is_dir() or (PACKAGE / f"{a.name}.py").is_file()]
            else:
                continue
            found += [(module, t, node.lineno, home) for t in targets if t and t.startswith("sra_aug")]
    return found


def _edges() -> list[tuple[str, str, str, int]]:
    """(package, imported package, module, line) for every import between two packages."""
    out = []
    for module, target, line, home in imports():
        other = _package_of(target)
        if home is not None and other is not None and other != home:
            out.append((home, other, module, line))
    return out


def test_every_package_is_in_a_layer():
    packages = {p.stem if p.is_file() else p.name for p in PACKAGE.iterdir()
                if (p.suffix == ".py" and p.stem != "__init__") or (p / "__init__.py").exists()}
    assert packages == set(RANK)


def test_imports_go_down_the_layers():
    wrong = [f"{module}:{line}: {home} imports {other}"
             for home, other, module, line in _edges()
             if RANK[other] > RANK[home] and (module, other) not in KNOWN_EXCEPTIONS]
    assert not wrong, "imports against the layers:\n" + "\n".join(wrong)


def test_no_cycles_between_packages():
    graph = nx.DiGraph((home, other) for home, other, module, _ in _edges() if (module, other) not in KNOWN_EXCEPTIONS)
    assert list(nx.simple_cycles(graph)) == []


def test_the_scan_sees_function_level_imports():
    """The scan reads the imports inside functions too (the sim -> scenario cycle was one)."""
    lines = {(module, target) for module, target, _, _ in imports()}
    # a function-level import of the sweep's evaluator: the scenario stage, imported when it runs
    assert ("sra_aug.sweep.evaluate", "sra_aug.scenario") in lines


def test_the_known_exceptions_are_still_needed():
    edges = {(module, other) for _, other, module, _ in _edges()}
    assert set(KNOWN_EXCEPTIONS) <= edges
