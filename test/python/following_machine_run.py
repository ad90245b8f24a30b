"""The follower state machine driven with a fake clock: the players the tests share."""
import math

from leader_follower.following.machine import FollowerMachine
from leader_follower.following.types import (
    NAV_ACTIVE, NAV_IDLE, ROTATE_SEARCH, CancelGoal, FollowerParams, Inputs, SendGoal)
from leader_follower.goal_geometry import Pose2D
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
        self.turn_room = None
        self.free_space = None

    def step(self, now, leader=None, age=0.05, goal=KITCHEN, ended=False):
        stamp = None if leader is None else now - age
        out = self.machine.step(Inputs(now, self.follower, leader, stamp, goal, ended, self.nav,
                                       turn_clearance=self.turn_clearance,
                                       turn_room=self.turn_room,
                                       free_space=self.free_space))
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
