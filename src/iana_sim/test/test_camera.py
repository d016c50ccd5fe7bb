import math
import os

import cv2
import numpy as np
import pytest

from iana_sim.camera_model import CameraModel, project, world_to_optical
from iana_sim.camera_renderer import CameraRenderer
from iana_sim.camera_rig import default_wide_camera, default_zoom_camera, wide_camera_pose, zoom_camera_pose
from iana_sim.textures import FACE_HEIGHT_M
from iana_sim.world_loader import load_world, parse_world
from iana_sim.world_state import WorldState

FACES_ROOT = '/work/shared/datasets/faces'
GUL = os.path.join(FACES_ROOT, 'lfw/images/Abdullah_Gul')
needs_faces = pytest.mark.skipif(not os.path.isdir(GUL), reason='shared face photos not on this machine')


def test_wide_model_has_thesis_field_of_view():
    model = default_wide_camera().spec('wide_camera').model
    assert (model.width, model.height) == (1280, 720)
    rays = model.pixel_rays()
    left, right = rays[360, 0], rays[360, -1]
    top, bottom = rays[0, 640], rays[-1, 640]
    hfov = math.acos(np.clip(np.dot(left, right), -1, 1))
    vfov = math.acos(np.clip(np.dot(top, bottom), -1, 1))
    assert math.degrees(hfov) == pytest.approx(110.0, abs=0.2)
    assert math.degrees(vfov) == pytest.approx(54.0, abs=0.2)


def test_projection_inverts_pixel_rays():
    for config in (default_wide_camera(), default_zoom_camera()):
        model = config.spec('c').model
        rays = model.pixel_rays()
        pick = rays[::97, ::89].reshape(-1, 3)
        uv = project(model, pick)
        vs, us = np.meshgrid(np.arange(0, model.height, 97), np.arange(0, model.width, 89), indexing='ij')
        assert np.allclose(uv[:, 0], us.ravel() + 0.5, atol=1e-6)
        assert np.allclose(uv[:, 1], vs.ravel() + 0.5, atol=1e-6)


def test_camera_info_fields():
    d, k, r, p = CameraModel.from_fov(100, 50, 1.0, 0.5, 'equidistant').camera_info_fields()
    assert len(d) == 4 and k[2] == 50 and k[5] == 25 and p[10] == 1.0


def _person_world(extra_walls=''):
    return parse_world("""
start: [0.0, 0.0, 0.0]
walls:
  - points: [[-2, -4], [8, -4], [8, 4], [-2, 4]]
    closed: true
%s
people:
  - name: Abdullah Gul
    faces: %s
    path:
      - {x: 4.0, y: 0.0, pause: 100.0, yaw: 3.1416}
""" % (extra_walls, GUL))


def _wide_image(world, robot_x, pan=0.0, tilt=-0.35, seed=0, robot_y=0.0):
    state = WorldState(world)
    state.set_time(1.0)
    renderer = CameraRenderer(state, default_wide_camera().spec('wide_camera'), FACES_ROOT,
                              np.random.default_rng(seed))
    pose = wide_camera_pose(robot_x, robot_y, 0.0, pan, tilt)
    return renderer.render(*pose, 1.0), renderer, pose


def _faces(image):
    import dlib
    detector = dlib.get_frontal_face_detector()
    return list(detector(cv2.cvtColor(image, cv2.COLOR_BGR2RGB), 1))


@needs_faces
def test_dlib_finds_rendered_face_where_the_head_is():
    world = _person_world()
    image, renderer, pose = _wide_image(world, robot_x=2.0)
    assert not renderer.warnings
    faces = _faces(image)
    assert len(faces) == 1
    head = np.array([[4.0, 0.0, 1.70 - FACE_HEIGHT_M / 2]])
    u, v = project(renderer.spec.model, world_to_optical(head, *pose))[0]
    box = faces[0]
    assert box.left() < u < box.right() and box.top() - 10 < v < box.bottom() + 10


@needs_faces
def test_face_size_scales_with_distance():
    world = _person_world()
    near = _faces(_wide_image(world, robot_x=2.5, tilt=-0.3)[0])
    far = _faces(_wide_image(world, robot_x=1.0, tilt=-0.2)[0])
    assert len(near) == 1 and len(far) == 1
    ratio = near[0].width() / far[0].width()
    assert ratio == pytest.approx(3.0 / 1.5, rel=0.3)


@needs_faces
def test_wall_occludes_the_face():
    world = _person_world('  - points: [[3.0, -1.0], [3.0, 1.0]]')
    image, _, _ = _wide_image(world, robot_x=1.5)
    assert _faces(image) == []


@needs_faces
def test_panning_moves_the_face_across_the_image():
    world = _person_world()
    straight = _faces(_wide_image(world, robot_x=2.0)[0])[0]
    panned = _faces(_wide_image(world, robot_x=2.0, pan=0.4)[0])[0]   # head turns left: face moves right
    assert panned.center().x - straight.center().x > 100


