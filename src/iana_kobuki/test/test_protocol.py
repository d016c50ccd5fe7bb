"""Codec tests. Expected bytes: the worked frames of shared/notes/hardware-protocols.md §1.7, derived
from kobuki_driver's Kobuki::sendCommand() (header, length = size - 3, XOR from index 2) and
Command::serialise(); the speed/radius mapping from DiffDrive::velocityCommands()."""
import random
import struct

import pytest

from iana_kobuki import protocol as p


@pytest.mark.parametrize('sub, expected', [
    (p.base_control(0, 0), 'AA 55 06 01 04 00 00 00 00 03'),
    (p.base_control(200, 0), 'AA 55 06 01 04 C8 00 00 00 CB'),
    (p.base_control(115, 1), 'AA 55 06 01 04 73 00 01 00 71'),
    (p.request_extra(), 'AA 55 04 09 02 0B 00 04'),
    (p.gp_out(0x00F0), 'AA 55 04 0C 02 F0 00 FA'),
])
def test_command_frames_match_specification(sub, expected):
    assert p.frame(sub) == bytes.fromhex(expected)


@pytest.mark.parametrize('vx, wz, expected', [
    (0.2, 0.0, (200, 0)),            # straight
    (0.0, 1.0, (115, 1)),            # spin: w * b / 2
    (0.0, -1.0, (-115, 1)),
    (0.2, 0.5, (int(round((400 + 115) * 0.5)), 400)),     # arc left: right (outer) wheel speed
    (0.2, -0.5, (int(round((-400 - 115) * -0.5)), -400)),  # arc right: left (outer) wheel speed
    (10.0, 0.0, (10000, 0)),
    (100.0, 0.0, (32767, 0)),        # clamped to i16
])
def test_velocity_mapping(vx, wz, expected):
    assert p.velocity_to_base_control(vx, wz) == expected


@pytest.mark.parametrize('vx, wz', [(0.2, 0.0), (0.0, 1.0), (0.0, -2.0), (0.3, 0.7), (0.3, -0.7),
                                    (-0.2, 0.4), (-0.25, -1.1)])
def test_wheel_speeds_invert_the_mapping(vx, wz):
    left, right = p.base_control_to_wheels(*p.velocity_to_base_control(vx, wz))
    assert (left + right) / 2 == pytest.approx(vx, abs=2e-3)
    assert (right - left) / 0.23 == pytest.approx(wz, abs=1e-2)


def test_feedback_round_trip():
    core = p.CoreSensors(time_stamp=65530, bumper=0x04, wheel_drop=0x02, cliff=0x01, left_encoder=65535,
                         right_encoder=3, left_pwm=-12, right_pwm=100, buttons=1, charger=22, battery=161,
                         over_current=2)
    payload = (core.encode() + p.Inertial(-17999, 1234).encode() + p.Cliff(4095, 12, 77).encode()
               + p.Current(3, 250).encode() + p.Version(1, 0, 4).encode(p.FB_HW_VERSION)
               + p.Version(1, 2, 0).encode(p.FB_FW_VERSION) + p.UniqueId((1, 2, 0xFFFFFFFF)).encode())
    finder = p.PacketFinder()
    [got] = finder.feed(p.frame(payload))
    fb = p.decode_feedback(got)
    assert fb.core == core
    assert fb.inertial == p.Inertial(-17999, 1234)
    assert fb.cliff == p.Cliff(4095, 12, 77)
    assert fb.current == p.Current(3, 250)
    assert str(fb.hardware_version) == '1.0.4' and str(fb.firmware_version) == '1.2.0'
    assert fb.udid.udid == (1, 2, 0xFFFFFFFF)
    assert fb.malformed == 0 and fb.unknown_ids == []


def test_core_sensor_wire_layout():
    # time 0x1234, bumper centre, left encoder 0x0102, right 0xFFFE, battery 167 (16.7 V)
    data = bytes.fromhex('3412 02 00 00 0201 FEFF 00 00 00 00 A7 00'.replace(' ', ''))
    c = p.CoreSensors.decode(data)
    assert (c.time_stamp, c.bumper, c.left_encoder, c.right_encoder, c.battery) == (0x1234, 2, 0x0102, 0xFFFE, 167)
    assert p.CoreSensors.encode(c) == bytes([1, 15]) + data


def test_firmware_version_layout_is_patch_minor_major():
    assert p.Version.decode(bytes([0, 2, 1, 0])) == p.Version(1, 2, 0)


def test_unknown_sub_payloads_are_skipped_by_length():
    payload = bytes([3, 3, 9, 9, 9]) + p.Current(1, 2).encode() + bytes([200, 0])
    fb = p.decode_feedback(payload)
    assert fb.current == p.Current(1, 2)
    assert fb.unknown_ids == [3, 200]


def test_truncated_sub_payload_aborts_the_rest():
    payload = p.Current(1, 2).encode() + bytes([p.FB_CORE, 15, 1, 2, 3])
    fb = p.decode_feedback(payload)
    assert fb.current == p.Current(1, 2) and fb.core is None and fb.malformed == 1


def test_short_known_sub_payload_is_counted_not_decoded():
    fb = p.decode_feedback(bytes([p.FB_INERTIAL, 2, 0, 0]))
    assert fb.inertial is None and fb.malformed == 1


def test_resync_after_garbage_and_bad_checksum():
    good = p.frame(p.base_control(200, 0))
    bad = bytearray(good)
    bad[-1] ^= 0xFF
    stream = b'\x00\xaa\x13\xaa' + bytes(bad) + b'\x55\xaa' + good + good
    finder = p.PacketFinder()
    out = []
    for i in range(0, len(stream), 3):            # split across reads
        out += finder.feed(stream[i:i + 3])
    assert out == [good[3:-1]] * 2
    assert finder.stats.checksum_errors == 1
    assert finder.stats.packets == 2
    assert finder.stats.skipped_bytes > 0


def test_frame_hidden_inside_corrupt_frame_is_found():
    good = p.frame(p.Current(7, 8).encode())
    # a header whose claimed length swallows the real frame, with a wrong checksum
    stream = b'\xaa\x55\x08\x01\x02' + good + b'\x00' * 8
    finder = p.PacketFinder()
    assert finder.feed(stream) == [good[3:-1]]


def test_fuzzed_streams_never_raise_and_keep_finding_frames():
    rng = random.Random(7)
    good = p.frame(p.CoreSensors(battery=150).encode() + p.Inertial(100, 0).encode())
    finder = p.PacketFinder()
    found = 0
    for _ in range(300):
        junk = bytes(rng.randrange(256) for _ in range(rng.randrange(40)))
        for payload in finder.feed(junk):
            p.decode_feedback(payload)        # arbitrary valid-checksum junk must decode without raising
            p.decode_command(payload)
        found += sum(1 for q in finder.feed(good) if q == good[3:-1])
    # junk can swallow the frame that follows it only when it ends in a header whose length covers it
    assert found >= 280
    assert len(finder.buf) < 300


def test_random_payloads_decode_without_raising():
    rng = random.Random(3)
    for _ in range(2000):
        payload = bytes(rng.randrange(256) for _ in range(rng.randrange(30)))
        p.decode_feedback(payload)
        p.decode_command(payload)


def test_command_decoding():
    cmd = p.decode_command(p.base_control(-300, -400) + p.request_extra(0x0B) + p.gp_out(0x0300))
    assert cmd.base_control == (-300, -400) and cmd.request_extra == 0x0B and cmd.gp_out == 0x0300


def test_oversized_payload_rejected():
    with pytest.raises(ValueError):
        p.frame(bytes(256))
