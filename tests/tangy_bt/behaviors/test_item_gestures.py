"""A behavior with a move per item (the template's ``start_round``, one per topic): a facility
changes one item's move, keeps the others, and the game plays the changed one."""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path

import pytest

from tangy_bt.behavior import Gesture
from tangy_bt.behaviors.editor import BehaviorEditor
from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.cli.new_activity import write_activity
from tangy_bt.errors import TangyError
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy

WAVE_CLIP = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap" / "wave_hello.bvh"
ARMS_UP = Gesture("both arms up", ({"left_shoulder_pitch": 60, "right_shoulder_pitch": 60},))


@pytest.fixture(scope="module")
def chairs(tmp_path_factory):
    """A fresh activity from the template, loaded as a plugin."""
    out = tmp_path_factory.mktemp("template") / "tangy-chairs"
    write_activity("chairs", out, "Chairs")
    sys.path.insert(0, str(out))
    registry = load_plugins(extra=[("chairs", importlib.import_module("tangy_chairs"))])
    yield registry, registry.activity("chairs")
    sys.path.remove(str(out))
    for name in [m for m in sys.modules if m.startswith("tangy_chairs")]:
        del sys.modules[name]


def test_one_items_move_is_kept_in_the_file_and_the_others_follow_the_defaults(chairs, tmp_path):
    _, activity = chairs
    library = BehaviorLibrary(activity, tmp_path)
    default = library.get("start_round")
    changed = library.save("start_round", gesture=ARMS_UP, item="songs", by="Ann")
    assert changed.gestures["songs"] == ARMS_UP and changed.gesture == default.gesture
    assert {i: g for i, g in changed.gestures.items() if i != "songs"} == \
        {i: g for i, g in default.gestures.items() if i != "songs"}
    stored = json.loads((tmp_path / "behaviors" / "chairs" / "start_round.json").read_text())
    assert stored == {"customised_by": "Ann", "gestures": {"songs": {"name": "both arms up", "keyframes": [
        {"left_shoulder_pitch": 60, "right_shoulder_pitch": 60}]}}}
    assert library.customised("start_round") and library.reset("start_round") == default


def test_an_item_the_game_has_no_move_for_is_refused_in_one_line_and_nothing_is_written(chairs, tmp_path):
    _, activity = chairs
    library = BehaviorLibrary(activity, tmp_path)
    with pytest.raises(TangyError, match="'knitting' is not an item of start_round with a move of its own; its "
                                         "items: holidays, first jobs, songs, gardens, the seaside"):
        library.save("start_round", gesture=ARMS_UP, item="knitting")
    with pytest.raises(TangyError, match="its items: none: it has one gesture"):
        library.save("greet", gesture=ARMS_UP, item="songs")
    assert not (tmp_path / "behaviors" / "chairs").exists()


def test_a_hand_edited_file_with_an_unknown_item_names_the_file(chairs, tmp_path):
    _, activity = chairs
    folder = tmp_path / "behaviors" / "chairs"
    folder.mkdir(parents=True)
    (folder / "start_round.json").write_text(json.dumps({"gestures": {"knitting": {"name": "x", "keyframes": []}}}))
    with pytest.raises(TangyError, match=r"start_round\.json: 'knitting' is not an item of start_round"):
        BehaviorLibrary(activity, tmp_path).get("start_round")


def test_the_editor_gives_one_item_a_move_tangy_already_makes_and_previews_it(chairs, tmp_path):
    _, activity = chairs
    library = BehaviorLibrary(activity, tmp_path)
    editor = BehaviorEditor(library)
    editor.select("start_round")
    with pytest.raises(TangyError, match="choose to change the gesture to change the move for songs"):
        editor.choose(speech=True, gesture=False, item="songs")
    editor.choose(speech=False, gesture=True, item="songs")
    with pytest.raises(TangyError, match="Tangy has no move named 'moonwalk'; its moves: wave, "):
        editor.use_move("moonwalk")
    editor.use_move("wave")
    preview = editor.preview()
    assert preview.gesture.name == "wave" and preview.trajectory.duration > 0
    saved = editor.save()
    assert saved.gestures["songs"].name == "wave" and saved.gestures["gardens"].name == "dig with a spade"


def test_the_game_plays_the_changed_move_for_its_item_and_the_default_moves_for_the_rest(chairs, tmp_path):
    registry, activity = chairs
    BehaviorLibrary(activity, tmp_path).save("start_round", gesture=ARMS_UP, item="songs")
    played: dict[str, set[str]] = {}
    for seed in range(4):
        with Session(activity, default_policy(activity), registry,
                     SessionSettings(seed=seed, facility=tmp_path, options={"rounds": 5})) as session:
            assert session.run(), session.game.outcome
            for event in session.events.of_type("behavior"):
                if event["name"] == "start_round":
                    topic = next(t for t in session.game.topics if f": {t}." in event["speech"])
                    played.setdefault(topic, set()).add(event["gesture"])
    assert played["songs"] == {"both arms up"}
    assert played["gardens"] == {"dig with a spade"} and len(played) == 5


def test_a_demonstration_becomes_one_items_move_and_leaves_the_usual_one(chairs, tmp_path):
    from tangy_bt.motion.skeleton import read_clip

    _, activity = chairs
    library = BehaviorLibrary(activity, tmp_path)
    editor = BehaviorEditor(library)
    editor.select("start_round")
    editor.choose(speech=False, gesture=True, item="gardens")
    learned = editor.demonstrate(read_clip(WAVE_CLIP), start=3.3, end=5.0)
    assert editor.preview().gesture == learned.gesture
    saved = editor.save()
    assert saved.gestures["gardens"] == learned.gesture and learned.gesture.name == "demonstrated gardens"
    assert saved.gesture == library.base("start_round").gesture  # the usual move stays
