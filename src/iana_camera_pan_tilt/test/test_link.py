"""PanTiltLink's retry, NAK and version handling against a scripted port (no simulator)."""
import pytest

from iana_camera_pan_tilt import protocol as p
from iana_camera_pan_tilt.link import LinkError, PanTiltLink, VersionMismatch


class FakeClock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


class ScriptedPort:
    """Answers each written frame with reply(frame) -> bytes; each read advances the clock 10 ms."""

    def __init__(self, reply, clock):
        self._reply = reply
        self._clock = clock
        self._out = bytearray()
        self.written = []

    @property
    def in_waiting(self):
        return len(self._out)

    def write(self, data):
        (frame,) = p.Decoder().feed(data)
        self.written.append(frame)
        self._out += self._reply(frame, len(self.written))

    def read(self, n):
        self._clock.t += 0.01
        data, self._out = bytes(self._out[:n]), self._out[n:]
        return data


def state_reply(frame, version=p.VERSION):
    return p.encode(p.STATE, frame.seq, p.State(9000, 9000, 9000, 9000, 0, 0).pack(), version=version)


def test_nak_then_success_is_retried():
    clock = FakeClock()

    def reply(frame, n):
        return p.encode(p.NAK, frame.seq, bytes([frame.type, p.ERR_CRC])) if n == 1 else state_reply(frame)

    link = PanTiltLink(ScriptedPort(reply, clock), reply_timeout=0.5, retries=2, clock=clock)
    assert link.get_state().pan_cur == 9000
    assert link.naks == 1


def test_silence_raises_after_the_retries():
    clock = FakeClock()
    port = ScriptedPort(lambda f, n: b'', clock)
    link = PanTiltLink(port, reply_timeout=0.2, retries=2, clock=clock)
    with pytest.raises(LinkError):
        link.get_state()
    assert len(port.written) == 3


def test_reply_with_other_seq_is_not_taken_for_ours():
    clock = FakeClock()

    def reply(frame, n):
        stale = p.encode(p.ACK, (frame.seq + 7) % 256, bytes([p.SET_GOAL, 0]))
        return stale + p.encode(p.ACK, frame.seq, bytes([p.SET_GOAL, p.ACK_CLAMPED]))

    link = PanTiltLink(ScriptedPort(reply, clock), clock=clock)
    assert link.set_goal(0, 18000) is True


def test_version_mismatch_is_reported():
    clock = FakeClock()
    link = PanTiltLink(ScriptedPort(lambda f, n: state_reply(f, version=2), clock), clock=clock)
    with pytest.raises(VersionMismatch) as e:
        link.get_state()
    assert e.value.theirs == 2 and 'version 2' in str(e.value)


def test_nak_version_is_reported():
    clock = FakeClock()
    link = PanTiltLink(ScriptedPort(lambda f, n: p.encode(p.NAK, f.seq, bytes([f.type, p.ERR_VERSION])), clock),
                       clock=clock)
    with pytest.raises(VersionMismatch):
        link.get_state()


def test_unsolicited_states_reach_the_callback_and_garbage_is_counted():
    clock = FakeClock()
    seen = []

    def reply(frame, n):
        return b'\x13\xa5\x99' + p.encode(p.STATE, 0, p.State(1, 2, 3, 4, 0, 0).pack()) + state_reply(frame)

    link = PanTiltLink(ScriptedPort(reply, clock), on_state=seen.append, clock=clock)
    link.get_state()
    assert [s.pan_cur for s in seen] == [1, 9000]
    assert link.line_errors >= 1


def test_invalid_config_is_not_sent():
    clock = FakeClock()
    port = ScriptedPort(lambda f, n: b'', clock)
    with pytest.raises(ValueError):
        PanTiltLink(port, clock=clock).set_config(p.Config(10, 5, 0, 0, 1, 0, 0))
    assert port.written == []
