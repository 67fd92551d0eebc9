"""The caregivers' pages: Facilitate (launch and watch a game) and Teach (the paper's activity
demonstration interface: command centre, sensor views, information section).

Pages hold no game state: they read the shared :class:`~tangy_bt.app.state.AppState` on a
timer and send the caregiver's clicks to it, so every tab shows the same robot. Every control
is a real button or input whose accessible name is its visible text; behavior buttons are
named by the behavior's label, as ``tangy behavior list`` prints it.
"""

from __future__ import annotations

import html
import itertools
from collections.abc import Callable
from pathlib import Path
from typing import Any

from nicegui import ui

from tangy_bt.app.live import GameRequest, LiveGame, RoomView, events_file, room_view
from tangy_bt.app.state import AppState, stop_message
from tangy_bt.app.workers import notify_error, reports_errors
from tangy_bt.errors import TangyError
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.sim.room import MAX_SEATS

REFRESH_SECONDS = 0.2
STYLE = """
body { font-size: 18px; }
.tangy-title { font-size: 1.6rem; font-weight: 700; }
.q-btn { min-height: 48px; min-width: 48px; font-size: 1rem; text-transform: none; }
.tangy-estop { font-size: 1.25rem !important; font-weight: 800; min-height: 64px; padding: 0 28px;
               border: 3px solid #fff; }
.tangy-card { width: 100%; }
.tangy-muted { color: #3b3b3b; }
.tangy-bar-label { min-width: 13rem; }
.tangy-panel { flex: 1 1 22rem; min-width: 20rem; }
.tangy-field { width: 100%; max-width: 24rem; }
.nicegui-log, .nicegui-log * { white-space: pre-wrap !important; word-break: break-word; }
.tangy-unconfirmed { color: #b00020 !important; font-weight: 800; }
#tangy-stop-answer { position: fixed; top: 0; left: 50%; transform: translateX(-50%); z-index: 7000;
                     padding: 6px 16px; font-size: 1.1rem; font-weight: 700; background: #fff; color: #1b5e20;
                     border: 2px solid currentColor; border-radius: 0 0 6px 6px; }
#tangy-stop-answer:empty { display: none; }
#tangy-stop-answer.unconfirmed { color: #b00020; }
"""

#: The emergency stop's key (the button says it). Not Esc: that is how people close a drop-down
#: or a dialog, and a menu closed mid-game must not stop the robot. F2 is a single key next to
#: Esc that no menu, dialog or the browser uses (F1 opens the browser's help, F5 reloads).
STOP_KEY = "F2"
#: The emergency stop button's name: what it does and its key.
STOP_BUTTON = f"Emergency stop ({STOP_KEY})"
#: How often each page tells the stop endpoint it is there (the dead man's switch listens).
HEARTBEAT_MS = 1000

#: The emergency stop's own path (``tangy_bt.app.stop_server``): the button and the key call it
#: directly, besides the websocket, and each page sends its heartbeat there. The answer is shown
#: at the top: green when Tangy confirmed the stop, red while it has not (the robot retries).
STOP_SCRIPT = """
(() => {
  const base = `${location.protocol}//${location.hostname}:__PORT__`;
  const call = (path) => fetch(base + path, {method: 'POST', credentials: 'include', keepalive: true,
                                             cache: 'no-store'});
  const banner = () => {
    let el = document.getElementById('tangy-stop-answer');
    if (!el) { el = document.createElement('div'); el.id = 'tangy-stop-answer'; el.setAttribute('role', 'status');
               el.setAttribute('aria-live', 'assertive'); document.body.appendChild(el); }
    return el;
  };
  const show = (answer) => {
    const el = banner();
    el.textContent = answer && answer.stopped ? answer.message : '';
    el.classList.toggle('unconfirmed', !!(answer && answer.stopped && !answer.confirmed));
  };
  let tries = 0;
  window.tangyStop = () => {
    window.tangyStoppedAt = Date.now();
    call('/stop').then(r => r.json()).then(a => { tries = 0; show(a); }).catch(() => {
      navigator.sendBeacon(base + '/stop');
      show({stopped: true, confirmed: false, message: 'Emergency stop sent, no answer yet: not confirmed, retrying'});
      if (++tries < 20) setTimeout(window.tangyStop, 500);
    });
  };
  document.addEventListener('click', e => { if (e.target.closest('.tangy-estop')) window.tangyStop(); }, true);
  document.addEventListener('keydown', e => { if (e.key === '__KEY__' && !e.repeat) window.tangyStop(); }, true);
  const beat = () => call('/contact').then(r => r.json()).then(a => show(a.stop)).catch(() => {});
  beat();
  setInterval(beat, __BEAT__);
})();
"""


