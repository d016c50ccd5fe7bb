#!/usr/bin/env python3
"""Firmware benchmarks in simavr: pulse width error, CPU load of the loop, protocol throughput.

Prints figures; asserts nothing. AVR-time figures are deterministic; the pty round-trip figure
depends on this machine's load. Usage (workspace sourced):
    nice rosrun iana_camera_pan_tilt benchmark_firmware.py
"""
import math
import os
import statistics
import subprocess
import tempfile
import time

from iana_camera_pan_tilt import protocol as p
from iana_camera_pan_tilt.firmware_sim import binary, expected_width_us, run
from iana_camera_pan_tilt.link import PanTiltLink

FAST = p.Config(0, 18000, 0, 18000, 60000, 1000, 100)
LINE_BYTES_PER_S = 117647 / 10.0  # 8N1 at the firmware's actual baud rate


def percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(math.ceil(q / 100.0 * len(values))) - 1)]


def pulse_width_error():
    angles = list(range(0, 18001, 250))
    inputs = [(5, p.set_config(1, FAST))]
    period_ms = 250   # a 180° move at 600°/s takes 15 frames; the window starts after 180 ms
    for i, a in enumerate(angles):
        inputs.append((50 + i * period_ms, p.set_goal(1 + i % 250, a, 18000 - a)))
        inputs.append((50 + i * period_ms + 100, p.get_state(251)))  # traffic while pulses run
    r = run(inputs, (50 + len(angles) * period_ms) / 1000.0)
    errors = []
    for i, a in enumerate(angles):
        t0 = (50 + i * period_ms + 180) * 1000.0   # settled
        t1 = (50 + (i + 1) * period_ms) * 1000.0
        for q in r.pulses:
            if t0 <= q.rise_us < t1:
                target = a if q.axis == 'pan' else 18000 - a
                errors.append(q.width_us - expected_width_us(target))
    abs_err = [abs(e) for e in errors]
    print('pulse width error over %d settled pulses, %d angles 0..180 deg, both servos, with serial traffic:'
          % (len(errors), len(angles)))
    print('  mean %+.2f us, mean |e| %.2f us, p95 |e| %.2f us, max |e| %.2f us (spec +-10 us; 1 deg = 5.56 us)'
          % (statistics.mean(errors), statistics.mean(abs_err), percentile(abs_err, 95), max(abs_err)))


def cpu_load():
    cases = {
        'idle (10 Hz state reports only)': [(t, p.get_state(200)) for t in range(0, 5000, 500)],
        'tracking (SET_GOAL at 20 Hz + reports)': [(t, p.set_goal(1 + (t // 50) % 250, 9000 + (t % 2000), 9000))
                                                   for t in range(0, 5000, 50)],
        'saturated line (back-to-back SET_GOAL)': [(0, p.set_goal(7, 9000, 9000) * 5000)],
    }
    print('CPU load of the firmware loop (1 - sleep cycles / all cycles, 5 s of AVR time):')
    for name, inputs in cases.items():
        r = run(inputs, 5.0)
        print('  %-42s %.2f %%' % (name, 100.0 * (1.0 - r.sleep_cycles / r.cycles)))


def throughput():
    print('protocol throughput at 115200 baud (117647 actual), AVR time, requests streamed without waiting for replies:')
    # GET_STATE is paced a little slower than its 17-byte reply (1.45 ms on the line); back to back the replies
    # could not keep up and the receive buffer would overrun (the firmware then NAKs OVERFLOW).
    for name, frame, n, spacing_ms in (('GET_STATE -> STATE', p.get_state(9), 3000, 1.7),
                                       ('SET_GOAL -> ACK', p.set_goal(9, 4500, 9000), 3000, 0.0)):
        # From t = 5 ms: at t = 0 the firmware has not enabled its UART yet.
        inputs = [(5 + i * spacing_ms, frame) for i in range(n)] if spacing_ms else [(5, frame * n)]
        t_feed = 0.005 + n * max(len(frame) / LINE_BYTES_PER_S, spacing_ms / 1000.0)
        r = run(inputs, t_feed + 0.5)
        replies = [f for f in r.frames if f.frame.seq == 9]
        span = (replies[-1].t_us - replies[0].t_us) / 1e6
        rate = (len(replies) - 1) / span
        rx_bytes = sum(len(p.encode(f.frame.type, f.frame.seq, f.frame.payload)) for f in replies)
        print('  %-20s %d/%d answered, %.0f requests/s, host->fw %.0f B/s, fw->host %.0f B/s (line max %.0f B/s)'
              % (name, len(replies), n, rate, rate * len(frame), rx_bytes / len(replies) * rate, LINE_BYTES_PER_S))


def pty_round_trip():
    with tempfile.TemporaryDirectory() as tmp:
        link_path = os.path.join(tmp, 'arduino')
        sim = subprocess.Popen([binary('pan_tilt_sim'), '--pty', link_path, binary('pan_tilt.elf')],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            while not os.path.exists(link_path):
                time.sleep(0.02)
            import serial
            port = serial.Serial(link_path, 115200, timeout=0.005)
            link = PanTiltLink(port, reply_timeout=1.0, retries=0)
            link.get_state()
            n, t0 = 300, time.monotonic()
            for i in range(n):
                link.set_goal(9000 + (i % 100) * 10, 9000)
            dt = time.monotonic() - t0
            print('pyserial over the simavr pty (real-time AVR clock, this machine): %d SET_GOAL round trips, '
                  '%.2f ms each, %.0f/s' % (n, 1000.0 * dt / n, n / dt))
            port.close()
        finally:
            sim.terminate()
            sim.wait(timeout=5)


if __name__ == '__main__':
    pulse_width_error()
    cpu_load()
    throughput()
    pty_round_trip()
