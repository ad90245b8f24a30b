<launch>
  <!-- move_base for one robot, in its namespace, with its tf frames (<robot>_tf/...).
       robot: the robot's name (leader, follower, or any robot of the world file).
       Parameters: config/navigation.yaml, then robot_params (for leader and follower by
       default config/navigation_<robot>.yaml; other robots use the common file alone).
       nodelet: load the nodelet into manager (a nodelet manager's name) instead of the node. -->
  <!-- false: a node that dies does not end the launch (mission.launch: the evaluator
       watches the nodes and ends the run with outcome error naming the one that died) -->
  <arg name="required" default="true"/>
  <arg name="robot"/>
  <arg name="nodelet" default="false"/>
  <arg name="manager" default="nav_manager"/>
  <arg name="robot_params" default="$(eval find('leader_follower') + '/config/navigation_' + robot + '.yaml' if robot in ['leader', 'follower'] else '')"/>
  <arg name="has_robot_params" value="$(eval robot_params != '')"/>

  <group ns="$(arg robot)">
    <node unless="$(arg nodelet)" pkg="leader_follower" type="move_base" name="move_base"
          output="screen" required="$(arg required)">
      <rosparam command="load" file="$(find leader_follower)/config/navigation.yaml"/>
      <rosparam if="$(arg has_robot_params)" command="load" file="$(arg robot_params)"/>
      <param name="global_costmap/robot_base_frame" value="$(arg robot)_tf/base_footprint"/>
    </node>
    <group if="$(arg nodelet)">
      <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
            required="$(arg required)"/>
      <node pkg="nodelet" type="nodelet" name="move_base" output="screen" required="$(arg required)"
            args="load leader_follower/MoveBaseNodelet $(arg manager)">
        <rosparam command="load" file="$(find leader_follower)/config/navigation.yaml"/>
        <rosparam if="$(arg has_robot_params)" command="load" file="$(arg robot_params)"/>
        <param name="global_costmap/robot_base_frame" value="$(arg robot)_tf/base_footprint"/>
      </node>
    </group>
  </group>
</launch>
