"""The live Foxglove WebSocket on loopback: a client connecting while the game is served sees
its channels advertised with their schemas, the cameras' among them when it plays with vision;
a busy port is one line, exit 2."""

from __future__ import annotations

import pytest

from tangy_bt.cli.main import main
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.sessions.recording import record_game

foxglove_live = pytest.importorskip("tangy_bt.sessions.foxglove_live")


def test_a_client_on_loopback_sees_the_games_channels(bingo, registry, table3_policy, tmp_path,
                                                       foxglove_channels):
    server = foxglove_live.LiveServer(0, bingo.format_event)
    assert server.url.startswith("ws://127.0.0.1:")
    settings = SessionSettings(seed=1, drivers=registry.vision_drivers(bingo))
    recorder = record_game(tmp_path, "bingo", settings, policy_file=None, policy=table3_policy, who="Ann",
                           warn=print, observers=[server])
    try:
        with Session(bingo, table3_policy, registry, settings, [recorder]) as session:
            recorder.attach(session.parts)
            session.run()
        topics = foxglove_channels(server.url)
    finally:
        recorder.close()  # and the server with it
    assert topics == {"/events": "tangy.Event", "/decisions": "tangy.Decision", "/transcript": "foxglove.Log",
                      "/scene": "foxglove.SceneUpdate", "/joint_states": "sensor_msgs/JointState",
                      # the default room: the laser, the map, the pose and its estimate, the frames
                      "/laser": "foxglove.LaserScan", "/map": "foxglove.Grid", "/robot/pose": "foxglove.PoseInFrame",
                      "/robot/estimate": "foxglove.PoseInFrame", "/tf": "foxglove.FrameTransform",
                      **{f"/cameras/{camera}/{kind}": f"foxglove.{schema}" for camera in ("user_view", "help_requests")
                         for kind, schema in (("image", "CompressedImage"), ("annotations", "ImageAnnotations"))}}


def test_a_busy_port_is_one_line_and_exit_2(tmp_path, capsys):
    busy = foxglove_live.LiveServer(0)
    port = busy.server.port
    try:
        assert main(["run", "bingo", "--quiet", "--foxglove", str(port),
                     "--facility", str(tmp_path)]) == 2
    finally:
        busy.close()
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith(f"tangy: error: cannot serve Foxglove on port {port}: ")
    assert "Address already in use" in err[0]
