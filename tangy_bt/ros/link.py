"""The session's connection to one robot: the transport, the ROS version, the clock, and
lockstep with a simulator.

On a real robot the tree runs on the wall clock and messages arrive when they arrive. Behind a
simulator that shares the session's simulated clock (the test robot, or any simulator that
steps when told), the tree must not let time jump before the robot has heard what was sent and
answered what it did; :meth:`Link.settle` is that barrier: a round trip (``/rosapi/get_time``)
after anything was sent, and once per moment in which something could have happened. Simulated
time does not pass without the simulator either: a dropped link is waited for (a while).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from tangy_bt.ros.transport import LinkLost, Transport
from tangy_bt.runtime.clock import Clock

SETTLE_SERVICE = ("/rosapi/get_time", "rosapi/GetTime")
SETTLE_TIMEOUT = 15.0
#: In lockstep, simulated time waits this long (wall seconds) for a dropped simulator to return.
LOCKSTEP_RECONNECT = 30.0


class Link:
    def __init__(self, transport: Transport, clock: Clock, *, ros: int, lockstep: bool = False) -> None:
        self.transport = transport
        self.clock = clock
        self.ros = ros
        self.lockstep = lockstep
        self._settled: tuple[float, int] | None = None

    @property
    def connected(self) -> bool:
        return self.transport.connected

    def on_link(self, callback: Callable[[bool], None]) -> None:
        self.transport.on_link(callback)

    def publish(self, topic: str, msg_type: str, msg: dict[str, Any]) -> bool:
        """Publish and (in lockstep) wait until the robot has it; False while the link is down."""
        try:
            self.transport.publish(topic, msg_type, msg)
        except LinkLost:
            return False
        self.settle()
        return True

    def settle(self, *, after_send: bool = True) -> None:
        """In lockstep: return once the robot has handled all we sent, and we all it sent."""
        if not self.lockstep:
            return
        if not self.connected and not self.transport.wait_connected(LOCKSTEP_RECONNECT):
            return  # the simulator is gone: time goes on, and the game stays paused
        moment = (self.clock.now(), self.clock.ran)
        if not after_send and moment == self._settled:
            return
        try:
            self.transport.call_service(*SETTLE_SERVICE, {}, SETTLE_TIMEOUT)
        except LinkLost:
            return
        self._settled = moment

    def look(self) -> None:
        """Before reading what the robot reported: settle once per moment."""
        self.settle(after_send=False)
