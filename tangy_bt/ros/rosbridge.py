"""The rosbridge transport: roslibpy 2.1 on its asyncio event loop (its default Twisted one
cannot reconnect within a process once terminated, roslibpy#56). roslibpy is imported when a
connection is made, so nothing else needs the ``ros`` extra."""

from __future__ import annotations

import logging
import os
import threading
import time
from collections.abc import Callable
from typing import Any
from urllib.parse import urlsplit

from tangy_bt.errors import TangyError
from tangy_bt.ros.transport import ActionOutcome, Feedback, GoalStatus, LinkLost, Outcome

#: Seconds between reconnection attempts at first (roslibpy backs off from there).
RECONNECT_DELAY = 0.2
MAX_RECONNECT_DELAY = 2.0
LINK_POLL = 0.01  # s: how often a waiting call looks whether the link is still up


def _quiet_libraries() -> None:
    """autobahn warns once per failed handshake (five lines for a web server on the port) and
    roslibpy per retry; the transport says what went wrong in one line, so their chatter is
    shown only with TANGY_DEBUG."""
    if not os.environ.get("TANGY_DEBUG"):
        for name in ("autobahn", "roslibpy", "txaio"):
            logging.getLogger(name).setLevel(logging.CRITICAL)


def _roslibpy() -> Any:
    try:
        import roslibpy
    except ImportError:
        raise TangyError("the ROS bridge needs roslibpy: pip install '.[ros]' in tangy's clone") from None
    return roslibpy


class RosbridgeTransport:
    def __init__(self, url: str) -> None:
        parts = urlsplit(url)
        if parts.scheme not in ("ws", "wss") or not parts.hostname:
            raise TangyError(f"a rosbridge address is ws://HOST:PORT, not {url!r}")
        self.url = url
        self._parts = parts
        self._ros: Any = None
        self._topics: dict[tuple[str, str], Any] = {}
        #: The last message heard on each topic subscribed to: a later subscriber to the same
        #: topic (one subscription on the wire) is handed it, as the first had it on subscribing.
        self._last: dict[str, dict[str, Any]] = {}
        self._actions: dict[tuple[str, str], Any] = {}
        self._link_callbacks: list[Callable[[bool], None]] = []
        self._lock = threading.Lock()
        self._up = threading.Event()
        self._link_lock = threading.Lock()
        self._generation = 0  # connections made so far: a call that spans a reconnection lost its answer

    def connect(self, timeout: float) -> None:
        roslibpy = _roslibpy()
        from roslibpy.comm.comm_asyncio import AsyncioRosBridgeClientFactory

        _quiet_libraries()

        AsyncioRosBridgeClientFactory.set_initial_delay(RECONNECT_DELAY)
        AsyncioRosBridgeClientFactory.set_max_delay(MAX_RECONNECT_DELAY)
        self._ros = roslibpy.Ros(self._parts.hostname, self._parts.port or 9090, is_secure=self._parts.scheme == "wss",
                                 transport=roslibpy.comm.TRANSPORT_ASYNCIO)
        self._ros.on("ready", lambda _proto: self._link(True))
        self._ros.on("close", lambda _proto: self._link(False))
        # Ros starts connecting in its constructor: a fast handshake can be over before the
        # listeners above exist, and its "ready" is then never heard.
        if self._ros.is_connected:
            self._link(True)
        self._ros.connect()
        if not self._up.wait(timeout):
            self.close()
            raise TangyError(f"no rosbridge answers at {self.url} (is rosbridge_server running on the robot?)")

    def _link(self, up: bool) -> None:
        with self._link_lock:
            if up == self._up.is_set():  # heard twice (the check above and the event): one change
                return
            if up:
                self._generation += 1
            (self._up.set if up else self._up.clear)()
        for callback in list(self._link_callbacks):
            callback(up)

    @property
    def connected(self) -> bool:
        return self._up.is_set()

    def wait_connected(self, timeout: float) -> bool:
        return self._up.wait(timeout)

    def on_link(self, callback: Callable[[bool], None]) -> None:
        self._link_callbacks.append(callback)

    def _topic(self, topic: str, msg_type: str) -> Any:
        roslibpy = _roslibpy()
        with self._lock:
            key = (topic, msg_type)
            if key not in self._topics:
                self._topics[key] = roslibpy.Topic(self._ros, topic, msg_type)
            return self._topics[key]

    def publish(self, topic: str, msg_type: str, msg: dict[str, Any]) -> None:
        if not self.connected:
            raise LinkLost(f"cannot publish on {topic}: the link to the robot is down")
        self._topic(topic, msg_type).publish(_roslibpy().Message(msg))

    def subscribe(self, topic: str, msg_type: str, callback: Callable[[dict[str, Any]], None]) -> None:
        """A second subscriber to a topic (``tangy robot check``'s joint states, then the
        game's) gets the last message at once: the robot's latched answer went to the first."""
        def heard(message: Any) -> None:
            self._last[topic] = dict(message)
            callback(dict(message))
        last = self._last.get(topic)
        if last is not None:
            callback(dict(last))
        self._topic(topic, msg_type).subscribe(heard)

    def call_service(self, service: str, srv_type: str, args: dict[str, Any], timeout: float) -> dict[str, Any]:
        """Waits for the answer, the timeout, or the link dropping (roslibpy keeps a call that
        was in flight when the link dropped waiting; its answer will never come)."""
        roslibpy = _roslibpy()
        if not self.connected:
            raise LinkLost(f"cannot call {service}: the link to the robot is down")
        generation, answered, box = self._generation, threading.Event(), {}

        def answer(key: str, value: Any) -> None:
            box[key] = value
            answered.set()
        roslibpy.Service(self._ros, service, srv_type).call(
            roslibpy.ServiceRequest(args), callback=lambda r: answer("values", r), errback=lambda e: answer("error", e))
        deadline = time.monotonic() + timeout
        while not answered.wait(LINK_POLL):
            if not self.connected or generation != self._generation:
                raise LinkLost(f"the link to the robot dropped during {service}")
            if time.monotonic() > deadline:
                raise TangyError(f"{service} did not answer within {timeout:g} s")
        if "error" in box:
            raise TangyError(f"{service} failed: {box['error']}")
        return dict(box["values"])

    def send_goal(self, action: str, action_type: str, goal: dict[str, Any], on_feedback: Feedback,
                  on_outcome: Outcome) -> str:
        roslibpy = _roslibpy()
        if not self.connected:
            raise LinkLost(f"cannot send a goal to {action}: the link to the robot is down")
        with self._lock:
            key = (action, action_type)
            if key not in self._actions:
                self._actions[key] = roslibpy.ActionClient(self._ros, action, action_type)
            client = self._actions[key]

        def ended(result: Any, rejected: bool) -> None:  # roslibpy's status is its own enum
            status = result.get("status", 0)
            on_outcome(ActionOutcome(GoalStatus(int(getattr(status, "value", status))), result.get("values"), rejected))

        return client.send_goal(roslibpy.Goal(goal), lambda r: ended(r, False),
                                lambda f: on_feedback(dict(f)), lambda e: ended(e, True))

    def cancel_goal(self, action: str, goal_id: str) -> None:
        for (name, _), client in list(self._actions.items()):
            if name == action and self.connected:
                client.cancel_goal(goal_id)
                return

    def close(self) -> None:
        if self._ros is not None:
            self._link_callbacks.clear()
            try:
                self._ros.close()
            except Exception:  # closing a link that already dropped: nothing left to release
                pass
            self._ros = None
