"""`roslaunch iana_start_up startup.launch` brings up a master, the robot model and its nodes, and stops
cleanly on Ctrl-C (SIGINT), the way a user stops the main job."""
import os
import signal
import socket
import subprocess
import time
import xmlrpc.client

import pytest


def _free_port():
    with socket.socket() as s:
        s.bind(('localhost', 0))
        return s.getsockname()[1]


def _node_names(master_uri):
    master = xmlrpc.client.ServerProxy(master_uri)
    code, _, state = master.getSystemState('/startup_test')
    assert code == 1
    nodes = set()
    for group in state:
        for _, members in group:
            nodes.update(members)
    return nodes


# The nodes IANA runs on top of either the simulator or the hardware (iana.launch).
IANA_NODES = {'/robot_state_publisher', '/slam_node', '/collision_detector', '/move_base', '/controller_node',
              '/speech_node', '/person_detection', '/person_data', '/text_recognition',
              '/door_sign_mapper', '/face_tracker', '/iana_navigation', '/random_explorer',
              '/frontier_explorer'}
CASES = {
    # sim:=false on a machine without the robot: the drivers run and retry their devices.
    'hardware-args': (['sim:=false', 'ui:=false', 'mute:=true', 'kobuki_port:=/nonexistent/kobuki',
                       'rplidar_port:=/nonexistent/rplidar', 'arduino_port:=/nonexistent/arduino'],
                      IANA_NODES | {'/arduino_controller', '/kobuki_node', '/rplidar_node'}),
    'defaults': (['mute:=true'], IANA_NODES | {'/simulator', '/user_io_node'}),
}


@pytest.mark.timeout(300)
@pytest.mark.parametrize('case', sorted(CASES))
def test_startup_comes_up_and_stops_on_ctrl_c(tmp_path, case):
    args, expected = CASES[case]
    port = _free_port()
    args = args + ['ui_port:=%d' % _free_port()]
    env = dict(os.environ, ROS_HOME=str(tmp_path), ROS_MASTER_URI='http://localhost:%d' % port,
               ROS_HOSTNAME='localhost')
    proc = subprocess.Popen(['roslaunch', '-p', str(port), 'iana_start_up', 'startup.launch'] + args,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)
    try:
        deadline = time.time() + 180
        nodes = set()
        while time.time() < deadline:
            try:
                nodes = _node_names(env['ROS_MASTER_URI'])
                if expected <= nodes:
                    break
            except (ConnectionError, OSError):
                pass
            assert proc.poll() is None, proc.stdout.read()
            time.sleep(0.5)
        assert expected <= nodes, nodes
        os.killpg(proc.pid, signal.SIGINT)
        rc = proc.wait(timeout=60)
        output = proc.stdout.read()
        assert rc == 0, output
        assert 'shutting down processing monitor' in output or 'done' in output, output
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
