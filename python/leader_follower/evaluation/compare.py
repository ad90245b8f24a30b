"""Whether two runs of the same world, seed and tour agree, e.g. at real-time factor 1 and
at max in lockstep (docs/world.md, "Lockstep"): the same outcome and rooms, no collision,
the P95 distance while the leader moves within 0.1 m and the tracked share within 3
percentage points. Other figures are shown beside each other without a rule."""

P95_TOLERANCE = 0.1       # m
TRACKED_TOLERANCE = 0.03  # share (3 percentage points)


def _get(metrics, path):
    value = metrics or {}
    for key in path.split('.'):
        if not isinstance(value, dict):
            return None
        value = value.get(key)
    return value


def _within(tolerance):
    def rule(a, b):
        return a is not None and b is not None and abs(a - b) <= tolerance
    return rule


def _equal(a, b):
    return a is not None and a == b


def _both_zero(a, b):
    return a == 0 and b == 0


# (metric path, rule or None, text of the rule)
ROWS = (
    ('outcome', _equal, 'equal'),
    ('rooms.names_reached', _equal, 'equal'),
    ('collisions.total', _both_zero, '0 in both'),
    ('distance_leader_moving.p95', _within(P95_TOLERANCE), f'within {P95_TOLERANCE} m'),
    ('tracking.tracked_share', _within(TRACKED_TOLERANCE),
     f'within {TRACKED_TOLERANCE * 100:.0f} points'),
    ('distance_leader_moving.median', None, ''),
    ('final_distance', None, ''),
    ('tracking.detections', None, ''),
    ('tracking.losses', None, ''),
    ('leader_tour_time', None, ''),
    ('sim_time.duration', None, ''),
    ('real_time_factor', None, ''),
    ('wall_time', None, ''),
)


def compare(a, b):
    """Rows (metric, value in a, value in b, agrees: True / False / None without a rule,
    rule text)."""
    rows = []
    for path, rule, text in ROWS:
        va, vb = _get(a, path), _get(b, path)
        rows.append((path, va, vb, rule(va, vb) if rule else None, text))
    return rows


def agree(rows):
    return all(ok is not False for _, _, _, ok, _ in rows)


def _show(value):
    if isinstance(value, float):
        return f'{value:.3f}'
    if isinstance(value, list):
        return ','.join(str(v) for v in value) or '-'
    return '-' if value is None else str(value)


def format_comparison(rows, label_a, label_b):
    width = max(len(path) for path, *_ in rows)
    cells = [(path, _show(va), _show(vb), ok, text) for path, va, vb, ok, text in rows]
    wa = max([len(label_a)] + [len(c[1]) for c in cells])
    wb = max([len(label_b)] + [len(c[2]) for c in cells])
    lines = [f"{'metric':<{width}}  {label_a:>{wa}}  {label_b:>{wb}}  agree",
             '-' * (width + wa + wb + 20)]
    for path, va, vb, ok, text in cells:
        verdict = '' if ok is None else ('yes' if ok else 'NO') + f' ({text})'
        lines.append(f'{path:<{width}}  {va:>{wa}}  {vb:>{wb}}  {verdict}')
    lines.append('the runs agree' if agree(rows) else 'the runs DO NOT agree')
    return '\n'.join(lines)
