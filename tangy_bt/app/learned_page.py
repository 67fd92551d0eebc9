"""The Learned page: what Tangy learned from the facility's demonstrations (the caregivers'
question 7, and the researchers' Fig. 8).

Train from the store, with progress; then every taught situation with how often it was taught,
by whom, and the learned distribution as bars; the situations where teachers disagreed; the
situations the robot would meet that nobody taught, most likely first; one tree of the forest
drawn as a picture; and the policy file to download. Each training is kept in the facility as
the activity's current policy (:meth:`tangy_bt.facility.Facility.policies`).
"""

from __future__ import annotations

import html
import shutil
import subprocess
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from nicegui import ui

from tangy_bt.app.frame import LEARNED, header
from tangy_bt.app.state import AppState
from tangy_bt.app.supervised_panel import supervised_panel
from tangy_bt.app.tree_picture import add_tree_picture_support, tree_picture
from tangy_bt.app.workers import Progress, notify_error, page_gone, reports_errors
from tangy_bt.errors import TangyError
from tangy_bt.learning.tree_words import RARELY
from tangy_bt.teaching.coverage import coverage_gaps

MAX_BARS = 4


def register(state: AppState) -> None:
    LEARNED.register(lambda: learned_page(state))


def learned_page(state: AppState) -> None:
    header(state, "Learned")
    LearnedPage(state).build()


