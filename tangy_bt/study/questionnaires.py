"""The questionnaires as the paper gave them (Appendix Parts B and C, Table 4), and where the
app saves each answer sheet: one CSV per questionnaire in ``FACILITY/study/``, in exactly the
columns the scoring commands read, so ``tangy study sus FACILITY/study/sus.csv`` scores it."""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from pathlib import Path

from tangy_bt import csv_cells
from tangy_bt.atomic_files import atomic_writer
from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.study import likert, sus, tlx
from tangy_bt.study.tables import PARTICIPANT, StudyError, read_table

SUS_ITEMS = (
    "I think that I would like to use the robot teaching system frequently to teach the robot to facilitate "
    "new leisure activities with residents.",
    "I found using the robot teaching system too complex.",
    "I thought the robot teaching system was easy to use.",
    "I think that I would need the support of a technical person who is always nearby to be able to use this "
    "robot teaching system.",
    "I found the various functions of the robot teaching system were well integrated.",
    "I thought there was too much inconsistency in the robot teaching system.",
    "I would imagine that most recreational activity program staff would very quickly learn to use the robot "
    "teaching system.",
    "I found the robot teaching system very cumbersome to use.",
    "I felt very confident using the robot teaching system.",
    "I needed to learn a lot of things before I could get going with the robot teaching system.",
)
AGREEMENT = ("Strongly disagree", "Disagree", "Neither agree nor disagree", "Agree", "Strongly agree")
TLX_NAMES = {"mental": "Mental demand", "physical": "Physical demand", "temporal": "Temporal demand",
             "performance": "Performance", "effort": "Effort", "frustration": "Frustration"}
TLX_QUESTIONS = {
    "mental": "How much mental and perceptual activity was required while teaching the robot?",
    "physical": "How much physical activity was required while teaching the robot?",
    "temporal": "How much time pressure did you feel due to the rate or pace of the teaching task?",
    "performance": "How successful were you in accomplishing the goals of the teaching task? (0 good, 20 poor)",
    "effort": "How hard mentally or physically did you have to work to teach the robot?",
    "frustration": "How discouraged, stressed, irritated and annoyed did you feel while teaching the robot?",
}
TLX_PAIRS = tuple(itertools.combinations(tlx.SUBSCALES, 2))  # the 15 pairwise comparisons
#: The residents' questionnaire after a game (paper Table 4); a facility may replace it.
RESIDENT_STATEMENTS = {
    "interesting": "I think Tangy makes the Bingo game interesting",
    "enjoyed": "I enjoyed playing Bingo with Tangy",
    "clear_numbers": "Tangy was able to call out the Bingo numbers clearly.",
    "screen_numbers": "Tangy displaying numbers on his screen was helpful",
    "wave": "I enjoyed when the robot waved to me",
    "pointed": "I thought it was helpful when the robot pointed to its screen",
    "celebration": "I enjoyed when robot did the celebration gesture",
    "helped": "Tangy was able to help me",
    "ask_again": "I would ask Tangy for help again",
    "follow": "I would follow what Tangy asks me to do in the Bingo game",
    "play_again": "I would play Bingo with Tangy again.",
    "host_again": "Tangy should host Bingo games again",
}
TLX_COLUMNS = (PARTICIPANT, *(f"{s}_rating" for s in tlx.SUBSCALES), *(f"{s}_tally" for s in tlx.SUBSCALES))
SUS_COLUMNS = (PARTICIPANT, *sus.ITEMS)


def study_folder(facility: Path) -> Path:
    return FacilityFolder(Path(facility)).study


def resident_statements(facility: Path) -> dict[str, str]:
    """``FACILITY/study/statements.csv`` if the facility wrote its own, else Table 4's."""
    own = study_folder(facility) / "statements.csv"
    return likert.read_statements(own) if own.exists() else dict(RESIDENT_STATEMENTS)


def tlx_row(participant: str, ratings: Mapping[str, int], choices: Sequence[str]) -> dict[str, object]:
    """One answer sheet: the six ratings, and each subscale's tally from the 15 choices."""
    if len(choices) != len(TLX_PAIRS):
        raise StudyError(f"the NASA-TLX needs all {len(TLX_PAIRS)} pairwise choices, got {len(choices)}")
    tallies = {s: choices.count(s) for s in tlx.SUBSCALES}
    return {PARTICIPANT: participant, **{f"{s}_rating": ratings[s] for s in tlx.SUBSCALES},
            **{f"{s}_tally": tallies[s] for s in tlx.SUBSCALES}}


def save_response(path: Path, columns: Sequence[str], row: Mapping[str, object]) -> None:
    """Add one participant's answers, on disk when this returns; the same participant twice
    is refused (the scoring would refuse the file)."""
    who = str(row[PARTICIPANT]).strip()
    if not who:
        raise StudyError("type the participant's id first: answers are saved under it")
    earlier = ""
    if path.exists():
        saved = read_table(path)
        if saved.columns != tuple(columns):
            raise StudyError(f"{path} was saved with other questions; move it aside to start a new sheet")
        if any(t.cells.get(PARTICIPANT, "").strip() == who for t in saved.rows):
            raise StudyError(f"participant {who} has already answered this questionnaire ({path.name})")
        earlier = path.read_text(encoding="utf-8-sig")
    with atomic_writer(path, newline="") as handle:  # the sheet with one more row, or as it was
        writer = csv_cells.writer(handle)
        if earlier:
            handle.write(earlier if earlier.endswith("\n") else earlier + "\r\n")
        else:
            writer.writerow(columns)
        writer.writerow([row.get(c, "") for c in columns])
