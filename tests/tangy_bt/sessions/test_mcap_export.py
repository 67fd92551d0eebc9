"""A whole game with vision in the default room, exported as MCAP and read back with the
``mcap`` reader: the channels, their Foxglove schemas and message counts match the record,
timestamps are the game's clock and in order, the decisions round-trip exactly, and the camera
frames are images OpenCV decodes with what the readers found annotated on them."""

from __future__ import annotations

import json
from collections import Counter, defaultdict

import cv2
import numpy as np
import pytest

from tangy_bt.cli.main import main
from tangy_bt.events import TranscriptSink
from tangy_bt.sessions.archive import SessionArchive, read_record

mcap_reader = pytest.importorskip("mcap.reader")
protobuf_decoder = pytest.importorskip("mcap_protobuf.decoder")

SCHEMAS = {"/robot/pose": "foxglove.PoseInFrame", "/robot/estimate": "foxglove.PoseInFrame",
           "/tf": "foxglove.FrameTransform", "/laser": "foxglove.LaserScan", "/map": "foxglove.Grid",
           "/scene": "foxglove.SceneUpdate", "/transcript": "foxglove.Log", "/decisions": "tangy.Decision",
           "/events": "tangy.Event", "/joint_states": "sensor_msgs/JointState",
           **{f"/cameras/{camera}/{kind}": f"foxglove.{schema}" for camera in ("paddles", "help_requests")
              for kind, schema in (("image", "CompressedImage"), ("annotations", "ImageAnnotations"))}}
JSON_TOPICS = ("/decisions", "/events", "/joint_states")


@pytest.fixture(scope="module")
def exported(tmp_path_factory, registry):
    folder = tmp_path_factory.mktemp("mcap")
    facility, mcap = folder / "facility", folder / "game.mcap"
    assert main(["run", "trivia", "--vision", "--room", "default", "--seed", "1", "--quiet",
                 "--facility", str(facility)]) == 0
    [kept] = SessionArchive(facility).summaries()
    assert main(["sessions", "export", kept.id[-6:], "--mcap", str(mcap), "--facility", str(facility)]) == 0
    with open(mcap, "rb") as file:
        reader = mcap_reader.make_reader(file)
        summary = reader.get_summary()
        schemas = {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()}
        encodings = {c.topic: c.message_encoding for c in summary.channels.values()}
        messages = [(channel.topic, message.log_time, message.data)
                    for _, channel, message in reader.iter_messages(log_time_order=False)]
    with open(mcap, "rb") as file:
        reader = mcap_reader.make_reader(file, decoder_factories=[protobuf_decoder.DecoderFactory()])
        cameras = [(channel.topic, message.log_time, decoded) for _, channel, message, decoded
                   in reader.iter_decoded_messages(topics=[t for t in SCHEMAS if t.startswith("/cameras/")])]
    return read_record(kept.path), schemas, encodings, messages, cameras


def test_every_channel_has_its_foxglove_schema(exported):
    record, schemas, encodings, _, _ = exported
    assert record.header["settings"]["drivers"]["navigation"] == "planned"
    assert record.header["settings"]["room"] == "Default activity room"
    assert schemas == SCHEMAS
    assert {t for t, e in encodings.items() if e == "json"} == set(JSON_TOPICS)
    assert all(e == "protobuf" for t, e in encodings.items() if t not in JSON_TOPICS)


def test_message_counts_match_the_record(exported, registry):
    record, _, _, messages, _ = exported
    counts = Counter(topic for topic, _, _ in messages)
    transcript = TranscriptSink(None, formatter=registry.activity("trivia").format_event)
    samples = len(record.poses)
    assert samples > 100
    assert counts == {"/events": len(record.events),
                      "/decisions": sum(e["type"] == "behavior" for e in record.events),
                      "/transcript": sum(bool(transcript.format(e)) for e in record.events),
                      "/robot/pose": samples, "/robot/estimate": samples, "/tf": samples,
                      "/laser": sum("scan" in p for p in record.poses),
                      "/map": 1, "/scene": 1, "/joint_states": sum(len(j["positions"]) + 1 for j in record.joints),
                      **{f"/cameras/{camera}/{kind}": n for camera, n in Counter(f["camera"] for f in record.frames).items()
                         for kind in ("image", "annotations")}}
    assert len(record.frames) > 20  # the room camera at each question, the help camera at each request
    assert len(record.joints) > 10  # a gesture per question at least


