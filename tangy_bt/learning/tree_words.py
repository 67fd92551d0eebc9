"""One tree of the forest drawn in the activity's words, for caregivers (the paper's Fig. 8).

scikit-learn's ``export_graphviz`` labels a split ``card=occluded <= 0.5`` and a node with its
gini impurity and class counts: right for a programmer, noise for a caregiver. The tree's own
arrays (``tree_``) say the same in a form we can phrase: every split of a one-hot column is the
question "is it <that value's phrase>?", and every leaf is what Tangy does there and how often.
"""

from __future__ import annotations

from collections.abc import Mapping

from tangy_bt.learning.policy import ActivityPolicy

#: Below this share a choice is listed as "rarely", not given a figure that looks like a plan.
RARELY = 0.05


def leaf_words(shares: Mapping[str, float], labels: Mapping[str, str]) -> list[str]:
    """What Tangy does at a leaf, most often first; the choices under :data:`RARELY` in one line."""
    ranked = sorted(((p, b) for b, p in shares.items() if p > 0), reverse=True)
    lines = [f"{labels.get(b, b)}: {p:.0%}" for p, b in ranked if p >= RARELY]
    rare = [labels.get(b, b) for p, b in ranked if p < RARELY]
    return [*lines, *([f"rarely: {', '.join(rare)}"] if rare else [])]


def _quoted(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def tree_dot_in_words(policy: ActivityPolicy, index: int, labels: Mapping[str, str]) -> str:
    """Tree ``index`` as Graphviz DOT: questions at the splits, "yes"/"no" on the branches,
    behaviors with their shares at the leaves (``labels`` names the behaviors)."""
    from tangy_bt.learning.inspection import fitted_tree

    tree = fitted_tree(policy, index).tree_
    columns = [(f, v) for f in policy.schema.features for v in f.values]
    behaviors = [str(c) for c in policy.forest_.classes_]
    lines = ["digraph Tree {", 'node [shape=box, style="rounded,filled", fillcolor="#eef2f8", color="#1f4e8c", '
             'fontname="sans-serif", fontsize=14];', 'edge [fontname="sans-serif", fontsize=13];']
    for node in range(tree.node_count):
        left, right = tree.children_left[node], tree.children_right[node]
        if left == right:  # a leaf
            counts = tree.value[node][0]
            total = float(counts.sum()) or 1.0
            said = leaf_words({b: float(n) / total for b, n in zip(behaviors, counts)}, labels)
            lines.append(f'{node} [label={_quoted(chr(10).join(said))}, fillcolor="#ffffff"];')
            continue
        feature, value = columns[tree.feature[node]]
        phrase = feature.label(value)
        lines.append(f"{node} [label={_quoted(phrase[:1].upper() + phrase[1:] + '?')}];")
        # a one-hot column is 0 or 1: at most the threshold (0.5) is "no", above it "yes"
        lines.append(f'{node} -> {right} [label="yes"];')
        lines.append(f'{node} -> {left} [label="no"];')
    lines.append("}")
    return "\n".join(lines)
