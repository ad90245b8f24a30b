#!/usr/bin/python3
"""rostest node: the same mission (world, seed, tour) at two real-time factors in lockstep:
both complete, with the same rooms and no collision. The other metrics are printed side by
side (evaluation/compare.py) but not asserted: on the quick test a one-tick race during the
follower's search can take the mission into another branch (docs/world.md, "Lockstep")."""
import json
import os
import tempfile
import unittest

import rospy
import rostest

from leader_follower.evaluation import compare, trials_runner

ASSERTED = ('outcome', 'rooms.names_reached', 'collisions.total')


class TestLockstepFactors(unittest.TestCase):
    def test_outcome_rooms_and_collisions_agree_across_factors(self):
        rospy.init_node('full_lockstep_check')
        world = rospy.get_param('~world', 'quick_test')
        factors = rospy.get_param('~factors', '5 max').split()
        timeout = float(rospy.get_param('~run_timeout', 180.0))
        out = tempfile.mkdtemp(prefix='full_lockstep_')
        runs = []
        for factor in factors:
            folder = os.path.join(out, 'factor_' + factor)
            code = trials_runner.main(['--runs', '1', '--seed', '1', '--base-port', '11700',
                                       '--timeout', str(timeout), '--out', folder,
                                       f'world:={world}', f'real_time_factor:={factor}',
                                       'record:=false'])
            with open(os.path.join(folder, 'run_0', 'metrics.json')) as stream:
                runs.append(json.load(stream))
            self.assertEqual(code, 0, f'the run at factor {factor} did not complete ({folder})')
        rows = compare.compare(*runs)
        text = compare.format_comparison(rows, *('factor ' + f for f in factors))
        print(text, flush=True)
        asserted = [row for row in rows if row[0] in ASSERTED]
        self.assertEqual(len(asserted), len(ASSERTED))
        self.assertTrue(compare.agree(asserted), text)


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'full_lockstep_factors', TestLockstepFactors)
