"""follower: follows the leader's marker with move_base goals (following.machine does the
logic); its own velocity commands (search turns, facing the leader, backing off) go to
~cmd_vel_topic, relative to the robot's namespace /<~robot>/ unless absolute. A goal that
stays active too long, or that move_base stops reporting on, is cancelled and counts as
failed (goal_watchdog). An exception in any callback ends the node with its traceback and
exit status 1 (common.guarded), so that a launch with respawn starts it again."""
import time

import actionlib
import rospy
import tf2_ros
import numpy as np
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

from leader_follower import goal_geometry as geo
from leader_follower.following import clearance
from leader_follower.following.free_space import FreeSpace
from leader_follower.following.machine import FollowerMachine
from leader_follower.following.types import (NAV_ACTIVE, NAV_FAILED, NAV_IDLE, NAV_SUCCEEDED,
                                             CancelGoal, Exit, FollowerParams, Inputs,
                                             ModeChange, Note, SendGoal, Velocity)
from leader_follower.goal_watchdog import GoalWatchdog
from leader_follower.leader_goal import parse_leader_goal
from leader_follower._core import course_marker
from leader_follower.marker_layout import course_layout
from leader_follower.msg import FollowerMode, MissionState
from leader_follower.nodes import lockstep
from leader_follower.nodes.common import (dataclass_params, guarded, main_exit, private,
                                          spin_watching)
from leader_follower.transforms import quaternion_from_yaw

HEADING_SOURCES = ('marker', 'tf')


def transform_parts(stamped):
    t, r = stamped.transform.translation, stamped.transform.rotation
    return (t.x, t.y, t.z), (r.x, r.y, r.z, r.w)


