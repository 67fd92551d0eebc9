"""Who takes part, as a facility writes it down: one ``name,seat`` per line.

Every printed thing (Bingo cards, Trivia paddles), the residents the app keeps for a facility
(``FACILITY/residents.csv``) and the people of a simulated room start from this format, so its
rules and errors live in one place.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from tangy_bt import csv_cells
from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.names import check_name
from tangy_bt.reading import MB, read_text

MAX_PLAYERS = 250
MAX_BYTES = MB  # 250 names of 40 characters fit 200 times over


@dataclass(frozen=True)
class RosterEntry:
    """One resident of the facility's roster: the name the robot says and the seat it goes to."""

    name: str
    seat: int


def read_roster(path: Path, *, limit: int = MAX_PLAYERS) -> list[RosterEntry]:
    """A residents file: one ``name,seat`` per line (a header line ``name,seat`` is allowed)."""
    text = read_text(path, what="residents file", max_bytes=MAX_BYTES, bom=True)
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    if lines and lines[0].lower().replace(" ", "") == "name,seat":
        lines = lines[1:]
    players = []
    for number, line in enumerate(lines, start=1):
        name, _, seat = line.rpartition(",")
        seat = seat.strip()
        if not name.strip() or not (seat.isascii() and seat.isdigit() and len(seat) <= 4):
            raise TangyError(f"{path}, line {number}: expected 'name,seat', got {line[:60]!r}")
        players.append(RosterEntry(csv_cells.unguard(name.strip()), int(seat)))
    try:
        return check_roster(players, limit=limit)
    except TangyError as exc:
        raise TangyError(f"{path}: {exc}") from None


def check_roster(entries: Sequence[RosterEntry], *, limit: int = MAX_PLAYERS) -> list[RosterEntry]:
    """The same rules for a file and for what a caregiver typed: a name, a seat from 1, one
    resident per seat."""
    if not entries or len(entries) > limit:
        raise TangyError(f"list 1 to {limit} players")
    seen: dict[int, str] = {}
    for entry in entries:
        name = check_name(entry.name, what="resident's name")
        if "," in name:
            raise TangyError(f"a resident's name must be written without commas: {name!r}")
        if entry.seat < 1:
            raise TangyError(f"{name}: seats are numbered from 1, not {entry.seat}")
        if entry.seat in seen:
            raise TangyError(f"seat {entry.seat} is given to both {seen[entry.seat]} and {name}")
        seen[entry.seat] = name
    return [RosterEntry(e.name.strip(), e.seat) for e in entries]


def residents_file(facility: Path) -> Path:
    """Where the facility keeps its roster, so every reader and writer agrees on one file."""
    return FacilityFolder(Path(facility)).residents


def facility_residents(facility: Path) -> list[RosterEntry] | None:
    """The facility's residents as the app keeps them; None when none were saved yet."""
    path = residents_file(facility)
    return read_roster(path) if path.exists() else None


def write_roster(path: Path, entries: Sequence[RosterEntry]) -> list[RosterEntry]:
    """Check, then replace the file in one step (a temporary file and a rename): a crash
    halfway leaves the old list, never half a list."""
    checked = check_roster(entries)
    write_text_atomic(path, "name,seat\n" + "".join(f"{csv_cells.guard(e.name)},{e.seat}\n" for e in checked))
    return checked
