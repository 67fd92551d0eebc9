"""Games in a room with furniture: the base plans around tables and residents, every step within
its limits and clear of everything, and arriving takes the time the motion takes."""

from __future__ import annotations

import math

import pytest

from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS, default_room
from tangy_bt.navigation.planner import GlobalPlanner
from tangy_bt.navigation.room_grid import from_room
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.safety import CONTROL_RATE_HZ

ROOM = default_room()
GAMES = 40  # each game checks ~1500 base steps; 100 took two minutes of CI


def play(activity_name: str, seed: int) -> dict:
    """One game in the default room, measured at every base step from the true and the
    estimated pose (run in a worker process: py_trees' blackboard is per process)."""
    from tangy_bt.registry import load_plugins

    registry = load_plugins()
    planner = GlobalPlanner(from_room(ROOM))
    walls = planner.inflated()
    activity = registry.activity(activity_name)
    settings = SessionSettings(seed=seed, room=ROOM, drivers={"navigation": "planned"},
                               options={"questions": 5} if activity_name == "trivia" else {})
    samples: list[tuple[float, tuple, tuple]] = []
    with Session(activity, _policy(activity), registry, settings) as session:
        session.env.trace = lambda t, truth, estimate: samples.append((t, truth, estimate))
        won = session.run()
        people = [p.position for p in session.game.players]
        trips = session.events.of_type("navigation")
    dt = 1.0 / CONTROL_RATE_HZ
    speeds = [math.dist(a[1][:2], b[1][:2]) / dt for a, b in zip(samples, samples[1:]) if b[0] - a[0] < dt * 1.5]
    return {
        "won": won, "trips": trips, "samples": len(samples),
        "fastest": max(speeds, default=0.0),
        "wall_clearance": min((walls[planner.grid.cell(*truth[:2])] for _, truth, _ in samples), default=9.0),
        "resident_gap": min((math.dist(truth[:2], p) for _, truth, _ in samples for p in people), default=9.0),
        "estimate_error": max((math.dist(truth[:2], est[:2]) for _, truth, est in samples), default=0.0),
    }


_POLICIES: dict = {}


def _policy(activity):
    if activity.name not in _POLICIES:
        _POLICIES[activity.name] = default_policy(activity)
    return _POLICIES[activity.name]


@pytest.fixture(scope="module")
def bingo_games():
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=2) as pool:
        return list(pool.map(play, ["bingo"] * GAMES, range(GAMES)))


def test_forty_bingo_games_in_the_default_room_all_complete(bingo_games):
    assert all(g["won"] for g in bingo_games)
    assert all(g["trips"] and g["samples"] for g in bingo_games)  # every game goes to the winner at least
    trips = [t for g in bingo_games for t in g["trips"]]
    assert all(t["status"] == "arrived" for t in trips)
    assert all(t["seconds"] >= t["path_length"] / 0.5 for t in trips)  # real motion time, at most 0.5 m/s


def test_in_every_game_the_base_keeps_its_limits_and_its_distance(bingo_games):
    planner = GlobalPlanner(from_room(ROOM))
    assert max(g["fastest"] for g in bingo_games) <= 0.5 + 1e-6
    assert min(g["wall_clearance"] for g in bingo_games) > planner.radius  # walls and tables
    assert min(g["resident_gap"] for g in bingo_games) > RESIDENT_RADIUS + planner.radius


def test_in_every_game_the_estimate_stays_within_15_cm_of_the_truth(bingo_games):
    assert max(g["estimate_error"] for g in bingo_games) < 0.15


def test_a_trivia_game_in_the_default_room():
    game = play("trivia", 1)
    assert game["won"] and len(game["trips"]) == 6 and all(t["status"] == "arrived" for t in game["trips"])
    assert game["estimate_error"] < 0.15


class Walker:
    """Someone who walks into the robot's way, stands there chatting, then walks off."""

    def __init__(self, start, stop, leave, arrive_at: float, stay: float, speed: float = 0.8) -> None:
        self.start, self.stop, self.leave = start, stop, leave
        self.arrive_at, self.stay, self.speed = arrive_at, stay, speed

    def position(self, t: float):
        walk_in = math.dist(self.start, self.stop) / self.speed
        began = self.arrive_at - walk_in
        if t < began:
            return None
        if t < self.arrive_at:
            return _between(self.start, self.stop, (t - began) / walk_in)
        if t < self.arrive_at + self.stay:
            return self.stop
        walk_out = math.dist(self.stop, self.leave) / self.speed
        done = (t - self.arrive_at - self.stay) / walk_out
        return _between(self.stop, self.leave, done) if done < 1 else None


def _between(a, b, u):
    return (a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u)


