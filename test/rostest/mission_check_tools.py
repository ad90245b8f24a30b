#!/usr/bin/python3
"""Checks spawn_marker_on_robot, room_service, fiducial_broadcaster and teleop_key (in a
pseudo-terminal) on a running world."""
import functools
import math
import os
import pty
import subprocess
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist

from leader_follower.marker_layout import course_layout
from leader_follower.msg import FiducialTransform, FiducialTransformArray, WorldState
from leader_follower.srv import RecordRoom
from leader_follower.transforms import rotation_matrix
from leader_follower.waypoints import load_waypoints

import wall_wait

WAIT = 30.0  # s, wall


wait_for = functools.partial(wall_wait.wait_for, limit=WAIT, period=0.05)


class MissionTools(unittest.TestCase):
    def test_marker_plates_attached_as_the_layout(self):
        plates = {}

        def on_state(msg):
            plates.update({p.name: p for p in msg.plates})
        rospy.Subscriber('/world/state', WorldState, on_state)
        layout = course_layout()
        wait_for(lambda: len(plates) == len(layout.faces), 'the plates in /world/state')
        for face in layout.faces:
            plate, yaw = plates[face.name], face.yaw
            self.assertEqual(plate.parent_frame, 'leader_tf/base_footprint')
            self.assertEqual((plate.dictionary, plate.marker_id),
                             (layout.dictionary, layout.marker_id))
            self.assertAlmostEqual(plate.size, layout.size)
            self.assertAlmostEqual(plate.border, layout.border)
            p, o = plate.offset.position, plate.offset.orientation
            np.testing.assert_allclose((p.x, p.y, p.z), face.translation, atol=1e-9)
            axes = rotation_matrix((o.x, o.y, o.z, o.w))
            np.testing.assert_allclose(axes[:, 2], (math.cos(yaw), math.sin(yaw), 0), atol=1e-9)
            np.testing.assert_allclose(axes[:, 1], (0, 0, 1), atol=1e-9)

    def test_a_second_spawner_keeps_the_plates_attached(self):
        """What a respawned spawner does: no duplicate, no detach."""
        names = sorted(face.name for face in course_layout().faces)
        states = []
        rospy.Subscriber('/world/state', WorldState, states.append)
        wait_for(lambda: states and len(states[-1].plates) == len(names),
                 'the plates in /world/state')
        result = subprocess.run(
            ['rosrun', 'leader_follower', 'spawn_marker_on_robot', '__name:=spawn_again',
             '_stay_up:=false'], capture_output=True, text=True, timeout=60)
        output = result.stdout + result.stderr
        self.assertEqual(result.returncode, 0, output)
        for name in names:
            self.assertIn('%s is attached to leader_tf/base_footprint already' % name, output)
        count = len(states)
        wait_for(lambda: len(states) > count, 'a /world/state after the second spawner')
        self.assertEqual(sorted(p.name for p in states[-1].plates), names)

    def test_spawner_says_when_the_service_is_missing(self):
        result = subprocess.run(
            ['rosrun', 'leader_follower', 'spawn_marker_on_robot', '__name:=spawn_missing',
             '_service:=/world/no_such_service', '_service_timeout:=1.0'],
            capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 1)
        output = result.stdout + result.stderr
        self.assertIn('the service /world/no_such_service did not appear within 1 s', output)
        self.assertNotIn('Traceback', output)

    def test_bad_parameters_end_nodes_with_a_message_not_a_traceback(self):
        fixture = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                               'fixtures', 'waypoints', 'bad_quaternion.yaml')
        cases = [
            (['leader', '__name:=bad_leader', '_waypoint_file:=' + fixture],
             'bad_quaternion.yaml: room kitchen: orientation (0.0, 0.0, 0.0, 0.0) is a zero'),
            (['leader', '__name:=no_file_leader'], 'the parameter ~waypoint_file is required'),
            (['follower', '__name:=bad_follower', '_search_speed:=3.0'],
             '~search_speed = 3.0 must be in (0, 1.82]'),
            (['room_service', '__name:=bad_rooms'], 'the parameter ~waypoint_file is required'),
        ]
        for arguments, message in cases:
            result = subprocess.run(['rosrun', 'leader_follower'] + arguments,
                                    capture_output=True, text=True, timeout=60)
            output = result.stdout + result.stderr
            self.assertEqual(result.returncode, 1, output)
            self.assertIn(message, output)
            self.assertNotIn('Traceback', output)

    def test_room_service_records_rooms_in_order(self):
        path = rospy.get_param('~rooms')
        if os.path.exists(path):
            os.remove(path)
        rospy.wait_for_service('/room_service', WAIT)
        record = rospy.ServiceProxy('/room_service', RecordRoom)
        for name in ('kitchen', 'bedroom', 'kitchen'):
            answer = record(name)
            self.assertTrue(answer.success, answer.message)
        rooms = load_waypoints(path)
        self.assertEqual([r.name for r in rooms], ['kitchen', 'bedroom'])
        self.assertAlmostEqual(rooms[0].position[0], 2.0, delta=0.05)  # leader's start
        self.assertAlmostEqual(rooms[0].position[1], 1.0, delta=0.05)
        for bad, message in (('end', 'reserved'), ('living room', 'not allowed')):
            answer = record(bad)
            self.assertFalse(answer.success)
            self.assertIn(message, answer.message)
        self.assertEqual(len(load_waypoints(path)), 2)

    def test_teleop_key_in_a_terminal_drives_and_stops(self):
        twists = []
        rospy.Subscriber('/leader/cmd_vel', Twist, twists.append)
        master, slave = pty.openpty()
        process = subprocess.Popen(['rosrun', 'leader_follower', 'teleop_key'], stdin=slave,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        os.close(slave)
        try:
            wait_for(lambda: twists, 'teleop_key publishing')
            os.write(master, b'www')
            wait_for(lambda: abs(twists[-1].linear.x - 0.03) < 1e-6, 'linear 0.03 m/s')
            os.write(master, b'a')
            wait_for(lambda: abs(twists[-1].angular.z - 0.1) < 1e-6, 'angular 0.1 rad/s')
            os.write(master, b'q')
            self.assertEqual(process.wait(timeout=WAIT), 0)
        finally:
            if process.poll() is None:
                process.kill()
            os.close(master)
        self.assertEqual((twists[-1].linear.x, twists[-1].angular.z), (0.0, 0.0))
        self.assertNotIn(b'Traceback', process.stdout.read())

    def test_broadcaster_keeps_the_image_stamp(self):
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        publisher = rospy.Publisher('/fiducial_transforms', FiducialTransformArray,
                                    queue_size=1, latch=True)
        wait_for(lambda: rospy.get_time() > 1.0, 'sim time')
        stamp = rospy.Time.from_sec(rospy.get_time() - 0.5)
        msg = FiducialTransformArray()
        msg.header.stamp, msg.header.frame_id = stamp, 'follower_tf/camera_rgb_optical_frame'
        seen = FiducialTransform(fiducial_id=0)
        seen.transform.translation.z = 1.5
        seen.transform.rotation.w = 1.0
        msg.transforms.append(seen)
        publisher.publish(msg)

        def stamped():
            try:
                return buffer.lookup_transform('follower_tf/camera_rgb_optical_frame',
                                               'fiducial_marker', rospy.Time(0))
            except tf2_ros.TransformException:
                return None
        t = wait_for(stamped, 'tf fiducial_marker')
        self.assertEqual(t.header.stamp, stamp)
        self.assertAlmostEqual(t.transform.translation.z, 1.5)


if __name__ == '__main__':
    rospy.init_node('mission_check_tools')
    rostest.rosrun('leader_follower', 'mission_check_tools', MissionTools)
