#!/usr/bin/python3
"""Feeds bad messages to the real nodes and checks that each is dropped with a warning
naming the topic and the value, and that the node still serves good input afterwards."""
import math
import threading
import time
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalID, GoalStatus
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseActionGoal, MoveBaseGoal
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import CameraInfo, Image

from leader_follower.msg import FiducialTransform, FiducialTransformArray

WAIT = 30.0  # s, wall
IMAGE = '/follower/camera/rgb/image_raw'
INFO = '/follower/camera/rgb/camera_info'
CAMERA_FRAME = 'follower_tf/camera_rgb_optical_frame'


def wait_for(condition, what, limit=WAIT, poke=None):
    """Waits (wall time) until condition() is true; poke() is called every 0.25 s."""
    deadline, poked = time.monotonic() + limit, -1.0
    while time.monotonic() < deadline and not rospy.is_shutdown():
        if poke is not None and time.monotonic() - poked >= 0.25:
            poke()
            poked = time.monotonic()
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError('timed out waiting for ' + what)


def image(width, height, encoding='rgb8', step=None, size=None):
    msg = Image(width=width, height=height, encoding=encoding)
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = CAMERA_FRAME
    msg.step = width * 3 if step is None else step
    msg.data = bytes(msg.step * height if size is None else size)
    return msg


def fiducials(translation, rotation, frame=CAMERA_FRAME):
    msg = FiducialTransformArray()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = frame
    t = FiducialTransform(fiducial_id=0)
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = translation
    r = t.transform.rotation
    r.x, r.y, r.z, r.w = rotation
    msg.transforms.append(t)
    return msg


