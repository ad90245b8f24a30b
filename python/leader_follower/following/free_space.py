"""Free space of the map (an occupancy grid as map_server publishes it): where a goal of the
follower's own choosing may lie, and how far a straight line from a spot stays free."""
import math

import numpy as np

OCCUPIED = 50   # a cell of this occupancy (percent) or more is an obstacle; -1 is unknown


def centre_offsets(origin, cell, cols, rows, x, y):
    """The offsets from (x, y) of the centres of the grid columns and rows `cols`, `rows`
    (index arrays) of a grid of square cells of side `cell` whose corner is at origin
    (x, y): the x offsets of the columns and the y offsets of the rows, as arrays."""
    return (origin[0] + (np.asarray(cols) + 0.5) * cell - x,
            origin[1] + (np.asarray(rows) + 0.5) * cell - y)


class FreeSpace:
    def __init__(self, cells, resolution, origin_x, origin_y):
        """cells: (height, width) occupancy in percent, -1 unknown, row 0 at origin_y;
        the grid's origin yaw is taken as 0 (map_server's maps)."""
        cells = np.asarray(cells)
        self.free = (cells >= 0) & (cells < OCCUPIED)
        self.resolution, self.origin = float(resolution), (float(origin_x), float(origin_y))

    def without(self, x, y, radius):
        """A copy in which the disc of radius round (x, y) is not free (a robot stands there)."""
        other = FreeSpace.__new__(FreeSpace)
        other.resolution, other.origin = self.resolution, self.origin
        height, width = self.free.shape
        cols, rows = centre_offsets(self.origin, self.resolution, np.arange(width),
                                    np.arange(height), x, y)
        other.free = self.free & (np.hypot(cols[None, :], rows[:, None]) > radius)
        return other

    def clear(self, x, y, radius):
        """True when every cell within radius of (x, y) is known and free (and in the map)."""
        res, (ox, oy) = self.resolution, self.origin
        height, width = self.free.shape
        c0, c1 = math.floor((x - radius - ox) / res), math.floor((x + radius - ox) / res)
        r0, r1 = math.floor((y - radius - oy) / res), math.floor((y + radius - oy) / res)
        if c0 < 0 or r0 < 0 or c1 >= width or r1 >= height:
            return False
        cols, rows = centre_offsets(self.origin, res, np.arange(c0, c1 + 1),
                                    np.arange(r0, r1 + 1), x, y)
        near = np.hypot(cols[None, :], rows[:, None]) <= radius + 0.5 * res
        near[math.floor((y - oy) / res) - r0, math.floor((x - ox) / res) - c0] = True
        return bool(np.all(self.free[r0:r1 + 1, c0:c1 + 1][near]))

    def nearest_clear(self, x, y, radius, max_shift, towards, step=0.05, directions=16):
        """The spot within max_shift of (x, y) nearest to it whose disc of radius is clear,
        of equally near ones the one nearest to towards (x, y); None when there is none."""
        for k in range(1, int(max_shift / step + 1e-9) + 1):
            shift = k * step
            spots = [(x + shift * math.cos(a), y + shift * math.sin(a))
                     for a in (2.0 * math.pi * i / directions for i in range(directions))]
            spots.sort(key=lambda s: math.hypot(s[0] - towards[0], s[1] - towards[1]))
            for spot in spots:
                if self.clear(spot[0], spot[1], radius):
                    return spot
        return None

    def reach(self, x, y, heading, length, radius, step=0.05):
        """How far (m, at most length) a disc of radius can go from (x, y) along heading
        before it touches an obstacle, unknown space or the map's edge."""
        reached, d = 0.0, step
        while d <= length + 1e-9:
            if not self.clear(x + d * math.cos(heading), y + d * math.sin(heading), radius):
                break
            reached, d = d, d + step
        return reached

    def sight(self, x0, y0, x1, y1, short=0.0, radius=0.0, step=0.05):
        """True when the straight line from (x0, y0) to `short` before (x1, y1), widened by
        radius, covers only known free cells: nothing on the map hides the one from the
        other."""
        full = math.hypot(x1 - x0, y1 - y0)
        for k in range(int((full - short) / step) + 1):
            t = k * step / full
            if not self.clear(x0 + t * (x1 - x0), y0 + t * (y1 - y0), radius):
                return False
        return True
