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
# the architecture, and an import that runs back up fails here. sim: the JSBSim boundary; io: files
# in and out; runner: flying many cases; reconcile: one run against the hand methods and a manual;
# studies: what-ifs, samples, the runway limit (each reconciles its cases); regression: the nightly
# suite (its cases are a what-if's); survey: every package aircraft through compare, no baseline;
# presentation: figures and tables as they are shown; report: the sections; api: the public functions, a
# module per family (import harness); commands: the CLI's subcommands, thin layers over the api
HARNESS = Path(__file__).resolve().parents[1] / "harness"
FLOORS = ["sim", "io", "runner", "reconcile", "studies", "regression", "survey", "presentation", "report", "api",
          "commands"]
#: harness/sim/ in rooms, each importing only the rooms before it: the aircraft's files, what a flight
#: leaves, then the flight itself; below them all the floor's own modules, which every room shares
#: (units.py, the one boundary of JSBSim's units; paths.py, the JSBSim root; conditions.py, a case resolved)
SIM_ROOMS = ["model", "record", "flight"]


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


def _sim_imports(path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("harness.sim"):
            parts = node.module.split(".")
            if len(parts) == 2:     # from harness.sim import units, model, ...
                yield from ((node.lineno, a.name) for a in node.names)
            else:
                yield node.lineno, parts[2]


def _room_violations(path, room):
    allowed = set(SIM_ROOMS[:SIM_ROOMS.index(room) + 1]) | {"units", "paths", "conditions"}
    for lineno, target in _sim_imports(path):
        if target not in allowed:
            yield f"sim/{room}/{path.name}:{lineno} imports harness.sim.{target}"


@pytest.mark.parametrize("layer", FLOORS)
def test_harness_layers_import_only_downwards(layer):
    one_module = HARNESS / f"{layer}.py"
    paths = [one_module] if one_module.is_file() else sorted((HARNESS / layer).rglob("*.py"))
    assert paths, layer
    bad = [v for path in paths for v in _floor_violations(path, layer)]
    assert bad == []


@pytest.mark.parametrize("room", SIM_ROOMS)
def test_the_rooms_of_sim_import_only_the_rooms_before_them(room):
    paths = sorted((HARNESS / "sim" / room).glob("*.py"))
    assert len(paths) > 2, room
    assert [v for path in paths for v in _room_violations(path, room)] == []


def test_sim_holds_its_rooms_and_its_two_boundary_modules_only():
    sim = HARNESS / "sim"
    assert {p.name for p in sim.iterdir() if p.is_dir() and (p / "__init__.py").is_file()} == set(SIM_ROOMS)
    assert {p.name for p in sim.glob("*.py")} == {"__init__.py", "units.py", "paths.py", "conditions.py"}


def test_the_room_rule_catches_an_import_from_a_later_room(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from harness.sim.flight.session import Session\nfrom harness.sim import units, record\n"
                   "from harness.sim.model import aircraft_xml\n")
    assert list(_room_violations(bad, "model")) == ["sim/model/bad.py:1 imports harness.sim.flight",
                                                    "sim/model/bad.py:2 imports harness.sim.record"]
    assert list(_room_violations(bad, "flight")) == []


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


def test_every_harness_folder_is_a_floor():
    folders = {p.name for p in HARNESS.iterdir() if p.is_dir() and (p / "__init__.py").is_file()}
    assert not [f for f in FLOORS if (HARNESS / f"{f}.py").is_file()]     # every floor a folder
    assert folders - {"jsbsim_root"} == set(FLOORS)


def _module_graph(package_root):
    """{module: the harness modules it imports, at the top or inside a function}."""
    graph = {}
    for path in sorted(package_root.rglob("*.py")):
        name = ".".join(path.relative_to(package_root.parent).with_suffix("").parts).removesuffix(".__init__")
        found = set()
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("harness"):
                found.add(node.module)
                found.update(f"{node.module}.{a.name}" for a in node.names)
            elif isinstance(node, ast.Import):
                found.update(a.name for a in node.names if a.name.startswith("harness"))
        graph[name] = found
    return {m: {d for d in deps if d in graph and d != m} for m, deps in graph.items()}


def _cycles(graph):
    """The import circles of ``graph``, each as the list of its modules (a depth-first search)."""
    state, stack, out = {}, [], []

    def visit(m):
        state[m] = "open"
        stack.append(m)
        for d in sorted(graph[m]):
            if state.get(d) == "open":
                out.append([*stack[stack.index(d):], d])
            elif d not in state:
                visit(d)
        stack.pop()
        state[m] = "done"

    for m in sorted(graph):
        if m not in state:
            visit(m)
    return out


def test_no_harness_module_imports_itself_back_through_another():
    # a function-level import counts: it is how a circle hides (batch and flightplan had one)
    packages = {m for m in _module_graph(HARNESS) if m.count(".") == 1 and (HARNESS / m.split(".")[1]).is_dir()}
    graph = {m: deps - packages for m, deps in _module_graph(HARNESS).items()}   # a package's __init__ is no edge
    assert _cycles(graph) == []


def test_the_circle_rule_catches_a_circle(tmp_path):
    pkg = tmp_path / "harness"
    (pkg / "runner").mkdir(parents=True)
    (pkg / "runner" / "a.py").write_text("from harness.runner.b import x\n")
    (pkg / "runner" / "b.py").write_text("def f():\n    from harness.runner import a\n")
    assert _cycles(_module_graph(pkg)) == [["harness.runner.a", "harness.runner.b", "harness.runner.a"]]


def _method_lists(path, ids):
    """Literal tuples, lists and sets in ``path`` that spell out ``ids`` (or all but the ODE RK23)."""
    wanted = {frozenset(ids), frozenset(ids) - {"ode23"}, frozenset(i for i in ids if not i.startswith("ode"))}
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if (isinstance(node, (ast.Tuple, ast.List, ast.Set)) and node.elts
                and all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.elts)
                and frozenset(e.value for e in node.elts) in wanted):
            yield f"{path.name}:{node.lineno}"


