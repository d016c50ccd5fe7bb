"""What the two bag rostests share: the bag's path, polling with a timeout, and a rosbag player process."""
import os
import subprocess
import time

import rospy

# The bag lives in the shared dataset folder, not in the repository (3 MB, no licence to ship it).
DEFAULT_BAG = '/work/shared/datasets/slam/real_robot/turtlebot4_olin_mac/macfirst_floor_take_2.bag'


def wait_for(predicate, timeout):
    """Polls predicate every 0.1 s (wall time: the bag drives /clock) until it holds or timeout s pass."""
    deadline = time.time() + timeout
    while time.time() < deadline and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(0.1)
    return predicate()


def bag_path():
    bag = os.environ.get('IANA_SLAM_BAG', DEFAULT_BAG)
    if not os.path.exists(bag):
        raise AssertionError('test bag not found: %s (set IANA_SLAM_BAG)' % bag)
    return bag


def play(bag):
    """Starts `rosbag play --clock` one second from now; the caller stops it with stop()."""
    return subprocess.Popen(['rosbag', 'play', '--clock', '-q', '--delay=1', bag],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def stop(player):
    if player.poll() is None:
        player.terminate()
        player.wait(10)
