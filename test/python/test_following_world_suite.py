"""The world suite: every world's map, world file and tour exist and fit together, and
tools/make_world_suite.py reproduces the committed files byte for byte."""
import filecmp
import os
import subprocess
import sys

import pytest

from leader_follower.waypoints import load_waypoints

pytest.importorskip('cv2')
_core = pytest.importorskip('leader_follower._core')
from leader_follower import random_tour  # noqa: E402 (needs the bindings)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DRAWN = ['pillar_arena', 'office', 'narrow_doors', 'open_hall', 'cluttered_room',
         'u_turn_loop']
SUITE = DRAWN + ['bookstore']
ROOM_CLEARANCE = 0.75


@pytest.mark.parametrize('world', SUITE)
def test_tour_rooms_are_free_and_reachable_from_both_starts(world):
    world_file = os.path.join(ROOT, 'config', 'worlds', world + '.yaml')
    grid, unknown_is_solid, starts = random_tour.load_world(world_file)
    assert set(starts) == {'leader', 'follower'}
    clearance = random_tour.clearance_grid(grid, unknown_is_solid)
    region = random_tour.reachable_region(grid, clearance, starts)
    rooms = load_waypoints(os.path.join(ROOT, 'config', 'waypoints', world + '.yaml'))
    assert len(rooms) >= 4
    for room in rooms:
        cx, cy = grid.world_to_cell(*room.position[:2])
        assert region[cy, cx], '%s: %s is not reachable' % (world, room.name)
        assert clearance[cy, cx] >= ROOM_CLEARANCE, '%s: %s' % (world, room.name)


def test_the_suite_covers_its_cases():
    cluttered = _core.load_occupancy_map(os.path.join(ROOT, 'maps', 'cluttered_room.yaml'))
    assert cluttered.resolution != 0.05 and (cluttered.data < 0).sum() > 1000
    assert os.path.exists(os.path.join(ROOT, 'maps', 'LICENSE.bookstore'))
    hall = random_tour.load_world(os.path.join(ROOT, 'config', 'worlds', 'open_hall.yaml'))[2]
    gap = ((hall['leader'][0] - hall['follower'][0]) ** 2 +
           (hall['leader'][1] - hall['follower'][1]) ** 2) ** 0.5
    assert 4.0 <= gap <= 5.0


def test_doorways_are_at_most_0_9_m():
    grid = _core.load_occupancy_map(os.path.join(ROOT, 'maps', 'narrow_doors.yaml'))
    free = grid.data == 0
    # the wall columns between the rooms: every free run through them is a doorway
    for x in (4.225, 8.375):
        cx, _ = grid.world_to_cell(x, 1.0)
        column = free[:, cx]
        runs, length = [], 0
        for cell in column:
            length = length + 1 if cell else 0
            if length:
                runs.append(length)
        assert runs and max(runs) * grid.resolution <= 0.9


def test_generator_reproduces_the_committed_files(tmp_path):
    script = os.path.join(ROOT, 'tools', 'make_world_suite.py')
    done = subprocess.run([sys.executable, script, '--out', str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    for world in DRAWN:
        for folder, ext in (('maps', '.pgm'), ('maps', '.yaml'), ('config/worlds', '.yaml'),
                            ('config/waypoints', '.yaml')):
            made = os.path.join(str(tmp_path), folder, world + ext)
            assert filecmp.cmp(made, os.path.join(ROOT, folder, world + ext), shallow=False), \
                made


@pytest.mark.parametrize('world', SUITE)
def test_the_simulator_builds_the_world(world):
    _world = pytest.importorskip('leader_follower._world')
    built = _world.World.from_file(os.path.join(ROOT, 'config', 'worlds', world + '.yaml'))
    assert built.robots == ['leader', 'follower']
