"""The follower's state machine: detect_follow, rotate_search, explore, stopped.

detect_follow: every accepted detection feeds the tracker and the trail; the goal lies on
  the leader's trail, following_distance short of it (at most lookahead ahead), facing
  it. Too close: stand still, closer: back off, both turning to face the leader. Within
  following distance and standing:
  turn to face the leader. Driving, the leader more than view_limit off the camera's axis
  and near: stop and turn towards it before the marker leaves the image. Marker lost: go
  on towards the predicted leader for predict_limit, then along the trail, a lookahead at
  a time, to its end (where the leader was last seen, facing where it was heading); when
  the trail runs out, or after
  lost_timeout without a detection, rotate_search; a leader lost within
  view_turn_distance with the trail's end at hand is faced (or backed away from, when too
  near to see) and waited for near_wait first.
rotate_search: turn in place towards where the leader was heading, up to search_angle
  (time-capped); with no room to turn, first back away (or drive forward) for at most
  SEARCH_ESCAPE; then explore.
explore: first on along the trail (a lookahead at a time) to following_distance short of
  where the leader was last seen, then following_distance beyond that along its heading
  (once per loss, never past the leader's goal), then to the leader's current goal
  (/leader_goal), while looking; with nowhere left to go (at the leader's goal, or no goal
  yet), wait there looking round; reached, failed or explore_timeout: rotate_search again.
stopped: the tour ended and the follower caught up (or searched the last room in vain).
A fresh detection returns to detect_follow from any mode at once. step() never blocks:
time comes in with the inputs, so a unit test drives it with a fake clock.
"""
import math

from leader_follower import goal_geometry as geo
from leader_follower.following import viewing
from leader_follower.following.give_way import GiveWay, drop_passed, extrapolate
from leader_follower.following.tracker import LeaderTracker
from leader_follower.following.trail import Trail
from leader_follower.following.types import (
    DETECT_FOLLOW, EXPLORE, NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED, ROTATE_SEARCH,
    STOPPED, CancelGoal, Exit, ModeChange, Note, SendGoal, Velocity)
from leader_follower.freshness import detection_age, is_fresh
from leader_follower.transforms import normalize_angle, yaw_of

EXPLORE_RETRY = 2.0   # s (sim) between a failed explore goal and the next try
SPOT_CLEARANCE = 0.25  # m of free map round a spot the follower chooses itself (the Waffle's
#                        circumscribed radius): move_base refuses goals in obstacles
FREE_STEP = 0.05      # m, steps of a goal moved out of an obstacle towards the follower
SEARCH_STALL = 2.0    # s (sim): a search turn that has not turned 0.1 rad by then is refused
SEARCH_ESCAPE = 3.0   # s (sim) of driving (backoff_speed) to find room to turn in place
ESCAPE_BESIDE = 0.05  # m: a nearest return this close to abeam is beside the robot
ESCAPE_WORSE = 0.02   # m: the room to turn shrank by this much: driving does not help
WATCH_SPEED = 0.3     # rad/s: explore waiting where the leader will come looks round this fast


