#!/usr/bin/env python3
"""Prints the cost of one TaskSystem tick with many waiting tasks, and of admitting a task.

Tells whether the update rate (controller_node.yaml: update_rate) leaves the CPU to others.
Run: python3 src/iana_controller/benchmark/tick_cost.py
"""
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "test"))

from conftest import FakeActionPort  # noqa: E402
from iana_controller.ports import Pose  # noqa: E402
from iana_controller.task_system import TaskSystem  # noqa: E402
from iana_controller.tasks import ExploreTask, GoToTask  # noqa: E402


class QuietLog:
    def info(self, text):
        pass

    warning = error = info


def measure(waiting, repeats=2000):
    system = TaskSystem(0.1, log=QuietLog())
    nav = FakeActionPort()
    system.submit(ExploreTask(0.0, 0.0, nav, 5.0), 0.0)
    system.tick(0.0)
    system.submit(GoToTask(Pose("map", 0.0, 0.0), nav, 5.0), 0.0)  # interrupts Explore
    for index in range(waiting):
        system.submit(GoToTask(Pose("map", float(index), 0.0), nav, 5.0), 0.0)  # all pending
    started = time.perf_counter()
    system.tick(0.1)
    admit = time.perf_counter() - started
    costs = []
    for step in range(repeats):
        started = time.perf_counter()
        system.tick(0.2 + step * 0.1)
        costs.append(time.perf_counter() - started)
    return admit, statistics.median(costs), max(costs)


def main():
    print("waiting_tasks  admit_all_ms  tick_median_us  tick_max_us")
    for waiting in (0, 10, 100, 1000):
        admit, median, worst = measure(waiting)
        print("%13d  %12.3f  %14.1f  %11.1f" % (waiting, admit * 1e3, median * 1e6, worst * 1e6))


if __name__ == "__main__":
    main()