#: Quasar's uploader button is an icon: give it the uploader's title as its accessible name.
LABEL_UPLOADERS = """
new MutationObserver(() => document.querySelectorAll('.q-uploader').forEach(u => {
  const title = u.querySelector('.q-uploader__title'), button = u.querySelector('.q-uploader__header .q-btn');
  if (title && button && !button.getAttribute('aria-label')) button.setAttribute('aria-label', title.textContent);
})).observe(document.documentElement, {childList: true, subtree: true});
"""


def header(state: AppState, current: str) -> None:
    """Title, the pages (the plugins' too), and the emergency stop: on every page, large, also on
    its key; sent both over the websocket and to the stop's own endpoint."""
    ui.add_css(STYLE)
    ui.add_head_html(f"<script>{LABEL_UPLOADERS}</script>")
    script = (STOP_SCRIPT.replace("__PORT__", str(state.settings.stop_port)).replace("__KEY__", STOP_KEY)
              .replace("__BEAT__", str(HEARTBEAT_MS)))
    ui.add_body_html(f"<script>{script}</script>")
    ui.colors(primary="#1f4e8c")  # white text on it: 8:1 (NiceGUI's default blue is 3:1, below WCAG AA)

    def stop() -> None:
        result = state.emergency_stop()
        ui.notify(stop_message(result), type="warning" if result is None or result.confirmed else "negative",
                  close_button="OK")

    pages = [("Facilitate", "/"), ("Teach", "/teach"), ("Behaviors", "/behaviors"), ("Learned", "/learned"),
             *((p.title, p.path) for p in state.app_pages()), ("Study", "/study")]
    with ui.header().classes("items-center justify-between bg-indigo-10 q-px-md"):
        with ui.row().classes("items-center gap-x-2 gap-y-0"):
            ui.label("Tangy").classes("tangy-title q-pr-sm")
            for name, path in pages:
                link = ui.link(name, path).classes("text-white text-lg q-px-sm")
                if name == current:
                    link.props('aria-current="page"').classes("underline")
        ui.button(STOP_BUTTON, on_click=stop).classes("tangy-estop").props(
            "unelevated color=red-10 text-color=white")
    ui.keyboard(on_key=lambda e: stop() if e.key == STOP_KEY and e.action.keydown else None, ignore=[])


# facilitate -------------------------------------------------------------------------------------
def facilitate_page(state: AppState) -> None:
    header(state, "Facilitate")
    with ui.column().classes("w-full q-pa-md gap-4"):
        setup = ui.column().classes("w-full")
        live = ui.column().classes("w-full")
    _setup_form(state, setup, live)
    _live_view(state, live, setup)


def _option_inputs(activity: Any, box: ui.element, inputs: dict[str, ui.element]) -> None:
    """Replace the option fields, in ``box`` and in ``inputs``, by ``activity``'s: the form sends
    exactly the chosen activity's options, never one left from the activity chosen before."""
    box.clear()
    inputs.clear()
    with box:
        for option in activity.options:
            label = f"{option.name.replace('_', ' ').capitalize()}: {option.help}"
            default = ",".join(map(str, option.default)) if option.many else option.default
            if option.choices and not option.many:
                inputs[option.name] = ui.select(list(option.choices), value=default, label=label).classes("w-96")
            elif option.kind in ("int", "float") and not option.many:
                inputs[option.name] = ui.number(label, value=default, min=option.minimum, max=option.maximum,
                                                precision=0 if option.kind == "int" else None).classes("w-96")
            else:
                inputs[option.name] = ui.input(label, value=str(default)).classes("w-96")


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


