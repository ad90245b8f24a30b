"""The suite's summary rows: targets judged per run and overall, missing runs failed; its
command line refused with the reason."""
import os
import subprocess
import sys

from leader_follower.evaluation.trials_suite import BEGIN, END, format_rows, replace_block, \
    summarise


def localization(position=0.05, yaw=2.0):
    return {'samples': 100, 'position': {'p95': position}, 'yaw_deg': {'p95': yaw}}


def metrics(p95=1.1, share=0.92, final=0.9, reached=4, collisions=0, duration=100.0,
            loc=None):
    loc = loc or {'leader': localization(), 'follower': localization(0.07, 2.5)}
    return {'localization': loc, 'outcome': 'succeeded', 'rooms': {'reached': reached, 'total': 4},
            'collisions': {'total': collisions}, 'distance_leader_moving': {'p95': p95},
            'tracking': {'tracked_share': share, 'tracked_time': share * duration, 'losses': 3},
            'final_distance': final, 'real_time_factor': 3.0}


def test_all_targets_met():
    row = summarise([(4, metrics(share=0.95)), (4, metrics(p95=1.4, share=0.85, duration=50))])
    assert all(row['met'].values())
    assert row['p95_max'] == 1.4 and row['tracked_min'] == 0.85
    assert abs(row['tracked_overall'] - (95 + 42.5) / 150) < 1e-9
    assert row['rooms'] == 8 and row['losses'] == 6
    assert row['loc_m_max'] == 0.07 and row['loc_deg_max'] == 2.5


def test_each_miss_is_flagged():
    assert not summarise([(4, metrics(p95=1.6))])['met']['p95']
    assert not summarise([(4, metrics(share=0.79))])['met']['tracked']
    assert not summarise([(4, metrics(share=0.88)), (4, metrics(share=0.89))])['met']['tracked']
    assert not summarise([(4, metrics(final=1.2))])['met']['final']
    assert not summarise([(4, metrics(reached=3))])['met']['rooms']
    assert not summarise([(4, metrics(collisions=1))])['met']['collisions']
    assert not summarise([(4, metrics(loc={'leader': localization(0.11)}))])['met'][
        'localization']
    assert not summarise([(4, metrics(loc={'follower': localization(yaw=3.5)}))])['met'][
        'localization']
    unmeasured = {'leader': {'samples': 0, 'position': {'p95': None}, 'yaw_deg': {'p95': None}}}
    assert not summarise([(4, metrics(loc=unmeasured))])['met']['localization']


def test_a_run_without_metrics_fails_every_target():
    row = summarise([(4, metrics()), (5, None)])
    assert row['rooms_total'] == 9 and row['succeeded'] == 1
    assert not any(row['met'].values())
    assert '| w | 2 (1 succeeded) | 4 / 9 (x) |' in format_rows({'w': row})


def test_block_between_markers_is_replaced_and_the_rest_kept():
    doc = 'intro\n%s\nold\n%s\nafter\n' % (BEGIN, END)
    new = replace_block(doc, 'new table')
    assert new == 'intro\n%s\nnew table\n%s\nafter\n' % (BEGIN, END)
    assert replace_block('page\n', 'x').endswith('%s\nx\n%s\n' % (BEGIN, END))


def test_a_port_out_of_range_is_refused_before_any_run():
    script = os.path.join(os.path.dirname(__file__), '..', '..', 'tools', 'bench_suite.py')
    done = subprocess.run([sys.executable, script, '--worlds', 'small_house', '--base-port',
                           '72500'], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and '--base-port 72500: expected 1024..65535' in done.stderr
