"""leader_follower: one robot follows another by sight (ROS 1)."""
# In a devel space the generated msg/srv and the pybind11 modules sit in another folder named
# leader_follower; when fiducial_msgs is imported first its relay puts this source folder
# first on sys.path, so join every leader_follower folder on sys.path into one package.
from pkgutil import extend_path

__path__ = extend_path(__path__, __name__)
