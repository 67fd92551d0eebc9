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
#: every activity starts from) and an option's help text.
SHARED = {"robot_behavior", "robot_location", "front", "at_user", "help", "requested", "not_requested", "none",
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


def test_the_core_packages_import_each_other_in_one_direction():
    """No two of the core's packages import each other (runtime-time imports, not type hints)."""
    def runtime_imports(path: Path) -> set[str]:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        hidden = {id(m) for n in ast.walk(tree) if isinstance(n, ast.If) and "TYPE_CHECKING" in ast.unparse(n.test)
                  for m in ast.walk(n)}
        return {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module and id(n) not in hidden}

    packages = [p for p in (ROOT / "tangy_bt").iterdir() if p.is_dir() and (p / "__init__.py").exists()]
    uses = {pkg.name: {m.split(".")[1] for f in pkg.rglob("*.py") for m in runtime_imports(f)
                       if m.startswith("tangy_bt.") and m.split(".")[1] != pkg.name} for pkg in packages}
    cycles = sorted(f"{a} <-> {b}" for a in uses for b in uses[a] if b in uses and a in uses[b] and a < b)
    assert cycles == []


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
