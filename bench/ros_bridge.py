"""Tangy over the rosbridge protocol on loopback, against the test robot
(``tangy_bt/ros/fake_robot.py``: a websockets rosbridge server with the simulated room
behind it), through the real client (roslibpy 2.1, asyncio transport):

- per command: goal sent → result heard → the executor no longer busy (the behavior can end), for
  a goal the robot finishes at once (rosbridge has no "accepted" message: a goal's first word is
  its feedback, here after the test robot's first 10 Hz base step);
  a service round trip (``/rosapi/get_time``) and a published message reaching the robot;
- sensors: messages per second the client takes in from a flood of poses while camera images
  (``sensor_msgs/CompressedImage``, a 640×480 JPEG) arrive at 10 Hz, taken as the card and
  paddle readers take them (:class:`tangy_bt.ros.images.CameraFrames`, each new image decoded
  once, on the tick); and what one new 1280×720 card image costs the tick: decoding it, and the
  card reader reading it;
- stop → cancel on the wire: ``env.stop()`` with a goal running → the robot has read
  ``cancel_action_goal`` (goal: median ≤ 100 ms).

Run: python bench/ros_bridge.py [--commands 200] [--stops 30] [--seconds 3]
"""

from __future__ import annotations

import argparse
import base64
import statistics
import threading
import time
import tomllib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def load_test_robot():
    from tangy_bt.ros import fake_robot

    return fake_robot


def ms(values: list[float]) -> str:
    v = sorted(values)
    return f"median {statistics.median(v) * 1e3:.2f} ms, p90 {v[int(0.9 * (len(v) - 1))] * 1e3:.2f} ms (n={len(v)})"


