"""Renders camera images of a world: walls by column ray casting, door signs and people as perspective sprites.

Walls are vertical and floors flat, so a level pinhole camera sees every wall as a run of rows per column.
The renderer therefore draws a level "virtual" pinhole image and then remaps it (one cv2.remap) to the real
camera: that remap applies the camera's pitch and its lens model (pinhole or equidistant fisheye) at once.
"""
import math
import os
from dataclasses import dataclass

import cv2
import numpy as np

from iana_sim.geometry import cast_rays_segments
from iana_sim.textures import FACE_HEIGHT_M, FACE_WIDTH_M, load_face_photos, render_door_sign

_MAX_TAN = math.tan(math.radians(80.0))   # the level virtual image covers at most +-80 deg
_FLOOR_BGR = np.array([120, 130, 140], np.float32)
_CEILING_BGR = np.array([228, 228, 222], np.float32)
_OUTSIDE_BGR = np.array([235, 215, 190], np.float32)   # bright sky-ish daylight behind the window front
_WALL_PALETTE = np.array([[200, 215, 225], [190, 205, 215], [210, 210, 205], [185, 200, 210]], np.float32)
_FURNITURE_PALETTE = np.array([[90, 120, 150], [110, 110, 115], [70, 95, 125]], np.float32)   # wood, metal
_HAIR_BGR = (40, 45, 60)
_BODY_WIDTH_M = 0.44


@dataclass
class CameraSpec:
    name: str                    # topic/frame prefix, e.g. wide_camera
    model: object                # CameraModel
    rate: float                  # Hz
    blur_sigma: float = 0.7      # px, lens/focus blur
    noise_std: float = 3.0       # grey levels, sensor noise
    exposure_variation: float = 0.06   # relative frame-to-frame brightness change (auto exposure hunting)
    max_range: float = 40.0      # m, beyond this walls are not drawn
    max_virtual_width: int = 1400  # px, bounds the cost of the level virtual image
    face_change_period: float = 5.0  # s, a person shows their next photo after this (head poses vary)


class _Virtual:
    """The level pinhole image that covers what the real camera sees at one pitch."""

    def __init__(self, rays, model, pitch, max_width):
        c, s = math.cos(pitch), math.sin(pitch)
        x, y, z = rays[..., 0], rays[..., 1], rays[..., 2]
        fwd = np.maximum(z * c - y * s, 1e-3)
        down = z * s + y * c
        tx = np.clip(x / fwd, -_MAX_TAN, _MAX_TAN)
        ty = np.clip(down / fwd, -_MAX_TAN, _MAX_TAN)
        tx0, tx1, ty0, ty1 = tx.min(), tx.max(), ty.min(), ty.max()
        self.f = float(min(model.fx, max_width / (tx1 - tx0)))
        self.cx = float(-tx0 * self.f + 1.0)
        self.cy = float(-ty0 * self.f + 1.0)
        self.width = int(math.ceil((tx1 - tx0) * self.f)) + 3
        self.height = int(math.ceil((ty1 - ty0) * self.f)) + 3
        # Fixed-point maps remap about twice as fast as float ones.
        self.map1, self.map2 = cv2.convertMaps((self.cx + self.f * tx - 0.5).astype(np.float32),
                                               (self.cy + self.f * ty - 0.5).astype(np.float32), cv2.CV_16SC2)
        self._bases = {}
        self.rows = np.arange(self.height, dtype=np.float32)[:, None] + 0.5
        tan_cols = (np.arange(self.width) + 0.5 - self.cx) / self.f
        self.tan_cols = tan_cols
        self.col_norm = np.sqrt(1.0 + tan_cols ** 2)

    def base(self, cam_z):
        """Floor below the horizon, ceiling above, shaded with distance (rows only: the camera is level)."""
        key = round(cam_z, 3)
        if key not in self._bases:
            self._bases[key] = self._make_base(cam_z)
        return self._bases[key].copy()

    def _make_base(self, cam_z):
        dv = self.rows[:, 0] - self.cy
        with np.errstate(divide='ignore'):
            floor_dist = np.where(dv > 0, cam_z * self.f / np.maximum(dv, 1e-6), np.inf)
        floor_shade = 0.55 + 0.45 / (1.0 + 0.08 * floor_dist)
        colors = np.where((dv > 0)[:, None], _FLOOR_BGR[None, :] * floor_shade[:, None], _CEILING_BGR[None, :])
        return np.ascontiguousarray(np.repeat(colors[:, None, :], self.width, axis=1).astype(np.uint8))


