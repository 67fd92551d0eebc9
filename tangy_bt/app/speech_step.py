"""Step 4 of the Behaviors page: type what Tangy says, offered only the placeholders the game
always fills for this behavior, and checked as it is typed."""

from __future__ import annotations

from typing import TYPE_CHECKING

from nicegui import ui

from tangy_bt.app.workers import notify_error
from tangy_bt.errors import TangyError

if TYPE_CHECKING:
    from tangy_bt.app.behaviors_page import BehaviorsPage


def speech_step(page: BehaviorsPage, box: ui.column) -> None:
    """Step 4 in ``box``, for the behavior ``page`` edits; Next keeps the speech in the editor."""
    box.clear()
    name = page.editor.name
    assert name is not None
    with box:
        if not page.editor.change_speech:
            ui.label("The speech stays as it is.").classes("tangy-muted")
            ui.button("Next", on_click=page.stepper.next).props("color=primary")
            return
        allowed = page.library.allowed_placeholders(name)
        text = ui.textarea("What Tangy says", value=page.library.get(name).speech).classes("w-full")
        checked = ui.label().classes("tangy-muted")
        if allowed:
            ui.label("Tangy fills these in when it speaks:").classes("tangy-muted")
            with ui.row().classes("gap-2"):
                for field in allowed:
                    ui.button(f"Insert {{{field}}}", on_click=lambda f=field: _insert(text, f)).props("outline")

        def check() -> None:
            try:
                page.library.check_speech(name, text.value or "")
                checked.text = "Ready."
            except TangyError as exc:
                checked.text = str(exc)

        text.on_value_change(lambda _: check())
        check()

        def keep() -> None:
            try:
                page.editor.enter_speech(text.value or "")
            except TangyError as exc:
                notify_error(exc)
                return
            page.preview_step()
            page.stepper.next()

        with ui.row().classes("gap-2"):
            ui.button("Back", on_click=page.stepper.previous).props("flat")
            ui.button("Next: preview", on_click=keep).props("color=primary")


def _insert(text: ui.textarea, field: str) -> None:
    text.value = f"{(text.value or '').rstrip()} {{{field}}}".strip()
