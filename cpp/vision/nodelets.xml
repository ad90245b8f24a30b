<class_libraries>
  <library path="lib/libleader_follower_vision_nodelets">
    <class name="leader_follower/Camera" type="leader_follower::vision::CameraNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Renders the follower's RGB camera from /world/state (camera/rgb/image_raw, camera_info).</description>
    </class>
    <class name="leader_follower/ArucoDetect" type="leader_follower::vision::ArucoDetectNodelet"
           base_class_type="nodelet::Nodelet">
      <description>aruco_detect-compatible ArUco detector (/fiducial_transforms, /fiducial_vertices).</description>
    </class>
  </library>
</class_libraries>