class FollowerNode:
    def __init__(self):
        where = 'follower'
        self.params = dataclass_params(FollowerParams, where).validate(where)
        self.map_frame = private('map_frame', 'map', where)
        self.base_frame = private('base_frame', 'follower_tf/base_footprint', where)
        self.marker_frame = private('marker_frame', 'fiducial_marker', where)
        self.heading_source = private('heading_source', 'marker', where)
        self.leader_frame = private('leader_frame', 'leader_tf/base_link', where)
        self.rate = private('rate', 10.0, where)
        self.server_timeout = private('server_timeout', 30.0, where)
        self.watchdog = GoalWatchdog(private('goal_timeout', 60.0, where),
                                     private('silence_timeout', 5.0, where))
        self.exit_when_stopped = private('exit_when_stopped', True, where)
        action = private('move_base_action', '/follower/move_base', where)
        self.layout = course_layout(
            robot=private('leader', 'leader', where),
            height=private('marker_height', course_marker.height, where),
            front_x=private('marker_front_x', course_marker.front_x, where),
            back_x=private('marker_back_x', course_marker.back_x, where),
            side_x=private('marker_side_x', course_marker.side_x, where),
            side_y=private('marker_side_y', course_marker.side_y, where),
            sides=private('marker_sides', course_marker.sides, where))
        if self.heading_source not in HEADING_SOURCES:
            raise ValueError('follower: ~heading_source = %r must be one of %s'
                             % (self.heading_source, ', '.join(HEADING_SOURCES)))
        if self.rate <= 0:
            raise ValueError('follower: ~rate = %r must be positive (Hz, sim time)' % self.rate)
        self.lockstep = lockstep.Participant(start=False)  # joins when its timer starts
        self.buffer = tf2_ros.Buffer()
        self.listener = lockstep.TransformListener(self.buffer, self.lockstep)
        # ActionClient, not SimpleActionClient: replacing goals often makes the simple client log
        # errors about transitions of the goal it dropped.
        self.client = actionlib.ActionClient(action, MoveBaseAction)
        robot = private('robot', 'follower', where)
        cmd_vel = private('cmd_vel_topic', 'cmd_vel_request', where)
        if not cmd_vel:
            raise ValueError("follower: ~cmd_vel_topic = '': name a topic (e.g. cmd_vel_request)")
        cmd_vel = cmd_vel if cmd_vel.startswith('/') else '/%s/%s' % (robot, cmd_vel)
        self.cmd_pub = rospy.Publisher(cmd_vel, Twist, queue_size=10)  # every one counted
        self.mode_pub = rospy.Publisher('/%s/mode' % robot, FollowerMode, queue_size=1,
                                        latch=True)
        self.mission_ended = False
        rospy.Subscriber('/leader/mission_state', MissionState,
                         guarded(self.on_mission_state, where))
        self.turn_clearance = self.rear_clearance = self.front_clearance = None
        self.turn_room = None
        self.nearest_x = None
        scan_topic = private('scan_topic', '/follower/scan', where)
        if scan_topic:
            self.lockstep.subscribe(scan_topic, LaserScan, guarded(self.on_scan, where),
                                    queue_size=1)
        self.free_space = None
        map_topic = private('map_topic', '/map', where)
        if map_topic:
            rospy.Subscriber(map_topic, OccupancyGrid, guarded(self.on_map, where), queue_size=1)
        self.handle = None
        self.reported = None          # the failed goal handle already logged
        self.abandoned = None         # the goal handle the watchdog gave up (counts as failed)
        self.leader = None
        self.detection_stamp = None
        self.bad_goal_value = None
        self.machine = None
        rospy.Subscriber(action + '/status', GoalStatusArray, guarded(self.on_status, where),
                         queue_size=1)

    def run(self):
        while not rospy.is_shutdown() and rospy.get_time() == 0:
            time.sleep(0.05)  # no /clock yet (wall time: sim time may stand still in lockstep)
        if not self.client.wait_for_server(rospy.Duration(self.server_timeout)):
            rospy.logwarn('follower: no move_base action server yet; goals wait for it')
        self.machine = FollowerMachine(self.params, rospy.get_time())
        self.publish_mode(self.machine.mode, self.machine.reason)
        rospy.loginfo('follower: mode %s: %s', self.machine.mode, self.machine.reason)
        timer = self.lockstep.timer(1.0 / self.rate, guarded(self.tick, 'follower'))
        return spin_watching(timer, 'follower')

    def on_mission_state(self, state):
        self.mission_ended = state.ended

    def goal_id(self):
        handle = self.handle
        return None if handle is None else handle.comm_state_machine.action_goal.goal_id.id

    def on_status(self, msg):
        goal_id = self.goal_id()
        if goal_id is not None and any(s.goal_id.id == goal_id for s in msg.status_list):
            self.watchdog.heard(rospy.get_time())

    def on_goal_news(self, handle, _feedback=None):
        current = self.handle
        if current is not None and handle.comm_state_machine is current.comm_state_machine:
            self.watchdog.heard(rospy.get_time())

    def check_goal(self):
        """Gives up the current goal when the watchdog says so: cancelled, logged, and
        reported to the state machine as failed (it sends another or changes mode)."""
        reason = self.watchdog.check(rospy.get_time())
        if reason is None or self.handle is None:
            return
        rospy.logwarn('follower: cancelling the move_base goal: %s', reason)
        self.handle.cancel()
        self.abandoned = self.handle

    def on_scan(self, scan):
        mount = self.lookup(self.base_frame, scan.header.frame_id)
        if mount is None:
            return
        pose = geo.pose2d_from_transform(*transform_parts(mount))
        points = clearance.scan_points(scan.ranges, scan.angle_min, scan.angle_increment,
                                       scan.range_min, scan.range_max, pose)
        self.turn_clearance = clearance.turn_clearance(points)
        self.rear_clearance = clearance.rear_clearance(points)
        self.front_clearance = clearance.front_clearance(points)
        self.nearest_x = clearance.nearest_x(points)
        self.turn_room = (clearance.turn_room(points, 1.0), clearance.turn_room(points, -1.0))

    def on_map(self, grid):
        info = grid.info
        cells = np.asarray(grid.data, dtype=np.int16).reshape(info.height, info.width)
        self.free_space = FreeSpace(cells, info.resolution, info.origin.position.x,
                                    info.origin.position.y)

    def lookup(self, target, source):
        try:
            return self.buffer.lookup_transform(target, source, rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException):
            return None

    def observe_leader(self):
        marker = self.lookup(self.map_frame, self.marker_frame)
        if marker is None or marker.header.stamp.to_sec() == self.detection_stamp:
            return
        translation, rotation = transform_parts(marker)
        heading = self.machine.tracker.heading() if self.machine is not None else None
        previous = heading if heading is not None else (
            self.leader.yaw if self.leader is not None else None)
        try:
            leader, _ = geo.leader_from_marker(translation, rotation, self.layout, previous)
        except ValueError as error:
            rospy.logwarn_throttle(5.0, 'follower: marker ignored: %s' % error)
            return
        if self.heading_source == 'tf':
            truth = self.lookup(self.map_frame, self.leader_frame)
            if truth is not None:
                leader = leader._replace(yaw=geo.pose2d_from_transform(*transform_parts(truth)).yaw)
        self.leader, self.detection_stamp = leader, marker.header.stamp.to_sec()

    def leader_goal(self):
        value = rospy.get_param_cached('/leader_goal', None)
        try:
            return parse_leader_goal(value)
        except ValueError as error:
            if value != self.bad_goal_value:
                rospy.logwarn('follower: ignoring %s', error)
                self.bad_goal_value = value
            return None

    def nav_status(self):
        if self.handle is None:
            return NAV_IDLE
        if self.handle is self.abandoned:
            return NAV_FAILED
        if self.handle.get_comm_state() != actionlib.CommState.DONE:
            return NAV_ACTIVE
        self.watchdog.ended()
        succeeded = self.handle.get_goal_status() == GoalStatus.SUCCEEDED
        if not succeeded and self.handle is not self.reported:
            self.reported = self.handle
            rospy.loginfo('follower: move_base goal ended without success: %s',
                          self.handle.get_goal_status_text() or 'no reason given')
        return NAV_SUCCEEDED if succeeded else NAV_FAILED

    def tick(self, _event):
        if rospy.is_shutdown():
            return
        self.observe_leader()
        self.check_goal()
        base = self.lookup(self.map_frame, self.base_frame)
        follower = geo.pose2d_from_transform(*transform_parts(base)) if base else None
        inputs = Inputs(rospy.get_time(), follower, self.leader, self.detection_stamp,
                        self.leader_goal(), self.mission_ended, self.nav_status(),
                        self.turn_clearance, self.rear_clearance, self.free_space,
                        self.front_clearance, self.nearest_x, self.turn_room)
        for command in self.machine.step(inputs):
            self.apply(command)

    def apply(self, command):
        if isinstance(command, SendGoal):
            self.send_goal(command.pose)
            rospy.logdebug('follower: goal (%.2f, %.2f, %.2f): %s', *command.pose, command.reason)
        elif isinstance(command, CancelGoal):
            if self.handle is not None and self.handle is not self.abandoned and \
                    self.handle.get_comm_state() != actionlib.CommState.DONE:
                self.handle.cancel()
            self.handle = None
            self.watchdog.ended()
        elif isinstance(command, Velocity):
            twist = Twist()
            twist.linear.x, twist.angular.z = command.linear, command.angular
            self.cmd_pub.publish(twist)
            self.lockstep.produced(self.cmd_pub.resolved_name)
        elif isinstance(command, ModeChange):
            rospy.loginfo('follower: mode %s -> %s: %s', command.previous, command.mode,
                          command.reason)
            self.publish_mode(command.mode, command.reason)
        elif isinstance(command, Note):
            rospy.loginfo('follower: %s', command.text)
        elif isinstance(command, Exit):
            rospy.loginfo(command.message)
            if not self.exit_when_stopped:
                rospy.loginfo('follower: staying up, stopped (~exit_when_stopped false: a '
                              'launch that respawns the node would start it again)')
                return
            # a moment (sim time) for the latched 'stopped' mode to reach its subscribers
            rospy.Timer(rospy.Duration(1.0), lambda _: rospy.signal_shutdown(command.message),
                        oneshot=True)

    def send_goal(self, pose):
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = self.map_frame
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = pose.x, pose.y
        o = goal.target_pose.pose.orientation
        o.x, o.y, o.z, o.w = quaternion_from_yaw(pose.yaw)
        self.handle = self.client.send_goal(
            goal, transition_cb=guarded(self.on_goal_news, 'follower'),
            feedback_cb=guarded(self.on_goal_news, 'follower'))
        self.watchdog.sent(rospy.get_time())

    def publish_mode(self, mode, reason):
        msg = FollowerMode(mode=mode, reason=reason)
        msg.header.stamp = rospy.Time.now()
        self.mode_pub.publish(msg)


def main():
    main_exit('follower', FollowerNode)
