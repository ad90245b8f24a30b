#!/usr/bin/python3
"""Writes the world suite's drawn worlds: for each, maps/<name>.pgm + .yaml (map_server
format), config/worlds/<name>.yaml and its tour config/waypoints/<name>.yaml.

Run: /usr/bin/python3 tools/make_world_suite.py [--out DIR] (with the workspace's setup.bash
sourced: the tours are checked with leader_follower.random_tour); DIR defaults to the
repository (it gets maps/, config/worlds/ and config/waypoints/). The drawings
are plain geometry, so the files come out the same on every run. Each tour is checked:
every room reachable from both starts, with at least TOUR_CLEARANCE m around it.
"""
import argparse
import math
import os
import sys

import cv2
import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOUR_CLEARANCE = 0.75   # m around each room of the suite's own tours
FREE, OCCUPIED, UNKNOWN = 254, 0, 205   # PGM values map_server reads as 0, 100, -1


class Canvas:
    """A map being drawn, in metres; row 0 is the bottom (y = 0)."""

    def __init__(self, width, height, resolution, fill=OCCUPIED):
        self.resolution = resolution
        self.cells = np.full((int(round(height / resolution)), int(round(width / resolution))),
                             fill, np.uint8)

    def _span(self, a, b):
        return int(round(a / self.resolution)), int(round(b / self.resolution))

    def rect(self, x0, y0, x1, y1, value):
        c0, c1 = self._span(x0, x1)
        r0, r1 = self._span(y0, y1)
        self.cells[max(r0, 0):r1, max(c0, 0):c1] = value

    def disk(self, x, y, radius, value):
        rows, cols = np.indices(self.cells.shape)
        cx = (cols + 0.5) * self.resolution
        cy = (rows + 0.5) * self.resolution
        self.cells[np.hypot(cx - x, cy - y) <= radius] = value

    def polygon(self, points, value):
        pts = np.array([[x / self.resolution, y / self.resolution] for x, y in points],
                       np.int32)
        cv2.fillPoly(self.cells, [pts], int(value))

    def walled(self):
        """A one-cell wall round the map's edge, so nothing leaks out of it."""
        for edge in (self.cells[0, :], self.cells[-1, :], self.cells[:, 0], self.cells[:, -1]):
            edge[edge == FREE] = OCCUPIED
        return self


def pillar_arena():
    """A hexagon 7.6 m across with nine pillars (r 0.2 m) on a 1.6 m grid, after
    turtlebot3_world: the pillars hide the marker whenever one stands between the robots."""
    c = Canvas(8.0, 8.0, 0.05)
    hexagon = [(4.0 + 3.8 * math.cos(k * math.pi / 3), 4.0 + 3.8 * math.sin(k * math.pi / 3))
               for k in range(6)]
    c.polygon(hexagon, FREE)
    for i in range(3):
        for j in range(3):
            c.disk(2.4 + 1.6 * i, 2.4 + 1.6 * j, 0.2, OCCUPIED)
    starts = ((4.8, 1.5, 0.0), (3.8, 1.5, 0.0))
    tour = [('centre_east', 4.8, 3.2), ('west', 3.2, 4.8), ('north', 4.8, 6.4),
            ('far_west', 1.6, 3.2), ('east', 6.4, 4.8), ('centre_west', 3.2, 3.2)]
    return c.walled(), starts, tour


def office():
    """Three offices off an L-shaped corridor 1.8 m wide and 38 m long with two 90 degree
    corners; the open-plan office has a block of desks in its middle (two ways round)."""
    c = Canvas(23.0, 14.0, 0.05)
    c.rect(1.0, 1.0, 22.0, 2.8, FREE)        # corridor south
    c.rect(20.2, 1.0, 22.0, 12.5, FREE)      # corridor east
    c.rect(6.0, 10.7, 22.0, 12.5, FREE)      # corridor north
    c.rect(1.0, 2.95, 9.0, 9.5, FREE)        # office west
    c.rect(4.0, 2.8, 5.0, 2.95, FREE)        # its door
    c.rect(9.15, 2.95, 20.05, 10.55, FREE)   # open-plan office
    c.rect(12.0, 2.8, 13.0, 2.95, FREE)      # its door to the south corridor
    c.rect(20.05, 6.0, 20.2, 7.0, FREE)      # its door to the east corridor
    c.rect(1.0, 9.65, 5.85, 13.0, FREE)      # office north-west
    c.rect(5.85, 11.1, 6.0, 12.1, FREE)      # its door to the north corridor
    for desk in ((2.0, 7.0, 3.6, 7.8), (5.5, 4.2, 7.1, 5.0), (1.0, 4.5, 1.8, 6.1),
                 (12.0, 5.5, 17.0, 7.5),      # the central desks
                 (9.15, 8.8, 10.75, 9.6), (18.2, 3.5, 19.4, 4.3), (17.5, 9.5, 19.1, 10.3),
                 (1.0, 12.0, 2.6, 13.0), (4.0, 9.65, 5.0, 10.3)):
        c.rect(*desk, OCCUPIED)
    starts = ((3.5, 1.9, 0.0), (2.5, 1.9, 0.0))
    tour = [('office_west', 6.5, 6.8), ('desks_south', 14.5, 4.3), ('corridor_east', 21.1, 9.0),
            ('corridor_north', 9.0, 11.6), ('office_north', 3.4, 11.3)]
    return c.walled(), starts, tour


