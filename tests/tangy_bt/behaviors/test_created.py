"""Behaviors a facility creates: they join the behavior set, are taught, learned and played."""

from __future__ import annotations

import json

import pytest

from tangy_bt.behaviors.library import BehaviorLibrary, name_for
from tangy_bt.errors import PolicyError, TangyError
from tangy_bt.learning import policy_file
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import ActivityPolicy, WidenedPolicy
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.teaching.session import TeachingSession, TeachingSettings


@pytest.fixture
def library(bingo, tmp_path):
    return BehaviorLibrary(bingo, tmp_path)


def _sing(library: BehaviorLibrary, **more) -> None:
    library.create("sing_a_song", "Sing a song", speech="La la la!", **more)


def test_a_created_behavior_joins_the_schema_and_the_robot_state(library, bingo):
    _sing(library)
    activity = library.activity_for_facility()
    assert activity.schema.behaviors == (*bingo.schema.behaviors, "sing_a_song")
    assert "sing_a_song" in activity.schema.feature("robot_behavior").values
    assert activity.schema.feature("card") == bingo.schema.feature("card")
    assert [b.name for b in activity.behaviors()][-1] == "sing_a_song"
    assert len(activity.default_demonstrations()) == len(bingo.default_demonstrations())
    assert BehaviorLibrary(bingo, library.facility).activity_for_facility() is not bingo
    library.delete("sing_a_song")
    assert library.activity_for_facility() is bingo


def test_the_situation_after_a_created_behavior_reads_in_its_label(library):
    _sing(library)
    schema = library.activity_for_facility().schema
    state = {"robot_behavior": "sing_a_song", "robot_location": "front", "help": "not_requested", "card": "occluded"}
    assert schema.sentence(state).startswith("After “Sing a song” · at the front")


def test_names_labels_locations_and_speech_are_checked(library):
    assert name_for("Sing a song!") == "sing_a_song"
    with pytest.raises(TangyError, match="lowercase letters"):
        library.create("Sing a song", "Sing")
    with pytest.raises(TangyError, match="already has a behavior named 'greet'"):
        library.create("greet", "Hello")
    with pytest.raises(TangyError, match="unknown location 'garden'"):
        library.create("walk", "Walk", location="garden")
    with pytest.raises(TangyError, match=r"\{number\} is not something sing can fill in; its placeholders: \{name\}"):
        library.create("sing", "Sing", speech="Number {number}", location="player")
    with pytest.raises(TangyError, match="not part of a {placeholder}"):
        library.create("sing", "Sing", speech="Hello {name")
    assert library.created_names() == []  # a refused speech leaves nothing behind


def test_from_an_existing_behavior_starts_with_its_words_gesture_and_place(library):
    library.create("go_and_cheer", "Go and cheer", source="navigate_to_player")
    library.create("cheer", "Cheer", source="celebrate", location="front")
    cheer = library.get("cheer")
    assert cheer.speech == library.get("celebrate").speech and cheer.gesture == library.get("celebrate").gesture
    assert cheer.location == "front" and cheer.to_group
    assert library.get("go_and_cheer").location == "user"
    assert library.created_names() == ["go_and_cheer", "cheer"]  # in the order they were created


def test_defaults_cannot_be_deleted_only_reset(library, bingo):
    library.save("greet", speech="Good afternoon, everyone!")
    with pytest.raises(TangyError, match="cannot be deleted, only reset"):
        library.delete("greet")
    assert library.reset("greet") == bingo.behaviors()[0]
    _sing(library)
    library.save("sing_a_song", speech="Tra la la!")
    assert library.reset("sing_a_song").speech == ""  # back to what it was created as
    assert library.is_created("sing_a_song")


def _teaching(activity, registry, store, facility):
    settings = TeachingSettings(residents=[RosterEntry("Ann", 1), RosterEntry("Bob", 2)], facility=facility)
    return TeachingSession(activity, registry, store, teacher="Ann", settings=settings)


