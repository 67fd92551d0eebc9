"""The robot's drivers as the people watching see them: each camera's last frame."""

from __future__ import annotations

import numpy as np

from tangy_bt.runtime.session import Session, SessionSettings, default_policy


def test_a_vision_game_shows_each_camera_last_frame_and_what_was_read(registry):
    trivia = registry.activity("trivia")
    settings = SessionSettings(seed=1, options={"questions": 2}, drivers=registry.vision_drivers(trivia))
    seen_when_credited: list[tuple[str, str, str]] = []
    holder: dict[str, Session] = {}

    def on_event(event):
        if event["type"] == "answer":  # emitted in the tick whose camera frame showed the paddle
            view = holder["session"].robot.camera_views()["paddles"]
            seen_when_credited.append((event["user"], event["letter"], view.caption))

    with Session(trivia, default_policy(trivia), registry, settings, sinks=[on_event]) as session:
        holder["session"] = session
        assert session.robot.camera_views() == {}  # nothing seen before the game
        session.run()
        views = session.robot.camera_views()
        names = {p.id: p.name for p in session.game.players}
    assert set(views) == {"paddles", "help_requests"}
    paddles = views["paddles"]
    assert paddles.title == "Room camera (paddles)" and paddles.image.dtype == np.uint8
    assert paddles.image.ndim == 3 and min(paddles.image.shape[:2]) >= 240
    assert seen_when_credited
    for user, letter, caption in seen_when_credited:
        assert f"{names[user]} {letter}" in caption, caption
    assert views["help_requests"].caption.startswith("Asking for help: ")
    assert views["help_requests"].number != paddles.number


class _Plain:
    """A third-party executor from before the failure channel: no failure() at all."""

    def start(self, command):
        pass

    def busy(self):
        return False

    def cancel(self):
        pass


class _Refuses(_Plain):
    """An executor that says why it could not carry a command out."""

    def __init__(self, reason):
        self.reason = reason

    def failure(self):
        return self.reason


def test_the_robot_reports_the_first_executors_failure_and_plain_executors_never_fail():
    from tangy_bt.runtime.clock import SimClock
    from tangy_bt.runtime.robot import Robot

    robot = Robot(clock=SimClock(), env=None)
    robot.executors = {"speech": _Plain(), "gesture": _Refuses(None)}
    assert robot.failure() is None
    robot.executors["navigation"] = _Refuses("the goal ended aborted")
    assert robot.failure() == "navigation: the goal ended aborted"
