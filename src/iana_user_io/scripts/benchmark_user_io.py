#!/usr/bin/env python3
"""Prints timings of the UI core: map -> PNG, frame validation, state fan-out (no ROS, no network).

Run: nice python3 src/iana_user_io/scripts/benchmark_user_io.py
"""
import json
import statistics
import time

import numpy as np

from iana_user_io import images, protocol
from iana_user_io.grid import Grid, Pose2D
from iana_user_io.hub import HubConfig, UiHub


def office_like(width, height, seed=1):
    """Unknown outside, free inside, walls every ~4 m and scattered obstacles: compresses like a SLAM map."""
    rng = np.random.default_rng(seed)
    cells = np.full((height, width), -1, dtype=np.int8)
    m = max(2, width // 20)
    cells[m:height - m, m:width - m] = 0
    for x in range(m, width - m, 80):
        cells[m:height - m, x:x + 2] = 100
    for y in range(m, height - m, 80):
        cells[y:y + 2, m:width - m] = 100
    noise = rng.random((height, width)) < 0.002
    cells[noise & (cells == 0)] = 100
    return cells.reshape(-1)


def timed(fn, repeat):
    samples = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - start)
    return statistics.median(samples), min(samples)


class NullClient:
    peer = "bench"

    def send_text(self, text):
        pass

    def buffered_bytes(self):
        return 0

    def close(self, code, reason):
        pass


def main():
    print("map -> PNG (median / min of runs)")
    for width, height, repeat in ((200, 160, 50), (1000, 1000, 10), (4000, 4000, 3)):
        data = office_like(width, height)
        med, best = timed(lambda: images.map_png(data, width, height), repeat)
        png = images.map_png(data, width, height)
        digest_med, _ = timed(lambda: images.grid_digest(width, height, 0.05, (0, 0, 0),
                                                         data.tobytes()), repeat)
        print("  %4dx%-4d cells: %7.1f ms (min %7.1f), digest %6.2f ms, PNG %8d bytes "
              "(%.1f%% of cells), base64 %d bytes"
              % (width, height, med * 1e3, best * 1e3, digest_med * 1e3, len(png),
                 100.0 * len(png) / (width * height), (len(png) + 2) // 3 * 4))

    data = office_like(400, 400)
    ctx = protocol.Context(grid=Grid(400, 400, 0.05, Pose2D(0, 0, 0), data, "map"),
                           labels={"5.2c": "5.2C"}, open_person_ids={1}, task_ids={1})
    limits = protocol.Limits()
    frames = {
        "go_to (valid)": json.dumps({"v": 1, "type": "go_to", "x": 5.0, "y": 5.0, "yaw": 0.5,
                                     "id": 1}).encode(),
        "go_to (outside_map)": json.dumps({"v": 1, "type": "go_to", "x": 500.0, "y": 5.0,
                                           "yaw": 0.5}).encode(),
        "bad_json": b'{"v":1,"type":"go_to","x":',
        "too_large": b"x" * 5000,
    }
    print("frame validation (decode_client_message), 20000 frames each")
    for name, payload in frames.items():
        n = 20000
        start = time.perf_counter()
        for _ in range(n):
            try:
                protocol.decode_client_message(payload, limits, ctx)
            except protocol.ProtocolError:
                pass
        elapsed = time.perf_counter() - start
        print("  %-20s %8.2f us/frame  (%7.0f frames/s)" % (name, elapsed / n * 1e6, n / elapsed))

    hub = UiHub(HubConfig(max_clients=16), lambda c: None)
    for _ in range(16):
        hub.add_client(NullClient())
    n = 5000
    start = time.perf_counter()
    for i in range(n):
        hub.set_pose(Pose2D(i * 1e-3, 0.0, 0.1), "map", float(i))
    elapsed = time.perf_counter() - start
    print("pose fan-out to 16 clients (encode once, send 16x): %.1f us per pose" % (elapsed / n * 1e6))


if __name__ == "__main__":
    main()
