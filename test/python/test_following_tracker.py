"""LeaderTracker: filtered pose and velocity, prediction through short losses, outliers."""
import math

import pytest

from leader_follower.following.tracker import LeaderTracker
from leader_follower.goal_geometry import Pose2D


def feed(tracker, start, end, speed=0.2, dt=1 / 30.0, y=0.0, noise=None):
    t = start
    while t < end:
        x = speed * t + (noise(t) if noise else 0.0)
        tracker.update(Pose2D(x, y, 0.0), t)
        t += dt
    return t


def test_first_detection_is_taken_as_it_is():
    tracker = LeaderTracker()
    assert tracker.estimate(0.0) is None and tracker.age(0.0) is None
    assert tracker.update(Pose2D(1.0, 2.0, 0.5), 10.0)
    assert tracker.estimate(10.0) == Pose2D(1.0, 2.0, 0.5)
    assert tracker.age(10.4) == pytest.approx(0.4) and tracker.heading() == 0.5


def test_velocity_converges_and_prediction_bridges_a_short_loss():
    tracker = LeaderTracker()
    t = feed(tracker, 0.0, 5.0)
    vx, vy = tracker.velocity
    assert vx == pytest.approx(0.2, abs=0.01) and vy == pytest.approx(0.0, abs=0.01)
    assert tracker.heading() == pytest.approx(0.0, abs=0.05)
    later = tracker.estimate(t + 1.0)
    assert later.x == pytest.approx(0.2 * (t + 1.0), abs=0.05)
    # no further than predict_limit ahead
    assert tracker.estimate(t + 10.0).x == pytest.approx(tracker.estimate(t + 1.5).x)


def test_noise_is_smoothed():
    tracker = LeaderTracker()
    feed(tracker, 0.0, 6.0, noise=lambda t: 0.03 * (1 if int(t * 30) % 2 else -1))
    assert abs(tracker.pose.x - 0.2 * 6.0) < 0.03
    assert abs(tracker.velocity[0] - 0.2) < 0.08   # noise at the frame rate, the worst


def test_an_outlier_is_rejected_and_a_run_of_them_resets_the_filter():
    tracker = LeaderTracker(reset_after=3)
    t = feed(tracker, 0.0, 2.0)
    before = tracker.pose
    assert not tracker.update(Pose2D(before.x + 2.0, 0.0, math.pi), t)
    assert tracker.pose == before
    assert tracker.update(Pose2D(before.x + 0.01, 0.0, 0.0), t + 0.03)
    for k in range(2):
        assert not tracker.update(Pose2D(5.0, 5.0, 0.0), t + 0.1 + 0.03 * k)
    assert tracker.update(Pose2D(5.0, 5.0, 0.0), t + 0.2)
    assert tracker.pose == Pose2D(5.0, 5.0, 0.0) and tracker.velocity == (0.0, 0.0)


def test_old_or_repeated_stamps_change_nothing_and_a_long_gap_restarts():
    tracker = LeaderTracker()
    t = feed(tracker, 0.0, 1.0)
    pose = tracker.pose
    assert not tracker.update(Pose2D(0.0, 0.0, 0.0), tracker.stamp)
    assert not tracker.update(Pose2D(0.0, 0.0, 0.0), tracker.stamp - 0.5)
    assert tracker.pose == pose
    assert tracker.update(Pose2D(9.0, 9.0, 1.0), t + 5.0)   # 5 s later: anywhere is fine
    assert tracker.pose == Pose2D(9.0, 9.0, 1.0)


def test_speed_is_bounded():
    tracker = LeaderTracker(max_speed=0.3, gate=5.0)
    tracker.update(Pose2D(0.0, 0.0, 0.0), 0.0)
    tracker.update(Pose2D(1.0, 0.0, 0.0), 0.1)
    assert tracker.speed() <= 0.3 + 1e-9
