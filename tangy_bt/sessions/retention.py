"""How long a facility keeps its sessions: ``FACILITY/settings.toml``'s ``[sessions]`` table.

    [sessions]
    keep_days = 365       # forget sessions older than this
    keep_sessions = 1000  # and all but the newest this many

Both are optional; with neither, every session is kept. A care home decides this with its
data-protection officer, so it lives in the facility folder (backed up and moved with it),
not in the program.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from tangy_bt import reading
from tangy_bt.errors import TangyError
from tangy_bt.facility_folder import FacilityFolder


@dataclass(frozen=True)
class Retention:
    keep_days: int | None = None
    keep_sessions: int | None = None


def _count(table: dict[str, object], key: str, where: Path) -> int | None:
    value = table.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise TangyError(f"{where}: [sessions] {key} must be a whole number, 1 or more, not {value!r}")
    return value


#: The facility's settings are a few lines of TOML.
MAX_SETTINGS_BYTES = 2**20


def facility_retention(facility: Path) -> Retention:
    """The facility's retention setting (keep everything when it has none)."""
    path = FacilityFolder(facility).settings
    if not path.exists():
        return Retention()
    try:
        document = tomllib.loads(reading.read_text(path, what="settings file", max_bytes=MAX_SETTINGS_BYTES))
    except tomllib.TOMLDecodeError as exc:
        raise TangyError(f"{path} is not valid TOML: {exc}") from None
    table = document.get("sessions", {})
    if not isinstance(table, dict):
        raise TangyError(f"{path}: [sessions] must be a table (keep_days, keep_sessions)")
    unknown = sorted(set(table) - {"keep_days", "keep_sessions"})
    if unknown:
        raise TangyError(f"{path}: [sessions] has no setting {unknown[0]!r} (keep_days, keep_sessions)")
    return Retention(_count(table, "keep_days", path), _count(table, "keep_sessions", path))
