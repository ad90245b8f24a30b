<launch>
  <!-- The follower's state machine (follower) and the detection-to-tf bridge
       (fiducial_broadcaster). Needs the world simulator, the camera and aruco_detect, and
       the follower's move_base running. -->
  <arg name="heading_source" default="marker"/>  <!-- marker, or tf (ground truth) -->
  <arg name="following_distance" default="0.8"/>
  <!-- Both nodes are started again when they die (a crash, a callback that raised, kill -9):
       the broadcaster holds no state, the follower starts over with its startup search and
       keeps the mission's end from the latched /leader/mission_state. With respawn the
       follower stays up once stopped (a node that exits would be started again). -->
  <arg name="respawn" default="true"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="leader_follower" type="fiducial_broadcaster" name="fiducial_broadcaster"
        output="screen" respawn="$(arg respawn)" respawn_delay="1.0">
    <rosparam command="load" file="$(find leader_follower)/config/fiducial_broadcaster.yaml"/>
  </node>

  <node pkg="leader_follower" type="follower" name="follower" output="screen"
        respawn="$(arg respawn)" respawn_delay="1.0">
    <rosparam command="load" file="$(find leader_follower)/config/follower.yaml"/>
    <param name="exit_when_stopped" value="$(eval not respawn)"/>
    <param name="heading_source" value="$(arg heading_source)"/>
    <param name="following_distance" value="$(arg following_distance)"/>
  </node>
</launch>
