"""A scripted teacher for tests, demos and benchmarks: a known stochastic teacher model.

The model is a JSON file of rules, tried in order; the first whose ``when`` features all match
the world state gives the distribution over behaviors::

    {"activity": "bingo", "teacher": "scripted",
     "rules": [{"when": {"robot_behavior": "none"}, "do": {"greet": 1}},
               {"when": {"robot_behavior": "call_number", "robot_location": "front"},
                "do": {"call_number": 0.75, "encourage": 0.2, "tell_joke": 0.05}},
               {"when": {}, "do": {"call_number": 1}}]}

Because the teacher's distribution in every state is known, how close a learned policy comes
to it can be measured (see bench/teaching_convergence.py).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from tangy_bt.errors import SchemaError, TangyError
from tangy_bt.learning.decision import DecisionSource
from tangy_bt.learning.policy import PolicyAnswer
from tangy_bt.reading import read_json
from tangy_bt.world import Schema


class TeacherModel:
    def __init__(self, schema: Schema, rules: list[tuple[dict[str, str], dict[str, float]]], name: str) -> None:
        self.schema = schema
        self.rules = rules
        self.name = name

    @classmethod
    def load(cls, path: Path, schema: Schema) -> TeacherModel:
        document = read_json(path, what="teacher model")
        if not isinstance(document, dict) or document.get("activity") != schema.activity:
            raise TangyError(f"teacher model {path} is not for {schema.activity}")
        rules = []
        for number, rule in enumerate(document.get("rules") or [], start=1):
            try:
                when = {name: schema.feature(name).check(value) for name, value in dict(rule["when"]).items()}
                do = {schema.check_behavior(b): float(p) for b, p in dict(rule["do"]).items()}
            except (SchemaError, KeyError, TypeError, ValueError) as exc:
                raise TangyError(f"teacher model {path}, rule {number}: {exc}") from None
            total = sum(do.values())
            if total <= 0 or min(do.values()) < 0:
                raise TangyError(f"teacher model {path}, rule {number}: probabilities must be >= 0 and not all 0")
            rules.append((when, {b: p / total for b, p in do.items()}))
        if not rules:
            raise TangyError(f"teacher model {path} has no rules")
        return cls(schema, rules, str(document.get(DecisionSource.TEACHER) or Path(path).stem))

    def distribution(self, state: Mapping[str, str]) -> dict[str, float]:
        for when, do in self.rules:
            if all(state.get(name) == value for name, value in when.items()):
                return {b: do.get(b, 0.0) for b in self.schema.behaviors}
        raise TangyError(f"the teacher model has no rule for {dict(state)}; end it with a rule whose 'when' is {{}}")

    def __call__(self, state: Mapping[str, str]) -> PolicyAnswer:
        return PolicyAnswer(self.distribution(state), DecisionSource.TEACHER)
