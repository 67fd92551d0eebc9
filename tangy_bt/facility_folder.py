"""Where each of a facility's files lives: one folder per facility, so it can be backed up or
moved whole.

The names are here, at the bottom of the core, because the runtime finds a facility's created
behaviors and the sessions module its records without depending on the application layer
above them (:class:`tangy_bt.facility.Facility`, which owns the folder and is the only thing
the command line and the app ask for a path).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

FACILITY_ENV = "TANGY_FACILITY"
FACILITY_HELP = f"the facility folder (default ${FACILITY_ENV} or ~/.local/share/tangy_bt/facility)"


def default_facility() -> Path:
    """``$TANGY_FACILITY``, else the user's data folder."""
    given = os.environ.get(FACILITY_ENV)
    if given:
        return Path(given)
    base = Path(os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share")
    return base / "tangy_bt" / "facility"


@dataclass(frozen=True)
class FacilityFolder:
    """Every file and folder of one facility, by what it holds."""

    root: Path

    @classmethod
    def at(cls, given: Path | None) -> FacilityFolder:
        """The folder given, else :func:`default_facility`."""
        return cls(Path(given) if given is not None else default_facility())

    @property
    def residents(self) -> Path:
        """Who takes part, ``name,seat`` per line (:mod:`tangy_bt.roster`)."""
        return self.root / "residents.csv"

    def behaviors(self, activity: str) -> Path:
        """The activity's customised and created behaviors, one JSON file each."""
        return self.root / "behaviors" / activity

    @property
    def room(self) -> Path:
        """The facility's own room (``tangy room template``)."""
        return self.root / "room.toml"

    @property
    def store(self) -> Path:
        """Every demonstration taught here, for every activity."""
        return self.root / "demonstrations.db"

    def policies(self, activity: str) -> Path:
        """The activity's trained policies, one file each, and the index saying which is current."""
        return self.root / "policies" / activity

    def single_policy(self, activity: str) -> Path:
        """Where a facility kept its one policy per activity before policies were kept by date."""
        return self.root / "policies" / f"{activity}.json"

    @property
    def sessions(self) -> Path:
        """Every game's and teaching session's record (:mod:`tangy_bt.sessions`)."""
        return self.root / "sessions"

    @property
    def settings(self) -> Path:
        """The facility's own settings (how long sessions are kept)."""
        return self.root / "settings.toml"

    @property
    def robot(self) -> Path:
        """The facility's robot profile (``tangy robot template``): how Tangy reaches it over ROS."""
        return self.root / "robot.toml"

    def form_choices(self, page: str) -> Path:
        """A page's last choices (the Facilitate form opens as the caregiver left it)."""
        return self.root / "app" / f"{page}.json"

    @property
    def uploads(self) -> Path:
        """Files caregivers uploaded in the app, under names the app chose."""
        return self.root / "uploads"

    @property
    def study(self) -> Path:
        """Questionnaire answers and the facility's own statements."""
        return self.root / "study"

    def study_sheet(self, kind: str) -> Path:
        """One questionnaire's answers (``sus``, ``tlx``, ``residents``), a row per participant."""
        return self.study / f"{kind}.csv"

