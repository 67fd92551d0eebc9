"""Times as the people in the room read them: on this computer's clock, named. Records and
files keep UTC, which is right for them and wrong for a caregiver, who reads "06:05 UTC" as
a time she was not there."""

from __future__ import annotations

from datetime import UTC, datetime


def in_local_time(moment: datetime | str | None) -> str:
    """``15 Dec 2026, 07:05 (CET)``: day, time and the zone it is in. A time without a zone,
    or ISO text without an offset, counts as UTC (what records write); none or unreadable: ""."""
    if isinstance(moment, str):
        try:
            moment = datetime.fromisoformat(moment)
        except ValueError:
            return ""
    if moment is None:
        return ""
    local = (moment if moment.tzinfo is not None else moment.replace(tzinfo=UTC)).astimezone()
    return f"{local:%d %b %Y, %H:%M} ({local.tzname()})"