def _setup_form(state: AppState, setup: ui.column, live: ui.column) -> None:
    names = state.registry.activity_names
    with setup, ui.card().classes("tangy-card"):
        ui.label("Start a game").classes("text-h5")
        with ui.row().classes("items-end gap-4"):
            activity = ui.select({n: state.activity(n).title for n in names}, value=names[0],
                                 label="Activity").classes("w-64")
            seed = ui.number("Seed (same seed, same game)", value=0, min=0, precision=0).classes("w-64")
        residents = residents_editor(state)
        options_box = ui.row().classes("gap-4")
        inputs: dict[str, ui.element] = {}
        _option_inputs(state.activity(activity.value), options_box, inputs)
        activity.on_value_change(lambda e: _option_inputs(state.activity(e.value), options_box, inputs))
        with ui.row().classes("items-end gap-4"):
            policy = ui.input("Trained policy file (empty: the built-in demonstrations)").classes("w-96")
            vision = ui.checkbox("Use the cameras (vision)")
        rooms = _rooms(state)
        room = ui.select(list(rooms), value=next(iter(rooms)), label="Room").classes("w-96")
        with ui.row().classes("items-end gap-4"):
            supervised = ui.checkbox("Supervise: show each behavior before it starts")
            caregiver = ui.input("Your name (saved with every behavior you pick)").classes("w-96")

        async def start() -> None:
            from tangy_bt.learning import policy_file

            try:
                request = GameRequest(
                    activity=activity.value, residents=residents(), seed=int(seed.value or 0),
                    options={name: _value(field) for name, field in inputs.items()},
                    policy=_path(policy.value), vision=bool(vision.value), room=rooms[room.value](),
                    events=events_file(state.settings.facility, activity.value),
                    supervised_by=_supervisor(bool(supervised.value), caregiver.value))
                loaded = None if request.policy is None else await state.workers.in_process(
                    policy_file.load, request.policy, state.activity(request.activity).schema)
                game = await state.workers.in_thread(state.start_game, request, loaded)  # or trains the built-in forest
            except TangyError as exc:  # a bug too, in one line (the app's log has the rest)
                notify_error(exc)
                return
            ui.notify(f"The game has started; {game.events_note}", type="positive")

        ui.button("Start game", on_click=start).props("color=primary size=lg")


def _rooms(state: AppState) -> dict[str, Callable[[], Any]]:
    """The rooms a game can be played in: the plain 2-D model, the default room with tables,
    and the facility's own room file (``FACILITY/room.toml``, from ``tangy room template``)."""
    from tangy_bt.navigation import room as rooms

    found: dict[str, Callable[[], Any]] = {"No furniture (the robot drives straight)": lambda: None,
                                           "Default room: two tables of six": rooms.default_room}
    own = state.settings.facility / "room.toml"
    if own.exists():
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


