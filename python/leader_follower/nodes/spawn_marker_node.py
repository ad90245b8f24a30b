"""spawn_marker_on_robot: attaches the ArUco plates (front, back and, with ~sides, left and
right) to a robot via /world/attach_object, then stays up (~stay_up) so that a launch that
respawns it does not start it again. A new instance (after a crash) keeps the plates it
finds attached: /world/attach_object refuses a name already attached, and a plate of that
name in /world/state with the same parent frame counts as done, so the marker is never
doubled nor taken off."""
import rospy
from geometry_msgs.msg import Pose

from leader_follower._core import course_marker
from leader_follower.marker_layout import course_layout
from leader_follower.msg import MarkerPlate, WorldState
from leader_follower.nodes.common import main_exit, private
from leader_follower.srv import AttachObject


# The course marker's facts this node lets a user override (course_layout's arguments).
MARKER_KEYS = ('marker_id', 'dictionary', 'size', 'border_modules', 'height', 'front_x', 'back_x',
               'sides', 'side_x', 'side_y')


def plate_message(layout, face):
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = face.translation
    o = pose.orientation
    o.x, o.y, o.z, o.w = face.rotation
    return MarkerPlate(name=face.name, parent_frame=layout.parent_frame, offset=pose,
                       dictionary=layout.dictionary, marker_id=layout.marker_id,
                       size=layout.size, border=layout.border)


class SpawnMarkerNode:
    def __init__(self):
        where = 'spawn_marker_on_robot'
        robot = private('robot', 'leader', where)
        self.layout = course_layout(
            robot=robot,
            parent_frame=private('parent_frame', '', where) or None,
            **{key: private(key, getattr(course_marker, key), where) for key in MARKER_KEYS})
        self.service = private('service', '/world/attach_object', where)
        self.timeout = private('service_timeout', 30.0, where)
        self.stay_up = private('stay_up', True, where)

    def run(self):
        try:
            rospy.wait_for_service(self.service, timeout=self.timeout)
        except rospy.ROSException:
            rospy.logfatal('spawn_marker_on_robot: the service %s did not appear within %.0f s '
                           '(wall time): is world_simulator running?', self.service, self.timeout)
            return 1
        attach = rospy.ServiceProxy(self.service, AttachObject)
        for face in self.layout.faces:
            try:
                answer = attach(plate_message(self.layout, face))
            except rospy.ServiceException as error:
                rospy.logfatal('spawn_marker_on_robot: %s failed for %s: %s', self.service,
                               face.name, error)
                return 1
            if not answer.success and self.attached_before(face.name):
                rospy.loginfo('spawn_marker_on_robot: %s is attached to %s already; kept',
                              face.name, self.layout.parent_frame)
                continue
            if not answer.success:
                rospy.logfatal('spawn_marker_on_robot: %s refused %s: %s', self.service,
                               face.name, answer.message)
                return 1
            rospy.loginfo('spawn_marker_on_robot: attached %s to %s at x %.3f m, yaw %.2f rad '
                          '(DICT %d id %d, %.3f m, white border %.3f m)', face.name,
                          self.layout.parent_frame, face.x, face.yaw, self.layout.dictionary,
                          self.layout.marker_id, self.layout.size, self.layout.border)
        if self.stay_up:
            rospy.spin()
        return 0

    def attached_before(self, name):
        """True when /world/state shows a plate `name` on this layout's parent frame."""
        try:
            state = rospy.wait_for_message('/world/state', WorldState, timeout=self.timeout)
        except rospy.ROSException:
            return False
        parent = self.layout.parent_frame.lstrip('/')
        return any(p.name == name and p.parent_frame.lstrip('/') == parent
                   for p in state.plates)


def main():
    main_exit('spawn_marker_on_robot', SpawnMarkerNode)
