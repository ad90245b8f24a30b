#!/usr/bin/python3
"""Stand-in for one robot's move_base on the real world_simulator: no map, no planner.

Action ~robot/move_base; it turns towards the goal, drives straight, turns to the goal's
yaw and succeeds, commanding /<robot>/cmd_vel from tf map -> <robot>_tf/base_footprint at
~rate Hz of sim time. Like move_base it publishes cmd_vel only while it serves a goal
(one zero twist when it stops); it stops short of the other robot ahead (~other) and
aborts the goal when that lasts 10 s. While it serves no goal it forwards
/<robot>/cmd_vel_request to cmd_vel, as move_base does (without its footprint check).
"""
import math

import actionlib
import rospy
import tf2_ros
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseAction

from leader_follower._core import waffle
from leader_follower.goal_geometry import pose2d_from_transform
from leader_follower.transforms import normalize_angle

from move_base_goal import goal_pose2d

TOLERANCE_XY, TOLERANCE_YAW, BLOCK_DISTANCE = 0.08, 0.08, 0.45
BLOCKED_ABORT = 10.0  # s (sim) blocked before the goal is aborted, as move_base's recovery


class StandinMoveBase:
    def __init__(self):
        self.robot = rospy.get_param('~robot')
        self.other = rospy.get_param('~other', '')
        self.max_linear = rospy.get_param('~max_linear', waffle.max_linear_speed)
        self.max_angular = rospy.get_param('~max_angular', waffle.max_angular_speed)
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.cmd_pub = rospy.Publisher('/%s/cmd_vel' % self.robot, Twist, queue_size=1)
        self.goal, self.blocked_since = None, None
        self.server = actionlib.SimpleActionServer('/%s/move_base' % self.robot, MoveBaseAction,
                                                   auto_start=False)
        self.server.register_goal_callback(self.on_goal)
        self.server.register_preempt_callback(self.on_preempt)
        self.server.start()
        rospy.Subscriber('/%s/cmd_vel_request' % self.robot, Twist, self.on_request,
                         queue_size=1)
        rospy.Timer(rospy.Duration(1.0 / rospy.get_param('~rate', 20.0)), self.control)

    def on_goal(self):
        self.goal = goal_pose2d(self.server.accept_new_goal())

    def on_request(self, twist):
        if self.goal is None or not self.server.is_active():
            self.cmd_pub.publish(twist)

    def on_preempt(self):
        self.goal = None
        self.server.set_preempted()
        self.cmd_pub.publish(Twist())

    def pose(self, robot):
        try:
            t = self.buffer.lookup_transform('map', '%s_tf/base_footprint' % robot, rospy.Time(0))
        except tf2_ros.TransformException:
            return None
        r, p = t.transform.rotation, t.transform.translation
        return pose2d_from_transform((p.x, p.y, 0), (r.x, r.y, r.z, r.w))

    def blocked(self, me):
        other = self.pose(self.other) if self.other else None
        if other is None:
            return False
        dx, dy = other.x - me.x, other.y - me.y
        ahead = abs(normalize_angle(math.atan2(dy, dx) - me.yaw)) < math.pi / 3
        return ahead and math.hypot(dx, dy) < BLOCK_DISTANCE

    def control(self, _event):
        goal, me = self.goal, self.pose(self.robot)
        if goal is None or me is None or not self.server.is_active():
            return
        dx, dy = goal.x - me.x, goal.y - me.y
        gap = math.hypot(dx, dy)
        error = normalize_angle((math.atan2(dy, dx) if gap > TOLERANCE_XY else goal.yaw) - me.yaw)
        if gap <= TOLERANCE_XY and abs(error) < TOLERANCE_YAW:
            self.goal = None
            self.cmd_pub.publish(Twist())
            self.server.set_succeeded()
            return
        twist = Twist()
        twist.angular.z = math.copysign(min(self.max_angular, 2.0 * abs(error)), error)
        blocked = self.blocked(me)
        self.blocked_since = (self.blocked_since or rospy.get_time()) if blocked else None
        if blocked and rospy.get_time() - self.blocked_since > BLOCKED_ABORT:
            self.goal, self.blocked_since = None, None
            self.cmd_pub.publish(Twist())
            self.server.set_aborted(text='blocked by %s for %.0f s' % (self.other, BLOCKED_ABORT))
            return
        if gap > TOLERANCE_XY and abs(error) < 0.4 and not blocked:
            twist.linear.x = min(self.max_linear, 0.8 * gap)
        self.cmd_pub.publish(twist)


if __name__ == '__main__':
    rospy.init_node('standin_move_base')
    StandinMoveBase()
    rospy.spin()
