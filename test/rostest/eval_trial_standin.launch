<launch>
  <!-- A stand-in for mission.launch in the trials runner's test: the scripted stack and
       the evaluator (required: the launch ends with it). seed is accepted and unused. -->
  <arg name="seed" default="1"/>
  <arg name="output_dir" default="."/>
  <arg name="time_limit" default="900"/>
  <arg name="real_time_factor" default="10.0"/>
  <!-- false: without the scripted wall collision, so that the run succeeds -->
  <arg name="contacts" default="true"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="leader_follower" type="eval_standin_stack.py" name="standin_stack">
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="contacts" value="$(arg contacts)"/>
  </node>
  <node pkg="leader_follower" type="evaluator" name="evaluator" output="screen"
        required="true">
    <rosparam file="$(find leader_follower)/config/evaluator.yaml"/>
    <rosparam param="watch_nodes">[/standin_stack]</rosparam>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
  </node>
</launch>
