"""The command line and the app are thin callers of the facility layer: neither builds a path in
the facility folder nor opens the demonstrations store itself; and the layer keeps each
activity's trained policies, dated, with the current one, reading the single file of old."""

from __future__ import annotations

import ast
import json
from datetime import UTC, datetime
from pathlib import Path

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.facility import Facility
from tangy_bt.facility.policies import SINGLE_FILE, PolicyShelf
from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.learning import policy_file
from tangy_bt.learning.policy import train

ROOT = Path(__file__).resolve().parents[2]
FRONT_ENDS = sorted([*(ROOT / "tangy_bt" / "cli").glob("*.py"), *(ROOT / "tangy_bt" / "app").glob("*.py")])
_FOLDER = FacilityFolder(Path("F"))
#: Every name in the facility folder, as the layout gives it.
NAMES = {part for path in (_FOLDER.residents, _FOLDER.behaviors("a"), _FOLDER.room, _FOLDER.store,
                           _FOLDER.policies("a"), _FOLDER.sessions, _FOLDER.settings, _FOLDER.uploads,
                           _FOLDER.study_sheet("sus"))
         for part in path.relative_to("F").parts if part != "a"}
#: The names that are files: a string like these means a path is being made.
FILES = {name for name in NAMES if "." in name}


def _docstrings(tree: ast.AST) -> set[int]:
    return {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
            and n.body and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}


def offences(source: str) -> list[str]:
    """Where a module builds a facility path or opens the store, in words."""
    tree = ast.parse(source)
    docstrings = _docstrings(tree)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
            named = [o.value for o in (node.left, node.right) if isinstance(o, ast.Constant) and o.value in NAMES]
            if named or "facility" in ast.unparse(node.left).lower():
                found.append(f"line {node.lineno}: builds a facility path: {ast.unparse(node)}")
        elif isinstance(node, ast.Constant) and node.value in FILES and id(node) not in docstrings:
            found.append(f"line {node.lineno}: names a facility file: {node.value!r}")
        elif isinstance(node, ast.Call):
            called = ast.unparse(node.func)
            if called.split(".")[-1] == "DemonstrationStore" or called == "sqlite3.connect":
                found.append(f"line {node.lineno}: opens the store itself: {called}(...)")
    return found


def test_the_front_ends_never_build_a_facility_path_or_open_the_store():
    found = {str(p.relative_to(ROOT)): offences(p.read_text(encoding="utf-8")) for p in FRONT_ENDS}
    assert {path: lines for path, lines in found.items() if lines} == {}


@pytest.mark.parametrize("source", [
    'path = facility / "room.toml"',
    'path = args.facility / "x"',
    'path = root / "policies" / name',
    'store = DemonstrationStore(path)',
    'store = learning.store.DemonstrationStore(path)',
    'default = "demonstrations.db"',
])
def test_the_check_sees_each_way_a_path_was_built_before(source):
    """The shapes the front ends used before the facility layer (``facility / "room.toml"``,
    ``facility / "demonstrations.db"``, ``DemonstrationStore(...)``) are each caught."""
    assert offences(source)


def test_the_check_leaves_other_paths_and_docstrings_alone():
    assert offences('"""Kept in ``FACILITY/room.toml``."""\nout = Path(args.out) / name\n') == []


# trained policies -------------------------------------------------------------------------------
@pytest.fixture
def trained(bingo):
    return train(bingo.default_demonstrations(), seed=3)


def test_each_training_is_kept_and_the_newest_is_current(tmp_path, bingo, trained):
    shelf = PolicyShelf(FacilityFolder(tmp_path), "bingo")
    first = shelf.keep(trained, teachers=["Ann"], source="s", now=datetime(2026, 12, 1, 9, 30, tzinfo=UTC))
    second = shelf.keep(trained, teachers=["Ann", "Ben"], source="s", now=datetime(2026, 12, 2, 10, 0, tzinfo=UTC))
    listed = Facility(tmp_path).policies("bingo")
    assert [p.name for p in listed] == ["20261202T100000Z.json", "20261201T093000Z.json"]
    assert [p.current for p in listed] == [True, False]
    newest = listed[0]
    assert (newest.demonstrations, newest.situations, newest.teachers, newest.seed) == \
        (len(bingo.default_demonstrations()), len(bingo.default_demonstrations().by_state()), ("Ann", "Ben"), 3)
    assert newest.path == FacilityFolder(tmp_path).policies("bingo") / "20261202T100000Z.json"
    assert first.path.is_file() and second.path.is_file()
    assert "2026-12-02 10:00 UTC" in newest.describe() and "by Ann, Ben" in newest.describe()
    assert policy_file.load(newest.path, bingo.schema).random_state == 3


