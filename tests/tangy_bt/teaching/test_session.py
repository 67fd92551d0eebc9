"""A teacher stages scenarios, commands behaviors, and the pairs land in the store."""

from __future__ import annotations

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.teaching.session import TeachingSession, TeachingSettings


@pytest.fixture
def store(tmp_path):
    with DemonstrationStore(tmp_path / "home.db") as s:
        yield s


@pytest.fixture
def teaching(bingo, registry, store):
    return TeachingSession(bingo, registry, store, teacher="ann", session="s1",
                           settings=TeachingSettings(players=2, seed=3))


def test_the_teacher_sees_what_the_robot_perceives_and_records_what_it_commands(teaching, store):
    assert teaching.state() == {"robot_behavior": "none", "robot_location": "front", "help": "not_requested",
                                "card": "occluded"}
    greet = teaching.command("greet")
    assert (greet.behavior, greet.teacher, greet.session) == ("greet", "ann", "s1")
    assert greet.state["robot_behavior"] == "none"
    assert teaching.state()["robot_behavior"] == "greet"
    call = teaching.command("call_number")
    assert call.t > greet.t  # the robot took its time greeting
    assert [p.behavior for p in store.pairs("bingo")] == ["greet", "call_number"]


def test_a_help_scenario_from_the_front_to_the_card_and_back(teaching):
    teaching.command("greet")
    for _ in range(6):
        teaching.command("call_number")
    assert teaching.stage("press_help", "p1")["help"] == "requested"
    teaching.stage("mark_called", "p1")
    teaching.stage("miss_called", "p1")
    teaching.command("navigate_to_player")
    assert teaching.state() == {"robot_behavior": "navigate_to_player", "robot_location": "at_user",
                                "help": "requested", "card": "missing_numbers"}
    teaching.command("ask_mark_missing")
    teaching.stage("clear_help", "p1")
    assert teaching.state()["help"] == "not_requested"
    teaching.command("navigate_to_front")
    assert teaching.state()["robot_location"] == "front"


def test_a_hidden_card_reads_occluded_until_shown(teaching):
    teaching.command("greet")
    teaching.stage("press_help", "p2")
    teaching.stage("hide_card", "p2")
    teaching.command("navigate_to_player")
    assert teaching.state()["card"] == "occluded"
    teaching.command("ask_show_card")
    teaching.stage("show_card", "p2")
    assert teaching.state()["card"] == "correct"


def test_a_staged_bingo_can_be_celebrated_and_the_game_ended(teaching):
    teaching.command("greet")
    teaching.stage("get_bingo", "p1")
    teaching.stage("press_help", "p1")
    teaching.command("navigate_to_player")
    assert teaching.state()["card"] == "bingo"
    teaching.command("celebrate")
    teaching.command("say_goodbye")
    assert teaching.parts.game.succeeded


def test_a_behavior_that_cannot_be_done_is_refused_and_not_recorded(teaching, store):
    with pytest.raises(TangyError, match="celebrate cannot be done now: no card in view"):
        teaching.command("celebrate")
    with pytest.raises(TangyError, match="no behavior 'dance'"):
        teaching.command("dance")
    assert store.pairs("bingo") == []


def test_undo_any_pair_relabel_and_the_information_section(teaching):
    first = teaching.command("greet")
    teaching.command("call_number")
    third = teaching.command("call_number")
    teaching.undo(first.id)
    teaching.relabel(third.id, "tell_joke")
    taught = teaching.taught()
    assert [(s["robot_behavior"], dict(c)) for s, c in taught] == [("greet", {"call_number": 1}),
                                                                     ("call_number", {"tell_joke": 1})]


def test_scenarios_refuse_unknown_players_and_names(teaching):
    with pytest.raises(TangyError, match="needs a player: one of p1, p2"):
        teaching.stage("press_help", "p9")
    with pytest.raises(TangyError, match="no scenario 'dance'"):
        teaching.stage("dance", "p1")
    with pytest.raises(TangyError, match="press_help needs a player: one of p1, p2"):
        teaching.stage("press_help")


def test_a_group_scenario_takes_no_player_and_refuses_one(registry, store):
    """Trivia's nobody_answers is about the whole room: it used to accept a player and ignore it."""
    trivia = registry.activity("trivia")
    with TeachingSession(trivia, registry, store, teacher="ann",
                         settings=TeachingSettings(players=2, skip_motion=True)) as teach:
        assert {n for n, s in teach.scenarios.items() if not s.takes_player} == {"nobody_answers"}
        teach.command("ask_question")
        with pytest.raises(TangyError, match="nobody_answers is for the whole group: stage it without a player"):
            teach.stage("nobody_answers", "p1")
        assert teach.state()["time"] == "early"  # refused before anything was staged
        assert teach.stage("nobody_answers")["time"] == "up"


def test_teaching_speed_shortens_demonstrations_only(bingo, registry, store):
    def duration(settings):
        session = TeachingSession(bingo, registry, store, teacher="t", settings=settings)
        session.command("greet")
        return session.command("call_number").t

    normal = duration(TeachingSettings(seed=1))
    faster = duration(TeachingSettings(seed=1, speed_factor=2.0))
    still = duration(TeachingSettings(seed=1, skip_motion=True))
    assert faster == pytest.approx(normal / 2, rel=0.25)
    assert still < faster
    with pytest.raises(TangyError, match="from 1 to 3"):
        TeachingSession(bingo, registry, store, teacher="t", settings=TeachingSettings(speed_factor=5))


