"""The synthetic run's events (synthetic.events()) as the messages of the real graph."""
import math

import genpy
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image

from leader_follower.msg import ContactEvent, FiducialTransform, FiducialTransformArray, \
    FollowerMode, MissionState

CAMERA_TOPIC = '/follower/camera/rgb/image_raw_throttle'


def clock(t):
    return Clock(clock=genpy.Time.from_sec(t))


def _odometry(stamp, robot, x, y, yaw):
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = stamp, 'map'
    msg.child_frame_id = f'{robot}_tf/base_footprint'
    msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
    msg.pose.pose.orientation.z = math.sin(yaw / 2.0)
    msg.pose.pose.orientation.w = math.cos(yaw / 2.0)
    return msg


def _fiducials(stamp, detected, seq):
    msg = FiducialTransformArray()
    msg.header.stamp, msg.header.frame_id = stamp, 'follower_tf/camera_rgb_optical_frame'
    msg.image_seq = seq
    if detected:
        seen = FiducialTransform(fiducial_id=0, fiducial_area=900.0)
        seen.transform.translation.z = 1.0
        seen.transform.rotation.w = 1.0
        msg.transforms.append(seen)
    return msg


def _image(stamp, detected, width=64, height=48):
    shade = 200 if detected else 60
    msg = Image(height=height, width=width, encoding='rgb8', step=3 * width)
    msg.header.stamp, msg.header.frame_id = stamp, 'follower_tf/camera_rgb_optical_frame'
    msg.data = bytes([shade, 120, 255 - shade]) * (width * height)
    return msg


def to_messages(event, seq=0, images=False):
    """Returns [(topic, message)] for one (t, kind, payload) event."""
    t, kind, payload = event
    stamp = genpy.Time.from_sec(t)
    if kind == 'pose':
        return [(f'/{payload[0]}/ground_truth', _odometry(stamp, *payload))]
    if kind == 'camera':
        out = [('/fiducial_transforms', _fiducials(stamp, payload, seq))]
        if images:
            out.append((CAMERA_TOPIC, _image(stamp, payload)))
        return out
    if kind == 'mission':
        room, index, count, ended, x, y = payload
        msg = MissionState(room=room, ended=ended, room_index=index, room_count=count)
        msg.header.stamp, msg.header.frame_id = stamp, 'map'
        msg.goal.position.x, msg.goal.position.y = x, y
        msg.goal.orientation.w = 1.0
        return [('/leader/mission_state', msg)]
    if kind == 'mode':
        msg = FollowerMode(mode=payload[0], reason=payload[1])
        msg.header.stamp = stamp
        return [('/follower/mode', msg)]
    if kind == 'contact':
        msg = ContactEvent(body_a=payload[0], body_b=payload[1])
        msg.header.stamp, msg.header.frame_id = stamp, 'map'
        msg.point.x, msg.point.y = payload[2], payload[3]
        return [('/world/contacts', msg)]
    raise ValueError(f'unknown synthetic event kind {kind!r}')
