"""CSV cells no spreadsheet runs as a formula, read back exactly as they were typed."""

from __future__ import annotations

import csv
import io

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tangy_bt import csv_cells

FORMULAS = ["=HYPERLINK(\"http://example.org/?\"&A1,\"x\")", "+1+1", "-2+3", "@SUM(A1:A9)", "\tcmd", "\rcmd"]


@pytest.mark.parametrize("cell", FORMULAS)
def test_a_formula_gets_an_apostrophe_the_owasp_way(cell):
    assert csv_cells.guard(cell) == "'" + cell
    assert csv_cells.unguard(csv_cells.guard(cell)) == cell


def test_numbers_and_plain_text_are_left_alone():
    assert csv_cells.guard(-1.5) == -1.5 and csv_cells.guard(3) == 3
    assert csv_cells.guard("Ada") == "Ada" and csv_cells.guard("'Twas") == "'Twas"
    assert csv_cells.unguard("'Twas") == "'Twas"


@given(st.text(alphabet=st.sampled_from("'=+-@\t\r,\"\nab"), max_size=8) | st.text(max_size=20))
def test_every_cell_survives_a_round_trip_through_a_csv_file(cell):
    out = io.StringIO(newline="")
    csv_cells.writer(out).writerow([cell, "x"])
    written = next(csv.reader(io.StringIO(out.getvalue(), newline="")))
    assert not written[0][:1] or written[0][0] not in "=+-@\t\r"
    assert csv_cells.unguard(written[0]) == cell
