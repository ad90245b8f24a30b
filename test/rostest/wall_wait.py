"""The rostest checks' wait for a condition, limited in wall time (sim time may stand still)."""
import time

import rospy

WALL_LIMIT = 60.0  # s of wall time a condition may take, where a check sets no other


def wait_for(condition, what, limit=WALL_LIMIT, period=0.01):
    """condition()'s first true value, asked every `period` s; an AssertionError naming
    `what` once `limit` s of wall time have passed or the node shuts down."""
    deadline = time.monotonic() + limit
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline or rospy.is_shutdown():
            raise AssertionError('timed out waiting for ' + what)
        time.sleep(period)
