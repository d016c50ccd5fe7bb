"""HTTP (the page) and WebSocket (the protocol) on one port, with Twisted + Autobahn (no ROS).

Security model (docs/ui-protocol.md, "Security"):
* a token is required whenever one is configured, and always when the bind address is not loopback;
  it is accepted as `?token=` or as the `iana_token` cookie the page request sets;
* without a token, only loopback Host headers are served, which stops DNS-rebinding pages;
* a WebSocket handshake that carries an Origin must come from the page's own origin (or a listed
  one), so other web sites open in the user's browser cannot drive the robot;
* only the files in www/ are served, with a strict Content-Security-Policy.
"""
import hmac
import ipaddress
import mimetypes
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple
from urllib.parse import urlsplit

from autobahn.twisted.resource import WebSocketResource
from autobahn.twisted.websocket import WebSocketServerFactory, WebSocketServerProtocol
from autobahn.websocket.types import ConnectionDeny
from twisted.web.resource import Resource
from twisted.web.server import Site

from iana_user_io.hub import UiHub

COOKIE_NAME = "iana_token"
LOOPBACK_NAMES = ("localhost", "127.0.0.1", "::1")
STATIC_SUFFIXES = (".html", ".js", ".css", ".png", ".svg", ".ico")
SECURITY_HEADERS = {
    b"Content-Security-Policy": b"default-src 'self'; img-src 'self' data:; connect-src 'self'; "
                                b"frame-ancestors 'none'; base-uri 'none'; form-action 'none'",
    b"X-Content-Type-Options": b"nosniff",
    b"Referrer-Policy": b"no-referrer",
    b"Cache-Control": b"no-store",
}


@dataclass
class ServerConfig:
    """Where and how the UI listens.

    Args:
        host: bind address ("127.0.0.1" keeps the UI on this machine).
        port: TCP port (0 = any free port, for tests).
        token: shared secret, or None; required when `host` is not loopback.
        www_dir: directory of the page's static files.
        allowed_origins: extra Origins allowed on the WebSocket (e.g. "https://robot.example.org").
        hard_frame_limit: frames above this many bytes fail the connection (autobahn);
            frames between the protocol limit and this get a too_large error reply instead.
    """

    host: str = "127.0.0.1"
    port: int = 8080
    token: Optional[str] = None
    www_dir: str = ""
    allowed_origins: List[str] = field(default_factory=list)
    hard_frame_limit: int = 65536


class ConfigError(ValueError):
    """A configuration the server refuses to run with (e.g. a public bind without a token)."""


def is_loopback(host: str) -> bool:
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def validate_config(config: ServerConfig) -> None:
    """Raises ConfigError unless the configuration is safe to serve."""
    if not is_loopback(config.host) and not config.token:
        raise ConfigError("binding to %s (not loopback) needs a token (param token or token_file)"
                          % config.host)
    if config.token is not None and len(config.token) < 16:
        raise ConfigError("the token must be at least 16 characters")
    if not 0 <= config.port <= 65535:
        raise ConfigError("port %d out of range" % config.port)


def read_token_file(path: str) -> str:
    """The token in `path` (first line, stripped); raises ConfigError if missing or empty."""
    try:
        with open(os.path.expanduser(path), encoding="utf-8") as handle:
            token = handle.readline().strip()
    except OSError as error:
        raise ConfigError("cannot read token_file %s: %s" % (path, error))
    if not token:
        raise ConfigError("token_file %s is empty" % path)
    return token


def split_host(host_header: str) -> str:
    """The host name of a Host header value, without port and IPv6 brackets."""
    host = host_header.strip().lower()
    if host.startswith("["):
        return host[1:host.find("]")] if "]" in host else host
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


class Guard:
    """The token, Host and Origin rules shared by the HTTP and WebSocket paths."""

    def __init__(self, config: ServerConfig):
        self._token = config.token
        self._origins = {origin.rstrip("/").lower() for origin in config.allowed_origins}

    @property
    def needs_token(self) -> bool:
        return bool(self._token)

    def check(self, host_header: Optional[str], token: Optional[str]) -> Optional[Tuple[int, str]]:
        """Returns (HTTP status, reason) if the request must be refused, else None."""
        if self._token:
            if token is None or not hmac.compare_digest(token.encode(), self._token.encode()):
                return 401, "missing or wrong token"
        elif host_header is None or split_host(host_header) not in LOOPBACK_NAMES:
            return 403, "only loopback host names are served without a token"
        return None

    def check_origin(self, origin: Optional[str], host_header: Optional[str]) -> Optional[str]:
        """Returns why a WebSocket Origin is refused, or None. No Origin = not a browser: allowed."""
        if origin is None:
            return None
        origin = origin.rstrip("/").lower()
        if origin in self._origins:
            return None
        parts = urlsplit(origin)
        if host_header and parts.scheme in ("http", "https") and \
                parts.netloc == host_header.strip().lower():
            return None
        return "origin %s is not allowed" % origin[:80]


def load_static(www_dir: str) -> Dict[bytes, Tuple[bytes, bytes]]:
    """Reads the page's files into memory: name -> (content, content type). Only STATIC_SUFFIXES."""
    files = {}
    for name in sorted(os.listdir(www_dir)):
        path = os.path.join(www_dir, name)
        if os.path.isfile(path) and name.endswith(STATIC_SUFFIXES):
            with open(path, "rb") as handle:
                content = handle.read()
            kind = mimetypes.guess_type(name)[0] or "application/octet-stream"
            if kind.startswith("text/") or kind.endswith("javascript"):
                kind += "; charset=utf-8"
            files[name.encode()] = (content, kind.encode())
    if b"index.html" not in files:
        raise ConfigError("no index.html in %s" % www_dir)
    return files


