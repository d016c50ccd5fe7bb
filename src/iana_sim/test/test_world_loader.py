import json
import os

import numpy as np
import pytest

from iana_sim.errors import WorldError
from iana_sim.ground_truth import rasterize_world
from iana_sim.occupancy import GridQueries
from iana_sim.world_loader import builtin_world_names, load_world, parse_world
from iana_sim.world_state import WorldState

FLOORPLANS = '/work/shared/datasets/floorplans'


def test_all_builtin_worlds_load_with_free_start():
    names = builtin_world_names()
    for required in ('imvs_office', 'test_room', 'test_room_window', 'test_room_obstacles',
                     'test_room_window_obstacles', 'willow_garage'):
        assert required in names
    for name in names:
        world = load_world(name)
        gap, _ = WorldState(world).clearance(world.start[0], world.start[1], 0.18)
        assert gap > 0.2, name


def test_test_room_settings_differ_only_in_window_and_obstacles():
    plain, window = load_world('test_room'), load_world('test_room_window')
    obstacles, both = load_world('test_room_obstacles'), load_world('test_room_window_obstacles')
    assert len(plain.glass) == 0 and len(obstacles.glass) == 0
    assert len(window.glass) == 1 and len(both.glass) == 1
    assert len(plain.low) == 0 and len(window.low) == 0
    assert len(obstacles.low) > 0 and np.array_equal(obstacles.low, both.low)
    assert np.array_equal(plain.walls, obstacles.walls)


def _gaps_along(segments, y, x0, x1):
    """Openings (door widths) in the segments lying on the line y between x0 and x1."""
    on = segments[(np.abs(segments[:, 1] - y) < 1e-6) & (np.abs(segments[:, 3] - y) < 1e-6)]
    spans = sorted((min(s[0], s[2]), max(s[0], s[2])) for s in on)
    gaps, x = [], x0
    for a, b in spans:
        if a > x + 1e-6:
            gaps.append(a - x)
        x = max(x, b)
    if x1 > x + 1e-6:
        gaps.append(x1 - x)
    return gaps


def test_imvs_office_requirements():
    world = load_world('imvs_office')
    xmin, ymin, xmax, ymax = world.bounds()
    assert (xmax - xmin) * (ymax - ymin) == pytest.approx(450.0, rel=0.01)
    doors = _gaps_along(world.walls, 6.0, 0.0, 30.0) + _gaps_along(world.walls, 8.5, 0.0, 30.0)
    assert len(doors) >= 6 and min(doors) >= 0.8
    glass_length = np.sum(np.hypot(world.glass[:, 2] - world.glass[:, 0], world.glass[:, 3] - world.glass[:, 1]))
    assert glass_length > 25.0
    rooms = [s.room for s in world.door_signs]
    assert '5.2C' in rooms and '5.2H12' in rooms and len(rooms) == len(doors)
    assert all(s.lines[0] == 'Hochschule für Technik FHNW' for s in world.door_signs)
    assert len(world.people) >= 3 and len(world.cliffs) == 1


@pytest.mark.parametrize('text,line,reason', [
    ('name: x\nwalls:\n  - points: [[0, 0], [1, 0]]\n    material: wood\n', 4, 'material'),
    ('walls:\n  - points: [[0, 0]]\n', 2, 'at least 2 points'),
    ('walls:\n  - points: [[0, 0], [1, .nan]]\n', 2, 'finite'),
    ('walls:\n  - points: [[0, 0], [1, 0]]\nfloor: 3\n', 3, 'unknown key'),
    ('walls: [\n', None, 'invalid YAML'),
    ('walls:\n  - points: [[0, 0], [1, 0]]\npeople:\n  - name: A\n    faces: x\n', 4, 'lacks "path"'),
    ('start: [0, 0]\nwalls:\n  - points: [[0, 0], [1, 0]]\n', 1, 'start must be'),
    ('name: only\n', 1, 'needs walls'),
    ('obstacles:\n  - {box: [0, 0, 1, 1], height: -1}\n', 2, 'height must be > 0'),
    ('obstacles:\n  - {box: [0, 0, 1, 1], colour: red}\n', 2, 'unknown obstacle key'),
])
def test_errors_name_file_line_and_reason(text, line, reason):
    with pytest.raises(WorldError) as info:
        parse_world(text, 'bad.yaml')
    err = info.value
    assert err.path == 'bad.yaml'
    if line is not None:
        assert err.line == line
    assert reason in err.reason
    assert str(err).startswith('bad.yaml')


def test_unknown_builtin_name():
    with pytest.raises(WorldError, match='no built-in world'):
        load_world('atlantis')


def test_missing_occupancy_file(tmp_path):
    with pytest.raises(WorldError, match='does not exist'):
        parse_world('occupancy: nope.yaml\n', str(tmp_path / 'w.yaml'))


