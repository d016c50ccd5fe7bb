"""Kobuki serial protocol codec (both directions), ROS-free.

Frame: 0xAA 0x55, length (payload bytes), payload = sub-payloads (id, len, data), checksum = XOR of the
length byte and every payload byte. All integers little-endian. Sources: yujinrobot/kobuki_core
kobuki_driver (src/driver/kobuki.cpp, command.cpp, include/kobuki_driver/packets/*.hpp) and
kobuki-base/kobuki_documentation doc/protocol.rst, collected in shared/notes/hardware-protocols.md §1.
"""
import struct
from dataclasses import dataclass, field

HEADER = b'\xaa\x55'

# host -> robot sub-payload ids (kobuki_driver command.hpp)
CMD_BASE_CONTROL = 1
CMD_SOUND_SEQUENCE = 4
CMD_REQUEST_EXTRA = 9
CMD_GP_OUT = 12

# robot -> host sub-payload ids (kobuki_driver payload_headers.hpp)
FB_CORE = 1
FB_DOCK_IR = 3
FB_INERTIAL = 4
FB_CLIFF = 5
FB_CURRENT = 6
FB_HW_VERSION = 10
FB_FW_VERSION = 11
FB_UDID = 19

REQUEST_HW_VERSION = 0x01
REQUEST_FW_VERSION = 0x02
REQUEST_UDID = 0x08

# GeneralPurposeOutput bits of the external power rails: kobuki_driver keeps all four on (0x00F0).
GP_OUT_POWER_RAILS = 0x00F0

WHEEL_BASE_MM = 230.0


def checksum(data):
    """XOR of all bytes of `data` (the length byte followed by the payload)."""
    c = 0
    for b in data:
        c ^= b
    return c


def frame(payload):
    """A complete frame around `payload` (the concatenated sub-payloads)."""
    if len(payload) > 255:
        raise ValueError('payload of %d bytes does not fit the length byte' % len(payload))
    body = bytes([len(payload)]) + bytes(payload)
    return HEADER + body + bytes([checksum(body)])


def sub_payload(sid, data):
    return bytes([sid, len(data)]) + bytes(data)


def _clamp_i16(x):
    return int(max(-32768, min(32767, round(x))))


# ---------------------------------------------------------------- host -> robot

def base_control(speed_mm_s, radius_mm):
    return sub_payload(CMD_BASE_CONTROL, struct.pack('<hh', _clamp_i16(speed_mm_s), _clamp_i16(radius_mm)))


def request_extra(flags=REQUEST_HW_VERSION | REQUEST_FW_VERSION | REQUEST_UDID):
    return sub_payload(CMD_REQUEST_EXTRA, struct.pack('<H', flags))


def gp_out(word=GP_OUT_POWER_RAILS):
    return sub_payload(CMD_GP_OUT, struct.pack('<H', word))


def velocity_to_base_control(vx, wz, wheel_base_mm=WHEEL_BASE_MM):
    """(speed mm/s, radius mm) for body velocities (m/s, rad/s), the mapping of kobuki_driver's
    DiffDrive::velocityCommands(): straight -> radius 0, spin -> radius 1, else the outer wheel's speed."""
    if abs(wz) < 1e-4:
        return _clamp_i16(1000.0 * vx), 0
    radius = 1000.0 * vx / wz
    if abs(vx) < 1e-4 or abs(radius) <= 1.0:
        return _clamp_i16(1000.0 * wheel_base_mm * wz / 2000.0), 1
    if radius > 0.0:
        speed = (radius + wheel_base_mm / 2.0) * wz
    else:
        speed = (radius - wheel_base_mm / 2.0) * wz
    return _clamp_i16(speed), _clamp_i16(radius)


