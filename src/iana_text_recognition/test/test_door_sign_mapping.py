"""Door-sign placement on the map, fusion of repeated sightings, labels and their storage (no ROS)."""

import json
import math

import numpy as np
import pytest

from iana_text_recognition import label_store
from iana_text_recognition.map_correction import Correction
from iana_text_recognition.door_sign_fusion import (KIND_NAME_LINE, KIND_ROOM_NUMBER, DoorSignMap, FusionConfig,
                                                    Sighting, find_label, group_texts)
from iana_text_recognition.door_sign_geometry import (CameraModel, GeometryConfig, GridMap, cast_to_wall, edge_pixels,
                                                      cut_by_image_edge, place_sign, quaternion_to_matrix, wall_normal,
                                                      wall_span)


def corridor(resolution=0.05):
    """A 10 m x 4 m room, walls one cell thick at y = 0 and y = 4 m, x = 0 and x = 10 m; origin at (-1, -1)."""
    size_x, size_y = int(12 / resolution), int(6 / resolution)
    data = np.full((size_y, size_x), 0, np.int8)
    grid = GridMap(data, resolution, -1.0, -1.0)
    for x in np.arange(-1.0, 11.0, resolution / 2):
        for y in (0.0, 4.0):
            col, row = grid.to_cell(x, y)
            data[row, col] = 100
    for y in np.arange(0.0, 4.0, resolution / 2):
        for x in (0.0, 10.0):
            col, row = grid.to_cell(x, y)
            data[row, col] = 100
    return grid


def test_ray_hits_the_wall_face():
    grid = corridor()
    hit = cast_to_wall(grid, (5.0, 2.0), (0.0, 1.0), GeometryConfig())
    assert hit is not None
    x, y, distance = hit
    assert x == pytest.approx(5.0) and 3.9 < y <= 4.01 and distance == pytest.approx(y - 2.0)
    assert cast_to_wall(grid, (5.0, 2.0), (0.0, 1.0), GeometryConfig(max_range=1.0)) is None
    # A camera inside a wall cell (a wrong pose) places nothing instead of the wall it stands in.
    assert cast_to_wall(grid, (5.0, 4.01), (0.0, -1.0), GeometryConfig()) is None


def test_wall_normal_points_to_the_camera():
    grid = corridor()
    yaw = wall_normal(grid, 5.0, 3.95, (5.0, 2.0), GeometryConfig())
    assert yaw == pytest.approx(-math.pi / 2, abs=0.05)
    yaw = wall_normal(grid, 5.0, 0.05, (5.0, 2.0), GeometryConfig())
    assert yaw == pytest.approx(math.pi / 2, abs=0.05)


def test_place_sign_from_an_oblique_upward_ray():
    grid = corridor()
    # Camera at (3, 2, 0.55) looking at a sign at (4, 4, 1.5): the ray rises 0.95 m over ~2.24 m of floor.
    target = np.array([4.0, 4.0, 1.5])
    camera = np.array([3.0, 2.0, 0.55])
    ray = (target - camera) / np.linalg.norm(target - camera)
    placement = place_sign(grid, camera, ray, GeometryConfig())
    assert placement is not None
    assert math.hypot(placement.x - 4.0, placement.y - 4.0) < 0.1
    assert placement.z == pytest.approx(1.5, abs=0.08)
    assert placement.yaw == pytest.approx(-math.pi / 2, abs=0.05)
    # Approach pose: 1 m in front of the wall, facing it.
    assert placement.approach_y == pytest.approx(placement.y - 1.0, abs=0.06)
    assert placement.approach_yaw == pytest.approx(math.pi / 2, abs=0.05)


def test_place_sign_rejects_floor_and_ceiling_hits_and_open_space():
    grid = corridor()
    camera = np.array([5.0, 2.0, 0.55])
    assert place_sign(grid, camera, np.array([0.0, 0.2, -0.98]), GeometryConfig()) is None  # into the floor
    assert place_sign(grid, camera, np.array([0.0, 0.5, 0.866]), GeometryConfig()) is None  # 4 m up the wall
    assert place_sign(grid, camera, np.array([0.0, 0.0, 1.0]), GeometryConfig()) is None  # straight up


