"""The follower state machine following the leader, driven with a fake clock."""
import math

import numpy as np
import pytest

from leader_follower.following.free_space import FreeSpace
from leader_follower.following.machine import FollowerMachine
from leader_follower.following.types import (
    DETECT_FOLLOW, EXPLORE, NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED, ROTATE_SEARCH,
    STOPPED, CancelGoal, Exit, FollowerParams, Inputs, ModeChange, Note, SendGoal, Velocity)
from leader_follower.goal_geometry import Pose2D, distance, follow_goal
from leader_follower.leader_goal import parse_leader_goal
from following_machine_run import (  # noqa: F401 (not every test file uses each)
    BEDROOM, END, KITCHEN, Run, drive, of, rotate_full_turn, settle)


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


def test_a_moving_leader_gets_a_goal_short_of_where_it_will_be():
    # speed_lead ahead, at most predict_limit (1.5 s) after the image
    for lead, short in ((0.25, 0.8 - 0.25 * 0.2), (10.0, 0.8 - (1.5 - 0.05) * 0.2)):
        run = Run(speed_lead=lead)
        _, t = drive(run, 1.0, 8.0)
        assert run.machine.tracker.speed() == pytest.approx(0.2, abs=0.02)
        run.nav = NAV_FAILED
        goal = of(run.step(t + 0.5, Pose2D(2.0 + 0.2 * (t + 0.5 - 1.0), 0.0, 0.0)), SendGoal)
        leader = run.machine.tracker.estimate(t + 0.5)
        assert leader.x - goal[0].pose.x == pytest.approx(short, abs=0.05)


def test_it_sets_off_after_a_leader_driving_away_before_it_is_following_distance_off():
    sent = {}
    for lead in (0.0, 1.5):
        run = Run(speed_lead=lead)
        t, sent[lead] = 1.0, []
        while t < 8.0:              # the leader drives off at 0.2 m/s, 0.85 m ahead
            leader = Pose2D(2.0 + 0.2 * (t - 1.0), 0.0, 0.0)
            run.follower = Pose2D(leader.x - 0.85, 0.0, 0.0)
            sent[lead] += [g.pose.x - run.follower.x for g in of(run.step(t, leader), SendGoal)]
            if run.nav == NAV_ACTIVE:
                run.nav = NAV_SUCCEEDED
            t += 0.1
    assert not sent[0.0]            # within following_distance + goal_displacement
    # where the leader will be 1.5 s on, less following_distance: 0.35 m ahead of the follower
    assert len(sent[1.5]) >= 5 and sent[1.5][-1] == pytest.approx(0.85 + 0.3 - 0.8, abs=0.05)


def test_a_goal_still_driven_nearer_than_stop_distance_and_displacement_is_cancelled():
    run = Run(stop_distance=0.65, backoff_distance=0.6, goal_displacement=0.1)
    run.follower = Pose2D(2.28, 0.0, 0.0)       # 0.72 m from the leader, which stopped
    run.nav = NAV_ACTIVE
    out = settle(run, 1.0, Pose2D(3.0, 0.0, 0.0), ticks=3)
    cancels = of(out, CancelGoal)
    assert cancels and 'near the leader (0.72 m)' in cancels[0].reason
    run = Run(stop_distance=0.65, backoff_distance=0.6, goal_displacement=0.1)
    run.follower = Pose2D(2.2, 0.0, 0.0)        # 0.8 m: the goal is driven on
    run.nav = NAV_ACTIVE
    assert not of(settle(run, 1.0, Pose2D(3.0, 0.0, 0.0), ticks=3), CancelGoal)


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


def test_no_view_turn_towards_a_leader_a_wall_hides():
    cells = np.zeros((100, 100), dtype=int)
    cells[56:62, 60:66] = 100                          # a pillar between the two
    run = Run()
    space = FreeSpace(cells, 0.05, -2.5, -2.5)
    run.free_space = space
    run.step(1.0, Pose2D(1.5, 0.0, 0.0))
    leader = Pose2D(1.5 * math.cos(0.6), 1.5 * math.sin(0.6), 0.0)
    assert not space.sight(0.0, 0.0, leader.x, leader.y, 0.2)
    out = settle(run, 1.1, leader, ticks=8)
    assert not of(out, CancelGoal) and not [v for v in of(out, Velocity) if v.angular]
    run.free_space = FreeSpace(np.zeros((100, 100), dtype=int), 0.05, -2.5, -2.5)
    out = settle(run, 2.0, leader, ticks=3)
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
    p = run.machine.params                             # as near as a goal may be:
    assert (goal.x, goal.y) == pytest.approx((1.3 - p.stop_distance - p.goal_displacement, 0.0),
                                             abs=0.02)


