"""The Facilitate page's switch to serve a game live to Foxglove (researchers' tools, under
*Advanced*, in plain words; remembered per facility like the form's other choices), and the
one line, while the game runs, saying where to connect or why it is not shown
(:mod:`tangy_bt.app.foxglove_serving` serves it)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from nicegui import ui

from tangy_bt.app.frame import REFRESH_SECONDS

LABEL = "Show this game live in Foxglove (for researchers)"


def foxglove_switch(last: dict[str, Any]) -> ui.switch:
    """The switch, as it was left in this facility (``last``: the form's remembered choices)."""
    return ui.switch(LABEL, value=bool(last.get("foxglove")))


def requested_port(switch: ui.switch, port: int) -> int | None:
    """The port to serve the game on (the app's ``--foxglove-port``), None: the switch is off."""
    return port if switch.value else None


def foxglove_line(game: Callable[[], Any]) -> None:
    """The line, shown while ``game()`` (the app's current game) runs and was asked to serve."""
    line = ui.label().classes("tangy-muted")

    def refresh() -> None:
        current = game()
        live = current.foxglove if current is not None and current.running else None
        line.visible = live is not None
        line.text = live.line if live is not None else ""

    refresh()
    ui.timer(REFRESH_SECONDS, refresh)
