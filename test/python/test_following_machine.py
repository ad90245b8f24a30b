"""Every transition of the follower's state machine, driven with a fake clock."""
import math

import pytest

from leader_follower.following.machine import FollowerMachine
from leader_follower.following.types import (
    DETECT_FOLLOW, EXPLORE, NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED, ROTATE_SEARCH,
    STOPPED, CancelGoal, Exit, FollowerParams, Inputs, ModeChange, Note, SendGoal, Velocity)
from leader_follower.goal_geometry import Pose2D, distance, follow_goal
from leader_follower.leader_goal import parse_leader_goal

KITCHEN = parse_leader_goal(['kitchen', [3.0, -3.5, 0, 0, 0, 0, 1]])
BEDROOM = parse_leader_goal(['bedroom', [-6.0, -0.3, 0, 0, 0, 1, 0]])
END = parse_leader_goal(['end', []])


def of(commands, kind):
    return [c for c in commands if isinstance(c, kind)]


class Run:
    """Feeds the machine and plays move_base: a sent goal is active until told otherwise."""

    def __init__(self, **params):
        params.setdefault("lookahead", 10.0)   # the line-of-sight cases below
        params.setdefault("speed_lead", 0.0)
        self.machine = FollowerMachine(FollowerParams(**params), start_time=0.0)
        self.nav = NAV_IDLE
        self.follower = Pose2D(0.0, 0.0, 0.0)
        self.turn_clearance = None

    def step(self, now, leader=None, age=0.05, goal=KITCHEN, ended=False):
        stamp = None if leader is None else now - age
        out = self.machine.step(Inputs(now, self.follower, leader, stamp, goal, ended, self.nav,
                                       turn_clearance=self.turn_clearance))
        if of(out, CancelGoal):
            self.nav = NAV_IDLE
        if of(out, SendGoal):
            self.nav = NAV_ACTIVE
        return out


def settle(run, start, leader, ticks=15, dt=0.1, **kwargs):
    """The same detection for a while, so the tracker's filter settles on it."""
    out = []
    for k in range(ticks):
        out += run.step(start + k * dt, leader, **kwargs)
    return out


def drive(run, start, end, speed=0.2, dt=0.1):
    """The leader drives east along y = 0 from x = 2, seen every tick."""
    out, t = [], start
    while t < end - 1e-9:
        out += run.step(t, Pose2D(2.0 + speed * (t - start), 0.0, 0.0))
        t += dt
    return out, t


def test_follow_goal_short_of_the_leader_facing_it_then_no_new_goal_for_small_moves():
    run = Run()
    out = run.step(1.0, Pose2D(3.0, 0.0, 0.2))
    goal = of(out, SendGoal)[0].pose
    assert (goal.x, goal.y, goal.yaw) == pytest.approx((2.2, 0.0, 0.0))
    near = Run(lookahead=1.5)
    assert of(near.step(1.0, Pose2D(3.0, 0.0, 0.2)), SendGoal)[0].pose.x == pytest.approx(1.5)
    assert run.machine.mode == DETECT_FOLLOW
    assert not of(run.step(2.0, Pose2D(3.05, 0.02, 0.25)), SendGoal)
    moved = of(settle(run, 3.0, Pose2D(3.5, 0.0, 0.2)), SendGoal)
    assert moved and moved[-1].pose.x == pytest.approx(2.7, abs=0.05)


def test_goal_goes_round_the_corner_the_leader_turned():
    run = Run(lookahead=10.0)
    t = 1.0
    for i in range(11):                        # east to (3, 0), then north to (3, 2)
        run.step(t, Pose2D(2.0 + 0.1 * i, 0.0, 0.0))
        t += 0.5
    for i in range(1, 21):
        run.step(t, Pose2D(3.0, 0.1 * i, math.pi / 2))
        t += 0.5
    goal = run.machine.last_goal
    assert goal.x == pytest.approx(3.0, abs=0.05) and goal.y == pytest.approx(1.2, abs=0.1)
    line = follow_goal(run.follower, run.machine.tracker.pose, 0.8, 'line_of_sight')
    assert abs(line.x - 3.0) > 0.2                   # the line of sight cuts the corner


def test_no_goal_within_following_distance_and_rate_limited():
    run = Run()
    assert not run.step(1.0, Pose2D(0.9, 0.0, 0.0))
    run = Run()
    run.step(2.0, Pose2D(3.0, 0, 0))
    assert not of(run.step(2.2, Pose2D(3.3, 0, 0)), SendGoal)  # < min_goal_interval
    assert of(run.step(2.6, Pose2D(3.3, 0, 0)), SendGoal)


