"""Learning while supervised: each verdict changes the next policy where it was given."""

from __future__ import annotations

import pytest

from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.online import OnlineLearner
from tangy_bt.learning.policy import train
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.learning.verdicts import VerdictKind, VerdictRecord


@pytest.fixture(scope="module")
def built_in(bingo):
    return train(bingo.default_demonstrations(), seed=0)


def mixed_state(bingo, policy):
    """A taught situation where the built-in policy is unsure between behaviors (most mass < 1)."""
    for state in bingo.schema.all_states():
        if policy.support(state) >= 3:
            dist = policy.distribution(state)
            if 0.3 < max(dist.values()) < 0.9:
                return state, dist
    raise AssertionError("the built-in demonstrations have no mixed situation")


def learn(bingo, policy, *verdicts, store=None):
    got = []
    learner = OnlineLearner(bingo, policy, lambda p, refit: got.append((p, refit)), store=store, game="g1")
    for verdict in verdicts:
        learner.add(verdict)
    learner.close()
    return got[-1][0], learner


def test_a_pick_raises_the_picked_behavior_in_that_situation_and_leaves_the_others_alone(bingo, built_in):
    state, before = mixed_state(bingo, built_in)
    least = min((b for b, p in before.items() if p > 0), key=before.get)
    after, _ = learn(bingo, built_in, VerdictRecord(state, max(before, key=before.get), VerdictKind.PICK, least,
                                                     before))
    assert after.distribution(state)[least] > before[least]
    assert after.support(state) == built_in.support(state) + 1


def test_a_let_go_endorses_the_draw_there(bingo, built_in):
    state, before = mixed_state(bingo, built_in)
    drawn = min((b for b, p in before.items() if p > 0), key=before.get)
    after, _ = learn(bingo, built_in, VerdictRecord(state, drawn, VerdictKind.LET_GO, None, before))
    assert after.distribution(state)[drawn] > before[drawn]


def test_a_rejection_lowers_the_rejected_behaviors_probability_there(bingo, built_in):
    state, before = mixed_state(bingo, built_in)
    rejected = max(before, key=before.get)
    after, _ = learn(bingo, built_in, *[VerdictRecord(state, rejected, VerdictKind.SKIP, None, before)] * 2)
    assert after.distribution(state)[rejected] < before[rejected]
    assert after.support(state) == built_in.support(state), "a rejection does not say what to do"


def test_without_verdicts_a_fit_is_the_plain_policy(bingo, built_in):
    state, before = mixed_state(bingo, built_in)
    unanswered = VerdictRecord(state, bingo.safe_behavior(state), VerdictKind.UNANSWERED, None, before)
    after, _ = learn(bingo, built_in, unanswered)
    assert after.distribution(state) == before


def test_the_store_keeps_the_verdicts_and_which_went_into_which_policy(bingo, built_in, tmp_path):
    state, before = mixed_state(bingo, built_in)
    drawn = max(before, key=before.get)
    with DemonstrationStore(tmp_path / "store.db") as store:
        learn(bingo, built_in, VerdictRecord(state, drawn, VerdictKind.LET_GO, None, before, caregiver="Ann"),
              store=store)
        kept = store.verdicts("bingo", basis="built-in")
        refits = store.refits("bingo", game="g1")
    assert [(v.drawn, v.kind, v.caregiver) for v in kept] == [(drawn, VerdictKind.LET_GO, "Ann")]
    assert refits and refits[-1][2:] == (1, kept[0].id)


def test_a_next_game_starts_from_what_the_earlier_games_verdicts_taught(bingo, built_in):
    from tangy_bt.learning.online import resumed

    state, before = mixed_state(bingo, built_in)
    rejected = max(before, key=before.get)
    earlier = [VerdictRecord(state, rejected, VerdictKind.SKIP, None, before)] * 2
    assert resumed(bingo, built_in, []) is built_in
    assert resumed(bingo, built_in, earlier).distribution(state)[rejected] < before[rejected]


