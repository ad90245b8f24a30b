"""The combinations of a sweep ranked on the mission's targets, as a Markdown table."""

# The mission's targets: (label, metric, over the runs, comparison, threshold).
TARGETS = (
    ('rooms 100 %', 'rooms.all_reached', 'min', '>=', 1.0),
    ('0 collisions', 'collisions.total', 'max', '<=', 0.0),
    ('P95 distance, leader moving <= 1.5 m', 'distance_leader_moving.p95', 'max', '<=', 1.5),
    ('tracked >= 90 %', 'tracking.tracked_share', 'mean', '>=', 0.9),
    ('final distance <= 1.0 m', 'final_distance', 'max', '<=', 1.0),
)


def _meets(value, comparison, threshold):
    return value is not None and (value >= threshold if comparison == '>=' else
                                  value <= threshold)


def targets_met(table):
    """{target label: (value, met)} from an aggregate table {metric: (mean, min, max, n)}."""
    column = {'mean': 0, 'min': 1, 'max': 2}
    met = {}
    for label, metric, over, comparison, threshold in TARGETS:
        value = table[metric][column[over]] if metric in table else None
        met[label] = (value, _meets(value, comparison, threshold))
    return met


def rank(rows):
    """rows: dicts with 'name', 'succeeded', 'runs', 'targets' (from targets_met). Sorted
    best first: most targets met, then most runs succeeded, then the lowest P95."""
    def p95(row):
        value = row['targets'][TARGETS[2][0]][0]
        return float('inf') if value is None else value
    return sorted(rows, key=lambda row: (-sum(met for _, met in row['targets'].values()),
                                         -row['succeeded'] / max(row['runs'], 1), p95(row)))


def format_summary(rows):
    """A Markdown table of the ranked combinations; a target not met is marked '!'."""
    header = ['rank', 'combination', 'succeeded', 'targets met'] + [t[0] for t in TARGETS]
    lines = ['| ' + ' | '.join(header) + ' |', '|' + ' --- |' * len(header)]
    for number, row in enumerate(rank(rows), 1):
        cells = [str(number), row['name'], f"{row['succeeded']}/{row['runs']}",
                 f"{sum(met for _, met in row['targets'].values())}/{len(TARGETS)}"]
        for label, *_ in TARGETS:
            value, met = row['targets'][label]
            cells.append('-' if value is None else f"{value:.2f}{'' if met else ' !'}")
        lines.append('| ' + ' | '.join(cells) + ' |')
    return '\n'.join(lines)
