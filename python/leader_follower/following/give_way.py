"""Giving way: a follower that stands on the leader's way backs off along its own trail.

Parameters are FollowerParams' give_way_* fields (named without the prefix here). The
follower is on the leader's way when the leader is within `distance` and either
- approaches it: the leader's velocity towards the follower exceeds `approach_speed`, the
  follower is within `lateral` of the line the leader drives along and the leader faces the
  follower's side (it turned back); or
- is stuck: the leader has had a goal (/leader_goal) farther than `goal_far` from it for
  `stuck_time` and has moved less than `stuck_motion` in that time (its move_base finds
  no way: in a narrow place the follower is the likely obstacle).
During an episode the leader stays on the way up to `margin` farther (distance and
lateral), so that noise round a threshold does not start and end episodes in turn. A
leader found stuck stays stuck, at any distance, until it is seen STUCK_LEFT from where it
was found so or its goal changes: the follower keeps off its way until it has got going.
Then the follower reverses along the way it came (its own breadcrumbs) at `speed`, so that
its camera keeps facing the leader, at most `max_back` m per episode and only with room
behind it (min_backoff_clearance of the laser's rear clearance; move_base checks every
such command against the footprint too), and never to within GOAL_KEEP of the leader's
goal: standing there, it would be in the way again. With no trail behind it (it has not moved yet)
it backs aside instead: to a spot behind it and off the leader's line, free on the map.
For a stuck leader it goes instead, backing or forward, whichever way the next point of
the way lies, to a refuge off the leader's whole way to its goal (following.refuge, with
the map; the laser's clearance that way checked), and stands there facing the leader.
The episode ends when the leader has not been on the way for `hold` s (meanwhile the
follower stands, facing it as it goes by), or after `timeout` s (then none starts for
`timeout` s); the state machine ends it too when the marker has not been seen for
predict_limit (for a stuck leader, which turns on the spot in its move_base's recovery and
shows its marker only now and then: not on the way to the refuge, where the follower does
not turn to keep it in view, and lost_timeout after the latest sighting or the arrival
there). After an episode the follower watches
the leader go by for `watch` s: it keeps turning towards it, and while the marker is lost
(a leader passing beside is too near and edge-on to be seen) towards where it drives on
(extrapolate), for as long as the marker has been lost for at most `watch` s (past the
`watch` s, too, when the marker was lost within them). Meanwhile the crumbs of the
leader's trail within `lateral` + `margin` of the follower are dropped (drop_passed), so
that it follows the leader on from where it stands rather than via the spots where the
leader went by. Time comes in as an argument, so unit tests drive it with a fake clock.
"""
import math
from collections import deque, namedtuple

from leader_follower.following.refuge import RefugeDrive, refuge_path

GiveWayCommand = namedtuple('GiveWayCommand', 'linear angular')


CRUMB_SPACING = 0.1   # m between two crumbs of the follower's own trail
TRAIL_LENGTH = 8.0    # m of own trail kept
STUCK_GAP = 0.5      # s, longer gaps between sightings: not seen stuck all along
LOOKAHEAD = 0.5       # m, the crumb steered to while backing is at least this far
ASIDE_BACK = 0.6      # m behind the follower, the spot it backs aside to without a trail
ASIDE_SIDE = 0.4      # m off the leader's line (beyond where the follower is), that spot
ASIDE_CLEARANCE = 0.25  # m of free map round that spot (the Waffle's circumscribed radius)
ASIDE_REACHED = 0.15  # m, nearer than this the spot is reached
STUCK_LEFT = 0.6      # m from where it was found stuck: the leader has got going
GOAL_KEEP = 0.9       # m, backing does not bring the follower nearer the leader's goal than this


class OwnTrail:
    """Where the follower has been, oldest first (so it can back the way it came)."""

    def __init__(self, spacing, max_length):
        self.spacing, self.max_length = spacing, max_length
        self.points = []

    def add(self, x, y):
        if self.points and math.dist((x, y), self.points[-1]) < self.spacing - 1e-9:
            return
        self.points.append((x, y))
        length = sum(math.dist(a, b) for a, b in zip(self.points, self.points[1:]))
        while len(self.points) > 2 and length > self.max_length:
            length -= math.dist(self.points[0], self.points[1])
            self.points.pop(0)

    def behind(self, x, y, lookahead):
        """The crumb to back towards: the newest one at least lookahead away, after dropping
        the newest ones nearer than that; None when the trail has run out."""
        while self.points and math.dist((x, y), self.points[-1]) < lookahead:
            self.points.pop()
        return self.points[-1] if self.points else None


