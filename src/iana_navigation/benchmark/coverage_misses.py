#!/usr/bin/env python3
"""Where a run's missing coverage lies: reachable ground-truth free area not mapped free in a saved final SLAM
map (<world>_<strategy>_slam_map.npz), split into the cells within 0.1 m of a true obstacle (SLAM draws walls
thicker than they are) and, of the rest, the cells within `band` m of the building's outer bounding box (the
glass facades: SLAM drops beams without a return, so what lies between a desk or the robot and the glass is
never marked free), and the remainder; with the wall-tolerant coverage beside the strict one (CoverageMeter). No
ROS needed.
Usage: coverage_misses.py <world name or yaml> <slam_map.npz>... [--band 1.5]
"""
import argparse
import os
import sys

import cv2
import numpy as np

from iana_driver.exploration_metrics import CoverageMeter
from iana_driver.grid import Grid
from iana_sim.ground_truth import rasterize_world
from iana_sim.world_loader import load_world


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("world")
    ap.add_argument("maps", nargs="+")
    ap.add_argument("--band", type=float, default=1.5, help="m from the outer bounding box of the true obstacles")
    a = ap.parse_args()
    tm = rasterize_world(load_world(a.world))
    truth = Grid(tm.data.astype(np.int16), tm.resolution, tm.origin[0], tm.origin[1])
    meter = CoverageMeter(truth, (0.0, 0.0))
    cell = truth.resolution ** 2
    occupied = truth.data >= 50
    wall_distance = cv2.distanceTransform((~occupied).astype(np.uint8), cv2.DIST_L2, 3) * truth.resolution
    rows, cols = np.nonzero(meter.mask)
    orows, ocols = np.nonzero(occupied)
    edge = np.minimum.reduce([rows - orows.min(), orows.max() - rows, cols - ocols.min(), ocols.max() - cols])
    at_wall = wall_distance[rows, cols] <= 0.1
    in_band = edge * truth.resolution <= a.band
    print("%s: reachable free %.1f m2 (5 %% = %.1f m2)" % (a.world, meter.area, 0.05 * meter.area))
    for path in a.maps:
        z = np.load(path)
        explored = Grid(z["data"].astype(np.int16), float(z["resolution"]), float(z["origin"][0]), float(z["origin"][1]))
        missed = ~meter.known_free(explored)
        print("%s: coverage %.2f %% (wall-tolerant %.2f %%), missed %.1f m2 = %.1f within 0.1 m of a true obstacle + %.1f in the %.1f m "
              "facade band + %.1f elsewhere; wall-side cells mapped occupied %.1f m2" % (
                  os.path.basename(os.path.dirname(os.path.abspath(path))) + "/" + os.path.basename(path),
                  100.0 * meter.coverage(explored), 100.0 * meter.coverage_wall_tolerant(explored), missed.sum() * cell, (missed & at_wall).sum() * cell,
                  (missed & ~at_wall & in_band).sum() * cell, a.band, (missed & ~at_wall & ~in_band).sum() * cell,
                  (meter.known_occupied(explored) & meter.wall_side()).sum() * cell))


if __name__ == "__main__":
    sys.exit(main())
