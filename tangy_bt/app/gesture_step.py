"""Step 3 of the Behaviors page: demonstrate the gesture — upload a recording (or record one
from the camera), choose the part to learn from, and see it retargeted onto Tangy — or choose
the key poses of a move Tangy already makes. For a behavior that moves per item, this is the
move of the item chosen in step 2.

A step of its own because it owns what the other steps never see: the recording, which is kept
only while it is read, and the gesture learned from it, which the editor saves.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from nicegui import events, ui

from tangy_bt.app.state import AppState
from tangy_bt.app.uploads import MAX_UPLOAD_BYTES, keep_upload, received
from tangy_bt.app.workers import notify_error, reports_errors
from tangy_bt.errors import TangyError
from tangy_bt.motion.learn import LearnedGesture
from tangy_bt.motion.time_parameterisation import JointTrajectory
from tangy_bt.safety import ARM_CONTROL_RATE_HZ

if TYPE_CHECKING:
    from tangy_bt.app.behaviors_page import BehaviorsPage

RECORDINGS = (".bvh", ".json", ".csv")
VIDEOS = (".mp4", ".mov", ".avi", ".mkv")


def recording_suffixes(state: AppState) -> tuple[str, ...]:
    """What a demonstration can be uploaded as: the skeleton sources installed (videos with the
    camera extra)."""
    found = {s for p in state.registry.of_kind("skeleton") for s in p.slot.split(",") if s != "live"}
    return tuple(s for s in (*RECORDINGS, *VIDEOS) if s in found)


class GestureStep:
    """The demonstration being learned for the behavior the page edits."""

    def __init__(self, page: BehaviorsPage) -> None:
        self.page = page
        self.state: AppState = page.state
        self.clip: Any = None
        self.seconds = 0.0  # the recording's length, as the timeline was drawn for it
        self.learned: LearnedGesture | None = None

    def forget(self) -> None:
        """Drop the recording and what was learned from it (the page starts again)."""
        self.clip = self.learned = None

    def build(self, box: ui.column) -> None:
        """Step 3 in ``box``: upload (or record) a demonstration, choose its part, learn it."""
        box.clear()
        with box:
            if not self.page.editor.change_gesture:
                ui.label("The gesture stays as it is.").classes("tangy-muted")
                ui.button("Next", on_click=self.page.stepper.next).props("color=primary")
                return
            item = self.page.editor.item
            if item is not None:
                ui.label(f"The move for {item}").classes("text-subtitle1")
            self._choose_move()
            suffixes = recording_suffixes(self.state)
            kinds = ", ".join(suffixes)
            ui.label(f"Or upload a recording of someone doing the gesture ({kinds}; up to "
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

    def _choose_move(self) -> None:
        """Key poses Tangy already has (another item's move, another behavior's gesture): no
        recording needed when the move exists."""
        moves = self.page.library.moves()
        with ui.row().classes("items-end gap-2"):
            chosen = ui.select(list(moves), label="A move Tangy already makes", with_input=True) \
                .classes("tangy-field")
            ui.button("Use this move", on_click=lambda: self._use_move(chosen.value)).props("outline")
        self.chosen_box = ui.column().classes("w-full gap-2")

    def _use_move(self, name: str | None) -> None:
        try:
            if not name:
                raise TangyError("choose a move first")
            gesture = self.page.editor.use_move(name)
        except TangyError as exc:
            notify_error(exc)
            return
        self.learned = None
        box = self.chosen_box
        box.clear()
        with box:
            ui.label(f"Using {gesture.name}: {len(gesture.keyframes)} key poses").classes("text-lg")
            ui.button("Next", on_click=self.page.stepper.next).props("color=primary")
        self.page.preview_step()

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
                ui.button("Back", on_click=self.page.stepper.previous).props("flat")
            self.learned_box = ui.column().classes("w-full gap-2")

    @reports_errors
    async def _learn(self, part: dict[str, float], longest: float | None) -> None:
        # retargeting, ruckig and collision checks: numpy and C, so a thread (it shares the editor)
        learned = await self.state.workers.in_thread(
            # the slider shows tenths: its top is the recording's end, not a tenth past it
            self.page.editor.demonstrate, self.clip, start=float(part["min"]),
            end=min(float(part["max"]), self.seconds), max_seconds=float(longest) if longest else None)
        self.learned = learned
        box = self.learned_box
        box.clear()
        with box:
            ui.label(learned.summary()).classes("text-lg")
            with ui.row().classes("gap-2"):
                ui.button("Show the demonstration on Tangy", on_click=self._show_demonstration).props("outline")
                ui.button("Next", on_click=self.page.stepper.next).props("color=primary")
        self.page.preview_step()

    def _show_demonstration(self) -> None:
        """The retargeted demonstration as the person did it: faster than the robot may move."""
        assert self.learned is not None
        shown = JointTrajectory(1.0 / ARM_CONTROL_RATE_HZ, self.learned.demonstration)
        self.page.view_caption.text = "The demonstration, retargeted to Tangy's arms, at the person's speed"
        self.page.view.play(shown, on_done=lambda: setattr(self.page.view_caption, "text", "Arms at rest"))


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
