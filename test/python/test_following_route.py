"""following.route: the leader's way to its goal on a small map, and points along it."""
import math

import numpy as np
import pytest

from leader_follower.following.free_space import FreeSpace
from leader_follower.following.route import RouteField, point_along


def l_corridor():
    """A 5 x 5 m map at 0.05 m/cell: a 1 m wide corridor east along y in [0, 1] to x = 4,
    then north along x in [3, 4] to y = 5; walls elsewhere."""
    cells = np.full((100, 100), 100, dtype=int)
    cells[0:20, 0:80] = 0
    cells[0:100, 60:80] = 0
    return FreeSpace(cells, 0.05, 0.0, 0.0)


def test_the_way_turns_the_corner_and_its_length_is_near_the_straight_segments():
    field = RouteField(l_corridor(), (3.5, 4.5))
    assert field.valid()
    points = field.route(0.5, 0.5)
    assert points[0] == (0.5, 0.5) and math.dist(points[-1], (3.5, 4.5)) < 0.1
    assert all(y < 1.0 for x, y in points if x < 3.0)          # along the corridor, not across
    length = sum(math.dist(a, b) for a, b in zip(points, points[1:]))
    assert length == pytest.approx(3.0 + 4.0, rel=0.1)
    assert field.remaining(0.5, 0.5) == pytest.approx(7.0, rel=0.1)
    assert len(field.route(0.5, 0.5, length=1.0)) < len(points)


def test_a_spot_beside_the_wall_snaps_and_one_without_a_way_has_none():
    field = RouteField(l_corridor(), (3.5, 4.5))
    assert field.route(0.5, 0.05)                             # 0.05 m from the wall
    assert field.route(2.0, 3.0) == [] and math.isinf(field.remaining(2.0, 3.0))
    assert not RouteField(l_corridor(), (1.0, 4.0)).valid()  # a goal in the wall


def test_point_along_interpolates_and_stops_at_the_end():
    points = [(0.0, 0.0), (1.0, 0.0), (1.0, 2.0)]
    assert point_along(points, 0.5) == ((0.5, 0.0), 0.0)
    (x, y), heading = point_along(points, 2.0)
    assert (x, y) == pytest.approx((1.0, 1.0)) and heading == pytest.approx(math.pi / 2)
    assert point_along(points, 9.0)[0] == (1.0, 2.0)
    assert point_along([(1.0, 1.0)], 3.0) == ((1.0, 1.0), None)
