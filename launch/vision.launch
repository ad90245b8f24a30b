<launch>
  <!-- The follower's camera and ArUco detector in one nodelet manager, so the rendered image
       reaches the detector as a shared pointer, without a copy or serialisation.
       world: a world file name under config/worlds/ (without .yaml) or a path to one.
       effects: the camera's R200 effects (config/camera.yaml); false gives clean pinhole
       images delivered at once. seed: seeds their randomness (give the world's seed).
       A bad parameter or world file stops the launch (both nodelets are required, unless
       required:=false, as in mission.launch, whose evaluator then names the node). -->
  <!-- false: a node that dies does not end the launch (mission.launch: the evaluator
       watches the nodes and ends the run with outcome error naming the one that died) -->
  <arg name="required" default="true"/>
  <arg name="robot" default="follower"/>
  <arg name="world" default="small_house"/>
  <arg name="world_file" default="$(eval world if world.endswith('.yaml') else find('leader_follower') + '/config/worlds/' + world + '.yaml')"/>
  <!-- width, height (px), rate (Hz): empty leaves the camera's defaults, the Waffle's R200 -->
  <arg name="width" default=""/>
  <arg name="height" default=""/>
  <arg name="rate" default=""/>
  <!-- dictionary, fiducial_len: empty leaves the detector's defaults, the course marker's -->
  <arg name="dictionary" default=""/>
  <arg name="fiducial_len" default=""/>
  <arg name="publish_images" default="false"/>
  <arg name="effects" default="true"/>
  <arg name="seed" default="0"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg robot)">
    <node pkg="nodelet" type="nodelet" name="vision_manager" args="manager" output="screen"
          required="$(arg required)"/>
    <node pkg="nodelet" type="nodelet" name="camera" output="screen" required="$(arg required)"
          args="load leader_follower/Camera vision_manager">
      <rosparam command="load" file="$(find leader_follower)/config/camera.yaml"/>
      <param name="world_file" value="$(arg world_file)"/>
      <param name="robot" value="$(arg robot)"/>
      <param if="$(eval width != '')" name="width" value="$(arg width)"/>
      <param if="$(eval height != '')" name="height" value="$(arg height)"/>
      <param if="$(eval rate != '')" name="rate" value="$(arg rate)"/>
      <param name="effects" value="$(arg effects)"/>
      <param name="seed" value="$(arg seed)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="aruco_detect" output="screen" required="$(arg required)"
          args="load leader_follower/ArucoDetect vision_manager">
      <rosparam command="load" file="$(find leader_follower)/config/aruco_detect.yaml"/>
      <param if="$(eval dictionary != '')" name="dictionary" value="$(arg dictionary)"/>
      <param if="$(eval fiducial_len != '')" name="fiducial_len" value="$(arg fiducial_len)"/>
      <param name="publish_images" value="$(arg publish_images)"/>
      <remap from="/camera" to="/$(arg robot)/camera/rgb/image_raw"/>
      <remap from="/camera_info" to="/$(arg robot)/camera/rgb/camera_info"/>
    </node>
  </group>
</launch>
