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
    object with ``start(command)``, ``busy() -> bool`` and ``cancel()``, optionally
    ``failure() -> str | None`` (why the command could not be carried out: its behavior then
    fails and the tree draws again), and for stopping ``stop()``, ``release()``, ``pause()``,
    ``resume()``, each returning a :class:`tangy_bt.runtime.stopping.Confirmation` (see
    :class:`tangy_bt.runtime.robot.Executor`; an executor without them is stopped by
    ``cancel()``, confirmed when ``busy()`` is then False). ``robot`` carries the clock, the
    safety limits and the environment (the simulated room, or a hardware connection).
    """


@hookspec
def tangy_register_sensors(register: Callable[..., None]) -> None:
    """Provide sensor drivers: each fills one percept on the blackboard every tick.

    Call ``register(percept=..., name=..., factory=...)`` where ``percept`` is a name: one of
    the core's (``robot_location``, ``console``) or one an activity lists in
    ``Activity.percepts`` (Bingo's ``help_requests`` and ``user_view``, or a new one such as an
    answer buzzer). ``factory(robot)`` returns an object with ``read()`` (see
    :class:`tangy_bt.runtime.robot.Sensor`); each tick its value reaches the activity's
    ``Game.world_state`` under that name. The driver named ``sim`` is the default; ``tangy run
    --vision`` picks the ones named ``vision``.
    """


@hookspec
def tangy_register_skeleton_sources(register: Callable[..., None]) -> None:
    """Provide skeleton sources: where demonstrated gestures come from.

    Call ``register(name=..., suffixes=(".bvh",), reader=...)`` for recorded files, where
    ``reader(path, fps)`` returns a :class:`tangy_bt.motion.skeleton.SkeletonClip` (``fps``
    overrides a wrong header, or is None). A live source (a camera) registers with no suffixes
    and a ``reader(path, fps)`` that records from the device ``path`` names.
    """


@hookspec
def tangy_register_environments(register: Callable[..., None]) -> None:
    """Provide environments: where a session runs (the simulated room is ``sim``).

    Call ``register(name=..., factory=...)`` where ``factory(request)`` takes a
    :class:`tangy_bt.runtime.environment.EnvironmentRequest` and returns an
    :class:`tangy_bt.runtime.environment.Environment` (e.g. a bridge to a real robot), with
    ``stop()``, ``release()``, ``pause()`` and ``resume()`` that act at once from any thread and
    return a :class:`tangy_bt.runtime.stopping.Confirmation`; without them every stop is reported
    as not confirmed.
    """


@hookspec
def tangy_register_commands(register: Callable[..., None]) -> None:
    """Provide ``tangy`` subcommands (Bingo adds ``tangy cards``).

    Call ``register(name=..., help=..., configure=..., run=...)``: ``configure(parser)`` adds
    the command's arguments to its argparse parser, ``run(args, registry)`` carries it out and
    returns the exit status. A :class:`tangy_bt.errors.TangyError` raised in ``run`` is shown
    as one line with exit status 2. Keep imports of heavy modules inside ``run``.
    """


@hookspec
def tangy_register_trees(register: Callable[..., None]) -> None:
    """Provide tree definitions (the built-in one lives in the top-level ``trees/``).

    Call ``register(name=..., create_root=..., create_facilitation_root=...)``:
    ``create_root(activity, build_chooser)`` builds the whole tree around the node that
    ``build_chooser(children)`` makes to choose among the behaviors;
    ``create_facilitation_root(activity, policy=..., rng=...)`` the one whose decisions are
    sampled from ``policy``. Sessions use the tree named ``activity``.
    """


@hookspec
def tangy_register_app_pages(register: Callable[..., None]) -> None:
    """Provide pages of the caregivers' app (Bingo adds "Cards": print them, read a photo).

    Call ``register(name=..., title=..., activity=..., build=...)``: ``name`` is the page's path
    (``/activity/<activity>/<name>``), ``title`` its link in the app's header, ``activity`` the
    activity it belongs to; ``build(context)`` makes the page's NiceGUI elements, where
    ``context`` is a :class:`tangy_bt.app.plugin_pages.PageContext` (the facility folder, its
    residents, a safe place for uploads, one-line error notices). Import NiceGUI and heavy
    modules inside ``build``.
    """
