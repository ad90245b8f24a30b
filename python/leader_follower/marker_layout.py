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

from leader_follower.transforms import quaternion_from_euler

DICT_4X4_50 = 0
MODULES_4X4 = 6  # 4 data bits plus one black border bit on each side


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


def course_layout(robot='leader', height=0.30, front_x=0.061, back_x=-0.189, side_x=-0.064,
                  side_y=0.125, sides=True, size=0.15, border_modules=2, marker_id=0,
                  dictionary=DICT_4X4_50, parent_frame=None):
    """The leader's marker: DICT_4X4_50 id 0, 0.15 m, front yaw 0, back yaw pi and, with
    sides, left yaw pi/2 at (side_x, side_y) and right yaw -pi/2 at (side_x, -side_y).

    The defaults make a box of plates 0.25 m wide (with their border) round the footprint's
    centre, inside the Waffle's outline; the course's two back-to-back plates were
    front_x=-0.04, back_x=-0.05, sides=False.
    border_modules is the white border in marker modules (size / 6 each for 4x4): one
    module is the minimum a detector needs, two keep far, oblique views sub-pixel accurate.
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
        size=size, border=border_modules * size / MODULES_4X4, faces=tuple(faces))
