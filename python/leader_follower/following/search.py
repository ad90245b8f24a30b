"""The follower's rotate_search and explore modes (see machine.py for the whole machine):
the methods of FollowerMachine that search for a lost leader, kept apart from following it.
They share the machine's state; FollowerMachine is the only class that uses them."""
import math

from leader_follower import goal_geometry as geo
from leader_follower.following import viewing
from leader_follower.following.route import CLEARANCE, RouteField, point_along
from leader_follower.following.types import (
    EXPLORE, NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED, ROTATE_SEARCH, Note, Velocity)
from leader_follower.transforms import normalize_angle, yaw_of

EXPLORE_RETRY = 2.0   # s (sim) between a failed explore goal and the next try
SPOT_CLEARANCE = 0.25  # m of free map round a spot the follower chooses itself (the Waffle's
#                        circumscribed radius): move_base refuses goals in obstacles
SEARCH_STALL = 2.0    # s (sim): a search turn that has not turned 0.1 rad by then is refused
SEARCH_ESCAPE = 3.0   # s (sim) of driving (backoff_speed) to find room to turn in place
ESCAPE_BESIDE = 0.05  # m: a nearest return this close to abeam is beside the robot
ESCAPE_WORSE = 0.02   # m: the room to turn shrank by this much: driving does not help
WATCH_SPEED = 0.3     # rad/s: explore waiting where the leader will come looks round this fast
# explore reckons a lost leader on along its way at this share of the speed it was last seen
# at (at least CHASE_MIN_SPEED m/s): behind it the follower faces it, ahead it would not
CHASE_SHARE = 0.8
CHASE_MIN_SPEED = 0.1
# m round the follower that the chased way keeps out of (with the way's own clearance, the
# leader's centre 0.58 m from the follower's): the leader's move_base sees the follower on
# its laser and plans round it, the long way when the follower stands in the short one
FOLLOWER_BLOCK = 0.4


