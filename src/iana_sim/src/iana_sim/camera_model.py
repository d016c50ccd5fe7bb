"""Camera intrinsics (pinhole or equidistant fisheye) and the rays of their pixels (optical frame)."""
import math
from dataclasses import dataclass

import numpy as np


@dataclass
class CameraModel:
    """Intrinsics as in sensor_msgs/CameraInfo. Optical frame: x right, y down, z forward."""
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    distortion_model: str = 'plumb_bob'   # 'plumb_bob' with zero D is a pinhole; 'equidistant' is r = f * theta

    @staticmethod
    def from_fov(width, height, hfov, vfov, distortion_model):
        """Intrinsics giving exactly hfov x vfov [rad] across the image edges' centres."""
        cx, cy = 0.5 * width, 0.5 * height
        if distortion_model == 'equidistant':
            fx, fy = cx / (0.5 * hfov), cy / (0.5 * vfov)
        elif distortion_model == 'plumb_bob':
            fx, fy = cx / math.tan(0.5 * hfov), cy / math.tan(0.5 * vfov)
        else:
            raise ValueError('unsupported distortion model %r' % distortion_model)
        return CameraModel(width, height, fx, fy, cx, cy, distortion_model)

    def pixel_rays(self):
        """(H, W, 3) unit rays through every pixel centre, optical frame."""
        u = (np.arange(self.width) + 0.5 - self.cx) / self.fx
        v = (np.arange(self.height) + 0.5 - self.cy) / self.fy
        a, b = np.meshgrid(u, v)
        if self.distortion_model == 'equidistant':
            theta = np.hypot(a, b)
            with np.errstate(invalid='ignore', divide='ignore'):
                k = np.where(theta > 1e-12, np.sin(theta) / theta, 1.0)
            rays = np.dstack([a * k, b * k, np.cos(theta)])
        else:
            rays = np.dstack([a, b, np.ones_like(a)])
        return rays / np.linalg.norm(rays, axis=2, keepdims=True)

    def camera_info_fields(self):
        """D, K, R, P lists for sensor_msgs/CameraInfo."""
        d = [0.0] * (4 if self.distortion_model == 'equidistant' else 5)
        k = [self.fx, 0.0, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0]
        r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        p = [self.fx, 0.0, self.cx, 0.0, 0.0, self.fy, self.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
        return d, k, r, p


def world_to_optical(points, x, y, z, yaw, pitch):
    """(N, 3) map-frame points [m] into the optical frame of a camera at (x, y, z) with heading yaw and
    downward pitch [rad]."""
    d = np.asarray(points, dtype=float) - np.array([x, y, z])
    fwd = d[:, 0] * math.cos(yaw) + d[:, 1] * math.sin(yaw)
    right = d[:, 0] * math.sin(yaw) - d[:, 1] * math.cos(yaw)
    down = -d[:, 2]
    c, s = math.cos(pitch), math.sin(pitch)
    return np.column_stack([right, -fwd * s + down * c, fwd * c + down * s])


def project(model, optical):
    """(N, 3) optical-frame points to (N, 2) pixel coordinates of the model (points must be in front)."""
    optical = np.asarray(optical, dtype=float)
    a = optical[:, 0] / optical[:, 2]
    b = optical[:, 1] / optical[:, 2]
    if model.distortion_model == 'equidistant':
        r = np.hypot(a, b)
        theta = np.arctan(r)
        k = np.where(r > 1e-12, theta / np.maximum(r, 1e-12), 1.0)
        a, b = a * k, b * k
    return np.column_stack([model.cx + model.fx * a, model.cy + model.fy * b])
