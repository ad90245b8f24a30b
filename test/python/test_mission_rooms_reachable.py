"""The small house rooms are free, roomy and reachable from the leader's start on the map."""
import os

import numpy as np
import pytest
import yaml

from leader_follower.waypoints import load_waypoints

cv2 = pytest.importorskip('cv2')
_core = pytest.importorskip('leader_follower._core')

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PASSAGE_CLEARANCE = 0.22   # m from the centre line to the nearest wall: Waffle half width + margin
ROOM_CLEARANCE = 0.8       # m around a room centre: room for both robots
WORLDS = {'small_house': ['livingroom', 'recreationroom', 'kitchen', 'bedroom'],
          'quick_test': ['east', 'northwest']}


def start_poses(world):
    with open(os.path.join(ROOT, 'config', 'worlds', world + '.yaml')) as stream:
        robots = {r['name']: r['pose'] for r in yaml.safe_load(stream)['robots']}
    return [(robots[name]['x'], robots[name]['y']) for name in ('leader', 'follower')]


@pytest.mark.parametrize('world', sorted(WORLDS))
def test_rooms_free_and_connected_to_the_start(world):
    (leader_start, follower_start), names = start_poses(world), WORLDS[world]
    grid = _core.load_occupancy_map(os.path.join(ROOT, 'maps', world + '.yaml'))
    free = (grid.data == 0).astype(np.uint8)
    clearance = cv2.distanceTransform(free, cv2.DIST_L2, 5) * grid.resolution
    _, label = cv2.connectedComponents((clearance >= PASSAGE_CLEARANCE).astype(np.uint8), 8)

    def at(x, y):
        cx, cy = grid.world_to_cell(x, y)
        return cy, cx
    start = label[at(*leader_start)]
    assert start != 0 and label[at(*follower_start)] == start
    rooms = load_waypoints(os.path.join(ROOT, 'config', 'waypoints', world + '.yaml'))
    assert [r.name for r in rooms] == names
    for room in rooms:
        cell = at(room.position[0], room.position[1])
        assert clearance[cell] >= ROOM_CLEARANCE, room.name
        assert label[cell] == start, '%s is not reachable from the start' % room.name
