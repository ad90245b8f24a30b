#!/usr/bin/python3
"""Stand-in for world_simulator + camera/aruco_detect + move_base, for the mission rostests.

Kinematic unicycles on an empty floor, owning /clock at ~real_time_factor x wall time:
tf map -> <r>_tf/odom -> <r>_tf/base_footprint (+ the Waffle's static camera frames),
/<r>/ground_truth, /<r>/cmd_vel (0.5 s timeout), a move_base action per robot (turn, then
drive straight, then turn to the goal's yaw; it
stops short of the other robot ahead), /world/attach_object, latched /world/state,
and /fiducial_transforms computed from the attached plates as a camera would see them.
~blind_periods [[t0, t1], ...] hides the marker; ~stale_periods sends detections whose
stamp is ~stale_age old (the course's "marker lag").
"""
import math
import time

import actionlib
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock

from leader_follower._core import waffle
from leader_follower.msg import FiducialTransform, FiducialTransformArray, WorldState
from leader_follower.srv import AttachObject, AttachObjectResponse
from leader_follower.transforms import (compose, inverse, normalize_angle, quaternion_from_euler,
                                        quaternion_from_yaw, rotation_matrix)

from move_base_goal import goal_pose2d

# base_footprint -> camera_rgb_optical_frame of the Waffle (the robot model)
CAMERA = compose((waffle.camera_in_base, (0, 0, 0, 1)),
                 ((0, 0, 0), quaternion_from_euler(-math.pi / 2, 0, -math.pi / 2)))
BLOCK_DISTANCE = 0.38  # m, centre to centre, for the stand-in move_base's obstacle stop
FLOOR_HALF_SIZE = 20.0  # m; goals farther out are aborted, as a planner finds no path


def within(periods, now):
    return any(start <= now < end for start, end in periods)


class Robot:
    def __init__(self, name, x, y, yaw, max_linear, max_angular, server_name, clock):
        self.name, self.x, self.y, self.yaw, self.clock = name, x, y, yaw, clock
        self.max_linear, self.max_angular = max_linear, max_angular
        self.cmd, self.cmd_time, self.goal = (0.0, 0.0), -1.0, None
        rospy.Subscriber('/%s/cmd_vel' % name, Twist, self.on_cmd)
        self.odom_pub = rospy.Publisher('/%s/ground_truth' % name, Odometry, queue_size=5)
        self.server = actionlib.SimpleActionServer(server_name, MoveBaseAction, auto_start=False)
        self.server.register_goal_callback(self.on_goal)
        self.server.register_preempt_callback(self.on_preempt)
        self.server.start()

    def on_cmd(self, twist):
        self.cmd, self.cmd_time = (twist.linear.x, twist.angular.z), self.clock()

    def on_goal(self):
        self.goal = goal_pose2d(self.server.accept_new_goal())
        if max(abs(self.goal.x), abs(self.goal.y)) > FLOOR_HALF_SIZE:
            self.goal = None
            self.server.set_aborted(text='goal outside the %.0f m floor' % (2 * FLOOR_HALF_SIZE))

    def on_preempt(self):
        self.goal = None
        self.server.set_preempted()

    def step(self, now, dt, others):
        v, w = self.cmd if now - self.cmd_time <= 0.5 else (0.0, 0.0)
        if self.goal is not None and self.server.is_active():
            v, w = self.drive_to_goal()
            if any(self.blocked_by(o) for o in others):
                v = 0.0  # a local planner would not drive into the other robot
        v = max(-self.max_linear, min(self.max_linear, v))
        w = max(-self.max_angular, min(self.max_angular, w))
        self.x += v * math.cos(self.yaw) * dt
        self.y += v * math.sin(self.yaw) * dt
        self.yaw = normalize_angle(self.yaw + w * dt)

    def drive_to_goal(self):
        g = self.goal
        dx, dy = g.x - self.x, g.y - self.y
        gap = math.hypot(dx, dy)
        error = normalize_angle((math.atan2(dy, dx) if gap > 0.05 else g.yaw) - self.yaw)
        if gap <= 0.05 and abs(error) < 0.05:
            self.goal = None
            self.server.set_succeeded()
            return 0.0, 0.0
        w = math.copysign(min(self.max_angular, 3 * abs(error)), error)
        v = min(self.max_linear, gap) if gap > 0.05 and abs(error) < 0.3 else 0.0
        return v, w

    def blocked_by(self, other):
        dx, dy = other.x - self.x, other.y - self.y
        ahead = abs(normalize_angle(math.atan2(dy, dx) - self.yaw)) < math.pi / 3
        return ahead and math.hypot(dx, dy) < BLOCK_DISTANCE

    def transform(self):
        return (self.x, self.y, 0.0), quaternion_from_yaw(self.yaw)


