import json
import os

import pytest

from leader_follower.evaluation import synthetic
from leader_follower.evaluation.config import ConfigError, EvaluatorConfig, load_config
from leader_follower.evaluation.end_condition import MISSION_OVER, TIME_LIMIT, EndCondition
from leader_follower.evaluation.metrics import compute_metrics
from leader_follower.evaluation.runlog import RunLog
from leader_follower.evaluation.summary import format_table, summary_rows, write_json

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_shipped_yaml_is_the_defaults():
    with open(os.path.join(ROOT, 'config', 'evaluator.yaml')) as stream:
        values = yaml.safe_load(stream)
    assert load_config(values, 'evaluator.yaml') == EvaluatorConfig()


@pytest.mark.parametrize('key, value, text', [
    ('target_band', [2.0, 1.0], r'f.yaml: target_band = \[2.0, 1.0\]: expected 0 <= low < high'),
    ('target_band', 'near', r"target_band = 'near'"),
    ('loss_timeout', 0.0, r'loss_timeout = 0.0: expected a number > 0'),
    ('time_limit', float('nan'), r'time_limit = nan: expected a finite number'),
    ('settle_time', -1, r'settle_time = -1: expected a number >= 0'),
    ('fiducial_id', 1.5, r'fiducial_id = 1.5: expected an integer'),
    ('exit_when_done', 'yes', r"exit_when_done = 'yes': expected true or false"),
    ('leader', '', r"leader = '': expected a non-empty string"),
    ('follower', 'leader', r"follower = 'leader': must differ from leader"),
    ('loss_timout', 1.0, r"unknown parameter 'loss_timout'"),
])
def test_bad_values_name_source_key_and_value(key, value, text):
    with pytest.raises(ConfigError, match=text):
        load_config({key: value}, 'f.yaml')


def test_end_condition_mission_over_after_settle_and_time_limit():
    end = EndCondition(time_limit=100.0, settle_time=1.0)
    assert end.check(10.0, False, 'stopped') is None
    assert end.check(20.0, True, 'detect_follow') is None
    assert end.check(21.0, True, 'stopped') is None
    assert end.check(21.5, True, 'detect_follow') is None
    assert end.check(22.0, True, 'stopped') is None
    assert end.check(23.0, True, 'stopped') == MISSION_OVER
    limited = EndCondition(time_limit=5.0, settle_time=0.0)
    assert limited.check(2.0, False, None) is None
    assert limited.check(6.9, False, 'explore') is None
    assert limited.check(7.0, False, 'explore') == TIME_LIMIT


def test_summary_table_and_atomic_json(tmp_path):
    log = synthetic.fill_log(RunLog(), synthetic.events())
    metrics = {'outcome': 'failed', **compute_metrics(log, EvaluatorConfig(), 40.0, 7.5)}
    table = format_table(summary_rows(metrics))
    assert '| rooms reached' in table and '2 / 2' in table
    assert 'collisions robot-robot / wall' in table and '0 / 1' in table
    assert '7.50' in table
    widths = {len(line) for line in table.splitlines()}
    assert len(widths) == 1
    path = tmp_path / 'out' / 'metrics.json'
    write_json(str(path), metrics)
    write_json(str(path), metrics)
    assert json.loads(path.read_text())['rooms']['reached'] == 2
    assert os.listdir(path.parent) == ['metrics.json']
