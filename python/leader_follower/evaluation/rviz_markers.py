"""rviz markers of what the evaluator knows: rooms, the leader's goal, losses, collisions."""
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

_ROOM = ColorRGBA(0.1, 0.5, 1.0, 0.8)
_GOAL = ColorRGBA(1.0, 0.8, 0.0, 0.9)
_LOSS = ColorRGBA(1.0, 0.5, 0.0, 0.9)
_HIT = ColorRGBA(1.0, 0.0, 0.0, 0.9)
_TEXT = ColorRGBA(0.05, 0.05, 0.05, 1.0)


def _marker(stamp, ns, index, kind, color, scale):
    marker = Marker()
    marker.header.frame_id = 'map'
    marker.header.stamp = stamp
    marker.ns, marker.id, marker.type, marker.action = ns, index, kind, Marker.ADD
    marker.pose.orientation.w = 1.0
    marker.scale.x = marker.scale.y = marker.scale.z = scale
    marker.color = color
    return marker


def build_markers(stamp, rooms, goal, losses, hits):
    """rooms: [(name, x, y)]; goal: (x, y) or None; losses, hits: [(x, y)]."""
    array = MarkerArray()
    for i, (name, x, y) in enumerate(rooms):
        disc = _marker(stamp, 'rooms', i, Marker.CYLINDER, _ROOM, 0.3)
        disc.scale.z = 0.02
        disc.pose.position = Point(x, y, 0.01)
        label = _marker(stamp, 'room_names', i, Marker.TEXT_VIEW_FACING, _TEXT, 0.25)
        label.pose.position = Point(x, y, 0.4)
        label.text = name
        array.markers += [disc, label]
    if goal is not None:
        flag = _marker(stamp, 'leader_goal', 0, Marker.SPHERE, _GOAL, 0.2)
        flag.pose.position = Point(goal[0], goal[1], 0.1)
        array.markers.append(flag)
    for ns, points, color in (('track_losses', losses, _LOSS), ('collisions', hits, _HIT)):
        cloud = _marker(stamp, ns, 0, Marker.SPHERE_LIST, color, 0.15)
        cloud.points = [Point(x, y, 0.1) for x, y in points]
        if points:
            array.markers.append(cloud)
    return array
