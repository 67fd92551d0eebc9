"""The History page: every kept session (``FACILITY/sessions/``), filterable, and each one as a
replay — a time slider, play and pause at 1× to 16×, the room, the tablet, the transcript, what
Tangy was doing and why, and the tree, as they were at that moment; jumps to each help request,
supervision pick and emergency stop; and *Teach this differently* from any replayed decision.

The page only draws: :class:`tangy_bt.sessions.replay.Replay` says what the session was at each
moment, and reading a record happens off the event loop (the stop shares it).
"""

from __future__ import annotations

import html
from collections.abc import Mapping, Sequence
from typing import Any

from nicegui import ui

from tangy_bt.app.frame import HISTORY, header
from tangy_bt.app.room_plan import RoomView, room_svg
from tangy_bt.app.shown_decision import SOURCE_WORDS
from tangy_bt.app.state import AppState
from tangy_bt.app.tree_view import CSS as TREE_CSS
from tangy_bt.app.tree_view import tree_html
from tangy_bt.app.workers import notify_error, reports_errors
from tangy_bt.errors import TangyError
from tangy_bt.events import Event
from tangy_bt.learning.decision import Decision
from tangy_bt.local_time import in_local_time
from tangy_bt.names import check_name
from tangy_bt.sessions.archive import SessionArchive, SessionSummary
from tangy_bt.sessions.replay import Frame, Mark, Replay, clock

SPEEDS = (1, 2, 4, 8, 16)
#: How often a playing replay moves on (and the page redraws).
PLAY_SECONDS = 0.2
ALL = "all"
#: The store's session for corrections taught from a replay: which session they came from.
CORRECTION_SESSION = "replay-correction:{id}"


def register(state: AppState) -> None:
    HISTORY.register(lambda: history_page(state))
    ui.page(f"{HISTORY.path}/{{session_id}}", title="Tangy: replay")(lambda session_id: replay_page(state, session_id))


def person(header: Mapping[str, Any]) -> str:
    """Who taught or supervised, as someone typed it; "" when nobody did (the record then names
    the computer's account, which says nothing to a caregiver)."""
    return str(header.get("who") or "") if header.get("named", True) else ""


def session_row(summary: SessionSummary, titles: Mapping[str, str]) -> dict[str, Any]:
    """One line of the list: when (this computer's clock), activity (by its title; an activity
    no longer installed by its name), kind, who, how long, outcome, residents."""
    settings = summary.header.get("settings", {})
    names = settings.get("residents")
    return {"id": summary.id, "date": in_local_time(summary.started), "started": summary.started,
            "activity_name": summary.activity,
            "activity": titles.get(summary.activity, summary.activity),
            "kind": summary.header.get("kind", "?"), "who": person(summary.header),
            "length": clock(summary.game_seconds), "outcome": summary.result,
            "residents": ", ".join(names) if names else f"{settings.get('players', '?')} (example names)"}


def matching(rows: Sequence[dict[str, Any]], *, activity: str = ALL, kind: str = ALL, text: str = "") -> list[dict]:
    """The rows an activity, a kind and a piece of text (in who, outcome or residents) pick."""
    words = text.strip().lower()
    return [r for r in rows if activity in (ALL, r["activity_name"]) and kind in (ALL, r["kind"])
            and (not words or words in f"{r['who']} {r['outcome']} {r['residents']} {r['date']}".lower())]


def history_page(state: AppState) -> None:
    header(state, HISTORY.title)
    titles = {n: state.activity(n).title for n in state.registry.activity_names}
    rows = [session_row(s, titles) for s in reversed(SessionArchive(state.settings.facility).summaries())]  # newest
    columns = [{"name": n, "label": label, "field": n, "align": "left", "sortable": n != "open"}
               for n, label in (("date", "When (this computer's clock)"), ("activity", "Activity"), ("kind", "Kind"),
                                ("who", "Who"), ("length", "How long"), ("outcome", "Outcome"),
                                ("residents", "Residents"), ("open", ""))]
    columns[0][":sort"] = "(a, b, rowA, rowB) => rowA.started.localeCompare(rowB.started)"  # not by the words
    with ui.column().classes("w-full q-pa-md gap-4"):
        ui.label("Past sessions").classes("text-h5")
        if not rows:
            ui.label("No session is kept yet: every game and teaching session will be, in the facility "
                     "folder.").classes("tangy-muted")
        with ui.row().classes("items-end gap-4"):
            activities = ui.select({ALL: "All activities", **titles}, value=ALL, label="Activity").classes("w-64")
            kinds = ui.select({ALL: "Games and teaching", "game": "Games", "teaching": "Teaching"}, value=ALL,
                              label="Kind").classes("w-64")
            text = ui.input("Who, resident or outcome").classes("w-80")
        table = ui.table(columns=columns, rows=rows, row_key="id", pagination=25).classes("w-full")
        table.add_slot("body-cell-open", """
            <q-td :props="props"><q-btn color="primary" no-caps label="Replay" :aria-label="'Replay ' + props.row.id"
              @click="() => $parent.$emit('replay', props.row)"/></q-td>""")
        table.on("replay", lambda e: ui.navigate.to(f"{HISTORY.path}/{e.args['id']}"))

    def refilter() -> None:
        table.rows = matching(rows, activity=activities.value, kind=kinds.value, text=text.value or "")
        table.update()

    for field in (activities, kinds, text):
        field.on_value_change(refilter)


