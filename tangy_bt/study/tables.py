"""Reading a researcher's CSV so that every mistake is one line naming the file, the line and
the column: a questionnaire typed by hand from paper forms has typos, and the researcher must
find each one without reading a traceback."""

from __future__ import annotations

import csv
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from tangy_bt import csv_cells
from tangy_bt.errors import TangyError
from tangy_bt.reading import MB, read_text

#: A sheet of a few hundred participants is kilobytes.
MAX_BYTES = 16 * MB

PARTICIPANT = "participant"


class StudyError(TangyError):
    """A bad study file: the message names the file, line and column."""


@dataclass(frozen=True)
class Row:
    line: int  # the line in the file, counting the header as line 1
    cells: dict[str, str]


@dataclass(frozen=True)
class Table:
    path: Path
    columns: tuple[str, ...]
    rows: tuple[Row, ...]

    def where(self, row: Row, column: str | None = None) -> str:
        return f"{self.path}, line {row.line}" + (f", column {column}" if column else "")

    def participant(self, row: Row) -> str:
        value = row.cells.get(PARTICIPANT, "").strip()
        if not value:
            raise StudyError(f"{self.where(row, PARTICIPANT)}: the participant id is missing")
        return value

    def number(self, row: Row, column: str, low: float, high: float, *, whole: bool = True,
               blank: bool = False) -> float | None:
        """The cell as a number within ``[low, high]``; None for a blank cell where allowed."""
        text = row.cells.get(column, "").strip()
        if not text:
            if blank:
                return None
            raise StudyError(f"{self.where(row, column)}: the cell is empty")
        try:
            value = float(text)
        except ValueError:
            raise StudyError(f"{self.where(row, column)}: {text!r} is not a number") from None
        if whole and not value.is_integer():
            raise StudyError(f"{self.where(row, column)}: {text} is not a whole number")
        if not low <= value <= high:
            raise StudyError(f"{self.where(row, column)}: {text} is outside {low:g} to {high:g}")
        return value


def csv_lines(path: Path) -> list[list[str]]:
    """A study sheet's rows, read bounded (a spreadsheet may write a byte-order mark)."""
    text = read_text(path, what="study sheet", max_bytes=MAX_BYTES, error=StudyError, bom=True)
    try:
        return list(csv.reader(text.splitlines()))
    except csv.Error as exc:  # a field past the csv module's size limit
        raise StudyError(f"{path}: not a CSV file ({exc})") from None


def read_table(path: Path, required: Sequence[str] = (PARTICIPANT,)) -> Table:
    """A CSV with a header row holding at least ``required``; rows of blanks are skipped."""
    path = Path(path)
    lines = csv_lines(path)
    if not lines or not any(cell.strip() for cell in lines[0]):
        raise StudyError(f"{path} is empty: expected a header row with {', '.join(required)}")
    columns = tuple(cell.strip() for cell in lines[0])
    missing = [c for c in required if c not in columns]
    if missing:
        raise StudyError(f"{path}, line 1: the header has no column {', '.join(missing)}")
    rows = []
    for number, cells in enumerate(lines[1:], start=2):
        if not any(cell.strip() for cell in cells):
            continue
        if len(cells) > len(columns):
            raise StudyError(f"{path}, line {number}: {len(cells)} cells but the header has {len(columns)} columns")
        rows.append(Row(number, dict(zip(columns, (csv_cells.unguard(cell) for cell in cells)))))
    if not rows:
        raise StudyError(f"{path} has a header but no responses")
    table = Table(path, columns, tuple(rows))
    seen: dict[str, int] = {}
    for row in rows:
        who = table.participant(row)
        if who in seen:
            raise StudyError(f"{table.where(row, PARTICIPANT)}: participant {who} already answered on line {seen[who]}")
        seen[who] = row.line
    return table
