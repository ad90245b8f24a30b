"""Giving way (following.give_way and the machine's use of it), with a fake clock."""
import math

import numpy as np
import pytest

from leader_follower.following.give_way import (
    ASIDE_BACK, ASIDE_SIDE, GOAL_KEEP, STUCK_LEFT, GiveWay, OwnTrail, aside_spot, drop_passed,
    reverse_steer)
from leader_follower.following.refuge import OFF, REACHED as REFUGE_REACHED, path_steer
from leader_follower.following.free_space import FreeSpace as MapFreeSpace
from leader_follower.following.machine import FollowerMachine
from leader_follower.following.viewing import bearing_error
from leader_follower.following.types import (
    DETECT_FOLLOW, NAV_IDLE, ROTATE_SEARCH, FollowerParams, Inputs, ModeChange, Note, SendGoal,
    Velocity)
from leader_follower.goal_geometry import Pose2D
from leader_follower.leader_goal import parse_leader_goal

EAST_ROOM = parse_leader_goal(['east', [6.0, 0.0, 0, 0, 0, 0, 1]])
WEST_ROOM = parse_leader_goal(['west', [-6.0, 0.0, 0, 0, 0, 1, 0]])


def walked(give_way, points, start=0.0, goal=None):
    """The follower walked east through points (one a tick), unseen leader."""
    for k, (x, y) in enumerate(points):
        give_way.observe(start + 0.1 * k, Pose2D(x, y, 0.0), None, goal)


def test_own_trail_keeps_spaced_crumbs_and_backs_to_the_newest_far_enough():
    trail = OwnTrail(0.1, 8.0)
    for k in range(31):
        trail.add(0.05 * k, 0.0)
    assert len(trail.points) == 16
    assert trail.behind(1.5, 0.0, 0.5) == (1.0, 0.0)
    assert trail.points[-1] == (1.0, 0.0)
    short = OwnTrail(0.1, 8.0)
    for k in range(5):
        short.add(0.1 * k, 0.0)
    assert short.behind(0.4, 0.0, 0.5) is None and not short.points


def test_own_trail_drops_the_oldest_beyond_its_length():
    trail = OwnTrail(0.1, 1.0)
    for k in range(50):
        trail.add(0.1 * k, 0.0)
    length = sum(math.dist(a, b) for a, b in zip(trail.points, trail.points[1:]))
    assert length <= 1.0 + 1e-9 and trail.points[-1] == (4.9, 0.0)


def test_reverse_steer_backs_straight_and_turns_its_rear_towards_the_crumb():
    assert reverse_steer(Pose2D(0, 0, 0), (-1.0, 0.0), 0.15) == (-0.15, 0.0)
    v, w = reverse_steer(Pose2D(0, 0, 0), (-1.0, 0.5), 0.15)
    assert v == -0.15 and w < 0      # rear swings left: the heading turns right
    v, w = reverse_steer(Pose2D(0, 0, 0), (1.0, 0.5), 0.15)
    assert v == 0.0 and w != 0.0     # a crumb ahead: turn on the spot first


def test_an_approaching_leader_is_on_the_way_a_receding_or_passing_one_is_not():
    give_way = GiveWay(FollowerParams())
    follower = Pose2D(0.0, 0.0, 0.0)
    assert 'comes towards' in give_way.on_way(0.0, follower, Pose2D(1.2, 0.0, math.pi),
                                              (-0.2, 0.0))
    assert give_way.on_way(0.0, follower, Pose2D(1.2, 0.0, 0.0), (0.2, 0.0)) is None
    # passing 1 m to the side, heading west
    assert give_way.on_way(0.0, follower, Pose2D(1.2, 1.0, math.pi), (-0.2, 0.0)) is None
    # far away
    assert give_way.on_way(0.0, follower, Pose2D(3.0, 0.0, math.pi), (-0.2, 0.0)) is None


def test_a_leader_stuck_with_a_far_goal_is_on_the_way_after_stuck_time_only():
    p = FollowerParams()
    give_way = GiveWay(p)
    follower, leader = Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, 0.0)
    t = 0.0
    while t < p.give_way_stuck_time - 0.5:
        give_way.observe(t, follower, leader, WEST_ROOM)
        assert give_way.on_way(t, follower, leader, (0.0, 0.0)) is None
        t += 0.1
    while t < p.give_way_stuck_time + 0.5:
        give_way.observe(t, follower, leader, WEST_ROOM)
        t += 0.1
    assert 'has not moved towards room west' in give_way.on_way(t, follower, leader, (0.0, 0.0))
    # a new goal restarts the wait
    give_way.observe(t, follower, leader, EAST_ROOM)
    assert give_way.on_way(t + 0.1, follower, leader, (0.0, 0.0)) is None