def _live_view(state: AppState, live: ui.column, setup: ui.column) -> None:
    with live:
        status = ui.label().classes("text-h6")
        with ui.row().classes("gap-4"):
            pause = ui.button("Pause").props("color=teal-10 size=lg")
            end = ui.button("End game").props("color=dark size=lg")
            release = ui.button("Release emergency stop").props("color=amber-5 text-color=black size=lg")
        with ui.card().classes("tangy-card bg-amber-1") as proposal_card:
            proposal = ui.label().classes("text-h6")
            with ui.row().classes("items-end gap-4"):
                let_go = ui.button("Let it go").props("color=primary size=lg")
                skip = ui.button("Skip it (draw again)").props("color=teal-10 size=lg")
                instead = ui.select({}, label="Or do this instead").classes("w-80")
                do_instead = ui.button("Do this instead").props("color=dark size=lg")
        with ui.row().classes("w-full gap-4 items-start"):
            with ui.card().classes("tangy-panel"):
                ui.label("What Tangy is doing, and why").classes("text-h6")
                doing = ui.label().classes("text-lg")
                said = ui.label().classes("tangy-muted")
                why = ui.column().classes("w-full gap-1")
            with ui.card().classes("tangy-panel"):
                ui.label("The room").classes("text-h6")
                plan = ui.html("", sanitize=False).classes("w-full")
                tablet = ui.label().classes("text-lg")
        cameras = camera_panel(state)
        with ui.card().classes("tangy-card"):
            ui.label("Transcript").classes("text-h6")
            transcript = ui.log(max_lines=200).classes("w-full h-64").props('aria-label="Transcript"')
    shown = {"lines": 0, "game": None, "decision": None}

    def toggle_pause() -> None:
        game = state.game
        if game is not None and game.running:
            paused = pause.text == "Pause"
            game.set_paused(paused)
            pause.text = "Resume" if paused else "Pause"

    def supervise(action: str) -> None:
        supervisor = state.game.supervisor if state.game is not None else None
        if supervisor is None:
            return
        if action == "go":
            supervisor.let_go()
        elif action == "skip":
            supervisor.skip()
        elif instead.value:
            supervisor.pick(instead.value)
            ui.notify(f"Saved as your demonstration: {state.game.labels.get(instead.value, instead.value)}",
                      type="positive")

    let_go.on_click(lambda: supervise("go"))
    skip.on_click(lambda: supervise("skip"))
    do_instead.on_click(lambda: supervise("pick"))
    pause.on_click(toggle_pause)
    end.on_click(lambda: state.game.end() if state.game is not None else None)
    release.on_click(lambda: state.game.release_stop() if state.game is not None else None)

    def refresh() -> None:
        game = state.game
        running = game is not None and game.running
        live.visible = game is not None
        setup.visible = not running
        if game is None:
            return
        if shown["game"] is not game:
            shown.update(game=game, lines=0, decision=None)
            transcript.clear()
        console = game.console()
        paused = bool(console and console.paused)
        stopped = bool(console and console.estop)
        pause.text = "Resume" if paused else "Pause"
        confirmed = game.stop_result()
        unconfirmed = running and stopped and not (confirmed and confirmed.confirmed)
        now = (f"over. {game.outcome}" if not running
               else _stop_status(confirmed) if stopped
               else f"paused: {game.pause_reason}" if paused and game.pause_reason
               else "paused" if paused else "running")
        status.text = f"{game.activity.title}: {now}"
        status.classes(add="tangy-unconfirmed" if unconfirmed else None,
                       remove=None if unconfirmed else "tangy-unconfirmed")
        for button in (pause, end, release):
            button.enabled = running
        release.visible = stopped
        lines = game.transcript()
        for line in lines[shown["lines"]:] if len(lines) >= shown["lines"] else lines:
            transcript.push(line)
        shown["lines"] = len(lines)
        if game.decision is not shown["decision"]:
            shown["decision"] = game.decision
            _show_decision(game, doing, said, why)
        waiting = game.supervisor.proposal if running and game.supervisor is not None else None
        proposal_card.visible = waiting is not None
        if waiting is not None:
            seconds = max(0.0, waiting.deadline - game.session.clock.now())
            label = game.labels.get(waiting.behavior, waiting.behavior)
            when = "waiting: the game is paused" if paused or stopped else f"in {seconds:.0f} s"
            proposal.text = f"Tangy is about to: {label} ({when})"
            for answer in (let_go, skip, do_instead):
                answer.enabled = not (paused or stopped)
            if not instead.options:
                instead.set_options(dict(game.labels))
        room = game.room()
        if room is not None:
            plan.content = room_svg(room)
            tablet.text = f"Tablet: {room.tablet}" if room.tablet else "Tablet: (blank)"
        cameras()

    ui.timer(REFRESH_SECONDS, refresh)


