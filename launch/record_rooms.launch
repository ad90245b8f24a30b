<launch>
  <!-- Record rooms: room_service saves the leader's pose on
       `rosservice call room_service "<room>"`. Drive the leader with
       `rosrun leader_follower teleop_key` in a terminal (or set teleop:=true with xterm). -->
  <arg name="waypoint_file" default="$(find leader_follower)/config/waypoints/recorded.yaml"/>
  <arg name="teleop" default="false"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="leader_follower" type="room_service" name="room_service" output="screen">
    <rosparam command="load" file="$(find leader_follower)/config/room_service.yaml"/>
    <param name="waypoint_file" value="$(arg waypoint_file)"/>
  </node>

  <node if="$(arg teleop)" pkg="leader_follower" type="teleop_key" name="teleop_key"
        output="screen" launch-prefix="xterm -e">
    <rosparam command="load" file="$(find leader_follower)/config/teleop_key.yaml"/>
  </node>
</launch>
