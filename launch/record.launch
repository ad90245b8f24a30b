<launch>
  <!-- Records what rviz (config/mission.rviz) and export_bag need to replay a run.
       bag: the bag's path (relative paths are relative to ROS_HOME, .bag added if missing);
       camera_rate: sim Hz of the recorded follower camera (topic_tools throttle republishes
       image_raw and camera_info as <topic>_throttle). Include it from a launch that sets
       /use_sim_time true: the bag's times are then sim time. rosbag closes the bag cleanly
       when roslaunch stops it (SIGINT). -->
  <arg name="bag" default="leader_follower.bag"/>
  <arg name="camera_rate" default="2.0"/>
  <arg name="leader" default="leader"/>
  <arg name="follower" default="follower"/>
  <arg name="camera" default="/$(arg follower)/camera/rgb"/>
  <arg name="l" value="/$(arg leader)"/>
  <arg name="f" value="/$(arg follower)"/>
  <arg name="topics" default="/tf /tf_static /map /map_metadata
       /fiducial_transforms /fiducial_vertices /world/contacts
       $(arg l)/mission_state $(arg f)/mode /evaluation/markers /evaluation/summary
       $(arg camera)/image_raw_throttle $(arg camera)/camera_info_throttle
       $(arg l)/ground_truth $(arg l)/scan $(arg l)/cmd_vel
       $(arg f)/ground_truth $(arg f)/scan $(arg f)/cmd_vel
       $(arg l)/move_base/NavfnROS/plan $(arg l)/move_base/global_costmap/costmap
       $(arg l)/move_base/global_costmap/costmap_updates
       $(arg l)/move_base/goal $(arg l)/move_base/result $(arg l)/move_base_simple/goal
       $(arg f)/move_base/NavfnROS/plan $(arg f)/move_base/global_costmap/costmap
       $(arg f)/move_base/global_costmap/costmap_updates
       $(arg f)/move_base/goal $(arg f)/move_base/result $(arg f)/move_base_simple/goal"/>

  <node pkg="topic_tools" type="throttle" name="camera_throttle"
        args="messages $(arg camera)/image_raw $(arg camera_rate) $(arg camera)/image_raw_throttle"/>
  <node pkg="topic_tools" type="throttle" name="camera_info_throttle"
        args="messages $(arg camera)/camera_info $(arg camera_rate) $(arg camera)/camera_info_throttle"/>
  <node pkg="rosbag" type="record" name="recorder" output="log"
        args="--lz4 -O $(arg bag) $(arg topics)"/>
</launch>
