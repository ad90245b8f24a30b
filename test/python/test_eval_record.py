import os

import roslaunch.config
import yaml

from leader_follower.evaluation.bag_reader import CAMERA_TOPIC
from leader_follower.evaluation.synthetic_msgs import CAMERA_TOPIC as SYNTHETIC_CAMERA

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _recorded_topics(*args):
    config = roslaunch.config.load_config_default(
        [(os.path.join(ROOT, 'launch', 'record.launch'), list(args))], None, verbose=False)
    nodes = {node.name: node for node in config.nodes}
    words = nodes['recorder'].args.split()
    assert words[:3] == ['--lz4', '-O', 'leader_follower.bag']
    return set(words[3:]), nodes


def _rviz_topics():
    with open(os.path.join(ROOT, 'config', 'mission.rviz')) as stream:
        rviz = yaml.safe_load(stream)
    displays = rviz['Visualization Manager']['Displays']
    assert rviz['Visualization Manager']['Global Options']['Fixed Frame'] == 'map'
    return {display.get('Topic') or display.get('Image Topic') or display.get('Marker Topic')
            for display in displays} - {None}, {display['Class'] for display in displays}


def test_record_list_covers_what_rviz_and_the_export_read():
    recorded, nodes = _recorded_topics()
    rviz, classes = _rviz_topics()
    assert rviz <= recorded, rviz - recorded
    assert {'rviz/Map', 'rviz/LaserScan', 'rviz/Path', 'rviz/TF', 'rviz/Image',
            'rviz/MarkerArray', 'rviz/Odometry'} <= classes
    needed = {'/tf', '/tf_static', '/map', '/leader/scan', '/follower/scan',
              '/leader/move_base/NavfnROS/plan', '/follower/move_base/global_costmap/costmap',
              '/follower/move_base/global_costmap/costmap_updates',
              '/fiducial_transforms', '/follower/mode', '/leader/mission_state',
              '/leader/ground_truth', '/follower/ground_truth', '/world/contacts',
              '/evaluation/markers', CAMERA_TOPIC}
    assert needed <= recorded, needed - recorded
    assert '/clock' not in recorded
    assert CAMERA_TOPIC == SYNTHETIC_CAMERA
    throttle = nodes['camera_throttle']
    assert throttle.package == 'topic_tools' and throttle.type == 'throttle'
    assert throttle.args.split()[1:] == ['/follower/camera/rgb/image_raw', '2.0', CAMERA_TOPIC]


def test_record_arguments_rename_robots_and_rate():
    recorded, nodes = _recorded_topics('follower:=chaser', 'camera_rate:=5')
    assert '/chaser/mode' in recorded and '/chaser/camera/rgb/image_raw_throttle' in recorded
    assert '/follower/mode' not in recorded
    assert nodes['camera_throttle'].args.split()[2] == '5'
