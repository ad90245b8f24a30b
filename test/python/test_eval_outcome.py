"""A finished mission is judged on every criterion; a dead node is named."""
from leader_follower.evaluation.end_condition import EXIT_STATUS, OUTCOMES
from leader_follower.evaluation.node_watch import BUSY, DOWN, UP, NodeWatch
from leader_follower.evaluation.outcome import judge


def _metrics(reached=3, total=3, missed=(), final=0.8, wall=0, robot=0):
    return {'rooms': {'reached': reached, 'total': total, 'all_reached': reached == total,
                      'names_missed': list(missed)},
            'final_distance': final,
            'collisions': {'robot_robot': robot, 'robot_wall': wall, 'total': wall + robot}}


def test_every_criterion_met_succeeds():
    assert judge(_metrics(), 1.0) == ('succeeded', [])


def test_each_failed_criterion_is_named():
    outcome, failures = judge(_metrics(2, 3, ['box_inside'], 1.3, wall=2), 1.0)
    assert outcome == 'failed'
    texts = {f['criterion']: f['text'] for f in failures}
    assert texts['rooms'] == 'rooms reached 2 of 3; not reached: box_inside'
    assert texts['final_distance'] == 'final distance 1.30 m > 1 m'
    assert texts['collisions'] == '2 collisions (robot-robot 0, robot-wall 2)'


def test_an_unknown_final_distance_fails():
    outcome, failures = judge(_metrics(final=None), 1.0)
    assert outcome == 'failed' and failures[0]['text'] == 'final distance unknown > 1 m'


def test_outcomes_have_distinct_exit_statuses_and_only_success_is_zero():
    assert sorted(EXIT_STATUS) == sorted(OUTCOMES)
    assert len(set(EXIT_STATUS.values())) == len(OUTCOMES)
    assert [o for o, status in EXIT_STATUS.items() if status == 0] == ['succeeded']


def test_a_node_down_longer_than_the_grace_has_died():
    watch = NodeWatch(['/a'], startup_timeout=10.0, respawn_grace=2.0)
    assert watch.update(0.0, '/a', UP, 'http://h:1/') is None
    assert watch.update(1.0, '/a', DOWN, 'http://h:1/') is None
    assert watch.update(2.5, '/a', DOWN, 'http://h:1/') is None
    assert watch.down() == ['/a']
    assert watch.update(3.5, '/a', DOWN, None) == 'node /a died (down for more than 2 s)'


def test_a_respawned_node_is_a_restart_not_a_death():
    watch = NodeWatch(['/a'], startup_timeout=10.0, respawn_grace=2.0)
    watch.update(0.0, '/a', UP, 'http://h:1/')
    watch.update(1.0, '/a', DOWN, 'http://h:1/')
    assert watch.update(2.0, '/a', UP, 'http://h:2/') is None
    assert watch.down() == []
    assert watch.update(2.5, '/a', UP, 'http://h:3/') is None  # respawned between probes
    assert watch.update(9.0, '/a', DOWN, None) is None  # a new grace after it came back
    assert watch.restarts() == {'/a': 2}


def test_busy_is_not_down_and_a_node_that_may_exit_is_not_dead():
    watch = NodeWatch(['/a', '/b'], startup_timeout=10.0, respawn_grace=1.0)
    watch.update(0.0, '/a', UP, 'x')
    watch.update(0.0, '/b', UP, 'y')
    assert watch.update(5.0, '/a', BUSY, 'x') is None
    assert watch.update(6.0, '/b', DOWN, None, may_exit=True) is None
    assert watch.update(9.0, '/b', DOWN, None, may_exit=True) is None
    assert watch.restarts() == {}


def test_a_node_never_up_within_the_startup_timeout_never_started():
    watch = NodeWatch(['/camera'], startup_timeout=3.0, respawn_grace=1.0)
    assert watch.update(0.0, '/camera', DOWN) is None
    assert watch.update(3.0, '/camera', DOWN) is None
    assert watch.update(3.5, '/camera', DOWN) == \
        'node /camera never started (not up within 3 s)'


def test_another_process_or_address_is_a_restart_even_when_busy():
    watch = NodeWatch(['/a'], startup_timeout=10.0, respawn_grace=2.0)
    watch.update(0.0, '/a', UP, 'http://h:1/', pid=10)
    assert watch.update(1.0, '/a', UP, 'http://h:1/', pid=11) is None  # same port, new process
    assert watch.update(2.0, '/a', BUSY, 'http://h:2/') is None  # registered again, busy
    assert watch.update(3.0, '/a', UP, 'http://h:2/', pid=12) is None
    assert watch.update(4.0, '/a', UP, 'http://h:2/', pid=12) is None
    assert watch.restarts() == {'/a': 2}


def test_status_lists_up_down_and_not_yet_seen_nodes():
    watch = NodeWatch(['/a', '/b', '/c'], startup_timeout=10.0, respawn_grace=2.0)
    watch.update(0.0, '/a', UP, 'x', pid=1)
    watch.update(0.0, '/b', UP, 'y', pid=2)
    watch.update(1.0, '/b', DOWN, 'y')
    watch.update(1.0, '/c', BUSY, 'z')
    assert watch.status() == {'up': ['/a'], 'down': ['/b'], 'not_seen': ['/c'],
                              'restarts': {}}
