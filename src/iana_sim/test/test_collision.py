import math

import pytest

from iana_sim.simulator import (BUMPER_CENTER, BUMPER_LEFT, BUMPER_RIGHT, CLIFF_CLIFF, PRESSED, RELEASED,
                                WHEEL_DROPPED, SimConfig, Simulator)
from iana_sim.world_loader import parse_world
from sim_worlds import box_room


def _drive(sim, v, w, steps):
    events = []
    collided = False
    for _ in range(steps):
        sim.command_velocity(v, w)
        result = sim.step()
        events += result.bumper_events
        collided |= result.collided
    return events, collided


def test_full_speed_into_thin_wall_stops_without_tunnelling():
    # A zero-thickness wall 3 m ahead, driven at at full speed (0.7 m/s) for 10 s.
    world = parse_world("""
start: [0.0, 0.0, 0.0]
walls:
  - points: [[3.0, -2.0], [3.0, 2.0]]
""")
    sim = Simulator(world, SimConfig(), seed=0)
    events, collided = _drive(sim, 0.7, 0.0, 500)
    assert collided
    assert sim.pose.x < 3.0 - 0.18 + 1e-9            # never overlapping the wall
    assert sim.pose.x > 3.0 - 0.18 - 0.015           # stopped within one step of contact
    assert sim.drive.v == 0.0
    assert events == [(BUMPER_CENTER, PRESSED)]      # pressed once, not once per step


def test_glass_blocks_the_robot():
    world = parse_world("""
start: [0.0, 0.0, 0.0]
walls:
  - points: [[1.0, -2.0], [1.0, 2.0]]
    material: glass
""")
    sim = Simulator(world, SimConfig(), seed=0)
    _, collided = _drive(sim, 0.5, 0.0, 300)
    assert collided and sim.pose.x < 1.0 - 0.18


@pytest.mark.parametrize('yaw,bumper', [(0.0, BUMPER_CENTER), (math.radians(-60), BUMPER_LEFT),
                                        (math.radians(60), BUMPER_RIGHT)])
def test_contact_side_selects_bumper(yaw, bumper):
    # Wall at x = 2; the robot drives at it obliquely: heading -60 deg meets it on its left.
    world = parse_world("""
start: [1.0, 0.0, %f]
walls:
  - points: [[2.0, -10.0], [2.0, 10.0]]
""" % yaw)
    sim = Simulator(world, SimConfig(), seed=0)
    # Turn towards the wall side first is not needed: the heading is set; drive straight.
    events, collided = _drive(sim, 0.3, 0.0, 300)
    assert collided
    assert (bumper, PRESSED) in events


def test_bumper_released_after_backing_off():
    world = box_room(size=4.0, start='[3.0, 2.0, 0.0]')
    sim = Simulator(world, SimConfig(), seed=0)
    events, _ = _drive(sim, 0.3, 0.0, 200)
    assert events == [(BUMPER_CENTER, PRESSED)]
    events, _ = _drive(sim, -0.2, 0.0, 50)
    assert events == [(BUMPER_CENTER, RELEASED)]
    assert sim.pose.x < 4.0 - 0.18 - 0.01


def test_collision_with_person():
    world = box_room(size=10.0, start='[2.0, 5.0, 0.0]', extra="""
people:
  - name: P
    faces: none
    radius: 0.25
    path: [[4.0, 5.0]]
""")
    sim = Simulator(world, SimConfig(), seed=0)
    events, collided = _drive(sim, 0.5, 0.0, 300)
    assert collided and (BUMPER_CENTER, PRESSED) in events
    assert sim.pose.x < 4.0 - 0.25 - 0.18


def test_occupancy_cells_stop_the_robot(tmp_path):
    import cv2
    import numpy as np
    img = np.full((40, 100), 254, np.uint8)
    img[:, 60] = 0     # a wall one cell (5 cm) thick at x = 3.0 .. 3.05
    cv2.imwrite(str(tmp_path / 'm.pgm'), img)
    (tmp_path / 'm.yaml').write_text('image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n')
    world = parse_world('start: [1.0, 1.0, 0.0]\noccupancy: m.yaml\n', str(tmp_path / 'w.yaml'))
    sim = Simulator(world, SimConfig(), seed=0)
    events, collided = _drive(sim, 0.7, 0.0, 400)
    assert collided and (BUMPER_CENTER, PRESSED) in events
    assert 3.0 - 0.18 - 0.1 < sim.pose.x < 3.0 - 0.18 + 1e-9


def test_cliff_then_wheel_drop():
    world = box_room(size=10.0, start='[2.0, 5.0, 0.0]', extra="""
cliffs:
  - points: [[5.0, 3.0], [7.0, 3.0], [7.0, 7.0], [5.0, 7.0]]
""")
    sim = Simulator(world, SimConfig(), seed=0)
    cliff, drops = [], []
    for _ in range(600):
        sim.command_velocity(0.3, 0.0)
        result = sim.step()
        cliff += result.cliff_events
        drops += result.wheel_drop_events
    assert (1, CLIFF_CLIFF) == cliff[0][:2]          # the centre sensor reaches the edge first
    assert {w for w, s in drops if s == WHEEL_DROPPED} == {0, 1}
    assert 5.0 <= sim.pose.x < 5.1                   # stuck where the wheels went over the edge


def test_robot_can_back_away_from_a_person_who_walked_into_it():
    # The person walks through the robot's position; while overlapping, only moves that increase the gap work.
    world = box_room(size=10.0, start='[5.0, 5.0, 0.0]', extra="""
people:
  - name: P
    faces: none
    speed: 0.5
    radius: 0.25
    path: [{x: 5.3, y: 5.0, pause: 100.0}]
""")
    sim = Simulator(world, SimConfig(), seed=0)
    assert sim.state.clearance(5.0, 5.0, 0.18)[0] < 0    # overlapping from the start
    _, collided = _drive(sim, 0.3, 0.0, 20)               # towards the person: blocked
    assert collided and sim.pose.x == 5.0
    _drive(sim, -0.3, 0.0, 100)                           # away from the person: free
    assert sim.pose.x < 5.3 - 0.25 - 0.18


def test_low_obstacle_still_stops_the_robot():
    world = box_room(size=6.0, start='[1.0, 3.0, 0.0]', extra="""
obstacles:
  - {box: [3.0, 3.0, 0.4, 0.4], height: 0.2}
""")
    sim = Simulator(world, SimConfig(), seed=0)
    events, collided = _drive(sim, 0.5, 0.0, 300)
    assert collided and (BUMPER_CENTER, PRESSED) in events
    assert sim.pose.x < 3.0 - 0.2 - 0.18
