import json
import shutil
import subprocess

import numpy as np
import pytest
import rosbag
from nav_msgs.msg import OccupancyGrid
from PIL import Image

from leader_follower.evaluation import export, synthetic
from leader_follower.evaluation.bag_reader import CAMERA_TOPIC, read_run
from leader_follower.evaluation.plots import MODE_COLOURS
from leader_follower.evaluation.synthetic_msgs import to_messages


def _grid():
    grid = OccupancyGrid()
    grid.header.frame_id = 'map'
    grid.info.resolution, grid.info.width, grid.info.height = 0.05, 140, 140
    grid.info.origin.position.x = grid.info.origin.position.y = -2.0
    cells = np.zeros((140, 140), dtype=np.int8)
    cells[[0, -1], :] = cells[:, [0, -1]] = 100
    cells[:20, 100:] = -1
    grid.data = cells.ravel().tolist()
    return grid


@pytest.fixture(scope='module')
def bag_path(tmp_path_factory):
    path = str(tmp_path_factory.mktemp('bag') / 'run.bag')
    with rosbag.Bag(path, 'w') as bag:
        bag.write('/map', _grid(), synthetic_msgs_time(0.0))
        last_image = -1.0
        for seq, event in enumerate(synthetic.events(pose_rate=20.0)):
            t = event[0]
            images = event[1] == 'camera' and t - last_image >= 0.5
            last_image = t if images else last_image
            for topic, msg in to_messages(event, seq, images=images):
                bag.write(topic, msg, synthetic_msgs_time(t))
    return path


def synthetic_msgs_time(t):
    import genpy
    return genpy.Time.from_sec(max(t, 1e-3))


def test_bag_reads_back_as_the_run(bag_path):
    log, grid, frames = read_run(bag_path)
    assert grid.data.shape == (140, 140) and grid.resolution == pytest.approx(0.05)
    assert len(log.leader) == len(log.follower) == 801
    assert [m.mode for m in log.modes][-1] == 'stopped'
    assert len(frames) == pytest.approx(80, abs=2)
    assert len(log.contacts) == 2 and log.mission_ended()


def _colour_pixels(path, hex_colour):
    rgb = np.asarray(Image.open(path).convert('RGB')).astype(int)
    target = [int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)]
    return int(np.sum(np.all(np.abs(rgb - target) <= 12, axis=2)))


def test_export_writes_pictures_video_and_metrics(bag_path, tmp_path, capsys):
    out = tmp_path / 'export'
    status = export.main([bag_path, '--out', str(out), '--fps', '5', '--speed', '8'])
    assert status == 0
    metrics = json.loads((out / 'metrics_from_bag.json').read_text())
    assert metrics['rooms']['reached'] == synthetic.EXPECTED['rooms_reached']
    assert metrics['tracking']['losses'] == synthetic.EXPECTED['losses']
    assert metrics['collisions']['robot_wall'] == synthetic.EXPECTED['collisions_wall']
    top = out / 'top_down.png'
    assert Image.open(top).size[0] == 1000
    for mode in ('detect_follow', 'rotate_search', 'explore'):
        assert _colour_pixels(top, MODE_COLOURS[mode]) > 20, mode
    assert Image.open(out / 'distance.png').size == (1100, 500)
    probe = shutil.which('ffprobe')
    if probe:
        frames = subprocess.run([probe, '-v', 'error', '-count_frames', '-select_streams', 'v:0',
                                 '-show_entries', 'stream=nb_read_frames,width,height',
                                 '-of', 'csv=p=0', str(out / 'run.mp4')],
                                capture_output=True, text=True, check=True).stdout.strip()
        width, height, count = (int(v) for v in frames.split(','))
        assert (width, height) == (1280, 480)
        assert count == pytest.approx(25, abs=1)
    assert 'rooms reached' in capsys.readouterr().out


def test_gif_video_and_camera_topic(bag_path, tmp_path):
    out = tmp_path / 'gif'
    assert export.main([bag_path, '--out', str(out), '--video', 'gif', '--fps', '2',
                        '--speed', '10']) == 0
    gif = Image.open(out / 'run.gif')
    assert gif.n_frames == pytest.approx(9, abs=1)
    assert gif.size == (640, 240)
    assert CAMERA_TOPIC.endswith('image_raw_throttle')


def test_bad_inputs_exit_2_with_reason(tmp_path, capsys):
    missing = tmp_path / 'nothing.bag'
    assert export.main([str(missing), '--video', 'none']) == 2
    assert 'nothing.bag: cannot read the bag' in capsys.readouterr().err
    empty = str(tmp_path / 'empty.bag')
    with rosbag.Bag(empty, 'w'):
        pass
    assert export.main([empty, '--video', 'none']) == 2
    assert 'no ground truth of leader, follower' in capsys.readouterr().err
    bad = tmp_path / 'bad.yaml'
    bad.write_text('target_band: [3, 1]\n')
    assert export.main([empty, '--config', str(bad)]) == 2
    assert 'bad.yaml: target_band = [3, 1]' in capsys.readouterr().err


def test_recorded_evaluator_summary_wins_over_a_lossy_bag(tmp_path, capsys):
    from std_msgs.msg import String

    from leader_follower.evaluation.config import EvaluatorConfig
    from leader_follower.evaluation.metrics import compute_metrics
    from leader_follower.evaluation.runlog import RunLog

    stream = synthetic.events(pose_rate=20.0)
    config = EvaluatorConfig(target_band=(0.8, 1.2))
    summary = {'outcome': 'succeeded', 'parameters': {**vars(config), 'target_band': [0.8, 1.2]},
               **compute_metrics(synthetic.fill_log(RunLog(), stream), config, 34.0, 9.0)}
    path = str(tmp_path / 'lossy.bag')
    with rosbag.Bag(path, 'w') as bag:
        for seq, event in enumerate(stream):
            if event[1] == 'mode' and event[2][0] == 'stopped':
                continue  # lost by the recorder
            for topic, msg in to_messages(event, seq):
                bag.write(topic, msg, synthetic_msgs_time(event[0]))
        bag.write('/evaluation/summary', String(json.dumps(summary)), synthetic_msgs_time(34.0))
    assert export.main([path, '--out', str(tmp_path / 'x'), '--video', 'none']) == 0
    printed = capsys.readouterr().out
    assert 'lossy.bag (the evaluator)' in printed and '9.00' in printed
    from_bag = json.loads((tmp_path / 'x' / 'metrics_from_bag.json').read_text())
    assert from_bag['sim_time']['end'] == pytest.approx(34.0)
    assert from_bag['distance']['band'] == [0.8, 1.2]
    assert from_bag['mode_time']['stopped'] == 0.0
    assert summary['mode_time']['stopped'] == pytest.approx(1.0)
