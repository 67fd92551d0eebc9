"""A robot for tests that speaks the rosbridge v2 protocol, with the simulated room behind it.

:class:`RosbridgeServer` is the protocol (``ROSBRIDGE_PROTOCOL.md`` of rosbridge_suite): a
``websockets`` server on 127.0.0.1 that takes advertise / unadvertise / publish / subscribe /
unsubscribe / call_service / send_action_goal / cancel_action_goal and answers with publish,
service_response, action_feedback, action_result and status messages. :class:`SimulatedRobot`
is the robot behind it: its speech, arms, base, tablet and sensors are the simulated room's
(``tangy_bt.sim.simulated_room``), ROS 2 actions through the bridge's action operations and ROS 1
actionlib through its goal / cancel / feedback / result / status topics, and rosapi's
services. Its cameras (``cameras``: percept → the activity's scenes, e.g. Bingo's
``CardScenes``) publish what they see as JPEG ``sensor_msgs/CompressedImage`` on
``/camera/<percept>/compressed`` whenever it changes. Faults are scripted per action (reject,
abort, silence, stall) and for the link
(drop every connection and refuse new ones until told).

In lockstep with a session's simulated clock the robot's work runs on that clock; before it
handles each message it publishes what its sensors see now, so a round trip (``/rosapi/get_time``)
is a barrier. Alone (protocol tests, the benchmark) it runs its own wall clock on its loop.
"""

from __future__ import annotations

import asyncio
import base64
import functools
import json
import math
import threading
import time
from collections.abc import Callable
from types import SimpleNamespace
from typing import Any

import cv2
import numpy as np
import websockets
from websockets.http11 import Response

from tangy_bt.behavior import ARM_JOINTS, Command
from tangy_bt.ros.messages import seconds as seconds_of
from tangy_bt.runtime.clock import WallClock
from tangy_bt.safety import CONTROL_RATE_HZ, SafetyLimits
from tangy_bt.sim.simulated_room import SimulatedRoom
from tangy_bt.speech_audio import Espeak, spoken_seconds

SUCCEEDED, CANCELED, ABORTED, UNKNOWN = 4, 5, 6, 0  # action_msgs/GoalStatus
ROS1 = {"active": 1, "preempted": 2, "succeeded": 3, "aborted": 4, "rejected": 5}  # actionlib_msgs/GoalStatus
FAULTS = ("reject", "abort", "silence", "stall")
#: Tangy's arm joints; the robot's are ``robot_<joint>`` (its /joint_states and the fitting profile).
ARM_JOINT_NAMES = ("right_shoulder_pitch", "right_shoulder_roll", "right_shoulder_yaw", "right_elbow",
                   "left_shoulder_pitch", "left_shoulder_roll", "left_shoulder_yaw", "left_elbow")
GESTURE_FEEDBACK_EVERY = 1.0  # s
#: Where the robot's arm joints are at Tangy's rest (the profile's offsets, radians).
ARM_OFFSET = 0.1
#: What a camera sees when nothing it reads is in view (no card held up, not at the front).
NOTHING_IN_VIEW = np.full((720, 1280, 3), 128, np.uint8)
JPEG_QUALITY = 90
LASER_EVERY = 0.1  # s: the base's laser and odometry at 10 Hz, on the room's clock


def compressed_image(frame: np.ndarray) -> dict[str, Any]:
    """A ``sensor_msgs/CompressedImage`` as rosbridge sends it (its data as base64)."""
    ok, jpeg = cv2.imencode(".jpg", frame, (cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY))
    assert ok
    return {"header": {"frame_id": "camera"}, "format": "jpeg", "data": base64.b64encode(jpeg.tobytes()).decode()}


