"""CSV cells a spreadsheet would run as a formula, made inert — and read back as typed.

A teacher named ``=HYPERLINK("http://…",A1)`` or a participant id ``@SUM(…)`` becomes a live
formula when a CSV the project wrote is opened in Excel or LibreOffice (OWASP "CSV Injection").
Every CSV the project writes therefore goes through :func:`writer` or :func:`guard_row`: a text
cell beginning with ``=``, ``+``, ``-``, ``@``, a tab or a carriage return gets a leading
apostrophe, which spreadsheets show as plain text (numbers are left alone: ``-1.5`` as a number
is no formula). The csv module quotes any cell holding a comma, a quote or a line break.

The project reads several of these files back (residents, demonstrations, questionnaire
sheets, Trivia questions), so the guard must round-trip: a cell that already begins with
apostrophes before such a character gets one more when written, and every reader strips one
(:func:`unguard`). A name typed with its own apostrophe before a formula character comes
back exactly; an apostrophe before anything else (``'Twas``) is never touched.

defusedcsv does the writing half but rewrites ``|`` inside cells and misses tab and carriage
return, and has no reading half; this is the few lines the round trip needs.
"""

from __future__ import annotations

import csv
import re
from collections.abc import Iterable
from typing import IO, Any

_NEEDS_GUARD = re.compile(r"'*[=+\-@\t\r]")
_GUARDED = re.compile(r"'+[=+\-@\t\r]")


def guard(value: Any) -> Any:
    """A cell as written: text that a spreadsheet would evaluate gets an apostrophe in front."""
    if isinstance(value, str) and _NEEDS_GUARD.match(value):
        return "'" + value
    return value


def unguard(value: str) -> str:
    """A cell as read: the apostrophe :func:`guard` added is taken off again."""
    return value[1:] if _GUARDED.match(value) else value


def guard_row(row: Iterable[Any]) -> list[Any]:
    """Every cell of ``row`` guarded (:func:`guard`), for writers other than :func:`writer`."""
    return [guard(value) for value in row]


class _GuardedWriter:
    def __init__(self, handle: IO[str]) -> None:
        self._writer = csv.writer(handle)

    def writerow(self, row: Iterable[Any]) -> Any:
        return self._writer.writerow(guard_row(row))

    def writerows(self, rows: Iterable[Iterable[Any]]) -> None:
        for row in rows:
            self.writerow(row)


def writer(handle: IO[str]) -> _GuardedWriter:
    """``csv.writer(handle)`` whose cells are guarded."""
    return _GuardedWriter(handle)
