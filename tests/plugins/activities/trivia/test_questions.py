"""The question bank and importing a facility's own questions: all or nothing, and every bad
cell named by line and column."""

from __future__ import annotations

import csv
import subprocess
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from tangy_bt.errors import TangyError
from tangy_plugins.activities.trivia import questions as bank

HEADER = "id,category,question,a,b,c,d,correct,hint\n"
GOOD = HEADER + ("my-1,local history,When did our home open?,1975,1982,1990,2001,B,Before the Olympics came\n"
                 "my-2,local history,What is the garden's pond called?,Lily pond,Duck pond,Mill pond,Fish pond,A,\n")


def write(tmp_path: Path, text: str | bytes, name: str = "q.csv") -> Path:
    path = tmp_path / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return path


def test_the_shipped_bank_has_at_least_120_questions_in_five_categories_with_hints():
    questions = bank.built_in()
    assert len(questions) >= 120
    per_category = Counter(q.category for q in questions)
    assert set(per_category) == {"general", "music", "films", "geography", "food"}
    assert min(per_category.values()) >= 20
    assert all(q.hint and len(set(q.answers)) == 4 for q in questions)


def test_the_right_letters_are_spread_over_a_to_d_so_guessing_one_letter_does_not_pay():
    letters = Counter(q.correct for q in bank.built_in())
    assert set(letters) == set("ABCD") and max(letters.values()) - min(letters.values()) <= 5


def test_an_import_adds_every_question_and_they_join_the_bank(tmp_path):
    added = bank.import_file(write(tmp_path, GOOD), tmp_path / "facility")
    assert [q.id for q in added] == ["my-1", "my-2"]
    mine = [q for q in bank.bank(tmp_path / "facility") if q.source == "facility"]
    assert [(q.category, q.correct_answer) for q in mine] == [("local_history", "1982"), ("local_history", "Lily pond")]
    assert bank.category_title("local_history") == "local history"


@pytest.mark.parametrize(("text", "expected"), [
    (HEADER + "x-1,food,What is bread made from?,Flour,,Sand,Wood,A,\n", "line 2, column 5 (b): answer B is empty"),
    (HEADER + "n-1,food,Once?,One,Two,Three,Four,A,\nn-2,food,Twice?,One,Two,Three,Four,B,\n"
     "n-1,food,Again?,One,Two,Three,Four,A,\n", "line 4, column 1 (id): id 'n-1' is already used by line 2"),
    (HEADER + "my-1,food,Again?,One,Two,Three,Four,A,\n", "id 'my-1' is already used by an earlier import"),
    (HEADER + "x-1,food,Which?,One,Two,Three,Four,E,\n", "line 2, column 8 (correct): 'E' is not A, B, C or D"),
    (HEADER + "gk-01,food,Which?,One,Two,Three,Four,A,\n", "line 2, column 1 (id): id 'gk-01' is already used"),
    ("id,category,question,a,b,c,d,answer,hint\n", "line 1, column 8: unknown column 'answer'"),
    (HEADER + "x-1,food,Which?,One,One,Three,Four,A,\n", "line 2, column 4 (a): two of the answers A-D are the same"),
    (HEADER + "x-1,food,Which?,One,Two,Three\n", "line 2: 6 cells, but the header has 9"),
    (HEADER, "no questions"),
])
def test_a_bad_file_is_refused_naming_line_and_column_and_nothing_is_imported(tmp_path, text, expected):
    facility = tmp_path / "facility"
    bank.import_file(write(tmp_path, GOOD, "first.csv"), facility)
    before = bank.facility_file(facility).read_bytes()
    with pytest.raises(TangyError) as caught:
        bank.import_file(write(tmp_path, text), facility)
    assert expected in str(caught.value) and "\n" not in str(caught.value)
    assert bank.facility_file(facility).read_bytes() == before


def test_ten_megabytes_of_garbage_are_refused_in_one_line_with_its_position(tmp_path):
    garbage = np.random.default_rng(0).integers(0, 256, 10 * 2**20, dtype=np.uint8).tobytes()
    with pytest.raises(TangyError) as caught:
        bank.import_file(write(tmp_path, garbage), tmp_path / "facility")
    message = str(caught.value)
    assert "line 1, column" in message and "\n" not in message and len(message) < 200
    assert not bank.facility_file(tmp_path / "facility").exists()