class BadMessages(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('badinput_messages_check')
        cls.lock = threading.Lock()
        cls.warnings, cls.detections, cls.leader_twist = [], [], [None]
        rospy.Subscriber('/rosout', Log, cls.on_log, queue_size=1000)
        rospy.Subscriber('/fiducial_transforms', FiducialTransformArray, cls.on_fiducials,
                         queue_size=50)
        rospy.Subscriber('/leader/ground_truth', Odometry, cls.on_truth, queue_size=10)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        cls.images = rospy.Publisher(IMAGE, Image, queue_size=10)
        cls.infos = rospy.Publisher(INFO, CameraInfo, queue_size=10)
        cls.bad_fiducials = rospy.Publisher('/fiducial_transforms', FiducialTransformArray,
                                            queue_size=10)
        cls.cmd_vel = rospy.Publisher('/leader/cmd_vel', Twist, queue_size=100)
        cls.goals = rospy.Publisher('/leader/move_base/goal', MoveBaseActionGoal, queue_size=200)
        wait_for(lambda: cls.detection_after(rospy.Time(0)), 'a first detection of the marker',
                 limit=90.0)

    @classmethod
    def on_log(cls, msg):
        if msg.level >= Log.WARN:
            with cls.lock:
                cls.warnings.append(msg.msg)

    @classmethod
    def on_fiducials(cls, msg):
        if msg.header.frame_id == CAMERA_FRAME and any(
                t.fiducial_id == 0 and 0.3 < t.transform.translation.z < 3.0
                for t in msg.transforms):
            with cls.lock:
                cls.detections.append(msg.header.stamp)

    @classmethod
    def on_truth(cls, msg):
        cls.leader_twist[0] = msg.twist.twist

    @classmethod
    def detection_after(cls, stamp):
        with cls.lock:
            return any(s > stamp for s in cls.detections)

    def warned(self, text):
        with self.lock:
            return any(text in w for w in self.warnings)

    def expect_dropped(self, publisher, make, text):
        """Publishes make() until a warning containing text is logged."""
        wait_for(lambda: self.warned(text), 'the warning %r' % text,
                 poke=lambda: publisher.publish(make()))

    def test_1_bad_images_and_camera_info_are_dropped_and_detection_goes_on(self):
        cases = [
            (lambda: image(320, 240, encoding='fancy9'), "unknown encoding 'fancy9'"),
            (lambda: image(320, 240, step=100), 'step 100 is shorter than a row of 320 x 3'),
            (lambda: image(320, 240, step=2000, size=960 * 240),
             'data has 230400 bytes, step x height is 480000'),
            (lambda: image(0, 0), 'no pixels (0 x 0)'),
            (lambda: image(200, 100), "size 200 x 100 differs from camera_info's 320 x 240"),
            (lambda: image(4000, 3000), 'size 4000 x 3000 differs'),
        ]
        for make, text in cases:
            self.expect_dropped(self.images, make, IMAGE + ' dropped: ' + text)
        infos = [([math.nan, 0, 160, 0, 200, 120, 0, 0, 1], 'K: fx = nan is not finite'),
                 ([200, 0, 160, 0, -200, 120, 0, 0, 1], 'K: fx = 200, fy = -200 must be > 0')]
        for k, text in infos:
            def make(k=k):
                info = CameraInfo(width=320, height=240, K=k, D=[0.0] * 5)
                info.header.stamp = rospy.Time.now()
                return info
            self.expect_dropped(self.infos, make, INFO + ' dropped: ' + text)
        after = rospy.Time.now()
        wait_for(lambda: self.detection_after(after), 'a detection after the bad input')

    def test_2_bad_fiducial_transforms_are_dropped_and_tf_goes_on(self):
        cases = [
            (lambda: fiducials((math.nan, 0, 1), (0, 0, 0, 1)), 'is not finite'),
            (lambda: fiducials((0, 0, 1), (0, 0, 0, 0)), 'has zero length'),
            (lambda: fiducials((1e12, 0, 1), (0, 0, 0, 1)), 'more than ~max_distance 20 m'),
            (lambda: fiducials((0, 0, 1), (0, 0, 0, 1), frame='nowhere'),
             "frame_id 'nowhere' is neither ~camera_frame"),
        ]
        for make, text in cases:
            self.expect_dropped(self.bad_fiducials, make, text)
        after = rospy.Time.now()

        def marker_in_view():
            try:
                t = self.tf.lookup_transform(CAMERA_FRAME, 'fiducial_marker', rospy.Time(0))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException):
                return False
            return t.header.stamp > after and 0.3 < t.transform.translation.z < 3.0
        wait_for(marker_in_view, 'fiducial_marker from a good detection after the bad input')

    def test_3_cmd_vel_storm_and_non_finite_commands(self):
        twist = Twist()
        twist.angular.z = 0.4
        bad = Twist()
        bad.linear.x = math.nan
        self.expect_dropped(self.cmd_vel, lambda: bad, '/leader/cmd_vel dropped: linear.x = nan')
        sent, start = 0, time.monotonic()
        clock_before = rospy.Time.now()
        while time.monotonic() - start < 4.0:
            self.cmd_vel.publish(bad if sent % 10 == 5 else twist)
            sent += 1
            time.sleep(max(0.0, start + sent / 1000.0 - time.monotonic()))
        rate = sent / (time.monotonic() - start)
        rospy.loginfo('badinput_messages_check: %d cmd_vel in 4 s wall (%.0f Hz)', sent, rate)
        self.assertGreater(rospy.Time.now(), clock_before + rospy.Duration(1.0))
        turning = self.leader_twist[0]
        self.assertIsNotNone(turning)
        self.assertAlmostEqual(turning.angular.z, 0.4, delta=0.1)
        wait_for(lambda: abs(self.leader_twist[0].angular.z) < 0.02,
                 'the leader stopped after the storm (cmd_vel timeout)')

    def test_4_goal_storm_then_a_good_goal_succeeds(self):
        client = actionlib.SimpleActionClient('/leader/move_base', MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(WAIT)))
        start = time.monotonic()
        for i in range(300):
            goal = MoveBaseActionGoal()
            goal.header.stamp = rospy.Time.now()
            goal.goal_id = GoalID(stamp=goal.header.stamp, id='storm_%d' % i)
            target = goal.goal.target_pose
            target.header.frame_id = 'map'
            target.header.stamp = goal.header.stamp
            target.pose.position.x = 3.0 + 0.5 * (i % 3)
            target.pose.position.y = 1.0 + 0.5 * (i % 2)
            target.pose.orientation.w = 1.0
            if i % 7 == 3:
                target.pose.position.x = math.nan
            self.goals.publish(goal)
            time.sleep(max(0.0, start + (i + 1) / 100.0 - time.monotonic()))
        rospy.loginfo('badinput_messages_check: 300 goals in %.1f s wall',
                      time.monotonic() - start)
        final = MoveBaseGoal()
        final.target_pose.header.frame_id = 'map'
        final.target_pose.header.stamp = rospy.Time.now()
        final.target_pose.pose.position.x = 3.2
        final.target_pose.pose.position.y = 1.8
        final.target_pose.pose.orientation.w = 1.0
        client.send_goal(final)
        self.assertTrue(client.wait_for_result(rospy.Duration(60.0)), 'no result for the goal')
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'badinput_messages', BadMessages)
