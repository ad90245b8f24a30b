"""Room around the robot from its laser scan, for the motions the follower makes itself
(turning in place while searching, backing away): move_base checks its own, these do not.
"""
import math

import numpy as np

from leader_follower._core import waffle

# TurtleBot3 Waffle footprint in base_link (the robot model), x forward, y left, m.
WAFFLE_FOOTPRINT = waffle.footprint


def scan_points(ranges, angle_min, angle_increment, range_min, range_max, origin=(0, 0, 0)):
    """Valid returns of a scan as an (n, 2) array in the robot's frame; origin is the
    scanner's (x, y, yaw) in that frame."""
    r = np.asarray(ranges, dtype=float)
    angles = angle_min + angle_increment * np.arange(len(r))
    valid = np.isfinite(r) & (r >= range_min) & (r <= range_max)
    r, angles = r[valid], angles[valid] + origin[2]
    return np.column_stack((origin[0] + r * np.cos(angles), origin[1] + r * np.sin(angles)))


def turn_clearance(points):
    """Distance from the robot's centre to the nearest return (inf with none): turning in
    place is safe when it exceeds the footprint's circumscribed radius."""
    if len(points) == 0:
        return math.inf
    return float(np.min(np.hypot(points[:, 0], points[:, 1])))


def turn_room(points, direction, footprint=WAFFLE_FOOTPRINT, margin=0.03, limit=math.pi,
              step=0.05):
    """How far (rad, at most limit) the robot can turn in place to the left (direction > 0)
    or right before its footprint, grown by margin on every side, would sweep over a laser
    return: a return beside the short front half of the robot leaves room to turn one way
    where one behind its corner does not."""
    xs, ys = [p[0] for p in footprint], [p[1] for p in footprint]
    x_lo, x_hi, y_lo, y_hi = min(xs) - margin, max(xs) + margin, min(ys) - margin, \
        max(ys) + margin
    reach = max(math.hypot(x, y) for x in (x_lo, x_hi) for y in (y_lo, y_hi))
    if len(points) == 0:
        return limit
    near = points[np.hypot(points[:, 0], points[:, 1]) <= reach]
    if len(near) == 0:
        return limit
    sign = 1.0 if direction > 0 else -1.0
    for angle in np.arange(0.0, limit + step / 2, step):
        # the returns in the frame of the robot turned by sign * angle
        c, s = math.cos(angle), math.sin(sign * angle)
        x = c * near[:, 0] + s * near[:, 1]
        y = -s * near[:, 0] + c * near[:, 1]
        if np.any((x > x_lo) & (x < x_hi) & (y > y_lo) & (y < y_hi)):
            return float(max(angle - step, 0.0))
    return limit


def nearest_x(points):
    """Forward coordinate (m, robot frame) of the return nearest to the centre: positive
    ahead, negative behind; None with no return."""
    if len(points) == 0:
        return None
    return float(points[int(np.argmin(np.hypot(points[:, 0], points[:, 1]))), 0])


def rear_clearance(points, footprint=WAFFLE_FOOTPRINT, margin=0.05):
    """Free distance behind the footprint's rear edge, in a corridor as wide as the robot
    plus margin on each side (inf with nothing behind)."""
    return _clearance(points, footprint, margin, -1.0)


def front_clearance(points, footprint=WAFFLE_FOOTPRINT, margin=0.05):
    """Free distance ahead of the footprint's front edge, in a corridor as wide as the
    robot plus margin on each side (inf with nothing ahead)."""
    return _clearance(points, footprint, margin, 1.0)


def _clearance(points, footprint, margin, side):
    edge = max(side * p[0] for p in footprint)
    ys = [p[1] for p in footprint]
    if len(points) == 0:
        return math.inf
    ahead = side * points[:, 0]
    inside = (ahead > edge) & (points[:, 1] >= min(ys) - margin) & \
        (points[:, 1] <= max(ys) + margin)
    if not np.any(inside):
        return math.inf
    return float(np.min(ahead[inside] - edge))


def circumscribed_radius(footprint=WAFFLE_FOOTPRINT):
    return max(math.hypot(x, y) for x, y in footprint)