def test_corrupt_map_image(tmp_path):
    (tmp_path / 'm.pgm').write_bytes(b'not an image')
    (tmp_path / 'm.yaml').write_text('image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n')
    with pytest.raises(WorldError, match='cannot read map image'):
        parse_world('occupancy: m.yaml\n', str(tmp_path / 'w.yaml'))


def test_map_server_thresholds_and_orientation(tmp_path):
    import cv2
    img = np.full((10, 20), 254, np.uint8)
    img[0, 0] = 0      # top-left pixel: occupied, and it is the highest row (largest y)
    img[9, 19] = 205   # bottom-right: unknown
    cv2.imwrite(str(tmp_path / 'm.pgm'), img)
    (tmp_path / 'm.yaml').write_text('image: m.pgm\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\n')
    world = parse_world('occupancy: m.yaml\nunknown_is_occupied: false\n', str(tmp_path / 'w.yaml'))
    grid = GridQueries(world.occupancy)
    assert grid.occupied_at([[-0.95, 2.95]])[0]          # top-left cell centre
    assert not grid.occupied_at([[0.95, 2.05]])[0]       # unknown counted free here
    assert not grid.occupied_at([[0.0, 2.5]])[0]


@pytest.mark.skipif(not os.path.isdir(FLOORPLANS), reason='shared floorplans not on this machine')
def test_loads_real_plans_from_the_dataset(tmp_path):
    world = parse_world('occupancy: %s/ipa_room_segmentation/Freiburg79_scan.yaml\n' % FLOORPLANS,
                        str(tmp_path / 'w.yaml'))
    h, w = world.occupancy.occupied.shape
    assert (w, h) == (800, 544) and world.occupancy.resolution == 0.05
    world = parse_world('houseexpo: %s/houseexpo/empty_room_5.2x3.5m.json\n' % FLOORPLANS,
                        str(tmp_path / 'w.yaml'))
    xmin, ymin, xmax, ymax = world.bounds()
    assert (xmax - xmin, ymax - ymin) == pytest.approx((5.2, 3.5), abs=0.3)


def test_houseexpo_polygon(tmp_path):
    (tmp_path / 'h.json').write_text(json.dumps({'verts': [[0, 0], [4, 0], [4, 3], [0, 3]]}))
    world = parse_world('start: [1, 1, 0]\nhouseexpo: h.json\n', str(tmp_path / 'w.yaml'))
    assert len(world.walls) == 4


def test_ground_truth_map_is_relative_to_start():
    world = parse_world("""
start: [2.0, 1.0, 0.0]
walls:
  - points: [[0, 0], [4, 0], [4, 3], [0, 3]]
    closed: true
""")
    true_map = rasterize_world(world, 0.05, margin=1.0)
    assert true_map.origin[0] == pytest.approx(-1.0 - 2.0)
    assert true_map.origin[1] == pytest.approx(-1.0 - 1.0)
    h, w = true_map.data.shape
    assert (w, h) == (120, 100)
    # The wall x = 4 (world) lies at x = 2 in the start frame: column (2 - origin_x) / res.
    col = int((2.0 - true_map.origin[0]) / 0.05)
    assert true_map.data[50, col - 1:col + 1].max() == 100
    assert true_map.data[50, col - 10] == 0


def test_stage_bitmap_is_stretched_anisotropically(tmp_path):
    import cv2
    img = np.full((50, 100), 255, np.uint8)
    img[:, 70] = 0              # one dark column at 70 % of the width
    img[10, :] = 0              # one dark row at 20 % from the top
    cv2.imwrite(str(tmp_path / 'b.png'), img)
    # 100 x 50 px stretched to 10 m x 10 m: 0.1 m/px in x, 0.2 m/px in y; centred on the origin.
    world = parse_world('stage_bitmap: {image: b.png, size: [10.0, 10.0], resolution: 0.05}\n',
                        str(tmp_path / 'w.yaml'))
    grid = GridQueries(world.occupancy)
    assert world.occupancy.occupied.shape == (200, 200)
    assert grid.occupied_at([[-5.0 + 7.05, 0.0]])[0]          # the column: x = 7.0 .. 7.1 m from the left edge
    assert not grid.occupied_at([[-5.0 + 6.8, 0.0]])[0]
    assert grid.occupied_at([[0.0, 5.0 - 2.1]])[0]            # the row: 2.0 .. 2.2 m below the top edge
    assert not grid.occupied_at([[0.0, 5.0 - 2.5]])[0]


@pytest.mark.skipif(not os.path.isdir(FLOORPLANS), reason='shared floorplans not on this machine')
def test_stage_hospital_section_at_its_world_size(tmp_path):
    # everything.world: hospital_section.png stretched to 40 m x 18 m.
    world = parse_world('stage_bitmap: {image: %s/stage_bitmaps/hospital_section.png, size: [40.0, 18.0]}\n'
                        % FLOORPLANS, str(tmp_path / 'w.yaml'))
    assert world.occupancy.occupied.shape == (360, 800)
    assert world.bounds() == pytest.approx((-20.0, -9.0, 20.0, 9.0))
