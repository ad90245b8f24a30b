"""The follower state machine losing and searching for the leader (rotate_search, explore),
driven with a fake clock."""
import math

import numpy as np
import pytest

from leader_follower.following.free_space import FreeSpace
from leader_follower.following.types import (
    DETECT_FOLLOW, EXPLORE, NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED, ROTATE_SEARCH,
    STOPPED, CancelGoal, Exit, Inputs, ModeChange, Note, SendGoal, Velocity)
from leader_follower.goal_geometry import Pose2D, distance, follow_goal
from leader_follower.leader_goal import parse_leader_goal
from following_machine_run import (  # noqa: F401 (not every test file uses each)
    BEDROOM, END, KITCHEN, Run, drive, of, rotate_full_turn, settle)


def test_explore_at_the_leaders_room_goes_to_where_it_was_last_seen():
    run = Run()
    run.step(1.0, Pose2D(2.5, 0.0, 0.0))
    run.follower = Pose2D(3.0, -3.5, 0.0)        # at the kitchen, the leader's goal
    assert run.machine._explore_goal(Inputs(2.0, run.follower, leader_goal=KITCHEN)) == \
        follow_goal(run.follower, Pose2D(2.5, 0.0, 0.0), 0.8, 'line_of_sight')
    # seen farther than lookahead: the line to it may cross walls, it watches from the room
    run = Run(lookahead=2.0)
    run.step(1.0, Pose2D(6.5, -3.5, 0.0))
    run.follower = Pose2D(3.0, -3.5, 0.0)
    assert run.machine._explore_goal(Inputs(2.0, run.follower, leader_goal=KITCHEN)) is None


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


def test_search_turns_the_way_the_swept_room_allows_and_stops_where_it_runs_out():
    run = Run()
    run.turn_clearance, run.turn_room = 0.2, (0.1, math.pi)   # e.g. a door post on the left
    out = run.step(3.5)
    assert run.machine.mode == ROTATE_SEARCH
    assert [v.angular for v in of(out, Velocity)] == [pytest.approx(-0.9)]
    run.turn_room = (0.4, 0.2)                                 # turned until the post is near
    out = run.step(3.6)
    assert of(out, ModeChange)[0].mode == EXPLORE
    assert not [v for v in of(out, Velocity) if v.angular]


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


def test_reacquire_with_an_empty_trail_keeps_following():
    # the marker seen again (a detection still fresh) when the trail was used up to its end
    run = Run()
    run.step(1.0, Pose2D(2.0, 0.0, 0.0))
    run.machine.mode = EXPLORE
    run.machine.trail.points = []
    out = run.machine.step(Inputs(1.05, run.follower, Pose2D(2.0, 0.0, 0.0), 0.95, KITCHEN,
                                  False, run.nav))        # the same detection, still fresh
    assert of(out, ModeChange)[0].mode == DETECT_FOLLOW
    assert run.machine.trail.points == []
    run.step(1.1, Pose2D(2.05, 0.0, 0.0))
    assert run.machine.trail.points == [(pytest.approx(2.0, abs=0.06), pytest.approx(0.0))]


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


def test_a_near_leader_that_the_map_hides_is_followed_along_the_trail_without_a_turn():
    def lost_near(cells):
        run = Run(lookahead=1.0)
        run.free_space = FreeSpace(cells, 0.05, -3.0, -3.0)
        run.follower = Pose2D(1.0, -0.5, 0.0)
        _, t = drive(run, 1.0, 3.0)              # last seen at x 2.4: 1.5 m away
        out = []
        while run.machine.mode == DETECT_FOLLOW and t < 20.0:
            t += 0.1
            out = run.step(t)
        return run, of(out, ModeChange)[0]
    cells = np.zeros((120, 120), dtype=int)
    run, change = lost_near(cells)
    assert change.mode == ROTATE_SEARCH                   # in plain view: turn and look
    cells[52:57, 84:91] = 100                 # a pillar at (1.2..1.55, -0.4..-0.15)
    seen = run.machine.last_leader
    assert not FreeSpace(cells, 0.05, -3.0, -3.0).sight(1.0, -0.5, seen.x, seen.y, 0.2)
    run, change = lost_near(cells)
    assert change.mode == EXPLORE and "along the leader's trail" in change.reason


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


