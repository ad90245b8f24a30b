import os
import subprocess

import pytest
from catkin.find_in_workspaces import find_in_workspaces

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MAPS = os.path.join(ROOT, 'test', 'fixtures', 'maps')


def map_server():
    found = find_in_workspaces(search_dirs=['libexec'], project='leader_follower',
                               path='map_server', first_match_only=True)
    assert found, 'map_server is not built: source the workspace devel/setup.bash'
    return found[0]


@pytest.mark.parametrize('fixture, words', [
    ('missing_image.yaml', ['missing_image.yaml', 'image', 'file not found']),
    ('undecodable_image.yaml', ['undecodable_image.yaml', 'image', 'cannot be decoded']),
    ('negative_resolution.yaml', ['negative_resolution.yaml', 'resolution', '> 0']),
    ('no_such_map.yaml', ['no_such_map.yaml', 'cannot be read']),
])
def test_bad_map_exits_with_the_reason_before_any_master(fixture, words):
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:1')  # no master there
    result = subprocess.run([map_server(), os.path.join(MAPS, fixture)], env=env,
                            capture_output=True, text=True, timeout=30)
    assert result.returncode == 1
    output = result.stdout + result.stderr
    for word in words:
        assert word in output
    assert 'Traceback' not in output


def test_no_argument_prints_the_usage():
    result = subprocess.run([map_server()], capture_output=True, text=True, timeout=30)
    assert result.returncode == 1
    assert 'usage: map_server <map.yaml>' in result.stdout + result.stderr
