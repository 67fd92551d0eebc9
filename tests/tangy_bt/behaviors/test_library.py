"""A facility's behaviors: files of changes on top of the defaults, and the five-step editor."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tangy_bt.behaviors.editor import BehaviorEditor
from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.errors import TangyError
from tangy_bt.motion.skeleton import read_clip

WAVE_CLIP = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap" / "wave_hello.bvh"


def test_changes_are_files_of_only_what_changed_and_reset_removes_them(bingo, tmp_path):
    library = BehaviorLibrary(bingo, tmp_path)
    default = library.get("greet")
    changed = library.save("greet", speech="Good afternoon!")
    assert changed.speech == "Good afternoon!" and changed.gesture == default.gesture
    stored = json.loads((tmp_path / "behaviors" / "bingo" / "greet.json").read_text())
    assert stored == {"speech": "Good afternoon!"}
    assert BehaviorLibrary(bingo, tmp_path).get("greet").speech == "Good afternoon!"  # survives a restart
    assert library.reset("greet") == default and not library.customised("greet")


def test_who_customised_a_behavior_is_kept_for_the_study_toolkit(bingo, tmp_path):
    library = BehaviorLibrary(bingo, tmp_path)
    library.save("greet", speech="Good afternoon!", by="Ann")
    library.save("tell_joke", speech="Knock knock.")
    assert BehaviorLibrary(bingo, tmp_path).customised_by() == {"greet": "Ann", "tell_joke": ""}
    assert library.get("greet").speech == "Good afternoon!"
    library.reset("greet")
    assert library.customised_by() == {"tell_joke": ""}


def test_a_broken_behavior_file_is_named(bingo, tmp_path):
    folder = tmp_path / "behaviors" / "bingo"
    folder.mkdir(parents=True)
    (folder / "greet.json").write_text("{not json")
    with pytest.raises(TangyError, match="greet.json is not valid JSON"):
        BehaviorLibrary(bingo, tmp_path).get("greet")


def test_the_five_steps_learn_a_gesture_and_speech_from_a_demonstration(bingo, tmp_path):
    library = BehaviorLibrary(bingo, tmp_path)
    editor = BehaviorEditor(library)
    with pytest.raises(TangyError, match="first select"):
        editor.choose(speech=True, gesture=True)
    editor.select("greet")                                     # step 1
    editor.choose(speech=True, gesture=True)                   # step 2
    with pytest.raises(TangyError, match="demonstrate the gesture first"):
        editor.preview()
    learned = editor.demonstrate(read_clip(WAVE_CLIP), start=3.3, end=5.0)  # step 3
    editor.enter_speech("Hello, friends!")                     # step 4
    preview = editor.preview()                                 # step 5
    assert preview.speech == "Hello, friends!"
    np.testing.assert_allclose(preview.trajectory.positions, learned.trajectory.positions)
    saved = editor.save()
    assert library.get("greet") == saved and saved.gesture is not None
    assert saved.gesture == learned.gesture and learned.seconds <= 10.0


def test_redo_returns_to_step_one(bingo, tmp_path):
    editor = BehaviorEditor(BehaviorLibrary(bingo, tmp_path))
    editor.select("encourage")
    editor.choose(speech=True, gesture=False)
    with pytest.raises(TangyError, match="choose to change the gesture"):
        editor.demonstrate(read_clip(WAVE_CLIP))
    editor.enter_speech("Keep going!")
    editor.redo()
    with pytest.raises(TangyError, match="first select"):
        editor.save()


def test_a_facilitys_behaviors_are_what_the_game_says(bingo, registry, table3_policy, tmp_path):
    from tangy_bt.runtime.session import Session, SessionSettings

    BehaviorLibrary(bingo, tmp_path).save("call_number", speech="Here comes {number}!")
    session = Session(bingo, table3_policy, registry, SessionSettings(seed=1, facility=tmp_path))
    assert session.run()
    calls = [e["speech"] for e in session.events.of_type("behavior") if e["name"] == "call_number"]
    assert calls and all(c.startswith("Here comes ") and c.endswith("!") for c in calls)


@pytest.mark.parametrize("speech", ["Number {number:d}!", "{number:%}", "{number:>99999999}",
                                    "{number:>999999999999}", "{number!r}", "{name.upper}", "{name[0]}", "Hi {name"])
def test_a_speech_with_more_than_plain_placeholders_is_refused_and_nothing_is_written(bingo, tmp_path, speech):
    library = BehaviorLibrary(bingo, tmp_path)
    with pytest.raises(TangyError) as refused:
        library.save("call_number", speech=speech)
    assert "\n" not in str(refused.value)
    assert not (tmp_path / "behaviors" / "bingo" / "call_number.json").exists()
    with pytest.raises(TangyError):
        library.create("sing_a_song", "Sing a song", speech=speech)
    assert library.created_names() == []


def test_a_hand_edited_gesture_with_a_misspelt_joint_names_the_file_and_the_joint(bingo, tmp_path):
    folder = tmp_path / "behaviors" / "bingo"
    folder.mkdir(parents=True)
    (folder / "greet.json").write_text(json.dumps({"gesture": {"name": "wave", "keyframes": [{"right_elbw": 40}]}}))
    with pytest.raises(TangyError, match=r"greet.json: gesture 'wave' moves 'right_elbw'.*right_elbow"):
        BehaviorLibrary(bingo, tmp_path).get("greet")


def test_a_hand_edited_behavior_file_with_a_format_spec_is_one_line_not_a_hung_game(bingo, tmp_path):
    folder = tmp_path / "behaviors" / "bingo"
    folder.mkdir(parents=True)
    (folder / "call_number.json").write_text(json.dumps({"speech": "Here is {number:>999999999999}"}))
    with pytest.raises(TangyError, match=r"call_number.json.*format after ':'") as refused:
        BehaviorLibrary(bingo, tmp_path).get("call_number")
    assert "\n" not in str(refused.value)


def test_the_editor_refuses_a_format_spec_at_the_speech_step(bingo, tmp_path):
    editor = BehaviorEditor(BehaviorLibrary(bingo, tmp_path))
    editor.select("call_number")
    editor.choose(speech=True, gesture=False)
    with pytest.raises(TangyError, match="format after ':'"):
        editor.enter_speech("Number {number:d}")


def test_every_built_in_behavior_of_every_activity_renders_as_str_format_did(registry):
    """Our renderer against the standard library's, on the templates we ship (which are ours)."""
    from tangy_bt.behavior import placeholders, render

    for name in registry.activity_names:
        for spec in registry.activity(name).behaviors():
            for template in (spec.speech, spec.tablet):
                values = {field: f"<{field} value>" for field in placeholders(template)}
                assert render(template, values) == template.format_map(values), (name, spec.name)


