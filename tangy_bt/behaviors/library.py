"""A facility's behaviors, kept as readable files so customisations survive upgrades.

The activity ships its defaults (Table 1 for Bingo). What a facility changes — the words, the
gesture, one item's move of a behavior with a move per item (``gestures``) — is written to
``<facility>/behaviors/<activity>/<behavior>.json`` holding only the changed parts, so
everything else keeps following the defaults of newer versions, and a file can be copied to
another facility to share a behavior. A behavior the facility *creates*
(Sect. 4.3.2: "a behavior name is first given") is a file of the same kind with a ``created``
part: its label and where it takes the robot. It joins the activity's behavior set for that
facility (:mod:`tangy_bt.behaviors.created`).
"""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tangy_bt.activity import Activity
from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.behavior import BehaviorSpec, Gesture, placeholders
from tangy_bt.behaviors.created import plugin_activity, with_created
from tangy_bt.errors import TangyError
from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.names import check_name
from tangy_bt.reading import MB, read_json

if TYPE_CHECKING:
    from tangy_bt.learning.store import DemonstrationStore
    from tangy_bt.registry import PluginRegistry


def gesture_to_json(gesture: Gesture | None) -> dict[str, Any] | None:
    return None if gesture is None else {"name": gesture.name, "keyframes": [dict(k) for k in gesture.keyframes]}


def gesture_from_json(data: Any, where: Path) -> Gesture | None:
    if data is None:
        return None
    try:
        return Gesture(str(data["name"]), tuple({str(j): float(v) for j, v in k.items()} for k in data["keyframes"]))
    except (KeyError, TypeError, ValueError, AttributeError):
        raise TangyError(f"{where}: 'gesture' needs a name and a list of keyframes") from None
    except TangyError as wrong:  # a joint Tangy does not have: say which file holds it
        raise TangyError(f"{where}: {wrong}") from None


def _item_gesture(data: Any, where: Path) -> Gesture:
    gesture = gesture_from_json(data, where)
    if gesture is None:
        raise TangyError(f"{where}: each item in 'gestures' needs a gesture (a name and key poses)")
    return gesture


BY = "customised_by"
GESTURES = "gestures"
CREATED = "created"
#: Where a created behavior takes the robot: ``front``, or ``player`` (the player it is with, or
#: else the one who has waited longest for help); None: it stays where it is.
LOCATIONS: dict[str, str] = {"front": "front", "player": "user"}
NAME = re.compile(r"[a-z][a-z0-9_]{0,39}")
MAX_LABEL = 80
MAX_SPEECH = 600
MAX_FILE_BYTES = MB  # a speech, a label and a gesture's key poses


def name_for(label: str) -> str:
    """The behavior name a caregiver's label gives ("Sing a song!" → ``sing_a_song``)."""
    words = re.findall(r"[a-z0-9]+", label.lower())
    name = "_".join(words)[:40].strip("_")
    return name if name and name[0].isalpha() else f"b_{name}"[:40]


