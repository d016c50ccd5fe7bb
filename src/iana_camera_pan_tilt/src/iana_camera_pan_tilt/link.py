"""Request/reply session with the pan/tilt firmware over a byte stream (no ROS).

The port is anything with pyserial's read(n) (returns after its own timeout), write(data) and
in_waiting; the node hands in a serial.Serial, the tests a simavr pty or a scripted fake.
"""
import time

from iana_camera_pan_tilt import protocol


class LinkError(Exception):
    """The firmware did not answer as the protocol says (timeout, repeated NAK)."""


class VersionMismatch(LinkError):
    """The firmware speaks another protocol version; commanding it would be guesswork."""

    def __init__(self, theirs):
        super().__init__('firmware speaks protocol version %d, this driver version %d' % (theirs, protocol.VERSION))
        self.theirs = theirs


class PanTiltLink:
    """Owns one port. Not thread-safe: one thread (the node's serial loop) calls everything.

    Args:
        port: pyserial-like object.
        reply_timeout: s to wait for a reply before repeating the request.
        retries: how often a request is repeated after a timeout or NAK before LinkError (settable).
        on_state: called with each protocol.State the firmware reports (solicited or not).
        clock: monotonic time source in s (tests replace it).
    """

    def __init__(self, port, reply_timeout=1.0, retries=3, on_state=None, clock=time.monotonic):
        self._port = port
        self._reply_timeout = reply_timeout
        self.retries = retries
        self._on_state = on_state
        self._clock = clock
        self._decoder = protocol.Decoder()
        self._seq = 0
        self.last_state = None
        self.naks = 0
        self.line_errors = 0

    def _next_seq(self):
        self._seq = self._seq % 255 + 1  # 0 is reserved for unsolicited firmware frames
        return self._seq

    def _handle(self, event):
        """Consumes one decoder event; returns the Frame if it is a reply worth looking at."""
        if not isinstance(event, protocol.Frame):
            self.line_errors += 1
            return None
        if event.version != protocol.VERSION:
            raise VersionMismatch(event.version)
        if event.type == protocol.STATE and len(event.payload) == protocol.STATE_SIZE:
            state = protocol.State.unpack(event.payload)
            self.last_state = state
            if self._on_state:
                self._on_state(state)
        return event

    def poll(self):
        """Reads what is waiting (at most one read timeout) and handles unsolicited frames."""
        data = self._port.read(max(1, self._port.in_waiting))
        for event in self._decoder.feed(data):
            self._handle(event)

    def request(self, frame_type, payload=b''):
        """Sends a request and returns the reply Frame (same SEQ). NAKs and timeouts are retried."""
        last_error = 'no reply'
        for _ in range(self.retries + 1):
            seq = self._next_seq()
            self._port.write(protocol.encode(frame_type, seq, payload))
            deadline = self._clock() + self._reply_timeout
            while self._clock() < deadline:
                data = self._port.read(max(1, self._port.in_waiting))
                for event in self._decoder.feed(data):
                    frame = self._handle(event)
                    if frame is None or frame.seq != seq:
                        continue
                    if frame.type == protocol.NAK:
                        self.naks += 1
                        code = frame.payload[1] if len(frame.payload) == 2 else -1
                        if code == protocol.ERR_VERSION:
                            raise VersionMismatch(frame.version)
                        last_error = 'NAK: %s' % protocol.ERROR_NAMES.get(code, 'code %d' % code)
                        deadline = 0  # repeat at once
                        break
                    return frame
        raise LinkError('request 0x%02x failed after %d tries (%s)' % (frame_type, self.retries + 1, last_error))

    def get_state(self):
        frame = self.request(protocol.GET_STATE)
        if frame.type != protocol.STATE:
            raise LinkError('GET_STATE answered with type 0x%02x' % frame.type)
        return self.last_state

    def get_config(self):
        frame = self.request(protocol.GET_CONFIG)
        if frame.type != protocol.CONFIG or len(frame.payload) != protocol.CONFIG_SIZE:
            raise LinkError('GET_CONFIG answered with type 0x%02x' % frame.type)
        return protocol.Config.unpack(frame.payload)

    def set_config(self, config):
        if not config.valid():
            raise ValueError('invalid firmware config %r' % (config,))
        self._expect_ack(self.request(protocol.SET_CONFIG, config.pack()), protocol.SET_CONFIG)

    def set_goal(self, pan_cdeg, tilt_cdeg):
        """Returns True if the firmware clamped the goal to its limits."""
        payload = protocol.set_goal(0, pan_cdeg, tilt_cdeg)[protocol.HEADER_SIZE:-protocol.CRC_SIZE]
        frame = self.request(protocol.SET_GOAL, payload)
        self._expect_ack(frame, protocol.SET_GOAL)
        return bool(frame.payload[1] & protocol.ACK_CLAMPED)

    @staticmethod
    def _expect_ack(frame, frame_type):
        if frame.type != protocol.ACK or len(frame.payload) != 2 or frame.payload[0] != frame_type:
            raise LinkError('expected ACK of 0x%02x, got type 0x%02x %s' % (frame_type, frame.type, frame.payload.hex()))
