"""Samples each robot's localization estimate (map -> <robot>_tf/base_footprint, the pose
its navigation uses) from tf into a RunLog; the ROS edge of localization_error."""
import math

import rospy
import tf2_ros


class EstimateSampler:
    def __init__(self, robots, global_frame='map'):
        self.robots = robots  # {'leader': 'leader', 'follower': 'follower'}: role -> name
        self.global_frame = global_frame
        self.buffer = tf2_ros.Buffer(rospy.Duration(10.0))
        self.listener = tf2_ros.TransformListener(self.buffer)

    def sample(self, log):
        """Adds the newest estimate of each robot to log.estimates (nothing while none)."""
        for role, name in self.robots.items():
            try:
                t = self.buffer.lookup_transform(self.global_frame, f'{name}_tf/base_footprint',
                                                 rospy.Time(0))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException):
                continue
            q, p = t.transform.rotation, t.transform.translation
            yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
            log.add_estimate(role, t.header.stamp.to_sec(), p.x, p.y, yaw)
