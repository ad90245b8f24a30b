#!/usr/bin/python3
"""rostest: the leader's move_base serves move_base's contract on the running simulator."""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, Twist
from map_msgs.msg import OccupancyGridUpdate
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from nav_msgs.srv import GetPlan
from std_srvs.srv import Empty

from leader_follower.msg import ContactEvent

from move_base_goal import goal_at
from wall_wait import WALL_LIMIT, wait_for

NS = '/leader'
ENCLOSED = (6.275, 0.975)  # a free pocket of the small house that no path reaches


class MoveBaseTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('nav_move_base_check')
        cls.truth = None
        cls.cmd_log = []  # (sim time, v, w)
        cls.plans, cls.costmaps, cls.updates = [], [], []
        cls.local_costmaps, cls.local_updates = [], []
        cls.contacts = []  # contacts of the leader with anything
        rospy.Subscriber('/world/contacts', ContactEvent, cls.on_contact)
        rospy.Subscriber(NS + '/ground_truth', Odometry, cls.on_truth)
        rospy.Subscriber(NS + '/cmd_vel', Twist, cls.on_cmd)
        rospy.Subscriber(NS + '/move_base/NavfnROS/plan', Path, cls.plans.append)
        cls.costmap_sub = rospy.Subscriber(NS + '/move_base/global_costmap/costmap',
                                           OccupancyGrid, cls.costmaps.append)
        rospy.Subscriber(NS + '/move_base/global_costmap/costmap_updates', OccupancyGridUpdate,
                         cls.updates.append)
        rospy.Subscriber(NS + '/move_base/local_costmap/costmap', OccupancyGrid,
                         cls.local_costmaps.append)
        rospy.Subscriber(NS + '/move_base/local_costmap/costmap_updates', OccupancyGridUpdate,
                         cls.local_updates.append)
        cls.client = actionlib.SimpleActionClient(NS + '/move_base', MoveBaseAction)
        cls.other = actionlib.SimpleActionClient(NS + '/move_base', MoveBaseAction)
        wait_for(lambda: cls.client.wait_for_server(rospy.Duration(0.1)), 'the action server')
        wait_for(lambda: cls.other.wait_for_server(rospy.Duration(0.1)), 'the action server')
        wait_for(lambda: cls.truth is not None, 'ground truth')
        wait_for(lambda: cls.costmaps, 'the costmap (move_base has the map)')

    @classmethod
    def on_truth(cls, msg):
        cls.truth = msg

    @classmethod
    def on_contact(cls, msg):
        if 'leader' in (msg.body_a, msg.body_b):
            cls.contacts.append((msg.body_a, msg.body_b))

    @classmethod
    def on_cmd(cls, msg):
        cls.cmd_log.append((rospy.get_time(), msg.linear.x, msg.angular.z))

    def speed(self):
        return math.hypot(self.truth.twist.twist.linear.x, self.truth.twist.twist.linear.y)

    def ahead_on_plan(self, distance):
        """The point `distance` along the latest global plan from the robot's position."""
        poses = [(p.pose.position.x, p.pose.position.y) for p in self.plans[-1].poses]
        here = self.position()
        start = min(range(len(poses)), key=lambda i: math.dist(poses[i], here))
        walked = 0.0
        for i in range(start + 1, len(poses)):
            walked += math.dist(poses[i - 1], poses[i])
            if walked >= distance:
                return poses[i]
        return poses[-1]

    def position(self):
        p = self.truth.pose.pose.position
        return p.x, p.y

    def yaw(self):
        q = self.truth.pose.pose.orientation
        return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))

    def run_goal(self, goal, limit=WALL_LIMIT):
        self.client.send_goal(goal)
        wait_for(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                 'the goal to end', limit)
        return self.client.get_state(), self.client.get_goal_status_text()

    def sim_sleep(self, seconds):
        until = rospy.get_time() + seconds
        wait_for(lambda: rospy.get_time() >= until, '%.1f s of sim time' % seconds)

    def test_1_course_goal_z1_w1_succeeds_within_tolerance(self):
        feedback = []
        self.client.send_goal(goal_at(5.0, 3.0, qz=1.0, qw=1.0),
                              feedback_cb=lambda f: feedback.append(f))
        wait_for(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                 'the goal to end')
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED,
                         self.client.get_goal_status_text())
        x, y = self.position()
        self.assertLess(math.hypot(x - 5.0, y - 3.0), 0.12)
        self.assertLess(abs(self.yaw() - math.pi / 2), 0.2)
        self.assertTrue(feedback)
        self.assertEqual(feedback[-1].base_position.header.frame_id, 'map')
        self.assertLess(math.hypot(feedback[-1].base_position.pose.position.x - x,
                                   feedback[-1].base_position.pose.position.y - y), 0.2)
        self.assertTrue(self.plans and self.plans[-1].poses)
        last = self.plans[-1].poses[-1].pose.position
        self.assertLess(math.hypot(last.x - 5.0, last.y - 3.0), 1e-3)
        # The leader's configured limit holds (navigation_leader.yaml: 0.18 m/s).
        self.assertLessEqual(max(v for _, v, _ in self.cmd_log), 0.18 + 1e-6)
        # One zero twist when it stops, then silence while idle.
        self.assertEqual(self.cmd_log[-1][1:], (0.0, 0.0))
        count = len(self.cmd_log)
        self.sim_sleep(1.5)
        self.assertEqual(len(self.cmd_log), count)
        self.assertEqual(self.contacts, [])

    def test_2_each_refusal_says_why(self):
        nan = float('nan')
        cases = [
            (goal_at(5.0, 2.0, qz=0.0, qw=0.0), 'zero quaternion'),
            (goal_at(5.0, 2.0, qz=nan, qw=1.0), 'NaN quaternion'),
            (goal_at(nan, 2.0), 'not finite'),
            (goal_at(5.0, 2.0, frame='no_such_frame'), "unknown frame 'no_such_frame'"),
            (goal_at(40.0, 2.0), 'outside the map'),
            (goal_at(4.725, 1.975), 'in an obstacle'),  # an occupied cell of the map
            (goal_at(*ENCLOSED), 'no path'),
        ]
        for goal, reason in cases:
            state, text = self.run_goal(goal)
            self.assertEqual(state, GoalStatus.ABORTED, reason)
            self.assertIn(reason, text)

    def test_3_a_new_goal_preempts_without_stopping(self):
        # From test 1's pose again: the recovery turns of test 2 leave the robot facing anywhere.
        state, text = self.run_goal(goal_at(5.0, 3.0, qz=1.0, qw=1.0))
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.other.send_goal(goal_at(2.0, 2.5))
        wait_for(lambda: self.speed() > 0.12, 'the leader to drive')
        # The new goal lies on the way being driven: one whose way sets off in another
        # direction is rightly turned to on the spot (rotate_to_heading_angle).
        x, y = self.ahead_on_plan(1.5)
        start = rospy.get_time()
        self.client.send_goal(goal_at(x, y))
        wait_for(lambda: self.other.get_state() == GoalStatus.PREEMPTED, 'the first goal preempted')
        speeds = []
        until = start + 1.5
        while rospy.get_time() < until:
            speeds.append((rospy.get_time(), self.speed()))
            self.sim_sleep(0.05)
        slowest = min(speeds, key=lambda sample: sample[1])
        self.assertGreater(slowest[1], 0.05, 'the robot stopped between goals (%.3f m/s at '
                           '%.2f s, the goal (%.2f, %.2f) sent at %.2f s)'
                           % (slowest[1], slowest[0], x, y, start))
        wait_for(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                 'the second goal to end')
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED,
                         self.client.get_goal_status_text())

    def test_4_cancel_stops_the_robot(self):
        self.client.send_goal(goal_at(5.0, -1.0))
        wait_for(lambda: self.speed() > 0.12, 'the leader to drive')
        self.client.cancel_goal()
        wait_for(lambda: self.client.get_state() == GoalStatus.PREEMPTED, 'the goal cancelled')
        wait_for(lambda: self.speed() < 0.01, 'the leader to stop')
        self.assertEqual(self.cmd_log[-1][1:], (0.0, 0.0))
        count = len(self.cmd_log)
        self.sim_sleep(1.0)
        self.assertEqual(len(self.cmd_log), count)

    def test_5_make_plan_answers(self):
        rospy.wait_for_service(NS + '/move_base/make_plan', WALL_LIMIT)
        make_plan = rospy.ServiceProxy(NS + '/move_base/make_plan', GetPlan)
        start = PoseStamped()  # empty frame: from the robot's pose, as move_base does
        goal = goal_at(7.0, 2.0).target_pose
        plan = make_plan(start, goal, 0.0).plan
        self.assertGreater(len(plan.poses), 10)
        self.assertEqual(plan.header.frame_id, 'map')
        first, last = plan.poses[0].pose.position, plan.poses[-1].pose.position
        x, y = self.position()
        self.assertLess(math.hypot(first.x - x, first.y - y), 0.1)
        self.assertLess(math.hypot(last.x - 7.0, last.y - 2.0), 1e-3)
        steps = [math.hypot(b.pose.position.x - a.pose.position.x,
                            b.pose.position.y - a.pose.position.y)
                 for a, b in zip(plan.poses, plan.poses[1:])]
        self.assertLess(max(steps), 0.06)
        self.assertEqual(len(make_plan(start, goal_at(*ENCLOSED).target_pose, 0.0).plan.poses), 0)

    def test_6_simple_goal_topic_drives_there(self):
        pub = rospy.Publisher(NS + '/move_base_simple/goal', PoseStamped, queue_size=1)
        wait_for(lambda: pub.get_num_connections() > 0, 'move_base on move_base_simple/goal')
        pub.publish(goal_at(5.0, 2.0, frame='/map').target_pose)  # tf1-style leading slash
        wait_for(lambda: math.hypot(self.position()[0] - 5.0, self.position()[1] - 2.0) < 0.12
                 and self.speed() < 0.01, 'the leader at (5, 2)')

    def test_8_blocked_by_the_other_robot_recovers_then_aborts(self):
        # The follower stands at (4, 1), its front face at x = 4.077: a goal 0.12 m in front of
        # it is not in an obstacle, but the leader's footprint (0.077 m ahead of its centre,
        # plus footprint_padding) cannot get there: it stops short, clears, rotates, gives up.
        contacts = len(self.contacts)
        state, text = self.run_goal(goal_at(4.2, 1.0), limit=150.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn('even after the recovery behaviours', text)
        self.assertEqual(self.contacts[contacts:], [])  # it never drove into the follower

    def test_7_costmap_for_rviz(self):
        grid = self.costmaps[-1]
        self.assertEqual((grid.info.width, grid.info.height), (500, 500))
        self.assertEqual(grid.header.frame_id, 'map')
        self.assertIn(100, grid.data)
        self.assertTrue(any(0 < v < 99 for v in grid.data))  # the inflation gradient

    def test_9_costmap_updates_give_the_costmap(self):
        # After test 8 the leader stands before the follower, whose cells its laser marks:
        # clearing the costmap, then the next scans, change them.
        base = self.costmaps[0]
        count, local_count = len(self.updates), len(self.local_updates)
        rospy.ServiceProxy(NS + '/move_base/clear_costmaps', Empty)()
        # the first update may show the costmap cleared, as static as the first costmap:
        # the next one has the laser's marks again
        wait_for(lambda: len(self.updates) > count + 1,
                 'two updates after clear_costmaps (cleared, then marked again)')
        # The robot stands still: its window stays put and gets updates too.
        wait_for(lambda: len(self.local_updates) > local_count, 'an update of the local window')
        window, update = self.local_costmaps[-1].info, self.local_updates[-1]
        self.assertEqual((window.width, window.height), (60, 60))  # 3 m at 0.05 m
        self.assertLessEqual(update.x + update.width, window.width)
        self.assertLessEqual(update.y + update.height, window.height)
        self.assertEqual(len(update.data), update.width * update.height)
        # A new subscriber gets the whole costmap as it is now (rospy shares one connection
        # among the subscribers of a topic: the first one leaves).
        self.costmap_sub.unregister()
        now = []
        sub = rospy.Subscriber(NS + '/move_base/global_costmap/costmap', OccupancyGrid,
                               now.append)
        wait_for(lambda: now, 'the costmap for a new subscriber')
        sub.unregister()
        grid = now[0]
        self.assertEqual((grid.info.width, grid.info.height), (base.info.width, base.info.height))
        wait_for(lambda: self.updates[-1].header.stamp >= grid.header.stamp,
                 'the updates up to the new subscriber\'s costmap')
        # The updates after the first costmap, applied to it, give the costmap of now.
        data, width = list(base.data), base.info.width
        applied = 0
        for update in self.updates:
            if not base.header.stamp < update.header.stamp <= grid.header.stamp:
                continue
            self.assertLessEqual(update.x + update.width, width)
            self.assertLessEqual(update.y + update.height, base.info.height)
            self.assertEqual(len(update.data), update.width * update.height)
            for row in range(update.height):
                start = (update.y + row) * width + update.x
                data[start:start + update.width] = \
                    update.data[row * update.width:(row + 1) * update.width]
            applied += 1
        # (the costmap of now may equal the first one: the laser marks again what
        # clear_costmaps cleared; each update's cells are still written at its offset)
        self.assertGreater(applied, 0)
        self.assertEqual(data, list(grid.data))


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'nav_move_base', MoveBaseTest)
