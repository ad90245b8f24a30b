"""The navigation core drives a robot of the real world simulator (its Python bindings): the
controller brings it to the goal within tolerance, the laser layer sees the other robot, and
nothing is touched on the way."""
import math
import os

import pytest

from leader_follower import _nav, _world
from leader_follower._core import waffle

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SMALL_HOUSE_WORLD = os.path.join(ROOT, 'config', 'worlds', 'small_house.yaml')
SMALL_HOUSE_MAP = os.path.join(ROOT, 'maps', 'small_house.yaml')
LASER_X = waffle.laser_in_base[0]  # base_scan in base_footprint
CONTROL_DT = 0.1


def feed_scan(costmap, world, robot):
    x, y, yaw = world.pose(robot)
    origin = (x + LASER_X * math.cos(yaw), y + LASER_X * math.sin(yaw))
    scan = world.scan(robot)
    ends, hits = [], []
    for i, r in enumerate(scan['ranges']):
        if r < scan['range_min'] or math.isnan(r):
            continue
        hit = math.isfinite(r) and r < scan['range_max']
        length = r if hit else 3.5
        a = yaw + scan['angle_min'] + i * scan['angle_increment']
        ends.append((origin[0] + length * math.cos(a), origin[1] + length * math.sin(a)))
        hits.append(hit)
    costmap.update_laser(origin, ends, hits)


def drive_to(world, costmap, navigator, robot, goal, limit_s=120.0):
    ticks = round(CONTROL_DT / world.dt)
    start = world.time
    assert navigator.start(world.pose(robot), goal, start) == ''
    step = {'state': 'planning'}
    errors = []
    while step['state'] in ('planning', 'controlling', 'clearing') and world.time - start < limit_s:
        if world.scan_due(robot):
            feed_scan(costmap, world, robot)
        step = navigator.update(world.pose(robot), world.time, CONTROL_DT)
        errors.append(step['tracking_error'])
        world.set_command(robot, step['v'], step['w'])
        world.step(ticks)
    return step, errors


@pytest.fixture(name='setup')
def fixture_setup():
    world = _world.World.from_file(SMALL_HOUSE_WORLD, seed=0)
    costmap = _nav.Costmap(SMALL_HOUSE_MAP)
    return world, costmap


@pytest.mark.parametrize('goal, max_vel_x', [((5.0, 3.0, math.pi / 2), 0.18),
                                             ((2.0, 2.5, math.pi), 0.26)])
def test_controller_brings_the_simulated_robot_to_the_goal(setup, goal, max_vel_x):
    world, costmap = setup
    navigator = _nav.Navigator(costmap, {}, {'max_vel_x': max_vel_x})
    step, errors = drive_to(world, costmap, navigator, 'leader', goal)
    assert step['state'] == 'succeeded', step['text']
    x, y, yaw = world.pose('leader')
    assert math.hypot(x - goal[0], y - goal[1]) <= 0.10 + 0.01
    assert abs(math.remainder(yaw - goal[2], 2 * math.pi)) <= 0.17 + 0.02
    assert max(errors) < 0.25
    assert world.contacts() == []


def test_laser_obstacles_mark_the_other_robot_and_clear_when_it_leaves(setup):
    world, costmap = setup
    feed_scan(costmap, world, 'leader')
    # The follower stands 1 m behind the leader: its front face is a laser obstacle.
    assert costmap.cost_at(4.09, 1.0) == 254
    world.set_robot_pose('follower', 2.5, 2.5, 0.0)
    for _ in range(3):
        world.step(round(0.2 / world.dt))
        feed_scan(costmap, world, 'leader')
    assert costmap.cost_at(4.09, 1.0) < 128
