"""The Learned page's "While supervised" card: per game, how often Tangy asked and what the
caregiver said; per situation, the verdicts given there and how Tangy's choices changed."""

from __future__ import annotations

import html
from typing import Any

from nicegui import ui

from tangy_bt.app.state import AppState
from tangy_bt.learning.verdict_history import game_lines, situations
from tangy_bt.learning.verdicts import VerdictKind

#: Situations shown (most verdicts first).
MAX_SITUATIONS = 15
_SAID = {VerdictKind.LET_GO: "let go", VerdictKind.SKIP: "skipped", VerdictKind.PICK: "replaced",
         VerdictKind.UNANSWERED: "unanswered"}


async def supervised_panel(state: AppState, activity: Any, box: ui.column) -> None:
    verdicts = await state.workers.in_thread(state.store.verdicts, activity.name)
    labels = {b.name: b.label for b in activity.behaviors()}
    box.clear()
    with box, ui.card().classes("tangy-card"):
        ui.label("What Tangy learned while supervised").classes("text-h6")
        if not verdicts:
            ui.label("No supervised game yet: on Facilitate, tick Supervise; every answer teaches Tangy.").classes(
                "tangy-muted")
            return
        for game, line in game_lines(verdicts):
            ui.label(f"Game {game}: {line}")
        rows = []
        for history in situations(verdicts, activity.schema.key)[:MAX_SITUATIONS]:
            said = ", ".join(f"{n} {_SAID[kind]}" for kind, n in history.verdicts.most_common())
            changed = "; ".join(f"{html.escape(labels.get(b, b))} {then:.0%} → {now:.0%}"
                                for b, then, now in history.changes()[:4]) or "no change yet"
            rows.append(f"<tr><td>{html.escape(activity.schema.sentence(history.state))}</td><td>{said}</td><td>{changed}</td></tr>")
        ui.html('<table class="tangy-learned"><caption class="text-left">Per situation: the verdicts, and how '
                "Tangy's choices there changed from the first verdict to the last</caption><thead><tr>"
                '<th scope="col">Situation</th><th scope="col">Verdicts</th><th scope="col">Choices</th></tr>'
                "</thead><tbody>" + "".join(rows) + "</tbody></table>", sanitize=False).classes("w-full")
