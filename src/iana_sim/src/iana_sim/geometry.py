"""Vectorised 2D geometry used by the lidar, the cameras and collision checking (numpy only)."""
import numpy as np

_PARALLEL_EPS = 1e-12


def cast_rays_segments(origin, directions, segments, max_range):
    """Distance along each ray to the first segment it hits.

    Args:
        origin: (2,) ray origin [m].
        directions: (R, 2) unit direction vectors.
        segments: (S, 4) segments as x0, y0, x1, y1 [m].
        max_range: rays that hit nothing closer return this value [m].
    Returns:
        (R,) distances [m] (max_range where nothing was hit) and (R,) index of the segment hit (-1 if none).
    """
    num_rays = directions.shape[0]
    if segments.shape[0] == 0:
        return np.full(num_rays, max_range), np.full(num_rays, -1, dtype=np.int64)
    p = segments[:, 0:2] - origin            # (S, 2) segment start relative to the origin
    e = segments[:, 2:4] - segments[:, 0:2]  # (S, 2) segment direction
    dx = directions[:, 0:1]
    dy = directions[:, 1:2]
    denom = dx * e[:, 1] - dy * e[:, 0]      # cross(d, e), (R, S)
    cross_pe = p[:, 0] * e[:, 1] - p[:, 1] * e[:, 0]   # cross(p, e), (S,)
    cross_pd = p[:, 0] * dy - p[:, 1] * dx              # cross(p, d), (R, S)
    with np.errstate(divide='ignore', invalid='ignore'):
        t = cross_pe / denom
        u = cross_pd / denom
    hit = (np.abs(denom) > _PARALLEL_EPS) & (t > 0.0) & (u >= 0.0) & (u <= 1.0)
    t = np.where(hit, t, np.inf)
    index = np.argmin(t, axis=1)
    best = t[np.arange(num_rays), index]
    missed = ~np.isfinite(best) | (best > max_range)
    best = np.where(missed, max_range, best)
    index = np.where(missed, -1, index)
    return best, index


def cast_rays_circles(origin, directions, centers, radii, max_range):
    """Distance along each ray to the first circle it enters (rays starting inside a circle hit at 0).

    Args:
        origin: (2,) [m]; directions: (R, 2) unit vectors; centers: (C, 2) [m]; radii: (C,) [m].
    Returns:
        (R,) distances [m], max_range where nothing was hit.
    """
    num_rays = directions.shape[0]
    if len(centers) == 0:
        return np.full(num_rays, max_range)
    rel = np.asarray(centers, dtype=float) - origin          # (C, 2)
    b = directions @ rel.T                                   # (R, C) projection of the centre on the ray
    c = np.sum(rel * rel, axis=1) - np.asarray(radii) ** 2   # (C,)
    disc = b * b - c
    with np.errstate(invalid='ignore'):
        root = np.sqrt(disc)
    t = np.where(c <= 0.0, 0.0, b - root)
    valid = (disc >= 0.0) & (t >= 0.0)
    t = np.where(valid, t, np.inf)
    best = np.min(t, axis=1)
    return np.minimum(best, max_range)


def point_segment_distances(point, segments):
    """Distance from a point to every segment, and the closest point on each.

    Returns:
        (S,) distances [m] and (S, 2) closest points [m].
    """
    if segments.shape[0] == 0:
        return np.zeros(0), np.zeros((0, 2))
    a = segments[:, 0:2]
    e = segments[:, 2:4] - a
    length_sq = np.maximum(np.einsum('ij,ij->i', e, e), 1e-18)   # zero-length segments act as points
    s = np.einsum('ij,ij->i', point - a, e) / length_sq
    s = np.minimum(np.maximum(s, 0.0), 1.0)
    closest = a + e * s[:, None]
    diff = closest - point
    return np.sqrt(np.einsum('ij,ij->i', diff, diff)), closest


def points_in_polygon(points, polygon):
    """Even-odd rule: which of the (N, 2) points lie inside the (M, 2) polygon."""
    points = np.atleast_2d(points)
    x = points[:, 0:1]
    y = points[:, 1:2]
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    straddles = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(divide='ignore', invalid='ignore'):
        x_cross = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    crossings = np.sum(straddles & (x < x_cross), axis=1)
    return crossings % 2 == 1


def polyline_to_segments(points, closed):
    """(N, 2) vertices to (N-1, 4) segments, or (N, 4) when the polyline is closed."""
    points = np.asarray(points, dtype=float)
    ends = np.roll(points, -1, axis=0)
    segments = np.hstack([points, ends])
    return segments if closed else segments[:-1]


def wrap_angle(angle):
    """Angle wrapped to [-pi, pi)."""
    return (angle + np.pi) % (2.0 * np.pi) - np.pi
