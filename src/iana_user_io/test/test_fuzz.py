"""Fuzzing a running server with thousands of random and malformed frames.

The server must stay up, answer every well-formed text frame with exactly one ack / pong / error,
and keep its memory bounded. Seeded, so a failure can be replayed.
"""
import json
import random
import socket
import string

import pytest

from fixture_server import FixtureServer
from ws_client import OP_BINARY, OP_CLOSE, OP_PING, OP_TEXT, WsClient

SEED = 20261213
FRAMES_PER_ROUND = 500
ROUNDS = 8
# Generous: the fixture server's RSS is ~40 MB; a leak of even 1 kB per frame would show as 4 MB.
MAX_RSS_GROWTH_KIB = 24 * 1024

VALID = [
    {"v": 1, "type": "explore", "seconds": 60},
    {"v": 1, "type": "explore_random", "seconds": 5},
    {"v": 1, "type": "go_to", "x": 0.5, "y": 0.3, "yaw": 0.1},
    {"v": 1, "type": "go_to_label", "label": "5.2C"},
    {"v": 1, "type": "person_name", "person_id": 3, "name": "Ada"},
    {"v": 1, "type": "cancel", "task_id": 7},
    {"v": 1, "type": "ping"},
]


def random_value(rng, depth=0):
    choice = rng.randrange(12)
    if choice == 0:
        return rng.randint(-2 ** 70, 2 ** 70)
    if choice == 1:
        return rng.uniform(-1e6, 1e6)
    if choice == 2:
        alphabet = string.printable + "\u202e\u00e9\x00\x7f"
        return "".join(rng.choice(alphabet) for _ in range(rng.randrange(80)))
    if choice == 3:
        return None
    if choice == 4:
        return rng.choice([True, False])
    if choice == 5 and depth < 4:
        return [random_value(rng, depth + 1) for _ in range(rng.randrange(5))]
    if choice == 6 and depth < 4:
        return {(random_value(rng, 5) if rng.random() < 0.2 else rng.choice("abvxyz")):
                random_value(rng, depth + 1) for _ in range(rng.randrange(4))}
    if choice == 7:
        return rng.choice([0, -1, 1, 2 ** 31, 2 ** 32, 1e-320, 3600.0001])
    return rng.choice(["go_to", "explore", "ping", "", "5.2C", "map"])


def mutated_message(rng):
    msg = dict(rng.choice(VALID))
    for _ in range(rng.randrange(1, 4)):
        op = rng.randrange(4)
        keys = list(msg)
        if op == 0 and keys:
            del msg[rng.choice(keys)]
        elif op == 1:
            msg[rng.choice(keys + ["id", "extra", "v", "type"])] = random_value(rng)
        elif op == 2:
            msg[rng.choice(["id", "x", "seconds"])] = rng.randint(-5, 5)
        else:
            msg = random_value(rng)
            break
    text = json.dumps(msg, default=str) if not isinstance(msg, str) else msg
    # Sometimes corrupt the text itself: truncate or splice in raw JSON oddities.
    roll = rng.random()
    if roll < 0.15:
        text = text[:rng.randrange(len(text) + 1)]
    elif roll < 0.25:
        cut = rng.randrange(len(text) + 1)
        text = text[:cut] + rng.choice(["NaN", "1e400", "-Infinity", "[" * 50, '"\\ud800"', "}"]) + text[cut:]
    return text


def send_round(port, rng):
    """Sends FRAMES_PER_ROUND well-formed text frames; returns the replies (one per frame)."""
    client = WsClient("127.0.0.1", port)
    client.recv_until(lambda m: m["type"] == "hello")
    count = 0
    for _ in range(FRAMES_PER_ROUND):
        roll = rng.random()
        if roll < 0.03:
            client.send_frame(OP_PING, b"p")  # control frames are not protocol messages
            continue
        if roll < 0.06:
            client.send_frame(OP_BINARY, bytes(rng.randrange(256) for _ in range(rng.randrange(64))))
        else:
            client.send_text(mutated_message(rng))
        count += 1
    replies = []
    while len(replies) < count:
        msg = client.recv_message()
        if msg["type"] in ("ack", "error", "pong"):
            replies.append(msg)
    client.close()
    return replies


def protocol_violation(port, rng):
    """Byte-level garbage: frames RFC 6455 forbids. The server must drop the connection, nothing more."""
    client = WsClient("127.0.0.1", port)
    kind = rng.randrange(5)
    if kind == 0:
        client.send_frame(OP_TEXT, b"\xff\xfe\xfd")  # invalid UTF-8 in a text frame
    elif kind == 1:
        client.send_frame(OP_TEXT, b"{}", mask=False)  # clients must mask
    elif kind == 2:
        client.send_frame(OP_TEXT, b"{}", rsv=3)  # reserved bits without an extension
    elif kind == 3:
        client.send_frame(0x3, b"x")  # reserved opcode
    else:
        client.send_frame(OP_CLOSE, b"\x03")  # close payload of 1 byte
    client.sock.settimeout(3.0)
    try:
        while True:
            client.recv_message()
    except (ConnectionError, OSError, ValueError):
        pass
    client.sock.close()


def raw_garbage(port, rng):
    sock = socket.create_connection(("127.0.0.1", port), timeout=3)
    sock.sendall(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 2000))))
    sock.shutdown(socket.SHUT_WR)  # EOF: an HTTP parser waiting for more must give up now
    sock.settimeout(3.0)
    try:
        sock.recv(4096)
    except OSError:
        pass
    sock.close()


@pytest.fixture()
def server():
    # A high message rate so that the validator, not the rate limiter, sees every frame.
    server = FixtureServer("--rate-per-sec", "100000")
    yield server
    server.stop()


def test_server_survives_fuzzing_with_bounded_memory(server):
    rng = random.Random(SEED)
    warm = send_round(server.port, rng)  # first round: imports, caches, allocator pools
    assert len(warm) > 0
    start_rss = server.rss_kib()
    codes = set()
    total = 0
    for _ in range(ROUNDS):
        replies = send_round(server.port, rng)
        total += len(replies)
        codes.update(m.get("code") for m in replies if m["type"] == "error")
        for _ in range(3):
            protocol_violation(server.port, rng)
            raw_garbage(server.port, rng)
        assert server.alive()
    growth = server.rss_kib() - start_rss
    print("fuzz: %d frames answered, RSS growth %d KiB, error codes %s" % (total, growth, sorted(codes)))
    assert total >= ROUNDS * FRAMES_PER_ROUND * 0.9
    # The mutations reach many validation rules, not just the JSON parser.
    assert {"bad_json", "unexpected_field", "missing_field", "wrong_type"} <= codes
    assert growth < MAX_RSS_GROWTH_KIB
    # Still serving normal clients.
    client = WsClient("127.0.0.1", server.port)
    client.recv_until(lambda m: m["type"] == "hello")
    client.send_text('{"v":1,"type":"ping","id":42}')
    assert client.recv_until(lambda m: m["type"] == "pong")["id"] == 42
    client.close()