def test_a_moving_leader_gets_a_closer_goal():
    for lead, short in ((0.25, 0.8 - 0.25 * 0.2), (10.0, 0.5 + 0.2)):   # bounded below
        run = Run(speed_lead=lead)
        _, t = drive(run, 1.0, 8.0)
        assert run.machine.tracker.speed() == pytest.approx(0.2, abs=0.02)
        run.nav = NAV_FAILED
        goal = of(run.step(t + 0.5, Pose2D(2.0 + 0.2 * (t + 0.5 - 1.0), 0.0, 0.0)), SendGoal)
        leader = run.machine.tracker.estimate(t + 0.5)
        assert leader.x - goal[0].pose.x == pytest.approx(short, abs=0.05)


def test_explore_at_the_leaders_room_goes_to_where_it_was_last_seen():
    run = Run()
    run.step(1.0, Pose2D(2.5, 0.0, 0.0))
    run.follower = Pose2D(3.0, -3.5, 0.0)        # at the kitchen, the leader's goal
    assert run.machine._explore_goal(run.follower) == \
        follow_goal(run.follower, Pose2D(2.5, 0.0, 0.0), 0.8, 'line_of_sight')
    # seen farther than lookahead: the line to it may cross walls, it watches from the room
    run = Run(lookahead=2.0)
    run.step(1.0, Pose2D(6.5, -3.5, 0.0))
    run.follower = Pose2D(3.0, -3.5, 0.0)
    assert run.machine._explore_goal(run.follower) is None


def test_outlier_detection_sends_no_goal():
    run = Run()
    run.step(1.0, Pose2D(3.0, 0.0, 0.0))
    assert not of(run.step(1.6, Pose2D(6.0, 2.0, 0.0)), SendGoal)
    assert run.machine.tracker.pose.x == pytest.approx(3.0)


def test_failed_goal_is_sent_again():
    run = Run()
    run.step(1.0, Pose2D(3.0, 0.0, 0.0))
    run.nav = NAV_FAILED
    assert of(run.step(2.0, Pose2D(3.0, 0.0, 0.0)), SendGoal)


def test_too_close_stops_and_closer_backs_off():
    run = Run(give_way_distance=0.0)   # the leader's jump towards it is no reason to give way
    run.step(1.0, Pose2D(1.3, 0.0, 0.0))
    out = settle(run, 2.0, Pose2D(0.45, 0.0, 0.0))
    assert of(out, CancelGoal) and of(out, Velocity)[-1] == Velocity(0.0, 0.0)
    out = settle(run, 4.0, Pose2D(0.3, 0.0, 0.0))
    assert of(out, Velocity)[-1] == Velocity(-0.05, 0.0)
    assert run.machine.mode == DETECT_FOLLOW


def test_too_close_it_keeps_facing_a_leader_that_passes_beside_it():
    run = Run()
    out = settle(run, 1.0, Pose2D(0.35, 0.3, math.pi))      # coming back, 0.46 m off its left
    turn = of(out, Velocity)[-1]
    assert turn.linear == 0.0 and turn.angular > 0.5
    out = settle(run, 3.0, Pose2D(-0.1, 0.4, math.pi))      # now beside it, behind its axis
    assert of(out, Velocity)[-1].angular == pytest.approx(1.2)   # max_turn_speed
    assert run.machine.mode == DETECT_FOLLOW


def test_standing_it_turns_to_face_the_leader_then_stops_turning():
    run = Run()
    out = run.step(1.0, Pose2D(0.8 * math.cos(0.5), 0.8 * math.sin(0.5), 0.0))
    assert of(out, Velocity)[0].linear == 0 and of(out, Velocity)[0].angular > 0
    run.follower = Pose2D(0.0, 0.0, 0.45)
    out = run.step(1.1, Pose2D(0.8 * math.cos(0.5), 0.8 * math.sin(0.5), 0.0))
    assert of(out, Velocity) == [Velocity(0.0, 0.0)]
    out = run.machine.step(Inputs(1.2, Pose2D(0, 0, -0.5), Pose2D(0.8, 0.0, 0.0), 1.15, KITCHEN,
                                  False, NAV_IDLE, turn_clearance=0.2))
    assert not [v for v in of(out, Velocity) if v.angular]   # no room to turn


def test_driving_it_turns_towards_a_near_leader_before_the_marker_leaves_the_image():
    run = Run()
    run.step(1.0, Pose2D(1.5, 0.0, 0.0))
    assert run.nav == NAV_ACTIVE
    leader = Pose2D(1.5 * math.cos(0.6), 1.5 * math.sin(0.6), 0.0)
    out = settle(run, 1.1, leader, ticks=8)
    assert of(out, CancelGoal) and [v for v in of(out, Velocity) if v.angular > 0]
    far = Run()
    far.step(1.0, Pose2D(3.0, 0.0, 0.0))
    out = settle(far, 1.1, Pose2D(3.0 * math.cos(0.6), 3.0 * math.sin(0.6), 0.0), ticks=8)
    assert not of(out, CancelGoal)                     # far: the goal turns it anyway


