"""A facility's trained policies: every one kept, per activity, with when it was trained, from
how many demonstrations, whose they were and the seed, and which one is current.

    FACILITY/policies/ACTIVITY/20261215T060102Z.json   one policy file (tangy_bt.learning.policy_file)
    FACILITY/policies/ACTIVITY/index.json               what each one is, and the current one

Training again never replaces a policy, so a facility can go back to last week's. The policy
file is written whole (atomically) before the index names it, and the index is replaced whole:
a full disk or a kill leaves the index naming only whole files and the current policy as it
was. A facility from before kept one ``FACILITY/policies/ACTIVITY.json``; it is listed too,
and stays current until another is trained.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.local_time import in_local_time
from tangy_bt.reading import read_json

if TYPE_CHECKING:
    from tangy_bt.learning.demonstrations import Demonstrations
    from tangy_bt.learning.policy import ActivityPolicy, Progress

INDEX = "index.json"
INDEX_FORMAT = "tangy_bt.policies"
STAMP = "%Y%m%dT%H%M%SZ"
#: The ``source`` of a policy trained from the activity's own demonstrations.
BUILT_IN = "built-in demonstrations"
#: The ``source`` of the one policy a facility kept before policies were kept by date.
SINGLE_FILE = "kept before policies were dated"
_FIELDS = {"file": str, "trained_at": str, "demonstrations": int, "situations": int, "teachers": list,
           "source": str, "seed": int, "trees": int}


@dataclass(frozen=True)
class TrainedPolicy:
    """One trained policy, as a list of them (``tangy policy list``, a chooser) shows it."""

    activity: str
    path: Path
    trained_at: datetime  # UTC
    demonstrations: int
    situations: int
    #: Whose demonstrations it learned from, in order (empty: built in, or not known).
    teachers: tuple[str, ...]
    #: Where the demonstrations came from: the facility's store, a file, or the built-in ones.
    source: str
    seed: int
    trees: int
    current: bool = False

    @property
    def name(self) -> str:
        return self.path.name

    def describe(self) -> str:
        who = f"by {', '.join(self.teachers)}" if self.teachers else f"({self.source})"
        return (f"{self.trained_at:%Y-%m-%d %H:%M} UTC: {self.demonstrations} demonstrations in {self.situations} "
                f"situations {who}, seed {self.seed}")

    def in_words(self) -> str:
        """For a caregiver choosing what Tangy plays from: when, from how much, by whom."""
        who = f" by {', '.join(self.teachers)}" if self.teachers else ""
        return f"Trained {in_local_time(self.trained_at)} from {self.demonstrations} demonstrations{who}"

    def to_json(self) -> dict[str, Any]:
        return {"file": self.name, "trained_at": self.trained_at.strftime(STAMP), "demonstrations": self.demonstrations,
                "situations": self.situations, "teachers": list(self.teachers), "source": self.source,
                "seed": self.seed, "trees": self.trees}


class PolicyShelf:
    """One activity's trained policies in one facility."""

    def __init__(self, folder: FacilityFolder, activity: str) -> None:
        self.activity = activity
        self.folder = folder.policies(activity)
        self.index_path = self.folder / INDEX
        self.single_file = folder.single_policy(activity)

    # reading ------------------------------------------------------------------------------------
    def _index(self) -> tuple[str | None, list[dict[str, Any]]]:
        if not self.index_path.exists():
            return None, []
        document = read_json(self.index_path, what="policy index")
        entries = document.get("policies") if isinstance(document, dict) else None
        current = document.get("current") if isinstance(document, dict) else None
        if (document.get("format") != INDEX_FORMAT or not isinstance(entries, list)
                or not (current is None or isinstance(current, str))
                or not all(isinstance(e, dict) and all(isinstance(e.get(k), t) for k, t in _FIELDS.items())
                           for e in entries)):
            raise TangyError(f"{self.index_path} is damaged: it is not a tangy policy index")
        return current, entries

    def _entry(self, entry: dict[str, Any], current: bool) -> TrainedPolicy:
        try:
            when = datetime.strptime(entry["trained_at"], STAMP).replace(tzinfo=UTC)
        except ValueError:
            raise TangyError(f"{self.index_path} is damaged: {entry['trained_at']!r} is not a time") from None
        return TrainedPolicy(self.activity, self.folder / Path(entry["file"]).name, when, entry["demonstrations"],
                             entry["situations"], tuple(str(t) for t in entry["teachers"]), entry["source"],
                             entry["seed"], entry["trees"], current)

    def _single(self, current: bool) -> TrainedPolicy:
        from tangy_bt.learning import policy_file

        when = datetime.fromtimestamp(self.single_file.stat().st_mtime, UTC).replace(microsecond=0)
        try:
            facts = policy_file.facts(self.single_file)
        except TangyError as exc:  # still listed: loading it says what is wrong, and training replaces it
            return TrainedPolicy(self.activity, self.single_file, when, 0, 0, (), f"{SINGLE_FILE}; {exc}", 0, 0,
                                 current)
        return TrainedPolicy(self.activity, self.single_file, when, facts["demonstrations"], facts["situations"],
                             (), SINGLE_FILE, facts["seed"], facts["trees"], current)

    def newest_first(self) -> list[TrainedPolicy]:
        """Every kept policy whose file is there, newest first; the current one says so."""
        current, entries = self._index()
        kept = [e for e in entries if (self.folder / Path(e["file"]).name).is_file()]
        current = current if any(e["file"] == current for e in kept) else None
        found = [(self._entry(e, e["file"] == current), order) for order, e in enumerate(kept)]
        if self.single_file.is_file():
            found.append((self._single(current is None), -1))
        return [p for p, _ in sorted(found, key=lambda kept: (kept[0].trained_at, kept[1]), reverse=True)]

    def current(self) -> TrainedPolicy | None:
        """The policy the facility plays (None: none trained, the built-in demonstrations)."""
        return next((p for p in self.newest_first() if p.current), None)

    def named(self, name: str) -> TrainedPolicy:
        found = self.newest_first()
        for policy in found:
            if policy.name == name:
                return policy
        kept = ", ".join(p.name for p in found) or "none yet"
        raise TangyError(f"no {self.activity} policy {name!r} in this facility (kept: {kept})")

    # writing ------------------------------------------------------------------------------------
    def keep(self, policy: ActivityPolicy, *, teachers: Sequence[str], source: str,
             now: datetime | None = None) -> TrainedPolicy:
        """Write ``policy`` as a new file, then make it the current one."""
        from tangy_bt.learning import policy_file

        _, entries = self._index()  # a damaged index is said before anything is written
        when = (now or datetime.now(UTC)).astimezone(UTC).replace(microsecond=0)
        path, number = self.folder / f"{when.strftime(STAMP)}.json", 1
        while path.exists():  # trained twice within a second: each is kept
            number += 1
            path = self.folder / f"{when.strftime(STAMP)}-{number}.json"
        policy_file.save(policy, path)
        demos = policy.demonstrations_
        kept = TrainedPolicy(self.activity, path, when, len(demos), len(demos.by_state()), tuple(teachers), source,
                             policy.random_state, policy.n_estimators, current=True)
        self._write_index(path.name, [*entries, kept.to_json()])
        return kept

    def use(self, name: str) -> TrainedPolicy:
        """Make a kept policy the current one (the single old file too: an index naming no dated
        file leaves it current)."""
        self.named(name)
        _, entries = self._index()
        self._write_index(name, entries)
        return self.named(name)

    def _write_index(self, current: str, entries: list[dict[str, Any]]) -> None:
        write_text_atomic(self.index_path, json.dumps({"format": INDEX_FORMAT, "current": current,
                                                        "policies": entries}, indent=1))


def train_and_keep(root: Path, demos: Demonstrations, *, teachers: Sequence[str], source: str, seed: int = 0,
                   progress: Progress | None = None, out: Path | None = None
                   ) -> tuple[ActivityPolicy, TrainedPolicy | None]:
    """Train a policy and keep it in the facility as the current one (or, with ``out``, write
    it to that file only). A function of plain data, so the app runs it in a worker process."""
    from tangy_bt.learning import policy_file
    from tangy_bt.learning.policy import train

    policy = train(demos, seed=seed, progress=progress)
    if out is not None:
        policy_file.save(policy, out)
        return policy, None
    return policy, PolicyShelf(FacilityFolder(root), demos.schema.activity).keep(policy, teachers=teachers,
                                                                                  source=source)
