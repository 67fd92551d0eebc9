"""Every hook a tangy_bt plugin can implement. This module is the plugin author's reference.

A plugin is a module (or object) exposed through the ``tangy_bt`` entry-point group, e.g. in
its ``pyproject.toml``::

    [project.entry-points.tangy_bt]
    my_speech = "my_package.speech"

and implementing one or more hooks with :data:`hookimpl`. The built-in Bingo activity,
simulated executors and simulated sensors are plugins registered exactly this way.

Hooks are callback-style: each receives ``register`` and calls it once per thing it provides,
so one plugin can contribute several activities or drivers. Call hooks with keyword arguments.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pluggy

PROJECT = "tangy_bt"
hookspec = pluggy.HookspecMarker(PROJECT)
hookimpl = pluggy.HookimplMarker(PROJECT)


@hookspec
def tangy_register_activities(register: Callable[[Any], None]) -> None:
    """Provide activities.

    Call ``register(activity)`` with an instance of :class:`tangy_bt.activity.Activity`.
    """


@hookspec
def tangy_register_executors(register: Callable[..., None]) -> None:
    """Provide behavior executors: the drivers that speak, gesture, show and move.

    Call ``register(modality=..., name=..., factory=...)`` where ``modality`` is one of
    ``speech``, ``gesture``, ``tablet``, ``navigation``, and ``factory(robot)`` returns an
    object with ``start(command)``, ``busy() -> bool`` and ``cancel()`` (see
    :class:`tangy_bt.robot.Executor`). ``robot`` carries the clock, the safety limits and the
    environment (the simulated room, or a hardware connection).
    """


@hookspec
def tangy_register_sensors(register: Callable[..., None]) -> None:
    """Provide sensor drivers: each fills one percept on the blackboard every tick.

    Call ``register(percept=..., name=..., factory=...)`` where ``percept`` is one of the names
    an activity lists in ``Activity.percepts`` (``robot_location``, ``help_requests``,
    ``user_view``, ``console``) and ``factory(robot)`` returns an object with ``read()``
    (see :class:`tangy_bt.robot.Sensor`).
    """


@hookspec
def tangy_register_skeleton_sources(register: Callable[..., None]) -> None:
    """Provide skeleton sources: where demonstrated gestures come from.

    Call ``register(name=..., suffixes=(".bvh",), reader=...)`` for recorded files, where
    ``reader(path, fps)`` returns a :class:`tangy_bt.motion.skeleton.SkeletonClip` (``fps``
    overrides a wrong header, or is None). A live source (a camera) registers with no suffixes
    and a ``reader(path, fps)`` that records from the device ``path`` names.
    """
