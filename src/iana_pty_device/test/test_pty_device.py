"""The pty device as a host sees it: a raw serial line behind a symlink, a periodic loop, an emulated
disconnect that removes the link and brings the device back as a new pty."""
import os
import select
import termios
import time

from iana_pty_device.pty_device import PtyDevice, PtyPort


def read_for(fd, seconds):
    out, end = b'', time.monotonic() + seconds
    while time.monotonic() < end:
        if select.select([fd], [], [], 0.02)[0]:
            try:
                out += os.read(fd, 4096)
            except OSError:   # the device went away under us
                break
    return out


def test_port_is_a_raw_line_behind_an_atomic_symlink(tmp_path):
    link = str(tmp_path / 'dev')
    port = PtyPort(link)
    assert not port.is_open and port.read() == b'' and not port.write(b'x')
    port.open()
    try:
        assert os.path.islink(link) and os.readlink(link).startswith('/dev/pts/')
        assert not os.path.lexists(link + '.tmp')
        fd = os.open(link, os.O_RDWR | os.O_NOCTTY)
        lflag = termios.tcgetattr(fd)[3]
        assert not lflag & (termios.ECHO | termios.ICANON)     # raw: no echo, no line editing
        data = bytes(range(256)) * 4                          # every byte value, including \r \n ^C ^D
        os.write(fd, data)
        got, end = b'', time.monotonic() + 2.0
        while len(got) < len(data) and time.monotonic() < end:
            got += port.read()
        assert got == data
        assert port.write(b'\xaa\x55\x00\r\n')
        assert read_for(fd, 0.2) == b'\xaa\x55\x00\r\n'
        os.close(fd)
    finally:
        port.close()
    assert not os.path.lexists(link) and not port.is_open
    port.open()      # a stale link from a previous run is replaced, not an error
    port.open()
    port.close()


def test_device_ticks_periodically_and_survives_a_disconnect(tmp_path):
    link = str(tmp_path / 'dev')
    ticks, offline, reconnects = [], [], []

    def tick(port):
        ticks.append(time.monotonic())
        port.write(b'%d;' % len(ticks))

    dev = PtyDevice(link, 0.01, tick, offline_tick=lambda: offline.append(1),
                    on_reconnect=lambda: reconnects.append(1))
    dev.start()
    try:
        first = os.readlink(link)
        fd = os.open(link, os.O_RDWR | os.O_NOCTTY)
        assert read_for(fd, 0.3).count(b';') >= 10            # about 30 ticks in 0.3 s at 100 Hz
        dev.disconnect(0.3)
        time.sleep(0.1)
        assert not os.path.lexists(link) and dev.offline()
        n_offline = len(offline)
        time.sleep(0.4)
        assert n_offline >= 3 and not dev.offline()
        assert reconnects == [1]
        assert os.path.islink(link)
        os.close(fd)
        fd = os.open(link, os.O_RDWR | os.O_NOCTTY)           # the host reopens the (new) device
        assert read_for(fd, 0.2).count(b';') >= 5
        os.close(fd)
        assert len(ticks) > 20 and first.startswith('/dev/pts/')
    finally:
        dev.stop()
    assert not os.path.lexists(link)


def test_step_without_thread(tmp_path):
    """step() runs one period in the caller's thread (tests drive an emulator deterministically)."""
    link = str(tmp_path / 'dev')
    seen = []
    dev = PtyDevice(link, 1.0, lambda port: seen.append(port.is_open))
    dev.step()
    assert seen == [True] and os.path.islink(link)
    dev.disconnect(10.0)
    dev.step()
    assert seen == [True] and not os.path.lexists(link)
    dev.port.close()
