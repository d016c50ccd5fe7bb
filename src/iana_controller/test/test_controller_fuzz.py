"""Random commands and events, good and bad, against the controller core with fake servers.

Properties: nothing raises; at most one task runs; at most one goal is live at any time (one
task at a time, and an interrupted or cancelled task has cancelled its goal); after shutdown
every task was finished exactly once and no goal is left running.
"""
import math
import random
from collections import Counter

import pytest
from conftest import FakeActionPort, FakePersonStore

from iana_controller.controller import Controller, ControllerConfig, Ports
from iana_controller.ports import GoalStatus, MapLabel, Pose
from iana_controller.task import TaskState
from iana_controller.task_system import TaskSystem

NAMES = ["Ada", "", "x" * 70, "Bob\x00", "Grace Hopper", "  ", "Jürgen", "'; $(rm -rf /)"]
LABELS = ["5.2C", "Mensa", "", "prof. muster", "a\tb"]
NUMBERS = [0.0, 1.5, -3.0, math.nan, math.inf, 1e9]


def live(ports):
    return [h for port in ports for h in port.handles
            if not h.cancelled and h.status() in (GoalStatus.ACTIVE, GoalStatus.WAITING)]


@pytest.mark.parametrize("seed", range(30))
def test_random_days_keep_the_controller_consistent(seed, phrases):
    rng = random.Random(seed)
    ports = Ports(FakeActionPort(), FakeActionPort(), FakeActionPort(rng.random() < 0.8), FakeActionPort(),
                  FakePersonStore())
    action_ports = [ports.explore, ports.explore_random, ports.go_to, ports.say]
    finished = Counter()
    errors = []
    system = TaskSystem(0.1, on_finished=lambda task: (finished.update([task.id]), controller.task_finished(task)))
    controller = Controller(system, ports, phrases, ControllerConfig(2.0, 10.0),
                            report_error=lambda command, reason: errors.append(command))
    controller.map_labels([MapLabel("5.2C", Pose("map", 1.0, 1.0)), MapLabel("Prof. Muster", Pose("map", 2.0, 2.0))])
    now, ids = 100.0, []
    for _ in range(400):
        choice = rng.randrange(12)
        if choice == 0:
            ids.append(controller.explore(now + rng.choice([0.0, -5.0, 30.0, 600.0]) if rng.random() < 0.9 else 0.0,
                                          now))
        elif choice == 1:
            ids.append(controller.explore_random(rng.choice([0.0, now - 1.0, now + 20.0]), now))
        elif choice == 2:
            ids.append(controller.go_to(Pose(rng.choice(["map", "", "/map"]), rng.choice(NUMBERS),
                                             rng.choice(NUMBERS), qw=rng.choice([1.0, 0.0, math.nan, 3.0])), now))
        elif choice == 3:
            ids.append(controller.go_to_label(rng.choice(LABELS), now))
        elif choice == 4:
            controller.person_name(rng.randrange(4), rng.choice(NAMES))
        elif choice == 5:
            controller.cancel(rng.choice([i for i in ids if i] or [999]))
        elif choice == 6:
            controller.known_person_entered(rng.randrange(3), rng.choice(NAMES), now)
        elif choice == 7:
            controller.known_person_left(rng.randrange(3), "Ada", now)
        elif choice == 8:
            controller.unknown_person_entered(rng.randrange(4), rng.choice([[], [(0.1,) * 128]]), now)
        elif choice == 9:
            controller.unknown_person_left(rng.randrange(4), now)
        else:  # servers finish, fail or vanish
            for handle in live(action_ports):
                roll = rng.random()
                if roll < 0.5:
                    handle.finish(True)
                elif roll < 0.6:
                    handle.finish(False, "random failure")
                elif roll < 0.65:
                    handle.lose_server()
        now += rng.choice([0.1, 0.1, 0.5, 3.0])
        system.tick(now)
        assert sum(t.state == TaskState.RUNNING for t in system.tasks()) <= 1
        assert len(live(action_ports)) <= 1, live(action_ports)
    admitted = {t.id for t in system.tasks()} | set(finished)
    system.shutdown(now)
    assert live(action_ports) == []
    assert set(finished) == admitted and all(count == 1 for count in finished.values())
    assert system.tasks() == []
