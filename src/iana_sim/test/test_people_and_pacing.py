import math

import pytest

from iana_sim.pacing import RealTimePacer
from iana_sim.people import PersonTrack
from iana_sim.world import PersonSpec, Waypoint


def test_person_pauses_then_walks_loop():
    spec = PersonSpec(name='p', faces='x', speed=1.0,
                      path=[Waypoint(0, 0, pause=2.0, yaw=math.pi), Waypoint(4, 0)])
    track = PersonTrack(spec)
    assert track.cycle == pytest.approx(2.0 + 4.0 + 4.0)
    assert track.pose(1.0) == (0, 0, math.pi, False)
    x, y, yaw, walking = track.pose(3.0)
    assert (x, y, yaw, walking) == (pytest.approx(1.0), 0.0, 0.0, True)
    x, _, yaw, _ = track.pose(8.0)               # on the way back
    assert x == pytest.approx(2.0) and yaw == pytest.approx(math.pi)
    assert track.pose(11.0)[:2] == track.pose(1.0)[:2]


def test_single_waypoint_person_stands():
    track = PersonTrack(PersonSpec(name='p', faces='x', path=[Waypoint(1, 2)]))
    assert track.pose(100.0)[:2] == (1, 2)


class FakeClock:
    def __init__(self):
        self.now = 0.0
        self.slept = []

    def clock(self):
        return self.now

    def sleep(self, dt):
        self.slept.append(dt)
        self.now += dt


def test_pacer_keeps_real_time_factor():
    fake = FakeClock()
    pacer = RealTimePacer(2.0, clock=fake.clock, sleep=fake.sleep)
    for k in range(101):
        pacer.wait_until(k * 0.02)
        fake.now += 0.001    # work per step
    assert fake.now == pytest.approx(1.0 + 0.001, abs=0.002)   # 2 s of sim time in 1 s of wall time


def test_pacer_as_fast_as_possible_never_sleeps():
    fake = FakeClock()
    pacer = RealTimePacer(0.0, clock=fake.clock, sleep=fake.sleep)
    for k in range(10):
        pacer.wait_until(k * 1.0)
    assert fake.slept == []


def test_pacer_reanchors_after_stall():
    fake = FakeClock()
    pacer = RealTimePacer(1.0, clock=fake.clock, sleep=fake.sleep)
    pacer.wait_until(0.0)
    fake.now += 5.0              # a 5 s stall
    pacer.wait_until(0.02)
    pacer.wait_until(0.04)
    assert fake.slept and fake.slept[-1] == pytest.approx(0.02)
