"""The *Robot* choice of the Facilitate and Teach pages: the simulated room, or the facility's
robot over ROS (its profile, ``FACILITY/robot.toml`` from ``tangy robot template``). Choosing the
robot checks it at once, as ``tangy robot check`` does, and says the result in plain words, so a
caregiver knows before pressing Start whether the robot is there and has what the game needs."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from nicegui import ui

from tangy_bt.app.state import AppState
from tangy_bt.facility import Facility

SIMULATED = "The simulated room"


def robot_choices(facility: Facility) -> dict[str, Path | None]:
    found: dict[str, Path | None] = {SIMULATED: None}
    profile = facility.folder.robot
    if profile.exists():
        found[f"This facility's robot ({profile.name})"] = profile
    return found


#: On the robot the room chosen for the simulation is not used (tangy_bt.app.live.LiveGame).
ROBOT_ROOM = "On the robot, Tangy goes to the seats of this facility's own room (not a simulated one)."


def robot_picker(state: AppState) -> Callable[[], Path | None]:
    """The choice and its check's words; returns what the form sends: the profile, or None."""
    from tangy_bt.ros.check import in_words

    choices = robot_choices(state.facility)
    with ui.row().classes("items-center gap-4"):
        chosen = ui.select(list(choices), value=SIMULATED, label="Robot").classes("w-96")
        check = ui.button("Check the robot", on_click=lambda: checked()).props("outline")
        said = ui.label("").classes("tangy-robot-check")
    seats = ui.label(ROBOT_ROOM).classes("tangy-muted")
    seats.visible = False
    if len(choices) == 1:
        said.text = ("No robot is set up for this facility yet: to play on the real robot, ask whoever set "
                     "it up to put its profile in the facility folder.")
    check.visible = False

    async def checked() -> None:
        profile = choices[chosen.value]
        if profile is None:
            return
        said.text = "Checking the robot..."
        ready, words = await state.workers.in_thread(in_words, profile)
        said.text = words
        said.classes(replace="tangy-robot-check " + ("text-positive" if ready else "text-negative"))

    async def changed() -> None:
        check.visible = seats.visible = choices[chosen.value] is not None
        if check.visible:
            await checked()
        else:
            said.text = ""
    chosen.on_value_change(changed)
    return lambda: choices[chosen.value]
