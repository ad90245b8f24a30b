from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    packages=['leader_follower', 'leader_follower.evaluation', 'leader_follower.following',
              'leader_follower.nodes',
              'fiducial_msgs', 'fiducial_msgs.msg'],
    package_dir={'': 'python'},
))