def test_camera_model_ray_and_quaternion():
    camera = CameraModel(fx=1000.0, fy=1000.0, cx=640.0, cy=480.0)
    assert camera.ray(640.0, 480.0) == pytest.approx([0.0, 0.0, 1.0])
    ray = camera.ray(1640.0, 480.0)
    assert math.atan2(ray[0], ray[2]) == pytest.approx(math.pi / 4)
    distorted = CameraModel(1000.0, 1000.0, 640.0, 480.0, (0.1, 0.0, 0.0, 0.0, 0.0))
    assert distorted.ray(640.0, 480.0) == pytest.approx([0.0, 0.0, 1.0])
    assert abs(distorted.ray(1640.0, 480.0)[0]) < abs(ray[0])  # barrel-corrected
    assert quaternion_to_matrix(0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)) @ np.array([1, 0, 0]) == \
        pytest.approx([0, 1, 0])
    with pytest.raises(ValueError):
        quaternion_to_matrix(0, 0, 0, 0)


def sighting(x, y, room='5.2C', lines=('Hochschule für Technik FHNW',), confidence=0.9, yaw=-math.pi / 2):
    return Sighting(room, tuple(lines), x, y, 1.5, yaw, x, y - 1.0, math.pi / 2, confidence)


def test_fusion_merges_nearby_sightings_and_votes_texts():
    signs = DoorSignMap(FusionConfig())
    signs.add(sighting(4.00, 3.95))
    signs.add(sighting(4.10, 3.97, room='5.2G', confidence=0.6))  # a misreading of the same sign
    signs.add(sighting(3.95, 3.93, lines=('Hochschule für Technik FHNW', 'Institut für 4D-Technologien')))
    signs.add(sighting(7.00, 3.95, room='5.2D'))                    # the next door
    assert len(signs.signs) == 2
    first = signs.signs[0]
    assert first.sightings == 3 and first.room_number == '5.2C'
    assert first.x == pytest.approx(4.0, abs=0.06)
    assert first.yaw == pytest.approx(-math.pi / 2)
    # The institute line was read once in three sightings: below the 50 % support, not yet a label.
    assert first.name_lines(0.5) == ['Hochschule für Technik FHNW']
    labels = signs.labels()
    assert [(l.kind, l.text) for l in labels] == [(KIND_ROOM_NUMBER, '5.2C'), (KIND_NAME_LINE, 'Hochschule für Technik FHNW')]
    assert len({l.id for l in labels}) == 2 and all(l.id > 0 for l in labels)
    # The second door was seen once: not confirmed.
    assert all(l.text != '5.2D' for l in labels)
    signs.add(sighting(7.05, 3.95, room='5.2D'))
    assert any(l.text == '5.2D' for l in signs.labels())


def test_label_ids_stay_stable_as_sightings_arrive():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    signs.add(sighting(4.0, 3.95))
    before = {(l.text, round(l.x)): l.id for l in signs.labels()}
    signs.add(sighting(7.0, 3.95, room='5.2D'))
    signs.add(sighting(4.02, 3.95))
    after = {(l.text, round(l.x)): l.id for l in signs.labels()}
    assert len(after) == 4
    assert all(after[text] == before[text] for text in before)


def test_store_round_trip_is_atomic_and_rejects_corrupt_files(tmp_path):
    path = str(tmp_path / 'maps' / 'door_signs.json')
    signs = DoorSignMap(FusionConfig())
    signs.add(sighting(4.0, 3.95))
    signs.add(sighting(4.0, 3.96, lines=('Hochschule für Technik FHNW', 'Büro Weiß')))
    label_store.save(signs, path)
    assert [p.name for p in (tmp_path / 'maps').iterdir()] == ['door_signs.json']  # no temp file left
    restored = label_store.load(path, FusionConfig())
    assert restored.labels() == signs.labels()
    assert 'Büro Weiß' in open(path, encoding='utf-8').read()  # UTF-8, not escaped
    restored.add(sighting(8.0, 3.95, room='5.2E'))
    assert restored.signs[-1].id == 2  # ids continue after the stored ones
    assert label_store.load(str(tmp_path / 'missing.json'), FusionConfig()) is None
    with open(path, 'w') as stream:
        stream.write('{"version": 1, "signs": [{"id": 1}')
    with pytest.raises(ValueError):
        label_store.load(path, FusionConfig())
    assert (tmp_path / 'maps' / 'door_signs.json.corrupt').exists()
    with open(path, 'w') as stream:
        json.dump({'version': 1, 'signs': [dict(signs.to_dict()['signs'][0], x=float('nan'))]}, stream)
    with pytest.raises(ValueError):
        label_store.load(path, FusionConfig())


