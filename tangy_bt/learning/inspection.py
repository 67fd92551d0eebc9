"""What a policy learned, for caregivers and researchers (the paper's information section and
Fig. 8): every demonstrated state with its support and distribution, and single trees."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from sklearn.tree import export_graphviz, export_text

from tangy_bt.errors import TangyError
from tangy_bt.learning.policy import ActivityPolicy


def parse_state(pairs: Sequence[str], policy: ActivityPolicy) -> dict[str, str]:
    """``feature=value`` words into a checked state."""
    state = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep:
            raise TangyError(f"--state takes feature=value, not {pair!r}")
        state[name] = value
    return policy.schema.validate(state)


def demonstrated_states(policy: ActivityPolicy) -> list[tuple[dict[str, str], int, dict[str, float]]]:
    """(state, support, distribution) for every demonstrated state, most demonstrated first."""
    schema = policy.schema
    rows = []
    for key, counts in policy.demonstrations_.by_state().items():
        state = dict(zip(schema.feature_names, key))
        rows.append((state, sum(counts.values()), policy.distribution(state)))
    return sorted(rows, key=lambda r: -r[1])


def format_distribution(distribution: Mapping[str, float], threshold: float = 0.005) -> str:
    shown = sorted(((p, b) for b, p in distribution.items() if p >= threshold), reverse=True)
    return ", ".join(f"{b} {p:.0%}" for p, b in shown)


def _tree(policy: ActivityPolicy, index: int):  # noqa: ANN202 - a fitted sklearn DecisionTreeClassifier
    trees = policy.forest_.estimators_
    if not 0 <= index < len(trees):
        raise TangyError(f"the forest has trees 0 to {len(trees) - 1}, not {index}")
    return trees[index]


def tree_text(policy: ActivityPolicy, index: int) -> str:
    return export_text(_tree(policy, index), feature_names=list(policy.schema.onehot_names),
                       class_names=[str(c) for c in policy.forest_.classes_])


def tree_dot(policy: ActivityPolicy, index: int) -> str:
    return export_graphviz(_tree(policy, index), out_file=None, feature_names=list(policy.schema.onehot_names),
                           class_names=[str(c) for c in policy.forest_.classes_], filled=True, rounded=True)
