"""One facility: its folder, its demonstrations store, and what both front ends do with them.

The command line and the app used to build the folder's paths and open the store each in its
own way (eleven places), train in three and write demonstrations in two; a change to any of
them had to be made everywhere. Here they are done once: teach (a demonstration writer),
undo and relabel, train and keep policies, find the files a game needs, look after behaviors
and residents, and measure the teachers for a study. Nothing heavy is imported until a verb
needs it, so the command line still starts quickly.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tangy_bt.errors import TangyError
from tangy_bt.facility.policies import BUILT_IN, PolicyShelf, TrainedPolicy, train_and_keep
from tangy_bt.facility_folder import FacilityFolder

if TYPE_CHECKING:
    from tangy_bt.activity import Activity
    from tangy_bt.behaviors.library import BehaviorLibrary
    from tangy_bt.learning.demonstrations import Demonstrations
    from tangy_bt.learning.policy import ActivityPolicy, Progress
    from tangy_bt.learning.store import DemonstrationStore, Pair
    from tangy_bt.learning.writer import DemonstrationWriter
    from tangy_bt.registry import PluginRegistry
    from tangy_bt.roster import RosterEntry
    from tangy_bt.world import Schema

#: The ``source`` of a policy trained from the facility's own store.
TAUGHT_HERE = "this facility's demonstrations"
#: What ``--policy`` takes for the facility's current policy.
CURRENT = "current"


class Facility:
    """``store``: another demonstrations store than the facility's own (``--store``)."""

    def __init__(self, root: Path | None = None, registry: PluginRegistry | None = None, *,
                 store: Path | None = None) -> None:
        self.folder = FacilityFolder.at(root)
        self._registry = registry
        self.store_path = Path(store) if store is not None else self.folder.store
        self._store: DemonstrationStore | None = None
        self._opening = threading.Lock()

    @property
    def root(self) -> Path:
        return self.folder.root

    @property
    def registry(self) -> PluginRegistry:
        if self._registry is None:
            from tangy_bt.registry import load_plugins

            self._registry = load_plugins()
        return self._registry

    # activities and their behaviors ----------------------------------------------------------------
    def activity(self, name: str) -> Activity:
        """The activity as this facility has it, with the behaviors it created."""
        from tangy_bt.behaviors.library import facility_activity

        return facility_activity(self.registry, name, self.root)

    def library(self, name: str) -> BehaviorLibrary:
        """Where the activity's behaviors are customised and created."""
        from tangy_bt.behaviors.library import BehaviorLibrary

        return BehaviorLibrary(self.registry.activity(name), self.root)

    def delete_behavior(self, activity: str, name: str, *, with_demonstrations: bool = False) -> int:
        """Delete a created behavior; returns how many demonstrations naming it went with it."""
        library = self.library(activity)
        library.get(name)  # a behavior that does not exist is named before anything is opened
        if name in library.defaults or not self.store_path.exists():
            library.delete(name)  # an activity's own: refused with the reason
            return 0
        return library.delete(name, self.store, with_demonstrations=with_demonstrations)

    # the residents and the room --------------------------------------------------------------------
    def residents(self) -> list[RosterEntry] | None:
        """The residents the facility saved (None: none yet)."""
        from tangy_bt.roster import facility_residents

        return facility_residents(self.root)

    def save_residents(self, entries: Sequence[RosterEntry]) -> list[RosterEntry]:
        from tangy_bt.roster import write_roster

        return write_roster(self.folder.residents, entries)

    def residents_named(self, given: str | None) -> list[RosterEntry] | None:
        """Who takes part: a ``name,seat`` file, ``facility`` for the saved residents, or None."""
        from tangy_bt.roster import read_roster

        if given is None:
            return None
        if given == "facility":
            found = self.residents()
            if found is None:
                raise TangyError(f"no residents saved for this facility yet ({self.folder.residents}): "
                                 "list them in the app (tangy app) or give a 'name,seat' file")
            return found
        return read_roster(Path(given))

    def room_file(self) -> Path | None:
        """The facility's own room file, if it made one (``tangy room template``)."""
        return self.folder.room if self.folder.room.is_file() else None

    # the demonstrations store ----------------------------------------------------------------------
    @property
    def store(self) -> DemonstrationStore:
        """The store, opened the first time it is needed (and its folder made)."""
        with self._opening:
            if self._store is None:
                from tangy_bt.atomic_files import write_error
                from tangy_bt.learning.store import DemonstrationStore

                if self.store_path.suffix != ".db":
                    raise TangyError(f"a demonstrations store is a .db file, not {self.store_path.name}")
                try:
                    self.store_path.parent.mkdir(parents=True, exist_ok=True)
                except OSError as exc:
                    raise write_error(self.store_path, exc) from None
                self._store = DemonstrationStore(self.store_path)
            return self._store

    def has_store(self) -> bool:
        return self.store_path.exists()

    def close(self) -> None:
        with self._opening:
            if self._store is not None:
                self._store.close()
                self._store = None

    def __enter__(self) -> Facility:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # teaching --------------------------------------------------------------------------------------
    def writer(self, schema: Schema, *, teacher: str, session: str) -> DemonstrationWriter:
        """The one way a demonstration is written: by a teaching session, or a supervised game's pick."""
        from tangy_bt.learning.writer import DemonstrationWriter

        return DemonstrationWriter(self.store, schema, teacher=teacher, session=session)

    def undo(self, activity: str, pair_id: int) -> Pair:
        return self.store.delete(activity, pair_id)

    def relabel(self, schema: Schema, pair_id: int, behavior: str) -> Pair:
        return self.store.relabel(schema, pair_id, behavior)

    def taught(self, activity: Activity, teachers: Sequence[str] | None = None
               ) -> tuple[Demonstrations, tuple[str, ...]]:
        """The facility's demonstrations of an activity and whose they are (none: refused)."""
        store = self.store
        demos = store.demonstrations(activity.schema, teachers=teachers)
        if not len(demos):
            who = f" by {', '.join(teachers)}" if teachers else ""
            raise TangyError(f"no {activity.title} demonstrations{who} yet: teach some on the Teach page first")
        found = store.teachers(activity.name)
        return demos, tuple(t for t in found if not teachers or t in teachers)

    def training_data(self, activity: Activity, given: Path | None = None, teachers: Sequence[str] | None = None
                      ) -> tuple[Demonstrations, tuple[str, ...], str]:
        """Demonstrations to train from, whose they are and where they came from: a store (.db),
        a .csv / .jsonl file, or (``given`` None) the activity's built-in ones."""
        from tangy_bt.learning import files as demo_files
        from tangy_bt.learning.store import DemonstrationStore, load_demonstrations

        if given is None:
            return activity.default_demonstrations(), (), BUILT_IN
        demos = load_demonstrations(given, activity.schema, teachers=teachers)
        if Path(given).suffix == ".db":
            with DemonstrationStore(given) as store:
                found = store.teachers(activity.name)
        else:
            found = sorted({r.teacher for r in demo_files.read(given, activity.schema)})
        return demos, tuple(t for t in found if not teachers or t in teachers), str(given)

    # trained policies ------------------------------------------------------------------------------
    def train(self, demos: Demonstrations, *, teachers: Sequence[str], source: str, seed: int = 0,
              progress: Progress | None = None, out: Path | None = None
              ) -> tuple[ActivityPolicy, TrainedPolicy | None]:
        """Train, and keep the policy as the activity's current one (``out``: write it there instead)."""
        return train_and_keep(self.root, demos, teachers=teachers, source=source, seed=seed, progress=progress,
                              out=out)

    def policies(self, activity: str) -> list[TrainedPolicy]:
        """The activity's trained policies, newest first."""
        return PolicyShelf(self.folder, activity).newest_first()

    def current_policy(self, activity: str) -> TrainedPolicy | None:
        """The policy the facility plays (None: nothing trained, the built-in demonstrations)."""
        return PolicyShelf(self.folder, activity).current()

    def policy_file(self, activity: str, given: Path | None) -> Path | None:
        """The policy file a game plays: ``given``, or for ``current`` the facility's current one."""
        if given is None or str(given) != CURRENT or given.exists():
            return given
        current = self.current_policy(activity)
        if current is None:
            raise TangyError(f"no {activity} policy trained in this facility yet: 'tangy train {activity}' first")
        return current.path

    def use_policy(self, activity: str, name: str) -> TrainedPolicy:
        return PolicyShelf(self.folder, activity).use(name)

    # studies ---------------------------------------------------------------------------------------
    def teacher_measures(self, activity: str) -> list[Any]:
        """Each teacher's pairs, customisations and teaching time (``tangy study teachers``)."""
        from tangy_bt.study import measures

        if not self.has_store():
            raise TangyError(f"no demonstrations store at {self.store_path}")
        library = self.library(activity)
        return measures.teachers(self.store.pairs(library.activity.name), library.customised_by())