def test_a_leader_seen_again_after_a_gap_is_not_stuck_at_once():
    p = FollowerParams()
    give_way = GiveWay(p)
    follower, leader = Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, 0.0)
    for k in range(20):
        give_way.observe(0.1 * k, follower, leader, WEST_ROOM)
    for k in range(100):
        give_way.observe(2.0 + 0.1 * k, follower, None, WEST_ROOM)
    give_way.observe(12.0, follower, leader, WEST_ROOM)
    assert give_way.on_way(12.0, follower, leader, (0.0, 0.0)) is None


def test_a_leader_at_its_goal_or_moving_is_not_stuck():
    p = FollowerParams()
    at_goal = GiveWay(p)
    moving = GiveWay(p)
    follower = Pose2D(-5.0, 0.0, 0.0)
    for k in range(100):
        t = 0.1 * k
        at_goal.observe(t, follower, Pose2D(-6.0, 0.3, 0.0), WEST_ROOM)
        moving.observe(t, follower, Pose2D(-5.5 + 0.1 * t, 1.0, 0.0), WEST_ROOM)
    assert at_goal.on_way(10.0, follower, Pose2D(-6.0, 0.3, 0.0), (0.0, 0.0)) is None
    assert moving.on_way(10.0, follower, Pose2D(-4.5, 1.0, 0.0), (0.1, 0.0)) is None


def test_an_episode_backs_along_the_trail_up_to_max_back_then_stands():
    give_way = GiveWay(FollowerParams(give_way_max_back=1.0))
    walked(give_way, [(0.05 * k, 0.0) for k in range(61)])     # 0 -> 3 m east
    leader, towards = Pose2D(4.2, 0.0, math.pi), (-0.2, 0.0)
    x, t, commands = 3.0, 10.0, []
    command, events = give_way.step(t, Pose2D(x, 0.0, 0.0), leader, towards, None)
    assert events and events[0].startswith('giving way: the leader comes towards')
    while command.linear < 0:
        commands.append(command)
        x += command.linear * 0.1
        t += 0.1
        leader = leader._replace(x=x + 1.2)
        command, _ = give_way.step(t, Pose2D(x, 0.0, 0.0), leader, towards, None)
    assert 0.95 <= 3.0 - x <= 1.2
    assert command == (0.0, 0.0) and give_way.active
    assert all(c.angular == 0.0 for c in commands)


def test_an_episode_ends_when_the_leader_has_been_off_the_way_for_hold():
    p = FollowerParams()
    give_way = GiveWay(p)
    walked(give_way, [(0.05 * k, 0.0) for k in range(41)])
    follower = Pose2D(2.0, 0.0, 0.0)
    give_way.step(5.0, follower, Pose2D(3.0, 0.0, math.pi), (-0.2, 0.0), None)
    away, t, events = Pose2D(3.0, 0.0, 0.0), 5.1, []
    while give_way.active:
        command, news = give_way.step(t, follower, away, (0.2, 0.0), None)
        assert command in (None, (0.0, 0.0))   # standing (facing it) while it goes
        events += news
        t += 0.1
    assert command is None and t - 5.1 >= p.give_way_hold - 1e-9
    assert events[-1].startswith('giving way ends: the leader has not been on the way')


def test_no_room_behind_means_standing_and_a_timeout_pauses_new_episodes():
    p = FollowerParams(give_way_timeout=3.0)
    give_way = GiveWay(p)
    walked(give_way, [(0.05 * k, 0.0) for k in range(41)])
    follower, leader, towards = Pose2D(2.0, 0.0, 0.0), Pose2D(3.0, 0.0, math.pi), (-0.2, 0.0)
    command, _ = give_way.step(5.0, follower, leader, towards, rear_clearance=0.05)
    assert command == (0.0, 0.0)
    t, events = 5.1, []
    while give_way.active:
        _, news = give_way.step(t, follower, leader, towards, 0.05)
        events += news
        t += 0.1
    assert 'longer than 3 s' in events[-1]
    assert give_way.step(t + 1.0, follower, leader, towards, 0.05) == (None, [])
    command, _ = give_way.step(t + 3.5, follower, leader, towards, 0.05)
    assert command is not None


def machine_run(params, ticks, leader_at, follower_at, goal=WEST_ROOM, rear=1.0):
    machine = FollowerMachine(params, start_time=0.0)
    out = []
    for k in range(ticks):
        now = 0.1 * k
        out.append(machine.step(Inputs(now, follower_at(now), leader_at(now), now - 0.05, goal,
                                       False, NAV_IDLE, 1.0, rear)))
    return machine, out


