import math

import numpy as np
import pytest

from leader_follower.evaluation.config import EvaluatorConfig
from leader_follower.evaluation.localization_error import localization_error
from leader_follower.evaluation.metrics import compute_metrics
from leader_follower.evaluation.runlog import Pose, RunLog
from leader_follower.evaluation.summary import summary_rows


def _truth():
    # 10 s along x at 0.2 m/s, yaw turning through +-pi (the wrap must not count as error).
    return [Pose(0.1 * i, 0.02 * i, 0.0, math.remainder(3.0 + 0.01 * i, 2 * math.pi))
            for i in range(101)]


def test_errors_against_interpolated_ground_truth():
    truth = _truth()
    # Estimates between the truth samples, 0.05 m to the side and 2 degrees off, one bad
    # one 0.5 m away; one before and one after the truth track (dropped).
    estimates = [Pose(0.05 + 0.1 * i, 0.01 + 0.02 * i, 0.05,
                      math.remainder(3.005 + 0.01 * i + math.radians(2.0), 2 * math.pi))
                 for i in range(99)]
    estimates[50] = Pose(estimates[50].t, estimates[50].x, 0.5, estimates[50].yaw)
    estimates = [Pose(-1.0, 0, 0, 0)] + estimates + [Pose(20.0, 0, 0, 0)]
    error = localization_error(truth, estimates, 0.0, 100.0)
    assert error['samples'] == 99
    assert error['position']['median'] == pytest.approx(0.05, abs=1e-6)
    assert error['position']['max'] == pytest.approx(0.5, abs=1e-6)
    assert error['yaw_deg']['median'] == pytest.approx(2.0, abs=1e-3)
    assert error['yaw_deg']['max'] < 2.01


def test_window_and_empty_inputs():
    truth = _truth()
    assert localization_error(truth, [], 0.0, 10.0)['samples'] == 0
    assert localization_error(truth, truth, 2.0, 3.0)['samples'] == 11
    assert localization_error(truth[:1], truth, 0.0, 10.0)['position']['p95'] is None


def test_metrics_and_summary_carry_each_robot():
    log = RunLog()
    for p in _truth():
        log.add_pose('leader', p.t, p.x, p.y, p.yaw)
        log.add_pose('follower', p.t, p.x - 1.0, p.y, p.yaw)
        log.add_estimate('leader', p.t, p.x + 0.03, p.y, p.yaw)
        log.add_estimate('leader', p.t, p.x + 0.03, p.y, p.yaw)  # a repeated tf sample
    metrics = compute_metrics(log, EvaluatorConfig(), 10.0)
    leader, follower = metrics['localization']['leader'], metrics['localization']['follower']
    assert leader['samples'] == 101
    assert leader['position']['p95'] == pytest.approx(0.03, abs=1e-9)
    assert follower['samples'] == 0
    rows = dict(summary_rows(metrics))
    assert rows['leader localization error median / P95 / max'].startswith('0.030 / 0.030')
    assert 'follower localization error median / P95 / max' not in rows
    assert np.isfinite(leader['yaw_deg']['max'])