def _stop_status(result: Confirmation | None) -> str:
    if result is not None and result.confirmed:
        return "EMERGENCY STOP: Tangy has stopped"
    why = "; ".join(result.unconfirmed) if result is not None else "no answer yet"
    return f"EMERGENCY STOP: not confirmed — retrying ({why})"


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


def _show_decision(game: LiveGame, doing: ui.label, said: ui.label, why: ui.column) -> None:
    decision = game.decision
    why.clear()
    if decision is None:
        doing.text = "Nothing yet"
        said.text = ""
        return
    doing.text = decision.label
    said.text = f'"{decision.speech}"' if decision.speech else ""
    source = {"policy": "learned from demonstrations", "safe_behavior": "safe fallback (too few demonstrations)",
              "caregiver": "chosen by the caregiver", "teacher": "the teacher's command"}
    with why:
        ui.label("Decided in: " + ", ".join(f"{k.replace('_', ' ')} = {v.replace('_', ' ')}"
                                            for k, v in decision.state.items())).classes("tangy-muted")
        ui.label(f"From: {source.get(decision.source, decision.source)}; "
                 f"support: {decision.support} demonstrations of this situation")
        if game.request.policy is None:
            ui.label("Taught by: the activity's built-in demonstrations").classes("tangy-muted")
        else:
            taught = ", ".join(f"{name} ×{n}" for name, n in sorted(decision.teachers.items(), key=lambda kv: -kv[1]))
            ui.label(f"Taught by (this facility's store): {taught or 'nobody here'}").classes("tangy-muted")
        for behavior, p in sorted((decision.probabilities or {}).items(), key=lambda kv: -kv[1]):
            if p <= 0:
                continue
            with ui.row().classes("items-center w-full no-wrap"):
                ui.label(game.labels.get(behavior, behavior)).classes("tangy-bar-label")
                ui.linear_progress(value=round(p, 3), show_value=False, size="22px").props(
                    f'aria-label="{html.escape(game.labels.get(behavior, behavior))}: {p:.0%}"').classes("w-48")
                ui.label(f"{p:.0%}")


def room_svg(room: RoomView) -> str:
    """A plan of the room: its outline and tables when a room file is used, the front, the seats
    (a ring on those asking for help), the robot."""
    xs = [p[0] for _, _, p in room.seats] + [room.robot[0], 0.0]
    ys = [p[1] for _, _, p in room.seats] + [room.robot[1], 0.0]
    x0, x1, y0, y1 = min(xs) - 1.0, max(xs) + 1.0, min(ys) - 0.8, max(ys) + 0.8
    if room.outline is not None:
        (ox, oy), (ow, od) = room.outline
        x0, x1, y0, y1 = ox, ox + ow, oy, oy + od
    scale = 60
    width, height = (x1 - x0) * scale, (y1 - y0) * scale

    def at(x: float, y: float) -> tuple[float, float]:
        return (x - x0) * scale, (y - y0) * scale

    parts = [f'<svg role="img" style="width:100%;max-width:{width:.0f}px;height:auto" '
             f'viewBox="0 0 {width:.0f} {height:.0f}" '
             f'aria-label="Room plan: {len(room.seats)} seats, the robot is {html.escape(room.robot_at)}; '
             f'asking for help: '
             f'{html.escape(", ".join(n for i, n, _ in room.seats if i in room.asking) or "nobody")}">',
             f'<rect width="{width:.0f}" height="{height:.0f}" fill="#f4f1ea" stroke="#555"/>']
    for (cx, cy), (tw, td) in room.tables:
        tx, ty = at(cx - tw / 2, cy - td / 2)
        parts.append(f'<rect x="{tx:.0f}" y="{ty:.0f}" width="{tw * scale:.0f}" height="{td * scale:.0f}" '
                     f'fill="#8d6e63" stroke="#4e342e"/>')
    fx, fy = at(0.0, 0.0)
    parts.append(f'<text x="{fx:.0f}" y="{fy - 14:.0f}" font-size="14" text-anchor="middle" fill="#222">front</text>')
    for user, name, (x, y) in room.seats:
        cx, cy = at(x, y)
        asking = user in room.asking
        parts.append(f'<circle cx="{cx:.0f}" cy="{cy:.0f}" r="16" fill="{"#ffd54f" if asking else "#90a4ae"}" '
                     f'stroke="{"#b00020" if asking else "#37474f"}" stroke-width="{4 if asking else 1}"/>')
        parts.append(f'<text x="{cx:.0f}" y="{cy + 34:.0f}" font-size="14" text-anchor="middle" fill="#111">'
                     f'{html.escape(name)}{" (help)" if asking else ""}</text>')
    rx, ry = at(*room.robot)
    parts.append(f'<rect x="{rx - 14:.0f}" y="{ry - 14:.0f}" width="28" height="28" rx="6" fill="#283593"/>')
    parts.append(f'<text x="{rx:.0f}" y="{ry + 5:.0f}" font-size="13" text-anchor="middle" fill="#fff">T</text>')
    parts.append("</svg>")
    return "".join(parts)