def test_the_machine_backs_away_from_a_leader_coming_back_and_logs_why():
    # the follower drove east behind the leader; at 10 s the leader turns back towards it
    def leader_at(t):
        return Pose2D(1.0 + 0.2 * t, 0.0, 0.0) if t < 10 else \
            Pose2D(3.0 - 0.2 * (t - 10), 0.0, math.pi)

    def follower_at(t):
        return Pose2D(min(0.2 * t, 2.0), 0.0, 0.0)

    machine, out = machine_run(FollowerParams(), 160, leader_at, follower_at)
    notes = [c.text for tick in out for c in tick if isinstance(c, Note)]
    assert any(n.startswith('giving way: the leader comes towards') for n in notes)
    backing = [c for tick in out[100:] for c in tick if isinstance(c, Velocity) and c.linear < 0]
    assert backing and all(c.linear == -FollowerParams().give_way_speed for c in backing)
    assert machine.mode == DETECT_FOLLOW
    assert not [c for tick in out for c in tick if isinstance(c, ModeChange)]


def test_the_machine_gives_way_to_a_stuck_leader_and_ends_when_the_marker_is_lost_long():
    p = FollowerParams()
    machine = FollowerMachine(p, start_time=0.0)
    follower, leader = Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, math.pi)
    out = []
    for k in range(120):
        x = 0.01 * k   # the follower crept east before, so it has a trail to back along
        now = 0.1 * k
        out += machine.step(Inputs(now, follower._replace(x=x - 1.2), leader, now - 0.05,
                                   EAST_ROOM if now < 1.0 else WEST_ROOM, False, NAV_IDLE, 1.0,
                                   1.0))
    assert machine.give_way.active
    assert any(isinstance(c, Note) and 'has not moved towards room west' in c.text for c in out)
    t, ends = 12.0, []
    # a stuck leader turns on the spot in its recovery: through lost_timeout, not only
    # predict_limit, the episode goes on
    while t < 12.0 + p.lost_timeout - 0.2:
        machine.step(Inputs(t, follower, None, None, WEST_ROOM, False, NAV_IDLE, 1.0, 1.0))
        t += 0.1
    assert machine.give_way.active and p.lost_timeout > p.predict_limit + 1.0
    while t < 12.0 + p.lost_timeout + 0.5:
        ends += [c.text for c in machine.step(Inputs(t, follower, None, None, WEST_ROOM, False,
                                                     NAV_IDLE, 1.0, 1.0)) if isinstance(c, Note)]
        t += 0.1
    assert not machine.give_way.active
    assert any(e.startswith('giving way ends: marker lost') for e in ends)


def test_the_machine_stands_and_turns_towards_a_leader_going_by():
    p = FollowerParams()
    machine = FollowerMachine(p, start_time=0.0)
    follower = Pose2D(2.0, 0.0, 0.0)
    machine.give_way.trail.points = [(0.1 * k, 0.0) for k in range(21)]
    t = 5.0
    out = machine.step(Inputs(t, follower, Pose2D(3.2, 0.0, math.pi), t - 0.05, WEST_ROOM, False,
                              NAV_IDLE, 1.0, 1.0))
    assert not machine.give_way.active   # the tracker has no velocity yet
    machine.tracker.velocity = (-0.2, 0.0)
    out = machine.step(Inputs(t + 0.1, follower, Pose2D(3.18, 0.0, math.pi), t + 0.05,
                              WEST_ROOM, False, NAV_IDLE, 1.0, 1.0))
    assert machine.give_way.active and of_kind(out, Velocity)[-1].linear < 0
    # the leader swerves: 0.8 m to the follower's left and going by
    beside = Pose2D(2.6, 0.8, math.pi)
    machine.tracker.pose, machine.tracker.velocity = beside, (-0.2, 0.0)
    out = machine.step(Inputs(t + 0.2, follower, beside, t + 0.15, WEST_ROOM, False, NAV_IDLE,
                              1.0, 1.0))
    velocity = of_kind(out, Velocity)[-1]
    assert machine.give_way.active and velocity.linear == 0.0 and velocity.angular > 0


def of_kind(commands, kind):
    return [c for c in commands if isinstance(c, kind)]


class FreeSpace:
    """A map whose free space is y >= limit (a wall south of it)."""

    def __init__(self, limit):
        self.limit = limit

    def clear(self, x, y, radius):
        return y - radius >= self.limit


def test_an_episode_stays_on_within_the_margin_and_starts_once_on_noise():
    # the leader creeps towards the follower at the threshold, its distance noisy by 2 cm
    def episodes(margin):
        give_way = GiveWay(FollowerParams(give_way_margin=margin))
        walked(give_way, [(0.05 * k, 0.0) for k in range(41)])
        follower, starts, t = Pose2D(2.0, 0.0, 0.0), 0, 5.0
        for k in range(200):
            gap = 1.49 + (0.03 if k % 40 < 20 else 0.0)
            leader = Pose2D(2.0 + gap, 0.0, math.pi)
            _, events = give_way.step(t, follower, leader, (-0.1, 0.0), None)
            starts += sum(e.startswith('giving way:') for e in events)
            t += 0.1
        return starts

    assert episodes(0.0) > 1           # no margin: it starts again and again
    assert episodes(FollowerParams().give_way_margin) == 1


