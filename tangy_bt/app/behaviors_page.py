"""The Behaviors page: the paper's five steps to customise a behavior or create a new one
(Sect. 4.3.2, Fig. 4), as a guided page.

1 choose or create a behavior → 2 choose what to change (speech, gesture — or, for a behavior
that moves differently per item, one item's move — where Tangy goes) → 3 demonstrate the
gesture (upload a recording, trim it, see it retargeted onto Tangy) or choose a move Tangy
already makes → 4 type the speech (the activity's placeholders offered and checked) → 5
preview — Tangy performs it in 3-D at its real speed, the speech played as audio — then save,
or redo. The page drives a :class:`~tangy_bt.behaviors.editor.BehaviorEditor`; nothing is
written until Save.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from nicegui import ui

from tangy_bt.app.frame import BEHAVIORS, header
from tangy_bt.app.gesture_step import GestureStep
from tangy_bt.app.robot_view import RobotView
from tangy_bt.app.speech_step import speech_step
from tangy_bt.app.state import AppState
from tangy_bt.app.workers import notify_error, reports_errors
from tangy_bt.behavior import BehaviorSpec, fill
from tangy_bt.behaviors.editor import BehaviorEditor
from tangy_bt.behaviors.library import BehaviorLibrary, name_for
from tangy_bt.errors import TangyError
from tangy_bt.motion.body import planning_body

PLACES = {"": "Stays where it is", "front": "Goes to the front of the room",
          "player": "Goes to the player (the one it is with, else the one asking for help)"}
def register(state: AppState) -> None:
    BEHAVIORS.register(lambda: behaviors_page(state))


def behaviors_page(state: AppState) -> None:
    header(state, "Behaviors")
    page = BehaviorsPage(state)
    page.build()


class BehaviorsPage:
    def __init__(self, state: AppState) -> None:
        self.state = state
        names = state.registry.activity_names
        self.activity_name = names[0]
        self.library: BehaviorLibrary = state.library(self.activity_name)
        self.editor = BehaviorEditor(self.library, planning_body())
        self.gesture = GestureStep(self)

    # layout ------------------------------------------------------------------------------
    def build(self) -> None:
        state = self.state
        names = state.registry.activity_names
        with ui.row().classes("w-full q-pa-md gap-4 items-start no-wrap"):
            with ui.column().classes("gap-2").style("flex: 1 1 20rem; min-width: 18rem"):
                ui.label("Create or change a behavior").classes("text-h5")
                ui.select({n: state.activity(n).title for n in names}, value=self.activity_name, label="Activity",
                          on_change=lambda e: self._switch(e.value)).classes("w-64")
                with ui.stepper().props("vertical header-nav=false").classes("w-full") as self.stepper:
                    with ui.step("1. Choose or create a behavior"):
                        self.step_one = ui.column().classes("w-full gap-2")
                    with ui.step("2. Choose what to change"):
                        self.step_two = ui.column().classes("w-full gap-2")
                    with ui.step("3. Demonstrate the gesture"):
                        self.step_three = ui.column().classes("w-full gap-2")
                    with ui.step("4. Type what Tangy says"):
                        self.step_four = ui.column().classes("w-full gap-2")
                    with ui.step("5. Preview, then save or redo"):
                        self.step_five = ui.column().classes("w-full gap-2")
            with ui.card().classes("items-center").style("flex: 0 0 auto"):
                ui.label("Tangy").classes("text-h6")
                self.view = RobotView(self.editor.body, width=330, height=380)
                self.view_caption = ui.label("Arms at rest").classes("tangy-muted")
        self._step_one()

    def _switch(self, activity: str) -> None:
        self.activity_name = activity
        self.library = self.state.library(activity)
        self.editor = BehaviorEditor(self.library, self.editor.body)
        self._restart()

    def _restart(self) -> None:
        self.editor.redo()
        self.gesture.forget()
        self.view.stop()
        self.view.pose(np.zeros(8))
        self.view_caption.text = "Arms at rest"
        self._step_one()
        self.stepper.set_value("1. Choose or create a behavior")

    def _labels(self) -> dict[str, str]:
        library = self.library
        marks = {n: " (created here)" if library.is_created(n) else " (changed here)" if library.customised(n) else ""
                 for n in library.names()}
        return {n: f"{spec.label}{marks[n]}" for n, spec in library.behaviors().items()}

    # step 1 --------------------------------------------------------------------------------
    def _step_one(self, shown: str | None = None) -> None:
        box = self.step_one
        box.clear()
        labels = self._labels()
        with box:
            chosen = ui.select(labels, value=shown or self.editor.name or next(iter(labels)), label="Behavior",
                               with_input=True).classes("tangy-field")
            said = ui.label().classes("tangy-muted")
            moves = ui.column().classes("gap-0")

            def describe() -> None:
                spec = self.library.get(chosen.value)
                gesture = f"; gesture: {spec.gesture.name}" if spec.gesture and not spec.items else ""
                said.text = f"Says: {spec.speech or '(nothing)'}{gesture}"
                _show_moves(moves, spec)
                reset.visible = self.library.customised(chosen.value) and not self.library.is_created(chosen.value)
                delete.visible = self.library.is_created(chosen.value)

            chosen.on_value_change(lambda _: describe())
            with ui.row().classes("gap-2"):
                ui.button("Next: choose what to change", on_click=lambda: self._select(chosen.value)) \
                    .props("color=primary")
                reset = ui.button("Reset to default", on_click=lambda: self._reset(chosen.value)).props("outline")
                delete = ui.button("Delete behavior", on_click=lambda: self._confirm_delete(chosen.value)) \
                    .props("outline color=red-10")
            describe()
            ui.separator()
            ui.label("Or create a new behavior").classes("text-subtitle1")
            with ui.row().classes("items-end gap-2"):
                label = ui.input("New behavior's name (its button says this)").classes("tangy-field")
                place = ui.select(PLACES, value="", label="Where Tangy goes").classes("tangy-field")
                source = ui.select({"": "Nothing (start empty)", **labels}, value="",
                                   label="Start from (copies its speech, gesture, place)").classes("tangy-field")
            ui.button("Create behavior", on_click=lambda: self._create(label.value, place.value, source.value)) \
                .props("color=teal-10")

    def _select(self, name: str) -> None:
        self.editor.select(name)
        self._step_two()
        self.stepper.next()

    def _create(self, label: str | None, place: str, source: str) -> None:
        label = (label or "").strip()
        try:
            if not label:
                raise TangyError("type the new behavior's name first, e.g. Sing a song")
            spec = self.library.create(name_for(label), label, location=place or None, source=source or None)
        except TangyError as exc:
            notify_error(exc)
            return
        ui.notify(f"Created {spec.label}: it now has a button on the Teach page", type="positive")
        self.editor.select(spec.name)
        self._step_one()
        self._step_two()
        self.stepper.next()

    def _reset(self, name: str) -> None:
        spec = self.library.reset(name)
        ui.notify(f"{spec.label} is back to its default", type="positive")
        self._step_one(shown=name)

    def _confirm_delete(self, name: str) -> None:
        schema = self.library.activity_for_facility().schema
        using = self.state.store.using(schema, name)
        with ui.dialog() as dialog, ui.card():
            ui.label(f"Delete {self.library.get(name).label}?").classes("text-h6")
            if using:
                ui.label(f"It was taught {len(using)} times: those demonstrations are deleted too.")
            with ui.row():
                ui.button("Delete", on_click=lambda: (dialog.close(), self._delete(name))).props("color=red-10")
                ui.button("Keep it", on_click=dialog.close).props("outline")
        dialog.open()

    def _delete(self, name: str) -> None:
        label = self.library.get(name).label
        forgotten = self.state.facility.delete_behavior(self.library.activity.name, name,
                                                        with_demonstrations=True)  # the dialog said so
        also = f" and its {forgotten} demonstrations" if forgotten else ""
        ui.notify(f"Deleted {label}{also}", type="positive")
        self._restart()

    # step 2 --------------------------------------------------------------------------------
    def _step_two(self) -> None:
        box = self.step_two
        box.clear()
        name = self.editor.name
        assert name is not None
        created = self.library.is_created(name)
        with box:
            ui.label(f"Changing: {self.library.get(name).label}").classes("text-subtitle1")
            speech = ui.checkbox("Speech (what Tangy says)", value=True)
            gesture = ui.checkbox("Gesture (how Tangy moves its arms)")
            spec = self.library.get(name)
            item = ui.select(_item_choices(spec), value="", label=f"Which {_item_word(spec)}'s move") \
                .classes("tangy-field").bind_visibility_from(gesture, "value") if spec.items else None
            place = ui.checkbox("Where Tangy goes", value=False)
            where = ui.select(PLACES, value=_place_of(self.library.get(name).location), label="Goes") \
                .classes("tangy-field").bind_visibility_from(place, "value")
            if not created:
                place.disable()
                ui.label(f"Where this behavior goes is part of {self.library.activity.title}'s rules.") \
                    .classes("tangy-muted")
            with ui.row().classes("gap-2"):
                ui.button("Back", on_click=self.stepper.previous).props("flat")
                ui.button("Next", on_click=lambda: self._choose(bool(speech.value), bool(gesture.value),
                                                                bool(place.value), where.value,
                                                                item.value if item and gesture.value else "")) \
                    .props("color=primary")

    def _choose(self, speech: bool, gesture: bool, place: bool, where: str, item: str = "") -> None:
        try:
            self.editor.choose(speech=speech, gesture=gesture, location=place, item=item or None)
            if place:
                self.editor.go(where or None)
        except TangyError as exc:
            notify_error(exc)
            return
        self._step_three()
        self._step_four()
        self.preview_step()
        self.stepper.set_value("3. Demonstrate the gesture" if gesture else
                               "4. Type what Tangy says" if speech else "5. Preview, then save or redo")

    # step 3 --------------------------------------------------------------------------------
    def _step_three(self) -> None:
        self.gesture.build(self.step_three)

    # step 4 --------------------------------------------------------------------------------
    def _step_four(self) -> None:
        speech_step(self, self.step_four)

    # step 5 --------------------------------------------------------------------------------
    def preview_step(self) -> None:
        box = self.step_five
        box.clear()
        with box:
            self.preview_text = ui.label("").classes("text-lg")
            self.audio = ui.audio("").props('aria-label="Tangy\'s speech"').classes("tangy-field")
            self.audio.visible = False
            with ui.row().classes("gap-2"):
                ui.button("Play preview", on_click=self._preview).props("color=primary")
                ui.button("Save behavior", on_click=self._save).props("color=teal-10")
                ui.button("Redo (back to step 1)", on_click=self._restart).props("outline")

    @reports_errors
    async def _preview(self) -> None:
        preview = await self.state.workers.in_thread(self.editor.preview)
        length = f"{preview.trajectory.duration:.1f} s of gesture" if preview.trajectory else "no gesture"
        heard = fill(preview.speech, self._examples())
        self.preview_text.text = f"Tangy says: {heard or '(nothing)'} ({length})"
        audio = await self.state.workers.in_thread(_speech_audio, heard)  # espeak-ng, a program
        self.audio.visible = audio is not None
        if audio is not None:
            self.audio.set_source(f"/speech/{audio.name}")
            self.audio.play()
        if preview.trajectory is not None:
            self.view_caption.text = "The preview, at Tangy's real speed"
            self.view.play(preview.trajectory, on_done=lambda: setattr(self.view_caption, "text", "Arms at rest"))

    def _examples(self) -> dict[str, str]:
        """What the placeholders might be in a game, so the preview says a sentence, not braces."""
        residents = self.state.residents()[0]
        examples = {"name": residents[0].name if residents else "Margaret", "number": "B 7", "numbers": "B 7, N 42"}
        name = self.editor.name or ""
        if self.editor.item is not None:  # the preview of one item's move says that item
            examples[self.library.get(name).gesture_by or ""] = self.editor.item
        return {f: examples.get(f, f.replace("_", " ")) for f in self.library.allowed_placeholders(name)}

    def _save(self) -> None:
        try:
            spec = self.editor.save()
        except TangyError as exc:
            notify_error(exc)
            return
        ui.notify(f"Saved {spec.label}", type="positive")
        self._restart()


def _item_word(spec: BehaviorSpec) -> str:
    """What the items are called, in caregivers' words: the binding's name ("topic", "exercise")."""
    return (spec.gesture_by or "item").replace("_", " ")


def _item_choices(spec: BehaviorSpec) -> dict[str, str]:
    """Each item by its name, then the default move (every item without a move of its own)."""
    return {**{item: item for item in spec.items}, "": f"Any other {_item_word(spec)} (the usual move)"}


def _show_moves(box: ui.column, spec: BehaviorSpec) -> None:
    """A behavior that moves per item: each item's move by name, then the usual one."""
    box.clear()
    if not spec.items:
        return
    with box:
        ui.label(f"Moves by {_item_word(spec)}:").classes("tangy-muted")
        for item, label in _item_choices(spec).items():
            move = spec.gestures.get(item, spec.gesture) if item else spec.gesture
            ui.label(f"{label}: {move.name if move else 'no move'}").classes("tangy-muted")


def _place_of(location: str | None) -> str:
    return {"front": "front", "user": "player"}.get(location or "", "")


def _speech_audio(speech: str) -> Path | None:
    from tangy_bt.speech_audio import Espeak

    engine = Espeak.installed()
    return engine.synthesise(speech)[0] if engine is not None and speech.strip() else None
