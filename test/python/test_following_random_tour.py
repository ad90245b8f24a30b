"""random_tour: seeded tours in free space with clearance, reachable, spaced, in the
waypoint format; the executable writes them atomically."""
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from leader_follower.waypoints import load_waypoints

pytest.importorskip('cv2')
pytest.importorskip('leader_follower._core')
from leader_follower import random_tour  # noqa: E402 (needs the bindings)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, 'python', 'scripts', 'random_tour')


def world_path(name):
    return os.path.join(ROOT, 'config', 'worlds', name + '.yaml')


def write_world(folder, cells, resolution=0.05, leader=(1.0, 1.0), follower=(0.5, 1.0)):
    """A world file over a map drawn as rows of text (top row first): '#' wall, '?' unknown."""
    values = {'#': 0, '?': 205, '.': 254}
    image = np.array([[values[c] for c in row] for row in cells], np.uint8)
    height, width = image.shape
    with open(os.path.join(folder, 'm.pgm'), 'wb') as stream:
        stream.write(b'P5\n%d %d\n255\n' % (width, height) + image.tobytes())
    with open(os.path.join(folder, 'm.yaml'), 'w') as stream:
        stream.write('image: m.pgm\nresolution: %g\norigin: [0, 0, 0]\nnegate: 0\n'
                     'occupied_thresh: 0.65\nfree_thresh: 0.196\n' % resolution)
    path = os.path.join(folder, 'w.yaml')
    with open(path, 'w') as stream:
        stream.write('map: m.yaml\nrobots:\n  - name: leader\n    pose: {x: %g, y: %g}\n'
                     '  - name: follower\n    pose: {x: %g, y: %g}\n' % (leader + follower))
    return path


def two_halves(folder):
    """10 x 4 m, a full wall at x = 5 m: the east half cannot be reached from the west."""
    row = '#' + '.' * 99 + '#' + '.' * 98 + '#'
    rows = ['#' * 200] + [row] * 78 + ['#' * 200]
    return write_world(folder, rows, leader=(2.0, 2.0), follower=(1.0, 2.0))


@pytest.mark.parametrize('world', ['small_house', 'pillar_arena', 'office', 'cluttered_room',
                                   'bookstore'])
def test_rooms_have_clearance_spacing_and_are_reachable(world):
    tour = random_tour.generate(world_path(world), 5, seed=7, min_spacing=1.5, clearance=0.8)
    assert list(tour) == ['room1', 'room2', 'room3', 'room4', 'room5']
    grid, unknown_is_solid, starts = random_tour.load_world(world_path(world))
    clearance = random_tour.clearance_grid(grid, unknown_is_solid)
    region = random_tour.reachable_region(grid, clearance, starts)
    points = [(r['position']['x'], r['position']['y']) for r in tour.values()]
    for x, y in points:
        cx, cy = grid.world_to_cell(x, y)
        assert clearance[cy, cx] >= 0.8 - 1e-6 and region[cy, cx]
    for i, a in enumerate(points):
        assert math.dist(a, starts['leader']) >= 1.5
        assert all(math.dist(a, b) >= 1.5 for b in points[i + 1:])
    for room in tour.values():
        q = room['orientation']
        assert math.sqrt(sum(v * v for v in q.values())) == pytest.approx(1.0, abs=1e-4)


def test_same_seed_same_tour_other_seed_other_tour():
    a = random_tour.generate(world_path('office'), 4, seed=3)
    assert random_tour.generate(world_path('office'), 4, seed=3) == a
    assert random_tour.generate(world_path('office'), 4, seed=4) != a


def test_rooms_only_where_the_start_reaches(tmp_path):
    tour = random_tour.generate(two_halves(str(tmp_path)), 6, seed=0, min_spacing=0.5,
                                clearance=0.5)
    assert all(r['position']['x'] < 5.0 for r in tour.values())


def test_unknown_cells_are_solid_unless_the_world_says_not(tmp_path):
    rows = ['#' * 60] + ['#' + '.' * 20 + '?' * 38 + '#'] * 38 + ['#' * 60]
    path = write_world(str(tmp_path), rows, leader=(0.55, 1.3), follower=(0.55, 0.6))
    tour = random_tour.generate(path, 1, seed=0, min_spacing=0.0, clearance=0.3)
    assert tour['room1']['position']['x'] < 1.05
    with open(path, 'a') as stream:
        stream.write('unknown_is_solid: false\n')
    far = [random_tour.generate(path, 1, seed=s, min_spacing=0.0, clearance=0.3)['room1']
           for s in range(20)]
    assert any(r['position']['x'] > 1.05 for r in far)


def test_too_many_rooms_and_bad_input_say_why(tmp_path):
    with pytest.raises(random_tour.TourError, match='only .* rooms fit'):
        random_tour.generate(world_path('quick_test'), 10, seed=0, min_spacing=2.0)
    with pytest.raises(random_tour.TourError, match='rooms = 0'):
        random_tour.generate(world_path('quick_test'), 0, seed=0)
    with pytest.raises(random_tour.TourError, match='min_spacing'):
        random_tour.generate(world_path('quick_test'), 1, seed=0, min_spacing=-1)
    with pytest.raises(random_tour.TourError, match='nowhere.yaml'):
        random_tour.generate(str(tmp_path / 'nowhere.yaml'), 1, seed=0)
    walled = write_world(str(tmp_path), ['#' * 40] * 40, leader=(1.0, 1.0))
    with pytest.raises(random_tour.TourError, match='start of leader'):
        random_tour.generate(walled, 1, seed=0)


def test_script_writes_a_waypoint_file_the_leader_reads(tmp_path):
    out = tmp_path / 'tour.yaml'
    done = subprocess.run([sys.executable, SCRIPT, '--world', world_path('u_turn_loop'),
                           '--rooms', '4', '--seed', '11', '--out', str(out)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    rooms = load_waypoints(str(out))
    tour = random_tour.generate(world_path('u_turn_loop'), 4, seed=11)
    assert [r.name for r in rooms] == list(tour)
    assert [r.position[:2] for r in rooms] == pytest.approx(
        [(t['position']['x'], t['position']['y']) for t in tour.values()], abs=1e-3)
    assert not [f for f in os.listdir(tmp_path) if f.startswith('.')]   # no temporary left


def test_script_error_is_one_line_and_leaves_no_file(tmp_path):
    out = tmp_path / 'tour.yaml'
    done = subprocess.run([sys.executable, SCRIPT, '--world', world_path('quick_test'),
                           '--rooms', '9', '--seed', '1', '--out', str(out)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 1 and not out.exists()
    assert done.stderr.startswith('random_tour: ') and 'Traceback' not in done.stderr
