"""Progressive autonomy: does a supervised robot ask less as it learns, and learn the right thing?

A scripted supervisor with a known policy (Bingo's teacher model, as ``tangy teach --auto``
uses) supervises 10 consecutive seeded games in *ask when unsure*, twice: starting from the
built-in demonstrations, and from a store holding 1 game taught by the same teacher. Its
verdicts: an untaught question is answered with a behavior drawn from the teacher; a proposal
is let go with probability p / p_max, where p is the teacher's probability of it there and
p_max that of the teacher's likeliest behavior there (its usual choice always goes; one half as
likely, half the time; one it never does, never); any other is skipped or replaced (half each,
seeded) by a behavior drawn from the teacher. A probabilistic teacher who let go everything she
would ever do (p > 0), as this supervisor did before, never tells the robot how often: her
verdicts could not correct a policy that jokes 40 % of the time where she jokes 5 %, and the
distance to her stayed above the noise for 2 of 5 seeds. Verdicts refit the policy
in the learner's thread as in ``tangy run --supervise``; the next game starts from everything
taught so far (as a facility's next supervised game does).

Per game: decisions, proposals shown (draws asked about), accepted, skipped, replaced, the
intervention rate ((skipped + replaced) / proposals; and per 100 decisions, since asking when
unsure keeps the contested draws for the caregiver, which raises the rate per proposal), the
untaught questions (asked apart: answering one teaches, it does not correct a draw), whether
the game reached its goal, and the total variation between the policy (after the game) and
the supervisor over the states that game visited, weighted by visits. The sampling noise is
the same distance for a forest trained on 10 games demonstrated by the teacher itself.

Then wall-clock games (60 s, ask about everything, every proposal answered at once, so refits
keep coming) measure whether learning and swapping policies drop or delay a tick: how late
each tick starts after the one before, with and without a refit in flight, and how long the
ticks were in which a new policy was swapped in; once with refits in a worker process (as the
app and ``tangy run --supervise`` do) and once in a thread, for comparison.

Run: python bench/supervision.py   (about 4 minutes on 2 shared cores; not run in CI)
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np

from tangy_bt.learning.online import BUILT_IN, refit_pool
from tangy_bt.learning.policy import train
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.autonomy import Autonomy
from tangy_bt.runtime.session import REALTIME_TICK_MS, Session, SessionSettings, default_policy
from tangy_bt.runtime.supervised import SupervisedGame
from tangy_bt.teaching.coverage import total_variation
from tangy_bt.teaching.scripted import demonstrate_games
from tangy_bt.teaching.teacher_model import TeacherModel

GAMES = 10
SEED = 7
#: Seeds the start from 1 taught game is also run from (summary lines only).
OTHER_SEEDS = (1, 2, 3, 4)
WALL_SECONDS = 60.0

SPARC_NOTES = """\
SPARC (Senft et al., Science Robotics 2019), supervised condition: 25 children; per child about
17 proposals accepted, 42 refused and 26 actions the teacher started, so about 29 % of proposals
accepted. Comparable: the shape of the measure (proposals shown, accepted, refused; a supervisor
stepping in less as the robot learns). Not comparable: there a human teacher supervised a
tutoring robot with one child, over one session per child, and refusals include proposals the
teacher let time out; here a scripted supervisor with a known stochastic policy supervises a
group game and lets a proposal go in proportion to how plausible it is for it (a human's
reasons to refuse are not modelled), the robot asks only when unsure (SPARC's robot proposed
every action), and
"replaced" (a pick instead of the draw) stands for SPARC's teacher-started actions."""


