<launch>
  <!-- The world simulator and the map_server stand-in, everything on sim time.
       world: a world file name under config/worlds/ (without .yaml) or a path to one. -->
  <!-- false: a node that dies does not end the launch (mission.launch: the evaluator
       watches the nodes and ends the run with outcome error naming the one that died) -->
  <arg name="required" default="true"/>
  <arg name="world" default="small_house"/>
  <!-- sim s per wall s; max (or 0): as fast as the machine allows -->
  <arg name="real_time_factor" default="1.0"/>
  <arg name="factor" value="$(eval 0.0 if str(real_time_factor) == 'max' else real_time_factor)"/>
  <!-- lockstep: the world waits for the nodes of /world/lockstep (docs/world.md, "Lockstep");
       lockstep_expect: participants (space-separated names) it waits for before it starts -->
  <arg name="lockstep" default="true"/>
  <arg name="lockstep_expect" default=""/>
  <arg name="seed" default="0"/>
  <arg name="paused" default="false"/>
  <arg name="nodelet" default="false"/>
  <!-- false when a localization node publishes map -> odom (launch/localization.launch) -->
  <arg name="publish_map_to_odom" default="true"/>
  <!-- The navigation map for map_server: by default the map the world file names; a
       map_server YAML given here overrides it (the simulator keeps the world file's). -->
  <arg name="map" default=""/>

  <param name="/use_sim_time" value="true"/>
  <arg name="world_file" value="$(eval world if world.endswith('.yaml') else find('leader_follower') + '/config/worlds/' + world + '.yaml')"/>

  <node unless="$(arg nodelet)" pkg="leader_follower" type="world_simulator"
        name="world_simulator" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find leader_follower)/config/world_simulator.yaml" subst_value="true"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="real_time_factor" value="$(arg factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_expect" type="str" value="$(arg lockstep_expect)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="paused" value="$(arg paused)"/>
    <param name="publish_map_to_odom" value="$(arg publish_map_to_odom)"/>
  </node>

  <group if="$(arg nodelet)">
    <node pkg="nodelet" type="nodelet" name="world_manager" args="manager" output="screen"
          required="$(arg required)"/>
    <node pkg="nodelet" type="nodelet" name="world_simulator" output="screen" required="$(arg required)"
          args="load leader_follower/WorldSimulatorNodelet world_manager">
      <rosparam command="load" file="$(find leader_follower)/config/world_simulator.yaml" subst_value="true"/>
      <param name="world_file" value="$(arg world_file)"/>
      <param name="real_time_factor" value="$(arg factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_expect" type="str" value="$(arg lockstep_expect)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="paused" value="$(arg paused)"/>
      <param name="publish_map_to_odom" value="$(arg publish_map_to_odom)"/>
    <param name="publish_map_to_odom" value="$(arg publish_map_to_odom)"/>
    </node>
  </group>

  <node pkg="leader_follower" type="map_server" name="map_server" output="screen"
        args="$(arg map)" required="$(arg required)">
    <param name="world_file" value="$(arg world_file)"/>
  </node>
</launch>
