"""A kept session as an MCAP file that Foxglove and Lichtblick open with no plugin
(``tangy sessions export ID --mcap FILE``); the topics and why foxglove-sdk are in
:mod:`.foxglove_messages`.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from tangy_bt.errors import TangyError
from tangy_bt.events import EventFormatter
from tangy_bt.sessions.archive import SessionRecord
from tangy_bt.sessions.foxglove_messages import Channels, Converter, Message, foxglove_sdk


def messages(record: SessionRecord, formatter: EventFormatter | None = None) -> list[Message]:
    """Every message, in game-time order (the sort is stable: same-time messages keep the
    order they happened in)."""
    convert = Converter(formatter)
    lines = [*([record.scene] if record.scene is not None else []), *record.poses, *record.events]
    return sorted((message for line in lines for message in convert(line)), key=lambda message: message[0])


def export(record: SessionRecord, path: Path, formatter: EventFormatter | None = None) -> Counter[str]:
    """Write ``record`` to ``path`` (replacing it); returns the messages written per topic."""
    fox = foxglove_sdk()
    found = messages(record, formatter)
    context = fox.Context()  # channels of their own: nothing leaks into a live server's global context
    channels = Channels(context)
    try:
        out = open(path, "wb")  # noqa: SIM115 - handed to the writer, closed below
    except OSError as exc:
        raise TangyError(f"cannot write {path}: {exc.strerror}") from None
    with out:
        writer = fox.open_mcap(out, context=context)
        for t, topic, message in found:
            channels.log(t, topic, message)
        writer.close()
    return channels.counts
