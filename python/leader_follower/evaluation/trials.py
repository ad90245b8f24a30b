"""Aggregation of several runs' metrics into mean / min / max of every metric."""
import collections
import math

SKIPPED = ('parameters', 'files', 'details', 'events', 'loss_events', 'mode_changes',
           'names_reached', 'names_missed', 'reacquisition_times', 'band', 'exit_status',
           'sim_time.start', 'sim_time.end', 'tracking.first_detection')


def flatten(metrics, prefix=''):
    """{'a': {'b': 1.0}} -> {'a.b': 1.0}; numbers and booleans only, lists skipped."""
    out = {}
    for key, value in metrics.items():
        name = f'{prefix}{key}'
        if key in SKIPPED or name in SKIPPED:
            continue
        if isinstance(value, dict):
            out.update(flatten(value, name + '.'))
        elif isinstance(value, bool):
            out[name] = 1.0 if value else 0.0
        elif isinstance(value, (int, float)) and math.isfinite(value):
            out[name] = float(value)
    return out


def is_success(metrics):
    """A run succeeded when its evaluator ended with exit status 0."""
    return bool(metrics) and metrics.get('exit_status') == 0


def aggregate(runs):
    """runs: metrics dicts (None for a run without metrics: outcome 'error'). Returns
    (outcome counts, {metric: (mean, min, max, count)}) over the runs that have the metric."""
    outcomes = collections.Counter((run or {}).get('outcome', 'error') for run in runs)
    values = collections.defaultdict(list)
    for run in runs:
        for name, value in flatten(run or {}).items():
            values[name].append(value)
    table = {name: (sum(v) / len(v), min(v), max(v), len(v)) for name, v in values.items()}
    return dict(outcomes), dict(sorted(table.items()))


def format_aggregate(outcomes, table, runs):
    width = max([len(name) for name in table] + [len('metric')])
    lines = [f"{'metric':<{width}}  {'mean':>10}  {'min':>10}  {'max':>10}  {'runs':>4}",
             '-' * (width + 42)]
    for name, (mean, low, high, count) in table.items():
        lines.append(f'{name:<{width}}  {mean:>10.3f}  {low:>10.3f}  {high:>10.3f}  '
                     f'{count:>4}')
    done = ', '.join(f'{count} {outcome}' for outcome, count in sorted(outcomes.items()))
    lines.append(f'{runs} runs: {done}')
    return '\n'.join(lines)
