import pytest

from leader_follower._core import waffle

from leader_follower.freshness import detection_age, is_fresh
from leader_follower.leader_tour import TourProgress, run_tour, wait_for_follower
from leader_follower.teleop_keys import TeleopKeys
from leader_follower.waypoints import Room

ROOMS = [Room('livingroom', (1.0, 2.0, 0.0), (0, 0, 0, 1)),
         Room('kitchen', (3.0, 0.0, 0.0), (0, 0, 0, 1)),
         Room('bedroom', (-1.0, 0.0, 0.0), (0, 0, 1, 0))]


class Recorder:
    def __init__(self, results):
        self.results, self.announced, self.logs, self.driven = list(results), [], [], []

    def navigate(self, room):
        self.driven.append(room.name)
        return self.results.pop(0)

    def announce(self, room, index, value):
        self.announced.append((room.name if room else None, index, value))

    def log(self, level, text):
        self.logs.append((level, text))


def test_tour_announces_each_room_before_driving_and_ends_explicitly():
    rec = Recorder([(True, ''), (False, 'no path to goal'), (True, '')])
    reached, failed = run_tour(ROOMS, rec.navigate, rec.announce, rec.log)
    assert (reached, failed) == (['livingroom', 'bedroom'], ['kitchen'])
    assert rec.announced[0] == ('livingroom', 0, ['livingroom', [1.0, 2.0, 0.0, 0, 0, 0, 1]])
    assert rec.announced[-1] == (None, 3, ['end', []])
    texts = [t for _, t in rec.logs]
    assert 'livingroom reached' in texts
    assert ('warn', 'kitchen not reached: no path to goal') in rec.logs
    assert texts[-1] == 'tour ended: 2 of 3 rooms reached (not reached: kitchen)'


def test_tour_stops_after_abort_when_configured():
    rec = Recorder([(False, ''), (True, '')])
    reached, failed = run_tour(ROOMS, rec.navigate, rec.announce, rec.log,
                               continue_after_abort=False)
    assert (reached, failed, rec.driven) == ([], ['livingroom'], ['livingroom'])
    assert ('warn', 'livingroom not reached: no reason given') in rec.logs
    assert rec.announced[-1][2] == ['end', []]


def test_tour_retries_a_failed_room():
    rec = Recorder([(False, 'blocked by an obstacle'), (True, ''), (False, 'no path'),
                    (False, 'no path'), (True, '')])
    reached, failed = run_tour(ROOMS, rec.navigate, rec.announce, rec.log, retries=1)
    assert (reached, failed) == (['livingroom', 'bedroom'], ['kitchen'])
    assert rec.driven == ['livingroom', 'livingroom', 'kitchen', 'kitchen', 'bedroom']
    assert ('warn', 'livingroom not reached: blocked by an obstacle; trying again (1 of 1)') \
        in rec.logs


def test_tour_honours_shutdown():
    rec = Recorder([(True, '')] * 3)
    run_tour(ROOMS, rec.navigate, rec.announce, rec.log, is_shutdown=lambda: True)
    assert rec.driven == [] and rec.logs[0][0] == 'warn'


def test_progress_is_recorded_and_a_respawned_leader_resumes_without_starting_over():
    stored = []
    rec = Recorder([(True, ''), (False, 'no path')])
    run_tour(ROOMS[:2], rec.navigate, rec.announce, rec.log, record=stored.append)
    assert [p.index for p in stored] == [0, 1, 2]
    assert stored[1].as_param() == {'rooms': ['livingroom', 'kitchen', 'bedroom'][:2],
                                    'index': 1, 'reached': ['livingroom'], 'failed': []}
    # Killed while driving to kitchen of the three-room tour: resume at kitchen.
    param = {'rooms': ['livingroom', 'kitchen', 'bedroom'], 'index': 1,
             'reached': ['livingroom'], 'failed': []}
    resume = TourProgress.from_param(param, ROOMS)
    rec = Recorder([(True, ''), (True, '')])
    reached, failed = run_tour(ROOMS, rec.navigate, rec.announce, rec.log, resume=resume)
    assert rec.driven == ['kitchen', 'bedroom']
    assert (reached, failed) == (['livingroom', 'kitchen', 'bedroom'], [])
    assert rec.logs[0] == ('info', 'resuming the tour at room 2 of 3 (1 reached, 0 not '
                                   'reached before)')


