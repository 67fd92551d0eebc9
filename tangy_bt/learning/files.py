"""Demonstration files: CSV and JSON Lines, one (world state, behavior) pair per row.

Columns are the schema's feature names (``tangy schema``), then ``behavior``, ``teacher``,
``session`` and ``t``; an optional ``count`` repeats a row (the paper's Table 3 is a file of
counts) and ``table_row`` is a note that is ignored. Every row is checked before anything is
used, and a bad row is refused with its line, its column and the values the column allows.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tangy_bt import csv_cells
from tangy_bt.atomic_files import atomic_writer
from tangy_bt.errors import SchemaError, TangyError
from tangy_bt.names import check_name
from tangy_bt.reading import MB, parse_json, read_text
from tangy_bt.world import Schema

META_COLUMNS = ("behavior", "teacher", "session", "t")
OPTIONAL_COLUMNS = ("count", "table_row")
MAX_BYTES = 64 * MB
#: The most copies one row may stand for: a policy holds at most a million pairs in all.
MAX_COUNT = 1_000_000
MAX_DIGITS = 40  # "t" and "count": int() of 5000 digits is an error, float() of them infinity


@dataclass(frozen=True)
class Row:
    """One pair as read from a file (``count`` copies of it)."""

    state: dict[str, str]
    behavior: str
    teacher: str
    session: str
    t: float
    count: int = 1


def columns(schema: Schema) -> list[str]:
    return [*schema.feature_names, *META_COLUMNS]


def _records(path: Path) -> Iterator[tuple[int, dict[str, Any]]]:
    """(line number, record) pairs from a .csv or .jsonl file."""
    text = read_text(path, what="demonstrations", max_bytes=MAX_BYTES)
    lines = enumerate(io.StringIO(text, newline=""), start=1)  # split as the file reader would
    if path.suffix == ".jsonl":
        for number, line in lines:
            if line.strip():
                record = parse_json(line, where=f"{path}, line {number}")
                if not isinstance(record, dict):
                    raise TangyError(f"{path}, line {number}: expected a JSON object")
                yield number, record
        return
    numbered = ((n, line) for n, line in lines if not line.startswith("#"))
    first = next(numbered, None)
    if first is None:
        return
    header_line, header = first
    names = _csv_values(header, f"{path}, line {header_line}")
    for number, line in numbered:
        if not line.strip():
            continue
        values = _csv_values(line, f"{path}, line {number}")
        if len(values) != len(names):
            raise TangyError(f"{path}, line {number}: {len(values)} values for {len(names)} columns")
        yield number, dict(zip(names, values))


def _csv_values(line: str, where: str) -> list[str]:
    try:
        return [csv_cells.unguard(value) for value in next(csv.reader([line]))]
    except csv.Error as exc:  # a NUL byte, a field past the csv module's size limit
        raise TangyError(f"{where}: not a CSV line ({exc})") from None


def _number(record: dict[str, Any], column: str, default: str, where: str) -> str:
    value = str(record.get(column) or default)
    if len(value) > MAX_DIGITS:
        raise TangyError(f"{where}, column '{column}': a number of {len(value)} characters; not a real value")
    return value


def _row(schema: Schema, record: dict[str, Any], where: str) -> Row:
    known = {*schema.feature_names, *META_COLUMNS, *OPTIONAL_COLUMNS}
    for column in record:
        if column not in known:
            raise TangyError(f"{where}: unknown column '{column}'; columns are: {', '.join(columns(schema))}")
    for column in (*schema.feature_names, "behavior"):
        if record.get(column) in (None, ""):
            raise TangyError(f"{where}, column '{column}': missing")
    state = {}
    for feature in schema.features:
        try:
            state[feature.name] = feature.check(record[feature.name])
        except SchemaError as exc:
            raise TangyError(f"{where}, column '{feature.name}': {exc}") from None
    try:
        behavior = schema.check_behavior(record["behavior"])
    except SchemaError as exc:
        raise TangyError(f"{where}, column 'behavior': {exc}") from None
    try:
        t = float(_number(record, "t", "0", where))
        count = int(_number(record, "count", "1", where))
    except (TypeError, ValueError):
        raise TangyError(f"{where}: 't' must be a number of seconds and 'count' a whole number") from None
    if not math.isfinite(t):
        raise TangyError(f"{where}, column 't': must be a number of seconds, not {t}")
    if not 1 <= count <= MAX_COUNT:
        raise TangyError(f"{where}, column 'count': must be from 1 to {MAX_COUNT}")
    try:
        teacher = check_name(str(record.get("teacher") or "unknown"), what="teacher's name")
    except TangyError as exc:
        raise TangyError(f"{where}, column 'teacher': {exc}") from None
    return Row(state, behavior, teacher, str(record.get("session") or ""), t, count)


def read(path: Path, schema: Schema) -> list[Row]:
    """Every row of a .csv or .jsonl file, all checked, or an error naming the first bad one."""
    path = Path(path)
    if path.suffix not in (".csv", ".jsonl"):
        raise TangyError(f"{path}: demonstrations are read from .csv or .jsonl files")
    rows = [_row(schema, record, f"{path}, line {number}") for number, record in _records(path)]
    if not rows:
        raise TangyError(f"{path} holds no demonstrations")
    return rows


def write_counts(path: Path, schema: Schema, counts: Iterable[tuple[dict[str, str], str, int]], *,
                 teacher: str) -> int:
    """Write pairs as CSV with a ``count`` column (one line per distinct pair, as Table 3 is):
    the compact form an activity ships its starter demonstrations in. Returns the pairs."""
    total = 0
    with atomic_writer(path, newline="") as handle:
        writer = csv_cells.writer(handle)
        writer.writerow([*schema.feature_names, "behavior", "teacher", "count"])
        for state, behavior, n in counts:
            writer.writerow([*(state[f] for f in schema.feature_names), behavior, teacher, n])
            total += n
    return total


def write(path: Path, schema: Schema, rows: Iterable[Row]) -> int:
    """Write rows as .csv or .jsonl (one line per pair); returns how many pairs were written."""
    path = Path(path)
    names = columns(schema)
    written = 0
    with atomic_writer(path, newline="") as handle:
        writer = csv_cells.writer(handle) if path.suffix == ".csv" else None
        if writer is not None:
            writer.writerow(names)
        for row in rows:
            values = [*(row.state[f] for f in schema.feature_names), row.behavior, row.teacher, row.session, row.t]
            for _ in range(row.count):
                if writer is not None:
                    writer.writerow(values)
                else:
                    handle.write(json.dumps(dict(zip(names, values))) + "\n")
                written += 1
    return written