def test_a_view_turn_without_room_to_turn_keeps_the_goal():
    run = Run()
    run.step(1.0, Pose2D(1.5, 0.0, 0.0))
    run.turn_clearance = 0.2                           # e.g. in a doorway
    leader = Pose2D(1.5 * math.cos(0.6), 1.5 * math.sin(0.6), 0.0)
    out = settle(run, 1.1, leader, ticks=20)
    assert not of(out, CancelGoal) and not [v for v in of(out, Velocity) if v.angular]
    assert len(of(out, SendGoal)) <= 20 * 0.1 / 0.5 + 1       # min_goal_interval, no churn
    run.turn_clearance = 0.5                           # through the door: room to turn
    out = settle(run, 3.1, leader, ticks=3)
    assert of(out, CancelGoal) and [v for v in of(out, Velocity) if v.angular > 0]


def test_no_view_turn_within_view_turn_pause():
    run = Run()
    run.step(1.0, Pose2D(1.5, 0.0, 0.0))
    run.machine._turn_end = 1.05                       # a view turn has just ended
    out = settle(run, 1.1, Pose2D(1.5 * math.cos(0.6), 1.5 * math.sin(0.6), 0.0), ticks=8)
    assert not of(out, CancelGoal) and not [v for v in of(out, Velocity) if v.angular]
    out = settle(run, 3.1, Pose2D(1.5 * math.cos(0.6), 1.5 * math.sin(0.6), 0.0), ticks=3)
    assert of(out, CancelGoal) and [v for v in of(out, Velocity) if v.angular > 0]


def test_at_the_goals_distance_it_turns_before_the_leader_leaves_the_image():
    run = Run()
    run.step(1.0, Pose2D(1.5, 0.0, 0.0))
    assert run.nav == NAV_ACTIVE
    out = settle(run, 1.1, Pose2D(0.85 * math.cos(0.3), 0.85 * math.sin(0.3), 0.0), ticks=5)
    assert not of(out, CancelGoal)                     # in view: the goal is driven on
    out = settle(run, 1.6, Pose2D(0.85 * math.cos(0.6), 0.85 * math.sin(0.6), 0.0), ticks=5)
    assert of(out, CancelGoal) and [v for v in of(out, Velocity) if v.angular > 0]


def test_after_the_tour_a_reached_goal_short_of_the_leader_gives_way_to_the_line_of_sight():
    run = Run()
    run.step(1.0, Pose2D(1.3, 0.0, 0.0))
    run.machine.trail.points = [(0.6, 0.5), (1.0, 0.5), (1.3, 0.0)]   # round something
    run.nav = NAV_ACTIVE
    trail = of(run.step(1.6, Pose2D(1.3, 0.0, 0.0), ended=True), SendGoal)[-1].pose
    assert trail.y == pytest.approx(0.5, abs=0.05)     # on the trail, beside the line
    run.nav = NAV_SUCCEEDED                            # reached: still 1.3 m from the leader
    goal = of(run.step(2.2, Pose2D(1.3, 0.0, 0.0), ended=True), SendGoal)[-1].pose
    assert (goal.x, goal.y) == pytest.approx((0.5, 0.0), abs=0.02)


def test_short_loss_follows_the_prediction():
    run = Run()
    _, t = drive(run, 1.0, 6.0)
    sent = run.machine.last_goal
    run.nav = NAV_SUCCEEDED
    out = run.step(t + 1.0)
    assert run.machine.mode == DETECT_FOLLOW and not of(out, ModeChange)
    assert of(out, SendGoal) and of(out, SendGoal)[0].pose.x > sent.x + 0.1


def test_loss_drives_along_the_trail_facing_the_leaders_heading_then_searches():
    run = Run()
    _, t = drive(run, 1.0, 6.0)
    seen = run.machine.trail.end()
    out = []
    for k in range(1, 20):
        out += run.step(t + 0.1 * k)
    goal = of(out, SendGoal)[-1].pose
    assert goal.x == pytest.approx(seen[0] - 0.5, abs=0.05)
    assert goal.yaw == pytest.approx(0, abs=0.1)
    assert 'driving along the trail' in of(out, Note)[0].text
    assert run.machine.mode == DETECT_FOLLOW
    run.nav = NAV_SUCCEEDED
    change = of(run.step(t + 2.1), ModeChange)[0]
    assert change.mode == ROTATE_SEARCH and "trail ran out (at its end)" in change.reason


