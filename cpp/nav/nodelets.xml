<class_libraries>
  <library path="lib/libleader_follower_nav_nodelets">
    <class name="leader_follower/MoveBaseNodelet"
           type="leader_follower::nav::MoveBaseNodelet" base_class_type="nodelet::Nodelet">
      <description>The move_base-compatible navigation server (see move_base in README.md).</description>
    </class>
  </library>
</class_libraries>
