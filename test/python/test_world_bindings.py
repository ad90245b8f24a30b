import math
import os

import numpy as np
import pytest

from leader_follower import _world
from leader_follower._core import waffle

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# The quick-test room with its noise models off (tests compare with exact values).
QUICK_TEST = os.path.join(ROOT, 'test', 'fixtures', 'worlds', 'quick_test_exact.yaml')
SMALL_HOUSE = os.path.join(ROOT, 'config', 'worlds', 'small_house.yaml')
FIXTURES = os.path.join(ROOT, 'test', 'fixtures', 'worlds')


def drive(world, robot, v, w, seconds):
    for _ in range(round(seconds / world.dt)):
        world.set_command(robot, v, w)
        world.step()


def test_small_house_starts_as_the_course():
    world = _world.World.from_file(SMALL_HOUSE, seed=0)
    assert world.robots == ['leader', 'follower']
    assert world.pose('leader') == pytest.approx((5.0, 1.0, 0.0))
    assert world.pose('follower') == pytest.approx((4.0, 1.0, 0.0))


def test_drive_step_and_read_back():
    world = _world.World.from_file(QUICK_TEST, seed=0)
    drive(world, 'leader', 0.2, 0.0, 5.0)
    drive(world, 'leader', 0.0, 0.0, 1.0)
    x, y, yaw = world.pose('leader')
    assert x - 2.0 == pytest.approx(1.0, abs=0.01)
    assert yaw == pytest.approx(0.0, abs=1e-4)
    assert world.odometry(0)[0] == pytest.approx(x - 2.0, abs=1e-4)
    assert world.time == pytest.approx(6.0)
    assert world.velocity('leader') == pytest.approx((0.0, 0.0), abs=1e-6)


def test_scan_sees_walls_and_the_follower():
    world = _world.World.from_file(QUICK_TEST)
    scan = world.scan('leader')
    ranges = scan['ranges']
    assert isinstance(ranges, np.ndarray) and ranges.shape == (360,)
    assert math.isinf(ranges[0]) and ranges[0] > 0
    assert ranges[270] == pytest.approx(0.9, abs=0.005)
    # The follower's front edge, 1 m behind the leader's centre, seen from its laser.
    laser_x = waffle.laser_in_base[0]
    assert ranges[180] == pytest.approx(2.0 + laser_x - (1.0 + waffle.front_x), abs=0.005)
    assert scan['range_max'] == pytest.approx(3.5)


def test_contacts_name_the_bodies_once():
    world = _world.World.from_file(QUICK_TEST)
    drive(world, 'leader', 0.26, 0.0, 25.0)
    contacts = world.contacts()
    assert [(c['body_a'], c['body_b']) for c in contacts] == [('wall', 'leader')]
    assert contacts[0]['point'][0] == pytest.approx(5.9, abs=0.02)
    assert world.contacts() == []
    assert world.contact_count == 1


def test_same_seed_same_trajectory():
    def run(seed):
        world = _world.World.from_file(os.path.join(FIXTURES, 'valid_noisy.yaml'), seed)
        trace = []
        for i in range(600):
            world.set_command('leader', 0.25, math.sin(i / 50.0))
            world.step()
            trace.append(world.odometry('leader'))
        return trace
    assert run(3) == run(3)
    assert run(3) != run(4)


def test_bad_input_raises_with_reasons():
    with pytest.raises(_world.ConfigError, match=r'robots\[0\]\.colour.*unknown key'):
        _world.World.from_file(os.path.join(FIXTURES, 'invalid_unknown_robot_key.yaml'))
    world = _world.World.from_file(QUICK_TEST)
    with pytest.raises(KeyError, match='ghost'):
        world.pose('ghost')
    with pytest.raises(IndexError):
        world.pose(5)
    with pytest.raises(ValueError, match='inside a wall'):
        world.set_robot_pose('leader', 4.25, 2.75, 0.0)
    world.set_robot_pose('leader', 3.0, 2.0, 0.5)
    assert world.pose('leader') == pytest.approx((3.0, 2.0, 0.5), abs=1e-6)
    world.reset()
    assert world.pose('leader') == pytest.approx((2.0, 1.0, 0.0))