def test_a_loss_far_behind_drives_the_trail_a_lookahead_at_a_time():
    run = Run(lookahead=1.0)
    _, t = drive(run, 1.0, 6.0)
    seen = run.machine.trail.end()
    goals = []
    for k in range(1, 30):
        run.follower = Pose2D(min(0.2 * max(k - 16, 0), seen[0] - 0.5), 0.0, 0.0)
        goals += [g.pose for g in of(run.step(t + 0.1 * k), SendGoal)]
        if goals and distance(goals[-1], run.follower) < 0.05:
            run.nav = NAV_SUCCEEDED
    assert len(goals) >= 3 and goals[0].x == pytest.approx(1.0, abs=0.05)   # not the far end
    assert all(b.x > a.x for a, b in zip(goals, goals[1:]))   # on as the follower advances
    assert goals[-1].x == pytest.approx(seen[0] - 0.5, abs=0.05) and goals[-1].yaw == \
        pytest.approx(0.0, abs=0.1)
    assert run.machine.mode == ROTATE_SEARCH and 'trail ran out (at its end)' in \
        run.machine.reason


def test_detect_follow_never_runs_on_longer_than_lost_timeout_without_detections():
    run = Run()
    _, t = drive(run, 1.0, 6.0)
    changes = []
    for k in range(1, 100):
        changes += of(run.step(t + 0.1 * k), ModeChange)    # move_base never gets there
    change = changes[0]
    # the leader was last seen 3 m ahead: explore on along its trail, no turn in place
    assert change.mode == EXPLORE and 'lost_timeout 4.00 s' in change.reason
    assert "driving along the leader's trail" in change.reason
    assert float(change.reason.split('for ')[1].split(' s')[0]) <= 4.0 + 0.15
    near = Run()                                   # lost within view_turn_distance: search
    near.follower = Pose2D(1.5, 0.0, 0.0)
    _, t = drive(near, 1.0, 6.0)
    changes = []
    for k in range(1, 100):
        near.nav = NAV_ACTIVE
        changes += of(near.step(t + 0.1 * k), ModeChange)
    assert changes[0].mode == ROTATE_SEARCH and 'lost_timeout 4.00 s' in changes[0].reason


def test_stale_detection_counts_as_lost():
    run = Run()
    run.step(1.0, Pose2D(3.0, 1.0, 0.0))
    run.step(1.5, Pose2D(3.0, 1.0, 0.0), age=0.31)
    assert run.machine.tracker.stamp == pytest.approx(0.95)


def test_blocked_turn_skips_to_explore_and_blocked_rear_holds_still():
    run = Run()
    run.step(3.5)
    assert run.machine.mode == ROTATE_SEARCH
    out = run.machine.step(Inputs(3.6, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  turn_clearance=0.2, rear_clearance=0.1, front_clearance=0.1))
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'could not turn in place (an obstacle 0.20 m' in change.reason
    assert Velocity(0.0, 0.0) in out and not [v for v in of(out, Velocity) if v.angular]
    run = Run()
    out = run.machine.step(Inputs(2.0, run.follower, Pose2D(0.3, 0, 0), 1.95, KITCHEN, False,
                                  NAV_ACTIVE, rear_clearance=0.1))
    assert of(out, Velocity) == [Velocity(0.0, 0.0)]
    out = run.machine.step(Inputs(2.1, run.follower, Pose2D(0.3, 0, 0), 2.05, KITCHEN, False,
                                  NAV_IDLE, rear_clearance=0.5))
    assert of(out, Velocity) == [Velocity(-0.05, 0.0)]


def test_fresh_enough_detection_is_followed():
    run = Run()
    run.step(1.0, Pose2D(3.0, 0.0, 0.0))
    run.nav = NAV_SUCCEEDED
    assert not of(run.step(2.0, Pose2D(3.0, 0.0, 0.0), age=0.29), ModeChange)


def test_startup_grace_then_search_towards_where_the_leader_was_heading():
    run = Run()
    assert not run.step(1.0)
    out = run.step(3.5)
    assert of(out, ModeChange)[0].reason == 'no marker seen within 3.0 s'
    for heading, side in ((-math.pi / 2, -1), (math.pi / 2, 1)):
        run = Run()
        t = 1.0
        for k in range(15):                     # the leader drives off, turning to `heading`
            run.step(t, Pose2D(3.0 + 0.02 * k * math.cos(heading),
                               0.02 * k * math.sin(heading), heading))
            t += 0.1
        run.follower = Pose2D(1.8, 0.0, 0.0)    # near: a loss there is searched by turning
        for k in range(1, 120):
            run.nav = NAV_ACTIVE
            out = run.step(t + 0.1 * k)
            if run.machine.mode == ROTATE_SEARCH:
                break
        assert math.copysign(1, of(out, Velocity)[0].angular) == side


def rotate_full_turn(run, start, speed=0.9, dt=0.1, **kwargs):
    """Turn the fake follower as commanded until rotate&search ends; returns the commands."""
    now, out = start, []
    for _ in range(200):
        now += dt
        run.follower = Pose2D(run.follower.x, run.follower.y,
                              math.remainder(run.follower.yaw + speed * dt, 2 * math.pi))
        out = run.step(now, **kwargs)
        if run.machine.mode != ROTATE_SEARCH:
            return now, out
    raise AssertionError('rotate&search never ended')


