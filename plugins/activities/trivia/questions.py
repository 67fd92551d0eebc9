"""Trivia questions: the bank the plugin ships, the ones a facility imports, and a game's draw.

A question file is CSV with the columns ``id, category, question, a, b, c, d, correct, hint``
(``correct`` is the letter A-D; ``hint`` may be blank). A file is checked whole before anything
is kept, and the first problem is reported with its line and column, so a facilitator can fix
it in a spreadsheet; an import either adds every question or none. The facility's questions
live in ``<facility>/trivia/questions.csv``, beside the facility's other files.
"""

from __future__ import annotations

import csv
import functools
import io
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

import tangy_bt.csv_cells as csv_cells
from tangy_bt.atomic_files import atomic_writer
from tangy_bt.errors import TangyError
from tangy_bt.reading import MB, decode, read_bytes

LETTERS = ("A", "B", "C", "D")
COLUMNS = ("id", "category", "question", "a", "b", "c", "d", "correct", "hint")
ALL = "all"
#: What still reads well on the robot's chest tablet and in one breath of speech.
MAX_QUESTION, MAX_ANSWER, MAX_HINT, MAX_NAME = 240, 60, 160, 40
MAX_QUESTIONS = 5000
MAX_BYTES = 16 * MB  # 5000 questions of the longest kind, three times over
_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]*$")
#: A file to start a facility's own questions from (the Questions page offers it to download).
EXAMPLE = ("id,category,question,a,b,c,d,correct,hint\r\n"
           "our-1,music,Who sang 'Blue Suede Shoes' in 1956?,Elvis Presley,Frank Sinatra,Dean Martin,Bing Crosby,A,"
           "The King of Rock and Roll\r\n"
           "our-2,places,Which river runs through London?,The Seine,The Thames,The Danube,The Rhine,B,\r\n")


@dataclass(frozen=True)
class Question:
    id: str
    category: str
    text: str
    answers: tuple[str, str, str, str]
    correct: str  # A-D
    hint: str = ""
    source: str = "built-in"

    @property
    def correct_answer(self) -> str:
        return self.answers[LETTERS.index(self.correct)]

    def answer(self, letter: str) -> str:
        return self.answers[LETTERS.index(letter)]

    def row(self) -> list[str]:
        return [self.id, self.category, self.text, *self.answers, self.correct, self.hint]


def category_title(category: str) -> str:
    """How the robot says a category: ``general`` is general knowledge, ``films`` films."""
    return {"general": "general knowledge"}.get(category, category.replace("_", " ").replace("-", " "))


def _problem(where: str, line: int, column: str | int, what: str) -> TangyError:
    return TangyError(f"{where}, line {line}, column {column}: {what}")


def parse(data: bytes, where: str, *, source: str, taken: Iterable[str] = ()) -> list[Question]:
    """Every question in a CSV file's bytes, or a one-line error naming the first bad cell.

    ``taken`` are ids already in use (the built-in bank, the facility's earlier imports).
    """
    text = decode(data, where=where, bom=True)  # spreadsheets write a byte-order mark
    if "\x00" in text:
        line = text.count("\n", 0, text.index("\x00")) + 1
        raise TangyError(f"{where}, line {line}: not a text file (it holds NUL bytes)")
    rows = csv.reader(io.StringIO(text, newline=""))
    try:
        header = [h.strip().lower() for h in next(rows, [])]
    except csv.Error as exc:
        raise TangyError(f"{where}, line 1: not a CSV header ({exc})") from None
    for number, name in enumerate(header, start=1):
        if name not in COLUMNS:
            shown = name if len(name) <= 30 else name[:30] + "..."
            raise _problem(where, 1, number, f"unknown column {shown!r}; the columns are {', '.join(COLUMNS)}")
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise TangyError(f"{where}, line 1: missing column(s) {', '.join(missing)}; "
                         f"the columns are {', '.join(COLUMNS)}")
    if len(set(header)) != len(header):
        repeated = next(h for h in header if header.count(h) > 1)
        raise _problem(where, 1, header.index(repeated) + 1, f"column {repeated!r} appears twice")
    seen = {qid: "an earlier import or the built-in questions" for qid in taken}
    questions = []
    try:
        for cells in rows:
            line = rows.line_num
            if not any(c.strip() for c in cells):
                continue
            if len(cells) != len(header):
                raise TangyError(f"{where}, line {line}: {len(cells)} cells, but the header has {len(header)}")
            row = {name: csv_cells.unguard(cell.strip()) for name, cell in zip(header, cells)}
            questions.append(_question(row, header, where, line, source, seen))
            if len(questions) > MAX_QUESTIONS:
                raise TangyError(f"{where}, line {line}: more than {MAX_QUESTIONS} questions in one file")
    except csv.Error as exc:
        raise TangyError(f"{where}, line {rows.line_num}: not valid CSV ({exc})") from None
    if not questions:
        raise TangyError(f"{where}: no questions (only a header)")
    return questions