def test_a_policy_trained_twice_in_one_second_keeps_both(tmp_path, trained):
    shelf = PolicyShelf(FacilityFolder(tmp_path), "bingo")
    now = datetime(2026, 12, 1, 9, 30, tzinfo=UTC)
    shelf.keep(trained, teachers=[], source="s", now=now)
    shelf.keep(trained, teachers=[], source="s", now=now)
    assert sorted(p.name for p in shelf.newest_first()) == ["20261201T093000Z-2.json", "20261201T093000Z.json"]


def test_an_older_policy_can_be_made_current_again(tmp_path, trained):
    facility = Facility(tmp_path)
    shelf = PolicyShelf(facility.folder, "bingo")
    shelf.keep(trained, teachers=[], source="s", now=datetime(2026, 12, 1, tzinfo=UTC))
    shelf.keep(trained, teachers=[], source="s", now=datetime(2026, 12, 2, tzinfo=UTC))
    facility.use_policy("bingo", "20261201T000000Z.json")
    assert facility.current_policy("bingo").name == "20261201T000000Z.json"
    with pytest.raises(TangyError, match="no bingo policy 'nope.json' in this facility"):
        facility.use_policy("bingo", "nope.json")


def test_the_single_policy_file_of_an_older_facility_is_listed_and_current(tmp_path, bingo, trained):
    old = FacilityFolder(tmp_path).single_policy("bingo")
    old.parent.mkdir(parents=True)
    policy_file.save(trained, old)
    facility = Facility(tmp_path)
    [kept] = facility.policies("bingo")
    assert (kept.path, kept.current, kept.source, kept.seed) == (old, True, SINGLE_FILE, 3)
    assert kept.demonstrations == len(bingo.default_demonstrations())
    newer = PolicyShelf(facility.folder, "bingo").keep(trained, teachers=[], source="s")
    assert facility.current_policy("bingo") == newer
    assert [p.path for p in facility.policies("bingo")] == [newer.path, old]  # still there, to go back to
    facility.use_policy("bingo", old.name)
    assert facility.current_policy("bingo").path == old


def test_no_policy_trained_means_none_is_current(tmp_path):
    assert Facility(tmp_path).policies("bingo") == [] and Facility(tmp_path).current_policy("bingo") is None


def test_a_failed_policy_write_keeps_the_current_policy_and_the_index(tmp_path, trained, monkeypatch):
    """The policy file is written before the index names it: a write that fails (a full disk)
    leaves the index and the current policy as they were."""
    shelf = PolicyShelf(FacilityFolder(tmp_path), "bingo")
    good = shelf.keep(trained, teachers=["Ann"], source="s", now=datetime(2026, 12, 1, tzinfo=UTC))
    index = shelf.index_path.read_bytes()

    def full_disk(*args, **kwargs):
        raise TangyError("cannot write: no space left on device")

    monkeypatch.setattr(policy_file, "save", full_disk)
    with pytest.raises(TangyError, match="no space left"):
        shelf.keep(trained, teachers=["Ben"], source="s", now=datetime(2026, 12, 2, tzinfo=UTC))
    assert shelf.index_path.read_bytes() == index and shelf.current() == good


def test_a_damaged_index_is_one_line_and_nothing_is_written(tmp_path, trained):
    shelf = PolicyShelf(FacilityFolder(tmp_path), "bingo")
    shelf.index_path.parent.mkdir(parents=True)
    shelf.index_path.write_text(json.dumps({"format": "tangy_bt.policies", "current": 3, "policies": []}))
    with pytest.raises(TangyError, match="is damaged: it is not a tangy policy index"):
        shelf.keep(trained, teachers=[], source="s")
    assert [p.name for p in shelf.folder.iterdir()] == ["index.json"]


# one writer of demonstrations ---------------------------------------------------------------------
def test_a_teaching_session_writes_through_the_facility_writer_with_the_game_clock(tmp_path, registry):
    from tangy_bt.teaching.session import TeachingSession, TeachingSettings

    with Facility(tmp_path, registry) as facility:
        bingo = facility.activity("bingo")
        with TeachingSession(bingo, registry, facility.store, teacher="Ann",
                             settings=TeachingSettings(skip_motion=True, facility=facility.root)) as session:
            session.command("greet")
            pair = session.command("call_number")
        assert pair.t > 0 and pair.teacher == "Ann"
        assert [p.behavior for p in facility.store.pairs("bingo")] == ["greet", "call_number"]
        assert facility.undo("bingo", pair.id) == pair
        assert [p.behavior for p in facility.store.pairs("bingo")] == ["greet"]
