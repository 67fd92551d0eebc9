"""The behavior tree drawn for a page: from a tree snapshot (the documented JSON of
:mod:`tangy_bt.sessions.tree_snapshot`), as nested HTML lists any browser lays out and a screen
reader reads node by node. No Graphviz process and no JavaScript library: a tree of some thirty
nodes redraws in well under a millisecond, so the panel can follow every tick that changed it.

Each node shows its name, its kind and its status by colour and in words; the running path is
bold; a stochastic selector's children carry the probability of its last draw, the chosen one
marked. :func:`tree_panel` mounts it on a page and redraws it as the tree changes.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Mapping
from typing import Any

from nicegui import ui

from tangy_bt.sessions.live_tree import LiveTree
from tangy_bt.sessions.replay import clock
from tangy_bt.sessions.tree_snapshot import Snapshot

#: Status colours (text on white at least 4.5:1) and the words said with them.
COLOURS = {"RUNNING": "#0d47a1", "SUCCESS": "#1b5e20", "FAILURE": "#b00020", "INVALID": "#616161"}
WORDS = {"RUNNING": "running", "SUCCESS": "succeeded", "FAILURE": "failed", "INVALID": "not ticked"}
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


def tree_html(tree: Snapshot | None, interrupted: Mapping[str, Any] | None = None) -> str:
    """``tree`` as nested lists, and the last behavior interrupted (an ``interrupted`` event)
    and why; a placeholder line when there is no tree yet."""
    if tree is None:
        return '<div class="tangy-tree tangy-muted">The tree has not ticked yet.</div>'
    stopped = ""
    if interrupted is not None:
        stopped = (f'<div class="tangy-muted">Last interrupted: {html.escape(str(interrupted.get("name")))} '
                   f'at {clock(interrupted.get("t", 0.0))} ({html.escape(str(interrupted.get("reason", "")))})</div>')
    return (f'<div class="tangy-tree" role="tree" aria-label="Behavior tree">{_list([tree], None, None)}</div>'
            f"{stopped}")



def _list(nodes: list[Snapshot], distribution: Mapping[str, float] | None, current: str | None) -> str:
    return "<ul>" + "".join(_node(node, distribution, current) for node in nodes) + "</ul>"


def _node(node: Snapshot, distribution: Mapping[str, float] | None, current: str | None) -> str:
    status = node["status"]
    name = html.escape(node["name"])
    edge = ""
    if distribution is not None and node["name"] in distribution:
        chosen = " chosen" if node["name"] == current else ""
        edge = f'<span class="edge">{distribution[node["name"]]:.0%}{chosen} </span>'
    label = f'{node["name"]}: {WORDS[status]}' + (f", drawn with {distribution[node['name']]:.0%}"
                                                   if edge else "")
    own = node.get("distribution") if "current" in node else None
    children = _list(node["children"], own, node.get("current")) if node["children"] else ""
    return (f'<li role="treeitem" aria-label="{html.escape(label)}">{edge}'
            f'<span class="node {status}" style="color:{COLOURS[status]}">{name}</span> '
            f'<span class="kind">{html.escape(node["type"])}, {WORDS[status]}</span>{children}</li>')


def tree_panel(source: Callable[[], LiveTree | None]) -> None:
    """A *Tree* panel following ``source()``'s running tree (the game's, the teaching session's);
    it redraws only when the tree changed, reading what the record already keeps: the tick
    never waits for it."""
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
        drawing.content = tree_html(tree.snapshot(), tree.interrupted) if tree is not None else tree_html(None)

    ui.timer(PANEL_SECONDS, refresh)
