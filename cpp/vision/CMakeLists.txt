# ArUco API selection (OpenCV 4.6 vs >= 4.7) lives in aruco_compat.cpp only.
add_library(leader_follower_aruco_compat STATIC aruco_compat.cpp)
target_include_directories(leader_follower_aruco_compat PUBLIC ${LF_INCLUDE_DIR})
target_link_libraries(leader_follower_aruco_compat PUBLIC opencv_core opencv_aruco)
set_target_properties(leader_follower_aruco_compat PROPERTIES POSITION_INDEPENDENT_CODE ON)

lf_add_core_library(leader_follower_renderer
  SOURCES appearance.cpp camera_effects.cpp marker_texture.cpp renderer.cpp
    renderer_objects.cpp scene.cpp
  LIBS PUBLIC leader_follower_core Eigen3::Eigen opencv_core opencv_imgproc
    PRIVATE opencv_calib3d leader_follower_aruco_compat yaml-cpp)

lf_add_core_library(leader_follower_detector
  SOURCES corner_refine.cpp detector.cpp fiducial_params.cpp input_check.cpp
  LIBS PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d
    PRIVATE leader_follower_aruco_compat)

# The ROS edge: both nodelets in one library; each node loads its nodelet in-process.
add_library(leader_follower_vision_nodelets ros/camera_nodelet.cpp ros/camera_parameters.cpp
  ros/aruco_detect_nodelet.cpp)
lf_add_ros_target(leader_follower_vision_nodelets)
target_link_libraries(leader_follower_vision_nodelets leader_follower_renderer
  leader_follower_detector opencv_aruco)
foreach(node camera aruco_detect)
  add_executable(${node} ros/${node}_node.cpp)
  lf_add_ros_target(${node})
endforeach()
install(TARGETS leader_follower_vision_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS camera aruco_detect RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

lf_add_python_module(_vision SOURCES python_module.cpp
  LIBS leader_follower_renderer leader_follower_detector)

if(CATKIN_ENABLE_TESTING)
  lf_add_gtest(test_vision
    SOURCES test/test_appearance.cpp test/test_fiducial_params.cpp test/test_input_check.cpp
      test/test_camera_effects.cpp test/test_frame_schedule.cpp test/test_round_trip.cpp
      test/test_occlusion.cpp test/test_real_images.cpp
    LIBS leader_follower_renderer leader_follower_detector leader_follower_aruco_compat
      opencv_calib3d opencv_imgcodecs yaml-cpp)
  target_include_directories(test_vision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
