<launch>
  <!-- The mission nodes on the stand-in world: leader tour, marker, broadcaster, follower. -->
  <arg name="blind_periods" default="[]"/>
  <arg name="stale_periods" default="[]"/>
  <arg name="heading_source" default="marker"/>
  <arg name="waypoint_file" default="$(find leader_follower)/test/fixtures/waypoints/standin_tour.yaml"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="leader_follower" type="mission_standin_world.py" name="standin_world" output="screen">
    <param name="real_time_factor" value="4.0"/>
    <rosparam param="robots">
      - {name: leader, x: 2.0, y: 0.0, max_linear: 0.15}
      - {name: follower, x: 1.0, y: 0.0}
    </rosparam>
    <rosparam param="blind_periods" subst_value="true">$(arg blind_periods)</rosparam>
    <rosparam param="stale_periods" subst_value="true">$(arg stale_periods)</rosparam>
  </node>
  <include file="$(find leader_follower)/launch/leader.launch">
    <arg name="waypoint_file" value="$(arg waypoint_file)"/>
  </include>
  <include file="$(find leader_follower)/launch/follower.launch">
    <arg name="heading_source" value="$(arg heading_source)"/>
  </include>
  <!-- the stand-in world has no move_base to forward cmd_vel_request: turn it directly -->
  <param name="/follower/cmd_vel_topic" value="cmd_vel"/>
</launch>
