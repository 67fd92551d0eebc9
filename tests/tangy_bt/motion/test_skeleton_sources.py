"""Skeleton sources: the real BVH clips, our JSON and CSV formats, and bad input."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tangy_bt.errors import PluginError, TangyError
from tangy_bt.motion.bvh import read_bvh
from tangy_bt.motion.filtering import clean, fill_gaps
from tangy_bt.motion.skeleton import read_clip, write_csv, write_json
from tangy_plugins.sensors.skeleton_files import read_recording

MOCAP = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap"
# frames and frame time as the mocap README lists them
CLIPS = {"wave_hello": (839, 0.008342), "dab": (339, 0.0333333), "jumping": (654, 0.008342),
         "jumping_jacks": (125, 0.03333), "141_16": (299, 0.008333), "111_37": (324, 0.008333)}


@pytest.mark.parametrize("name", CLIPS)
def test_every_real_clip_parses_with_its_frames_and_frame_time(name):
    bvh = read_bvh(MOCAP / f"{name}.bvh")
    frames, frame_time = CLIPS[name]
    assert bvh.motion.shape[0] == frames
    assert bvh.frame_time == pytest.approx(frame_time)
    clip = read_clip(MOCAP / f"{name}.bvh")
    arm = np.linalg.norm(clip.positions["right_elbow"] - clip.positions["right_shoulder"], axis=1)
    assert np.ptp(arm) / arm.mean() < 1e-6, "bones keep their length through forward kinematics"


def test_a_wrong_header_frame_rate_can_be_overridden():
    assert read_clip(MOCAP / "141_16.bvh", fps=60).fps == 60


@pytest.mark.parametrize("writer, suffix", [(write_json, ".json"), (write_csv, ".csv")])
def test_our_formats_round_trip_with_gaps(tmp_path, writer, suffix):
    clip = read_clip(MOCAP / "111_37.bvh")
    clip.positions["left_wrist"][10:14] = np.nan
    path = tmp_path / f"clip{suffix}"
    writer(clip, path)
    back = read_clip(path)
    assert back.fps == pytest.approx(clip.fps, rel=1e-4)
    for joint, track in clip.positions.items():
        np.testing.assert_allclose(back.positions[joint], track, atol=1e-5)


def test_gaps_hold_the_last_seen_position_and_filtering_survives_them():
    track = np.array([[np.nan] * 3, [1.0, 2, 3], [np.nan] * 3, [4.0, 5, 6]])
    np.testing.assert_array_equal(fill_gaps(track, "left_wrist"), [[1, 2, 3], [1, 2, 3], [1, 2, 3], [4, 5, 6]])
    clip = read_clip(MOCAP / "111_37.bvh")
    clip.positions["right_wrist"][::3] = np.nan
    assert not any(np.isnan(v).any() for v in clean(clip).positions.values())


def test_a_joint_never_seen_is_named():
    clip = read_clip(MOCAP / "111_37.bvh")
    clip.positions["right_elbow"][:] = np.nan
    with pytest.raises(TangyError, match="never shows the right elbow"):
        clean(clip)


def test_bad_files_are_one_clear_error(tmp_path):
    broken = tmp_path / "broken.bvh"
    broken.write_text("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0\n")
    with pytest.raises(TangyError, match="not a readable BVH file"):
        read_clip(broken)
    csv = tmp_path / "short.csv"
    csv.write_text("t,hips_x\n0,1\n")
    with pytest.raises(TangyError, match="missing column"):
        read_clip(csv)


def test_the_registry_picks_a_reader_by_suffix(registry, tmp_path):
    assert registry.skeleton_reader(Path("a.BVH")) is read_recording
    with pytest.raises(PluginError, match=r"no skeleton source reads .xyz; readable: .*\.bvh,\.json,\.csv"):
        registry.skeleton_reader(tmp_path / "motion.xyz")


def test_a_camera_recording_becomes_a_clip_and_retargets(tmp_path):
    """Only with the optional camera extra (mediapipe 0.10.14, which ships its pose models)."""
    mediapipe_skeleton = pytest.importorskip("tangy_plugins.sensors.mediapipe_skeleton")
    pytest.importorskip("mediapipe")
    cv2 = pytest.importorskip("cv2")
    skimage_data = pytest.importorskip("skimage.data")

    person = cv2.cvtColor(skimage_data.astronaut(), cv2.COLOR_RGB2BGR)  # a real photo of a person
    video = tmp_path / "teacher.avi"
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 10, (person.shape[1], person.shape[0]))
    for _ in range(8):
        writer.write(person)
    writer.release()
    clip = mediapipe_skeleton.read_video(video)
    assert clip.frames == 8 and clip.fps == pytest.approx(10)
    for joint in ("hips", "neck", "left_shoulder", "right_shoulder", "right_elbow"):
        assert (~np.isnan(clip.positions[joint]).any(axis=1)).sum() >= 6, joint
    width = np.nanmedian(np.linalg.norm(clip.positions["left_shoulder"] - clip.positions["right_shoulder"], axis=1))
    assert 0.2 < width < 0.5, "world landmarks are metres: shoulders about a third of a metre apart"
    # the photo is a bust: the left hand is out of the picture, so it is a gap, and learning says so
    assert np.isnan(clip.positions["left_wrist"]).all()
    with pytest.raises(TangyError, match="never shows the left"):
        clean(clip)
