"""The driver logic of arduino_controller without ROS: connect, configure, command, keep alive, reconnect.

One thread calls spin_once() in a loop and owns the port; command() may be called from any thread.
"""
import math
import threading
import time
from dataclasses import dataclass

from iana_camera_pan_tilt import protocol
from iana_camera_pan_tilt.link import LinkError, PanTiltLink, VersionMismatch
from iana_camera_pan_tilt.servo_mapping import AxisMapping, slew_to_servo


@dataclass
class ControllerConfig:
    """Every value the node reads from its parameters (units in the names or comments)."""
    serial_port: str = '/dev/arduino'
    serial_baudrate: int = 115200
    init_timeout_sec: float = 5.0      # after opening: the Uno resets and its bootloader waits ~1.5 s
    write_timeout_sec: float = 3.0
    read_timeout_sec: float = 1.0      # per request, before it is repeated
    retries: int = 2
    pan: AxisMapping = AxisMapping(-math.pi / 2, math.pi / 2)
    tilt: AxisMapping = AxisMapping(-math.pi / 2, math.pi / 2)
    slew_rate: float = math.radians(100.0)   # rad/s
    firmware_watchdog_ms: int = 1000
    report_period_ms: int = 100
    keepalive_period_sec: float = 0.3        # well under the firmware watchdog
    reconnect_period_sec: float = 1.0
    initial_pan: float = 0.0                 # rad
    initial_tilt: float = 0.0                # rad

    def firmware_config(self):
        pan_min, pan_max = self.pan.servo_limits()
        tilt_min, tilt_max = self.tilt.servo_limits()
        return protocol.Config(pan_min, pan_max, tilt_min, tilt_max, slew_to_servo(self.slew_rate),
                               self.firmware_watchdog_ms, self.report_period_ms)


@dataclass(frozen=True)
class HeadState:
    """Measured head state in REP 103 joint angles (rad)."""
    pan: float
    tilt: float
    pan_goal: float
    tilt_goal: float
    moving: bool
    watchdog: bool


def serial_opener(config):
    """Opens the real port; imported lazily so the core has no hard pyserial dependency in tests."""
    import serial
    # A short read timeout keeps the loop responsive; request() waits read_timeout_sec in total.
    return serial.Serial(config.serial_port, config.serial_baudrate, timeout=0.02,
                         write_timeout=config.write_timeout_sec)


