"""Parameter reading, callback guarding and the start-up wrapper shared by the mission
nodes."""
import functools
import sys
import time
import traceback
from dataclasses import fields

import rospy

_failures = []  # tracebacks of guarded callbacks that raised; the node then exits with 1


class NodeConfigError(ValueError):
    """A parameter a user set that the node cannot use; the text names it."""


def private(name, default, where):
    """~name with a default; the type must match the default's (ints pass for floats)."""
    value = rospy.get_param('~' + name, default)
    if default is None or isinstance(value, type(default)):
        return value
    if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    raise NodeConfigError('%s: ~%s = %r must be a %s' % (where, name, value,
                                                         type(default).__name__))


def required(name, where):
    if not rospy.has_param('~' + name):
        raise NodeConfigError('%s: the parameter ~%s is required' % (where, name))
    return rospy.get_param('~' + name)


def dataclass_params(cls, where):
    """An instance of cls with every field read from ~<field> (its default when unset)."""
    default = cls()
    return cls(**{f.name: private(f.name, getattr(default, f.name), where) for f in fields(cls)})


class KindThrottle:
    """Logs one line per kind of dropped input every `period` s of wall time (log lines are
    read by people), so that each kind is named once even when several arrive together."""

    def __init__(self, log, period=5.0):
        self.log, self.period, self._last = log, period, {}

    def __call__(self, kind, text):
        now = time.monotonic()
        if now - self._last.get(kind, -float('inf')) < self.period:
            return
        self._last[kind] = now
        self.log(text)


def guarded(callback, where):
    """`callback` for a rospy Timer or Subscriber, made to fail loudly: an exception in it
    logs the traceback and shuts the node down, so that it exits with status 1 (and a
    launch with respawn starts it again) instead of losing only that thread and staying up,
    frozen."""
    @functools.wraps(callback)
    def call(*args):
        try:
            return callback(*args)
        except Exception:  # any failure: the node must not go on without this callback
            if rospy.is_shutdown():
                return None
            text = traceback.format_exc()
            _failures.append(text)
            rospy.logfatal('%s: %s raised; stopping the node:\n%s', where,
                           getattr(callback, '__name__', 'a callback'), text)
            rospy.signal_shutdown('%s: a callback raised' % where)
            return None
    return call


def spin_watching(thread, where, period=0.5):
    """rospy.spin() that also ends the node when `thread` (its timer) has ended while the
    node is up (Python prints the thread's traceback): up without its timer, the node would
    be frozen. Returns the exit status: 1 then, 0 after a shutdown. `period`: s, wall."""
    while not rospy.is_shutdown():
        if not thread.is_alive() and not rospy.is_shutdown():
            _failures.append('%s: its timer thread ended' % where)
            rospy.logfatal('%s: its timer thread ended; stopping the node', where)
            rospy.signal_shutdown('%s: its timer thread ended' % where)
            return 1
        time.sleep(period)
    return 0


def run(name, node_class, anonymous=False):
    """init_node, build the node and run it; a bad parameter ends it with a message, no
    traceback. Returns the process exit code."""
    rospy.init_node(name, anonymous=anonymous)
    try:
        node = node_class()
        code = node.run()
    except (ValueError, NodeConfigError) as error:
        rospy.logfatal(str(error))
        return 1
    except rospy.ROSTimeMovedBackwardsException:
        rospy.logerr('%s: sim time moved backwards (a /world/reset?); stopping', name)
        return 1
    except rospy.ROSInterruptException:
        return 1 if _failures else 0
    if _failures:
        return 1
    return 0 if code is None else code


def main_exit(name, node_class):
    sys.exit(run(name, node_class))
