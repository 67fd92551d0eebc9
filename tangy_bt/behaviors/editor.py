"""Creating or customising a behavior in the paper's five steps (Sect. 4.3.2, Fig. 4).

1 select a behavior → 2 choose to change its speech, gesture (or one item's move, for a
behavior with a move per item) and/or where it goes (a behavior the facility created) → 3
demonstrate the gesture, or use a move Tangy already makes → 4 enter the speech → 5 preview,
redo (back to 1) or save. The GUI drives this object; each step refuses to run out of order
with a sentence saying what comes first.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from tangy_bt.behavior import BehaviorSpec, Gesture
from tangy_bt.behaviors.library import LOCATIONS, BehaviorLibrary
from tangy_bt.errors import TangyError
from tangy_bt.motion.body import Body, planning_body
from tangy_bt.motion.learn import LearnedGesture, gesture_trajectory, learn_gesture
from tangy_bt.motion.skeleton import SkeletonClip
from tangy_bt.motion.time_parameterisation import JointTrajectory


@dataclass(frozen=True)
class Preview:
    speech: str
    gesture: Gesture | None
    trajectory: JointTrajectory | None


class BehaviorEditor:
    def __init__(self, library: BehaviorLibrary, body: Body | None = None) -> None:
        self.library = library
        self.body = body or planning_body()
        self.redo()

    def redo(self) -> None:
        """Back to step 1, dropping the draft."""
        self.name: str | None = None
        self.change_speech = self.change_gesture = self.change_location = False
        self.speech: str | None = None
        self.gesture: Gesture | None = None
        self.location: str | None = None
        self.item: str | None = None  # whose move the gesture is, for a behavior with a move per item

    def select(self, name: str) -> BehaviorSpec:
        """Step 1."""
        spec = self.library.get(name)
        self.redo()
        self.name = name
        return spec

    def choose(self, *, speech: bool, gesture: bool, location: bool = False, item: str | None = None) -> None:
        """Step 2; ``location`` only for a behavior the facility created (an activity's own go
        where its rules say); ``item``: the gesture is that item's move (None: the default one)."""
        if self.name is None:
            raise TangyError("first select the behavior to change")
        if not (speech or gesture or location):
            raise TangyError("choose to change the speech, the gesture, where it goes, or several")
        if location:
            self.library.check_movable(self.name)
        if item is not None:
            if not gesture:
                raise TangyError(f"choose to change the gesture to change the move for {item}")
            self.library.check_item(self.name, item)
        self.change_speech, self.change_gesture, self.change_location = speech, gesture, location
        self.item = item

    def go(self, location: str | None) -> None:
        """Where the robot goes for it: ``front``, ``player``, or None (it stays)."""
        if not self.change_location:
            raise TangyError("choose to change where it goes first")
        self.location = location

    def demonstrate(self, clip: SkeletonClip, *, start: float = 0.0, end: float | None = None,
                    label: str | None = None, max_seconds: float | None = None) -> LearnedGesture:
        """Step 3: the teacher performs the gesture; returns what the arms would do, its length
        and how faithful it stayed."""
        if not self.change_gesture or self.name is None:
            raise TangyError("choose to change the gesture before demonstrating one")
        learned = learn_gesture(clip, label or f"demonstrated {self.item or self.name}", body=self.body, start=start,
                                end=end, max_seconds=max_seconds)
        self.gesture = learned.gesture
        return learned

    def use_move(self, name: str) -> Gesture:
        """Step 3 without a demonstration: the key poses of a move Tangy already makes
        (:meth:`~tangy_bt.behaviors.library.BehaviorLibrary.moves`)."""
        if not self.change_gesture:
            raise TangyError("choose to change the gesture before choosing a move")
        moves = self.library.moves()
        if name not in moves:
            raise TangyError(f"Tangy has no move named {name!r}; its moves: {', '.join(moves)}")
        self.gesture = moves[name]
        return self.gesture

    def enter_speech(self, text: str) -> None:
        """Step 4."""
        if not self.change_speech:
            raise TangyError("choose to change the speech before entering it")
        assert self.name is not None
        self.speech = self.library.check_speech(self.name, text)

    def preview(self) -> Preview:
        """Step 5: what the robot would say and do, before the residents see it."""
        spec = self._draft()
        gesture = spec.gestures[self.item] if self.item is not None else spec.gesture
        trajectory = gesture_trajectory(gesture, self.body) if gesture else None
        return Preview(spec.speech, gesture, trajectory)

    def save(self, by: str | None = None) -> BehaviorSpec:
        """Step 5: keep it (in the facility's behavior files), with who changed it."""
        self._draft()
        assert self.name is not None
        if self.change_location:
            self.library.set_location(self.name, self.location)
        saved = self.library.save(self.name, speech=self.speech, gesture=self.gesture, item=self.item, by=by)
        self.redo()
        return saved

    def _draft(self) -> BehaviorSpec:
        if self.name is None:
            raise TangyError("first select the behavior to change")
        if self.change_gesture and self.gesture is None:
            raise TangyError("demonstrate the gesture first, or choose a move Tangy already makes")
        if self.change_speech and self.speech is None:
            raise TangyError("enter the speech first")
        spec = self.library.get(self.name)
        location = LOCATIONS.get(self.location or "") if self.change_location else spec.location
        if self.item is not None and self.gesture is not None:
            return dataclasses.replace(spec, speech=self.speech or spec.speech, location=location,
                                       gestures={**spec.gestures, self.item: self.gesture})
        return dataclasses.replace(spec, speech=self.speech or spec.speech, gesture=self.gesture or spec.gesture,
                                   location=location)