@pytest.mark.parametrize("name, says", [
    ("none", "no behavior yet"),
    ("front", "value of the world state's robot_location"), ("card", "feature of the world state"),
    ("greet", "already has a behavior"),
])
def test_a_created_behavior_cannot_take_a_name_that_already_means_something(bingo, tmp_path, name, says):
    library = BehaviorLibrary(bingo, tmp_path)
    with pytest.raises(TangyError, match=says):
        library.create(name, "A label")
    assert library.created_names() == []


@pytest.mark.parametrize("label, by", [("Sing\x00a song", None), ("Sing\na song", None), ("Sing", "Ann\x1b[31m")])
def test_control_characters_in_a_label_or_teacher_name_are_refused(bingo, tmp_path, label, by):
    library = BehaviorLibrary(bingo, tmp_path)
    with pytest.raises(TangyError, match="control characters"):
        library.create("sing_a_song", label, by=by)
    with pytest.raises(TangyError, match="control characters"):
        library.save("greet", speech="Hello!", by=by or "Ann\x00")
    assert not list(tmp_path.rglob("*.json"))


def test_a_hand_made_behavior_file_named_none_is_one_line(bingo, tmp_path):
    folder = tmp_path / "behaviors" / "bingo"
    folder.mkdir(parents=True)
    (folder / "none.json").write_text(json.dumps({"created": {"label": "Nothing", "order": 1}}))
    with pytest.raises(TangyError, match=r"none.json: a behavior cannot be named 'none'"):
        BehaviorLibrary(bingo, tmp_path).activity_for_facility()


@pytest.mark.parametrize("name", ["wait", "go", "skip"])
def test_a_facility_may_name_a_behavior_like_a_supervisors_verdict(bingo, tmp_path, name):
    """Verdicts are a type of their own (tangy_bt.review), so these words are free."""
    library = BehaviorLibrary(bingo, tmp_path)
    library.create(name, name.title())
    assert library.created_names() == [name]
