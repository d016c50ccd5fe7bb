"""Reads the YAML world format (see README "World files") and the built-in worlds; errors name file and line."""
import math
import os

import numpy as np
import yaml

from iana_sim.errors import WorldError
from iana_sim.geometry import polyline_to_segments
from iana_sim.occupancy import load_houseexpo_polygon, load_map_server_yaml, load_stage_bitmap
from iana_sim.world import DoorSign, PersonSpec, Waypoint, World

WORLDS_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'worlds')
_TOP_LEVEL_KEYS = {'name', 'start', 'wall_height', 'walls', 'obstacles', 'occupancy', 'unknown_is_occupied',
                   'stage_bitmap', 'houseexpo', 'door_signs', 'people', 'cliffs'}
_CIRCLE_SIDES = 16   # pillars as 16-gons: under 2 % radius error, 16 segments each


class _Dict(dict):
    line = None
    key_lines = None


class _List(list):
    line = None
    item_lines = None


class _MarkedLoader(yaml.SafeLoader):
    """SafeLoader whose mappings and sequences remember their 1-based line numbers."""


def _construct_mapping(loader, node):
    loader.flatten_mapping(node)
    result = _Dict()
    result.line = node.start_mark.line + 1
    result.key_lines = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        result[key] = loader.construct_object(value_node, deep=True)
        result.key_lines[key] = key_node.start_mark.line + 1
    return result


def _construct_sequence(loader, node):
    result = _List(loader.construct_object(child, deep=True) for child in node.value)
    result.line = node.start_mark.line + 1
    result.item_lines = [child.start_mark.line + 1 for child in node.value]
    return result


_MarkedLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_MarkedLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def builtin_world_names():
    """Names of the worlds shipped with the package (files worlds/<name>.yaml)."""
    return sorted(f[:-5] for f in os.listdir(WORLDS_DIR) if f.endswith('.yaml'))


def load_world(name_or_path):
    """Loads a built-in world by name or a world file by path.

    Raises:
        WorldError: unknown name, unreadable file or any error in its content (with file and line).
    """
    path = name_or_path
    if not os.path.sep in name_or_path and not name_or_path.endswith('.yaml'):
        path = os.path.join(WORLDS_DIR, name_or_path + '.yaml')
        if not os.path.exists(path):
            raise WorldError(name_or_path, None, 'no built-in world of that name; known: %s'
                             % ', '.join(builtin_world_names()))
    try:
        with open(path, encoding='utf-8') as f:
            text = f.read()
    except OSError as e:
        raise WorldError(path, None, 'cannot read world file: %s' % e.strerror)
    return parse_world(text, path)


def parse_world(text, path='<string>'):
    """Parses world YAML text; path is only used in error messages and for relative file names."""
    try:
        doc = yaml.load(text, Loader=_MarkedLoader)
    except yaml.YAMLError as e:
        mark = getattr(e, 'problem_mark', None)
        raise WorldError(path, mark.line + 1 if mark else None, 'invalid YAML: %s' % getattr(e, 'problem', e))
    return _Parser(path).world(doc)


