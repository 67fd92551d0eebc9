"""The Teach page in a real browser: what an undo does to the situation shown and taught next."""

from __future__ import annotations

import json
import subprocess
import sys

from playwright.sync_api import expect


def exported(app) -> list[dict]:
    out = app.store.with_suffix(".jsonl")
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "export", "bingo", "--store", str(app.store),
                    "--out", str(out)], check=True, capture_output=True)
    return [json.loads(line) for line in out.read_text().splitlines()]


def test_after_an_undo_the_panel_and_the_next_press_are_in_the_undone_situation(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Tell a joke", exact=True).click()
    expect(page.get_by_text("robot behavior: tell joke", exact=True)).to_be_visible()
    page.get_by_role("button", name="Undo #2").click()
    expect(page.get_by_text("robot behavior: greet", exact=True)).to_be_visible()
    page.get_by_role("button", name="Call out a Bingo number", exact=True).click()
    expect(page.get_by_text("#3: Call out a Bingo number", exact=True)).to_be_visible()
    assert [(p["robot_behavior"], p["behavior"]) for p in exported(app)] == [("none", "greet"),
                                                                             ("greet", "call_number")]
