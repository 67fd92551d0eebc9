"""Pages activity plugins add to the app (``tangy_register_app_pages``), and what they get.

A plugin's page is built inside the app's frame — the header with every page and the
emergency stop — from a :class:`PageContext`: the facility's folder and residents, a checked
way to take an upload, a thread for heavy work (the event loop is the emergency stop's too), and
the app's one-line error notice. A plugin that fails while building its page shows one line
saying so, never a traceback.
"""

from __future__ import annotations

import io
import zipfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from nicegui import ui

from tangy_bt.app.frame import Page, header
from tangy_bt.app.state import AppState
from tangy_bt.app.uploads import MAX_UPLOAD_BYTES, check_upload, keep_upload, received
from tangy_bt.app.workers import notify_error
from tangy_bt.atomic_files import atomic_writer
from tangy_bt.errors import TangyError
from tangy_bt.registry import AppPageSpec
from tangy_bt.roster import RosterEntry

T = TypeVar("T")


@dataclass
class PageContext:
    """What a plugin's page may use. ``facility`` is the only folder it should write to."""

    state: AppState
    activity: str

    @property
    def facility(self) -> Path:
        return self.state.settings.facility

    def residents(self) -> list[RosterEntry]:
        """The facility's residents as saved in the app (six example names until then)."""
        return self.state.residents()[0]

    def check_upload(self, name: str, data: bytes, suffixes: tuple[str, ...]) -> str:
        """Size, suffix and content agree, or :class:`TangyError` (see :mod:`tangy_bt.app.uploads`)."""
        return check_upload(name, data, suffixes)

    def keep_upload(self, name: str, data: bytes, suffixes: tuple[str, ...]) -> Path:
        """Check the file and keep it in the facility's uploads folder, under the app's name."""
        return keep_upload(self.facility, name, data, suffixes)

    max_upload_bytes: int = MAX_UPLOAD_BYTES

    @staticmethod
    async def received(event: Any) -> tuple[str, bytes]:
        """An upload's file name and bytes (the uploader is emptied for the next file)."""
        return await received(event)

    @staticmethod
    def notify_error(exc: Exception) -> None:
        notify_error(exc)

    async def in_thread(self, job: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """``job(*args, **kwargs)`` off the event loop that the emergency stop shares: anything
        longer than a few milliseconds (pictures, PDFs, files). A :class:`TangyError` in it is
        raised here; any other failure becomes one (the app's log has the traceback)."""
        return await self.state.workers.in_thread(job, *args, **kwargs)

    async def download(self, make_file: Callable[..., Path | bytes], *args: Any, name: str) -> None:
        """Make a file in a thread (:meth:`pdf_of`, :meth:`zip_of`, ...) and hand it to the browser as
        ``name``; a :class:`TangyError` is the one-line notice."""
        try:
            made = await self.in_thread(make_file, *args)
        except TangyError as exc:
            notify_error(exc)
            return
        ui.download(made, name)

    @staticmethod
    def pdf_of(pictures: list[Path], out: Path, dpi: int) -> Path:
        """One printable PDF of ``pictures``, a page each at ``dpi`` (Pillow writes it)."""
        from PIL import Image

        if not pictures:
            raise TangyError("there is nothing to print yet")
        pages = [Image.open(p).convert("RGB") for p in pictures]
        with atomic_writer(out, "wb") as handle:
            pages[0].save(handle, format="PDF", save_all=True, append_images=pages[1:], resolution=dpi)
        return out

    @staticmethod
    def zip_of(files: list[Path]) -> bytes:
        """``files`` in one zip archive, to download in one go."""
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
            for path in files:
                archive.write(path, path.name)
        return buffer.getvalue()


def register(state: AppState) -> None:
    """Each activity plugin's pages, at the addresses they asked for."""
    for page in state.app_pages():
        Page(page.title, page.path, f"Tangy: {page.title}").register(lambda page=page: plugin_page(state, page))


def plugin_page(state: AppState, page: AppPageSpec) -> None:
    header(state, page.title)
    with ui.column().classes("w-full q-pa-md gap-4"):
        try:
            page.build(PageContext(state, page.activity))
        except TangyError as exc:
            notify_error(exc)
        except Exception as exc:  # a plugin's bug: named, the rest of the app goes on
            origin = state.registry.origin_of(page)
            who = origin.plugin if origin else page.activity
            ui.label(f"The {page.title} page of plugin {who!r} failed: {type(exc).__name__}: {exc}") \
                .classes("text-negative text-lg")
