"""Every reader of a file a person hands the project, fed random bytes and random JSON-ish
structures: it returns a result or raises TangyError (one line for the CLI), never another
exception, and it ends.

The readers are a table of (name, reader): a reader takes the file's bytes and a scratch folder.
A new reader (a BVH file, a room's TOML, a map's YAML and PGM) is one more row.
"""

from __future__ import annotations

import json
import signal
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from datetime import timedelta
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.errors import TangyError
from tangy_bt.learning import policy_file
from tangy_bt.learning.demonstrations import read_file
from tangy_bt.motion.skeleton import read_json as read_skeleton
from tangy_bt.registry import load_plugins
from tangy_bt.roster import read_roster
from tangy_bt.study.likert import read_statements
from tangy_bt.study.measures import read_events
from tangy_bt.study.tables import read_table
from tangy_bt.teaching.teacher_model import TeacherModel
from tangy_plugins.activities.bingo.card_reader import Registry
from tangy_plugins.activities.trivia import questions
from tangy_plugins.activities.trivia.paddles import load_registry

Reader = Callable[[bytes, Path], Any]
BINGO = load_plugins().activity("bingo")
#: Longer than any example should take on a busy two-core machine; a hang trips it.
SECONDS = 20


def put(folder: Path, name: str, data: bytes) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return path


def behavior_file(data: bytes, folder: Path) -> Any:
    put(folder, "behaviors/bingo/greet.json", data)
    return BehaviorLibrary(BINGO, folder).behaviors()


def created_behavior_file(data: bytes, folder: Path) -> Any:
    put(folder, "behaviors/bingo/sing_a_song.json", data)
    return BehaviorLibrary(BINGO, folder).activity_for_facility().schema


READERS: list[tuple[str, Reader]] = [
    ("policy file", lambda data, folder: policy_file.load(put(folder, "bingo.json", data), BINGO.schema)),
    ("behavior file", behavior_file),
    ("created behavior file", created_behavior_file),
    ("demonstrations CSV", lambda data, folder: read_file(put(folder, "demos.csv", data), BINGO.schema)),
    ("demonstrations JSON Lines", lambda data, folder: read_file(put(folder, "demos.jsonl", data), BINGO.schema)),
    ("players file", lambda data, folder: read_roster(put(folder, "players.csv", data))),
    ("trivia questions", lambda data, folder: questions.parse(data, "questions.csv", source="facility")),
    ("skeleton clip", lambda data, folder: read_skeleton(put(folder, "clip.json", data))),
    ("teacher model", lambda data, folder: TeacherModel.load(put(folder, "teacher.json", data), BINGO.schema)),
    ("card registry", lambda data, folder: Registry.load(put(folder, "cards.json", data))),
    ("paddle registry", lambda data, folder: load_registry(put(folder, "registry.json", data))),
    ("study sheet", lambda data, folder: read_table(put(folder, "sheet.csv", data))),
    ("Likert statements", lambda data, folder: read_statements(put(folder, "statements.csv", data))),
    ("events file", lambda data, folder: read_events(put(folder, "events.jsonl", data))),
]

SCALARS = (st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False, allow_infinity=False)
           | st.sampled_from(["", "none", "bingo", "greet", "{number:>99999999}", "3000000", "1e10", "nan"])
           | st.text(max_size=20))
JSONISH = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=5)
                       | st.dictionaries(st.text(max_size=12) | st.sampled_from(
                           ["format", "count", "speech", "created", "label", "fps", "joints", "rules", "cards",
                            "paddles", "demonstrations", "estimator", "n_estimators"]), inner, max_size=5),
                       max_leaves=30)
CHECKED = settings(derandomize=True, max_examples=30, deadline=timedelta(seconds=SECONDS), database=None,
                   suppress_health_check=[HealthCheck.too_slow])


class Hung(Exception):
    """Not a TangyError: a reader that runs past the alarm fails the test."""


@contextmanager
def ends_within(seconds: int) -> Iterator[None]:
    """Hypothesis's deadline is checked after an example returns; a hang never returns."""
    def hung(*_: Any) -> None:
        raise Hung(f"still reading after {seconds} s")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def read_or_refuse(reader: Reader, data: bytes) -> None:
    with tempfile.TemporaryDirectory() as scratch, ends_within(SECONDS):
        try:
            reader(data, Path(scratch))
        except TangyError as exc:
            assert "\n" not in str(exc)


@pytest.mark.parametrize("name, reader", READERS, ids=[name for name, _ in READERS])
@CHECKED
@given(data=st.binary(max_size=3000))
def test_random_bytes_are_read_or_refused_in_one_line(name, reader, data):
    read_or_refuse(reader, data)


@pytest.mark.parametrize("name, reader", READERS, ids=[name for name, _ in READERS])
@CHECKED
@given(document=JSONISH)
def test_random_json_structures_are_read_or_refused_in_one_line(name, reader, document):
    read_or_refuse(reader, json.dumps(document).encode())


@pytest.mark.parametrize("name, reader", READERS, ids=[name for name, _ in READERS])
@CHECKED
@given(depth=st.integers(min_value=30, max_value=5000), opener=st.sampled_from(["[", '{"a":']))
def test_deep_nesting_is_refused_in_one_line(name, reader, depth, opener):
    closer = "]" if opener == "[" else "}"
    read_or_refuse(reader, (opener * depth + "1" + closer * depth).encode())


@pytest.fixture(scope="module")
def saved_policy(table3_policy, tmp_path_factory) -> dict[str, Any]:
    path = tmp_path_factory.mktemp("policy") / "bingo.json"
    policy_file.save(table3_policy, path)
    return json.loads(path.read_text())


@CHECKED
@given(field=st.sampled_from(sorted(policy_file.FIELDS)), value=JSONISH, inside=st.booleans())
def test_a_policy_with_one_field_replaced_is_read_or_refused(saved_policy, field, value, inside):
    """Random structures rarely get past the format check; a real policy with one part replaced
    (or, ``inside``, one part of that part) reaches every check behind it."""
    document = json.loads(json.dumps(saved_policy))
    target = document[field]
    if inside and isinstance(target, dict) and target:
        target[sorted(target)[0]] = value
    elif inside and isinstance(target, list) and target:
        target[0] = value if not isinstance(target[0], dict) else {**target[0], "count": value}
    else:
        document[field] = value
    read_or_refuse(READERS[0][1], json.dumps(document).encode())