class Scripted(SupervisedGame):
    """A supervised game answered by the teacher model, the tick after each proposal appears."""

    def __init__(self, *args, model: TeacherModel, rng: np.random.Generator, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.model, self.rng = model, rng

    def review(self, decision):
        supervisor = self.supervisor
        proposal = supervisor.proposal if supervisor is not None else None
        if proposal is not None:
            teacher = self.model.distribution(proposal.state)
            wanted = self.rng.choice(list(teacher), p=list(teacher.values()))
            plausible = teacher.get(proposal.behavior, 0) / max(teacher.values())
            if not proposal.untaught and self.rng.random() < plausible:
                supervisor.let_go()
            elif proposal.untaught or self.rng.random() < 0.5 or not supervisor.skip():
                supervisor.pick(str(wanted))
        return super().review(decision)


def weighted_tv(model, policy, visits: Counter, schema) -> float:
    total = sum(visits.values())
    states = {key: dict(zip(schema.feature_names, key)) for key in visits}
    return sum(total_variation(model.distribution(s), policy.distribution(s)) * visits[k]
               for k, s in states.items()) / total


def supervise_games(bingo, registry, model, start, store, basis, label, noise_policy, seed: int = SEED) -> list[dict]:
    rows, policy = [], start
    for game in range(1, GAMES + 1):
        supervised = Scripted(bingo, "scripted", autonomy=Autonomy.ASK_WHEN_UNSURE, store=store, basis=basis,
                              game=f"{label}-{game}", model=model, rng=np.random.default_rng(seed * 1000 + game))
        policy = supervised.starting_policy(start)
        settings = SessionSettings(seed=seed * 100 + game)
        with Session(bingo, policy, registry, settings, review=supervised.review) as session:
            supervisor = supervised.attach(session)
            succeeded = session.run()
            visits = Counter(bingo.schema.key(e["state"]) for e in session.events.of_type("behavior"))
        supervised.close()
        after = supervised.starting_policy(start)  # everything taught so far, as the next game starts
        tally = supervisor.tally
        shown = tally["asked"] - tally["untaught"]  # draws proposed; untaught questions are counted apart
        rows.append({"game": game, "decisions": tally["decisions"], "shown": shown, "untaught": tally["untaught"],
                     "accepted": tally["let_go"],
                     "skipped": tally["skipped"], "replaced": tally["replaced"],
                     "rate": (tally["skipped"] + tally["replaced"]) / shown if shown else 0.0,
                     "tv": weighted_tv(model, after, visits, bingo.schema),
                     "noise": weighted_tv(model, noise_policy, visits, bingo.schema), "goal": succeeded})
    return rows


def print_table(title: str, rows: list[dict]) -> None:
    print(f"\n{title}")
    print("| game | decisions | proposals shown | accepted | skipped | replaced | intervention rate "
          "| per 100 decisions | untaught asked | TV to supervisor | sampling noise | goal |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['game']} | {r['decisions']} | {r['shown']} | {r['accepted']} | {r['skipped']} | {r['replaced']} "
              f"| {r['rate']:.0%} | {100 * (r['skipped'] + r['replaced']) / max(1, r['decisions']):.1f} "
              f"| {r['untaught']} | {r['tv']:.3f} | {r['noise']:.3f} "
              f"| {'yes' if r['goal'] else 'NO'} |")
    print(summary(rows))


def summary(rows: list[dict]) -> str:
    """The goals, met or not, in one line."""
    first, last = rows[0], rows[-1]
    fall = 1 - last["shown"] / first["shown"] if first["shown"] else 0.0
    early = sum(r["skipped"] + r["replaced"] for r in rows[:3]) / max(1, sum(r["shown"] for r in rows[:3]))
    late = sum(r["skipped"] + r["replaced"] for r in rows[-3:]) / max(1, sum(r["shown"] for r in rows[-3:]))
    verdict = ("n/a: nothing to ask about in game 1" if not first["shown"] else "met" if fall >= 0.6 else "NOT met")
    return (f"proposals game 1 -> {GAMES}: {first['shown']} -> {last['shown']} ({fall:.0%} fewer; goal >= 60 %: "
            f"{verdict}); intervention rate games 1-3 {early:.0%}, games 8-10 {late:.0%} "
            f"({'falls' if late < early else 'does NOT fall'}); TV at game {GAMES} {last['tv']:.3f} vs noise + 0.03 = "
            f"{last['noise'] + 0.03:.3f} ({'met' if last['tv'] <= last['noise'] + 0.03 else 'NOT met'}); every game "
            f"reached its goal: {'yes' if all(r['goal'] for r in rows) else 'NO'}")


class TimedSession(Session):
    """Records when each tick starts and ends (wall clock), and in which tick a policy was swapped in."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.starts: list[float] = []
        self.lengths: list[float] = []
        self.refitting: list[bool] = []
        self.swapped_in: set[int] = set()
        self.learner = None

    def _before_tick(self, tree) -> None:
        self.starts.append(time.perf_counter())
        busy = self.learner is not None and self.learner._queue.unfinished_tasks > 0
        self.refitting.append(busy)
        super()._before_tick(tree)

    def _end_tick(self, tree) -> None:
        super()._end_tick(tree)
        self.lengths.append(time.perf_counter() - self.starts[-1])

    def use_policy(self, policy, then=None) -> None:
        def mark() -> None:
            self.swapped_in.add(len(self.starts) - 1)
            if then is not None:
                then()
        super().use_policy(policy, then=mark)


def wall_clock_swaps(bingo, registry, model, where: str, submit) -> None:
    supervised = Scripted(bingo, "scripted", autonomy=Autonomy.ASK_ALL, model=model, rng=np.random.default_rng(SEED),
                          submit=submit)
    settings = SessionSettings(seed=SEED, realtime=True, max_minutes=WALL_SECONDS / 60)
    with TimedSession(bingo, default_policy(bingo), registry, settings, review=supervised.review) as session:
        supervised.attach(session)
        session.learner = supervised.learner
        session.run()
    supervised.close()
    period = REALTIME_TICK_MS / 1000
    gaps = np.diff(session.starts)
    late_ms = np.maximum(0.0, gaps - period) * 1000  # beyond the period: how late the next tick started
    busy = np.array(session.refitting[1:])

    def describe(values: np.ndarray) -> str:
        if not len(values):
            return "none"
        return f"{len(values)} ticks, late p50 {np.median(values):.1f} ms, p99 {np.percentile(values, 99):.1f} ms, " \
               f"worst {values.max():.1f} ms"

    swaps = sorted(session.swapped_in)
    swap_lengths = [session.lengths[i] * 1000 for i in swaps if i < len(session.lengths)]
    expected = int(session.clock.now() / period) if hasattr(session.clock, "now") else len(session.starts)
    print(f"\nwall clock, refits {where}: {WALL_SECONDS:.0f} s, a tick every {period * 1000:.0f} ms, "
          f"{supervised.learner.refits} refits, {len(swaps)} swapped in between ticks")
    print(f"- ticks: {len(session.starts)} run for {expected} periods of game time")
    print(f"- while a refit ran: {describe(late_ms[busy])}")
    print(f"- while none ran:    {describe(late_ms[~busy])}")
    print(f"- the ticks a policy was swapped in after: length p50 "
          f"{statistics.median(swap_lengths) if swap_lengths else 0:.2f} ms, worst "
          f"{max(swap_lengths, default=0):.2f} ms; all ticks: p50 {np.median(session.lengths) * 1000:.2f} ms")


def main() -> None:
    started = time.perf_counter()
    registry = load_plugins()
    bingo = registry.activity("bingo")
    model = TeacherModel.load(bingo.scripted_teacher(), bingo.schema)
    with tempfile.TemporaryDirectory() as folder:
        with DemonstrationStore(Path(folder) / "noise.db") as store:
            demonstrate_games(bingo, registry, store, model, games=GAMES, seed=99)
            noise_policy = train(store.demonstrations(bingo.schema), seed=0)
        with DemonstrationStore(Path(folder) / "built-in.db") as store:
            rows = supervise_games(bingo, registry, model, default_policy(bingo), store, BUILT_IN, "built-in",
                                   noise_policy)
        print_table("From the built-in demonstrations (ask when unsure)", rows)
        with DemonstrationStore(Path(folder) / "one-game.db") as store:
            demonstrate_games(bingo, registry, store, model, games=1, seed=1)
            one_game = train(store.demonstrations(bingo.schema), seed=0)
            rows = supervise_games(bingo, registry, model, one_game, store, "one taught game", "one-game",
                                   noise_policy)
        print_table("From a store with 1 taught game (ask when unsure)", rows)
        print("\nThe same from other seeds (the taught game and the supervised games; a few interventions "
              "among a few proposals move the rate of games 8-10 by tens of percent):")
        for seed in OTHER_SEEDS:
            with DemonstrationStore(Path(folder) / f"one-game-{seed}.db") as store:
                demonstrate_games(bingo, registry, store, model, games=1, seed=seed)
                taught = train(store.demonstrations(bingo.schema), seed=0)
                rows = supervise_games(bingo, registry, model, taught, store, "one taught game", f"one-game-{seed}",
                                       noise_policy, seed=seed)
            print(f"- seed {seed}: {summary(rows)}")
    with refit_pool() as pool:
        pool.submit(int).result()  # the worker started before the game, as the app's pool is
        wall_clock_swaps(bingo, registry, model, "in a worker process (the app, tangy run --supervise)", pool.submit)
    wall_clock_swaps(bingo, registry, model, "in a thread (for comparison)", None)
    print(f"\n{SPARC_NOTES}")
    print(f"\n(ran {time.perf_counter() - started:.0f} s; load average now {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores: late ticks here are mostly the machine's other work)")


if __name__ == "__main__":
    main()
