"""Where the ArUco plates sit on the leader: the spawner attaches them, the follower inverts them.

Four plates with the same marker make a box on a mast above the body: front (yaw 0), back
(yaw pi), left (pi/2) and right (-pi/2), so that a face is never more than 45 degrees from
the camera, whichever way the leader turns (with front and back alone, the course's two,
the marker is edge-on whenever the leader stands side-on: turning on the spot, or leaving
sideways round a corner or a pillar).

A face with yaw a looks along the parent's (cos a, sin a, 0) and stands upright; its plate
frame (OpenCV's marker frame: z out of the face, y to the top edge, x to the right) is
Rz(a) * [[0,0,1],[1,0,0],[0,1,0]], which is the roll-pitch-yaw rotation (pi/2, 0, a + pi/2).
"""
import math
from dataclasses import dataclass

from leader_follower._core import course_marker
from leader_follower.transforms import quaternion_from_euler


@dataclass(frozen=True)
class Face:
    name: str          # e.g. leader_marker_front
    x: float           # plate centre in the parent frame, m
    y: float
    z: float
    yaw: float         # direction the face looks along, rad, in the parent frame

    @property
    def rotation(self):
        return quaternion_from_euler(math.pi / 2, 0.0, self.yaw + math.pi / 2)

    @property
    def translation(self):
        return (self.x, self.y, self.z)

    @property
    def transform(self):
        """The plate frame in the parent frame, as (translation, quaternion)."""
        return self.translation, self.rotation


@dataclass(frozen=True)
class MarkerLayout:
    robot: str
    parent_frame: str
    marker_id: int
    dictionary: int
    size: float        # black square side, m
    border: float      # white quiet zone around it, m
    faces: tuple       # front, back, then left and right when the layout has sides

    @property
    def front(self):
        return self.faces[0]

    @property
    def back(self):
        return self.faces[1]


def course_layout(robot='leader', height=course_marker.height, front_x=course_marker.front_x,
                  back_x=course_marker.back_x, side_x=course_marker.side_x,
                  side_y=course_marker.side_y, sides=course_marker.sides, size=course_marker.size,
                  border_modules=course_marker.border_modules, marker_id=course_marker.marker_id,
                  dictionary=course_marker.dictionary, parent_frame=None):
    """The leader's marker (_core.course_marker) on robot: front yaw 0, back yaw pi and, with
    sides, left yaw pi/2 at (side_x, side_y) and right yaw -pi/2 at (side_x, -side_y); each
    argument overrides one of its facts.

    border_modules is the white border in marker modules (size / modules each): one module
    is the minimum a detector needs, two keep far, oblique views sub-pixel accurate.
    """
    if size <= 0 or not math.isfinite(size):
        raise ValueError('marker size must be a positive number of metres, got %r' % (size,))
    if border_modules < 1:
        raise ValueError('the white border must be at least one module, got %r' % (border_modules,))
    parent = parent_frame or '%s_tf/base_footprint' % robot
    faces = [Face('%s_marker_front' % robot, front_x, 0.0, height, 0.0),
             Face('%s_marker_back' % robot, back_x, 0.0, height, math.pi)]
    if sides:
        faces += [Face('%s_marker_left' % robot, side_x, side_y, height, math.pi / 2),
                  Face('%s_marker_right' % robot, side_x, -side_y, height, -math.pi / 2)]
    return MarkerLayout(
        robot=robot, parent_frame=parent, marker_id=marker_id, dictionary=dictionary,
        size=size, border=border_modules * size / course_marker.modules, faces=tuple(faces))