class RosbridgeServer:
    """The protocol, on its own thread's event loop. ``robot`` answers what reaches the robot."""

    def __init__(self) -> None:
        self.loop = asyncio.new_event_loop()
        self.topics: dict[str, str] = {}  # name -> type, the robot's and what clients advertised
        self.services: dict[str, tuple[str, Callable[[dict[str, Any]], dict[str, Any]]]] = {}
        self.actions: dict[str, tuple[str, Callable[[Any, dict[str, Any]], None]]] = {}
        self.cancels: dict[str, Callable[[Any, dict[str, Any]], None]] = {}
        self.listeners: dict[str, list[Callable[[dict[str, Any]], None]]] = {}
        self.subscribers: dict[str, dict[Any, set[str | None]]] = {}
        self.on_subscribe: Callable[[str], None] = lambda topic: None
        self.before_each: Callable[[], None] = lambda: None
        self.received: list[tuple[float, dict[str, Any]]] = []  # (time.perf_counter(), message)
        self.online = threading.Event()
        self.online.set()
        self._connections: dict[Any, asyncio.Queue[str]] = {}
        self._server: Any = None
        self.url = ""
        self._thread = threading.Thread(target=self.loop.run_forever, daemon=True, name="rosbridge-robot")

    # running ----------------------------------------------------------------------------
    def start(self, port: int = 0) -> str:
        """Serve on 127.0.0.1 (``port`` 0: any free one); returns the URL."""
        self._thread.start()
        asyncio.run_coroutine_threadsafe(self._serve(port), self.loop).result(5)
        port = self._server.sockets[0].getsockname()[1]
        self.url = f"ws://127.0.0.1:{port}"
        return self.url

    async def _serve(self, port: int) -> None:
        self._server = await websockets.serve(self._connection, "127.0.0.1", port, process_request=self._admit)

    def _admit(self, connection: Any, request: Any) -> Response | None:
        if not self.online.is_set():  # the robot is gone: the handshake fails, as for an unreachable host
            return connection.respond(503, "robot offline\n")
        return None

    def close(self) -> None:
        async def stop() -> None:
            self._server.close()
            for ws in list(self._connections):
                await ws.close()
            for task in asyncio.all_tasks():
                if task is not asyncio.current_task():
                    task.cancel()
        asyncio.run_coroutine_threadsafe(stop(), self.loop).result(5)
        self.loop.call_soon_threadsafe(self.loop.stop)
        self._thread.join(5)

    def drop(self) -> None:
        """The link goes down: every connection closes and none is accepted until :meth:`restore`."""
        self.online.clear()

        async def close_all() -> None:
            for ws in list(self._connections):
                await ws.close(1001, "robot went away")
        asyncio.run_coroutine_threadsafe(close_all(), self.loop).result(5)

    def restore(self) -> None:
        self.online.set()

    def on_loop(self, callback: Callable[[], None]) -> None:
        """Run ``callback`` on the server's loop, after everything already queued there."""
        self.loop.call_soon_threadsafe(callback)

    # sending (from any thread, in order) --------------------------------------------------
    def send(self, ws: Any, message: dict[str, Any]) -> None:
        text = json.dumps(message)
        if threading.current_thread() is self._thread:
            self._enqueue(ws, text)
        else:
            self.loop.call_soon_threadsafe(self._enqueue, ws, text)

    def _enqueue(self, ws: Any, text: str) -> None:
        queue = self._connections.get(ws)
        if queue is not None:
            queue.put_nowait(text)

    def publish(self, topic: str, msg: dict[str, Any]) -> None:
        """The robot publishes: every client subscribed to ``topic`` gets it."""
        if threading.current_thread() is not self._thread:
            self.loop.call_soon_threadsafe(self.publish, topic, msg)
            return
        for ws in list(self.subscribers.get(topic, {})):
            self._enqueue(ws, json.dumps({"op": "publish", "topic": topic, "msg": msg}))

    def status(self, ws: Any, level: str, text: str, op_id: str | None = None) -> None:
        self.send(ws, {"op": "status", "level": level, "msg": text, **({"id": op_id} if op_id else {})})

    # receiving ----------------------------------------------------------------------------
    async def _connection(self, ws: Any) -> None:
        queue: asyncio.Queue[str] = asyncio.Queue()
        self._connections[ws] = queue
        writer = asyncio.ensure_future(self._write(ws, queue))
        try:
            async for raw in ws:
                try:
                    message = json.loads(raw)
                except ValueError:
                    self.status(ws, "error", "not JSON")
                    continue
                self.received.append((time.perf_counter(), message))
                self.before_each()
                self._handle(ws, message)
        except websockets.ConnectionClosed:
            pass
        finally:
            self._connections.pop(ws, None)
            for subs in self.subscribers.values():
                subs.pop(ws, None)
            writer.cancel()

    async def _write(self, ws: Any, queue: asyncio.Queue[str]) -> None:
        try:
            while True:
                await ws.send(await queue.get())
        except (websockets.ConnectionClosed, asyncio.CancelledError):
            pass

    def _handle(self, ws: Any, msg: dict[str, Any]) -> None:
        op, op_id = msg.get("op"), msg.get("id")
        if op == "advertise":
            known = self.topics.get(msg["topic"])
            if known is not None and known != msg["type"]:
                self.status(ws, "error", f"{msg['topic']} already exists with type {known}", op_id)
            else:
                self.topics[msg["topic"]] = msg["type"]
        elif op == "unadvertise":
            if msg.get("topic") not in self.topics:
                self.status(ws, "warning", f"{msg.get('topic')} is not advertised", op_id)
        elif op == "publish":
            topic = msg.get("topic")
            if topic not in self.topics:
                self.status(ws, "error", f"publish on {topic}: the topic does not exist", op_id)
                return
            for listener in self.listeners.get(topic, []):
                listener(msg.get("msg", {}))
            for other in list(self.subscribers.get(topic, {})):
                if other is not ws:
                    self._enqueue(other, json.dumps({"op": "publish", "topic": topic, "msg": msg.get("msg", {})}))
        elif op == "subscribe":
            topic, wanted = msg["topic"], msg.get("type")
            known = self.topics.get(topic)
            if known is None and wanted is None:
                self.status(ws, "error", f"subscribe to {topic}: no type given and the topic does not exist", op_id)
                return
            if known is not None and wanted is not None and known != wanted:
                self.status(ws, "error", f"subscribe to {topic}: it has type {known}, not {wanted}", op_id)
                return
            self.topics.setdefault(topic, wanted)
            self.subscribers.setdefault(topic, {}).setdefault(ws, set()).add(op_id)
            self.on_subscribe(topic)
        elif op == "unsubscribe":
            subs = self.subscribers.get(msg["topic"], {})
            ids = subs.get(ws, set())
            ids.discard(op_id) if op_id is not None else ids.clear()
            if not ids:
                subs.pop(ws, None)
        elif op == "call_service":
            service = msg["service"]
            found = self.services.get(service)
            if found is None:
                self.send(ws, {"op": "service_response", "service": service, "values": "Service does not exist",
                               "result": False, **({"id": op_id} if op_id else {})})
                return
            args = msg.get("args") or {}
            values = found[1](args if isinstance(args, dict) else {})
            self.send(ws, {"op": "service_response", "service": service, "values": values, "result": True,
                           **({"id": op_id} if op_id else {})})
        elif op == "send_action_goal":
            action = msg["action"]
            found = self.actions.get(action)
            if found is None or found[0] != msg.get("action_type"):
                why = "no such action server" if found is None else f"the action has type {found[0]}"
                self.send(ws, {"op": "action_result", "action": action, "id": op_id, "values": why,
                               "status": UNKNOWN, "result": False})
                return
            found[1](ws, msg)
        elif op == "cancel_action_goal":
            cancel = self.cancels.get(msg.get("action"))
            if cancel is not None:
                cancel(ws, msg)
        else:
            self.status(ws, "error", f"unknown op {op!r}", op_id)


