add_library(leader_follower_localization
  amcl.cpp
  laser_model.cpp
  likelihood_field.cpp
  motion_model.cpp
  particle_filter.cpp)
target_include_directories(leader_follower_localization PUBLIC ${LF_INCLUDE_DIR})
target_link_libraries(leader_follower_localization PUBLIC leader_follower_core)
set_target_properties(leader_follower_localization PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The ROS edge, shared by the node and the nodelet; the initial pose may come from a world
# file, so it reads world files (the world component's parser, no simulation).
add_library(leader_follower_localization_ros ros/amcl_ros.cpp ros/amcl_params.cpp)
lf_add_ros_target(leader_follower_localization_ros)
target_link_libraries(leader_follower_localization_ros leader_follower_localization
  leader_follower_world)
set_target_properties(leader_follower_localization_ros PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(amcl ros/amcl_node.cpp)
lf_add_ros_target(amcl)
target_link_libraries(amcl leader_follower_localization_ros)

add_library(leader_follower_localization_nodelets ros/amcl_nodelet.cpp)
lf_add_ros_target(leader_follower_localization_nodelets)
target_link_libraries(leader_follower_localization_nodelets leader_follower_localization_ros)

install(TARGETS leader_follower_localization leader_follower_localization_ros
  leader_follower_localization_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS amcl RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

lf_add_python_module(_localization SOURCES python_module.cpp LIBS leader_follower_localization)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_localization test/test_likelihood_field.cpp test/test_motion_model.cpp
    test/test_particle_filter.cpp test/test_amcl.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(test_localization leader_follower_localization gtest_main)
  target_compile_definitions(test_localization PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