def test_explore_goes_after_where_the_leader_should_be_on_its_way_to_its_goal():
    far = parse_leader_goal(['far', [8.0, 0.0, 0, 0, 0, 0, 1]])
    run = Run()
    run.free_space = FreeSpace(np.zeros((100, 200), dtype=int), 0.1, -5.0, -5.0)
    run.follower = Pose2D(1.5, 0.0, 0.0)
    t = 1.0
    while t < 6.0:                                   # seen driving east at 0.2 m/s to x = 3
        run.step(t, Pose2D(2.0 + 0.2 * (t - 1.0), 0.0, 0.0), goal=far)
        t += 0.1
    while run.machine.mode != ROTATE_SEARCH:         # lost near: the trail, then a search
        t += 0.1
        run.step(t, goal=far)
    t, out = rotate_full_turn(run, t, goal=far)
    trail = of(out, SendGoal)[-1]
    assert run.machine.mode == EXPLORE and 'trail' in trail.reason   # on to short of x = 3
    run.follower, run.nav = trail.pose, NAV_SUCCEEDED
    t += 0.1
    first = of(run.step(t, goal=far), SendGoal)[-1]
    assert 'should be by now' in first.reason
    age = t - run.machine.tracker.stamp
    assert first.pose.x == pytest.approx(3.0 + 0.8 * 0.2 * age - 0.8, abs=0.15)
    assert first.pose.y == pytest.approx(0.0, abs=0.1) and first.pose.yaw == \
        pytest.approx(0.0, abs=0.2)
    later = of(run.step(t + 5.0, goal=far), SendGoal)[-1].pose   # on as the reckoning goes
    assert later.x == pytest.approx(first.pose.x + 0.8 * 0.2 * 5.0, abs=0.15)
    out = run.step(t + 30.0, goal=far)                # by now it should be arriving
    assert [n for n in of(out, Note) if 'should be arriving' in n.text]
    assert (of(out, SendGoal)[-1].pose.x, run.machine.mode) == (pytest.approx(7.2), EXPLORE)


def test_explore_chases_the_long_way_round_a_loop_when_the_follower_stands_in_the_short_one():
    cells = np.full((100, 100), 100, dtype=int)      # a 1 m wide square loop, |x|, |y| <= 4
    cells[10:90, 10:90] = 0
    cells[20:80, 20:80] = 100
    west = parse_leader_goal(['west', [-3.5, 0.0, 0, 0, 0, 0, 1]])
    run = Run()
    run.free_space = FreeSpace(cells, 0.1, -5.0, -5.0)
    run.follower = Pose2D(0.0, -3.5, 0.0)
    t, out = 1.0, []
    while t < 6.0:                     # seen driving east from x = 1 to x = 2, away from west
        run.step(t, Pose2D(1.0 + 0.2 * (t - 1.0), -3.5, 0.0), goal=west)
        t += 0.1
    while run.machine.mode != EXPLORE and t < 20.0:     # lost 2 m off: on along the trail
        t += 0.1
        out = run.step(t, goal=west)
    trail = of(out, SendGoal)[-1]
    assert 'trail' in trail.reason
    run.follower, run.nav = trail.pose, NAV_SUCCEEDED   # short of x = 2, in the short way
    chase = of(run.step(t + 0.1, goal=west), SendGoal)[-1]
    assert 'should be by now' in chase.reason
    assert chase.pose.x > trail.pose.x and chase.pose.y < -3.0 and \
        abs(chase.pose.yaw) < 0.3                          # east, facing east
    later = of(run.step(t + 30.0, goal=west), SendGoal)[-1].pose
    assert later.x > 3.0 and later.y > -3.0                 # up the east side