def base_control_to_wheels(speed_mm_s, radius_mm, wheel_base_mm=WHEEL_BASE_MM):
    """(left, right) wheel speeds in m/s that a BaseControl asks for (the inverse of the table in the
    protocol appendix; what firmware does with radius -1 or a radius in (0, 1) is undocumented, here
    radius -1 spins clockwise like the mirror of +1)."""
    s, r = float(speed_mm_s), float(radius_mm)
    if r == 0.0:
        left = right = s
    elif r == 1.0:
        left, right = -s, s
    elif r == -1.0:
        left, right = s, -s
    elif r > 1.0:
        w = s / (r + wheel_base_mm / 2.0)
        right, left = s, w * (r - wheel_base_mm / 2.0)
    else:
        w = s / (r - wheel_base_mm / 2.0)
        left, right = s, w * (r + wheel_base_mm / 2.0)
    return left / 1000.0, right / 1000.0


# ---------------------------------------------------------------- robot -> host records

@dataclass
class CoreSensors:
    time_stamp: int = 0      # ms, wraps at 65536
    bumper: int = 0          # 0x01 right, 0x02 centre, 0x04 left
    wheel_drop: int = 0      # 0x01 right, 0x02 left
    cliff: int = 0           # 0x01 right, 0x02 centre, 0x04 left
    left_encoder: int = 0    # ticks, wraps at 65536
    right_encoder: int = 0
    left_pwm: int = 0        # %, -100..100
    right_pwm: int = 0
    buttons: int = 0
    charger: int = 0
    battery: int = 0         # 0.1 V
    over_current: int = 0

    FORMAT = '<HBBBHHbbBBBB'

    def encode(self):
        return sub_payload(FB_CORE, struct.pack(
            self.FORMAT, self.time_stamp & 0xFFFF, self.bumper, self.wheel_drop, self.cliff,
            self.left_encoder & 0xFFFF, self.right_encoder & 0xFFFF, self.left_pwm, self.right_pwm,
            self.buttons, self.charger, self.battery, self.over_current))

    @classmethod
    def decode(cls, data):
        return cls(*struct.unpack(cls.FORMAT, data[:15]))


@dataclass
class Inertial:
    angle: int = 0           # 0.01 deg
    angle_rate: int = 0      # 0.01 deg/s

    def encode(self):
        return sub_payload(FB_INERTIAL, struct.pack('<hhBBB', _clamp_i16(self.angle),
                                                    _clamp_i16(self.angle_rate), 0, 0, 0))

    @classmethod
    def decode(cls, data):
        angle, rate = struct.unpack('<hh', data[:4])
        return cls(angle, rate)


@dataclass
class Cliff:
    right: int = 0           # ADC 0..4095
    centre: int = 0
    left: int = 0

    def encode(self):
        return sub_payload(FB_CLIFF, struct.pack('<HHH', self.right, self.centre, self.left))

    @classmethod
    def decode(cls, data):
        return cls(*struct.unpack('<HHH', data[:6]))


@dataclass
class Current:
    left: int = 0            # 10 mA
    right: int = 0

    def encode(self):
        return sub_payload(FB_CURRENT, bytes([self.left, self.right]))

    @classmethod
    def decode(cls, data):
        return cls(data[0], data[1])


@dataclass
class Version:
    major: int = 0
    minor: int = 0
    patch: int = 0

    def encode(self, sid):
        return sub_payload(sid, bytes([self.patch, self.minor, self.major, 0]))

    @classmethod
    def decode(cls, data):
        if len(data) == 2:   # legacy 2-byte form (notes §1.5); assumed to be the low bytes patch, minor
            return cls(0, data[1], data[0])
        return cls(data[2], data[1], data[0])

    def __str__(self):
        return '%d.%d.%d' % (self.major, self.minor, self.patch)


@dataclass
class UniqueId:
    udid: tuple = (0, 0, 0)

    def encode(self):
        return sub_payload(FB_UDID, struct.pack('<III', *self.udid))

    @classmethod
    def decode(cls, data):
        return cls(struct.unpack('<III', data[:12]))


# (decoder, minimum data length) per feedback id
_FEEDBACK = {
    FB_CORE: ('core', CoreSensors.decode, 15),
    FB_INERTIAL: ('inertial', Inertial.decode, 7),
    FB_CLIFF: ('cliff', Cliff.decode, 6),
    FB_CURRENT: ('current', Current.decode, 2),
    FB_HW_VERSION: ('hardware_version', Version.decode, 2),
    FB_FW_VERSION: ('firmware_version', Version.decode, 2),
    FB_UDID: ('udid', UniqueId.decode, 12),
}