def test_full_turn_then_explore_to_leader_goal_then_reacquire():
    run = Run()
    run.step(3.5)
    assert run.machine.mode == ROTATE_SEARCH
    now, out = rotate_full_turn(run, 3.5)
    assert now - 3.5 == pytest.approx(2 * math.pi / 0.9, abs=0.15)
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'room kitchen' in change.reason
    # short of the leader's goal by the following distance, facing it: never on its spot
    goal = of(out, SendGoal)[0].pose
    room = Pose2D(3.0, -3.5, 0.0)
    assert distance(goal, room) == pytest.approx(0.8)
    assert goal.yaw == pytest.approx(math.atan2(-3.5, 3.0))
    assert distance(goal, run.follower) == pytest.approx(distance(room, run.follower) - 0.8)
    # the leader moves on: explore follows its new goal
    out = run.step(now + 1, goal=BEDROOM)
    assert distance(of(out, SendGoal)[0].pose, Pose2D(-6.0, -0.3, 0)) == pytest.approx(0.8)
    # re-acquisition during explore: at once, explore goal cancelled
    out = run.step(now + 1.2, Pose2D(2.0, 0.0, 0.0), goal=BEDROOM)
    assert of(out, CancelGoal)
    change = of(out, ModeChange)[0]
    assert change.mode == DETECT_FOLLOW and change.previous == EXPLORE


def test_reacquire_during_rotation_stops_turning():
    run = Run()
    run.step(3.5)
    out = run.step(4.0, Pose2D(2.0, 0.0, 0.0))
    assert Velocity(0.0, 0.0) in out and of(out, ModeChange)[0].mode == DETECT_FOLLOW
    assert of(out, SendGoal)


def test_search_without_leader_goal_waits_looking_round_for_explore_timeout_at_most():
    run = Run(explore_timeout=20.0)
    run.step(3.5, goal=None)
    now, out = rotate_full_turn(run, 3.5, goal=None)
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'no /leader_goal yet' in change.reason
    assert 'at most explore_timeout 20 s' in change.reason and not of(out, SendGoal)
    out = run.step(now + 10.0, goal=None)
    assert run.machine.mode == EXPLORE and of(out, Velocity)[0].angular == pytest.approx(0.3)
    out = run.step(now + 20.5, goal=None)
    change = of(out, ModeChange)[0]
    assert change.mode == ROTATE_SEARCH and 'waited 20 s (explore_timeout)' in change.reason
    now, out = rotate_full_turn(run, now + 20.5, goal=None)
    assert run.machine.mode == EXPLORE
    out = run.step(now + 1.0, goal=KITCHEN)        # a goal at last: explore drives there
    assert run.machine.mode == EXPLORE
    assert distance(of(out, SendGoal)[0].pose, Pose2D(3.0, -3.5, 0)) == pytest.approx(0.8)


def test_no_room_to_turn_drives_back_for_room_first_then_turns():
    run = Run()
    run.step(3.5)
    assert run.machine.mode == ROTATE_SEARCH
    near_wall = dict(turn_clearance=0.2, rear_clearance=0.5, front_clearance=0.05,
                     nearest_x=0.2)
    out = run.machine.step(Inputs(3.6, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  **near_wall))
    back = run.machine.params.backoff_speed
    assert of(out, Velocity) == [Velocity(-back, 0.0)] and run.machine.mode == ROTATE_SEARCH
    assert 'driving back for room first' in of(out, Note)[0].text
    out = run.machine.step(Inputs(4.5, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  turn_clearance=0.35, rear_clearance=0.4, front_clearance=0.15,
                                  nearest_x=0.3))
    assert of(out, Velocity) == [Velocity(0.0, 0.9)]
    # a wall behind: forward; then no room after SEARCH_ESCAPE: explore, turned 0 rad
    run = Run()
    run.step(3.5)
    wall_behind = dict(turn_clearance=0.2, rear_clearance=0.02, front_clearance=0.6,
                       nearest_x=-0.2)
    out = run.machine.step(Inputs(3.6, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  **wall_behind))
    assert of(out, Velocity) == [Velocity(back, 0.0)]
    out = run.machine.step(Inputs(6.7, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  **wall_behind))
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'could not turn in place' in change.reason


def test_no_room_to_turn_beside_an_obstacle_or_getting_closer_stops_driving_for_room():
    run = Run()
    run.step(3.5)
    beside = dict(rear_clearance=0.5, front_clearance=0.5, nearest_x=0.01)
    out = run.machine.step(Inputs(3.6, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  turn_clearance=0.2, **beside))
    assert not [v for v in of(out, Velocity) if v.linear] and run.machine.mode == EXPLORE
    run = Run()
    run.step(3.5)
    ahead = dict(rear_clearance=0.5, front_clearance=0.5, nearest_x=0.15)
    out = run.machine.step(Inputs(3.6, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  turn_clearance=0.24, **ahead))
    assert of(out, Velocity)[0].linear < 0
    out = run.machine.step(Inputs(3.7, run.follower, None, None, KITCHEN, False, NAV_IDLE,
                                  turn_clearance=0.21, **ahead))   # backing brought it closer
    assert not [v for v in of(out, Velocity) if v.linear] and run.machine.mode == EXPLORE


