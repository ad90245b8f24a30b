"""move_base goals: made by the navigation checks, read by the move_base stand-ins."""
import math

import rospy
from move_base_msgs.msg import MoveBaseGoal

from leader_follower.goal_geometry import pose2d_from_transform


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


def goal_pose2d(goal):
    """The Pose2D of a goal's target pose, in the goal's frame."""
    pose = goal.target_pose.pose
    o = pose.orientation
    return pose2d_from_transform((pose.position.x, pose.position.y, 0), (o.x, o.y, o.z, o.w))