_COLUMN_STEP = 4   # columns between full ray casts; those in between test only their neighbours' segment


def _cast_columns(origin, dirs, walls, max_range):
    """cast_rays_segments for adjacent image columns, exploiting that neighbours mostly hit the same wall.

    Every _COLUMN_STEP-th column is cast against all walls. A column between two samples that hit the same
    segment is intersected with that segment only; where the samples differ, or that intersection fails, the
    column is cast fully. A sliver narrower than _COLUMN_STEP columns in front of a wall can be missed:
    acceptable for pictures (the lidar always casts fully).
    """
    n = len(dirs)
    samples = np.unique(np.append(np.arange(0, n, _COLUMN_STEP), n - 1))
    r_s, seg_s = cast_rays_segments(origin, dirs[samples], walls, max_range)
    k = np.searchsorted(samples, np.arange(n), side='right') - 1
    k_next = np.minimum(k + 1, len(samples) - 1)
    same = seg_s[k] == seg_s[k_next]
    r = np.full(n, max_range)
    seg = np.full(n, -1, dtype=np.int64)
    cand = seg_s[k]
    single = same & (cand >= 0)
    full = ~same
    if single.any():
        w = walls[cand[single]]
        d = dirs[single]
        p = w[:, 0:2] - origin
        e = w[:, 2:4] - w[:, 0:2]
        denom = d[:, 0] * e[:, 1] - d[:, 1] * e[:, 0]
        with np.errstate(divide='ignore', invalid='ignore'):
            t = (p[:, 0] * e[:, 1] - p[:, 1] * e[:, 0]) / denom
            u = (p[:, 0] * d[:, 1] - p[:, 1] * d[:, 0]) / denom
        ok = (t > 0) & (u >= -1e-9) & (u <= 1 + 1e-9) & (t < max_range)
        idx = np.flatnonzero(single)
        r[idx[ok]] = t[ok]
        seg[idx[ok]] = cand[single][ok]
        full[idx[~ok]] = True
    if full.any():
        r[full], seg[full] = cast_rays_segments(origin, dirs[full], walls, max_range)
    return r, seg


