"""Where a follower on a stuck leader's way goes: the nearest spot off the whole way.

A leader whose move_base finds no way past the follower (the follower stands in the doorway
of the room the leader is in) needs the follower out of its way to its goal, not a few
metres back along it: the leader mostly leaves a room the way it came, which is the way
the follower came too, so backed along its own trail the follower stays on the leader's
way. refuge_path finds, on the map, the nearest spot (by the follower's way there, which
keeps round the leader) at least OFF from the leader's way to its goal, with
REFUGE_CLEARANCE of free space round it.
"""
import cv2
import numpy as np

from leader_follower.following.route import RouteField

# m from the leader's way: its planner keeps its centre 0.32 m from the follower's footprint
# (0.25 m circumscribed radius), with room for the error of the marker-based estimate
OFF = 0.9
LEADER_BLOCK = 0.6       # m round the leader that the follower's way keeps out of
CLEARANCE = 0.25         # m from walls for the follower's way (its circumscribed radius)
REFUGE_CLEARANCE = 0.35  # m of free map round the refuge
REACH = 4.0              # m along the follower's way at most (30 s at 0.15 m/s: 4.5 m)


def refuge_path(free_space, follower, leader, goal):
    """The follower's way to the refuge as points (x, y), the refuge first and the
    follower's spot last; None when the leader has no way to goal (x, y) on the map or no
    refuge is within REACH. follower, leader: Pose2D; free_space: following.free_space.
    FreeSpace."""
    leader_way = RouteField(free_space, goal).route(leader.x, leader.y)
    if not leader_way:
        return None
    field = RouteField(free_space.without(leader.x, leader.y, LEADER_BLOCK),
                       (follower.x, follower.y), CLEARANCE)
    if not field.valid():
        return None
    off_way = np.ones(field.distance.shape, dtype=np.uint8)
    for x, y in leader_way:
        index = field.index(x, y)
        if field.inside(index):
            off_way[index] = 0
    off = cv2.distanceTransform(off_way, cv2.DIST_L2, 5) * field.cell
    cost = np.where((off >= OFF) & (field.room >= REFUGE_CLEARANCE) &
                    (field.distance <= REACH), field.distance, np.inf)
    best = np.unravel_index(int(np.argmin(cost)), cost.shape)
    if not np.isfinite(cost[best]):
        return None
    return field.route(*field.centre(best))