def test_a_tour_that_ended_is_not_driven_again():
    ended = TourProgress.from_param({'rooms': [r.name for r in ROOMS], 'index': 3,
                                     'reached': ['livingroom', 'bedroom'],
                                     'failed': ['kitchen']}, ROOMS)
    rec = Recorder([])
    reached, failed = run_tour(ROOMS, rec.navigate, rec.announce, rec.log, resume=ended)
    assert rec.driven == [] and rec.announced == [(None, 3, ['end', []])]
    assert (reached, failed) == (['livingroom', 'bedroom'], ['kitchen'])


@pytest.mark.parametrize('value, message', [
    ({'rooms': ['a'], 'index': 0, 'reached': [], 'failed': []}, 'is for the rooms a, not'),
    ({'rooms': ['livingroom', 'kitchen', 'bedroom'], 'index': 5, 'reached': [],
      'failed': []}, 'index 5: expected 0..3'),
    ({'rooms': ['livingroom', 'kitchen', 'bedroom'], 'index': 1, 'reached': [],
      'failed': []}, 'do not match the rooms before index 1'),
    ([1, 2], 'expected {rooms, index, reached, failed}'),
])
def test_progress_of_another_tour_or_malformed_is_refused(value, message):
    with pytest.raises(ValueError, match=message):
        TourProgress.from_param(value, ROOMS)
    assert TourProgress.from_param(None, ROOMS) is None


def test_freshness_on_image_stamp():
    assert detection_age(None, 5.0) is None
    assert detection_age(4.8, 5.0) == pytest.approx(0.2)
    assert is_fresh(4.75, 5.0, 0.3)
    assert not is_fresh(4.69, 5.0, 0.3)
    assert not is_fresh(None, 5.0, 0.3)
    assert not is_fresh(9.0, 5.0, 0.3)  # from before a clock reset


def test_teleop_keys_like_turtlebot3():
    keys = TeleopKeys()
    assert keys.press('w') and keys.linear == pytest.approx(0.01)
    for _ in range(100):
        keys.press('w')
    assert keys.linear == pytest.approx(waffle.max_linear_speed)
    for _ in range(30):
        keys.press('d')
    assert keys.angular == pytest.approx(-waffle.max_angular_speed)
    assert not keys.press('z')
    keys.press('x')
    assert keys.linear == pytest.approx(waffle.max_linear_speed - 0.01)
    assert keys.press(' ') and (keys.linear, keys.angular) == (0.0, 0.0)
    keys.press('a')
    keys.press('s')
    assert keys.angular == 0.0
    assert '%.2f m/s' % waffle.max_linear_speed in keys.help() and 'room_service' in keys.help()
    assert keys.status() == 'currently: linear 0.00 m/s, angular 0.00 rad/s'
    with pytest.raises(ValueError, match='~max_linear = -1'):
        TeleopKeys(max_linear=-1)


class SimClock:
    def __init__(self):
        self.t = 0.0

    def now(self):
        return self.t

    def sleep(self, seconds):
        self.t += seconds


def test_the_tour_waits_until_the_follower_has_come_close():
    clock = SimClock()

    def distance():  # the follower's pose is unknown for 1 s, then it closes from 4 m at 0.25 m/s
        return None if clock.t < 1.0 else 4.0 - 0.25 * (clock.t - 1.0)
    close, last = wait_for_follower(distance, 1.2, 60.0, clock.now, clock.sleep, lambda: False)
    assert close
    assert last == pytest.approx(1.2, abs=0.03)
    assert clock.t == pytest.approx(1.0 + 2.8 / 0.25, abs=0.11)


def test_the_wait_for_the_follower_ends_at_its_timeout_or_shutdown():
    clock = SimClock()
    close, last = wait_for_follower(lambda: 3.0, 1.2, 5.0, clock.now, clock.sleep, lambda: False)
    assert (close, last) == (False, 3.0)
    assert clock.t == pytest.approx(5.0, abs=0.11)
    close, last = wait_for_follower(lambda: None, 1.2, 0.0, clock.now, clock.sleep,
                                    lambda: clock.t > 2.0)
    assert (close, last) == (False, None)