def test_group_texts_assigns_lines_to_the_nearest_room_number():
    texts = [(KIND_ROOM_NUMBER, '5.2C', (100, 100, 300, 180), 1.0),
             (KIND_NAME_LINE, 'Institut für 4D-Technologien', (100, 260, 500, 290), 0.8),
             (KIND_NAME_LINE, 'Hochschule für Technik FHNW', (100, 210, 500, 240), 0.9),
             (KIND_ROOM_NUMBER, '5.2D', (900, 100, 1100, 180), 1.0),
             (KIND_NAME_LINE, 'Sekretariat', (900, 210, 1100, 240), 0.7)]
    groups = group_texts(texts)
    assert [(g[0], g[1]) for g in groups] == [
        ('5.2C', ['Hochschule für Technik FHNW', 'Institut für 4D-Technologien']), ('5.2D', ['Sekretariat'])]
    assert groups[0][2] == (100, 100, 500, 290)
    only_names = group_texts([(KIND_NAME_LINE, 'Teeküche', (0, 0, 10, 10), 0.5)])
    assert only_names == [('', ['Teeküche'], (0, 0, 10, 10), 0.5)]


def test_find_label_by_room_or_name():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    signs.add(sighting(4.0, 3.95, lines=('Institut für 4D-Technologien',)))
    labels = signs.labels()
    assert find_label(labels, '5.2c').text == '5.2C'
    assert find_label(labels, '  institut für  4D-Technologien').kind == KIND_NAME_LINE
    assert find_label(labels, 'Institut fur 4D-Technologien') is not None  # typed without umlaut
    assert find_label(labels, '5.2H12') is None


def test_sightings_without_name_lines_do_not_vote_against_them_and_fragments_are_dropped():
    signs = DoorSignMap(FusionConfig())
    lines = ('Hochschule für Technik FHNW', 'Institut für 4D-Technologien', 'Prof. Dr. Anna Müller')
    # Read from afar while exploring: only the big room number, five times.
    for i in range(5):
        signs.add(sighting(4.0 + 0.01 * i, 3.95, lines=()))
    # At the viewpoint: the lines twice, once with the last row split into a fragment, and one misreading.
    signs.add(sighting(4.0, 3.95, lines=lines))
    signs.add(sighting(4.0, 3.95, lines=lines[:2] + ('Dr.', 'Anna Müller')))
    signs.add(sighting(4.0, 3.95, lines=lines[:2] + ('Prof. Dr. Anna Mller',)))
    sign = signs.signs[0]
    assert sign.sightings == 8 and sign.line_sightings == 3
    # 'Prof. Dr. Anna Müller' is in 1 of 3 line readings (below 50 %), like its fragments: none is kept.
    assert sign.name_lines(0.5) == list(lines[:2])
    signs.add(sighting(4.0, 3.95, lines=lines))
    assert sign.name_lines(0.5) == list(lines)  # 2 of 4; 'Dr.' (1 of 4) would be a fragment anyway
    # The last row read whole and, from a detector split, its fragment too.
    signs.add(sighting(4.0, 3.95, lines=lines + ('Dr.',)))
    signs.add(sighting(4.0, 3.95, lines=lines + ('Dr.',)))
    assert sign.line_counts['Dr.'] == 3 and sign.line_sightings == 6
    assert sign.name_lines(0.5) == list(lines)  # 'Dr.': 3 of 6 readings, but part of a longer kept line
    # Stored and loaded: the count survives; files without it count every sighting (their old rule).
    data = signs.to_dict()
    assert DoorSignMap.from_dict(data, FusionConfig()).signs[0].name_lines(0.5) == list(lines)
    del data['signs'][0]['line_sightings']
    assert DoorSignMap.from_dict(data, FusionConfig()).signs[0].line_sightings == sign.sightings