def test_the_margin_widens_the_line_during_an_episode_only():
    p = FollowerParams()
    give_way = GiveWay(p)
    follower = Pose2D(0.0, 0.0, 0.0)
    off_line = Pose2D(1.0, p.give_way_lateral + 0.1, math.pi)
    assert give_way.on_way(0.0, follower, off_line, (-0.2, 0.0)) is None
    give_way.active = True
    assert 'comes towards' in give_way.on_way(0.0, follower, off_line, (-0.2, 0.0))
    beyond = Pose2D(p.give_way_distance + p.give_way_margin + 0.05, 0.0, math.pi)
    assert give_way.on_way(0.0, follower, beyond, (-0.2, 0.0)) is None


def test_aside_spot_is_behind_and_off_the_leaders_line_where_the_map_is_free():
    follower = Pose2D(0.0, 0.0, 0.0)
    # the leader comes west along y = 0.2: the follower is south of its line
    leader, towards = Pose2D(1.2, 0.2, math.pi), (-0.2, 0.0)
    x, y = aside_spot(follower, leader, towards)
    assert x == pytest.approx(-ASIDE_BACK) and y == pytest.approx(-ASIDE_SIDE)
    # a wall south: the other side
    x, y = aside_spot(follower, leader, towards, FreeSpace(-0.1))
    assert y == pytest.approx(ASIDE_SIDE)
    assert aside_spot(follower, leader, towards, FreeSpace(5.0)) is None


def test_without_a_trail_the_follower_backs_aside_off_the_leaders_line():
    give_way = GiveWay(FollowerParams())
    follower, leader, towards = Pose2D(0.0, 0.0, 0.0), Pose2D(1.2, 0.1, math.pi), (-0.2, 0.0)
    t, events = 0.0, []
    for _ in range(60):
        command, news = give_way.step(t, follower, leader, towards, 1.0)
        events += news
        if command is None or command == (0.0, 0.0):
            break
        yaw = follower.yaw + command.angular * 0.1
        follower = Pose2D(follower.x + command.linear * 0.1 * math.cos(yaw),
                          follower.y + command.linear * 0.1 * math.sin(yaw), yaw)
        t += 0.1
    assert events[0].endswith('backing aside')
    assert follower.x < -0.3 and follower.y < -0.2     # behind and south, off the line y = 0.1
    assert math.dist((follower.x, follower.y), (-ASIDE_BACK, -ASIDE_SIDE)) < 0.2


def test_no_aside_spot_free_means_standing():
    give_way = GiveWay(FollowerParams())
    command, events = give_way.step(0.0, Pose2D(0.0, 0.0, 0.0), Pose2D(1.2, 0.1, math.pi),
                                    (-0.2, 0.0), 1.0, FreeSpace(5.0))
    assert command == (0.0, 0.0) and events


def test_an_episode_end_starts_a_watch_but_not_after_a_timeout():
    p = FollowerParams()
    give_way = GiveWay(p)
    walked(give_way, [(0.05 * k, 0.0) for k in range(41)])
    follower, leader = Pose2D(2.0, 0.0, 0.0), Pose2D(3.0, 0.0, math.pi)
    give_way.step(5.0, follower, leader, (-0.2, 0.0), None)
    assert 'watching the leader go by' in give_way.end(6.0, 'test')
    assert give_way.watching(6.0 + p.give_way_watch) and \
        not give_way.watching(6.1 + p.give_way_watch)
    assert give_way.stop_watching(7.0, 'seen').startswith('watching the leader go by ends')
    assert not give_way.watching(7.0)
    timing = GiveWay(FollowerParams(give_way_timeout=1.0))
    walked(timing, [(0.05 * k, 0.0) for k in range(41)])
    events, t = [], 5.0
    while t < 7.0:
        events += timing.step(t, follower, leader, (-0.2, 0.0), 0.0)[1]
        t += 0.1
    assert 'longer than 1 s' in events[-1] and 'watching' not in events[-1]
    assert not timing.watching(t)


def passing_run(params, lost_from, until, leader_at, follower=Pose2D(2.0, 0.0, 0.0),
                free_space=None):
    """The machine with its own trail behind it; detections of leader_at(t) until
    lost_from; the follower turns (and backs) as commanded. (machine, outputs per tick,
    follower poses per tick)."""
    machine = FollowerMachine(params, start_time=0.0)
    machine.give_way.trail.points = [(0.1 * k, 0.0) for k in range(21)]
    out, poses, t, command = [], [], 0.0, Velocity(0.0, 0.0)
    while t < until:
        seen = t < lost_from
        tick = machine.step(Inputs(t, follower, leader_at(t) if seen else None,
                                   t - 0.05 if seen else None, WEST_ROOM, False, NAV_IDLE,
                                   1.0, 1.0, free_space))
        velocities = of_kind(tick, Velocity)
        command = velocities[-1] if velocities else command
        yaw = follower.yaw + command.angular * 0.1
        follower = Pose2D(follower.x + command.linear * 0.1 * math.cos(yaw),
                          follower.y + command.linear * 0.1 * math.sin(yaw), yaw)
        out.append(tick)
        poses.append(follower)
        t = round(t + 0.1, 6)
    return machine, out, poses


