<launch>
  <!-- The whole mission, headless: simulator and map, each robot's localization (amcl by
       default), the follower's camera and ArUco
       detector, both navigation servers, the marker spawner, the leader's tour, the
       fiducial broadcaster, the follower and the evaluator. The evaluator is the only
       required node: the launch ends when it does, with outcome succeeded, failed,
       time_limit, interrupted or error in output_dir/metrics.json (a node that dies ends
       the run with outcome error naming it).
       world: a world under config/worlds/ (without .yaml) or the path of a world file; the
       world file names the map. waypoints: needed when world is a path. -->
  <arg name="world" default="small_house"/>
  <arg name="world_is_path" value="$(eval world.endswith('.yaml'))"/>
  <arg name="waypoints" default="$(eval '' if world_is_path else find('leader_follower') + '/config/waypoints/' + world + '.yaml')"/>
  <arg name="map" default=""/>  <!-- a map_server YAML for navigation instead of the world's -->
  <arg name="real_time_factor" default="5.0"/>  <!-- 1 = real time, max (or 0) = as fast as possible -->
  <!-- lockstep: the world waits for the mission's nodes, so the results do not depend on the
       real-time factor or the machine's load (docs/world.md, "Lockstep") -->
  <arg name="lockstep" default="true"/>
  <arg name="seed" default="0"/>
  <arg name="record" default="true"/>
  <arg name="output_dir" default="$(optenv ROS_HOME /tmp)/leader_follower"/>
  <!-- the bag's path; its folder must exist (rosbag does not create it) -->
  <arg name="bag" default="$(arg output_dir)/mission.bag"/>
  <arg name="time_limit" default="900.0"/>     <!-- s, sim time -->
  <!-- camera_width, _height (px), _rate (Hz, sim time): empty is the Waffle's R200 default -->
  <arg name="camera_width" default=""/>
  <arg name="camera_height" default=""/>
  <arg name="camera_rate" default=""/>
  <!-- the R200's noise, blur, distortion, exposure, latency, jitter and drops (config/camera.yaml) -->
  <arg name="camera_effects" default="true"/>
  <arg name="following_distance" default="0.8"/>
  <arg name="heading_source" default="marker"/>
  <!-- the leader starts its tour once the follower has come within config/leader.yaml's
       start_distance (a follower that starts far behind closes up first) -->
  <arg name="wait_for_follower" default="true"/>
  <!-- amcl: each robot localizes with its laser; ground_truth: the simulator publishes
       map -> odom exactly -->
  <arg name="localization" default="amcl"/>
  <arg name="bag_camera_rate" default="2.0"/>   <!-- Hz of the camera images in the bag -->
  <!-- false keeps the evaluator (and so the launch) up after the run, for rostests -->
  <arg name="exit_when_done" default="true"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find leader_follower)/launch/world.launch">
    <arg name="required" value="false"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="publish_map_to_odom" value="$(eval localization == 'ground_truth')"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_expect" value="$(eval '/follower/camera /follower/aruco_detect /leader/move_base /follower/move_base /leader /follower /fiducial_broadcaster /evaluator' + (' /leader/amcl /follower/amcl' if localization == 'amcl' else ''))"/>
  </include>

  <include file="$(find leader_follower)/launch/localization.launch">
    <arg name="robot" value="leader"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="localization" value="$(arg localization)"/>
    <arg name="required" value="false"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find leader_follower)/launch/localization.launch">
    <arg name="robot" value="follower"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="localization" value="$(arg localization)"/>
    <arg name="required" value="false"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>

  <include file="$(find leader_follower)/launch/vision.launch">
    <arg name="required" value="false"/>
    <arg name="robot" value="follower"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="width" value="$(arg camera_width)"/>
    <arg name="height" value="$(arg camera_height)"/>
    <arg name="rate" value="$(arg camera_rate)"/>
    <arg name="effects" value="$(arg camera_effects)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>

  <include file="$(find leader_follower)/launch/navigation.launch">
    <arg name="required" value="false"/>
    <arg name="robot" value="leader"/>
  </include>
  <include file="$(find leader_follower)/launch/navigation.launch">
    <arg name="required" value="false"/>
    <arg name="robot" value="follower"/>
  </include>

  <include file="$(find leader_follower)/launch/leader.launch">
    <arg name="waypoint_file" value="$(arg waypoints)"/>
    <arg name="wait_for_follower" value="$(arg wait_for_follower)"/>
  </include>

  <include file="$(find leader_follower)/launch/follower.launch">
    <arg name="following_distance" value="$(arg following_distance)"/>
    <arg name="heading_source" value="$(arg heading_source)"/>
  </include>

  <arg name="localization_nodes" value="$(eval ', /leader/amcl, /follower/amcl' if localization == 'amcl' else '')"/>
  <node pkg="leader_follower" type="evaluator" name="evaluator" output="screen"
        required="true">
    <rosparam command="load" file="$(find leader_follower)/config/evaluator.yaml"/>
    <rosparam param="watch_nodes" subst_value="true">[/world_simulator, /map_server,
      /leader/move_base, /follower/move_base, /follower/vision_manager, /follower/camera,
      /follower/aruco_detect, /leader, /follower, /fiducial_broadcaster
      $(arg localization_nodes)]</rosparam>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <!-- checked before the run: a file the simulator or the leader cannot use ends it at once -->
    <param name="world_file" value="$(eval world if world_is_path else find('leader_follower') + '/config/worlds/' + world + '.yaml')"/>
    <param name="waypoint_file" value="$(arg waypoints)"/>
  </node>

  <include if="$(arg record)" file="$(find leader_follower)/launch/record.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="camera_rate" value="$(arg bag_camera_rate)"/>
  </include>
</launch>
