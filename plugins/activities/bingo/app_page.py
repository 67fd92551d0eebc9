"""The app's "Cards" page, which the Bingo plugin adds: print a card for every resident (one PDF
to print, or the PNGs), and read a photo of a card to see what the robot's camera would read,
drawn over the photo. Making cards, the PDF and reading a photo run in the app's threads
(``context.in_thread``): OpenCV and Pillow release the GIL, and the event loop is the
emergency stop's."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tangy_bt.errors import TangyError
from tangy_plugins.activities.bingo.patterns import PATTERNS

PHOTOS = (".png", ".jpg", ".jpeg", ".webp")


def cards_folder(facility: Path) -> Path:
    """The facility's printed cards and their registry (what the card camera reads against)."""
    return facility / "bingo" / "cards"


def card_pictures(folder: Path) -> list[Path]:
    return sorted(folder.glob("card-*.png"), key=_card_number)


def _card_number(path: Path) -> int:
    return int(path.stem.split("-")[1])


def build(context: Any) -> None:
    from nicegui import ui

    folder = cards_folder(context.facility)
    with ui.card().classes("tangy-card"):
        ui.label("Bingo cards for the residents").classes("text-h5")
        ui.label("One card per resident, with their name, in the order of the residents list (Facilitate "
                 "page). Print the PDF at actual size; Tangy's camera reads these cards.").classes("tangy-muted")
        with ui.row().classes("items-end gap-4"):
            seed = ui.number("Set of cards (the same number prints the same cards)", value=0, min=0, precision=0) \
                .classes("w-80")
            ui.button("Make cards", on_click=lambda: make(int(seed.value or 0))).props("color=primary size=lg")
        made = ui.column().classes("w-full gap-2")

    with ui.card().classes("tangy-card"):
        ui.label("Read a photo of a card").classes("text-h5")
        ui.label("What Tangy's camera reads from a card: whose it is, what is marked, and whether it wins.") \
            .classes("tangy-muted")
        with ui.row().classes("items-end gap-4"):
            called = ui.input("Numbers called so far (e.g. 5, 12, 33)").classes("w-96")
            pattern = ui.select({p: f"{p}: {PATTERNS[p].description}" for p in PATTERNS}, value="line",
                                label="Winning pattern").classes("w-96")
        ui.upload(label="Upload a photo of a card", auto_upload=True, max_file_size=context.max_upload_bytes,
                  on_upload=lambda e: read(e), on_rejected=lambda: context.notify_error(TangyError(
                      f"that photo is larger than {context.max_upload_bytes // 2**20} MB or not a picture: "
                      "nothing was read"))).props(f'accept="{",".join(PHOTOS)}"').classes("w-96")
        result = ui.column().classes("w-full gap-2")

    def show_made() -> None:
        made.clear()
        from tangy_plugins.activities.bingo.printed_cards import DPI

        pngs = card_pictures(folder)
        if not pngs:
            return
        with made:
            ui.label(f"{len(pngs)} cards in {folder}").classes("text-lg")
            with ui.row().classes("gap-2"):
                ui.button("Download the cards (PDF)", on_click=lambda: context.download(
                    context.pdf_of, card_pictures(folder), folder / "bingo-cards.pdf", DPI, name="bingo-cards.pdf")) \
                    .props("color=teal-10")
                ui.button("Download the cards (PNG pictures, zip)", on_click=lambda: context.download(
                    context.zip_of, card_pictures(folder), name="bingo-cards.zip")).props("outline")
            owners = _owners(folder)
            with ui.row().classes("gap-4"):
                for png in pngs:
                    name = owners.get(_card_number(png), png.stem)
                    with ui.column().classes("items-center gap-1"):
                        ui.image(png).classes("w-40").props["alt"] = f"Bingo card of {name}"  # a name may hold quotes
                        ui.label(name).classes("text-lg")

    async def make(seed_value: int) -> None:
        residents = context.residents()
        try:
            await context.in_thread(_make_cards, residents, folder, seed_value)
        except TangyError as exc:
            context.notify_error(exc)
            return
        ui.notify(f"Made {len(residents)} cards", type="positive")
        show_made()

    async def read(event: Any) -> None:
        from tangy_plugins.activities.bingo.cli import called_numbers

        name, data = await context.received(event)
        try:
            context.check_upload(name, data, PHOTOS)
            view, drawn = await context.in_thread(_read_photo, data, name, folder / "registry.json",
                                                  called_numbers(called.value or ""), pattern.value)
        except TangyError as exc:
            context.notify_error(exc)
            return
        result.clear()
        with result:
            shown = view.to_json()
            who = f"{view.player}'s card" if view.player else "No card"
            ui.label(f"{who}: {view.state.replace('_', ' ')}" + (f" ({view.why})" if view.why else "")) \
                .classes("text-h6")
            for key, what in (("marked", "Marked"), ("wrong", "Marked but not called"),
                              ("missing", "Called but not marked")):
                if shown[key]:
                    ui.label(f"{what}: {', '.join(shown[key])}").classes("text-lg")
            ui.label("Outlined on the photo: green, marked; red, marked but never called; orange, called but not "
                     "marked.").classes("tangy-muted")
            ui.image(drawn).props(
                f'alt="The photo with what was read drawn over it: {view.state.replace("_", " ")}"') \
                .classes("w-full").style("max-width: 40rem")

    show_made()


def _owners(folder: Path) -> dict[int, str]:
    """Whose each printed card is (card number -> resident), as the cards' registry says."""
    from tangy_plugins.activities.bingo.card_reader import Registry

    registry = folder / "registry.json"
    return {number: card.player for number, card in Registry.load(registry).cards.items()} if registry.exists() else {}


def _make_cards(residents: list[Any], folder: Path, seed: int) -> None:
    from tangy_plugins.activities.bingo.printed_cards import make_cards

    for old in folder.glob("card-*.png"):
        old.unlink()
    make_cards(residents, folder, seed=seed)


def _read_photo(data: bytes, name: str, registry_path: Path, called: Any, pattern: str) -> tuple[Any, str]:
    """What the card camera reads in the photo, and the photo with it drawn over (a PNG data URL)."""
    from tangy_plugins.activities.bingo.card_reader import CardReader, Registry, overlay

    if not registry_path.exists():
        raise TangyError("make the cards first: a photo is read against the cards this facility printed")
    registry = Registry.load(registry_path)
    image = _decode(data, name)
    view = CardReader(registry).read(image, called, PATTERNS[pattern])
    return view, _png(overlay(image, view, registry))


def _decode(data: bytes, name: str) -> Any:
    import cv2
    import numpy as np

    image = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_COLOR)
    if image is None:
        raise TangyError(f"{Path(name).name} could not be read as a picture")
    return image


def _png(image: Any) -> str:
    import base64

    import cv2

    ok, encoded = cv2.imencode(".png", image)
    return "data:image/png;base64," + base64.b64encode(encoded.tobytes()).decode()
