"""The Learned page: what Tangy learned from the facility's demonstrations (the caregivers'
question 7, and the researchers' Fig. 8).

Train from the store, with progress; then every taught situation with how often it was taught,
by whom, and the learned distribution as bars; the situations where teachers disagreed; the
situations the robot would meet that nobody taught, most likely first; one tree of the forest
drawn as a picture; and the policy file to download (the Facilitate page plays it).
"""

from __future__ import annotations

import html
import shutil
import subprocess
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from nicegui import ui

from tangy_bt.app.pages import coverage_gaps, header
from tangy_bt.app.state import AppState
from tangy_bt.app.workers import Progress, notify_error, reports_errors
from tangy_bt.errors import TangyError

MAX_BARS = 4


def policy_path(facility: Path, activity: str) -> Path:
    """Where the page keeps the policy it trained: the file Facilitate can play."""
    return facility / "policies" / f"{activity}.json"


def learned_page(state: AppState) -> None:
    header(state, "Learned")
    LearnedPage(state).build()


def situation(state: Mapping[str, str]) -> str:
    return ", ".join(f"{k.replace('_', ' ')}: {v.replace('_', ' ')}" for k, v in state.items())


def bars_html(distribution: Mapping[str, float], labels: Mapping[str, str]) -> str:
    """The learned distribution as labelled bars, most likely first (screen readers read the label)."""
    shown = sorted(((p, b) for b, p in distribution.items() if p >= 0.005), reverse=True)[:MAX_BARS]
    rows = []
    for p, b in shown:
        name = html.escape(labels.get(b, b))
        rows.append(f'<div class="tangy-bar" role="img" aria-label="{name}: {p:.0%}">'
                    f'<span class="tangy-bar-name">{name}</span>'
                    f'<span class="tangy-bar-track"><span style="width:{p * 100:.1f}%"></span></span>'
                    f'<span class="tangy-bar-value">{p:.0%}</span></div>')
    return "".join(rows)


BAR_STYLE = """
.tangy-bar { display: flex; align-items: center; gap: .5rem; margin: 2px 0; }
.tangy-bar-name { flex: 1 1 12rem; min-width: 0; }
.tangy-bar-track { flex: 1 1 6rem; min-width: 3rem; height: 1rem; background: #dde3ec; border-radius: 4px;
                   overflow: hidden; }
.tangy-bar-track span { display: block; height: 100%; background: #1f4e8c; }
.tangy-bar-value { flex: 0 0 2.6rem; text-align: right; }
table.tangy-learned { border-collapse: collapse; width: 100%; table-layout: fixed; }
table.tangy-learned th:nth-child(1) { width: 32%; } table.tangy-learned th:nth-child(2) { width: 4.5rem; }
table.tangy-learned th:nth-child(3) { width: 14%; }
table.tangy-learned th, table.tangy-learned td { border-bottom: 1px solid #c8ced8; padding: 6px; text-align: left;
                                                  vertical-align: top; }
"""