def test_robot_that_cannot_turn_still_ends_the_search_on_time():
    run = Run()
    run.step(3.5)
    out = run.step(3.5 + 2 * 2 * math.pi / 0.9 + 2.1)
    assert 'turned only 0.00 rad' in of(out, ModeChange)[0].reason


def test_a_search_turn_that_does_not_turn_gives_up_after_two_seconds():
    run = Run()                                  # move_base refuses the turn: the yaw stays
    run.step(3.5)
    out, t = [], 3.5
    while run.machine.mode == ROTATE_SEARCH and t < 20.0:
        t += 0.1
        out = run.step(t)
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'turned only 0.00 rad in 2.' in change.reason
    assert t - 3.5 == pytest.approx(2.0, abs=0.15)


def test_explore_when_already_near_the_room_waits_there_then_stops_after_the_tour():
    run = Run(explore_timeout=20.0)
    run.follower = Pose2D(2.5, -3.0, 0.0)
    run.step(3.5)
    now, out = rotate_full_turn(run, 3.5)
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'at room kitchen: waiting here' in change.reason
    assert not of(out, SendGoal)
    out = run.step(now + 20.5, goal=END)
    assert of(out, ModeChange)[0].mode == ROTATE_SEARCH
    now, out = rotate_full_turn(run, now + 20.5, goal=END)
    assert run.machine.mode == STOPPED and of(out, Exit)


def test_explore_goal_reached_then_search_again():
    run = Run()
    run.step(3.5)
    now, _ = rotate_full_turn(run, 3.5)
    run.nav = NAV_SUCCEEDED
    out = run.step(now + 5)
    assert of(out, ModeChange)[0].mode == ROTATE_SEARCH
    run.nav = NAV_FAILED
    now, _ = rotate_full_turn(run, now + 5)
    assert run.machine.mode == EXPLORE


def test_stop_when_tour_ended_and_caught_up():
    run = Run()
    run.step(1.0, Pose2D(3.0, 0.0, 0.0))
    assert run.machine.mode == DETECT_FOLLOW
    out = run.step(2.0, Pose2D(2.5, 0.0, 0.0), goal=END)
    assert not of(out, Exit)  # ended but 2.5 m away: keep following
    out = settle(run, 2.1, Pose2D(0.95, 0.0, 0.0), goal=END)
    assert of(out, ModeChange)[0].mode == STOPPED
    assert "tour has ended and the follower caught up with it" in of(out, Exit)[0].message
    assert of(out, CancelGoal) and Velocity(0.0, 0.0) in out
    assert run.step(9.0, Pose2D(0.95, 0.0, 0.0), goal=END) == []


def test_tour_ended_but_never_caught_up_stops_after_end_timeout():
    run = Run(end_timeout=30.0)
    run.step(1.0, Pose2D(3.0, 0.0, 0.0))
    assert not of(run.step(10.0, goal=END), Exit)
    assert not of(run.step(40.0, goal=END), Exit)
    out = run.step(40.5, goal=END)
    assert "tour ended 30 s ago and the follower has not caught up (leader last seen 3.00 m" \
        in of(out, Exit)[0].message
    assert run.machine.mode == STOPPED


def test_after_the_tour_a_reached_goal_short_of_the_leader_is_sent_again():
    run = Run()
    run.step(1.0, Pose2D(3.0, 0.0, 0.0))
    run.nav = NAV_SUCCEEDED
    run.follower = Pose2D(2.1, 0.0, 0.0)  # within move_base's tolerance of the goal (2.2, 0)
    assert not of(settle(run, 2.0, Pose2D(3.15, 0.0, 0.0)), SendGoal)  # goal moved < 0.2 m
    run.machine.params.catch_up_distance = 1.0
    out = run.step(3.5, Pose2D(3.15, 0.0, 0.0), goal=END)
    assert of(out, SendGoal)[0].pose.x == pytest.approx(2.35, abs=0.02) and not of(out, Exit)


def test_mission_state_alone_also_ends():
    run = Run()
    out = run.step(1.0, Pose2D(1.0, 0.0, 0.0), goal=KITCHEN, ended=True)
    assert of(out, Exit)


def test_ended_and_lost_explores_last_room_then_stops_after_searching_it():
    run = Run()
    run.step(1.0, goal=KITCHEN)
    run.step(3.5, goal=END)
    now, out = rotate_full_turn(run, 3.5, goal=END)
    assert run.machine.mode == EXPLORE
    assert distance(of(out, SendGoal)[0].pose, Pose2D(3.0, -3.5, 0)) == pytest.approx(0.8)
    run.nav = NAV_SUCCEEDED
    run.step(now + 5, goal=END)
    assert run.machine.mode == ROTATE_SEARCH
    now, out = rotate_full_turn(run, now + 5, goal=END)
    assert run.machine.mode == STOPPED
    assert 'without seeing the marker' in of(out, Exit)[0].message