class CameraRenderer:
    """Images of one camera. Deterministic for its rng; missing face folders are reported in warnings."""

    def __init__(self, world_state, spec, faces_root, rng):
        self.state = world_state
        self.world = world_state.world
        self.spec = spec
        self.rng = rng
        self.warnings = []
        self._rays = spec.model.pixel_rays()
        self._virtuals = {}
        self._signs = [(s, render_door_sign(s)) for s in self.world.door_signs]
        self._faces = []
        for person in self.world.people:
            folder = person.faces if os.path.isabs(person.faces) else os.path.join(faces_root, person.faces)
            photos = load_face_photos(folder)
            if not photos:
                self.warnings.append('no face photos for %s in %s: drawing the head without a face'
                                     % (person.name, folder))
            self._faces.append(photos)
        h, w = spec.model.height, spec.model.width
        # Noise comes from a tile drawn once; each frame takes it at a random offset (cheap and seeded).
        noise = rng.normal(0.0, spec.noise_std, (h + 64, w + 64, 3))
        self._noise_up = np.clip(noise, 0, 255).astype(np.uint8)
        self._noise_down = np.clip(-noise, 0, 255).astype(np.uint8)
        self._texture_cache = {}
        self._wall_colors = _WALL_PALETTE[np.arange(len(self.world.walls)) % len(_WALL_PALETTE)]
        # Low obstacles (desks, boxes): one colour per obstacle (its 4 or 16 segments share it).
        self._low_colors = _FURNITURE_PALETTE[(np.arange(len(self.world.low)) // 4) % len(_FURNITURE_PALETTE)]
        self._low_depth = None   # per column of the current frame: depth [m] of the nearest low obstacle
        self._low_top = None     # and the row of its top edge

    def _virtual(self, pitch):
        key = round(pitch / 0.005)
        if key not in self._virtuals:
            if len(self._virtuals) > 32:
                self._virtuals.clear()
            self._virtuals[key] = _Virtual(self._rays, self.spec.model, key * 0.005, self.spec.max_virtual_width)
        return self._virtuals[key]

    def render(self, x, y, z, yaw, pitch, t):
        """BGR uint8 image from a camera at (x, y, z) [m] with heading yaw and downward pitch [rad] at time t."""
        vc = self._virtual(pitch)
        img, zbuf = self._background(vc, x, y, z, yaw)
        sprites = []
        for index, (sign, texture) in enumerate(self._signs):
            sprites.append((self._sign_depth(sign, x, y, yaw), 'sign', index))
        for index, person in enumerate(self.state.people_poses()):
            depth = (person[0] - x) * math.cos(yaw) + (person[1] - y) * math.sin(yaw)
            sprites.append((depth, 'person', index))
        for depth, kind, index in sorted(sprites, reverse=True):
            if depth < 0.3 or depth > self.spec.max_range:
                continue
            if kind == 'sign':
                self._draw_sign(img, zbuf, vc, index, x, y, z, yaw)
            else:
                self._draw_person(img, zbuf, vc, index, x, y, z, yaw, t)
        out = cv2.remap(img, vc.map1, vc.map2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        if self.spec.blur_sigma > 0:
            out = cv2.GaussianBlur(out, (0, 0), self.spec.blur_sigma)
        gain = 1.0 + self.spec.exposure_variation * (2.0 * self.rng.random() - 1.0)
        lut = np.clip(np.arange(256) * gain, 0, 255).astype(np.uint8)
        out = cv2.LUT(out, lut)
        h, w = out.shape[:2]
        oy, ox = self.rng.integers(0, 64, 2)
        out = cv2.add(out, self._noise_up[oy:oy + h, ox:ox + w])
        return cv2.subtract(out, self._noise_down[oy:oy + h, ox:ox + w])

    # Background -----------------------------------------------------------------------------------------------
    def _background(self, vc, x, y, z, yaw):
        cy_, sy_ = math.cos(yaw), math.sin(yaw)
        dirs = np.column_stack([cy_ + vc.tan_cols * sy_, sy_ - vc.tan_cols * cy_]) / vc.col_norm[:, None]
        origin = np.array([x, y])
        max_range = self.spec.max_range
        walls = self.world.walls
        index = np.arange(len(walls))
        if len(walls):
            # Segments entirely behind the image plane cannot be seen (the view is under 180 deg wide).
            f0 = (walls[:, 0] - x) * cy_ + (walls[:, 1] - y) * sy_
            f1 = (walls[:, 2] - x) * cy_ + (walls[:, 3] - y) * sy_
            keep = (f0 > 0) | (f1 > 0)
            walls, index = walls[keep], index[keep]
        r, seg_local = _cast_columns(origin, dirs, walls, max_range)
        seg = np.where(seg_local >= 0, index[np.maximum(seg_local, 0)] if len(index) else -1, -1)
        colors = np.where((seg >= 0)[:, None], self._wall_colors[np.maximum(seg, 0)] if len(self._wall_colors)
                          else _WALL_PALETTE[0], _WALL_PALETTE[0])
        if len(self.world.walls):
            # Lambert-like shading from the angle between ray and wall: corners stay visible.
            s = self.world.walls[np.maximum(seg, 0)]
            e = np.column_stack([s[:, 2] - s[:, 0], s[:, 3] - s[:, 1]])
            e /= np.maximum(np.linalg.norm(e, axis=1, keepdims=True), 1e-9)
            incidence = np.abs(dirs[:, 0] * e[:, 1] - dirs[:, 1] * e[:, 0])
            colors = colors * (0.7 + 0.3 * incidence)[:, None]
        closer = None
        if self.state.grid is not None:
            rg = self.state.grid.cast_rays(origin, dirs, max_range)
            closer = rg < r
            r = np.where(closer, rg, r)
            colors = np.where(closer[:, None], _WALL_PALETTE[2], colors)
        hit = r < max_range
        depth = r / vc.col_norm
        colors = colors * (1.0 / (1.0 + 0.02 * r))[:, None]
        with np.errstate(divide='ignore'):
            top = np.where(hit, vc.cy - vc.f * (self.world.wall_height - z) / depth, vc.cy)
            bottom = np.where(hit, vc.cy + vc.f * z / depth, vc.cy)
        img = vc.base(z)
        height = img.shape[0]
        # Walls right in front of the camera project far outside the image; clipping keeps coordinates small.
        top = np.clip(top, -2.0 * height, 3.0 * height)
        bottom = np.clip(bottom, -2.0 * height, 3.0 * height)
        top_i = np.clip(np.ceil(top - 0.5), 0, height).astype(np.int32)
        bottom_i = np.clip(np.ceil(bottom - 0.5), 0, height).astype(np.int32)
        horizon = int(np.clip(math.ceil(vc.cy - 0.5), 0, height))
        colors_u8 = np.clip(colors, 0, 255).astype(np.int64)
        # A flat wall projects to a trapezoid in a level pinhole image (top and bottom rows are linear in u),
        # so each run of columns hitting the same segment is one polygon fill.
        label = np.where(hit, np.where(seg >= 0, seg, -2), -1)
        if self.state.grid is not None:
            label = np.where(hit & closer, -2, label)
        starts = np.flatnonzero(np.diff(label, prepend=label[0] - 1))
        ends = np.append(starts[1:], len(label))
        outside = tuple(int(c) for c in _OUTSIDE_BGR)
        scale = 16.0   # 4 bits of sub-pixel precision for the polygon corners
        for a, b in zip(starts, ends):
            kind = label[a]
            if kind >= 0:
                m = (a + b - 1) // 2
                pts = np.array([[a, top[a]], [b, top[b - 1]], [b, bottom[b - 1]], [a, bottom[a]]]) * scale
                cv2.fillConvexPoly(img, np.round(pts).astype(np.int32), tuple(int(c) for c in colors_u8[m]),
                                   lineType=cv2.LINE_8, shift=4)
            elif kind == -1:
                img[:horizon, a:b] = outside
            else:
                for u in range(a, b):   # occupancy-grid hits are not planar: column by column
                    img[top_i[u]:bottom_i[u], u] = colors_u8[u]
        zbuf = np.where(hit, depth, np.inf)
        self._draw_low_obstacles(img, vc, origin, dirs, x, y, z, yaw, zbuf)
        return img, zbuf

    def _draw_low_obstacles(self, img, vc, origin, dirs, x, y, z, yaw, zbuf):
        """Obstacles lower than the walls, in front of them: one trapezoid per run of columns, like walls."""
        n = img.shape[1]
        self._low_depth = np.full(n, np.inf)
        self._low_top = np.full(n, np.inf)
        low = self.world.low
        if not len(low):
            return
        r, seg = _cast_columns(origin, dirs, low, self.spec.max_range)
        depth = r / vc.col_norm
        seg = np.where((seg >= 0) & (depth < zbuf), seg, -1)
        if not (seg >= 0).any():
            return
        heights = self.world.low_heights[np.maximum(seg, 0)]
        with np.errstate(divide='ignore'):
            top = vc.cy - vc.f * (heights - z) / depth
            bottom = vc.cy + vc.f * z / depth
        h = img.shape[0]
        top = np.clip(top, -2.0 * h, 3.0 * h)
        bottom = np.clip(bottom, -2.0 * h, 3.0 * h)
        visible = seg >= 0
        self._low_depth[visible] = depth[visible]
        self._low_top[visible] = top[visible]
        shade = 1.0 / (1.0 + 0.02 * r)
        starts = np.flatnonzero(np.diff(seg, prepend=seg[0] - 1))
        ends = np.append(starts[1:], n)
        for a, b in zip(starts, ends):
            if seg[a] < 0:
                continue
            color = tuple(int(c) for c in np.clip(self._low_colors[seg[a]] * shade[(a + b - 1) // 2], 0, 255))
            pts = np.array([[a, top[a]], [b, top[b - 1]], [b, bottom[b - 1]], [a, bottom[a]]]) * 16.0
            cv2.fillConvexPoly(img, np.round(pts).astype(np.int32), color, lineType=cv2.LINE_8, shift=4)

    def _hidden_by_low(self, cols, rows, depth):
        """(len(rows), len(cols)) mask of pixels behind a low obstacle for something at `depth` [m]."""
        in_front = self._low_depth[cols] < depth
        return in_front[None, :] & (rows[:, None] + 0.5 >= self._low_top[cols][None, :])

    def _project(self, vc, x, y, z, yaw, points):
        """(N, 3) world points to virtual pixel (u, v) and forward depth."""
        d = points - np.array([x, y, z])
        fwd = d[:, 0] * math.cos(yaw) + d[:, 1] * math.sin(yaw)
        right = d[:, 0] * math.sin(yaw) - d[:, 1] * math.cos(yaw)
        with np.errstate(divide='ignore', invalid='ignore'):
            u = vc.cx + vc.f * right / fwd
            v = vc.cy - vc.f * d[:, 2] / fwd
        return u, v, fwd

    # Door signs -----------------------------------------------------------------------------------------------
    def _sign_depth(self, sign, x, y, yaw):
        return (sign.x - x) * math.cos(yaw) + (sign.y - y) * math.sin(yaw)

    def _draw_sign(self, img, zbuf, vc, index, x, y, z, yaw):
        sign, texture = self._signs[index]
        nx, ny = math.cos(sign.yaw), math.sin(sign.yaw)
        if (x - sign.x) * nx + (y - sign.y) * ny <= 0.05:
            return   # seen from behind or edge-on
        rx, ry = -ny, nx   # plate's right as seen by someone facing it
        cx, cy = sign.x + 0.005 * nx, sign.y + 0.005 * ny
        hw, hh = 0.5 * sign.width, 0.5 * sign.plate_height
        corners = np.array([[cx - rx * hw, cy - ry * hw, sign.height + hh],
                            [cx + rx * hw, cy + ry * hw, sign.height + hh],
                            [cx + rx * hw, cy + ry * hw, sign.height - hh],
                            [cx - rx * hw, cy - ry * hw, sign.height - hh]])
        u, v, fwd = self._project(vc, x, y, z, yaw, corners)
        if np.any(fwd < 0.2):
            return
        dst = np.column_stack([u, v]).astype(np.float32)
        self._blend_quad(img, zbuf, vc, texture, dst, fwd, shadow=index)

    def _blend_quad(self, img, zbuf, vc, texture, dst, fwd, shadow=None):
        h_img, w_img = img.shape[:2]
        u0, v0 = np.floor(dst.min(axis=0)).astype(int)
        u1, v1 = np.ceil(dst.max(axis=0)).astype(int) + 1
        cu0, cv0, cu1, cv1 = max(u0, 0), max(v0, 0), min(u1, w_img), min(v1, h_img)
        if cu0 >= cu1 or cv0 >= cv1:
            return
        # Pre-shrink the texture to about twice the drawn size so warping does not alias the letters.
        target_w = 16 * (max(4, int(2 * (u1 - u0))) // 16 + 1)
        if target_w < texture.shape[1]:
            key = (id(texture), target_w)
            if key not in self._texture_cache:
                scale = target_w / texture.shape[1]
                self._texture_cache[key] = cv2.resize(texture, (target_w, max(4, int(texture.shape[0] * scale))),
                                                      interpolation=cv2.INTER_AREA)
            texture = self._texture_cache[key]
        th, tw = texture.shape[:2]
        src = np.array([[0, 0], [tw, 0], [tw, th], [0, th]], np.float32)
        matrix = cv2.getPerspectiveTransform(src, dst - np.array([cu0, cv0], np.float32))
        size = (cu1 - cu0, cv1 - cv0)
        patch = cv2.warpPerspective(texture, matrix, size, flags=cv2.INTER_LINEAR)
        mask = cv2.warpPerspective(np.full((th, tw), 255, np.uint8), matrix, size, flags=cv2.INTER_LINEAR)
        alpha = mask.astype(np.float32) / 255.0
        if shadow is not None:
            # A soft shadow across the plate (door frame / ceiling light), its side fixed per sign.
            ramp = np.linspace(0.72, 1.0, size[0], dtype=np.float32)
            alpha_shade = ramp if shadow % 2 == 0 else ramp[::-1]
            patch = (patch * alpha_shade[None, :, None]).astype(np.float32)
        # Occlusion: columns where a wall stands in front of the plate.
        cols = np.arange(cu0, cu1)
        # Depth along the plate, interpolated between its two vertical edges.
        edge_u = [0.5 * (dst[0, 0] + dst[3, 0]), 0.5 * (dst[1, 0] + dst[2, 0])]
        edge_d = [0.5 * (fwd[0] + fwd[3]), 0.5 * (fwd[1] + fwd[2])]
        order = np.argsort(edge_u)
        depth_cols = np.interp(cols + 0.5, np.take(edge_u, order), np.take(edge_d, order))
        visible = zbuf[cols] >= depth_cols - 0.05
        alpha *= visible[None, :]
        alpha *= ~self._hidden_by_low(cols, np.arange(cv0, cv1), depth_cols.min())
        region = img[cv0:cv1, cu0:cu1].astype(np.float32)
        img[cv0:cv1, cu0:cu1] = (region * (1 - alpha[..., None]) + patch * alpha[..., None]).astype(np.uint8)

    # People -----------------------------------------------------------------------------------------------------
    def _draw_person(self, img, zbuf, vc, index, x, y, z, yaw, t):
        px, py, facing, radius = self.state.people_poses()[index]
        spec = self.world.people[index]
        depth = (px - x) * math.cos(yaw) + (py - y) * math.sin(yaw)
        right = (px - x) * math.sin(yaw) - (py - y) * math.cos(yaw)
        uc = vc.cx + vc.f * right / depth
        scale = vc.f / depth
        h_img, w_img = img.shape[:2]

        def row(height):
            return vc.cy - vc.f * (height - z) / depth

        body_half = 0.5 * _BODY_WIDTH_M * scale
        u0, u1 = int(round(uc - body_half)), int(round(uc + body_half))
        if u1 <= 0 or u0 >= w_img:
            return
        cols = np.arange(max(u0, 0), min(u1, w_img))
        visible_cols = cols[zbuf[cols] >= depth - radius]
        if len(visible_cols) == 0:
            return
        column_mask = np.zeros(w_img, bool)
        column_mask[visible_cols] = True
        shoulder = spec.height - FACE_HEIGHT_M - 0.03
        r0, r1 = int(max(row(shoulder), 0)), int(min(row(0.0), h_img))
        if r1 > r0:
            body = img[r0:r1, cols[0]:cols[-1] + 1]
            paint = column_mask[cols[0]:cols[-1] + 1][None, :] & ~self._hidden_by_low(
                np.arange(cols[0], cols[-1] + 1), np.arange(r0, r1), depth)
            body[paint] = np.array(spec.shirt_bgr, np.uint8)
        # Head: the face photo when the person faces the camera, else the back of the head.
        to_cam = math.atan2(y - py, x - px)
        frontal = abs((to_cam - facing + math.pi) % (2 * math.pi) - math.pi) < math.radians(75)
        fw = FACE_WIDTH_M * scale
        fh = FACE_HEIGHT_M * scale
        top = row(spec.height)
        hu0, hv0 = int(round(uc - fw / 2)), int(round(top))
        hu1, hv1 = hu0 + max(1, int(round(fw))), hv0 + max(1, int(round(fh)))
        cu0, cv0, cu1, cv1 = max(hu0, 0), max(hv0, 0), min(hu1, w_img), min(hv1, h_img)
        if cu0 >= cu1 or cv0 >= cv1:
            return
        photos = self._faces[index]
        if frontal and photos:
            photo = photos[(int(t // self.spec.face_change_period) + index) % len(photos)]
            face = cv2.resize(photo, (hu1 - hu0, hv1 - hv0), interpolation=cv2.INTER_AREA)
            # Light on the face varies as the person walks under the ceiling lights.
            gain = 0.85 + 0.25 * (0.5 + 0.5 * math.sin(0.7 * t + 1.3 * index))
            face = np.clip(face.astype(np.float32) * gain, 0, 255).astype(np.uint8)
            face = face[cv0 - hv0:cv1 - hv0, cu0 - hu0:cu1 - hu0]
        else:
            face = np.zeros((cv1 - cv0, cu1 - cu0, 3), np.uint8)
            face[:] = _HAIR_BGR if not frontal else (150, 170, 205)
        region = img[cv0:cv1, cu0:cu1]
        paint = column_mask[cu0:cu1][None, :] & ~self._hidden_by_low(np.arange(cu0, cu1), np.arange(cv0, cv1), depth)
        region[paint] = face[paint]
