"""Finding and loading plugins through pluggy, one plugin's failure never stopping the rest.

pluggy's ``load_setuptools_entrypoints`` stops at the first plugin that fails to import, so
entry points are walked here one by one; a plugin that fails to import, implements a hook that
does not exist, or raises inside a hook is recorded with its name and reason and dropped.
"""

from __future__ import annotations

import importlib.metadata
import os
import re
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import Any

import pluggy

from tangy_bt import hookspecs
from tangy_bt.errors import PluginError

#: Restrict entry-point plugins to these names (comma separated), e.g. for a locked-down robot.
ONLY_ENV = "TANGY_BT_PLUGINS"

#: Every robot has these; plugins may add more (a buzzer light, a second screen).
BUILTIN_MODALITIES = ("speech", "gesture", "tablet", "navigation")


@dataclass(frozen=True)
class Origin:
    """Where a plugin came from, for ``tangy plugins``."""

    plugin: str
    module: str
    distribution: str | None = None

    def describe(self) -> str:
        source = f" ({self.distribution})" if self.distribution else ""
        return f"{self.module}{source}"


@dataclass(frozen=True)
class Provided:
    """One thing a plugin registered: an activity, an executor or a sensor driver."""

    kind: str  # "activity", "executor", "sensor", "skeleton", "environment", "command", "tree" or "app_page"
    slot: str  # the activity name, the modality, the percept, the suffixes, or the name
    name: str
    value: Any
    origin: Origin


@dataclass(frozen=True)
class PluginFailure:
    """A plugin that failed to load, by name, with why: one broken plugin is reported, never
    the reason every other one stops working."""

    plugin: str
    reason: str


@dataclass
class PluginRegistry:
    """What the loaded plugins provide. A hook is called the first time its kind is asked
    for, so ``tangy --help`` (commands only) never imports an activity's heavy parts."""

    provided: list[Provided] = field(default_factory=list)
    failures: list[PluginFailure] = field(default_factory=list)
    plugins: list[Origin] = field(default_factory=list)
    _pending: dict[str, list[tuple[Origin, Callable[..., Any]]]] = field(default_factory=dict)

    def of_kind(self, kind: str) -> list[Provided]:
        for origin, hook in self._pending.pop(kind, []):
            self._collect(kind, origin, hook)
        return [p for p in self.provided if p.kind == kind]

    def load_all(self) -> None:
        for kind in list(self._pending):
            self.of_kind(kind)

    def _collect(self, kind: str, origin: Origin, hook: Callable[..., Any]) -> None:
        if any(f.plugin == origin.plugin for f in self.failures):
            return  # already dropped for failing another hook
        collector = _Collector(self, origin)
        try:
            hook(register=getattr(collector, kind))
        except Exception as exc:
            self.failures.append(PluginFailure(origin.plugin, f"{hook.__name__} failed: {_describe(exc)}"))
            self.provided = [p for p in self.provided if p.origin.plugin != origin.plugin]
            return
        self.provided.extend(collector.items)

    @property
    def activity_names(self) -> list[str]:
        return [p.name for p in self.of_kind("activity")]

    def activity(self, name: str) -> Any:
        for p in self.of_kind("activity"):
            if p.name == name:
                return p.value
        known = ", ".join(self.activity_names) or "none"
        raise PluginError(f"no activity named {name!r}; installed activities: {known}")

    def vision_drivers(self, activity: Any) -> dict[str, str]:
        """``--vision``: every percept of the activity that has a driver named 'vision' uses it."""
        percepts = getattr(activity, "percepts", ())
        found = {p.slot for p in self.of_kind("sensor") if p.name == "vision" and p.slot in percepts}
        if not found:
            raise PluginError(f"no vision drivers are installed for {getattr(activity, 'title', activity)}")
        return {percept: "vision" for percept in sorted(found)}

    def origin_of(self, value: Any) -> Origin | None:
        """Which plugin provided ``value`` (an activity, a factory), to name it in errors."""
        for p in self.provided:
            if p.value is value:
                return p.origin
        return None

    def origin_in_traceback(self, tb: TracebackType | None) -> tuple[Origin, str] | None:
        """The plugin whose code raised, innermost frame first, and where in it.

        So a bug in a plugin (an ``assert`` in its ``bind``) is reported against that plugin, not
        as the core's internal error. Plugins the core ships from ``tangy_bt`` itself are the core's.
        """
        origins = {p.origin.module: p.origin for p in self.provided if not p.origin.module.startswith("tangy_bt.")}
        frames = [(frame, line) for frame, line in traceback.walk_tb(tb)]
        for frame, line in reversed(frames):
            module = frame.f_globals.get("__name__", "")
            owners = [m for m in origins if module == m or module.startswith(m + ".")]
            if owners:
                where = f"{Path(frame.f_code.co_filename).name}:{line}, in {frame.f_code.co_name}"
                return origins[max(owners, key=len)], where
        return None

    def environment(self, name: str) -> Callable[..., Any]:
        for p in self.of_kind("environment"):
            if p.name == name:
                return p.value
        known = ", ".join(p.name for p in self.of_kind("environment")) or "none"
        raise PluginError(f"no environment named {name!r}; installed environments: {known}")

    def trees(self, name: str = "activity") -> TreeSpec:
        for p in self.of_kind("tree"):
            if p.name == name:
                return p.value
        raise PluginError(f"no tree definition named {name!r} is installed (tangy_trees missing?)")

    def skeleton_reader(self, path: Path) -> Callable[..., Any]:
        """The reader registered for the file's suffix; ``camera:N`` is a live source."""
        suffix = "live" if str(path).startswith("camera:") else path.suffix.lower()
        for p in self.of_kind("skeleton"):
            if suffix in p.slot.split(","):
                return p.value
        known = ", ".join(p.slot for p in self.of_kind("skeleton") if p.slot != "live") or "none"
        raise PluginError(f"{path.name}: no skeleton source reads {suffix or 'files without a suffix'}; "
                          f"readable: {known} (videos and cameras: pip install 'tangy-bt[camera]')")

    def driver(self, kind: str, slot: str, name: str | None = None) -> Provided:
        """The driver for ``slot``: the one named, else the simulated one, else the only one."""
        candidates = [p for p in self.of_kind(kind) if p.slot == slot]
        if name is not None:
            for p in candidates:
                if p.name == name:
                    return p
            known = ", ".join(p.name for p in candidates) or "none"
            raise PluginError(f"no {kind} driver {name!r} for {slot}; available: {known}")
        for p in candidates:
            if p.name == "sim":
                return p
        if len(candidates) == 1:
            return candidates[0]
        if not candidates:
            raise PluginError(f"no {kind} driver is installed for {slot}")
        known = ", ".join(p.name for p in candidates)
        raise PluginError(f"several {kind} drivers for {slot} ({known}); choose one with --driver")


