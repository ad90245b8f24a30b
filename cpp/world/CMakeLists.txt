lf_add_core_library(leader_follower_world SOURCES
  contact_tracker.cpp
  coverage_route.cpp
  diff_drive.cpp
  laser_caster.cpp
  lockstep.cpp
  map_builder.cpp
  map_comparison.cpp
  plates.cpp
  static_geometry.cpp
  world.cpp
  world_build.cpp
  world_config.cpp
  LIBS PUBLIC leader_follower_core box2d::box2d yaml-cpp)

lf_add_ros_edge(world NODE world_simulator LIBS leader_follower_world
  SOURCES ros/simulator_ros.cpp ros/simulator_services.cpp ros/ros_conversions.cpp)

# ROS-free: builds a map from a world file (see docs/world.md, "Map builder").
add_executable(build_map build_map_main.cpp)
target_link_libraries(build_map leader_follower_world)

foreach(node map_builder map_server)
  add_executable(${node} ros/${node}_node.cpp)
  lf_add_ros_target(${node})
  target_link_libraries(${node} leader_follower_world)
endforeach()

install(TARGETS map_server build_map map_builder
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

lf_add_python_module(_world SOURCES python_module.cpp LIBS leader_follower_world)

if(CATKIN_ENABLE_TESTING)
  lf_add_gtest(test_world LIBS leader_follower_world
    SOURCES test/test_world_config.cpp test/test_world_motion.cpp test/test_world_sensors.cpp
      test/test_map_builder.cpp test/test_lockstep.cpp)
endif()