class BehaviorLibrary:
    def __init__(self, activity: Activity, facility: Path | None = None) -> None:
        self.activity = plugin_activity(activity)
        self.facility = FacilityFolder.at(facility).root
        self.folder = FacilityFolder(self.facility).behaviors(activity.name)
        self.defaults = {b.name: b for b in self.activity.behaviors()}

    # reading ---------------------------------------------------------------------------
    def created_names(self) -> list[str]:
        """The behaviors this facility created, oldest first (the order they join the schema)."""
        if not self.folder.is_dir():
            return []
        found = []
        taken = self._meanings()
        for path in self.folder.glob("*.json"):
            if path.stem not in self.defaults and NAME.fullmatch(path.stem):
                created = self._read(path).get(CREATED)
                if created is not None and path.stem in taken:
                    raise TangyError(f"{path}: a behavior cannot be named {path.stem!r}, which already means "
                                     f"{taken[path.stem]}; rename or delete the file")
                if created is not None:
                    found.append((created.get("order", 0), path.stem))
        return [name for _, name in sorted(found)]

    def names(self) -> list[str]:
        return [*self.defaults, *self.created_names()]

    def _path(self, name: str) -> Path:
        path = self.folder / f"{name}.json"
        if name not in self.defaults and not (NAME.fullmatch(name) and path.exists()):
            raise TangyError(f"{self.activity.title} has no behavior {name!r}; behaviors: {', '.join(self.names())}")
        return path

    def _read(self, path: Path) -> dict[str, Any]:
        changes = read_json(path, what="behavior file", max_bytes=MAX_FILE_BYTES)
        allowed = {"speech", "gesture", GESTURES, BY} | ({CREATED} if path.stem not in self.defaults else set())
        if not isinstance(changes, dict) or not set(changes) <= allowed:
            raise TangyError(f"{path} may change only 'speech', 'gesture' and 'gestures' (one move per item)")
        if not isinstance(changes.get(GESTURES, {}), dict):
            raise TangyError(f"{path}: 'gestures' maps each item to its gesture")
        if CREATED in changes and not (isinstance(changes[CREATED], dict) and "label" in changes[CREATED]):
            raise TangyError(f"{path}: 'created' needs a label")
        return changes

    def changes(self, name: str) -> dict[str, Any]:
        path = self._path(name)
        return self._read(path) if path.exists() else {}

    def is_created(self, name: str) -> bool:
        return name not in self.defaults and CREATED in self.changes(name)

    def base(self, name: str, changes: dict[str, Any] | None = None) -> BehaviorSpec:
        """The behavior before this facility's changes: the default, or what it was created as."""
        if name in self.defaults:
            return self.defaults[name]
        created = (self.changes(name) if changes is None else changes)[CREATED]
        location = created.get("location")
        return BehaviorSpec(name, str(created["label"]), location=LOCATIONS.get(location),
                            to_group=location == "front")

    def get(self, name: str) -> BehaviorSpec:
        changes = self.changes(name)
        spec = self.base(name, changes)
        if "speech" in changes:
            speech = str(changes["speech"])
            try:
                placeholders(speech)  # a hand-edited file: one line here, not a game that hangs
            except TangyError as exc:
                raise TangyError(f"{self._path(name)}: {exc}; fix or delete it") from None
            spec = dataclasses.replace(spec, speech=speech)
        if "gesture" in changes:
            spec = dataclasses.replace(spec, gesture=gesture_from_json(changes["gesture"], self._path(name)))
        if GESTURES in changes:
            where = self._path(name)
            moves = {self._check_item(spec, item, where): _item_gesture(data, where)
                     for item, data in changes[GESTURES].items()}
            spec = dataclasses.replace(spec, gestures={**spec.gestures, **moves})
        return spec

    def check_item(self, name: str, item: str) -> str:
        """``item`` if behavior ``name`` has a move of its own for it, else one line naming its items."""
        return self._check_item(self.base(name), item)

    def _check_item(self, spec: BehaviorSpec, item: str, where: Path | None = None) -> str:
        """``item`` if it is one the game binds ``spec`` with a move for, else one line naming them."""
        if item not in spec.items:
            offer = ", ".join(spec.items) or "none: it has one gesture"
            prefix = f"{where}: " if where is not None else ""
            raise TangyError(f"{prefix}{item!r} is not an item of {spec.name} with a move of its own; its items: "
                             f"{offer}")
        return item

    def moves(self) -> dict[str, Gesture]:
        """Every move this facility's behaviors make, by name: what a caregiver can choose for an
        item instead of demonstrating one."""
        found: dict[str, Gesture] = {}
        for spec in self.behaviors().values():
            for gesture in (spec.gesture, *spec.gestures.values()):
                if gesture is not None:
                    found.setdefault(gesture.name, gesture)
        return found

    def behaviors(self) -> dict[str, BehaviorSpec]:
        return {name: self.get(name) for name in self.names()}

    def created(self) -> dict[str, BehaviorSpec]:
        return {name: self.get(name) for name in self.created_names()}

    def allowed_placeholders(self, name: str) -> list[str]:
        """What a caregiver may write in braces for this behavior: what its default speech and
        tablet use (the game fills those in), and ``{name}`` when the game binds it with a player
        every time (:attr:`~tangy_bt.behavior.BehaviorSpec.names_a_player`), never otherwise: a
        name offered that the game may not have would be said as a hole."""
        spec = self.base(name)
        found = [*placeholders(spec.speech), *placeholders(spec.tablet)]
        if spec.names_a_player:
            found.append("name")
        return list(dict.fromkeys(f for f in found if f))

    def check_speech(self, name: str, text: str) -> str:
        """The speech, stripped, or an error naming the first placeholder the game cannot fill."""
        text = text.strip()
        if not text:
            raise TangyError("the speech is empty")
        if len(text) > MAX_SPEECH:
            raise TangyError(f"the speech is {len(text)} characters long; keep it under {MAX_SPEECH}")
        allowed = self.allowed_placeholders(name)
        for field in placeholders(text):
            if field not in allowed:
                offer = ", ".join("{" + a + "}" for a in allowed) or "none"
                raise TangyError(f"{{{field}}} is not something {name} can fill in; its placeholders: {offer}")
        return text

    # changing --------------------------------------------------------------------------
    def _write(self, name: str, changes: dict[str, Any]) -> None:
        write_text_atomic(self.folder / f"{name}.json", json.dumps(changes, indent=2))

    def save(self, name: str, *, speech: str | None = None, gesture: Gesture | None = None,
             clear_gesture: bool = False, item: str | None = None, by: str | None = None) -> BehaviorSpec:
        """Keep a change; ``by`` (the caregiver's name) is kept with it, for the study toolkit's
        count of behaviors each teacher customised. With ``item``, ``gesture`` is that item's move
        (a behavior with a move per item, :attr:`~tangy_bt.behavior.BehaviorSpec.gestures`)."""
        changes = self.changes(name)
        by = _teacher(by)
        if item is not None:
            self.check_item(name, item)
        if by:
            changes[BY] = by
        if speech is not None:
            changes["speech"] = self.check_speech(name, speech)
        if item is not None and gesture is not None:
            changes[GESTURES] = {**changes.get(GESTURES, {}), item: gesture_to_json(gesture)}
        elif gesture is not None or clear_gesture:
            changes["gesture"] = gesture_to_json(gesture)
        self._write(name, changes)
        return self.get(name)

    def create(self, name: str, label: str, *, speech: str | None = None, location: str | None = None,
               source: str | None = None, by: str | None = None) -> BehaviorSpec:
        """A new behavior for this facility; ``source`` (an existing behavior) lends it its speech,
        gesture and location, which ``speech`` and ``location`` override."""
        if not NAME.fullmatch(name):
            raise TangyError(f"a behavior name is lowercase letters, digits and _ (up to 40), starting with a "
                             f"letter, e.g. {name_for(label or 'sing a song')}; not {name!r}")
        if name in self.names():
            raise TangyError(f"{self.activity.title} already has a behavior named {name!r}")
        taken = self._meanings()
        if name in taken:
            raise TangyError(f"{name!r} already means {taken[name]}; give the behavior another name")
        if not label.strip() or len(label.strip()) > MAX_LABEL:
            raise TangyError(f"give the behavior a label of 1 to {MAX_LABEL} characters (what its button says)")
        label = check_name(label, what="behavior's label", limit=MAX_LABEL)
        by = _teacher(by)
        _check_location(location)
        origin = self.get(source) if source is not None else None
        if location is None and origin is not None and origin.location is not None:
            location = {v: k for k, v in LOCATIONS.items()}[origin.location]
        order = max((self.changes(n)[CREATED].get("order", 0) for n in self.created_names()), default=0) + 1
        changes: dict[str, Any] = {CREATED: {"label": label, "location": location, "order": order,
                                             **({"from": source} if source else {})}}
        if by:
            changes[BY] = by
        self._write(name, changes)
        words = speech if speech is not None else (origin.speech if origin is not None else None)
        try:
            return self.save(name, speech=words or None, gesture=origin.gesture if origin else None)
        except TangyError:
            (self.folder / f"{name}.json").unlink()  # a refused speech leaves no half-made behavior
            raise

    def _meanings(self) -> dict[str, str]:
        """Names that already mean something where behavior names are stored: a created behavior
        named ``none`` would be the world state's "no behavior yet"; a world-state value or feature
        is ambiguous in files. (A supervisor's verdicts are a type of their own, so "go", "wait" and
        "skip" are free to be behaviors.)"""
        schema = self.activity.schema
        meanings = {value: f"a value of the world state's {feature.name}" for feature in schema.features
                    for value in feature.values}
        meanings |= {feature.name: "a feature of the world state" for feature in schema.features}
        return meanings | {"none": "the world state's \"no behavior yet\""}

    def check_movable(self, name: str) -> None:
        if not self.is_created(name):
            raise TangyError(f"where {name} goes is part of {self.activity.title}'s rules; only a behavior this "
                             f"facility created can be moved")

    def set_location(self, name: str, location: str | None) -> BehaviorSpec:
        """Where a created behavior takes the robot (an activity's own behaviors go where its
        rules say)."""
        self.check_movable(name)
        _check_location(location)
        changes = self.changes(name)
        changes[CREATED] = {**changes[CREATED], "location": location}
        self._write(name, changes)
        return self.get(name)

    def delete(self, name: str, store: DemonstrationStore | None = None, *,
               with_demonstrations: bool = False) -> int:
        """Remove a behavior this facility created, and from ``store`` the demonstrations naming
        it — which stop the deletion unless ``with_demonstrations``. Returns how many went."""
        if name in self.defaults:
            raise TangyError(f"{name} is one of {self.activity.title}'s own behaviors: it cannot be deleted, "
                             f"only reset to its default")
        path = self._path(name)
        forgotten = 0
        if store is not None:
            schema = self.activity_for_facility().schema
            using = store.using(schema, name)
            if using and not with_demonstrations:
                raise TangyError(f"{name} appears in {len(using)} demonstrations in {store.path}: add "
                                 f"--with-demonstrations to delete them too")
            forgotten = store.forget(schema, name) if using else 0
        path.unlink()
        return forgotten

    def reset(self, name: str) -> BehaviorSpec:
        """Back to the default; a created behavior goes back to what it was created as."""
        changes = self.changes(name)
        if CREATED in changes:
            self._write(name, {CREATED: changes[CREATED]})
        else:
            self._path(name).unlink(missing_ok=True)
        return self.get(name)

    def customised(self, name: str) -> bool:
        return bool(set(self.changes(name)) - {BY, CREATED}) or self.is_created(name)

    def customised_by(self) -> dict[str, str]:
        """Each customised behavior and who last changed it ("" when nobody said)."""
        return {name: str(self.changes(name).get(BY, "")) for name in self.names() if self.customised(name)}

    def activity_for_facility(self) -> Activity:
        """The activity with this facility's created behaviors in its behavior set."""
        return with_created(self.activity, self.created())


def _teacher(by: str | None) -> str | None:
    return check_name(by, what="teacher's name") if by and by.strip() else None


def _check_location(location: str | None) -> None:
    if location is not None and location not in LOCATIONS:
        raise TangyError(f"unknown location {location!r}; choose front or player (or none: it stays)")


def facility_activity(registry: PluginRegistry, name: str, facility: Path | None) -> Activity:
    """The installed activity ``name`` as ``facility`` has it: with the behaviors it created."""
    return BehaviorLibrary(registry.activity(name), facility).activity_for_facility()
