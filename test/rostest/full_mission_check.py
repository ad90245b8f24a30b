#!/usr/bin/python3
"""rostest node: the whole mission ends by itself and meets the bounds given as private
parameters; optionally it forces a loss of sight by detaching the leader's marker plates.
"""
import json
import unittest

import rosnode
import rospy
import rostest
from std_msgs.msg import String

from leader_follower.msg import FollowerMode, MarkerPlate, WorldState
from leader_follower.srv import AttachObject, DetachObject


class MarkerBlackout:
    """Detaches the leader's marker plates from `start` to `end` (sim time), then puts
    them back exactly as they were."""

    def __init__(self, start, end):
        self.start, self.end = start, end
        self.plates = {}
        self.done = False
        self.timer = rospy.Timer(rospy.Duration(0.1), self.tick)

    def tick(self, _):
        now = rospy.get_time()
        if not self.plates and self.start <= now < self.end:
            self.detach()
        elif self.plates and now >= self.end and not self.done:
            self.reattach()

    def detach(self):
        state = rospy.wait_for_message('/world/state', WorldState, timeout=5.0)
        detach = rospy.ServiceProxy('/world/detach_object', DetachObject)
        for plate in state.plates:
            if plate.parent_frame.startswith('leader_tf/'):
                self.plates[plate.name] = plate
                answer = detach(plate.name)
                assert answer.success, answer.message
        rospy.loginfo('full_mission_check: detached %s', ', '.join(self.plates))

    def reattach(self):
        attach = rospy.ServiceProxy('/world/attach_object', AttachObject)
        for plate in self.plates.values():
            answer = attach(MarkerPlate(**{k: getattr(plate, k) for k in plate.__slots__}))
            assert answer.success, answer.message
        rospy.loginfo('full_mission_check: re-attached %s', ', '.join(self.plates))
        self.done = True


class TestFullMission(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('full_mission_check')
        cls.modes = []
        rospy.Subscriber('/follower/mode', FollowerMode, cls.modes.append)
        blackout = rospy.get_param('~blackout', [])
        cls.blackout = MarkerBlackout(*blackout) if blackout else None
        summary = rospy.wait_for_message('/evaluation/summary', String,
                                         timeout=rospy.get_param('~timeout', 600.0))
        cls.summary = json.loads(summary.data)
        cls.nodes_at_end = set(rosnode.get_node_names())

    def test_mission_succeeded(self):
        why = {key: self.summary[key] for key in ('failed_criteria', 'errors', 'final_distance')}
        self.assertEqual(self.summary['outcome'], 'succeeded', why)
        rooms = self.summary['rooms']
        self.assertTrue(rooms['all_reached'], rooms)

    def test_no_collisions(self):
        collisions = self.summary['collisions']
        self.assertEqual(collisions['robot_robot'], 0, collisions)
        self.assertEqual(collisions['robot_wall'], 0, collisions)

    def test_final_distance(self):
        self.assertLessEqual(self.summary['final_distance'], rospy.get_param('~final_distance'))

    def test_following_while_the_leader_moves(self):
        if not rospy.has_param('~moving_p95'):
            self.skipTest('no distance bound for this run')
        p95 = self.summary['distance_leader_moving']['p95']
        self.assertLessEqual(p95, rospy.get_param('~moving_p95'))
        share = self.summary['tracking']['tracked_share']
        self.assertGreaterEqual(share, rospy.get_param('~tracked_share'))

    def test_every_node_ended_cleanly_or_is_still_up(self):
        expected = {'/world_simulator', '/map_server', '/leader/move_base', '/follower/move_base',
                    '/follower/camera', '/follower/aruco_detect', '/leader',
                    '/fiducial_broadcaster', '/evaluator'}
        self.assertFalse(expected - self.nodes_at_end, 'nodes that died during the run')
        self.assertEqual(self.modes[-1].mode, 'stopped')
        # mission.launch respawns the follower, so it stays up once stopped
        self.assertIn('/follower', self.nodes_at_end, 'the follower stays up, stopped')

    def test_loss_of_sight_recovered(self):
        if not self.blackout:
            self.skipTest('no blackout in this run')
        start, end = self.blackout.start, self.blackout.end
        during = [m.mode for m in self.modes if start <= m.header.stamp.to_sec() <= end + 60]
        self.assertTrue(self.blackout.done)
        sequence = [mode for i, mode in enumerate(during) if i == 0 or during[i - 1] != mode]
        # lost near, the follower turns first; lost farther, it explores along the trail
        self.assertTrue({'rotate_search', 'explore'} & set(sequence), sequence)
        self.assertIn('explore', sequence)
        explore = sequence.index('explore')
        self.assertNotIn('detect_follow', sequence[1:explore], sequence)
        self.assertIn('detect_follow', sequence[explore:])


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'full_mission_check', TestFullMission)
