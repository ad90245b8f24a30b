"""The metrics of one run, computed from its RunLog (see docs/evaluation.md)."""
import math

import numpy as np

from leader_follower.evaluation.localization_error import localization_error
from leader_follower.evaluation.runlog import MODES
from leader_follower.evaluation.tracking import find_losses


def _track_array(track):
    return np.array([(p.t, p.x, p.y) for p in track], dtype=float).reshape(-1, 3)


def _interpolate(track, times):
    return np.column_stack([np.interp(times, track[:, 0], track[:, 1]),
                            np.interp(times, track[:, 0], track[:, 2])])


def distance_series(log, start, end, period):
    """Returns (times, distance, leader_speed) on a uniform sim-time grid over [start, end]."""
    if not log.leader or not log.follower:
        return np.empty(0), np.empty(0), np.empty(0)
    leader, follower = _track_array(log.leader), _track_array(log.follower)
    first = max(start, leader[0, 0], follower[0, 0])
    if end < first:
        return np.empty(0), np.empty(0), np.empty(0)
    times = np.arange(first, end + 1e-9, period)
    lead_xy = _interpolate(leader, times)
    distance = np.hypot(*(lead_xy - _interpolate(follower, times)).T)
    if len(times) > 1:
        speed = np.hypot(*np.gradient(lead_xy, period, axis=0).T)
    else:
        speed = np.zeros(len(times))
    return times, distance, speed


def _distance_stats(distance, band, period):
    if distance.size == 0:
        return {'median': None, 'p95': None, 'max': None, 'in_band_share': None,
                'duration': 0.0}
    low, high = band
    return {'median': float(np.median(distance)),
            'p95': float(np.percentile(distance, 95)),
            'max': float(np.max(distance)),
            'in_band_share': float(np.mean((distance >= low) & (distance <= high))),
            'duration': float(distance.size * period)}


def mode_times(modes, start, end):
    """Sim seconds spent in each follower mode over [start, end] ('unknown' before the first)."""
    totals = dict.fromkeys(MODES + ('unknown',), 0.0)
    current, since = 'unknown', start
    for change in modes:
        if change.t > start:
            totals[current] = totals.get(current, 0.0) + min(change.t, end) - since
            since = min(change.t, end)
        current = change.mode
    totals[current] = totals.get(current, 0.0) + max(0.0, end - since)
    return totals


def rooms_reached(log, tolerance):
    """For each room the leader was sent to: its name, goal, and the first arrival time."""
    rooms = []
    updates = log.mission
    for i, update in enumerate(updates):
        if update.ended:
            continue
        until = updates[i + 1].t if i + 1 < len(updates) else math.inf
        arrival = next((p.t for p in log.leader if update.t <= p.t <= until
                        and math.hypot(p.x - update.x, p.y - update.y) <= tolerance), None)
        rooms.append({'room': update.room, 'index': update.index, 'x': update.x,
                      'y': update.y, 'announced': update.t, 'arrival': arrival})
    return rooms


def collisions(contacts, merge):
    """Contact events, merging repeats of the same pair within `merge` s into one collision."""
    last_by_pair, events = {}, []
    for contact in sorted(contacts, key=lambda c: c.t):
        pair = frozenset((contact.body_a, contact.body_b))
        previous = last_by_pair.get(pair)
        last_by_pair[pair] = contact.t
        if previous is not None and contact.t - previous <= merge:
            continue
        kind = 'robot_wall' if 'wall' in pair else 'robot_robot'
        events.append({'t': contact.t, 'kind': kind, 'body_a': contact.body_a,
                       'body_b': contact.body_b, 'x': contact.x, 'y': contact.y})
    return events


def _tour_time(mission):
    started = next((u.t for u in mission if not u.ended), None)
    ended = next((u.t for u in mission if u.ended), None)
    if started is None or ended is None:
        return None
    return ended - started


def compute_metrics(log, config, end, real_time_factor=None):
    """Returns the metrics dictionary of docs/evaluation.md for the window up to `end`."""
    start = log.start_time()
    if start is None:
        start = end
    duration = max(0.0, end - start)
    times, distance, speed = distance_series(log, start, end, config.sample_period)
    moving = speed > config.moving_speed
    losses, tracked = find_losses(log.detections, start, end, config.loss_timeout)
    rooms = rooms_reached(log, config.room_tolerance)
    events = collisions(log.contacts, config.contact_merge)
    total_rooms = log.mission[-1].count if log.mission else 0
    reached = [room['room'] for room in rooms if room['arrival'] is not None]
    final = None
    if log.leader and log.follower:
        lead, follow = log.leader[-1], log.follower[-1]
        final = math.hypot(lead.x - follow.x, lead.y - follow.y)
    distance_all = _distance_stats(distance, config.target_band, config.sample_period)
    distance_all['band'] = list(config.target_band)
    return {
        'sim_time': {'start': start, 'end': end, 'duration': duration},
        'wall_time': duration / real_time_factor if real_time_factor else None,
        'real_time_factor': real_time_factor,
        'rooms': {'reached': len(reached), 'total': max(total_rooms, len(rooms)),
                  'all_reached': bool(rooms) and len(reached) == max(total_rooms, len(rooms)),
                  'names_reached': reached,
                  'names_missed': [r['room'] for r in rooms if r['arrival'] is None],
                  'details': rooms},
        'leader_tour_time': _tour_time(log.mission),
        'distance': distance_all,
        'distance_leader_moving': _distance_stats(distance[moving], config.target_band,
                                                  config.sample_period),
        'final_distance': final,
        'mode_time': mode_times(log.modes, start, end),
        'mode_changes': [{'t': m.t, 'mode': m.mode, 'reason': m.reason} for m in log.modes],
        'tracking': {
            'detections': len(log.detections),
            'first_detection': min(log.detections) if log.detections else None,
            'tracked_time': tracked,
            'tracked_share': tracked / duration if duration > 0 else None,
            'losses': len(losses),
            'longest_loss': max((loss.duration for loss in losses), default=0.0),
            'unrecovered_losses': sum(1 for loss in losses if loss.end is None),
            'reacquisition_times': [loss.duration for loss in losses if loss.end is not None],
            'loss_events': [loss._asdict() for loss in losses],
        },
        'localization': {
            robot: localization_error(track, log.estimates[robot], start, end)
            for robot, track in (('leader', log.leader), ('follower', log.follower))},
        'collisions': {
            'robot_robot': sum(1 for e in events if e['kind'] == 'robot_robot'),
            'robot_wall': sum(1 for e in events if e['kind'] == 'robot_wall'),
            'total': len(events),
            'events': events,
        },
    }
