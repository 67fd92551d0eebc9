"""Cost of the arm pipeline per 30 Hz frame, and a whole game with the pybullet body in the loop.

Run: python bench/motion.py
Per clip: retarget (filter + IK) per frame, self-collision check per pose, and the whole
pipeline (retarget + collision repair + key poses + ruckig + a check of every output step)
divided by the clip's frames at 30 Hz. Medians of 3 runs; one core (pybullet DIRECT is
single-threaded; OMP/BLAS threads are not used here).
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

from tangy_bt.motion.body import Body
from tangy_bt.motion.filtering import clean
from tangy_bt.motion.learn import learn_gesture, resample
from tangy_bt.motion.retarget import retarget
from tangy_bt.motion.skeleton import read_clip
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.safety import ARM_CONTROL_RATE_HZ

MOCAP = Path(__file__).resolve().parents[1] / "tests" / "data" / "mocap"


def median_time(fn, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    body = Body()
    print(f"{'clip':18} {'frames@30Hz':>11} {'retarget/frame':>15} {'collision/pose':>15} "
          f"{'pipeline/frame':>15} {'shown s':>8} {'robot s':>8} {'bound s':>8} {'poses':>6} {'size':>5} "
          f"{'mean°':>6} {'worst°':>6}")
    for path in sorted(MOCAP.glob("*.bvh")):
        clip = read_clip(path, fps=60 if path.stem == "141_16" else None)
        frames = resample(clip, ARM_CONTROL_RATE_HZ)
        n = frames.frames
        retarget_s = median_time(lambda clip=clip: retarget(resample(clean(clip), ARM_CONTROL_RATE_HZ)))
        poses = retarget(frames)
        collide_s = median_time(lambda poses=poses: [body.collides(body.clip(q)) for q in poses])
        whole_s = median_time(lambda clip=clip, name=path.stem: learn_gesture(clip, name, body=body))
        learned = learn_gesture(clip, path.stem, body=body)
        fitted = learned.fitted
        print(f"{path.stem:18} {n:>11} {retarget_s / n * 1e3:>12.3f} ms {collide_s / n * 1e3:>12.3f} ms "
              f"{whole_s / n * 1e3:>12.3f} ms {learned.demonstrated_seconds:>8.1f} {learned.seconds:>8.1f} "
              f"{learned.budget_seconds:>8.1f} {len(fitted.indices):>6} {fitted.scale:>5.0%} "
              f"{fitted.mean_error:>6.1f} {fitted.worst_error:>6.1f}")

    registry = load_plugins()
    bingo = registry.activity("bingo")
    policy = default_policy(bingo)
    walls = {}
    for driver in ("timed", "sim"):
        runs = []
        for seed in range(10):
            session = Session(bingo, policy, registry, SessionSettings(seed=seed, drivers={"gesture": driver}))
            start = time.perf_counter()
            assert session.run()
            runs.append(time.perf_counter() - start)
        walls[driver] = statistics.median(runs)
    print(f"whole game, median of 10 seeds: {walls['sim'] * 1e3:.0f} ms with the pybullet body "
          f"(gestures planned by ruckig, cached per process) vs {walls['timed'] * 1e3:.0f} ms timing-only "
          f"({walls['sim'] / walls['timed']:.2f}x)")


if __name__ == "__main__":
    main()
