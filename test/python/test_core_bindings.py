import math
import os

import pytest

from leader_follower import _core

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURES = os.path.join(ROOT, 'test', 'fixtures', 'maps')


def test_small_house_loads_with_start_cells_free():
    grid = _core.load_occupancy_map(os.path.join(ROOT, 'maps', 'small_house.yaml'))
    assert (grid.width, grid.height) == (500, 500)
    assert grid.resolution == pytest.approx(0.05)
    data = grid.data
    assert data.shape == (500, 500)
    for x, y in ((5.0, 1.0), (4.0, 1.0)):
        cx, cy = grid.world_to_cell(x, y)
        assert data[cy, cx] == 0


def test_tiny_map_matches_map_server_semantics():
    grid = _core.load_occupancy_map(os.path.join(FIXTURES, 'tiny.yaml'))
    assert grid.data[2].tolist() == [100, 0, -1, 0]
    assert grid.data[0].tolist() == [100, 100, 0, -1]
    assert grid.world_to_cell(-5.0, 0.0) is None


def test_bad_map_raises_config_error_with_file_and_key():
    with pytest.raises(_core.ConfigError, match=r"text_resolution.yaml: resolution = 'fine'"):
        _core.load_occupancy_map(os.path.join(FIXTURES, 'text_resolution.yaml'))


def test_angles():
    assert _core.normalize_angle(3 * math.pi) == pytest.approx(math.pi)
    assert _core.yaw_from_quaternion(0, 0, math.sin(0.3), math.cos(0.3)) == pytest.approx(0.6)


def test_the_robot_model_is_the_turtlebot3_waffle():
    """The one definition of the robot (world/waffle.hpp) holds the graph contract's facts."""
    from leader_follower._core import waffle
    corners = {tuple(round(c, 9) for c in corner) for corner in waffle.footprint}
    assert corners == {(-0.205, -0.145), (-0.205, 0.145), (0.077, 0.145), (0.077, -0.145)}
    assert waffle.wheel_separation == pytest.approx(0.287)
    assert 2 * waffle.wheel_radius == pytest.approx(0.066)
    assert (waffle.max_linear_speed, waffle.max_angular_speed) == pytest.approx((0.26, 1.82))
    assert waffle.camera_hfov == pytest.approx(1.3439)
    assert (waffle.camera_width, waffle.camera_height) == (640, 480)
    assert waffle.camera_rate == pytest.approx(30.0)
