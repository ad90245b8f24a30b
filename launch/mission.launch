<launch>
  <!-- The whole mission, headless: simulator and map, the follower's camera and ArUco
       detector, both navigation servers, the marker spawner, the leader's tour, the
       fiducial broadcaster, the follower and the evaluator. The launch ends when the
       evaluator does: the mission ended and the follower stopped (outcome "completed"),
       or the time limit ran out ("time_limit"); output_dir/metrics.json says which. -->
  <arg name="world" default="small_house"/>
  <arg name="waypoints" default="$(find leader_follower)/config/waypoints/$(arg world).yaml"/>
  <arg name="real_time_factor" default="5.0"/>  <!-- 1 = real time, 0 = as fast as possible -->
  <arg name="seed" default="0"/>
  <arg name="record" default="true"/>
  <arg name="output_dir" default="$(optenv ROS_HOME /tmp)/leader_follower"/>
  <arg name="time_limit" default="900.0"/>     <!-- s, sim time -->
  <arg name="camera_width" default="640"/>
  <arg name="camera_height" default="480"/>
  <arg name="camera_rate" default="30.0"/>     <!-- Hz, sim time -->
  <!-- the R200's noise, blur, distortion, exposure, latency, jitter and drops (config/camera.yaml) -->
  <arg name="camera_effects" default="true"/>
  <arg name="following_distance" default="0.8"/>
  <arg name="heading_source" default="marker"/>
  <arg name="bag_camera_rate" default="2.0"/>   <!-- Hz of the camera images in the bag -->
  <!-- false keeps the evaluator (and so the launch) up after the run, for rostests -->
  <arg name="exit_when_done" default="true"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find leader_follower)/launch/world.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>

  <include file="$(find leader_follower)/launch/vision.launch">
    <arg name="robot" value="follower"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="width" value="$(arg camera_width)"/>
    <arg name="height" value="$(arg camera_height)"/>
    <arg name="rate" value="$(arg camera_rate)"/>
    <arg name="effects" value="$(arg camera_effects)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>

  <include file="$(find leader_follower)/launch/navigation.launch">
    <arg name="robot" value="leader"/>
  </include>
  <include file="$(find leader_follower)/launch/navigation.launch">
    <arg name="robot" value="follower"/>
  </include>

  <include file="$(find leader_follower)/launch/leader.launch">
    <arg name="waypoint_file" value="$(arg waypoints)"/>
  </include>

  <include file="$(find leader_follower)/launch/follower.launch">
    <arg name="following_distance" value="$(arg following_distance)"/>
    <arg name="heading_source" value="$(arg heading_source)"/>
  </include>

  <node pkg="leader_follower" type="evaluator" name="evaluator" output="screen"
        required="true">
    <rosparam command="load" file="$(find leader_follower)/config/evaluator.yaml"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
  </node>

  <include if="$(arg record)" file="$(find leader_follower)/launch/record.launch">
    <arg name="bag" value="$(arg output_dir)/mission.bag"/>
    <arg name="camera_rate" value="$(arg bag_camera_rate)"/>
  </include>
</launch>
