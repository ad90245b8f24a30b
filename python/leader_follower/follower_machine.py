"""The follower's state machine (the seed's Algorithm 3), with the course's failures fixed.

detect_follow: a fresh detection puts a goal on the line of sight, following_distance short
  of the leader; no new goal for a small displacement; too close: stop, closer: back off.
rotate_search: the marker is lost; turn in place (<= 1.82 rad/s) for up to search_angle.
explore: drive to the leader's current goal (/leader_goal) while still looking.
stopped: the tour ended and the follower caught up (or searched the last room in vain).
A fresh detection returns to detect_follow from any mode at once. step() never blocks:
time comes in with the inputs, so a unit test drives it with a fake clock.
"""
import math

from leader_follower import goal_geometry as geo
from leader_follower.follower_types import (
    DETECT_FOLLOW, EXPLORE, NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED, ROTATE_SEARCH,
    STOPPED, CancelGoal, Exit, ModeChange, Note, SendGoal, Velocity)
from leader_follower.freshness import detection_age, is_fresh
from leader_follower.transforms import normalize_angle, yaw_of


class FollowerMachine:
    def __init__(self, params, start_time):
        self.params = params.validate()
        self.mode = DETECT_FOLLOW
        self.reason = 'starting: waiting up to %.1f s for the marker' % params.startup_grace
        self.start_time = start_time
        self.last_leader = None       # last leader pose seen fresh
        self.last_goal = None         # last goal sent (follow or explore)
        self.last_goal_time = None
        self.last_room = None         # last room of the tour, kept after the end
        self.searched_last_room = False
        self.explored_room = None     # the leader goal explore is driving to
        self._search = None           # (start time, turned angle, previous yaw, direction)
        self._last_note = None
        self.end_time = None          # when the tour's end was first seen
        self._chased = False          # drove to where the leader was last seen, since
        self._out = []

    def step(self, inputs):
        """Commands for this tick (a list of follower_types namedtuples)."""
        self._out = []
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
        if inputs.leader is not None and is_fresh(inputs.detection_stamp, inputs.now, p.freshness):
            self._seen(inputs, ended)
        elif self.mode == DETECT_FOLLOW:
            self._lost(inputs)
        elif self.mode == ROTATE_SEARCH:
            self._rotate(inputs, ended)
        elif self.mode == EXPLORE:
            self._explore(inputs, ended)
        return self._out

    def _enter(self, mode, reason):
        self._out.append(ModeChange(mode, self.mode, reason))
        self.mode, self.reason = mode, reason

    def _send(self, pose, now, reason):
        self._out.append(SendGoal(pose, reason))
        self.last_goal, self.last_goal_time = pose, now

    def _cancel(self, nav, reason):
        """Forget the goal; a finished one too, so the next tick's nav state is idle."""
        if nav != NAV_IDLE:
            self._out.append(CancelGoal(reason))
        self.last_goal = None

    def _seen(self, inputs, ended):
        leader, follower = inputs.leader, inputs.follower
        self.last_leader = leader
        self._chased, self._last_note = False, None
        if self.mode != DETECT_FOLLOW:
            age = detection_age(inputs.detection_stamp, inputs.now)
            if self.mode == ROTATE_SEARCH:
                self._out.append(Velocity(0.0, 0.0))
            else:
                self._cancel(inputs.nav, 'marker seen again')
            self._enter(DETECT_FOLLOW, 'marker seen (image %.2f s old) during %s'
                        % (age, self.mode))
        if follower is None:
            return
        gap = geo.distance(follower, leader)
        if ended and gap <= self.params.catch_up_distance:
            self._stop(inputs.nav, "the leader's tour has ended and the follower caught up "
                       "with it (%.2f m apart)" % gap)
            return
        self._follow(inputs, gap, ended)

    def _follow(self, inputs, gap, ended):
        p, follower, leader = self.params, inputs.follower, inputs.leader
        if gap < p.stop_distance:
            self._cancel(inputs.nav, 'too close to the leader (%.2f m)' % gap)
            backing = gap < p.backoff_distance and (
                inputs.rear_clearance is None or inputs.rear_clearance >= p.min_backoff_clearance)
            self._out.append(Velocity(-p.backoff_speed if backing else 0.0, 0.0))
            return
        if gap <= p.following_distance + p.goal_displacement:
            return
        goal = geo.follow_goal(follower, leader, p.following_distance, p.goal_heading)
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
        if self.last_leader is None and inputs.now - self.start_time < p.startup_grace:
            return
        if p.finish_goal_when_lost and inputs.nav == NAV_ACTIVE and self.last_goal is not None:
            return
        if p.chase_when_lost and self._chase(inputs):
            return
        age = detection_age(inputs.detection_stamp, inputs.now)
        if age is not None and age < p.freshness + p.lost_grace:
            return
        why = 'no marker seen yet' if age is None else \
            'marker lost: latest image %.2f s old > %.2f s' % (age, p.freshness)
        self._start_search(inputs, why)

    def _chase(self, inputs):
        """Once per loss: drive to following_distance short of where the leader was last
        seen, with its heading, so the camera looks the way it went (e.g. round a corner).
        Not closer: below ~0.6 m the marker leaves the camera's vertical field of view."""
        p, seen, follower = self.params, self.last_leader, inputs.follower
        if self._chased or seen is None or follower is None:
            return False
        self._chased = True
        if geo.distance(follower, seen) <= p.following_distance + p.goal_displacement:
            return False
        goal = geo.follow_goal(follower, seen, p.following_distance, 'leader')
        self._send(goal, inputs.now, 'marker lost: to where the leader was last seen')
        self._out.append(Note('marker lost: driving to where the leader was last seen '
                              '(%.2f, %.2f)' % (seen.x, seen.y)))
        return True

    def _start_search(self, inputs, reason):
        self._cancel(inputs.nav, reason)
        direction = 1.0
        if self.last_leader is not None and inputs.follower is not None:
            f, seen = inputs.follower, self.last_leader
            bearing = math.atan2(seen.y - f.y, seen.x - f.x)
            direction = -1.0 if normalize_angle(bearing - f.yaw) < 0 else 1.0
        yaw = inputs.follower.yaw if inputs.follower is not None else None
        self._search = [inputs.now, 0.0, yaw, direction]
        self._enter(ROTATE_SEARCH, reason)
        if not self._turn_blocked(inputs):
            self._out.append(Velocity(0.0, direction * self.params.search_speed))

    def _turn_blocked(self, inputs):
        return inputs.turn_clearance is not None and \
            inputs.turn_clearance < self.params.min_turn_clearance

    def _rotate(self, inputs, ended):
        p = self.params
        start, turned, previous, direction = self._search
        if inputs.follower is not None:
            if previous is not None:
                turned += abs(normalize_angle(inputs.follower.yaw - previous))
            previous = inputs.follower.yaw
        self._search = [start, turned, previous, direction]
        time_limit = 2.0 * p.search_angle / p.search_speed + 2.0
        timed_out = inputs.now - start >= time_limit
        blocked = self._turn_blocked(inputs)
        if turned < p.search_angle and not timed_out and not blocked:
            self._out.append(Velocity(0.0, direction * p.search_speed))
            return
        self._out.append(Velocity(0.0, 0.0))
        if blocked:
            how = 'could not turn in place (an obstacle %.2f m from the centre) after %.2f rad' \
                % (inputs.turn_clearance, turned)
        elif timed_out:
            how = 'turned only %.2f rad in %.1f s' % (turned, inputs.now - start)
        else:
            how = 'turned %.2f rad' % turned
        if ended and (self.searched_last_room or self.last_room is None):
            self._stop(inputs.nav, "the leader's tour has ended; the follower %s at the last "
                       "room without seeing the marker" % how)
            return
        if self.last_room is None:
            self._search_again(inputs, 'no marker after a full turn and no /leader_goal yet')
            return
        goal = self._explore_goal(inputs.follower)
        if goal is None:
            self.searched_last_room = ended
            self._search_again(inputs, 'no marker after a full turn at room %s'
                               % self.last_room.room)
            return
        self._enter(EXPLORE, 'no marker after rotate&search (%s): driving to room %s'
                    % (how, self.last_room.room))
        self._send(goal, inputs.now, 'explore to room %s' % self.last_room.room)
        self.explored_room = self.last_room

    def _search_again(self, inputs, why):
        text = why + ': searching again'
        if text != self._last_note:
            self._out.append(Note(text))
        self._last_note = text
        self._search = [inputs.now, 0.0, self._search[2], self._search[3]]

    def _explore_goal(self, follower):
        """Short of the leader's goal by following_distance, facing it; None when near it."""
        x, y, _, qx, qy, qz, qw = self.last_room.pose
        room = geo.Pose2D(x, y, yaw_of((qx, qy, qz, qw)))
        if follower is None:
            return room
        p = self.params
        if geo.distance(follower, room) <= p.following_distance + p.goal_displacement:
            return None
        return geo.follow_goal(follower, room, p.following_distance, 'line_of_sight')

    def _explore(self, inputs, ended):
        room = self.last_room.room
        if self.last_room != self.explored_room:
            self.explored_room = self.last_room
            goal = self._explore_goal(inputs.follower)
            if goal is not None:
                self._send(goal, inputs.now, "the leader's goal changed to room %s" % room)
            else:
                self.searched_last_room = ended
                self._start_search(inputs, "already near room %s, the leader's new goal" % room)
        elif inputs.nav == NAV_SUCCEEDED:
            self.searched_last_room = ended
            self._start_search(inputs, 'reached room %s without seeing the marker' % room)
        elif inputs.nav in (NAV_FAILED, NAV_IDLE):
            self._start_search(inputs, 'explore goal to room %s failed' % room)

    def _stop(self, nav, reason):
        self._cancel(nav, reason)
        self._out.append(Velocity(0.0, 0.0))
        self._enter(STOPPED, reason)
        self._out.append(Exit('follower: %s; stopping' % reason))
