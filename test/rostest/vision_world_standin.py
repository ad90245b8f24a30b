#!/usr/bin/python3
"""Stand-in for world_simulator in the vision rostest: owns /clock (10 ms ticks), publishes
the follower's static camera frame and /world/state with the leader ~stand_off m ahead,
turning slowly (~turn_amplitude rad) and carrying the two marker plates of the course."""
import math
import time

import rospy
import tf2_ros
from geometry_msgs.msg import Pose, TransformStamped
from leader_follower._core import waffle
from leader_follower.marker_layout import course_layout
from leader_follower.msg import MarkerPlate, RobotState, WorldState
from rosgraph_msgs.msg import Clock

LAYOUT = course_layout()


def pose(x, y, z, qx, qy, qz, qw):
    p = Pose()
    p.position.x, p.position.y, p.position.z = x, y, z
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = qx, qy, qz, qw
    return p


def planar(x, y, yaw):
    return pose(x, y, 0.0, 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def plate(face):
    """One face of the course marker, as the spawner attaches it."""
    msg = MarkerPlate(name=face.name, parent_frame=LAYOUT.parent_frame,
                      dictionary=LAYOUT.dictionary, marker_id=LAYOUT.marker_id, size=LAYOUT.size,
                      border=LAYOUT.border)
    msg.offset = pose(*face.translation, *face.rotation)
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
        t = mount.transform.translation
        t.x, t.y, t.z = waffle.camera_in_base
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
        # The leader's front face behind its base_footprint; keep the face at stand_off.
        camera_x, camera_y, _ = waffle.camera_in_base
        behind = -LAYOUT.front.x
        lx = camera_x + self.stand_off + behind * math.cos(yaw)
        ly = camera_y + behind * math.sin(yaw)
        state.robots = [RobotState(name='follower', pose=planar(0.0, 0.0, 0.0)),
                        RobotState(name='leader', pose=planar(lx, ly, yaw))]
        state.plates = [plate(face) for face in LAYOUT.faces]
        self.state_pub.publish(state)


def main():
    rospy.init_node('vision_world_standin')
    stand_in = StandIn()
    while not rospy.core.is_shutdown():
        stand_in.step()
        time.sleep(0.005)


if __name__ == '__main__':
    main()
