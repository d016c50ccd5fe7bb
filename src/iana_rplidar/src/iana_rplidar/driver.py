"""Host side of the RPLidar A1 link on any serial-like object (read(n), write(b), dtr), ROS-free: the start
sequence rplidar_ros uses (STOP, GET_INFO, GET_HEALTH with RESET on a protection stop, motor on, SCAN), then
nodes -> complete revolutions, with a stall watchdog."""
import time

from iana_rplidar import protocol as p
from iana_rplidar.scan import RevolutionAssembler


class LidarError(Exception):
    pass


class RplidarDriver:
    def __init__(self, link, clock=time.monotonic, response_timeout=1.0, min_nodes=100):
        self.link = link
        self.clock = clock
        self.response_timeout = response_timeout
        self.nodes = p.NodeParser()
        self.revs = RevolutionAssembler(min_nodes)
        self.info = None
        self.health = None
        self.last_node_time = None
        self.rev_start_time = None

    def _set_motor(self, on):
        # A1 through the USB adapter: DTR cleared = motor on (SDK startMotor()/stopMotor()); a pty has no DTR
        try:
            self.link.dtr = not on
        except (OSError, ValueError, AttributeError):
            pass

    def _query(self, cmd, descriptor):
        finder = p.ResponseFinder()
        self.link.write(p.request(cmd))
        end = self.clock() + self.response_timeout
        while self.clock() < end:
            finder.feed(self.link.read(256))
            data = finder.take(descriptor)
            if data is not None:
                return data
        raise LidarError('no answer to command 0x%02X within %.1f s' % (cmd, self.response_timeout))

    def _drain(self, seconds):
        end = self.clock() + seconds
        while self.clock() < end:
            self.link.read(4096)

    def start(self):
        """The start sequence; raises LidarError when the device does not answer or stays in error."""
        self.link.write(p.request(p.CMD_STOP))
        self._drain(0.05)              # >= 1 ms after STOP; throws away a running scan's bytes
        self.info = p.DeviceInfo.decode(self._query(p.CMD_GET_INFO, p.INFO_DESCRIPTOR))
        self.health = p.Health.decode(self._query(p.CMD_GET_HEALTH, p.HEALTH_DESCRIPTOR))
        if self.health.status == p.HEALTH_ERROR:
            self.link.write(p.request(p.CMD_RESET))
            self._drain(0.5)           # >= 2 ms; the boot banner follows
            self.health = p.Health.decode(self._query(p.CMD_GET_HEALTH, p.HEALTH_DESCRIPTOR))
            if self.health.status == p.HEALTH_ERROR:
                raise LidarError('health error 0x%04X persists after RESET' % self.health.error_code)
        self._set_motor(True)
        self.link.write(p.request(p.CMD_SCAN))
        finder = p.ResponseFinder()
        end = self.clock() + self.response_timeout
        while self.clock() < end:
            finder.feed(self.link.read(256))
            if finder.take(p.SCAN_DESCRIPTOR) is not None:
                self.nodes = p.NodeParser()
                self.revs.reset()
                self.last_node_time = self.clock()
                self.feed(finder.rest())
                return self.info, self.health
        raise LidarError('no scan descriptor')

    def stop(self):
        self.link.write(p.request(p.CMD_STOP))
        self._set_motor(False)

    def feed(self, data):
        """[(nodes of one complete revolution, clock time of its first node)] found in `data`."""
        now = self.clock()
        out = []
        nodes = self.nodes.feed(data)
        if nodes:
            self.last_node_time = now
        for node in nodes:
            if node.start:
                started = self.rev_start_time
                self.rev_start_time = now
            done = self.revs.add(node)
            if done is not None:
                out.append((done, started))
        return out

    def poll(self):
        return self.feed(self.link.read(4096))

    def stalled(self, timeout):
        return self.last_node_time is not None and self.clock() - self.last_node_time > timeout
