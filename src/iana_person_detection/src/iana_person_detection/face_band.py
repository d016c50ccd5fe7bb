"""Where faces can appear in the wide camera image, from the camera geometry and the head's tilt.

Full-frame HOG costs ~90 ms per 1280x720 frame, proportional to the rows searched. People's faces are
above a known height (a seated adult's chin is ~1.0 m, the camera at 0.67 m, URDF) and the robot greets
people up to a few metres away, so below some image row no face of interest can appear: at tilt 0 that
is roughly the upper 45 % of the image. The row moves with the tilt of the pan/tilt head, hence it is
computed per tilt angle (pan turns about the vertical axis and does not change it). The lowest rows
belong to the farthest faces, and faces farther than where they shrink below the detector's smallest
face (HOG 0.5/1: ~72 px, 1.5 m) are never found by the full detection: the band ends there
(min_face_px), which at the face tracker's home tilt cuts 504 instead of 608 of the 720 rows.

Lens: the wide camera is an equidistant fisheye (r = f * theta, iana_sim and thesis §3.2.1: 110 x 54 deg
on 1280 x 720). Optical frame: z forward, x right, y down; tilt > 0 pitches the camera down (URDF).
"""

import collections
import math
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np


@dataclass
class FaceBandConfig:
    camera_height: float = 0.67      # m, wide camera above the floor (URDF: 0.0102 + 0.58 + 0.03 + 0.03 + 0.02)
    hfov: float = 1.9199             # rad across the image width
    vfov: float = 0.9425             # rad across the image height
    min_face_height: float = 1.0     # m, lowest chin searched (a seated adult)
    min_distance: float = 0.8        # m, nearest face of interest
    max_distance: float = 4.0        # m, farthest face of interest (~25 px wide there)
    margin: float = 0.05             # rad added below the computed row (~38 px at 720 rows)
    face_width: float = 0.16         # m, width of dlib's face box on a real face (LFW: 105 px of a ~0.38 m photo)
    min_face_px: float = 0.0         # px (full resolution), smallest face the full detection finds; 0 = no limit


def detectable_distance(config: FaceBandConfig, width: int) -> float:
    """Farthest distance whose faces the full detection can still find (capped at max_distance).

    A face's box is about fx * face_width / d pixels wide (fx of the equidistant lens; off-axis faces
    are stretched, i.e. larger, so the on-axis size is the smallest). Farther faces are below the
    detector's smallest face and are never found by the full detection (only by the tracked windows,
    which need a track): their rows need not be searched.
    """
    if config.min_face_px <= 0:
        return config.max_distance
    fx = width / config.hfov
    return max(config.min_distance, min(config.max_distance, fx * config.face_width / config.min_face_px))


def min_detected_face_px(detector: str, scale_factor: float, hog_upsample: int, haar_min_size: int,
                         hog_min_px: float) -> float:
    """Smallest face (full-resolution px) the full detection finds with this detector configuration.

    hog_min_px is the smallest face dlib's HOG finds in its pyramid's top level (its window is 80 px;
    measured: benchmark_face_band.py); each upsampling halves it, the detection scale divides it.
    """
    if scale_factor <= 0:
        return 0.0
    if detector == "hog":
        return hog_min_px / (scale_factor * 2 ** max(int(hog_upsample), 0))
    return float(haar_min_size) / scale_factor