def narrow_doors():
    """Six 4 x 4 m rooms in two rows, chained by doorways 0.85 m wide placed off centre,
    so every passage is a turn through a narrow door."""
    c = Canvas(12.6, 8.45, 0.05)
    step, wall = 4.15, 0.15

    def room(i, j):
        return wall + i * step, wall + j * step
    for i in range(3):
        for j in range(2):
            x, y = room(i, j)
            c.rect(x, y, x + 4.0, y + 4.0, FREE)
    door = 0.85
    for (i, j), y in (((0, 0), 1.0), ((1, 0), 3.0)):       # east walls of the south row
        x, y0 = room(i + 1, j)
        c.rect(x - wall, y0 + y - door / 2, x, y0 + y + door / 2, FREE)
    x, y = room(2, 1)                                       # south wall of room (2, 1)
    c.rect(x + 2.0 - door / 2, y - wall, x + 2.0 + door / 2, y, FREE)
    for (i, j), y in (((1, 1), 2.0), ((0, 1), 3.2)):       # east walls of the north row
        x, y0 = room(i + 1, j)
        c.rect(x - wall, y0 + y - door / 2, x, y0 + y + door / 2, FREE)
    starts = ((2.6, 2.15, 0.0), (1.6, 2.15, 0.0))
    tour = [('room_b', 6.2, 2.2), ('room_c', 10.3, 2.0), ('room_f', 10.4, 6.3),
            ('room_e', 6.2, 6.4), ('room_d', 2.1, 6.2)]
    return c.walled(), starts, tour


def open_hall():
    """An 18 x 14 m hall with four square columns: the leader starts 4 m ahead, so the
    marker is small in the image, and the tour crosses the hall corner to corner."""
    c = Canvas(18.0, 14.0, 0.05, fill=FREE)
    for x, y in ((6.0, 5.0), (12.0, 5.0), (6.0, 9.0), (12.0, 9.0)):
        c.rect(x - 0.25, y - 0.25, x + 0.25, y + 0.25, OCCUPIED)
    starts = ((6.0, 2.5, 0.0), (2.0, 2.5, 0.0))
    tour = [('southeast', 15.5, 2.5), ('northeast', 15.5, 11.5), ('middle', 9.0, 7.0),
            ('northwest', 2.5, 11.5), ('north', 9.0, 12.0)]
    return c.walled(), starts, tour


def cluttered_room():
    """A 9 x 7 m living room at 0.025 m per cell whose furniture is unknown cells (-1), as
    a SLAM map leaves what the laser saw only in part: sofa, table, shelves, chairs, a bed."""
    c = Canvas(9.0, 7.0, 0.025)
    c.rect(0.15, 0.15, 8.85, 6.85, FREE)
    for piece in ((1.0, 5.9, 3.2, 6.85),          # sofa against the north wall
                  (3.6, 2.8, 5.0, 3.8),           # table
                  (7.9, 1.0, 8.85, 4.0),          # shelves on the east wall
                  (2.0, 3.2, 2.6, 3.8), (5.6, 4.6, 6.2, 5.2),   # chairs
                  (0.15, 0.15, 1.2, 1.7),         # cupboard in the south-west corner
                  (6.0, 0.15, 7.0, 0.6)):         # low cabinet
        c.rect(*piece, UNKNOWN)
    c.disk(6.9, 6.2, 0.3, UNKNOWN)                # plant
    starts = ((2.4, 1.3, 0.0), (1.6, 2.3, -0.9))
    tour = [('east', 6.5, 2.0), ('north', 4.3, 5.2), ('west', 1.2, 4.4),
            ('southeast', 6.6, 3.4), ('centre', 4.3, 1.6)]
    return c.walled(), starts, tour


