"""Skeleton clips as JSON: a bad file is one line naming it, never a traceback."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tangy_bt.errors import TangyError
from tangy_bt.motion.skeleton import JOINTS, SkeletonClip, read_json, write_json


@pytest.fixture
def clip_file(tmp_path):
    path = tmp_path / "clip.json"
    write_json(SkeletonClip(30.0, {j: np.zeros((3, 3)) for j in JOINTS}), path)
    return path


@pytest.mark.parametrize("fps", ["nan", "inf", "-1", 0])
def test_a_frame_rate_that_is_not_a_positive_number_is_refused(clip_file, fps):
    document = json.loads(clip_file.read_text())
    document["fps"] = fps
    clip_file.write_text(json.dumps(document))
    with pytest.raises(TangyError, match="fps must be positive"):
        read_json(clip_file)


def test_a_deep_or_non_utf8_clip_is_one_line(clip_file):
    clip_file.write_bytes(b'{"fps": 30, "joints": ' + b"[" * 5000 + b"]" * 5000 + b"}")
    with pytest.raises(TangyError, match="clip.json"):
        read_json(clip_file)
    clip_file.write_bytes(b'{"fps": 30, "joints": "\xff"}')
    with pytest.raises(TangyError, match="clip.json"):
        read_json(clip_file)
