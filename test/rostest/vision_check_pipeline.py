#!/usr/bin/python3
"""Checks the camera + aruco_detect graph through its ROS interfaces, with code written for
upstream (fiducial_msgs): images and camera_info arrive on sim time at the configured rate,
detections arrive with the image's stamp and frame, and their pose matches the stand-in's."""
import math
import os
import threading
import time
import unittest

import rospy
import yaml
import rostest
from fiducial_msgs.msg import FiducialArray, FiducialTransformArray
from leader_follower._core import waffle
from sensor_msgs.msg import CameraInfo, Image

WAIT = 60.0  # s wall: upper limit for each condition


class TestVisionPipeline(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('vision_check_pipeline')
        cls.lock = threading.Lock()
        cls.images, cls.infos, cls.transforms, cls.vertices, cls.drawn = [], [], [], [], []
        cls.expect_drawn = rospy.get_param('~expect_fiducial_images', False)
        rospy.Subscriber('/follower/camera/rgb/image_raw', Image, cls.keep(cls.images))
        rospy.Subscriber('/follower/camera/rgb/camera_info', CameraInfo, cls.keep(cls.infos))
        rospy.Subscriber('/fiducial_transforms', FiducialTransformArray, cls.keep(cls.transforms))
        rospy.Subscriber('/fiducial_vertices', FiducialArray, cls.keep(cls.vertices))
        rospy.Subscriber('/fiducial_images', Image, cls.keep(cls.drawn))

    @classmethod
    def keep(cls, store):
        def callback(msg):
            with cls.lock:
                store.append(msg)
        return callback

    def wait_for(self, condition, what):
        deadline = time.monotonic() + WAIT
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return
            time.sleep(0.05)
        self.fail('timed out waiting for ' + what)

    def test_images_and_camera_info(self):
        self.wait_for(lambda: len(self.images) >= 20 and len(self.infos) >= 20, '20 images')
        with self.lock:
            image, info = self.images[-1], self.infos[-1]
            stamps = [m.header.stamp.to_sec() for m in self.images[-15:]]
        self.assertEqual((image.width, image.height, image.encoding), (640, 480, 'rgb8'))
        self.assertEqual(image.header.frame_id, 'follower_tf/camera_rgb_optical_frame')
        fx = 320.0 / math.tan(waffle.camera_hfov / 2)
        self.assertAlmostEqual(info.K[0], fx, places=6)
        self.assertAlmostEqual(info.K[4], fx, places=6)
        self.assertEqual((info.width, info.height), (640, 480))
        self.assertEqual(list(info.P[:3]), list(info.K[:3]))
        self.assertEqual(info.distortion_model, 'plumb_bob')
        with open(os.path.join(os.path.dirname(__file__), '..', '..', 'config',
                               'camera.yaml')) as f:
            self.assertEqual(list(info.D), yaml.safe_load(f)['distortion'])
        # The camera's own clock: 1/30 s with 2 ms jitter; a dropped frame (1 %) doubles one.
        periods = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertAlmostEqual(sum(periods) / len(periods), 1.0 / 30.0, delta=0.006)
        self.assertTrue(all(0.02 <= p <= 0.105 for p in periods), periods)

    def test_detections_carry_the_image_stamp_and_pose(self):
        self.wait_for(lambda: sum(1 for m in self.transforms if m.transforms) >= 20,
                      '20 detections')
        with self.lock:
            found = [m for m in self.transforms if m.transforms][-10:]
        stamps = {m.header.stamp for m in found}
        # A large image may reach this subscriber after the detection made from it.
        self.wait_for(lambda: stamps <= {m.header.stamp for m in self.images}
                      and stamps <= {m.header.stamp for m in self.vertices},
                      'the images and vertices of the last 10 detections')
        for msg in found:
            self.assertEqual(msg.header.frame_id, 'follower_tf/camera_rgb_optical_frame')
            self.assertEqual(len(msg.transforms), 1)
            t = msg.transforms[0]
            self.assertEqual(t.fiducial_id, 0)
            # The stand-in keeps the face 1.2 m ahead of the camera, 0.183 m above it.
            self.assertAlmostEqual(t.transform.translation.z, 1.2, delta=0.03)
            self.assertAlmostEqual(t.transform.translation.y, -0.183, delta=0.02)
            self.assertAlmostEqual(t.transform.translation.x, 0.0, delta=0.02)
            self.assertGreater(t.fiducial_area, 1000.0)
            # px^2; the R200 effects' noise and blur give about 1.3 here, clean images < 0.1
            self.assertLess(t.image_error, 3.0)

    def test_fiducial_images_only_when_asked(self):
        self.wait_for(lambda: sum(1 for m in self.transforms if m.transforms) >= 10,
                      '10 detections')
        with self.lock:
            drawn = list(self.drawn)
            image_stamps = {m.header.stamp for m in self.images}
        if not self.expect_drawn:
            self.assertEqual(drawn, [])
            return
        self.assertGreater(len(drawn), 0)
        self.assertEqual(drawn[-1].encoding, 'bgr8')
        self.assertIn(drawn[-1].header.stamp, image_stamps)


if __name__ == '__main__':
    rostest.rosrun('leader_follower', 'vision_check_pipeline', TestVisionPipeline)
