"""What every tab shares: one tree at a time, the cameras only for the game that asked."""

from __future__ import annotations

import pytest

from tangy_bt.app.live import GameRequest
from tangy_bt.app.state import AppSettings, AppState
from tangy_bt.errors import TangyError


@pytest.fixture
def state(registry, tmp_path):
    shared = AppState(registry, AppSettings(store=tmp_path / "s.db", facility=tmp_path / "facility"))
    yield shared
    shared.close()


def test_the_cameras_are_used_only_by_the_game_that_asks_for_them(state):
    assert state._drivers(GameRequest("bingo", vision=True)) == {"user_view": "vision", "help_requests": "vision"}
    assert state._drivers(GameRequest("trivia", vision=True)) == {"paddles": "vision", "help_requests": "vision"}
    assert state._drivers(GameRequest("bingo")) == {}


def test_teaching_needs_a_name_and_a_game_cannot_start_while_teaching(state):
    with pytest.raises(TangyError, match="type the teacher's name"):
        state.start_teaching("bingo", "  ", players=3, skip_motion=True, speed=1.0)
    state.start_teaching("bingo", "Ann", players=3, skip_motion=True, speed=1.0)
    with pytest.raises(TangyError, match="a teaching session is open"):
        state.start_game(GameRequest("bingo"))
    assert "Nothing is moving" in state.emergency_stop()
    state.end_teaching()
    assert state.teaching is None