def replay_page(state: AppState, session_id: str) -> None:
    header(state, HISTORY.title)
    ui.add_css(TREE_CSS)
    box = ui.column().classes("w-full q-pa-md gap-4")

    async def load() -> None:
        try:
            replay = await state.workers.in_thread(_replay, state, session_id)
        except TangyError as exc:
            with box:
                ui.label(str(exc)).classes("text-h6 tangy-unconfirmed")
                ui.link("Back to the list", HISTORY.path)
            notify_error(exc)
            return
        _replay_view(state, box, session_id, replay)

    ui.timer(0.0, load, once=True)


def _replay(state: AppState, session_id: str) -> Replay:
    """Read and index a record (in a worker thread: a long game's record is megabytes)."""
    record = SessionArchive(state.settings.facility).read(session_id)
    activity = record.header.get("activity", "")
    if activity not in state.registry.activity_names:
        return Replay(record)
    found = state.activity(activity)
    return Replay(record, found.format_event, {b.name: b.label for b in found.behaviors()})


def _room(replay: Replay, frame: Frame) -> RoomView:
    room = (replay.record.scene or {}).get("room")
    tables = [(tuple(t["centre"]), tuple(t["size"])) for t in room["tables"]] if room else []
    outline = (tuple(room["origin"]), tuple(room["size"])) if room else None
    return RoomView([(p.id, p.name, p.position) for p in replay.players], frame.robot, list(frame.asking),
                    frame.tablet, frame.robot_at, tables, outline)


