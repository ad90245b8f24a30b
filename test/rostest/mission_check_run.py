#!/usr/bin/python3
"""Watches a mission run (stand-in or real world) and checks the follower's behaviour.

~expect: 'tour' (follow all the way, stop at the end) or 'search' (also lose the marker
to stale images, rotate&search, explore and re-acquire); ~rooms: the tour's rooms;
~wall_limit: s of wall time to wait for the end (below the .test's time-limit).
"""
import math
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry

from leader_follower.msg import FollowerMode, MissionState, WorldState

MIN_CENTRE_DISTANCE = 0.35   # m; two Waffles touch below about 0.29 m centre to centre


class MissionRun(unittest.TestCase):
    def setUp(self):
        self.modes, self.rooms, self.plates = [], [], []
        self.pose = {}
        self.min_distance, self.distance = math.inf, None
        rospy.Subscriber('/follower/mode', FollowerMode, self.on_mode)
        rospy.Subscriber('/leader/mission_state', MissionState, self.on_state)
        rospy.Subscriber('/world/state', WorldState, self.on_world)
        for robot in ('leader', 'follower'):
            rospy.Subscriber('/%s/ground_truth' % robot, Odometry, self.on_odom, robot)

    def on_mode(self, msg):
        self.modes.append((msg.mode, msg.reason))

    def on_state(self, msg):
        self.rooms.append((msg.room, msg.ended))

    def on_world(self, msg):
        self.plates = [p.name for p in msg.plates]

    def on_odom(self, msg, robot):
        self.pose[robot] = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        if len(self.pose) == 2:
            (lx, ly), (fx, fy) = self.pose['leader'], self.pose['follower']
            self.distance = math.hypot(lx - fx, ly - fy)
            self.min_distance = min(self.min_distance, self.distance)

    def wait_for_stop(self):
        deadline = time.monotonic() + rospy.get_param('~wall_limit', 140.0)
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if self.modes and self.modes[-1][0] == 'stopped':
                return
            time.sleep(0.1)
        self.fail('the follower never stopped; modes: %s; rooms: %s' % (self.modes, self.rooms))

    def test_run(self):
        self.wait_for_stop()
        rospy.loginfo('mission_check_run: closest %.2f m, final %.2f m apart, %d mode changes',
                      self.min_distance, self.distance, len(self.modes) - 1)
        names = [mode for mode, _ in self.modes]
        final_reason = self.modes[-1][1]
        rooms = rospy.get_param('~rooms', ['east', 'north', 'faraway', 'west'])
        self.assertEqual([r for r, _ in self.rooms], rooms + ['end'])
        self.assertTrue(self.rooms[-1][1])
        self.assertEqual(rospy.get_param('/leader_goal'), ['end', []])
        self.assertIn('caught up', final_reason)
        self.assertLessEqual(self.distance, 1.2 + 0.1)
        self.assertGreaterEqual(self.min_distance, MIN_CENTRE_DISTANCE, self.modes)
        self.assertEqual(sorted(self.plates), ['leader_marker_back', 'leader_marker_front',
                                               'leader_marker_left', 'leader_marker_right'])
        if rospy.get_param('~expect') == 'search':
            lost = min(names.index(mode) for mode in ('rotate_search', 'explore')
                       if mode in names)
            self.assertRegex(self.modes[lost][1], r'^(marker lost|no marker seen)',
                             self.modes[lost])
            explore = names.index('explore', lost)
            self.assertIn('detect_follow', [mode for mode, _ in self.modes[explore:]],
                          self.modes)


if __name__ == '__main__':
    rospy.init_node('mission_check_run')
    rostest.rosrun('leader_follower', 'mission_check_run', MissionRun)