def test_text_garbage_without_a_header_is_refused_at_its_first_column(tmp_path):
    with pytest.raises(TangyError, match=r"line 1, column 1: unknown column"):
        bank.import_file(write(tmp_path, "lorem ipsum dolor\n" * 500_000), tmp_path / "facility")


def test_a_draw_mixes_the_chosen_categories_without_repeats_and_is_seeded():
    questions = bank.built_in()
    one = bank.draw(questions, 10, ["music", "food"], np.random.default_rng(4))
    again = bank.draw(questions, 10, ["music", "food"], np.random.default_rng(4))
    assert [q.id for q in one] == [q.id for q in again]
    assert len({q.id for q in one}) == 10 and Counter(q.category for q in one) == {"music": 5, "food": 5}


def test_asking_for_an_unknown_category_or_too_many_questions_names_the_problem():
    questions = bank.built_in()
    with pytest.raises(TangyError, match="no trivia category 'sport'; categories: films, food"):
        bank.draw(questions, 5, ["sport"], np.random.default_rng(0))
    with pytest.raises(TangyError, match="only 25 questions in music"):
        bank.draw(questions, 30, ["music"], np.random.default_rng(0))


def tangy(*args: str, env_facility: Path) -> subprocess.CompletedProcess[str]:
    import os

    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True,
                          env={**os.environ, "TANGY_FACILITY": str(env_facility)}, check=False)


def test_the_command_imports_lists_and_refuses_with_one_line_and_exit_2(tmp_path):
    facility = tmp_path / "facility"
    done = tangy("trivia", "questions", "import", str(write(tmp_path, GOOD)), env_facility=facility)
    assert done.returncode == 0 and "imported 2 questions (local_history: 2)" in done.stdout
    listed = tangy("trivia", "questions", "list", env_facility=facility)
    assert "local_history" in listed.stdout and "(2 imported by this facility)" in listed.stdout
    bad = write(tmp_path, HEADER + "z-1,food,Which?,One,Two,Three,Four,Z,\n", "bad.csv")
    refused = tangy("trivia", "questions", "import", str(bad), env_facility=facility)
    assert refused.returncode == 2 and refused.stderr.count("\n") == 1 and "Traceback" not in refused.stderr
    assert "line 2, column 8 (correct)" in refused.stderr
    with open(bank.facility_file(facility), newline="", encoding="utf-8") as kept:
        assert len(list(csv.reader(kept))) == 3  # header and the two good questions


def test_a_question_a_spreadsheet_would_run_is_stored_inert_and_asked_as_written(tmp_path):
    text = HEADER + "f-1,maths,-3 plus 5?,2,=1+1,+8,@9,A,-think\n"
    bank.import_file(write(tmp_path, text), tmp_path / "facility")
    stored = bank.facility_file(tmp_path / "facility").read_text().splitlines()[1]
    assert stored == "f-1,maths,'-3 plus 5?,2,'=1+1,'+8,'@9,A,'-think"
    mine = [q for q in bank.bank(tmp_path / "facility") if q.source == "facility"]
    assert [(q.text, q.answers, q.hint) for q in mine] == [("-3 plus 5?", ("2", "=1+1", "+8", "@9"), "-think")]


def test_an_import_into_a_read_only_facility_is_one_line_and_changes_nothing(tmp_path, make_read_only):
    import subprocess
    import sys

    facility = make_read_only(tmp_path / "facility")
    result = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "trivia", "questions", "import",
                             str(write(tmp_path, GOOD)), "--facility", str(facility)], capture_output=True, text=True)
    assert result.returncode == 2
    assert result.stderr.startswith(f"tangy: error: the folder {facility} is read-only: "
                                    f"{facility}/trivia/questions.csv cannot be saved")
    assert result.stderr.count("\n") == 1 and list(facility.iterdir()) == []


def test_a_device_given_as_a_questions_file_is_not_read(tmp_path):
    """/dev/zero read until memory ran out."""
    (tmp_path / "questions.csv").symlink_to("/dev/zero")
    with pytest.raises(TangyError, match="not a regular file"):
        bank.import_file(tmp_path / "questions.csv", tmp_path / "facility")
