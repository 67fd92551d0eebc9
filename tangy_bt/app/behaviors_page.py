"""The Behaviors page: the paper's five steps to customise a behavior or create a new one
(Sect. 4.3.2, Fig. 4), as a guided page.

1 choose or create a behavior → 2 choose what to change (speech, gesture, where Tangy goes) →
3 demonstrate the gesture (upload a recording, trim it, see it retargeted onto Tangy) → 4 type
the speech (the activity's placeholders offered and checked) → 5 preview — Tangy performs it
in 3-D at its real speed, the speech played as audio — then save, or redo. The page drives a
:class:`~tangy_bt.behaviors.editor.BehaviorEditor`; nothing is written until Save.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from nicegui import events, ui

from tangy_bt.app.pages import header, notify_error
from tangy_bt.app.robot_view import RobotView
from tangy_bt.app.state import AppState
from tangy_bt.app.uploads import MAX_UPLOAD_BYTES, keep_upload, received
from tangy_bt.app.workers import reports_errors
from tangy_bt.behavior import fill
from tangy_bt.behaviors.editor import BehaviorEditor
from tangy_bt.behaviors.library import BehaviorLibrary, name_for
from tangy_bt.errors import TangyError
from tangy_bt.motion.body import planning_body
from tangy_bt.motion.learn import LearnedGesture
from tangy_bt.motion.time_parameterisation import JointTrajectory
from tangy_bt.safety import ARM_CONTROL_RATE_HZ

PLACES = {"": "Stays where it is", "front": "Goes to the front of the room",
          "player": "Goes to the player (the one it is with, else the one asking for help)"}
RECORDINGS = (".bvh", ".json", ".csv")
VIDEOS = (".mp4", ".mov", ".avi", ".mkv")


def recording_suffixes(state: AppState) -> tuple[str, ...]:
    """What a demonstration can be uploaded as: the skeleton sources installed (videos with the
    camera extra)."""
    found = {s for p in state.registry.of_kind("skeleton") for s in p.slot.split(",") if s != "live"}
    return tuple(s for s in (*RECORDINGS, *VIDEOS) if s in found)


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
        self.clip: Any = None
        self.seconds = 0.0  # the recording's length, as the timeline was drawn for it
        self.learned: LearnedGesture | None = None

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
        self.clip = self.learned = None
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

            def describe() -> None:
                spec = self.library.get(chosen.value)
                gesture = f"; gesture: {spec.gesture.name}" if spec.gesture else ""
                said.text = f"Says: {spec.speech or '(nothing)'}{gesture}"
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
        forgotten = self.library.delete(name, self.state.store, with_demonstrations=True)  # the dialog said so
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
                                                                bool(place.value), where.value)).props("color=primary")

    def _choose(self, speech: bool, gesture: bool, place: bool, where: str) -> None:
        try:
            self.editor.choose(speech=speech, gesture=gesture, location=place)
            if place:
                self.editor.go(where or None)
        except TangyError as exc:
            notify_error(exc)
            return
        self._step_three()
        self._step_four()
        self._step_five()
        self.stepper.set_value("3. Demonstrate the gesture" if gesture else
                               "4. Type what Tangy says" if speech else "5. Preview, then save or redo")

    # step 3 --------------------------------------------------------------------------------
    def _step_three(self) -> None:
        box = self.step_three
        box.clear()
        with box:
            if not self.editor.change_gesture:
                ui.label("The gesture stays as it is.").classes("tangy-muted")
                ui.button("Next", on_click=self.stepper.next).props("color=primary")
                return
            suffixes = recording_suffixes(self.state)
            kinds = ", ".join(suffixes)
            ui.label(f"Upload a recording of someone doing the gesture ({kinds}; up to "
                     f"{MAX_UPLOAD_BYTES // 2**20} MB).").classes("tangy-muted")
            if not set(VIDEOS) & set(suffixes):
                ui.label("Videos need the camera extra: pip install 'tangy-bt[camera]'.").classes("tangy-muted")
            elif any(Path("/dev").glob("video*")):
                ui.button("Record from the camera", on_click=self._record).props("outline")
            ui.upload(label="Upload a recording", auto_upload=True, max_file_size=MAX_UPLOAD_BYTES,
                      on_upload=self._uploaded, on_rejected=self._rejected) \
                .props(f'accept="{",".join(suffixes)}"').classes("tangy-field")
            self.recording = ui.label("No recording yet").classes("text-lg")
            self.timeline_box = ui.column().classes("w-full gap-2")

    def _rejected(self) -> None:
        notify_error(TangyError(f"that file is larger than {MAX_UPLOAD_BYTES // 2**20} MB or not a "
                                f"{', '.join(recording_suffixes(self.state))} recording: nothing was changed"))

    @reports_errors
    async def _uploaded(self, event: events.UploadEventArguments) -> None:
        name, data = await received(event)
        self._use(await self.state.workers.in_thread(read_recording, self.state, name, data), name)

    @reports_errors
    async def _record(self) -> None:
        """A few seconds of the live camera (the camera extra's source), then the same timeline."""
        ui.notify("Recording: do the gesture in front of the camera now")
        reader = self.state.registry.skeleton_reader(Path("camera:0"))
        self._use(await self.state.workers.in_thread(reader, Path("camera:0"), None), "the camera")

    def _use(self, clip: Any, source: str) -> None:
        self.clip = clip
        seconds = (clip.frames - 1) / clip.fps
        self.recording.text = f"{source}: {seconds:.1f} s, {clip.frames} frames at {clip.fps:g} per second"
        self._timeline(seconds)

    def _timeline(self, seconds: float) -> None:
        box = self.timeline_box
        box.clear()
        self.seconds = seconds
        with box:
            ui.label("Part of the recording to learn from (seconds)")
            part = ui.range(min=0.0, max=round(seconds, 1), step=0.1, value={"min": 0.0, "max": round(seconds, 1)}) \
                .props('label-always aria-label="Part of the recording to learn from"').classes("tangy-field q-mt-lg")
            longest = ui.number("Longest on Tangy (seconds)", min=2, max=120).classes("tangy-field")
            ui.label("Empty: twice the part used, or 10 s if that is longer.").classes("tangy-muted")
            with ui.row().classes("gap-2"):
                ui.button("Learn the gesture", on_click=lambda: self._learn(part.value, longest.value)) \
                    .props("color=primary")
                ui.button("Back", on_click=self.stepper.previous).props("flat")
            self.learned_box = ui.column().classes("w-full gap-2")

    @reports_errors
    async def _learn(self, part: dict[str, float], longest: float | None) -> None:
        # retargeting, ruckig and collision checks: numpy and C, so a thread (it shares the editor)
        learned = await self.state.workers.in_thread(
            # the slider shows tenths: its top is the recording's end, not a tenth past it
            self.editor.demonstrate, self.clip, start=float(part["min"]), end=min(float(part["max"]), self.seconds),
            max_seconds=float(longest) if longest else None)
        self.learned = learned
        box = self.learned_box
        box.clear()
        with box:
            ui.label(learned.summary()).classes("text-lg")
            with ui.row().classes("gap-2"):
                ui.button("Show the demonstration on Tangy", on_click=self._show_demonstration).props("outline")
                ui.button("Next", on_click=self.stepper.next).props("color=primary")
        self._step_five()

    def _show_demonstration(self) -> None:
        """The retargeted demonstration as the person did it: faster than the robot may move."""
        assert self.learned is not None
        shown = JointTrajectory(1.0 / ARM_CONTROL_RATE_HZ, self.learned.demonstration)
        self.view_caption.text = "The demonstration, retargeted to Tangy's arms, at the person's speed"
        self.view.play(shown, on_done=lambda: setattr(self.view_caption, "text", "Arms at rest"))

    # step 4 --------------------------------------------------------------------------------
    def _step_four(self) -> None:
        box = self.step_four
        box.clear()
        name = self.editor.name
        assert name is not None
        with box:
            if not self.editor.change_speech:
                ui.label("The speech stays as it is.").classes("tangy-muted")
                ui.button("Next", on_click=self.stepper.next).props("color=primary")
                return
            allowed = self.library.allowed_placeholders(name)
            text = ui.textarea("What Tangy says", value=self.library.get(name).speech).classes("w-full")
            checked = ui.label().classes("tangy-muted")
            if allowed:
                ui.label("Tangy fills these in when it speaks:").classes("tangy-muted")
                with ui.row().classes("gap-2"):
                    for field in allowed:
                        ui.button(f"Insert {{{field}}}", on_click=lambda f=field: _insert(text, f)).props("outline")

            def check() -> None:
                try:
                    self.library.check_speech(name, text.value or "")
                    checked.text = "Ready."
                except TangyError as exc:
                    checked.text = str(exc)

            text.on_value_change(lambda _: check())
            check()

            def keep() -> None:
                try:
                    self.editor.enter_speech(text.value or "")
                except TangyError as exc:
                    notify_error(exc)
                    return
                self._step_five()
                self.stepper.next()

            with ui.row().classes("gap-2"):
                ui.button("Back", on_click=self.stepper.previous).props("flat")
                ui.button("Next: preview", on_click=keep).props("color=primary")

    # step 5 --------------------------------------------------------------------------------
    def _step_five(self) -> None:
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
        return {f: examples.get(f, f.replace("_", " ")) for f in self.library.allowed_placeholders(name)}

    def _save(self) -> None:
        try:
            spec = self.editor.save()
        except TangyError as exc:
            notify_error(exc)
            return
        ui.notify(f"Saved {spec.label}", type="positive")
        self._restart()


def read_recording(state: AppState, name: str, data: bytes) -> Any:
    """The skeleton clip in an uploaded recording; errors name the file as the caregiver knows it.
    The recording is kept only while it is read: the gesture learned from it is what is saved."""
    path = keep_upload(state.settings.facility, name, data, recording_suffixes(state))
    try:
        return state.registry.skeleton_reader(path)(path, None)
    except TangyError as exc:
        raise TangyError(str(exc).replace(str(path), Path(name).name)) from None
    finally:
        path.unlink(missing_ok=True)


def _place_of(location: str | None) -> str:
    return {"front": "front", "user": "player"}.get(location or "", "")


def _insert(text: ui.textarea, field: str) -> None:
    text.value = f"{(text.value or '').rstrip()} {{{field}}}".strip()


def _speech_audio(speech: str) -> Path | None:
    from tangy_bt.speech_audio import Espeak

    engine = Espeak.installed()
    return engine.synthesise(speech)[0] if engine is not None and speech.strip() else None
