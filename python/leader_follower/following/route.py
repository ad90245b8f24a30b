"""The leader's way to its goal on the map: where a leader lost from sight should be by now.

The leader drives to its room with move_base, so from where it was last seen it keeps to a
short way with room for the robot. RouteField holds the distance along such ways to the
goal for every spot of the map with `clearance` of free space (on a grid of about `cell`
metres, by wavefronts that alternate 8- and 4-neighbour steps: at most 6 % short of the
straight distance); `route` walks down it from a spot to the goal.
"""
import math

import cv2
import numpy as np

SNAP = 0.5   # m: a spot without clearance (beside a wall) starts from the nearest one this near
CLEARANCE = 0.18   # m of free space round every spot of a way
CROSS = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]], dtype=np.uint8)
SQUARE = np.ones((3, 3), dtype=np.uint8)


class RouteField:
    def __init__(self, free_space, goal, clearance=CLEARANCE, cell=0.1):
        """free_space: following.free_space.FreeSpace; goal: (x, y)."""
        res = free_space.resolution
        self.step = max(1, int(round(cell / res)))
        self.cell, self.origin = self.step * res, free_space.origin
        room = cv2.distanceTransform(free_space.free.astype(np.uint8), cv2.DIST_L2, 5) * res
        half = self.step // 2
        self.room = room[half::self.step, half::self.step]   # m to the nearest obstacle
        self.passable = self.room >= clearance
        self.distance = np.full(self.passable.shape, np.inf)
        start = self._snap(*goal)
        if start is None:
            return
        reached = np.zeros(self.passable.shape, dtype=np.uint8)
        reached[start] = 1
        self.distance[start] = 0.0
        passable, n = self.passable.astype(np.uint8), 0
        while True:
            n += 1
            grown = cv2.dilate(reached, SQUARE if n % 2 else CROSS) & passable
            new = (grown > 0) & (reached == 0)
            if not new.any():
                break
            self.distance[new] = n * self.cell
            reached |= new.astype(np.uint8)

    def valid(self):
        return bool(np.isfinite(self.distance).any())

    def index(self, x, y):
        return (int(math.floor((y - self.origin[1]) / self.cell)),
                int(math.floor((x - self.origin[0]) / self.cell)))

    def centre(self, index):
        return (self.origin[0] + (index[1] + 0.5) * self.cell,
                self.origin[1] + (index[0] + 0.5) * self.cell)

    def inside(self, index):
        rows, cols = self.passable.shape
        return 0 <= index[0] < rows and 0 <= index[1] < cols

    def _snap(self, x, y):
        """The passable cell of (x, y), else the nearest one within SNAP; None when none."""
        here = self.index(x, y)
        reach = int(math.ceil(SNAP / self.cell))
        best, best_gap = None, math.inf
        for dr in range(-reach, reach + 1):
            for dc in range(-reach, reach + 1):
                index = (here[0] + dr, here[1] + dc)
                gap = math.hypot(dr, dc) * self.cell
                if gap <= SNAP and gap < best_gap and self.inside(index) and \
                        self.passable[index]:
                    best, best_gap = index, gap
        return best

    def remaining(self, x, y):
        """Distance (m) along the way from (x, y) to the goal; inf when there is none."""
        index = self._snap(x, y)
        return math.inf if index is None else float(self.distance[index])

    def route(self, x, y, length=math.inf):
        """Points (x, y) from (x, y) down the field to the goal, at most `length` (m) along;
        [] when (x, y) has no way there."""
        index = self._snap(x, y)
        if index is None or not math.isfinite(self.distance[index]):
            return []
        points, along = [(x, y)], 0.0
        while self.distance[index] > 0.0 and along < length:
            best = min(((index[0] + dr, index[1] + dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)
                        if (dr or dc) and self.inside((index[0] + dr, index[1] + dc))),
                       key=lambda k: (self.distance[k], abs(k[0] - index[0]) +
                                      abs(k[1] - index[1])))
            if not self.distance[best] < self.distance[index]:
                break
            index = best
            centre = self.centre(index)
            along += math.dist(points[-1], centre)
            points.append(centre)
        return points


def point_along(points, length):
    """The point `length` (m) along a polyline (its end when shorter) and the heading of the
    stretch it lies on (None for a single point)."""
    if not points:
        return None, None
    heading = None
    for a, b in zip(points, points[1:]):
        step = math.dist(a, b)
        if step <= 0.0:
            continue
        heading = math.atan2(b[1] - a[1], b[0] - a[0])
        if length <= step:
            t = length / step
            return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])), heading
        length -= step
    return points[-1], heading
