"""What every tab shares: one tree at a time, the cameras only for the game that asked."""

from __future__ import annotations

import pytest

from tangy_bt.app.live import GameRequest
from tangy_bt.app.state import AppSettings, AppState, stop_message
from tangy_bt.errors import TangyError
from tangy_bt.roster import RosterEntry

TRIO = [RosterEntry("Ada", 3), RosterEntry("Bert", 8), RosterEntry("Cleo", 1)]


@pytest.fixture
def state(registry, tmp_path):
    shared = AppState(registry, AppSettings(store=tmp_path / "s.db", facility=tmp_path / "facility"))
    yield shared
    shared.close()


def test_the_cameras_are_used_only_by_the_game_that_asks_for_them(state):
    assert state._drivers("bingo", vision=True) == {"user_view": "vision", "help_requests": "vision"}
    assert state._drivers("trivia", vision=True) == {"paddles": "vision", "help_requests": "vision"}
    assert state._drivers("bingo", vision=False) == {}


def test_teaching_needs_a_name_and_a_game_cannot_start_while_teaching(state):
    with pytest.raises(TangyError, match="type the teacher's name"):
        state.start_teaching("bingo", "  ", residents=TRIO, skip_motion=True, speed=1.0)
    state.start_teaching("bingo", "Ann", residents=TRIO, skip_motion=True, speed=1.0)
    assert [name for _, name in state.teaching.players] == ["Ada", "Bert", "Cleo"]
    with pytest.raises(TangyError, match="a teaching session is open"):
        state.start_game(GameRequest("bingo"))
    assert state.emergency_stop() is None and "Nothing is moving" in stop_message(None)
    state.end_teaching()
    assert state.teaching is None


def test_the_residents_are_examples_until_saved_then_the_facility_list(state):
    names, saved = state.residents()
    assert not saved and len(names) == 6
    state.save_residents(TRIO)
    assert state.residents() == (TRIO, True)
    with pytest.raises(TangyError, match="seat 3 is given to both Ada and Dee"):
        state.save_residents([*TRIO, RosterEntry("Dee", 3)])
    assert state.residents() == (TRIO, True)


def test_a_game_needs_as_many_residents_as_the_activity_allows(state):
    with pytest.raises(TangyError, match="Bingo needs 1 to 12 players, not 13"):
        state.start_game(GameRequest("bingo", residents=[RosterEntry(f"R{i}", i + 1) for i in range(13)]))


def test_a_decision_says_which_teachers_taught_its_situation(state, tmp_path):
    import time

    from tangy_bt.learning import policy_file
    from tangy_bt.learning.decision import DecisionSource
    from tangy_bt.learning.policy import train

    schema = state.registry.activity("bingo").schema
    start = {"robot_behavior": "none", "robot_location": "front", "help": "not_requested", "card": "occluded"}
    for teacher in ("Ann", "Ann", "Ben"):
        state.store.record(schema, start, "greet", teacher=teacher, session="s", t=0.0)
    state.store.record(schema, {**start, "robot_behavior": "greet"}, "call_number", teacher="Cy", session="s", t=1.0)
    policy = tmp_path / "policy.json"
    policy_file.save(train(state.store.demonstrations(schema)), policy)
    game = state.start_game(GameRequest("bingo", policy=policy))
    deadline = time.monotonic() + 10
    while game.decision is None and time.monotonic() < deadline:
        time.sleep(0.05)
    game.end()
    game.wait(10)
    assert game.decision.decision.behavior == "greet" and game.decision.teachers == {"Ann": 2, "Ben": 1}
    assert (game.decision.decision.source, game.decision.decision.support) == (DecisionSource.POLICY, 3)
    assert game.decision.origin() == "From: learned from demonstrations; taught 3 times in this situation"


def test_a_game_plays_the_policy_the_page_loaded_in_a_worker_without_loading_it_again(state, tmp_path):
    from tangy_bt.learning import policy_file
    from tangy_bt.learning.policy import train

    bingo = state.registry.activity("bingo")
    path = tmp_path / "policy.json"
    policy_file.save(train(bingo.default_demonstrations()), path)
    loaded = policy_file.load(path, bingo.schema)
    path.write_text("{damaged since}")  # loading it again would fail
    game = state.start_game(GameRequest("bingo", policy=path), loaded)
    game.end()
    game.wait(10)
    assert game.policy is loaded


