"""The app's "Questions" page, which the Trivia plugin adds: the questions Tangy can ask (the
built-in ones and the facility's own, imported from a CSV file), and answer paddles A–D to
print for every resident. Importing and making paddles run in the app's threads
(``context.in_thread``): the event loop is the emergency stop's."""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

from tangy_bt.errors import TangyError

QUESTION_FILES = (".csv",)


def paddles_folder(facility: Path) -> Path:
    return facility / "trivia" / "paddles"


def build(context: Any) -> None:
    from nicegui import ui

    from tangy_plugins.activities.trivia import questions as bank

    with ui.card().classes("tangy-card"):
        ui.label("Trivia questions").classes("text-h5")
        counts = ui.column().classes("w-full gap-1")
        with ui.row().classes("items-end gap-4"):
            category = ui.select([], label="Show a category's questions").classes("w-80")
        listed = ui.column().classes("w-full gap-1")
        ui.label("Add your own: a CSV file with the columns " + ", ".join(bank.COLUMNS) + " (all rows are "
                 "checked; one bad row adds nothing). Start from the example, in any spreadsheet.") \
            .classes("tangy-muted")
        ui.button("Download an example file (CSV)", on_click=lambda: context.download(
            lambda: bank.EXAMPLE.encode(), name="trivia-questions-example.csv")).props("outline")
        ui.upload(label="Import questions (CSV)", auto_upload=True, max_file_size=context.max_upload_bytes,
                  on_upload=lambda e: imported(e), on_rejected=lambda: context.notify_error(TangyError(
                      "that file is too large or not a CSV file: nothing was imported"))) \
            .props('accept=".csv"').classes("w-96")

    with ui.card().classes("tangy-card"):
        ui.label("Answer paddles").classes("text-h5")
        ui.label("Four paddles (A, B, C, D) for every resident, with their name; print on A3. Tangy's camera "
                 "reads the paddles held up.").classes("tangy-muted")
        ui.button("Make paddles", on_click=lambda: make()).props("color=primary size=lg")
        made = ui.column().classes("w-full gap-2")

    def show_bank() -> None:
        questions = bank.bank(context.facility)
        per = Counter((q.category, q.source) for q in questions)
        names = bank.categories(questions)
        counts.clear()
        with counts:
            ui.label(f"{len(questions)} questions").classes("text-lg")
            for name in names:
                own = per.get((name, "facility"), 0)
                total = own + per.get((name, "built-in"), 0)
                mine = f" ({own} imported here)" if own else ""
                ui.label(f"{bank.category_title(name).capitalize()}: {total}{mine}")
        category.set_options({n: bank.category_title(n).capitalize() for n in names}, value=category.value or None)

    def show_category(name: str | None) -> None:
        listed.clear()
        if not name:
            return
        with listed:
            chosen = [q for q in bank.bank(context.facility) if q.category == name]
            for q in chosen:
                with ui.row().classes("items-center gap-2 w-full"):
                    ui.label(f"{q.text}  ({q.correct}: {q.correct_answer})")
                    if q.source == "facility":  # the built-in questions are the plugin's, the same everywhere
                        # names set as values, not parsed from a props string: a question may hold quotes
                        change = ui.button("Change", on_click=lambda q=q: edit(q)).props("outline")
                        change.props["aria-label"] = f"Change: {q.text}"
                        delete = ui.button("Delete", on_click=lambda q=q: confirm_delete(q))
                        delete.props("outline color=red-10")
                        delete.props["aria-label"] = f"Delete: {q.text}"

    category.on_value_change(lambda e: show_category(e.value))

    async def saved(job: Any, *args: Any, done: str) -> None:
        try:
            await context.in_thread(job, context.facility, *args)
        except TangyError as exc:
            context.notify_error(exc)
            return
        ui.notify(done, type="positive")
        show_bank()
        show_category(category.value)

    def edit(question: Any) -> None:
        with ui.dialog() as dialog, ui.card().classes("w-full max-w-2xl"):
            ui.label("Change a question").classes("text-h6")
            cells = {"category": ui.input("Category", value=question.category),
                     "question": ui.textarea("Question", value=question.text).classes("w-full")}
            for letter, answer in zip(bank.LETTERS, question.answers):
                cells[letter.lower()] = ui.input(f"Answer {letter}", value=answer).classes("w-full")
            cells["correct"] = ui.select(list(bank.LETTERS), value=question.correct, label="The right answer")
            cells["hint"] = ui.input("Hint (may be empty)", value=question.hint).classes("w-full")

            async def save() -> None:
                dialog.close()
                await saved(bank.change, question.id, {k: v.value or "" for k, v in cells.items()},
                            done="Question changed")

            with ui.row().classes("gap-4"):
                ui.button("Save the question", on_click=save).props("color=primary")
                ui.button("Cancel", on_click=dialog.close).props("outline")
        dialog.open()

    def confirm_delete(question: Any) -> None:
        with ui.dialog() as dialog, ui.card():
            ui.label(f"Delete this question? {question.text}").classes("text-lg")

            async def delete() -> None:
                dialog.close()
                await saved(bank.delete, question.id, done="Question deleted")

            with ui.row().classes("gap-4"):
                ui.button("Yes, delete it", on_click=delete).props("color=red-10")
                ui.button("Keep it", on_click=dialog.close).props("outline")
        dialog.open()

    async def imported(event: Any) -> None:
        name, data = await context.received(event)
        try:
            context.check_upload(name, data, QUESTION_FILES)
            added = await context.in_thread(bank.import_data, data, name, context.facility)
        except TangyError as exc:
            context.notify_error(exc)
            return
        ui.notify(f"Imported {len(added)} questions", type="positive")
        show_bank()

    async def make() -> None:
        from tangy_plugins.activities.trivia.paddles import DPI

        folder = paddles_folder(context.facility)
        residents = context.residents()
        ui.notify(f"Making paddles for {len(residents)} residents ...")
        try:
            pictures = await context.in_thread(_make_paddles, residents, folder)  # seconds: OpenCV drawing
        except TangyError as exc:
            context.notify_error(exc)
            return
        made.clear()
        with made:
            ui.label(f"{len(pictures)} paddles for {len(residents)} residents in {folder}").classes("text-lg")
            with ui.row().classes("gap-2"):
                ui.button("Download the paddles (PDF)", on_click=lambda: context.download(
                    context.pdf_of, pictures, folder / "trivia-paddles.pdf", DPI, name="trivia-paddles.pdf")) \
                    .props("color=teal-10")
                ui.button("Download the paddles (PNG pictures, zip)", on_click=lambda: context.download(
                    context.zip_of, pictures, name="trivia-paddles.zip")).props("outline")
        ui.notify(f"Made {len(pictures)} paddles", type="positive")

    show_bank()


def _make_paddles(residents: list[Any], folder: Path) -> list[Path]:
    from tangy_plugins.activities.trivia.paddles import make_paddles

    for old in folder.glob("*.png"):
        old.unlink()
    make_paddles(residents, folder)
    return sorted(folder.glob("*.png"))