class ArduinoController:
    """Args:
        config: ControllerConfig.
        on_state: called with a HeadState for every firmware state report.
        log: log(level, message) with level in 'debug', 'info', 'warn', 'error'.
        open_port: opens the port for a config (serial_opener by default).
        clock: monotonic time in s.
    """

    def __init__(self, config, on_state, log, open_port=serial_opener, clock=time.monotonic):
        self._cfg = config
        self._on_state = on_state
        self._log = log
        self._open_port = open_port
        self._clock = clock
        self._lock = threading.Lock()
        self._pending = None  # (pan_cdeg, tilt_cdeg) guarded by _lock
        self._last_goal = None  # last goal the firmware acknowledged; re-sent after a reconnect
        self._port = None
        self._link = None
        self._next_connect = 0.0
        self._last_sent = 0.0
        self.connected = False
        self.version_mismatch = None

    def command(self, pan, tilt):
        """Queues a goal in rad. NaN/inf raise ValueError; out-of-limit values are clamped.

        Returns a list of human-readable notes about clamping (empty when the goal was fine).
        """
        notes = []
        pan_c, pan_clamped = self._cfg.pan.clamp(pan)
        tilt_c, tilt_clamped = self._cfg.tilt.clamp(tilt)
        if pan_clamped:
            notes.append('pan %.3f rad clamped to %.3f' % (pan, pan_c))
        if tilt_clamped:
            notes.append('tilt %.3f rad clamped to %.3f' % (tilt, tilt_c))
        with self._lock:
            self._pending = (self._cfg.pan.to_servo(pan_c), self._cfg.tilt.to_servo(tilt_c))
        return notes

    def _state_from_firmware(self, s):
        head = HeadState(self._cfg.pan.to_joint(s.pan_cur), self._cfg.tilt.to_joint(s.tilt_cur),
                         self._cfg.pan.to_joint(s.pan_goal), self._cfg.tilt.to_joint(s.tilt_goal),
                         bool(s.flags & protocol.STATE_MOVING), bool(s.flags & protocol.STATE_WATCHDOG))
        self._on_state(head)

    def _disconnect(self, reason, retry_after):
        if self.connected or self._port is not None:
            self._log('warn' if not isinstance(reason, VersionMismatch) else 'error',
                      'pan/tilt link to %s lost: %s' % (self._cfg.serial_port, reason))
        self.connected = False
        self._link = None
        if self._port is not None:
            try:
                self._port.close()
            except Exception:  # noqa: BLE001 - the device may already be gone; closing is best effort
                pass
        self._port = None
        self._next_connect = self._clock() + retry_after

    def _connect(self):
        try:
            self._port = self._open_port(self._cfg)
        except Exception as e:  # noqa: BLE001 - pyserial raises SerialException/OSError/ValueError
            self._port = None
            self._next_connect = self._clock() + self._cfg.reconnect_period_sec
            self._log('warn', 'cannot open pan/tilt port %s: %s (retrying every %.1f s)'
                      % (self._cfg.serial_port, e, self._cfg.reconnect_period_sec))
            return
        link = PanTiltLink(self._port, reply_timeout=self._cfg.read_timeout_sec, retries=0,
                           on_state=self._state_from_firmware, clock=self._clock)
        deadline = self._clock() + self._cfg.init_timeout_sec
        try:
            while True:
                try:
                    link.get_state()
                    break
                except VersionMismatch:
                    raise
                except LinkError:
                    if self._clock() >= deadline:
                        raise LinkError('no answer within init_timeout %.1f s' % self._cfg.init_timeout_sec)
            link.retries = self._cfg.retries  # the boot probe above is one try per reply timeout
            link.set_config(self._cfg.firmware_config())
            with self._lock:
                if self._pending is None:
                    # A reset firmware is back at its home pose: restore what was commanded before.
                    self._pending = self._last_goal or (
                        self._cfg.pan.to_servo(self._cfg.pan.clamp(self._cfg.initial_pan)[0]),
                        self._cfg.tilt.to_servo(self._cfg.tilt.clamp(self._cfg.initial_tilt)[0]))
        except VersionMismatch as e:
            self.version_mismatch = e.theirs
            self._disconnect(e, 5 * self._cfg.reconnect_period_sec)
            return
        except (LinkError, OSError, ValueError) as e:
            self._disconnect(e, self._cfg.reconnect_period_sec)
            return
        except Exception as e:  # noqa: BLE001 - pyserial's SerialException is not an OSError
            self._disconnect(e, self._cfg.reconnect_period_sec)
            return
        self._link = link
        self.connected = True
        self.version_mismatch = None
        self._last_sent = self._clock()
        self._log('info', 'pan/tilt firmware answering on %s' % self._cfg.serial_port)

    def spin_once(self):
        """One step of the serial loop; never raises for device trouble."""
        if not self.connected:
            if self._clock() >= self._next_connect:
                self._connect()
            else:
                time.sleep(0.02)
            return
        goal = None
        try:
            with self._lock:
                goal, self._pending = self._pending, None
            if goal is not None:
                if self._link.set_goal(*goal):
                    self._log('warn', 'firmware clamped goal %s to its limits' % (goal,))
                self._last_goal = goal
                self._last_sent = self._clock()
            elif self._clock() - self._last_sent >= self._cfg.keepalive_period_sec:
                self._link.get_state()
                self._last_sent = self._clock()
            else:
                self._link.poll()
        except VersionMismatch as e:
            self.version_mismatch = e.theirs
            self._disconnect(e, 5 * self._cfg.reconnect_period_sec)
        except Exception as e:  # noqa: BLE001 - LinkError, OSError, serial.SerialException alike
            if goal is not None:
                with self._lock:
                    if self._pending is None:
                        self._pending = goal  # resend after reconnecting
            self._disconnect(e, self._cfg.reconnect_period_sec)

    def close(self):
        self._disconnect('shutdown', 0.0)