def test_facilitation_refuses_teaching_speed(bingo, registry, table3_policy):
    from tangy_bt.runtime.session import Session, SessionSettings
    from tangy_bt.safety import SafetyLimits

    with pytest.raises(TangyError, match="teaching only"):
        Session(bingo, table3_policy, registry, SessionSettings(limits=SafetyLimits(speed_factor=2.0)))


def test_incremental_teaching_fills_a_gap_without_replaying_the_game(bingo, registry, store, table3_policy):
    """Table 3 never shows what to do when someone asks for help just as the robot is back at
    the front. Stage exactly that twice on top of the caregivers' data, and retrain."""
    from importlib import resources

    from tangy_bt.learning.policy import train

    store.import_file(bingo.schema, resources.files("tangy_plugins.activities.bingo") / "data" / "table3.csv")
    gap = {"robot_behavior": "navigate_to_front", "robot_location": "front", "help": "requested", "card": "occluded"}
    assert table3_policy.support(gap) == 0
    teaching = TeachingSession(bingo, registry, store, teacher="ann", settings=TeachingSettings(players=3))
    teaching.command("greet")
    teaching.command("call_number")

    def help_episode(player):
        teaching.stage("press_help", player)
        state = teaching.state()
        teaching.command("navigate_to_player")
        teaching.command("encourage")
        teaching.stage("clear_help", player)
        teaching.command("navigate_to_front")
        return state

    help_episode("p1")  # now back at the front, just as in the gap
    assert help_episode("p2") == gap
    assert help_episode("p3") == gap
    retrained = train(store.demonstrations(bingo.schema), seed=0)
    assert retrained.support(gap) == 2
    assert retrained.distribution(gap)["navigate_to_player"] >= 0.9
    assert len(store.pairs("bingo", teachers=["paper_caregivers"])) == 400


def test_the_teacher_chooses_whom_to_go_to_and_the_pair_is_the_same(teaching, store):
    teaching.command("greet")
    teaching.stage("press_help", "p1")
    teaching.parts.clock.skip(5)
    teaching.stage("press_help", "p2")
    assert [u for u, _ in teaching.asking_for_help()] == ["p1", "p2"]  # p1 has waited longest
    with pytest.raises(TangyError, match="p3 is not asking for help; asking now: p1 .*, p2 "):
        teaching.command("navigate_to_player", "p3")
    chosen = teaching.command("navigate_to_player", "p2")
    assert teaching.parts.robot.env.player_at_robot().id == "p2"
    assert chosen.state["help"] == "requested" and chosen.behavior == "navigate_to_player"
    teaching.command("navigate_to_front")
    teaching.command("navigate_to_player")  # no choice: the longest-waiting
    assert teaching.parts.robot.env.player_at_robot().id == "p1"


@pytest.mark.parametrize("teacher", ["Ann\x00", "Ann\r\nBob", "\x1b[2JAnn", "", "A" * 41])
def test_a_teacher_name_with_control_characters_or_out_of_length_is_refused(bingo, registry, store, teacher):
    with pytest.raises(TangyError, match="teacher's name"):
        TeachingSession(bingo, registry, store, teacher=teacher)
    assert store.teachers("bingo") == []


def test_after_undoing_the_last_pair_the_next_is_taught_in_its_situation_unless_the_room_changed(teaching, store):
    teaching.command("greet")
    after_greeting = teaching.state()
    joke = teaching.command("tell_joke")
    assert teaching.state()["robot_behavior"] == "tell_joke"
    teaching.undo(joke.id)
    assert teaching.state() == after_greeting  # what the panel shows: where the next press is taught
    called = teaching.command("call_number")
    assert called.state == after_greeting
    teaching.undo(called.id)
    teaching.stage("press_help", "p1")  # the room changed since: the next press is taught in the new room
    assert teaching.state()["help"] != after_greeting["help"]
    assert teaching.command("navigate_to_player").state == teaching.store.pairs("bingo")[-1].state != after_greeting


def test_undo_without_a_number_takes_back_this_sessions_last_press(teaching):
    """At the prompt ``undo`` alone said "'' is not a demonstration number"; the app's Undo undoes the last."""
    from tangy_bt.errors import TangyError

    with pytest.raises(TangyError, match="nothing has been taught in this session yet"):
        teaching.undo()
    teaching.command("greet")
    joke = teaching.command("tell_joke")
    assert teaching.undo().id == joke.id
    assert [p.behavior for p in teaching.store.pairs("bingo", session=teaching.session_id)] == ["greet"]


@pytest.mark.parametrize("how", ["held", "failed"])
def test_a_press_that_does_not_finish_is_not_saved_and_the_next_is_taught_where_it_was_asked(teaching, how,
                                                                                            monkeypatch):
    """Over ROS a link dropped mid-joke: the prompt said "not saved" but the pair, written as the
    joke started, stayed in the store (and the next press was taught "after the joke")."""
    teaching.command("greet")
    asked_in = teaching.state()
    if how == "held":  # paused as the joke starts (over ROS: the link dropped, and the robot pauses)
        advance = teaching.parts.advance_if_waiting

        def pause_then_advance(root):
            teaching.parts.robot.operate("pause")
            advance(root)
        monkeypatch.setattr(teaching.parts, "advance_if_waiting", pause_then_advance)
    else:
        monkeypatch.setattr(teaching.parts.robot, "failure", lambda: "the robot aborted the goal")
    with pytest.raises(TangyError, match="tell_joke (was interrupted and not saved|cannot be done now: the robot "
                                         "aborted the goal)"):
        teaching.command("tell_joke")
    monkeypatch.undo()
    if how == "held":
        assert teaching.resume().confirmed
    assert [p.behavior for p in teaching.store.pairs("bingo")] == ["greet"]
    assert teaching.state() == asked_in
    assert teaching.command("call_number").state == asked_in
