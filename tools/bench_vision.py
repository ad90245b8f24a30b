#!/usr/bin/python3
"""Benchmark of the camera renderer and the ArUco detector (one core, no ROS master).

Renders the small house from the follower driving a loop behind the leader, then runs the
detector on those frames. Prints frames per second, detector milliseconds (median, P95),
the machine, the commit and the command. Clean frames at 640x480 and 1280x960, then 640x480
with the R200 effects and distortion of config/camera.yaml, the follower driving at
0.2 m/s and turning as the loop does (up to 0.6 rad/s).

    /usr/bin/python3 tools/bench_vision.py [--frames N] [--world config/worlds/small_house.yaml]

With --ros SECONDS it instead listens to a running camera + aruco_detect graph (for example
test/rostest/vision_pipeline.test's nodes) and prints the latency from each image to the
/fiducial_transforms carrying its stamp: wall milliseconds between the two arrivals, and the
sim-time age of the detection (/clock minus its stamp) when it arrives.
"""
import argparse
import math
import os
import platform
import statistics
import sys
import time

import numpy as np
import yaml

from leader_follower import _vision
from leader_follower.marker_layout import course_layout
from leader_follower.machine_info import commit, cpu_model
from leader_follower.transforms import planar_matrix

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def scenes(count, start, gap):
    """The leader ahead of the follower on a slow S-curve through the house; with each view
    the camera's own velocity (linear, angular in its optical frame) for a follower driving
    at 0.2 m/s and turning as the curve does over 30 frames/s."""
    mount = _vision.waffle_camera_mount()
    for i in range(count):
        a = 0.6 * math.sin(2 * math.pi * i / count)
        turn = 0.6 * 2 * math.pi / count * math.cos(2 * math.pi * i / count) * 30.0
        fx, fy = start[0] + 0.3 * math.sin(2 * math.pi * i / count), start[1]
        follower = planar_matrix(fx, fy, a)
        leader = planar_matrix(fx + gap * math.cos(a), fy + gap * math.sin(a),
                               a + 0.2 * math.sin(i))
        camera_in_map = follower @ mount
        motion = _vision.camera_motion(camera_in_map, follower[:3, 3],
                                       np.array([0.2 * math.cos(a), 0.2 * math.sin(a), 0.0]),
                                       np.array([0.0, 0.0, turn]))
        yield [('follower', follower), ('leader', leader)], camera_in_map, motion


def r200(renderer, camera):
    """The effects and distortion of config/camera.yaml on renderer and camera."""
    with open(os.path.join(ROOT, 'config', 'camera.yaml')) as f:
        c = yaml.safe_load(f)
    camera.distortion = c['distortion']
    keys = ['read_noise_sd', 'shot_noise_gain', 'blur_sigma', 'exposure_time', 'vignetting',
            'brightness', 'auto_exposure', 'exposure_target', 'exposure_speed',
            'exposure_min_gain', 'exposure_max_gain']
    renderer.set_effects(offset=c['brightness_offset'], **{k: c[k] for k in keys})


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q / 100.0 * (len(ordered) - 1))))]


