"""The Learned page in a real browser: a broken policy file is an error on the page, not HTTP 500."""

from __future__ import annotations

from playwright.sync_api import expect

from tangy_bt.app.learned_page import policy_path


def test_a_broken_policy_file_is_shown_as_an_error_not_a_server_error(page, app):
    path = policy_path(app.facility, "bingo")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"[" * 100_000 + b"]" * 100_000)  # a RecursionError in the standard json module
    response = page.goto(f"{app.url}/learned")
    assert response.status == 200
    expect(page.get_by_text("The last policy cannot be shown")).to_be_visible()
    expect(page.get_by_text("not a tangy policy file")).to_be_visible()
