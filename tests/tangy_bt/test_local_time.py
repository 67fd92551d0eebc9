"""Times on the facility computer's clock, with the zone's name (records keep UTC)."""

from __future__ import annotations

import time
from datetime import UTC, datetime

import pytest

from tangy_bt.local_time import in_local_time


@pytest.fixture
def in_auckland(monkeypatch):
    monkeypatch.setenv("TZ", "Pacific/Auckland")
    time.tzset()
    yield
    monkeypatch.undo()
    time.tzset()


def test_a_recorded_utc_time_reads_on_the_local_clock_named(in_auckland):
    assert in_local_time("2026-12-15T06:05:44+00:00") == "15 Dec 2026, 19:05 (NZDT)"
    assert in_local_time(datetime(2026, 6, 1, 12, 0, tzinfo=UTC)) == "02 Jun 2026, 00:00 (NZST)"


def test_a_time_without_a_zone_counts_as_utc_and_nothing_readable_is_blank(in_auckland):
    assert in_local_time(datetime(2026, 12, 15, 6, 5)) == "15 Dec 2026, 19:05 (NZDT)"
    assert in_local_time("2026-12-15T06:05:44") == "15 Dec 2026, 19:05 (NZDT)"
    assert in_local_time("") == in_local_time("yesterday") == in_local_time(None) == ""
