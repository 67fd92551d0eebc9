"""Policy files that cannot run code: JSON holding what rebuilds the forest exactly.

A pickled (or skops-loaded) forest is code and tree arrays an attacker can shape; a crafted
file could execute or crash ``predict``. A tangy policy file instead stores the demonstrations,
the forest's settings and the seed, and loading refits: the same library versions give the
same forest, bit for bit. The file also names the activity, schema version, behaviors and the
training data's hash, and anything that does not match is refused with one clear sentence. A
policy trained before its facility created a behavior still loads (it never chooses it); one
naming a behavior the facility has since deleted does not.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy
import orjson
import sklearn

from tangy_bt import __version__
from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.errors import PolicyError, SchemaError
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import ActivityPolicy, WidenedPolicy, check_forest_size
from tangy_bt.reading import MB, check_depth, read_bytes
from tangy_bt.world import Schema

FORMAT = "tangy_bt.learning.policy"
FORMAT_VERSION = 1
FIELDS = {"format", "format_version", "activity", "schema", "estimator", "training_hash", "answers_hash",
          "demonstrations", "versions"}
MAX_PAIRS = 1_000_000  # far beyond any facility's teaching, far below exhausting memory
MAX_TREES = 10_000
MAX_SEED = 2**32 - 1  # what scikit-learn's random_state accepts
MAX_BYTES = 64 * MB


def answers_digest(policy: ActivityPolicy) -> str:
    """SHA-256 of the policy's answers in every state: shows whether a rebuild came out the same."""
    states = list(policy.schema.all_states())
    rounded = [[round(p, 12) for p in d.values()] for d in policy.distributions(states)]
    return hashlib.sha256(json.dumps(rounded).encode()).hexdigest()


def save(policy: ActivityPolicy, path: Path) -> None:
    demos: Demonstrations = policy.demonstrations_
    document = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "activity": policy.schema.activity,
        "schema": policy.schema.to_dict(),
        "estimator": {
            "kind": "RandomForestClassifier",
            "criterion": "gini",
            "n_estimators": policy.n_estimators,
            "random_state": policy.random_state,
        },
        "training_hash": demos.digest(),
        "answers_hash": answers_digest(policy),
        "demonstrations": demos.to_records(),
        "versions": {"tangy_bt": __version__, "scikit-learn": sklearn.__version__, "numpy": numpy.__version__},
    }
    write_text_atomic(path, json.dumps(document, indent=1))  # a full disk or a kill keeps the old policy


def _field(document: dict[str, Any], name: str, kind: type, path: Path) -> Any:
    value = document.get(name)
    if not isinstance(value, kind):
        raise PolicyError(f"policy file {path} is damaged: '{name}' is missing or not a {kind.__name__}")
    return value


def _read(path: Path) -> dict[str, Any]:
    raw = read_bytes(path, what="policy file", max_bytes=MAX_BYTES, error=PolicyError)
    try:
        document = orjson.loads(raw)  # strict UTF-8, no NaN, nesting limited in C (tangy_bt.reading)
    except orjson.JSONDecodeError:
        raise PolicyError(f"{path} is not a tangy policy file (not JSON; pickles are never loaded)") from None
    check_depth(document, where=str(path), error=PolicyError)
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        raise PolicyError(f"{path} is not a tangy policy file")
    return document


def _whole(value: Any, low: int, high: int) -> bool:
    """A JSON integer in range: not a string ("3000000"), a float (1e10) or a bool."""
    return isinstance(value, int) and not isinstance(value, bool) and low <= value <= high


def _records(records: list[Any], path: Path) -> list[tuple[Any, Any, int]]:
    """(state, behavior, count) of each stored pair, counts checked before any are expanded."""
    pairs = []
    for number, record in enumerate(records, start=1):
        if not (isinstance(record, dict) and _whole(record.get("count"), 1, 2**64)):
            raise PolicyError(f"policy file {path} is damaged: demonstration {number}'s 'count' must be a whole "
                              f"number, 1 or more")
        pairs.append((record.get("state"), record.get("behavior"), record["count"]))
    if sum(count for _, _, count in pairs) > MAX_PAIRS:
        raise PolicyError(f"policy file {path} claims more than {MAX_PAIRS} demonstrations; refused")
    return pairs


