from __future__ import annotations

from tangy_bt.runtime.clock import SimClock


def test_sim_clock_jumps_to_the_next_scheduled_moment_and_runs_it():
    clock, ran = SimClock(), []
    clock.call_at(5.0, lambda: ran.append(5))
    clock.call_at(2.0, lambda: ran.append(2))
    clock.advance()
    assert clock.now() == 2.0 and ran == [2]
    clock.advance()
    assert clock.now() == 5.0 and ran == [2, 5]


def test_cancelled_entries_do_not_run_or_hold_the_clock():
    clock, ran = SimClock(), []
    entry = clock.call_at(1.0, lambda: ran.append(1))
    clock.call_at(3.0, lambda: ran.append(3))
    clock.cancel(entry)
    clock.advance()
    assert clock.now() == 3.0 and ran == [3]


def test_an_idle_sim_clock_still_moves_on():
    clock = SimClock(idle_step=0.5)
    clock.advance()
    assert clock.now() == 0.5


def test_the_wall_clock_runs_what_has_come_due_and_nothing_early():
    import time

    from tangy_bt.runtime.clock import WallClock

    clock, ran = WallClock(), []
    clock.call_later(0.05, lambda: ran.append("soon"))
    clock.call_later(60.0, lambda: ran.append("later"))
    clock.advance()
    assert ran == []
    time.sleep(0.08)
    clock.advance()
    assert ran == ["soon"] and 0.05 <= clock.now() < 60.0