def test_the_hand_methods_are_listed_once():
    # analytic.methods.REGISTRY is the one list (id, label, source, role) that every table and
    # figure reads; the list typed again elsewhere (it was, six times) drifts from it. A subset with a
    # reason of its own (the closed forms the document prints, a figure's three lines) is no such list.
    import analytic
    ids = tuple(analytic.METHODS)
    assert ids == ("eq15", "eq5", "eq23", "euler", "ode23", "ode")        # the document's, in its order
    typed = [v for root in (HARNESS, ANALYTIC) for p in sorted(root.rglob("*.py")) for v in _method_lists(p, ids)]
    assert typed == []


def test_the_list_rule_catches_a_typed_list(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text('M = ("eq15", "eq5", "eq23", "euler", "ode23", "ode")\nH = ["eq15", "eq5", "eq23", "euler"]\n'
                   'ok = ("eq5", "eq23", "ode")\n')
    assert list(_method_lists(bad, ("eq15", "eq5", "eq23", "euler", "ode23", "ode"))) == ["bad.py:1", "bad.py:2"]


def _tracked(*patterns):
    """The project's files git tracks (those matching ``patterns``), relative to the root."""
    import subprocess
    return subprocess.run(["git", "ls-files", *patterns], cwd=HARNESS.parent, capture_output=True, text=True,
                          check=True).stdout.split()


def _with_next(text):
    lines = text.splitlines()
    return list(zip(lines, [*lines[1:], ""], strict=True))


def test_no_file_of_the_project_names_an_issue_number():
    # a reader of the repository has no tracker to follow a ticket number to: a bound cites the page, manual or bench
    # it rests on (docs/accuracy.md); the history is the changelog's
    import re
    root = HARNESS.parent
    files = _tracked()
    pattern = re.compile(r"(\b|_)issues?[ _]#?\d", re.IGNORECASE)     # "issue", then a number: spaced, "#" or in a name
    # line by line, and each line with the next (a reference wrapped across two)
    named = [f"{name}:{n}" for name in files if name != "CHANGELOG.md" and (root / name).is_file()
             for n, (line, after) in enumerate(_with_next((root / name).read_text(errors="ignore")), 1)
             if pattern.search(line) or pattern.search(f"{line.rstrip()} {after.lstrip()}"[len(line.rstrip()) - 8:])]
    assert named == []


def test_the_tests_are_laid_out_like_the_code():
    # a floor's tests in tests/<floor>/, the hand methods' in tests/analytic/, the aircraft files' (aircraft/,
    # engine/, systems/) in tests/aircraft/; at the top, the public API's, the CLI's (its commands run through
    # it) and the project's own (install, docs, layout)
    tests = Path(__file__).resolve().parent
    folders = {p.name for p in tests.iterdir() if p.is_dir() and any(p.glob("test_*.py"))}
    floors = {f for f in FLOORS if (HARNESS / f).is_dir()}
    assert folders == (floors - {"api", "commands"}) | {"analytic", "aircraft"}
    top = {p.name for p in tests.glob("test_*.py")}
    assert "test_api.py" in top and "test_cli_hand.py" in top


def _runtime_imports(path):
    """The top-level modules ``path`` imports when it runs (an import under ``if TYPE_CHECKING:`` is not)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    checking = {id(n) for node in ast.walk(tree) if isinstance(node, ast.If)
                and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"
                for n in ast.walk(node)}
    for node in ast.walk(tree):
        if id(node) in checking:
            continue
        if isinstance(node, ast.Import):
            yield from (a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            yield node.module.split(".")[0]


def test_matplotlib_draws_in_the_presentation_floor_only():
    drawing = sorted(str(p.relative_to(HARNESS)) for p in HARNESS.rglob("*.py")
                     if "matplotlib" in set(_runtime_imports(p)))
    assert drawing and all(p.startswith("presentation/") for p in drawing), drawing


def test_no_two_modules_open_with_the_same_docstring():
    # each module's docstring says what it holds: two that open alike hold the same thing, or say too little
    firsts = {}
    for path in sorted(HARNESS.rglob("*.py")):
        doc = ast.get_docstring(ast.parse(path.read_text()))
        assert doc, f"{path.relative_to(HARNESS)} has no docstring"
        firsts.setdefault(doc.split("\n")[0], []).append(str(path.relative_to(HARNESS)))
    assert {line: paths for line, paths in firsts.items() if len(paths) > 1} == {}


def test_no_python_file_is_over_500_lines():
    # past that a module holds more than one thing: it is split by what it holds
    root = HARNESS.parent
    long = {name: n for name in _tracked("*.py") if (root / name).is_file()
            and (n := len((root / name).read_text().splitlines())) > 500}
    assert long == {}