class FollowerMachine:
    def __init__(self, params, start_time):
        self.params = p = params.validate()
        self.mode = DETECT_FOLLOW
        self.reason = 'starting: waiting up to %.1f s for the marker' % p.startup_grace
        self.start_time = start_time
        self.tracker = LeaderTracker(p.tracker_gate, p.max_leader_speed,
                                     predict_limit=p.predict_limit)
        self.trail = Trail(p.crumb_spacing, p.trail_reach, shortcut=p.trail_shortcut)
        self.give_way = GiveWay(p)
        self.last_stamp = None        # the latest detection stamp fed to the tracker
        self.last_goal = None         # last goal sent (follow or explore)
        self.last_goal_time = None
        self.last_room = None         # last room of the tour, kept after the end
        self.searched_last_room = False
        self.explored_room = None     # the leader goal explore is driving to
        self.explore_start = None
        self._failed_at = None        # when explore's goal failed (retried after a pause)
        self._search = None           # [start time, turned angle, previous yaw, direction,
        #                               when the drive to room for turning began, or None]
        self._escaped = False         # this search has driven to room for turning once
        self._waiting = False         # explore has nowhere to go: it waits, looking round
        self._last_note = None
        self.end_time = None          # when the tour's end was first seen
        self._to_trail_end = False    # the lost follower drives along the trail to its end
        self._trail_seen = None       # (where the leader was last seen, how far short) then
        self._via = None              # explore's first goal: where the leader was heading
        self._via_used = False        # that goal was tried since the last detection
        self._via_along = False       # explore's first goal is a stretch of the trail
        self._turning = False         # a view turn is under way (direct velocity)
        self._turn_end = None         # when the latest view turn ended
        self._out = []
        self._free_space = self._follower = None   # of the current tick, for _send

    @property
    def last_leader(self):
        return self.tracker.pose

    def step(self, inputs):
        """Commands for this tick (a list of following.types namedtuples)."""
        self._out = []
        self._free_space, self._follower = inputs.free_space, inputs.follower
        if self.mode == STOPPED:
            return self._out
        goal = inputs.leader_goal
        if goal is not None and not goal.ended:
            self.last_room = goal
        ended = inputs.mission_ended or (goal is not None and goal.ended)
        p = self.params
        if ended and self.end_time is None:
            self.end_time = inputs.now
        if ended and inputs.now - self.end_time > p.end_timeout:
            seen = 'never seen' if self.last_leader is None or inputs.follower is None else \
                'last seen %.2f m away' % geo.distance(inputs.follower, self.last_leader)
            self._stop(inputs.nav, "the leader's tour ended %.0f s ago and the follower has not "
                       'caught up (leader %s)' % (inputs.now - self.end_time, seen))
            return self._out
        seen = self._observe(inputs)
        if inputs.follower is not None:
            self.trail.prune(inputs.follower)
        self.give_way.observe(inputs.now, inputs.follower,
                              self.tracker.estimate(inputs.now) if seen else None, goal)
        if seen:
            self._seen(inputs, ended)
        elif self.mode == DETECT_FOLLOW:
            self._lost(inputs)
        elif self.mode == ROTATE_SEARCH:
            self._rotate(inputs, ended)
        elif self.mode == EXPLORE:
            self._explore(inputs, ended)
        return self._out

    def _observe(self, inputs):
        """Feed a new detection to the tracker; True when a fresh one was accepted."""
        stamp = inputs.detection_stamp
        if inputs.leader is None or stamp is None or stamp == self.last_stamp:
            return self.tracker.stamp is not None and \
                is_fresh(self.tracker.stamp, inputs.now, self.params.freshness)
        self.last_stamp = stamp
        if not is_fresh(stamp, inputs.now, self.params.freshness):
            return False
        if not self.tracker.update(inputs.leader, stamp):
            return False
        self.trail.add(self.tracker.pose.x, self.tracker.pose.y)
        return True

    def _enter(self, mode, reason):
        self._out.append(ModeChange(mode, self.mode, reason))
        self.mode, self.reason = mode, reason

    def _send(self, pose, now, reason):
        self._out.append(SendGoal(self._in_free_space(pose), reason))
        self.last_goal, self.last_goal_time = pose, now

    def _in_free_space(self, pose):
        """A goal whose spot is not free on the map (a bad estimate of the leader put a
        crumb in a wall) moves towards the follower until it is; as it is otherwise."""
        space, follower = self._free_space, self._follower
        if space is None or follower is None or space.clear(pose.x, pose.y, SPOT_CLEARANCE):
            return pose
        gap = geo.distance(pose, follower)
        for k in range(1, int(gap / FREE_STEP) + 1):
            t = k * FREE_STEP / gap
            x, y = pose.x + t * (follower.x - pose.x), pose.y + t * (follower.y - pose.y)
            if space.clear(x, y, SPOT_CLEARANCE):
                return pose._replace(x=x, y=y)
        return pose

    def _cancel(self, nav, reason):
        """Forget the goal; a finished one too, so the next tick's nav state is idle."""
        if nav != NAV_IDLE:
            self._out.append(CancelGoal(reason))
        self.last_goal = None

    def _turn_blocked(self, inputs):
        return inputs.turn_clearance is not None and \
            inputs.turn_clearance < self.params.min_turn_clearance

    def _seen(self, inputs, ended):
        follower = inputs.follower
        self._to_trail_end, self._last_note, self._via_used = False, None, False
        if self.mode != DETECT_FOLLOW:
            age = detection_age(inputs.detection_stamp, inputs.now)
            if self.mode == ROTATE_SEARCH or self._waiting:
                self._out.append(Velocity(0.0, 0.0))
            if self.mode != ROTATE_SEARCH:
                self._cancel(inputs.nav, 'marker seen again')
            self._waiting = False
            self._enter(DETECT_FOLLOW, 'marker seen (image %.2f s old) during %s'
                        % (age, self.mode))
            self.trail.points = [self.trail.end()]   # the crumbs before the loss are stale
        if follower is None:
            return
        leader = self.tracker.estimate(inputs.now)
        gap = geo.distance(follower, leader)
        if ended and gap <= self.params.catch_up_distance:
            self._stop(inputs.nav, "the leader's tour has ended and the follower caught up "
                       "with it (%.2f m apart)" % gap)
            return
        if self._give_way(inputs, leader):
            return
        self._follow(inputs, leader, gap, ended)

    def _give_way(self, inputs, leader):
        """Back along the follower's own trail while it stands on the leader's way (see
        give_way.py), turning towards the leader first when it is more than view_limit off
        the camera's axis (going by); after the episode, watch it go by. True while giving
        way or turning to watch."""
        was, p = self.give_way.active, self.params
        command, events = self.give_way.step(inputs.now, inputs.follower, leader,
                                             self.tracker.velocity, inputs.rear_clearance,
                                             inputs.free_space)
        for text in events:
            self._out.append(Note(text))
        if command is None:
            if was:
                self._out.append(Velocity(0.0, 0.0))
            return self._watch_going_by(inputs, leader)
        if self.last_goal is not None or inputs.nav == NAV_ACTIVE:
            self._cancel(inputs.nav, 'giving way to the leader')
        if command.linear == 0.0 and command.angular == 0.0:
            # no room or trail left behind: stand, facing the leader
            if not self._face_by(inputs, leader, p.face_tolerance):
                self._out.append(Velocity(0.0, 0.0))
            return True
        off = viewing.needs_turn(viewing.bearing_error(inputs.follower, leader), p.view_limit)
        if (off or self._turning) and self._face_by(inputs, leader, p.view_limit):
            return True
        self._turning = False
        self._out.append(Velocity(command.linear, command.angular))
        return True

    def _end_give_way(self, inputs, age):
        """The marker lost while giving way: go on with the predicted leader for
        predict_limit, then end the episode; then, while watching the leader go by, face
        where it drives on (the marker lost for at most give_way_watch). True meanwhile."""
        p, give_way = self.params, self.give_way
        if not give_way.active and not give_way.watching(inputs.now, age):
            return False
        if give_way.active:
            if age is not None and age <= p.predict_limit and inputs.follower is not None:
                return self._give_way(inputs, self.tracker.estimate(inputs.now))
            self._out.append(Note(give_way.end(inputs.now, 'marker lost for %.2f s'
                                               % (age or 0.0))))
            self._out.append(Velocity(0.0, 0.0))
        if age is None or inputs.follower is None or self.tracker.pose is None:
            return False
        x, y = extrapolate(self.tracker.pose, self.tracker.velocity, age)
        leader = geo.Pose2D(x, y, self.tracker.pose.yaw)
        if age > p.give_way_watch or \
                geo.distance(inputs.follower, leader) > p.view_turn_distance:
            self._out.append(Note(give_way.stop_watching(
                inputs.now, 'marker lost for %.2f s, %.2f m from the leader driven on'
                % (age, geo.distance(inputs.follower, leader)))))
            return False
        if self.last_goal is not None or inputs.nav == NAV_ACTIVE:
            self._cancel(inputs.nav, 'watching the leader go by')
        if not self._face_by(inputs, leader, p.face_tolerance):
            self._out.append(Velocity(0.0, 0.0))
        return True

    def _watch_going_by(self, inputs, leader):
        """Within give_way_watch after an episode, a seen leader within view_turn_distance
        and more than view_limit off the camera's axis is turned towards (it goes by), and
        the trail's crumbs beside the follower are dropped; True while turning."""
        p = self.params
        if not self.give_way.watching(inputs.now):
            return False
        drop_passed(self.trail.points, inputs.follower, p.give_way_lateral + p.give_way_margin)
        if geo.distance(inputs.follower, leader) > p.view_turn_distance:
            return False
        off = viewing.needs_turn(viewing.bearing_error(inputs.follower, leader), p.view_limit)
        if not (off or self._turning):
            return False
        if self.last_goal is not None or inputs.nav == NAV_ACTIVE:
            self._cancel(inputs.nav, 'turning towards the leader going by')
        return self._face_by(inputs, leader, p.view_limit)

    def _face_by(self, inputs, leader, limit):
        """_face for giving way and watching: these turns do not count as detect_follow's
        view turns (they start no view_turn_pause)."""
        turn_end = self._turn_end
        turning = self._face(inputs, leader, limit)
        self._turn_end = turn_end
        return turning

    def _face(self, inputs, leader, limit):
        """Turn in place towards the leader when it is more than limit off the camera's
        axis and the laser leaves room to turn; True while turning."""
        p = self.params
        error = viewing.bearing_error(inputs.follower, leader)
        if self._turning:
            limit = p.face_tolerance
        if not viewing.needs_turn(error, limit) or self._turn_blocked(inputs):
            if self._turning:
                self._out.append(Velocity(0.0, 0.0))
                self._turning, self._turn_end = False, inputs.now
            return False
        self._turning = True
        self._out.append(Velocity(0.0, viewing.turn_rate(error, p.turn_gain, p.max_turn_speed)))
        return True

    def _follow(self, inputs, leader, gap, ended):
        p, follower = self.params, inputs.follower
        if gap < p.stop_distance:
            self._cancel(inputs.nav, 'too close to the leader (%.2f m)' % gap)
            backing = gap < p.backoff_distance and (
                inputs.rear_clearance is None or inputs.rear_clearance >= p.min_backoff_clearance)
            # keep facing it: a leader that turned back and passes beside the follower is
            # then still in view (or soon again) when it has gone by
            error = viewing.bearing_error(follower, leader)
            turn = 0.0
            if viewing.needs_turn(error, p.face_tolerance) and not self._turn_blocked(inputs):
                turn = viewing.turn_rate(error, p.turn_gain, p.max_turn_speed)
            self._turning = False
            self._out.append(Velocity(-p.backoff_speed if backing else 0.0, turn))
            return
        if gap <= p.following_distance + p.goal_displacement:
            if inputs.nav != NAV_ACTIVE:
                self._face(inputs, leader, p.face_tolerance)
            return
        paused = self._turn_end is not None and inputs.now - self._turn_end < p.view_turn_pause
        if gap <= p.view_turn_distance and (self._turning or (
                not paused and viewing.needs_turn(viewing.bearing_error(follower, leader),
                                                  p.view_limit))):
            if self.last_goal is not None or inputs.nav == NAV_ACTIVE:
                self._cancel(inputs.nav, 'turning towards the leader')
            if self._face(inputs, leader, p.view_limit):
                return
        elif self._turning:
            self._out.append(Velocity(0.0, 0.0))
            self._turning = False
        short = max(p.following_distance - p.speed_lead * self.tracker.speed(),
                    p.stop_distance + p.goal_displacement)
        goal = self.trail.goal(follower, leader, short, p.lookahead)
        if goal is None or geo.distance(goal, follower) < p.goal_displacement:
            return
        if self.last_goal is not None and self.last_goal_time is not None:
            if inputs.now - self.last_goal_time < p.min_goal_interval:
                return
            moved = geo.distance(goal, self.last_goal) >= p.goal_displacement or \
                geo.heading_difference(goal, self.last_goal) >= p.goal_heading_change
            # after the tour a reached goal that left the follower short is sent again, so
            # that it comes within catch_up_distance and stops
            settled = inputs.nav == NAV_ACTIVE or (inputs.nav == NAV_SUCCEEDED and not ended)
            if not moved and settled:
                return
        self._send(goal, inputs.now, 'leader at (%.2f, %.2f), %.2f m away'
                   % (leader.x, leader.y, gap))

    def _lost(self, inputs):
        p = self.params
        age = self.tracker.age(inputs.now)
        if age is None:
            if inputs.now - self.start_time >= p.startup_grace:
                self._start_search(inputs, 'no marker seen within %.1f s' % p.startup_grace)
            return
        if self._end_give_way(inputs, age):
            return
        if self._turning:
            self._out.append(Velocity(0.0, 0.0))
            self._turning = False
        if age > p.lost_timeout:
            self._start_search(inputs, 'marker lost: no detection for %.2f s > lost_timeout '
                               '%.2f s' % (age, p.lost_timeout))
            return
        if inputs.follower is None:
            return
        if age <= p.predict_limit and not self._to_trail_end:
            leader = self.tracker.estimate(inputs.now)
            gap = geo.distance(inputs.follower, leader)
            if gap > p.following_distance + p.goal_displacement:
                self._follow(inputs, leader, gap, False)
            return
        self._follow_trail_to_end(inputs, age)

    def _follow_trail_to_end(self, inputs, age):
        """Drive along the trail to just short of where the leader was last seen, facing
        where it was heading (following_distance short when it had stopped there); the
        trail has run out when the follower is there or move_base cannot get it there."""
        p, follower = self.params, inputs.follower
        if not self._to_trail_end:
            self._to_trail_end = True
            end = self.trail.end()
            short = p.following_distance if self.tracker.speed() < 0.05 else p.stop_distance
            goal = None
            # near or far: with a face towards every side, a lost leader has mostly gone
            # behind something (a pillar, a door's edge, a corner), so the trail finds it
            self._trail_seen = None
            if end is not None:
                self._trail_seen = geo.Pose2D(end[0], end[1], self.tracker.heading()), short
                goal = self.trail.ahead(follower, self._trail_seen[0], p.lookahead, short)
            if goal is not None:
                self._send(goal, inputs.now, 'marker lost: along the trail to where the '
                           'leader was last seen')
                self._out.append(Note('marker lost %.2f s ago: driving along the trail to '
                                      '(%.2f, %.2f), towards where the leader was last seen '
                                      '(%.2f, %.2f)' % (age, goal.x, goal.y, end[0], end[1])))
                return
            self.last_goal = None
        if self.last_goal is not None and self._trail_seen is not None and \
                inputs.nav != NAV_FAILED:
            # a lookahead at a time: the next stretch of the trail as the follower advances
            goal = self.trail.ahead(follower, self._trail_seen[0], p.lookahead,
                                    self._trail_seen[1])
            moved = goal is not None and \
                geo.distance(goal, self.last_goal) >= p.goal_displacement
            if moved or (goal is not None and inputs.nav != NAV_SUCCEEDED):
                if moved and inputs.now - self.last_goal_time >= p.min_goal_interval:
                    self._send(goal, inputs.now, 'marker lost: on along the trail')
                return
        if self.last_goal is not None and inputs.nav == NAV_ACTIVE and \
                geo.distance(self.last_goal, follower) > p.trail_reach:
            return
        seen = self.last_leader
        if inputs.nav != NAV_FAILED and seen is not None and \
                age <= p.predict_limit + p.near_wait and \
                geo.distance(follower, seen) <= p.view_turn_distance:
            # lost this near, the leader is most likely turning on the spot with its marker
            # edge-on: face where it was for near_wait, it may show a face again
            if self.last_goal is not None:
                self._cancel(inputs.nav, 'waiting for the near leader')
            if self._last_note != 'wait':
                self._out.append(Note('marker lost %.2f s ago %.2f m away: facing where the '
                                      'leader was' % (age, geo.distance(follower, seen))))
                self._last_note = 'wait'
            gap = geo.distance(follower, seen)
            if gap < p.stop_distance + p.goal_displacement:
                # too near to see it (the marker leaves the image's bottom): back away
                clear = inputs.rear_clearance is None or \
                    inputs.rear_clearance >= p.min_backoff_clearance
                self._turning = False
                self._out.append(Velocity(-p.backoff_speed if clear else 0.0, 0.0))
            else:
                self._face(inputs, seen, p.face_tolerance)
            return
        why = 'could not drive to its end' if inputs.nav == NAV_FAILED else 'at its end'
        self._start_search(inputs, "marker lost %.2f s ago and the leader's trail ran out "
                           '(%s)' % (age, why))

    def _start_search(self, inputs, reason):
        self._cancel(inputs.nav, reason)
        self._turning = self._to_trail_end = False
        direction = 1.0
        seen = self.last_leader
        if seen is not None and inputs.follower is not None:
            direction = viewing.search_direction(inputs.follower, seen, self.tracker.heading())
        yaw = inputs.follower.yaw if inputs.follower is not None else None
        self._search = [inputs.now, 0.0, yaw, direction, None]
        self._escaped = self._waiting = False
        self._enter(ROTATE_SEARCH, reason)
        if not self._turn_blocked(inputs):
            self._out.append(Velocity(0.0, direction * self.params.search_speed))
        else:
            self._rotate(inputs, False, announce=False)

    def _escape_speed(self, inputs):
        """Speed (m/s) away from the laser return nearest to the centre: back when it is
        ahead, forward when it is behind, with min_backoff_clearance that way; 0 when it is
        beside the robot (driving would not make room) or there is no room that way."""
        p = self.params
        if inputs.nearest_x is None or abs(inputs.nearest_x) < ESCAPE_BESIDE:
            return 0.0
        rear = math.inf if inputs.rear_clearance is None else inputs.rear_clearance
        front = math.inf if inputs.front_clearance is None else inputs.front_clearance
        if inputs.nearest_x > 0.0:
            return -p.backoff_speed if rear >= p.min_backoff_clearance else 0.0
        return p.backoff_speed if front >= p.min_backoff_clearance else 0.0

    def _escape(self, inputs):
        """Drive to room for a turn in place, once per search, for at most SEARCH_ESCAPE and
        only while the room grows; True while driving."""
        search = self._search
        blocked = self._turn_blocked(inputs)
        if search[4] is None and blocked and not self._escaped:
            speed = self._escape_speed(inputs)
            if speed == 0.0:
                return False
            self._escaped, search[4] = True, (inputs.now, speed, inputs.turn_clearance)
            self._out.append(Note('rotate&search: no room to turn in place (an obstacle %.2f m '
                                  'from the centre): driving %s for room first'
                                  % (inputs.turn_clearance,
                                     'back' if speed < 0 else 'forward')))
        if search[4] is None:
            return False
        began, speed, room = search[4]
        shrinking = inputs.turn_clearance is not None and \
            inputs.turn_clearance < room - ESCAPE_WORSE
        if blocked and not shrinking and self._escape_speed(inputs) == speed and \
                inputs.now - began < SEARCH_ESCAPE:
            self._out.append(Velocity(speed, 0.0))
            return True
        search[0], search[4] = inputs.now, None   # the turn's time starts now
        return False

    def _rotate(self, inputs, ended, announce=True):
        p = self.params
        if self._escape(inputs):
            return
        start, turned, previous, direction, _ = self._search
        if inputs.follower is not None:
            if previous is not None:
                turned += abs(normalize_angle(inputs.follower.yaw - previous))
            previous = inputs.follower.yaw
        self._search = [start, turned, previous, direction, None]
        time_limit = 2.0 * p.search_angle / p.search_speed + 2.0
        timed_out = inputs.now - start >= time_limit
        # move_base refuses a turn whose swept footprint is not clear (e.g. in a corner)
        stalled = inputs.now - start >= SEARCH_STALL and turned < 0.1
        blocked = self._turn_blocked(inputs)
        if turned < p.search_angle and not timed_out and not blocked and not stalled:
            self._out.append(Velocity(0.0, direction * p.search_speed))
            return
        if not announce:
            return
        self._out.append(Velocity(0.0, 0.0))
        if blocked:
            how = 'could not turn in place (an obstacle %.2f m from the centre) after %.2f rad' \
                % (inputs.turn_clearance, turned)
        elif timed_out or stalled:
            how = 'turned only %.2f rad in %.1f s' % (turned, inputs.now - start)
        else:
            how = 'turned %.2f rad' % turned
        if ended and (self.searched_last_room or self.last_room is None):
            self._stop(inputs.nav, "the leader's tour has ended; the follower %s at the last "
                       "room without seeing the marker" % how)
            return
        if self.last_room is None:
            self._wait(inputs, 'no marker after rotate&search (%s) and no /leader_goal yet'
                       % how)
            return
        goal = self._explore_goal(inputs.follower)
        if goal is None:
            self.searched_last_room = ended
            self._wait(inputs, 'no marker after rotate&search (%s) at room %s'
                       % (how, self.last_room.room))
            return
        self._via, along = self._explore_via(inputs.follower, inputs.free_space)
        self._via_along = along
        if along:
            self._enter(EXPLORE, 'no marker after rotate&search (%s): driving along the '
                        "leader's trail to (%.2f, %.2f), then where it was heading, then to "
                        'room %s' % (how, self._via.x, self._via.y, self.last_room.room))
            self._send(self._via, inputs.now, "explore along the leader's trail")
        elif self._via is not None:
            self._enter(EXPLORE, 'no marker after rotate&search (%s): driving to (%.2f, %.2f), '
                        'where the leader was heading, then to room %s'
                        % (how, self._via.x, self._via.y, self.last_room.room))
            self._send(self._via, inputs.now, 'explore where the leader was heading')
        else:
            self._enter(EXPLORE, 'no marker after rotate&search (%s): driving to room %s'
                        % (how, self.last_room.room))
            self._send(goal, inputs.now, 'explore to room %s' % self.last_room.room)
        self.explored_room, self.explore_start, self._failed_at = self.last_room, inputs.now, None

    def _explore_via(self, follower, free_space=None):
        """Explore's goal before the leader's room: (pose, True) on along the leader's trail
        to following_distance short of where it was last seen, a lookahead at a time (so
        that the planner cannot take another way round); (pose, False) then beyond it where
        the leader was heading; (None, False) when neither is left."""
        seen = self.last_leader
        if not self._via_used and seen is not None and follower is not None:
            seen = seen._replace(yaw=self.tracker.heading())
            step = self.trail.ahead(follower, seen, self.params.lookahead,
                                    self.params.following_distance)
            if step is not None:
                return step, True
        return self._heading_spot(follower, free_space), False

    def _heading_spot(self, follower, free_space=None):
        """following_distance beyond where the leader was last seen along its heading (a
        search that starts the way the leader went, so that the way to its room is the
        leader's way too; no farther: through a door into a corridor, or round a corner, a
        farther spot lies in the wall ahead), or as far as the map leaves free space that
        way, once per loss; None when unknown or near."""
        seen, heading = self.last_leader, self.tracker.heading()
        if self._via_used or seen is None or heading is None or follower is None:
            return None
        self._via_used = True
        d = self.params.following_distance
        if self.last_room is not None:
            x, y = self.last_room.pose[:2]
            if math.hypot(x - seen.x, y - seen.y) <= d + self.params.following_distance:
                return None   # the leader was arriving at its goal: explore goes there
        if free_space is not None:
            d = free_space.reach(seen.x, seen.y, heading, d, SPOT_CLEARANCE)
        spot = geo.Pose2D(seen.x + d * math.cos(heading), seen.y + d * math.sin(heading),
                          heading)
        near = self.params.following_distance + self.params.goal_displacement
        return spot if geo.distance(follower, spot) > near else None

    def _wait(self, inputs, why):
        """Explore with nowhere left to go: the leader comes to its goal or past where it
        was seen; wait there, looking round, for at most explore_timeout."""
        self._enter(EXPLORE, why + ': waiting here, looking round, for at most '
                    'explore_timeout %.0f s' % self.params.explore_timeout)
        self._waiting, self._via = True, None
        self.explored_room, self.explore_start, self._failed_at = self.last_room, inputs.now, None

    def _watch(self, inputs, ended):
        """One tick of explore's wait; a new leader goal ends it (explore drives there)."""
        p = self.params
        if self.last_room != self.explored_room:
            self._waiting = False
            self._out.append(Velocity(0.0, 0.0))
            self.explored_room = None          # explore below sends the goal of the new room
            return False
        if inputs.now - self.explore_start > p.explore_timeout:
            self._out.append(Velocity(0.0, 0.0))
            self.searched_last_room = ended     # the tour's last room: watched in vain
            self._start_search(inputs, 'waited %.0f s (explore_timeout) without seeing the '
                               'marker' % p.explore_timeout)
            return True
        turn = 0.0 if self._turn_blocked(inputs) else self._search[3] * WATCH_SPEED
        self._out.append(Velocity(0.0, turn))
        return True

    def _explore_goal(self, follower):
        """Short of the leader's goal by following_distance, facing it; when the follower
        is already there, short of where the leader was last seen if that is within
        lookahead (farther, the straight line to it may cross walls: the follower watches
        from the room instead); None when near both."""
        x, y, _, qx, qy, qz, qw = self.last_room.pose
        room = geo.Pose2D(x, y, yaw_of((qx, qy, qz, qw)))
        if follower is None:
            return room
        p = self.params
        near = p.following_distance + p.goal_displacement
        if geo.distance(follower, room) > near:
            return geo.follow_goal(follower, room, p.following_distance, 'line_of_sight')
        seen = self.last_leader
        if seen is not None and near < geo.distance(follower, seen) <= p.lookahead:
            return geo.follow_goal(follower, seen, p.following_distance, 'line_of_sight')
        return None

    def _explore(self, inputs, ended):
        if self._waiting and self._watch(inputs, ended):
            return
        room = self.last_room.room
        if self._via is not None and self.last_room == self.explored_room and \
                inputs.now - self.explore_start <= self.params.explore_timeout:
            p = self.params
            along = self._via_along
            if along and inputs.follower is None:
                return                        # no pose this tick: the trail waits
            if along and inputs.nav != NAV_FAILED:
                step = self.trail.ahead(inputs.follower, self.last_leader._replace(
                    yaw=self.tracker.heading()), p.lookahead, p.following_distance)
                moved = step is not None and geo.distance(step, self._via) >= p.goal_displacement
                if moved and inputs.now - self.last_goal_time >= p.min_goal_interval:
                    self._via = step
                    self._send(step, inputs.now, "explore on along the leader's trail")
                    return
                if moved or (step is not None and inputs.nav == NAV_ACTIVE):
                    return
            if inputs.nav == NAV_ACTIVE and not along:
                return
            if along:
                if inputs.nav == NAV_FAILED:
                    self._via_used = True     # the trail's way is blocked: on to the room
                self._via = self._heading_spot(inputs.follower, inputs.free_space)
                self._via_along = False
                if self._via is not None:
                    self._out.append(Note("explore: at the end of the leader's trail: driving "
                                          'to (%.2f, %.2f), where it was heading'
                                          % (self._via.x, self._via.y)))
                    self._send(self._via, inputs.now, 'explore where the leader was heading')
                    return
                how = 'reached' if inputs.nav != NAV_FAILED else 'could not reach'
                goal = self._explore_goal(inputs.follower)
                if goal is None:
                    self._start_search(inputs, "%s the end of the leader's trail, near room %s"
                                       % (how, room))
                else:
                    self._out.append(Note("explore: %s the end of the leader's trail: driving "
                                          'to room %s' % (how, room)))
                    self._send(goal, inputs.now, 'explore to room %s' % room)
                return
            how = 'reached' if inputs.nav == NAV_SUCCEEDED else 'could not reach'
            self._via = None
            goal = self._explore_goal(inputs.follower)
            if goal is None:
                self._start_search(inputs, '%s where the leader was heading, near room %s'
                                   % (how, room))
            else:
                self._out.append(Note('explore: %s where the leader was heading: driving to '
                                      'room %s' % (how, room)))
                self._send(goal, inputs.now, 'explore to room %s' % room)
            return
        self._via = None
        if self.last_room != self.explored_room:
            self.explored_room, self.explore_start = self.last_room, inputs.now
            self._failed_at = None
            goal = self._explore_goal(inputs.follower)
            if goal is not None:
                self._send(goal, inputs.now, "the leader's goal changed to room %s" % room)
            else:
                self.searched_last_room = ended
                self._start_search(inputs, "already near room %s, the leader's new goal" % room)
        elif inputs.nav == NAV_SUCCEEDED:
            self.searched_last_room = ended
            self._start_search(inputs, 'reached room %s without seeing the marker' % room)
        elif inputs.now - self.explore_start > self.params.explore_timeout:
            self._start_search(inputs, 'explore to room %s took longer than explore_timeout '
                               '%.0f s' % (room, self.params.explore_timeout))
        elif inputs.nav in (NAV_FAILED, NAV_IDLE):
            # move_base refused or gave up (e.g. the follower is pressed against an
            # obstacle: "start is in an obstacle"): back away during a pause, with room
            # behind, then send the goal again, rather than flip modes each tick
            p = self.params
            clear = inputs.rear_clearance is None or \
                inputs.rear_clearance >= p.min_backoff_clearance
            if self._failed_at is None:
                self._failed_at = inputs.now
                self._out.append(Note('explore goal to room %s failed: backing away and trying '
                                      'again in %.0f s' % (room, EXPLORE_RETRY)))
            if inputs.now - self._failed_at < EXPLORE_RETRY:
                self._out.append(Velocity(-p.backoff_speed if clear else 0.0, 0.0))
            else:
                self._out.append(Velocity(0.0, 0.0))
                self._failed_at = None
                goal = self._explore_goal(inputs.follower)
                if goal is None:
                    self._start_search(inputs, 'explore goal to room %s failed and the follower '
                                       'is near it' % room)
                else:
                    self._send(goal, inputs.now, 'explore to room %s again' % room)

    def _stop(self, nav, reason):
        self._cancel(nav, reason)
        self._out.append(Velocity(0.0, 0.0))
        self._enter(STOPPED, reason)
        self._out.append(Exit('follower: %s; stopping' % reason))
