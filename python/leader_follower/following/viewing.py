"""Keeping the marker in the camera's field of view: how far off the camera's axis the
leader is, and the turn that brings it back towards the middle of the image."""
import math

from leader_follower.transforms import normalize_angle


def bearing_error(follower, target):
    """Angle from the follower's heading to the target (rad, left positive)."""
    return normalize_angle(math.atan2(target.y - follower.y, target.x - follower.x)
                           - follower.yaw)


def turn_rate(error, gain, max_rate, min_rate=0.25):
    """Proportional turn towards error (rad/s), at least min_rate so it does not stall."""
    rate = min(max(gain * abs(error), min_rate), max_rate)
    return math.copysign(rate, error)


def needs_turn(error, limit):
    """True when the leader is more than limit rad off the camera's axis."""
    return abs(error) > limit


def search_direction(follower, seen, heading, ahead=1.0):
    """+1 (left) or -1 (right): the side of the point `ahead` m along the leader's heading
    from where it was last seen; with no heading, the side it was seen on."""
    if heading is not None:
        seen = type(seen)(seen.x + ahead * math.cos(heading), seen.y + ahead * math.sin(heading),
                          seen.yaw)
    return -1.0 if bearing_error(follower, seen) < 0 else 1.0
