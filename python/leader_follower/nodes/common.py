"""Parameter reading and the start-up wrapper shared by the mission nodes."""
import sys
from dataclasses import fields

import rospy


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
        return 0
    return 0 if code is None else code


def main_exit(name, node_class):
    sys.exit(run(name, node_class))
