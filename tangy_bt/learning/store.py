"""The demonstrations store: one SQLite file per facility, every pair durable on return.

Caregivers' teaching time is precious: a pair the teaching call acknowledged must survive the
laptop being switched off the next moment. The store runs in WAL mode with ``synchronous=FULL``
and commits each recorded pair before the call returns. Imports are one transaction: a file
with one bad row adds nothing.

It also keeps a supervised game's verdicts (let go, skip, pick), each under the *basis* it was
given against (the policy the game started from: ``built-in`` or a policy file's digest), and
every refit made from them: which verdicts (all of that basis up to ``last_verdict``) went into
which policy, and which refit was in play when each verdict was given.
"""

from __future__ import annotations

import dataclasses
import json
import sqlite3
import threading
import time
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tangy_bt.atomic_files import refuses_writes, write_error
from tangy_bt.errors import TangyError
from tangy_bt.learning import files as demo_files
from tangy_bt.learning.demonstrations import Demonstrations, read_file
from tangy_bt.learning.verdicts import VerdictKind, VerdictRecord
from tangy_bt.world import Schema

STORE_VERSION = 1

_SCHEMA_SQL = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS schemas (activity TEXT PRIMARY KEY, version INTEGER NOT NULL, schema TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS pairs (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    activity TEXT NOT NULL,
    state TEXT NOT NULL,
    behavior TEXT NOT NULL,
    teacher TEXT NOT NULL,
    session TEXT NOT NULL,
    t REAL NOT NULL,
    recorded_at REAL NOT NULL
);
CREATE INDEX IF NOT EXISTS pairs_by_activity ON pairs (activity, teacher);
CREATE TABLE IF NOT EXISTS verdicts (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    activity TEXT NOT NULL,
    basis TEXT NOT NULL,
    game TEXT NOT NULL,
    caregiver TEXT NOT NULL,
    state TEXT NOT NULL,
    drawn TEXT NOT NULL,
    kind TEXT NOT NULL,
    picked TEXT,
    probabilities TEXT NOT NULL,
    excluded TEXT NOT NULL,
    untaught INTEGER NOT NULL,
    policy INTEGER,
    recorded_at REAL NOT NULL
);
CREATE INDEX IF NOT EXISTS verdicts_by_basis ON verdicts (activity, basis);
CREATE TABLE IF NOT EXISTS refits (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    activity TEXT NOT NULL,
    basis TEXT NOT NULL,
    game TEXT NOT NULL,
    verdicts INTEGER NOT NULL,
    last_verdict INTEGER NOT NULL,
    made_at REAL NOT NULL
);
"""


@dataclass(frozen=True)
class Pair:
    """One recorded demonstration."""

    id: int
    state: dict[str, str]
    behavior: str
    teacher: str
    session: str
    t: float
    #: When it was saved (seconds since the epoch): teaching time, for studies.
    recorded_at: float = 0.0

    def as_row(self) -> demo_files.Row:
        return demo_files.Row(self.state, self.behavior, self.teacher, self.session, self.t)


class DemonstrationStore:
    """All demonstrations of one facility, for any number of activities."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        try:
            self._db = _Connection(sqlite3.connect(self.path, isolation_level=None, check_same_thread=False))
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=FULL")
            self._db.executescript(_SCHEMA_SQL)
            found = self._db.fetchone("SELECT value FROM meta WHERE key='store_version'")
        except sqlite3.DatabaseError as exc:
            refused = refuses_writes(self.path.parent)
            if refused is not None:
                raise write_error(self.path, refused) from None
            raise TangyError(f"{self.path} is not a tangy demonstrations store ({exc})") from None
        if found is None:
            self._db.execute("INSERT INTO meta VALUES ('store_version', ?)", (str(STORE_VERSION),))
        elif int(found[0]) != STORE_VERSION:
            raise TangyError(f"{self.path} is a version {found[0]} store; this tangy_bt reads version {STORE_VERSION}")

    def close(self) -> None:
        self._db.close()

    def __enter__(self) -> DemonstrationStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _check_schema(self, schema: Schema) -> None:
        stored = self._db.fetchone("SELECT version, schema FROM schemas WHERE activity=?", (schema.activity,))
        if stored is None:
            self._db.execute("INSERT INTO schemas VALUES (?, ?, ?)",
                             (schema.activity, schema.version, json.dumps(schema.to_dict())))
            return
        recorded = json.loads(stored[1])
        if recorded == schema.to_dict():
            return
        if stored[0] != schema.version or [f["name"] for f in recorded["features"]] != list(schema.feature_names):
            raise TangyError(
                f"{self.path} holds {schema.activity} demonstrations of schema version {stored[0]}; "
                f"this install uses version {schema.version}"
            )
        # the facility created or deleted a behavior: the store records the set now in use
        self._db.execute("UPDATE schemas SET schema=? WHERE activity=?",
                         (json.dumps(schema.to_dict()), schema.activity))

    def behavior_set(self, activity: str) -> list[str]:
        """The behaviors of the schema the store last recorded pairs under (none yet: [])."""
        stored = self._db.fetchone("SELECT schema FROM schemas WHERE activity=?", (activity,))
        return list(json.loads(stored[0])["behaviors"]) if stored else []

    def record(self, schema: Schema, state: dict[str, str], behavior: str, *, teacher: str, session: str,
               t: float) -> Pair:
        """Store one pair; it is on disk when this returns."""
        state = schema.validate(state)
        schema.check_behavior(behavior)
        now = time.time()
        with self._transaction():
            self._check_schema(schema)
            cursor = self._db.execute(
                "INSERT INTO pairs (activity, state, behavior, teacher, session, t, recorded_at) "
                "VALUES (?, ?, ?, ?, ?, ?, ?)",
                (schema.activity, json.dumps(state), behavior, teacher, session, t, now))
        return Pair(int(cursor.lastrowid or 0), state, behavior, teacher, session, t, now)

    def _transaction(self) -> _Transaction:
        return _Transaction(self._db)

    def pairs(self, activity: str, *, teachers: Sequence[str] | None = None,
              session: str | None = None) -> list[Pair]:
        query = "SELECT id, state, behavior, teacher, session, t, recorded_at FROM pairs WHERE activity=?"
        args: list[object] = [activity]
        if teachers:
            query += f" AND teacher IN ({','.join('?' * len(teachers))})"
            args += list(teachers)
        if session is not None:
            query += " AND session=?"
            args.append(session)
        rows = self._db.fetchall(query + " ORDER BY id", args)
        return [Pair(r[0], json.loads(r[1]), r[2], r[3], r[4], r[5], r[6]) for r in rows]

    def pair(self, activity: str, pair_id: int) -> Pair:
        for p in self.pairs(activity):
            if p.id == pair_id:
                return p
        raise TangyError(f"no {activity} demonstration #{pair_id} in {self.path}")

    def teachers(self, activity: str) -> list[str]:
        rows = self._db.fetchall("SELECT DISTINCT teacher FROM pairs WHERE activity=? ORDER BY teacher", (activity,))
        return [r[0] for r in rows]

    def teachers_by_state(self, schema: Schema) -> dict[tuple[str, ...], Counter[str]]:
        """Who demonstrated in each state, and how often: the "from which teachers" of support."""
        found: dict[tuple[str, ...], Counter[str]] = {}
        for p in self.pairs(schema.activity):
            found.setdefault(schema.key(p.state), Counter())[p.teacher] += 1
        return found

    def demonstrations(self, schema: Schema, *, teachers: Sequence[str] | None = None) -> Demonstrations:
        pairs = self.pairs(schema.activity, teachers=teachers)
        for p in pairs:
            unknown = [b for b in _behaviors_named(schema, p) if b not in schema.behaviors]
            if unknown:
                raise TangyError(f"{self.path} holds demonstrations of {unknown[0]!r}, which this facility no "
                                 f"longer has: create it again, or delete them with "
                                 f"'tangy behavior delete {unknown[0]} --with-demonstrations'")
        return Demonstrations.from_pairs(schema, [(p.state, p.behavior, 1) for p in pairs])

    def using(self, schema: Schema, behavior: str) -> list[Pair]:
        """The pairs that name ``behavior``: demonstrated, or as the robot's state."""
        return [p for p in self.pairs(schema.activity) if behavior in _behaviors_named(schema, p)]

    def forget(self, schema: Schema, behavior: str) -> int:
        """Delete every pair naming ``behavior`` in one transaction; returns how many."""
        ids = [p.id for p in self.using(schema, behavior)]
        with self._transaction():
            self._db.executemany("DELETE FROM pairs WHERE id=?", [(i,) for i in ids])
        return len(ids)

    def delete(self, activity: str, pair_id: int) -> Pair:
        """Undo any recorded pair, not only the last."""
        pair = self.pair(activity, pair_id)
        with self._transaction():
            self._db.execute("DELETE FROM pairs WHERE id=?", (pair_id,))
        return pair

    def relabel(self, schema: Schema, pair_id: int, behavior: str) -> Pair:
        pair = self.pair(schema.activity, pair_id)
        schema.check_behavior(behavior)
        with self._transaction():
            self._db.execute("UPDATE pairs SET behavior=? WHERE id=?", (behavior, pair_id))
        return dataclasses.replace(pair, behavior=behavior)

    def import_rows(self, schema: Schema, rows: Iterable[demo_files.Row]) -> int:
        """Add checked rows in one transaction; returns how many pairs were added."""
        now = time.time()
        values = [(schema.activity, json.dumps(schema.validate(r.state)), schema.check_behavior(r.behavior),
                   r.teacher, r.session, r.t, now) for r in rows for _ in range(r.count)]
        with self._transaction():
            self._check_schema(schema)
            self._db.executemany(
                "INSERT INTO pairs (activity, state, behavior, teacher, session, t, recorded_at) "
                "VALUES (?, ?, ?, ?, ?, ?, ?)", values)
        return len(values)

    def import_file(self, schema: Schema, path: Path) -> int:
        return self.import_rows(schema, demo_files.read(path, schema))

    def record_verdict(self, schema: Schema, verdict: VerdictRecord, *, basis: str, game: str,
                       policy: int | None) -> VerdictRecord:
        """Keep one verdict (``policy``: the refit in play when it was given, None: the basis)."""
        state = schema.validate(verdict.state)
        cursor = self._db.execute(
            "INSERT INTO verdicts (activity, basis, game, caregiver, state, drawn, kind, picked, probabilities, "
            "excluded, untaught, policy, recorded_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (schema.activity, basis, game, verdict.caregiver, json.dumps(state), verdict.drawn, verdict.kind.value,
             verdict.picked, json.dumps(dict(verdict.probabilities)), json.dumps(list(verdict.excluded)),
             int(verdict.untaught), policy, time.time()))
        return dataclasses.replace(verdict, state=state, id=int(cursor.lastrowid or 0))

    def verdicts(self, activity: str, *, basis: str | None = None, game: str | None = None) -> list[VerdictRecord]:
        """Verdicts in the order they were given, of one basis or one game if asked."""
        query = ("SELECT id, state, drawn, kind, picked, probabilities, excluded, caregiver, untaught, game "
                 "FROM verdicts WHERE activity=?")
        args: list[object] = [activity]
        for column, value in (("basis", basis), ("game", game)):
            if value is not None:
                query += f" AND {column}=?"
                args.append(value)
        rows = self._db.fetchall(query + " ORDER BY id", args)
        return [VerdictRecord(json.loads(r[1]), r[2], VerdictKind(r[3]), r[4], json.loads(r[5]),
                              tuple(json.loads(r[6])), r[7], r[0], bool(r[8]), r[9]) for r in rows]

    def verdict_games(self, activity: str) -> list[str]:
        """The games verdicts were given in, oldest first."""
        rows = self._db.fetchall("SELECT game FROM verdicts WHERE activity=? GROUP BY game ORDER BY MIN(id)",
                                 (activity,))
        return [r[0] for r in rows]

    def record_refit(self, activity: str, *, basis: str, game: str, verdicts: int, last_verdict: int) -> int:
        """A policy refitted online from the basis and its verdicts up to ``last_verdict``; its id."""
        cursor = self._db.execute(
            "INSERT INTO refits (activity, basis, game, verdicts, last_verdict, made_at) VALUES (?, ?, ?, ?, ?, ?)",
            (activity, basis, game, verdicts, last_verdict, time.time()))
        return int(cursor.lastrowid or 0)

    def refits(self, activity: str, *, game: str | None = None) -> list[tuple[int, str, int, int]]:
        """(id, basis, verdicts, last verdict) of each online refit, oldest first."""
        query, args = "SELECT id, basis, verdicts, last_verdict FROM refits WHERE activity=?", [activity]
        if game is not None:
            query += " AND game=?"
            args.append(game)
        return [tuple(r) for r in self._db.fetchall(query + " ORDER BY id", args)]

    def export_file(self, schema: Schema, path: Path, *, teachers: Sequence[str] | None = None) -> int:
        return demo_files.write(path, schema, (p.as_row() for p in self.pairs(schema.activity, teachers=teachers)))


