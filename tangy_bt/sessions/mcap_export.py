"""A kept session as an MCAP file with Foxglove's standard schemas, so Foxglove and Lichtblick
open it with no plugin (``tangy sessions export ID --mcap FILE``).

Written with ``foxglove-sdk`` rather than the bare ``mcap`` writer: the SDK ships Foxglove's
schemas as typed messages (``foxglove.messages``) and encodes them, where the ``mcap`` package
would leave us hand-writing and maintaining every schema; the same SDK serves the live
WebSocket too. It is 50 MB of compiled code a game does not need, so it is the ``logs`` extra
(``pip install 'tangy-bt[logs]'``); only exporting asks for it.

Topics (every timestamp is the game's clock, the events' ``t``, in nanoseconds from 0):

=====================  ======================  =============================================
``/robot/pose``        ``PoseInFrame``         where the base really is (``map`` frame)
``/robot/estimate``    ``PoseInFrame``         where the particle filter believes it is
``/tf``                ``FrameTransform``      ``map`` → ``base_link`` (the true pose)
``/laser``             ``LaserScan``           the base laser, in ``base_link``
``/map``               ``Grid``                the room's occupancy grid, once, at 0
``/scene``             ``SceneUpdate``         the residents and tables, once, at 0
``/transcript``        ``Log``                 each transcript line, as ``tangy sessions show``
``/decisions``         JSON                    each behavior started: state, distribution,
                                               chosen, source
``/events``            JSON                    every event exactly as recorded
=====================  ======================  =============================================

Pose, laser and map come only from a game in a room with navigation (``--room``). Not
exported, because the record does not hold them: camera frames and what the card and paddle
readers found in them (``CompressedImage``, ``ImageAnnotations``), and the arms' joint states
(a ``behavior`` event names its gesture, not the trajectory played).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from tangy_bt.errors import TangyError
from tangy_bt.events import Event, EventFormatter, TranscriptSink
from tangy_bt.sessions.archive import SessionRecord
from tangy_bt.sessions.record import decode_cells, decode_ranges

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

Message = tuple[float, str, Any]  # game time, topic, message


def _foxglove() -> Any:
    try:
        import foxglove
    except ImportError:
        raise TangyError("exporting MCAP needs foxglove-sdk: pip install 'tangy-bt[logs]'") from None
    return foxglove


def decision(event: Event) -> dict[str, Any]:
    """A ``behavior`` event as a ``/decisions`` message."""
    return {"t": event["t"], "state": event.get("state", {}), "distribution": event.get("probabilities"),
            "chosen": event["name"], "source": event.get("source", "")}


def _stamp(m: Any, t: float) -> Any:
    nanoseconds = round(t * 1e9)
    return m.Timestamp(sec=nanoseconds // 1_000_000_000, nsec=nanoseconds % 1_000_000_000)


def _pose(m: Any, x: float, y: float, heading: float = 0.0, z: float = 0.0) -> Any:
    return m.Pose(position=m.Vector3(x=x, y=y, z=z),
                  orientation=m.Quaternion(x=0.0, y=0.0, z=math.sin(heading / 2), w=math.cos(heading / 2)))


def _base_messages(m: Any, poses: list[dict[str, Any]]) -> Iterator[Message]:
    for sample in poses:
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


def _scene_messages(m: Any, scene: dict[str, Any] | None) -> Iterator[Message]:
    if scene is None:
        return
    if scene.get("map") is not None:
        yield 0.0, "/map", _grid(m, scene["map"])
    yield 0.0, "/scene", _scene(m, scene)


def _event_messages(m: Any, events: list[Event], formatter: EventFormatter | None) -> Iterator[Message]:
    transcript = TranscriptSink(None, formatter=formatter)  # type: ignore[arg-type] - only format() is used
    for event in events:
        t = event["t"]
        yield t, "/events", event
        if event["type"] == "behavior":
            yield t, "/decisions", decision(event)
        line = transcript.format(event)
        if line:
            yield t, "/transcript", m.Log(timestamp=_stamp(m, t), level=m.LogLevel.Info, message=line,
                                          name=event["type"])


def messages(record: SessionRecord, formatter: EventFormatter | None = None) -> list[Message]:
    """Every message of the export, in game-time order (the sort is stable: same-time messages
    keep the order they happened in)."""
    m = _foxglove().messages
    found = [*_scene_messages(m, record.scene), *_base_messages(m, record.poses),
             *_event_messages(m, record.events, formatter)]
    return sorted(found, key=lambda message: message[0])


def _channel_factory(fox: Any, context: Any) -> Callable[[str, Any], Any]:
    typed = {"PoseInFrame": fox.channels.PoseInFrameChannel, "FrameTransform": fox.channels.FrameTransformChannel,
             "LaserScan": fox.channels.LaserScanChannel, "Grid": fox.channels.GridChannel,
             "SceneUpdate": fox.channels.SceneUpdateChannel, "Log": fox.channels.LogChannel}
    json_schemas = {"/decisions": DECISION_SCHEMA, "/events": EVENT_SCHEMA}

    def make(topic: str, message: Any) -> Any:
        if topic in json_schemas:
            return fox.Channel(topic, schema=json_schemas[topic], message_encoding="json", context=context)
        return typed[type(message).__name__](topic, context=context)

    return make


def export(record: SessionRecord, path: Path, formatter: EventFormatter | None = None) -> Counter[str]:
    """Write ``record`` to ``path`` (replacing it); returns the messages written per topic."""
    fox = _foxglove()
    found = messages(record, formatter)
    context = fox.Context()  # channels of their own: nothing leaks into a live server's global context
    make = _channel_factory(fox, context)
    channels: dict[str, Any] = {}
    counts: Counter[str] = Counter()
    try:
        out = open(path, "wb")  # noqa: SIM115 - handed to the writer, closed below
    except OSError as exc:
        raise TangyError(f"cannot write {path}: {exc.strerror}") from None
    with out:
        writer = fox.open_mcap(out, context=context)
        for t, topic, message in found:
            if topic not in channels:
                channels[topic] = make(topic, message)
            channels[topic].log(message, log_time=round(t * 1e9))
            counts[topic] += 1
        writer.close()
    return counts
