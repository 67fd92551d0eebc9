"""The activity tree: sense → build W → act, where acting is preempted by higher priorities.

::

    Tangy facilitates <activity>          Sequence
    ├── Sense                             Sequence: one node per percept (core and activity's)
    ├── Build world state                 the game turns percepts into W; W → features
    └── Act                               Selector (priority order)
        ├── Emergency stop                e-stop pressed → hold still (preempts any behavior)
        ├── Game over?                    the activity ended → the tree succeeds
        ├── Paused                        facilitator paused → hold still
        └── Keep facilitating             a finished behavior means "decide again"
            └── <chooser>                 StochasticSelector (facilitating) or a teacher's choice
                ├── greet ...             one ExecuteBehavior leaf per schema behavior

The package registers these factories as a plugin (``tangy_register_trees``), so the core
never imports this module: the tree definitions depend on the core's nodes, not the other way
round.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Sequence

import numpy as np
import py_trees
from py_trees.common import ComparisonExpression

from tangy_bt.activity import Activity
from tangy_bt.nodes import percept_key
from tangy_bt.nodes.execute_behavior import ExecuteBehavior
from tangy_bt.nodes.guards import GameFinished
from tangy_bt.nodes.sensing import BuildWorldState, SensorToBlackboard, all_percepts
from tangy_bt.nodes.stochastic_selector import DistributionFn, Review, StochasticSelector

#: Builds the node that chooses which of the behavior leaves (its children) runs next.
ChooserBuilder = Callable[[Sequence[py_trees.behaviour.Behaviour]], py_trees.behaviour.Behaviour]


def _hold(name: str, flag: str) -> py_trees.behaviour.Behaviour:
    """SUCCESS-free hold: RUNNING while the facilitator's console has ``flag`` set."""
    check = py_trees.behaviours.CheckBlackboardVariableValue(
        name=f"{name}?",
        check=ComparisonExpression(variable=f"{percept_key('console')}.{flag}", value=True, operator=operator.eq),
    )
    return py_trees.composites.Sequence(name, memory=False, children=[check, py_trees.behaviours.Running("Hold still")])


def behavior_leaves(activity: Activity) -> list[py_trees.behaviour.Behaviour]:
    return [ExecuteBehavior(name) for name in activity.schema.behaviors]


def create_root(activity: Activity, build_chooser: ChooserBuilder) -> py_trees.behaviour.Behaviour:
    """The whole tree; ``build_chooser(children)`` builds the node that picks among the behaviors."""
    sense = py_trees.composites.Sequence(
        "Sense", memory=False, children=[SensorToBlackboard(p) for p in all_percepts(activity)]
    )
    keep_going = py_trees.decorators.SuccessIsRunning(
        name="Keep facilitating", child=build_chooser(behavior_leaves(activity))
    )
    act = py_trees.composites.Selector("Act", memory=False, children=[
        _hold("Emergency stop", "estop"),
        GameFinished(),
        _hold("Paused", "paused"),
        keep_going,
    ])
    return py_trees.composites.Sequence(
        f"Tangy facilitates {activity.name}", memory=False, children=[sense, BuildWorldState(activity), act]
    )


def create_facilitation_root(
    activity: Activity, *, policy: DistributionFn, rng: np.random.Generator, review: Review | None = None
) -> py_trees.behaviour.Behaviour:
    """The tree that runs a game on its own, every decision sampled from ``policy`` (and, when
    supervised, let go by ``review``)."""
    return create_root(
        activity,
        lambda children: StochasticSelector("Facilitate (learned policy)", policy=policy, rng=rng, children=children,
                                            review=review),
    )