class _Parser:
    def __init__(self, path):
        self.path = path
        self.base_dir = os.path.dirname(os.path.abspath(path))

    def fail(self, line, reason):
        raise WorldError(self.path, line, reason)

    def mapping(self, value, line, what):
        if not isinstance(value, dict):
            self.fail(line, '%s must be a mapping' % what)
        return value

    def sequence(self, value, line, what):
        if not isinstance(value, list):
            self.fail(line, '%s must be a list' % what)
        return value

    def number(self, value, line, what, positive=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            self.fail(line, '%s must be a finite number, got %r' % (what, value))
        if positive and value <= 0:
            self.fail(line, '%s must be > 0, got %r' % (what, value))
        return float(value)

    def key_line(self, mapping, key):
        lines = getattr(mapping, 'key_lines', None) or {}
        return lines.get(key, getattr(mapping, 'line', None))

    def require(self, mapping, key, what):
        if key not in mapping:
            self.fail(mapping.line, '%s lacks "%s"' % (what, key))
        return mapping[key]

    def point(self, value, line, what):
        value = self.sequence(value, line, what)
        if len(value) != 2:
            self.fail(getattr(value, 'line', line), '%s must be [x, y], got %r' % (what, list(value)))
        return [self.number(v, getattr(value, 'line', line), what) for v in value]

    def points(self, value, line, what, minimum):
        value = self.sequence(value, line, what)
        lines = getattr(value, 'item_lines', None) or [line] * len(value)
        pts = [self.point(p, ln, what + ' point') for p, ln in zip(value, lines)]
        if len(pts) < minimum:
            self.fail(getattr(value, 'line', line), '%s needs at least %d points' % (what, minimum))
        return np.asarray(pts, dtype=float)

    def world(self, doc):
        if doc is None:
            self.fail(1, 'empty world file')
        doc = self.mapping(doc, 1, 'a world file')
        for key in doc:
            if key not in _TOP_LEVEL_KEYS:
                self.fail(self.key_line(doc, key), 'unknown key "%s"; known: %s' % (key, ', '.join(sorted(_TOP_LEVEL_KEYS))))
        name = str(doc.get('name', os.path.splitext(os.path.basename(self.path))[0]))
        start = (0.0, 0.0, 0.0)
        if 'start' in doc:
            line = self.key_line(doc, 'start')
            values = self.sequence(doc['start'], line, 'start')
            if len(values) != 3:
                self.fail(line, 'start must be [x, y, yaw]')
            start = tuple(self.number(v, line, 'start') for v in values)
        wall_height = self.number(doc.get('wall_height', 2.6), self.key_line(doc, 'wall_height'), 'wall_height', True)
        walls, glass = [], []
        for item, line in self.items(doc, 'walls'):
            segs, is_glass = self.wall(item, line)
            (glass if is_glass else walls).append(segs)
        low, low_heights = [], []
        for item, line in self.items(doc, 'obstacles'):
            segments, height = self.obstacle(item, line)
            if height is None or height >= wall_height:
                walls.append(segments)
            else:
                low.append(segments)
                low_heights.append(np.full(len(segments), height))
        occupancy = None
        if 'occupancy' in doc:
            occupancy = load_map_server_yaml(self.file(doc, 'occupancy'),
                                             bool(doc.get('unknown_is_occupied', True)))
        if 'stage_bitmap' in doc:
            if occupancy is not None:
                self.fail(self.key_line(doc, 'stage_bitmap'), 'use either occupancy or stage_bitmap, not both')
            occupancy = self.stage_bitmap(doc['stage_bitmap'], self.key_line(doc, 'stage_bitmap'))
        if 'houseexpo' in doc:
            walls.append(polyline_to_segments(load_houseexpo_polygon(self.file(doc, 'houseexpo')), True))
        signs = [self.door_sign(item, line) for item, line in self.items(doc, 'door_signs')]
        people = [self.person(item, line) for item, line in self.items(doc, 'people')]
        cliffs = [self.points(self.require(self.mapping(item, line, 'a cliff'), 'points', 'a cliff'),
                              line, 'cliff', 3) for item, line in self.items(doc, 'cliffs')]
        if not walls and not glass and not low and occupancy is None:
            self.fail(doc.line, 'a world needs walls, obstacles, occupancy, stage_bitmap or houseexpo')
        return World(name=name, walls=_stack(walls), glass=_stack(glass), start=start, wall_height=wall_height,
                     occupancy=occupancy, door_signs=signs, people=people, cliffs=cliffs, source=self.path,
                     low=_stack(low), low_heights=np.concatenate(low_heights) if low_heights else np.zeros(0))

    def items(self, doc, key):
        if key not in doc:
            return []
        value = self.sequence(doc[key], self.key_line(doc, key), key)
        return list(zip(value, value.item_lines))

    def file(self, doc, key):
        value = doc[key]
        if not isinstance(value, str):
            self.fail(self.key_line(doc, key), '%s must be a file name' % key)
        path = value if os.path.isabs(value) else os.path.join(self.base_dir, value)
        if not os.path.exists(path):
            self.fail(self.key_line(doc, key), '%s file %s does not exist' % (key, path))
        return path

    def stage_bitmap(self, item, line):
        item = self.mapping(item, line, 'stage_bitmap')
        for key in item:
            if key not in ('image', 'size', 'resolution', 'origin'):
                self.fail(self.key_line(item, key), 'unknown stage_bitmap key "%s"' % key)
        self.require(item, 'image', 'stage_bitmap')
        path = self.file(item, 'image')
        size = self.point(self.require(item, 'size', 'stage_bitmap'), self.key_line(item, 'size'), 'size')
        resolution = self.number(item.get('resolution', 0.05), self.key_line(item, 'resolution'), 'resolution', True)
        origin = None
        if 'origin' in item:
            origin = self.point(item['origin'], self.key_line(item, 'origin'), 'origin')
        if size[0] <= 0 or size[1] <= 0:
            self.fail(self.key_line(item, 'size'), 'size must be > 0')
        return load_stage_bitmap(path, size, resolution, origin)

    def wall(self, item, line):
        item = self.mapping(item, line, 'a wall')
        for key in item:
            if key not in ('points', 'closed', 'material'):
                self.fail(self.key_line(item, key), 'unknown wall key "%s"' % key)
        material = item.get('material', 'wall')
        if material not in ('wall', 'glass'):
            self.fail(self.key_line(item, 'material'), 'material must be wall or glass, got %r' % material)
        pts = self.points(self.require(item, 'points', 'a wall'), self.key_line(item, 'points'), 'wall', 2)
        return polyline_to_segments(pts, bool(item.get('closed', False))), material == 'glass'

    def obstacle(self, item, line):
        """(segments, height or None for full height)."""
        item = self.mapping(item, line, 'an obstacle')
        for key in item:
            if key not in ('box', 'circle', 'points', 'height'):
                self.fail(self.key_line(item, key), 'unknown obstacle key "%s"' % key)
        height = None
        if 'height' in item:
            height = self.number(item['height'], self.key_line(item, 'height'), 'height', True)
        if 'box' in item:
            ln = self.key_line(item, 'box')
            v = self.sequence(item['box'], ln, 'box')
            if len(v) != 4:
                self.fail(ln, 'box must be [center_x, center_y, size_x, size_y]')
            cx, cy, sx, sy = (self.number(x, ln, 'box') for x in v)
            if sx <= 0 or sy <= 0:
                self.fail(ln, 'box sizes must be > 0')
            pts = np.array([[cx - sx / 2, cy - sy / 2], [cx + sx / 2, cy - sy / 2],
                            [cx + sx / 2, cy + sy / 2], [cx - sx / 2, cy + sy / 2]])
        elif 'circle' in item:
            ln = self.key_line(item, 'circle')
            v = self.sequence(item['circle'], ln, 'circle')
            if len(v) != 3:
                self.fail(ln, 'circle must be [center_x, center_y, radius]')
            cx, cy, r = (self.number(x, ln, 'circle') for x in v)
            if r <= 0:
                self.fail(ln, 'circle radius must be > 0')
            a = np.linspace(0.0, 2 * np.pi, _CIRCLE_SIDES, endpoint=False)
            pts = np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])
        elif 'points' in item:
            pts = self.points(item['points'], self.key_line(item, 'points'), 'obstacle', 3)
        else:
            self.fail(item.line, 'an obstacle needs box, circle or points')
        return polyline_to_segments(pts, True), height

    def door_sign(self, item, line):
        item = self.mapping(item, line, 'a door sign')
        for key in ('room', 'x', 'y', 'yaw'):
            self.require(item, key, 'a door sign')
        lines = item.get('lines', [])
        if not isinstance(lines, list) or not all(isinstance(s, str) for s in lines):
            self.fail(self.key_line(item, 'lines'), 'lines must be a list of strings')
        return DoorSign(x=self.number(item['x'], self.key_line(item, 'x'), 'x'),
                        y=self.number(item['y'], self.key_line(item, 'y'), 'y'),
                        yaw=self.number(item['yaw'], self.key_line(item, 'yaw'), 'yaw'),
                        height=self.number(item.get('height', 1.40), self.key_line(item, 'height'), 'height', True),
                        room=str(item['room']), lines=list(lines),
                        width=self.number(item.get('width', 0.30), self.key_line(item, 'width'), 'width', True),
                        plate_height=self.number(item.get('plate_height', 0.20),
                                                 self.key_line(item, 'plate_height'), 'plate_height', True))

    def person(self, item, line):
        item = self.mapping(item, line, 'a person')
        name = str(self.require(item, 'name', 'a person'))
        faces = self.require(item, 'faces', 'a person')
        if not isinstance(faces, str):
            self.fail(self.key_line(item, 'faces'), 'faces must be a folder name')
        path_value = self.sequence(self.require(item, 'path', 'a person'), self.key_line(item, 'path'), 'path')
        waypoints = []
        for wp, ln in zip(path_value, path_value.item_lines):
            if isinstance(wp, dict):
                yaw = wp.get('yaw')
                waypoints.append(Waypoint(x=self.number(self.require(wp, 'x', 'a waypoint'), ln, 'x'),
                                          y=self.number(self.require(wp, 'y', 'a waypoint'), ln, 'y'),
                                          pause=self.number(wp.get('pause', 0.0), ln, 'pause'),
                                          yaw=None if yaw is None else self.number(yaw, ln, 'yaw')))
            else:
                wp = self.sequence(wp, ln, 'a waypoint')
                if len(wp) not in (2, 3):
                    self.fail(ln, 'a waypoint is [x, y] or [x, y, pause] or a mapping')
                vals = [self.number(v, ln, 'waypoint') for v in wp]
                waypoints.append(Waypoint(vals[0], vals[1], vals[2] if len(vals) == 3 else 0.0))
            if waypoints[-1].pause < 0:
                self.fail(ln, 'pause must be >= 0')
        if not waypoints:
            self.fail(self.key_line(item, 'path'), 'a person needs at least one waypoint')
        shirt = item.get('shirt_bgr', [140, 90, 60])
        return PersonSpec(name=name, faces=faces, path=waypoints,
                          speed=self.number(item.get('speed', 0.8), self.key_line(item, 'speed'), 'speed', True),
                          radius=self.number(item.get('radius', 0.22), self.key_line(item, 'radius'), 'radius', True),
                          height=self.number(item.get('height', 1.70), self.key_line(item, 'height'), 'height', True),
                          shirt_bgr=tuple(int(c) for c in shirt))


def _stack(parts):
    return np.vstack(parts) if parts else np.zeros((0, 4))
