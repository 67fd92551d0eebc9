"""Camera images from the robot (``sensor_msgs/CompressedImage`` or ``sensor_msgs/Image``) as
the OpenCV frames the card and paddle readers take.

rosbridge carries a message's ``uint8[]`` data as base64 text. A frame is decoded on the tick
that reads it, never on the transport's thread, and only once: at 10 Hz most frames are
replaced before the tree looks, and decoding them all would cost the tick for nothing. A frame
that cannot be decoded (a truncated JPEG, an encoding we do not know) is no frame: the reader
sees nothing, as when the camera looks at nothing, and :attr:`CameraFrames.undecodable` counts it.
"""

from __future__ import annotations

import base64
import binascii
import threading
from typing import Any

import numpy as np

from tangy_bt.ros.link import Link
from tangy_bt.ros.profile import COMPRESSED_IMAGE, Endpoint

#: ``sensor_msgs/Image`` encodings we read: channels, and the OpenCV conversion to BGR (None: as is).
ENCODINGS = {"bgr8": (3, None), "rgb8": (3, "COLOR_RGB2BGR"), "mono8": (1, "COLOR_GRAY2BGR"),
             "bgra8": (4, "COLOR_BGRA2BGR"), "rgba8": (4, "COLOR_RGBA2BGR")}


def _data(msg: dict[str, Any]) -> bytes | None:
    data = msg.get("data")
    if isinstance(data, str):
        try:
            return base64.b64decode(data, validate=True)
        except (binascii.Error, ValueError):
            return None
    if isinstance(data, list):  # a bridge set to send arrays as lists of numbers
        try:
            return bytes(data)
        except (TypeError, ValueError):
            return None
    return None


def decode(msg: dict[str, Any], compressed: bool) -> np.ndarray | None:
    """The message's picture as an 8-bit BGR image, or None when it is not one we can read."""
    import cv2  # imported where used: loading plugins must stay quick

    data = _data(msg)
    if not data:
        return None
    if compressed:
        frame = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
        return frame if frame is not None and frame.size else None
    known = ENCODINGS.get(str(msg.get("encoding", "")).lower())
    height, width, step = (msg.get(k) for k in ("height", "width", "step"))
    if known is None or not all(isinstance(v, int) and v > 0 for v in (height, width, step)):
        return None
    channels, conversion = known
    if step < width * channels or len(data) < step * height:
        return None
    rows = np.frombuffer(data, np.uint8)[:step * height].reshape(height, step)
    pixels = rows[:, :width * channels].reshape(height, width, channels)
    return np.ascontiguousarray(pixels) if conversion is None else cv2.cvtColor(pixels, getattr(cv2, conversion))


class CameraFrames:
    """The latest image on one topic; :meth:`latest` gives it decoded, with its number (which
    increases with every image heard), so a reader looks at each new image once."""

    def __init__(self, link: Link, endpoint: Endpoint) -> None:
        self.link = link
        self.compressed = endpoint.type in COMPRESSED_IMAGE
        self.heard = 0
        self.undecodable = 0
        self._msg: dict[str, Any] | None = None
        self._decoded: tuple[int, np.ndarray | None] = (0, None)
        self._lock = threading.Lock()
        link.transport.subscribe(endpoint.name, endpoint.type, self._heard)

    def _heard(self, msg: dict[str, Any]) -> None:
        with self._lock:
            self._msg = msg
            self.heard += 1

    def latest(self) -> tuple[int, np.ndarray | None]:
        """(number, frame): 0 and None until an image came; None for one that could not be decoded."""
        self.link.look()
        with self._lock:
            number, msg = self.heard, self._msg
        if number != self._decoded[0] and msg is not None:
            frame = decode(msg, self.compressed)
            self.undecodable += frame is None
            self._decoded = (number, frame)
        return self._decoded
