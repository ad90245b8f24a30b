"""make demo's script exits non-zero when the mission does not succeed, and the metrics
name what failed: here a room inside a box and one outside the map, which the leader
cannot reach; it drives the rest of the tour."""
import json
import os
import socket
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOUR = os.path.join(ROOT, 'test', 'fixtures', 'waypoints', 'quick_test_unreachable.yaml')


def _free_port():
    with socket.socket() as probe:
        probe.bind(('127.0.0.1', 0))
        return probe.getsockname()[1]


def test_demo_fails_and_names_the_unreachable_room(tmp_path):
    env = {**os.environ, 'LF_DEMO_OUT': str(tmp_path), 'LF_DEMO_PORT': str(_free_port()),
           'LF_DEMO_ARGS': f'world:=quick_test waypoints:={TOUR} record:=false '
                           'real_time_factor:=5 time_limit:=300'}
    done = subprocess.run(['bash', os.path.join(ROOT, 'tools', 'demo.sh')], env=env,
                          capture_output=True, text=True, timeout=420,
                          stdin=subprocess.DEVNULL)
    assert done.returncode == 1, done.stdout + done.stderr
    assert '[demo] outcome: failed' in done.stdout
    metrics = json.loads((tmp_path / 'metrics.json').read_text())
    assert metrics['outcome'] == 'failed' and metrics['exit_status'] == 1
    assert metrics['rooms']['names_missed'] == ['box_inside', 'outside']
    assert metrics['rooms']['reached'] == 2
    texts = [failure['text'] for failure in metrics['failed_criteria']]
    assert 'rooms reached 2 of 4; not reached: box_inside, outside' in texts
    assert 'not reached: box_inside, outside' in (tmp_path / 'summary.txt').read_text()
