"""One supervised game's wiring, the same for the app and the command line: the caregiver's
:class:`Supervisor` in front of the tree, and the :class:`OnlineLearner` behind it, whose
refits the session swaps in between behaviors."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from tangy_bt.activity import Activity
from tangy_bt.learning.decision import Decision
from tangy_bt.learning.online import BUILT_IN, OnlineLearner, Submit, resumed
from tangy_bt.learning.policy import ActivityPolicy
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.learning.verdicts import VerdictRecord
from tangy_bt.learning.writer import DemonstrationWriter
from tangy_bt.review import Answer, Instead, Verdict
from tangy_bt.runtime.autonomy import Autonomy
from tangy_bt.runtime.session import Session
from tangy_bt.runtime.supervision import COUNTDOWN_SECONDS, UNTAUGHT_SECONDS, Reviewed, Supervisor
from tangy_bt.study.measures import SUPERVISING  # picks while supervising: not teaching time


class SupervisedGame:
    """Give :meth:`review` to the :class:`Session`, then :meth:`attach` the session.

    ``store``: where picks, verdicts and refits are kept, and where earlier verdicts of the same
    ``basis`` come from (None: learning in memory only); ``submit``: where refits run (the
    app's process pool, the prompt's :func:`~tangy_bt.learning.online.refit_pool`; None: the
    learner's own thread). ``supervising`` False: nobody supervises, but a caregiver at the
    page answers the untaught questions (``autonomy`` is then *don't ask*); its picks are in
    the event log, and no supervision tally is.
    """

    def __init__(self, activity: Activity, caregiver: str, *, autonomy: Autonomy = Autonomy.ASK_ALL,
                 store: DemonstrationStore | None = None, basis: str = BUILT_IN, game: str = "",
                 submit: Submit | None = None, countdown: float = COUNTDOWN_SECONDS,
                 untaught_seconds: float = UNTAUGHT_SECONDS,
                 on_pick: Callable[[Mapping[str, str], str], None] | None = None, supervising: bool = True) -> None:
        self.activity, self.caregiver, self.autonomy = activity, caregiver, autonomy
        self.supervising = supervising
        self.store, self.basis, self.game, self.submit = store, basis, game, submit
        self.countdown, self.untaught_seconds = countdown, untaught_seconds
        self._on_pick = on_pick
        self.session: Session | None = None
        self.supervisor: Supervisor | None = None
        self.learner: OnlineLearner | None = None

    def starting_policy(self, policy: Any) -> Any:
        """``policy`` refitted with the earlier games' verdicts of the same basis from the store
        (a fit: call it before the game starts, off any page's event loop)."""
        if self.store is None or not isinstance(policy, ActivityPolicy):
            return policy
        return resumed(self.activity, policy, self.store.verdicts(self.activity.name, basis=self.basis))

    def review(self, decision: Decision) -> Answer:
        """The tree's review (before :meth:`attach`, nothing is asked)."""
        return self.supervisor.review(decision) if self.supervisor is not None else Verdict.GO

    def attach(self, session: Session) -> Supervisor:
        self.session = session
        if isinstance(session.policy, ActivityPolicy):  # a policy trained before created behaviors: no refits
            prior = self.store.verdicts(self.activity.name, basis=self.basis) if self.store is not None else []
            self.learner = OnlineLearner(self.activity, session.policy, self._refitted, basis=self.basis,
                                         game=self.game, store=self.store, prior=prior, submit=self.submit)
        self.supervisor = Supervisor(session.clock, self._picked, countdown=self.countdown,
                                     untaught_seconds=self.untaught_seconds, autonomy=self.autonomy,
                                     evidence=self.learner, on_verdict=self._heard)
        return self.supervisor

    def _refitted(self, policy: ActivityPolicy, refit_id: int) -> None:
        assert self.session is not None and self.learner is not None
        learner = self.learner
        self.session.use_policy(policy, then=lambda: learner.swapped(refit_id))

    def _picked(self, state: Mapping[str, str], behavior: str) -> None:
        if self._on_pick is not None:
            self._on_pick(state, behavior)
        elif self.store is not None and self.session is not None:  # stamped on the game's clock, as teaching is
            DemonstrationWriter(self.store, self.activity.schema, teacher=self.caregiver, session=SUPERVISING)(
                state, behavior, self.session.clock.now())

    def _heard(self, reviewed: Reviewed) -> None:
        """Skips and picks go into the event log (a let-go is the behavior that follows); every
        verdict goes to the learner."""
        session, decision, answer = self.session, reviewed.decision, reviewed.answer
        if session is not None and answer is not Verdict.GO:
            fields = ({"verdict": "pick", "picked": answer.behavior} if isinstance(answer, Instead)
                      else {"verdict": "skip"})
            session.events.emit(session.clock.now(), "supervision", drawn=decision.behavior,
                                caregiver=self.caregiver, **fields)
        if self.learner is not None:
            self.learner.add(VerdictRecord(
                dict(decision.state), decision.behavior, reviewed.kind,
                answer.behavior if isinstance(answer, Instead) else None,
                dict(decision.distribution or {}), decision.redraws, self.caregiver,
                untaught=reviewed.proposal.untaught))


    def close(self) -> None:
        """Keep every verdict given, end the learner, and log the game's tally (its record and
        ``tangy sessions show`` end with "asked 31 times, 24 let go, 5 skipped, 2 replaced")."""
        if self.learner is not None:
            self.learner.close()
        supervisor = self.supervisor
        if self.session is not None and supervisor is not None and self.supervising:
            self.session.events.emit(self.session.clock.now(), "supervised", caregiver=self.caregiver,
                                     autonomy=self.autonomy.value, **dict(supervisor.tally))
