#!/usr/bin/env python3
"""Stand-in for SLAM in tests and benchmarks: republishes the simulator's ground-truth map as `map` and
broadcasts an identity map -> odom (the simulator's map frame is the start pose, where odom starts too).
Only for test launches: with SLAM running, SLAM owns both."""
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid


def main():
    rospy.init_node('ground_truth_as_map')
    pub = rospy.Publisher('map', OccupancyGrid, queue_size=1, latch=True)
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id = 'map'
    t.child_frame_id = 'odom'
    t.transform.rotation.w = 1.0
    broadcaster.sendTransform(t)

    def relay(msg):
        msg.header.frame_id = 'map'
        pub.publish(msg)
        rospy.loginfo('ground_truth_as_map: map %dx%d at %.3f m relayed', msg.info.width, msg.info.height,
                      msg.info.resolution)

    rospy.Subscriber('sim/ground_truth/map', OccupancyGrid, relay, queue_size=1)
    rospy.spin()


if __name__ == '__main__':
    main()
