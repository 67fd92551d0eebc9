"""The passphrase guard for an app that listens beyond this computer.

On 127.0.0.1 only this computer can reach the app. On any other address every request — page,
asset, websocket — must carry the passphrase: once as ``?key=...`` in the address the app
printed at start, then as a cookie. A pure ASGI middleware, so the websocket handshake is
checked too, not only pages.

The cookie never holds the passphrase: it holds a session token, an HMAC of the passphrase
under a secret this process drew at start (so a cookie read off a tablet does not reveal the
passphrase, and every cookie lapses when the app restarts). The passphrase is compared as UTF-8
bytes after Unicode normalisation, so ``café`` typed on a tablet matches ``café`` given on a
Mac's command line. Wrong passphrases are limited per client address and each is logged,
without what was tried.
"""

from __future__ import annotations

import hashlib
import hmac
import logging
import secrets
import unicodedata
from urllib.parse import parse_qsl

from limits import RateLimitItemPerMinute
from limits.storage import MemoryStorage
from limits.strategies import MovingWindowRateLimiter
from starlette.requests import cookie_parser

from tangy_bt.app.asgi import ASGIApp, Receive, Scope, Send, client_address, guarded, header, refuse
from tangy_bt.errors import TangyError

COOKIE = "tangy_key"
LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")
MIN_PASSPHRASE = 12
#: Wrong passphrases one address may try in a minute; after that, 429 until the minute is past.
WRONG_PER_MINUTE = 5
REFUSED = (b"<!doctype html><title>Tangy</title><h1>This Tangy app needs its passphrase</h1>"
           b"<p>Open the address printed where the app was started (it ends in ?key=...).</p>")
LOG = logging.getLogger(__name__)
_SECRET = secrets.token_bytes(32)


def new_passphrase() -> str:
    return secrets.token_urlsafe(12)


def check_passphrase(passphrase: str) -> None:
    """A passphrase short enough to guess is refused before the app starts."""
    letters = len("".join(passphrase.split()))  # spaces are easy to guess: they do not count
    if letters < MIN_PASSPHRASE:
        raise TangyError(f"the passphrase has {letters} characters besides spaces; give at least {MIN_PASSPHRASE}, "
                         "or --passphrase generate")


def _utf8(text: str) -> bytes:
    return unicodedata.normalize("NFC", text).encode("utf-8")


def session_token(passphrase: str) -> str:
    """What the cookie carries: derived from the passphrase, valid for this process only."""
    return hmac.new(_SECRET, _utf8(passphrase), hashlib.sha256).hexdigest()


def _query_keys(query_string: bytes) -> list[bytes]:
    """Every ``key=`` value, percent-decoded to its bytes (latin-1 maps byte to character and
    back, so nothing is lost or decoded twice)."""
    pairs = parse_qsl(query_string.decode("latin-1"), keep_blank_values=True, encoding="latin-1")
    return [value.encode("latin-1") for name, value in pairs if name == "key"]


def _normalised(key: bytes) -> bytes:
    try:
        return _utf8(key.decode("utf-8"))
    except UnicodeDecodeError:
        return key  # cannot be a UTF-8 passphrase; compared as it is, it matches none


def _key_matches(query_string: bytes, passphrase: str) -> bool:
    wanted = _utf8(passphrase)
    return any(hmac.compare_digest(_normalised(key), wanted) for key in _query_keys(query_string))


def _token_matches(cookie_header: bytes, passphrase: str) -> bool:
    token = cookie_parser(cookie_header.decode("latin-1")).get(COOKIE, "")
    return hmac.compare_digest(token.encode("latin-1"), session_token(passphrase).encode())


def check_key(query_string: bytes, cookie_header: bytes, passphrase: str) -> bool:
    """True when the query carries the passphrase as ``key`` or the cookie a valid session token."""
    return _key_matches(query_string, passphrase) or _token_matches(cookie_header, passphrase)


class PassphraseGuard:
    def __init__(self, app: ASGIApp, passphrase: str) -> None:
        self.app = app
        self.passphrase = passphrase
        self.cookie = f"{COOKIE}={session_token(passphrase)}; Path=/; HttpOnly; SameSite=Strict".encode()
        self.wrong = MovingWindowRateLimiter(MemoryStorage())
        self.wrong_rate = RateLimitItemPerMinute(WRONG_PER_MINUTE)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if not guarded(scope):
            await self.app(scope, receive, send)
            return
        who = client_address(scope)
        if not self.wrong.test(self.wrong_rate, who):
            await refuse(scope, send, 429, "too many wrong passphrases from this address: wait a minute",
                         headers=((b"retry-after", b"60"),))
            return
        query = scope.get("query_string", b"")
        if _key_matches(query, self.passphrase):
            await self.app(scope, receive, self._with_cookie(send))
            return
        if _token_matches(header(scope, b"cookie") or b"", self.passphrase):
            await self.app(scope, receive, send)
            return
        if _query_keys(query):  # a guess; a missing or stale cookie is not one
            self.wrong.hit(self.wrong_rate, who)
            # the path as sent (still percent-encoded: a %0A cannot forge a second log line)
            LOG.warning("a wrong passphrase from %s for %s", who, scope.get("raw_path", b"/").decode("latin-1"))
        if scope["type"] == "websocket":
            await refuse(scope, send, 401, "")
            return
        await send({"type": "http.response.start", "status": 401,
                    "headers": [(b"content-type", b"text/html; charset=utf-8")]})
        await send({"type": "http.response.body", "body": REFUSED})

    def _with_cookie(self, send: Send) -> Send:
        async def with_cookie(message: dict) -> None:
            if message["type"] == "http.response.start":
                message = {**message, "headers": [*message.get("headers", []), (b"set-cookie", self.cookie)]}
            await send(message)

        return with_cookie
