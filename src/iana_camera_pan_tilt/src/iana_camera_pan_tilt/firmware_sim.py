"""Runs the pan/tilt firmware in the simavr harness (script mode) and parses what it recorded.

The firmware ELF and the harness are built by this package's CMake (pan_tilt_firmware target)
into $PAN_TILT_BIN_DIR; outside catkin set that variable or build with
`make -C firmware/pan_tilt BUILD=<dir> all sim tool`.
"""
import os
import subprocess
import tempfile
from dataclasses import dataclass, field

from iana_camera_pan_tilt import protocol


def bin_dir():
    """$PAN_TILT_BIN_DIR, else the catkin devel/install lib dir of this package (where CMake puts them)."""
    d = os.environ.get('PAN_TILT_BIN_DIR')
    if d:
        return d
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        candidate = os.path.join(prefix, 'lib', 'iana_camera_pan_tilt')
        if prefix and os.path.exists(os.path.join(candidate, 'pan_tilt_sim')):
            return candidate
    raise RuntimeError('pan_tilt_sim not found: set PAN_TILT_BIN_DIR or source the catkin workspace')


def binary(name):
    path = os.path.join(bin_dir(), name)
    if not os.path.exists(path):
        raise RuntimeError('%s not built (needs gcc-avr, avr-libc, libsimavr-dev, libelf-dev)' % path)
    return path


@dataclass
class Pulse:
    axis: str      # 'pan' or 'tilt'
    rise_us: float
    width_us: float


@dataclass
class RxFrame:
    t_us: float    # AVR time of the frame's last byte
    frame: protocol.Frame


@dataclass
class SimRun:
    pulses: list
    frames: list
    errors: list           # decode errors in the firmware's output (must stay empty)
    cycles: int
    sleep_cycles: int
    fed: str
    returncode: int
    stderr: str = ''
    raw_out: bytes = field(default=b'')

    def widths(self, axis, t0_us=0.0, t1_us=float('inf')):
        return [p.width_us for p in self.pulses if p.axis == axis and t0_us <= p.rise_us < t1_us]

    def last_width(self, axis, before_us):
        w = [p for p in self.pulses if p.axis == axis and p.rise_us < before_us]
        return w[-1].width_us

    def replies(self, frame_type, seq=None):
        return [f for f in self.frames
                if f.frame.type == frame_type and (seq is None or f.frame.seq == seq)]


def run(inputs, duration_s):
    """inputs: list of (t_ms, bytes) written to the firmware's UART from that AVR time on."""
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, 'in.txt')
        with open(script, 'w') as f:
            for t_ms, data in inputs:
                f.write('%.3f %s\n' % (t_ms, bytes(data).hex(' ')))
        uart_log = os.path.join(tmp, 'uart.txt')
        pulse_log = os.path.join(tmp, 'pulses.txt')
        proc = subprocess.run(
            [binary('pan_tilt_sim'), '--script', script, '--duration', str(duration_s),
             '--uart-log', uart_log, '--pulse-log', pulse_log, binary('pan_tilt.elf')],
            capture_output=True, text=True, timeout=120)
        pulses = []
        with open(pulse_log) as f:
            for line in f:
                axis, rise, width = line.split()
                pulses.append(Pulse(axis, float(rise), float(width)))
        decoder = protocol.Decoder()
        frames, errors, raw = [], [], bytearray()
        with open(uart_log) as f:
            for line in f:
                t_us, byte = line.split()
                raw.append(int(byte, 16))
                for ev in decoder.feed(bytes([int(byte, 16)])):
                    if isinstance(ev, protocol.Frame):
                        frames.append(RxFrame(float(t_us), ev))
                    else:
                        errors.append(ev)
    stats = dict(kv.split('=') for kv in proc.stdout.strip().splitlines()[-1].split()[1:])
    return SimRun(pulses, frames, errors, int(stats['cycles']), int(stats['sleep_cycles']), stats['fed'],
                  proc.returncode, proc.stderr, bytes(raw))


def expected_width_us(cdeg):
    """Thesis §3.10.1: 1.0 ms at 0°, 2.0 ms at 180°, linear."""
    return 1000.0 + cdeg / 18000.0 * 1000.0
