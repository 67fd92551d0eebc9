"""A supervised game end to end: what each autonomy setting asks, and the policy learning in play."""

from __future__ import annotations

from tangy_bt.review import Verdict
from tangy_bt.runtime.autonomy import Autonomy
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.runtime.supervised import SupervisedGame


def behaviors(session):
    return [(e["t"], e["name"]) for e in session.events.of_type("behavior")]


class Recorded(SupervisedGame):
    """Answers every proposal with the first of ``script`` (then lets it go), recording each review."""

    def __init__(self, *args, script=(), **kwargs):
        super().__init__(*args, **kwargs)
        self.answers, self.script = [], list(script)

    def review(self, decision):
        proposal = self.supervisor.proposal if self.supervisor else None
        if proposal is not None and self.script:
            self.script.pop(0)(self.supervisor)
        answer = super().review(decision)
        self.answers.append(answer)
        return answer


def play(bingo, registry, policy, supervised, **settings):
    with Session(bingo, policy, registry, SessionSettings(seed=3, **settings), review=supervised.review) as session:
        supervised.attach(session)
        session.run()
    supervised.close()
    return session


def test_dont_ask_never_waits_a_game_plays_as_an_unsupervised_one(bingo, registry, table3_policy):
    supervised = Recorded(bingo, "Ann", autonomy=Autonomy.DONT_ASK)
    watched = play(bingo, registry, table3_policy, supervised, min_support=0)
    with Session(bingo, table3_policy, registry, SessionSettings(seed=3, min_support=0)) as alone:
        alone.run()
    assert Verdict.WAIT not in supervised.answers and supervised.supervisor.tally["asked"] == 0
    assert behaviors(watched) == behaviors(alone)
    [tally] = watched.events.of_type("supervised")  # the record's (and sessions show's) last line
    assert tally["went_ahead"] == tally["decisions"] > 0 and tally["autonomy"] == "dont-ask"


def test_an_untaught_situation_is_asked_about_even_in_dont_ask_and_unanswered_falls_back(bingo, registry,
                                                                                         table3_policy):
    supervised = Recorded(bingo, "Ann", autonomy=Autonomy.DONT_ASK, untaught_seconds=20.0)
    session = play(bingo, registry, table3_policy, supervised, min_support=10_000, max_minutes=3)
    first = session.events.of_type("behavior")[0]
    assert first["source"] == "safe_behavior" and first["t"] >= 20.0, "it waited the timeout for an answer"
    assert supervised.supervisor.tally["unanswered"] >= 1 and supervised.supervisor.tally["asked"] >= 1


def test_verdicts_in_a_game_are_swapped_in_between_behaviors(bingo, registry, table3_policy):
    def let_go_once_learned(supervisor):
        supervised.learner.wait_idle()  # a caregiver slow to answer: the refit of the first verdicts is done
        supervisor.let_go()

    supervised = Recorded(bingo, "Ann", autonomy=Autonomy.ASK_ALL, countdown=1.0,
                          script=[lambda s: s.let_go()] * 3 + [let_go_once_learned] * 2)
    session = play(bingo, registry, table3_policy, supervised, min_support=0, max_minutes=20)
    assert supervised.learner.refits >= 1 and supervised.learner.error is None
    assert session.policy is not table3_policy, "a refit was swapped into the game"
    assert supervised.learner.in_play >= 1