def test_a_created_behavior_going_to_a_player_goes_to_whoever_asks(library, registry, tmp_path):
    library.create("visit_and_sing", "Visit and sing", speech="A song for you, {name}!", location="player")
    activity = library.activity_for_facility()
    with DemonstrationStore(tmp_path / "demonstrations.db") as store, \
            _teaching(activity, registry, store, tmp_path) as teaching:
        teaching.command("greet")
        with pytest.raises(TangyError, match="nobody to go to"):
            teaching.command("visit_and_sing")
        teaching.stage("press_help", "p2")
        teaching.command("visit_and_sing", "p2")
        sung = teaching.parts.events.of_type("behavior")[-1]
        assert sung["speech"] == "A song for you, Bob!" and sung["destination"] == "Bob"
        assert teaching.world.robot.player == "p2" and teaching.state()["robot_behavior"] == "visit_and_sing"
        assert [p.behavior for p in store.pairs("bingo")] == ["greet", "visit_and_sing"]
        assert store.behavior_set("bingo")[-1] == "visit_and_sing"


def test_a_created_behavior_is_taught_learned_and_played(library, registry, tmp_path):
    _sing(library)
    activity = library.activity_for_facility()
    with DemonstrationStore(tmp_path / "demonstrations.db") as store:
        with _teaching(activity, registry, store, tmp_path) as teaching:
            teaching.command("greet")
            teaching.command("sing_a_song")
        taught = store.demonstrations(activity.schema)
    # the caregivers' pooled demonstrations, and this one taught as often as they called a number there
    demos = Demonstrations.from_pairs(activity.schema, [*activity.default_demonstrations().canonical(),
                                                        *((s, b, 50 * n) for s, b, n in taught.canonical())])
    policy = ActivityPolicy(activity.schema).fit(demos)
    after_greeting = {"robot_behavior": "greet", "robot_location": "front", "help": "not_requested", "card": "occluded"}
    assert policy.distribution(after_greeting)["sing_a_song"] > 0.8
    with Session(activity, policy, registry, SessionSettings(seed=0, facility=tmp_path)) as session:
        assert session.run()  # after singing, an untaught state: the safe behavior carries the game on
    behaviors = session.events.of_type("behavior")
    assert [e["name"] for e in behaviors[:2]] == ["greet", "sing_a_song"]
    assert behaviors[1]["speech"] == "La la la!"
    assert behaviors[2]["source"] == "safe_behavior"


def test_a_policy_trained_without_a_behavior_still_loads_and_never_chooses_it(library, bingo, table3_policy, tmp_path):
    path = tmp_path / "policy.json"
    policy_file.save(table3_policy, path)
    _sing(library)
    schema = library.activity_for_facility().schema
    loaded = policy_file.load(path, schema)
    assert isinstance(loaded, WidenedPolicy)
    state = {"robot_behavior": "greet", "robot_location": "front", "help": "not_requested", "card": "occluded"}
    answer = loaded.distribution(state)
    assert answer["sing_a_song"] == 0.0
    assert {b: p for b, p in answer.items() if b != "sing_a_song"} == table3_policy.distribution(state)
    after_singing = {**state, "robot_behavior": "sing_a_song"}
    assert not loaded.covers(after_singing) and loaded.support(after_singing) == 0


def test_a_policy_naming_a_deleted_behavior_is_refused_in_one_line(library, registry, tmp_path):
    _sing(library)
    activity = library.activity_for_facility()
    demos = activity.default_demonstrations()
    taught = Demonstrations.from_pairs(activity.schema, [*demos.canonical(), (
        {"robot_behavior": "greet", "robot_location": "front", "help": "not_requested", "card": "occluded"},
        "sing_a_song", 3)])
    path = tmp_path / "policy.json"
    policy_file.save(ActivityPolicy(activity.schema).fit(taught), path)
    assert json.loads(path.read_text())["schema"]["behaviors"][-1] == "sing_a_song"
    library.delete("sing_a_song")
    with pytest.raises(PolicyError) as refused:
        policy_file.load(path, library.activity_for_facility().schema)
    assert str(refused.value) == (f"{path} cannot be used: it names the behavior 'sing_a_song', which this facility "
                                  "deleted; retrain it")


