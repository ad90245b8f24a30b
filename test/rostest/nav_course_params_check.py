#!/usr/bin/python3
"""rostest: move_base with course-style parameter files does what those files set."""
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

from move_base_goal import goal_at
from wall_wait import wait_for

OCCUPIED = (4.725, 1.975)  # an occupied cell of the small house's map


class Robot:
    def __init__(self, name):
        self.truth, self.cmds, self.travelled = None, [], 0.0
        rospy.Subscriber(f'/{name}/ground_truth', Odometry, self.on_truth)
        rospy.Subscriber(f'/{name}/cmd_vel', Twist, lambda m: self.cmds.append(m.linear.x))
        self.client = actionlib.SimpleActionClient(f'/{name}/move_base', MoveBaseAction)
        wait_for(lambda: self.client.wait_for_server(rospy.Duration(0.1)), name + "'s move_base")
        wait_for(lambda: self.truth is not None, name + "'s ground truth")

    def on_truth(self, msg):
        if self.truth is not None:
            a, b = self.truth.pose.pose.position, msg.pose.pose.position
            self.travelled += math.hypot(b.x - a.x, b.y - a.y)
        self.truth = msg

    def position(self):
        p = self.truth.pose.pose.position
        return p.x, p.y

    def speed(self):
        return math.hypot(self.truth.twist.twist.linear.x, self.truth.twist.twist.linear.y)

    def done(self):
        return self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE)


class CourseParamsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('nav_course_params_check')
        cls.leader = Robot('leader')
        cls.follower = Robot('follower')

    def test_1_the_leaders_max_vel_x_holds(self):
        self.assertAlmostEqual(rospy.get_param('/leader/move_base/DWAPlannerROS/max_vel_x'), 0.18)
        leader = self.leader
        leader.client.send_goal(goal_at(7.0, 2.0))
        top = 0.0
        while not leader.done():
            top = max(top, leader.speed())
            time.sleep(0.02)
        self.assertEqual(leader.client.get_state(), GoalStatus.SUCCEEDED,
                         leader.client.get_goal_status_text())
        self.assertLessEqual(max(leader.cmds), 0.18 + 1e-6)
        self.assertGreater(top, 0.15)  # it does drive at about its limit

    def test_2_a_goal_in_an_obstacle_waits_for_patience_and_recoveries(self):
        leader = self.leader
        patience = rospy.get_param('/leader/move_base/planner_patience')
        behaviours = [b['name'] for b in rospy.get_param('/leader/move_base/recovery_behaviors')]
        start = rospy.get_time()
        leader.client.send_goal(goal_at(*OCCUPIED))
        # The course's follower waits 0.5 s for a result: the goal is still being served.
        self.assertFalse(leader.client.wait_for_result(rospy.Duration(0.5)))
        self.assertEqual(leader.client.get_state(), GoalStatus.ACTIVE)
        wait_for(leader.done, 'the goal to end')
        elapsed = rospy.get_time() - start
        text = leader.client.get_goal_status_text()
        self.assertEqual(leader.client.get_state(), GoalStatus.ABORTED, text)
        self.assertIn('goal is in an obstacle', text)
        self.assertIn('planner_patience', text)
        self.assertIn(', '.join(behaviours), text)
        # planner_patience before the first behaviour and after each one (the turn of
        # rotate_recovery ends early where it would collide).
        self.assertGreater(elapsed, (len(behaviours) + 1) * patience)
        rospy.loginfo('goal in an obstacle aborted after %.1f s of sim time: %s', elapsed, text)

    def test_3_a_client_cancelling_and_resending_every_half_second_covers_the_way(self):
        follower = self.follower
        goal = (1.5, 1.0)  # behind it: it turns on the spot first
        start = rospy.get_time()
        travelled = follower.travelled
        max_vel_x = rospy.get_param('/follower/move_base/DWAPlannerROS/max_vel_x')
        distance = math.dist(follower.position(), goal)
        # The course's follower loop: send, wait 0.5 s, cancel unless it finished, send again.
        ended = False
        while not ended and rospy.get_time() - start < 3 * distance / max_vel_x:
            follower.client.send_goal(goal_at(*goal))
            ended = follower.client.wait_for_result(rospy.Duration(0.5))
            if not ended:
                follower.client.cancel_goal()
        elapsed = rospy.get_time() - start
        covered = follower.travelled - travelled
        rospy.loginfo('cancel-and-resend client: %.2f m of %.2f m in %.1f s of sim time '
                      '(max_vel_x %.2f m/s)', covered, distance, elapsed, max_vel_x)
        self.assertTrue(ended, 'the goal never finished')
        self.assertEqual(follower.client.get_state(), GoalStatus.SUCCEEDED,
                         follower.client.get_goal_status_text())
        self.assertLess(math.dist(follower.position(), goal), 0.15)
        self.assertGreater(covered, 0.9 * distance)
        # At speed: the whole way in less than twice the time at max_vel_x, plus the turn.
        self.assertLess(elapsed, 2.0 * distance / max_vel_x + 5.0)
        # Cancel stops the robot.
        follower.client.send_goal(goal_at(3.5, 1.0))
        wait_for(lambda: follower.speed() > 0.05 or follower.done(), 'the follower to move')
        follower.client.cancel_goal()
        wait_for(lambda: follower.speed() < 0.01, 'the follower to stop')


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'nav_course_params', CourseParamsTest)
