"""Occupancy images: map_server PGM/PNG + YAML loading, grid ray marching and clearance lookups."""
import json
import os

import cv2
import numpy as np
import yaml

from iana_sim.errors import WorldError
from iana_sim.world import OccupancyLayer


def load_map_server_yaml(path, unknown_is_occupied=True):
    """Loads a map_server map (YAML + image) as an OccupancyLayer.

    map_server's rule (negate 0): p = (255 - v) / 255; p > occupied_thresh is occupied, p < free_thresh free,
    anything between unknown. Unknown cells in saved SLAM maps are mostly outside the building, so they are
    solid by default.
    Raises:
        WorldError: missing file, missing field, unreadable image, non-zero origin yaw.
    """
    try:
        with open(path, encoding='utf-8') as f:
            meta = yaml.safe_load(f)
    except OSError as e:
        raise WorldError(path, None, 'cannot read map yaml: %s' % e.strerror)
    except yaml.YAMLError as e:
        line = e.problem_mark.line + 1 if getattr(e, 'problem_mark', None) else None
        raise WorldError(path, line, 'invalid YAML: %s' % getattr(e, 'problem', e))
    if not isinstance(meta, dict):
        raise WorldError(path, 1, 'a map yaml must be a mapping')
    for key in ('image', 'resolution', 'origin'):
        if key not in meta:
            raise WorldError(path, None, 'map yaml lacks "%s"' % key)
    resolution = float(meta['resolution'])
    if not resolution > 0.0:
        raise WorldError(path, None, 'resolution must be > 0, got %r' % meta['resolution'])
    origin = meta['origin']
    if len(origin) < 2 or (len(origin) > 2 and abs(float(origin[2])) > 1e-9):
        raise WorldError(path, None, 'origin must be [x, y, 0]; rotated maps are not supported')
    image_path = meta['image']
    if not os.path.isabs(image_path):
        image_path = os.path.join(os.path.dirname(os.path.abspath(path)), image_path)
    image = cv2.imread(image_path, cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise WorldError(path, None, 'cannot read map image %s' % image_path)
    negate = int(meta.get('negate', 0))
    occupied_thresh = float(meta.get('occupied_thresh', 0.65))
    free_thresh = float(meta.get('free_thresh', 0.196))
    value = image.astype(np.float64)
    p = value / 255.0 if negate else (255.0 - value) / 255.0
    occupied = p > occupied_thresh
    if unknown_is_occupied:
        occupied |= p >= free_thresh
    # Image row 0 is the top of the map; grid row 0 is the lowest y (map_server convention).
    return OccupancyLayer(occupied=np.ascontiguousarray(occupied[::-1, :]), resolution=resolution,
                          origin=(float(origin[0]), float(origin[1])), source=path)


def load_houseexpo_polygon(path):
    """The outer contour of a HouseExpo JSON plan as an (N, 2) polygon [m].

    Raises:
        WorldError: unreadable or without a "verts" polygon.
    """
    try:
        with open(path, encoding='utf-8') as f:
            data = json.load(f)
    except OSError as e:
        raise WorldError(path, None, 'cannot read: %s' % e.strerror)
    except json.JSONDecodeError as e:
        raise WorldError(path, e.lineno, 'invalid JSON: %s' % e.msg)
    verts = data.get('verts') if isinstance(data, dict) else None
    if not verts or len(verts) < 3:
        raise WorldError(path, None, 'HouseExpo plan needs a "verts" polygon of at least 3 points')
    return np.asarray(verts, dtype=float)


class GridQueries:
    """Fast lookups on an OccupancyLayer: clearance to the nearest occupied cell and ray marching."""

    def __init__(self, layer):
        self.layer = layer
        occupied = layer.occupied
        free = np.where(occupied, 0, 255).astype(np.uint8)
        # Distance (in cells) from every free cell centre to the nearest occupied cell centre.
        self._clearance = cv2.distanceTransform(free, cv2.DIST_L2, cv2.DIST_MASK_PRECISE).astype(np.float32)
        self._h, self._w = occupied.shape

    def occupied_at(self, xy):
        """True for (N, 2) points on occupied cells or outside the grid."""
        xy = np.atleast_2d(xy)
        ix = np.floor((xy[:, 0] - self.layer.origin[0]) / self.layer.resolution).astype(np.int64)
        iy = np.floor((xy[:, 1] - self.layer.origin[1]) / self.layer.resolution).astype(np.int64)
        inside = (ix >= 0) & (ix < self._w) & (iy >= 0) & (iy < self._h)
        result = np.ones(len(xy), dtype=bool)
        result[inside] = self.layer.occupied[iy[inside], ix[inside]]
        return result

    def clearance(self, x, y):
        """Distance [m] from (x, y) to the nearest occupied cell's edge (0 on or outside the grid)."""
        ix = int(np.floor((x - self.layer.origin[0]) / self.layer.resolution))
        iy = int(np.floor((y - self.layer.origin[1]) / self.layer.resolution))
        if not (0 <= ix < self._w and 0 <= iy < self._h):
            return 0.0
        # Cell centres are res apart; half a cell lies between an occupied centre and its edge.
        return max(0.0, (float(self._clearance[iy, ix]) - 0.5) * self.layer.resolution)

    def cast_rays(self, origin, directions, max_range):
        """Distance along each ray to the first occupied cell, sampled every half cell [m]."""
        step = 0.5 * self.layer.resolution
        t = np.arange(step, max_range + step, step)
        xs = origin[0] + directions[:, 0:1] * t
        ys = origin[1] + directions[:, 1:2] * t
        ix = np.floor((xs - self.layer.origin[0]) / self.layer.resolution).astype(np.int64)
        iy = np.floor((ys - self.layer.origin[1]) / self.layer.resolution).astype(np.int64)
        inside = (ix >= 0) & (ix < self._w) & (iy >= 0) & (iy < self._h)
        hit = np.ones(ix.shape, dtype=bool)
        hit[inside] = self.layer.occupied[iy[inside], ix[inside]]
        first = np.argmax(hit, axis=1)
        any_hit = hit[np.arange(len(directions)), first]
        # The surface lies between the last free sample and the first occupied one.
        dist = t[first] - 0.5 * step
        return np.where(any_hit, np.minimum(dist, max_range), max_range)


def load_stage_bitmap(path, size, resolution, origin=None):
    """A Player/Stage floor-plan bitmap as an OccupancyLayer.

    Stage stretches the whole image over the world-file `size [x y]` (often with different x and y scales) and
    centres it on the model pose; dark pixels are obstacles. The image is resampled to square cells of
    `resolution`; a cell is occupied if a fifth of it is dark, so one-pixel walls survive downsampling.
    Args:
        path: image file; size: (size_x, size_y) [m]; resolution: [m]; origin: lower-left corner [m]
            (default: centred on 0, 0 as Stage does).
    Raises:
        WorldError: unreadable image or non-positive size/resolution.
    """
    image = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise WorldError(path, None, 'cannot read Stage bitmap')
    size_x, size_y = float(size[0]), float(size[1])
    if not (size_x > 0 and size_y > 0 and resolution > 0):
        raise WorldError(path, None, 'size and resolution must be > 0')
    cols, rows = max(1, int(round(size_x / resolution))), max(1, int(round(size_y / resolution)))
    dark = (image < 128).astype(np.float32)
    coverage = cv2.resize(dark, (cols, rows), interpolation=cv2.INTER_AREA)
    occupied = np.ascontiguousarray((coverage > 0.2)[::-1, :])
    if origin is None:
        origin = (-0.5 * cols * resolution, -0.5 * rows * resolution)
    return OccupancyLayer(occupied=occupied, resolution=resolution, origin=(float(origin[0]), float(origin[1])),
                          source=path)