def _replay_view(state: AppState, box: ui.column, session_id: str, replay: Replay) -> None:
    head = replay.record.header
    activity_name = head.get("activity", "")
    activity = state.activity(activity_name) if activity_name in state.registry.activity_names else None
    labels = {b.name: b.label for b in activity.behaviors()} if activity is not None else {}
    now: dict[str, Any] = {"t": 0.0, "playing": False, "frame": None, "lines": 0}
    with box:
        ui.link("← All sessions", HISTORY.path)
        outcome = (replay.record.outcome or {}).get("message") or (replay.record.outcome or {}).get("outcome",
                                                                                                   "unfinished")
        ui.label(f"{activity.title if activity else activity_name} {head.get('kind', '')}, "
                 f"{in_local_time(head.get('started'))}, by {person(head) or 'someone'}: "
                 f"{outcome}").classes("text-h5")
        with ui.row().classes("items-center gap-4 w-full no-wrap"):
            play = ui.button("Play").props("color=primary size=lg")
            speed = ui.select({s: f"{s}×" for s in SPEEDS}, value=1, label="Speed").classes("w-28")
            slider = ui.slider(min=0, max=max(replay.duration, 0.1), step=0.5, value=0).classes("w-full").props(
                'label aria-label="Time in the session"')
            shown_at = ui.label().classes("text-lg").style("min-width: 9rem")
        with ui.row().classes("gap-2"):
            ui.button("Next decision", on_click=lambda: go(_next_decision(replay, now["t"]))).props("color=teal-10")
            for mark in replay.marks:
                ui.button(f"{mark.label} ({clock(mark.t)})", on_click=lambda m=mark: go(m.t)).props(
                    f"color={_mark_colour(mark)} outline no-caps")  # a moment to go to, not a live stop button
        with ui.row().classes("w-full gap-4 items-start"):
            with ui.card().classes("tangy-panel"):
                ui.label("What Tangy was doing, and why").classes("text-h6")
                why = ui.column().classes("w-full gap-1")
                with ui.row().classes("items-end gap-2") as teach_box:
                    other = ui.select({}, label="Instead, Tangy should have").classes("w-80")
                    teacher = ui.input("Your name (saved with it)").classes("w-56")
                    ui.button("Teach this differently", on_click=lambda: teach()).props("color=dark")
            with ui.card().classes("tangy-panel"):
                ui.label("The room").classes("text-h6")
                plan = ui.html("", sanitize=False).classes("w-full")
                tablet = ui.label().classes("text-lg")
        with ui.card().classes("tangy-card"):
            ui.label("Transcript").classes("text-h6")
            transcript = ui.log(max_lines=400).classes("w-full h-64").props('aria-label="Transcript"')
        with ui.expansion("Tree: what Tangy's behavior tree was doing", icon="account_tree").classes("tangy-card"):
            tree = ui.html("", sanitize=False).classes("w-full")

    def draw() -> None:
        frame = replay.at(now["t"])
        before: Frame | None = now["frame"]
        now["frame"] = frame
        shown_at.text = f"{clock(frame.t)} / {clock(replay.duration)}"
        slider.props(f'label-value="{clock(frame.t)}"')  # the bubble over the handle: m:ss, not 127.4 (seconds)
        plan.content = room_svg(_room(replay, frame))
        tablet.text = f"Tablet: {frame.tablet}" if frame.tablet else "Tablet: (blank)"
        if before is None or frame.transcript[:len(before.transcript)] != before.transcript:
            transcript.clear()  # went back: the transcript as it was then
            now["lines"] = 0
        for line in frame.transcript[now["lines"]:]:
            transcript.push(line)
        now["lines"] = len(frame.transcript)
        tree.content = tree_html(frame.tree, frame.interrupted, labels)
        if before is None or before.decision is not frame.decision:
            _why(why, frame.decision, labels, activity.schema if activity is not None else None)
            teach_box.visible = frame.decision is not None and activity is not None
            if frame.decision is not None:
                other.set_options({n: label for n, label in labels.items() if n != frame.decision["name"]},
                                  value=None)

    def go(t: float) -> None:
        now["t"] = min(max(0.0, t), replay.duration)
        slider.value = round(now["t"], 1)  # its change handler draws
        draw()

    def moved(event: Any) -> None:
        if abs(float(event.value) - now["t"]) >= 0.25:  # not the slider following the player
            now["t"] = float(event.value)
            draw()

    def toggle() -> None:
        now["playing"] = not now["playing"]
        if now["playing"] and now["t"] >= replay.duration:
            now["t"] = 0.0
        play.text = "Pause" if now["playing"] else "Play"

    def tick() -> None:
        if not now["playing"]:
            return
        now["t"] = min(replay.duration, now["t"] + PLAY_SECONDS * float(speed.value or 1))
        if now["t"] >= replay.duration:
            toggle()
        slider.value = round(now["t"], 1)
        draw()

    @reports_errors
    async def teach() -> None:
        decision = now["frame"].decision if now["frame"] is not None else None
        if decision is None or activity is None:
            return
        if not other.value:
            raise TangyError("choose what Tangy should have done instead")
        if not (teacher.value or "").strip():
            raise TangyError("type your name first: every demonstration is saved with it")
        name = check_name(teacher.value, what="teacher's name")
        write = state.facility.writer(activity.schema, teacher=name, session=CORRECTION_SESSION.format(id=session_id))
        pair = await state.workers.in_thread(write, dict(decision["state"]), other.value, float(decision["t"]))
        ui.notify(f"Saved as {pair.teacher}'s demonstration #{pair.id}: in that situation, "
                  f"{labels.get(pair.behavior, pair.behavior)}", type="positive")

    play.on_click(toggle)
    slider.on_value_change(moved)
    ui.timer(PLAY_SECONDS, tick)
    draw()


def _next_decision(replay: Replay, t: float) -> float:
    later = [e["t"] for e in replay.record.events if e["type"] == "behavior" and e["t"] > t + 1e-6]
    return later[0] if later else replay.duration


def _mark_colour(mark: Mark) -> str:
    return {"help": "amber-9", "supervision": "indigo-8", "emergency_stop": "red-10"}.get(mark.kind, "dark")


def _why(box: ui.column, decision: Event | None, labels: dict[str, str], schema: Any) -> None:
    """The replayed decision: what, said what, in which situation, from where, how likely each
    was — in the words the Facilitate page uses for a decision as it is taken."""
    box.clear()
    with box:
        if decision is None:
            ui.label("Nothing yet").classes("text-lg")
            return
        taken = Decision.from_event(decision)
        ui.label(f"{labels.get(taken.behavior, taken.behavior)} (at {clock(decision['t'])})").classes("text-lg")
        if decision.get("speech"):
            ui.label(f'"{decision["speech"]}"').classes("tangy-muted")
        situation = (schema.sentence(taken.state) if schema is not None
                     else ", ".join(f"{k.replace('_', ' ')}: {v.replace('_', ' ')}" for k, v in taken.state.items()))
        ui.label("Decided in: " + situation).classes("tangy-muted")
        ui.label(f"From: {SOURCE_WORDS[taken.source]}")
        for behavior, p in sorted((decision.get("probabilities") or {}).items(), key=lambda kv: -kv[1]):
            if p > 0:
                label = labels.get(behavior, behavior)
                ui.label(f"{label}: {p:.0%}").props(f'aria-label="{html.escape(label)}: {p:.0%}"')
