<class_libraries>
  <library path="lib/libleader_follower_localization_nodelets">
    <class name="leader_follower/AmclNodelet"
           type="leader_follower::localization::AmclNodelet" base_class_type="nodelet::Nodelet">
      <description>The amcl-compatible particle filter (see docs/localization.md).</description>
    </class>
  </library>
</class_libraries>
