"""The Facilitate page: start a game (activity, residents, options, policy, room, the simulated
room or the facility's robot, supervision) and watch it run (:mod:`tangy_bt.app.live_view`)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from nicegui import ui

from tangy_bt.app.facilitate_choices import BUILT_IN, policy_options, remember, remembered
from tangy_bt.app.foxglove_switch import foxglove_line, foxglove_switch, requested_port
from tangy_bt.app.frame import FACILITATE, header, scroll_to
from tangy_bt.app.live import GameRequest
from tangy_bt.app.live_view import live_view
from tangy_bt.app.residents_editor import residents_editor
from tangy_bt.app.robot_choice import robot_picker
from tangy_bt.app.state import AppState
from tangy_bt.app.workers import notify_error
from tangy_bt.errors import TangyError
from tangy_bt.runtime.autonomy import UNSURE_RULE, Autonomy

#: The game's seed in a caregiver's words: the same number replays the same simulated game.
GAME_NUMBER = "Game number (the same number plays the same game again)"


def register(state: AppState) -> None:
    FACILITATE.register(lambda: facilitate_page(state))


def facilitate_page(state: AppState) -> None:
    top = header(state, "Facilitate")
    with ui.column().classes("w-full q-pa-md gap-4"):
        live = ui.column().classes("w-full")  # above the form: a game's result stays at the top after it
        setup = ui.column().classes("w-full")
    with live:
        foxglove_line(lambda: state.game)
    _setup_form(state, setup, live)
    live_view(state, live, setup, top)


def _option_inputs(activity: Any, box: ui.element, inputs: dict[str, ui.element], facility: Any) -> None:
    """Replace the option fields, in ``box`` and in ``inputs``, by ``activity``'s: the form sends
    exactly the chosen activity's options, never one left from the activity chosen before.
    Each is labelled by its words (short enough to fit); a field typed into has its help below."""
    box.clear()
    inputs.clear()
    with box:
        for option in activity.options:
            label = option.what.capitalize()
            offered = _offered(activity, option, facility)
            if offered is not None:
                field = ui.select(offered, multiple=option.many, label=label,
                                  value=list(option.default) if option.many else option.default)
                field.props["use-chips"] = option.many
            elif option.kind in ("int", "float") and not option.many:
                field = ui.number(label, value=option.default, min=option.minimum, max=option.maximum,
                                  precision=0 if option.kind == "int" else None)
                field.props["hint"] = option.help  # a prop, not markup: escaped once, by Vue
            else:
                field = ui.input(label, value=",".join(map(str, option.default)) if option.many else option.default)
                field.props["hint"] = option.help
            inputs[option.name] = field.classes("w-96")


def _offered(activity: Any, option: Any, facility: Any) -> Mapping[str, str] | None:
    """What the caregiver chooses ``option``'s value from, by name: the facility's (Trivia's
    categories in its question bank), else the option's fixed choices; None: she types it. A
    facility whose content cannot be read leaves the field to type in and says why."""
    try:
        found = activity.option_choices(option.name, facility.root)
    except TangyError as exc:
        notify_error(exc)
        found = None
    if found is None and option.choices:
        found = {c: str(c).replace("_", " ") for c in option.choices}
    return found


def _setup_form(state: AppState, setup: ui.column, live: ui.column) -> None:
    names = state.registry.activity_names
    facility = state.facility
    last = remembered(facility)
    with setup, ui.card().classes("tangy-card"):
        ui.label("Start a game").classes("text-h5")
        with ui.row().classes("items-end gap-4"):
            activity = ui.select({n: state.activity(n).title for n in names},
                                 value=last.get("activity") if last.get("activity") in names else names[0],
                                 label="Activity").classes("w-64")
        residents = residents_editor(state)
        options_box = ui.row().classes("gap-4")
        inputs: dict[str, ui.element] = {}
        with ui.row().classes("items-end gap-4"):
            policy = ui.select({}, label="What Tangy learned from").classes("w-96")
            vision = ui.checkbox("Use the cameras (vision)")
        with ui.expansion("Advanced").classes("w-96"):
            seed = ui.number(GAME_NUMBER, value=0, min=0, precision=0).classes("w-full")
            policy_file_path = ui.input("A policy file, by its full path (instead of the choice above)") \
                .classes("w-full")
            foxglove = foxglove_switch(last)

        def chosen_activity(name: str) -> None:
            _option_inputs(state.activity(name), options_box, inputs, facility)
            offered = policy_options(facility, name)
            policy.set_options(offered, value=(last.get("policies") or {}).get(name, BUILT_IN))
            if policy.value not in offered:
                policy.value = BUILT_IN

        chosen_activity(activity.value)
        activity.on_value_change(lambda e: chosen_activity(e.value))
        rooms = _rooms(state)
        room = ui.select(list(rooms), value=last.get("room") if last.get("room") in rooms else next(iter(rooms)),
                         label="Room").classes("w-96")
        robot = robot_picker(state)
        with ui.row().classes("items-end gap-4"):
            supervised = ui.checkbox("Supervise: show each behavior before it starts",
                                     value=bool(last.get("supervised")))
            caregiver = ui.input("Your name (saved with every behavior you pick)",
                                 value=last.get("supervisor") or "").classes("w-96")
            modes = {m.value: m.label for m in Autonomy}
            autonomy = ui.select(modes, value=last.get("autonomy") if last.get("autonomy") in modes
                                 else Autonomy.ASK_ALL.value,
                                 label="While supervising, Tangy should").classes("w-64").props(
                                     'aria-label="Autonomy"')
        ui.label(UNSURE_RULE).classes("tangy-muted")

        async def start() -> None:
            from tangy_bt.learning import policy_file

            try:
                request = GameRequest(
                    activity=activity.value, residents=residents(), seed=int(seed.value or 0),
                    options={name: _value(field) for name, field in inputs.items()},
                    policy=_path(policy_file_path.value) or _path(policy.value), vision=bool(vision.value),
                    room=rooms[room.value](),
                    supervised_by=_supervisor(bool(supervised.value), caregiver.value),
                    autonomy=Autonomy(autonomy.value), robot=robot(), caregiver=(caregiver.value or "").strip(),
                    untaught_seconds=state.settings.untaught_seconds,
                    foxglove_port=requested_port(foxglove, state.settings.foxglove_port))
                loaded = None if request.policy is None else await state.workers.in_process(
                    policy_file.load, request.policy, state.activity(request.activity).schema)
                game = await state.workers.in_thread(state.start_game, request, loaded)  # or trains the built-in forest
                remember(facility, activity=activity.value, policy=policy.value or BUILT_IN, room=room.value,
                         supervised=bool(supervised.value), supervisor=(caregiver.value or "").strip(),
                         foxglove=bool(foxglove.value), autonomy=autonomy.value)
            except TangyError as exc:  # a bug too, in one line (the app's log has the rest)
                notify_error(exc)
                return
            ui.notify(f"The game has started; {game.events_note}", type="positive")
            scroll_to(live)

        ui.button("Start game", on_click=start).props("color=primary size=lg")


def _rooms(state: AppState) -> dict[str, Callable[[], Any]]:
    """The rooms a game can be played in, the first chosen unless the caregiver chose another
    last time: the default room with tables, the plain 2-D model, and the facility's own room
    file (``FACILITY/room.toml``, from ``tangy room template``)."""
    from tangy_bt.navigation import floor_plan as rooms

    found: dict[str, Callable[[], Any]] = {"Default room: two tables of six": rooms.default_room,
                                           "No furniture (the robot drives straight)": lambda: None}
    own = state.facility.room_file()
    if own is not None:
        found[f"This facility's room ({own.name})"] = lambda: rooms.load(own)
    return found


def _supervisor(supervised: bool, name: str | None) -> str | None:
    if not supervised:
        return None
    if not (name or "").strip():
        raise TangyError("type your name to supervise: the behaviors you pick are saved as your demonstrations")
    return name.strip()


def _value(field: ui.element) -> Any:
    value = field.value
    return int(value) if isinstance(value, float) and value.is_integer() else value


def _path(text: str | None) -> Any:
    from pathlib import Path

    return Path(text.strip()) if text and text.strip() else None
