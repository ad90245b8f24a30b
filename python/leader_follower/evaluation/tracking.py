"""Track losses: gaps between detections of the leader's marker longer than a timeout."""
import collections

Loss = collections.namedtuple('Loss', 'start end duration')


def find_losses(detections, start, end, timeout):
    """Returns (losses, tracked_time) over [start, end].

    A loss starts at the last detection before a gap longer than `timeout` and ends at the
    next detection (its re-acquisition time is the gap); a gap still open at `end` is a
    loss with end None. Time before the first detection is not tracked but is no loss.
    """
    times = sorted(t for t in detections if start <= t <= end)
    if not times:
        return [], 0.0
    losses = []
    for before, after in zip(times, times[1:]):
        if after - before > timeout:
            losses.append(Loss(before, after, after - before))
    if end - times[-1] > timeout:
        losses.append(Loss(times[-1], None, end - times[-1]))
    lost = sum(loss.duration for loss in losses)
    return losses, max(0.0, end - times[0] - lost)