def activity_of(path: Path) -> str:
    """The activity a policy file is for, read without rebuilding anything."""
    return str(_field(_read(path), "activity", str, path))


def facts(path: Path) -> dict[str, int]:
    """What a list of policies says about one, read without rebuilding its forest: how many
    demonstrations in how many situations, its seed and its trees."""
    document = _read(path)
    estimator = _field(document, "estimator", dict, path)
    pairs = _records(_field(document, "demonstrations", list, path), path)
    situations = {orjson.dumps(state, option=orjson.OPT_SORT_KEYS) for state, _, _ in pairs}
    seed, trees = estimator.get("random_state"), estimator.get("n_estimators")
    if not (_whole(trees, 1, MAX_TREES) and _whole(seed, 0, MAX_SEED)):
        raise PolicyError(f"policy file {path} is damaged: bad forest settings")
    return {"demonstrations": sum(count for _, _, count in pairs), "situations": len(situations), "seed": seed,
            "trees": trees}


def load(path: Path, schema: Schema) -> ActivityPolicy | WidenedPolicy:
    """Read and rebuild a policy for ``schema``'s activity, or raise :class:`PolicyError`."""
    document = _read(path)
    unexpected = sorted(set(document) - FIELDS)
    if unexpected:
        raise PolicyError(f"policy file {path} has unexpected field(s) {', '.join(unexpected)}: "
                          "a tangy policy holds demonstrations, never trees or code")
    if document.get("format_version") != FORMAT_VERSION:
        raise PolicyError(
            f"{path} has policy format version {document.get('format_version')!r}; "
            f"this tangy_bt reads {FORMAT_VERSION}"
        )
    activity = _field(document, "activity", str, path)
    if activity != schema.activity:
        raise PolicyError(f"{path} is a policy for {activity!r}, not {schema.activity!r}")
    stored_schema = _field(document, "schema", dict, path)
    if stored_schema.get("version") != schema.version:
        raise PolicyError(
            f"{path} was trained on {activity} schema version {stored_schema.get('version')!r}; "
            f"this install uses version {schema.version}: retrain it"
        )
    try:
        trained_schema = schema.narrower(stored_schema)
    except SchemaError as exc:
        raise PolicyError(f"{path} cannot be used: {exc}; retrain it") from None
    if trained_schema is None:
        raise PolicyError(f"{path} was trained on a different {activity} schema; retrain it")
    estimator = _field(document, "estimator", dict, path)
    n_estimators = estimator.get("n_estimators")
    seed = estimator.get("random_state")
    if not (_whole(n_estimators, 1, MAX_TREES) and _whole(seed, 0, MAX_SEED)):
        raise PolicyError(f"policy file {path} is damaged: bad forest settings (n_estimators 1 to {MAX_TREES}, "
                          f"random_state 0 to {MAX_SEED})")
    pairs = _records(_field(document, "demonstrations", list, path), path)
    try:
        demos = Demonstrations.from_pairs(trained_schema, pairs)
    except (SchemaError, TypeError, ValueError, AttributeError) as exc:
        raise PolicyError(f"policy file {path} is damaged: {exc}") from None
    try:
        check_forest_size(n_estimators, len(demos))
    except PolicyError as exc:
        raise PolicyError(f"policy file {path}: {exc}") from None
    if demos.digest() != document.get("training_hash"):
        raise PolicyError(f"policy file {path} is damaged: its training data does not match its hash")
    policy = ActivityPolicy(trained_schema, n_estimators=n_estimators, random_state=seed).fit(demos)
    if answers_digest(policy) != document.get("answers_hash"):
        trained_with = dict(document.get("versions") or {}).get("scikit-learn", "unknown")
        raise PolicyError(f"{path} rebuilds to a different forest here (trained with scikit-learn {trained_with}, "
                          f"this is {sklearn.__version__}): retrain it with 'tangy train'")
    return policy if trained_schema == schema else WidenedPolicy(policy, schema)