def extrapolate(pose, velocity, dt):
    """(x, y) of pose moved dt s along velocity (the leader going on as it went)."""
    return pose.x + velocity[0] * dt, pose.y + velocity[1] * dt


def aside_spot(follower, leader, velocity, free_space=None):
    """(x, y) ASIDE_BACK behind the follower and ASIDE_SIDE off the leader's line of travel
    on the far side from it (the side the follower already is on; the other one when that
    is not free on the map), None when neither is free."""
    c, s = math.cos(follower.yaw), math.sin(follower.yaw)
    back = (follower.x - ASIDE_BACK * c, follower.y - ASIDE_BACK * s)
    vx, vy = velocity
    if math.hypot(vx, vy) < 1e-6:
        vx, vy = follower.x - leader.x, follower.y - leader.y
    norm = math.hypot(vx, vy) or 1.0
    nx, ny = -vy / norm, vx / norm          # left of the leader's line of travel
    if nx * (follower.x - leader.x) + ny * (follower.y - leader.y) < 0:
        nx, ny = -nx, -ny
    for side in (1.0, -1.0):
        spot = (back[0] + side * ASIDE_SIDE * nx, back[1] + side * ASIDE_SIDE * ny)
        if free_space is None or free_space.clear(spot[0], spot[1], ASIDE_CLEARANCE):
            return spot
    return None


def drop_passed(points, follower, reach):
    """Drop the crumbs of the leader's trail (a list, oldest first) up to the last one
    within reach of the follower, keeping the latest: laid as the leader went by beside
    the follower, they are no corner for it to turn. How many were dropped."""
    last = None
    for i, (x, y) in enumerate(points[:-1]):
        if math.hypot(x - follower.x, y - follower.y) < reach:
            last = i
    if last is None:
        return 0
    del points[:last + 1]
    return last + 1


def reverse_steer(follower, target, speed):
    """(linear, angular) that backs the follower along the arc through target (pure
    pursuit with a negative speed: the arc tangent to the robot's axis at its centre)."""
    dx, dy = target[0] - follower.x, target[1] - follower.y
    c, s = math.cos(follower.yaw), math.sin(follower.yaw)
    x, y = c * dx + s * dy, -s * dx + c * dy
    d2 = x * x + y * y
    if d2 < 1e-9:
        return 0.0, 0.0
    curvature = 2.0 * y / d2
    if x > 0:
        # the crumb is ahead (the trail turns back): turn on the spot until it is behind
        return 0.0, math.copysign(min(1.0, 4.0 * speed), -y if y else 1.0)
    v = -speed
    return v, max(-1.0, min(1.0, v * curvature))


