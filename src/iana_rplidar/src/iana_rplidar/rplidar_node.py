"""ROS wrapper of the RPLidar A1 driver: LaserScan on `scan` in rplidar_ros's conventions."""
import time

import rospy
import serial
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Empty, EmptyResponse

from iana_rplidar.driver import LidarError, RplidarDriver
from iana_rplidar.scan import ScanConfig, to_scan


class RplidarNode:
    def __init__(self):
        g = lambda n, d: rospy.get_param('~' + n, d)   # noqa: E731
        self.port_name = g('serial_port', '/dev/rplidar')
        self.baud = g('serial_baudrate', 115200)
        self.frame_id = g('frame_id', 'laser')
        self.config = ScanConfig(angle_compensate=g('angle_compensate', True), inverted=g('inverted', False),
                                 range_max=g('range_max', 12.0))
        self.stall_timeout = g('stall_timeout', 1.0)
        self.retry_period = g('retry_period', 1.0)
        self.min_nodes = g('min_nodes_per_revolution', 100)
        self.pub = rospy.Publisher('scan', LaserScan, queue_size=5)
        rospy.Service('stop_motor', Empty, self.on_stop)
        rospy.Service('start_motor', Empty, self.on_start)
        self.port = None
        self.driver = None
        self.motor_wanted = True
        self.restart = True
        self.last_rev_time = None

    def on_stop(self, _req):
        self.motor_wanted = False
        self.restart = True
        return EmptyResponse()

    def on_start(self, _req):
        self.motor_wanted = True
        self.restart = True
        return EmptyResponse()

    def close(self, reason):
        rospy.logerr('RPLidar on %s: %s; restarting', self.port_name, reason)
        try:
            self.port.close()
        except Exception:   # noqa: BLE001 — the device may be gone; closing is best effort
            pass
        self.port = self.driver = None

    def open_and_start(self):
        try:
            if self.port is None:
                self.port = serial.Serial(self.port_name, self.baud, timeout=0.02)
                self.driver = RplidarDriver(self.port, min_nodes=self.min_nodes)
            if not self.motor_wanted:
                self.driver.stop()
                self.restart = False
                return
            info, health = self.driver.start()
        except (serial.SerialException, OSError) as e:
            rospy.logwarn_throttle(10.0, 'cannot open %s: %s (retrying every %.1f s)' % (self.port_name, e, self.retry_period))
            self.port = self.driver = None
            time.sleep(self.retry_period)
            return
        except LidarError as e:
            self.close(str(e))
            time.sleep(self.retry_period)
            return
        rospy.loginfo('RPLidar %s firmware %s hardware %d health %d on %s', info.model_name, info.firmware,
                      info.hardware, health.status, self.port_name)
        self.restart = False
        self.last_rev_time = None

    def spin(self):
        while not rospy.is_shutdown():
            if self.restart or self.driver is None:
                self.open_and_start()
                continue
            if not self.motor_wanted:
                time.sleep(0.1)
                continue
            try:
                revs = self.driver.poll()
            except (serial.SerialException, OSError) as e:
                self.close(e)
                continue
            for nodes, t_first in revs:
                self.publish(nodes, t_first)
            if self.driver.stalled(self.stall_timeout):
                rospy.logerr('RPLidar: no measurements for %.1f s (stalled motor or protection stop)', self.stall_timeout)
                self.restart = True
            st = self.driver.nodes.stats
            if st.rejected_bytes:
                rospy.logwarn_throttle(10.0, 'RPLidar: %d bytes rejected by the node resync, %d revolutions dropped as incomplete'
                                       % (st.rejected_bytes, self.driver.revs.dropped))

    def publish(self, nodes, t_first):
        now_wall = time.monotonic()
        scan_time = (now_wall - t_first) if t_first is not None else 0.0
        arrays = to_scan(nodes, self.config)
        m = LaserScan()
        # the revolution's first node arrived scan_time ago (rplidar_ros stamps the start of the wait)
        m.header.stamp = rospy.Time.now() - rospy.Duration.from_sec(max(0.0, scan_time))
        m.header.frame_id = self.frame_id
        m.angle_min, m.angle_max, m.angle_increment = arrays.angle_min, arrays.angle_max, arrays.angle_increment
        m.scan_time = scan_time
        m.time_increment = scan_time / max(1, len(arrays.ranges) - 1)
        m.range_min, m.range_max = self.config.range_min, self.config.range_max
        m.ranges = arrays.ranges
        m.intensities = arrays.intensities
        self.pub.publish(m)


def main():
    rospy.init_node('rplidar_node')
    RplidarNode().spin()
