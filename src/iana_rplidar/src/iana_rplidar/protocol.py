"""RPLidar A1 serial protocol (host and device side), ROS-free.

Request `A5 cmd [size payload checksum]`; response descriptor `A5 5A len|mode<<30 type`; 5-byte scan
nodes. Sources: Slamtec "Interface Protocol and Application Notes" (A1/A2) pages 7-27 and
Slamtec/rplidar_ros tag 1.7.0 sdk/include/rplidar_cmd.h, rplidar_protocol.h, sdk/src/rplidar_driver.cpp,
collected in shared/notes/hardware-protocols.md §3.
"""
import struct
from dataclasses import dataclass

SYNC = 0xA5
DESCRIPTOR_SYNC = b'\xa5\x5a'

CMD_STOP = 0x25
CMD_RESET = 0x40
CMD_SCAN = 0x20
CMD_FORCE_SCAN = 0x21
CMD_GET_INFO = 0x50
CMD_GET_HEALTH = 0x52
CMD_HAS_PAYLOAD = 0x80

MODE_SINGLE = 0
MODE_MULTIPLE = 1

TYPE_MEASUREMENT = 0x81
TYPE_INFO = 0x04
TYPE_HEALTH = 0x06

HEALTH_GOOD, HEALTH_WARNING, HEALTH_ERROR = 0, 1, 2


def request(cmd, payload=None):
    """A request packet; commands with a payload get 0x80 and the XOR checksum, as the SDK sends them."""
    if payload is None:
        return bytes([SYNC, cmd])
    payload = bytes(payload)
    cmd |= CMD_HAS_PAYLOAD
    cs = SYNC ^ cmd ^ len(payload)
    for b in payload:
        cs ^= b
    return bytes([SYNC, cmd, len(payload)]) + payload + bytes([cs])


@dataclass(frozen=True)
class Descriptor:
    length: int
    mode: int
    dtype: int

    def encode(self):
        return DESCRIPTOR_SYNC + struct.pack('<IB', (self.length & 0x3FFFFFFF) | (self.mode << 30), self.dtype)

    @classmethod
    def decode(cls, data):
        word, dtype = struct.unpack('<IB', bytes(data[2:7]))
        return cls(word & 0x3FFFFFFF, word >> 30, dtype)


SCAN_DESCRIPTOR = Descriptor(5, MODE_MULTIPLE, TYPE_MEASUREMENT)
INFO_DESCRIPTOR = Descriptor(20, MODE_SINGLE, TYPE_INFO)
HEALTH_DESCRIPTOR = Descriptor(3, MODE_SINGLE, TYPE_HEALTH)


@dataclass
class DeviceInfo:
    model: int = 0x18          # A1M8: major model 1 in the high nibble, sub-model 8
    firmware_minor: int = 0
    firmware_major: int = 0
    hardware: int = 0
    serial: bytes = bytes(16)

    def encode(self):
        return bytes([self.model, self.firmware_minor, self.firmware_major, self.hardware]) + bytes(self.serial)[:16]

    @classmethod
    def decode(cls, data):
        return cls(data[0], data[1], data[2], data[3], bytes(data[4:20]))

    @property
    def model_name(self):
        return 'A%dM%d' % (self.model >> 4, self.model & 0x0F)

    @property
    def firmware(self):
        return '%d.%02d' % (self.firmware_major, self.firmware_minor)


@dataclass
class Health:
    status: int = HEALTH_GOOD
    error_code: int = 0

    def encode(self):
        return struct.pack('<BH', self.status, self.error_code)

    @classmethod
    def decode(cls, data):
        return cls(*struct.unpack('<BH', bytes(data[:3])))


@dataclass(frozen=True)
class Node:
    start: bool        # first node of a new 360 degree revolution
    quality: int       # 0..63
    angle: float       # deg, clockwise seen from above, [0, 360)
    distance: float    # mm, 0 = no measurement

    def encode(self):
        q6 = int(round(self.angle * 64.0)) % (360 * 64)
        d4 = max(0, min(0xFFFF, int(round(self.distance * 4.0))))
        b0 = ((self.quality & 0x3F) << 2) | (0x01 if self.start else 0x02)
        return bytes([b0, ((q6 & 0x7F) << 1) | 0x01, (q6 >> 7) & 0xFF]) + struct.pack('<H', d4)


@dataclass
class NodeStats:
    nodes: int = 0
    rejected_bytes: int = 0     # bytes thrown away by the start-flag / check-bit resync


class NodeParser:
    """5-byte nodes from a byte stream. A byte starts a node only if S != !S, the second only if its check
    bit is 1; otherwise the parser restarts at the next byte (the SDK's _waitNode())."""

    def __init__(self):
        self.buf = bytearray()
        self.stats = NodeStats()

    def feed(self, data):
        self.buf.extend(data)
        buf, out, i = self.buf, [], 0
        while len(buf) - i >= 5:
            b0, b1 = buf[i], buf[i + 1]
            if ((b0 ^ (b0 >> 1)) & 0x01) == 0 or (b1 & 0x01) == 0:
                i += 1
                self.stats.rejected_bytes += 1
                continue
            q6 = (b1 >> 1) | (buf[i + 2] << 7)
            d4 = buf[i + 3] | (buf[i + 4] << 8)
            out.append(Node(bool(b0 & 0x01), b0 >> 2, q6 / 64.0, d4 / 4.0))
            i += 5
        del buf[:i]
        self.stats.nodes += len(out)
        return out


class ResponseFinder:
    """Finds a response descriptor and the single response that follows it in a byte stream."""

    def __init__(self):
        self.buf = bytearray()

    def feed(self, data):
        self.buf.extend(data)

    def take(self, expected):
        """(data bytes of one response) once `expected`'s descriptor and data are buffered, else None.
        With a multiple-response descriptor the data is b'' and the bytes after it stay in `rest()`."""
        want = expected.encode()
        i = self.buf.find(want)
        if i < 0:
            return None
        n = expected.length if expected.mode == MODE_SINGLE else 0
        if len(self.buf) < i + 7 + n:
            return None
        data = bytes(self.buf[i + 7:i + 7 + n])
        del self.buf[:i + 7 + n]
        return data

    def rest(self):
        data = bytes(self.buf)
        self.buf.clear()
        return data


class RequestParser:
    """Device side: requests from the host's byte stream; bad checksums and stray bytes are skipped."""

    def __init__(self):
        self.buf = bytearray()
        self.bad = 0

    def feed(self, data):
        self.buf.extend(data)
        buf, out = self.buf, []
        while True:
            i = buf.find(bytes([SYNC]))
            if i < 0:
                self.bad += len(buf)
                buf.clear()
                break
            self.bad += i
            del buf[:i]
            if len(buf) < 2:
                break
            cmd = buf[1]
            if not cmd & CMD_HAS_PAYLOAD:
                out.append((cmd, b''))
                del buf[:2]
                continue
            if len(buf) < 3 or len(buf) < 4 + buf[2]:
                break
            n = buf[2]
            cs = 0
            for b in buf[:4 + n]:
                cs ^= b
            if cs != 0:
                self.bad += 1
                del buf[:1]
                continue
            out.append((cmd, bytes(buf[3:3 + n])))
            del buf[:4 + n]
        return out
