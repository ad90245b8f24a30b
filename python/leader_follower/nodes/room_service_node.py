"""room_service: saves the leader's current pose under a room name in the waypoint file."""
import rospy
import tf2_ros

from leader_follower.nodes.common import main_exit, private, required
from leader_follower.srv import RecordRoom, RecordRoomResponse
from leader_follower.waypoints import WaypointError, save_room


class RoomServiceNode:
    def __init__(self):
        where = 'room_service'
        self.path = required('waypoint_file', where)
        self.map_frame = private('map_frame', 'map', where)
        self.robot_frame = private('robot_frame', 'leader_tf/base_footprint', where)
        self.tf_timeout = private('tf_timeout', 1.0, where)
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.service = rospy.Service('room_service', RecordRoom, self.record)

    def run(self):
        rospy.loginfo('room_service: saving rooms into %s; call: rosservice call %s "<room>"',
                      self.path, self.service.resolved_name)
        rospy.spin()
        return 0

    def record(self, request):
        try:
            t = self.buffer.lookup_transform(self.map_frame, self.robot_frame, rospy.Time(0),
                                             rospy.Duration(self.tf_timeout))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException, tf2_ros.TimeoutException) as error:
            return self.answer(False, 'no pose for %s in %s: %s'
                               % (self.robot_frame, self.map_frame, error))
        p, r = t.transform.translation, t.transform.rotation
        try:
            rooms = save_room(self.path, request.room, (p.x, p.y, 0.0), (r.x, r.y, r.z, r.w),
                              warn=rospy.logwarn)
        except WaypointError as error:
            return self.answer(False, str(error))
        return self.answer(True, 'saved %s at (%.2f, %.2f) in %s (%d rooms)'
                           % (request.room, p.x, p.y, self.path, len(rooms)))

    @staticmethod
    def answer(success, message):
        (rospy.loginfo if success else rospy.logwarn)('room_service: %s', message)
        return RecordRoomResponse(success=success, message=message)


def main():
    main_exit('room_service', RoomServiceNode)
