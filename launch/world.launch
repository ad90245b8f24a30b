<launch>
  <!-- The world simulator and the map_server stand-in, everything on sim time.
       world: a world file name under config/worlds/ (without .yaml) or a path to one. -->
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
  <!-- The navigation map for map_server; by default maps/<world>.yaml for a named world. -->
  <arg name="map" default="$(eval '' if world.endswith('.yaml') else find('leader_follower') + '/maps/' + world + '.yaml')"/>

  <param name="/use_sim_time" value="true"/>
  <arg name="world_file" value="$(eval world if world.endswith('.yaml') else find('leader_follower') + '/config/worlds/' + world + '.yaml')"/>

  <node unless="$(arg nodelet)" pkg="leader_follower" type="world_simulator"
        name="world_simulator" output="screen" required="true">
    <rosparam command="load" file="$(find leader_follower)/config/world_simulator.yaml" subst_value="true"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="real_time_factor" value="$(arg factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_expect" type="str" value="$(arg lockstep_expect)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="paused" value="$(arg paused)"/>
  </node>

  <group if="$(arg nodelet)">
    <node pkg="nodelet" type="nodelet" name="world_manager" args="manager" output="screen"
          required="true"/>
    <node pkg="nodelet" type="nodelet" name="world_simulator" output="screen" required="true"
          args="load leader_follower/WorldSimulatorNodelet world_manager">
      <rosparam command="load" file="$(find leader_follower)/config/world_simulator.yaml" subst_value="true"/>
      <param name="world_file" value="$(arg world_file)"/>
      <param name="real_time_factor" value="$(arg factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_expect" type="str" value="$(arg lockstep_expect)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="paused" value="$(arg paused)"/>
    </node>
  </group>

  <node pkg="leader_follower" type="map_server" name="map_server" output="screen"
        args="$(arg map)" required="true"/>
</launch>
