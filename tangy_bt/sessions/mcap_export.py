"""A kept session as an MCAP file that Foxglove and Lichtblick open with no plugin
(``tangy sessions export ID --mcap FILE``); the topics and why foxglove-sdk are in
:mod:`.foxglove_messages`.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from tangy_bt.atomic_files import atomic_writer
from tangy_bt.errors import TangyError
from tangy_bt.events import EventFormatter
from tangy_bt.sessions.archive import SessionRecord
from tangy_bt.sessions.camera_frames import with_jpeg
from tangy_bt.sessions.foxglove_messages import Channels, Converter, Message, foxglove_sdk


def messages(record: SessionRecord, formatter: EventFormatter | None = None) -> list[Message]:
    """Every message, in game-time order (the sort is stable: same-time messages keep the
    order they happened in)."""
    convert = Converter(formatter)
    frames = [with_jpeg(line, record.frames_folder) for line in record.frames]
    lines = [*([record.scene] if record.scene is not None else []), *record.poses, *record.joints, *frames,
             *record.events]
    return sorted((message for line in lines for message in convert(line)), key=lambda message: message[0])


#: The first bytes of every MCAP file (its specification's magic).
MCAP_MAGIC = b"\x89MCAP0\r\n"


def _check_replaceable(path: Path) -> None:
    """An export may replace an earlier export, never another file (a store, a policy, a session's
    own record): the same rule as ``tangy run --events``."""
    if not path.is_file():
        return  # new, or not a file at all (atomic_files refuses a folder or a device in one line)
    with open(path, "rb") as file:
        begins = file.read(len(MCAP_MAGIC))
    if begins and begins != MCAP_MAGIC:
        raise TangyError(f"will not write over {path}: it is not an MCAP file; give a new file name")


def export(record: SessionRecord, path: Path, formatter: EventFormatter | None = None) -> Counter[str]:
    """Write ``record`` to ``path`` (replacing it); returns the messages written per topic."""
    fox = foxglove_sdk()
    found = messages(record, formatter)
    context = fox.Context()  # channels of their own: nothing leaks into a live server's global context
    channels = Channels(context)
    _check_replaceable(path)
    with atomic_writer(path, "wb") as out:  # a failed export leaves an earlier one whole
        writer = fox.open_mcap(out, context=context)
        for t, topic, message in found:
            channels.log(t, topic, message)
        writer.close()
    return channels.counts