def _entry_points() -> list[importlib.metadata.EntryPoint]:
    found = sorted(importlib.metadata.entry_points(group=hookspecs.PROJECT), key=lambda e: e.name)
    only = os.environ.get(ONLY_ENV)
    if only:
        wanted = {n.strip() for n in only.split(",") if n.strip()}
        found = [e for e in found if e.name in wanted]
    unique: dict[str, importlib.metadata.EntryPoint] = {}
    for ep in found:  # the same distribution seen twice on sys.path lists its entry points twice
        unique.setdefault(ep.name, ep)
    return list(unique.values())


def _describe(exc: BaseException) -> str:
    """One line, however many lines the exception's message has."""
    text = " ".join(line.strip() for line in str(exc).splitlines() if line.strip())
    return f"{type(exc).__name__}: {text}".rstrip(": ")


class _Collector:
    """Calls one plugin's hooks and records what it registers."""

    def __init__(self, registry: PluginRegistry, origin: Origin) -> None:
        self.registry = registry
        self.origin = origin
        self.items: list[Provided] = []

    def activity(self, activity: Any) -> None:
        _check_activity(activity)
        self.items.append(Provided("activity", activity.name, activity.name, activity, self.origin))

    def executor(self, *, modality: str, name: str, factory: Callable[..., Any]) -> None:
        if not modality.isidentifier():
            raise PluginError(f"a modality is a name like 'speech' or 'buzzer_light', not {modality!r}")
        self.items.append(Provided("executor", modality, name, factory, self.origin))

    def sensor(self, *, percept: str, name: str, factory: Callable[..., Any]) -> None:
        self.items.append(Provided("sensor", percept, name, factory, self.origin))

    def skeleton(self, *, name: str, suffixes: tuple[str, ...], reader: Callable[..., Any]) -> None:
        self.items.append(Provided("skeleton", ",".join(suffixes) or "live", name, reader, self.origin))

    def environment(self, *, name: str, factory: Callable[..., Any]) -> None:
        self.items.append(Provided("environment", name, name, factory, self.origin))

    def tree(self, *, name: str, create_root: Callable[..., Any],
             create_facilitation_root: Callable[..., Any]) -> None:
        self.items.append(Provided("tree", name, name, TreeSpec(create_root, create_facilitation_root), self.origin))

    def command(self, *, name: str, help: str, configure: Callable[..., Any], run: Callable[..., int]) -> None:
        self.items.append(Provided("command", name, name, CommandSpec(name, help, configure, run), self.origin))

    def app_page(self, *, name: str, title: str, activity: str, build: Callable[..., Any]) -> None:
        if not re.fullmatch(r"[a-z][a-z0-9_-]{0,39}", name):
            raise PluginError(f"an app page's name is part of its address: lowercase letters, digits, - and _, "
                              f"not {name!r}")
        self.items.append(Provided("app_page", activity, name, AppPageSpec(name, title, activity, build),
                                   self.origin))


