"""A facility's behaviors, kept as readable files so customisations survive upgrades.

The activity ships its defaults (Table 1 for Bingo). What a facility changes — the words, the
gesture — is written to ``<facility>/behaviors/<activity>/<behavior>.json`` holding only the
changed parts, so everything else keeps following the defaults of newer versions, and a file
can be copied to another facility to share a behavior.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Any

from tangy_bt.activity import Activity
from tangy_bt.behavior import BehaviorSpec, Gesture
from tangy_bt.errors import TangyError
from tangy_bt.facility import default_facility

def gesture_to_json(gesture: Gesture | None) -> dict[str, Any] | None:
    return None if gesture is None else {"name": gesture.name, "keyframes": [dict(k) for k in gesture.keyframes]}


def gesture_from_json(data: Any, where: Path) -> Gesture | None:
    if data is None:
        return None
    try:
        return Gesture(str(data["name"]), tuple({str(j): float(v) for j, v in k.items()} for k in data["keyframes"]))
    except (KeyError, TypeError, ValueError, AttributeError):
        raise TangyError(f"{where}: 'gesture' needs a name and a list of keyframes") from None


BY = "customised_by"


class BehaviorLibrary:
    def __init__(self, activity: Activity, facility: Path | None = None) -> None:
        self.activity = activity
        self.folder = (facility or default_facility()) / "behaviors" / activity.name
        self.defaults = {b.name: b for b in activity.behaviors()}

    def _path(self, name: str) -> Path:
        if name not in self.defaults:
            raise TangyError(f"{self.activity.title} has no behavior {name!r}; behaviors: {', '.join(self.defaults)}")
        return self.folder / f"{name}.json"

    def changes(self, name: str) -> dict[str, Any]:
        path = self._path(name)
        if not path.exists():
            return {}
        try:
            changes = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as exc:
            raise TangyError(f"{path} is not valid JSON ({exc.msg}, line {exc.lineno}); fix or delete it") from None
        if not isinstance(changes, dict) or not set(changes) <= {"speech", "gesture", BY}:
            raise TangyError(f"{path} may change only 'speech' and 'gesture'")
        return changes

    def get(self, name: str) -> BehaviorSpec:
        spec = self.defaults[name] if name in self.defaults else self.defaults[self._path(name).stem]
        changes = self.changes(name)
        if "speech" in changes:
            spec = dataclasses.replace(spec, speech=str(changes["speech"]))
        if "gesture" in changes:
            spec = dataclasses.replace(spec, gesture=gesture_from_json(changes["gesture"], self._path(name)))
        return spec

    def behaviors(self) -> dict[str, BehaviorSpec]:
        return {name: self.get(name) for name in self.defaults}

    def save(self, name: str, *, speech: str | None = None, gesture: Gesture | None = None,
             clear_gesture: bool = False, by: str | None = None) -> BehaviorSpec:
        """Keep a change; ``by`` (the caregiver's name) is kept with it, for the study toolkit's
        count of behaviors each teacher customised."""
        changes = self.changes(name)
        if by:
            changes[BY] = by
        if speech is not None:
            changes["speech"] = speech
        if gesture is not None or clear_gesture:
            changes["gesture"] = gesture_to_json(gesture)
        path = self._path(name)
        path.parent.mkdir(parents=True, exist_ok=True)
        temporary = path.with_suffix(".json.tmp")
        temporary.write_text(json.dumps(changes, indent=2), encoding="utf-8")
        temporary.replace(path)  # a crash mid-write never leaves half a file
        return self.get(name)

    def reset(self, name: str) -> BehaviorSpec:
        self._path(name).unlink(missing_ok=True)
        return self.get(name)

    def customised(self, name: str) -> bool:
        return bool(set(self.changes(name)) - {BY})

    def customised_by(self) -> dict[str, str]:
        """Each customised behavior and who last changed it ("" when nobody said)."""
        return {name: str(self.changes(name).get(BY, "")) for name in self.defaults if self.customised(name)}
