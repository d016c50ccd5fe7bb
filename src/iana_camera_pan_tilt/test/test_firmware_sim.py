"""The real pan/tilt firmware (firmware/pan_tilt) on a simulated ATmega328P (simavr).

Times here are AVR time from the simulator, so they are exact and independent of machine load.
"""
import random

import pytest

from iana_camera_pan_tilt import protocol as p

from iana_camera_pan_tilt.firmware_sim import expected_width_us, run

FAST = p.Config(0, 18000, 0, 18000, 60000, 1000, 100)   # 600°/s: any move settles within 7 frames
DEFAULT = p.Config(0, 18000, 0, 18000, 10000, 1000, 100)
TOLERANCE_US = 10.0
FRAME_US = 20000.0
EDGE_JITTER_US = 4.0   # an ISR of the UART can delay one pulse edge by up to ~3 µs (48 cycles)


def keepalive(t0_ms, t1_ms, period_ms=200, seq=200):
    """GET_STATE frames that keep the firmware watchdog quiet."""
    return [(t, p.get_state(seq)) for t in range(int(t0_ms), int(t1_ms), period_ms)]


def test_boot_holds_home_at_50_hz():
    r = run([], 1.0)
    assert r.returncode == 0, r.stderr
    for axis in ('pan', 'tilt'):
        widths = r.widths(axis)
        assert 48 <= len(widths) <= 50
        assert all(abs(w - 1500.0) <= TOLERANCE_US for w in widths)
        rises = [q.rise_us for q in r.pulses if q.axis == axis]
        periods = [b - a for a, b in zip(rises, rises[1:])]
        assert all(abs(t - FRAME_US) <= 5.0 for t in periods)


def test_commanded_angle_gives_pulse_width_within_10us():
    angles = [0, 1, 4500, 9000, 12345, 13500, 17999, 18000]
    inputs = [(5, p.set_config(1, FAST))]
    for i, a in enumerate(angles):
        t = 50 + i * 300
        inputs.append((t, p.set_goal(10 + i, a, 18000 - a)))
    r = run(inputs, 0.05 + len(angles) * 0.3 + 0.1)
    assert r.returncode == 0, r.stderr
    assert not r.errors
    for i, a in enumerate(angles):
        settled_us = (50 + i * 300 + 250) * 1000.0
        assert r.replies(p.ACK, 10 + i), 'no ACK for goal %d' % a
        assert r.last_width('pan', settled_us) == pytest.approx(expected_width_us(a), abs=TOLERANCE_US)
        assert r.last_width('tilt', settled_us) == pytest.approx(expected_width_us(18000 - a), abs=TOLERANCE_US)


@pytest.mark.parametrize('slew', [10000, 5000])
def test_slew_rate_limit(slew):
    config = p.Config(0, 18000, 0, 18000, slew, 0, 100)
    r = run([(5, p.set_config(1, config)), (100, p.set_goal(2, 0, 18000))], 4.2)
    assert r.returncode == 0, r.stderr
    step_us = slew / 50.0 / 18000.0 * 1000.0  # pulse change allowed per 20 ms frame
    for axis, target in (('pan', 1000.0), ('tilt', 2000.0)):
        widths = r.widths(axis)
        deltas = [abs(b - a) for a, b in zip(widths, widths[1:])]
        # Single frames may show an edge delayed by a UART interrupt (a few µs); over 10 frames
        # that jitter no longer adds up, so the sustained rate is checked tightly.
        assert max(deltas) <= step_us + EDGE_JITTER_US
        window = [abs(b - a) for a, b in zip(widths, widths[10:])]
        assert max(window) <= 10 * step_us + EDGE_JITTER_US
        assert max(window) >= 10 * step_us - EDGE_JITTER_US  # it does move at the limit, not slower
        # 90° at slew cdeg/s takes 9000/slew s; the head must not get there sooner.
        reached = next(q.rise_us for q in r.pulses if q.axis == axis and abs(q.width_us - target) <= 1.0)
        travel_s = (reached - 100e3) / 1e6
        assert travel_s == pytest.approx(9000.0 / slew, abs=0.06)


