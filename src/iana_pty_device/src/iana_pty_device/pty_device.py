"""A serial device on a pseudo-terminal, for byte-exact device emulators: the host opens a symlink (like the
udev symlink /dev/kobuki) that points at the pty slave; the emulator's protocol runs in tick() every period on
its own thread; an emulated USB disconnect removes the link and brings the device back as a new pty. ROS-free.

A pty has no modem lines and no baud rate: the host may set any speed; nothing reaches the emulator but bytes."""
import os
import pty
import threading
import time
import tty


class PtyPort:
    """The pty pair behind `link_path`; the emulator reads and writes the master side without blocking."""

    def __init__(self, link_path):
        self.link_path = link_path
        self._master = self._slave = None

    @property
    def is_open(self):
        return self._master is not None

    def open(self):
        self._master, self._slave = pty.openpty()
        tty.setraw(self._slave)   # no echo, no newline translation: a raw serial line
        os.set_blocking(self._master, False)
        # replace the link atomically: a host polling for the device never sees a half-made one
        tmp = self.link_path + '.tmp'
        if os.path.lexists(tmp):
            os.unlink(tmp)
        os.symlink(os.ttyname(self._slave), tmp)
        os.replace(tmp, self.link_path)

    def close(self):
        if os.path.lexists(self.link_path):
            os.unlink(self.link_path)
        for fd in (self._master, self._slave):
            if fd is not None:
                os.close(fd)
        self._master = self._slave = None

    def read(self):
        """Everything the host has written so far (b'' if nothing or closed)."""
        out = b''
        while self._master is not None:
            try:
                data = os.read(self._master, 4096)
            except (BlockingIOError, OSError):
                break
            if not data:
                break
            out += data
        return out

    def write(self, data):
        """Writes to the host; False if the bytes were lost (port closed, or nobody reads and the buffer is
        full: lost like on a wire)."""
        if self._master is None:
            return False
        try:
            os.write(self._master, data)
        except (BlockingIOError, OSError):
            return False
        return True


class PtyDevice:
    """Runs `tick(port)` every `period` seconds while the device is connected and `offline_tick()` (if given)
    while an emulated disconnect lasts; `on_reconnect()` runs after the new pty is up, before the next tick
    (a replugged device starts with fresh parser state)."""

    def __init__(self, link_path, period, tick, offline_tick=None, on_reconnect=None):
        self.port = PtyPort(link_path)
        self.period = period
        self._tick = tick
        self._offline_tick = offline_tick
        self._on_reconnect = on_reconnect
        self._offline_until = 0.0
        self._lock = threading.Lock()
        self._running = False
        self._thread = None

    def disconnect(self, seconds):
        """The device vanishes (pty closed, link removed) and reappears as a new pty after `seconds`."""
        with self._lock:
            self._offline_until = time.monotonic() + float(seconds)

    def offline(self):
        with self._lock:
            return time.monotonic() < self._offline_until

    def start(self):
        self.port.open()
        self._running = True
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def stop(self):
        self._running = False
        if self._thread:
            self._thread.join(2.0)
        self.port.close()

    def step(self):
        """One period: close, reopen or tick. Public so that tests can drive the device without the thread."""
        if self.offline():
            if self.port.is_open:
                self.port.close()
            if self._offline_tick:
                self._offline_tick()
            return
        if not self.port.is_open:
            self.port.open()
            if self._on_reconnect:
                self._on_reconnect()
        self._tick(self.port)

    def _run(self):
        next_t = time.monotonic()
        while self._running:
            now = time.monotonic()
            if now < next_t:
                time.sleep(next_t - now)
            next_t += self.period
            if next_t < time.monotonic() - 1.0:   # fell far behind (suspended): do not burst
                next_t = time.monotonic()
            self.step()