@dataclass(frozen=True)
class TreeSpec:
    """The behavior trees a tree plugin provides: the teaching root and the facilitation root,
    built by factory functions so a tree can be rendered without a robot."""

    create_root: Callable[..., Any]
    create_facilitation_root: Callable[..., Any]


@dataclass(frozen=True)
class CommandSpec:
    """A ``tangy`` subcommand a plugin adds: ``configure(parser)`` adds its arguments (and may
    make sub-actions with ``parser.add_subparsers``); ``run(args, registry)`` returns the exit
    status. Import heavy modules inside ``run``, so that ``tangy --help`` stays quick."""

    name: str
    help: str
    configure: Callable[..., Any]
    run: Callable[..., int]


@dataclass(frozen=True)
class AppPageSpec:
    """A page an activity plugin adds to the caregivers' app (``tangy_register_app_pages``)."""

    name: str
    title: str
    activity: str
    build: Callable[..., Any]

    @property
    def path(self) -> str:
        return f"/activity/{self.activity}/{self.name}"


_HOOKS: dict[str, str] = {
    "tangy_register_activities": "activity",
    "tangy_register_executors": "executor",
    "tangy_register_sensors": "sensor",
    "tangy_register_skeleton_sources": "skeleton",
    "tangy_register_environments": "environment",
    "tangy_register_commands": "command",
    "tangy_register_trees": "tree",
    "tangy_register_app_pages": "app_page",
}


def _register_one(pm: pluggy.PluginManager, registry: PluginRegistry, plugin: Any, origin: Origin) -> None:
    try:
        pm.register(plugin, name=origin.plugin)
    except Exception as exc:  # pluggy.PluginValidationError, or a duplicate name
        registry.failures.append(PluginFailure(origin.plugin, _describe(exc)))
        return
    unknown = [c.name for c in pm.get_hookcallers(plugin) or [] if c.name not in _HOOKS]
    if unknown:
        pm.unregister(plugin)
        registry.failures.append(
            PluginFailure(origin.plugin, f"implements unknown hook(s) {', '.join(unknown)}; "
                                         f"known hooks: {', '.join(_HOOKS)}")
        )
        return
    for hook_name, kind in _HOOKS.items():
        for impl in getattr(pm.hook, hook_name).get_hookimpls():
            if impl.plugin is plugin:
                registry._pending.setdefault(kind, []).append((origin, impl.function))
    registry.plugins.append(origin)


def _check_activity(activity: Any) -> None:
    """The contract the core relies on, checked when the plugin registers, not mid-game."""
    from tangy_bt.activity import Activity
    from tangy_bt.world import Schema

    if not isinstance(activity, Activity):
        raise PluginError(f"{activity!r} is not a tangy_bt.activity.Activity")
    if not isinstance(getattr(activity, "schema", None), Schema) or activity.schema.activity != activity.name:
        raise PluginError(f"activity {activity.name!r} needs a Schema whose activity is {activity.name!r}")
    names = tuple(b.name for b in activity.behaviors())
    if set(names) != set(activity.schema.behaviors):
        raise PluginError(f"activity {activity.name!r}: behaviors() {sorted(names)} do not match its schema's "
                          f"behaviors {sorted(activity.schema.behaviors)}")


def load_plugins(
    *, entry_points: bool = True, extra: Iterable[tuple[str, Any]] = ()
) -> PluginRegistry:
    """Load the installed plugins (and ``extra`` (name, plugin) pairs, e.g. from tests)."""
    pm = pluggy.PluginManager(hookspecs.PROJECT)
    pm.add_hookspecs(hookspecs)
    registry = PluginRegistry()
    if entry_points:
        for ep in _entry_points():
            dist = f"{ep.dist.name} {ep.dist.version}" if ep.dist else None
            origin = Origin(ep.name, ep.value, dist)
            try:
                plugin = ep.load()
            except Exception as exc:
                registry.failures.append(PluginFailure(ep.name, f"cannot import {ep.value}: {_describe(exc)}"))
                continue
            _register_one(pm, registry, plugin, origin)
    for name, plugin in extra:
        _register_one(pm, registry, plugin, Origin(name, getattr(plugin, "__name__", repr(plugin))))
    return registry
