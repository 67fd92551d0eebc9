"""A running game on the Facilitate page: its status and controls, the supervision proposal,
what Tangy is doing and why, the room, the cameras and the transcript."""

from __future__ import annotations

import html
from typing import Any

from nicegui import ui

from tangy_bt.app.frame import REFRESH_SECONDS, scroll_to
from tangy_bt.app.live import LiveGame
from tangy_bt.app.room_plan import room_svg
from tangy_bt.app.sensor_views import camera_panel
from tangy_bt.app.state import AppState
from tangy_bt.app.tree_view import tree_panel
from tangy_bt.review import Verdict
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.runtime.supervision import Proposal

#: How long a draw that ran without asking stays noticed on the page.
NOTICE_SECONDS = 5.0
#: What the "why" panel shows of a game that has just started: no decision, not even None (a new
#: game's "no decision yet" must replace the decision the game before left in the panel).
_UNSHOWN = object()


def live_view(state: AppState, live: ui.column, setup: ui.column, top: ui.header) -> None:
    """``top``: the page's header, where the emergency-stop banner and its Release go: in sight
    whatever the scroll and the folds (in the page, the header could cover them)."""
    with top, ui.row().classes("w-full items-center justify-between gap-4 q-pa-sm tangy-stopped").props(
            'role="alert"') as stop_banner:
        stop_text = ui.label().classes("text-h5")
        release = ui.button("Release emergency stop").props("color=amber-5 text-color=black size=lg")
    stop_banner.visible = False  # until a game is stopped: a page with no game yet draws no stop
    with live:
        status = ui.label().classes("text-h6")
        with ui.row().classes("gap-4"):
            pause = ui.button("Pause").props("color=teal-10 size=lg")
            end = ui.button("End game").props("color=dark size=lg")
            again = ui.button("Start a new game", on_click=lambda: scroll_to(setup)).props("color=primary size=lg")
        supervision = ui.label().classes("text-lg").props('aria-label="Supervision so far"')
        notice = ui.label().classes("tangy-muted text-lg").props('role="status"')
        with ui.card().classes("tangy-card bg-amber-1") as proposal_card:
            proposal = ui.label().classes("text-h6")
            asking_why = ui.label().classes("tangy-muted")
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
        tree_panel(lambda: state.game.tree if state.game is not None else None,
                   lambda: state.game.labels if state.game is not None else {})
        with ui.card().classes("tangy-card"):
            ui.label("Transcript").classes("text-h6")
            transcript = ui.log(max_lines=200).classes("w-full h-64").props('aria-label="Transcript"')
    with ui.dialog() as confirm_end, ui.card():
        ui.label("End the game now? Tangy stops where it is; what happened so far is kept.").classes("text-lg")
        with ui.row().classes("gap-4"):
            ui.button("Yes, end the game", on_click=lambda: end_now()).props("color=dark size=lg")
            ui.button("Keep playing", on_click=confirm_end.close).props("outline size=lg")
    shown: dict[str, Any] = {"lines": 0, "game": None, "decision": None, "stopped": False, "asked": None}

    def end_now() -> None:
        confirm_end.close()
        if state.game is not None:
            state.game.end()

    def release_stop() -> None:
        if state.game is not None:
            state.game.release_stop()
        ui.run_javascript("window.tangyBeat && window.tangyBeat()")  # the stop's answer at the top goes at once

    def toggle_pause() -> None:
        game = state.game
        if game is not None and game.running:
            paused = pause.text == "Pause"
            game.set_paused(paused)
            pause.text = "Resume" if paused else "Pause"

    def supervise(verdict: Verdict | None) -> None:
        """``verdict`` about the draw, or None: do the behavior chosen under "Or do this instead"."""
        supervisor = state.game.supervisor if state.game is not None else None
        if supervisor is None:
            return
        if verdict is Verdict.GO:
            supervisor.let_go()
        elif verdict is Verdict.SKIP:
            if not supervisor.skip():
                ui.notify("Nothing else to draw here: let it go, or choose another behavior", type="warning")
        elif instead.value:
            supervisor.pick(instead.value)
            ui.notify(f"Saved as your demonstration: {state.game.labels.get(instead.value, instead.value)}",
                      type="positive")
        else:  # pressed with nothing chosen: the countdown goes on, so say what is missing at once
            ui.notify("First choose what Tangy should do instead, under \"Or do this instead\"", type="warning")

    let_go.on_click(lambda: supervise(Verdict.GO))
    skip.on_click(lambda: supervise(Verdict.SKIP))
    do_instead.on_click(lambda: supervise(None))
    pause.on_click(toggle_pause)
    end.on_click(confirm_end.open)
    release.on_click(release_stop)

    def refresh() -> None:
        game = state.game
        running = game is not None and game.running
        live.visible = game is not None
        setup.visible = not running
        if game is None:
            return
        if shown["game"] is not game:  # a new game: nothing of the one before stays on the page
            shown.update(game=game, lines=0, decision=_UNSHOWN)
            transcript.clear()
            instead.set_options({})  # its activity's behaviors, filled in at its first proposal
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
        for button in (pause, end):  # a game that is over has nothing to pause or end
            button.visible = running
        again.visible = not running
        release.enabled = running
        release.visible = stopped
        stop_banner.visible = running and stopped
        stop_text.text = (f"{_stop_status(confirmed)}. Nothing moves until you press Release emergency stop."
                          if running and stopped else "")
        lines = game.transcript()
        for line in lines[shown["lines"]:] if len(lines) >= shown["lines"] else lines:
            transcript.push(line)
        shown["lines"] = len(lines)
        if game.decision is not shown["decision"] or shown["stopped"] != (running and stopped):
            shown.update(decision=game.decision, stopped=running and stopped)
            _show_decision(game, doing, said, why, stopped=running and stopped)
        supervisor = game.supervisor  # an unsupervised game's too: it asks about untaught situations
        supervising = supervisor is not None and bool(game.request.supervised_by)
        supervision.visible = supervising
        if supervising:
            learner = game.supervised.learner if game.supervised is not None else None
            trouble = f" ({learner.error})" if learner is not None and learner.error else ""
            supervision.text = f"Supervised by {game.request.supervised_by}: {supervisor.summary()}{trouble}"
        went = supervisor.notice if running and supervising else None
        notice.visible = went is not None and game.session.clock.now() - went.at <= NOTICE_SECONDS
        if went is not None:
            notice.text = f"Tangy goes ahead: {game.labels.get(went.behavior, went.behavior)} ({went.why})"
        waiting = supervisor.proposal if running and supervisor is not None else None
        proposal_card.visible = waiting is not None
        if waiting is None:
            _dismiss_asking(shown)
        if waiting is not None:
            _show_proposal(game, waiting, paused or stopped, proposal, asking_why, skip, shown)
            for answer in (let_go, skip, do_instead):
                answer.enabled = not (paused or stopped)
            if not instead.options:
                instead.set_options(dict(game.labels))
        room = game.room()
        if room is not None:
            plan.content = room_svg(room)
            tablet.text = f"Tablet: {room.tablet}" if room.tablet else "Tablet: (blank)"
        cameras()

    refresh()  # drawn as it is from the first paint, not with every control shown until the first tick
    ui.timer(REFRESH_SECONDS, refresh)


