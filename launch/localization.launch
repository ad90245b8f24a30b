<launch>
  <!-- Localization of one robot: map -> <robot>_tf/odom on tf.
       localization: amcl (the default: the particle filter on the robot's laser, in its
       namespace, starting at its pose in the world file) or ground_truth (the simulator
       publishes map -> odom itself; nothing runs here). The simulator must be told which:
       world.launch's publish_map_to_odom is true only for ground_truth.
       robot: the robot's name; world: a world under config/worlds/ or a path to a world file.
       nodelet: load the nodelet into manager (a nodelet manager's name) instead of the node. -->
  <arg name="robot"/>
  <arg name="world" default="small_house"/>
  <arg name="localization" default="amcl"/>
  <!-- false: a node that dies does not end the launch (mission.launch's evaluator names it) -->
  <arg name="required" default="true"/>
  <arg name="seed" default="0"/>
  <arg name="nodelet" default="false"/>
  <arg name="manager" default="amcl_manager"/>
  <arg name="world_file" value="$(eval world if world.endswith('.yaml') else find('leader_follower') + '/config/worlds/' + world + '.yaml')"/>
  <!-- any other value stops roslaunch with "Invalid <arg> tag" naming the value -->
  <arg name="amcl" value="$(eval {'amcl': True, 'ground_truth': False}[localization])"/>

  <group if="$(arg amcl)" ns="$(arg robot)">
    <node unless="$(arg nodelet)" pkg="leader_follower" type="amcl" name="amcl" output="screen"
          required="$(arg required)">
      <rosparam command="load" file="$(find leader_follower)/config/amcl.yaml"/>
      <param name="odom_frame_id" value="$(arg robot)_tf/odom"/>
      <param name="base_frame_id" value="$(arg robot)_tf/base_footprint"/>
      <param name="world_file" value="$(arg world_file)"/>
      <param name="world_robot" value="$(arg robot)"/>
      <param name="seed" value="$(arg seed)"/>
      <remap from="map" to="/map"/>
    </node>
    <group if="$(arg nodelet)">
      <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
            required="$(arg required)"/>
      <node pkg="nodelet" type="nodelet" name="amcl" output="screen" required="$(arg required)"
            args="load leader_follower/AmclNodelet $(arg manager)">
        <rosparam command="load" file="$(find leader_follower)/config/amcl.yaml"/>
        <param name="odom_frame_id" value="$(arg robot)_tf/odom"/>
        <param name="base_frame_id" value="$(arg robot)_tf/base_footprint"/>
        <param name="world_file" value="$(arg world_file)"/>
        <param name="world_robot" value="$(arg robot)"/>
        <param name="seed" value="$(arg seed)"/>
        <remap from="map" to="/map"/>
      </node>
    </group>
  </group>
</launch>
