"""Learning while supervised: every verdict refits the policy in play, off the tree's thread.

A verdict arrives from the tree's thread (the supervisor answers a draw there). It is put in
the learner's memory at once, so asking-when-unsure already sees it at the next draw, and
queued; one worker thread keeps it in the store and refits the forest from the basis'
demonstrations plus every verdict so far. Verdicts that come while a refit runs wait and go
into the next one together (small batches by themselves, never a queue of stale fits). The
fit itself runs where ``submit`` puts it: a process (the app's pool, the command line's
:func:`refit_pool`), since a fit's Python holds the GIL: in a thread the ticks during a refit
started a median 12 ms late, with a process 4 ms (bench/supervision.py); without ``submit``,
in the worker thread (tests). The new policy is handed to
``on_policy``, which swaps it in between behaviors (:meth:`Session.use_policy`): no tick
waits for any of it.
"""

from __future__ import annotations

import logging
import multiprocessing
import queue
import threading
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from typing import TYPE_CHECKING

from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import ActivityPolicy
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.learning.verdicts import Feedback, VerdictKind, VerdictRecord, feedback

if TYPE_CHECKING:
    from tangy_bt.activity import Activity  # the learner only calls its schema and safe behavior

log = logging.getLogger(__name__)
#: The basis of a game played from the built-in demonstrations.
BUILT_IN = "built-in"

Submit = Callable[..., "Future[ActivityPolicy]"]
OnPolicy = Callable[[ActivityPolicy, int], None]


def refit_pool() -> ProcessPoolExecutor:
    """One worker process for refits (spawned: the caller runs threads). A fit's Python holds
    the GIL for tens of milliseconds at a time, which in a thread delays the game's ticks
    (bench/supervision.py measures both); its ``submit`` is a learner's ``submit``."""
    return ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn"))


def refit(base: Demonstrations, given: Feedback, n_estimators: int, seed: int) -> ActivityPolicy:
    """The basis' forest grown again with the verdicts (module level: a worker process runs it)."""
    return ActivityPolicy(base.schema, n_estimators=n_estimators, random_state=seed).fit(base, feedback=given)


def resumed(activity: Activity, policy: ActivityPolicy, earlier: Sequence[VerdictRecord]) -> ActivityPolicy:
    """The policy a supervised game starts from: its basis refitted with the verdicts earlier
    games gave against it (the basis itself when there are none), so a facility's supervised
    games teach one after another."""
    if not earlier:
        return policy
    given = feedback(earlier, activity.schema.key, activity.safe_behavior)
    return refit(policy.demonstrations_, given, policy.n_estimators, policy.random_state)