def test_the_history_says_per_situation_what_was_said_and_how_the_choices_changed(bingo, built_in, tmp_path):
    from tangy_bt.learning.verdict_history import game_lines, situations

    state, before = mixed_state(bingo, built_in)
    rejected = max(before, key=before.get)
    first = VerdictRecord(state, rejected, VerdictKind.SKIP, None, before)
    with DemonstrationStore(tmp_path / "store.db") as store:
        got = []
        learner = OnlineLearner(bingo, built_in, lambda p, refit: got.append(p), store=store, game="g1")
        learner.add(first)
        learner.wait_idle()
        learned = got[-1].distribution(state)
        learner.add(VerdictRecord(state, rejected, VerdictKind.LET_GO, None, learned))
        learner.add(VerdictRecord(state, "greet", VerdictKind.PICK, "greet", learned, untaught=True))
        learner.close()
        kept = store.verdicts("bingo")
    [history] = situations(kept, bingo.schema.key)
    assert history.verdicts == {VerdictKind.SKIP: 1, VerdictKind.LET_GO: 1, VerdictKind.PICK: 1}
    behavior, then, now = next(c for c in history.changes(at_least=0.0) if c[0] == rejected)
    assert then == before[rejected] and now < then
    assert game_lines(kept) == [("g1", "asked 3 times, 1 let go, 1 skipped, 0 replaced, 1 untaught answered")]


def test_answered_counts_the_verdicts_about_one_draw_in_one_situation(bingo, built_in):
    state, before = mixed_state(bingo, built_in)
    other = dict(state, robot_location="front" if state["robot_location"] != "front" else "at_user")
    _, learner = learn(bingo, built_in, VerdictRecord(state, "encourage", VerdictKind.SKIP, None, before),
                       VerdictRecord(state, "call_number", VerdictKind.PICK, "encourage", before),
                       VerdictRecord(state, "encourage", VerdictKind.LET_GO, None, before),
                       VerdictRecord(state, "encourage", VerdictKind.UNANSWERED, None, before, untaught=True),
                       VerdictRecord(other, "encourage", VerdictKind.SKIP, None, before))
    assert learner.answered(state, "encourage") == 3  # skipped, picked, let go; the untaught fallback is not
    assert learner.answered(state, "call_number") == 1 and learner.answered(other, "encourage") == 1


@pytest.fixture(scope="module")
def thin(bingo):
    """The built-in demonstrations with each (situation, behavior) shown once: a forest that
    generalises more, as one taught game's does."""
    once = [(dict(zip(bingo.schema.feature_names, key)), behavior, 1)
            for (key, behavior) in bingo.default_demonstrations().counts]
    return train(Demonstrations.from_pairs(bingo.schema, once), seed=0)


def leaked(bingo, policy):
    """A taught situation, and the behavior the forest gives most probability there though nobody
    demonstrated it there (its leaves are shared with neighbouring situations)."""
    taught = policy.demonstrations_.by_state()
    found = [(p, state, b) for state in bingo.schema.all_states() if policy.support(state)
             for b, p in policy.distribution(state).items() if p > 0 and not taught[bingo.schema.key(state)].get(b)]
    _, state, stray = max(found, key=lambda found: found[0])
    return state, policy.distribution(state), stray


def test_a_behavior_stopped_where_nobody_ever_taught_or_let_it_go_is_vetoed_there(bingo, thin):
    """Before the veto, one skip left a stray 35 % at 10 %: proposed again, stopped again."""
    state, before, stray = leaked(bingo, thin)
    assert before[stray] > 0.3
    after, _ = learn(bingo, thin, VerdictRecord(state, stray, VerdictKind.SKIP, None, before))
    assert after.distribution(state)[stray] == 0.0
    assert sum(after.distribution(state).values()) == pytest.approx(1.0)
    neighbour = next(s for s in bingo.schema.all_states() if s != state and thin.distribution(s)[stray] > 0.2)
    assert after.distribution(neighbour)[stray] > 0, "only in the situation where she stopped it"
    instead = max((b for b in before if b != stray), key=before.get)
    replaced, _ = learn(bingo, thin, VerdictRecord(state, stray, VerdictKind.PICK, instead, before))
    assert replaced.distribution(state)[stray] == 0.0, "replacing it stops it too"


def test_no_veto_where_the_behavior_was_demonstrated_or_let_go(bingo, thin):
    state, before, stray = leaked(bingo, thin)
    demonstrated = max((b for b in before if b != stray), key=before.get)
    after, _ = learn(bingo, thin, VerdictRecord(state, demonstrated, VerdictKind.SKIP, None, before),
                     VerdictRecord(state, stray, VerdictKind.LET_GO, None, before),
                     VerdictRecord(state, stray, VerdictKind.SKIP, None, before))
    assert 0 < after.distribution(state)[demonstrated] < before[demonstrated]
    assert after.distribution(state)[stray] > 0, "a caregiver let it go there once"
