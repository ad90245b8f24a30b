#!/usr/bin/python3
"""rostest node: the run ends with the expected outcome and names its reason. Faults can be
injected first, each once the sim time is its `at` or later (~faults, a list of dicts):
  {at: 40, kill: /follower}       SIGKILL (a crash, not a clean shutdown), once the
                                  evaluator's /evaluation/nodes lists the node up
  {at: 20, pause: 10}             /world/pause for that many s of wall time, then
                                  /world/unpause (pause: 0 leaves the world paused)
  {at: 30, drop_frames: [0.3, 20]}      the camera drops that share of its frames for
                                        that many s of sim time (~drop_frames)
  {at: 70, drop_detections: [1.0, 5]}   aruco_detect gives no output (a stall)
  {at: 50, reset: true}           /world/reset
~kill_node and ~kill_at, or ~pause_at, give one kill or one pause that lasts. Optional
checks: ~final_distance (m), ~all_rooms, ~reacquired (every loss of the marker that began
during a drop_detections window ended, after a rotate&search), ~bag (stop the recorder and
read the bag it closed)."""
import json
import os
import signal
import time
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
from std_msgs.msg import String
from std_srvs.srv import Trigger

from leader_follower.evaluation.bag_reader import read_run, read_summary
from leader_follower.msg import FollowerMode
from leader_follower.srv import DropMessages

SERVICE_WAIT = 30.0  # s of wall time
BAG_WAIT = 60.0     # s of wall time for rosbag to close the bag


def node_pid(master, name):
    address = master.lookupNode(name)
    _, _, pid = xmlrpc.client.ServerProxy(address).getPid('/outcome_check')
    return pid


def kill_node(master, name):
    pid = node_pid(master, name)
    os.kill(pid, signal.SIGKILL)
    rospy.loginfo('outcome_check: killed %s (pid %d) at %.2f s', name, pid, rospy.get_time())


def wait_sim(at):
    while not rospy.is_shutdown() and rospy.get_time() < at:
        time.sleep(0.05)


def call(service, kind, *args):
    rospy.wait_for_service(service, timeout=SERVICE_WAIT)
    answer = rospy.ServiceProxy(service, kind)(*args)
    assert answer.success, '%s: %s' % (service, answer.message)
    rospy.loginfo('outcome_check: %s at %.2f s: %s', service, rospy.get_time(), answer.message)


class Faults:
    def __init__(self, faults):
        self.faults = sorted(faults, key=lambda f: f['at'])
        self.master = rosgraph.Master('/outcome_check')
        self.watched_up = set()  # the nodes the evaluator's node watch has seen up
        rospy.Subscriber('/evaluation/nodes', String, self._on_nodes)

    def _on_nodes(self, msg):
        self.watched_up = set(json.loads(msg.data)['up'])

    def run(self):
        for fault in self.faults:
            wait_sim(fault['at'])
            if 'kill' in fault:
                self.kill(fault['kill'], fault['at'])
            elif 'pause' in fault:
                call('/world/pause', Trigger)
                if fault['pause'] > 0:
                    deadline = time.monotonic() + fault['pause']
                    while not rospy.is_shutdown() and time.monotonic() < deadline:
                        time.sleep(0.05)
                    call('/world/unpause', Trigger)
            elif 'drop_frames' in fault:
                call('/follower/camera/drop_frames', DropMessages, *fault['drop_frames'])
            elif 'drop_detections' in fault:
                call('/follower/aruco_detect/drop_detections', DropMessages,
                     *fault['drop_detections'])
            elif 'reset' in fault:
                call('/world/reset', Trigger)
            else:
                raise ValueError('outcome_check: unknown fault %r' % fault)

    def kill(self, victim, kill_at):
        """Once the evaluator has seen the victim up: a kill it did not see the node alive
        before would not count as a restart."""
        while not rospy.is_shutdown() and not (
                rospy.get_time() >= kill_at and victim in self.watched_up):
            time.sleep(0.1)
        kill_node(self.master, victim)


def faults_from_parameters():
    faults = list(rospy.get_param('~faults', []))
    if rospy.get_param('~kill_node', ''):
        faults.append({'at': rospy.get_param('~kill_at', 0.0),
                       'kill': rospy.get_param('~kill_node')})
    if rospy.get_param('~pause_at', 0.0) > 0.0:
        faults.append({'at': rospy.get_param('~pause_at'), 'pause': 0})
    return faults


class TestOutcome(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('outcome_check')
        cls.modes = []
        bag = rospy.get_param('~bag', '')
        if bag and os.path.exists(bag):
            os.remove(bag)  # a previous run's: rosbag writes this run's to <bag>.active
        rospy.Subscriber('/follower/mode', FollowerMode, cls.modes.append)
        cls.faults = faults_from_parameters()
        Faults(cls.faults).run()
        summary = rospy.wait_for_message('/evaluation/summary', String,
                                         timeout=rospy.get_param('~timeout', 300.0))
        cls.summary = json.loads(summary.data)

    def test_outcome_and_reason(self):
        self.assertEqual(self.summary['outcome'], rospy.get_param('~outcome'), self.summary)
        reasons = [f['text'] for f in self.summary['failed_criteria']] + self.summary['errors']
        if rospy.has_param('~reason'):
            self.assertIn(rospy.get_param('~reason'), reasons)
        elif rospy.has_param('~reason_contains'):
            part = rospy.get_param('~reason_contains')
            self.assertTrue(any(part in r for r in reasons), reasons)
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

    def test_rooms_and_final_distance(self):
        if rospy.get_param('~all_rooms', False):
            self.assertTrue(self.summary['rooms']['all_reached'], self.summary['rooms'])
        if not rospy.has_param('~final_distance'):
            self.skipTest('no final distance bound for this run')
        self.assertLessEqual(self.summary['final_distance'], rospy.get_param('~final_distance'))

    def test_marker_reacquired_after_a_detector_stall(self):
        if not rospy.get_param('~reacquired', False):
            self.skipTest('no re-acquisition check for this run')
        windows = [(f['at'], f['at'] + f['drop_detections'][1]) for f in self.faults
                   if 'drop_detections' in f]
        self.assertTrue(windows)
        losses = self.summary['tracking']['loss_events']
        for start, end in windows:
            during = [loss for loss in losses if start - 1.0 <= loss['start'] <= end]
            self.assertTrue(during, 'no loss of the marker in the stall %.1f-%.1f s'
                            % (start, end))
            self.assertTrue(all(loss['end'] is not None for loss in during), during)
            after = [m.mode for m in self.modes if m.header.stamp.to_sec() >= start]
            searches = [after.index(mode) for mode in ('rotate_search', 'explore')
                        if mode in after]
            self.assertTrue(searches, 'no search after the stall at %.1f s' % start)
            search = min(searches)
            self.assertIn('detect_follow', after[search:])

    def test_bag_readable(self):
        path = rospy.get_param('~bag', '')
        if not path:
            self.skipTest('no bag in this run')
        master = rosgraph.Master('/outcome_check')
        os.kill(node_pid(master, '/recorder'), signal.SIGINT)  # rosbag closes the bag
        deadline = time.monotonic() + BAG_WAIT
        while time.monotonic() < deadline and (not os.path.exists(path)
                                               or os.path.exists(path + '.active')):
            time.sleep(0.2)
        self.assertTrue(os.path.exists(path), path)
        log, _, _ = read_run(path)
        self.assertTrue(log.leader and log.follower and log.modes)
        self.assertEqual(read_summary(path)['outcome'], self.summary['outcome'])


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'outcome_check', TestOutcome)