@pytest.mark.parametrize('bad, message', [
    ({'search_speed': 2.0}, r'~search_speed = 2.0 must be in \(0, 1.82\]'),
    ({'stop_distance': 1.0}, r'~stop_distance \(1.0\) < ~following_distance'),
    ({'freshness': float('nan')}, r'~freshness = nan must be a non-negative number'),
    ({'predict_limit': 9.0}, r'~predict_limit \(9.0\) must be <= ~lost_timeout'),
    ({'max_turn_speed': 0.0}, r'~max_turn_speed = 0.0 must be in'),
    ({'search_angle': 0.0}, r'~search_angle = 0.0 must be positive'),
    ({'catch_up_distance': 0.9}, r'~catch_up_distance \(0.9\) must be >= ~following_distance'),
])
def test_bad_parameters_name_the_key(bad, message):
    with pytest.raises(ValueError, match=message):
        FollowerMachine(FollowerParams(**bad), 0.0)


def test_a_near_leader_lost_is_faced_and_waited_for_near_wait():
    run = Run(near_wait=0.5)
    leader = Pose2D(0.9 * math.cos(0.5), 0.9 * math.sin(0.5), 0.0)
    settle(run, 1.0, leader)
    run.follower = Pose2D(0.0, 0.0, 0.0)
    out, t = [], 2.5
    while run.machine.mode == DETECT_FOLLOW and t < 20.0:
        out += run.step(t)
        t += 0.1
    assert [n for n in of(out, Note) if 'facing where the leader was' in n.text]
    assert [v for v in of(out, Velocity) if v.angular > 0]           # turns to face it
    change = of(out, ModeChange)[0]
    assert change.mode == ROTATE_SEARCH and 'trail ran out' in change.reason
    assert t - 2.4 == pytest.approx(1.5 + 0.5, abs=0.3)


def test_a_lost_leader_too_near_to_see_makes_the_follower_back_away():
    run = Run(near_wait=3.0)
    settle(run, 1.0, Pose2D(0.55, 0.0, 0.0))
    out = []
    for k in range(25):
        out += run.step(2.5 + 0.1 * k)
    assert Velocity(-0.05, 0.0) in out and run.machine.mode == DETECT_FOLLOW


def test_a_failed_explore_goal_is_sent_again_after_a_pause_without_mode_flips():
    run = Run()
    run.step(3.5)
    now, _ = rotate_full_turn(run, 3.5)
    assert run.machine.mode == EXPLORE
    run.nav = NAV_FAILED
    out = []
    for k in range(1, 15):
        out += run.step(now + 0.1 * k)
    assert not of(out, ModeChange) and 'trying again' in of(out, Note)[0].text
    assert not of(out, SendGoal)
    assert set(of(out, Velocity)) == {Velocity(-0.05, 0.0)}   # backs away meanwhile
    out = run.step(now + 2.2)
    assert of(out, SendGoal) and run.machine.mode == EXPLORE
    assert of(out, Velocity) == [Velocity(0.0, 0.0)]


def test_a_near_leader_lost_is_followed_along_the_trail_then_searched_for():
    # e.g. gone behind a pillar or a door's edge 1.2 m ahead
    run = Run(near_wait=0.0)
    settle(run, 1.0, Pose2D(1.6, 0.3, 0.0))
    out, t = [], 2.5
    while run.machine.mode == DETECT_FOLLOW and t < 10.0:
        out += run.step(t)
        t += 0.1
        if of(out, SendGoal):
            break
    goal = of(out, SendGoal)[-1].pose
    assert distance(goal, Pose2D(1.6, 0.3, 0.0)) == pytest.approx(0.8, abs=0.05)
    assert t - 2.4 == pytest.approx(1.5, abs=0.3) and run.machine.mode == DETECT_FOLLOW
    run.nav = NAV_SUCCEEDED
    change = of(run.step(t + 0.1), ModeChange)[0]
    assert change.mode == ROTATE_SEARCH and 'at its end' in change.reason


def test_a_near_leader_lost_at_the_trails_end_is_searched_for_at_once_without_near_wait():
    run = Run(near_wait=0.0)
    settle(run, 1.0, Pose2D(1.05, 0.3, 0.0))
    out, t = [], 2.5
    while run.machine.mode == DETECT_FOLLOW and t < 10.0:
        out += run.step(t)
        t += 0.1
    assert not of(out, SendGoal) and run.machine.mode == ROTATE_SEARCH
    assert t - 2.4 == pytest.approx(1.5, abs=0.3)


