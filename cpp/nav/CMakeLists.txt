lf_add_core_library(leader_follower_nav SOURCES
  costmap.cpp
  grid_planner.cpp
  ompl_planner.cpp
  roadmap.cpp
  controller.cpp
  motion_check.cpp
  navigator.cpp
  recovery.cpp
  plugins.cpp
  make_plan.cpp
  goal_check.cpp
  grid_update.cpp
  LIBS PUBLIC leader_follower_core opencv_imgproc ${OMPL_LIBRARIES})
target_include_directories(leader_follower_nav SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})

lf_add_ros_edge(nav NODE move_base LIBS leader_follower_nav
  SOURCES ros/move_base_ros.cpp ros/nav_params.cpp ros/costmap_publisher.cpp)

lf_add_python_module(_nav SOURCES python_module.cpp LIBS leader_follower_nav)

if(CATKIN_ENABLE_TESTING)
  lf_add_gtest(test_nav LIBS leader_follower_nav
    SOURCES test/test_costmap.cpp test/test_planner.cpp test/test_controller.cpp
      test/test_navigator.cpp test/test_goal_check.cpp test/test_motion_check.cpp
      test/test_grid_update.cpp test/test_costmap_clearing.cpp)
  # The parameter reader of the node, on parameter trees made in the test (no master).
  lf_add_gtest(test_nav_params SOURCES test/test_nav_params.cpp
    LIBS leader_follower_nav_ros yaml-cpp)
  lf_add_ros_target(test_nav_params)
  # The controller on the world simulator, when the world component is part of the build.
  if(TARGET leader_follower_world)
    lf_add_gtest(test_nav_world SOURCES test/test_nav_world.cpp
      LIBS leader_follower_nav leader_follower_world)
  endif()
endif()
