"""What the app's guards share: ASGI's types, the client's address, a header, and a refusal.

The guards are pure ASGI middlewares rather than FastAPI dependencies so that they see every
request before NiceGUI does — pages, assets, uploads, and the websocket handshake alike.
"""

from __future__ import annotations

from collections.abc import Awaitable, Callable, MutableMapping
from typing import Any

Scope = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Any]]
Send = Callable[[Any], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

#: Websocket close codes (RFC 6455): the policy refuses it; the server is busy, try later.
POLICY_VIOLATION = 1008
TRY_AGAIN_LATER = 1013


def guarded(scope: Scope) -> bool:
    """Requests and websockets are guarded; the server's lifespan events pass through."""
    return scope["type"] in ("http", "websocket")


def client_address(scope: Scope) -> str:
    client = scope.get("client")
    return client[0] if client else "unknown"


def header(scope: Scope, name: bytes) -> bytes | None:
    """The first header of that (lower-case) name, or None."""
    return next((value for key, value in scope.get("headers") or [] if key == name), None)


async def refuse(scope: Scope, send: Send, status: int, line: str, *,
                 headers: tuple[tuple[bytes, bytes], ...] = ()) -> None:
    """Answer with one line saying why (a websocket is closed before it opens, which the server
    answers with HTTP 403)."""
    if scope["type"] == "websocket":
        await send({"type": "websocket.close", "code": TRY_AGAIN_LATER if status in (429, 503) else POLICY_VIOLATION})
        return
    body = f"{line}\n".encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"text/plain; charset=utf-8"),
                            (b"content-length", str(len(body)).encode()), *headers]})
    await send({"type": "http.response.body", "body": body})