def test_explore_goes_first_where_the_leader_was_heading_then_to_its_room():
    run = Run(lookahead=2.0)
    _, t = drive(run, 1.0, 6.0)                  # east along y = 0, last seen near x = 3
    seen = run.machine.last_leader
    run.follower = Pose2D(seen.x - 0.5, 0.0, 0.0)  # at the trail's end
    while run.machine.mode == DETECT_FOLLOW:
        t += 0.1
        run.step(t)
        run.nav = NAV_SUCCEEDED if run.nav == NAV_ACTIVE else run.nav
    now, out = rotate_full_turn(run, t)
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'where the leader was heading' in change.reason
    via = of(out, SendGoal)[0].pose
    assert (via.x, via.y) == pytest.approx((seen.x + 0.8, 0.0), abs=0.1)
    assert not of(run.step(now + 0.1), SendGoal)         # driving there
    run.nav = NAV_FAILED                                  # e.g. that spot is in a wall
    out = run.step(now + 0.2)
    assert 'could not reach where the leader was heading' in of(out, Note)[0].text
    room = of(out, SendGoal)[0].pose
    assert distance(room, Pose2D(3.0, -3.5, 0.0)) == pytest.approx(0.8)
    assert run.machine.mode == EXPLORE
    run.nav = NAV_SUCCEEDED
    change = of(run.step(now + 5.0), ModeChange)[0]
    assert change.mode == ROTATE_SEARCH and 'reached room kitchen' in change.reason
    now, out = rotate_full_turn(run, now + 5.0)            # no second heading spot
    assert of(out, ModeChange)[0].mode == EXPLORE and 'heading' not in \
        of(out, ModeChange)[0].reason


def test_a_leader_lost_as_it_arrives_at_its_goal_is_looked_for_there_not_beyond_it():
    run = Run(lookahead=2.0)
    goal = parse_leader_goal(['desk', [3.8, 0.0, 0, 0, 0, 0, 1]])
    drive_goal = dict(goal=goal)
    t = 1.0
    while t < 6.0:                               # east along y = 0 towards its goal
        run.step(t, Pose2D(2.0 + 0.2 * (t - 1.0), 0.0, 0.0), **drive_goal)
        t += 0.1
    seen = run.machine.last_leader
    run.follower = Pose2D(seen.x - 0.5, 0.0, 0.0)
    while run.machine.mode == DETECT_FOLLOW:
        t += 0.1
        run.step(t, **drive_goal)
        run.nav = NAV_SUCCEEDED if run.nav == NAV_ACTIVE else run.nav
    now, out = rotate_full_turn(run, t, **drive_goal)
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and 'heading' not in change.reason
    assert not of(out, SendGoal) or distance(of(out, SendGoal)[0].pose,
                                             Pose2D(3.8, 0.0, 0.0)) >= 0.8 - 1e-6


def test_explore_far_behind_goes_along_the_leaders_trail_before_its_heading_and_room():
    run = Run(lookahead=1.0)
    _, t = drive(run, 1.0, 6.0)                  # the follower stays at x = 0, 3 m behind
    seen = run.machine.last_leader
    out = []
    while run.machine.mode == DETECT_FOLLOW:     # move_base never gets it there in time
        t += 0.1
        out = run.step(t)
    now = t                                      # explore at lost_timeout, without a turn
    change = of(out, ModeChange)[0]
    assert change.mode == EXPLORE and "along the leader's trail" in change.reason
    step = of(out, SendGoal)[0].pose
    assert distance(step, run.follower) == pytest.approx(1.0, abs=0.05)   # not the far end
    run.follower = Pose2D(1.0, 0.0, 0.0)
    step = of(run.step(now + 1.0), SendGoal)[0].pose
    assert step.x == pytest.approx(2.0, abs=0.05)
    run.follower, run.nav = Pose2D(seen.x - 0.8, 0.0, 0.0), NAV_SUCCEEDED
    out = run.step(now + 2.0)
    assert "end of the leader's trail" in of(out, Note)[0].text
    spot = of(out, SendGoal)[0].pose
    assert (spot.x, spot.y) == pytest.approx((seen.x + 0.8, 0.0), abs=0.1)  # where it headed
    run.nav = NAV_SUCCEEDED
    out = run.step(now + 3.0)
    assert distance(of(out, SendGoal)[0].pose, Pose2D(3.0, -3.5, 0.0)) == pytest.approx(0.8)


def test_explore_along_the_trail_waits_out_a_tick_without_the_followers_pose():
    run = Run(lookahead=1.0)
    _, t = drive(run, 1.0, 6.0)
    while run.machine.mode == DETECT_FOLLOW:
        t += 0.1
        run.step(t)
    now, _ = rotate_full_turn(run, t)
    assert run.machine.mode == EXPLORE and run.machine._via_along
    run.follower = None
    assert run.step(now + 1.0) == [] and run.machine.mode == EXPLORE
