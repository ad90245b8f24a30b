"""viewing: the leader's bearing in the camera and the turn that keeps it in view."""
import math

import pytest

from leader_follower.following import viewing
from leader_follower.goal_geometry import Pose2D


def test_bearing_error_left_positive_and_wrapped():
    me = Pose2D(0.0, 0.0, math.pi - 0.1)
    assert viewing.bearing_error(me, Pose2D(-1.0, -0.2, 0.0)) == pytest.approx(
        math.atan2(-0.2, -1.0) - (math.pi - 0.1) + 2 * math.pi)
    assert viewing.bearing_error(Pose2D(0, 0, 0), Pose2D(1, 1, 0)) == pytest.approx(math.pi / 4)


def test_turn_rate_proportional_bounded_and_never_stalling():
    assert viewing.turn_rate(0.4, 1.5, 1.2) == pytest.approx(0.6)
    assert viewing.turn_rate(-3.0, 1.5, 1.2) == pytest.approx(-1.2)
    assert viewing.turn_rate(0.01, 1.5, 1.2) == pytest.approx(0.25)
    assert viewing.needs_turn(0.5, 0.45) and not viewing.needs_turn(-0.4, 0.45)


def test_search_turns_towards_where_the_leader_was_heading():
    me = Pose2D(0.0, 0.0, 0.0)
    seen = Pose2D(2.0, 0.0, 0.0)
    assert viewing.search_direction(me, seen, math.pi / 2) == 1.0     # went left
    assert viewing.search_direction(me, seen, -math.pi / 2) == -1.0   # went right
    assert viewing.search_direction(me, Pose2D(2.0, -0.5, 0), None) == -1.0
