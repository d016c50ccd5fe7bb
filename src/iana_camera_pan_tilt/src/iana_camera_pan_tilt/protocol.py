"""Host side of the pan/tilt serial protocol (firmware/pan_tilt/PROTOCOL.md).

Mirrors firmware/pan_tilt/include/pan_tilt_protocol.h byte for byte; the PROTOCOL.md example
frames are test vectors for both. Angles on the wire are servo centidegrees (0..18000).
"""
import struct
from dataclasses import dataclass

START = 0xA5
VERSION = 1
HEADER_SIZE = 5
MAX_PAYLOAD = 16
CRC_SIZE = 2
MAX_FRAME = HEADER_SIZE + MAX_PAYLOAD + CRC_SIZE

SET_GOAL = 0x01
GET_STATE = 0x02
SET_CONFIG = 0x03
GET_CONFIG = 0x04
ACK = 0x81
NAK = 0x82
STATE = 0x83
CONFIG = 0x84

ERR_NONE = 0
ERR_CRC = 1
ERR_VERSION = 2
ERR_LENGTH = 3
ERR_TYPE = 4
ERR_VALUE = 5
ERR_OVERFLOW = 6
ERROR_NAMES = {
    ERR_NONE: 'none', ERR_CRC: 'bad checksum', ERR_VERSION: 'protocol version mismatch',
    ERR_LENGTH: 'bad length', ERR_TYPE: 'unknown frame type', ERR_VALUE: 'invalid value',
    ERR_OVERFLOW: 'receive buffer overrun',
}

ACK_CLAMPED = 0x01

STATE_MOVING = 0x01
STATE_WATCHDOG = 0x02
STATE_CLAMPED = 0x04
STATE_NO_GOAL = 0x08

SERVO_MAX_CDEG = 18000
STATE_SIZE = 10
CONFIG_SIZE = 14


def crc16(data):
    """CRC-16/CCITT-FALSE: polynomial 0x1021, init 0xFFFF, no reflection (check value 0x29B1)."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


@dataclass(frozen=True)
class Frame:
    type: int
    seq: int
    payload: bytes = b''
    version: int = VERSION


@dataclass(frozen=True)
class State:
    """Firmware state; angles in servo centidegrees."""
    pan_cur: int
    tilt_cur: int
    pan_goal: int
    tilt_goal: int
    flags: int
    rx_errors: int

    def pack(self):
        return struct.pack('<HHHHBB', self.pan_cur, self.tilt_cur, self.pan_goal, self.tilt_goal,
                           self.flags, self.rx_errors)

    @classmethod
    def unpack(cls, payload):
        return cls(*struct.unpack('<HHHHBB', payload))


@dataclass(frozen=True)
class Config:
    """Firmware configuration; angles in servo centidegrees, times in ms."""
    pan_min: int
    pan_max: int
    tilt_min: int
    tilt_max: int
    slew_cdeg_per_s: int
    watchdog_ms: int
    report_ms: int

    def pack(self):
        return struct.pack('<7H', self.pan_min, self.pan_max, self.tilt_min, self.tilt_max,
                           self.slew_cdeg_per_s, self.watchdog_ms, self.report_ms)

    @classmethod
    def unpack(cls, payload):
        return cls(*struct.unpack('<7H', payload))

    def valid(self):
        return (self.pan_min <= self.pan_max <= SERVO_MAX_CDEG
                and self.tilt_min <= self.tilt_max <= SERVO_MAX_CDEG and self.slew_cdeg_per_s > 0)


def encode(frame_type, seq, payload=b'', version=VERSION):
    """Returns the complete frame as bytes."""
    payload = bytes(payload)
    if len(payload) > MAX_PAYLOAD:
        raise ValueError('payload of %d bytes exceeds %d' % (len(payload), MAX_PAYLOAD))
    body = bytes([len(payload), version, frame_type, seq & 0xFF]) + payload
    return bytes([START]) + body + struct.pack('<H', crc16(body))


def set_goal(seq, pan_cdeg, tilt_cdeg):
    return encode(SET_GOAL, seq, struct.pack('<HH', pan_cdeg, tilt_cdeg))


def get_state(seq):
    return encode(GET_STATE, seq)


def set_config(seq, config):
    return encode(SET_CONFIG, seq, config.pack())


def get_config(seq):
    return encode(GET_CONFIG, seq)


class Decoder:
    """Streaming decoder with resynchronisation, the same algorithm as pt_decoder in the firmware.

    feed() returns a list of events: Frame objects and integer error codes (ERR_CRC, ERR_LENGTH).
    A rejected candidate drops only its start byte, so a frame that began inside it is still found.
    """

    def __init__(self):
        self._buf = bytearray()
        self.garbage = 0

    def feed(self, data):
        events = []
        for byte in bytes(data):
            if len(self._buf) >= MAX_FRAME:
                # Cannot happen with the poll loop below; kept so a bug cannot grow the buffer.
                del self._buf[0]
            self._buf.append(byte)
            events.extend(self._poll())
        return events

    def _poll(self):
        events = []
        while True:
            skip = 0
            while skip < len(self._buf) and self._buf[skip] != START:
                skip += 1
            if skip:
                self.garbage += skip
                del self._buf[:skip]
            if len(self._buf) < 2:
                return events
            length = self._buf[1]
            if length > MAX_PAYLOAD:
                del self._buf[0]
                events.append(ERR_LENGTH)
                continue
            total = HEADER_SIZE + length + CRC_SIZE
            if len(self._buf) < total:
                return events
            crc = self._buf[total - 2] | (self._buf[total - 1] << 8)
            if crc16(self._buf[1:total - CRC_SIZE]) != crc:
                del self._buf[0]
                events.append(ERR_CRC)
                continue
            events.append(Frame(type=self._buf[3], seq=self._buf[4],
                                payload=bytes(self._buf[HEADER_SIZE:total - CRC_SIZE]), version=self._buf[2]))
            del self._buf[:total]
