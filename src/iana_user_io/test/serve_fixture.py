#!/usr/bin/env python3
"""Runs the UI server without ROS on a synthetic robot state, for the network tests.

Prints "PORT <n>" once listening. Commands the hub forwards are printed as "COMMAND <json>".
"""
import argparse
import json
import os
import sys

import numpy as np
from twisted.internet import reactor

from iana_user_io import images
from iana_user_io.grid import Grid, Pose2D
from iana_user_io.hub import HubConfig, UiHub
from iana_user_io.web_server import ServerConfig, listen

WWW = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "www")


def fixture_grid():
    """A 100 x 80 cell, 0.05 m room: free inside, occupied walls, unknown outside a margin."""
    data = np.full((80, 100), -1, dtype=np.int8)
    data[5:75, 5:95] = 100
    data[6:74, 6:94] = 0
    return Grid(100, 80, 0.05, Pose2D(-1.0, -2.0, 0.0), data.reshape(-1), "map")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--token", default=None)
    parser.add_argument("--rate-per-sec", type=float, default=HubConfig.rate_per_sec)
    args = parser.parse_args()

    def sink(command):
        print("COMMAND " + json.dumps({"type": command.type, "fields": dict(command.fields)}),
              flush=True)

    hub = UiHub(HubConfig(rate_per_sec=args.rate_per_sec), sink)
    grid = fixture_grid()
    hub.set_map(grid, images.map_png(grid.data, grid.width, grid.height), 0.0)
    hub.set_pose(Pose2D(0.5, 0.0, 0.0), "map", 0.0)
    hub.set_labels([{"id": 1, "kind": "room_number", "text": "5.2C", "x": 1.0, "y": 0.5}])
    hub.set_tasks([{"id": 7, "type": "Explore", "description": "explore", "state": "running",
                    "created": 0.0}])
    hub.open_name_request(3, None)
    port = listen(ServerConfig(host=args.host, port=0, token=args.token, www_dir=WWW), hub)
    print("PORT %d" % port.getHost().port, flush=True)
    reactor.run()
    return 0


if __name__ == "__main__":
    sys.exit(main())