# teach -------------------------------------------------------------------------------------------
def teach_page(state: AppState) -> None:
    header(state, "Teach")
    with ui.column().classes("w-full q-pa-md gap-4"):
        start_box = ui.column().classes("w-full")
        teaching_box = ui.column().classes("w-full")

    def show() -> None:
        start_box.visible = state.teaching is None
        teaching_box.visible = state.teaching is not None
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

        @reports_errors
        async def start() -> None:
            await state.workers.in_thread(state.start_teaching, activity.value, teacher.value or "",
                                          residents=residents(), skip_motion=bool(skip.value),
                                          speed=float(speed.value or 1.0), vision=bool(vision.value))
            show()

        ui.button("Start teaching", on_click=start).props("color=primary size=lg")


def _teaching_view(state: AppState, box: ui.column, show: Any) -> None:
    session = state.teaching
    assert session is not None
    activity = session.activity
    labels = {b.name: b.label for b in activity.behaviors()}
    box.clear()
    with box:
        ui.label(f"Teaching {activity.title} as {session.teacher}").classes("text-h5")
        with ui.row().classes("w-full gap-4 items-start"):
            with ui.card().classes("tangy-panel"):
                ui.label("Robot command centre: what should Tangy do now?").classes("text-h6")
                whom = ui.select({}, label="Go to whom (asking for help)").classes("w-80")
                commands = ui.row().classes("gap-2")
            with ui.card().classes("tangy-panel"):
                ui.label("What Tangy perceives").classes("text-h6")
                perceived = ui.column().classes("gap-0")
                plan = ui.html("", sanitize=False).classes("w-full")
        cameras = camera_panel(state)
        if session.scenarios:
            with ui.card().classes("tangy-card"):
                ui.label("Set up the room (the simulated residents do only what you set up)").classes("text-h6")
                with ui.row().classes("items-end gap-2"):
                    who = ui.select({pid: f"{name} ({pid})" for pid, name in session.players},
                                    value=session.players[0][0], label="Resident").classes("w-56")
                    for scenario, what in session.scenarios.items():
                        ui.button(scenario.replace("_", " ").capitalize(), on_click=lambda s=scenario: stage(s)) \
                            .props(f'color=teal-10 title="{html.escape(what)}"')
        with ui.card().classes("tangy-card"):
            ui.label("Information: the situations taught so far").classes("text-h6")
            taught = ui.column().classes("w-full gap-1")
            ui.label("Demonstrations of this session (newest first)").classes("text-subtitle1")
            pairs = ui.column().classes("w-full gap-1")
            with ui.row().classes("items-center gap-4"):
                ui.button("Find what to teach next", on_click=lambda: teach_next()).props("color=teal-10")
                ui.button("End teaching", on_click=lambda: (state.end_teaching(), show())).props("color=dark")
            next_box = ui.column().classes("w-full gap-1")

    def refresh() -> None:
        perceived.clear()
        with perceived:
            for feature, value in session.state().items():
                ui.label(f"{feature.replace('_', ' ')}: {value.replace('_', ' ')}").classes("text-lg")
        room = room_view(session.parts.env, session.parts.game.players)
        if room is not None:
            plan.content = room_svg(room)
        asking = dict(session.asking_for_help())
        whom.set_options({u: f"{name} ({u})" for u, name in asking.items()},
                         value=whom.value if whom.value in asking else next(iter(asking), None))
        whom.visible = bool(asking)
        cameras()
        taught.clear()
        with taught:
            for situation, counts in session.taught()[:12]:
                ui.label(f"[{sum(counts.values())}] " + ", ".join(f"{k}={v}" for k, v in situation.items())
                         + " → " + ", ".join(f"{labels.get(b, b)} ×{n}" for b, n in counts.most_common()))
        pairs.clear()
        with pairs:
            recent = session.store.pairs(activity.name, session=session.session_id)[::-1][:15]
            for pair in recent:
                with ui.row().classes("items-center gap-2"):
                    ui.label(f"#{pair.id}: {labels.get(pair.behavior, pair.behavior)}").classes("w-80")
                    ui.button(f"Undo #{pair.id}", on_click=lambda p=pair.id: undo(p)).props("outline")
                    ui.select({b: labels.get(b, b) for b in activity.schema.behaviors}, value=pair.behavior,
                              label=f"Relabel #{pair.id}",
                              on_change=lambda e, p=pair.id: relabel(p, e.value)).classes("w-72")

    goes_to_player = {b.name for b in activity.behaviors() if b.location == "user"}

    def command(behavior: str) -> None:
        try:
            pair = session.command(behavior, whom.value if behavior in goes_to_player and whom.visible else None)
        except TangyError as exc:
            notify_error(exc)
            return
        ui.notify(f"Saved #{pair.id}: {labels.get(behavior, behavior)}", type="positive", position="bottom-right",
                  timeout=1500)
        refresh()

    def stage(scenario: str) -> None:
        try:
            session.stage(scenario, who.value)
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

    @reports_errors
    async def teach_next() -> None:
        demos = await state.workers.in_thread(session.store.demonstrations, activity.schema)
        if not len(demos):
            ui.notify("Teach a few demonstrations first")
            return
        ui.notify("Playing simulated games to find the situations not taught yet ...")
        found = await state.workers.in_process(coverage_gaps, activity.name, state.settings.facility, demos)
        next_box.clear()
        with next_box:
            ui.label("Teach next (most likely first):").classes("text-subtitle1")
            for gap in found[:10]:
                ui.label(f"{gap.share:.0%} of decisions, taught {gap.support}×: "
                         + ", ".join(f"{k}={v}" for k, v in gap.state.items()))

    with commands:
        for behavior in activity.schema.behaviors:
            ui.button(labels.get(behavior, behavior), on_click=lambda b=behavior: command(b)).props("color=primary")
    refresh()


def coverage_gaps(activity_name: str, facility: Path, demos: Any, games: int = 10) -> list[Any]:
    """The reachable situations taught fewer than twice (``tangy coverage``), in a process of
    its own: its simulated games must not touch the teaching session's blackboard."""
    from tangy_bt.behaviors.library import facility_activity
    from tangy_bt.registry import load_plugins
    from tangy_bt.teaching.coverage import gaps, reachable_states

    registry = load_plugins()
    activity = facility_activity(registry, activity_name, facility)
    return gaps(demos, reachable_states(activity, registry, demos, games=games))