def test_a_game_started_without_a_room_plays_in_the_default_room_shows_its_tables_and_plans_its_trips(state):
    import time

    from tangy_bt.app.room_plan import room_svg

    game = state.start_game(GameRequest("bingo"))
    try:
        deadline = time.monotonic() + 10
        while game.room() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        view = game.room()
        assert len(view.tables) == 2 and view.outline == ((-5.0, -1.0), (10.0, 8.0))
        assert room_svg(view).count('fill="#8d6e63"') == 2  # the tables are drawn
        assert game.session.robot.executors["navigation"].__class__.__name__ == "PlannedNavigation"
    finally:
        game.end()
        game.wait(10)


def _played(state, request):
    import time

    game = state.start_game(request)
    try:
        deadline = time.monotonic() + 20
        while not [line for line in game.transcript() if "Tangy to" in line] and time.monotonic() < deadline:
            time.sleep(0.05)
    finally:
        game.end()
        game.wait(10)
    return game


def test_a_game_is_kept_once_in_the_facility_s_sessions_and_nowhere_else(state):
    from tangy_bt.sessions.archive import SessionArchive

    facility = state.settings.facility
    game = _played(state, GameRequest("bingo"))
    first = SessionArchive(facility).summaries()
    assert [s.activity for s in first] == ["bingo"] and first[0].result == "stopped"
    assert game.events_note == "it is kept on the History page"
    assert sorted(p.name for p in facility.iterdir()) == ["sessions"]  # no second copy of the events
    _played(state, GameRequest("bingo"))
    assert len(SessionArchive(facility).summaries()) == 2  # a game never replaces an earlier game's record


def test_a_read_only_facility_says_so_and_the_game_still_plays(registry, tmp_path, make_read_only):
    facility = make_read_only(tmp_path / "facility")
    state = AppState(registry, AppSettings(store=facility / "demonstrations.db", facility=facility))
    try:
        game = _played(state, GameRequest("bingo"))
        assert game.events_note.startswith(f"this session is not kept: cannot write to {facility}/sessions")
        assert any("Tangy to" in line for line in game.transcript())
        with pytest.raises(TangyError, match=f"the folder {facility} is read-only"):
            state.save_residents(TRIO)
        with pytest.raises(TangyError, match=f"the folder {facility} is read-only: {facility}/demonstrations.db"):
            state.store.pairs("bingo")
    finally:
        state.close()


def test_a_supervised_pick_is_saved_at_the_game_clock_time_it_was_made(state):
    """A pick is a demonstration like any other: stamped with when it was made on the game's
    clock (studies measure teaching time from it), never 0."""
    import time

    game = state.start_game(GameRequest("bingo", supervised_by="Bea"))
    try:
        deadline = time.monotonic() + 20
        while (game.supervisor is None or game.supervisor.proposal is None) and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)  # the caregiver takes a moment (the countdown is longer)
        assert game.supervisor.pick("tell_joke")
        picked_at = game.session.clock.now()
    finally:
        game.end()
        game.wait(10)
    [pair] = state.store.pairs("bingo", session="supervised-facilitation")
    assert (pair.teacher, pair.behavior) == ("Bea", "tell_joke")
    assert 0.5 <= pair.t <= picked_at


def test_a_teaching_session_of_the_app_is_kept_in_the_facility_like_a_game(state):
    from tangy_bt.sessions.archive import SessionArchive

    session = state.start_teaching("bingo", "Ann", residents=TRIO, skip_motion=True, speed=3.0)
    session.command("greet")
    state.end_teaching()
    kept = SessionArchive(state.settings.facility).summaries()
    assert [(s.header["kind"], s.header["who"], s.activity, s.result) for s in kept] == [
        ("teaching", "Ann", "bingo", "closed")]
    record = SessionArchive(state.settings.facility).read(kept[0].id)
    assert [e["name"] for e in record.events if e["type"] == "behavior"] == ["greet"]
    assert record.scene["players"][0]["name"] == "Ada" and record.trees