def test_name_lines_from_far_or_oblique_sightings_do_not_vote_their_room_number_does():
    from dataclasses import replace
    signs = DoorSignMap(FusionConfig(max_line_distance=2.5, max_line_view_angle_deg=30.0))
    lines = ('Hochschule für Technik FHNW', 'Institut für 4D-Technologien', 'Dr. Käthi Bösch')
    # Passed four times while exploring, 3-4 m away or 40-60 deg off: the lines come out as words or garbage.
    for distance, angle in ((3.5, 0.2), (3.0, 0.7), (2.0, 0.8), (4.0, 1.0)):
        signs.add(replace(sighting(4.0, 3.95, lines=('Dr.', 'Käthi Bōsch', 'nzbt firméée')),
                          view_distance=distance, view_angle=-angle))
    sign = signs.signs[0]
    assert sign.sightings == 4 and sign.line_sightings == 0 and sign.room_number == '5.2C'
    assert sign.name_lines(0.5) == []
    # Read twice from the viewpoint, 1.6 m and 10 deg off: both readings count, the afar ones do not outvote them.
    for _ in range(2):
        signs.add(replace(sighting(4.0, 3.95, lines=lines), view_distance=1.6, view_angle=math.radians(10.0)))
    assert sign.line_sightings == 2 and sign.name_lines(0.5) == list(lines)


def test_view_angle_is_measured_from_the_sign_normal():
    from iana_text_recognition.door_sign_geometry import view_angle
    grid = corridor()
    camera = np.array([3.0, 2.0, 0.55])
    ray = (np.array([4.0, 4.0, 1.5]) - camera) / np.linalg.norm(np.array([4.0, 4.0, 1.5]) - camera)
    placement = place_sign(grid, camera, ray, GeometryConfig())
    # The sign faces -y; the camera is 1 m to the side and 2 m out: atan(1/2) = 26.6 deg off the normal.
    assert math.degrees(view_angle(placement, 3.0, 2.0)) == pytest.approx(26.6, abs=2.0)
    assert view_angle(placement, placement.x, 2.0) == pytest.approx(0.0, abs=0.03)


def test_name_lines_settle_after_enough_good_views_read_them_alike():
    from dataclasses import replace
    signs = DoorSignMap(FusionConfig(settled_line_reads=2))
    lines = ('Hochschule für Technik FHNW', 'Institut für Mobile und Verteilte Systeme', 'Sekretariat')

    def near(read):
        return replace(sighting(4.0, 3.95, room='5.2A', lines=read), view_distance=1.5, view_angle=0.1)

    # Passed at a slant three times: confirmed and labelled by its room number, but no line: not settled.
    for _ in range(3):
        signs.add(replace(sighting(4.0, 3.95, room='5.2A', lines=('Sekret',)), view_distance=3.5, view_angle=0.9))
    sign = signs.signs[0]
    assert signs.is_settled(sign) is False and signs.is_complete(sign) is False
    # One good view that read the last row only (run 4's 5.2A): complete, so the other jamb's viewpoint goes,
    # but one read is not settled.
    signs.add(near(('Sekretariat',)))
    assert sign.name_lines(0.5) == ['Sekretariat'] and signs.is_complete(sign) and not signs.is_settled(sign)
    # A second good view reads all three: every line is kept (2 line readings, 50 %), but two were read once.
    signs.add(near(lines))
    assert sign.name_lines(0.5) == list(lines) and not signs.is_settled(sign)
    # A third read alike settles them.
    signs.add(near(lines))
    assert signs.is_settled(sign)
    assert sign.lines_settled(0.5, 3) is False  # 'Hochschule...' read twice only
    # A room number alone never settles a sign; nor does a single sighting with settled_line_reads 1.
    one = DoorSignMap(FusionConfig(settled_line_reads=1))
    one.add(near(lines))
    assert not one.is_settled(one.signs[0])  # min_sightings 2
    one.add(near(lines))
    assert one.is_settled(one.signs[0])


