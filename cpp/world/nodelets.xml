<class_libraries>
  <library path="lib/libleader_follower_world_nodelets">
    <class name="leader_follower/WorldSimulatorNodelet"
           type="leader_follower::world::WorldSimulatorNodelet" base_class_type="nodelet::Nodelet">
      <description>The Box2D world simulator (see world_simulator in README.md).</description>
    </class>
  </library>
</class_libraries>
