"""How close the learned policy comes to a known teacher as the teacher demonstrates more games.

A scripted teacher (plugins/activities/bingo/data/scripted_teacher.json) demonstrates N games;
a forest is trained on them; in every world state reached in 20 evaluation games played by the
same teacher, the total-variation distance between the teacher's and the learned distribution
is measured. Prints the mean over states and the mean weighted by how often each state came up.

Run: python bench/teaching_convergence.py
"""

from __future__ import annotations

import tempfile
import time
from collections import Counter
from importlib import resources
from pathlib import Path

from tangy_bt.learning.policy import train
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.teaching.coverage import total_variation
from tangy_bt.teaching.scripted import demonstrate_games
from tangy_bt.teaching.teacher_model import TeacherModel

GAMES = (1, 2, 5, 10, 20)
EVALUATION_GAMES = 20


def main() -> None:
    registry = load_plugins()
    bingo = registry.activity("bingo")
    model = TeacherModel.load(resources.files("tangy_plugins.activities.bingo") / "data" / "scripted_teacher.json",
                              bingo.schema)
    visits: Counter[tuple[str, ...]] = Counter()
    for index in range(EVALUATION_GAMES):
        session = Session(bingo, None, registry, SessionSettings(seed=10_000 + index), draw_from=model)
        session.run()
        visits.update(bingo.schema.key(e["state"]) for e in session.events.of_type("behavior"))
    states = [dict(zip(bingo.schema.feature_names, key)) for key in visits]
    total = sum(visits.values())
    print(f"evaluation: {len(states)} reachable states, {total} decisions in {EVALUATION_GAMES} teacher games")
    print(f"{'games':>5} {'pairs':>6} {'states taught':>13} {'mean TV':>8} {'weighted TV':>11} {'train s':>8}")
    with tempfile.TemporaryDirectory() as folder:
        for n in GAMES:
            with DemonstrationStore(Path(folder) / f"n{n}.db") as store:
                demonstrate_games(bingo, registry, store, model, games=n, seed=1)
                demos = store.demonstrations(bingo.schema)
            start = time.perf_counter()
            policy = train(demos, seed=0)
            seconds = time.perf_counter() - start
            distances = [total_variation(model.distribution(s), policy.distribution(s)) for s in states]
            weighted = sum(d * visits[bingo.schema.key(s)] for d, s in zip(distances, states)) / total
            taught = sum(1 for s in states if policy.support(s) > 0)
            print(f"{n:>5} {len(demos):>6} {taught:>6}/{len(states):<6} {sum(distances) / len(distances):>8.3f} "
                  f"{weighted:>11.3f} {seconds:>8.2f}")


if __name__ == "__main__":
    main()