def room_behind_a_door():
    """Corridor wall y = 4 with a far wall y = 8 behind it; a door gap x in [5.0, 6.0) in the near wall."""
    resolution = 0.05
    data = np.zeros((220, 260), np.int8)
    grid = GridMap(data, resolution, -1.0, -1.0)
    for x in np.arange(-1.0, 11.0, resolution / 2):
        for y in (4.0, 8.0):
            if y == 4.0 and 5.0 <= x < 6.0:
                continue
            col, row = grid.to_cell(x, y)
            data[row, col] = 100
    return grid


def _ray(camera, target):
    target = np.asarray(target, float)
    return (target - camera) / np.linalg.norm(target - camera)


def test_text_cut_by_a_door_jamb_is_not_placed_on_the_near_wall():
    # Full-stack run 6: from inside a room the camera saw the far wall's sign through the door, cut by the jamb;
    # the centre ray met the jamb (near wall), one edge ray went through the gap to the far wall 4 m behind.
    grid = room_behind_a_door()
    camera = np.array([4.6, 1.0, 0.55])
    centre = _ray(camera, (4.98, 4.0, 1.4))             # just at the jamb
    left, right = _ray(camera, (4.93, 4.0, 1.4)), _ray(camera, (5.03, 4.0, 1.4))  # right edge: through the gap
    assert place_sign(grid, camera, centre, GeometryConfig()) is not None  # without the edges: the wrong place
    assert place_sign(grid, camera, centre, GeometryConfig(), [left, right]) is None
    # A whole plate on the near wall, seen at a slant: both edges meet the same wall.
    centre = _ray(camera, (3.5, 4.0, 1.4))
    left, right = _ray(camera, (3.4, 4.0, 1.4)), _ray(camera, (3.6, 4.0, 1.4))
    placement = place_sign(grid, camera, centre, GeometryConfig(), [left, right])
    assert placement is not None and math.hypot(placement.x - 3.5, placement.y - 4.0) < 0.1
    # A sign on the far wall seen whole through the gap: its edges meet the far wall too.
    camera = np.array([5.5, 3.5, 0.55])
    centre = _ray(camera, (5.5, 8.0, 1.4))
    left, right = _ray(camera, (5.4, 8.0, 1.4)), _ray(camera, (5.6, 8.0, 1.4))
    placement = place_sign(grid, camera, centre, GeometryConfig(), [left, right])
    assert placement is not None and math.hypot(placement.x - 5.5, placement.y - 8.0) < 0.1


def test_lines_read_twice_are_kept_though_views_that_lost_rows_outnumber_them():
    # Sign 8 (5.2H13) of full-stack run 6, its sightings within the view limits in order (bag full_run6.bag,
    # 759-1176 s sim): two with fragments, two whole, three with the name alone, one with a misread name.
    sightings = [('', ('Ho', 'Ins')), ('', ('Institut', 'Daniel')),
                 ('5.2H13', ('Hochschule für Technik FHNW', 'Institut für 4D-Technologien', 'Daniel Weiß')),
                 ('5.2H13', ('Daniel Weiß',)), ('5.2H13', ('Daniel Weiß',)),
                 ('5.2H13', ('Hochschule für Technik FHNW', 'Institut für 4D-Technologien', 'Daniel Weiß')),
                 ('5.2H13', ()), ('5.2H13', ('Institut für 4D-Technologien', 'Danie Weiß'))]
    whole = ['Hochschule für Technik FHNW', 'Institut für 4D-Technologien', 'Daniel Weiß']
    share_only = DoorSignMap(FusionConfig(min_line_reads=0, variant_similarity=1.0))
    signs = DoorSignMap(FusionConfig())
    for k, (room, lines) in enumerate(sightings):
        for target in (share_only, signs):
            target.add(Sighting(room, lines, 15.05, 1.2, 1.4, -math.pi / 2, 15.05, 0.2, math.pi / 2, 1.0,
                                760.0 + k, 0.0, 1.6, 0.1))
    assert share_only.lines_of(share_only.signs[0]) == ['Daniel Weiß']  # the run's label: 1 of 3
    assert signs.lines_of(signs.signs[0]) == whole
    assert signs.is_settled(signs.signs[0])
    assert [l.text for l in signs.labels()] == ['5.2H13'] + whole


