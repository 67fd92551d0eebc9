"""What a policy learned, for caregivers and researchers (the paper's information section and
Fig. 8): every demonstrated state with its support and distribution, and single trees."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from sklearn.tree import export_graphviz, export_text

from tangy_bt.errors import TangyError
from tangy_bt.learning.policy import ActivityPolicy, Policy

if TYPE_CHECKING:
    from sklearn.tree import DecisionTreeClassifier


def parse_state(pairs: Sequence[str], policy: Policy) -> dict[str, str]:
    """``feature=value`` words into a checked state."""
    state = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep:
            raise TangyError(f"--state takes feature=value, not {pair!r}")
        state[name] = value
    return policy.schema.validate(state)


def demonstrated_states(policy: Policy) -> list[tuple[dict[str, str], int, dict[str, float]]]:
    """(state, support, distribution) for every demonstrated state, most demonstrated first."""
    schema = policy.trained.schema
    rows = []
    for key, counts in policy.trained.demonstrations_.by_state().items():
        state = dict(zip(schema.feature_names, key))
        rows.append((state, sum(counts.values()), policy.distribution(state)))
    return sorted(rows, key=lambda r: -r[1])


def format_distribution(distribution: Mapping[str, float], threshold: float = 0.005,
                        labels: Mapping[str, str] | None = None) -> str:
    """Most likely first; ``labels`` names the behaviors in the activity's words."""
    shown = sorted(((p, b) for b, p in distribution.items() if p >= threshold), reverse=True)
    return ", ".join(f"{(labels or {}).get(b, b)} {p:.0%}" for p, b in shown)


def fitted_tree(policy: ActivityPolicy, index: int) -> DecisionTreeClassifier:
    """Tree ``index`` of the forest, or one line naming the trees there are."""
    trees = policy.forest_.estimators_
    if not 0 <= index < len(trees):
        raise TangyError(f"the forest has trees 0 to {len(trees) - 1}, not {index}")
    return trees[index]


def tree_text(policy: Policy, index: int) -> str:
    """One tree of the forest, named in the schema it was trained in (a widened policy's is narrower)."""
    trained = policy.trained
    return str(export_text(fitted_tree(trained, index), feature_names=list(trained.schema.onehot_names),
                           class_names=[str(c) for c in trained.forest_.classes_]))


def tree_dot(policy: Policy, index: int) -> str:
    trained = policy.trained
    return str(export_graphviz(fitted_tree(trained, index), out_file=None,
                               feature_names=list(trained.schema.onehot_names),
                               class_names=[str(c) for c in trained.forest_.classes_], filled=True, rounded=True))
