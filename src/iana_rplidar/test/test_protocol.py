"""Codec tests. Expected bytes: Slamtec protocol manual (A1/A2) request and descriptor tables (pages 7-27)
and the worked node of shared/notes/hardware-protocols.md §3.5 (quality 47, S = 1, 90.00 deg, 1000 mm)."""
import math
import random

import pytest

from iana_rplidar import protocol as p
from iana_rplidar.scan import RevolutionAssembler, ScanConfig, to_scan


def test_requests():
    assert p.request(p.CMD_STOP) == bytes.fromhex('A525')
    assert p.request(p.CMD_RESET) == bytes.fromhex('A540')
    assert p.request(p.CMD_SCAN) == bytes.fromhex('A520')
    assert p.request(p.CMD_GET_INFO) == bytes.fromhex('A550')
    assert p.request(p.CMD_GET_HEALTH) == bytes.fromhex('A552')
    # EXPRESS_SCAN with its default payload (manual page 17)
    assert p.request(0x02, bytes(5)) == bytes.fromhex('A582050000000000 22'.replace(' ', ''))


@pytest.mark.parametrize('desc, wire', [
    (p.SCAN_DESCRIPTOR, 'A55A0500004081'),
    (p.INFO_DESCRIPTOR, 'A55A1400000004'),
    (p.HEALTH_DESCRIPTOR, 'A55A0300000006'),
])
def test_descriptors(desc, wire):
    assert desc.encode() == bytes.fromhex(wire)
    assert p.Descriptor.decode(bytes.fromhex(wire)) == desc


def test_node_layout_and_round_trip():
    node = p.Node(True, 47, 90.0, 1000.0)
    assert node.encode() == bytes.fromhex('BD012DA00F')
    assert p.NodeParser().feed(node.encode()) == [node]
    rng = random.Random(1)
    nodes = [p.Node(rng.random() < 0.1, rng.randrange(64), rng.randrange(360 * 64) / 64.0,
                    rng.randrange(65536) / 4.0) for _ in range(500)]
    assert p.NodeParser().feed(b''.join(n.encode() for n in nodes)) == nodes


def test_node_resync_after_garbage():
    nodes = [p.Node(i == 0, 40, i * 1.0, 500.0 + i) for i in range(50)]
    wire = b''.join(n.encode() for n in nodes)
    parser = p.NodeParser()
    # bytes that fail the S/!S or check-bit test are skipped; then the stream locks on again
    got = parser.feed(b'\x00\x03\xff' + wire[:7]) + parser.feed(wire[7:])
    assert got[-40:] == nodes[-40:]
    assert parser.stats.rejected_bytes > 0


def test_device_info_and_health():
    info = p.DeviceInfo(0x18, 29, 1, 7, bytes(range(16)))
    assert p.DeviceInfo.decode(info.encode()) == info
    assert info.model_name == 'A1M8' and info.firmware == '1.29'
    assert p.Health.decode(bytes.fromhex('020180')) == p.Health(2, 0x8001)


def test_response_finder_skips_stale_bytes():
    f = p.ResponseFinder()
    f.feed(bytes.fromhex('BD012DA00F') + p.HEALTH_DESCRIPTOR.encode() + b'\x00')
    assert f.take(p.HEALTH_DESCRIPTOR) is None
    f.feed(b'\x00\x00tail')
    assert f.take(p.HEALTH_DESCRIPTOR) == b'\x00\x00\x00'
    assert f.rest() == b'tail'


def test_request_parser_device_side():
    rp = p.RequestParser()
    bad = bytearray(p.request(0x02, bytes(5)))
    bad[-1] ^= 1
    got = rp.feed(b'\x00' + p.request(p.CMD_GET_INFO) + bytes(bad) + p.request(0x02, bytes(5)) + p.request(p.CMD_STOP))
    assert got == [(p.CMD_GET_INFO, b''), (0x82, bytes(5)), (p.CMD_STOP, b'')]


def test_fuzz_parsers_never_raise():
    rng = random.Random(5)
    np_, rp = p.NodeParser(), p.RequestParser()
    for _ in range(300):
        junk = bytes(rng.randrange(256) for _ in range(rng.randrange(50)))
        for n in np_.feed(junk):
            assert 0.0 <= n.angle < 512.0 and 0 <= n.quality < 64
        rp.feed(junk)
    assert len(np_.buf) < 5


def revolution(n=360, start_angle=0.0, dist=1000.0):
    return [p.Node(i == 0, 47, (start_angle + i * 360.0 / n) % 360.0, dist) for i in range(n)]


def test_assembler_drops_first_partial_and_short_revolutions():
    asm = RevolutionAssembler(min_nodes=100)
    partial = revolution()[200:]
    out = [asm.add(n) for n in partial + revolution() + revolution()[:50] + revolution()]
    done = [r for r in out if r is not None]
    assert len(done) == 1 and len(done[0]) == 360    # the 50-node revolution is dropped, not published
    assert asm.dropped == 1


def test_assembler_drops_revolution_split_by_false_start_flag():
    asm = RevolutionAssembler(min_nodes=100)
    rev = revolution()
    fake = p.Node(True, 3, 200.0, 10.0)          # a start flag decoded from corrupt bytes mid-revolution
    stream = rev + rev[:180] + [fake] + rev[181:] + revolution()
    done = [r for r in (asm.add(n) for n in stream) if r is not None]
    # the pieces before and after the fake flag cover ~180 degrees each: neither is published
    assert [len(r) for r in done] == [360]
    assert asm.dropped == 2


def test_scan_conventions_angle_compensated():
    nodes = revolution()
    nodes[90] = p.Node(False, 10, 90.0, 0.0)               # lidar 90 deg: no return
    nodes[180] = p.Node(False, 33, 180.0, 2500.0)
    s = to_scan(nodes, ScanConfig())
    assert len(s.ranges) == 360
    assert s.angle_min == -math.pi and s.angle_max == math.pi
    # rplidar_ros spreads 360 slots over [-pi, pi] with increment 2 pi / (N - 1): within one increment
    angle = lambda k: s.angle_min + k * s.angle_increment   # noqa: E731
    k = s.ranges.index(2.5)
    assert abs(angle(k)) <= s.angle_increment                # lidar 180 deg = ROS 0 (pi - angle)
    assert s.intensities[k] == 33
    k = [i for i, r in enumerate(s.ranges) if math.isinf(r)]
    assert len(k) == 1 and abs(angle(k[0]) - math.pi / 2) <= s.angle_increment   # lidar 90 = ROS +90


def test_scan_inverted_and_uncompensated():
    nodes = revolution()
    nodes[180] = p.Node(False, 33, 180.0, 2500.0)
    inv = to_scan(nodes, ScanConfig(inverted=True))
    assert inv.ranges[180] == pytest.approx(2.5)             # ROS angle = lidar angle - pi
    raw = to_scan(nodes[::-1], ScanConfig(angle_compensate=False))
    assert raw.angle_min == pytest.approx(math.pi - math.radians(359.0))
    assert raw.angle_max == pytest.approx(math.pi)
    assert raw.ranges[raw.ranges.index(2.5)] == 2.5 and raw.ranges.index(2.5) == 179