def _behaviors_named(schema: Schema, pair: Pair) -> list[str]:
    """The behavior demonstrated, and any the state names (the robot's last behavior)."""
    named = [pair.state.get(f.name, "none") for f in schema.features if f.lists_behaviors]
    return [pair.behavior, *(b for b in named if b != "none")]


class _Connection:
    """One SQLite connection shared by the app's threads (a page's click, a game starting in a
    worker): each statement, and each transaction as a whole, holds the lock."""

    def __init__(self, db: sqlite3.Connection) -> None:
        self.db = db
        self.lock = threading.RLock()

    def execute(self, sql: str, args: Sequence[object] = ()) -> sqlite3.Cursor:
        with self.lock:
            return self.db.execute(sql, args)

    def fetchall(self, sql: str, args: Sequence[object] = ()) -> list[Any]:
        with self.lock:
            return self.db.execute(sql, args).fetchall()

    def fetchone(self, sql: str, args: Sequence[object] = ()) -> Any:
        with self.lock:
            return self.db.execute(sql, args).fetchone()

    def executemany(self, sql: str, rows: Iterable[Sequence[object]]) -> sqlite3.Cursor:
        with self.lock:
            return self.db.executemany(sql, rows)

    def executescript(self, script: str) -> sqlite3.Cursor:
        with self.lock:
            return self.db.executescript(script)

    def close(self) -> None:
        with self.lock:
            self.db.close()


class _Transaction:
    """BEGIN IMMEDIATE ... COMMIT, or ROLLBACK on any error: all of it or none of it."""

    def __init__(self, db: _Connection) -> None:
        self.db = db

    def __enter__(self) -> None:
        self.db.lock.acquire()
        self.db.execute("BEGIN IMMEDIATE")

    def __exit__(self, kind: object, *rest: object) -> None:
        try:
            self.db.execute("COMMIT" if kind is None else "ROLLBACK")
        finally:
            self.db.lock.release()


def load_demonstrations(path: Path, schema: Schema, *, teachers: Sequence[str] | None = None) -> Demonstrations:
    """Demonstrations from a store (.db), or a .csv / .jsonl file."""
    path = Path(path)
    if path.suffix == ".db":
        if not path.exists():
            raise TangyError(f"no demonstrations store at {path}")
        with DemonstrationStore(path) as store:
            demos = store.demonstrations(schema, teachers=teachers)
        if not len(demos):
            who = f" by {', '.join(teachers)}" if teachers else ""
            raise TangyError(f"{path} holds no {schema.activity} demonstrations{who}")
        return demos
    return read_file(path, schema, teachers)
