"""An import contract (after poliastro): ``analytic/`` stays free of jsbsim, matplotlib and I/O."""
import ast
from pathlib import Path

import pytest

ANALYTIC = Path(__file__).resolve().parents[1] / "analytic"
FORBIDDEN_MODULES = {"jsbsim", "matplotlib", "harness", "os", "io", "pathlib", "shutil", "subprocess",
                     "socket", "json", "tomllib", "csv", "pickle", "sqlite3", "urllib", "logging", "sys"}
FORBIDDEN_CALLS = {"open", "print", "input", "exec", "eval", "__import__"}
FORBIDDEN_ATTRIBUTES = {"to_csv", "to_json", "to_html", "to_excel", "to_parquet", "to_pickle", "savefig",
                        "read_csv", "read_json", "read_table", "read_excel", "read_parquet", "read_pickle",
                        "savetxt", "loadtxt", "save", "load", "tofile", "fromfile", "genfromtxt", "show"}


def _violations(path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            names = [node.module or ""]
        else:
            names = []
        for name in names:
            if name.split(".")[0] in FORBIDDEN_MODULES:
                yield f"{path.name}:{node.lineno} imports {name}"
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in FORBIDDEN_CALLS:
            yield f"{path.name}:{node.lineno} calls {node.func.id}()"
        if isinstance(node, ast.Attribute) and node.attr in FORBIDDEN_ATTRIBUTES:
            yield f"{path.name}:{node.lineno} uses .{node.attr}"


@pytest.mark.parametrize("path", sorted(ANALYTIC.glob("*.py")), ids=lambda p: p.name)
def test_analytic_module_is_pure(path):
    assert list(_violations(path)) == []


def test_the_rule_catches_a_violation(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import matplotlib.pyplot as plt\nfrom os import path\nprint(1)\ndf.to_csv('x')\n")
    assert len(list(_violations(bad))) == 4


# harness/ by layer (a floor may import only the floors below it and itself): the layout shows
# the architecture, and an import that runs back up fails here
HARNESS = Path(__file__).resolve().parents[1] / "harness"
FLOORS = ["sim", "io", "reconcile", "report", "commands"]


def _harness_imports(path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("harness"):
            parts = node.module.split(".")
            if len(parts) == 1:     # from harness import sim, io, ...
                yield from ((node.lineno, a.name) for a in node.names)
            else:
                yield node.lineno, parts[1]


def _floor_violations(path, layer):
    allowed = set(FLOORS[:FLOORS.index(layer) + 1])
    for lineno, target in _harness_imports(path):
        if target not in allowed:
            yield f"{layer}/{path.name}:{lineno} imports harness.{target}"


@pytest.mark.parametrize("layer", FLOORS)
def test_harness_layers_import_only_downwards(layer):
    bad = [v for path in sorted((HARNESS / layer).glob("*.py")) for v in _floor_violations(path, layer)]
    assert bad == []


def test_the_layer_rule_catches_an_upward_import(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from harness.commands.report import main\nfrom harness.sim import units\nfrom harness import io\n")
    assert list(_floor_violations(bad, "sim")) == ["sim/bad.py:1 imports harness.commands",
                                                  "sim/bad.py:3 imports harness.io"]
    assert list(_floor_violations(bad, "commands")) == []


@pytest.mark.parametrize("path", sorted((Path(__file__).resolve().parents[1] / "bench").glob("*.py")),
                         ids=lambda p: p.name)
def test_benchmarks_import(path):
    # the benchmarks are not run by the tests (timings on a shared machine prove nothing), but
    # they must stay runnable: each imports cleanly against the current package
    import importlib.util
    spec = importlib.util.spec_from_file_location(f"bench_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    if path.name.startswith("bench_"):       # a benchmark; the others are their helpers
        assert callable(getattr(module, "main", None))
