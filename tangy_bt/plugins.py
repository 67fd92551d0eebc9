"""Finding and loading plugins through pluggy, one plugin's failure never stopping the rest.

pluggy's ``load_setuptools_entrypoints`` stops at the first plugin that fails to import, so
entry points are walked here one by one; a plugin that fails to import, implements a hook that
does not exist, or raises inside a hook is recorded with its name and reason and dropped.
"""

from __future__ import annotations

import importlib.metadata
import os
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pluggy

from tangy_bt import hookspecs
from tangy_bt.errors import PluginError

#: Restrict entry-point plugins to these names (comma separated), e.g. for a locked-down robot.
ONLY_ENV = "TANGY_BT_PLUGINS"

MODALITIES = ("speech", "gesture", "tablet", "navigation")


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

    kind: str  # "activity", "executor" or "sensor"
    slot: str  # the activity name, the modality, or the percept
    name: str
    value: Any
    origin: Origin


@dataclass(frozen=True)
class PluginFailure:
    plugin: str
    reason: str


@dataclass
class PluginRegistry:
    provided: list[Provided] = field(default_factory=list)
    failures: list[PluginFailure] = field(default_factory=list)
    plugins: list[Origin] = field(default_factory=list)

    def of_kind(self, kind: str) -> list[Provided]:
        return [p for p in self.provided if p.kind == kind]

    @property
    def activity_names(self) -> list[str]:
        return [p.name for p in self.of_kind("activity")]

    def activity(self, name: str) -> Any:
        for p in self.of_kind("activity"):
            if p.name == name:
                return p.value
        known = ", ".join(self.activity_names) or "none"
        raise PluginError(f"no activity named {name!r}; installed activities: {known}")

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
        self.items.append(Provided("activity", activity.name, activity.name, activity, self.origin))

    def executor(self, *, modality: str, name: str, factory: Callable[..., Any]) -> None:
        if modality not in MODALITIES:
            raise PluginError(f"unknown modality {modality!r}; modalities: {', '.join(MODALITIES)}")
        self.items.append(Provided("executor", modality, name, factory, self.origin))

    def sensor(self, *, percept: str, name: str, factory: Callable[..., Any]) -> None:
        self.items.append(Provided("sensor", percept, name, factory, self.origin))

    def skeleton_source(self, *, name: str, suffixes: tuple[str, ...], reader: Callable[..., Any]) -> None:
        self.items.append(Provided("skeleton", ",".join(suffixes) or "live", name, reader, self.origin))


_HOOKS: dict[str, str] = {
    "tangy_register_activities": "activity",
    "tangy_register_executors": "executor",
    "tangy_register_sensors": "sensor",
    "tangy_register_skeleton_sources": "skeleton_source",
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
    collector = _Collector(registry, origin)
    for hook_name, kind in _HOOKS.items():
        for impl in getattr(pm.hook, hook_name).get_hookimpls():
            if impl.plugin is not plugin:
                continue
            try:
                impl.function(register=getattr(collector, kind))
            except Exception as exc:
                pm.unregister(plugin)
                registry.failures.append(PluginFailure(origin.plugin, f"{hook_name} failed: {_describe(exc)}"))
                return
    registry.plugins.append(origin)
    registry.provided.extend(collector.items)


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