class LearnedPage:
    def __init__(self, state: AppState) -> None:
        self.state = state
        self.activity_name = state.registry.activity_names[0]
        self.policy: Any = None

    @property
    def activity(self) -> Any:
        return self.state.activity(self.activity_name)

    def build(self) -> None:
        ui.add_css(BAR_STYLE)
        state = self.state
        names = state.registry.activity_names
        with ui.column().classes("w-full q-pa-md gap-4"):
            with ui.card().classes("tangy-card"):
                ui.label("What Tangy learned").classes("text-h5")
                ui.label("Tangy learns from every demonstration saved on the Teach page. Train, then see what it "
                         "does in each situation.").classes("tangy-muted")
                with ui.row().classes("items-end gap-4"):
                    ui.select({n: state.activity(n).title for n in names}, value=self.activity_name,
                              label="Activity", on_change=lambda e: self._switch(e.value)).classes("w-64")
                    ui.button("Train from the demonstrations", on_click=self._train).props("color=primary size=lg")
                    self.download = ui.button("Download the policy file", on_click=self._download).props("outline")
                self.progress = ui.linear_progress(value=0, show_value=False).props(
                    'aria-label="Training progress"').classes("w-96")
                self.progress.visible = False
                self.status = ui.label("").classes("text-lg")
            self.results = ui.column().classes("w-full gap-4")
            ui.timer(0, lambda: self._switch(self.activity_name), once=True)  # the page shows first

    async def _switch(self, activity: str) -> None:
        self.activity_name = activity
        self.policy = None
        self.results.clear()
        path = policy_path(self.state.settings.facility, activity)
        self.download.visible = path.exists()
        if path.exists():
            self.status.text = f"Loading the policy trained last ({path.name}) ..."
            try:
                self.policy, taught = await self.state.workers.in_process(_load_and_inspect, path,
                                                                          self.activity.schema)
            except TangyError as exc:
                self.status.text = f"The last policy cannot be shown ({exc}); train again."
                return
            if activity != self.activity_name:  # the caregiver chose another activity meanwhile
                return
            self.status.text = f"Showing the policy trained last ({path.name}). Train again after teaching more."
            await self._show(taught)
        else:
            self.status.text = "Nothing trained yet for this activity."

    @reports_errors
    async def _train(self) -> None:
        activity = self.activity
        demos = await self.state.workers.in_thread(self.state.store.demonstrations, activity.schema)
        if not len(demos):
            raise TangyError(f"no {activity.title} demonstrations yet: teach some on the Teach page first")
        progress = Progress()

        def tick() -> None:
            trees, total = progress.latest
            self.progress.value = progress.fraction
            self.status.text = f"Training: {trees} of {total} trees"

        self.progress.visible = True
        timer = ui.timer(0.2, tick)
        try:
            self.policy, taught = await self.state.workers.in_process(
                _train_and_save, activity.schema, demos, policy_path(self.state.settings.facility, activity.name),
                progress=progress)
        finally:
            timer.cancel()
        tick()
        self.status.text = (f"Learned from {len(demos)} demonstrations in {len(demos.by_state())} situations; "
                            f"saved as {policy_path(self.state.settings.facility, activity.name)}")
        self.download.visible = True
        await self._show(taught)

    def _download(self) -> None:
        path = policy_path(self.state.settings.facility, self.activity_name)
        if path.exists():
            ui.download(path, f"tangy-{self.activity_name}-policy.json")

    # what was learned --------------------------------------------------------------------------
    async def _show(self, taught_states: list[Any]) -> None:
        activity, policy = self.activity, self.policy
        labels = {b.name: b.label for b in activity.behaviors()}
        teachers, found = await self.state.workers.in_thread(_teachers_and_disagreements, self.state.store,
                                                             activity.schema)
        self.results.clear()
        with self.results:
            with ui.card().classes("tangy-card"):
                ui.label("Every taught situation").classes("text-h6")
                rows = []
                for taught, support, distribution in taught_states:
                    who = teachers.get(activity.schema.key(taught), {})
                    names = ", ".join(f"{html.escape(t)} ({n})" for t, n in sorted(who.items())) or "built in"
                    rows.append(f"<tr><td>{html.escape(situation(taught))}</td><td>{support}</td><td>{names}</td>"
                                f"<td>{bars_html(distribution, labels)}</td></tr>")
                ui.html('<table class="tangy-learned"><caption class="text-left">What Tangy does in each situation '
                        'it was taught</caption><thead><tr><th scope="col">Situation</th><th scope="col">Taught'
                        '</th><th scope="col">Teachers</th><th scope="col">What Tangy does</th></tr></thead><tbody>'
                        + "".join(rows) + "</tbody></table>", sanitize=False).classes("w-full")
            with ui.card().classes("tangy-card"):
                ui.label("Where teachers disagreed").classes("text-h6")
                if not found:
                    ui.label("No situation where teachers chose differently.").classes("tangy-muted")
                for d in found[:15]:
                    ui.label(situation(d.state)).classes("text-subtitle1")
                    for teacher, shares in d.by_teacher.items():
                        ui.html(f"<div><b>{html.escape(teacher)}</b> ({d.counts[teacher]}):</div>"
                                + bars_html(shares, labels), sanitize=False).classes("w-full")
            with ui.card().classes("tangy-card"):
                ui.label("Situations nobody taught").classes("text-h6")
                ui.label("Tangy plays simulated games to find the situations it would meet; in those nobody "
                         "taught it asks or takes its safe behavior.").classes("tangy-muted")
                untaught = ui.column().classes("w-full gap-1")
                ui.button("Find untaught situations", on_click=lambda: self._untaught(untaught)).props("outline")
            with ui.card().classes("tangy-card"):
                ui.label("One tree of the forest (the paper's Fig. 8)").classes("text-h6")
                with ui.row().classes("items-end gap-2"):
                    index = ui.number(f"Tree number (0 to {policy.n_estimators - 1})", value=0, min=0,
                                      max=policy.n_estimators - 1, precision=0).classes("w-64")
                    ui.button("Draw the tree", on_click=lambda: self._tree(picture, index.value)).props("outline")
                picture = ui.column().classes("w-full")
        await self._tree(picture, 0)

    @reports_errors
    async def _untaught(self, box: ui.column) -> None:
        demos = self.policy.demonstrations_
        ui.notify("Playing simulated games to find the situations Tangy meets ...")
        found = await self.state.workers.in_process(coverage_gaps, self.activity_name, self.state.settings.facility,
                                                    demos)
        box.clear()
        with box:
            missing = [g for g in found if g.support == 0]
            if not missing:
                ui.label("Every situation met in the simulated games was taught.")
            for gap in missing[:12]:
                ui.label(f"{gap.share:.0%} of decisions: {situation(gap.state)}")

    async def _tree(self, box: ui.column, index: Any) -> None:
        from tangy_bt.learning.inspection import tree_dot, tree_text

        box.clear()
        try:
            number = int(index or 0)
            dot = tree_dot(self.policy, number)
            svg = await self.state.workers.in_thread(_draw, dot)  # Graphviz, a program: waited for in a thread
        except (TangyError, ValueError) as exc:
            notify_error(exc if isinstance(exc, TangyError) else TangyError("give the tree's number"))
            return
        with box:
            if svg is None:
                ui.label("Install Graphviz (apt-get install graphviz) to see the tree drawn; as text:") \
                    .classes("tangy-muted")
                ui.code(tree_text(self.policy, number)).classes("w-full")
            else:
                ui.html(f'<div role="img" aria-label="Decision tree {number} of the forest" '
                        f'style="overflow:auto;max-height:36rem">{svg}</div>', sanitize=False).classes("w-full")


