"""ROS wrapper of FramePairer: the simulator's camera (in/*) onto the driver's topics (out/*), stamped on
arrival in this machine's clock."""
import rospy
from sensor_msgs.msg import CameraInfo, Image

from iana_hw_emulation.restamp import FramePairer


class CameraRelay:
    def __init__(self):
        self.pairer = FramePairer(int(rospy.get_param('~max_pending', 4)))
        self.image_pub = rospy.Publisher('out/image_raw', Image, queue_size=2)
        self.info_pub = rospy.Publisher('out/camera_info', CameraInfo, queue_size=2)
        self.reported_drops = 0
        rospy.Subscriber('in/image_raw', Image, lambda m: self.on_message(m, image=m), queue_size=2,
                         buff_size=2 ** 24)
        rospy.Subscriber('in/camera_info', CameraInfo, lambda m: self.on_message(m, info=m), queue_size=2)

    def on_message(self, msg, image=None, info=None):
        ready = self.pairer.add(msg.header.stamp.to_nsec(), rospy.Time.now(), image=image, info=info)
        if self.pairer.dropped != self.reported_drops:
            rospy.logwarn_throttle(10.0, 'camera relay: %d image/camera_info halves without a partner dropped'
                                   % self.pairer.dropped)
            self.reported_drops = self.pairer.dropped
        if ready is None:
            return
        stamp, image, info = ready
        image.header.stamp = info.header.stamp = stamp
        self.image_pub.publish(image)
        self.info_pub.publish(info)


def main():
    rospy.init_node('camera_relay')
    CameraRelay()
    rospy.spin()
