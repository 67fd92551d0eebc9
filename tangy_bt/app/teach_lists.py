"""The Teach page's read-outs: what Tangy perceives, says and shows, the situations taught so
far, this session's demonstrations, and the summary at its end. Kept apart from the page's
layout and actions (teach_page.py) so each stays small."""

from __future__ import annotations

from collections.abc import Callable, Container, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

from nicegui import ui

from tangy_bt.app.frame import LEARNED
from tangy_bt.teaching.session import TeachingSession

#: How many rows a list shows before it offers the rest (a caregiver scans the first screenful;
#: the rest are one press away, and the button says how many).
FIRST_ROWS = 12

Row = TypeVar("Row")


def capped_rows(box: ui.column, rows: Sequence[Row], row: Callable[[Row], None], what: str,
                opened: dict[str, bool]) -> None:
    """``rows`` drawn into ``box``: the first :data:`FIRST_ROWS`, then a button naming how many
    more ``what`` there are that shows them all (``opened`` remembers it across redraws)."""
    box.clear()
    hidden = len(rows) - FIRST_ROWS
    with box:
        for item in rows if opened.get(what) or hidden <= 0 else rows[:FIRST_ROWS]:
            row(item)
        if hidden > 0:
            def toggle() -> None:
                opened[what] = not opened.get(what)
                capped_rows(box, rows, row, what, opened)

            name = f"Show fewer {what}" if opened.get(what) else f"Show {hidden} more {what}"
            ui.button(name, on_click=toggle).props("outline")


@dataclass(frozen=True)
class Said:
    """What Tangy last said and showed, and every sentence so far (newest first)."""

    speech: str
    tablet: str
    so_far: tuple[str, ...]


def said(session: TeachingSession) -> Said:
    """From the session's behavior events: the paper's robot speaks and shows on its tablet; the
    teacher must see both to know what the residents just heard (the number, the question)."""
    spoken = [e for e in session.parts.events.events if e["type"] == "behavior"]
    last = spoken[-1] if spoken else {}
    return Said(last.get("speech") or "", last.get("tablet") or "",
                tuple(e["speech"] for e in reversed(spoken) if e.get("speech")))


def speech_line(spoken: Said) -> str:
    """What Tangy said with its last behavior; a silent one (going to a resident) must not read
    as if Tangy had never spoken, above the list of what it said."""
    if spoken.speech:
        return f"Tangy said: “{spoken.speech}”"
    return "Tangy said nothing this time; what it said before is below" if spoken.so_far else \
        "Tangy has said nothing yet"


def perceived_lines(session: TeachingSession, box: ui.column, labels: Mapping[str, str],
                    kept: Container[int]) -> None:
    """The situation the next press is saved in, one phrase a line, and what Tangy did last.

    A behavior that waits for the room (asking to see a card) leaves the situation as it was
    (the paper's Table 3 records the next step as if the robot had just arrived), so the panel
    says what was done apart from the situation, instead of showing the situation as stale.
    ``kept`` are the ids of the session's pairs still saved: once the last press is undone the
    panel says so, as the situation shown is then the one from before it."""
    state, schema = session.state(), session.activity.schema
    last = session.recorder.last
    box.clear()
    with box:
        if last is not None:
            did = labels.get(last.behavior, last.behavior)
            done = f"Tangy just did: {did}" if last.id in kept else f"You undid #{last.id} ({did}): it is not saved"
            ui.label(done).classes("text-subtitle1")
        ui.label("Your next press is saved in this situation:").classes("tangy-muted")
        for feature in schema.features:
            phrase = feature.label(state[feature.name])
            ui.label(phrase[:1].upper() + phrase[1:]).classes("text-lg")


def taught_row(schema: Any, labels: Mapping[str, str]) -> Callable[[tuple[dict[str, str], Any]], None]:
    def row(item: tuple[dict[str, str], Any]) -> None:
        situation, counts = item
        chosen = ", ".join(f"{labels.get(b, b)} ×{n}" for b, n in counts.most_common())
        with ui.column().classes("gap-0"):
            ui.label(f"{schema.sentence(situation)} (taught {sum(counts.values())}×)")
            ui.label(f"→ {chosen}").classes("tangy-muted")
    return row


def end_summary(session: TeachingSession) -> Callable[[], None]:
    """What a teaching session taught, read before it is closed; returns the drawing of it."""
    activity = session.activity
    mine = session.store.pairs(activity.name, session=session.session_id)
    situations = len(session.taught(this_session_only=True))
    teachers = session.store.teachers(activity.name)
    everyone = len(session.store.pairs(activity.name))

    def draw() -> None:
        with ui.card().classes("tangy-card bg-green-1"):
            ui.label(f"Teaching {activity.title} ended").classes("text-h6")
            noun = "demonstration" if len(mine) == 1 else "demonstrations"
            places = "situation" if situations == 1 else "situations"
            ui.label(f"{session.teacher}, you saved {len(mine)} {noun} in {situations} {places}.")
            by = ", ".join(teachers) or "nobody yet"
            ui.label(f"{activity.title} has {everyone} demonstrations in all, by {by}.")
            ui.link("See and train what Tangy learned (Learned page)", LEARNED.path).classes("text-lg") \
                .style("color: #0d3c7a")  # 4.5:1 on the light green
    return draw
