"""The renderer and detector through pybind11: render -> detect without a master."""
import math
import os

import numpy as np
import pytest

from leader_follower import _vision
from leader_follower._core import waffle
from leader_follower.marker_layout import course_layout
from leader_follower.transforms import planar_matrix

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURES = os.path.join(ROOT, 'test', 'fixtures', 'vision')


def leader_view(gap, border=0.03):
    """Follower at (-2, 0) facing +x; the leader gap m ahead facing back, front plate on."""
    front = course_layout().front
    camera_x, camera_y, _ = waffle.camera_in_base
    follower = planar_matrix(-2.0, 0.0, 0.0)
    leader = planar_matrix(-2.0 + camera_x + gap - front.x, camera_y, math.pi)
    offset = _vision.upright_plate_offset(front.x, front.y, front.z, front.yaw)
    plates = [_vision.MarkerPlate('leader', offset, border=border)]
    camera_in_map = follower @ _vision.waffle_camera_mount()
    truth = np.linalg.inv(camera_in_map) @ leader @ offset
    return [('follower', follower), ('leader', leader)], plates, camera_in_map, truth


def test_render_then_detect_recovers_the_marker_pose():
    renderer = _vision.Renderer.from_world_file(os.path.join(FIXTURES, 'world.yaml'))
    camera = _vision.PinholeCamera.from_hfov(640, 480)
    detector = _vision.Detector()  # the course marker's dictionary and size
    for gap in (0.6, 1.2, 2.0):
        robots, plates, camera_in_map, truth = leader_view(gap)
        image = renderer.render(robots, plates, camera_in_map, camera, 'follower')
        assert image.shape == (480, 640, 3) and image.dtype == np.uint8
        found = detector.detect(image, camera, gap)
        assert [d.id for d in found] == [0]
        assert np.linalg.norm(found[0].translation - truth[:3, 3]) < 0.02
        assert found[0].corners.shape == (4, 2)
        z_axis = found[0].rotation_matrix[:, 2]
        assert z_axis[2] < -0.99  # out of the marker face, towards the camera


def test_camera_intrinsics_follow_the_field_of_view():
    camera = _vision.PinholeCamera.from_hfov(1280, 960, 1.2)
    assert camera.fx == pytest.approx(640.0 / math.tan(1.2 / 2))
    assert camera.fy == pytest.approx(camera.fx)
    assert (camera.cx, camera.cy) == (639.5, 479.5)


def test_sensor_effects_change_the_image_but_keep_the_marker():
    renderer = _vision.Renderer.from_world_file(os.path.join(FIXTURES, 'world.yaml'))
    camera = _vision.PinholeCamera.from_hfov(640, 480)
    robots, plates, camera_in_map, _ = leader_view(1.0)
    clean = renderer.render(robots, plates, camera_in_map, camera, 'follower')
    renderer.set_effects(read_noise_sd=4.0, blur_sigma=0.7, brightness=0.6)
    noisy = renderer.render(robots, plates, camera_in_map, camera, 'follower')
    assert noisy.mean() < 0.7 * clean.mean()
    assert np.abs(noisy.astype(int) - clean.astype(int)).max() > 20
    assert [d.id for d in _vision.Detector().detect(noisy, camera)] == [0]


def test_bad_appearance_raises_config_error_naming_the_key():
    with pytest.raises(_vision.ConfigError, match=r'appearance.wall_hieght'):
        _vision.Renderer.from_world_file(os.path.join(FIXTURES, 'bad_appearance_key.yaml'))
    with pytest.raises(_vision.ConfigError, match=r'appearance.ceiling = .yes please.'):
        _vision.Renderer(os.path.join(FIXTURES, 'room.yaml'), 'ceiling: yes please')


def test_bad_detector_parameters_raise():
    with pytest.raises(ValueError, match='ignore_fiducials'):
        _vision.Detector(ignore_fiducials='3,x')
    with pytest.raises(ValueError, match='fiducial_len_override'):
        _vision.Detector(fiducial_len_override='3 0.1')
    with pytest.raises(ValueError, match='dictionary 42'):
        _vision.Detector(dictionary=42)