class Goal:
    """One goal the robot works on: how it reports, however it arrived (ROS 2 or ROS 1)."""

    def __init__(self, feedback: Callable[[dict[str, Any]], None], finish: Callable[[int, dict[str, Any]], None]):
        self.feedback, self._finish = feedback, finish
        self.entries: list[Any] = []
        self.over = False

    def finish(self, status: int, values: dict[str, Any] | None = None) -> None:
        if not self.over:
            self.over = True
            self._finish(status, values or {})


class SimulatedRobot:
    """Tangy as the simulated room has it, behind :class:`RosbridgeServer` (ROS 1 or 2).

    Call :meth:`attach` with the room (and the activity's sim percept drivers) first.
    """

    SPEECH, GESTURE, NAVIGATION = "/say", "/arm_controller/follow_joint_trajectory", "/navigate_to_pose"
    #: The say action's type as each ROS spells it (ROS 1: actionlib's ``...Action``, its goal a ``SayActionGoal``).
    SPEECH_TYPE = {1: "tangy_msgs/SayAction", 2: "tangy_msgs/action/Say"}
    #: ROS 2: a controller per arm as well, for a profile's [gesture.left] and [gesture.right].
    ARM_GESTURES = {arm: f"/{arm}_arm_controller/follow_joint_trajectory" for arm in ("left", "right")}

    def __init__(self, *, ros: int = 2, lockstep: bool = False, speech_topic: bool = False,
                 cameras: dict[str, Callable[[Any], Any]] | None = None) -> None:
        """``cameras``: percept → a factory of the activity's simulated scenes (given what a sim
        driver is given: :attr:`driver_robot`), whose frames the robot publishes as images."""
        self.ros = ros
        self.lockstep = lockstep
        self.speech_topic = speech_topic
        self.camera_factories = dict(cameras or {})
        self.server = RosbridgeServer()
        self.room: SimulatedRoom | None = None
        #: What the activity's sim drivers and scenes are given as their robot: this room.
        self.driver_robot: Any = None
        self.percept_drivers: dict[str, Any] = {}
        self.cameras: dict[str, Any] = {}
        self.images_published: dict[str, int] = {}
        self.scans = 0
        self._scanned_at = -math.inf
        self._grid: Any = None
        self._laser_rng = np.random.default_rng(20262)
        self.faults: dict[str, str] = {}
        self.goals: dict[str, Goal] = {}
        self.joint_names: list[str] = []
        self.trajectories: list[dict[str, Any]] = []
        #: The arm's joints (the robot's names, radians), at Tangy's rest as the profile maps it;
        #: published on /joint_states, and moved by the trajectories the robot is sent.
        self.arm = {f"robot_{j}": ARM_OFFSET for j in ARM_JOINTS}
        #: The trajectories moving the arm now (one per arm controller): goal, start, joints, times, positions.
        self._arm_motions: list[tuple[Goal, float, list[str], np.ndarray, np.ndarray]] = []
        self.cmd_vel: list[dict[str, Any]] = []
        #: Whether the room's residents were handed the game (in-process, :func:`bridged_registry`):
        #: a robot alone on the wire (``tangy robot fake``) does what it is told, and its residents
        #: sit it out, since the game's state does not cross the wire.
        self.residents_play = False
        self.tablet: list[str] = []
        self.behaviors: list[dict[str, Any]] = []
        self.limits = SafetyLimits()
        #: Called with the action's name as each goal is taken on (a test's scripted moment).
        self.on_goal: Callable[[str], None] = lambda action: None
        self._published: dict[str, str] = {}
        self._lock = threading.Lock()
        self.engine = Espeak.installed()
        self.navigation = "/move_base" if ros == 1 else self.NAVIGATION
        self.gesture = "/arm_controller/follow_joint_trajectory"

    # setting up ----------------------------------------------------------------------
    def start(self, port: int = 0) -> str:
        url = self.server.start(port)
        s = self.server
        s.before_each = self.sense
        s.on_subscribe = self._latched
        s.services.update({
            "/rosapi/get_time": ("rosapi/GetTime", self._time),
            "/rosapi/topics": ("rosapi/Topics", lambda a: {"topics": list(s.topics), "types": list(s.topics.values())}),
            "/rosapi/topic_type": ("rosapi/TopicType", lambda a: {"type": s.topics.get(a.get("topic", ""), "")}),
            "/rosapi/action_servers": ("rosapi/GetActionServers", lambda a: {"action_servers": list(s.actions)}),
            "/rosapi/interfaces": ("rosapi/Interfaces", lambda a: {"interfaces": sorted(
                {*s.topics.values(), *(kind for kind, _ in s.actions.values())})}),
        })
        for topic, kind in self.topic_types().items():
            s.topics[topic] = kind
        s.listeners["/tablet/text"] = [lambda m: self._tablet(m.get("data", ""))]
        s.listeners["/cmd_vel"] = [self.cmd_vel.append]
        s.listeners["/tangy/behavior"] = [self._behavior]
        s.listeners["/speech"] = [lambda m: self._speak_topic(m.get("data", ""))]
        if self.ros == 2:
            s.actions[self.SPEECH] = (self.SPEECH_TYPE[2], self._ros2(self._speak))
            s.actions[self.GESTURE] = ("control_msgs/action/FollowJointTrajectory", self._ros2(self._gesture))
            s.actions[self.NAVIGATION] = ("nav2_msgs/action/NavigateToPose", self._ros2(self._drive))
            for action in self.ARM_GESTURES.values():
                s.actions[action] = ("control_msgs/action/FollowJointTrajectory", self._ros2(self._gesture))
            for action in (self.SPEECH, self.GESTURE, self.NAVIGATION, *self.ARM_GESTURES.values()):
                s.cancels[action] = self._ros2_cancel
        else:
            self._ros1(self.SPEECH, "tangy_msgs/Say", self._speak)
            self._ros1(self.gesture, "control_msgs/FollowJointTrajectory", self._gesture)
            self._ros1(self.navigation, "move_base_msgs/MoveBase", self._drive)
        return url

    def topic_types(self) -> dict[str, str]:
        suffix = "" if self.ros == 1 else "msg/"
        known = {"/tablet/text": f"std_msgs/{suffix}String", "/cmd_vel": f"geometry_msgs/{suffix}Twist",
                 "/tangy/behavior": f"std_msgs/{suffix}String", "/speech": f"std_msgs/{suffix}String",
                 "/speech_done": f"std_msgs/{suffix}String", "/estop": f"std_msgs/{suffix}Bool",
                 "/amcl_pose": f"geometry_msgs/{suffix}PoseWithCovarianceStamped",
                 "/scan": f"sensor_msgs/{suffix}LaserScan", "/odom": f"nav_msgs/{suffix}Odometry",
                 "/map": f"nav_msgs/{suffix}OccupancyGrid", "/joint_states": f"sensor_msgs/{suffix}JointState"}
        for seat in range(1, 25):
            known[f"/seat_{seat}/help"] = f"std_msgs/{suffix}Bool"
        for percept in activity_percepts():
            known[f"/tangy/{percept}"] = f"std_msgs/{suffix}String"
            known[f"/camera/{percept}/compressed"] = f"sensor_msgs/{suffix}CompressedImage"
        return known

    def attach(self, room: SimulatedRoom, percept_drivers: Callable[[Any], dict[str, Any]] | None = None) -> None:
        """The room behind the robot; ``percept_drivers(driver_robot)``: the activity's own sim
        sensors to publish as JSON on ``/tangy/<percept>``. Alone, the robot runs the room's
        wall clock."""
        self.room = room
        self.driver_robot = SimpleNamespace(env=room, clock=room.clock, limits=self.limits, events=None,
                                            behaviors_started=0)
        self.percept_drivers = percept_drivers(self.driver_robot) if percept_drivers else {}
        self.cameras = {p: make(self.driver_robot) for p, make in self.camera_factories.items()}
        if not self.lockstep:
            async def run_clock() -> None:
                while True:
                    room.clock.advance()
                    self.sense()
                    await asyncio.sleep(0.002)
            asyncio.run_coroutine_threadsafe(run_clock(), self.server.loop)

    def camera_topic(self, percept: str) -> str:
        return f"/camera/{percept}/compressed"

    def profile_toml(self, **overrides: str) -> str:
        """The robot profile that fits this robot (``overrides``: whole tables by name)."""
        suffix = "" if self.ros == 1 else "msg/"
        tables = {
            "bridge": f'url = "{self.server.url}"\nros = {self.ros}',
            "speech": (f'topic = "/speech"\ntype = "std_msgs/{suffix}String"\n[speech.done]\ntopic = "/speech_done"\n'
                       f'type = "std_msgs/{suffix}String"') if self.speech_topic
            else f'action = "{self.SPEECH}"\ntype = "{self.SPEECH_TYPE[self.ros]}"',
            "gesture": (f'action = "{self.gesture}"\ntype = "control_msgs/FollowJointTrajectoryAction"' if self.ros == 1
                        else f'action = "{self.gesture}"\ntype = "control_msgs/action/FollowJointTrajectory"'),
            "navigation": (f'action = "{self.navigation}"\ntype = "move_base_msgs/MoveBaseAction"' if self.ros == 1
                           else f'action = "{self.navigation}"\ntype = "nav2_msgs/action/NavigateToPose"'),
            "tablet": f'topic = "/tablet/text"\ntype = "std_msgs/{suffix}String"',
            "stop": f'topic = "/cmd_vel"\ntype = "geometry_msgs/{suffix}Twist"',
            "behavior_topic": f'topic = "/tangy/behavior"\ntype = "std_msgs/{suffix}String"',
            "laser": f'topic = "/scan"\ntype = "sensor_msgs/{suffix}LaserScan"',
            "odometry": f'topic = "/odom"\ntype = "nav_msgs/{suffix}Odometry"',
            "percepts.robot_location": (f'topic = "/amcl_pose"\n'
                                        f'type = "geometry_msgs/{suffix}PoseWithCovarianceStamped"'),
            "percepts.console": f'topic = "/estop"\ntype = "std_msgs/{suffix}Bool"',
            **{f"percepts.help_requests.seats.{seat}": f'topic = "/seat_{seat}/help"\ntype = "std_msgs/{suffix}Bool"'
               for seat in range(1, 13)},
            **{f"percepts.{p}": f'topic = "/tangy/{p}"\ntype = "std_msgs/{suffix}String"'
               for p in activity_percepts()},
            **{f"percepts.{p}": f'topic = "{self.camera_topic(p)}"\ntype = "sensor_msgs/{suffix}CompressedImage"'
               for p in self.camera_factories},
            "joint_states": f'topic = "/joint_states"\ntype = "sensor_msgs/{suffix}JointState"',
            **{f"joints.{j}": f'name = "robot_{j}"\nsign = -1\noffset = {ARM_OFFSET}' for j in ARM_JOINT_NAMES},
        }
        tables.update(overrides)
        return "\n".join(f"[{name}]\n{body}\n" for name, body in tables.items() if body)

    def close(self) -> None:
        self.server.close()

    # faults ----------------------------------------------------------------------------
    def fault(self, action: str, kind: str | None) -> None:
        """From now on goals to ``action`` are rejected / aborted / never answered (silence) /
        answered with one feedback and then nothing (stall); None: work again."""
        assert kind is None or kind in FAULTS, kind
        if kind is None:
            self.faults.pop(action, None)
        else:
            self.faults[action] = kind

    # sensing: what the robot's sensors publish -------------------------------------------
    def readings(self) -> dict[str, dict[str, Any]]:
        room = self.room
        x, y = room.localised_position()
        heading = room.robot_heading
        found = {"/amcl_pose": {"header": {"frame_id": "map"}, "pose": {"pose": {
            "position": {"x": x, "y": y, "z": 0.0},
            "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(heading / 2), "w": math.cos(heading / 2)}}}},
            "/estop": {"data": room.console.estop}, "/joint_states": self.joint_states()}
        lit = set(room.help_since)
        for p in room.players():
            found[f"/seat_{p.seat}/help"] = {"data": p.id in lit}
        for percept, driver in self.percept_drivers.items():
            if percept not in self.cameras:
                found[f"/tangy/{percept}"] = {"data": json.dumps(driver.read())}
        return found

    def sense(self) -> None:
        """Publish what changed since the last look (called before each message is handled)."""
        if self.room is None:
            return
        for topic, msg in self.readings().items():
            text = json.dumps(msg, sort_keys=True)
            if self._published.get(topic) != text:
                self._published[topic] = text
                self.server.publish(topic, msg)
        self._scan()
        for percept, scenes in self.cameras.items():
            new = scenes.next_frame()
            if new is not None:
                frame = new[-1]
                msg = compressed_image(NOTHING_IN_VIEW if frame is None else frame)
                topic = self.camera_topic(percept)
                self._published[topic] = json.dumps(msg)
                self.images_published[percept] = self.images_published.get(percept, 0) + 1
                self.server.publish(topic, msg)

    def _scan(self) -> None:
        """The base's laser (ray-cast on the room's map, residents and all) and its odometry
        (the true pose: the wheels do not slip here), when the room has a map."""
        from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS
        from tangy_bt.navigation.laser import MAX_RANGE, cast
        from tangy_bt.navigation.room_grid import from_room

        room, now = self.room, self.room.clock.now()
        if room.plan is None or now < self._scanned_at + LASER_EVERY:
            return
        self._scanned_at = now
        if self._grid is None:
            self._grid = from_room(room.plan)
        pose = (*room.robot_position, room.robot_heading)
        scan = cast(self._grid, pose, [p.position for p in room.players()], RESIDENT_RADIUS, self._laser_rng)
        self.scans += 1
        step = float(scan.angles[1] - scan.angles[0])
        self.server.publish("/scan", {"header": {"frame_id": "base_laser"}, "angle_min": float(scan.angles[0]),
                                      "angle_max": float(scan.angles[-1]), "angle_increment": step,
                                      "range_min": 0.05, "range_max": MAX_RANGE,
                                      "ranges": [float(r) for r in scan.ranges]})
        self.server.publish("/odom", {"header": {"frame_id": "odom"}, "pose": {"pose": {
            "position": {"x": pose[0], "y": pose[1], "z": 0.0},
            "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(pose[2] / 2), "w": math.cos(pose[2] / 2)}}}})

    def latch_map(self, grid: Any) -> None:
        """Publish ``grid`` (a :class:`tangy_bt.navigation.grid.OccupancyGrid`) on ``/map`` as
        map_server does: latched, so every new subscriber gets it."""
        rows, cols = grid.shape
        x, y, yaw = grid.origin
        msg = {"header": {"frame_id": "map"},
               "info": {"resolution": grid.resolution, "width": cols, "height": rows,
                        "origin": {"position": {"x": x, "y": y, "z": 0.0},
                                   "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2),
                                                   "w": math.cos(yaw / 2)}}},
               "data": [int(v) for v in grid.cells.ravel()]}
        self._published["/map"] = json.dumps(msg)

    def _latched(self, topic: str) -> None:
        if self.room is not None and topic in self._published:
            self.server.publish(topic, json.loads(self._published[topic]))

    def _time(self, args: dict[str, Any]) -> dict[str, Any]:
        t = self.room.clock.now() if self.room is not None else 0.0
        return {"time": {"sec": int(t), "nanosec": int((t - int(t)) * 1e9)}}

    # ROS 2 actions over the bridge ------------------------------------------------------
    def _ros2(self, work: Callable[[Goal, dict[str, Any]], None]) -> Callable[[Any, dict[str, Any]], None]:
        def take(ws: Any, msg: dict[str, Any]) -> None:
            action, goal_id = msg["action"], msg.get("id")

            def feedback(values: dict[str, Any]) -> None:
                if msg.get("feedback"):
                    self.server.send(ws, {"op": "action_feedback", "id": goal_id, "action": action, "values": values})

            def finish(status: int, values: dict[str, Any]) -> None:
                self.goals.pop(goal_id, None)
                self.server.send(ws, {"op": "action_result", "id": goal_id, "action": action, "values": values,
                                      "status": status, "result": True})
            if self.faults.get(action) == "reject":
                self.server.send(ws, {"op": "action_result", "id": goal_id, "action": action,
                                      "values": "Goal was rejected", "status": UNKNOWN, "result": False})
                return
            goal = self.goals[goal_id] = Goal(feedback, finish)
            self._begin(action, goal, work, msg.get("args") or {})
        return take

    def _ros2_cancel(self, ws: Any, msg: dict[str, Any]) -> None:
        goal = self.goals.get(msg.get("id"))
        if goal is not None:
            self._cancel(goal)
            goal.finish(CANCELED)

    # ROS 1 actionlib over topics ----------------------------------------------------------
    def _ros1(self, ns: str, base: str, work: Callable[[Goal, dict[str, Any]], None]) -> None:
        s = self.server
        for name, kind in (("goal", "ActionGoal"), ("feedback", "ActionFeedback"), ("result", "ActionResult")):
            s.topics[f"{ns}/{name}"] = f"{base}{kind}"
        s.topics[f"{ns}/cancel"] = "actionlib_msgs/GoalID"
        s.topics[f"{ns}/status"] = "actionlib_msgs/GoalStatusArray"

        def goal_heard(msg: dict[str, Any]) -> None:
            goal_id = msg.get("goal_id", {}).get("id", "")

            def report(status: int) -> dict[str, Any]:
                return {"goal_id": {"id": goal_id}, "status": status}

            def feedback(values: dict[str, Any]) -> None:
                s.publish(f"{ns}/feedback", {"status": report(ROS1["active"]), "feedback": values})

            def finish(status: int, values: dict[str, Any]) -> None:
                self.goals.pop(goal_id, None)
                code = {SUCCEEDED: "succeeded", CANCELED: "preempted", ABORTED: "aborted"}[status]
                s.publish(f"{ns}/status", {"status_list": [report(ROS1[code])]})
                s.publish(f"{ns}/result", {"status": report(ROS1[code]), "result": values})
            if self.faults.get(ns) == "reject":
                s.publish(f"{ns}/result", {"status": {**report(ROS1["rejected"]), "text": "Goal was rejected"},
                                           "result": {}})
                return
            s.publish(f"{ns}/status", {"status_list": [report(ROS1["active"])]})
            goal = self.goals[goal_id] = Goal(feedback, finish)
            self._begin(ns, goal, work, msg.get("goal", {}))

        def cancel_heard(msg: dict[str, Any]) -> None:
            goal = self.goals.get(msg.get("id", ""))
            if goal is not None:
                self._cancel(goal)
                goal.finish(CANCELED)
        s.listeners[f"{ns}/goal"] = [goal_heard]
        s.listeners[f"{ns}/cancel"] = [cancel_heard]

    # the work itself, on the room's clock -------------------------------------------------
    def _begin(self, action: str, goal: Goal, work: Callable[[Goal, dict[str, Any]], None],
               args: dict[str, Any]) -> None:
        self.on_goal(action)
        fault = self.faults.get(action)
        if fault == "abort":
            self._later(goal, 0.0, lambda: goal.finish(ABORTED))
        elif fault == "silence":
            pass
        elif fault == "stall":
            goal.feedback({})
        else:
            work(goal, args)

    def _later(self, goal: Goal, seconds: float, callback: Callable[[], None]) -> None:
        goal.entries.append(self.room.clock.call_later(seconds, callback))

    def _cancel(self, goal: Goal) -> None:
        for entry in goal.entries:
            self.room.clock.cancel(entry)
        if any(motion[0] is goal for motion in self._arm_motions):  # the arm stops where it is
            self.arm.update(self._arm_now())
            self._arm_motions = [m for m in self._arm_motions if m[0] is not goal]

    def joint_states(self) -> dict[str, Any]:
        """A ``sensor_msgs/JointState`` of the arm as it is now."""
        arm = {**self.arm, **self._arm_now()}
        return {"header": {"frame_id": ""}, "name": list(arm), "position": list(arm.values())}

    def _arm_now(self) -> dict[str, float]:
        """Where the running trajectory has the joints it names now (a controller interpolates)."""
        found = {}
        for _, started, names, times, positions in self._arm_motions:
            t = self.room.clock.now() - started
            found.update({n: float(np.interp(t, times, positions[:, k])) for k, n in enumerate(names)})
        return found

    def _speak(self, goal: Goal, args: dict[str, Any]) -> None:
        _, seconds = spoken_seconds(self.engine, args.get("text", ""))
        self._later(goal, seconds, lambda: goal.finish(SUCCEEDED))

    def _speak_topic(self, text: str) -> None:
        _, seconds = spoken_seconds(self.engine, text)
        self.room.clock.call_later(seconds, lambda: self.server.publish("/speech_done", {"data": text}))

    def _gesture(self, goal: Goal, args: dict[str, Any]) -> None:
        trajectory = args["trajectory"]
        self.joint_names = list(trajectory["joint_names"])
        self.trajectories.append(trajectory)
        points = trajectory["points"]
        self.arm.update(self._arm_now())
        names = self.joint_names
        self._arm_motions = [m for m in self._arm_motions if not set(m[2]) & set(names)]
        self._arm_motions.append((goal, self.room.clock.now(), names,
                                  np.array([seconds_of(p["time_from_start"]) for p in points]),
                                  np.array([p["positions"] for p in points], dtype=float)))
        seconds = seconds_of(points[-1]["time_from_start"])
        self._later(goal, seconds, lambda: goal.finish(SUCCEEDED))
        for k in range(1, int(seconds / GESTURE_FEEDBACK_EVERY) + 1):  # the controller reports as it goes
            self._later(goal, k * GESTURE_FEEDBACK_EVERY, lambda: goal.feedback({"joint_names": self.joint_names}))

    def _drive(self, goal: Goal, args: dict[str, Any]) -> None:
        pose = (args.get("pose") or args.get("target_pose"))["pose"]["position"]
        target = (pose["x"], pose["y"])
        dt = 1.0 / CONTROL_RATE_HZ

        def step() -> None:
            room = self.room
            before = room.robot_position
            after = self.limits.base_step(before, target, dt)
            self.limits.check_base_step(before, after, dt)
            room.move_robot(after)
            if after == target:
                goal.finish(SUCCEEDED)
            else:
                goal.feedback({"distance_remaining": math.dist(after, target)})
                self._later(goal, dt, step)
        if self.room.robot_position != target:
            self._later(goal, dt, step)
        else:
            goal.finish(SUCCEEDED)

    def _tablet(self, text: str) -> None:
        self.tablet.append(text)
        self.room.tablet = text

    def _behavior(self, msg: dict[str, Any]) -> None:
        news = json.loads(msg.get("data", "{}"))
        self.behaviors.append(news)
        if "command" not in news or not self.residents_play:
            return
        if news["event"] == "started":  # a new moment for the cameras, as the sim's robot counts them
            self.driver_robot.behaviors_started += 1
        fields = dict(news["command"])
        fields["gesture"] = None  # the residents watch what the robot does, not its key poses
        command = Command(**fields)
        group = self.room.group
        {"started": group.robot_started, "completed": group.robot_completed,
         "interrupted": group.robot_interrupted}[news["event"]](command)


@functools.cache
def activity_percepts() -> tuple[str, ...]:
    """The installed activities' own percepts (each a reader's JSON, or a camera's images)."""
    from tangy_bt.activity import CORE_PERCEPTS
    from tangy_bt.registry import load_plugins

    registry = load_plugins()
    return tuple(sorted({p for name in registry.activity_names for p in registry.activity(name).percepts
                         if p not in CORE_PERCEPTS and p != "help_requests"}))


def standalone_room(activity: Any, players: int = 4, seed: int = 0) -> SimulatedRoom:
    """A simulated room on its own wall clock, for a robot with no session in front of it."""
    import numpy as np

    from tangy_bt.runtime.environment import EnvironmentRequest
    from tangy_bt.sim.simulated_room import simulated_room

    return simulated_room(EnvironmentRequest(activity=activity, players=players, rng=np.random.default_rng(seed),
                                             clock=WallClock()))


def bridged_registry(robot: SimulatedRobot, profile_text: str, *, lockstep: bool = True) -> Any:
    """The installed plugins and an environment ``ros-fixture``: the simulated room built from
    the session's request exactly as ``sim`` builds it (the same draws of the seed), put behind
    ``robot``, and the session's ``ros`` environment connected to it over the bridge."""
    import tomllib

    from tangy_bt.hookspecs import hookimpl
    from tangy_bt.nodes.sensing import CORE_PERCEPTS
    from tangy_bt.registry import load_plugins
    from tangy_bt.ros import environment
    from tangy_bt.ros.profile import parse
    from tangy_bt.sim.simulated_room import simulated_room

    profile = parse(tomllib.loads(profile_text))

    class BridgedRoom(environment.RosEnvironment):
        def begin(self, game: Any) -> None:
            super().begin(game)
            robot.room.begin(game)  # the residents are handed their cards, not over the wire
            robot.residents_play = True

    def factory(request: Any) -> Any:
        room = simulated_room(request)
        robot.attach(room, lambda driver_robot: {
            p: registry.driver("sensor", p, "sim").value(driver_robot)
            for p in request.activity.percepts if p not in CORE_PERCEPTS and p != "help_requests"})
        return environment.connect(request, profile, lockstep=lockstep, kind=BridgedRoom)

    class Plugin:
        @hookimpl
        def tangy_register_environments(self, register: Any) -> None:
            register(name="ros-fixture", factory=factory)

    registry = load_plugins(extra=[("ros-fixture", Plugin())])
    return registry


def ros_drivers(activity: Any) -> dict[str, str]:
    """Every modality and percept on the ``ros`` drivers."""
    from tangy_bt.nodes.sensing import all_percepts

    return {**{m: "ros" for m in ("speech", "gesture", "tablet", "navigation")},
            **{p: "ros" for p in all_percepts(activity)}}