def _request_token(request) -> Optional[str]:
    values = request.args.get(b"token")
    if values:
        return values[0].decode("utf-8", "replace")
    cookie = request.getCookie(COOKIE_NAME.encode())
    return cookie.decode("utf-8", "replace") if cookie else None


class _Refusal(Resource):
    isLeaf = True

    def __init__(self, status: int, reason: str):
        super().__init__()
        self._status, self._reason = status, reason

    def render(self, request):
        request.setResponseCode(self._status)
        request.setHeader(b"Content-Type", b"text/plain; charset=utf-8")
        return (self._reason + "\n").encode()


class _StaticFile(Resource):
    isLeaf = True

    def __init__(self, content: bytes, content_type: bytes, set_cookie: Optional[str]):
        super().__init__()
        self._content, self._type, self._cookie = content, content_type, set_cookie

    def render_GET(self, request):
        request.setHeader(b"Content-Type", self._type)
        for name, value in SECURITY_HEADERS.items():
            request.setHeader(name, value)
        if self._cookie and request.args.get(b"token"):
            request.addCookie(COOKIE_NAME.encode(), self._cookie.encode(), path=b"/",
                              httpOnly=True, sameSite="strict")
        return self._content

    def render_HEAD(self, request):
        return self.render_GET(request)


class UiRoot(Resource):
    """`/` and `/<file>` serve www/, `/ws` is the WebSocket; everything passes the Guard first."""

    def __init__(self, guard: Guard, files, websocket: Resource, token: Optional[str]):
        super().__init__()
        self._guard, self._files, self._ws, self._token = guard, files, websocket, token

    def getChild(self, name, request):
        refusal = self._guard.check(_header(request, b"host"), _request_token(request))
        if refusal is not None:
            return _Refusal(*refusal)
        if request.postpath:
            return _Refusal(404, "not found")
        if name == b"ws":
            return self._ws
        entry = self._files.get(name or b"index.html")
        if entry is None:
            return _Refusal(404, "not found")
        return _StaticFile(entry[0], entry[1], self._token)


def _header(request, name: bytes) -> Optional[str]:
    value = request.getHeader(name)
    return value.decode("latin-1") if value is not None else None


class UiWebSocket(WebSocketServerProtocol):
    """One page connection; everything it receives goes to the hub, which never raises."""

    def onConnect(self, request):
        host = request.headers.get("host")
        token = request.params.get("token", [None])[0]
        if token is None:
            token = _cookie(request.headers.get("cookie", ""), COOKIE_NAME)
        guard = self.factory.guard
        refusal = guard.check(host, token)
        if refusal is not None:
            raise ConnectionDeny(refusal[0], refusal[1])
        reason = guard.check_origin(request.headers.get("origin"), host)
        if reason is not None:
            raise ConnectionDeny(403, reason)
        self.peer = request.peer
        return None

    def onOpen(self):
        self.factory.hub.add_client(self)

    def onMessage(self, payload, isBinary):
        self.factory.hub.handle_frame(self, payload, isBinary)

    def onClose(self, wasClean, code, reason):
        self.factory.hub.remove_client(self)

    # hub.Client interface
    def send_text(self, text: str) -> None:
        self.sendMessage(text.encode("utf-8"), False)

    def buffered_bytes(self) -> int:
        transport = self.transport
        if transport is None:
            return 0
        # Twisted's FileDescriptor keeps unsent data in dataBuffer plus a list of pending chunks.
        return len(getattr(transport, "dataBuffer", b"")) + getattr(transport, "_tempDataLen", 0)

    def close(self, code: int, reason: str) -> None:
        self.sendClose(code, reason)


def _cookie(header: str, name: str) -> Optional[str]:
    for part in header.split(";"):
        key, _, value = part.strip().partition("=")
        if key == name:
            return value
    return None


def build_site(config: ServerConfig, hub: UiHub) -> Site:
    """The Twisted Site serving page and WebSocket; raises ConfigError for unsafe configurations."""
    validate_config(config)
    guard = Guard(config)
    factory = WebSocketServerFactory()
    factory.protocol = UiWebSocket
    factory.hub = hub
    factory.guard = guard
    factory.setProtocolOptions(
        maxFramePayloadSize=config.hard_frame_limit,
        maxMessagePayloadSize=config.hard_frame_limit,
        openHandshakeTimeout=5.0,
        closeHandshakeTimeout=2.0,
        autoPingInterval=10.0,  # detects phones that dropped off Wi-Fi
        autoPingTimeout=10.0,
        # permessage-deflate would let a small frame inflate to a huge message; keep it off.
        perMessageCompressionAccept=lambda offers: None)
    root = UiRoot(guard, load_static(config.www_dir), WebSocketResource(factory), config.token)
    site = Site(root)
    site.displayTracebacks = False
    return site


def listen(config: ServerConfig, hub: UiHub, reactor=None):
    """Starts listening; returns the Twisted port (port.getHost().port is the bound port)."""
    if reactor is None:
        from twisted.internet import reactor
    return reactor.listenTCP(config.port, build_site(config, hub), interface=config.host)
