"""The rosbridge transport's connection: a link that comes up before we listen for it still counts."""

from __future__ import annotations

import time

import pytest

from tangy_bt.ros.rosbridge import RosbridgeTransport

roslibpy = pytest.importorskip("roslibpy")


def test_a_link_that_is_ready_before_the_transport_listens_is_still_up(rosbridge_robot, monkeypatch):
    """roslibpy's ``Ros`` starts connecting in its constructor; on a busy machine the handshake can
    finish before the constructor's caller registers for "ready" (CI saw a check pass, then the
    next connection say "no rosbridge answers"). A constructor that returns only once connected
    makes that order certain."""
    server = rosbridge_robot.RosbridgeServer()
    url = server.start()

    class SlowCaller(roslibpy.Ros):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            deadline = time.monotonic() + 10
            while not self.is_connected and time.monotonic() < deadline:
                time.sleep(0.01)

    monkeypatch.setattr(roslibpy, "Ros", SlowCaller)
    transport = RosbridgeTransport(url)
    try:
        transport.connect(timeout=3)
        assert transport.connected
    finally:
        transport.close()
        server.close()
