"""The URDF: REP 105 chain, one parent per link, sensor frames the rest of IANA names."""
import math
import pathlib
import xml.etree.ElementTree as ET

URDF = pathlib.Path(__file__).resolve().parents[1] / 'urdf' / 'iana.urdf'


def _model():
    root = ET.parse(URDF).getroot()
    links = {link.get('name') for link in root.findall('link')}
    joints = {j.get('name'): j for j in root.findall('joint')}
    parent_of = {j.find('child').get('link'): j.find('parent').get('link') for j in joints.values()}
    return links, joints, parent_of


def _chain(parent_of, link):
    chain = [link]
    while chain[-1] in parent_of:
        chain.append(parent_of[chain[-1]])
    return list(reversed(chain))


def test_tree_has_one_root_base_footprint():
    links, _, parent_of = _model()
    roots = links - set(parent_of)
    assert roots == {'base_footprint'}


def test_rep105_chain_to_the_sensors():
    _, _, parent_of = _model()
    assert _chain(parent_of, 'laser') == ['base_footprint', 'base_link', 'laser']
    assert _chain(parent_of, 'wide_camera_optical_frame') == [
        'base_footprint', 'base_link', 'pan_tilt_base', 'camera_pan_link', 'camera_tilt_link',
        'wide_camera_link', 'wide_camera_optical_frame']
    assert _chain(parent_of, 'zoom_camera_optical_frame')[-2:] == ['zoom_camera_link', 'zoom_camera_optical_frame']


def test_pan_and_tilt_joints_follow_rep103():
    _, joints, _ = _model()
    pan, tilt = joints['pan_joint'], joints['tilt_joint']
    assert pan.get('type') == 'revolute' and pan.find('axis').get('xyz') == '0 0 1'
    assert tilt.get('type') == 'revolute' and tilt.find('axis').get('xyz') == '0 1 0'
    for joint in (pan, tilt):
        limit = joint.find('limit')
        assert float(limit.get('lower')) == -float(limit.get('upper'))
        assert abs(float(limit.get('upper')) - math.pi / 2) < 1e-3   # servo 0..180° mapped to ±pi/2


def test_kobuki_radius_and_lidar_mount():
    root = ET.parse(URDF).getroot()
    base = [l for l in root.findall('link') if l.get('name') == 'base_link'][0]
    radius = float(base.find('collision/geometry/cylinder').get('radius'))
    assert radius == 0.18
    laser_joint = [j for j in root.findall('joint') if j.get('name') == 'laser_joint'][0]
    yaw = float(laser_joint.find('origin').get('rpy').split()[2])
    assert abs(yaw - math.pi) < 1e-6


def test_wheel_joints_match_kobuki_node_joint_states():
    # kobuki_node publishes joint_states for these two names; without them in the model robot_state_publisher
    # cannot place the wheels.
    _, joints, parent_of = _model()
    left, right = joints['wheel_left_joint'], joints['wheel_right_joint']
    for joint in (left, right):
        assert joint.get('type') == 'continuous'
        assert joint.find('parent').get('link') == 'base_link'
    y_left = float(left.find('origin').get('xyz').split()[1])
    y_right = float(right.find('origin').get('xyz').split()[1])
    assert abs((y_left - y_right) - 0.230) < 1e-6   # Kobuki wheel base
    assert y_left > 0 > y_right                     # REP 103: y to the left
