"""Pearson and Spearman correlation between two per-participant measures (scipy.stats), each
named as ``FILE:MEASURE``: a column of any CSV with a ``participant`` column, or a score the
toolkit computes from a questionnaire file (``tlx.csv:overall``, ``sus.csv:sus``)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tangy_bt.study import sus, tlx
from tangy_bt.study.tables import PARTICIPANT, StudyError, read_table


@dataclass(frozen=True)
class Correlation:
    x: str
    y: str
    n: int
    participants: list[str]
    pearson_r: float
    pearson_p: float
    spearman_rho: float
    spearman_p: float

    def to_json(self) -> dict[str, Any]:
        return self.__dict__.copy()


def measure(spec: str) -> dict[str, float]:
    """Per participant, the measure ``FILE:NAME`` names."""
    path_text, sep, name = spec.rpartition(":")
    if not sep or not path_text or not name:
        raise StudyError(f"name a measure as FILE:COLUMN (e.g. tlx.csv:overall), not {spec!r}")
    path = Path(path_text)
    table = read_table(path)
    if name == "overall" and "overall" not in table.columns and f"{tlx.SUBSCALES[0]}_tally" in table.columns:
        return {s.participant: s.overall for s in tlx.read(path)}
    if name == "sus" and "sus" not in table.columns and "q10" in table.columns:
        return {s.participant: s.score for s in sus.read(path)}
    if name not in table.columns:
        others = ", ".join(c for c in table.columns if c != PARTICIPANT)
        raise StudyError(f"{path}, line 1: no column {name!r}; columns: {others}")
    return {table.participant(row): float(table.number(row, name, -math.inf, math.inf, whole=False))
            for row in table.rows}


def correlate(x_spec: str, y_spec: str) -> Correlation:
    from scipy import stats  # scikit-learn's own dependency

    x, y = measure(x_spec), measure(y_spec)
    both = [p for p in x if p in y]
    if len(both) < 3:
        raise StudyError(f"{x_spec} and {y_spec} share {len(both)} participants; a correlation needs at least 3")
    xs, ys = [x[p] for p in both], [y[p] for p in both]
    if len(set(xs)) == 1 or len(set(ys)) == 1:
        raise StudyError("one of the measures is the same for everyone: there is nothing to correlate")
    pearson = stats.pearsonr(xs, ys)
    spearman = stats.spearmanr(xs, ys)
    return Correlation(x_spec, y_spec, len(both), both, float(pearson.statistic), float(pearson.pvalue),
                       float(spearman.statistic), float(spearman.pvalue))
