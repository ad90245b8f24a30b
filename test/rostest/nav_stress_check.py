#!/usr/bin/python3
"""rostest: the navigation stress cases of test/fixtures/nav_stress/scenarios.yaml. Asserts
0 contacts (/world/contacts, the simulator's ground truth), every reachable goal reached,
the goal behind the other robot aborted after recovery, and velocity requests that would
collide scaled down or refused. Prints, per goal, the time to the goal against a straight
drive at max_vel_x along the first plan."""
import math
import unittest

import actionlib
import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Pose2D, Twist
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.msg import Odometry, Path

from leader_follower._core import waffle
from leader_follower.msg import ContactEvent
from leader_follower.srv import SetRobotPose

from move_base_goal import goal_facing
from wall_wait import WALL_LIMIT, wait_for

ROBOTS = ('leader', 'follower')
GOAL_LIMIT = 150.0  # s of sim time a goal may take
FRONT = waffle.front_x  # m, the footprint's front edge ahead of the centre
STATES = {GoalStatus.SUCCEEDED: 'succeeded', GoalStatus.ABORTED: 'aborted',
          GoalStatus.PREEMPTED: 'preempted'}


def path_length(path):
    points = [(p.pose.position.x, p.pose.position.y) for p in path.poses]
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


class NavStressTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('nav_stress_check')
        with open(rospy.get_param('~scenarios'), encoding='utf-8') as f:
            cls.spec = yaml.safe_load(f)
        cls.contacts = []
        cls.truth = {}
        cls.plans = {robot: [] for robot in ROBOTS}
        cls.clients = {}
        rospy.Subscriber('/world/contacts', ContactEvent, cls.contacts.append)
        for robot in ROBOTS:
            rospy.Subscriber(f'/{robot}/ground_truth', Odometry, cls.on_truth, robot)
            rospy.Subscriber(f'/{robot}/move_base/NavfnROS/plan', Path, cls.plans[robot].append)
            client = actionlib.SimpleActionClient(f'/{robot}/move_base', MoveBaseAction)
            wait_for(lambda c=client: c.wait_for_server(rospy.Duration(0.1)),
                     robot + "'s move_base")
            cls.clients[robot] = client
        cls.requests = {robot: rospy.Publisher(f'/{robot}/cmd_vel_request', Twist, queue_size=1)
                        for robot in ROBOTS}
        wait_for(lambda: len(cls.truth) == len(ROBOTS), 'ground truth')
        rospy.wait_for_service('/world/set_robot_pose', WALL_LIMIT)
        cls.set_pose = rospy.ServiceProxy('/world/set_robot_pose', SetRobotPose)
        cls.max_vel_x = {robot: rospy.get_param(f'/{robot}/move_base/DWAPlannerROS/max_vel_x')
                         for robot in ROBOTS}
        cls.results = []

    @classmethod
    def on_truth(cls, msg, robot):
        cls.truth[robot] = msg

    def pose(self, robot):
        p = self.truth[robot].pose.pose
        return p.position.x, p.position.y, 2.0 * math.atan2(p.orientation.z, p.orientation.w)

    def place(self, case):
        # Everyone to the parking bay first, so that no placement overlaps another robot.
        order = [r for r in ROBOTS if r not in case['place']] + list(case['place'])
        poses = {**self.spec['parking'], **case['place']}
        for robot in order:
            x, y, yaw = poses[robot]
            answer = self.set_pose(robot, Pose2D(x, y, yaw))
            self.assertTrue(answer.success, f"{case['name']}: placing {robot}: {answer.message}")
        # Two scans (5 Hz) at the new poses, so that the laser layers have seen the bay.
        start = rospy.get_time()
        wait_for(lambda: rospy.get_time() - start > 1.0, 'sim time to pass')

    def run_goal(self, case):
        robot = case['robot']
        x, y, yaw = case['goal']
        goal = goal_facing(x, y, yaw)
        plans_before = len(self.plans[robot])
        start = rospy.get_time()
        self.clients[robot].send_goal(goal)
        wait_for(lambda: self.clients[robot].get_state() not in (GoalStatus.PENDING,
                                                                 GoalStatus.ACTIVE)
                 or rospy.get_time() - start > GOAL_LIMIT, case['name'] + "'s result",
                 limit=GOAL_LIMIT * 2.0)
        elapsed = rospy.get_time() - start
        state = STATES.get(self.clients[robot].get_state(), 'still active')
        if state == 'still active':
            self.clients[robot].cancel_goal()
        text = self.clients[robot].get_goal_status_text()
        plans = self.plans[robot][plans_before:]
        length = path_length(plans[0]) if plans else 0.0
        straight = length / self.max_vel_x[robot]
        ratio = elapsed / straight if state == 'succeeded' and length > 0.3 else float('nan')
        self.results.append((case['name'], robot, state, elapsed, length, ratio))
        print('nav_stress %s: %s after %.1f s, plan %.2f m, time / straight drive at %.2f m/s '
              '%.2f (%s)' % (case['name'], state, elapsed, length, self.max_vel_x[robot], ratio,
                             text), flush=True)
        self.assertEqual(state, case['expect'], f"{case['name']}: {text}")
        if state == 'succeeded':
            px, py, _ = self.pose(robot)
            self.assertLess(math.hypot(px - x, py - y), 0.15, case['name'])

    def run_requests(self, case):
        robot = case['robot']
        v, w = case['requests']
        x0, y0, yaw0 = self.pose(robot)
        start = rospy.get_time()
        rate = rospy.Rate(10.0)
        while rospy.get_time() - start < case['duration'] and not rospy.is_shutdown():
            twist = Twist()
            twist.linear.x, twist.angular.z = v, w
            self.requests[robot].publish(twist)
            rate.sleep()
        x, y, yaw = self.pose(robot)
        print('nav_stress %s: moved %.3f m, turned %.2f rad' % (
            case['name'], math.hypot(x - x0, y - y0),
            abs(math.remainder(yaw - yaw0, 2 * math.pi))), flush=True)
        self.results.append((case['name'], robot, 'requests', case['duration'], 0.0,
                             float('nan')))

    def test_stress_cases(self):
        for case in self.spec['cases']:
            contacts_before = len(self.contacts)
            self.place(case)
            if 'goal' in case:
                self.run_goal(case)
            else:
                self.run_requests(case)
            new = [(c.body_a, c.body_b, round(c.point.x, 2), round(c.point.y, 2))
                   for c in self.contacts[contacts_before:]]
            self.assertEqual(new, [], case['name'] + ': contacts')
        for row in self.results:
            print('nav_stress %-34s %-8s %-10s %6.1f s  plan %5.2f m  ratio %.2f' % row)
        self.assertEqual(self.contacts, [])


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'nav_stress', NavStressTest)