class StandinWorld:
    def __init__(self):
        self.rtf = rospy.get_param('~real_time_factor', 4.0)
        self.dt = rospy.get_param('~physics_period', 0.05)
        self.camera_period = rospy.get_param('~camera_period', 0.1)
        self.hfov = rospy.get_param('~hfov', waffle.camera_hfov)
        self.max_range = rospy.get_param('~max_range', 3.5)
        self.blind = rospy.get_param('~blind_periods', [])
        self.stale = rospy.get_param('~stale_periods', [])
        self.stale_age = rospy.get_param('~stale_age', 1.0)
        self.clock_pub = rospy.Publisher('/clock', Clock, queue_size=10)
        self.tf_pub = tf2_ros.TransformBroadcaster()
        self.static_pub = tf2_ros.StaticTransformBroadcaster()
        self.fid_pub = rospy.Publisher('/fiducial_transforms', FiducialTransformArray,
                                       queue_size=5)
        self.state_pub = rospy.Publisher('/world/state', WorldState, queue_size=1, latch=True)
        self.robots = {}
        for spec in rospy.get_param('~robots'):
            self.robots[spec['name']] = Robot(
                spec['name'], spec['x'], spec['y'], spec.get('yaw', 0.0),
                spec.get('max_linear', waffle.max_linear_speed),
                spec.get('max_angular', waffle.max_angular_speed),
                '/%s/move_base' % spec['name'], lambda: self.now)
        self.plates = []
        self.now = 0.0
        rospy.Service('/world/attach_object', AttachObject, self.on_attach)

    def on_attach(self, request):
        plate = request.plate
        if any(p.name == plate.name for p in self.plates):
            return AttachObjectResponse(False, 'an object named %s exists' % plate.name)
        self.plates.append(plate)
        state = WorldState(plates=self.plates)
        state.header.stamp = rospy.Time.from_sec(self.now)
        self.state_pub.publish(state)
        return AttachObjectResponse(True, 'attached %s' % plate.name)

    def stamped(self, parent, child, transform, stamp):
        t = TransformStamped()
        t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
        tr, q = transform
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = tr
        r = t.transform.rotation
        r.x, r.y, r.z, r.w = q
        return t

    def publish_static(self):
        out = []
        for name in self.robots:
            out.append(self.stamped('%s_tf/base_footprint' % name, '%s_tf/base_link' % name,
                                    ((0, 0, 0.010), (0, 0, 0, 1)), rospy.Time(0)))
        out.append(self.stamped('follower_tf/base_footprint',
                                'follower_tf/camera_rgb_optical_frame', CAMERA, rospy.Time(0)))
        self.static_pub.sendTransform(out)

    def publish_state(self, stamp):
        out = []
        for name, robot in self.robots.items():
            out.append(self.stamped('map', '%s_tf/odom' % name, ((0, 0, 0), (0, 0, 0, 1)), stamp))
            out.append(self.stamped('%s_tf/odom' % name, '%s_tf/base_footprint' % name,
                                    robot.transform(), stamp))
            odom = Odometry()
            odom.header.stamp, odom.header.frame_id = stamp, 'map'
            odom.child_frame_id = '%s_tf/base_footprint' % name
            odom.pose.pose.position.x, odom.pose.pose.position.y = robot.x, robot.y
            o = odom.pose.pose.orientation
            o.x, o.y, o.z, o.w = quaternion_from_yaw(robot.yaw)
            robot.odom_pub.publish(odom)
        self.tf_pub.sendTransform(out)

    def detections(self):
        follower = self.robots['follower']
        camera = compose(follower.transform(), CAMERA)
        to_camera = inverse(camera)
        seen = []
        for plate in self.plates:
            robot = self.robots.get(plate.parent_frame.split('_tf/')[0])
            if robot is None:
                continue
            o, p = plate.offset.orientation, plate.offset.position
            in_map = compose(robot.transform(), ((p.x, p.y, p.z), (o.x, o.y, o.z, o.w)))
            t, q = compose(to_camera, in_map)
            face_z = rotation_matrix(q)[:, 2]
            toward = -sum(face_z[i] * t[i] for i in range(3)) / max(math.hypot(*t), 1e-9)
            if t[2] <= 0.1 or math.hypot(*t) > self.max_range or toward < 0.3:
                continue
            if abs(math.atan2(t[0], t[2])) > self.hfov / 2:
                continue
            seen.append(FiducialTransform(fiducial_id=plate.marker_id, image_error=0.1,
                                          object_error=0.01, fiducial_area=1000.0))
            seen[-1].transform.translation.x, seen[-1].transform.translation.y, \
                seen[-1].transform.translation.z = t
            r = seen[-1].transform.rotation
            r.x, r.y, r.z, r.w = q
        return seen

    def publish_detections(self, seq):
        if within(self.blind, self.now):
            return
        msg = FiducialTransformArray(image_seq=seq, transforms=self.detections())
        age = self.stale_age if within(self.stale, self.now) else 0.0
        msg.header.stamp = rospy.Time.from_sec(max(0.0, self.now - age))
        msg.header.frame_id = 'follower_tf/camera_rgb_optical_frame'
        self.fid_pub.publish(msg)

    def run(self):
        self.publish_static()
        wall_start, seq, next_camera = time.monotonic(), 0, 0.0
        while not rospy.is_shutdown():
            self.now += self.dt
            stamp = rospy.Time.from_sec(self.now)
            self.clock_pub.publish(Clock(clock=stamp))
            for robot in self.robots.values():
                robot.step(self.now, self.dt, [r for r in self.robots.values() if r is not robot])
            self.publish_state(stamp)
            if self.now >= next_camera:
                next_camera += self.camera_period
                seq += 1
                self.publish_detections(seq)
            lag = wall_start + self.now / self.rtf - time.monotonic()
            if lag > 0:
                time.sleep(lag)


if __name__ == '__main__':
    rospy.init_node('standin_world')
    StandinWorld().run()
