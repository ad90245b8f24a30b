import math

import pytest

from leader_follower.evaluation import synthetic
from leader_follower.evaluation.config import EvaluatorConfig
from leader_follower.evaluation.metrics import collisions, compute_metrics, mode_times
from leader_follower.evaluation.runlog import Contact, ModeChange, RunLog
from leader_follower.evaluation.tracking import find_losses


@pytest.fixture(scope='module')
def metrics():
    log = synthetic.fill_log(RunLog(), synthetic.events())
    return compute_metrics(log, EvaluatorConfig(), synthetic.END_TIME, real_time_factor=8.0)


def test_synthetic_run_rooms_and_tour(metrics):
    assert metrics['rooms']['reached'] == 2 and metrics['rooms']['total'] == 2
    assert metrics['rooms']['all_reached']
    assert metrics['rooms']['names_reached'] == ['kitchen', 'bedroom']
    arrivals = [room['arrival'] for room in metrics['rooms']['details']]
    assert arrivals[0] == pytest.approx(16.0 - 0.4 / synthetic.SPEED, abs=0.05)
    assert metrics['leader_tour_time'] == pytest.approx(30.0, abs=1e-6)


def test_synthetic_run_distance(metrics):
    distance = metrics['distance']
    assert distance['median'] == pytest.approx(1.0, abs=0.01)
    assert distance['max'] == pytest.approx(1.0, abs=0.01)
    assert distance['p95'] == pytest.approx(1.0, abs=0.01)
    assert distance['in_band_share'] == pytest.approx(1.0)
    moving = metrics['distance_leader_moving']
    assert moving['duration'] == pytest.approx(30.0, abs=0.3)
    assert metrics['final_distance'] == pytest.approx(1.0, abs=1e-6)


def test_corner_cut_shows_in_distance_minimum():
    log = synthetic.fill_log(RunLog(), synthetic.events())
    config = EvaluatorConfig(target_band=(0.8, 1.2))
    share = compute_metrics(log, config, synthetic.END_TIME)['distance']['in_band_share']
    # Around the corner the chord is shorter than the 1 m lag (down to 0.71 m).
    assert 0.9 < share < 1.0


def test_synthetic_run_tracking_and_modes(metrics):
    tracking = metrics['tracking']
    assert tracking['losses'] == 1 and tracking['unrecovered_losses'] == 0
    assert tracking['longest_loss'] == pytest.approx(3.0, abs=0.04)
    assert tracking['reacquisition_times'] == [pytest.approx(3.0, abs=0.04)]
    assert tracking['tracked_share'] == pytest.approx(36.0 / 39.0, abs=0.01)
    modes = metrics['mode_time']
    assert modes['detect_follow'] == pytest.approx(30.0)
    assert modes['rotate_search'] == pytest.approx(1.0)
    assert modes['explore'] == pytest.approx(1.0)
    assert modes['stopped'] == pytest.approx(7.0)
    assert sum(modes.values()) == pytest.approx(metrics['sim_time']['duration'])


def test_synthetic_run_collisions_and_rtf(metrics):
    hits = metrics['collisions']
    assert (hits['robot_wall'], hits['robot_robot'], hits['total']) == (1, 0, 1)
    assert metrics['real_time_factor'] == 8.0
    assert metrics['wall_time'] == pytest.approx(39.0 / 8.0)


def test_losses_open_at_end_and_short_gaps():
    detections = [0.0, 0.5, 1.0, 1.5, 4.0, 4.5]
    losses, tracked = find_losses(detections, 0.0, 8.0, timeout=1.0)
    assert [(loss.start, loss.end) for loss in losses] == [(1.5, 4.0), (4.5, None)]
    assert losses[1].duration == pytest.approx(3.5)
    assert tracked == pytest.approx(8.0 - 2.5 - 3.5)
    assert find_losses([], 0.0, 8.0, 1.0) == ([], 0.0)


def test_collision_kinds_and_merge():
    contacts = [Contact(1.0, 'leader', 'follower', 0, 0), Contact(1.3, 'follower', 'leader', 0, 0),
                Contact(5.0, 'wall', 'leader', 1, 1), Contact(9.0, 'leader', 'follower', 0, 0)]
    events = collisions(contacts, merge=0.5)
    assert [e['kind'] for e in events] == ['robot_robot', 'robot_wall', 'robot_robot']
    assert len(collisions(contacts, merge=0.0)) == 4


def test_mode_times_clip_to_window():
    modes = [ModeChange(0.0, 'detect_follow', ''), ModeChange(5.0, 'explore', ''),
             ModeChange(12.0, 'stopped', '')]
    totals = mode_times(modes, 2.0, 10.0)
    assert totals['detect_follow'] == pytest.approx(3.0)
    assert totals['explore'] == pytest.approx(5.0)
    assert totals['stopped'] == 0.0


def test_missed_room_and_empty_log():
    log = RunLog()
    log.add_mission(0.0, 'attic', 0, 1, False, 10.0, 10.0)
    log.add_pose('leader', 0.0, 0.0, 0.0, 0.0)
    log.add_pose('follower', 0.0, -1.0, 0.0, 0.0)
    metrics = compute_metrics(log, EvaluatorConfig(), 5.0)
    assert metrics['rooms']['names_missed'] == ['attic'] and not metrics['rooms']['all_reached']
    assert metrics['leader_tour_time'] is None
    empty = compute_metrics(RunLog(), EvaluatorConfig(), 0.0)
    assert empty['distance']['median'] is None and empty['final_distance'] is None
    assert math.isclose(empty['sim_time']['duration'], 0.0)
