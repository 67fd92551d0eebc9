"""What a robot learned while supervised, from the verdicts a store keeps: per situation, the
verdicts given there and how its choices there changed; per game, its tally line."""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from tangy_bt.learning.verdicts import VerdictKind, VerdictRecord, tally_key
from tangy_bt.review import summary_line


@dataclass(frozen=True)
class SituationHistory:
    state: dict[str, str]
    verdicts: Counter[VerdictKind]
    #: The robot's distribution there when the first verdict was given, and at the last one.
    first: Mapping[str, float]
    last: Mapping[str, float]

    def changes(self, at_least: float = 0.01) -> list[tuple[str, float, float]]:
        """(behavior, then, now) for every behavior whose probability moved, biggest move first."""
        moved = [(b, self.first.get(b, 0.0), self.last.get(b, 0.0)) for b in {*self.first, *self.last}]
        return sorted((m for m in moved if abs(m[2] - m[1]) >= at_least), key=lambda m: -abs(m[2] - m[1]))


def situations(verdicts: Iterable[VerdictRecord],
               key: Callable[[Mapping[str, str]], tuple[str, ...]]) -> list[SituationHistory]:
    """Every situation verdicts were given in, most verdicts first."""
    grouped: dict[tuple[str, ...], list[VerdictRecord]] = {}
    for verdict in verdicts:
        grouped.setdefault(key(verdict.state), []).append(verdict)
    found = [SituationHistory(given[0].state, Counter(v.kind for v in given), given[0].probabilities,
                              given[-1].probabilities) for given in grouped.values()]
    return sorted(found, key=lambda s: -sum(s.verdicts.values()))


def tally(verdicts: Sequence[VerdictRecord]) -> Counter[str]:
    """A game's tally from its stored verdicts, as the supervisor counted it live."""
    counted: Counter[str] = Counter(asked=len(verdicts))
    counted.update(tally_key(v.kind, v.untaught) for v in verdicts)
    return counted


def game_lines(verdicts: Iterable[VerdictRecord]) -> list[tuple[str, str]]:
    """(game, "asked 31 times, 24 let go, 5 skipped, 2 replaced") for each game, oldest first."""
    by_game: dict[str, list[VerdictRecord]] = {}
    for verdict in verdicts:
        by_game.setdefault(verdict.game, []).append(verdict)
    return [(game, summary_line(tally(given))) for game, given in by_game.items()]