def trip_to_seat_3(registry, walker_for):
    """Send the robot from the front to seat 3 of the default room with someone about; returns
    the room, the navigation events, the robot's steps' distances to the walker, and whom it went to."""
    from tangy_bt.behavior import Command

    bingo = registry.activity("bingo")
    settings = SessionSettings(seed=0, room=ROOM, drivers={"navigation": "planned"})
    with Session(bingo, default_policy(bingo), registry, settings) as session:
        room, clock = session.env, session.clock
        nav = session.robot.executors["navigation"]
        target = next(p for p in session.game.players if p.seat == 3)
        walker = walker_for(room.pose(target.id)[:2], clock.now())
        room.walkers.append(walker)
        gaps: list[float] = []
        room.motion_observers.append(
            lambda t, before, after: gaps.append(math.dist(after, walker.position(t) or (99, 99))))
        nav.start(Command(behavior="go", destination=target.id, player=target.id, player_name=target.name))
        while nav.busy() and clock.now() < 300:
            clock.advance()
        assert not nav.busy()
        return room, session.events.of_type("navigation"), gaps, target


def test_someone_stepping_into_the_way_stops_the_robot_short_and_it_replans_round_them(registry):
    from tangy_bt.navigation.controller import STOP_DISTANCE
    from tangy_bt.navigation.planner import robot_radius

    # the plan to seat 3 goes up the left aisle (x ≈ -4.3); someone steps into it and stays a minute
    room, trips, gaps, target = trip_to_seat_3(registry, lambda spot, now: Walker(
        start=(-4.8, 2.4), stop=(-4.35, 2.4), leave=(-4.8, 2.4), arrive_at=now + 4, stay=60))
    assert trips[-1]["status"] == "arrived" and trips[-1]["replans"] >= 1
    assert math.dist(room.robot_position, room.pose(target.id)[:2]) <= 0.05
    closest = min(gaps) - RESIDENT_RADIUS - robot_radius()
    assert STOP_DISTANCE * 0.7 <= closest, closest  # it stopped short of them and went round
    assert trips[-1]["seconds"] < 60  # it did not wait for them to leave


def test_a_hand_made_ros_map_of_another_room_plays_a_game(registry, tmp_path):
    import cv2
    import numpy as np

    from tangy_bt.navigation.floor_plan import load

    # a 9 m x 7 m hall at 5 cm with a pillar and one round table, drawn as a map_server image
    image = np.full((140, 180), 254, dtype=np.uint8)
    image[:3, :] = image[-3:, :] = image[:, :3] = image[:, -3:] = 0
    image[60:80, 120:130] = 0  # a pillar
    cv2.circle(image, (60, 50), 14, 0, -1)  # a round table at (-1.5, 3.5), seats around it
    cv2.imwrite(str(tmp_path / "hall.pgm"), image)
    (tmp_path / "hall.yaml").write_text("image: hall.pgm\nresolution: 0.05\norigin: [-4.5, -1.0, 0.0]\n"
                                        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    seats = "".join(f"[[seats]]\nnumber = {n}\nat = [{x}, {y}]\n\n" for n, (x, y) in enumerate(
        [(-2.6, 3.5), (-1.5, 4.6), (-0.4, 3.5), (1.3, 0.8), (2.4, 0.8), (3.4, 0.8)], start=1))
    (tmp_path / "hall.toml").write_text(f'name = "Hall"\nmap = "hall.yaml"\nfront = [0.0, 0.0, 90]\n\n{seats}')
    room = load(tmp_path / "hall.toml")
    bingo = registry.activity("bingo")
    settings = SessionSettings(seed=2, room=room, drivers={"navigation": "planned"})
    with Session(bingo, default_policy(bingo), registry, settings) as session:
        won = session.run()
        trips = session.events.of_type("navigation")
    assert won and trips and all(t["status"] == "arrived" for t in trips)
    bad = tmp_path / "bad.toml"
    bad.write_text(f'name = "Hall"\nmap = "hall.yaml"\nfront = [1.5, 2.5, 90]\n\n{seats}')  # in the pillar
    with pytest.raises(Exception, match=r"the front position \[1.5, 2.5\] is in a wall or furniture of hall.yaml"):
        load(bad)


def test_someone_standing_where_the_robot_must_go_makes_it_wait_say_so_and_go_on(registry):
    _, trips, _, _ = trip_to_seat_3(registry, lambda spot, now: Walker(
        start=(spot[0], spot[1] + 0.5), stop=spot, leave=(spot[0], spot[1] + 0.5), arrive_at=now + 3, stay=25))
    assert [t["status"] for t in trips] == ["waiting", "arrived"]  # waiting was said while the trip went on
    assert "too close to an obstacle" in trips[0]["reason"]
    assert 25 < trips[1]["seconds"] < 60  # it went on soon after they had gone
