add_library(leader_follower_nav
  costmap.cpp
  grid_planner.cpp
  ompl_planner.cpp
  roadmap.cpp
  controller.cpp
  navigator.cpp)
target_include_directories(leader_follower_nav PUBLIC ${LF_INCLUDE_DIR})
target_include_directories(leader_follower_nav SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(leader_follower_nav PUBLIC leader_follower_core opencv_imgproc
  ${OMPL_LIBRARIES})
set_target_properties(leader_follower_nav PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS leader_follower_nav
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

lf_add_python_module(_nav SOURCES python_module.cpp LIBS leader_follower_nav)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_nav test/test_costmap.cpp test/test_planner.cpp
    test/test_controller.cpp test/test_navigator.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(test_nav leader_follower_nav gtest_main)
  target_compile_definitions(test_nav PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