def bars_html(distribution: Mapping[str, float], labels: Mapping[str, str]) -> str:
    """The learned distribution as labelled bars, most likely first (screen readers read the
    label); the choices under 5 % as one "rarely" line — a sliver of a bar with no context
    alarms a caregiver about a choice Tangy hardly ever makes."""
    ranked = sorted(((p, b) for b, p in distribution.items() if p >= 0.005), reverse=True)
    shown = [(p, b) for p, b in ranked if p >= RARELY][:MAX_BARS]
    rare = [html.escape(labels.get(b, b)) for p, b in ranked if p < RARELY]
    rows = []
    for p, b in shown:
        name = html.escape(labels.get(b, b))
        rows.append(f'<div class="tangy-bar" role="img" aria-label="{name}: {p:.0%}">'
                    f'<span class="tangy-bar-name">{name}</span>'
                    f'<span class="tangy-bar-track"><span style="width:{p * 100:.1f}%"></span></span>'
                    f'<span class="tangy-bar-value">{p:.0%}</span></div>')
    if rare:
        rows.append(f'<div class="tangy-muted">Rarely: {", ".join(rare)}</div>')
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
        #: The policy file shown (the one to download).
        self.shown: Path | None = None

    @property
    def activity(self) -> Any:
        return self.state.activity(self.activity_name)

    def build(self) -> None:
        ui.add_css(BAR_STYLE)
        add_tree_picture_support()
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
            self.supervised = ui.column().classes("w-full gap-4")
            self.results = ui.column().classes("w-full gap-4")
            ui.timer(0, lambda: self._switch(self.activity_name), once=True)  # the page shows first

    async def _switch(self, activity: str) -> None:
        self.activity_name = activity
        self.policy, self.shown = None, None
        self.results.clear()
        await supervised_panel(self.state, self.activity, self.supervised)
        try:
            current = await self.state.workers.in_thread(self.state.facility.current_policy, activity)
        except TangyError as exc:
            self.status.text = f"The trained policies cannot be listed ({exc})."
            return
        self.download.visible = current is not None
        if current is None:
            self.status.text = "Nothing trained yet for this activity."
            return
        self.status.text = f"Loading the policy trained last ({current.in_words()}) ..."
        try:
            self.policy, taught = await self.state.workers.in_process(_load_and_inspect, current.path,
                                                                      self.activity.schema)
        except TangyError as exc:
            self.status.text = f"The last policy cannot be shown ({exc}); train again."
            return
        if activity != self.activity_name:  # the caregiver chose another activity meanwhile
            return
        self.shown = current.path
        self.status.text = (f"Showing the policy trained last ({current.in_words()}). "
                            "Train again after teaching more.")
        await self._show(taught)

    @reports_errors
    async def _train(self) -> None:
        activity = self.activity
        demos, teachers = await self.state.workers.in_thread(self.state.facility.taught, activity)
        progress = Progress()

        def tick() -> None:
            trees, total = progress.latest
            self.progress.value = progress.fraction
            self.status.text = f"Training: {trees} of {total} trees"

        self.progress.visible = True
        timer = ui.timer(0.2, tick)
        try:
            self.policy, kept, taught = await self.state.workers.in_process(
                _train_and_inspect, self.state.facility.root, demos, teachers, progress=progress)
        except TangyError:
            self.status.text = "Training stopped: nothing new was kept."  # not its last "Training: n of N"
            raise
        finally:  # done or failed: a bar left part-filled reads as training still running
            timer.cancel()
            self.progress.visible = False
        self.shown = kept.path
        self.status.text = (f"Learned from {len(demos)} demonstrations in {len(demos.by_state())} situations; "
                            f"Tangy plays from it from now on ({kept.in_words()})")
        self.download.visible = True
        await self._show(taught)

    def _download(self) -> None:
        if self.shown is not None:
            ui.download(self.shown, f"tangy-{self.activity_name}-policy-{self.shown.stem}.json")

    # what was learned --------------------------------------------------------------------------
    async def _show(self, taught_states: list[Any]) -> None:
        activity, policy = self.activity, self.policy
        labels = {b.name: b.label for b in activity.behaviors()}
        teachers, found = await self.state.workers.in_thread(_teachers_and_disagreements, self.state.store,
                                                             activity.schema)
        if page_gone(self.results):
            return
        self.results.clear()
        with self.results:
            with ui.card().classes("tangy-card"):
                ui.label("Every taught situation").classes("text-h6")
                rows = []
                for taught, support, distribution in taught_states:
                    who = teachers.get(activity.schema.key(taught), {})
                    names = ", ".join(f"{html.escape(t)} ({n})" for t, n in sorted(who.items())) or "built in"
                    rows.append(f"<tr><td>{html.escape(self.activity.schema.sentence(taught))}</td><td>{support}</td><td>{names}</td>"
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
                    ui.label(self.activity.schema.sentence(d.state)).classes("text-subtitle1")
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
                trees = policy.trained.n_estimators
                ui.label(f"How Tangy decides: one of the {trees} decision trees it asks").classes("text-h6")
                with ui.row().classes("items-end gap-2"):
                    index = ui.number(f"Which tree (1 to {trees})", value=1, min=1, max=trees, precision=0) \
                        .classes("w-64")
                    ui.button("Draw the tree", on_click=lambda: self._tree(picture, (index.value or 1) - 1)) \
                        .props("outline")
                picture = ui.column().classes("w-full")
        await self._tree(picture, 0)

    @reports_errors
    async def _untaught(self, box: ui.column) -> None:
        demos = self.policy.trained.demonstrations_
        ui.notify("Playing simulated games to find the situations Tangy meets ...")
        found = await self.state.workers.in_process(coverage_gaps, self.activity_name, self.state.settings.facility,
                                                    demos)
        if page_gone(box):
            return
        box.clear()
        with box:
            missing = [g for g in found if g.support == 0]
            if not missing:
                ui.label("Every situation met in the simulated games was taught.")
            for gap in missing[:12]:
                ui.label(f"{gap.share:.0%} of decisions: {self.activity.schema.sentence(gap.state)}")

    async def _tree(self, box: ui.column, index: Any) -> None:
        from tangy_bt.learning.inspection import tree_text
        from tangy_bt.learning.tree_words import tree_dot_in_words

        box.clear()
        try:
            number = int(index or 0)
            dot = tree_dot_in_words(self.policy, number, {b.name: b.label for b in self.activity.behaviors()})
            svg = await self.state.workers.in_thread(_draw, dot)  # Graphviz, a program: waited for in a thread
        except (TangyError, ValueError) as exc:
            notify_error(exc if isinstance(exc, TangyError) else TangyError("give the tree's number"))
            return
        if page_gone(box):
            return
        with box:
            if svg is None:
                ui.label("This computer cannot draw the tree (whoever set it up can add Graphviz); as text:") \
                    .classes("tangy-muted")
                ui.code(tree_text(self.policy, number)).classes("w-full")
            else:
                ui.label("Each box asks a question about the situation; follow yes or no down to what Tangy "
                         "does there, and how often.").classes("tangy-muted")
                tree_picture(svg, f"Decision tree {number + 1} of {self.policy.trained.n_estimators}")


# the page's jobs (module-level functions of plain data: the process pool pickles them) ------------
def _load_and_inspect(path: Path, schema: Any) -> tuple[Any, list[Any]]:
    """The policy file rebuilt, and what it does in every taught situation (a forest's answers:
    computed where it was built, not on the event loop)."""
    from tangy_bt.learning import policy_file

    return _inspected(policy_file.load(path, schema))


def _train_and_inspect(facility: Path, demos: Any, teachers: Any, progress: Any) -> tuple[Any, Any, list[Any]]:
    """Train and keep the policy in the facility, as every front end does, and inspect it."""
    from tangy_bt.facility.facility import TAUGHT_HERE
    from tangy_bt.facility.policies import train_and_keep

    policy, kept = train_and_keep(facility, demos, teachers=teachers, source=TAUGHT_HERE, progress=progress)
    return policy, kept, _inspected(policy)[1]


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
