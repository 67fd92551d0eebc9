"""A game with vision keeps each frame its readers used as a JPEG beside its record, with what
the reader found; the frames go when the session goes (deleted, or forgotten by retention)."""

from __future__ import annotations

import json
from datetime import UTC, datetime, timedelta

import cv2
import numpy as np
import pytest

from tangy_bt.camera import CameraView, Found
from tangy_bt.cli.main import main
from tangy_bt.sessions.archive import SessionArchive, read_record
from tangy_bt.sessions.camera_frames import frames_folder, with_jpeg
from tangy_bt.sessions.record import SessionHeader, SessionRecorder
from tangy_plugins.activities.bingo.numbers import label

NOW = datetime(2026, 12, 15, 3, 0, tzinfo=UTC)


@pytest.fixture(scope="module")
def bingo_with_vision(tmp_path_factory):
    facility = tmp_path_factory.mktemp("vision") / "facility"
    assert main(["run", "bingo", "--vision", "--seed", "4", "--quiet", "--facility", str(facility)]) == 0
    [kept] = SessionArchive(facility).summaries()
    return read_record(kept.path), kept.path


def test_every_frame_line_names_its_jpeg_and_the_folder_holds_nothing_else(bingo_with_vision):
    record, path = bingo_with_vision
    assert record.frames_folder == frames_folder(path) == path.with_name(path.stem + ".frames")
    assert {f["camera"] for f in record.frames} == {"user_view", "help_requests"}
    assert sorted(p.name for p in record.frames_folder.iterdir()) == sorted(f["file"] for f in record.frames)
    times = [f["t"] for f in record.frames]
    assert times == sorted(times) and times[-1] <= record.events[-1]["t"]
    card = next(f for f in record.frames if f["camera"] == "user_view")
    image = cv2.imread(str(record.frames_folder / card["file"]))
    assert image.shape == (card["height"], card["width"], 3)


def test_each_card_the_game_saw_is_on_its_frame_with_the_cells_the_reader_found(bingo_with_vision):
    """What the game acted on (its ``card`` events) is what the kept frame at that moment shows:
    the card's outline labelled with its state, each wrongly marked and each missing cell outlined
    and named."""
    record, _ = bingo_with_vision
    cards = [f for f in record.frames if f["camera"] == "user_view"]
    names = {p["id"]: p["name"] for p in record.scene["players"]}
    seen = [e for e in record.events if e["type"] == "card"]
    assert len(seen) >= 3
    for event in seen:
        frame = [f for f in cards if f["t"] <= event["t"]][-1]
        outline, *cells = frame["found"]
        assert outline["label"] == f"{names[event['user']]}'s card: {event['state'].replace('_', ' ')}"
        assert len(outline["points"]) == 4
        for kind, said in (("wrong", "marked, not called"), ("missing", "called, not marked")):
            assert sorted(c["label"].split()[0] for c in cells if c["label"].endswith(said)) == sorted(event[kind])
        assert all(len(c["points"]) == 4 for c in cells)
    marked = [c["label"] for f in cards for c in f["found"][1:]]
    assert any(m in {label(n) for n in range(1, 76)} for m in marked)  # a cell read as marked, by its number


class Camera:
    """A camera driver whose view changes when told."""

    def __init__(self) -> None:
        self.camera_view: CameraView | None = None

    def show(self, shade: int, caption: str) -> None:
        image = np.full((48, 64, 3), shade, np.uint8)
        self.camera_view = CameraView("Test camera", image, caption, (Found(((1.0, 2.0),), "here"),))


class Clock:
    def __init__(self) -> None:
        self.t = 0.0

    def now(self) -> float:
        return self.t


def keep_with_frames(facility, *, days_ago: float, short_id: str) -> SessionHeader:
    """A kept session whose camera showed two frames (the second one twice: kept once)."""
    folder = facility / "sessions"
    folder.mkdir(parents=True, exist_ok=True)
    header = SessionHeader(kind="game", activity="bingo", who="Ann", seed=0, started=NOW - timedelta(days=days_ago),
                           short_id=short_id)
    path = folder / f"{header.id}.jsonl"
    recorder, camera, clock = SessionRecorder(path, header), Camera(), Clock()
    keeper = recorder.frame_keeper({"eye": camera}, clock)
    recorder({"t": 0.0, "type": "behavior", "behavior": "greet"})
    camera.show(40, "dark")
    keeper(None)
    clock.t, _ = 1.5, camera.show(200, "bright")
    keeper(None)
    keeper(None)
    recorder.close()
    return header


