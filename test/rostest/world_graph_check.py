#!/usr/bin/python3
"""rostest: the simulator's topics, rates (sim time), tf tree and cmd_vel timeout, and a
course-style robot (tf1 lookups, Twist on /follower/cmd_vel) that moves and is seen moving."""
import functools
import math
import unittest

import numpy as np
import rospy
import rostest
import tf
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan

from leader_follower._core import waffle
from leader_follower.msg import WorldState

import wall_wait

ROBOTS = ('leader', 'follower')
FRAMES = ('odom', 'base_footprint', 'base_link', 'base_scan', 'camera_rgb_frame',
          'camera_rgb_optical_frame')
WALL_LIMIT = 30.0  # s of wall time any single condition may take


wait_for = functools.partial(wall_wait.wait_for, limit=WALL_LIMIT)


class StampCounter:
    def __init__(self, topic, msg_type):
        self.stamps = []
        self.sub = rospy.Subscriber(topic, msg_type, self.on_msg, queue_size=1000)

    def on_msg(self, msg):
        stamp = msg.clock if isinstance(msg, Clock) else msg.header.stamp
        self.stamps.append(stamp.to_sec())

    def rate(self, start, end):
        return sum(1 for s in self.stamps if start <= s < end) / (end - start)


class WorldGraphTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('world_graph_check')
        cls.tf1 = tf.TransformListener()
        cls.buffer = tf2_ros.Buffer()
        cls.tf2 = tf2_ros.TransformListener(cls.buffer)
        cls.truth = {}
        cls.truth_subs = [
            rospy.Subscriber('/%s/ground_truth' % robot, Odometry, cls.on_truth, robot)
            for robot in ROBOTS]
        wait_for(lambda: len(cls.truth) == len(ROBOTS), 'ground truth of every robot')

    @classmethod
    def on_truth(cls, msg, robot):
        cls.truth[robot] = msg

    def ground_truth(self, robot):
        return self.truth[robot]

    def test_1_rates_in_sim_time(self):
        # /clock at ~clock_rate (10 Hz), not at every 100 Hz tick
        counters = {'/clock': (StampCounter('/clock', Clock), 10.0),
                    '/world/state': (StampCounter('/world/state', WorldState), 50.0)}
        for robot in ROBOTS:
            counters['/%s/odom' % robot] = (StampCounter('/%s/odom' % robot, Odometry), 50.0)
            counters['/%s/scan' % robot] = (StampCounter('/%s/scan' % robot, LaserScan), 5.0)
            counters['/%s/ground_truth' % robot] = (
                StampCounter('/%s/ground_truth' % robot, Odometry), 50.0)
        wait_for(lambda: rospy.get_time() > 0.0, 'the first /clock')
        start = rospy.get_time() + 1.0
        end = start + 4.0
        wait_for(lambda: rospy.get_time() > end + 0.5, '5.5 s of sim time')
        for topic, (counter, expected) in counters.items():
            self.assertAlmostEqual(counter.rate(start, end), expected, delta=0.1 * expected,
                                   msg=topic)

    def test_2_scan_and_odom_content(self):
        scan = rospy.wait_for_message('/leader/scan', LaserScan, WALL_LIMIT)
        self.assertEqual(scan.header.frame_id, 'leader_tf/base_scan')
        self.assertEqual(len(scan.ranges), 360)
        self.assertAlmostEqual(scan.range_min, 0.12, places=5)
        self.assertAlmostEqual(scan.range_max, 3.5, places=5)
        self.assertTrue(any(scan.range_min <= r <= scan.range_max for r in scan.ranges))
        # The leader's laser sees the follower behind it: 5 - 0.064 - (4 + 0.077) m, with the
        # LDS-01's range noise (sd 0.01 m, on by default): four standard deviations.
        self.assertAlmostEqual(scan.ranges[180], 0.859, delta=0.04)
        odom = rospy.wait_for_message('/follower/odom', Odometry, WALL_LIMIT)
        self.assertEqual(odom.header.frame_id, 'follower_tf/odom')
        self.assertEqual(odom.child_frame_id, 'follower_tf/base_footprint')
        grid = rospy.wait_for_message('/map', OccupancyGrid, WALL_LIMIT)
        self.assertEqual((grid.info.width, grid.info.height), (500, 500))
        self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)

    def test_3_tf_tree_connected_for_both_robots(self):
        for robot in ROBOTS:
            for frame in FRAMES:
                child = '%s_tf/%s' % (robot, frame)
                wait_for(lambda: self.buffer.can_transform('map', child, rospy.Time(0)),
                         'tf2 map -> ' + child)
                self.tf1.waitForTransform('/map', '/' + child, rospy.Time(0),
                                          rospy.Duration(WALL_LIMIT))
        xyz, _ = self.tf1.lookupTransform('/map', '/leader_tf/base_link', rospy.Time(0))
        self.assertAlmostEqual(xyz[2], 0.010, places=6)
        optical = self.buffer.lookup_transform('follower_tf/base_footprint',
                                               'follower_tf/camera_rgb_optical_frame',
                                               rospy.Time(0))
        t = optical.transform.translation
        np.testing.assert_allclose((t.x, t.y, t.z), waffle.camera_in_base, atol=1e-6)

    def test_4_course_robot_moves_and_is_seen_moving(self):
        self.tf1.waitForTransform('/map', '/follower_tf/base_link', rospy.Time(0),
                                  rospy.Duration(WALL_LIMIT))
        before, _ = self.tf1.lookupTransform('/map', '/follower_tf/base_link', rospy.Time(0))
        pub = rospy.Publisher('/follower/cmd_vel', Twist, queue_size=1)
        wait_for(lambda: pub.get_num_connections() > 0, 'the simulator on /follower/cmd_vel')
        twist = Twist()
        twist.angular.z = 0.5
        rate = rospy.Rate(10)
        until = rospy.get_time() + 2.0
        while rospy.get_time() < until and not rospy.is_shutdown():
            pub.publish(twist)
            rate.sleep()
        wait_for(lambda: abs(self.ground_truth('follower').twist.twist.angular.z) < 1e-3,
                 'the follower to stop turning')
        _, quat = self.tf1.lookupTransform('/map', '/follower_tf/base_link', rospy.Time(0))
        yaw = tf.transformations.euler_from_quaternion(quat)[2]
        after, _ = self.tf1.lookupTransform('/map', '/follower_tf/base_link', rospy.Time(0))
        self.assertGreater(yaw, 0.7)
        self.assertAlmostEqual(after[0], before[0], delta=0.01)

    def test_5_cmd_vel_timeout_stops_after_half_a_second(self):
        pub = rospy.Publisher('/leader/cmd_vel', Twist, queue_size=1)
        wait_for(lambda: pub.get_num_connections() > 0, 'the simulator on /leader/cmd_vel')
        start_x = self.ground_truth('leader').pose.pose.position.x
        twist = Twist()
        twist.linear.x = 0.2
        pub.publish(twist)
        wait_for(lambda: self.ground_truth('leader').twist.twist.linear.x > 0.19,
                 'the leader to drive')
        moving_since = rospy.get_time()
        wait_for(lambda: abs(self.ground_truth('leader').twist.twist.linear.x) < 1e-3,
                 'the leader to stop')
        self.assertGreater(rospy.get_time() - moving_since, 0.3)
        self.assertLess(rospy.get_time() - moving_since, 0.8)
        moved = self.ground_truth('leader').pose.pose.position.x - start_x
        self.assertAlmostEqual(moved, 0.1, delta=0.02)
        self.assertTrue(math.isfinite(moved))


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'world_graph', WorldGraphTest)
