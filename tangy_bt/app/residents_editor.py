"""Who takes part: the facility's residents, edited where a game or a teaching session starts
(both pages offer the same list, saved for next time)."""

from __future__ import annotations

import itertools
from collections.abc import Callable

from nicegui import ui

from tangy_bt.app.state import AppState
from tangy_bt.app.workers import notify_error
from tangy_bt.errors import TangyError
from tangy_bt.roster import RosterEntry
from tangy_bt.sim.simulated_room import MAX_SEATS


def residents_editor(state: AppState) -> Callable[[], list[RosterEntry]]:
    """The facility's residents, one row each (name, seat), kept in ``FACILITY/residents.csv``.
    Returns what the rows say now, checked and saved: a game or a teaching session starts with
    exactly the people on the screen, and the list is there next time."""
    saved, was_saved = state.residents()
    rows: list[tuple[ui.input, ui.number]] = []
    with ui.expansion(f"Residents taking part ({len(saved)})", icon="groups").classes("w-full text-lg") as panel:
        if not was_saved:
            ui.label("Example names: type your residents' names and seats; they are saved for next time.") \
                .classes("tangy-muted")
        table = ui.column().classes("gap-1")
        with ui.row().classes("gap-4"):
            ui.button("Add a resident", on_click=lambda: add("", _next_seat())).props("outline")
            ui.button("Save residents", on_click=lambda: save_or_say()).props("color=teal-10")

    def _next_seat() -> int:
        seats = [int(seat.value or 0) for _, seat in rows]
        return max(seats, default=0) + 1

    added = itertools.count(1)  # row names stay unique after a removal

    def add(name: str, seat_number: int) -> None:
        number = next(added)
        with table, ui.row().classes("items-end gap-2") as row:
            name_field = ui.input(f"Resident {number}: name", value=name).classes("w-64")
            seat = ui.number(f"Resident {number}: seat", value=seat_number, min=1, max=MAX_SEATS,
                             precision=0).classes("w-40")
            pair = (name_field, seat)
            ui.button(f"Remove resident {number}", on_click=lambda: remove(row, pair)).props("flat color=dark")
        rows.append(pair)
        panel.text = f"Residents taking part ({len(rows)})"

    def remove(row: ui.row, pair: tuple[ui.input, ui.number]) -> None:
        rows.remove(pair)
        row.delete()
        panel.text = f"Residents taking part ({len(rows)})"

    def save(*, announce: bool = False) -> list[RosterEntry]:
        entries = [RosterEntry(str(name.value or ""), int(seat.value or 0)) for name, seat in rows]
        checked = state.save_residents(entries)
        if announce:
            ui.notify(f"Saved {len(checked)} residents", type="positive")
        return checked

    def save_or_say() -> None:
        try:
            save(announce=True)
        except TangyError as exc:
            notify_error(exc)

    for entry in saved:
        add(entry.name, entry.seat)
    return save
