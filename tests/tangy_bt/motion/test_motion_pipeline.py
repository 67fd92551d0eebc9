"""Retargeting, collision repair and smoothing: the invariants hold at every control step."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.motion.body import Body
from tangy_bt.motion.collision import nearest_free
from tangy_bt.motion.fit_length import MIN_AMPLITUDE, duration, fit
from tangy_bt.motion.learn import gesture_trajectory, learn_gesture, retargeted_poses
from tangy_bt.motion.retarget import retarget
from tangy_bt.motion.skeleton import JOINTS, SkeletonClip, read_clip
from tangy_bt.motion.time_parameterisation import JointTrajectory, time_parameterise
from tangy_plugins.activities.bingo.behaviors import CELEBRATE, GIGGLE, POINT_TO_TABLET, WAVE

MOCAP = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap"
CLIPS = sorted(MOCAP.glob("*.bvh"))
LIMIT = math.radians(15.0)


@pytest.fixture(scope="module")
def body():
    b = Body()
    yield b
    b.close()


def assert_safe(trajectory: JointTrajectory, body: Body) -> None:
    """Checked independently of the planner: finite-difference speed, limits, collisions."""
    q = trajectory.positions
    assert np.all(np.abs(np.diff(q, axis=0)) / trajectory.dt <= LIMIT + 1e-9)
    assert np.all(q >= body.arm_lower - 1e-9) and np.all(q <= body.arm_upper + 1e-9)
    assert not any(body.collides(pose) for pose in q)
    assert np.allclose(q[0], 0) and np.allclose(q[-1], 0), "starts and ends at rest"


def robot_skeleton(body: Body, q: np.ndarray) -> dict[str, np.ndarray]:
    body.set_arms(q)
    pos = {"hips": np.array([0, 0.45, 0.0]), "neck": np.array([0, 1.05, 0.0])}
    for side in ("left", "right"):
        pos[f"{side}_shoulder"] = body.link_position(f"{side}_upper_arm")
        pos[f"{side}_elbow"] = body.link_position(f"{side}_forearm")
        pos[f"{side}_wrist"] = body.point_on_link(f"{side}_forearm", (0, -0.27, 0))
    return pos


def test_retargeting_the_robots_own_pose_gives_the_same_arm_positions(body):
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = rng.uniform(body.arm_lower, body.arm_upper)
        q[[3, 7]] = rng.uniform(0.3, 2.4, size=2)
        wanted = robot_skeleton(body, q)
        got = robot_skeleton(body, retarget(SkeletonClip(30, {k: v[None] for k, v in wanted.items()}))[0])
        for joint in ("left_elbow", "left_wrist", "right_elbow", "right_wrist"):
            assert np.linalg.norm(got[joint] - wanted[joint]) < 1e-3


@pytest.mark.parametrize("scale", [0.55, 1.0, 1.6, 40.0])
def test_a_short_or_tall_demonstrator_gives_the_same_gesture(scale):
    clip = read_clip(MOCAP / "111_37.bvh")
    np.testing.assert_allclose(retarget(clip.scaled(scale)), retarget(clip), atol=1e-9)


@pytest.mark.parametrize("clip_path", CLIPS, ids=[c.stem for c in CLIPS])
def test_every_captured_clip_becomes_a_safe_gesture_within_its_length_bound(clip_path, body):
    clip = read_clip(clip_path, fps=60 if clip_path.stem == "141_16" else None)
    learned = learn_gesture(clip, clip_path.stem, body=body)
    assert_safe(learned.trajectory, body)
    shown = clip.frames / clip.fps
    assert abs(learned.demonstrated_seconds - shown) < 0.1
    assert 3.0 < learned.trajectory.duration <= max(10.0, 2 * learned.demonstrated_seconds)
    assert learned.gesture.keyframes and 0.0 < learned.fitted.scale <= 1.0
    assert 0.0 < learned.fitted.mean_error <= learned.fitted.worst_error


def test_asking_for_longer_keeps_more_of_the_demonstration(body):
    clip = read_clip(MOCAP / "wave_hello.bvh")
    default = learn_gesture(clip, "wave", body=body)
    longer = learn_gesture(clip, "wave", body=body, max_seconds=40)
    assert default.budget_seconds == pytest.approx(2 * default.demonstrated_seconds)
    assert 14.0 < longer.trajectory.duration <= 40.0
    assert longer.fitted.mean_error < default.fitted.mean_error
    assert len(longer.gesture.keyframes) > len(default.gesture.keyframes) or longer.fitted.scale > default.fitted.scale
    assert_safe(longer.trajectory, body)


def test_a_gesture_that_fits_is_kept_whole_and_one_that_does_not_loses_poses_before_size():
    """Elbow swings of 20 degrees: two fit in 10 s whole; thirty do not, and poses go first."""
    swing = np.radians([20.0, 0.0])
    few = np.zeros((4, 8))
    few[:, 3] = np.tile(swing, 2)
    whole = fit(few, 10.0)
    assert whole.scale == 1.0 and whole.mean_error == pytest.approx(0.0, abs=1e-9)
    many = np.zeros((61, 8))
    many[:, 3] = np.tile(swing, 31)[:61]
    shortened = fit(many, 10.0)
    assert len(shortened.indices) < 61 and shortened.scale >= MIN_AMPLITUDE
    assert duration(np.vstack([np.zeros(8), shortened.scale * many[list(shortened.indices)], np.zeros(8)])) <= 10.0


def test_the_wave_clip_resembles_its_description(body):
    """mocap/README.md: T-pose to 3 s; then the right upper arm forward and out, elbow bent
    80-100 degrees, the hand waving side to side; then both arms down at the sides."""
    clip = read_clip(MOCAP / "wave_hello.bvh")
    deg = {name: i for i, name in enumerate(ARM_JOINTS)}

    def window(start, end):
        return np.degrees(retargeted_poses(clip, body, start=start, end=end))

    t_pose, wave, rest = window(0.5, 2.8), window(3.5, 4.7), window(5.5, 7.0)
    assert t_pose[:, deg["left_shoulder_roll"]].mean() > 55 and t_pose[:, deg["right_shoulder_roll"]].mean() > 55
    assert 75 <= wave[:, deg["right_elbow"]].mean() <= 105
    assert wave[:, deg["right_shoulder_pitch"]].mean() > 20
    yaw = wave[:, deg["right_shoulder_yaw"]]
    assert np.ptp(yaw) > 20 and np.sum(np.diff(np.sign(np.diff(yaw))) != 0) >= 2, "the forearm swings"
    assert wave[:, deg["left_elbow"]].mean() < 35
    for joint in ("left_shoulder_roll", "right_shoulder_roll", "left_elbow", "right_elbow"):
        assert rest[:, deg[joint]].mean() < 30, joint


@pytest.mark.parametrize("gesture", [WAVE, POINT_TO_TABLET, GIGGLE, CELEBRATE], ids=lambda g: g.name)
def test_the_default_gestures_are_safe(gesture, body):
    assert_safe(gesture_trajectory(gesture, body), body)


def test_a_colliding_pose_is_replaced_by_a_free_one_close_to_it(body):
    crossed = np.array([1.5, -0.35, -1.0, 1.8, 1.5, -0.35, -1.0, 1.8])
    assert body.collides(crossed)
    fixed = nearest_free(body, crossed, np.zeros(8))
    assert not body.collides(fixed)
    assert np.max(np.abs(fixed - crossed)) < 1.0


point = st.tuples(*[st.floats(-2.0, 2.0, allow_nan=False)] * 3)


@st.composite
def adversarial_clips(draw):
    """Random skeletons: joints anywhere (arms through the torso), NaN gaps, teleporting wrists."""
    frames = draw(st.integers(4, 16))
    positions = {}
    for joint in JOINTS:
        track = np.array([draw(point) for _ in range(frames)], dtype=float)
        if joint in ("hips", "neck"):
            track = np.array([[0, 0.0, 0], [0, 1.0, 0]][joint == "neck"]) + 0.05 * track
        if joint.endswith("shoulder"):
            track = np.array([0.2 if joint.startswith("left") else -0.2, 0.9, 0]) + 0.05 * track
        holes = draw(st.lists(st.integers(0, frames - 1), max_size=frames // 2))
        track[holes] = np.nan
        track[draw(st.integers(0, frames - 1))] = np.array(draw(point))  # at least one seen
        positions[joint] = track
    return SkeletonClip(draw(st.sampled_from([10.0, 30.0, 120.0])), positions)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(adversarial_clips())
def test_random_and_adversarial_skeletons_keep_the_invariants(body, clip):
    learned = learn_gesture(clip, "random", body=body)
    assert_safe(learned.trajectory, body)
    assert learned.trajectory.duration <= learned.budget_seconds


def test_a_move_ruckig_refuses_phase_synchronised_is_still_planned(body):
    """Two key poses from a minute of waving (wave_hello tiled): ruckig 0.19 raises "error in
    step 1" on them exactly as they are; the gesture must still be learned, not a ruckig dump."""
    start = [0.041015237421866746, 0.5846852994181004, 0.0, 0.06213372137099813, -0.04537856055185257,
             0.635299847725936, -0.12164944886400476, 0.11292280260403312]
    end = [-0.008726646259971648, 0.5375614096142535, 0.0, 0.05585053606381855, 0.08691739674931762,
           0.5797983775125163, -0.10471975511965978, 0.15027284859671178]
    trajectory = time_parameterise([np.array(start), np.array(end)], body)
    assert np.allclose(trajectory.positions[0], start) and np.allclose(trajectory.positions[-1], end, atol=1e-8)
