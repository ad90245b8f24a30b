"""vision.launch with a bad world file or parameter ends at once, with one line saying why."""
import os
import socket
import subprocess

CASES = [
    # (launch arguments, the one FATAL line expected, the required node that dies)
    (['world:=/nonexistent/world.yaml'],
     "camera: parameter /follower/camera/world_file = '/nonexistent/world.yaml': "
     "cannot read the world file", "camera"),
    (['world:={bad_world}'],
     "camera: {bad_world}: appearance.wall_height = 'tall': must be a number", 'camera'),
    (['fiducial_len:=-1'],
     'aruco_detect: parameters of /follower/aruco_detect: fiducial_len must be > 0',
     'aruco_detect'),
]


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def start(tmp_path, args):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port, ROS_IP='127.0.0.1',
               ROS_HOSTNAME='127.0.0.1', ROS_LOG_DIR=str(tmp_path / str(port)),
               ROS_HOME=str(tmp_path / str(port)))
    return subprocess.Popen(['roslaunch', '-p', str(port), 'leader_follower', 'vision.launch']
                            + args, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)


def test_each_bad_input_ends_the_launch_with_one_line_naming_it(tmp_path):
    bad_world = tmp_path / 'world.yaml'
    bad_world.write_text('map: room.yaml\nappearance:\n  wall_height: tall\n')
    cases = [([a.format(bad_world=bad_world) for a in args], line.format(bad_world=bad_world),
              node) for args, line, node in CASES]
    # All at once: one start-up time, not three.
    launches = [start(tmp_path, args) for args, _, _ in cases]
    try:
        outputs = [launch.communicate(timeout=120)[0] for launch in launches]
    finally:
        for launch in launches:
            if launch.poll() is None:
                launch.kill()
    for (args, line, node), out in zip(cases, outputs):
        fatal = [text for text in out.splitlines() if '[FATAL]' in text and line in text]
        assert len(fatal) == 1, (args, out)
        assert 'REQUIRED process [follower/%s-' % node in out, (args, out)
