"""A whole game with vision in the default room, exported as MCAP and read back with the
``mcap`` reader: the channels, their Foxglove schemas and message counts match the record,
timestamps are the game's clock and in order, and the decisions round-trip exactly."""

from __future__ import annotations

import json
from collections import Counter, defaultdict

import pytest

from tangy_bt.cli.main import main
from tangy_bt.events import TranscriptSink
from tangy_bt.sessions.archive import SessionArchive, read_record

mcap_reader = pytest.importorskip("mcap.reader")

SCHEMAS = {"/robot/pose": "foxglove.PoseInFrame", "/robot/estimate": "foxglove.PoseInFrame",
           "/tf": "foxglove.FrameTransform", "/laser": "foxglove.LaserScan", "/map": "foxglove.Grid",
           "/scene": "foxglove.SceneUpdate", "/transcript": "foxglove.Log", "/decisions": "tangy.Decision",
           "/events": "tangy.Event"}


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
    return read_record(kept.path), schemas, encodings, messages


def test_every_channel_has_its_foxglove_schema(exported):
    record, schemas, encodings, _ = exported
    assert record.header["settings"]["drivers"]["navigation"] == "planned"
    assert record.header["settings"]["room"] == "Default activity room"
    assert schemas == SCHEMAS
    assert {t: e for t, e in encodings.items() if e == "json"} == {"/decisions": "json", "/events": "json"}
    assert all(e == "protobuf" for t, e in encodings.items() if t not in ("/decisions", "/events"))


def test_message_counts_match_the_record(exported, registry):
    record, _, _, messages = exported
    counts = Counter(topic for topic, _, _ in messages)
    transcript = TranscriptSink(None, formatter=registry.activity("trivia").format_event)
    samples = len(record.poses)
    assert samples > 100
    assert counts == {"/events": len(record.events),
                      "/decisions": sum(e["type"] == "behavior" for e in record.events),
                      "/transcript": sum(bool(transcript.format(e)) for e in record.events),
                      "/robot/pose": samples, "/robot/estimate": samples, "/tf": samples,
                      "/laser": sum("scan" in p for p in record.poses),
                      "/map": 1, "/scene": 1}


def test_timestamps_are_the_game_clock_in_order(exported):
    record, _, _, messages = exported
    times = [log_time for _, log_time, _ in messages]
    assert times == sorted(times)
    by_topic = defaultdict(list)
    for topic, log_time, _ in messages:
        by_topic[topic].append(log_time)
    assert by_topic["/events"] == [round(e["t"] * 1e9) for e in record.events]
    assert by_topic["/robot/pose"] == [round(p["t"] * 1e9) for p in record.poses]
    assert times[-1] == round(record.events[-1]["t"] * 1e9)  # the end, hundreds of seconds in, not the wall clock


def test_the_decisions_round_trip_exactly(exported):
    record, _, _, messages = exported
    decisions = [json.loads(data) for topic, _, data in messages if topic == "/decisions"]
    assert decisions == [{"t": e["t"], "state": e["state"], "distribution": e["probabilities"], "chosen": e["name"],
                          "source": e["source"]} for e in record.events if e["type"] == "behavior"]
    assert [json.loads(data) for topic, _, data in messages if topic == "/events"] == record.events