def test_same_seed_same_image():
    world = load_world('test_room_window_obstacles')
    a = _wide_image(world, robot_x=1.0, robot_y=1.2, seed=5)[0]
    b = _wide_image(world, robot_x=1.0, robot_y=1.2, seed=5)[0]
    c = _wide_image(world, robot_x=1.0, robot_y=1.2, seed=6)[0]
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def _read_room_number(world, sign_index, distance, angle=0.0):
    """Zoom-camera image from `distance` m in front of a sign (`angle` rad off its normal, camera turned to
    it), the room panel cropped with the known geometry, binarised (Otsu) and read by Tesseract as one line."""
    import pytesseract
    sign = world.door_signs[sign_index]
    state = WorldState(world)
    renderer = CameraRenderer(state, default_zoom_camera().spec('zoom_camera'), FACES_ROOT,
                              np.random.default_rng(1))
    nx, ny = math.cos(sign.yaw), math.sin(sign.yaw)
    view = sign.yaw + angle
    # The zoom camera stands `distance` from the plate, facing it; it is 0.10 m ahead of the robot's centre.
    cx, cy = sign.x + math.cos(view) * distance, sign.y + math.sin(view) * distance
    pose = zoom_camera_pose(cx + 0.10 * math.cos(view), cy + 0.10 * math.sin(view), view + math.pi)
    image = renderer.render(*pose, 0.0)
    right = np.array([-ny, nx])
    hw, top = sign.width / 2, sign.height + sign.plate_height / 2
    panel_bottom = top - 0.42 * sign.plate_height
    corners = np.array([[sign.x - right[0] * hw, sign.y - right[1] * hw, top],
                        [sign.x + right[0] * hw, sign.y + right[1] * hw, top],
                        [sign.x + right[0] * hw, sign.y + right[1] * hw, panel_bottom],
                        [sign.x - right[0] * hw, sign.y - right[1] * hw, panel_bottom]])
    uv = project(renderer.spec.model, world_to_optical(corners, *pose)).astype(np.float32)
    assert np.all((uv >= 0) & (uv < [image.shape[1], image.shape[0]])), 'sign not in view'
    # Rectify the room panel as a door-sign reader would (the panel is 0.30 m x 0.084 m).
    width, height = 300, int(300 * 0.42 * sign.plate_height / sign.width)
    target = np.array([[0, 0], [width, 0], [width, height], [0, height]], np.float32)
    panel = cv2.warpPerspective(image, cv2.getPerspectiveTransform(uv, target), (width, height))
    grey = cv2.cvtColor(panel, cv2.COLOR_BGR2GRAY)
    _, binary = cv2.threshold(grey, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    text = pytesseract.image_to_string(binary, lang='deu',
                                       config='--psm 7 -c tessedit_char_whitelist=0123456789.ABCDEFGHIJKLMNOPQRSTUVWXYZ')
    return text.strip(), image


@pytest.mark.parametrize('room', ['5.2C', '5.2H12'])
def test_tesseract_reads_room_number_at_1_5_m(room):
    world = load_world('imvs_office')
    index = [s.room for s in world.door_signs].index(room)
    text, _ = _read_room_number(world, index, 1.5)
    assert text == room


def test_room_number_readable_in_perspective():
    world = load_world('imvs_office')
    index = [s.room for s in world.door_signs].index('5.2C')
    text, image = _read_room_number(world, index, 1.5, angle=math.radians(25))
    assert text == '5.2C'


def test_name_lines_are_readable_at_1_5_m():
    import pytesseract
    world = load_world('imvs_office')
    index = [s.room for s in world.door_signs].index('5.2C')
    _, image = _read_room_number(world, index, 1.5)
    text = pytesseract.image_to_string(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY), lang='deu', config='--psm 11')
    assert 'Hochschule für Technik FHNW' in text
    assert 'Institut für 4D-Technologien' in text


def test_sign_from_behind_is_not_drawn():
    import copy
    world = load_world('imvs_office')
    bare = copy.copy(world)
    bare.door_signs = []
    sign = world.door_signs[0]
    pose = zoom_camera_pose(sign.x, sign.y - 1.6, math.pi / 2)   # in room 5.2A, facing the back of the plate's wall
    images = []
    for w in (world, bare):
        renderer = CameraRenderer(WorldState(w), default_zoom_camera().spec('zoom_camera'), FACES_ROOT,
                                  np.random.default_rng(1))
        images.append(renderer.render(*pose, 0.0))
    assert np.array_equal(images[0], images[1])
    # Seen from the corridor, the same plate changes the image.
    front = zoom_camera_pose(sign.x, sign.y + 1.6, -math.pi / 2)
    images = [CameraRenderer(WorldState(w), default_zoom_camera().spec('zoom_camera'), FACES_ROOT,
                             np.random.default_rng(1)).render(*front, 0.0) for w in (world, bare)]
    assert not np.array_equal(images[0], images[1])


@needs_faces
def test_desk_hides_the_body_but_not_the_face():
    world = _person_world()
    world_desk = parse_world("""
start: [0.0, 0.0, 0.0]
walls:
  - points: [[-2, -4], [8, -4], [8, 4], [-2, 4]]
    closed: true
obstacles:
  - {box: [3.4, 0.0, 0.6, 1.6], height: 0.75}
people:
  - name: Abdullah Gul
    faces: %s
    path:
      - {x: 4.0, y: 0.0, pause: 100.0, yaw: 3.1416}
""" % GUL)
    plain, renderer, pose = _wide_image(world, robot_x=2.0)
    behind, _, _ = _wide_image(world_desk, robot_x=2.0)
    assert len(_faces(behind)) == 1
    # Below the desk top the shirt is gone; above the desk the person is unchanged.
    model = renderer.spec.model
    hip = project(model, world_to_optical(np.array([[4.0, 0.0, 0.5]]), *pose))[0].astype(int)
    chest = project(model, world_to_optical(np.array([[4.0, 0.0, 1.2]]), *pose))[0].astype(int)
    shirt = np.array(world.people[0].shirt_bgr, float)
    assert np.abs(plain[hip[1], hip[0]].astype(float) - shirt).max() < 40
    assert np.abs(behind[hip[1], hip[0]].astype(float) - shirt).max() > 40
    assert np.abs(behind[chest[1], chest[0]].astype(float) - shirt).max() < 40
