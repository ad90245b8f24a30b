add_library(leader_follower_world
  contact_tracker.cpp
  coverage_route.cpp
  diff_drive.cpp
  laser_caster.cpp
  lockstep.cpp
  map_builder.cpp
  map_comparison.cpp
  plates.cpp
  static_geometry.cpp
  strict_yaml.cpp
  world.cpp
  world_build.cpp
  world_config.cpp)
target_include_directories(leader_follower_world PUBLIC ${LF_INCLUDE_DIR})
target_link_libraries(leader_follower_world PUBLIC leader_follower_core box2d::box2d yaml-cpp)
set_target_properties(leader_follower_world PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The ROS edge, shared by the node and the nodelet.
add_library(leader_follower_world_ros ros/simulator_ros.cpp ros/simulator_services.cpp
  ros/ros_conversions.cpp)
lf_add_ros_target(leader_follower_world_ros)
target_link_libraries(leader_follower_world_ros leader_follower_world)
set_target_properties(leader_follower_world_ros PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(world_simulator ros/world_simulator_node.cpp)
lf_add_ros_target(world_simulator)
target_link_libraries(world_simulator leader_follower_world_ros)

add_library(leader_follower_world_nodelets ros/world_simulator_nodelet.cpp)
lf_add_ros_target(leader_follower_world_nodelets)
target_link_libraries(leader_follower_world_nodelets leader_follower_world_ros)

# ROS-free: builds a map from a world file (see docs/world.md, "Map builder").
add_executable(build_map build_map_main.cpp)
target_link_libraries(build_map leader_follower_world)

add_executable(map_builder ros/map_builder_node.cpp)
lf_add_ros_target(map_builder)
target_link_libraries(map_builder leader_follower_world)

add_executable(map_server ros/map_server_node.cpp)
lf_add_ros_target(map_server)
target_link_libraries(map_server leader_follower_world)

install(TARGETS leader_follower_world leader_follower_world_ros leader_follower_world_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS world_simulator map_server build_map map_builder
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

lf_add_python_module(_world SOURCES python_module.cpp LIBS leader_follower_world)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_world test/test_world_config.cpp test/test_world_motion.cpp
    test/test_world_sensors.cpp test/test_map_builder.cpp test/test_lockstep.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(test_world leader_follower_world gtest_main)
  target_compile_definitions(test_world PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
