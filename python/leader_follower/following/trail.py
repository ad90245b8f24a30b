"""The leader's breadcrumbs: where it was seen, in order, and the follower's goal along them.

The goal lies on the path follower -> crumbs ahead of it -> leader, `distance` short of the leader
measured along that path, and never more than `lookahead` along it from the follower: so
the follower turns the corners the leader turned instead of cutting across them. Crumbs
the follower has come within `reach` of are dropped with all before them (when the
leader's path loops back past the follower, the loop is dropped too). A later crumb within
`shortcut` of the follower whose way along the trail is more than `detour` times longer than
the straight line (the leader turned back and passed the follower, e.g. at a U-turn) also
drops everything before it, when `sight` (if given) finds the straight line to it open: the
follower turns where it is instead of driving the loop. A crumb hidden behind a pillar the
leader drove round is no such pass: the follower drives round the pillar the same way.
When the marker is lost, `ahead` gives the next goal along the crumbs towards where the leader
was last seen, never farther than `lookahead`: a far goal lets the planner take another way
round an obstacle than the leader took.
"""
import math

from leader_follower.goal_geometry import Pose2D


class Trail:
    def __init__(self, spacing=0.15, reach=0.35, max_length=40.0, shortcut=0.9, detour=3.0):
        self.spacing, self.reach, self.max_length = spacing, reach, max_length
        self.shortcut, self.detour = shortcut, detour
        self.points = []

    def __len__(self):
        return len(self.points)

    def add(self, x, y):
        if self.points and math.hypot(x - self.points[-1][0],
                                      y - self.points[-1][1]) < self.spacing:
            return
        self.points.append((x, y))
        while len(self.points) > 2 and self.length() > self.max_length:
            self.points.pop(0)

    def length(self):
        return sum(math.dist(a, b) for a, b in zip(self.points, self.points[1:]))

    def keep_last(self):
        """Drop every crumb but the latest (an empty trail stays empty)."""
        del self.points[:-1]

    def end(self):
        """The latest crumb (where the leader was last seen), None when empty."""
        return self.points[-1] if self.points else None

    def prune(self, follower, sight=None):
        """Drop the crumbs up to the last one the follower is within reach of, or that it
        is within shortcut of while the trail's way there (from the crumb ahead of it) is a
        detour and sight((x, y), crumb) (when given) is true."""
        here, last = (follower.x, follower.y), None
        for i, point in enumerate(self.points):
            if math.dist(here, point) < self.reach:
                last = i
        start = self._nearest(follower)
        along, previous = 0.0, here
        for i in range(start, len(self.points)):
            along += math.dist(previous, self.points[i])
            previous = self.points[i]
            gap = math.dist(here, previous)
            if gap < self.shortcut and along > self.detour * max(gap, self.reach) and \
                    (last is None or i > last) and (sight is None or sight(here, previous)):
                last = i
        if last is not None:
            del self.points[:last + 1]

    def remaining(self, follower):
        """Path length from the follower along the crumbs ahead of it to the latest one."""
        path = [(follower.x, follower.y)] + self.points[self._nearest(follower):]
        return sum(math.dist(a, b) for a, b in zip(path, path[1:]))

    def _nearest(self, follower):
        """Index of the first crumb still ahead: the nearest one, or the one after it when
        the follower is already past it towards the next."""
        if not self.points:
            return 0
        here = (follower.x, follower.y)
        i = min(range(len(self.points)), key=lambda k: math.dist(here, self.points[k]))
        if i + 1 < len(self.points) and math.dist(here, self.points[i + 1]) < \
                math.dist(self.points[i], self.points[i + 1]):
            i += 1
        return i

    def goal(self, follower, leader, distance, lookahead):
        """Pose2D on the path, `distance` short of the leader and at most `lookahead`
        from the follower along the path, facing the leader; None when the follower is
        already within `distance` of the leader along the path."""
        path = [(follower.x, follower.y)] + self.points[self._nearest(follower):] + \
            [(leader.x, leader.y)]
        lengths = [math.dist(a, b) for a, b in zip(path, path[1:])]
        target = min(sum(lengths) - distance, lookahead)
        if target <= 0:
            return None
        for (a, b), length in zip(zip(path, path[1:]), lengths):
            if target <= length and length > 0:
                t = target / length
                x, y = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
                break
            target -= length
        else:
            x, y = path[-1]
        if math.hypot(leader.x - x, leader.y - y) > 1e-6:
            yaw = math.atan2(leader.y - y, leader.x - x)
        else:
            yaw = leader.yaw
        return Pose2D(x, y, yaw)

    def ahead(self, follower, seen, lookahead, short=0.0):
        """The next goal along the crumbs towards `seen` (where the leader was last seen,
        its yaw the heading to face there), `short` of it and at most `lookahead` from the
        follower along the path: facing along the path on the way, `seen`'s yaw at the
        end. None when the follower is within `reach` of that end."""
        path = [(follower.x, follower.y)] + self.points[self._nearest(follower):] + \
            [(seen.x, seen.y)]
        lengths = [math.dist(a, b) for a, b in zip(path, path[1:])]
        left = sum(lengths) - short
        if left < self.reach:
            return None
        target = min(left, lookahead)
        for (a, b), length in zip(zip(path, path[1:]), lengths):
            if target <= length and length > 0:
                t = target / length
                x, y = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
                yaw = math.atan2(b[1] - a[1], b[0] - a[0])
                break
            target -= length
        else:
            (x, y), yaw = path[-1], seen.yaw
        if left <= lookahead + 1e-9:
            yaw = seen.yaw
        return Pose2D(x, y, yaw)