def wait(predicate, timeout: float = 5.0) -> None:
    end = time.perf_counter() + timeout
    while not predicate():
        if time.perf_counter() > end:
            raise TimeoutError("the robot did not answer")
        time.sleep(0.0002)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--commands", type=int, default=200)
    parser.add_argument("--stops", type=int, default=30)
    parser.add_argument("--seconds", type=float, default=3.0)
    args = parser.parse_args()
    args.commands, args.stops, args.seconds = min(args.commands, 2000), min(args.stops, 200), min(args.seconds, 10.0)

    from tangy_bt.registry import load_plugins
    from tangy_bt.ros import environment
    from tangy_bt.ros.actions import GoalTracker
    from tangy_bt.ros.images import CameraFrames
    from tangy_bt.ros.latest import Latest
    from tangy_bt.ros.profile import Endpoint, parse
    from tangy_bt.runtime.clock import WallClock
    from tangy_bt.runtime.environment import EnvironmentRequest

    rb = load_test_robot()
    bingo = load_plugins().activity("bingo")
    robot = rb.SimulatedRobot(ros=2)
    robot.start()
    robot.attach(rb.standalone_room(bingo))
    profile = parse(tomllib.loads(robot.profile_toml()))
    request = EnvironmentRequest(activity=bingo, players=4, rng=np.random.default_rng(0), clock=WallClock())
    env = environment.connect(request, profile)
    try:
        # per command ------------------------------------------------------------------
        speech = GoalTracker(env.link, profile.speech.say, timeout=5.0, stall=None)
        feedback_at: list[float] = []
        nav = GoalTracker(env.link, profile.navigation, timeout=30.0, stall=None,
                          on_feedback=lambda f: feedback_at.append(time.perf_counter()))
        done, first_word, service, published = [], [], [], []
        here = robot.room.robot_position
        for i in range(args.commands):
            t0 = time.perf_counter()
            speech.send({"text": ""})  # said at once: the round trip alone
            wait(lambda: not speech.busy())
            done.append(time.perf_counter() - t0)
            feedback_at.clear()
            t0 = time.perf_counter()
            target = (here[0] + (0.05 if i % 2 == 0 else 0.0), here[1])
            nav.send({"pose": {"pose": {"position": {"x": target[0], "y": target[1], "z": 0.0}}}})
            wait(lambda: feedback_at or not nav.busy())
            first_word.append((feedback_at[0] if feedback_at else time.perf_counter()) - t0)
            wait(lambda: not nav.busy())
            t0 = time.perf_counter()
            env.link.transport.call_service("/rosapi/get_time", "rosapi/GetTime", {}, 5.0)
            service.append(time.perf_counter() - t0)
            before = len(robot.tablet)
            t0 = time.perf_counter()
            env.link.transport.publish("/tablet/text", "std_msgs/msg/String", {"data": f"{i}"})
            wait(lambda before=before: len(robot.tablet) > before)
            published.append(time.perf_counter() - t0)
        print(f"goal -> result -> executor done (speech goal finished at once): {ms(done)}")
        print(f"goal -> first feedback (navigation; the robot's base steps at 10 Hz): {ms(first_word)}")
        print(f"service round trip (/rosapi/get_time):                          {ms(service)}")
        print(f"publish -> robot has it (tablet):                               {ms(published)}")

        # sensors with camera images at 10 Hz ----------------------------------------------
        import cv2

        frame = np.random.default_rng(1).integers(0, 255, (480, 640, 3), np.uint8)
        frame = cv2.GaussianBlur(frame, (9, 9), 0)
        jpeg = base64.b64encode(cv2.imencode(".jpg", frame, [cv2.IMWRITE_JPEG_QUALITY, 80])[1].tobytes()).decode()
        robot.server.topics["/camera/image/compressed"] = "sensor_msgs/msg/CompressedImage"
        robot.server.topics["/odom_flood"] = "geometry_msgs/msg/PoseWithCovarianceStamped"
        images = CameraFrames(env.link, Endpoint("/camera/image/compressed", "sensor_msgs/msg/CompressedImage",
                                                 "topic"))
        poses = Latest(env.link, Endpoint("/odom_flood", "geometry_msgs/msg/PoseWithCovarianceStamped", "topic"))
        time.sleep(0.3)
        stop = threading.Event()

        def flood() -> None:
            sent, t_next, n = 0, time.perf_counter(), 0
            while not stop.is_set():
                robot.server.publish("/odom_flood", {"pose": {"pose": {"position": {"x": float(n)}}}})
                n += 1
                if time.perf_counter() >= t_next:
                    robot.server.publish("/camera/image/compressed", {"format": "jpeg", "data": jpeg})
                    sent += 1
                    t_next += 0.1
                time.sleep(0.0001)
        start_poses, start_images = poses.heard, images.heard
        t0 = time.perf_counter()
        flooding = threading.Thread(target=flood, daemon=True)
        flooding.start()
        ticks = 0
        while time.perf_counter() - t0 < args.seconds:  # the tree's reads, at its 10 Hz
            images.latest()
            poses.get()
            ticks += 1
            time.sleep(0.1)
        stop.set()
        flooding.join()
        elapsed = time.perf_counter() - t0
        got_poses, got_images = poses.heard - start_poses, images.heard - start_images
        print(f"sensors: {got_poses / elapsed:.0f} pose messages/s taken in while camera images "
              f"({len(jpeg) / 1024:.0f} KiB base64 JPEG) came at {got_images / elapsed:.1f} Hz and were read on "
              f"{ticks} ticks, over {elapsed:.1f} s")
        card_image_costs(robot, env, bingo, rb)

        # stop -> cancel on the wire ------------------------------------------------------
        env.trackers.append(nav)
        cancel_delays = []
        for i in range(args.stops):
            nav.send({"pose": {"pose": {"position": {"x": 50.0 + i, "y": 50.0, "z": 0.0}}}})
            wait(lambda: robot.goals)
            seen = len(robot.server.received)
            t0 = time.perf_counter()
            env.stop()
            wait(lambda seen=seen: any(m["op"] == "cancel_action_goal" for _, m in robot.server.received[seen:]))
            at = next(t for t, m in robot.server.received[seen:] if m["op"] == "cancel_action_goal")
            cancel_delays.append(at - t0)
            wait(lambda: not robot.goals)
        print(f"stop -> cancel_action_goal read by the robot: {ms(cancel_delays)} (goal: median <= 100 ms)")
    finally:
        env.close()
        robot.close()


def card_image_costs(robot, env, bingo, rb, rounds: int = 20) -> None:
    """One new card image on the tick: decoding the JPEG, and the card reader reading it."""
    from tangy_bt.ros.images import decode
    from tangy_plugins.activities.bingo.card import BingoCard
    from tangy_plugins.activities.bingo.card_scenes import Distortion, scene
    from tangy_plugins.activities.bingo.patterns import PATTERNS
    from tangy_plugins.activities.bingo.vision import card_reader

    rng = np.random.default_rng(2)
    players = list(env.players())
    cards = [BingoCard.generate(f"card-{i}", rng) for i in range(len(players))]
    reader = card_reader(players, cards)
    pattern = next(iter(PATTERNS.values()))
    decoding, reading = [], []
    for i in range(rounds):
        frame = scene(cards[i % len(cards)], i % len(cards), players[i % len(cards)].name, set(),
                      Distortion(tilt=20.0, turn=5.0, blur=0.5, noise=4.0, light=0.2), rng)
        msg = rb.compressed_image(frame)
        t0 = time.perf_counter()
        seen = decode(msg, compressed=True)
        decoding.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        view = reader.read(seen, set(), pattern)
        reading.append(time.perf_counter() - t0)
        assert view.card_id == i % len(cards), view
    print(f"one new 1280x720 card image on the tick ({len(msg['data']) / 1024:.0f} KiB base64 JPEG): "
          f"decode {ms(decoding)}; card reader {ms(reading)}")


if __name__ == "__main__":
    main()