class OnlineLearner:
    """One supervised game's verdicts, and the refits made from them.

    ``prior``: verdicts given against the same basis in earlier games (they count from the
    start, so a facility's supervised games teach one after another); ``store``: where new
    verdicts and refits are kept (None: only in memory).
    """

    def __init__(self, activity: Activity, policy: ActivityPolicy, on_policy: OnPolicy, *,
                 basis: str = BUILT_IN, game: str = "", store: DemonstrationStore | None = None,
                 prior: Sequence[VerdictRecord] = (), submit: Submit | None = None) -> None:
        self.activity = activity
        self.base: Demonstrations = policy.demonstrations_
        self.n_estimators, self.seed = policy.n_estimators, policy.random_state
        self.on_policy = on_policy
        self.basis, self.game, self.store = basis, game, store
        self.submit = submit
        self._by_state = self.base.by_state()
        self._lock = threading.Lock()
        self._verdicts: list[VerdictRecord] = list(prior)
        self._history: dict[tuple[str, ...], list[VerdictRecord]] = {}
        for verdict in prior:
            self._history.setdefault(activity.schema.key(verdict.state), []).append(verdict)
        #: The refit in play (its store id; 0: the basis itself), set when it is swapped in.
        self.in_play = 0
        self.refits = 0
        #: Why the last refit failed, in words (None: none failed).
        self.error: str | None = None
        self._queue: queue.Queue[VerdictRecord | None] = queue.Queue()
        self._thread = threading.Thread(target=self._work, name="tangy-learner", daemon=True)
        self._thread.start()

    # what asking-when-unsure reads (from the tree's thread) ---------------------------------
    def evidence(self, state: Mapping[str, str]) -> int:
        """Demonstrations and verdicts in exactly this situation."""
        key = self.activity.schema.key(state)
        with self._lock:
            return sum(self._by_state.get(key, Counter()).values()) + len(self._history.get(key, []))

    def recent(self, state: Mapping[str, str], count: int) -> list[VerdictRecord]:
        """The last ``count`` verdicts in this situation, oldest first."""
        with self._lock:
            return list(self._history.get(self.activity.schema.key(state), [])[-count:])

    def confirmed(self, state: Mapping[str, str], behavior: str) -> bool:
        """Whether a caregiver ever let ``behavior`` go, or picked it, in this situation."""
        with self._lock:
            return any(v.picked == behavior or (v.drawn == behavior and v.kind is VerdictKind.LET_GO)
                       for v in self._history.get(self.activity.schema.key(state), []))

    def answered(self, state: Mapping[str, str], behavior: str) -> int:
        """How many verdicts in this situation were about ``behavior``: it was proposed and let
        go, skipped or replaced, or a caregiver picked it (an untaught question's fallback is not
        a proposal of it)."""
        with self._lock:
            return sum(v.picked == behavior or (v.drawn == behavior and not v.untaught)
                       for v in self._history.get(self.activity.schema.key(state), []))

    def verdicts(self) -> list[VerdictRecord]:
        with self._lock:
            return list(self._verdicts)

    # from the tree's thread: never waits ----------------------------------------------------
    def add(self, verdict: VerdictRecord) -> None:
        with self._lock:
            self._history.setdefault(self.activity.schema.key(verdict.state), []).append(verdict)
        self._queue.put(verdict)

    def swapped(self, refit_id: int) -> None:
        """The refit ``refit_id`` is now the policy in play (called where it was swapped in)."""
        self.in_play = refit_id

    # the worker -----------------------------------------------------------------------------
    def _work(self) -> None:
        while True:
            batch = [self._queue.get()]
            while not self._queue.empty():
                batch.append(self._queue.get_nowait())
            try:
                new = [v for v in batch if v is not None]
                if new:
                    self._fit(new)
            except Exception as exc:  # the game goes on with the policy it has; the page or prompt says why
                log.exception("refitting the policy in play failed")
                self.error = f"the policy could not learn from the last verdicts: {exc}"
            finally:
                for _ in batch:
                    self._queue.task_done()
            if None in batch:
                return

    def _fit(self, new: list[VerdictRecord]) -> None:
        schema = self.activity.schema
        if self.store is not None:
            new = [self.store.record_verdict(schema, v, basis=self.basis, game=self.game, policy=self.in_play or None)
                   for v in new]
        with self._lock:
            self._verdicts.extend(new)
            given = feedback(self._verdicts, schema.key, self.activity.safe_behavior)
        if self.submit is not None:
            policy = self.submit(refit, self.base, given, self.n_estimators, self.seed).result()
        else:
            policy = refit(self.base, given, self.n_estimators, self.seed)
        refit_id = self.refits + 1
        if self.store is not None:
            refit_id = self.store.record_refit(schema.activity, basis=self.basis, game=self.game,
                                               verdicts=given.verdicts, last_verdict=given.last_id)
        self.refits += 1
        self.on_policy(policy, refit_id)

    def wait_idle(self) -> None:
        """Until every verdict so far is kept and in a fitted policy (tests, the bench, a game's end)."""
        self._queue.join()

    def close(self) -> None:
        """Finish what was given (every verdict is kept), then end the worker."""
        self._queue.put(None)
        self._thread.join()


def basis_of(policy_file: object, policy: ActivityPolicy) -> str:
    """The policy a game starts from, as verdicts are kept under it: ``built-in``, or the digest
    of the demonstrations a policy file was trained on (the same demonstrations, the same forest)."""
    return BUILT_IN if policy_file is None else f"demonstrations:{policy.demonstrations_.digest()[:16]}"
