"""The Tree panel's source: the running tree as the session record last saw it, read from the
record's lines, equal to a snapshot of the live tree taken at the same tick."""

from __future__ import annotations

from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.sessions.live_tree import LiveTree
from tangy_bt.sessions.record import SessionHeader, SessionRecorder
from tangy_bt.sessions.tree_snapshot import snapshot


def test_the_live_tree_is_the_tree_of_the_last_tick_that_changed_it(bingo, registry, table3_policy):
    tree = LiveTree()
    recorder = SessionRecorder(None, SessionHeader(kind="game", activity="bingo", who="Ann", seed=4), [tree])
    assert tree.snapshot() is None and tree.changes == 0
    seen = []
    with Session(bingo, table3_policy, registry, SessionSettings(seed=4), sinks=[recorder]) as session:
        recorder.attach(session.parts)

        def compare(_) -> None:
            seen.append((tree.changes, tree.snapshot() == snapshot(session.tree.root)))

        session.tree.add_post_tick_handler(compare)  # after the recorder's own handler
        session.run()
    recorder.close()
    assert seen and all(same for _, same in seen)
    assert seen[-1][0] > 50 and [n for n, _ in seen] == sorted(n for n, _ in seen)
