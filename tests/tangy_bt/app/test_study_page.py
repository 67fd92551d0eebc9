"""The Study page in a real browser: a participant answers one question at a time and the
scoring commands read what was saved."""

from __future__ import annotations

import json
import subprocess
import sys

from playwright.sync_api import expect


def begin(page, app, participant: str, sheet: str) -> None:
    page.goto(f"{app.url}/study")
    page.get_by_label("Participant id").fill(participant)
    page.get_by_label("Questionnaire").click()
    page.get_by_role("option", name=sheet).click()
    page.get_by_role("button", name="Begin").click()


def score(*args: str) -> dict:
    result = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "study", *args, "--json"],
                            capture_output=True, text=True, check=True)
    return json.loads(result.stdout)


def test_a_caregiver_answers_the_sus_one_question_at_a_time(page, app):
    begin(page, app, "C1", "System Usability Scale (caregivers)")
    for number in range(1, 11):
        expect(page.get_by_text(f"Question {number} of 10")).to_be_visible()
        if number == 1:
            page.get_by_role("button", name="Next").click()  # no answer yet: stays
            expect(page.get_by_text("Choose an answer first")).to_be_visible()
        page.get_by_role("radio", name="4: Agree" if number % 2 else "2: Disagree").click()
        page.get_by_role("button", name="Finish" if number == 10 else "Next").click()
    expect(page.get_by_text("Thank you! Your answers are saved.")).to_be_visible()
    expect(page.get_by_text("SUS score: 75 out of 100 (Good)")).to_be_visible()
    scored = score("sus", str(app.facility / "study" / "sus.csv"))
    assert [(p["participant"], p["score"]) for p in scored["participants"]] == [("C1", 75.0)]
    begin(page, app, "C1", "System Usability Scale (caregivers)")  # the same id again is refused at the end
    for number in range(1, 11):
        expect(page.get_by_text(f"Question {number} of 10")).to_be_visible()
        page.get_by_role("radio", name="3: Neither agree nor disagree").click()
        page.get_by_role("button", name="Finish" if number == 10 else "Next").click()
    expect(page.get_by_text("participant C1 has already answered this questionnaire")).to_be_visible()


def test_the_tlx_takes_six_ratings_then_fifteen_choices_and_scores(page, app):
    begin(page, app, "C2", "NASA-TLX workload (caregivers)")
    for number, rating in enumerate((10, 1, 11, 3, 10, 4), start=1):  # participant 1 of the paper's Table 2
        # the page draws each question anew: fill only once this one is drawn, not the last one's field
        expect(page.get_by_text(f"Question {number} of 21")).to_be_visible()
        expect(page.get_by_label("Rating (0 to 20)")).to_have_value("")  # unset: no answer given for her
        if number == 1:
            page.get_by_role("button", name="Next").click()
            expect(page.get_by_text("Choose an answer first")).to_be_visible()
            expect(page.get_by_text("Question 1 of 21")).to_be_visible()
        page.get_by_label("Rating (0 to 20)").fill(str(rating))
        page.get_by_role("button", name="Next").click()
    # a tournament giving tallies 3, 0, 3, 3, 5, 1 (Table 2's weights x 15): effort beats all, physical
    # loses all, frustration beats only physical, and mental > temporal > performance > mental
    strength = {"Effort": 5, "Mental demand": 2, "Temporal demand": 2, "Performance": 2, "Frustration": 1,
                "Physical demand": 0}
    cycle = {("Mental demand", "Temporal demand"), ("Temporal demand", "Performance"), ("Performance", "Mental demand")}
    tallies = dict.fromkeys(strength, 0)
    for number in range(7, 22):
        expect(page.get_by_text(f"Question {number} of 21")).to_be_visible()
        a, b = [button.inner_text() for button in page.locator(".tangy-choice").all()]
        pick = (a if (a, b) in cycle else b) if strength[a] == strength[b] else max(a, b, key=strength.get)
        tallies[pick] += 1
        page.get_by_role("button", name=pick, exact=True).click()
    expect(page.get_by_text("Thank you! Your answers are saved.")).to_be_visible()
    expect(page.get_by_text("Overall workload (NASA-TLX): 42 out of 100")).to_be_visible()
    assert list(tallies.values()) == [5, 3, 3, 3, 1, 0]
    scored = score("tlx", str(app.facility / "study" / "tlx.csv"))
    assert round(scored["participants"][0]["overall"], 2) == 42.00
