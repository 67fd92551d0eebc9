"""Names people type: residents, teachers, behavior labels. One rule for all of them.

A name ends up in CSV exports, event logs, speech and the pages; a NUL or a control character
(an escape sequence, a carriage return) in one corrupts those or hides what it is, so it is
refused where it is typed, in one line, before anything is kept.
"""

from __future__ import annotations

from tangy_bt.errors import TangyError

#: A resident's or a teacher's name: what fits on a printed card and on a button.
MAX_PERSON = 40


def check_name(value: str, *, what: str, limit: int = MAX_PERSON) -> str:
    """``value`` stripped, or one line saying why it cannot be a ``what``."""
    name = value.strip()
    if not name or len(name) > limit:
        raise TangyError(f"a {what} must be 1 to {limit} characters, not {len(name)}")
    if not name.isprintable():
        raise TangyError(f"a {what} cannot hold control characters (tabs, line breaks, NUL): {name[:60]!r}")
    return name
