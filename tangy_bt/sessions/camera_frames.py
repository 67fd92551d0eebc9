"""Camera frames in a session's record: what the card, paddle and help readers looked at, kept
so a researcher can see what the robot saw (``tangy sessions export`` writes them as Foxglove
``CompressedImage`` and ``ImageAnnotations``).

Each new :class:`~tangy_bt.camera.CameraView` a sensor driver shows becomes a JPEG file in the
session's frames folder (``ID.frames/`` beside ``ID.jsonl``) and one ``"record": "frame"`` line
in the record, at the game time it was read, naming the file and holding what the reader found
there (its caption, and the outlines and points it read, in the frame's pixels). The pixels
stay out of the JSON Lines: the record of truth stays a text file a person can read, and a
frame costs one JPEG encoding, off the game's thread (bench/sessions.py). A driver keeps only its
last frame, and the tree's post-tick handler sees it once a tick, so a frame replaced within
one tick is not kept; frame lines are written as their JPEGs are, so they may come a little
after the events of their moment (their ``t`` says when).
"""

from __future__ import annotations

import queue
import shutil
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

from tangy_bt.atomic_files import WriteError, write_bytes_atomic
from tangy_bt.camera import CameraView
from tangy_bt.errors import TangyError

FRAME = "frame"
FRAMES_SUFFIX = ".frames"
#: Plenty to read a card's numbers in Foxglove; a 1280×720 frame is ~70 KB.
JPEG_QUALITY = 85
#: Frames waiting for the writer (each a few MB of pixels) before the game waits for it.
QUEUED_FRAMES = 16

Write = Callable[[dict[str, Any], dict[str, Any]], None]  # the line as kept, the line as observers get it


def frames_folder(record: Path) -> Path:
    """Where the frames of the session recorded in ``record`` (``ID.jsonl``) are: ``ID.frames``."""
    return record.with_suffix(FRAMES_SUFFIX)


def remove_frames(record: Path) -> None:
    """Forget a session's frames with its record (retention, ``tangy sessions delete``)."""
    folder = frames_folder(record)
    if folder.is_dir() and not folder.is_symlink():
        shutil.rmtree(folder)


def encode_jpeg(image: Any) -> bytes | None:
    """The frame as JPEG; None when it is not an image OpenCV can encode (a driver's mistake,
    which must not stop the game it watches)."""
    import cv2  # imported where used: a game without cameras never loads it for its record

    try:
        ok, data = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
    except cv2.error:
        return None
    return data.tobytes() if ok else None


def frame_line(t: float, camera: str, view: CameraView, file: str | None) -> dict[str, Any]:
    height, width = view.image.shape[:2]
    return {"record": FRAME, "t": round(t, 3), "camera": camera, "title": view.title, "file": file,
            "width": int(width), "height": int(height), "caption": view.caption,
            "found": [found.to_json() for found in view.found]}


def cameras(robot: Any) -> dict[str, Any]:
    """The robot's sensor drivers that look through a camera (they have a ``camera_view``), by percept."""
    return {percept: sensor for percept, sensor in robot.sensors.items() if hasattr(sensor, "camera_view")}


class FrameKeeper:
    """A post-tick handler: each camera's new frame as a JPEG in ``folder`` (None: nowhere,
    only observers get it, as the bytes under ``"jpeg"``) and a frame line through ``write``.
    ``cameras``: percept → a driver with a ``camera_view`` (:func:`cameras`).

    The tick only queues the view; a thread of its own encodes and writes it (OpenCV lets go of
    the interpreter while it encodes), because a Trivia game with vision shows ~110 frames of
    1280×720 at ~10 ms each, which on the game's thread cost it 15 % of its time
    (bench/sessions.py). The queue is bounded, so a disk slower than the cameras slows the
    game rather than filling memory. When a JPEG cannot be written (a full disk), the game goes
    on: its line says ``"file": null`` and no further frame is written. :meth:`close` writes
    what is still queued."""

    def __init__(self, cameras: dict[str, Any], clock: Any, folder: Path | None, write: Write) -> None:
        self.cameras, self.clock, self.folder, self._write = cameras, clock, folder, write
        self._shown: dict[str, int] = {}  # camera → the number of the view last kept
        self.kept = 0
        self._queue: queue.Queue[tuple[float, str, CameraView] | None] = queue.Queue(maxsize=QUEUED_FRAMES)
        self._worker: threading.Thread | None = None

    def __call__(self, _tree: Any) -> None:
        for camera, sensor in self.cameras.items():
            view = sensor.camera_view
            if not isinstance(view, CameraView) or self._shown.get(camera) == view.number:
                continue
            self._shown[camera] = view.number
            if self._worker is None:
                self._worker = threading.Thread(target=self._keep_each, name="session frames", daemon=True)
                self._worker.start()
            if self._worker.is_alive():  # never wait on a writer that is gone
                self._queue.put((self.clock.now(), camera, view))

    def _keep_each(self) -> None:
        while (queued := self._queue.get()) is not None:
            try:
                self._keep(*queued)
            except OSError:  # the record itself cannot be written: keep taking frames, so the game never waits
                pass

    def _keep(self, t: float, camera: str, view: CameraView) -> None:
        data = encode_jpeg(view.image)
        if data is None:
            return
        self.kept += 1
        name = f"{camera}-{self.kept:05d}.jpg"
        file: str | None = name
        if self.folder is not None:
            try:
                self.folder.mkdir(exist_ok=True)
                write_bytes_atomic(self.folder / name, data)  # before the line that names it
            except (OSError, WriteError):
                self.folder, file = None, None
        line = frame_line(t, camera, view, file)
        self._write(line, {**line, "jpeg": data})

    def close(self) -> None:
        """Write the frames still queued; safe to call twice."""
        if self._worker is not None and self._worker.is_alive():
            self._queue.put(None)
            self._worker.join()


def with_jpeg(line: dict[str, Any], folder: Path | None) -> dict[str, Any]:
    """A frame line read back, with its JPEG's bytes (``"jpeg"``) when the file is still there."""
    if folder is None:
        return line
    path = folder / str(line.get("file") or "")
    if not path.is_file() or path.parent != folder:  # a name that reaches outside the frames folder is not ours
        return line
    try:
        return {**line, "jpeg": path.read_bytes()}
    except OSError as exc:
        raise TangyError(f"cannot read the camera frame {path}: {exc.strerror}") from None
