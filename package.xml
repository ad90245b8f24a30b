<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>leader_follower</name>
  <version>0.1.0</version>
  <description>
    One robot follows another by sight: a headless Box2D world simulator, a synthetic
    camera, an ArUco detector, a move_base-compatible navigation server and the
    ENPM809E leader/follower mission nodes, for ROS 1 from Debian's packages.
  </description>
  <maintainer email="leader-follower@example.org">leader_follower developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <build_depend>eigen</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>rosgraph_msgs</depend>
  <depend>rosbag</depend>
  <depend>box2d</depend>
  <depend>libopencv-dev</depend>
  <depend>ompl</depend>
  <depend>yaml-cpp</depend>

  <exec_depend>tf</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>ffmpeg</exec_depend>
  <exec_depend>topic_tools</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>python3-distributed</exec_depend>
  <exec_depend>roslaunch</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <nodelet plugin="${prefix}/cpp/world/nodelets.xml"/>
    <nodelet plugin="${prefix}/cpp/vision/nodelets.xml"/>
    <nodelet plugin="${prefix}/cpp/nav/nodelets.xml"/>
    <nodelet plugin="${prefix}/cpp/localization/nodelets.xml"/>
  </export>
</package>
