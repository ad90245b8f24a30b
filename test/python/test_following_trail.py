"""Trail: breadcrumbs of the leader, the goal along them, pruning behind the follower."""
import math

import pytest

from leader_follower.following.trail import Trail
from leader_follower.goal_geometry import Pose2D


def corner_trail():
    """The leader drove east along y = 0 to x = 3, then north to y = 2."""
    trail = Trail(spacing=0.15)
    for i in range(31):
        trail.add(0.1 * i, 0.0)
    for i in range(1, 21):
        trail.add(3.0, 0.1 * i)
    return trail


def test_crumbs_are_spaced():
    trail = Trail(spacing=0.15)
    for i in range(100):
        trail.add(0.01 * i, 0.0)
    assert len(trail) == 7 and trail.end() == pytest.approx((0.9, 0.0), abs=0.02)


def test_goal_follows_the_corner_instead_of_cutting_it():
    trail = corner_trail()
    follower, leader = Pose2D(2.0, 0.0, 0.0), Pose2D(3.0, 2.0, math.pi / 2)
    goal = trail.goal(follower, leader, 0.8, lookahead=10.0)
    assert (goal.x, goal.y) == pytest.approx((3.0, 1.2))   # 0.8 m short along the trail
    assert goal.yaw == pytest.approx(math.pi / 2)           # facing the leader
    behind = trail.goal(Pose2D(2.0, 0.3, 0.0), leader, 0.8, lookahead=10.0)
    assert (behind.x, behind.y) == pytest.approx((3.0, 1.2))  # crumbs behind it: skipped
    near = trail.goal(follower, leader, 0.8, lookahead=0.5)
    assert (near.x, near.y) == pytest.approx((2.5, 0.0))    # lookahead along the trail


def test_no_goal_when_within_the_distance_along_the_path():
    trail = Trail()
    trail.add(1.0, 0.0)
    assert trail.goal(Pose2D(0.5, 0.0, 0.0), Pose2D(1.2, 0.0, 0.0), 0.8, 2.0) is None
    goal = Trail().goal(Pose2D(0.0, 0.0, 0.0), Pose2D(3.0, 4.0, 0.3), 1.0, 10.0)
    assert (goal.x, goal.y) == pytest.approx((2.4, 3.2))   # no crumbs: the straight line


def test_prune_drops_crumbs_the_follower_reached_and_loops_back_past_it():
    trail = corner_trail()
    trail.prune(Pose2D(1.0, 0.1, 0.0))
    assert trail.points[0][0] > 1.0 and trail.end() == pytest.approx((3.0, 2.0))
    trail.prune(Pose2D(3.0, 1.9, 0.0))
    assert trail.points == []
    loop = Trail()
    for x, y in ((1, 0), (2, 0), (2, 1), (1, 1), (0.1, 0.2), (-1, 0)):
        loop.add(x, y)
    loop.prune(Pose2D(0.0, 0.0, 0.0))
    assert loop.points == [(-1, 0)]
    assert loop.remaining(Pose2D(0.0, 0.0, 0.0)) == pytest.approx(1.0)


def test_length_is_bounded():
    trail = Trail(spacing=0.1, max_length=5.0)
    for i in range(200):
        trail.add(0.1 * i, 0.0)
    assert trail.length() <= 5.0 + 1e-9 and trail.end() == pytest.approx((19.9, 0.0))


def there_and_back_trail():
    """3 m east from x 1.0, then 4.5 m back west 0.6 m to the north."""
    trail = Trail(spacing=0.15)
    for i in range(31):
        trail.add(1.0 + 0.1 * i, 0.0)
    for i in range(46):
        trail.add(4.0 - 0.1 * i, 0.6)
    return trail


def test_a_leader_that_turned_back_past_the_follower_is_not_followed_round_the_loop():
    # the leader drove 3 m east, turned and came back west 0.6 m beside the follower
    trail = there_and_back_trail()
    follower = Pose2D(0.9, 0.0, 0.0)
    trail.prune(follower)
    assert trail.points and all(x < 0.5 for x, _ in trail.points)
    goal = trail.goal(follower, Pose2D(-1.0, 0.6, math.pi), 0.8, 2.0)
    assert goal.x < follower.x                      # towards the leader, not round the loop
    # a corner the follower has not reached yet is no detour: its crumbs stay
    corner = corner_trail()
    corner.prune(Pose2D(2.0, 0.0, 0.0))
    assert corner.points[0] == pytest.approx((2.4, 0.0)) and len(corner.points) == 14


def test_a_leader_that_drove_round_a_pillar_is_followed_round_it():
    # east 3 m, then back west 0.6 m beside the follower, but a pillar hides those crumbs
    trail = there_and_back_trail()
    seen = []

    def hidden(here, crumb):
        seen.append(crumb)
        return False

    trail.prune(Pose2D(0.9, 0.0, 0.0), hidden)
    assert seen and trail.points[0] == pytest.approx((1.4, 0.0))   # only the reached ones
    trail.prune(Pose2D(0.9, 0.0, 0.0), lambda here, crumb: True)
    assert all(x < 0.5 for x, _ in trail.points)


def test_ahead_steps_along_the_trail_to_where_the_leader_was_last_seen():
    trail = corner_trail()
    seen = Pose2D(3.0, 2.0, math.pi / 2)
    step = trail.ahead(Pose2D(0.0, 0.0, 0.0), seen, lookahead=2.0)
    assert (step.x, step.y, step.yaw) == pytest.approx((2.0, 0.0, 0.0))   # along, not across
    turn = trail.ahead(Pose2D(2.5, 0.0, 0.0), seen, lookahead=2.0)
    assert (turn.x, turn.y) == pytest.approx((3.0, 1.5)) and turn.yaw == pytest.approx(math.pi / 2)
    end = trail.ahead(Pose2D(3.0, 1.0, math.pi / 2), seen, lookahead=2.0, short=0.5)
    assert (end.x, end.y, end.yaw) == pytest.approx((3.0, 1.5, math.pi / 2))  # seen's heading
    assert trail.ahead(Pose2D(3.0, 1.3, 0.0), seen, lookahead=2.0, short=0.5) is None


def test_keep_last_keeps_the_latest_crumb_and_an_empty_trail_empty():
    trail = Trail()
    trail.keep_last()
    assert len(trail) == 0 and trail.end() is None
    trail.add(0.0, 0.0)           # an empty trail still takes crumbs afterwards
    trail.add(1.0, 0.0)
    trail.keep_last()
    assert trail.points == [(1.0, 0.0)]
    trail.add(2.0, 0.0)
    assert trail.points == [(1.0, 0.0), (2.0, 0.0)]
