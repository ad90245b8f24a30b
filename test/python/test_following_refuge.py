"""following.refuge: the follower's way off a stuck leader's way to its goal."""
import math

import numpy as np

from leader_follower.following.free_space import FreeSpace
from leader_follower.following.refuge import LEADER_BLOCK, OFF, REFUGE_CLEARANCE, refuge_path
from leader_follower.goal_geometry import Pose2D


def two_rooms(door=(1.6, 2.45)):
    """8 x 4 m at 0.05 m/cell: a wall at x in [3.0, 3.2] with a doorway at y in `door`
    between the west room and the east room."""
    cells = np.zeros((80, 160), dtype=int)
    cells[:, 60:64] = 100
    cells[int(door[0] / 0.05):int(door[1] / 0.05), 60:64] = 0
    cells[[0, -1], :] = 100
    cells[:, [0, -1]] = 100
    return FreeSpace(cells, 0.05, 0.0, 0.0)


def distance_to(points, spot):
    return min(math.dist(p, spot) for p in points)


def test_the_refuge_is_off_the_leaders_way_and_the_way_there_keeps_round_the_leader():
    space = two_rooms()
    leader, follower = Pose2D(2.0, 2.0, 0.0), Pose2D(3.1, 2.0, math.pi)
    path = refuge_path(space, follower, leader, (7.0, 2.0))
    assert path and math.dist(path[-1], (3.1, 2.0)) < 0.1
    refuge = path[0]
    # the leader's way runs along y = 2 through the doorway
    assert abs(refuge[1] - 2.0) >= OFF - 0.1
    assert space.clear(refuge[0], refuge[1], REFUGE_CLEARANCE - 0.05)
    assert distance_to(path, (2.0, 2.0)) >= LEADER_BLOCK - 0.1
    length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
    assert length < 2.0          # the nearest refuge, beside the doorway


def test_no_way_for_the_leader_or_no_room_off_it_means_no_refuge():
    space = two_rooms()
    follower = Pose2D(3.1, 2.0, math.pi)
    assert refuge_path(space, follower, Pose2D(2.0, 2.0, 0.0), (20.0, 2.0)) is None  # off the map
    corridor = np.full((80, 160), 100, dtype=int)
    corridor[30:50, 1:-1] = 0                       # 1 m wide: nowhere 0.9 m off its middle
    assert refuge_path(FreeSpace(corridor, 0.05, 0.0, 0.0), Pose2D(3.0, 2.0, math.pi),
                       Pose2D(2.0, 2.0, 0.0), (7.0, 2.0)) is None


def test_the_leader_blocks_the_followers_way():
    space = two_rooms()
    blocked = space.without(2.0, 2.0, 0.5)
    assert space.clear(2.0, 2.0, 0.1) and not blocked.clear(2.0, 2.0, 0.1)
    assert not blocked.clear(2.45, 2.0, 0.0) and blocked.clear(2.6, 2.0, 0.05)
    assert space.free.sum() - blocked.free.sum() == np.count_nonzero(
        space.free & ~blocked.free)


def test_a_refuge_behind_the_follower_is_preferred_to_one_past_the_leader():
    # the follower in the west room, facing the leader further west; the nearest spots off
    # the leader's way lie past the leader, in the west room's corners beyond it
    space = two_rooms()
    leader, follower = Pose2D(1.2, 2.0, 0.0), Pose2D(2.6, 2.0, math.pi)
    path = refuge_path(space, follower, leader, (7.0, 2.0))
    (x, y) = path[0]
    assert (x - follower.x) * (leader.x - follower.x) <= 0.0     # not on the leader's side
    assert abs(y - 2.0) >= OFF - 0.1
