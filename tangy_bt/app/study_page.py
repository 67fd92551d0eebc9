"""The Study page: a participant answers SUS, NASA-TLX or the residents' questionnaire on a
tablet, one question at a time in large type; each sheet is saved to ``FACILITY/study/`` in
the columns ``tangy study`` scores."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from nicegui import ui

from tangy_bt.app.frame import STUDY, header
from tangy_bt.app.state import AppState
from tangy_bt.app.workers import notify_error
from tangy_bt.errors import TangyError
from tangy_bt.facility import Facility
from tangy_bt.study import questionnaires as q
from tangy_bt.study import sus, tlx
from tangy_bt.study.tables import PARTICIPANT

STUDY_STYLE = """
.tangy-question { font-size: 1.8rem; line-height: 1.35; max-width: 46rem; }
.tangy-answer .q-radio__label { font-size: 1.35rem; }
.tangy-answer .q-radio { min-height: 56px; }
.tangy-choice { font-size: 1.4rem !important; min-height: 96px; min-width: 16rem; }
"""
SHEETS = {"sus": "System Usability Scale (caregivers)", "tlx": "NASA-TLX workload (caregivers)",
          "residents": "Residents' questionnaire"}


class Sheet:
    """One participant's way through one questionnaire: the questions as steps, the answers."""

    def __init__(self, kind: str, facility: Facility) -> None:
        self.kind = kind
        self.path = facility.folder.study_sheet(kind)
        self.answers: dict[str, Any] = {}
        self.choices: list[str] = []
        if kind == "sus":
            self.steps = [("agree", f"q{i + 1}", text) for i, text in enumerate(q.SUS_ITEMS)]
        elif kind == "tlx":
            self.steps = [("rating", name, f"{q.TLX_NAMES[name]}: {q.TLX_QUESTIONS[name]}") for name in tlx.SUBSCALES]
            self.steps += [("pair", f"{a}|{b}", "Which mattered more to your workload?") for a, b in q.TLX_PAIRS]
        else:
            self.statements = q.resident_statements(facility.root)
            self.steps = [("agree", column, text) for column, text in self.statements.items()]

    def save(self, participant: str) -> Path:
        if self.kind == "sus":
            columns, row = q.SUS_COLUMNS, {PARTICIPANT: participant, **self.answers}
        elif self.kind == "tlx":
            columns, row = q.TLX_COLUMNS, self._tlx_row(participant)
        else:
            columns = (PARTICIPANT, *self.statements)
            row = {PARTICIPANT: participant, **self.answers}
        q.save_response(self.path, columns, row)
        return self.path

    def _tlx_row(self, participant: str) -> dict[str, object]:
        choices = [self.answers[key] for kind, key, _ in self.steps if kind == "pair"]
        return q.tlx_row(participant, {name: self.answers[name] for name in tlx.SUBSCALES}, choices)

    def score(self) -> str | None:
        """The finished sheet's score, as the participant and the researcher see it at once
        (the same scoring ``tangy study`` does on the saved file); None for the residents' sheet."""
        if self.kind == "sus":
            points = sus.score("", {name: self.answers[name] for name in sus.ITEMS}).score
            return f"SUS score: {points:g} out of 100 ({sus.adjective(points)})"
        if self.kind == "tlx":
            row = self._tlx_row("")
            overall = tlx.score("", {s: row[f"{s}_rating"] for s in tlx.SUBSCALES},
                                {s: row[f"{s}_tally"] for s in tlx.SUBSCALES}).overall
            return f"Overall workload (NASA-TLX): {overall:.0f} out of 100"
        return None


def register(state: AppState) -> None:
    STUDY.register(lambda: study_page(state))


def study_page(state: AppState) -> None:
    header(state, "Study")
    ui.add_css(STUDY_STYLE)
    box = ui.column().classes("w-full q-pa-lg gap-6 items-center")
    _start(state, box)


def _start(state: AppState, box: ui.column) -> None:
    box.clear()
    with box, ui.card().classes("w-full max-w-3xl"):
        ui.label("A questionnaire, one question at a time").classes("text-h5")
        ui.label("Answers are saved in the facility folder, under \u201cstudy\u201d, with each sheet's "
                 "score.").classes("tangy-muted")
        participant = ui.input("Participant id").classes("w-80 text-lg")
        sheet = ui.select(SHEETS, value="sus", label="Questionnaire").classes("w-96")

        def begin() -> None:
            if not (participant.value or "").strip():
                notify_error(TangyError("type the participant's id first: answers are saved under it"))
                return
            _ask(state, box, Sheet(sheet.value, state.facility), participant.value.strip(), 0)

        ui.button("Begin", on_click=begin).props("color=primary size=lg")


def _ask(state: AppState, box: ui.column, sheet: Sheet, participant: str, index: int) -> None:
    """Show question ``index``; Next keeps the answer, Back goes to the previous one."""
    box.clear()
    kind, key, text = sheet.steps[index]
    go: Callable[[int], None] = lambda to: _ask(state, box, sheet, participant, to)  # noqa: E731
    with box, ui.card().classes("w-full max-w-3xl q-pa-lg gap-6"):
        ui.label(f"Question {index + 1} of {len(sheet.steps)}").classes("tangy-muted text-lg")
        ui.label(text).classes("tangy-question")
        if kind == "agree":
            options = {i + 1: f"{i + 1}: {label}" for i, label in enumerate(q.AGREEMENT)}
            answer = ui.radio(options, value=sheet.answers.get(key)).classes("tangy-answer").props(
                f'aria-label="{text[:80]}"')
        elif kind == "rating":
            # unset until the participant answers: a slider starting at 10 is an answer she did not give
            answer = ui.number("Rating (0 to 20)", value=sheet.answers.get(key), min=0, max=20,
                               precision=0).classes("w-48 text-lg")
            ui.slider(min=0, max=20, step=1).bind_value(answer).props('label-always aria-label="Rating slider"') \
                .classes("w-full")
            with ui.row().classes("w-full justify-between tangy-muted"):
                ui.label("Low" if key != "performance" else "Good")
                ui.label("High" if key != "performance" else "Poor")
        else:
            first, second = key.split("|")
            with ui.row().classes("gap-6"):
                for name in (first, second):
                    ui.button(q.TLX_NAMES[name], on_click=lambda n=name: choose(n)).classes("tangy-choice").props(
                        f"color={'primary' if sheet.answers.get(key) == name else 'teal-10'}")
            answer = None
        with ui.row().classes("gap-4"):
            if index > 0:
                ui.button("Back", on_click=lambda: go(index - 1)).props("outline size=lg")
            if answer is not None:
                ui.button("Next" if index + 1 < len(sheet.steps) else "Finish", on_click=lambda: keep()) \
                    .props("color=primary size=lg")

    def choose(name: str) -> None:
        sheet.answers[key] = name
        advance()

    def keep() -> None:
        value = answer.value if answer is not None else None
        if value is None:
            ui.notify("Choose an answer first", type="warning")
            return
        sheet.answers[key] = int(value)
        advance()

    def advance() -> None:
        if index + 1 < len(sheet.steps):
            go(index + 1)
            return
        try:
            sheet.save(participant)
        except TangyError as exc:
            notify_error(exc)
            return
        box.clear()
        with box, ui.card().classes("w-full max-w-3xl q-pa-lg gap-4"):
            ui.label("Thank you! Your answers are saved.").classes("tangy-question")
            scored = sheet.score()
            if scored is not None:
                ui.label(scored).classes("text-h5")
            ui.button("Next participant", on_click=lambda: _start(state, box)).props("color=primary size=lg")
