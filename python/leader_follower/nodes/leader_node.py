"""leader: drives the leader to each room of the waypoint file and announces the tour."""
import math

import actionlib
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Pose, Quaternion
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

from leader_follower.leader_tour import TourProgress, run_tour, wait_for_follower
from leader_follower.msg import MissionState
from leader_follower.nodes import lockstep
from leader_follower.nodes.common import main_exit, private, required
from leader_follower.waypoints import load_waypoints

STATE_NAMES = {v: k for k, v in vars(GoalStatus).items() if isinstance(v, int) and k.isupper()}
LOGGERS = {'info': rospy.loginfo, 'warn': rospy.logwarn}


class LeaderNode:
    def __init__(self):
        where = 'leader'
        self.rooms = load_waypoints(required('waypoint_file', where), warn=rospy.logwarn)
        self.action = private('move_base_action', '/leader/move_base', where)
        self.map_frame = private('map_frame', 'map', where)
        self.continue_after_abort = private('continue_after_abort', True, where)
        self.goal_timeout = private('goal_timeout', 600.0, where)
        self.retries = private('retries', 1, where)
        if self.retries < 0:
            raise ValueError('leader: ~retries = %r must be >= 0' % self.retries)
        self.server_timeout = private('server_timeout', 60.0, where)
        self.start_delay = private('start_delay', 2.0, where)
        self.exit_when_done = private('exit_when_done', False, where)
        self.base_frame = private('base_frame', 'leader_tf/base_footprint', where)
        self.follower_frame = private('follower_frame', '', where)
        self.start_distance = private('start_distance', 1.2, where)
        self.start_timeout = private('start_timeout', 60.0, where)
        if self.follower_frame and not self.start_distance > 0:
            raise ValueError('leader: ~start_distance = %r must be positive (m)'
                             % self.start_distance)
        self.state_pub = rospy.Publisher('/leader/mission_state', MissionState, queue_size=1,
                                         latch=True)
        # ActionClient: SimpleActionClient races its own goal handle (logs 'not tracking').
        self.client = actionlib.ActionClient(self.action, MoveBaseAction)
        self.lockstep = lockstep.Participant(start=False)  # joins at its first sleep

    def run(self):
        names = ', '.join(r.name for r in self.rooms)
        rospy.loginfo('leader: %d rooms: %s', len(self.rooms), names)
        if not self.client.wait_for_server(rospy.Duration(self.server_timeout)):
            if rospy.is_shutdown():
                return 0
            rospy.logfatal('leader: no move_base action server at %s within %.0f s (sim time): '
                           'is navigation running?', self.action, self.server_timeout)
            return 1
        resume = self.stored_progress()
        if resume is None:
            self.lockstep.sleep(max(self.start_delay, 0.0))
            if self.follower_frame:
                self.wait_for_follower()
        run_tour(self.rooms, self.navigate, self.announce, self.log, self.continue_after_abort,
                 rospy.is_shutdown, self.retries, resume, self.store_progress)
        self.lockstep.idle()
        if not self.exit_when_done and not rospy.is_shutdown():
            rospy.spin()  # keeps the latched end state available to late subscribers
        return 0

    def wait_for_follower(self):
        buffer = tf2_ros.Buffer()
        listener = tf2_ros.TransformListener(buffer)

        def distance():
            try:
                leader, follower = (buffer.lookup_transform(self.map_frame, frame, rospy.Time(0))
                                    for frame in (self.base_frame, self.follower_frame))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException):
                return None
            a, b = leader.transform.translation, follower.transform.translation
            return math.hypot(a.x - b.x, a.y - b.y)

        rospy.loginfo('leader: waiting for %s to come within %.2f m', self.follower_frame,
                      self.start_distance)
        close, last = wait_for_follower(distance, self.start_distance, self.start_timeout,
                                        rospy.get_time, self.lockstep.sleep, rospy.is_shutdown)
        listener.unregister()
        if close:
            rospy.loginfo('leader: the follower is %.2f m away; starting the tour', last)
        elif not rospy.is_shutdown():
            where = 'not found in tf' if last is None else '%.2f m away' % last
            rospy.logwarn('leader: %s is %s after %.0f s (sim time); starting the tour anyway',
                          self.follower_frame, where, self.start_timeout)

    def stored_progress(self):
        """The progress a previous run of this node left on the parameter server (the node
        was respawned), or None for a new tour."""
        try:
            return TourProgress.from_param(rospy.get_param('~tour_progress', None), self.rooms)
        except ValueError as error:
            rospy.logwarn('leader: not resuming: ~%s; starting the tour from its first room',
                          error)
            return None

    @staticmethod
    def store_progress(progress):
        rospy.set_param('~tour_progress', progress.as_param())

    @staticmethod
    def log(level, text):
        LOGGERS[level]('leader: ' + text)

    def announce(self, room, index, value):
        rospy.set_param('/leader_goal', value)
        state = MissionState(room=value[0], ended=room is None, room_index=index,
                             room_count=len(self.rooms))
        state.header.stamp = rospy.Time.now()
        state.header.frame_id = self.map_frame
        state.goal = self.pose(room) if room is not None else Pose(orientation=Quaternion(w=1.0))
        self.state_pub.publish(state)

    @staticmethod
    def pose(room):
        pose = Pose()
        pose.position.x, pose.position.y, pose.position.z = room.position
        o = pose.orientation
        o.x, o.y, o.z, o.w = room.orientation
        return pose

    def navigate(self, room):
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = self.map_frame
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose = self.pose(room)
        handle = self.client.send_goal(goal)
        deadline = rospy.get_time() + self.goal_timeout
        while handle.get_comm_state() != actionlib.CommState.DONE:
            if self.goal_timeout > 0 and rospy.get_time() > deadline:
                handle.cancel()
                return False, 'no result within %.0f s (sim time); goal cancelled' \
                    % self.goal_timeout
            self.lockstep.sleep(0.1)
        state = handle.get_goal_status()
        if state == GoalStatus.SUCCEEDED:
            return True, ''
        text = handle.get_goal_status_text()
        return False, '%s%s' % (STATE_NAMES.get(state, str(state)), ': ' + text if text else '')


def main():
    main_exit('leader', LeaderNode)
