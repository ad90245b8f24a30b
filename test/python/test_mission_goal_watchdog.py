"""The follower's move_base goal watchdog (goal_watchdog.GoalWatchdog): times are inputs."""
import pytest

from leader_follower.goal_watchdog import GoalWatchdog


def test_nothing_to_watch_before_a_goal_and_after_its_end():
    dog = GoalWatchdog(goal_timeout=10.0, silence_timeout=2.0)
    assert dog.check(100.0) is None
    dog.sent(0.0)
    assert dog.watching()
    dog.ended()
    assert not dog.watching()
    assert dog.check(100.0) is None


def test_a_goal_that_move_base_reports_on_is_kept_until_its_timeout():
    dog = GoalWatchdog(goal_timeout=10.0, silence_timeout=2.0)
    dog.sent(5.0)
    for t in (6.0, 7.5, 9.0, 10.5, 12.0, 13.5, 15.0):
        dog.heard(t)
        assert dog.check(t) is None, t
    dog.heard(15.1)
    reason = dog.check(15.1)
    assert reason.startswith('goal still active after 10.1 s > goal_timeout 10.0 s')
    assert not dog.watching()
    assert dog.check(16.0) is None  # given up once


def test_a_silent_move_base_gives_the_goal_up():
    dog = GoalWatchdog(goal_timeout=60.0, silence_timeout=2.0)
    dog.sent(0.0)
    dog.heard(1.0)
    assert dog.check(3.0) is None
    reason = dog.check(3.2)
    assert reason.startswith('move_base silent about the goal for 2.2 s > silence_timeout 2.0 s')


def test_news_arriving_late_do_not_move_the_last_heard_back():
    dog = GoalWatchdog(goal_timeout=0.0, silence_timeout=2.0)
    dog.sent(0.0)
    dog.heard(1.9)
    dog.heard(0.5)
    assert dog.check(3.8) is None
    assert dog.check(4.0) is not None


def test_a_new_goal_restarts_both_clocks():
    dog = GoalWatchdog(goal_timeout=10.0, silence_timeout=2.0)
    dog.sent(0.0)
    dog.sent(9.0)
    assert dog.check(10.5) is None
    assert dog.check(11.5) is not None


def test_zero_turns_a_check_off():
    dog = GoalWatchdog(goal_timeout=0.0, silence_timeout=0.0)
    dog.sent(0.0)
    assert dog.check(1e6) is None


def test_news_without_a_goal_start_nothing():
    dog = GoalWatchdog(goal_timeout=10.0, silence_timeout=2.0)
    dog.heard(1.0)
    assert not dog.watching()


@pytest.mark.parametrize('goal_timeout, silence_timeout, name', [
    (-1.0, 2.0, 'goal_timeout'), (float('nan'), 2.0, 'goal_timeout'),
    (10.0, float('inf'), 'silence_timeout'), (10.0, True, 'silence_timeout'),
    ('10', 2.0, 'goal_timeout')])
def test_bad_timeouts_are_named(goal_timeout, silence_timeout, name):
    with pytest.raises(ValueError, match=r'follower: ~%s = .* must be a number >= 0' % name):
        GoalWatchdog(goal_timeout, silence_timeout)
