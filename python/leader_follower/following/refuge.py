"""Where a follower on a stuck leader's way goes, the nearest spot off the whole way, and
how it drives there.

A leader whose move_base finds no way past the follower (the follower stands in the doorway
of the room the leader is in) needs the follower out of its way to its goal, not a few
metres back along it: the leader mostly leaves a room the way it came, which is the way
the follower came too, so backed along its own trail the follower stays on the leader's
way. refuge_path finds, on the map, the nearest spot (by the follower's way there, which
keeps round the leader; one on the leader's side counts PASS_PENALTY longer) at least OFF
from the leader's way to its goal, with REFUGE_CLEARANCE of free space round it; RefugeDrive
drives that way.
"""
import math

import cv2
import numpy as np

from leader_follower.following.free_space import centre_offsets
from leader_follower.following.route import RouteField

# m from the leader's way: its planner keeps its centre 0.32 m from the follower's footprint
# (0.25 m circumscribed radius), with room for the error of the marker-based estimate
OFF = 0.9
LEADER_BLOCK = 0.6       # m round the leader that the follower's way keeps out of
CLEARANCE = 0.25         # m from walls for the follower's way (its circumscribed radius)
REFUGE_CLEARANCE = 0.35  # m of free map round the refuge
# m added to a refuge on the leader's side of the follower: it is reached driving forward,
# past the leader, with the camera off it, where one behind is reached backing, facing it
PASS_PENALTY = 2.0
REACHED = 0.25           # m, nearer than this the refuge is reached
PATH_SIDE = 0.1          # m: a point this near the robot's side keeps it driving the way it went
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
    rows, cols = field.distance.shape
    xs, ys = centre_offsets(field.origin, field.cell, np.arange(cols), np.arange(rows),
                            follower.x, follower.y)
    ahead = (xs[None, :] * (leader.x - follower.x) + ys[:, None] * (leader.y - follower.y)) > 0.0
    cost = np.where((off >= OFF) & (field.room >= REFUGE_CLEARANCE) &
                    (field.distance <= REACH), field.distance + PASS_PENALTY * ahead, np.inf)
    best = np.unravel_index(int(np.argmin(cost)), cost.shape)
    if not np.isfinite(cost[best]):
        return None
    return field.route(*field.centre(best))


def path_steer(follower, target, speed, backing=True):
    """(linear, angular, backing) along the arc through target that is tangent to the
    robot's axis (pure pursuit): backing when target lies behind the robot, forward when
    it lies ahead, the way it went (backing) when it lies within PATH_SIDE of its side."""
    dx, dy = target[0] - follower.x, target[1] - follower.y
    c, s = math.cos(follower.yaw), math.sin(follower.yaw)
    x, y = c * dx + s * dy, -s * dx + c * dy
    d2 = x * x + y * y
    if d2 < 1e-9:
        return 0.0, 0.0, backing
    if abs(x) > PATH_SIDE:
        backing = x < 0.0
    v = -speed if backing else speed
    return v, max(-1.0, min(1.0, v * 2.0 * y / d2)), backing


class RefugeDrive:
    """The drive along refuge_path's way (points, refuge first): backing or forward, whichever
    way its next point lies (path_steer)."""

    def __init__(self, points):
        self.points, self.backing = list(points), True
        self.refuge = self.points[0]

    def command(self, follower, speed, lookahead):
        """(linear, angular) towards the next point of the way at least lookahead (m) from
        the follower (or the refuge itself); None once the refuge is reached."""
        here = (follower.x, follower.y)
        while len(self.points) > 1 and math.dist(self.points[-1], here) < lookahead:
            self.points.pop()
        if math.dist(self.refuge, here) < REACHED:
            return None
        *command, self.backing = path_steer(follower, self.points[-1], speed, self.backing)
        return tuple(command)
