"""A session record's lines as Foxglove messages with Foxglove's standard schemas: one mapping,
used for MCAP files (:mod:`.mcap_export`) and the live server (:mod:`.foxglove_live`).

Built with ``foxglove-sdk`` rather than by hand on the bare ``mcap`` writer: the SDK ships
Foxglove's schemas as typed messages (``foxglove.messages``) and encodes them, where the
``mcap`` package would leave us writing and maintaining every schema; and it serves the live
WebSocket too. It is 50 MB of compiled code a game does not need, so it is the ``logs`` extra
(``pip install 'tangy-bt[logs]'``), imported only to export or serve.

Topics (every timestamp is the game's clock, the events' ``t``, in nanoseconds from 0):

===========================  ======================  =============================================
``/robot/pose``              ``PoseInFrame``         where the base really is (``map`` frame)
``/robot/estimate``          ``PoseInFrame``         where the particle filter believes it is
``/tf``                      ``FrameTransform``      ``map`` → ``base_link`` (the true pose)
``/laser``                   ``LaserScan``           the base laser, in ``base_link`` (5 Hz)
``/map``                     ``Grid``                the room's occupancy grid, once, at 0
``/scene``                   ``SceneUpdate``         the residents and tables, once, at 0
``/transcript``              ``Log``                 each transcript line, as ``tangy sessions show``
``/joint_states``            JSON                    the arms' angles (radians) through each gesture,
                                                     10 Hz: ``sensor_msgs/JointState``'s fields
``/decisions``               JSON                    each behavior started: state, distribution,
                                                     chosen, source
``/events``                  JSON                    every event exactly as recorded
``/cameras/C/image``         ``CompressedImage``     camera C's frames as its reader saw them (JPEG,
                                                     frame ``C_camera``), e.g. ``user_view`` (the
                                                     card), ``paddles``, ``help_requests`` (infrared)
``/cameras/C/annotations``   ``ImageAnnotations``    what the reader found in each frame, at its time:
                                                     outlines (the card, marked cells, paddle markers),
                                                     points (help triangles), their labels, the caption
===========================  ======================  =============================================

Pose, laser and map come only from a game in a room with navigation (``--room``); camera topics
only from a game with vision (``--vision``; :mod:`.camera_frames`). Foxglove has no schema of
its own for joint states; ``/joint_states`` is JSON with ROS's ``sensor_msgs/JointState``
fields (``header.stamp``, ``name``, ``position``, ``velocity``, ``effort``), which Foxglove's
plot and raw-message panels read.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterator
from typing import Any

from tangy_bt.errors import TangyError
from tangy_bt.events import Event, EventFormatter, TranscriptSink
from tangy_bt.learning.decision import Decision
from tangy_bt.sessions.camera_frames import FRAME
from tangy_bt.sessions.record import JOINTS, POSE, SCENE, decode_cells, decode_ranges

MAP_FRAME, BASE_FRAME = "map", "base_link"
RESIDENT_HEIGHT, RESIDENT_DIAMETER, TABLE_HEIGHT = 1.2, 0.45, 0.75

#: The JSON schema of ``/decisions`` messages (documented in docs/architecture.md).
DECISION_SCHEMA = {
    "type": "object", "title": "tangy.Decision",
    "properties": {"t": {"type": "number"}, "state": {"type": "object"}, "distribution": {"type": ["object", "null"]},
                   "chosen": {"type": "string"}, "source": {"type": "string"}},
}
EVENT_SCHEMA = {"type": "object", "title": "tangy.Event",
                "properties": {"t": {"type": "number"}, "type": {"type": "string"}}}
JOINT_STATE_SCHEMA = {
    "type": "object", "title": "sensor_msgs/JointState",
    "properties": {"header": {"type": "object", "properties": {"stamp": {"type": "object"},
                                                               "frame_id": {"type": "string"}}},
                   "name": {"type": "array", "items": {"type": "string"}},
                   "position": {"type": "array", "items": {"type": "number"}},
                   "velocity": {"type": "array", "items": {"type": "number"}},
                   "effort": {"type": "array", "items": {"type": "number"}}},
}
JSON_SCHEMAS = {"/decisions": DECISION_SCHEMA, "/events": EVENT_SCHEMA, "/joint_states": JOINT_STATE_SCHEMA}

Message = tuple[float, str, Any]  # game time, topic, message


def foxglove_sdk() -> Any:
    """The SDK, or one line saying how to install it."""
    try:
        import foxglove
    except ImportError:
        raise TangyError("MCAP and Foxglove need foxglove-sdk: pip install 'tangy-bt[logs]'") from None
    return foxglove


def decision(event: Event) -> dict[str, Any]:
    """A ``behavior`` event as a ``/decisions`` message."""
    taken = Decision.from_event(event)
    return {"t": event["t"], "state": dict(taken.state),
            "distribution": None if taken.distribution is None else dict(taken.distribution),
            "chosen": taken.behavior, "source": taken.source.value}


def joint_states(line: dict[str, Any], names: list[str]) -> list[Message]:
    """A record's ``joints`` line (one gesture) as ``/joint_states`` messages with
    sensor_msgs/JointState's fields: each sample at its time, then the rest after it at its end;
    ``names``: the scene's ``arm_joints``."""
    def state(t: float, position: list[float]) -> Message:
        nanoseconds = round(t * 1e9)
        return t, "/joint_states", {
            "header": {"stamp": {"sec": nanoseconds // 1_000_000_000, "nsec": nanoseconds % 1_000_000_000},
                       "frame_id": ""},
            "name": names, "position": position, "velocity": [], "effort": []}

    start, dt = line["t"], line["dt"]
    return [*(state(round(start + i * dt, 6), row) for i, row in enumerate(line["positions"])),
            state(line["end"], line["after"])]


def _stamp(m: Any, t: float) -> Any:
    nanoseconds = round(t * 1e9)
    return m.Timestamp(sec=nanoseconds // 1_000_000_000, nsec=nanoseconds % 1_000_000_000)


def _pose(m: Any, x: float, y: float, heading: float = 0.0, z: float = 0.0) -> Any:
    return m.Pose(position=m.Vector3(x=x, y=y, z=z),
                  orientation=m.Quaternion(x=0.0, y=0.0, z=math.sin(heading / 2), w=math.cos(heading / 2)))


def _base_messages(m: Any, sample: dict[str, Any]) -> Iterator[Message]:
    t, (x, y, heading) = sample["t"], sample["truth"]
    stamp = _stamp(m, t)
    yield t, "/robot/pose", m.PoseInFrame(timestamp=stamp, frame_id=MAP_FRAME, pose=_pose(m, x, y, heading))
    if sample.get("estimate") is not None:
        ex, ey, eh = sample["estimate"]
        yield t, "/robot/estimate", m.PoseInFrame(timestamp=stamp, frame_id=MAP_FRAME, pose=_pose(m, ex, ey, eh))
    yield t, "/tf", m.FrameTransform(
        timestamp=stamp, parent_frame_id=MAP_FRAME, child_frame_id=BASE_FRAME,
        translation=m.Vector3(x=x, y=y, z=0.0),
        rotation=m.Quaternion(x=0.0, y=0.0, z=math.sin(heading / 2), w=math.cos(heading / 2)))
    scan = sample.get("scan")
    if scan is not None:
        yield t, "/laser", m.LaserScan(timestamp=stamp, frame_id=BASE_FRAME, pose=_pose(m, 0.0, 0.0),
                                       start_angle=scan["from"], end_angle=scan["to"],
                                       ranges=decode_ranges(scan["ranges_cm"]))


def _grid(m: Any, grid: dict[str, Any]) -> Any:
    """ROS occupancy semantics (0 free, 100 occupied, -1 unknown) as one int8 field; row 0 is
    the smallest y, as Foxglove's Grid expects."""
    x, y, yaw = grid["origin"]
    return m.Grid(timestamp=_stamp(m, 0.0), frame_id=MAP_FRAME, pose=_pose(m, x, y, yaw),
                  column_count=grid["cols"], cell_size=m.Vector2(x=grid["resolution"], y=grid["resolution"]),
                  row_stride=grid["cols"], cell_stride=1,
                  fields=[m.PackedElementField(name="occupancy", offset=0, type=m.PackedElementFieldNumericType.Int8)],
                  data=decode_cells(grid["cells"]))


def _scene(m: Any, scene: dict[str, Any]) -> Any:
    stamp = _stamp(m, 0.0)
    entities = [m.SceneEntity(
        timestamp=stamp, frame_id=MAP_FRAME, id=f"resident/{p['id']}",
        cylinders=[m.CylinderPrimitive(pose=_pose(m, *p["position"], z=RESIDENT_HEIGHT / 2),
                                       size=m.Vector3(x=RESIDENT_DIAMETER, y=RESIDENT_DIAMETER, z=RESIDENT_HEIGHT),
                                       bottom_scale=1.0, top_scale=1.0, color=m.Color(r=0.3, g=0.5, b=0.9, a=1.0))],
        texts=[m.TextPrimitive(pose=_pose(m, *p["position"], z=RESIDENT_HEIGHT + 0.2), billboard=True,
                               font_size=14.0, scale_invariant=True, color=m.Color(r=1.0, g=1.0, b=1.0, a=1.0),
                               text=f"{p['name']} (seat {p['seat']})")])
        for p in scene.get("players", [])]
    for index, table in enumerate((scene.get("room") or {}).get("tables", [])):
        (cx, cy), (width, depth) = table["centre"], table["size"]
        entities.append(m.SceneEntity(
            timestamp=stamp, frame_id=MAP_FRAME, id=f"table/{index}",
            cubes=[m.CubePrimitive(pose=_pose(m, cx, cy, z=TABLE_HEIGHT / 2),
                                   size=m.Vector3(x=width, y=depth, z=TABLE_HEIGHT),
                                   color=m.Color(r=0.6, g=0.45, b=0.3, a=1.0))]))
    return m.SceneUpdate(entities=entities)


def camera_topics(camera: str) -> tuple[str, str]:
    """Camera ``camera``'s image and annotation topics (Foxglove's Image panel pairs them)."""
    return f"/cameras/{camera}/image", f"/cameras/{camera}/annotations"


WHITE, FOUND_COLOUR, LABEL_BACKGROUND = (1.0, 1.0, 1.0, 1.0), (0.1, 0.9, 0.3, 1.0), (0.0, 0.0, 0.0, 0.6)


def _annotations(m: Any, line: dict[str, Any], stamp: Any) -> Any:
    """What the reader found, drawn as Foxglove draws it on the image: each outline closed, each
    point a dot, each label at its shape's first corner, and the caption at the top left."""
    def colour(rgba: tuple[float, ...]) -> Any:
        return m.Color(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3])

    def text(x: float, y: float, said: str) -> Any:
        return m.TextAnnotation(timestamp=stamp, position=m.Point2(x=x, y=y), text=said, font_size=18.0,
                                text_color=colour(WHITE), background_color=colour(LABEL_BACKGROUND))

    shapes, texts = [], [text(8.0, 24.0, line.get("caption", ""))]
    for found in line.get("found", []):
        corners = [(float(x), float(y)) for x, y in found["points"]]
        outline = len(corners) >= 3
        shapes.append(m.PointsAnnotation(
            timestamp=stamp, type=m.PointsAnnotationType.LineLoop if outline else m.PointsAnnotationType.Points,
            points=[m.Point2(x=x, y=y) for x, y in corners], outline_color=colour(FOUND_COLOUR),
            thickness=3.0 if outline else 12.0))
        if found.get("label") and corners:
            texts.append(text(*corners[0], found["label"]))
    return m.ImageAnnotations(points=shapes, texts=texts)


def _frame_messages(m: Any, line: dict[str, Any]) -> Iterator[Message]:
    """A frame line: its image (when its JPEG is at hand) and what its reader found."""
    t, camera = line["t"], line["camera"]
    stamp = _stamp(m, t)
    image, annotations = camera_topics(camera)
    if line.get("jpeg") is not None:
        yield t, image, m.CompressedImage(timestamp=stamp, frame_id=f"{camera}_camera", data=line["jpeg"],
                                          format="jpeg")
    yield t, annotations, _annotations(m, line, stamp)


def _scene_messages(m: Any, scene: dict[str, Any]) -> Iterator[Message]:
    if scene.get("map") is not None:
        yield 0.0, "/map", _grid(m, scene["map"])
    yield 0.0, "/scene", _scene(m, scene)


class Converter:
    """Record lines → ``(t, topic, message)``; the transcript is formatted as it was live."""

    def __init__(self, formatter: EventFormatter | None = None) -> None:
        self.m = foxglove_sdk().messages
        self._transcript = TranscriptSink(None, formatter=formatter)  # type: ignore[arg-type] - only format()
        self._joints: list[str] = []  # from the scene, which comes first

    def __call__(self, line: dict[str, Any]) -> list[Message]:
        kind = line.get("record")
        if kind == SCENE:
            self._joints = line.get("arm_joints", [])
            return list(_scene_messages(self.m, line))
        if kind == POSE:
            return list(_base_messages(self.m, line))
        if kind == JOINTS:
            return joint_states(line, self._joints)
        if kind == FRAME:
            return list(_frame_messages(self.m, line))
        return self._event(line) if kind is None else []

    def _event(self, event: Event) -> list[Message]:
        t = event["t"]
        found: list[Message] = [(t, "/events", event)]
        if event["type"] == "behavior":
            found.append((t, "/decisions", decision(event)))
        line = self._transcript.format(event)
        if line:
            found.append((t, "/transcript", self.m.Log(timestamp=_stamp(self.m, t), level=self.m.LogLevel.Info,
                                                         message=line, name=event["type"])))
        return found


class Channels:
    """One channel per topic, made on its first message, all in one SDK context."""

    def __init__(self, context: Any) -> None:
        fox = foxglove_sdk()
        self._fox, self._context = fox, context
        self._typed = {"PoseInFrame": fox.channels.PoseInFrameChannel,
                       "FrameTransform": fox.channels.FrameTransformChannel,
                       "LaserScan": fox.channels.LaserScanChannel, "Grid": fox.channels.GridChannel,
                       "SceneUpdate": fox.channels.SceneUpdateChannel, "Log": fox.channels.LogChannel,
                       "CompressedImage": fox.channels.CompressedImageChannel,
                       "ImageAnnotations": fox.channels.ImageAnnotationsChannel}
        self._channels: dict[str, Any] = {}
        self.counts: Counter[str] = Counter()

    def _make(self, topic: str, message: Any) -> Any:
        if topic in JSON_SCHEMAS:
            return self._fox.Channel(topic, schema=JSON_SCHEMAS[topic], message_encoding="json", context=self._context)
        return self._typed[type(message).__name__](topic, context=self._context)

    def log(self, t: float, topic: str, message: Any) -> None:
        if topic not in self._channels:
            self._channels[topic] = self._make(topic, message)
        self._channels[topic].log(message, log_time=round(t * 1e9))
        self.counts[topic] += 1
