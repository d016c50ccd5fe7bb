"""Where the cameras are (URDF iana.urdf poses) and their default models (thesis 3.2.1 for the wide camera)."""
import math
from dataclasses import dataclass

from iana_sim.camera_model import CameraModel
from iana_sim.camera_renderer import CameraSpec

# URDF: base_footprint -> base_link z 0.0102; pan_tilt_base (0.05, 0, 0.58); pan joint +0.03 z;
# tilt joint +0.03 z; wide_camera_link (0.02, 0, 0.02) in the tilt frame.
_BASE_LINK_Z = 0.0102
_TILT_AXIS = (0.05, _BASE_LINK_Z + 0.58 + 0.03 + 0.03)
_WIDE_IN_TILT = (0.02, 0.02)
# URDF: zoom_camera_link (0.10, 0, 0.55) in base_link, pitched up 0.349 rad (rpy pitch -0.349).
_ZOOM_XYZ = (0.10, 0.0, _BASE_LINK_Z + 0.55)
_ZOOM_PITCH_DOWN = -0.349


def wide_camera_pose(x, y, yaw, pan, tilt):
    """(x, y, z, heading, downward pitch) of wide_camera_link for a robot pose and head angles [m, rad]."""
    fx = _WIDE_IN_TILT[0] * math.cos(tilt) + _WIDE_IN_TILT[1] * math.sin(tilt)
    fz = -_WIDE_IN_TILT[0] * math.sin(tilt) + _WIDE_IN_TILT[1] * math.cos(tilt)
    heading = yaw + pan
    bx = x + _TILT_AXIS[0] * math.cos(yaw)
    by = y + _TILT_AXIS[0] * math.sin(yaw)
    return bx + fx * math.cos(heading), by + fx * math.sin(heading), _TILT_AXIS[1] + fz, heading, tilt


def zoom_camera_pose(x, y, yaw):
    return (x + _ZOOM_XYZ[0] * math.cos(yaw), y + _ZOOM_XYZ[0] * math.sin(yaw), _ZOOM_XYZ[2], yaw,
            _ZOOM_PITCH_DOWN)


@dataclass
class CameraConfig:
    enabled: bool = True
    rate: float = 10.0               # Hz
    width: int = 1280                # px
    height: int = 720                # px
    hfov: float = math.radians(110.0)   # rad, across the image
    vfov: float = math.radians(54.0)    # rad
    distortion_model: str = 'equidistant'   # a 110 deg lens is a fisheye: r = f * theta
    blur_sigma: float = 0.0          # px; 0: the remap from the coarser level image already blurs by about a pixel
    noise_std: float = 3.0           # grey levels
    exposure_variation: float = 0.06
    max_range: float = 40.0          # m, walls farther away are not drawn

    def spec(self, name):
        model = CameraModel.from_fov(self.width, self.height, self.hfov, self.vfov, self.distortion_model)
        return CameraSpec(name=name, model=model, rate=self.rate, blur_sigma=self.blur_sigma,
                          noise_std=self.noise_std, exposure_variation=self.exposure_variation,
                          max_range=self.max_range)


def default_wide_camera():
    """Thesis 3.2.1: 110 x 54 deg (measured), 1280 x 720."""
    return CameraConfig()


def default_zoom_camera():
    """D-Link DCS-3710 class network camera, zoomed in for door signs: 1280 x 1024, 45 deg wide (sees a 1.4 m high sign from 1.2-2.5 m)."""
    hfov = math.radians(45.0)
    vfov = 2.0 * math.atan(math.tan(0.5 * hfov) * 1024 / 1280)   # square pixels
    return CameraConfig(rate=2.0, width=1280, height=1024, hfov=hfov, vfov=vfov, distortion_model='plumb_bob',
                        blur_sigma=0.6, noise_std=2.5)
