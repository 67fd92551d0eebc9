"""A game the app starts on the facility's robot plays in the facility's room, whatever room the
form had chosen for the simulation."""

from __future__ import annotations

import pytest

from tangy_bt.app.live import GameRequest, LiveGame
from tangy_bt.navigation.floor_plan import default_room, default_room_text

pytest.importorskip("roslibpy")


def test_a_game_on_the_robot_takes_the_seats_of_the_facilitys_room_not_the_forms_default(registry, bingo, tmp_path):
    from tangy_bt.ros import fake_robot as rb

    robot = rb.SimulatedRobot(ros=2)
    robot.start()
    robot.attach(rb.standalone_room(bingo))
    facility = tmp_path / "facility"
    facility.mkdir()
    (facility / "robot.toml").write_text(robot.profile_toml())
    (facility / "room.toml").write_text(default_room_text().replace("at = [-3.0, 2.55]", "at = [-3.4, 2.55]"))
    game = LiveGame(registry, GameRequest("bingo", supervised_by=None, room=default_room(),
                                          robot=facility / "robot.toml"), facility, drivers={})
    try:
        game.start()
        seat_1 = next(p for p in game.session.env.players() if p.seat == 1)
        assert seat_1.position == (-3.4, 2.55)
    finally:
        game.end()
        robot.close()


def test_teaching_on_the_robot_with_the_arms_off_needs_no_gesture_table(bingo, tmp_path):
    """The command line's teach --skip-motion took a profile without [gesture]; the app refused it."""
    from tangy_bt.app.live import robot_settings
    from tangy_bt.errors import TangyError
    from tangy_bt.ros import fake_robot as rb

    robot = rb.SimulatedRobot(ros=2)
    robot.start()
    try:
        profile = tmp_path / "robot.toml"
        profile.write_text(robot.profile_toml(gesture=""))
        with pytest.raises(TangyError, match="missing gesture"):
            robot_settings(bingo, profile)
        assert robot_settings(bingo, profile, skip_motion=True)["drivers"]["gesture"] == "none"
    finally:
        robot.close()
