"""NASA-TLX (Hart & Staveland 1988), weighted as in the paper's Table 2.

Each participant rates six subscales and, in 15 pairwise comparisons, picks the subscale that
mattered more; a subscale's tally (0–5) over 15 is its weight, and the overall workload is the
weighted mean rating on 0–100. The paper rates on 0–20 (×5 to reach 0–100); ``scale=100``
takes ratings already on 0–100.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tangy_bt.study.tables import PARTICIPANT, StudyError, read_table

SUBSCALES = ("mental", "physical", "temporal", "performance", "effort", "frustration")
COMPARISONS = 15  # every pair of the six subscales
SCALES = (20, 100)


@dataclass(frozen=True)
class TlxScore:
    participant: str
    ratings: dict[str, float]  # on the file's scale
    tallies: dict[str, int]
    weights: dict[str, float]
    overall: float  # 0-100

    def to_json(self) -> dict[str, Any]:
        return {"participant": self.participant, "weights": self.weights, "overall": self.overall,
                "ratings": self.ratings, "tallies": self.tallies}


def score(participant: str, ratings: dict[str, float], tallies: dict[str, int], scale: int = 20) -> TlxScore:
    """One participant's weights and overall workload (unrounded; reports round)."""
    weights = {s: tallies[s] / COMPARISONS for s in SUBSCALES}
    overall = sum(weights[s] * ratings[s] for s in SUBSCALES) * (100 / scale)
    return TlxScore(participant, dict(ratings), dict(tallies), weights, overall)


def read(path: Path, *, scale: int = 20) -> list[TlxScore]:
    if scale not in SCALES:
        raise StudyError(f"the TLX rating scale is 20 (the paper's) or 100, not {scale}")
    columns = [PARTICIPANT, *(f"{s}_rating" for s in SUBSCALES), *(f"{s}_tally" for s in SUBSCALES)]
    table = read_table(path, columns)
    scores = []
    for row in table.rows:
        who = table.participant(row)
        ratings = {s: table.number(row, f"{s}_rating", 0, scale) for s in SUBSCALES}
        tallies = {s: int(table.number(row, f"{s}_tally", 0, 5)) for s in SUBSCALES}
        if sum(tallies.values()) != COMPARISONS:
            raise StudyError(f"{table.where(row)}: the six tallies sum to {sum(tallies.values())}, not {COMPARISONS} "
                             f"(one per pairwise comparison)")
        scores.append(score(who, ratings, tallies, scale))  # type: ignore[arg-type]
    return scores


def summary(scores: list[TlxScore], *, sd: str = "population") -> dict[str, Any]:
    """Every participant, and the mean and standard deviation of each rating and the overall."""
    spread = statistics.pstdev if sd == "population" else statistics.stdev
    rows = {s: [x.ratings[s] for x in scores] for s in SUBSCALES} | {"overall": [x.overall for x in scores]}
    return {
        "participants": [x.to_json() for x in scores],
        "mean": {k: statistics.fmean(v) for k, v in rows.items()},
        "sd": {k: spread(v) if len(v) > 1 else 0.0 for k, v in rows.items()},
        "sd_kind": sd,
    }