def test_of_two_readings_of_one_line_the_more_frequent_stays():
    signs = DoorSignMap(FusionConfig())
    for lines in (('Hausdienst', 'Kuche'), ('Hausdienst', 'Küche'), ('Hausdienst', 'Küche')):
        signs.add(Sighting('5.2H15', lines, 25.0, 1.2, 1.4, -math.pi / 2, 25.0, 0.2, math.pi / 2, 1.0, 0.0, 0.0, 1.5,
                           0.0))
    assert signs.lines_of(signs.signs[0]) == ['Hausdienst', 'Küche']
    # Different lines that merely share words are both kept.
    signs.add(Sighting('5.2H15', ('Hausdienst', 'Küche', 'Hausdienst Nord'), 25.0, 1.2, 1.4, -math.pi / 2, 25.0, 0.2,
                       math.pi / 2, 1.0, 0.0, 0.0, 1.5, 0.0))
    signs.add(Sighting('5.2H15', ('Hausdienst Nord',), 25.0, 1.2, 1.4, -math.pi / 2, 25.0, 0.2, math.pi / 2, 1.0, 0.0,
                       0.0, 1.5, 0.0))
    assert 'Küche' in signs.lines_of(signs.signs[0])


def test_a_room_number_read_once_is_no_label():
    # Run 6's sign 4 read `5.2I` and `5.2A` twice each, its other sighting only a fragment: one reading of a
    # number, as in run 5's `5.2I4` beside 5.2H14, must not name a sign.
    signs = DoorSignMap(FusionConfig())
    signs.add(sighting(4.0, 3.95, room='5.2I4', lines=()))
    signs.add(sighting(4.02, 3.95, room='', lines=('Hochschule für Technik FHNW',)))
    sign = signs.signs[0]
    assert sign in signs.confirmed() and sign.room_number == ''
    assert [l.kind for l in signs.labels()] == [KIND_NAME_LINE] and not signs.is_complete(sign)
    signs.add(sighting(4.01, 3.95, room='5.2H14', lines=()))
    assert sign.room_number == ''                              # each number read once
    signs.add(sighting(4.00, 3.95, room='5.2H14', lines=('Hochschule für Technik FHNW',)))
    assert sign.room_number == '5.2H14' and signs.is_complete(sign)
    # Stored and loaded: the counts come back; a file without them (before) trusts its votes.
    data = signs.to_dict()
    assert DoorSignMap.from_dict(data, FusionConfig()).signs[0].room_number == '5.2H14'
    del data['signs'][0]['room_counts']
    data['signs'][0]['room_votes'] = {'5.2H14': 1.8, '5.2I4': 0.9}
    assert DoorSignMap.from_dict(data, FusionConfig()).signs[0].room_number == '5.2H14'
    data['signs'][0]['room_votes'] = {'5.2I4': 0.9}
    assert DoorSignMap.from_dict(data, FusionConfig()).signs[0].room_number == ''


def test_edge_pixels_are_the_room_numbers_own_edges():
    texts = [(KIND_ROOM_NUMBER, '5.2C', (100, 100, 300, 180), 1.0),
             (KIND_NAME_LINE, 'Institut für 4D-Technologien', (90, 260, 700, 290), 0.8)]
    room, _, box, _ = group_texts(texts)[0]
    assert edge_pixels(texts, room, box) == ((100, 140.0), (300, 140.0))
    assert edge_pixels(texts, '', (10, 20, 50, 40)) == ((10, 30.0), (50, 30.0))  # names only: the group's box


