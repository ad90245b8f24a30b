#!/usr/bin/python3
"""rostest: drive the leader like teleop (turn, forward, turn), save with map_builder, and
compare the saved map with the quick-test room cell by cell."""
import os
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import Twist
from std_srvs.srv import Trigger

from leader_follower import _core


class WorldMapBuilderTest(unittest.TestCase):
    def drive(self, pub, v, w, seconds):
        twist = Twist()
        twist.linear.x, twist.angular.z = v, w
        rate = rospy.Rate(10)
        until = rospy.get_time() + seconds
        while rospy.get_time() < until and not rospy.is_shutdown():
            pub.publish(twist)
            rate.sleep()

    def test_teleop_map_matches_the_room(self):
        rospy.init_node('world_map_builder_check')
        output = rospy.get_param('~output')
        source = _core.load_occupancy_map(rospy.get_param('~source'))
        rospy.wait_for_service('/map_builder/save', 30.0)
        pub = rospy.Publisher('/leader/cmd_vel', Twist, queue_size=1)
        rospy.wait_for_message('/leader/scan', rospy.AnyMsg, 30.0)
        self.drive(pub, 0.0, 1.0, 7.0)   # a full turn where it stands
        self.drive(pub, 0.2, 0.0, 10.0)  # 2 m towards the far wall
        self.drive(pub, 0.0, 1.0, 7.0)   # and a full turn there, so no corner is left unseen
        answer = rospy.ServiceProxy('/map_builder/save', Trigger)()
        self.assertTrue(answer.success, answer.message)
        self.assertTrue(os.path.exists(output))
        built = _core.load_occupancy_map(output)
        self.assertEqual((built.width, built.height), (source.width, source.height))
        b, s = built.data, source.data
        free = b == 0
        self.assertGreater(free.sum(), 0.9 * (s == 0).sum())
        # A ray grazing a wall's corner may clear that wall cell; any cell cleared by mistake
        # must lie on the wall's free side, never inside a wall or outside the room.
        source_free = s == 0
        next_to_free = np.zeros_like(source_free)
        next_to_free[1:, :] |= source_free[:-1, :]
        next_to_free[:-1, :] |= source_free[1:, :]
        next_to_free[:, 1:] |= source_free[:, :-1]
        next_to_free[:, :-1] |= source_free[:, 1:]
        wrongly_free = free & ~source_free
        self.assertEqual(int(np.sum(wrongly_free & ~next_to_free)), 0)
        self.assertLessEqual(int(np.sum(wrongly_free)), 5)
        occupied = b == 100
        self.assertGreater(occupied.sum(), 300)
        # Occupied cells the room does not have: the follower, which stands at (1, 1) with its
        # footprint x in [0.795, 1.077], y in [0.855, 1.145], as gmapping would map it, and
        # at most a few cells on a wall's edge (a beam ending on a corner).
        source_wall = s == 100
        next_to_wall = np.zeros_like(source_wall)
        next_to_wall[1:, :] |= source_wall[:-1, :]
        next_to_wall[:-1, :] |= source_wall[1:, :]
        next_to_wall[:, 1:] |= source_wall[:, :-1]
        next_to_wall[:, :-1] |= source_wall[:, 1:]
        rows, cols = np.nonzero(occupied & ~source_wall)
        follower_cells, edge_cells = 0, 0
        for row, col in zip(rows, cols):
            x, y = built.cell_to_world(int(col), int(row))
            if 0.74 < x < 1.13 and 0.80 < y < 1.20:
                follower_cells += 1
            else:
                self.assertTrue(next_to_wall[row, col], 'stray wall at %.2f, %.2f' % (x, y))
                edge_cells += 1
        self.assertLessEqual(edge_cells, 5)
        self.assertGreater(follower_cells, 3)  # the follower was seen


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'world_map_builder', WorldMapBuilderTest)
