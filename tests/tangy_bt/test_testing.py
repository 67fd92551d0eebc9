"""The fixtures tangy_bt.testing gives plugin tests, found by name through the pytest11 entry point."""

from __future__ import annotations

import pytest

from tangy_bt.activity import NotApplicable


def test_the_game_fixture_perceives_carries_behaviors_out_and_keeps_the_events(tangy_game):
    engine = tangy_game("trivia", players=3, options={"questions": 2})
    assert [p.id for p in engine.players] == ["p1", "p2", "p3"]
    with pytest.raises(NotApplicable, match="no question is open"):
        engine.do("reveal_answer")
    engine.do("ask_question")
    assert engine.game.phase == "open" and engine.robot.behavior == "ask_question"
    engine.clock.skip(5.0)
    world = engine.world({"help_requests": {"p2": 5.0}})
    assert world.help_queue == ("p2",) and world.t == 5.0
    assert [e["user"] for e in engine.events.of_type("help")] == ["p2"]
    assert engine.world().help_queue == ("p2",)  # percepts not given again stay as they were


def test_the_teaching_fixture_records_into_a_store_in_the_tests_temporary_folder(tangy_teaching, tangy_store,
                                                                                  tmp_path):
    teaching = tangy_teaching("bingo", players=2, seed=1)
    pair = teaching.command("greet")
    assert teaching.stage("press_help", "p2")["help"] == "requested"
    assert [p.id for p in tangy_store.pairs("bingo")] == [pair.id]
    assert tangy_store.path.parent == tmp_path
    assert [pid for pid, _ in teaching.players] == ["p1", "p2"]
