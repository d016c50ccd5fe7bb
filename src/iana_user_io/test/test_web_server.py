"""The live server's security rules: Host, Origin, token, static files, frame size limits."""
import http.client

import pytest

from fixture_server import FixtureServer
from iana_user_io.web_server import (ConfigError, Guard, ServerConfig, split_host,
                                     validate_config)
from ws_client import HandshakeError, WsClient

TOKEN = "0123456789abcdef-test"


@pytest.fixture(scope="module")
def open_server():
    server = FixtureServer()
    yield server
    server.stop()


@pytest.fixture(scope="module")
def token_server():
    server = FixtureServer("--token", TOKEN)
    yield server
    server.stop()


def get(port, path, headers=None):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
    conn.request("GET", path, headers=headers or {})
    response = conn.getresponse()
    body = response.read()
    conn.close()
    return response, body


def handshake_status(port, path="/ws", headers=None):
    try:
        WsClient("127.0.0.1", port, path=path, headers=headers).close()
        return 101
    except HandshakeError as error:
        return int(error.status.split()[1])


def test_page_and_assets_are_served_with_security_headers(open_server):
    response, body = get(open_server.port, "/")
    assert response.status == 200 and b"<canvas" in body
    assert "default-src 'self'" in response.getheader("Content-Security-Policy")
    assert response.getheader("X-Content-Type-Options") == "nosniff"
    response, body = get(open_server.port, "/app.js")
    assert response.status == 200 and response.getheader("Content-Type").startswith("text/javascript")


@pytest.mark.parametrize("path", ["/../package.xml", "/%2e%2e/package.xml", "/www/app.js",
                                  "/nothing.html", "/app.js/x"])
def test_only_page_files_are_served(open_server, path):
    response, _ = get(open_server.port, path)
    assert response.status == 404


def test_foreign_host_is_refused_without_token(open_server):
    # A DNS-rebinding page reaches 127.0.0.1 under its own host name.
    response, _ = get(open_server.port, "/", {"Host": "evil.example:%d" % open_server.port})
    assert response.status == 403
    assert handshake_status(open_server.port, headers={"Host": "evil.example"}) == 403


def test_websocket_origin_check(open_server):
    port = open_server.port
    assert handshake_status(port, headers={"Origin": "http://127.0.0.1:%d" % port}) == 101
    assert handshake_status(port) == 101  # no Origin: not a browser
    assert handshake_status(port, headers={"Origin": "http://evil.example"}) == 403
    assert handshake_status(port, headers={"Origin": "http://127.0.0.1:1"}) == 403
    # An opaque "null" origin (sandboxed frame, file://): autobahn itself refuses it with 400.
    assert handshake_status(port, headers={"Origin": "null"}) in (400, 403)


def test_token_is_required_for_page_and_websocket(token_server):
    port = token_server.port
    assert get(port, "/")[0].status == 401
    assert get(port, "/?token=wrong-token-000000")[0].status == 401
    response, _ = get(port, "/?token=" + TOKEN)
    assert response.status == 200
    cookie = response.getheader("Set-Cookie")
    assert "iana_token=" in cookie and "HttpOnly" in cookie and "SameSite=strict" in cookie
    assert get(port, "/app.js", {"Cookie": "iana_token=" + TOKEN})[0].status == 200
    assert handshake_status(port) == 401
    assert handshake_status(port, path="/ws?token=nope") == 401
    assert handshake_status(port, path="/ws?token=" + TOKEN) == 101
    assert handshake_status(port, headers={"Cookie": "a=b; iana_token=" + TOKEN}) == 101
    # With a token, other host names are fine (the LAN address of the robot).
    assert handshake_status(port, path="/ws?token=" + TOKEN,
                            headers={"Host": "iana.local"}) == 101


def test_unsafe_configurations_are_refused():
    with pytest.raises(ConfigError):
        validate_config(ServerConfig(host="0.0.0.0", token=None))
    with pytest.raises(ConfigError):
        validate_config(ServerConfig(host="192.168.1.20", token=""))
    with pytest.raises(ConfigError):
        validate_config(ServerConfig(host="127.0.0.1", token="short"))
    validate_config(ServerConfig(host="0.0.0.0", token=TOKEN))
    validate_config(ServerConfig(host="::1"))


def test_host_parsing_and_guard():
    assert split_host("LocalHost:8080") == "localhost"
    assert split_host("[::1]:8080") == "::1"
    assert split_host("127.0.0.1") == "127.0.0.1"
    guard = Guard(ServerConfig(allowed_origins=["https://iana.example.org/"]))
    assert guard.check("localhost:8080", None) is None
    assert guard.check(None, None)[0] == 403
    assert guard.check_origin("https://iana.example.org", "localhost:8080") is None
    assert guard.check_origin("ftp://localhost:8080", "localhost:8080") is not None


def test_oversized_frames(open_server):
    client = WsClient("127.0.0.1", open_server.port)
    client.recv_until(lambda m: m["type"] == "hello")
    # Above the protocol limit but below the hard limit: an error reply, the connection stays.
    client.send_text('{"v":1,"type":"ping","pad":"%s"}' % ("x" * 10000))
    assert client.recv_until(lambda m: m["type"] == "error")["code"] == "too_large"
    client.send_text('{"v":1,"type":"ping","id":1}')
    assert client.recv_until(lambda m: m["type"] == "pong")["id"] == 1
    # Above the hard limit: autobahn fails the connection.
    client.send_text("x" * 70000)
    with pytest.raises((ConnectionError, OSError)):
        client.recv_until(lambda m: False)
    client.close()
    assert open_server.alive()


def test_live_rate_limit(open_server):
    client = WsClient("127.0.0.1", open_server.port)
    client.recv_until(lambda m: m["type"] == "hello")
    for i in range(100):
        client.send_text('{"v":1,"type":"ping","id":%d}' % i)
    replies = []
    client.sock.settimeout(1.0)
    try:
        while True:
            replies.append(client.recv_message())
    except OSError:
        pass
    pongs = [m for m in replies if m["type"] == "pong"]
    limited = [m for m in replies if m["type"] == "error" and m["code"] == "rate_limited"]
    # The default burst is 40; the 100 frames arrive within a fraction of a second.
    assert 40 <= len(pongs) < 100 and len(limited) >= 1
    client.close()
