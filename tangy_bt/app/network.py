"""Who the app lets in, in what order: the guards around every request, and the web server's own
bound on connections.

Outermost first: the client limits (so a flood is turned away before anything else is done for
it), the Host and Origin check, the passphrase (when one is set), the body limit, then NiceGUI.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI

from tangy_bt.app.hosts import HostGuard
from tangy_bt.app.limits import BodyLimit, ClientLimits
from tangy_bt.app.security import PassphraseGuard
from tangy_bt.app.state import AppSettings


def install_guards(app: FastAPI, settings: AppSettings) -> None:
    # Starlette wraps the last middleware added around the others: add them innermost first.
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes, max_upload_bytes=settings.max_upload_bytes)
    if settings.passphrase:
        app.add_middleware(PassphraseGuard, passphrase=settings.passphrase)
    app.add_middleware(HostGuard, listen_host=settings.host)
    app.add_middleware(ClientLimits, request_rate=settings.request_rate,
                       max_in_flight=settings.max_client_requests)


def server_options(settings: AppSettings) -> dict[str, Any]:
    """uvicorn's options: past ``max_connections`` open connections, every client gets 503."""
    return {"limit_concurrency": settings.max_connections}
