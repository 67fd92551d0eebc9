"""Likert questionnaires such as the residents' (paper Table 4): per statement, the median and
how many gave each answer, blanks counted apart (a resident may skip a statement).

The statements' wording comes from the file's header (a column may be the statement itself) or
from a small file of ``column,statement`` lines, so the table reads as the paper's.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tangy_bt.study.tables import PARTICIPANT, StudyError, csv_lines, read_table

POINTS = 5


@dataclass(frozen=True)
class StatementResult:
    column: str
    statement: str
    frequencies: dict[int, int]  # answer (1-5) -> how many
    blank: int

    @property
    def answered(self) -> int:
        return sum(self.frequencies.values())

    @property
    def median(self) -> float | None:
        values = [a for a, n in self.frequencies.items() for _ in range(n)]
        return statistics.median(values) if values else None

    def to_json(self) -> dict[str, Any]:
        return {"column": self.column, "statement": self.statement, "median": self.median,
                "frequencies": {str(a): n for a, n in self.frequencies.items()}, "answered": self.answered,
                "blank": self.blank}


def read_statements(path: Path) -> dict[str, str]:
    """``column,statement`` lines (a header ``column,statement`` is allowed)."""
    rows = [r for r in csv_lines(path) if any(r)]
    if rows and [c.strip().lower() for c in rows[0]] == ["column", "statement"]:
        rows = rows[1:]
    wording = {}
    for number, row in enumerate(rows, start=1):
        if len(row) != 2 or not row[0].strip() or not row[1].strip():
            raise StudyError(f"{path}, line {number}: expected 'column,statement'")
        wording[row[0].strip()] = row[1].strip()
    return wording


def read(path: Path, statements: dict[str, str] | None = None, *, points: int = POINTS) -> list[StatementResult]:
    table = read_table(path)
    columns = [c for c in table.columns if c != PARTICIPANT]
    if not columns:
        raise StudyError(f"{path}, line 1: no statement columns beside {PARTICIPANT}")
    unknown = sorted(set(statements or {}) - set(columns))
    if unknown:
        raise StudyError(f"the statements file names columns {', '.join(unknown)} that {path} does not have")
    results = []
    for column in columns:
        frequencies = dict.fromkeys(range(1, points + 1), 0)
        blank = 0
        for row in table.rows:
            answer = table.number(row, column, 1, points, blank=True)
            if answer is None:
                blank += 1
            else:
                frequencies[int(answer)] += 1
        results.append(StatementResult(column, (statements or {}).get(column, column), frequencies, blank))
    return results
