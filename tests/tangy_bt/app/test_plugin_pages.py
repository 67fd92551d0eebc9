"""Pages the activity plugins add to the app, in a real browser: Bingo's Cards and Trivia's
Questions."""

from __future__ import annotations

import re
from pathlib import Path

from playwright.sync_api import expect


def test_the_cards_page_prints_cards_for_the_residents_and_reads_a_photo(page, app, tmp_path):
    page.goto(f"{app.url}/activity/bingo/cards")
    page.get_by_role("button", name="Make cards").click()
    expect(page.get_by_text("Made 6 cards")).to_be_visible()
    expect(page.get_by_role("img", name=re.compile("^Bingo card of "))).to_have_count(6)
    expect(page.get_by_role("img", name="Bingo card of Margaret")).to_be_visible()  # the residents' example names
    with page.expect_download() as download:
        page.get_by_role("button", name="Download the cards (PDF)").click()
    pdf = Path(download.value.path()).read_bytes()
    assert pdf.startswith(b"%PDF") and len(re.findall(rb"/Type /Page\b", pdf)) == 6

    photo = app.facility / "bingo" / "cards" / "card-0.png"  # the printed card itself, as a perfect photo
    page.get_by_label("Numbers called so far (e.g. 5, 12, 33)").fill("zero")
    page.locator("input[type=file]").set_input_files(str(photo))
    expect(page.get_by_text(re.compile("whole numbers separated by commas"))).to_be_visible()
    page.get_by_label("Numbers called so far (e.g. 5, 12, 33)").fill("")
    page.locator("input[type=file]").set_input_files(str(photo))
    expect(page.get_by_text(re.compile(r"^Margaret's card: (correct|missing markers|no bingo)"))).to_be_visible()
    expect(page.get_by_role("img", name=re.compile("^The photo with what was read drawn over it"))).to_be_visible()

    fake = tmp_path / "card.jpg"
    fake.write_text("not a picture at all")
    page.locator("input[type=file]").set_input_files(str(fake))
    expect(page.get_by_text("card.jpg is not a .jpg file: it is not a PNG, JPEG or WebP picture")).to_be_visible()


QUESTIONS = """id,category,question,a,b,c,d,correct,hint
mine-1,films,Who directed Jaws?,Spielberg,Hitchcock,Kubrick,Lucas,A,He also made E.T.
mine-2,films,Which film has the song Moon River?,Breakfast at Tiffany's,Casablanca,Vertigo,Gigi,A,Audrey Hepburn
"""


def test_the_questions_page_imports_questions_all_or_nothing_and_makes_paddles(page, app, tmp_path):
    page.goto(f"{app.url}/activity/trivia/questions")
    expect(page.get_by_text("125 questions", exact=True)).to_be_visible()
    bad = tmp_path / "bad.csv"
    bad.write_text(QUESTIONS.replace(",A,He also", ",E,He also"))
    page.locator("input[type=file]").set_input_files(str(bad))
    expect(page.get_by_text(re.compile(r"bad\.csv.*line 2"))).to_be_visible()
    expect(page.get_by_text("125 questions", exact=True)).to_be_visible()
    good = tmp_path / "ours.csv"
    good.write_text(QUESTIONS)
    page.locator("input[type=file]").set_input_files(str(good))
    expect(page.get_by_text("Imported 2 questions")).to_be_visible()
    expect(page.get_by_text("127 questions", exact=True)).to_be_visible()
    expect(page.get_by_text("Films: 27 (2 imported here)")).to_be_visible()
    page.get_by_role("button", name="Make paddles").click()
    expect(page.get_by_text(re.compile(r"^24 paddles for 6 residents"))).to_be_visible()
    with page.expect_download() as download:
        page.get_by_role("button", name="Download the paddles (PDF)").click()
    assert len(re.findall(rb"/Type /Page\b", Path(download.value.path()).read_bytes())) == 24


def test_every_new_page_names_its_controls(page, app):
    for path in ("/behaviors", "/learned", "/activity/bingo/cards", "/activity/trivia/questions"):
        page.goto(app.url + path)
        expect(page.get_by_role("button", name=re.compile("^Emergency stop"))).to_be_visible()
        controls = page.locator("button, [role=button], input:not([type=file]), [role=combobox], textarea")
        for i in range(controls.count()):
            control = controls.nth(i)
            if not control.is_visible():
                continue
            name = control.evaluate("e => e.getAttribute('aria-label') || e.labels?.[0]?.textContent || "
                                    "e.innerText || e.closest('label')?.innerText || ''")
            assert name.strip(), f"{path}: " + control.evaluate("e => e.outerHTML")[:200]



def test_a_stop_in_another_tab_is_answered_while_paddles_are_made(page, app, stop_in_another_tab):
    page.goto(f"{app.url}/activity/trivia/questions")
    page.get_by_role("button", name="Make paddles").click()  # seconds of drawing: 24 paddles
    page.wait_for_function("() => /Making paddles for 6 residents|^24 paddles for 6/m.test(document.body.innerText)",
                           polling=100)
    stop_in_another_tab()
    made_when_answered = page.get_by_text(re.compile(r"^24 paddles for 6 residents")).count() > 0
    expect(page.get_by_text(re.compile(r"^24 paddles for 6 residents"))).to_be_visible(timeout=120_000)
    assert not made_when_answered, "the stop was answered only once the other tab's paddles were made"


def test_the_questions_page_changes_and_deletes_a_question_and_offers_an_example(page, app, tmp_path):
    page.goto(f"{app.url}/activity/trivia/questions")
    with page.expect_download() as download:
        page.get_by_role("button", name="Download an example file (CSV)").click()
    assert download.value.suggested_filename == "trivia-questions-example.csv"
    example = tmp_path / download.value.suggested_filename
    download.value.save_as(example)
    page.locator("input[type=file]").set_input_files(str(example))  # the example imports as it is
    expect(page.get_by_text("Imported 2 questions")).to_be_visible()
    expect(page.get_by_text("127 questions", exact=True)).to_be_visible()
    page.get_by_label("Show a category's questions").click()
    page.get_by_role("option", name="Places").click()
    page.get_by_role("button", name="Change: Which river runs through London?").click()
    page.get_by_label("Question", exact=True).fill("Which river runs through Paris?")
    page.get_by_label("Answer A").fill("")
    page.get_by_role("button", name="Save the question").click()
    expect(page.get_by_text(re.compile(r"question our-2.*answer a is empty|column 4 \(a\)"))).to_be_visible()
    page.get_by_role("button", name="Change: Which river runs through London?").click()
    page.get_by_label("Question", exact=True).fill("Which river runs through Paris?")
    page.get_by_role("button", name="Save the question").click()
    expect(page.get_by_text("Which river runs through Paris?  (B: The Thames)")).to_be_visible()
    page.get_by_role("button", name="Delete: Which river runs through Paris?").click()
    page.get_by_role("button", name="Yes, delete it").click()
    expect(page.get_by_text("126 questions", exact=True)).to_be_visible()
    kept = (app.facility / "trivia" / "questions.csv").read_text()
    assert "our-1" in kept and "our-2" not in kept