def test_deleting_needs_leave_to_delete_its_demonstrations(library, registry, tmp_path, capsys):
    from tangy_bt.cli.main import main

    _sing(library)
    activity = library.activity_for_facility()
    state = {"robot_behavior": "greet", "robot_location": "front", "help": "not_requested", "card": "occluded"}
    with DemonstrationStore(tmp_path / "demonstrations.db") as store:
        store.record(activity.schema, state, "sing_a_song", teacher="Ann", session="s", t=0)
        store.record(activity.schema, {**state, "robot_behavior": "sing_a_song"}, "call_number", teacher="Ann",
                     session="s", t=1)
        store.record(activity.schema, state, "call_number", teacher="Ann", session="s", t=2)
    command = ["behavior", "delete", "sing_a_song", "--activity", "bingo", "--facility", str(tmp_path)]
    assert main(command) == 2
    assert "appears in 2 demonstrations" in capsys.readouterr().err
    assert library.is_created("sing_a_song")
    assert main([*command, "--with-demonstrations"]) == 0
    with DemonstrationStore(tmp_path / "demonstrations.db") as store:
        assert [p.behavior for p in store.pairs("bingo")] == ["call_number"]
    assert library.created_names() == []


def test_the_editor_moves_only_a_created_behavior(library):
    from tangy_bt.behaviors.editor import BehaviorEditor

    _sing(library)
    editor = BehaviorEditor(library)
    editor.select("encourage")
    with pytest.raises(TangyError, match="where encourage goes is part of Bingo's rules"):
        editor.choose(speech=False, gesture=False, location=True)
    editor.select("sing_a_song")
    editor.choose(speech=False, gesture=False, location=True)
    editor.go("front")
    assert editor.preview().speech == "La la la!"
    assert editor.save().location == "front" and library.get("sing_a_song").to_group


def test_a_widened_policy_is_inspected_in_the_schema_its_forest_was_trained_in(library, table3_policy, tmp_path):
    """``tangy policy show --tree`` on a policy trained before a behavior was created: the
    forest's features are the trained schema's, not the facility's wider one."""
    from tangy_bt.learning import inspection

    path = tmp_path / "policy.json"
    policy_file.save(table3_policy, path)
    _sing(library)
    loaded = policy_file.load(path, library.activity_for_facility().schema)
    assert inspection.tree_text(loaded, 0) == inspection.tree_text(table3_policy, 0)
    assert "robot_behavior=sing_a_song" not in inspection.tree_dot(loaded, 0)


def test_a_widened_policy_answers_the_policy_protocol_itself_and_forwards_nothing(library, table3_policy, tmp_path):
    """Every member of :class:`Policy` is the widened policy's own; the forest's own attributes
    (``forest_``, its settings) are reached through ``trained``, never passed through by name."""
    import inspect

    from tangy_bt.learning.policy import Policy

    path = tmp_path / "policy.json"
    policy_file.save(table3_policy, path)
    _sing(library)
    loaded = policy_file.load(path, library.activity_for_facility().schema)
    members = {name for name, _ in inspect.getmembers(Policy) if not name.startswith("_")}
    assert members == {"schema", "trained", "distribution", "distributions", "support", "covers"}
    assert members <= set(vars(WidenedPolicy)) and members <= set(dir(table3_policy))
    assert loaded.trained.schema == table3_policy.schema != loaded.schema
    with pytest.raises(AttributeError):
        loaded.forest_  # noqa: B018 - reaching the forest by name is what went away


def test_every_method_of_the_plugins_activity_reaches_the_facilitys_activity(bingo):
    """No hand-written delegator: a method the activity API gains later, or one the plugin
    overrides, is the facility's activity's own (it used to answer with Activity's default, or
    not at all)."""
    import copy
    import inspect

    from tangy_bt.activity import Activity
    from tangy_bt.behavior import BehaviorSpec
    from tangy_bt.behaviors.created import plugin_activity, with_created

    class LaterBingo(type(bingo)):
        def check_players(self, players: int) -> int:  # a plugin's own rule over Activity's default
            return 42

        def rounds_played(self) -> str:  # a method added after the facility layer was written
            return "LaterBingo's own"

    later = copy.copy(bingo)
    later.__class__ = LaterBingo
    facility = with_created(later, {"sing_a_song": BehaviorSpec("sing_a_song", "Sing a song", speech="La!")})
    assert facility.check_players(3) == 42 and facility.rounds_played() == "LaterBingo's own"
    assert isinstance(facility, LaterBingo) and plugin_activity(facility) is later
    changed = {"behaviors", "default_demonstrations", "new_game"}  # what created behaviors change
    public = {name for name, _ in inspect.getmembers(Activity) if not name.startswith("_")} - changed
    assert [n for n in sorted(public) if inspect.getattr_static(type(facility), n)
            is not inspect.getattr_static(LaterBingo, n)] == []
