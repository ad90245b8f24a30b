"""The follower's state machine: detect_follow, rotate_search, explore, stopped.
(rotate_search and explore: following/search.py.)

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
from leader_follower.following.search import SPOT_CLEARANCE, SearchModes
from leader_follower.following.tracker import LeaderTracker
from leader_follower.following.trail import Trail
from leader_follower.following.types import (
    DETECT_FOLLOW, EXPLORE, NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED, ROTATE_SEARCH,
    STOPPED, CancelGoal, Exit, ModeChange, Note, SendGoal, Velocity)
from leader_follower.freshness import detection_age, is_fresh

FREE_STEP = 0.05      # m, steps of a goal moved out of an obstacle towards the follower
FREE_SHIFT = 0.3      # m, first a goal moves at most this far, to the nearest free spot
# rad: a face turn starts only with this much swept room that way (Inputs.turn_room), or
# the whole turn when it is smaller: one tick at max_turn_speed (1.2 rad/s, 0.12 rad) and
# braking from it at the Waffle's 3.2 rad/s^2 (0.225 rad)
MIN_TURN_ROOM = 0.35
SIGHT_SHORT = 0.2     # m, the map's line of sight ends this short of the leader's centre
SIGHT_RADIUS = 0.08   # m, and keeps this clear: the marker plate is 0.15 m wide


class FollowerMachine(SearchModes):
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
        self._via_short = params.following_distance   # that far short of its end
        self._chasing = False         # explore drives after where the leader should be
        self._route_key = self._route = None   # the way to the leader's goal, of which map
        self._chase_key = self._chase_way = None   # (points, length) from where last seen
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
            self.trail.prune(inputs.follower, self._open_sight)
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
        """A goal whose spot is not free on the map moves to the nearest free spot within
        FREE_SHIFT (beside a pillar: moved towards the follower it could end at the
        follower), else towards the follower until it is free (a bad estimate of the leader
        put a crumb in a wall); as it is otherwise."""
        space, follower = self._free_space, self._follower
        if space is None or follower is None or space.clear(pose.x, pose.y, SPOT_CLEARANCE):
            return pose
        near = space.nearest_clear(pose.x, pose.y, SPOT_CLEARANCE, FREE_SHIFT,
                                   (follower.x, follower.y))
        if near is not None:
            return pose._replace(x=near[0], y=near[1])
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

    @staticmethod
    def _room_towards(inputs, direction):
        """The swept room (rad) for a turn in place that way (direction > 0: left), None
        without turn_room."""
        if inputs.turn_room is None:
            return None
        return inputs.turn_room[0 if direction > 0 else 1]

    def _turn_blocked_towards(self, inputs, direction):
        """No room for a long turn in place that way (direction > 0: left): less than
        MIN_TURN_ROOM swept room, or without turn_room a return within min_turn_clearance."""
        room = self._room_towards(inputs, direction)
        return self._turn_blocked(inputs) if room is None else room < MIN_TURN_ROOM

    def _can_turn(self, inputs, error):
        """Room to turn in place towards a bearing error: the swept footprint's room that way
        when the scan gives it (a return beside the robot's short front half leaves a turn
        one way), else no return within min_turn_clearance."""
        room = self._room_towards(inputs, error)
        return not self._turn_blocked(inputs) if room is None else \
            room >= min(abs(error), MIN_TURN_ROOM)

    def _seen(self, inputs, ended):
        follower = inputs.follower
        self._to_trail_end, self._last_note, self._via_used = False, None, False
        self._chasing = False
        if self.mode != DETECT_FOLLOW:
            age = detection_age(inputs.detection_stamp, inputs.now)
            if self.mode == ROTATE_SEARCH or self._waiting:
                self._out.append(Velocity(0.0, 0.0))
            if self.mode != ROTATE_SEARCH:
                self._cancel(inputs.nav, 'marker seen again')
            self._waiting = False
            self._enter(DETECT_FOLLOW, 'marker seen (image %.2f s old) during %s'
                        % (age, self.mode))
            self.trail.keep_last()   # the crumbs before the loss are stale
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
                                             inputs.free_space, inputs.front_clearance)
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
        # on the way to a refuge from a stuck leader the follower drives its way: turns to
        # keep the leader in view would undo its steering
        off = viewing.needs_turn(viewing.bearing_error(inputs.follower, leader), p.view_limit)
        if not self.give_way.travelling and (off or self._turning) and \
                self._face_by(inputs, leader, p.view_limit):
            return True
        self._turning = False
        self._out.append(Velocity(command.linear, command.angular))
        return True

    def _end_give_way(self, inputs, age):
        """The marker lost while giving way: go on with the predicted leader for
        predict_limit, then end the episode (from a stuck leader, which turns on the spot in
        its recovery: give_way_timeout on the way to the refuge, then lost_timeout after the
        latest detection or the arrival there); then, while watching the leader go by, face
        where it drives on (the marker lost for at most give_way_watch). True meanwhile."""
        p, give_way = self.params, self.give_way
        if not give_way.active and not give_way.watching(inputs.now, age):
            return False
        if give_way.active:
            limit, lost = p.predict_limit, age
            if give_way.stuck and age is not None:
                limit = p.give_way_timeout if give_way.travelling else p.lost_timeout
                if give_way.arrived is not None:
                    lost = min(age, inputs.now - give_way.arrived)
            if age is not None and lost <= limit and inputs.follower is not None:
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
        if self._hidden(inputs.follower, leader):
            # behind a pillar or round a corner by now: the trail, not a turn, finds it
            self._out.append(Note(give_way.stop_watching(
                inputs.now, 'marker lost for %.2f s, the leader driven on where the map hides '
                'it' % age)))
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
        if not viewing.needs_turn(error, limit) or not self._can_turn(inputs, error):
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
            if viewing.needs_turn(error, p.face_tolerance) and self._can_turn(inputs, error):
                turn = viewing.turn_rate(error, p.turn_gain, p.max_turn_speed)
            self._turning = False
            self._out.append(Velocity(-p.backoff_speed if backing else 0.0, turn))
            return
        error = viewing.bearing_error(follower, leader)
        # with no room to turn in place the goal is kept: cancelling it would only be sent
        # again next tick, and driving on along the trail leads to room
        can_turn = self._can_turn(inputs, error)
        age = self.tracker.age(inputs.now)
        in_sight = age is not None and age <= p.freshness
        # where a leader in sight will be speed_lead from now: the follower sets off after
        # one that drives away before it is farther than following_distance, and a goal
        # that far ahead is not reached (and stopped at) again and again on the way
        ahead = self.tracker.estimate(inputs.now + p.speed_lead) if in_sight else leader
        if geo.distance(follower, ahead) <= p.following_distance + p.goal_displacement:
            # at the goal's distance: face the leader when standing, and before it leaves
            # the image when the last stretch of a goal is still being driven; a goal taken
            # ahead of a leader that has stopped since ends the drive near stop_distance,
            # where the marker's top leaves the image: stop short of that
            near = gap < p.stop_distance + p.goal_displacement
            if inputs.nav != NAV_ACTIVE or near or (
                    can_turn and viewing.needs_turn(error, p.view_limit) and
                    not self._hidden(follower, leader)):
                if inputs.nav == NAV_ACTIVE:
                    self._cancel(inputs.nav, 'near the leader (%.2f m): standing, facing it'
                                 % gap if near else 'turning towards the leader near the goal')
                self._face(inputs, leader, p.face_tolerance)
            return
        # view_turn_pause keeps a turn and move_base's turn onto the path after it from
        # undoing each other (round a corner the two point different ways): the tracker's
        # prediction and the trail carry the follower through the short loss meanwhile
        paused = self._turn_end is not None and inputs.now - self._turn_end < p.view_turn_pause
        # a leader behind a wall or a pillar on the map is not brought into view by turning:
        # driving on along the trail, round what hides it, is
        if can_turn and gap <= p.view_turn_distance and not self._hidden(follower, leader) and (
                self._turning or (not paused and viewing.needs_turn(error, p.view_limit))):
            if self.last_goal is not None or inputs.nav == NAV_ACTIVE:
                self._cancel(inputs.nav, 'turning towards the leader')
            if self._face(inputs, leader, p.view_limit):
                return
        elif self._turning:
            self._out.append(Velocity(0.0, 0.0))
            self._turning = False
        if in_sight and self._straight_way_clear(follower, ahead, p.following_distance):
            # the trail's corners only matter where the leader can go out of sight: with the
            # way open, its bends would turn the follower away from the leader in view
            goal = geo.follow_goal(follower, ahead, p.following_distance, 'line_of_sight')
        else:
            goal = self.trail.goal(follower, ahead, p.following_distance, p.lookahead)
        if ended and inputs.nav == NAV_SUCCEEDED and in_sight:
            # after the tour a reached goal left the follower short of catch_up_distance (the
            # trail winds there, or move_base's xy_goal_tolerance ended the drive before
            # it): sent again it would be reached again at once, for ever. The marker is in
            # sight, so the line of sight to the standing leader is open; a goal on it as
            # near as a goal may be (stop_distance + goal_displacement) takes the follower
            # past catch_up_distance, where it stops
            goal = geo.follow_goal(follower, leader, p.stop_distance + p.goal_displacement,
                                   'line_of_sight')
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

    def _hidden(self, follower, leader):
        """Something on the map lies between the follower and the leader (False without a
        map)."""
        return not self._open_sight((follower.x, follower.y), (leader.x, leader.y))

    def _open_sight(self, here, there):
        """Nothing on the map lies between the two points (True without a map)."""
        space = self._free_space
        return space is None or \
            space.sight(here[0], here[1], there[0], there[1], SIGHT_SHORT, SIGHT_RADIUS)

    def _trail_end_short(self, follower, seen, short):
        """How far short of where the leader was last seen its trail is driven: `short`, or
        0 for a leader that was moving on where the map hides it (round a pillar or a
        corner): the follower drives to the very spot, from where it can look round."""
        moving = self.tracker.speed() >= 0.05
        return 0.0 if moving and self._hidden(follower, seen) else short

    def _straight_way_clear(self, follower, leader, short):
        """The straight way from the follower to short of the leader is clear on the map by
        line_of_sight_clearance."""
        space, clearance = self._free_space, self.params.line_of_sight_clearance
        length = geo.distance(follower, leader) - short
        if space is None or clearance <= 0.0 or length <= 0.0:
            return False
        heading = math.atan2(leader.y - follower.y, leader.x - follower.x)
        return space.reach(follower.x, follower.y, heading, length, clearance) >= \
            length - FREE_STEP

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
            why = 'marker lost: no detection for %.2f s > lost_timeout %.2f s' % (
                age, p.lost_timeout)
            if not self._explore_on_along_the_trail(inputs, why):
                self._start_search(inputs, why)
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
            goal = None
            # near or far: with a face towards every side, a lost leader has mostly gone
            # behind something (a pillar, a door's edge, a corner), so the trail finds it
            self._trail_seen = None
            if end is not None:
                seen = geo.Pose2D(end[0], end[1], self.tracker.heading())
                short = self._trail_end_short(follower, seen, p.following_distance if
                                              self.tracker.speed() < 0.05 else p.stop_distance)
                self._trail_seen = seen, short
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

    def _stop(self, nav, reason):
        self._cancel(nav, reason)
        self._out.append(Velocity(0.0, 0.0))
        self._enter(STOPPED, reason)
        self._out.append(Exit('follower: %s; stopping' % reason))
