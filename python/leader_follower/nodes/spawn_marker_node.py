"""spawn_marker_on_robot: attaches the ArUco plates (front, back and, with ~sides, left and
right) to a robot via /world/attach_object."""
import rospy
from geometry_msgs.msg import Pose

from leader_follower.marker_layout import course_layout
from leader_follower.msg import MarkerPlate
from leader_follower.nodes.common import main_exit, private
from leader_follower.srv import AttachObject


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
            marker_id=private('marker_id', 0, where),
            dictionary=private('dictionary', 0, where),
            size=private('size', 0.15, where),
            border_modules=private('border_modules', 2, where),
            height=private('height', 0.30, where),
            front_x=private('front_x', 0.061, where),
            back_x=private('back_x', -0.189, where),
            side_x=private('side_x', -0.064, where),
            side_y=private('side_y', 0.125, where),
            sides=private('sides', True, where))
        self.service = private('service', '/world/attach_object', where)
        self.timeout = private('service_timeout', 30.0, where)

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
            if not answer.success:
                rospy.logfatal('spawn_marker_on_robot: %s refused %s: %s', self.service,
                               face.name, answer.message)
                return 1
            rospy.loginfo('spawn_marker_on_robot: attached %s to %s at x %.3f m, yaw %.2f rad '
                          '(DICT %d id %d, %.3f m, white border %.3f m)', face.name,
                          self.layout.parent_frame, face.x, face.yaw, self.layout.dictionary,
                          self.layout.marker_id, self.layout.size, self.layout.border)
        return 0


def main():
    main_exit('spawn_marker_on_robot', SpawnMarkerNode)
