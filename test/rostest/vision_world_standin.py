#!/usr/bin/python3
"""Stand-in for world_simulator in the vision rostest: owns /clock (10 ms ticks), publishes
the follower's static camera frame and /world/state with the leader ~stand_off m ahead,
turning slowly (~turn_amplitude rad) and carrying the two marker plates of the course."""
import math
import time

import rospy
import tf2_ros
from geometry_msgs.msg import Pose, TransformStamped
from leader_follower.msg import MarkerPlate, RobotState, WorldState
from rosgraph_msgs.msg import Clock


def pose(x, y, z, qx, qy, qz, qw):
    p = Pose()
    p.position.x, p.position.y, p.position.z = x, y, z
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = qx, qy, qz, qw
    return p


def planar(x, y, yaw):
    return pose(x, y, 0.0, 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def plate(name, x, yaw):
    """A face looking along the parent's (cos yaw, sin yaw, 0), upright.

    Its rotation Rz(yaw) * [[0,0,1],[1,0,0],[0,1,0]] as a quaternion is Rz(yaw) * q0 with
    q0 = (0.5, 0.5, 0.5, 0.5) (x, y, z, w).
    """
    c, s = math.cos(yaw / 2), math.sin(yaw / 2)
    qx, qy, qz, qw = 0.5 * (c - s), 0.5 * (c + s), 0.5 * (c + s), 0.5 * (c - s)
    msg = MarkerPlate(name=name, parent_frame='leader_tf/base_footprint', dictionary=0,
                      marker_id=0, size=0.15, border=0.03)
    msg.offset = pose(x, 0.0, 0.30, qx, qy, qz, qw)
    return msg


class StandIn:
    def __init__(self):
        self.stand_off = rospy.get_param('~stand_off', 1.2)
        self.amplitude = rospy.get_param('~turn_amplitude', 0.5)
        self.clock_pub = rospy.Publisher('/clock', Clock, queue_size=10)
        self.state_pub = rospy.Publisher('/world/state', WorldState, queue_size=10)
        self.static = tf2_ros.StaticTransformBroadcaster()
        mount = TransformStamped()
        mount.header.frame_id = 'follower_tf/base_footprint'
        mount.child_frame_id = 'follower_tf/camera_rgb_optical_frame'
        mount.transform.translation.x, mount.transform.translation.z = 0.069, 0.117
        mount.transform.translation.y = -0.047
        mount.transform.rotation.x, mount.transform.rotation.y = -0.5, 0.5
        mount.transform.rotation.z, mount.transform.rotation.w = -0.5, 0.5
        self.static.sendTransform(mount)
        self.ticks = 0

    def step(self):
        self.ticks += 1
        now = rospy.Time(0, 10_000_000 * self.ticks)
        self.clock_pub.publish(Clock(clock=now))
        t = now.to_sec()
        yaw = math.pi + self.amplitude * math.sin(0.5 * t)
        state = WorldState()
        state.header.stamp = now
        state.header.frame_id = 'map'
        # The leader's front face 0.04 m behind its base_footprint; keep the face at stand_off.
        face_x = 0.069 + self.stand_off
        lx, ly = face_x + 0.04 * math.cos(yaw), -0.047 + 0.04 * math.sin(yaw)
        state.robots = [RobotState(name='follower', pose=planar(0.0, 0.0, 0.0)),
                        RobotState(name='leader', pose=planar(lx, ly, yaw))]
        state.plates = [plate('leader_marker_front', -0.04, 0.0),
                        plate('leader_marker_back', -0.05, math.pi)]
        self.state_pub.publish(state)


def main():
    rospy.init_node('vision_world_standin')
    stand_in = StandIn()
    while not rospy.core.is_shutdown():
        stand_in.step()
        time.sleep(0.005)


if __name__ == '__main__':
    main()
