"""following.free_space on a small grid, and explore's first goal kept inside it."""
import math

import numpy as np

from leader_follower.following.free_space import FreeSpace
from leader_follower.following.machine import FollowerMachine
from leader_follower.following.types import (
    EXPLORE, NAV_IDLE, FollowerParams, Inputs, SendGoal)
from leader_follower.goal_geometry import Pose2D
from leader_follower.leader_goal import parse_leader_goal


def corridor():
    """A 6 x 2 m map at 0.05 m/cell: free for x < 4, a wall beyond, unknown for y > 1.8."""
    cells = np.zeros((40, 120), dtype=int)
    cells[:, 80:] = 100
    cells[36:, :] = -1
    return FreeSpace(cells, 0.05, 0.0, 0.0)


def test_clear_needs_known_free_cells_all_round_and_inside_the_map():
    space = corridor()
    assert space.clear(2.0, 1.0, 0.25)
    assert not space.clear(3.9, 1.0, 0.25)      # the wall at x = 4
    assert not space.clear(2.0, 1.7, 0.25)      # unknown above y = 1.8
    assert not space.clear(0.1, 1.0, 0.25)      # the map's edge
    assert not space.clear(4.048, 1.048, 0.0)   # a spot: its own cell, wherever in it
    assert space.clear(3.96, 1.04, 0.0)


def test_reach_stops_short_of_the_wall():
    space = corridor()
    assert math.isclose(space.reach(2.0, 1.0, 0.0, 1.0, 0.25), 1.0)
    assert 1.6 <= space.reach(2.0, 1.0, 0.0, 3.0, 0.25) <= 1.76


def test_sight_is_blocked_by_walls_and_unknown_cells_not_by_the_short_end():
    space = corridor()
    assert space.sight(1.0, 1.0, 3.5, 1.0)
    assert not space.sight(3.0, 1.0, 4.5, 1.0)             # the wall at x = 4
    assert space.sight(3.0, 1.0, 4.1, 1.0, short=0.2)      # it ends short of the wall
    assert not space.sight(1.0, 1.0, 1.0, 1.95)            # unknown above y = 1.8


def test_explore_first_goal_stops_where_the_free_space_does():
    params = FollowerParams(lookahead=2.0, startup_grace=0.5, search_angle=0.5,
                            following_distance=0.8, stop_distance=0.5)
    machine = FollowerMachine(params, start_time=0.0)
    goal = parse_leader_goal(['east', [5.0, 1.0, 0, 0, 0, 0, 1]])
    space, out, t = corridor(), [], 0.0
    while t < 6.0:   # the leader seen driving east at 0.2 m/s towards the wall, followed
        leader = Pose2D(2.0 + 0.2 * t, 1.0, 0.0)
        follower = Pose2D(leader.x - 0.8, 1.0, 0.0)
        out += machine.step(Inputs(t, follower, leader, t - 0.05, goal, False, NAV_IDLE,
                                   1.0, 1.0, space))
        t += 0.1
    while machine.mode != EXPLORE and t < 30.0:
        follower = follower._replace(yaw=follower.yaw + 0.09)
        out = machine.step(Inputs(t, follower, None, None, goal, False, NAV_IDLE, 1.0, 1.0,
                                  space))
        t += 0.1
    assert machine.mode == EXPLORE
    sent = [c.pose for c in out if isinstance(c, SendGoal)]
    # 0.8 m beyond the last sighting (x 3.2) would be in the wall at x = 4
    assert sent and 3.2 < sent[0].x < 4.0 - 0.25


def test_a_goal_in_a_wall_moves_towards_the_follower_into_free_space():
    machine = FollowerMachine(FollowerParams(lookahead=10.0, speed_lead=0.0), start_time=0.0)
    follower, space = Pose2D(1.0, 1.0, 0.0), corridor()
    out = []
    for k in range(15):   # a leader wrongly seen inside the wall at x = 4.6
        t = 0.1 * k
        out += machine.step(Inputs(t, follower, Pose2D(5.4, 1.0, 0.0), t - 0.05, None, False,
                                   NAV_IDLE, 1.0, 1.0, space))
    sent = [c.pose for c in out if isinstance(c, SendGoal)]
    assert sent and all(space.clear(g.x, g.y, 0.25) for g in sent)
    assert 3.6 <= sent[0].x <= 3.76
    assert machine.last_goal.x > 4.5   # the machine's own goal, for its change checks