class GiveWay:
    def __init__(self, params):
        """params: following.types.FollowerParams (its give_way_* fields)."""
        self.params = params
        self.trail = OwnTrail(CRUMB_SPACING, TRAIL_LENGTH)
        self.active = False
        self.reason = None
        self.start = None          # when the episode started
        self.backed = 0.0          # m backed in this episode
        self._last_xy = None       # the follower's position at the previous tick backing
        self._off_since = None     # since when the leader has not been on the way
        self._paused_until = None  # after an episode that hit its timeout
        self._goal = None          # the leader's goal being watched for progress
        self._goal_time = None     # when it was first seen
        self._history = deque()    # (t, x, y) of the leader, for stuck_time
        self._aside = None         # the spot backed aside to in this episode (no trail)
        self._stuck_at = None      # (x, y, goal) where the leader was found stuck
        self._refuge = None        # this episode's RefugeDrive (False: there is none)
        self.arrived = None        # when this episode reached its refuge
        self.watch_start = None    # when the latest episode ended: watching the leader go by

    def observe(self, now, follower, leader, goal):
        """Record the follower's trail (when not backing), the leader's goal and the
        leader's position (a Pose2D estimate, or None when not seen)."""
        if follower is not None and not self.active:
            self.trail.add(follower.x, follower.y)
        key = None if goal is None or goal.ended else (goal.room, goal.pose)
        if key != self._goal:
            self._goal, self._goal_time = key, now
        if leader is not None:
            self._history.append((now, leader.x, leader.y))
        keep = 2.0 * self.params.give_way_stuck_time
        while self._history and self._history[0][0] < now - keep:
            self._history.popleft()

    def on_way(self, now, follower, leader, velocity):
        """Why the follower stands on the leader's way, or None."""
        p = self.params
        still = self._still_stuck(leader)
        if still is not None:
            return still
        margin = p.give_way_margin if self.active else 0.0
        gap = math.dist((follower.x, follower.y), (leader.x, leader.y))
        if gap > p.give_way_distance + margin or gap < 1e-6:
            return None
        ux, uy = (follower.x - leader.x) / gap, (follower.y - leader.y) / gap
        vx, vy = velocity
        closing = vx * ux + vy * uy
        speed = math.hypot(vx, vy)
        # facing the follower's side: it turned back (a leader seen from behind whose
        # estimate creeps nearer is the follower's own motion seen through its latency)
        facing = math.cos(leader.yaw) * ux + math.sin(leader.yaw) * uy > 0
        if closing > p.give_way_approach_speed and speed > 0 and facing:
            # the follower's distance from the leader's line of travel
            off = abs(vx * (follower.y - leader.y) - vy * (follower.x - leader.x)) / speed
            if off <= p.give_way_lateral + margin:
                return 'the leader comes towards the follower (%.2f m/s, %.2f m away, %.2f m ' \
                    'off its line)' % (closing, gap, off)
        stuck = self._stuck(now, leader)
        if stuck is not None:
            self._stuck_at = (leader.x, leader.y, self._goal)
            return stuck + ', %.2f m from the follower' % gap
        return None

    @property
    def travelling(self):
        """On the way to a refuge (it needs no sight of the stuck leader meanwhile)."""
        return self.active and bool(self._refuge) and self.arrived is None

    @property
    def stuck(self):
        """The leader was found stuck and has not got going since."""
        return self._stuck_at is not None

    def _still_stuck(self, leader):
        if self._stuck_at is None:
            return None
        x, y, goal = self._stuck_at
        if goal != self._goal or math.dist((x, y), (leader.x, leader.y)) >= STUCK_LEFT:
            self._stuck_at = None
            return None
        return 'the leader is still stuck at (%.2f, %.2f) on its way to room %s' \
            % (x, y, goal[0])

    def _stuck(self, now, leader):
        p = self.params
        if self._goal is None or now - self._goal_time < p.give_way_stuck_time:
            return None
        gx, gy = self._goal[1][0], self._goal[1][1]
        if math.dist((gx, gy), (leader.x, leader.y)) <= p.give_way_goal_far:
            return None
        start = now - p.give_way_stuck_time
        window = [(t, x, y) for t, x, y in self._history if t >= start]
        # seen all along (a leader out of sight may have moved and come back)
        times = [start] + [t for t, _, _ in window] + [now]
        if not window or max(b - a for a, b in zip(times, times[1:])) > STUCK_GAP:
            return None
        moved = max(math.dist((x, y), (leader.x, leader.y)) for _, x, y in window)
        if moved >= p.give_way_stuck_motion:
            return None
        return 'the leader has not moved towards room %s for %.1f s (moved %.2f m)' \
            % (self._goal[0], now - self._goal_time, moved)

    def step(self, now, follower, leader, velocity, rear_clearance, free_space=None,
             front_clearance=None):
        """(command or None, events): a GiveWayCommand while giving way, None otherwise;
        events are the texts of an episode's start and end, for the log. free_space
        (following.free_space.FreeSpace, or None) checks the spot backed aside to and finds
        the refuge from a stuck leader; rear_clearance and front_clearance (m, laser, or
        None) are the room behind and ahead."""
        p, events = self.params, []
        why = self.on_way(now, follower, leader, velocity)
        if not self.active:
            paused = self._paused_until is not None and now < self._paused_until
            if why is None or paused:
                return None, events
            self.active, self.reason, self.start = True, why, now
            self.backed, self._last_xy, self._off_since = 0.0, None, None
            self._aside, self.watch_start, self._refuge = None, None, None
            self.arrived = None
            self._find_refuge(follower, leader, free_space)
            how = 'backing along its own trail' if self.trail.points else 'backing aside'
            if self._refuge:
                how = 'to (%.2f, %.2f), off its way to its goal' % self._refuge.refuge
            events.append('giving way: %s: %s' % (why, how))
        elif self._refuge is None and self._find_refuge(follower, leader, free_space):
            events.append('giving way: %s: to (%.2f, %.2f), off its way to its goal'
                          % ((why,) + self._refuge.refuge))
        if self._last_xy is not None:
            self.backed += math.dist(self._last_xy, (follower.x, follower.y))
        self._last_xy = (follower.x, follower.y)
        if why is None:
            self._off_since = now if self._off_since is None else self._off_since
            if now - self._off_since >= p.give_way_hold:
                events.append(self.end(now, 'the leader has not been on the way for %.1f s'
                                       % p.give_way_hold))
                return None, events
            # the leader is going by: stand (the machine turns to face it, to keep it in view)
            return GiveWayCommand(0.0, 0.0), events
        else:
            self._off_since = None
        if now - self.start > p.give_way_timeout:
            self._paused_until = now + p.give_way_timeout
            events.append(self.end(now, 'giving way took longer than %.0f s'
                                   % p.give_way_timeout))
            return None, events
        if self._refuge:
            command = self._refuge.command(follower, p.give_way_speed, LOOKAHEAD)
            if command is None:
                self.arrived = now if self.arrived is None else self.arrived
        else:
            target = self.trail.behind(follower.x, follower.y, LOOKAHEAD)
            if target is None:
                target = self._aside_target(follower, leader, velocity, free_space)
            command = None if target is None or self.backed >= p.give_way_max_back or \
                self._onto_goal(follower, target) else \
                reverse_steer(follower, target, p.give_way_speed)
        if command is None:
            return GiveWayCommand(0.0, 0.0), events
        # backing (and turning on the spot to back) needs room behind, driving room ahead
        clearance = front_clearance if command[0] > 0.0 else rear_clearance
        if clearance is not None and clearance < p.min_backoff_clearance:
            return GiveWayCommand(0.0, 0.0), events
        return GiveWayCommand(*command), events

    def _onto_goal(self, follower, target):
        """The follower is within GOAL_KEEP of the leader's goal and target is nearer it:
        where the leader is going, it would be in the way."""
        if self._goal is None:
            return False
        goal, here = self._goal[1][:2], (follower.x, follower.y)
        return math.dist(here, goal) < GOAL_KEEP and math.dist(target, goal) < math.dist(here, goal)

    def _find_refuge(self, follower, leader, free_space):
        """Once an episode, with the leader found stuck and a map: the way to a refuge off
        its way; True when there is one."""
        if self._stuck_at is None or free_space is None:
            return False
        way = refuge_path(free_space, follower, leader, self._stuck_at[2][1][:2])
        self._refuge = RefugeDrive(way) if way else False
        return bool(self._refuge)

    def _aside_target(self, follower, leader, velocity, free_space):
        """The spot to back aside to (chosen once an episode), None when there is none or
        it has been reached."""
        if self._aside is None:
            self._aside = aside_spot(follower, leader, velocity, free_space) or ()
        if not self._aside or math.dist(self._aside, (follower.x, follower.y)) < ASIDE_REACHED:
            return None
        return self._aside

    def end(self, now, why):
        """End the episode (the machine calls this when the marker is lost, too); unless it
        timed out, the follower then watches the leader go by."""
        self.active = False
        timed_out = self._paused_until is not None and now < self._paused_until
        self.watch_start = None if timed_out else now
        watch = '' if timed_out else '; watching the leader go by for up to %.1f s' \
            % self.params.give_way_watch
        return 'giving way ends: %s (backed %.2f m in %.1f s)%s' % (
            why, self.backed, now - self.start, watch)

    def watching(self, now, age=None):
        """True within give_way_watch s after an episode's end, and after that while the
        marker was last seen (age s ago) within that time (the machine ends the watch once
        the marker has been lost for give_way_watch)."""
        if self.watch_start is None:
            return False
        end = self.watch_start + self.params.give_way_watch
        return now <= end or (age is not None and now - age <= end)

    def stop_watching(self, now, why):
        """End the watch; the text for the log."""
        since, self.watch_start = self.watch_start, None
        return 'watching the leader go by ends after %.1f s: %s' % (now - since, why)
