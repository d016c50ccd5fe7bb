"""Benchmark figures against a hand-made ground truth: coverage, path length, contacts, stuck time, pictures."""
import math
import os

import cv2
import numpy as np

from iana_driver.exploration_metrics import ContactCounter, CoverageMeter, PathLength, StuckMeter, first_time_reaching
from iana_driver.exploration_plots import map_picture, plot_curves
from iana_driver.grid import Grid


def room(w=40, h=40, res=0.05):
    """A closed w x h cell room with 1-cell walls, origin so that (0, 0) m is inside, plus a sealed closet."""
    d = np.zeros((h, w), np.int16)
    d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = 100
    d[:, 30] = 100                    # wall: columns 31..38 are a closet the robot cannot reach
    return Grid(d, res, -0.5, -1.0)


def test_coverage_counts_only_the_reachable_free_area():
    truth = room()
    meter = CoverageMeter(truth, (0.0, 0.0))
    assert math.isclose(meter.area, 38 * 29 * 0.05 ** 2)
    explored = Grid(np.full_like(truth.data, -1), 0.05, -0.5, -1.0)
    assert meter.coverage(explored) == 0.0
    explored.data[1:-1, 1:16] = 0           # about half of the reachable room
    assert math.isclose(meter.coverage(explored), 15 / 29)
    explored.data[:, :] = 0                 # the closet mapped too does not push coverage over 1
    assert meter.coverage(explored) == 1.0
    assert meter.coverage(None) == 0.0


def test_coverage_with_a_shifted_coarser_map():
    truth = room()
    meter = CoverageMeter(truth, (0.0, 0.0))
    explored = Grid(np.zeros((30, 40), np.int16), 0.1, -1.0, -1.5)     # 0.1 m cells, all free, larger
    assert meter.coverage(explored) == 1.0
    explored.data[:, :] = 100                                          # all occupied: nothing mapped free
    assert meter.coverage(explored) == 0.0


def test_path_length_ignores_jitter_but_sums_real_steps():
    p = PathLength(min_step=0.02)
    for i in range(101):
        p.add(0.01 * i, 0.0)             # 1 m in 1 cm steps: merged into 2 cm steps
    assert math.isclose(p.length, 1.0, abs_tol=0.02)
    p.add(float("nan"), 0.0)
    for _ in range(50):
        p.add(1.0 + 0.001, 0.0)          # standing still with 1 mm noise
    assert math.isclose(p.length, 1.0, abs_tol=0.02)


def test_contacts_count_each_touch_once():
    truth = room()                        # inner wall face of the left wall at x = -0.45 m
    c = ContactCounter(truth, robot_radius=0.18)
    for x in np.linspace(0.3, -0.27, 30):      # drive into the left wall: body edge reaches x=-0.45
        c.add(0.0, x, 0.0)
    assert c.count == 1 and c.in_contact
    for y in np.linspace(0.0, 0.3, 10):        # scrape along it: still the same contact
        c.add(1.0, -0.27, y)
    assert c.count == 1
    c.add(2.0, 0.0, 0.3)                       # back off, then touch again
    assert not c.in_contact
    c.add(3.0, -0.27, 0.3)
    assert c.count == 2 and len(c.events) == 2
    assert c.min_gap <= 0.01


def test_no_contact_in_open_space():
    c = ContactCounter(room(), robot_radius=0.18)
    for x in np.linspace(-0.2, 0.6, 50):
        c.add(0.0, x, 0.0)                      # walls >= 0.25 m from the body
    assert c.count == 0 and c.min_gap > 0.03      # cell quantisation: +- half a cell


def test_stuck_meter_measures_the_longest_stay():
    s = StuckMeter(radius=0.3)
    for t in range(0, 40):
        s.add(float(t), 0.1 * t, 0.0)          # driving at 0.1 m/s: a stay lasts at most 3 s
    assert s.longest <= 3.0
    for t in range(40, 110):
        s.add(float(t), 4.0 + 0.05 * math.sin(t), 0.0)   # wiggling on the spot for 70 s
    assert 68.0 <= s.longest <= 71.0
    assert s.longest_at[0] == 40.0


def test_first_time_reaching():
    curve = [(0, 10.0, 0), (5, 80.0, 1), (10, 96.0, 2)]
    assert first_time_reaching(curve, 95.0) == 10
    assert first_time_reaching(curve, 99.0) is None


def test_pictures_are_written(tmp_path):
    truth = room()
    meter = CoverageMeter(truth, (0.0, 0.0))
    explored = Grid(np.full_like(truth.data, -1), 0.05, -0.5, -1.0)
    explored.data[1:-1, 1:16] = 0
    path = str(tmp_path / "map.png")
    img = map_picture(path, meter, explored, [(0.0, 0.0), (0.5, 0.2)], scale=2)
    assert os.path.exists(path)
    # north up: the image's bottom row is the truth's row 0 (a wall)
    assert (img[-1, 10] == 0).all() and img.shape == (80, 80, 3)
    assert (img[40, 10] == 255).all()        # mapped free
    assert tuple(img[40, 50]) == (90, 90, 230)  # reachable, not mapped
    curves = str(tmp_path / "curves.png")
    plot_curves(curves, "t", [("frontier", (255, 0, 0), [(0, 0), (10, 50), (20, 96)])], "t [s]", hlines=(95,))
    assert cv2.imread(curves) is not None


def test_wall_tolerant_coverage_accepts_the_other_side_of_a_wall_and_nothing_else():
    truth = room()
    meter = CoverageMeter(truth, (0.0, 0.0))
    explored = Grid(truth.data.copy(), 0.05, -0.5, -1.0)
    assert meter.coverage(explored) == 1.0 and meter.coverage_wall_tolerant(explored) == 1.0
    explored.data[:, 29] = 100              # the wall at column 30 drawn on both sides of its line
    strict, tolerant = meter.coverage(explored), meter.coverage_wall_tolerant(explored)
    assert math.isclose(strict, 1.0 - 38 / (38 * 29))
    assert tolerant == 1.0
    explored.data[:, 28] = 100              # two cells off the wall: wrong (but its end cells touch the outer walls)
    assert math.isclose(meter.coverage_wall_tolerant(explored), 1.0 - 36 / (38 * 29))
    explored.data[:, 29] = -1               # beside the wall but unknown: not mapped, in neither figure
    assert math.isclose(meter.coverage(explored), 1.0 - 76 / (38 * 29))
    assert math.isclose(meter.coverage_wall_tolerant(explored), 1.0 - 74 / (38 * 29))
    assert meter.coverage_wall_tolerant(None) == 0.0
