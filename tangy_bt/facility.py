"""Where a facility's own files live: its behaviors, its activities' content (Trivia's
questions), its rosters. One folder per facility, so it can be backed up or moved whole."""

from __future__ import annotations

import os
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
