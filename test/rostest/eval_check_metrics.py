#!/usr/bin/python3
"""rostest node: waits for the evaluator's /evaluation/summary and checks the metrics of
the synthetic run against its known values (leader_follower.evaluation.synthetic)."""
import json
import os
import unittest

import rospy
import rostest
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from leader_follower.evaluation.synthetic import EXPECTED


class TestEvaluatorOnStandIn(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('eval_check_metrics')
        timeout = rospy.get_param('~timeout', 45.0)
        cls.summary = json.loads(rospy.wait_for_message('/evaluation/summary', String,
                                                        timeout=timeout).data)
        cls.markers = rospy.wait_for_message('/evaluation/markers', MarkerArray, timeout=5.0)

    def test_outcome_names_the_failed_criterion_and_file(self):
        # Every room reached and the follower close, but the scripted run hits a wall.
        self.assertEqual(self.summary['outcome'], 'failed')
        self.assertEqual(self.summary['exit_status'], 1)
        failed = [f['criterion'] for f in self.summary['failed_criteria']]
        self.assertEqual(failed, ['collisions'])
        self.assertEqual(self.summary['errors'], [])
        path = self.summary['files']['metrics']
        with open(path) as stream:
            on_disk = json.load(stream)
        self.assertEqual(on_disk['rooms'], self.summary['rooms'])
        self.assertTrue(os.path.isfile(self.summary['files']['summary']))

    def test_metrics_match_the_script(self):
        m = self.summary
        self.assertEqual(m['rooms']['reached'], EXPECTED['rooms_reached'])
        self.assertAlmostEqual(m['leader_tour_time'], EXPECTED['tour_time'], delta=0.05)
        self.assertAlmostEqual(m['final_distance'], EXPECTED['final_distance'], delta=0.02)
        self.assertAlmostEqual(m['distance']['median'], 1.0, delta=0.02)
        self.assertEqual(m['tracking']['losses'], EXPECTED['losses'])
        self.assertAlmostEqual(m['tracking']['longest_loss'], EXPECTED['longest_loss'],
                               delta=0.1)
        self.assertEqual(m['collisions']['robot_wall'], EXPECTED['collisions_wall'])
        self.assertEqual(m['collisions']['robot_robot'], EXPECTED['collisions_robot'])
        self.assertAlmostEqual(m['mode_time']['explore'], 1.0, delta=0.1)
        # Over 1 s (settle_time) after the follower stopped at 33 s.
        self.assertAlmostEqual(m['sim_time']['end'], 34.0, delta=0.3)
        self.assertGreater(m['real_time_factor'], 1.0)

    def test_markers_show_rooms_and_collision(self):
        names = {(marker.ns, marker.text) for marker in self.markers.markers}
        self.assertIn(('room_names', 'kitchen'), names)
        self.assertIn(('room_names', 'bedroom'), names)
        spots = {marker.ns: len(marker.points) for marker in self.markers.markers}
        self.assertEqual(spots.get('collisions'), 2)
        self.assertEqual(spots.get('track_losses'), 1)


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'eval_check_metrics', TestEvaluatorOnStandIn)