@dataclass
class Feedback:
    """The decoded sub-payloads of one feedback packet (None where absent)."""
    core: CoreSensors = None
    inertial: Inertial = None
    cliff: Cliff = None
    current: Current = None
    hardware_version: Version = None
    firmware_version: Version = None
    udid: UniqueId = None
    unknown_ids: list = field(default_factory=list)
    malformed: int = 0


def split_sub_payloads(payload):
    """[(id, data)] in order, and whether the payload ended cleanly. Like kobuki_driver's fixPayload(),
    a sub-payload whose header or data runs past the end aborts the rest."""
    out, i = [], 0
    while i < len(payload):
        if i + 2 > len(payload) or i + 2 + payload[i + 1] > len(payload):
            return out, False
        sid, n = payload[i], payload[i + 1]
        out.append((sid, bytes(payload[i + 2:i + 2 + n])))
        i += 2 + n
    return out, True


def decode_feedback(payload):
    fb = Feedback()
    subs, clean = split_sub_payloads(payload)
    if not clean:
        fb.malformed += 1
    for sid, data in subs:
        entry = _FEEDBACK.get(sid)
        if entry is None:
            fb.unknown_ids.append(sid)
            continue
        name, decode, min_len = entry
        if len(data) < min_len:
            fb.malformed += 1
            continue
        setattr(fb, name, decode(data))
    return fb


@dataclass
class Command:
    """The decoded sub-payloads of one host packet (what the emulator receives)."""
    base_control: tuple = None     # (speed mm/s, radius mm)
    request_extra: int = None
    gp_out: int = None
    sound_sequence: int = None
    unknown_ids: list = field(default_factory=list)
    malformed: int = 0


def decode_command(payload):
    cmd = Command()
    subs, clean = split_sub_payloads(payload)
    if not clean:
        cmd.malformed += 1
    for sid, data in subs:
        try:
            if sid == CMD_BASE_CONTROL:
                cmd.base_control = struct.unpack('<hh', data[:4])
            elif sid == CMD_REQUEST_EXTRA:
                cmd.request_extra = struct.unpack('<H', data[:2])[0]
            elif sid == CMD_GP_OUT:
                cmd.gp_out = struct.unpack('<H', data[:2])[0]
            elif sid == CMD_SOUND_SEQUENCE:
                cmd.sound_sequence = data[0]
            else:
                cmd.unknown_ids.append(sid)
        except (struct.error, IndexError):
            cmd.malformed += 1
    return cmd


# ---------------------------------------------------------------- stream framing

@dataclass
class LinkStats:
    packets: int = 0
    checksum_errors: int = 0
    skipped_bytes: int = 0     # bytes discarded while hunting for a header


class PacketFinder:
    """Finds valid frames in a byte stream. Bad checksums drop only the first header byte, so a real
    frame that started inside a corrupt one is still found; garbage is skipped and counted."""

    def __init__(self):
        self.buf = bytearray()
        self.stats = LinkStats()

    def feed(self, data):
        """Appends bytes; returns the payloads of every complete valid frame found."""
        self.buf.extend(data)
        out = []
        buf = self.buf
        while True:
            start = buf.find(HEADER)
            if start < 0:
                # keep a trailing 0xAA: it may be the first half of a header
                keep = 1 if buf[-1:] == b'\xaa' else 0
                self.stats.skipped_bytes += len(buf) - keep
                del buf[:len(buf) - keep]
                break
            if start > 0:
                self.stats.skipped_bytes += start
                del buf[:start]
            if len(buf) < 3:
                break
            n = buf[2]
            if len(buf) < 4 + n:
                break
            if checksum(buf[2:4 + n]) != 0:
                self.stats.checksum_errors += 1
                self.stats.skipped_bytes += 1
                del buf[:1]
                continue
            out.append(bytes(buf[3:3 + n]))
            self.stats.packets += 1
            del buf[:4 + n]
        return out
