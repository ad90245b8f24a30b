"""The navigation core through `leader_follower._nav`, and the navigation parameter files."""
import math
import os
import re

import pytest
import yaml

from leader_follower import _nav

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SMALL_HOUSE = os.path.join(ROOT, 'maps', 'small_house.yaml')
CONFIG = os.path.join(ROOT, 'config')


@pytest.fixture(name='costmap', scope='module')
def fixture_costmap():
    return _nav.Costmap(SMALL_HOUSE)


def test_costmap_geometry_and_inflation(costmap):
    assert (costmap.width, costmap.height) == (500, 500)
    assert costmap.inscribed_radius == pytest.approx(0.077)
    assert costmap.circumscribed_radius == pytest.approx(math.hypot(0.205, 0.145))
    grid = costmap.occupancy_data()
    assert grid.shape == (500, 500)
    assert {0, 99, 100} <= set(grid.flatten().tolist())


def test_unknown_parameter_is_refused():
    with pytest.raises(ValueError, match="unknown parameter 'inflation_radious'"):
        _nav.Costmap(SMALL_HOUSE, inflation_radious=1.0)


def test_ompl_plan_is_close_to_the_grid_optimum(costmap):
    planner = _nav.OmplPlanner(costmap)
    grid = _nav.GridPlanner(costmap, planner.clearance)
    result = planner.plan((2.0, 2.5), (-3.0, 1.0))
    assert result['ok'], result['error']
    optimum = grid.plan((2.0, 2.5), (-3.0, 1.0))
    optimum_length = sum(math.dist(a, b) for a, b in zip(optimum, optimum[1:]))
    assert result['length'] <= 1.10 * optimum_length
    assert result['path'][0] == pytest.approx((2.0, 2.5))
    assert result['path'][-1] == pytest.approx((-3.0, 1.0))


def test_planner_reasons(costmap):
    planner = _nav.OmplPlanner(costmap)
    assert planner.plan((2.0, 2.5), (30.0, 0.0))['error'] == 'goal is outside the map'
    assert planner.plan((2.0, 2.5), (6.275, 0.975))['error'].startswith('no path')


def test_rrt_only_planner_works_without_a_roadmap(costmap):
    planner = _nav.OmplPlanner(costmap, roadmap_milestones=0)
    result = planner.plan((2.0, 2.5), (-3.0, 1.0))
    assert result['ok'] and not result['from_roadmap']


def test_laser_obstacle_on_the_roadmap_path_is_planned_around(costmap):
    planner = _nav.OmplPlanner(costmap)
    before = planner.plan((2.0, 2.5), (-3.0, 1.0))
    # A wall of laser hits across the middle of the plan.
    mid = before['path'][len(before['path']) // 2]
    ends = [(mid[0] + dx * 0.05, mid[1] + dy * 0.05) for dx in range(-6, 7) for dy in range(-6, 7)]
    costmap.update_laser((mid[0] + 1.0, mid[1]), ends, [True] * len(ends))
    try:
        after = planner.plan((2.0, 2.5), (-3.0, 1.0))
        assert after['ok'], after['error']
        assert min(math.dist(p, mid) for p in after['path']) > 0.3 + planner.clearance
    finally:
        costmap.clear_laser_obstacles()


def load(name):
    with open(os.path.join(CONFIG, name), encoding='utf-8') as f:
        return f.read()


def flatten(tree, prefix=''):
    """A nested parameter file as {'ns/name': value}."""
    out = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(flatten(value, prefix + key + '/'))
        else:
            out[prefix + key] = value
    return out


def test_every_navigation_key_is_commented_with_its_default():
    text = load('navigation.yaml')
    assert flatten(yaml.safe_load(text))
    lines = text.splitlines()
    leaf = re.compile(r'\s*\w+:\s*[^\s#]')  # a key with its value on the same line
    for index, line in enumerate(lines):
        if not leaf.match(line):
            continue
        i = index - 1
        while i >= 0 and leaf.match(lines[i]):  # keys sharing one comment
            i -= 1
        comment = []
        while i >= 0 and lines[i].lstrip().startswith('#'):
            comment.insert(0, lines[i])
            i -= 1
        assert 'Default' in ' '.join(comment), line


def test_the_leader_is_slower_than_the_follower():
    common = flatten(yaml.safe_load(load('navigation.yaml')))
    leader = {**common, **flatten(yaml.safe_load(load('navigation_leader.yaml')))}
    follower = {**common, **flatten(yaml.safe_load(load('navigation_follower.yaml')))}
    assert set(leader) == set(common) and set(follower) == set(common)  # overrides only
    assert leader['DWAPlannerROS/max_vel_x'] < follower['DWAPlannerROS/max_vel_x'] <= 0.26
    assert follower['DWAPlannerROS/max_vel_theta'] <= 1.82