def test_two_signs_moved_together_by_a_correction_become_one():
    # Run 7: 5.2H13 was started twice (sightings before and after a loop closure 0.7 m apart); corrections then
    # moved both onto the sign, and two labels 5.2H13 hung 5.5 cm apart.
    signs = DoorSignMap(FusionConfig())
    lines = ('Hochschule für Technik FHNW', 'Daniel Weiß')
    for _ in range(2):
        signs.add(sighting(15.05, 1.2, room='5.2H13', lines=lines))
    for _ in range(3):
        signs.add(sighting(15.80, 1.2, room='5.2H13', lines=lines))
    assert len(signs.signs) == 2
    older, newer = signs.signs
    newer.travel = 20.0
    older.travel = 2.0
    moved = signs.correct(Correction(-0.7, 0.0, 0.0, 10.0, 20.0))  # the newer one moves onto the older
    assert len(signs.signs) == 1 and moved == [older] and older.sightings == 5
    assert older.x == pytest.approx(15.05 * 0.4 + 15.10 * 0.6, abs=1e-6)
    assert older.room_counts == {'5.2H13': 5} and older.line_counts[lines[1]] == 5
    assert [l.text for l in signs.labels()] == ['5.2H13', *lines]
    # Signs farther apart than the association radius stay two.
    signs.add(sighting(16.0, 1.2, room='5.2H14'))
    assert len(signs.signs) == 2


def _imvs_office_truth():
    """imvs_office's true grid in world coordinates and its world (iana_sim, a test dependency)."""
    ground_truth = pytest.importorskip('iana_sim.ground_truth')
    world_loader = pytest.importorskip('iana_sim.world_loader')
    world = world_loader.load_world('imvs_office')
    truth = ground_truth.rasterize_world(world)
    sx, sy, _ = world.start
    return GridMap(truth.data, truth.resolution, truth.origin[0] + sx, truth.origin[1] + sy), world


def _camera(x, y, yaw):
    """The zoom camera's optical centre for base_footprint at (x, y, yaw): 0.10 m ahead, 0.55 m up (URDF)."""
    return np.array([x + 0.10 * math.cos(yaw), y + 0.10 * math.sin(yaw), 0.55])


def test_a_ray_that_meets_the_printer_instead_of_the_wall_is_not_placed():
    # Full-stack run 7: 5.2H12's plate (x 12.15, 1.40 m up the north corridor wall) seen from the south-east over
    # the printer (x 12.6-13.4, y 7.85-8.45, 1.0 m high, 5 cm in front of the wall): the floor ray met the printer
    # and four sightings made a sign in mid-corridor, 1.2 m from the plate; GoToLabel(5.2H12) drove there.
    # Robot poses of the run (true pose at the readings at 1243 s and 2311.5 s, world frame).
    grid, world = _imvs_office_truth()
    sign = next(s for s in world.door_signs if s.room == '5.2H12')
    plate = (sign.x, sign.y, sign.height)
    for x, y, yaw in ((14.01, 6.90, 2.83), (14.07, 6.38, 2.39)):
        camera = _camera(x, y, yaw)
        ray = _ray(camera, plate)
        without = place_sign(grid, camera, ray, GeometryConfig(min_wall_span=0.0))
        assert without is not None and math.hypot(without.x - sign.x, without.y - sign.y) > 0.5  # on the printer
        assert place_sign(grid, camera, ray, GeometryConfig()) is None
    # The same printer in a SLAM-like map (only the faces the lidar hit are walls; its inside and the wall behind it
    # unknown): still no wall, and 5.2H12 seen from in front of it still hangs on the wall.
    slam = grid.data.copy()
    c0, r0 = grid.to_cell(12.62, 7.87)
    c1, r1 = grid.to_cell(13.38, 8.55)
    slam[r0 + 1:r1 + 1, c0 + 1:c1] = -1
    slam_grid = GridMap(slam, grid.resolution, grid.origin_x, grid.origin_y)
    camera = _camera(14.07, 6.38, 2.39)
    assert place_sign(slam_grid, camera, _ray(camera, plate), GeometryConfig()) is None
    camera = _camera(sign.x, sign.y - 1.5, math.pi / 2)
    placement = place_sign(slam_grid, camera, _ray(camera, plate), GeometryConfig())
    assert placement is not None and math.hypot(placement.x - sign.x, placement.y - sign.y) < 0.1


