"""Localization error: a robot's estimated pose (map -> base_footprint on tf, from amcl or
the simulator) against its ground truth at the same sim time."""
import math

import numpy as np


def _stats(values):
    if values.size == 0:
        return {'median': None, 'p95': None, 'max': None}
    return {'median': float(np.median(values)), 'p95': float(np.percentile(values, 95)),
            'max': float(np.max(values))}


def error_series(truth, estimates, start, end):
    """(times, position error m, absolute yaw error rad) of the estimates in [start, end]
    that fall within the ground-truth track (interpolated linearly, yaw unwrapped)."""
    if len(truth) < 2 or not estimates:
        return np.empty(0), np.empty(0), np.empty(0)
    gt = np.array([(p.t, p.x, p.y, p.yaw) for p in truth], dtype=float)
    est = np.array([(p.t, p.x, p.y, p.yaw) for p in estimates], dtype=float)
    keep = (est[:, 0] >= max(start, gt[0, 0])) & (est[:, 0] <= min(end, gt[-1, 0]))
    est = est[keep]
    times = est[:, 0]
    x = np.interp(times, gt[:, 0], gt[:, 1])
    y = np.interp(times, gt[:, 0], gt[:, 2])
    yaw = np.interp(times, gt[:, 0], np.unwrap(gt[:, 3]))
    position = np.hypot(est[:, 1] - x, est[:, 2] - y)
    heading = np.abs((est[:, 3] - yaw + math.pi) % (2.0 * math.pi) - math.pi)
    return times, position, heading


def localization_error(truth, estimates, start, end):
    """Median, P95 and max of the position (m) and yaw (degrees) errors, and the sample count."""
    times, position, heading = error_series(truth, estimates, start, end)
    return {'samples': int(times.size), 'position': _stats(position),
            'yaw_deg': _stats(np.degrees(heading))}
