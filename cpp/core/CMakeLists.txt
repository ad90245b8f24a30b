lf_add_core_library(leader_follower_core
  SOURCES atomic_file.cpp drop_window.cpp occupancy_map.cpp
  LIBS PUBLIC yaml-cpp opencv_core opencv_imgcodecs)

lf_add_python_module(_core SOURCES python_module.cpp LIBS leader_follower_core)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core test/test_occupancy_map.cpp test/test_geometry.cpp
    test/test_drop_window.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(test_core leader_follower_core gtest_main)
  target_compile_definitions(test_core PRIVATE
    LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