def going_by(t):
    """West along y = 0.6 at 0.2 m/s, passing the follower at (2, 0) at t = 7.5 s."""
    return Pose2D(3.5 - 0.2 * t, 0.6, math.pi)


def test_the_follower_watches_a_leader_going_by_and_turns_where_it_drives_on():
    p = FollowerParams()
    # the marker is lost beside the follower (too near, edge-on) at 7 s
    machine, out, poses = passing_run(p, 7.0, 7.0 + p.give_way_watch - 0.2, going_by)
    notes = [c.text for tick in out for c in tick if isinstance(c, Note)]
    assert any(n.startswith('giving way: the leader comes towards') for n in notes)
    assert any(n.startswith('giving way ends') and 'watching the leader go by' in n
               for n in notes)
    assert not [c for tick in out for c in tick if isinstance(c, ModeChange)]
    assert machine.mode == DETECT_FOLLOW
    # past predict_limit it still turns left, towards where the leader drove on: at the end
    # it faces the leader (which it backed along with) to within 0.3 rad
    late = of_kind(out[int(10 * (7.0 + p.predict_limit)) + 2], Velocity)
    assert late and late[-1].angular > 0
    end = 0.1 * (len(poses) - 1)
    assert abs(bearing_error(poses[-1], going_by(end))) < 0.3


def test_the_watch_ends_after_give_way_watch_and_the_search_follows():
    p = FollowerParams()
    machine, out, _ = passing_run(p, 7.0, 7.0 + p.lost_timeout + 0.5, going_by)
    notes = [c.text for tick in out for c in tick if isinstance(c, Note)]
    assert any(n.startswith('watching the leader go by ends') and 'marker lost for' in n
               for n in notes)
    changes = [c for tick in out for c in tick if isinstance(c, ModeChange)]
    assert changes and changes[0].mode == ROTATE_SEARCH


def test_the_watch_ends_once_the_map_hides_the_leader_driven_on():
    p = FollowerParams()
    cells = np.zeros((60, 80), dtype=int)
    cells[23:30, 40:57] = 100             # a wall x 1.0-1.85, y 0.15-0.45, beside the way
    space = MapFreeSpace(cells, 0.05, -1.0, -1.0)
    _, out, _ = passing_run(p, 7.0, 7.0 + p.give_way_watch, going_by, free_space=space)
    ends = [(k, c.text) for k, tick in enumerate(out) for c in tick
            if isinstance(c, Note) and c.text.startswith('watching the leader go by ends')]
    assert ends and 'where the map hides it' in ends[0][1]
    assert 0.1 * ends[0][0] < 7.0 + p.give_way_watch - 0.5


def test_while_backing_the_follower_turns_towards_a_leader_off_the_cameras_axis():
    p = FollowerParams()
    machine = FollowerMachine(p, start_time=0.0)
    machine.give_way.trail.points = [(0.1 * k, 0.0) for k in range(21)]
    follower = Pose2D(2.0, 0.0, 0.0)
    t = 5.0
    machine.step(Inputs(t, follower, Pose2D(3.2, 0.3, math.pi), t - 0.05, WEST_ROOM, False,
                        NAV_IDLE, 1.0, 1.0))
    machine.tracker.velocity = (-0.2, 0.0)
    out = machine.step(Inputs(t + 0.1, follower, Pose2D(3.18, 0.3, math.pi), t + 0.05,
                              WEST_ROOM, False, NAV_IDLE, 1.0, 1.0))
    assert machine.give_way.active and of_kind(out, Velocity)[-1].linear < 0
    # still coming, but 0.6 rad to the left of the camera's axis
    left = Pose2D(2.0 + 0.9 * math.cos(0.6), 0.9 * math.sin(0.6), math.pi)
    machine.tracker.pose, machine.tracker.velocity = left, (-0.2, -0.1)
    out = machine.step(Inputs(t + 0.2, follower, left, t + 0.15, WEST_ROOM, False, NAV_IDLE,
                              1.0, 1.0))
    velocity = of_kind(out, Velocity)[-1]
    assert machine.give_way.active and velocity.linear == 0.0 and velocity.angular > 0
    # no room to turn: it backs on
    out = machine.step(Inputs(t + 0.3, follower, left, t + 0.25, WEST_ROOM, False, NAV_IDLE,
                              0.2, 1.0))
    assert of_kind(out, Velocity)[-1].linear < 0