def pillar_room():
    """The corridor's free part with a pillar of radius 0.3 m at (2.5, 1.0)."""
    space = corridor()
    ys, xs = np.mgrid[0:40, 0:120]
    pillar = np.hypot((xs + 0.5) * 0.05 - 2.5, (ys + 0.5) * 0.05 - 1.0) <= 0.3
    space.free[pillar] = False
    return space


def test_nearest_clear_moves_a_spot_off_a_pillar_by_the_least():
    space = pillar_room()
    spot = space.nearest_clear(2.5, 1.4, 0.25, 0.3, towards=(2.0, 1.4))
    assert spot is not None and space.clear(spot[0], spot[1], 0.25)
    assert math.hypot(spot[0] - 2.5, spot[1] - 1.4) <= 0.25
    assert space.nearest_clear(4.3, 1.0, 0.25, 0.3, towards=(1.0, 1.0)) is None   # in the wall


def test_a_goal_beside_a_pillar_stays_beside_it_not_at_the_follower():
    machine = FollowerMachine(FollowerParams(lookahead=10.0, speed_lead=0.0), start_time=0.0)
    space = pillar_room()
    # the follower south-west of the pillar, the leader seen beyond it: the goal
    # following_distance short of the leader lies against the pillar's north side
    follower, leader = Pose2D(2.0, 0.55, 0.0), Pose2D(3.1, 1.9, 0.0)
    out = []
    for k in range(15):
        t = 0.1 * k
        out += machine.step(Inputs(t, follower, leader, t - 0.05, None, False, NAV_IDLE,
                                   1.0, 1.0, space))
    wanted = machine.last_goal
    sent = [c.pose for c in out if isinstance(c, SendGoal)]
    assert sent and all(space.clear(g.x, g.y, 0.25) for g in sent)
    assert math.hypot(sent[-1].x - wanted.x, sent[-1].y - wanted.y) <= 0.3 + 1e-6
    assert math.hypot(sent[-1].x - follower.x, sent[-1].y - follower.y) > 0.5


def corner_room(wall):
    """An open 4 x 4 m room at 0.05 m/cell; with wall, a wall from (1.5, 0) to (1.5, 2.5)."""
    cells = np.zeros((80, 80), dtype=int)
    if wall:
        cells[0:50, 28:32] = 100
    return FreeSpace(cells, 0.05, 0.0, 0.0)


def goals_round_the_corner(space):
    """The leader seen driving north past x = 2.5, then west at y = 3.2; the follower at
    (0.8, 1.0), where its view of the leader passes south of the wall's end."""
    machine = FollowerMachine(FollowerParams(lookahead=10.0, speed_lead=0.0), start_time=0.0)
    follower, out, t = Pose2D(0.8, 1.0, 1.2), [], 0.0
    path = [(2.5, 0.4 + 0.2 * k) for k in range(15)] + [(2.5 - 0.2 * k, 3.2) for k in range(1, 5)]
    for x, y in path:
        heading = math.pi / 2 if x == 2.5 else math.pi
        for _ in range(10):
            out += machine.step(Inputs(t, follower, Pose2D(x, y, heading), t - 0.05, None,
                                       False, NAV_IDLE, 1.0, 1.0, space))
            t += 0.1
    return follower, Pose2D(*path[-1], math.pi), [c.pose for c in out if isinstance(c, SendGoal)]


def test_with_the_straight_way_clear_the_goal_is_on_the_line_of_sight():
    follower, leader, sent = goals_round_the_corner(corner_room(wall=False))
    goal = sent[-1]
    cross = (leader.x - follower.x) * (goal.y - follower.y) - \
        (leader.y - follower.y) * (goal.x - follower.x)
    assert abs(cross) / math.hypot(leader.x - follower.x, leader.y - follower.y) < 0.05
    assert math.isclose(math.hypot(goal.x - leader.x, goal.y - leader.y), 0.8, abs_tol=0.05)


def test_with_a_wall_in_the_way_the_goal_stays_on_the_trail():
    follower, leader, sent = goals_round_the_corner(corner_room(wall=True))
    goal = sent[-1]
    # along the trail: on its northbound leg at x = 2.5 or its westbound one at y = 3.2
    assert math.isclose(goal.x, 2.5, abs_tol=0.1) or math.isclose(goal.y, 3.2, abs_tol=0.1)