def test_limits_clamp_goal_and_ack_says_so():
    limited = p.Config(3000, 15000, 6000, 12000, 60000, 1000, 100)
    r = run([(5, p.set_config(1, limited)), (50, p.set_goal(2, 0, 18000)),
             (400, p.set_goal(3, 16000, 100)), (800, p.get_config(4))], 1.0)
    assert r.returncode == 0, r.stderr
    ack2, ack3 = r.replies(p.ACK, 2)[0].frame, r.replies(p.ACK, 3)[0].frame
    assert ack2.payload == bytes([p.SET_GOAL, p.ACK_CLAMPED])
    assert ack3.payload == bytes([p.SET_GOAL, p.ACK_CLAMPED])
    assert r.last_width('pan', 390e3) == pytest.approx(expected_width_us(3000), abs=TOLERANCE_US)
    assert r.last_width('tilt', 390e3) == pytest.approx(expected_width_us(12000), abs=TOLERANCE_US)
    assert r.last_width('pan', 790e3) == pytest.approx(expected_width_us(15000), abs=TOLERANCE_US)
    assert r.last_width('tilt', 790e3) == pytest.approx(expected_width_us(6000), abs=TOLERANCE_US)
    assert p.Config.unpack(r.replies(p.CONFIG, 4)[0].frame.payload) == limited
    assert min(r.widths('pan')) >= expected_width_us(3000) - TOLERANCE_US
    assert max(r.widths('pan')) <= expected_width_us(15000) + TOLERANCE_US


def test_invalid_config_is_rejected_and_old_one_kept():
    bad = p.Config(9000, 3000, 0, 18000, 10000, 1000, 100)   # min > max
    r = run([(5, p.set_config(1, bad)), (50, p.set_config(2, p.Config(0, 18000, 0, 18000, 0, 1000, 100))),
             (100, p.get_config(3))], 0.3)
    assert r.replies(p.NAK, 1)[0].frame.payload == bytes([p.SET_CONFIG, p.ERR_VALUE])
    assert r.replies(p.NAK, 2)[0].frame.payload == bytes([p.SET_CONFIG, p.ERR_VALUE])
    assert p.Config.unpack(r.replies(p.CONFIG, 3)[0].frame.payload) == DEFAULT


def test_state_on_request_and_at_fixed_rate():
    r = run([(5, p.set_config(1, DEFAULT)), (50, p.set_goal(2, 0, 9000)), (300, p.get_state(3))]
            + keepalive(400, 2000), 2.0)
    state = p.State.unpack(r.replies(p.STATE, 3)[0].frame.payload)
    assert state.pan_goal == 0 and state.tilt_goal == 9000
    assert state.flags & p.STATE_MOVING
    assert 9000 - 13 * 200 <= state.pan_cur <= 9000 - 11 * 200  # 12 frames of 200 cdeg since the goal
    periodic = [f.t_us for f in r.replies(p.STATE, 0)]
    assert 19 <= len(periodic) <= 20
    gaps = [b - a for a, b in zip(periodic, periodic[1:])]
    assert all(abs(g - 100e3) <= 21e3 for g in gaps)
    last = p.State.unpack(r.replies(p.STATE, 0)[-1].frame.payload)
    assert (last.pan_cur, last.flags & p.STATE_MOVING) == (0, 0)


def test_bad_frames_get_the_right_nak_and_no_motion():
    inputs = [
        (5, p.encode(p.GET_STATE, 5, version=2)),                    # version mismatch
        (20, p.encode(0x42, 6)),                                      # unknown type
        (40, p.encode(p.SET_GOAL, 7, b'\x00\x00')),                   # wrong length for SET_GOAL
        (60, bytearray(p.set_goal(8, 0, 0))[:-1] + b'\x00'),          # bad CRC
        (80, bytes([p.START, 0x30, 1, 1, 9])),                        # LEN > 16
    ]
    r = run(inputs, 0.5)
    assert r.replies(p.NAK, 5)[0].frame.payload == bytes([p.GET_STATE, p.ERR_VERSION])
    assert r.replies(p.NAK, 5)[0].frame.version == p.VERSION
    assert r.replies(p.NAK, 6)[0].frame.payload == bytes([0x42, p.ERR_TYPE])
    assert r.replies(p.NAK, 7)[0].frame.payload == bytes([p.SET_GOAL, p.ERR_LENGTH])
    unreadable = [f.frame.payload for f in r.replies(p.NAK, 0)]
    assert bytes([0, p.ERR_CRC]) in unreadable and bytes([0, p.ERR_LENGTH]) in unreadable
    assert all(abs(w - 1500.0) <= TOLERANCE_US for w in r.widths('pan') + r.widths('tilt'))