def test_a_watch_longer_than_lost_timeout_is_refused():
    with pytest.raises(ValueError, match=r'~give_way_watch \(5.0\) must be <= ~lost_timeout'):
        FollowerMachine(FollowerParams(give_way_watch=5.0), 0.0)


def test_turns_while_watching_do_not_pause_the_view_turns_after_it():
    p = FollowerParams()
    machine = FollowerMachine(p, start_time=0.0)
    follower, t = Pose2D(0.0, 0.0, 0.0), 5.0

    def step(bearing, gap=1.3):
        leader = Pose2D(gap * math.cos(bearing), gap * math.sin(bearing), 0.0)
        return machine.step(Inputs(t, follower, leader, t - 0.05, WEST_ROOM, False, NAV_IDLE,
                                   1.0, 1.0))

    step(0.0)
    machine.give_way.watch_start = t
    turns = []
    for k in range(1, 17):      # the leader goes round to 0.8 rad to the left
        t += 0.1
        turns += of_kind(step(0.05 * k), Velocity)
    assert turns and turns[-1].angular > 0
    while turns[-1].angular != 0.0:
        follower = follower._replace(yaw=follower.yaw + 0.1 * turns[-1].angular)
        t += 0.1
        turns += of_kind(step(0.8), Velocity)
    # the watch is over; at once the leader is 0.6 rad off the axis: a view turn, no pause
    t = machine.give_way.watch_start + p.give_way_watch + 0.1
    for k in range(1, 13):
        t += 0.1
        out = step(0.8 + 0.05 * k)
    assert of_kind(out, Velocity) and of_kind(out, Velocity)[-1].angular > 0


def test_a_leader_seen_from_behind_is_not_coming_towards_the_follower():
    # its estimate creeps nearer (the follower's own motion seen through latency), but it
    # faces away: not on the way
    give_way = GiveWay(FollowerParams())
    follower = Pose2D(0.0, 0.0, 0.0)
    assert give_way.on_way(0.0, follower, Pose2D(1.2, 0.0, 0.0), (-0.15, 0.0)) is None
    assert give_way.on_way(0.0, follower, Pose2D(1.2, 0.0, 2.0), (-0.15, 0.0)) is not None


def test_a_loss_that_began_within_the_watch_is_watched_on():
    p = FollowerParams()
    give_way = GiveWay(p)
    give_way.watch_start = 10.0
    end = 10.0 + p.give_way_watch
    assert give_way.watching(end) and not give_way.watching(end + 0.5)
    # lost 1 s before the watch's end: still watched (the machine ends it at give_way_watch)
    assert give_way.watching(end + 0.5, age=1.5)
    # lost after the watch's end: not watched
    assert not give_way.watching(end + 1.0, age=0.5)


def test_the_machine_watches_a_loss_that_began_late_in_the_watch_to_its_limit():
    p = FollowerParams()
    machine = FollowerMachine(p, start_time=0.0)
    follower, t = Pose2D(0.0, 0.0, math.pi / 2), 5.0
    for k in range(20):     # the leader drives west 1 m north of the follower
        machine.step(Inputs(t, follower, Pose2D(0.5 - 0.02 * k, 1.0, math.pi), t - 0.05,
                            WEST_ROOM, False, NAV_IDLE, 1.0, 1.0))
        t += 0.1
    start = machine.give_way.watch_start = t - 2.5   # the marker is lost 2.5 s into the watch
    out = []
    while t < start + p.give_way_watch + 1.5:
        out.append(machine.step(Inputs(t, follower, None, None, WEST_ROOM, False, NAV_IDLE,
                                       1.0, 1.0)))
        t += 0.1
    commands = [c for tick in out for c in tick]
    assert not of_kind(commands, ModeChange)
    assert not [n for n in of_kind(commands, Note) if n.text.startswith('watching')]
    while t < start + 2.5 + p.give_way_watch + 0.3:
        out.append(machine.step(Inputs(t, follower, None, None, WEST_ROOM, False, NAV_IDLE,
                                       1.0, 1.0)))
        t += 0.1
    notes = [c.text for tick in out for c in tick if isinstance(c, Note)]
    assert any(n.startswith('watching the leader go by ends') for n in notes)


def test_drop_passed_drops_the_crumbs_beside_the_follower_and_keeps_the_latest():
    follower = Pose2D(0.0, 0.0, math.pi / 2)
    # the leader came from the east past the follower's north side, on to the west
    points = [(1.5, 0.6), (1.0, 0.6), (0.5, 0.6), (0.0, 0.6), (-0.5, 0.6), (-1.0, 0.6),
              (-1.5, 0.6)]
    assert drop_passed(points, follower, 1.0) == 5
    assert points == [(-1.0, 0.6), (-1.5, 0.6)]
    near = [(0.3, 0.0), (0.2, 0.0)]
    assert drop_passed(near, follower, 1.0) == 1 and near == [(0.2, 0.0)]
    assert drop_passed([(3.0, 0.0)], follower, 1.0) == 0