# the page's jobs (module-level functions of plain data: the process pool pickles them) ------------
def _load_and_inspect(path: Path, schema: Any) -> tuple[Any, list[Any]]:
    """The policy file rebuilt, and what it does in every taught situation (a forest's answers:
    computed where it was built, not on the event loop)."""
    from tangy_bt.learning import policy_file

    return _inspected(policy_file.load(path, schema))


def _train_and_save(schema: Any, demos: Any, path: Path, progress: Any) -> tuple[Any, list[Any]]:
    from tangy_bt.learning import policy_file
    from tangy_bt.learning.policy import ActivityPolicy

    policy = ActivityPolicy(schema).fit(demos, progress=progress)
    policy_file.save(policy, path)
    return _inspected(policy)


def _inspected(policy: Any) -> tuple[Any, list[Any]]:
    from tangy_bt.learning.inspection import demonstrated_states

    return policy, demonstrated_states(policy)


def _teachers_and_disagreements(store: Any, schema: Any) -> tuple[dict[Any, Any], list[Any]]:
    from tangy_bt.learning.disagreements import disagreements

    return store.teachers_by_state(schema), disagreements(store, schema)


def _draw(dot: str) -> str | None:
    """The tree as SVG, drawn by Graphviz's ``dot`` (None when it is not installed)."""
    program = shutil.which("dot")
    if program is None:
        return None
    drawn = subprocess.run([program, "-Tsvg"], input=dot, capture_output=True, text=True, timeout=30, check=False)
    if drawn.returncode != 0:
        return None
    svg = drawn.stdout
    return svg[svg.find("<svg"):]
