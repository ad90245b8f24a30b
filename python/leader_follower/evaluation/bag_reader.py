"""Reads a run's bag (launch/record.launch) into a RunLog, the map and camera frames."""
import collections
import json
import math

import numpy as np
import rosbag

from leader_follower.evaluation.runlog import RunLog

Grid = collections.namedtuple('Grid', 'data resolution origin_x origin_y')

CAMERA_TOPIC = '/follower/camera/rgb/image_raw_throttle'


class BagError(ValueError):
    """The bag cannot be read or lacks what the export needs; the text says which."""


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def _stamp(msg, bag_time):
    header = getattr(msg, 'header', None)
    if header is not None and header.stamp.to_sec() > 0.0:
        return header.stamp.to_sec()
    return bag_time.to_sec()


def open_bag(path):
    try:
        return rosbag.Bag(path)
    except (OSError, rosbag.ROSBagException) as error:
        raise BagError(f'{path}: cannot read the bag ({error})') from error


def grid_from_occupancy(msg):
    data = np.array(msg.data, dtype=np.int8).reshape(msg.info.height, msg.info.width)
    origin = msg.info.origin.position
    return Grid(data, msg.info.resolution, origin.x, origin.y)


def read_summary(path):
    """The evaluator's metrics recorded on /evaluation/summary, or None."""
    with open_bag(path) as bag:
        for _, msg, _ in bag.read_messages(topics=['/evaluation/summary']):
            try:
                return json.loads(msg.data)
            except ValueError as error:
                raise BagError(f'{path}: /evaluation/summary is not JSON ({error})') from error
    return None


def read_run(path, leader='leader', follower='follower', fiducial_id=0):
    """Returns (RunLog, Grid or None, camera frame times) from the bag at `path`."""
    topics = {f'/{leader}/ground_truth': 'leader', f'/{follower}/ground_truth': 'follower',
              f'/{follower}/mode': 'mode', f'/{leader}/mission_state': 'mission',
              '/fiducial_transforms': 'fiducials', '/world/contacts': 'contact', '/map': 'map',
              CAMERA_TOPIC: 'camera'}
    log, grid, frames = RunLog(), None, []
    with open_bag(path) as bag:
        for topic, msg, bag_time in bag.read_messages(topics=list(topics)):
            kind, t = topics[topic], _stamp(msg, bag_time)
            if kind in ('leader', 'follower'):
                p = msg.pose.pose
                log.add_pose(kind, t, p.position.x, p.position.y, _yaw(p.orientation))
            elif kind == 'mode':
                log.add_mode(t, msg.mode, msg.reason)
            elif kind == 'mission':
                g = msg.goal.position
                log.add_mission(t, msg.room, msg.room_index, msg.room_count, msg.ended, g.x, g.y)
            elif kind == 'fiducials':
                if any(f.fiducial_id == fiducial_id for f in msg.transforms):
                    log.add_detection(t)
            elif kind == 'contact':
                log.add_contact(t, msg.body_a, msg.body_b, msg.point.x, msg.point.y)
            elif kind == 'map' and grid is None:
                grid = grid_from_occupancy(msg)
            elif kind == 'camera':
                frames.append(t)
    if not log.leader or not log.follower:
        missing = [name for name, track in ((leader, log.leader), (follower, log.follower))
                   if not track]
        raise BagError(f'{path}: no ground truth of {", ".join(missing)} '
                       f'(topics /<robot>/ground_truth); was it recorded with record.launch?')
    return log, grid, frames


def image_to_rgb(msg):
    """An Image message (rgb8, bgr8, rgba8, bgra8, mono8) as an HxWx3 uint8 array."""
    channels = {'rgb8': 3, 'bgr8': 3, 'rgba8': 4, 'bgra8': 4, 'mono8': 1}
    if msg.encoding not in channels:
        raise BagError(f'camera image encoding {msg.encoding!r} is not supported '
                       f'(supported: {", ".join(channels)})')
    n = channels[msg.encoding]
    rows = np.frombuffer(msg.data, dtype=np.uint8).reshape(msg.height, msg.step)
    pixels = rows[:, :msg.width * n].reshape(msg.height, msg.width, n)
    if n == 1:
        return np.repeat(pixels, 3, axis=2)
    if msg.encoding.startswith('bgr'):
        return pixels[:, :, 2::-1]
    return pixels[:, :, :3]


def camera_frames(path, topic=CAMERA_TOPIC):
    """Yields (t, rgb array) of the recorded camera, in time order, one at a time."""
    with open_bag(path) as bag:
        for _, msg, bag_time in bag.read_messages(topics=[topic]):
            yield _stamp(msg, bag_time), image_to_rgb(msg)