def test_while_watching_the_follower_follows_on_from_where_it_stands():
    p = FollowerParams()
    machine = FollowerMachine(p, start_time=0.0)
    follower = Pose2D(0.0, 0.0, 2.6)
    machine.trail.points = [(0.9, 0.5), (0.6, 0.6), (0.3, 0.6), (0.0, 0.6), (-0.3, 0.6),
                            (-0.6, 0.6), (-0.9, 0.6), (-1.2, 0.6)]
    machine.give_way.watch_start = 5.0
    leader = Pose2D(-1.2, 0.6, math.pi)
    machine.tracker.pose, machine.tracker.stamp = leader, 5.0
    out = machine.step(Inputs(5.1, follower, leader, 5.05, WEST_ROOM, False, NAV_IDLE, 1.0,
                              1.0))
    assert machine.trail.points[0][0] < -0.6      # the crumbs it went by beside are gone
    goals = of_kind(out, SendGoal)
    assert goals and goals[-1].pose.x < 0          # the goal lies west, towards the leader


def stuck_for(give_way, t_end, follower, leader, goal=EAST_ROOM):
    t = 0.0
    while t < t_end:
        give_way.observe(t, follower, leader, goal)
        t += 0.1
    return t


def test_a_stuck_leader_stays_on_the_way_at_any_distance_until_it_got_going():
    p = FollowerParams()
    give_way = GiveWay(p)
    follower, leader = Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, 0.0)
    t = stuck_for(give_way, p.give_way_stuck_time + 0.5, follower, leader)
    assert 'has not moved towards room east' in give_way.on_way(t, follower, leader, (0, 0))
    far = Pose2D(-3.0, 0.0, 0.0)            # the follower went far off, the leader still there
    assert 'still stuck at (1.00, 0.00)' in give_way.on_way(t, far, leader, (0.0, 0.0))
    assert give_way.stuck
    going = leader._replace(x=1.0 + STUCK_LEFT + 0.05)
    assert give_way.on_way(t, far, going, (0.2, 0.0)) is None and not give_way.stuck
    # a new goal ends it too
    again = GiveWay(p)
    t = stuck_for(again, p.give_way_stuck_time + 0.5, follower, leader)
    assert again.on_way(t, follower, leader, (0.0, 0.0)) is not None and again.stuck
    again.observe(t, follower, leader, WEST_ROOM)
    assert again.on_way(t, far, leader, (0.0, 0.0)) is None and not again.stuck


def test_path_steer_backs_to_a_point_behind_and_drives_to_one_ahead():
    here = Pose2D(0.0, 0.0, 0.0)
    assert path_steer(here, (-1.0, 0.0), 0.15, False) == (-0.15, 0.0, True)
    linear, angular, backing = path_steer(here, (-1.0, 0.5), 0.15)
    assert (linear, backing) == (-0.15, True) and angular < 0.0   # the rear swings left
    linear, angular, backing = path_steer(here, (1.0, 0.5), 0.15)
    assert (linear, backing) == (0.15, False) and angular > 0.0
    # beside the robot: on the way it went
    assert path_steer(here, (0.05, 0.6), 0.15, True)[0] == -0.15
    assert path_steer(here, (-0.05, 0.6), 0.15, False)[0] == 0.15


EAST_DOOR = parse_leader_goal(['east', [7.0, 2.0, 0, 0, 0, 0, 1]])


def doorway_map():
    """8 x 4 m: a wall at x in [3.0, 3.2] with a 0.85 m doorway at y in [1.6, 2.45]."""
    cells = np.zeros((80, 160), dtype=int)
    cells[:, 60:64] = 100
    cells[32:49, 60:64] = 0
    cells[[0, -1], :] = 100
    cells[:, [0, -1]] = 100
    return MapFreeSpace(cells, 0.05, 0.0, 0.0)


