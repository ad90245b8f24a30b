"""Where the follower should go, from where it is and where it sees the leader's marker.

The course subtracted a margin from the leader's x and y, which puts the goal at the right
distance only when the leader is seen along a diagonal. Here the goal lies on the line of
sight from the follower to the leader, at the following distance from the leader, and the
leader's pose comes from the marker's pose and the marker's known place on the leader.
"""
import math
from collections import namedtuple

from leader_follower.transforms import normalize_angle, rotation_matrix

Pose2D = namedtuple('Pose2D', 'x y yaw')

HEADING_MODES = ('leader', 'line_of_sight')


def face_yaw_in_map(plate_rotation):
    """Direction (yaw in the parent frame) the plate's face looks along: its z axis on the floor."""
    z_axis = rotation_matrix(plate_rotation)[:, 2]
    if math.hypot(z_axis[0], z_axis[1]) < 1e-6:
        raise ValueError('the marker lies flat: its face points straight up or down')
    return math.atan2(z_axis[1], z_axis[0])


def leader_from_face(plate_translation, plate_rotation, face):
    """The leader's floor pose when the plate seen is `face` (a marker_layout.Face)."""
    yaw = normalize_angle(face_yaw_in_map(plate_rotation) - face.yaw)
    c, s = math.cos(yaw), math.sin(yaw)
    x = plate_translation[0] - (c * face.x - s * face.y)
    y = plate_translation[1] - (s * face.x + c * face.y)
    return Pose2D(x, y, yaw)


def leader_from_marker(plate_translation, plate_rotation, layout, previous_yaw=None):
    """(leader Pose2D, face) for a plate seen in the map frame.

    All faces carry the same id, so one view fits as many leader headings as the layout has
    faces (half a turn apart with two, a quarter with four). The face whose leader heading
    is nearest previous_yaw wins; with no history the back face does, because the follower
    starts behind the leader.
    """
    faces = (layout.back,) + tuple(f for f in layout.faces if f is not layout.back)
    candidates = [(leader_from_face(plate_translation, plate_rotation, f), f) for f in faces]
    if previous_yaw is None:
        return candidates[0]
    return min(candidates, key=lambda c: abs(normalize_angle(c[0].yaw - previous_yaw)))


def follow_goal(follower, leader, distance, heading='leader'):
    """Goal on the follower-to-leader line, `distance` short of the leader.

    heading 'leader' takes the leader's own heading (the course's choice, so the follower
    lines up behind it); 'line_of_sight' faces the leader. None when the two coincide.
    """
    if heading not in HEADING_MODES:
        raise ValueError('heading must be one of %s, got %r' % (HEADING_MODES, heading))
    dx, dy = leader.x - follower.x, leader.y - follower.y
    gap = math.hypot(dx, dy)
    if gap < 1e-6:
        return None
    ux, uy = dx / gap, dy / gap
    yaw = leader.yaw if heading == 'leader' else math.atan2(uy, ux)
    return Pose2D(leader.x - distance * ux, leader.y - distance * uy, yaw)


def distance(a, b):
    return math.hypot(a.x - b.x, a.y - b.y)


def heading_difference(a, b):
    return abs(normalize_angle(a.yaw - b.yaw))


def bearing_in_view(follower, target, half_fov):
    """True when target lies within +-half_fov of the follower's heading."""
    bearing = math.atan2(target.y - follower.y, target.x - follower.x)
    return abs(normalize_angle(bearing - follower.yaw)) <= half_fov


def pose2d_from_transform(translation, rotation):
    x_axis = rotation_matrix(rotation)[:, 0]
    return Pose2D(float(translation[0]), float(translation[1]),
                  math.atan2(x_axis[1], x_axis[0]))