def project_equidistant(points_cam: np.ndarray, width: int, height: int, hfov: float,
                        vfov: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pixel (u, v) of (n, 3) optical-frame points and whether each lies in front of the camera."""
    x, y, z = points_cam[:, 0], points_cam[:, 1], points_cam[:, 2]
    rho = np.hypot(x, y)
    theta = np.arctan2(rho, z)
    fx, fy = (width / 2.0) / (hfov / 2.0), (height / 2.0) / (vfov / 2.0)
    scale = np.where(rho > 1e-9, theta / np.maximum(rho, 1e-9), 0.0)
    return width / 2.0 + fx * x * scale, height / 2.0 + fy * y * scale, theta < math.pi / 2


def to_optical(forward: np.ndarray, left: np.ndarray, up: np.ndarray, tilt: float) -> np.ndarray:
    """Points given in the (level) pan frame at the camera -> optical frame of a camera tilted by tilt."""
    c, s = math.cos(tilt), math.sin(tilt)
    z = forward * c - up * s
    y = -(forward * s + up * c)
    return np.stack([-left, y, z], axis=-1)


def lowest_face_row(config: FaceBandConfig, tilt: float, width: int, height: int) -> int:
    """First image row (exclusive bound) below which no face of interest can be seen at this tilt.

    The lowest face point is a chin at min_face_height, at a distance in [min_distance,
    detectable_distance] and any azimuth inside the view (the lowest rows belong to the farthest faces:
    a face too small for the full detection is not searched for); off-axis points of a fisheye move away from the image centre, so
    the whole horizontal field is sampled. Returns a value in [0, height]; 0 means no such face is in view.
    """
    half = config.hfov / 2.0 + 0.05
    azimuth = np.linspace(-half, half, 45)
    distance = np.linspace(config.min_distance, detectable_distance(config, width), 24)
    a, d = np.meshgrid(azimuth, distance)
    up = np.full(a.shape, config.min_face_height - config.camera_height)
    points = to_optical((d * np.cos(a)).ravel(), (d * np.sin(a)).ravel(), up.ravel(), tilt)
    u, v, front = project_equidistant(points, width, height, config.hfov, config.vfov)
    visible = front & (u >= 0) & (u < width)
    if not np.any(visible):
        return 0
    fy = (height / 2.0) / (config.vfov / 2.0)
    row = float(np.max(v[visible])) + fy * config.margin
    return int(min(max(math.ceil(row), 0), height))


class FaceBand:
    """lowest_face_row cached per tilt (rounded to 0.005 rad, ~4 px), for the node's image callback."""

    def __init__(self, config: FaceBandConfig):
        self.config = config
        self._cache = {}

    def max_row(self, tilt: Optional[float], width: int, height: int) -> Optional[int]:
        """The row bound for this tilt, or None (search the whole image) when the tilt is unknown."""
        if tilt is None or not math.isfinite(tilt):
            return None
        key = (round(tilt / 0.005), width, height)
        if key not in self._cache:
            if len(self._cache) > 2000:
                self._cache.clear()
            # The rounded tilt minus half a step: the band is computed for the more upward-looking
            # end of the bucket, so rounding never cuts a face.
            row = lowest_face_row(self.config, key[0] * 0.005 - 0.0025, width, height)
            # Up to a multiple of 8 rows: the crop then halves exactly (scale 0.5) and dlib's HOG cells
            # fall on the same pixels as in the whole image, so the band finds the faces the whole image finds.
            self._cache[key] = min(height, -(-row // 8) * 8)
        return self._cache[key]


class TiltHistory:
    """Recent tilt angles from joint_states; the band uses the most upward one around the image stamp,
    because the head may move between the joint state and the exposure (1.75 rad/s servos)."""

    def __init__(self, joint: str, window: float, timeout: float):
        self.joint, self.window, self.timeout = joint, window, timeout
        self._samples = collections.deque(maxlen=200)   # (stamp s, tilt rad), 10 s at 20 Hz

    def add(self, stamp: float, names, positions) -> None:
        for name, position in zip(names, positions):
            if name == self.joint and math.isfinite(position):
                self._samples.append((stamp, float(position)))

    def tilt_for(self, image_stamp: float):
        """Most upward (smallest) tilt within window of image_stamp, else the sample nearest to it if
        within timeout, else None. Images that arrive late (a loaded machine) still find the tilt of
        their exposure time among the kept samples."""
        near = [t for stamp, t in self._samples if abs(stamp - image_stamp) <= self.window]
        if near:
            return min(near)
        if not self._samples:
            return None
        stamp, tilt = min(self._samples, key=lambda sample: abs(sample[0] - image_stamp))
        return tilt if abs(stamp - image_stamp) <= self.timeout else None
