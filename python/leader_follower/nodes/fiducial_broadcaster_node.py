"""fiducial_broadcaster: /fiducial_transforms into tf, stamped with the image's stamp."""
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped

from leader_follower._core import course_marker
from leader_follower.fiducial_frames import Detection, FiducialFrames
from leader_follower.goal_geometry import face_yaw_in_map
from leader_follower.msg import FiducialTransformArray
from leader_follower.nodes import lockstep
from leader_follower.nodes.common import KindThrottle, guarded, main_exit, private


class FiducialBroadcasterNode:
    def __init__(self):
        where = 'fiducial_broadcaster'
        self.frames = FiducialFrames(
            marker_id=private('marker_id', course_marker.marker_id, where),
            child_frame=private('child_frame', 'fiducial_marker', where),
            per_id_frames=private('per_id_frames', True, where),
            default_parent=private('camera_frame', 'follower_tf/camera_rgb_optical_frame', where),
            max_distance=private('max_distance', 20.0, where))
        if not self.frames.max_distance > 0:
            raise ValueError('fiducial_broadcaster: ~max_distance = %r must be > 0 (m)'
                             % self.frames.max_distance)
        self.warn = KindThrottle(rospy.logwarn)
        self.map_frame = private('map_frame', 'map', where)
        self.report_rate = private('report_rate', 1.0, where)
        if self.report_rate < 0:
            raise ValueError('fiducial_broadcaster: ~report_rate = %r must be >= 0 (Hz)'
                             % self.report_rate)
        self.broadcaster = tf2_ros.TransformBroadcaster()
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.pose_pub = rospy.Publisher('~marker_in_map', PoseStamped, queue_size=1)
        self.last_stamp = None
        self.lockstep = lockstep.Participant()
        self.lockstep.subscribe('/fiducial_transforms', FiducialTransformArray,
                                guarded(self.on_fiducials, where), queue_size=5)

    def run(self):
        if self.report_rate > 0:
            rospy.Timer(rospy.Duration(1.0 / self.report_rate),
                        guarded(self.report, 'fiducial_broadcaster'), reset=True)
        rospy.spin()
        return 0

    def on_fiducials(self, msg):
        stamp = msg.header.stamp
        if self.last_stamp is not None and stamp < self.last_stamp:
            self.frames.reset()
        self.last_stamp = stamp
        detections = [Detection(t.fiducial_id,
                                (t.transform.translation.x, t.transform.translation.y,
                                 t.transform.translation.z),
                                (t.transform.rotation.x, t.transform.rotation.y,
                                 t.transform.rotation.z, t.transform.rotation.w))
                      for t in msg.transforms]
        parent = msg.header.frame_id
        if parent and parent != self.frames.default_parent and not self.known_frame(parent):
            self.warn('frame', 'fiducial_broadcaster: /fiducial_transforms dropped: frame_id %r '
                      'is neither ~camera_frame %r nor a frame in tf'
                      % (parent, self.frames.default_parent))
            return
        frames, problems = self.frames.frames(parent, stamp.to_sec(), detections)
        for problem in problems:
            self.warn(problem.kind, 'fiducial_broadcaster: /fiducial_transforms: %s'
                      % problem.text)
        out = []
        for f in frames:
            t = TransformStamped()
            t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, f.parent, f.child
            tr, rot = t.transform.translation, t.transform.rotation
            tr.x, tr.y, tr.z = f.translation
            rot.x, rot.y, rot.z, rot.w = f.rotation
            out.append(t)
        if out and not rospy.is_shutdown():
            try:
                self.broadcaster.sendTransform(out)
            except rospy.ROSException:  # the node shut down while this message was handled
                if not rospy.is_shutdown():
                    raise
            self.lockstep.produced('/tf')

    def known_frame(self, frame):
        return self.buffer._frameExists(frame.lstrip('/'))

    def report(self, _event):
        try:
            t = self.buffer.lookup_transform(self.map_frame, self.frames.child_frame,
                                             rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException):
            rospy.loginfo_throttle(10.0, 'fiducial_broadcaster: no %s -> %s yet'
                                   % (self.map_frame, self.frames.child_frame))
            return
        pose = PoseStamped()
        pose.header = t.header
        p, r = t.transform.translation, t.transform.rotation
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = p.x, p.y, p.z
        pose.pose.orientation = r
        self.pose_pub.publish(pose)
        age = (rospy.Time.now() - t.header.stamp).to_sec()
        try:
            facing = '%.2f' % face_yaw_in_map((r.x, r.y, r.z, r.w))
        except ValueError:
            facing = 'up/down'
        rospy.loginfo('fiducial_broadcaster: %s in %s: (%.2f, %.2f, %.2f), facing yaw %s, '
                      'image %.2f s old', self.frames.child_frame, self.map_frame, p.x, p.y, p.z,
                      facing, age)


def main():
    main_exit('fiducial_broadcaster', FiducialBroadcasterNode)