def test_timestamps_are_the_game_clock_in_order(exported):
    record, _, _, messages, _ = exported
    times = [log_time for _, log_time, _ in messages]
    assert times == sorted(times)
    by_topic = defaultdict(list)
    for topic, log_time, _ in messages:
        by_topic[topic].append(log_time)
    assert by_topic["/events"] == [round(e["t"] * 1e9) for e in record.events]
    assert by_topic["/robot/pose"] == [round(p["t"] * 1e9) for p in record.poses]
    assert times[-1] == round(record.events[-1]["t"] * 1e9)  # the end, hundreds of seconds in, not the wall clock
    for camera in ("paddles", "help_requests"):
        expected = [round(f["t"] * 1e9) for f in record.frames if f["camera"] == camera]
        assert by_topic[f"/cameras/{camera}/image"] == by_topic[f"/cameras/{camera}/annotations"] == expected


def test_the_decisions_round_trip_exactly(exported):
    record, _, _, messages, _ = exported
    decisions = [json.loads(data) for topic, _, data in messages if topic == "/decisions"]
    assert decisions == [{"t": e["t"], "state": e["state"], "distribution": e["probabilities"], "chosen": e["name"],
                          "source": e["source"]} for e in record.events if e["type"] == "behavior"]
    assert [json.loads(data) for topic, _, data in messages if topic == "/events"] == record.events


def test_the_arms_joint_states_round_trip_with_their_names(exported):
    record, _, _, messages, _ = exported
    states = [(log_time, json.loads(data)) for topic, log_time, data in messages if topic == "/joint_states"]
    names = record.scene["arm_joints"]
    assert len(names) == 8 and all(len(s["position"]) == 8 and s["name"] == names for _, s in states)
    expected = [(round(j["t"] + i * j["dt"], 6), row) for j in record.joints for i, row in enumerate(j["positions"])]
    expected += [(j["end"], j["after"]) for j in record.joints]
    assert sorted((log_time, s["position"]) for log_time, s in states) == sorted(
        (round(t * 1e9), position) for t, position in expected)
    first = record.joints[0]
    assert states[0][1]["header"]["stamp"] == {"sec": int(first["t"]), "nsec": round(first["t"] * 1e9) % 1_000_000_000}
    assert max(abs(v) for _, s in states for v in s["position"]) > 0.5  # the arms really moved (radians)


def _by_camera(cameras, kind):
    found = defaultdict(list)
    for topic, _, decoded in cameras:
        _, _, camera, what = topic.split("/")
        if what == kind:
            found[camera].append(decoded)
    return found


def test_every_frame_kept_is_an_image_opencv_decodes_at_its_recorded_size(exported):
    record, _, _, _, cameras = exported
    images = _by_camera(cameras, "image")
    for camera, frames in images.items():
        lines = [f for f in record.frames if f["camera"] == camera]
        assert [i.frame_id for i in frames] == [f"{camera}_camera"] * len(lines)
        assert {i.format for i in frames} == {"jpeg"}
        for line, image in zip(lines[:: max(1, len(lines) // 5)], frames[:: max(1, len(lines) // 5)]):
            pixels = cv2.imdecode(np.frombuffer(image.data, np.uint8), cv2.IMREAD_UNCHANGED)
            assert pixels.shape[:2] == (line["height"], line["width"])
            assert image.data == (record.frames_folder / line["file"]).read_bytes()
    assert images["paddles"][0].timestamp.ToNanoseconds() == round(
        next(f["t"] for f in record.frames if f["camera"] == "paddles") * 1e9)


def test_the_annotations_carry_what_the_readers_found(exported):
    """Each paddle read is its marker's four corners labelled with who showed which letter; each
    help request its triangle; every frame carries its reader's caption."""
    record, _, _, _, cameras = exported
    annotations = _by_camera(cameras, "annotations")
    answered = 0
    for camera in ("paddles", "help_requests"):
        lines = [f for f in record.frames if f["camera"] == camera]
        assert len(annotations[camera]) == len(lines)
        for line, drawn in zip(lines, annotations[camera]):
            assert [t.text for t in drawn.texts] == [line["caption"], *(f["label"] for f in line["found"])]
            assert [[[p.x, p.y] for p in shape.points] for shape in drawn.points] == [f["points"] for f in line["found"]]
            answered += camera == "paddles" and bool(line["found"])
    assert answered > 5
    paddle = next(f for f in record.frames if f["camera"] == "paddles" and f["found"])
    names = {p["id"]: p["name"] for p in record.scene["players"]}
    said = [f["label"] for f in paddle["found"]]
    assert all(len(f["points"]) == 4 for f in paddle["found"])  # a marker's corners
    assert paddle["caption"] == "Paddles up: " + ", ".join(said)
    assert {label.rsplit(" ", 1)[0] for label in said} <= set(names.values())
    assert {label.rsplit(" ", 1)[1] for label in said} <= {"A", "B", "C", "D"}
    helped = [f for f in record.frames if f["camera"] == "help_requests" and f["found"]]
    assert helped and all(len(f["points"]) == 1 for line in helped for f in line["found"])
