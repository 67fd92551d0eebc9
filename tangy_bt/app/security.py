"""The passphrase guard for an app that listens beyond this computer.

On 127.0.0.1 only this computer can reach the app. On any other address every request — page,
asset, websocket — must carry the passphrase: once as ``?key=...`` in the address the app
printed at start, then as a cookie. A pure ASGI middleware, so the websocket handshake is
checked too, not only pages.
"""

from __future__ import annotations

import hmac
import secrets
from collections.abc import Awaitable, Callable, MutableMapping
from http.cookies import SimpleCookie
from typing import Any
from urllib.parse import parse_qs

COOKIE = "tangy_key"
LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")
Scope = MutableMapping[str, Any]
ASGIApp = Callable[[Scope, Callable[[], Awaitable[Any]], Callable[[Any], Awaitable[None]]], Awaitable[None]]
REFUSED = (b"<!doctype html><title>Tangy</title><h1>This Tangy app needs its passphrase</h1>"
           b"<p>Open the address printed where the app was started (it ends in ?key=...).</p>")


def new_passphrase() -> str:
    return secrets.token_urlsafe(12)


def check_key(query_string: bytes, cookie_header: bytes, passphrase: str) -> bool:
    """Whether a request carries the passphrase, as ``?key=...`` or as the app's cookie. Shared by
    the guard and the emergency stop's own endpoint, which is not behind the guard."""
    query = parse_qs(query_string.decode("latin-1"))
    if any(hmac.compare_digest(k, passphrase) for k in query.get("key", [])):
        return True
    cookie = SimpleCookie(cookie_header.decode("latin-1"))
    token = cookie[COOKIE].value if COOKIE in cookie else ""
    return hmac.compare_digest(token, passphrase)


class PassphraseGuard:
    def __init__(self, app: ASGIApp, passphrase: str) -> None:
        self.app = app
        self.passphrase = passphrase

    def _given(self, scope: Scope) -> tuple[bool, bool]:
        """(allowed, from the query string)."""
        query = scope.get("query_string", b"")
        if check_key(query, b"", self.passphrase):
            return True, True
        headers = dict(scope.get("headers") or [])
        return check_key(b"", headers.get(b"cookie", b""), self.passphrase), False

    async def __call__(self, scope: Scope, receive: Callable[[], Awaitable[Any]],
                       send: Callable[[Any], Awaitable[None]]) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        allowed, from_query = self._given(scope)
        if not allowed:
            if scope["type"] == "websocket":
                await send({"type": "websocket.close", "code": 1008})
                return
            await send({"type": "http.response.start", "status": 401,
                        "headers": [(b"content-type", b"text/html; charset=utf-8")]})
            await send({"type": "http.response.body", "body": REFUSED})
            return
        if not from_query:
            await self.app(scope, receive, send)
            return

        async def with_cookie(message: Any) -> None:
            if message["type"] == "http.response.start":
                cookie = f"{COOKIE}={self.passphrase}; Path=/; HttpOnly; SameSite=Strict".encode()
                message = {**message, "headers": [*message.get("headers", []), (b"set-cookie", cookie)]}
            await send(message)

        await self.app(scope, receive, with_cookie)