def bench_render(renderer, plates, size, frames, start, gap, effects=False):
    """Frames per second of render() (its result discarded, as a publisher would hand it on),
    and up to 300 of the frames kept for the detector."""
    camera = _vision.PinholeCamera.from_hfov(size[0], size[1])
    if effects:
        r200(renderer, camera)
    poses = list(scenes(frames, start, gap))

    def render(robots, pose, motion):
        linear, angular = motion if effects else (np.zeros(3), np.zeros(3))
        return renderer.render(robots, plates, pose, camera, 'follower', linear=np.asarray(linear),
                               angular=np.asarray(angular))

    render(*poses[0])  # the distortion maps are made once, on the first frame
    began, cpu_began = time.perf_counter(), time.thread_time()
    for robots, camera_in_map, motion in poses:
        render(robots, camera_in_map, motion)
    elapsed, cpu = time.perf_counter() - began, time.thread_time() - cpu_began
    keep = poses[::max(1, len(poses) // 300)]
    images = [render(*view) for view in keep]
    return frames / elapsed, frames / cpu, images, camera


def bench_detect(images, camera, track_regions):
    detector = _vision.Detector(track_regions=track_regions)  # the course marker's
    times, cpu_times, seen = [], [], 0
    for i, image in enumerate(images):
        began, cpu_began = time.perf_counter(), time.thread_time()
        found = detector.detect(image, camera, 0.033 * i)
        times.append(1000.0 * (time.perf_counter() - began))
        cpu_times.append(1000.0 * (time.thread_time() - cpu_began))
        seen += bool(found)
    return (statistics.median(times), percentile(times, 95), statistics.median(cpu_times),
            percentile(cpu_times, 95), seen)


def bench_latency(seconds, image_topic):
    import rospy
    from fiducial_msgs.msg import FiducialTransformArray
    from sensor_msgs.msg import Image

    rospy.init_node('bench_vision', anonymous=True)
    arrivals, wall_ms, sim_ms = {}, [], []

    def on_image(msg):
        arrivals[msg.header.stamp] = time.perf_counter()

    def on_transforms(msg):
        began = arrivals.pop(msg.header.stamp, None)
        if began is not None:
            wall_ms.append(1000.0 * (time.perf_counter() - began))
            sim_ms.append(1000.0 * (rospy.Time.now() - msg.header.stamp).to_sec())

    rospy.Subscriber(image_topic, Image, on_image, queue_size=5, tcp_nodelay=True)
    rospy.Subscriber('/fiducial_transforms', FiducialTransformArray, on_transforms,
                     queue_size=5, tcp_nodelay=True)
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.1)
    if not wall_ms:
        print('no /fiducial_transforms matched an image on %s' % image_topic)
        return
    print('latency image -> /fiducial_transforms over %d frames: wall median %.2f ms, P95 %.2f '
          'ms; sim-time age median %.1f ms, P95 %.1f ms' % (
              len(wall_ms), statistics.median(wall_ms), percentile(wall_ms, 95),
              statistics.median(sim_ms), percentile(sim_ms, 95)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--frames', type=int, default=600)
    parser.add_argument('--world', default=os.path.join(ROOT, 'config', 'worlds',
                                                        'small_house.yaml'))
    parser.add_argument('--start', type=float, nargs=2, default=(4.0, 1.0),
                        help='follower start (m, map frame)')
    parser.add_argument('--gap', type=float, default=1.0, help='leader ahead of follower (m)')
    parser.add_argument('--ros', type=float, default=0.0, metavar='SECONDS',
                        help='measure latency in a running ROS graph for this long instead')
    parser.add_argument('--image-topic', default='/follower/camera/rgb/image_raw')
    args = parser.parse_args()
    if args.ros > 0:
        print('command: /usr/bin/python3 ' + ' '.join(sys.argv))
        bench_latency(args.ros, args.image_topic)
        return
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    renderer = _vision.Renderer.from_world_file(args.world)
    plates = [_vision.MarkerPlate('leader', _vision.upright_plate_offset(face.x, face.y, face.z,
                                                                         face.yaw))
              for face in course_layout().faces]
    print('command: /usr/bin/python3 ' + ' '.join(sys.argv))
    print('machine: %s, %s, %d cores online (pinned to one), load average %.1f, Python %s; '
          'commit %s' % (platform.node(), cpu_model(), os.cpu_count(), os.getloadavg()[0],
                         platform.python_version(), commit(ROOT)))
    for size, effects in (((640, 480), False), ((1280, 960), False), ((640, 480), True)):
        if effects:
            renderer = _vision.Renderer.from_world_file(args.world)
        fps, cpu_fps, images, camera = bench_render(renderer, plates, size, args.frames,
                                                    args.start, args.gap, effects)
        what = '%dx%d%s' % (size[0], size[1], ', R200 effects' if effects else '')
        print('render %s: %.0f frames/s of CPU time (%.0f frames/s wall), %d frames' % (
            what, cpu_fps, fps, args.frames))
        for track in (True, False):
            median, p95, cpu_median, cpu_p95, seen = bench_detect(images, camera, track)
            print('  detect %s, %s: CPU median %.2f ms, P95 %.2f ms (wall %.2f / %.2f ms); '
                  'marker found in %d/%d' % (
                      what, 'region tracking' if track else 'full frame',
                      cpu_median, cpu_p95, median, p95, seen, len(images)))


if __name__ == '__main__':
    main()
