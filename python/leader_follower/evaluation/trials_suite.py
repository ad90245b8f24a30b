"""The world suite's trials summarised: one row per world and one overall, against the
targets of following (plain: metrics dicts in, text out).

A row holds rooms reached / total, collisions, the worst and the mean P95 distance while
the leader moves, the tracked share overall (time-weighted) and of the worst run, track
losses, the worst final distance, the worst localization error P95 of any robot (position
and yaw) and the mean real-time factor; a run without metrics counts as failed and its rooms
as missed.
"""
import re

TARGETS = {'p95': 1.5, 'tracked_overall': 0.90, 'tracked_run': 0.80, 'final': 1.0,
           'localization_m': 0.10, 'localization_deg': 3.0}
BEGIN, END = '<!-- suite-bench:begin -->', '<!-- suite-bench:end -->'


def _get(metrics, path, default=None):
    value = metrics
    for key in path.split('.'):
        if not isinstance(value, dict) or key not in value:
            return default
        value = value[key]
    return value


def summarise(runs):
    """runs: [(tour rooms, metrics dict or None)] of one world (or of all). A dict of the
    row's figures and whether each target is met."""
    row = {'runs': len(runs), 'succeeded': 0, 'rooms': 0, 'rooms_total': 0, 'collisions': 0,
           'p95': [], 'tracked': [], 'tracked_time': 0.0, 'tracked_span': 0.0, 'losses': 0,
           'final': [], 'rtf': [], 'loc_m': [], 'loc_deg': []}
    for rooms, metrics in runs:
        metrics = metrics or {}
        row['rooms_total'] += _get(metrics, 'rooms.total', rooms)
        row['rooms'] += _get(metrics, 'rooms.reached', 0)
        row['succeeded'] += metrics.get('outcome') == 'succeeded'
        row['collisions'] += _get(metrics, 'collisions.total', 0)
        row['losses'] += _get(metrics, 'tracking.losses', 0)
        for key, path in (('p95', 'distance_leader_moving.p95'), ('final', 'final_distance'),
                          ('rtf', 'real_time_factor'), ('tracked', 'tracking.tracked_share')):
            value = _get(metrics, path)
            row[key].append(value if isinstance(value, (int, float)) else None)
        share = _get(metrics, 'tracking.tracked_share')
        tracked = _get(metrics, 'tracking.tracked_time')
        if share and tracked is not None:
            row['tracked_time'] += tracked
            row['tracked_span'] += tracked / share
        position, yaw = _localization_p95(metrics)
        row['loc_m'].append(position)
        row['loc_deg'].append(yaw)
    known = {key: [v for v in row[key] if v is not None]
             for key in ('p95', 'tracked', 'final', 'rtf', 'loc_m', 'loc_deg')}
    complete = all(None not in row[key] for key in ('p95', 'tracked', 'final'))
    row['p95_max'] = max(known['p95']) if known['p95'] else None
    row['p95_mean'] = sum(known['p95']) / len(known['p95']) if known['p95'] else None
    row['tracked_min'] = min(known['tracked']) if known['tracked'] else None
    row['tracked_overall'] = row['tracked_time'] / row['tracked_span'] \
        if row['tracked_span'] else None
    row['final_max'] = max(known['final']) if known['final'] else None
    row['loc_m_max'] = max(known['loc_m']) if known['loc_m'] else None
    row['loc_deg_max'] = max(known['loc_deg']) if known['loc_deg'] else None
    row['rtf_mean'] = sum(known['rtf']) / len(known['rtf']) if known['rtf'] else None
    row['met'] = {
        'rooms': row['rooms_total'] > 0 and row['rooms'] == row['rooms_total'],
        'collisions': row['collisions'] == 0 and complete,
        'p95': complete and row['p95_max'] is not None and row['p95_max'] <= TARGETS['p95'],
        'tracked': complete and row['tracked_min'] is not None and
        row['tracked_min'] >= TARGETS['tracked_run'] and
        row['tracked_overall'] >= TARGETS['tracked_overall'],
        'final': complete and row['final_max'] is not None and
        row['final_max'] <= TARGETS['final'],
        'localization': None not in row['loc_m'] and row['loc_m_max'] is not None and
        row['loc_m_max'] <= TARGETS['localization_m'] and
        row['loc_deg_max'] <= TARGETS['localization_deg']}
    return row


def _localization_p95(metrics):
    """(position m, yaw deg): the largest P95 localization error over the run's robots, or
    (None, None) when no robot's error was measured."""
    errors = [e for e in (metrics.get('localization') or {}).values()
              if isinstance(e, dict) and e.get('samples')]
    positions = [_get(e, 'position.p95') for e in errors]
    yaws = [_get(e, 'yaw_deg.p95') for e in errors]
    if not errors or None in positions or None in yaws:
        return None, None
    return max(positions), max(yaws)


def _fmt(value, pattern):
    return '-' if value is None else pattern % value


def _mark(ok):
    return '' if ok else ' (x)'


def format_rows(rows):
    """Markdown table of {name: summarise() row}; (x) marks a missed target."""
    lines = ['| world | runs | rooms | collisions | P95 moving max / mean (m) | tracked overall '
             '/ worst run | losses | final max (m) | localization P95 max (m / deg) '
             '| real-time factor |',
             '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |']
    for name, r in rows.items():
        met = r['met']
        lines.append(
            '| %s | %d (%d succeeded) | %d / %d%s | %d%s | %s / %s%s | %s / %s%s | %d | %s%s '
            '| %s / %s%s | %s |'
            % (name, r['runs'], r['succeeded'], r['rooms'], r['rooms_total'],
               _mark(met['rooms']), r['collisions'], _mark(met['collisions']),
               _fmt(r['p95_max'], '%.2f'), _fmt(r['p95_mean'], '%.2f'), _mark(met['p95']),
               _fmt(_pct(r['tracked_overall']), '%.1f %%'),
               _fmt(_pct(r['tracked_min']), '%.1f %%'), _mark(met['tracked']), r['losses'],
               _fmt(r['final_max'], '%.2f'), _mark(met['final']), _fmt(r['loc_m_max'], '%.3f'),
               _fmt(r['loc_deg_max'], '%.1f'), _mark(met['localization']),
               _fmt(r['rtf_mean'], '%.2f')))
    return '\n'.join(lines)


def _pct(share):
    return None if share is None else 100.0 * share


def replace_block(text, block):
    """text with what lies between BEGIN and END replaced by block (both appended when
    missing)."""
    if BEGIN not in text or END not in text:
        return text.rstrip('\n') + '\n\n%s\n%s\n%s\n' % (BEGIN, block.strip('\n'), END)
    pattern = re.compile(re.escape(BEGIN) + '.*?' + re.escape(END), re.S)
    return pattern.sub(lambda _: '%s\n%s\n%s' % (BEGIN, block.strip('\n'), END), text, count=1)
