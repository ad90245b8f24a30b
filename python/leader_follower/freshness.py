"""Is a detection recent enough to act on? Judged on the image's stamp, in sim time.

The course stamped its marker tf with now(), so a detection seconds old looked new and the
follower drove to where the leader had been ("marker lag"). Here the stamp is the image's.
"""


def detection_age(stamp, now):
    """Seconds from the image stamp to now (sim time), None when nothing was detected."""
    if stamp is None:
        return None
    return now - stamp


def is_fresh(stamp, now, limit):
    """True for a detection no older than limit seconds; a stamp from the future by more
    than the limit (a clock reset, e.g. /world/reset) is not fresh either."""
    age = detection_age(stamp, now)
    return age is not None and -limit <= age <= limit
