#!/usr/bin/python3
"""rostest node: the run ends with the expected outcome and names its reason. Optionally
kills a node with SIGKILL first (a crash, not a clean shutdown), once the sim time is
~kill_at or later, the node is up and the evaluator has had time to see it up; or pauses
the world (/world/pause) at ~pause_at and leaves it paused."""
import json
import os
import signal
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest
from std_msgs.msg import String
from std_srvs.srv import Trigger

WATCH_SETTLE = 5.0  # s of wall time the evaluator runs before the kill (it probes each 1 s)


def kill_node(master, name):
    address = master.lookupNode(name)
    _, _, pid = xmlrpc.client.ServerProxy(address).getPid('/outcome_check')
    os.kill(pid, signal.SIGKILL)
    rospy.loginfo('outcome_check: killed %s (pid %d)', name, pid)


class TestOutcome(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('outcome_check')
        victim, kill_at = rospy.get_param('~kill_node', ''), rospy.get_param('~kill_at', 0.0)
        if victim:
            master = rosgraph.Master('/outcome_check')
            evaluator_seen = None  # wall time: its node watch must have seen the victim up
            while not rospy.is_shutdown():
                nodes = rosnode.get_node_names()
                if evaluator_seen is None and '/evaluator' in nodes:
                    evaluator_seen = time.monotonic()
                if (rospy.get_time() >= kill_at and victim in nodes and evaluator_seen
                        is not None and time.monotonic() - evaluator_seen > WATCH_SETTLE):
                    break
                time.sleep(0.1)
            kill_node(master, victim)
        pause_at = rospy.get_param('~pause_at', 0.0)
        if pause_at > 0.0:
            while not rospy.is_shutdown() and rospy.get_time() < pause_at:
                time.sleep(0.05)
            rospy.wait_for_service('/world/pause', timeout=30.0)
            answer = rospy.ServiceProxy('/world/pause', Trigger)()
            assert answer.success, answer.message
            rospy.loginfo('outcome_check: paused the world at %.2f s', rospy.get_time())
        summary = rospy.wait_for_message('/evaluation/summary', String,
                                         timeout=rospy.get_param('~timeout', 300.0))
        cls.summary = json.loads(summary.data)

    def test_outcome_and_reason(self):
        self.assertEqual(self.summary['outcome'], rospy.get_param('~outcome'), self.summary)
        reasons = [f['text'] for f in self.summary['failed_criteria']] + self.summary['errors']
        if rospy.has_param('~reason'):
            self.assertIn(rospy.get_param('~reason'), reasons)
        elif rospy.has_param('~reason_prefix'):
            prefix = rospy.get_param('~reason_prefix')
            self.assertTrue(any(r.startswith(prefix) for r in reasons), reasons)
        else:
            self.assertEqual(reasons, [])

    def test_restarted_nodes(self):
        expected = rospy.get_param('~restarted', [])
        self.assertEqual(sorted(self.summary['node_restarts']), sorted(expected))

    def test_metrics_on_disk_match(self):
        with open(self.summary['files']['metrics']) as stream:
            on_disk = json.load(stream)
        self.assertEqual(on_disk['outcome'], self.summary['outcome'])
        self.assertEqual(on_disk['exit_status'], self.summary['exit_status'])


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'outcome_check', TestOutcome)
