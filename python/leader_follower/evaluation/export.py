"""export_bag: pictures, video and metrics of a run from its bag, without a display.

    export_bag RUN.bag [--out DIR] [--map MAP.yaml] [--video mp4|gif|none] [--fps F]
               [--speed S] [--config evaluator.yaml]

Writes DIR/top_down.png, DIR/distance.png, DIR/run.mp4 (or run.gif) and
DIR/metrics_from_bag.json; exit status 0, or 2 with a one-line reason on bad input.
When the bag holds the evaluator's /evaluation/summary, the pictures show its metrics and
mode changes (the bag's own figures still go to metrics_from_bag.json), with its
parameters (unless --config) and its end of the run.
"""
import argparse
import os
import sys
import time

import yaml

from leader_follower.evaluation import bag_reader, plots, video
from leader_follower.evaluation.config import ConfigError, EvaluatorConfig, load_config
from leader_follower.evaluation.metrics import compute_metrics, distance_series
from leader_follower.evaluation.runlog import ModeChange
from leader_follower.evaluation.summary import format_table, summary_rows, write_json


def parse_args(argv):
    parser = argparse.ArgumentParser(prog='export_bag', description=__doc__.split('\n')[0])
    parser.add_argument('bag', help='bag written by launch/record.launch')
    parser.add_argument('--out', help='output folder (default: beside the bag)')
    parser.add_argument('--map', help='map_server YAML when the bag has no /map')
    parser.add_argument('--video', choices=('mp4', 'gif', 'none'), default='mp4')
    parser.add_argument('--fps', type=float, default=10.0, help='video frames per second')
    parser.add_argument('--speed', type=float, default=4.0,
                        help='sim seconds per video second (default 4)')
    parser.add_argument('--config', help='evaluator parameters YAML (target band, ...)')
    args = parser.parse_args(argv)
    if args.fps <= 0 or args.speed <= 0:
        parser.error(f'--fps {args.fps} and --speed {args.speed} must be > 0')
    return args


def load_evaluator_config(path):
    if path is None:
        return EvaluatorConfig()
    try:
        with open(path) as stream:
            values = yaml.safe_load(stream) or {}
    except (OSError, yaml.YAMLError) as error:
        raise ConfigError(f'{path}: cannot read ({error})') from error
    return load_config(values, path)


def load_grid(path):
    from leader_follower import _core
    try:
        grid = _core.load_occupancy_map(path)
    except _core.ConfigError as error:
        raise ConfigError(str(error)) from error
    return bag_reader.Grid(grid.data, grid.resolution, grid.origin_x, grid.origin_y)


def _recorded_config(summary):
    """The evaluator's parameters as recorded in its summary (keys this version knows)."""
    known = set(vars(EvaluatorConfig()))
    values = {k: v for k, v in (summary or {}).get('parameters', {}).items() if k in known}
    return load_config(values, '/evaluation/summary in the bag')


def export(args):
    summary = bag_reader.read_summary(args.bag)
    config = load_evaluator_config(args.config) if args.config else _recorded_config(summary)
    log, grid, frame_times = bag_reader.read_run(args.bag, config.leader, config.follower,
                                                 config.fiducial_id)
    if args.map:
        grid = load_grid(args.map)
    out = args.out or os.path.splitext(os.path.abspath(args.bag))[0] + '_export'
    os.makedirs(out, exist_ok=True)
    end = log.last_time()
    if summary is not None:
        end = min(end, summary['sim_time']['end'])
    metrics = {'outcome': 'from_bag', **compute_metrics(log, config, end)}
    written = [os.path.join(out, 'metrics_from_bag.json')]
    write_json(written[0], metrics)
    if summary is not None:
        # The evaluator saw every message; a bag recorded under load may miss some.
        metrics = summary
        log.modes = [ModeChange(m['t'], m['mode'], m['reason']) for m in summary['mode_changes']]
    written.append(os.path.join(out, 'top_down.png'))
    plots.top_down(written[-1], log, grid, metrics, os.path.basename(args.bag))
    times, distance, _ = distance_series(log, metrics['sim_time']['start'], end,
                                         config.sample_period)
    written.append(os.path.join(out, 'distance.png'))
    plots.distance_plot(written[-1], log, metrics, times, distance)
    if args.video != 'none':
        written.append(os.path.join(out, f'run.{args.video}'))
        began = time.monotonic()
        count = video.render(written[-1], log, grid, bag_reader.camera_frames(args.bag),
                             metrics['sim_time']['start'], end, args.fps, args.speed,
                             args.video)
        print(f'[export_bag] {count} video frames from {len(frame_times)} camera images '
              f'in {time.monotonic() - began:.1f} s')
    source = 'the evaluator' if summary is not None else 'the bag'
    print(format_table(summary_rows(metrics), f'{os.path.basename(args.bag)} ({source})'))
    for path in written:
        print(f'[export_bag] wrote {path}')
    return 0


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        return export(args)
    except (bag_reader.BagError, ConfigError, video.VideoError, OSError) as error:
        print(f'export_bag: {error}', file=sys.stderr)
        return 2
