#!/usr/bin/python3
"""rostest: /clock advances at the configured real-time factor (within 20 %), or, with
factor 0, faster than ~min_factor."""
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock


class WorldClockTest(unittest.TestCase):
    def test_clock_advances_at_the_factor(self):
        rospy.init_node('world_clock_check')
        expected = rospy.get_param('~expected_factor', 0.0)
        min_factor = rospy.get_param('~min_factor', 0.0)
        rospy.wait_for_message('/clock', Clock, 30.0)
        sim_start, wall_start = rospy.get_time(), time.monotonic()
        while time.monotonic() - wall_start < 5.0:
            time.sleep(0.05)
        factor = (rospy.get_time() - sim_start) / (time.monotonic() - wall_start)
        if expected > 0.0:
            self.assertAlmostEqual(factor, expected, delta=0.2 * expected)
        else:
            self.assertGreater(factor, min_factor)


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'world_clock', WorldClockTest)
