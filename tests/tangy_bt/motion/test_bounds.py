"""The gesture checks live in the motion layer, so the Behaviors page (through the editor) refuses
what the command line refuses, before a pose is retargeted or a file written."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from tangy_bt.behaviors.editor import BehaviorEditor
from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.errors import TangyError
from tangy_bt.motion.skeleton import JOINTS, SkeletonClip, read_clip

WAVE = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap" / "wave_hello.bvh"


@pytest.mark.parametrize("start, end, longest, says", [
    (5.0, 2.0, None, "the end (2 s) must be after the start (5 s)"),
    (100.0, None, None, "the start (100 s) must be within the recording"),
    (-1.0, None, None, "the start (-1 s) must be within the recording"),
    (0.0, math.nan, None, "the end must be a number of seconds, not nan"),
    (0.0, None, 0.0, "the longest time on Tangy must be from 2 to 120 s, not 0"),
    (0.0, None, math.inf, "the longest time on Tangy must be a number of seconds, not inf"),
])
def test_the_editor_refuses_a_bad_part_or_length_and_saves_nothing(bingo, tmp_path, start, end, longest, says):
    editor = BehaviorEditor(BehaviorLibrary(bingo, tmp_path))
    editor.select("greet")
    editor.choose(speech=False, gesture=True)
    with pytest.raises(TangyError, match=re.escape(says)):
        editor.demonstrate(read_clip(WAVE), start=start, end=end, max_seconds=longest)
    assert editor.gesture is None  # nothing demonstrated: there is nothing to save
    assert not list(tmp_path.rglob("*.json"))


@pytest.mark.parametrize("fps, says", [(math.nan, "not nan"), (1e300, "not 1e+300"), (0.0, "not 0")])
def test_a_clip_from_any_source_has_a_sane_frame_rate(fps, says):
    positions = {j: np.zeros((3, 3)) for j in JOINTS}
    with pytest.raises(TangyError, match=re.escape(f"frame rate must be from 1 to 1000 frames per second, {says}")):
        SkeletonClip(fps, positions)
