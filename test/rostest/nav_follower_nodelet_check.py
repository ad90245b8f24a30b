#!/usr/bin/python3
"""rostest: the follower's move_base nodelet follows a goal re-sent at 5 Hz without stopping."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.msg import Odometry

from move_base_goal import goal_facing
from wall_wait import wait_for

NS = '/follower'


class FollowerNodeletTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('nav_follower_nodelet_check')
        cls.truth = None
        cls.cmds = []
        rospy.Subscriber(NS + '/ground_truth', Odometry, cls.on_truth)
        rospy.Subscriber(NS + '/cmd_vel', Twist, lambda m: cls.cmds.append(m.linear.x))
        cls.client = actionlib.SimpleActionClient(NS + '/move_base', MoveBaseAction)
        wait_for(lambda: cls.client.wait_for_server(rospy.Duration(0.1)), 'the action server')
        wait_for(lambda: cls.truth is not None, 'ground truth')

    @classmethod
    def on_truth(cls, msg):
        cls.truth = msg

    def speed(self):
        return math.hypot(self.truth.twist.twist.linear.x, self.truth.twist.twist.linear.y)

    def test_goals_resent_at_5_hz_keep_it_moving_then_it_arrives(self):
        # A goal sliding from (3.0, 1.0) to (1.5, 1.0) at 0.2 m/s, re-sent every 0.2 s: it
        # stays ahead of the robot (which first turns around), so the robot never arrives.
        start = rospy.get_time()
        speeds, moving = [], False
        wait_for(lambda: self.client.get_state() is not None, 'the client')
        for k in range(38):
            self.client.send_goal(goal_facing(3.0 - min(1.5, 0.2 * 0.2 * k), 1.0, math.pi))
            until = start + 0.2 * (k + 1)
            while rospy.get_time() < until:
                moving = moving or self.speed() > 0.1
                if moving:
                    speeds.append(self.speed())
                time.sleep(0.005)
        self.assertTrue(moving, "the follower never drove")
        rospy.loginfo('re-sent goals: %d speed samples while moving, min %.3f m/s', len(speeds),
                      min(speeds))
        self.assertGreater(len(speeds), 100)
        self.assertGreater(min(speeds), 0.03, 'the follower stopped between re-sent goals')
        wait_for(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                 'the last goal to end')
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED,
                         self.client.get_goal_status_text())
        # The follower's own limit (navigation_follower.yaml), faster than the leader's 0.18.
        self.assertGreater(max(self.cmds), 0.19)
        self.assertLessEqual(max(self.cmds), 0.26 + 1e-6)


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'nav_follower_nodelet', FollowerNodeletTest)
