#!/usr/bin/python3
"""rostest: amcl tracks the leader, loses it to a teleport, and finds it again after
global_localization while the robot turns in place."""
import math
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Pose2D, PoseWithCovarianceStamped, Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty

from leader_follower.srv import SetRobotPose

from wall_wait import wait_for

KITCHEN = (-1.7, -2.2, 0.5)
LIVINGROOM = (6.5, -2.5, 2.0)
POSITION_TOLERANCE = 0.15  # m
YAW_TOLERANCE = math.radians(5.0)


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class KidnappedRobotTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('localization_kidnapped_check')
        cls.recovery_time = rospy.get_param('~recovery_time', 30.0)
        cls.truth = None
        cls.amcl_pose = None
        cls.tf = tf2_ros.Buffer(rospy.Duration(10.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.subs = [rospy.Subscriber('/leader/ground_truth', Odometry, cls.on_truth),
                    rospy.Subscriber('/leader/amcl_pose', PoseWithCovarianceStamped,
                                     cls.on_amcl_pose)]
        cls.cmd = rospy.Publisher('/leader/cmd_vel', Twist, queue_size=1)
        cls.initial_pose = rospy.Publisher('/leader/initialpose', PoseWithCovarianceStamped,
                                           queue_size=1, latch=True)
        for name in ('/world/set_robot_pose', '/leader/global_localization',
                     '/leader/request_nomotion_update'):
            rospy.wait_for_service(name, 30.0)
        cls.set_pose = rospy.ServiceProxy('/world/set_robot_pose', SetRobotPose)
        cls.global_localization = rospy.ServiceProxy('/leader/global_localization', Empty)
        cls.nomotion = rospy.ServiceProxy('/leader/request_nomotion_update', Empty)

    @classmethod
    def on_truth(cls, msg):
        p = msg.pose.pose
        cls.truth = (p.position.x, p.position.y, yaw_of(p.orientation))

    @classmethod
    def on_amcl_pose(cls, msg):
        cls.amcl_pose = msg

    def error(self):
        """(position m, yaw rad) of tf map -> leader_tf/base_footprint against ground truth."""
        try:
            t = self.tf.lookup_transform('map', 'leader_tf/base_footprint', rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException):
            return math.inf, math.inf
        x, y, yaw = self.truth
        p = t.transform.translation
        return (math.hypot(p.x - x, p.y - y),
                abs(math.remainder(yaw_of(t.transform.rotation) - yaw, 2 * math.pi)))

    def located(self):
        position, yaw = self.error()
        return position < POSITION_TOLERANCE and yaw < YAW_TOLERANCE

    def nomotion_accepted(self):
        """request_nomotion_update answers an error until amcl has its map."""
        try:
            self.nomotion()
            return True
        except rospy.ServiceException:
            return False

    def test_kidnapped_robot_is_found_again(self):
        wait_for(lambda: self.truth is not None, 'ground truth')
        wait_for(self.nomotion_accepted, 'amcl to take its map (request_nomotion_update)')
        wait_for(lambda: self.amcl_pose is not None, 'amcl_pose')
        wait_for(self.located, 'the first estimate at the start pose')

        answer = self.set_pose('leader', Pose2D(*KITCHEN))
        self.assertTrue(answer.success, answer.message)
        wait_for(lambda: math.hypot(self.truth[0] - KITCHEN[0], self.truth[1] - KITCHEN[1])
                 < 0.01, 'the teleport')
        self.nomotion()
        wait_for(lambda: not self.located(), 'amcl to see the robot is elsewhere', 10.0)
        self.global_localization()
        start = rospy.get_time()
        turn = Twist()
        turn.angular.z = 0.6
        found_at, held_since = None, None
        while rospy.get_time() - start < self.recovery_time and not rospy.is_shutdown():
            self.cmd.publish(turn)
            now = rospy.get_time()
            if self.located():
                held_since = now if held_since is None else held_since
                if now - held_since >= 2.0:  # held for 2 s (10 scans)
                    found_at = held_since - start
                    break
            else:
                held_since = None
            rospy.sleep(0.05)
        self.cmd.publish(Twist())
        position, yaw = self.error()
        self.assertIsNotNone(found_at, f'not found within {self.recovery_time} s of sim time: '
                             f'error {position:.2f} m, {math.degrees(yaw):.1f} deg')
        rospy.loginfo(f'kidnapped robot found {found_at:.1f} s after global_localization')

        # Kidnapped again, and told where it is (rviz's "2D Pose Estimate").
        answer = self.set_pose('leader', Pose2D(*LIVINGROOM))
        self.assertTrue(answer.success, answer.message)
        wait_for(lambda: math.hypot(self.truth[0] - LIVINGROOM[0],
                                    self.truth[1] - LIVINGROOM[1]) < 0.01, 'the teleport')
        msg = PoseWithCovarianceStamped()
        msg.header.frame_id = 'map'
        msg.pose.pose.position.x, msg.pose.pose.position.y = LIVINGROOM[:2]
        msg.pose.pose.orientation.z = math.sin(LIVINGROOM[2] / 2.0)
        msg.pose.pose.orientation.w = math.cos(LIVINGROOM[2] / 2.0)
        msg.pose.covariance[0] = msg.pose.covariance[7] = 0.01
        msg.pose.covariance[35] = 0.01
        self.initial_pose.publish(msg)
        wait_for(lambda: self.amcl_pose.header.stamp.to_sec() > rospy.get_time() - 1.0
                 and math.hypot(self.amcl_pose.pose.pose.position.x - LIVINGROOM[0],
                                self.amcl_pose.pose.pose.position.y - LIVINGROOM[1]) < 0.3,
                 'amcl_pose at the initial pose', 20.0)
        wait_for(self.located, 'the estimate at the initial pose', 20.0)


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'localization_kidnapped', KidnappedRobotTest)