def test_a_stuck_episode_drives_off_the_leaders_whole_way_and_stands_there():
    # the leader in the west room, its goal in the east room; the follower in the doorway
    p = FollowerParams()
    give_way, space = GiveWay(p), doorway_map()
    leader = Pose2D(2.0, 2.0, 0.0)
    follower = Pose2D(3.1, 2.0, math.pi)
    t = stuck_for(give_way, p.give_way_stuck_time + 0.2, follower, leader, EAST_DOOR)
    events, commands = [], []
    for _ in range(300):
        give_way.observe(t, follower, leader, EAST_DOOR)
        command, news = give_way.step(t, follower, leader, (0.0, 0.0), 1.0, space, 1.0)
        events += news
        commands.append(command)
        v, w = command
        yaw = follower.yaw + w * 0.1
        follower = Pose2D(follower.x + v * 0.1 * math.cos(yaw),
                          follower.y + v * 0.1 * math.sin(yaw), yaw)
        t += 0.1
    assert 'off its way to its goal' in events[0] and give_way.active
    assert abs(follower.y - 2.0) >= OFF - REFUGE_REACHED - 0.1
    assert space.clear(follower.x, follower.y, 0.25)
    assert commands[-1] == (0.0, 0.0)        # reached: it stands (the machine faces the leader)
    # the leader gets going past it: the episode ends after hold
    leader = Pose2D(2.0 + STUCK_LEFT + 0.2, 2.0, 0.0)
    for _ in range(int(p.give_way_hold / 0.1) + 3):
        give_way.observe(t, follower, leader, EAST_DOOR)
        command, news = give_way.step(t, follower, leader, (0.2, 0.0), 1.0, space, 1.0)
        events += news
        t += 0.1
    assert not give_way.active and events[-1].startswith('giving way ends')


def test_a_stuck_episode_stands_with_no_room_the_way_it_would_drive():
    p = FollowerParams()
    give_way, space = GiveWay(p), doorway_map()
    leader, follower = Pose2D(2.0, 2.0, 0.0), Pose2D(3.1, 2.0, math.pi)
    t = stuck_for(give_way, p.give_way_stuck_time + 0.2, follower, leader, EAST_DOOR)
    command, _ = give_way.step(t, follower, leader, (0.0, 0.0), 0.05, space, 0.05)
    assert give_way.active and command == (0.0, 0.0)


def test_backing_along_the_trail_stops_short_of_the_leaders_goal():
    # the follower came east from x = 0; the leader's goal lies behind it at x = 1.5
    give_way = GiveWay(FollowerParams())
    behind = parse_leader_goal(['behind', [1.5, 0.0, 0, 0, 0, 1, 0]])
    walked(give_way, [(0.05 * k, 0.0) for k in range(61)], goal=behind)
    x, t = 3.0, 10.0
    leader, towards = Pose2D(4.2, 0.0, math.pi), (-0.2, 0.0)
    for _ in range(200):
        give_way.observe(t, Pose2D(x, 0.0, 0.0), leader, behind)
        command, _ = give_way.step(t, Pose2D(x, 0.0, 0.0), leader, towards, None)
        x += command.linear * 0.1
        t += 0.1
        leader = leader._replace(x=x + 1.2)
    assert give_way.active and command == (0.0, 0.0)
    assert GOAL_KEEP - 0.05 <= x - 1.5 < GOAL_KEEP


def test_the_machine_drives_to_the_refuge_without_turning_to_the_leader_and_loses_it_later():
    # the leader stuck in the west room; the follower in the doorway, facing it
    p = FollowerParams()
    machine, space = FollowerMachine(p, start_time=0.0), doorway_map()
    leader = Pose2D(2.0, 2.0, 0.0)
    follower = Pose2D(3.1, 2.0, math.pi)
    t, notes, turns, seen_until = 0.0, [], 0, None
    while t < 40.0:
        sees = seen_until is None or t <= seen_until
        inputs = Inputs(t, follower, leader if sees else None, t - 0.05 if sees else None,
                        EAST_DOOR, False, NAV_IDLE, 1.0, 1.0, space, 1.0)
        out = machine.step(inputs)
        notes += [c.text for c in out if isinstance(c, Note)]
        if machine.give_way.travelling and seen_until is None:
            seen_until = t          # lost on the way: it goes on
        for c in out:
            if isinstance(c, Velocity):
                turns += c.linear == 0.0 and c.angular != 0.0 and machine.give_way.travelling
                yaw = follower.yaw + c.angular * 0.1
                follower = Pose2D(follower.x + c.linear * 0.1 * math.cos(yaw),
                                  follower.y + c.linear * 0.1 * math.sin(yaw), yaw)
        if machine.give_way.arrived is not None:
            break
        t += 0.1
    assert any('off its way to its goal' in n for n in notes)
    assert machine.give_way.arrived is not None and turns == 0
    assert abs(follower.y - 2.0) >= OFF - REFUGE_REACHED - 0.1
    arrived = machine.give_way.arrived
    while machine.give_way.active and t < arrived + p.lost_timeout + 1.0:
        t += 0.1
        notes += [c.text for c in machine.step(Inputs(
            t, follower, None, None, EAST_DOOR, False, NAV_IDLE, 1.0, 1.0, space, 1.0))
            if isinstance(c, Note)]
    assert not machine.give_way.active and t >= arrived + p.lost_timeout - 1e-6
    assert any(n.startswith('giving way ends: marker lost') for n in notes)