def corrupt(rng, frame):
    """A damaged copy of a frame: bit flips (CRC-8 0x07 catches any 1-3), truncation or insertion."""
    data = bytearray(frame)
    kind = rng.randrange(4)
    if kind == 0:
        for _ in range(rng.randint(1, 3)):
            i = rng.randrange(1, len(data))     # keep START so the frame is really parsed
            data[i] ^= 1 << rng.randrange(8)
        if bytes(data) == frame:
            data[-1] ^= 0x01
    elif kind == 1:
        data = data[:rng.randrange(1, len(data))]
    elif kind == 2:
        data.insert(rng.randrange(1, len(data)), rng.randrange(256))
    else:
        data = bytearray(rng.randrange(256) for _ in range(rng.randint(1, 24)))
    return bytes(data)


def test_fuzz_thousands_of_corrupt_frames_no_motion_no_hang():
    rng = random.Random(20261213)
    inputs, t = [], 10.0
    n_frames = 4000
    for i in range(n_frames):
        # Far-away goals, so a frame that slipped through would show as a big pulse change.
        victim = p.set_goal(1 + i % 250, rng.choice([0, 18000]), rng.choice([0, 18000]))
        inputs.append((t, corrupt(rng, victim)))
        t += 2.5
        if i % 50 == 49:
            inputs.append((t, p.get_state(251)))   # keeps the watchdog quiet and checks liveness
            t += 2.5
    t_end = t + 50
    inputs.append((t_end, p.get_state(252)))
    inputs.append((t_end + 20, p.set_goal(253, 4500, 13500)))
    duration = (t_end + 500) / 1000.0
    r = run(inputs, duration)
    assert r.returncode == 0, r.stderr
    assert r.fed.split('/')[0] == r.fed.split('/')[1], 'the harness could not feed all bytes: ' + r.fed
    # No motion while the garbage flowed...
    fuzz_widths = r.widths('pan', 0, t_end * 1000) + r.widths('tilt', 0, t_end * 1000)
    assert len(fuzz_widths) > 2 * 45 * (t_end / 1000.0)
    assert all(abs(w - 1500.0) <= TOLERANCE_US for w in fuzz_widths)
    # ...every liveness probe answered, the decoder stayed in sync, and it still obeys afterwards.
    assert len(r.replies(p.STATE, 251)) == n_frames // 50
    state = p.State.unpack(r.replies(p.STATE, 252)[0].frame.payload)
    assert (state.pan_goal, state.tilt_goal) == (9000, 9000)
    assert state.rx_errors > 0
    assert len(r.replies(p.NAK, 0)) > n_frames // 2
    assert r.replies(p.ACK, 253)
    assert r.last_width('pan', duration * 1e6) == pytest.approx(expected_width_us(4500), abs=TOLERANCE_US)
    assert not r.errors


def test_watchdog_holds_position_and_reports():
    # Start a 1.8 s move (90° at 50°/s), then fall silent at t = 0.5 s.
    slow = p.Config(0, 18000, 0, 18000, 5000, 1000, 100)
    r = run([(5, p.set_config(1, slow)), (500, p.set_goal(2, 18000, 9000))], 3.0)
    wd = [f for f in r.replies(p.STATE, 0) if p.State.unpack(f.frame.payload).flags & p.STATE_WATCHDOG]
    assert wd, 'no watchdog report'
    first = wd[0]
    assert first.t_us == pytest.approx(1500e3, abs=25e3)   # 1000 ms after the last frame
    state = p.State.unpack(first.frame.payload)
    assert state.pan_goal == state.pan_cur                   # goal frozen where the head was
    assert 13000 <= state.pan_cur <= 15000                   # about 50 frames of 100 cdeg
    hold = r.widths('pan', 1600e3)
    assert max(hold) - min(hold) <= 1.0                      # and it stays there
    assert hold[0] == pytest.approx(expected_width_us(state.pan_cur), abs=TOLERANCE_US)
    assert hold[0] < expected_width_us(18000) - 100


def test_watchdog_clears_on_next_frame():
    r = run([(5, p.set_config(1, DEFAULT)), (1500, p.get_state(9))], 1.7)
    assert any(p.State.unpack(f.frame.payload).flags & p.STATE_WATCHDOG for f in r.replies(p.STATE, 0))
    assert not p.State.unpack(r.replies(p.STATE, 9)[0].frame.payload).flags & p.STATE_WATCHDOG


def test_idle_cpu_load_is_low():
    r = run(keepalive(0, 2000, 100), 2.0)
    load = 1.0 - r.sleep_cycles / r.cycles
    assert 0.0 < load < 0.2   # the loop sleeps between interrupts; a busy-wait would show ~1.0
