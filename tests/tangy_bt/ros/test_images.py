"""Camera images off the wire (rosbridge's base64 ``uint8[]``) become the BGR frames the readers
take; an image that cannot be read is no frame, never an exception on the tick."""

from __future__ import annotations

import base64

import cv2
import numpy as np
import pytest

from tangy_bt.ros.images import CameraFrames, decode
from tangy_bt.ros.profile import Endpoint


def picture() -> np.ndarray:
    rng = np.random.default_rng(1)
    return rng.integers(0, 256, (6, 5, 3), dtype=np.uint8)


def raw(pixels: np.ndarray, encoding: str, pad: int = 0) -> dict:
    height, width = pixels.shape[:2]
    rows = pixels.reshape(height, -1)
    step = rows.shape[1] + pad
    padded = np.zeros((height, step), np.uint8)
    padded[:, :rows.shape[1]] = rows
    return {"height": height, "width": width, "encoding": encoding, "step": step, "is_bigendian": 0,
            "data": base64.b64encode(padded.tobytes()).decode()}


@pytest.mark.parametrize(("encoding", "convert"), [
    ("bgr8", lambda bgr: bgr), ("rgb8", lambda bgr: bgr[:, :, ::-1]),
    ("bgra8", lambda bgr: np.dstack([bgr, np.full(bgr.shape[:2], 255, np.uint8)])),
])
def test_a_raw_image_in_each_colour_encoding_is_read_as_bgr_even_with_padded_rows(encoding, convert):
    bgr = picture()
    assert np.array_equal(decode(raw(np.ascontiguousarray(convert(bgr)), encoding, pad=3), compressed=False), bgr)


def test_a_grey_image_is_read_as_bgr_with_three_equal_channels():
    grey = picture()[:, :, 0]
    frame = decode(raw(grey, "mono8"), compressed=False)
    assert frame.shape == (6, 5, 3) and all(np.array_equal(frame[:, :, c], grey) for c in range(3))


def test_a_compressed_image_is_decoded_and_a_bridge_sending_arrays_as_numbers_works_too():
    frame = np.full((32, 48, 3), (10, 200, 90), np.uint8)
    png = cv2.imencode(".png", frame)[1].tobytes()
    assert np.array_equal(decode({"format": "png", "data": base64.b64encode(png).decode()}, compressed=True), frame)
    assert np.array_equal(decode({"format": "png", "data": list(png)}, compressed=True), frame)


@pytest.mark.parametrize(("msg", "compressed"), [
    ({"format": "jpeg", "data": base64.b64encode(b"\xff\xd8 not a jpeg").decode()}, True),
    ({"format": "jpeg", "data": "not base64!"}, True),
    ({"format": "jpeg"}, True),
    ({**raw(picture(), "bgr8"), "encoding": "16UC1"}, False),
    ({**raw(picture(), "bgr8"), "height": 60}, False),  # fewer bytes than it says
    ({**raw(picture(), "bgr8"), "step": 2}, False),
])
def test_an_image_that_cannot_be_read_is_no_frame(msg, compressed):
    assert decode(msg, compressed) is None


class Wire:
    """Just enough of a link for CameraFrames: a subscription the test feeds."""

    def __init__(self) -> None:
        self.transport = self
        self.callbacks = []

    def subscribe(self, topic, msg_type, callback) -> None:
        self.callbacks.append(callback)

    def look(self) -> None:
        pass


def test_each_new_image_is_decoded_once_when_read_and_a_bad_one_is_counted():
    wire = Wire()
    frames = CameraFrames(wire, Endpoint("/camera/compressed", "sensor_msgs/msg/CompressedImage", "topic"))
    assert frames.latest() == (0, None)
    png = base64.b64encode(cv2.imencode(".png", picture())[1].tobytes()).decode()
    for _ in range(3):  # three images before the tree looks: it sees the last
        wire.callbacks[0]({"format": "png", "data": png})
    number, frame = frames.latest()
    assert number == 3 and np.array_equal(frame, picture())
    assert frames.latest()[1] is frame  # not decoded again
    wire.callbacks[0]({"format": "png", "data": "AAAA"})
    assert frames.latest() == (4, None) and frames.undecodable == 1