def _question(row: dict[str, str], header: list[str], where: str, line: int, source: str,
              seen: dict[str, str]) -> Question:
    def column(name: str) -> str:
        return f"{header.index(name) + 1} ({name})"

    def need(name: str, limit: int, what: str) -> str:
        value = row[name]
        if not value:
            raise _problem(where, line, column(name), f"{what} is empty")
        if len(value) > limit:
            raise _problem(where, line, column(name), f"{what} has {len(value)} characters; at most {limit} fit")
        return value

    qid = need("id", MAX_NAME, "the id")
    if qid in seen:
        raise _problem(where, line, column("id"), f"id {qid!r} is already used by {seen[qid]}")
    seen[qid] = f"line {line}"
    category = need("category", MAX_NAME, "the category").lower().replace(" ", "_")
    if not _NAME.match(category):
        raise _problem(where, line, column("category"),
                       f"category {row['category']!r}: use letters, digits, spaces, '-' or '_'")
    text = need("question", MAX_QUESTION, "the question")
    answers = tuple(need(letter.lower(), MAX_ANSWER, f"answer {letter}") for letter in LETTERS)
    if len({a.lower() for a in answers}) < 4:
        raise _problem(where, line, column("a"), "two of the answers A-D are the same")
    correct = row["correct"].upper()
    if correct not in LETTERS:
        raise _problem(where, line, column("correct"), f"{row['correct'][:20]!r} is not A, B, C or D")
    hint = row["hint"]
    if len(hint) > MAX_HINT:
        raise _problem(where, line, column("hint"), f"the hint has {len(hint)} characters; at most {MAX_HINT} fit")
    return Question(qid, category, text, answers, correct, hint, source)  # type: ignore[arg-type]


def _bytes(path: Path) -> bytes:
    return read_bytes(path, what="questions file", max_bytes=MAX_BYTES)


def _read(path: Path, *, source: str, taken: Iterable[str] = ()) -> list[Question]:
    return parse(_bytes(path), str(path), source=source, taken=taken)


@functools.cache
def built_in() -> tuple[Question, ...]:
    """The project's own questions (``data/questions.csv``; see ``data/README.md``), read once."""
    data = (resources.files("tangy_plugins.activities.trivia") / "data" / "questions.csv").read_bytes()
    return tuple(parse(data, "built-in questions", source="built-in"))


def facility_file(facility: Path) -> Path:
    return Path(facility) / "trivia" / "questions.csv"


def bank(facility: Path | None) -> list[Question]:
    """The built-in questions and, with a facility, the ones it imported."""
    questions = list(built_in())
    path = facility_file(facility) if facility is not None else None
    if path is not None and path.exists():
        questions += _read(path, source="facility", taken=[q.id for q in questions])
    return questions


def import_file(path: Path, facility: Path) -> list[Question]:
    """Add a file's questions to the facility's: all of them, or none."""
    return import_data(_bytes(path), str(path), facility)


def import_data(data: bytes, where: str, facility: Path) -> list[Question]:
    """Add questions (CSV bytes, named ``where`` in errors) to the facility's: all of them, or
    none (the bank is written whole to a temporary file and moved into place, so a crash never
    leaves half a bank)."""
    current = bank(facility)
    added = parse(data, where, source="facility", taken=[q.id for q in current])
    _write_own(facility, [q for q in current if q.source == "facility"] + added)
    return added


def _write_own(facility: Path, own: Sequence[Question]) -> None:
    with atomic_writer(facility_file(facility), newline="") as out:
        writer = csv_cells.writer(out)
        writer.writerow(COLUMNS)
        writer.writerows(q.row() for q in own)


def _own(facility: Path, question_id: str) -> tuple[list[Question], list[Question], int]:
    """The whole bank, the facility's own questions, and where ``question_id`` is among them."""
    current = bank(facility)
    own = [q for q in current if q.source == "facility"]
    index = next((i for i, q in enumerate(own) if q.id == question_id), None)
    if index is None:
        raise TangyError(f"question {question_id!r} is not one of this facility's own: only those can be changed")
    return current, own, index


def change(facility: Path, question_id: str, cells: Mapping[str, str]) -> Question:
    """Replace one of the facility's questions by ``cells`` (column -> text), checked exactly as
    an imported row is; the question keeps its id and its place."""
    current, own, index = _own(facility, question_id)
    text = io.StringIO()
    writer = csv_cells.writer(text)
    writer.writerow(COLUMNS)
    writer.writerow([question_id if c == "id" else str(cells.get(c, "")) for c in COLUMNS])
    own[index] = parse(text.getvalue().encode(), f"question {question_id}", source="facility",
                       taken=[q.id for q in current if q.id != question_id])[0]
    _write_own(facility, own)
    return own[index]


def delete(facility: Path, question_id: str) -> None:
    """Take one of the facility's questions out of its bank."""
    _, own, index = _own(facility, question_id)
    del own[index]
    _write_own(facility, own)


def categories(questions: Sequence[Question]) -> list[str]:
    return sorted({q.category for q in questions})


def draw(questions: Sequence[Question], count: int, chosen: Sequence[str], rng: np.random.Generator) -> list[Question]:
    """``count`` different questions from the chosen categories (``all``: every one), taking the
    categories in turn so a game has variety."""
    known = categories(questions)
    wanted = known if ALL in chosen else list(dict.fromkeys(chosen))
    unknown = [c for c in wanted if c not in known]
    if unknown:
        raise TangyError(f"no trivia category {unknown[0]!r}; categories: {', '.join(known)}")
    pools = {c: [questions[i] for i in rng.permutation(len(questions)) if questions[i].category == c] for c in wanted}
    available = sum(len(p) for p in pools.values())
    if available < count:
        raise TangyError(f"only {available} questions in {', '.join(wanted)}; ask for fewer or add categories")
    order = [wanted[i] for i in rng.permutation(len(wanted))]
    picked: list[Question] = []
    while len(picked) < count:
        for category in order:
            if pools[category] and len(picked) < count:
                picked.append(pools[category].pop())
    return picked
