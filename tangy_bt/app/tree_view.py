"""The behavior tree drawn for a page: from a tree snapshot (the documented JSON of
:mod:`tangy_bt.sessions.tree_snapshot`), as nested HTML lists any browser lays out and a screen
reader reads node by node. No Graphviz process and no JavaScript library: a tree of some thirty
nodes redraws in well under a millisecond, so the panel can follow every tick that changed it.

Each node shows its name (a behavior's label) and its status by colour and in words, its kind
as a tooltip; the running path is
bold; a stochastic selector's children carry the probability of its last draw, the chosen one
marked. :func:`tree_panel` mounts it on a page and redraws it as the tree changes.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Mapping
from typing import Any

from nicegui import ui

from tangy_bt.events import reason_in_words
from tangy_bt.sessions.live_tree import LiveTree
from tangy_bt.sessions.replay import clock
from tangy_bt.sessions.tree_snapshot import Snapshot

#: Status colours (text on white at least 4.5:1) and the words said with them. A branch that
#: does not go ahead is the tree working as it should (the emergency-stop branch does not, in a
#: game nobody stopped), so it is never red: a caregiver read red "failed" as a broken stop.
COLOURS = {"RUNNING": "#0d47a1", "SUCCESS": "#1b5e20", "FAILURE": "#5d4037", "INVALID": "#616161"}
WORDS = {"RUNNING": "running", "SUCCESS": "done", "FAILURE": "not now", "INVALID": "waiting"}
#: A check (py_trees' Check… nodes) answers a question.
CHECK_WORDS = {**WORDS, "SUCCESS": "yes", "FAILURE": "no"}
#: How often the panel looks whether the tree changed (the issue asks for at least 2 a second).
PANEL_SECONDS = 0.25
CSS = """
.tangy-tree ul { list-style: none; margin: 0; padding-left: 1.3rem; border-left: 2px solid #cfd8dc; }
.tangy-tree > ul { border-left: none; padding-left: 0; }
.tangy-tree li { margin: 2px 0; }
.tangy-tree .node { display: inline-block; padding: 1px 8px; border-radius: 4px; border: 2px solid currentColor; }
.tangy-tree .RUNNING { font-weight: 800; background: #e3f2fd; }
.tangy-tree .kind, .tangy-tree .edge { color: #3b3b3b; font-size: 0.85em; }
"""


def tree_html(tree: Snapshot | None, interrupted: Mapping[str, Any] | None = None,
              labels: Mapping[str, str] | None = None) -> str:
    """``tree`` as nested lists, behaviors by their ``labels`` (the Teach buttons' words; each
    node's py_trees kind is its tooltip, for researchers), and the last behavior interrupted (an
    ``interrupted`` event) and why; a placeholder line when there is no tree yet."""
    if tree is None:
        return '<div class="tangy-tree tangy-muted">The tree has not ticked yet.</div>'
    labels = labels or {}
    stopped = ""
    if interrupted is not None:
        name = labels.get(str(interrupted.get("name")), str(interrupted.get("name")))
        why = reason_in_words(str(interrupted.get("reason", "")))
        stopped = (f'<div class="tangy-muted">Last interrupted: {html.escape(name)} '
                   f'at {clock(interrupted.get("t", 0.0))} ({html.escape(why)})</div>')
    return (f'<div class="tangy-tree" role="tree" aria-label="Behavior tree">{_list([tree], None, None, labels)}'
            f"</div>{stopped}")


def _list(nodes: list[Snapshot], distribution: Mapping[str, float] | None, current: str | None,
          labels: Mapping[str, str]) -> str:
    return "<ul>" + "".join(_node(node, distribution, current, labels) for node in nodes) + "</ul>"


def _node(node: Snapshot, distribution: Mapping[str, float] | None, current: str | None,
          labels: Mapping[str, str]) -> str:
    status = node["status"]
    said = (CHECK_WORDS if node["type"].startswith("Check") else WORDS)[status]
    shown = labels.get(node["name"], node["name"])
    edge = ""
    if distribution is not None and node["name"] in distribution:
        chosen = " chosen" if node["name"] == current else ""
        edge = f'<span class="edge">{distribution[node["name"]]:.0%}{chosen} </span>'
    label = f"{shown}: {said}" + (f", drawn with {distribution[node['name']]:.0%}" if edge else "")
    own = node.get("distribution") if "current" in node else None
    children = _list(node["children"], own, node.get("current"), labels) if node["children"] else ""
    return (f'<li role="treeitem" aria-label="{html.escape(label)}">{edge}'
            f'<span class="node {status}" style="color:{COLOURS[status]}" title="{html.escape(node["type"])}">'
            f'{html.escape(shown)}</span> <span class="kind">{said}</span>{children}</li>')


def tree_panel(source: Callable[[], LiveTree | None], labels: Callable[[], Mapping[str, str]] = dict) -> None:
    """A *Tree* panel following ``source()``'s running tree (the game's, the teaching session's),
    its behaviors named by ``labels()``; it redraws only when the tree changed, reading what the
    record already keeps: the tick never waits for it."""
    ui.add_css(CSS)
    shown: dict[str, Any] = {"tree": None, "changes": -1}
    with ui.expansion("Tree: what Tangy's behavior tree is doing", icon="account_tree").classes("tangy-card"):
        drawing = ui.html(tree_html(None), sanitize=False).classes("w-full")

    def refresh() -> None:
        tree = source()
        changes = tree.changes if tree is not None else -1
        if tree is shown["tree"] and changes == shown["changes"]:
            return
        shown.update(tree=tree, changes=changes)
        drawing.content = tree_html(tree.snapshot(), tree.interrupted, labels()) if tree is not None \
            else tree_html(None)

    ui.timer(PANEL_SECONDS, refresh)