def test_every_imvs_office_sign_hangs_on_a_long_enough_wall():
    # The wall check must not cost a true sign: each plate seen head-on and 25 deg off from 1.5 m is placed.
    grid, world = _imvs_office_truth()
    for sign in world.door_signs:
        plate = (sign.x, sign.y, sign.height)
        for off in (-0.44, 0.0, 0.44):
            angle = sign.yaw + off
            x, y = sign.x + 1.5 * math.cos(angle), sign.y + 1.5 * math.sin(angle)
            camera = _camera(x, y, math.atan2(sign.y - y, sign.x - x))
            placement = place_sign(grid, camera, _ray(camera, plate), GeometryConfig())
            assert placement is not None, (sign.room, off)
            assert math.hypot(placement.x - sign.x, placement.y - sign.y) < 0.1, (sign.room, off)


def test_wall_span_bridges_unknown_and_one_missing_cell_but_not_a_door():
    grid = corridor()          # wall y = 4 from x -1 to 11
    config = GeometryConfig()
    assert wall_span(grid, 5.0, 3.97, -math.pi / 2, config) >= config.min_wall_span
    data = grid.data.copy()
    col, row = grid.to_cell(5.3, 4.0)
    data[row, col] = 0                        # one cell missing: bridged
    data[:, grid.to_cell(4.0, 0)[0]:grid.to_cell(4.4, 0)[0]] = -1   # 0.4 m never seen: bridged
    holed = GridMap(data, grid.resolution, grid.origin_x, grid.origin_y)
    assert wall_span(holed, 5.0, 3.97, -math.pi / 2, config) >= config.min_wall_span
    # Doors (seen free) 0.6 m to the left and 0.5 m to the right of the hit: a 1.1 m piece of wall.
    data = grid.data.copy()
    data[:, grid.to_cell(3.4, 0)[0]:grid.to_cell(4.4, 0)[0]] = 0
    data[:, grid.to_cell(5.5, 0)[0]:grid.to_cell(6.5, 0)[0]] = 0
    short = GridMap(data, grid.resolution, grid.origin_x, grid.origin_y)
    assert wall_span(short, 5.0, 3.97, -math.pi / 2, config) == pytest.approx(1.1, abs=0.06)
    camera = np.array([5.0, 2.0, 0.55])
    ray = _ray(camera, (5.0, 4.0, 1.4))
    assert place_sign(short, camera, ray, config) is None
    assert place_sign(short, camera, ray, GeometryConfig(min_wall_span=1.0)) is not None


def test_a_room_number_at_the_image_edge_is_cut_maybe_and_not_placed():
    # Full-stack run 7: `5.2H` read twice with its box ending at the 1280 px frame's right edge (u 1255-1280 and
    # 1223-1280): 5.2H12's plate, cut by the frame. Name lines elsewhere do not matter; the room number's box does.
    cut = [(KIND_ROOM_NUMBER, '5.2H', (1223, 424, 1280, 526), 0.95),
           (KIND_NAME_LINE, 'Hochschule für Technik FHNW', (1000, 540, 1200, 560), 0.9)]
    assert cut_by_image_edge(cut, '5.2H', (1000, 424, 1280, 560), 1280, 4)
    left = [(KIND_ROOM_NUMBER, '5.2C', (2, 300, 90, 340), 0.95)]
    assert cut_by_image_edge(left, '5.2C', (2, 300, 90, 340), 1280, 4)
    whole = [(KIND_ROOM_NUMBER, '5.2H12', (848, 526, 974, 573), 0.99),
             (KIND_NAME_LINE, 'Prof. Dr. Anna Müller', (840, 590, 1279, 610), 0.9)]  # a line running out: kept
    assert not cut_by_image_edge(whole, '5.2H12', (840, 526, 1279, 610), 1280, 4)
    assert not cut_by_image_edge(cut, '5.2H', (1000, 424, 1280, 560), 0, 4)  # width unknown
    # Name lines only: the group's box counts.
    lines = [(KIND_NAME_LINE, 'Küche', (1270, 500, 1279, 520), 0.9)]
    assert cut_by_image_edge(lines, '', (1270, 500, 1279, 520), 1280, 4)
