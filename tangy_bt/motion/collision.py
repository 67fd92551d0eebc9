"""Self-collision repair (paper Sect. 3.1.3): a colliding pose becomes the collision-free pose
closest to it, found by optimisation (scipy), starting from the previous free pose so the
motion stays continuous."""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize

from tangy_bt.motion.body import COLLISION_MARGIN, PLANNING_MARGIN, Body

PENALTY = 1e4


def nearest_free(body: Body, wanted: np.ndarray, start: np.ndarray) -> np.ndarray:
    """``wanted`` if it is free, else the closest free pose (``start`` if none is found)."""
    wanted = body.clip(wanted)
    if not body.collides(wanted, PLANNING_MARGIN):
        return wanted
    goal = PLANNING_MARGIN + COLLISION_MARGIN

    def cost(q: np.ndarray) -> float:
        shortfall = np.clip(goal - body.clearances(q), 0, None)
        return float(np.sum((q - wanted) ** 2) + PENALTY * np.sum(shortfall ** 2))

    bounds = list(zip(body.arm_lower, body.arm_upper))
    for origin in (start, wanted):
        result = minimize(cost, body.clip(origin), method="L-BFGS-B", bounds=bounds,
                          options={"maxiter": 30, "eps": 1e-4})
        if not body.collides(result.x, PLANNING_MARGIN):
            return body.clip(result.x)
    return body.clip(start)


def repair(body: Body, poses: np.ndarray, rest: np.ndarray | None = None) -> np.ndarray:
    """Every pose collision-free, each repaired from the previous repaired one."""
    out = np.empty_like(poses)
    previous = np.zeros(poses.shape[1]) if rest is None else rest
    for i, q in enumerate(poses):
        previous = out[i] = nearest_free(body, q, previous)
    return out
