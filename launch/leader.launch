<launch>
  <!-- The leader's tour (leader) and its ArUco marker (spawn_marker_on_robot).
       Needs the world simulator and the leader's move_base (navigation) running. -->
  <arg name="waypoint_file" default="$(find leader_follower)/config/waypoints/small_house.yaml"/>
  <arg name="spawn_marker" default="true"/>
  <arg name="start_delay" default="2.0"/>
  <!-- Start the tour only once the follower (follower_frame in tf) is within
       config/leader.yaml's start_distance, or after its start_timeout. -->
  <arg name="wait_for_follower" default="false"/>
  <arg name="follower_frame" default="follower_tf/base_footprint"/>
  <arg name="continue_after_abort" default="true"/>
  <!-- A leader that dies is started again and resumes its tour at the room it was driving
       to (its progress is kept in /leader/tour_progress; delete it to start over). -->
  <arg name="respawn" default="true"/>
  <!-- The marker spawner stays up once the plates are attached and is started again when it
       dies; a new one keeps plates that are already attached (no duplicate, no gap). -->
  <param name="/use_sim_time" value="true"/>

  <node if="$(arg spawn_marker)" pkg="leader_follower" type="spawn_marker_on_robot"
        name="spawn_marker" output="screen" respawn="$(arg respawn)" respawn_delay="1.0">
    <rosparam command="load" file="$(find leader_follower)/config/spawn_marker_on_robot.yaml"/>
    <param name="robot" value="leader"/>
  </node>

  <node pkg="leader_follower" type="leader" name="leader" output="screen"
        respawn="$(arg respawn)" respawn_delay="1.0">
    <rosparam command="load" file="$(find leader_follower)/config/leader.yaml"/>
    <param name="waypoint_file" value="$(arg waypoint_file)"/>
    <param name="start_delay" value="$(arg start_delay)"/>
    <param if="$(arg wait_for_follower)" name="follower_frame" value="$(arg follower_frame)"/>
    <param name="continue_after_abort" value="$(arg continue_after_abort)"/>
  </node>
</launch>