class SearchModes:
    """rotate_search and explore, mixed into FollowerMachine."""

    def _start_search(self, inputs, reason):
        self._cancel(inputs.nav, reason)
        self._turning = self._to_trail_end = False
        direction = 1.0
        seen = self.last_leader
        if seen is not None and inputs.follower is not None:
            direction = viewing.search_direction(inputs.follower, seen, self.tracker.heading())
        if self._turn_blocked_towards(inputs, direction) and \
                not self._turn_blocked_towards(inputs, -direction):
            direction = -direction    # the swept room is on the other side only
        yaw = inputs.follower.yaw if inputs.follower is not None else None
        self._search = [inputs.now, 0.0, yaw, direction, None]
        self._escaped = self._waiting = False
        self._enter(ROTATE_SEARCH, reason)
        if not self._turn_blocked_towards(inputs, direction):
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
        blocked = self._turn_blocked_towards(inputs, search[3])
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
        blocked = self._turn_blocked_towards(inputs, direction)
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
        goal = self._explore_goal(inputs)
        if goal is None:
            self.searched_last_room = ended
            self._wait(inputs, 'no marker after rotate&search (%s) at room %s'
                       % (how, self.last_room.room))
            return
        self._via, along = self._explore_via(inputs.follower, inputs.free_space)
        self._begin_explore(inputs, 'no marker after rotate&search (%s)' % how, along, goal)

    def _explore_on_along_the_trail(self, inputs, why):
        """detect_follow's limit ran out while the leader, last seen farther than
        view_turn_distance or where the map hides it from the follower, is somewhere ahead
        along its trail (gone round a corner or behind something): a turn in place would
        only lose ground, so explore goes on along the trail at once; False when there is
        no such trail or /leader_goal yet."""
        seen, follower = self.last_leader, inputs.follower
        if seen is None or follower is None or self.last_room is None:
            return False
        if geo.distance(follower, seen) <= self.params.view_turn_distance and \
                not self._hidden(follower, seen):
            return False
        self._via, along = self._explore_via(follower, inputs.free_space)
        if not along:
            self._via = None
            return False
        self._cancel(inputs.nav, why)
        self._turning = self._to_trail_end = False
        self._begin_explore(inputs, why, along, None)
        return True

    def _begin_explore(self, inputs, why, along, goal):
        self._via_along = along
        self._waiting = False
        if along:
            self._enter(EXPLORE, "%s: driving along the leader's trail to (%.2f, %.2f), then "
                        'where it was heading, then to room %s'
                        % (why, self._via.x, self._via.y, self.last_room.room))
            self._send(self._via, inputs.now, "explore along the leader's trail")
        elif self._via is not None:
            self._enter(EXPLORE, '%s: driving to (%.2f, %.2f), where the leader was heading, '
                        'then to room %s' % (why, self._via.x, self._via.y, self.last_room.room))
            self._send(self._via, inputs.now, 'explore where the leader was heading')
        else:
            self._enter(EXPLORE, '%s: driving %s' % (why, self._towards(self.last_room.room)))
            self._send(goal, inputs.now, 'explore ' + self._towards(self.last_room.room))
        self.explored_room, self.explore_start, self._failed_at = self.last_room, inputs.now, None

    def _explore_via(self, follower, free_space=None):
        """Explore's goal before the leader's room: (pose, True) on along the leader's trail
        to following_distance short of where it was last seen (to the very spot when the map
        hides a leader that was moving on there), a lookahead at a time (so
        that the planner cannot take another way round); (pose, False) then beyond it where
        the leader was heading; (None, False) when neither is left."""
        seen = self.last_leader
        if not self._via_used and seen is not None and follower is not None:
            seen = seen._replace(yaw=self.tracker.heading())
            self._via_short = self._trail_end_short(follower, seen,
                                                    self.params.following_distance)
            step = self.trail.ahead(follower, seen, self.params.lookahead, self._via_short)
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
        if self._via_used or seen is None or heading is None or follower is None or \
                self._leader_route(free_space) is not None:
            return None   # (with the way to the leader's goal known, explore goes after it)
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
        turn = 0.0 if self._turn_blocked_towards(inputs, self._search[3]) else \
            self._search[3] * WATCH_SPEED
        self._out.append(Velocity(0.0, turn))
        return True

    def _explore_goal(self, inputs):
        """Where explore drives: while the leader should still be on its way to its goal
        (_chase_goal), following_distance behind where it should be by now (self._chasing);
        then short of the leader's goal by following_distance, facing it; when the follower
        is already there, short of where the leader was last seen if that is within
        lookahead (farther, the straight line to it may cross walls: the follower watches
        from the room instead); None when near both."""
        follower = inputs.follower
        chase = self._chase_goal(inputs)
        self._chasing = chase is not None
        if chase is not None:
            return chase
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

    def _leader_route(self, free_space):
        """The way to the leader's goal on the map (a RouteField, kept per map and goal);
        None without a map, a goal, or a way there."""
        if free_space is None or self.last_room is None:
            return None
        key = (id(free_space), tuple(self.last_room.pose[:2]))
        if self._route_key != key:
            field = RouteField(free_space, self.last_room.pose[:2])
            self._route_key, self._route = key, field if field.valid() else None
        return self._route

    def _chase_goal(self, inputs):
        """following_distance behind where the lost leader should be by now on its way from
        where it was last seen to its goal (CHASE_SHARE of its speed then), facing there;
        None when it should be arriving (then the goal itself is explore's), or with no way
        or follower pose."""
        p, seen, stamp = self.params, self.last_leader, self.tracker.stamp
        route = self._leader_route(inputs.free_space)
        if route is None or seen is None or stamp is None or inputs.follower is None:
            return None
        key = (route, seen.x, seen.y)
        if self._chase_key != key:   # one walk down the field per loss, not one per tick
            points = self._way_round(route, seen, inputs.follower, inputs.free_space)
            self._chase_key = key
            self._chase_way = points, sum(math.dist(a, b) for a, b in zip(points, points[1:]))
        points, total = self._chase_way
        speed = CHASE_SHARE * min(max(self.tracker.speed(), CHASE_MIN_SPEED),
                                  p.max_leader_speed)
        ahead = speed * (inputs.now - stamp)
        if len(points) < 2 or ahead >= total - p.following_distance:
            return None
        (x, y), _ = point_along(points, ahead)
        (gx, gy), heading = point_along(points, max(ahead - p.following_distance, 0.0))
        if math.hypot(x - gx, y - gy) > 1e-3:
            heading = math.atan2(y - gy, x - gx)
        return geo.Pose2D(gx, gy, heading)

    def _way_round(self, route, seen, follower, free_space):
        """The leader's way from where it was last seen to its goal as points: the map's
        shortest (route's), or, when that passes the follower, the shortest round it; the
        map's when there is no way round."""
        near = FOLLOWER_BLOCK + CLEARANCE
        points = route.route(seen.x, seen.y)
        if all(math.hypot(x - follower.x, y - follower.y) >= near for x, y in points):
            return points
        around = RouteField(free_space.without(follower.x, follower.y, FOLLOWER_BLOCK),
                            self.last_room.pose[:2]).route(seen.x, seen.y)
        return around or points

    def _chase(self, inputs, room):
        """One tick of explore after where the leader should be: the goal moved on as the
        reckoning does, the leader's goal at once when the leader should be arriving."""
        p = self.params
        goal = self._explore_goal(inputs)
        if goal is None:
            self._start_search(inputs, 'near room %s, where the leader should be arriving'
                               % room)
            return
        if not self._chasing:
            self._out.append(Note('explore: the leader should be arriving at room %s: driving '
                                  'there' % room))
            self._send(goal, inputs.now, 'explore to room %s' % room)
            return
        moved = self.last_goal is None or \
            geo.distance(goal, self.last_goal) >= p.goal_displacement or \
            geo.heading_difference(goal, self.last_goal) >= p.goal_heading_change
        if moved and inputs.now - self.last_goal_time >= p.min_goal_interval:
            self._send(goal, inputs.now, 'explore ' + self._towards(room))

    def _towards(self, room):
        """Where explore's goal from _explore_goal lies, in words."""
        if self._chasing:
            return 'after where the leader should be by now on its way to room %s' % room
        return 'to room %s' % room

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
                    yaw=self.tracker.heading()), p.lookahead, self._via_short)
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
                goal = self._explore_goal(inputs)
                if goal is None:
                    self._start_search(inputs, "%s the end of the leader's trail, near room %s"
                                       % (how, room))
                else:
                    self._out.append(Note("explore: %s the end of the leader's trail: driving "
                                          '%s' % (how, self._towards(room))))
                    self._send(goal, inputs.now, 'explore ' + self._towards(room))
                return
            how = 'reached' if inputs.nav == NAV_SUCCEEDED else 'could not reach'
            self._via = None
            goal = self._explore_goal(inputs)
            if goal is None:
                self._start_search(inputs, '%s where the leader was heading, near room %s'
                                   % (how, room))
            else:
                self._out.append(Note('explore: %s where the leader was heading: driving %s'
                                      % (how, self._towards(room))))
                self._send(goal, inputs.now, 'explore ' + self._towards(room))
            return
        self._via = None
        if self.last_room != self.explored_room:
            self.explored_room, self.explore_start = self.last_room, inputs.now
            self._failed_at = None
            goal = self._explore_goal(inputs)
            if goal is not None:
                self._send(goal, inputs.now, "the leader's goal changed: " + self._towards(room))
            else:
                self.searched_last_room = ended
                self._start_search(inputs, "already near room %s, the leader's new goal" % room)
        elif self._chasing and inputs.nav != NAV_FAILED and \
                inputs.now - self.explore_start <= self.params.explore_timeout:
            self._chase(inputs, room)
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
                goal = self._explore_goal(inputs)
                if goal is None:
                    self._start_search(inputs, 'explore goal to room %s failed and the follower '
                                       'is near it' % room)
                else:
                    self._send(goal, inputs.now, 'explore %s again' % self._towards(room))
