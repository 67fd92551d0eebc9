"""What the robot's cameras see (paper Fig. 3), on the pages that run the robot."""

from __future__ import annotations

import html
from collections.abc import Callable

from nicegui import ui

from tangy_bt.app.state import AppState


def camera_panel(state: AppState) -> Callable[[], None]:
    """The robot's sensor views (paper Fig. 3): each camera's last frame and what was read in
    it. Returns the refresh to call on the page's timer; a frame is fetched only when new."""
    with ui.card().classes("tangy-card") as card:
        ui.label("What Tangy's cameras see").classes("text-h6")
        views = ui.row().classes("w-full gap-4 items-start")
    shown: dict[str, tuple[ui.image, ui.label, int]] = {}

    def refresh() -> None:
        current = state.camera_views()
        card.visible = bool(current)
        for percept, view in current.items():
            if percept not in shown:
                with views, ui.column().classes("gap-1"):
                    ui.label(view.title).classes("text-subtitle1")
                    image = ui.image().props(f'no-spinner no-transition alt="{html.escape(view.title)}"') \
                        .classes("w-80")
                    caption = ui.label().classes("tangy-muted")
                shown[percept] = (image, caption, 0)
            image, caption, number = shown[percept]
            if view.number != number:
                image.set_source(f"/camera/{percept}?frame={view.number}")
                caption.text = view.caption
                shown[percept] = (image, caption, view.number)

    return refresh
