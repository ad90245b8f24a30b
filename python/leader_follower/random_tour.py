"""Seeded random tours for any world file, in the course's waypoint format.

A room is a map cell with at least `clearance` m to the nearest solid cell (room for both
robots), reachable from both robots' start poses through passages the Waffle fits through
(PASSAGE_CLEARANCE from the centre line to a wall), at least `min_spacing` m from every
other room and from the leader's start. Rooms in one connected region are also reachable
from each other. The same world, room count and seed give the same tour.
"""
import math
import os
import random

import cv2
import numpy as np
import yaml

from leader_follower.transforms import quaternion_from_yaw
from leader_follower.waypoints import dump_waypoints, parse_room, write_atomically

# Centre line to the nearest wall on a plan: the clearance the navigation's planner keeps by
# default (plan_clearance 0: circumscribed radius + 1.41 cells, docs/nav.md).
PASSAGE_CLEARANCE = 0.32
ROOM_CLEARANCE = 0.8     # m around a room: the leader, and the follower parked behind it
MIN_SPACING = 2.0        # m between two rooms, and from the leader's start


class TourError(ValueError):
    """A world or request no tour can be drawn for; the text says which and why."""


def load_world(world_file):
    """(OccupancyMap, unknown_is_solid, {robot name: (x, y)}) of a world file."""
    from leader_follower import _core
    try:
        with open(world_file, encoding='utf-8') as stream:
            world = yaml.safe_load(stream)
    except (OSError, yaml.YAMLError) as error:
        raise TourError('%s: cannot read the world file: %s' % (world_file, error)) from None
    if not isinstance(world, dict) or not isinstance(world.get('map'), str):
        raise TourError('%s: map = %r: expected the path of a map_server YAML'
                        % (world_file, (world or {}).get('map') if isinstance(world, dict)
                           else world))
    map_path = world['map']
    if not os.path.isabs(map_path):
        map_path = os.path.join(os.path.dirname(os.path.abspath(world_file)), map_path)
    try:
        grid = _core.load_occupancy_map(map_path)
    except Exception as error:  # ConfigError from the C++ loader names file and key
        raise TourError('%s: map: %s' % (world_file, error)) from None
    starts = {}
    for i, robot in enumerate(world.get('robots') or []):
        try:
            starts[robot['name']] = (float(robot['pose']['x']), float(robot['pose']['y']))
        except (KeyError, TypeError, ValueError):
            raise TourError('%s: robots[%d]: needs name and pose.x, pose.y' % (world_file, i)) \
                from None
    if not starts:
        raise TourError('%s: robots: no robot, so no start to reach rooms from' % world_file)
    return grid, bool(world.get('unknown_is_solid', True)), starts


def clearance_grid(grid, unknown_is_solid=True):
    """Metres from each cell's centre to the nearest solid cell (0 on solid cells)."""
    data = grid.data
    free = (data == 0) | ((data < 0) & (not unknown_is_solid))
    return cv2.distanceTransform(free.astype(np.uint8), cv2.DIST_L2, 5) * grid.resolution


def reachable_region(grid, clearance, starts, passage=PASSAGE_CLEARANCE):
    """Boolean grid of the cells connected to every start through passable cells."""
    _, label = cv2.connectedComponents((clearance >= passage).astype(np.uint8), connectivity=8)
    region = None
    for name, (x, y) in starts.items():
        cell = grid.world_to_cell(x, y)
        if cell is None or label[cell[1], cell[0]] == 0:
            raise TourError('start of %s at (%.2f, %.2f) is not in free space with %.2f m '
                            'clearance' % (name, x, y, passage))
        mine = label == label[cell[1], cell[0]]
        if region is not None and not np.array_equal(region, mine):
            raise TourError('the robots start in regions not connected to each other')
        region = mine
    return region


def generate(world_file, rooms, seed, min_spacing=MIN_SPACING, clearance=ROOM_CLEARANCE):
    """{room name: {'position': {x, y, z}, 'orientation': {x, y, z, w}}}, rooms in order."""
    if isinstance(rooms, bool) or not isinstance(rooms, int) or rooms < 1:
        raise TourError('rooms = %r: expected a whole number >= 1' % (rooms,))
    for name, value in (('min_spacing', min_spacing), ('clearance', clearance)):
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise TourError('%s = %r: expected a non-negative number of metres' % (name, value))
    grid, unknown_is_solid, starts = load_world(world_file)
    free = clearance_grid(grid, unknown_is_solid)
    region = reachable_region(grid, free, starts)
    rows, cols = np.nonzero(region & (free >= max(clearance, PASSAGE_CLEARANCE)))
    if len(rows) == 0:
        raise TourError('%s: no reachable cell has %.2f m clearance' % (world_file, clearance))
    rng = random.Random(seed)
    order = list(range(len(rows)))
    rng.shuffle(order)
    leader = starts.get('leader', next(iter(starts.values())))
    chosen = []
    for i in order:
        x, y = grid.cell_to_world(int(cols[i]), int(rows[i]))
        if all(math.hypot(x - px, y - py) >= min_spacing for px, py in chosen + [leader]):
            chosen.append((x, y))
            if len(chosen) == rooms:
                break
    if len(chosen) < rooms:
        raise TourError('%s: only %d rooms fit with %.2f m spacing and %.2f m clearance, '
                        '%d asked for' % (world_file, len(chosen), min_spacing, clearance, rooms))
    tour = {}
    for k, (x, y) in enumerate(chosen):
        qx, qy, qz, qw = quaternion_from_yaw(rng.uniform(-math.pi, math.pi))
        tour['room%d' % (k + 1)] = {
            'position': {'x': round(x, 3), 'y': round(y, 3), 'z': 0.0},
            'orientation': {'x': qx, 'y': qy, 'z': round(qz, 6), 'w': round(qw, 6)}}
    return tour


def write_tour(path, tour):
    """Write a generate() result to path atomically, in the waypoint file format."""
    rooms = [parse_room(path, name, entry) for name, entry in tour.items()]
    write_atomically(path, dump_waypoints(rooms))