def _show_proposal(game: LiveGame, waiting: Proposal, held: bool, proposal: ui.label, asking_why: ui.label,
                   skip: ui.button, shown: dict[str, Any]) -> None:
    """The waiting draw and why Tangy asks; a situation nobody taught also raises a notification
    (once) with the situation in words and what Tangy will do if nobody answers."""
    seconds = max(0.0, waiting.deadline - game.session.clock.now())
    label = game.labels.get(waiting.behavior, waiting.behavior)
    when = "waiting: the game is paused" if held else f"in {seconds:.0f} s"
    skip.visible = not waiting.untaught  # the safe behavior is all it knows there
    if waiting.untaught:
        proposal.text = f"Nobody has taught Tangy this situation: {game.activity.schema.sentence(waiting.state)}"
        asking_why.text = (f"Choose what Tangy should do below, or let it do the safe thing ({label}) "
                           f"{when if held else f'by itself {when}'}.")
        if shown["asked"] is not waiting:
            situation = game.activity.schema.sentence(waiting.state)
            _dismiss_asking(shown)
            shown["asking"] = ui.notification(
                f"Tangy asks: nobody taught it what to do here ({situation}). Choose a behavior within "
                f"{seconds:.0f} s under \"Or do this instead\", or it will {label.lower()}.", type="warning",
                timeout=10, position="bottom")
    else:
        proposal.text = f"Tangy is about to: {label} ({when})"
        asking_why.text = f"Asking because {waiting.why}"
    shown["asked"] = waiting


def _dismiss_asking(shown: dict[str, Any]) -> None:
    """The question about an untaught situation goes once it is answered, or the game is over."""
    asking = shown.pop("asking", None)
    if asking is not None:
        asking.dismiss()


def _stop_status(result: Confirmation | None) -> str:
    if result is not None and result.confirmed:
        return "EMERGENCY STOP: Tangy has stopped"
    why = "; ".join(result.unconfirmed) if result is not None else "no answer yet"
    return f"EMERGENCY STOP: not confirmed — retrying ({why})"


def _show_decision(game: LiveGame, doing: ui.label, said: ui.label, why: ui.column, *, stopped: bool) -> None:
    decision = game.decision
    why.clear()
    if decision is None:
        doing.text = "Stopped (emergency stop)" if stopped else "Nothing yet"
        said.text = ""
        return
    doing.text = f"Stopped (emergency stop): {decision.label}" if stopped else decision.label
    said.text = f'"{decision.speech}"' if decision.speech else ""
    with why:
        ui.label("Decided in: " + game.activity.schema.sentence(decision.decision.state)).classes("tangy-muted")
        ui.label(decision.origin())
        if game.request.policy is None:
            ui.label("Taught by: the activity's built-in demonstrations").classes("tangy-muted")
        else:
            taught = ", ".join(f"{name} ×{n}" for name, n in sorted(decision.teachers.items(), key=lambda kv: -kv[1]))
            ui.label(f"Taught here by: {taught or 'nobody yet'}").classes("tangy-muted")
        for behavior, p in sorted((decision.decision.distribution or {}).items(), key=lambda kv: -kv[1]):
            if p <= 0:
                continue
            with ui.row().classes("items-center w-full no-wrap"):
                ui.label(game.labels.get(behavior, behavior)).classes("tangy-bar-label")
                ui.linear_progress(value=round(p, 3), show_value=False, size="22px").props(
                    f'aria-label="{html.escape(game.labels.get(behavior, behavior))}: {p:.0%}"').classes("w-48")
                ui.label(f"{p:.0%}")
