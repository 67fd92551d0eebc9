"""The Teach page: the paper's activity demonstration interface (Sect. 4.3.1, Fig. 3) — the
robot's command centre, what it perceives, the room set up by the teacher, and the
situations taught so far."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from nicegui import ui

from tangy_bt.app.frame import TEACH, header
from tangy_bt.app.residents_editor import residents_editor
from tangy_bt.app.robot_choice import robot_picker
from tangy_bt.app.room_plan import room_svg, room_view
from tangy_bt.app.sensor_views import camera_panel
from tangy_bt.app.state import AppState
from tangy_bt.app.teach_lists import capped_rows, end_summary, perceived_lines, said, speech_line, taught_row
from tangy_bt.app.tree_view import tree_panel
from tangy_bt.app.workers import notify_error, page_gone, reports_errors
from tangy_bt.errors import TangyError
from tangy_bt.sim.players import Scenario
from tangy_bt.teaching.coverage import coverage_gaps
from tangy_bt.teaching.session import NotNow


def register(state: AppState) -> None:
    TEACH.register(lambda: teach_page(state))


def teach_page(state: AppState) -> None:
    header(state, "Teach")
    with ui.column().classes("w-full q-pa-md gap-4"):
        ended = ui.column().classes("w-full")
        start_box = ui.column().classes("w-full")
        teaching_box = ui.column().classes("w-full")

    def show(summary: Callable[[], None] | None = None) -> None:
        """The form or the session; after a session, the form under what it taught."""
        start_box.visible = state.teaching is None
        teaching_box.visible = state.teaching is not None
        ended.clear()
        if summary is not None:
            with ended:
                summary()
        if state.teaching is not None:
            _teaching_view(state, teaching_box, show)

    _teach_form(state, start_box, show)
    show()


def _teach_form(state: AppState, box: ui.column, show: Any) -> None:
    names = state.registry.activity_names
    with box, ui.card().classes("tangy-card"):
        ui.label("Teach Tangy an activity").classes("text-h5")
        ui.label("You play the activity through Tangy: set up what the residents do, then press what Tangy "
                 "should do. Every press is saved as a demonstration.").classes("tangy-muted")
        with ui.row().classes("items-end gap-4"):
            teacher = ui.input("Your name (saved with every demonstration)").classes("w-96")
            activity = ui.select({n: state.activity(n).title for n in names}, value=names[0],
                                 label="Activity").classes("w-64")
        residents = residents_editor(state)
        with ui.row().classes("items-end gap-4"):
            skip = ui.checkbox("Skip arm gestures (faster)", value=True)
            speed = ui.number("Speed (1 to 3)", value=1.0, min=1.0, max=3.0, step=0.5).classes("w-40")
            vision = ui.checkbox("Use the cameras (vision)")
        robot = robot_picker(state)

        @reports_errors
        async def start() -> None:
            await state.workers.in_thread(state.start_teaching, activity.value, teacher.value or "",
                                          residents=residents(), skip_motion=bool(skip.value),
                                          speed=float(speed.value or 1.0), vision=bool(vision.value), robot=robot())
            show()

        ui.button("Start teaching", on_click=start).props("color=primary size=lg")


#: The command centre and what Tangy perceives stay side by side down to a tablet held upright
#: (768 px), so a teacher never scrolls between pressing and checking; long labels wrap.
TEACH_STYLE = """
.tangy-teach-row { display: grid; grid-template-columns: minmax(0, 1fr) minmax(0, 1fr); gap: 16px; width: 100%; }
@media (max-width: 700px) { .tangy-teach-row { grid-template-columns: minmax(0, 1fr); } }
.tangy-commands .q-btn__content { white-space: normal; text-align: left; }
"""


def _scenario_buttons(scenarios: Mapping[str, Scenario], stage: Callable[[str], None]) -> None:
    for name, scenario in scenarios.items():
        button = ui.button(scenario.title(name), on_click=lambda n=name: stage(n)) \
            .props("color=teal-10")
        button.props["title"] = scenario.description  # an attribute, not markup: escaped once, by Vue


def _teaching_view(state: AppState, box: ui.column, show: Any) -> None:
    session = state.teaching
    assert session is not None
    activity = session.activity
    labels = {b.name: b.label for b in activity.behaviors()}
    opened: dict[str, bool] = {}
    box.clear()
    ui.add_css(TEACH_STYLE)
    with box:
        ui.label(f"Teaching {activity.title} as {session.teacher}").classes("text-h5")
        with ui.element("div").classes("tangy-teach-row"):
            with ui.card().classes("w-full"):
                ui.label("Robot command centre: what should Tangy do now?").classes("text-h6")
                whom = ui.select({}, label="Go to whom (asking for help)").classes("w-full")
                with ui.row().classes("items-center gap-2") as holding:
                    held = ui.label("").classes("text-negative")
                    ui.button("Resume", on_click=lambda: resume()).props("color=primary")
                commands = ui.row().classes("gap-2 tangy-commands")
            with ui.card().classes("w-full"):
                ui.label("What Tangy perceives").classes("text-h6")
                perceived = ui.column().classes("gap-0")
                plan = ui.html("", sanitize=False).classes("w-full")
        with ui.card().classes("tangy-card"):
            ui.label("What Tangy says and shows").classes("text-h6")
            speech = ui.label().classes("text-lg")
            tablet = ui.label().classes("text-lg").style("white-space: pre-line")
            ui.label("Said so far (newest first)").classes("text-subtitle1")
            so_far = ui.log(max_lines=500).classes("w-full h-40").props('aria-label="Said so far"')
        cameras = camera_panel(state)
        tree_panel(lambda: state.teaching_tree,
                   lambda: {b.name: b.label for b in state.teaching.activity.behaviors()} if state.teaching else {})
        who = None
        if session.scenarios:
            per_player = {n: s for n, s in session.scenarios.items() if s.takes_player}
            for_group = {n: s for n, s in session.scenarios.items() if not s.takes_player}
            with ui.card().classes("tangy-card"):
                ui.label("Set up the room (the simulated residents do only what you set up)").classes("text-h6")
                if per_player:
                    with ui.row().classes("items-end gap-2"):
                        who = ui.select(dict(session.players),
                                        value=session.players[0][0], label="Resident").classes("w-56")
                        _scenario_buttons(per_player, lambda name: stage(name))
                if for_group:  # about the whole room: no resident to pick
                    with ui.row().classes("items-center gap-2"):
                        ui.label("The whole group:")
                        _scenario_buttons(for_group, lambda name: stage(name))
        with ui.card().classes("tangy-card"):
            ui.label("Information: the situations taught so far").classes("text-h6")
            taught = ui.column().classes("w-full gap-1")
            ui.label("Demonstrations of this session (newest first)").classes("text-subtitle1")
            pairs = ui.column().classes("w-full gap-1")
            with ui.row().classes("items-center gap-4"):
                finder = ui.button("Find what to teach next", on_click=lambda: teach_next()).props("color=teal-10")
                ui.button("End teaching", on_click=lambda: end()).props("color=dark")
            next_box = ui.column().classes("w-full gap-1")

    def pair_row(pair: Any) -> None:
        with ui.row().classes("items-center gap-2"):
            ui.label(f"#{pair.id}: {labels.get(pair.behavior, pair.behavior)}").classes("w-80")
            ui.button(f"Undo #{pair.id}", on_click=lambda p=pair.id: undo(p)).props("outline")
            ui.select({b: labels.get(b, b) for b in activity.schema.behaviors}, value=pair.behavior,
                      label=f"Relabel #{pair.id}",
                      on_change=lambda e, p=pair.id: relabel(p, e.value)).classes("w-72")

    shown = {"said": 0}

    def refresh() -> None:
        mine = session.store.pairs(activity.name, session=session.session_id)
        perceived_lines(session, perceived, labels, {p.id for p in mine})
        room = room_view(session.parts.env, session.parts.game.players)
        if room is not None:
            plan.content = room_svg(room)
        spoken = said(session)
        speech.text = speech_line(spoken)
        tablet.text = f"On the tablet: {spoken.tablet or (room.tablet if room else '')}" \
            if spoken.tablet or (room and room.tablet) else "The tablet is blank"
        if len(spoken.so_far) != shown["said"]:
            so_far.clear()
            for line in spoken.so_far:
                so_far.push(line)
            shown["said"] = len(spoken.so_far)
        asking = dict(session.asking_for_help())
        whom.set_options(dict(asking),  # by name: an id such as p3 means nothing to a caregiver
                         value=whom.value if whom.value in asking else next(iter(asking), None))
        whom.visible = bool(asking)
        why = session.holding()  # on a robot: its e-stop, or a pause (a dropped link's, until resumed)
        holding.visible, held.text = why is not None, f"Tangy holds still: {why}" if why else ""
        cameras()
        capped_rows(taught, session.taught(), taught_row(activity.schema, labels), "situations", opened)
        capped_rows(pairs, mine[::-1], pair_row, "demonstrations", opened)

    goes_to_player = {b.name for b in activity.behaviors() if b.location == "user"}

    def command(behavior: str) -> None:
        try:
            pair = session.command(behavior, whom.value if behavior in goes_to_player and whom.visible else None)
        except NotNow as exc:  # the room does not call for it: said, and gone by itself
            ui.notify(f"{labels.get(exc.behavior, exc.behavior)} can't be done now: {exc.reason}", type="warning",
                      position="bottom-right", timeout=5000)
            refresh()  # a hold that refused it shows, with its Resume
            return
        except TangyError as exc:
            notify_error(exc)
            refresh()
            return
        ui.notify(f"Saved #{pair.id}: {labels.get(behavior, behavior)}", type="positive", position="bottom-right",
                  timeout=1500)
        refresh()

    def resume() -> None:
        result = session.resume()
        ui.notify(f"Resume: {result.words()}", type="positive" if result.confirmed else "warning")
        refresh()

    def stage(scenario: str) -> None:
        try:
            session.stage(scenario, who.value if session.scenarios[scenario].takes_player and who else None)
        except TangyError as exc:
            notify_error(exc)
            return
        refresh()

    def undo(pair_id: int) -> None:
        session.undo(pair_id)
        ui.notify(f"Removed #{pair_id}")
        refresh()

    def relabel(pair_id: int, behavior: str) -> None:
        pair = session.relabel(pair_id, behavior)
        if pair.behavior == behavior:
            ui.notify(f"#{pair_id} now teaches {labels.get(behavior, behavior)}")
        refresh()

    def end() -> None:
        summary = end_summary(session)
        state.end_teaching()
        show(summary)

    @reports_errors
    async def teach_next() -> None:
        """The games take a while: say so where the list will be, and take no second press
        meanwhile (the first press used to leave a blank space, inviting a second)."""
        demos = await state.workers.in_thread(session.store.demonstrations, activity.schema)
        next_box.clear()
        if not len(demos):
            ui.notify("Teach a few demonstrations first")
            return
        with next_box:
            ui.label("Playing simulated games to find the situations not taught yet ...").classes("tangy-muted")
            ui.spinner(size="2em")
        finder.disable()
        try:
            found = await state.workers.in_process(coverage_gaps, activity.name, state.settings.facility, demos)
        finally:
            finder.enable()
        if page_gone(next_box):
            return
        next_box.clear()
        with next_box:
            ui.label("Teach next (most likely first):").classes("text-subtitle1")
            if not found:
                ui.label("Every situation met in the simulated games was taught.")
            for gap in found[:10]:
                ui.label(f"{gap.share:.0%} of decisions, taught {gap.support}×: {activity.schema.sentence(gap.state)}")

    with commands:
        for behavior in activity.schema.behaviors:
            ui.button(labels.get(behavior, behavior), on_click=lambda b=behavior: command(b)).props("color=primary")
    refresh()
