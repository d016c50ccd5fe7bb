"""A real browser gets in with ?token= once and then by the cookie alone; without it, it gets 401."""
import os
import sys

import pytest

from fixture_server import FixtureServer

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "integration"))
import cdp  # noqa: E402

TOKEN = "0123456789abcdef-test"
CONNECTED = ("window.ianaUi && window.ianaUi.hasMap() &&"
             " document.getElementById('conn-state').dataset.state === 'connected'")

pytestmark = pytest.mark.skipif(not os.path.exists(cdp.CHROMIUM),
                                reason="needs Debian's chromium (scripts/apt-packages.txt)")


def test_token_then_cookie_in_chromium():
    server = FixtureServer("--token", TOKEN)
    browser = cdp.Browser()
    try:
        base = "http://127.0.0.1:%d/" % server.port
        browser.navigate(base)
        browser.wait_for("document.body && document.body.innerText.includes('wrong token')")
        browser.navigate(base + "?token=" + TOKEN)
        browser.wait_for(CONNECTED)
        browser.navigate(base)  # the HttpOnly cookie now carries the token, page and WebSocket
        browser.wait_for(CONNECTED)
    finally:
        browser.close()
        server.stop()
