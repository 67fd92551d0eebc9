"""The layering holds: the core names no activity, and no package imports in a cycle."""

from __future__ import annotations

import ast
from pathlib import Path

from tangy_plugins.activities.bingo.activity import SCHEMA as BINGO
from tangy_plugins.activities.bingo.patterns import PATTERNS

ROOT = Path(__file__).resolve().parents[1]
CORE = [*sorted((ROOT / "tangy_bt").rglob("*.py")), *sorted((ROOT / "trees").rglob("*.py"))]
#: Core words Bingo shares: the paper's R = {b, l_r} and s_h (robot behavior and location,
#: a player asking for help: features any activity can use), the room's front (the place
#: every activity starts from), an option's help text, and help requests, which the core
#: handles for every activity (tangy_bt.help_requests: the percept and the two behaviors).
SHARED = {"robot_behavior", "robot_location", "front", "at_user", "help", "requested", "not_requested", "none",
          "help_requests", "navigate_to_player", "navigate_to_front",
          "x"}  # "x" is also a coordinate (the navigation trace's field), not only Bingo's X pattern
#: Bingo's own words: what the core would use if it were still shaped around Bingo.
BINGO_WORDS = {*BINGO.behaviors, *BINGO.feature_names, *(v for f in BINGO.features for v in f.values),
               "card", "win", "call", "pattern", *PATTERNS, "help_requests", "user_view", "bingo"} - SHARED


def imports(path: Path) -> list[str]:
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            found.append(node.module)
    return found


def code_strings(path: Path) -> set[str]:
    """String constants outside docstrings."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docstrings = {id(n.body[0].value) for n in ast.walk(tree)
                  if isinstance(n, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
                  and n.body and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
    return {n.value for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in docstrings}


def test_no_core_module_imports_an_activity_plugin():
    offenders = {str(p.relative_to(ROOT)): m for p in CORE for m in imports(p) if m.startswith("tangy_plugins")}
    assert offenders == {}


def test_no_core_module_uses_bingo_names_in_its_code():
    offenders = {str(p.relative_to(ROOT)): sorted(code_strings(p) & BINGO_WORDS) for p in CORE}
    assert {k: v for k, v in offenders.items() if v} == {}


def test_the_core_never_imports_the_tree_definitions():
    """trees/ builds on the core's nodes; the core finds the trees through their plugin hook."""
    core = [p for p in CORE if "trees" not in p.relative_to(ROOT).parts[:1]]
    assert not [p for p in core for m in imports(p) if m.startswith("tangy_trees")]


def test_the_activity_api_does_not_import_the_simulation_at_run_time():
    """A deployment on a real robot needs tangy_bt.activity, never tangy_bt.sim."""
    tree = ast.parse((ROOT / "tangy_bt" / "activity.py").read_text(encoding="utf-8"))
    runtime_imports = [n.module for n in tree.body if isinstance(n, ast.ImportFrom)]
    assert not [m for m in runtime_imports if m and m.startswith("tangy_bt.sim")]


#: The core from the bottom up: a module imports only from its own layer or those below it. An
#: import upwards (learning naming the activity API, say) would tie a lower layer to what is
#: built on it. ``tangy_bt`` is the package's ``__init__``, whose plugin API is imported lazily.
LAYERS = (
    {"tangy_bt", "errors", "csv_cells", "local_time", "camera", "hookspecs", "robot_model", "templates"},
    {"reading", "atomic_files", "names", "world", "behavior", "speech_audio", "facility_folder", "review"},
    {"safety", "events", "roster"},
    {"learning", "motion", "navigation", "study"},
    {"activity", "help_requests"},
    {"nodes", "registry", "sessions"},
    {"behaviors"},
    {"runtime"},
    {"sim"},
    {"teaching", "ros"},
    {"facility"},
    {"app", "cli", "testing"},
)


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted((ROOT / "tangy_bt").rglob("*.py"))}


