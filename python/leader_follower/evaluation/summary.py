"""The human-readable summary table of one run, and atomic file writes."""
import json
import os
import tempfile


def write_atomic(path, text):
    """Writes `text` to `path` so that readers see the old file or the whole new one."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=folder, prefix='.' + os.path.basename(path))
    try:
        with os.fdopen(handle, 'w') as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def write_json(path, data):
    write_atomic(path, json.dumps(data, indent=2, sort_keys=False) + '\n')


def _fmt(value, unit='', digits=2):
    if value is None:
        return '-'
    if isinstance(value, float):
        return f'{value:.{digits}f}{unit}'
    return f'{value}{unit}'


def summary_rows(metrics):
    """(label, value) rows of the table printed at the end of a run."""
    rooms, dist, moving = metrics['rooms'], metrics['distance'], metrics['distance_leader_moving']
    track, hits = metrics['tracking'], metrics['collisions']
    low, high = dist['band']
    rows = [
        ('outcome', metrics.get('outcome', '-')),
        ('sim time', _fmt(metrics['sim_time']['duration'], ' s', 1)),
        ('real-time factor', _fmt(metrics['real_time_factor'])),
        ('rooms reached', f"{rooms['reached']} / {rooms['total']}"),
        ('leader tour time', _fmt(metrics['leader_tour_time'], ' s', 1)),
        ('distance median / P95 / max',
         f"{_fmt(dist['median'])} / {_fmt(dist['p95'])} / {_fmt(dist['max'])} m"),
        ('P95 while leader moves', _fmt(moving['p95'], ' m')),
        (f'within {low:g}-{high:g} m', _fmt(_percent(dist['in_band_share']), ' %', 1)),
        ('final distance', _fmt(metrics['final_distance'], ' m')),
        ('marker tracked', _fmt(_percent(track['tracked_share']), ' %', 1)),
        ('track losses / longest', f"{track['losses']} / {_fmt(track['longest_loss'], ' s', 1)}"),
        ('collisions robot-robot / wall', f"{hits['robot_robot']} / {hits['robot_wall']}"),
    ]
    for robot, error in metrics.get('localization', {}).items():
        if error['samples']:
            pos, yaw = error['position'], error['yaw_deg']
            rows.append((f'{robot} localization error median / P95 / max',
                         f"{_fmt(pos['median'], digits=3)} / {_fmt(pos['p95'], digits=3)} / "
                         f"{_fmt(pos['max'], digits=3)} m, {_fmt(yaw['median'], digits=1)} / "
                         f"{_fmt(yaw['p95'], digits=1)} / {_fmt(yaw['max'], digits=1)} deg"))
    for mode, seconds in metrics['mode_time'].items():
        if seconds > 0.0 or mode != 'unknown':
            rows.append((f'time {mode}', _fmt(seconds, ' s', 1)))
    for name, count in metrics.get('node_restarts', {}).items():
        rows.append((f'restarts of {name}', count))
    rows += [('failed', failure['text']) for failure in metrics.get('failed_criteria', [])]
    rows += [('error', error) for error in metrics.get('errors', [])]
    return rows


def _percent(share):
    return None if share is None else 100.0 * share


def format_table(rows, title='run summary'):
    width = max(len(label) for label, _ in rows)
    values = max(len(str(value)) for _, value in rows)
    rule = '+' + '-' * (width + 2) + '+' + '-' * (values + 2) + '+'
    lines = [rule, f'| {title:<{width + values + 3}} |', rule]
    lines += [f'| {label:<{width}} | {str(value):>{values}} |' for label, value in rows]
    lines.append(rule)
    return '\n'.join(lines)
