"""Printed paddles and the paddle reader, on printed sheets and on rendered frames of the room."""

from __future__ import annotations

import json
import subprocess
import sys

import cv2
import numpy as np
import pytest

from tangy_bt.errors import TangyError
from tangy_bt.roster import RosterEntry
from tangy_bt.sim.simulated_room import seat_positions
from tangy_plugins.activities.trivia.paddle_reader import PaddleReader
from tangy_plugins.activities.trivia.paddle_scenes import OUT_H, OUT_W, RoomCamera
from tangy_plugins.activities.trivia.paddles import MAX_PLAYERS, load_registry, make_paddles, markers_for

READABLE = 0.995  # a marker and its white margin all in view


@pytest.fixture(scope="module")
def printed(tmp_path_factory):
    folder = tmp_path_factory.mktemp("paddles")
    registry = make_paddles([RosterEntry("Ada", 3), RosterEntry("Bert", 7)], folder)
    return folder, registry


def test_every_player_gets_four_paddles_whose_markers_say_who_and_which_letter(printed):
    folder, registry = printed
    markers = load_registry(registry)
    assert markers == {0: ("Ada", "A"), 1: ("Ada", "B"), 2: ("Ada", "C"), 3: ("Ada", "D"),
                       4: ("Bert", "A"), 5: ("Bert", "B"), 6: ("Bert", "C"), 7: ("Bert", "D")}
    reader = PaddleReader(markers)
    sheet = cv2.imread(str(folder / "seat7-Bert-C.png"))
    assert sheet.shape == (2480, 1754, 3)  # A3 at 150 dpi
    assert reader.read(cv2.resize(sheet, (350, 496), interpolation=cv2.INTER_AREA)) == {"Bert": "C"}


def test_two_letters_up_at_once_give_no_answer_for_that_player(printed):
    folder, registry = printed
    reader = PaddleReader(load_registry(registry))
    a = cv2.resize(cv2.imread(str(folder / "seat3-Ada-A.png")), (300, 424))
    d = cv2.resize(cv2.imread(str(folder / "seat3-Ada-D.png")), (300, 424))
    b = cv2.resize(cv2.imread(str(folder / "seat7-Bert-B.png")), (300, 424))
    view = reader.view(np.hstack([a, d, b]))
    assert view.answers == {"Bert": "B"} and view.ambiguous == ("Ada",)


@pytest.mark.parametrize("image", [None, "photo", np.zeros((5, 5), np.uint8), np.zeros((720, 1280, 3), np.float32),
                                   np.full((720, 1280, 3), 255, np.uint8)])
def test_anything_that_is_not_a_frame_with_paddles_reads_as_nobody_answering(image):
    assert PaddleReader({0: ("Ada", "A")}).read(image) == {}


def test_more_players_than_the_marker_dictionary_holds_are_refused(tmp_path):
    with pytest.raises(TangyError, match=f"at most {MAX_PLAYERS} players"):
        make_paddles([RosterEntry(f"P{i}", i) for i in range(MAX_PLAYERS + 1)], tmp_path)


def test_a_file_that_is_not_a_registry_is_named(tmp_path):
    (tmp_path / "r.json").write_text(json.dumps({"cards": []}))
    with pytest.raises(TangyError, match="is not a paddle registry"):
        load_registry(tmp_path / "r.json")


@pytest.fixture(scope="module")
def rendered():
    """200 seeded frames of a full room (12 players, both table rows), about 70 % holding up."""
    camera = RoomCamera(seat_positions(12))
    rng = np.random.default_rng(11)
    reader = PaddleReader(markers_for([f"p{i + 1}" for i in range(12)]),
                          zones={f"p{i + 1}": camera.seat_zone(i) for i in range(12)})
    frames = []
    for _ in range(200):
        raised = {i: "ABCD"[int(rng.integers(4))] for i in range(12) if rng.random() < 0.7}
        frame, truth = camera.render(raised, rng)
        frames.append((frame, truth, reader.read(frame)))
    return frames


def test_rendered_frames_are_camera_frames_with_ground_truth(rendered):
    frame, truth, _ = rendered[0]
    assert frame.shape == (OUT_H, OUT_W, 3) and frame.dtype == np.uint8
    assert all(0.0 <= seen.visible <= 1.0 for seen in truth.values())
    covered = [seen for _, truth, _ in rendered for seen in truth.values() if seen.visible < READABLE]
    assert covered, "partial occlusion must happen in the rendered room"


def test_every_readable_paddle_is_read_and_nobody_is_ever_credited_a_wrong_answer(rendered):
    readable = read = wrong = 0
    for _, truth, got in rendered:
        for index, seen in truth.items():
            answer = got.get(f"p{index + 1}")
            wrong += answer is not None and answer != seen.letter
            if seen.visible >= READABLE:
                readable += 1
                read += answer == seen.letter
        wrong += sum(1 for p in got if int(p[1:]) - 1 not in truth)  # a paddle read that is not up
    assert readable > 1000 and read / readable >= 0.99 and wrong == 0


def test_a_paddle_seen_away_from_its_owners_seat_is_not_credited(printed):
    folder, registry = printed
    sheet = cv2.resize(cv2.imread(str(folder / "seat3-Ada-A.png")), (300, 424))
    frame = np.full((424, 900, 3), 255, np.uint8)
    frame[:, 600:] = sheet  # Ada's paddle, at the right; her seat is on the left
    reader = PaddleReader(load_registry(registry), zones={"Ada": (0, 300), "Bert": (600, 900)})
    view = reader.view(frame)
    assert view.answers == {} and view.misplaced == ("Ada",)


def test_the_read_command_says_who_holds_what_in_a_photo(printed, tmp_path):
    folder, registry = printed
    photo = np.hstack([cv2.resize(cv2.imread(str(folder / name)), (300, 424))
                       for name in ("seat3-Ada-B.png", "seat7-Bert-D.png")])
    cv2.imwrite(str(tmp_path / "photo.png"), photo)
    done = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "trivia", "paddles", "read", str(tmp_path / "photo.png"),
                           "--registry", str(registry), "--json"], capture_output=True, text=True, check=False)
    assert done.returncode == 0 and json.loads(done.stdout)["answers"] == {"Ada": "B", "Bert": "D"}
    (tmp_path / "broken.png").write_bytes(b"not an image")
    refused = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "trivia", "paddles", "read",
                              str(tmp_path / "broken.png"), "--registry", str(registry)],
                             capture_output=True, text=True, check=False)
    assert refused.returncode == 2 and "is not an image" in refused.stderr and "Traceback" not in refused.stderr