def test_short_loss_follows_the_prediction():
    run = Run()
    _, t = drive(run, 1.0, 6.0)
    sent = run.machine.last_goal
    run.nav = NAV_SUCCEEDED
    out = run.step(t + 1.0)
    assert run.machine.mode == DETECT_FOLLOW and not of(out, ModeChange)
    assert of(out, SendGoal) and of(out, SendGoal)[0].pose.x > sent.x + 0.1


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


def test_a_moving_leader_lost_where_the_map_hides_it_is_followed_to_the_very_spot():
    cells = np.zeros((100, 100), dtype=int)
    cells[48:53, 82:87] = 100                     # a pillar at (1.7, 0)
    goals = {}
    for hidden in (True, False):
        run = Run()
        run.follower = Pose2D(0.9, 0.0, 0.0)
        if hidden:
            run.free_space = FreeSpace(cells, 0.05, -2.5, -2.5)
        t, path = 1.0, [(1.2 + 0.02 * i, 0.6) for i in range(50)] + \
            [(2.2, 0.6 - 0.02 * i) for i in range(31)]   # east, then south round the pillar
        for x, y in path:
            run.step(t, Pose2D(x, y, 0.0))
            t += 0.1
        sent = []
        for k in range(1, 30):
            sent += [g.pose for g in of(run.step(t + 0.1 * k), SendGoal)
                     if 'along the trail' in g.reason]
        goals[hidden] = sent[0]
    assert (goals[True].x, goals[True].y) == pytest.approx((2.2, 0.0), abs=0.15)  # last crumb
    assert (goals[False].x, goals[False].y) == pytest.approx((2.15, 0.6), abs=0.05)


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


def test_fresh_enough_detection_is_followed():
    run = Run()
    run.step(1.0, Pose2D(3.0, 0.0, 0.0))
    run.nav = NAV_SUCCEEDED
    assert not of(run.step(2.0, Pose2D(3.0, 0.0, 0.0), age=0.29), ModeChange)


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
    p = run.machine.params
    assert of(out, SendGoal)[0].pose.x == pytest.approx(
        3.15 - p.stop_distance - p.goal_displacement, abs=0.02) and not of(out, Exit)


def test_after_the_tour_a_goal_that_move_base_took_as_reached_short_is_followed_by_a_nearer():
    run = Run(stop_distance=0.65, goal_displacement=0.1, catch_up_distance=0.9)  # as shipped
    run.follower = Pose2D(0.0, 0.0, 0.0)
    run.step(1.0, Pose2D(0.94, 0.0, 0.0), goal=END)
    run.nav = NAV_SUCCEEDED          # the goal 0.8 m short, within 0.10 m: reached at once
    goal = of(settle(run, 1.5, Pose2D(0.94, 0.0, 0.0), goal=END), SendGoal)[-1].pose
    tolerance = 0.1                  # move_base's xy_goal_tolerance (config/navigation.yaml)
    assert 0.94 - goal.x < run.machine.params.catch_up_distance - tolerance


def test_mission_state_alone_also_ends():
    run = Run()
    out = run.step(1.0, Pose2D(1.0, 0.0, 0.0), goal=KITCHEN, ended=True)
    assert of(out, Exit)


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


def test_a_view_turn_goes_by_the_swept_room_on_the_leaders_side():
    leader = Pose2D(1.5 * math.cos(0.6), 1.5 * math.sin(0.6), 0.0)
    # a return nearer than min_turn_clearance that the turn towards the leader sweeps past
    run = Run()
    run.step(1.0, Pose2D(1.5, 0.0, 0.0))
    run.turn_clearance, run.turn_room = 0.2, (math.pi, 0.1)
    out = settle(run, 1.1, leader, ticks=3)
    assert of(out, CancelGoal) and [v for v in of(out, Velocity) if v.angular > 0]
    # the same return where the turn that way would sweep over it: the goal is kept
    run = Run()
    run.step(1.0, Pose2D(1.5, 0.0, 0.0))
    run.turn_clearance, run.turn_room = 0.2, (0.2, math.pi)
    out = settle(run, 1.1, leader, ticks=20)
    assert not of(out, CancelGoal) and not [v for v in of(out, Velocity) if v.angular]