def run_time_imports(path: Path) -> set[str]:
    """The core modules ``path`` imports when it runs, in functions too (a deferred import is
    still a dependency), not those only for type hints. ``from package import module`` names the
    module: the package's ``__init__`` runs first in any case and is not what is depended on."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    hidden = {id(m) for n in ast.walk(tree) if isinstance(n, ast.If) and "TYPE_CHECKING" in ast.unparse(n.test)
              for m in ast.walk(n)}
    found: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in hidden:
            continue
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            submodules = {f"{node.module}.{alias.name}" for alias in node.names} & MODULES.keys()
            found |= submodules or {node.module}
    return {m for m in found if m in MODULES} - {_module_name(path)}


def _layer_of(module: str) -> int:
    top = module.split(".")[1] if "." in module else module
    return next(i for i, layer in enumerate(LAYERS) if top in layer)


def test_every_core_package_has_a_layer():
    tops = {m.split(".")[1] if "." in m else m for m in MODULES}
    assert tops - set().union(*LAYERS) == set()


def test_no_core_module_imports_from_a_layer_above_its_own():
    upward = sorted(f"{m} -> {used}" for m, path in MODULES.items() for used in run_time_imports(path)
                    if _layer_of(used) > _layer_of(m))
    assert upward == []


def import_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """One cycle through each strongly connected part of ``graph`` that has one (Tarjan's
    algorithm, iterative: the core has hundreds of modules)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    parts: list[list[str]] = []
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, edges = work[-1]
            for nxt in edges:
                if nxt not in index:
                    index[nxt] = low[nxt] = len(index)
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    part = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        part.append(member)
                        if member == node:
                            break
                    if len(part) > 1:
                        parts.append(sorted(part))
    return parts


def test_import_cycles_are_found():
    assert import_cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert import_cycles({"a": {"b"}, "b": set()}) == []


def test_no_two_core_modules_import_each_other_even_through_others():
    """Module by module, deferred imports included: a cycle hidden inside a function (the
    navigation grid and room once imported each other so) is still a cycle."""
    graph = {m: run_time_imports(path) for m, path in MODULES.items()}
    assert import_cycles(graph) == []


ACTIVITIES = ROOT / "plugins" / "activities"


def test_trivia_imports_nothing_from_bingo_and_bingo_nothing_from_trivia():
    for mine, theirs in (("trivia", "bingo"), ("bingo", "trivia")):
        found = {str(p.relative_to(ROOT)): m for p in (ACTIVITIES / mine).rglob("*.py") for m in imports(p)
                 if m.startswith(f"tangy_plugins.activities.{theirs}")}
        assert found == {}


def test_activities_import_from_the_core_only_its_plugin_api():
    from tangy_bt import PLUGIN_API

    found = {f"{p.relative_to(ROOT)}: {m}" for p in ACTIVITIES.rglob("*.py") for m in imports(p)
             if m.startswith("tangy_bt") and m not in PLUGIN_API}
    assert found == set()


def test_every_package_is_listed_for_a_non_editable_install():
    """``pip install .`` ships only the packages pyproject lists: a new one left out works in an
    editable checkout and fails on a caregiver's machine."""
    import tomllib

    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    homes = {"tangy_bt": ROOT / "tangy_bt", "tangy_plugins": ROOT / "plugins", "tangy_trees": ROOT / "trees"}
    found = {".".join([top, *init.parent.relative_to(home).parts])
             for top, home in homes.items() for init in home.rglob("__init__.py")
             if "templates" not in init.parts}
    assert found - listed == set()


def _bare_writes(path: Path) -> list[str]:
    """Calls that write a file in place instead of through tangy_bt.atomic_files."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(node, ast.Call):
            continue
        name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
        mode = node.args[1] if name in ("open", "fdopen") and len(node.args) > 1 else next(
            (k.value for k in node.keywords if k.arg == "mode"), None)
        writes_mode = isinstance(mode, ast.Constant) and isinstance(mode.value, str) and set(mode.value) & set("wax+")
        on_os = isinstance(node.func, ast.Attribute) and getattr(node.func.value, "id", "") == "os"
        if (name in ("write_text", "write_bytes", "imwrite", "copyfile", "mkstemp", "NamedTemporaryFile")
                or (on_os and name in ("replace", "rename")) or (name in ("open", "fdopen") and writes_mode)):
            found.append(f"{path.relative_to(ROOT)}:{node.lineno} {name}")
    return found


def test_every_file_is_written_through_the_atomic_module():
    """A bare write loses the previous file to a full disk or a kill; only atomic_files may
    touch the file system's write calls (os.devnull, opened for writing, is no file)."""
    sources = [*CORE, *sorted((ROOT / "plugins").rglob("*.py"))]
    found = [w for p in sources if p.name != "atomic_files.py" and "templates" not in p.parts
             for w in _bare_writes(p)]
    assert [w for w in found if not w.startswith("tangy_bt/motion/quiet.py")] == []
