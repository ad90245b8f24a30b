#!/usr/bin/python3
"""rostest: every /world/* service, each with its failure answers."""
import re
import functools
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Pose2D, Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Trigger

from leader_follower.msg import ContactEvent, MarkerPlate, WorldState
from leader_follower.srv import AttachObject, DetachObject, SetRobotPose, StepSimulation

import wall_wait

wait_for = functools.partial(wall_wait.wait_for, limit=30.0)


def plate(name='leader_marker_front', frame='leader_tf/base_footprint', **fields):
    msg = MarkerPlate(name=name, parent_frame=frame, dictionary=0, marker_id=0, size=0.15,
                      border=0.02)
    msg.offset.position.x, msg.offset.position.z = -0.04, 0.30
    msg.offset.orientation.w = 1.0
    for key, value in fields.items():
        setattr(msg, key, value)
    return msg


class WorldServicesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('world_services_check')
        names = ('attach_object', 'detach_object', 'set_robot_pose', 'step', 'pause',
                 'unpause', 'reset')
        for name in names:
            rospy.wait_for_service('/world/' + name, 30.0)
        cls.attach = rospy.ServiceProxy('/world/attach_object', AttachObject)
        cls.detach = rospy.ServiceProxy('/world/detach_object', DetachObject)
        cls.set_pose = rospy.ServiceProxy('/world/set_robot_pose', SetRobotPose)
        cls.step = rospy.ServiceProxy('/world/step', StepSimulation)
        cls.pause = rospy.ServiceProxy('/world/pause', Trigger)
        cls.unpause = rospy.ServiceProxy('/world/unpause', Trigger)
        cls.reset = rospy.ServiceProxy('/world/reset', Trigger)
        cls.state = None
        cls.truth = None
        cls.contacts = []
        cls.subs = [rospy.Subscriber('/world/state', WorldState, cls.on_state),
                    rospy.Subscriber('/leader/ground_truth', Odometry, cls.on_truth),
                    rospy.Subscriber('/world/contacts', ContactEvent, cls.contacts.append)]
        wait_for(lambda: cls.state is not None and cls.truth is not None, 'the world state')

    @classmethod
    def on_state(cls, msg):
        cls.state = msg

    @classmethod
    def on_truth(cls, msg):
        cls.truth = msg

    def test_1_step_only_while_paused(self):
        answer = self.step(10)
        self.assertFalse(answer.success)
        self.assertIn('pause', answer.message)
        answer = self.pause()
        self.assertTrue(answer.success)
        self.assertTrue(self.pause().success)
        # paused at a tick whose /clock is out (in lockstep too, between two /clock messages)
        before = float(re.fullmatch(r'paused at t = ([0-9.]+) s', answer.message).group(1))
        wait_for(lambda: abs(rospy.get_time() - before) < 1e-6, 'the clock at the pause')
        self.assertFalse(self.step(0).success)
        answer = self.step(37)
        self.assertTrue(answer.success, answer.message)
        wait_for(lambda: rospy.get_time() >= before + 0.37 - 1e-6, 'the clock after the step')
        time.sleep(0.3)  # a paused clock must not move on its own (wall time on purpose)
        self.assertAlmostEqual(rospy.get_time(), before + 0.37, delta=1e-6)
        self.assertTrue(self.unpause().success)
        wait_for(lambda: rospy.get_time() > before + 1.0, 'the clock after unpause')

    def test_2_set_robot_pose(self):
        answer = self.set_pose('ghost', Pose2D(1.0, 1.0, 0.0))
        self.assertFalse(answer.success)
        self.assertIn("unknown robot 'ghost'", answer.message)
        answer = self.set_pose('leader', Pose2D(4.0, 1.0, 0.0))
        self.assertFalse(answer.success)
        self.assertIn("overlaps robot 'follower'", answer.message)
        answer = self.set_pose('leader', Pose2D(-12.0, -12.0, 0.0))
        self.assertFalse(answer.success)
        self.assertIn('inside a wall', answer.message)
        answer = self.set_pose('leader', Pose2D(5.5, 1.0, 1.0))
        self.assertTrue(answer.success, answer.message)
        wait_for(lambda: abs(self.truth.pose.pose.position.x - 5.5) < 1e-4, 'the new pose')

    def test_3_reset(self):
        self.assertTrue(self.set_pose('leader', Pose2D(5.5, 1.0, 1.0)).success)
        self.assertTrue(self.reset().success)
        wait_for(lambda: abs(self.truth.pose.pose.position.x - 5.0) < 1e-4
                 and abs(self.truth.pose.pose.orientation.z) < 1e-6, 'the start pose')

    def test_4_attach_and_detach(self):
        answer = self.attach(plate())
        self.assertTrue(answer.success, answer.message)
        wait_for(lambda: [p.name for p in self.state.plates] == ['leader_marker_front'],
                 'the plate in /world/state')
        shown = self.state.plates[0]
        self.assertEqual(shown.parent_frame, 'leader_tf/base_footprint')
        self.assertAlmostEqual(shown.offset.position.z, 0.30)
        self.assertAlmostEqual(shown.size, 0.15)
        failures = {
            'is attached': plate(),
            "unknown robot 'ghost'": plate('p1', 'ghost_tf/base_link'),
            'unknown frame': plate('p2', 'leader_tf/wheel_left_link'),
            'size = 0': plate('p3', size=0.0),
            'border = -1': plate('p4', border=-1.0),
            'dictionary = 42': plate('p5', dictionary=42),
            'has ids 0..49': plate('p6', marker_id=50),
        }
        for reason, bad in failures.items():
            answer = self.attach(bad)
            self.assertFalse(answer.success, reason)
            self.assertIn(reason, answer.message)
        answer = self.detach('nothing')
        self.assertFalse(answer.success)
        self.assertIn("no object named 'nothing'", answer.message)
        self.assertTrue(self.detach('leader_marker_front').success)
        wait_for(lambda: not self.state.plates, 'the plate to leave /world/state')

    def test_5_contact_event_names_both_robots(self):
        self.assertTrue(self.reset().success)
        pub = rospy.Publisher('/leader/cmd_vel', Twist, queue_size=1)
        wait_for(lambda: pub.get_num_connections() > 0, 'the simulator on /leader/cmd_vel')
        twist = Twist()
        twist.linear.x = -0.26  # backwards into the follower, 0.72 m behind
        rate = rospy.Rate(10)
        until = rospy.get_time() + 30.0
        while not self.contacts and rospy.get_time() < until and not rospy.is_shutdown():
            pub.publish(twist)
            rate.sleep()
        self.assertEqual([(c.body_a, c.body_b) for c in self.contacts], [('leader', 'follower')])
        self.assertAlmostEqual(self.contacts[0].point.x, 4.08, delta=0.05)
        self.assertEqual(self.contacts[0].header.frame_id, 'map')
        self.assertTrue(self.reset().success)


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'world_services', WorldServicesTest)
