"""The app answers only to its own names: the defence against DNS rebinding.

A web page from anywhere can point its own domain name at 127.0.0.1 and then talk to the app
as if it were that site; the browser then sends the *attacker's* name as the Host header. So
the Host must be one of the names the app listens on, and a websocket or a state-changing
request that says where it comes from (Origin) must come from the app's own pages.

The names: 127.0.0.1, localhost and [::1] always, and the ``--host`` given. With ``--host
0.0.0.0`` (or ``::``) the app is reached by whatever address the network gave this machine, so
any IP address is taken (a request to an IP address was not resolved through anyone's DNS),
and so are this machine's own names: its hostname, its fully qualified name and
``hostname.local`` (mDNS).
"""

from __future__ import annotations

import functools
import ipaddress
import socket
from urllib.parse import urlsplit

from tangy_bt.app.asgi import ASGIApp, Receive, Scope, Send, guarded, header, refuse

EVERY_ADDRESS = ("0.0.0.0", "::")
LOOPBACK_NAMES = ("127.0.0.1", "localhost", "::1")
#: Requests that change nothing: a foreign Origin on these is the browser's own business (CORS).
SAFE_METHODS = ("GET", "HEAD", "OPTIONS")


@functools.lru_cache(maxsize=8)  # getfqdn() may ask DNS: once per listening address
def allowed_names(listen_host: str) -> frozenset[str]:
    names = {*LOOPBACK_NAMES, listen_host.strip("[]").lower()}
    if listen_host in EVERY_ADDRESS:
        hostname = socket.gethostname()
        names |= {hostname.lower(), socket.getfqdn().lower(), f"{hostname.lower()}.local"}
    return frozenset(names)


def _is_ip_address(name: str) -> bool:
    try:
        ipaddress.ip_address(name)
    except ValueError:
        return False
    return True


def names_this_app(name: str | None, listen_host: str) -> bool:
    """Whether a host name (a Host header's or an Origin's) is one the app answers to. The app's
    guard and the emergency stop's own endpoint both ask this, so they answer to the same names."""
    if not name:
        return False
    name = name.strip("[]").lower()
    return name in allowed_names(listen_host) or (listen_host in EVERY_ADDRESS and _is_ip_address(name))


class HostGuard:
    """Refuse a foreign Host (421) and, on a websocket or a state-changing request, an Origin
    that is not the app's own page (403)."""

    def __init__(self, app: ASGIApp, *, listen_host: str) -> None:
        self.app = app
        self.listen_host = listen_host

    def host_allowed(self, host: str) -> bool:
        try:
            name = urlsplit(f"//{host}").hostname or ""
        except ValueError:  # an unclosed [IPv6 address
            return False
        return "@" not in host and names_this_app(name, self.listen_host)

    @staticmethod
    def origin_allowed(scope: Scope, host: str) -> bool:
        """No Origin (not a browser, or a same-origin GET) or exactly this Host's."""
        if scope["type"] == "http" and scope["method"] in SAFE_METHODS:
            return True
        origin = header(scope, b"origin")
        if origin is None:
            return True
        parts = urlsplit(origin.decode("latin-1"))
        return parts.scheme in ("http", "https") and parts.netloc.lower() == host.lower()

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if not guarded(scope):
            await self.app(scope, receive, send)
            return
        host = (header(scope, b"host") or b"").decode("latin-1")
        if not self.host_allowed(host):
            await refuse(scope, send, 421, f"this app does not answer to the name {host!r}: open the address it "
                                           "printed when it started")
            return
        if not self.origin_allowed(scope, host):
            await refuse(scope, send, 403, "this app takes changes only from its own pages")
            return
        await self.app(scope, receive, send)
