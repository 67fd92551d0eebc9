"""The demonstrations store: durable, atomic imports, round trips."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.learning.policy import train
from tangy_bt.learning.store import DemonstrationStore, load_demonstrations

GREET = {"robot_behavior": "none", "robot_location": "front", "help": "not_requested", "card": "occluded"}


def test_record_list_undo_any_pair_and_relabel(tmp_path, bingo):
    with DemonstrationStore(tmp_path / "home.db") as store:
        first = store.record(bingo.schema, GREET, "greet", teacher="ann", session="s1", t=0.0)
        second = store.record(bingo.schema, GREET, "tell_joke", teacher="ann", session="s1", t=5.0)
        third = store.record(bingo.schema, GREET, "greet", teacher="bob", session="s2", t=1.0)
        store.delete("bingo", first.id)  # not the last one
        store.relabel(bingo.schema, second.id, "greet")
        pairs = store.pairs("bingo")
        assert [(p.id, p.behavior, p.teacher) for p in pairs] == [(second.id, "greet", "ann"), (third.id, "greet", "bob")]
        assert [p.teacher for p in store.pairs("bingo", teachers=["bob"])] == ["bob"]
        assert store.teachers("bingo") == ["ann", "bob"]
    with DemonstrationStore(tmp_path / "home.db") as store:
        assert len(store.pairs("bingo")) == 2
        saved = store.pairs("bingo")
        assert saved[0].recorded_at == second.recorded_at <= saved[1].recorded_at  # when, for teaching time
        assert store.teachers_by_state(bingo.schema) == {bingo.schema.key(GREET): {"ann": 1, "bob": 1}}


def test_a_bad_state_is_refused_before_anything_is_written(tmp_path, bingo):
    with DemonstrationStore(tmp_path / "home.db") as store:
        with pytest.raises(TangyError, match="feature 'card' has no value 'wet'"):
            store.record(bingo.schema, {**GREET, "card": "wet"}, "greet", teacher="a", session="s", t=0)
        assert store.pairs("bingo") == []


def test_an_acknowledged_pair_survives_sigkill(tmp_path):
    """A child records pairs, prints each id once record() returned, and is killed at once."""
    db = tmp_path / "home.db"
    child = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
        import sys, time
        from tangy_bt.registry import load_plugins
        from tangy_bt.learning.store import DemonstrationStore
        schema = load_plugins().activity("bingo").schema
        store = DemonstrationStore({str(db)!r})
        state = {GREET!r}
        for i in range(1000):
            pair = store.record(schema, state, "greet", teacher="t", session="s", t=float(i))
            print(pair.id, flush=True)
        time.sleep(60)
        """)], stdout=subprocess.PIPE, text=True)
    acknowledged = []
    for line in child.stdout:
        acknowledged.append(int(line))
        if len(acknowledged) == 25:
            os.kill(child.pid, signal.SIGKILL)
            break
    child.wait(timeout=30)
    assert child.returncode == -signal.SIGKILL
    with DemonstrationStore(db) as store:
        stored = {p.id for p in store.pairs("bingo")}
    assert set(acknowledged) <= stored


def test_an_import_with_one_bad_row_adds_nothing_and_names_the_row(tmp_path, bingo):
    good = tmp_path / "good.csv"
    good.write_text("robot_behavior,robot_location,help,card,behavior,teacher,session,t\n"
                    "none,front,not_requested,occluded,greet,ann,s1,0\n")
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps({**GREET, "behavior": "greet", "teacher": "bob", "session": "s", "t": 1}) + "\n"
                   + json.dumps({**GREET, "help": "loud", "behavior": "greet", "teacher": "bob", "session": "s", "t": 2}) + "\n")
    with DemonstrationStore(tmp_path / "home.db") as store:
        assert store.import_file(bingo.schema, good) == 1
        with pytest.raises(TangyError, match=r"bad.jsonl, line 2, column 'help': .*allowed: requested, not_requested"):
            store.import_file(bingo.schema, bad)
        assert len(store.pairs("bingo")) == 1


@pytest.mark.parametrize("suffix", [".csv", ".jsonl"])
def test_export_import_train_round_trip_gives_an_identical_policy(tmp_path, bingo, suffix):
    with DemonstrationStore(tmp_path / "a.db") as store:
        store.import_file(bingo.schema, _table3_path())
        exported = tmp_path / f"export{suffix}"
        assert store.export_file(bingo.schema, exported) == 400
    with DemonstrationStore(tmp_path / "b.db") as other:
        other.import_file(bingo.schema, exported)
    before = train(load_demonstrations(tmp_path / "a.db", bingo.schema), seed=1)
    after = train(load_demonstrations(tmp_path / "b.db", bingo.schema), seed=1)
    states = list(bingo.schema.all_states())
    assert before.distributions(states) == after.distributions(states)


def test_a_file_that_is_not_a_store_is_refused(tmp_path):
    path = tmp_path / "notes.db"
    path.write_text("shopping list")
    with pytest.raises(TangyError, match="not a tangy demonstrations store"):
        DemonstrationStore(path)


def _table3_path():
    from importlib import resources

    return resources.files("tangy_plugins.activities.bingo") / "data" / "table3.csv"


def test_a_store_in_a_read_only_folder_says_the_folder_is_read_only(tmp_path, make_read_only):
    folder = make_read_only(tmp_path / "facility")
    with pytest.raises(TangyError, match=f"the folder {folder} is read-only: {folder}/demonstrations.db cannot be saved"):
        DemonstrationStore(folder / "demonstrations.db")
