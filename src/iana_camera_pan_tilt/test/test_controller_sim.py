"""arduino_controller's core (ArduinoController + PanTiltLink) against the real firmware in simavr,
over a pseudo-terminal and pyserial, as on the robot. AVR time runs at wall-clock speed here."""
import math
import os
import subprocess
import time

import pytest

from iana_camera_pan_tilt.controller import ArduinoController, ControllerConfig

from iana_camera_pan_tilt.firmware_sim import binary


class Sim:
    def __init__(self, link):
        self.link = link
        self.proc = None

    def start(self):
        self.proc = subprocess.Popen([binary('pan_tilt_sim'), '--pty', self.link, binary('pan_tilt.elf')],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 5
        while not os.path.exists(self.link):
            assert time.monotonic() < deadline, 'pan_tilt_sim did not create its pty'
            time.sleep(0.02)

    def stop(self):
        if self.proc:
            self.proc.terminate()
            self.proc.wait(timeout=5)
            self.proc = None


@pytest.fixture
def sim(tmp_path):
    s = Sim(str(tmp_path / 'arduino'))
    s.start()
    yield s
    s.stop()


def make_controller(port, states, logs):
    cfg = ControllerConfig(serial_port=port, init_timeout_sec=3.0, read_timeout_sec=0.3,
                           reconnect_period_sec=0.2, slew_rate=math.radians(200.0))
    return ArduinoController(cfg, states.append, lambda level, msg: logs.append((level, msg)))


def spin_until(ctrl, predicate, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ctrl.spin_once()
        if predicate():
            return True
    return False


def test_moves_head_and_reads_back_state(sim):
    states, logs = [], []
    ctrl = make_controller(sim.link, states, logs)
    assert spin_until(ctrl, lambda: ctrl.connected, 5.0), logs
    assert ctrl.command(0.5, -0.3) == []
    assert spin_until(ctrl, lambda: states and abs(states[-1].pan - 0.5) < 0.002
                      and abs(states[-1].tilt + 0.3) < 0.002, 4.0), states[-3:]
    last = states[-1]
    assert last.pan_goal == pytest.approx(0.5, abs=0.002) and not last.watchdog
    # Intermediate reports show the slew: the head did not jump.
    pans = [s.pan for s in states]
    assert any(0.05 < p < 0.45 for p in pans)
    ctrl.close()


def test_bad_commands_are_refused_or_clamped(sim):
    states, logs = [], []
    ctrl = make_controller(sim.link, states, logs)
    assert spin_until(ctrl, lambda: ctrl.connected, 5.0)
    with pytest.raises(ValueError):
        ctrl.command(float('nan'), 0.0)
    notes = ctrl.command(3.0, 0.0)
    assert notes and 'clamped' in notes[0]
    assert spin_until(ctrl, lambda: states and abs(states[-1].pan - math.pi / 2) < 0.002, 4.0)
    ctrl.close()


def test_reconnects_after_the_device_disappears(sim):
    states, logs = [], []
    ctrl = make_controller(sim.link, states, logs)
    assert spin_until(ctrl, lambda: ctrl.connected, 5.0)
    ctrl.command(0.3, 0.0)
    assert spin_until(ctrl, lambda: states and abs(states[-1].pan - 0.3) < 0.002, 4.0)
    sim.stop()
    assert spin_until(ctrl, lambda: not ctrl.connected, 5.0)
    assert any(level == 'warn' for level, _ in logs)
    sim.start()   # a fresh firmware, back at home
    assert spin_until(ctrl, lambda: ctrl.connected, 8.0), logs[-3:]
    n = len(states)
    # The last goal is restored without a new command.
    assert spin_until(ctrl, lambda: len(states) > n and abs(states[-1].pan - 0.3) < 0.002, 4.0)
    ctrl.command(-0.2, 0.1)
    assert spin_until(ctrl, lambda: states and abs(states[-1].pan + 0.2) < 0.002, 4.0)
    ctrl.close()


def test_missing_device_is_logged_and_retried(tmp_path):
    states, logs = [], []
    ctrl = make_controller(str(tmp_path / 'nothing'), states, logs)
    for _ in range(30):
        ctrl.spin_once()
    assert not ctrl.connected
    assert len([m for level, m in logs if 'cannot open' in m]) >= 2