def u_turn_loop():
    """A corridor 1.8 m wide round a 10 x 4 m block: the tour goes round, turns back on
    itself (the leader passes the follower the other way), then closes the loop."""
    c = Canvas(14.0, 8.0, 0.05)
    c.rect(0.2, 0.2, 13.8, 7.8, FREE)
    c.rect(2.0, 2.0, 12.0, 6.0, OCCUPIED)
    starts = ((4.0, 1.1, 0.0), (3.0, 1.1, 0.0))
    tour = [('south_east', 11.0, 1.1), ('east', 12.9, 5.0), ('north', 7.0, 6.9),
            ('back_east', 12.9, 3.0), ('west', 1.1, 4.0), ('north_west', 4.0, 6.9)]
    return c.walled(), starts, tour


WORLDS = {'pillar_arena': pillar_arena, 'office': office, 'narrow_doors': narrow_doors,
          'open_hall': open_hall, 'cluttered_room': cluttered_room, 'u_turn_loop': u_turn_loop}


def write_map(out, name, canvas):
    image = np.flipud(canvas.cells)
    height, width = image.shape
    pgm = os.path.join(out, 'maps', name + '.pgm')
    with open(pgm + '.tmp', 'wb') as stream:
        stream.write(b'P5\n%d %d\n255\n' % (width, height))
        stream.write(image.tobytes())
    os.replace(pgm + '.tmp', pgm)
    write_text(os.path.join(out, 'maps', name + '.yaml'),
               'image: %s.pgm\nresolution: %.6f\norigin: [0.000000, 0.000000, 0.000000]\n'
               'negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n'
               % (name, canvas.resolution))


def write_world(out, name, doc, starts):
    (lx, ly, lyaw), (fx, fy, fyaw) = starts
    summary = ' '.join(line.strip() for line in doc.strip().splitlines())
    write_text(os.path.join(out, 'config', 'worlds', name + '.yaml'),
               '# %s\n# Generated by tools/make_world_suite.py. Schema: config/worlds/README.md.\n'
               'map: ../../maps/%s.yaml\nunknown_is_solid: true\nrobots:\n'
               '  - name: leader\n    model: waffle\n    pose: {x: %g, y: %g, yaw: %g}\n'
               '  - name: follower\n    model: waffle\n    pose: {x: %g, y: %g, yaw: %g}\n'
               '    sensors:\n'
               '      camera: {enabled: true}  # hfov, width, height, rate: the R200 defaults\n'
               % (summary, name, lx, ly, lyaw, fx, fy, fyaw))


def write_tour(out, name, starts, tour):
    from leader_follower import random_tour
    from leader_follower.transforms import quaternion_from_yaw
    from leader_follower.waypoints import Room, dump_waypoints
    world_file = os.path.join(out, 'config', 'worlds', name + '.yaml')
    grid, unknown_is_solid, robots = random_tour.load_world(world_file)
    clearance = random_tour.clearance_grid(grid, unknown_is_solid)
    region = random_tour.reachable_region(grid, clearance, robots)
    rooms, (px, py) = [], starts[0][:2]
    for room, x, y in tour:
        cx, cy = grid.world_to_cell(x, y)
        if not region[cy, cx] or clearance[cy, cx] < TOUR_CLEARANCE:
            raise SystemExit('make_world_suite: %s: room %s at (%g, %g): clearance %.2f m, '
                             'reachable %s' % (name, room, x, y, clearance[cy, cx],
                                               bool(region[cy, cx])))
        q = quaternion_from_yaw(math.atan2(y - py, x - px))   # facing the way it came
        rooms.append(Room(room, (x, y, 0.0), tuple(round(v, 6) for v in q)))
        px, py = x, y
    write_text(os.path.join(out, 'config', 'waypoints', name + '.yaml'),
               '# %s: generated by tools/make_world_suite.py\n' % name + dump_waypoints(rooms))


def write_text(path, text):
    with open(path + '.tmp', 'w', encoding='utf-8') as stream:
        stream.write(text)
    os.replace(path + '.tmp', path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--out', default=REPO, help='folder that gets maps/ and config/')
    out = parser.parse_args(argv).out
    for folder in ('maps', 'config/worlds', 'config/waypoints'):
        os.makedirs(os.path.join(out, folder), exist_ok=True)
    for name, make in WORLDS.items():
        canvas, starts, tour = make()
        write_map(out, name, canvas)
        write_world(out, name, make.__doc__, starts)
        write_tour(out, name, starts, tour)
        print('make_world_suite: %s: %d x %d cells at %g m, %d rooms'
              % (name, canvas.cells.shape[1], canvas.cells.shape[0], canvas.resolution,
                 len(tour)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
