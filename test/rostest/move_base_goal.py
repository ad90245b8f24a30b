"""move_base goals for the navigation checks."""
import math

import rospy
from move_base_msgs.msg import MoveBaseGoal


def goal_at(x, y, qz=0.0, qw=1.0, frame='map'):
    """A goal at (x, y) in `frame`, oriented by the quaternion (0, 0, qz, qw) as given."""
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = frame
    goal.target_pose.header.stamp = rospy.Time.now()
    goal.target_pose.pose.position.x = x
    goal.target_pose.pose.position.y = y
    goal.target_pose.pose.orientation.z = qz
    goal.target_pose.pose.orientation.w = qw
    return goal


def goal_facing(x, y, yaw):
    """A goal at (x, y) in the map, facing `yaw`."""
    return goal_at(x, y, math.sin(yaw / 2), math.cos(yaw / 2))
