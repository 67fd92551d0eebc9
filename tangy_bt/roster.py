"""Who takes part, as a facility writes it down: one ``name,seat`` per line.

Every printed thing (Bingo cards, Trivia paddles) and every roster the app keeps starts from
this file, so its rules and errors live in one place.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from tangy_bt.errors import TangyError

MAX_PLAYERS = 250


@dataclass(frozen=True)
class RosterEntry:
    name: str
    seat: int


def read_roster(path: Path, *, limit: int = MAX_PLAYERS) -> list[RosterEntry]:
    """A players file: one ``name,seat`` per line (a header line ``name,seat`` is allowed)."""
    try:
        lines = [line.strip() for line in Path(path).read_text(encoding="utf-8").splitlines() if line.strip()]
    except OSError as exc:
        raise TangyError(f"cannot read players {path}: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise TangyError(f"{path} is not a text file of 'name,seat' lines") from None
    if lines and lines[0].lower().replace(" ", "") == "name,seat":
        lines = lines[1:]
    players = []
    for number, line in enumerate(lines, start=1):
        name, _, seat = line.rpartition(",")
        if not name.strip() or not seat.strip().isdigit():
            raise TangyError(f"{path}, line {number}: expected 'name,seat', got {line[:60]!r}")
        players.append(RosterEntry(name.strip(), int(seat)))
    if not players or len(players) > limit:
        raise TangyError(f"{path}: list 1 to {limit} players")
    return players
