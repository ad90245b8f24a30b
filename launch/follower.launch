<launch>
  <!-- The follower's state machine (follower) and the detection-to-tf bridge
       (fiducial_broadcaster). Needs the world simulator, the camera and aruco_detect, and
       the follower's move_base running. -->
  <arg name="heading_source" default="marker"/>  <!-- marker, or tf (ground truth) -->
  <arg name="following_distance" default="0.8"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="leader_follower" type="fiducial_broadcaster" name="fiducial_broadcaster"
        output="screen">
    <rosparam command="load" file="$(find leader_follower)/config/fiducial_broadcaster.yaml"/>
  </node>

  <node pkg="leader_follower" type="follower" name="follower" output="screen">
    <rosparam command="load" file="$(find leader_follower)/config/follower.yaml"/>
    <param name="heading_source" value="$(arg heading_source)"/>
    <param name="following_distance" value="$(arg following_distance)"/>
  </node>
</launch>