def test_a_new_view_is_kept_once_at_the_game_time_it_was_seen(tmp_path):
    header = keep_with_frames(tmp_path, days_ago=0, short_id="aaa111")
    record = SessionArchive(tmp_path).read(header.id)
    assert [(f["t"], f["caption"], f["found"]) for f in record.frames] == [
        (0.0, "dark", [{"points": [[1.0, 2.0]], "label": "here"}]),
        (1.5, "bright", [{"points": [[1.0, 2.0]], "label": "here"}])]
    bright = cv2.imdecode(np.frombuffer(with_jpeg(record.frames[1], record.frames_folder)["jpeg"], np.uint8),
                          cv2.IMREAD_UNCHANGED)
    assert bright.shape == (48, 64, 3) and abs(int(bright.mean()) - 200) <= 2


def test_a_frame_named_outside_its_folder_is_not_read(tmp_path):
    header = keep_with_frames(tmp_path, days_ago=0, short_id="aaa111")
    record = SessionArchive(tmp_path).read(header.id)
    (tmp_path / "sessions" / "secret.jpg").write_bytes(b"not yours")
    assert "jpeg" not in with_jpeg({**record.frames[0], "file": "../secret.jpg"}, record.frames_folder)


def test_deleting_a_session_deletes_its_frames(tmp_path):
    header = keep_with_frames(tmp_path, days_ago=0, short_id="aaa111")
    archive = SessionArchive(tmp_path)
    frames = frames_folder(archive.find(header.id).path)
    assert len(list(frames.iterdir())) == 2
    archive.delete(header.id)
    assert not frames.exists() and list((tmp_path / "sessions").iterdir()) == []


def test_retention_forgets_a_sessions_frames_with_it(tmp_path):
    old = keep_with_frames(tmp_path, days_ago=30, short_id="old111")
    new = keep_with_frames(tmp_path, days_ago=1, short_id="new111")
    SessionArchive(tmp_path).prune(keep_days=20, now=NOW)
    assert sorted(p.name for p in (tmp_path / "sessions").iterdir()) == [f"{new.id}.frames", f"{new.id}.jsonl"]
    assert old.id not in json.dumps([p.name for p in (tmp_path / "sessions").iterdir()])


def test_a_session_that_cannot_be_kept_still_hands_its_frames_to_whoever_watches():
    seen = []
    header = SessionHeader(kind="game", activity="bingo", who="Ann", seed=0, started=NOW, short_id="zzz999")
    recorder, camera, clock = SessionRecorder(None, header, [seen.append]), Camera(), Clock()
    keeper = recorder.frame_keeper({"eye": camera}, clock)
    camera.show(90, "grey")
    keeper(None)
    recorder.close()
    [frame] = [line for line in seen if line.get("record") == "frame"]
    assert frame["jpeg"][:2] == b"\xff\xd8" and frame["caption"] == "grey"


def test_a_frame_that_cannot_be_written_or_encoded_does_not_stop_the_game(tmp_path):
    header = SessionHeader(kind="game", activity="bingo", who="Ann", seed=0, started=NOW, short_id="full00")
    path = tmp_path / f"{header.id}.jsonl"
    frames_folder(path).write_text("a file where the frames folder would be")  # mkdir fails as on a full disk
    recorder, camera, clock = SessionRecorder(path, header), Camera(), Clock()
    keeper = recorder.frame_keeper({"eye": camera}, clock)
    recorder({"t": 0.0, "type": "behavior", "behavior": "greet"})
    camera.show(90, "grey")
    keeper(None)
    camera.camera_view = CameraView("Test camera", "not an image", "broken")
    keeper(None)
    recorder.close()
    record = read_record(path)
    assert [(f["caption"], f["file"]) for f in record.frames] == [("grey", None)]
    assert "jpeg" not in with_jpeg(record.frames[0], record.frames_folder)
