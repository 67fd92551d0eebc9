"""What one client may take from the app: how many requests at once, how many a second, and
how large a body.

The app shares one event loop between every tab; a script hammering ``/`` or posting a
gigabyte to an upload address must not starve the tab that supervises a game. The whole
server's connections are capped by uvicorn itself (``limit_concurrency``, see
:mod:`tangy_bt.app.network`); these middlewares bound each client address within that.
"""

from __future__ import annotations

import math
import re
import time
from collections import Counter
from typing import Any

from limits import parse_many
from limits.storage import MemoryStorage
from limits.strategies import SlidingWindowCounterRateLimiter
from starlette.middleware.body_limit import RequestBodyLimitMiddleware

from tangy_bt.app.asgi import ASGIApp, Receive, Scope, Send, client_address, guarded, refuse

#: NiceGUI's upload route (``ui.upload`` registers one per uploader).
UPLOAD_PATH = re.compile(r"/_nicegui/client/[^/]+/upload/[^/]+")
#: A multipart body is the file plus its part headers and boundaries (a few hundred bytes), with room to spare.
MULTIPART_ALLOWANCE = 64 * 1024


class BodyLimit:
    """Refuse (413) a request body over its limit while it streams in, not after it was read:
    Starlette's body limit, which refuses a declared Content-Length over the limit before a byte
    of the body is read and a chunked body as soon as the bytes received pass it. Upload
    addresses take the largest upload, everything else ``max_bytes``; a refused request's
    connection is closed, so the rest of its body is never read either."""

    def __init__(self, app: ASGIApp, *, max_bytes: int, max_upload_bytes: int) -> None:
        self.uploads = RequestBodyLimitMiddleware(app, max_body_size=max_upload_bytes + MULTIPART_ALLOWANCE)
        self.others = RequestBodyLimitMiddleware(app, max_body_size=max_bytes)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.others(scope, receive, send)
            return
        limited = self.uploads if UPLOAD_PATH.fullmatch(scope["path"]) else self.others

        async def closing_when_refused(message: Any) -> None:
            if message["type"] == "http.response.start" and message["status"] == 413:
                message = {**message, "headers": [*message.get("headers", []), (b"connection", b"close")]}
            await send(message)

        await limited(scope, receive, closing_when_refused)


class ClientLimits:
    """Per client address: at most ``max_in_flight`` requests and open websockets at once (503),
    and at most ``request_rate`` requests (429), in the notation of the ``limits`` library,
    e.g. ``"50/second;1000/minute"``: a burst of a page's assets passes, a flood does not."""

    def __init__(self, app: ASGIApp, *, request_rate: str, max_in_flight: int) -> None:
        self.app = app
        self.rates = parse_many(request_rate)
        self.limiter = SlidingWindowCounterRateLimiter(MemoryStorage())
        self.max_in_flight = max_in_flight
        self.in_flight: Counter[str] = Counter()

    def _retry_after(self, who: str) -> str:
        reset = max(self.limiter.get_window_stats(rate, who).reset_time for rate in self.rates)
        return str(max(1, math.ceil(reset - time.time())))

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if not guarded(scope):
            await self.app(scope, receive, send)
            return
        who = client_address(scope)
        if not all(self.limiter.hit(rate, who) for rate in self.rates):
            await refuse(scope, send, 429, f"too many requests from {who}: wait a moment",
                         headers=((b"retry-after", self._retry_after(who).encode()),))
            return
        if self.in_flight[who] >= self.max_in_flight:
            await refuse(scope, send, 503, f"too many requests at once from {who}: close some tabs or wait",
                         headers=((b"retry-after", b"1"),))
            return
        self.in_flight[who] += 1
        try:
            await self.app(scope, receive, send)
        finally:
            self.in_flight[who] -= 1
            if not self.in_flight[who]:
                del self.in_flight[who]
