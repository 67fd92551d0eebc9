"""The System Usability Scale (Brooke 1996), scored the standard way, with the adjective and
grade bands researchers report beside it.

Odd items are positive (score − 1), even items negative (5 − score); the sum × 2.5 gives 0–100.
Adjectives: Bangor, Kortum & Miller (2009) give the mean SUS for each adjective; a score takes
the adjective whose band it falls in, the bands cut halfway between neighbouring means (the
paper's mean of 58 is "OK"). Grades: the Sauro–Lewis curved grading scale (Sauro & Lewis,
*Quantifying the User Experience*, 2nd ed., 2016, Table 8.5).
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tangy_bt.study.tables import PARTICIPANT, read_table

ITEMS = tuple(f"q{i}" for i in range(1, 11))
#: Bangor et al. (2009), Table 3: the mean SUS score of each adjective rating.
ADJECTIVE_MEANS = (("Worst imaginable", 12.5), ("Awful", 20.3), ("Poor", 35.7), ("OK", 50.9),
                   ("Good", 71.4), ("Excellent", 85.5), ("Best imaginable", 90.9))
#: Sauro & Lewis's curved grading scale: the lowest score of each grade.
GRADES = (("A+", 84.1), ("A", 80.8), ("A-", 78.9), ("B+", 77.2), ("B", 74.1), ("B-", 72.6), ("C+", 71.1),
          ("C", 65.0), ("C-", 62.7), ("D", 51.7), ("F", 0.0))


def adjective(sus: float) -> str:
    name = ADJECTIVE_MEANS[0][0]
    for (_, low), (upper_name, high) in zip(ADJECTIVE_MEANS, ADJECTIVE_MEANS[1:]):
        if sus >= (low + high) / 2:
            name = upper_name
    return name


def grade(sus: float) -> str:
    return next(letter for letter, low in GRADES if sus >= low)


@dataclass(frozen=True)
class SusScore:
    participant: str
    answers: dict[str, int]
    score: float

    def to_json(self) -> dict[str, Any]:
        return {"participant": self.participant, "score": self.score, "adjective": adjective(self.score),
                "grade": grade(self.score), "answers": self.answers}


def score(participant: str, answers: dict[str, int]) -> SusScore:
    total = sum(answers[q] - 1 if i % 2 == 0 else 5 - answers[q] for i, q in enumerate(ITEMS))
    return SusScore(participant, dict(answers), total * 2.5)


def read(path: Path) -> list[SusScore]:
    table = read_table(path, [PARTICIPANT, *ITEMS])
    return [score(table.participant(row), {q: int(table.number(row, q, 1, 5)) for q in ITEMS})
            for row in table.rows]


def summary(scores: list[SusScore], *, sd: str = "population") -> dict[str, Any]:
    values = [s.score for s in scores]
    spread = statistics.pstdev if sd == "population" else statistics.stdev
    centre = statistics.fmean(values)
    return {"participants": [s.to_json() for s in scores], "mean": centre, "median": statistics.median(values),
            "sd": spread(values) if len(values) > 1 else 0.0, "sd_kind": sd, "min": min(values), "max": max(values),
            "adjective": adjective(centre), "grade": grade(centre)}
