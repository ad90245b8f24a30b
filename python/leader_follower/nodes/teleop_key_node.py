"""teleop_key: drive a robot from the keyboard (turtlebot3_teleop_key's keys)."""
import os
import select
import sys
import termios
import tty

import rospy
from geometry_msgs.msg import Twist

from leader_follower.nodes.common import private
from leader_follower.teleop_keys import QUIT_KEYS, TeleopKeys


class TeleopKeyNode:
    def __init__(self):
        where = 'teleop_key'
        defaults = TeleopKeys()
        self.keys = TeleopKeys(**{key: private(key, getattr(defaults, key), where) for key in
                                  ('max_linear', 'max_angular', 'linear_step', 'angular_step')})
        self.rate = private('rate', 10.0, where)
        if self.rate <= 0:
            raise ValueError('teleop_key: ~rate = %r must be positive (Hz, sim time)' % self.rate)
        self.pub = rospy.Publisher(private('cmd_vel_topic', '/leader/cmd_vel', where), Twist,
                                   queue_size=1)

    def publish(self, _event=None):
        twist = Twist()
        twist.linear.x, twist.angular.z = self.keys.linear, self.keys.angular
        try:
            self.pub.publish(twist)
        except rospy.ROSException:
            if not rospy.is_shutdown():  # the timer's last tick may race rospy closing the topic
                raise

    def run(self, fd=None):
        fd = sys.stdin.fileno() if fd is None else fd
        saved = termios.tcgetattr(fd)
        print(self.keys.help())
        timer = rospy.Timer(rospy.Duration(1.0 / self.rate), self.publish, reset=True)
        try:
            tty.setraw(fd)
            while not rospy.is_shutdown():
                ready, _, _ = select.select([fd], [], [], 0.1)
                if not ready:
                    continue
                # os.read, not sys.stdin.read: a buffered read would hide keys from select()
                key = os.read(fd, 1).decode('utf-8', 'replace')
                if key in QUIT_KEYS:
                    break
                if self.keys.press(key):
                    sys.stdout.write(self.keys.status() + '\r\n')
                    self.publish()
        finally:
            timer.shutdown()
            termios.tcsetattr(fd, termios.TCSADRAIN, saved)
            self.keys.press(' ')
            self.publish()
        return 0


def main():
    if not sys.stdin.isatty():
        sys.stderr.write('teleop_key: needs a terminal to read keys from, and stdin is not one.\n'
                         'Run it in a terminal: rosrun leader_follower teleop_key\n'
                         '(from roslaunch: launch-prefix="xterm -e").\n')
        sys.exit(1)
    rospy.init_node('teleop_key')
    try:
        node = TeleopKeyNode()
    except ValueError as error:
        rospy.logfatal(str(error))
        sys.exit(1)
    sys.exit(node.run())
