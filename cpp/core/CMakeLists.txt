lf_add_core_library(leader_follower_core
  SOURCES atomic_file.cpp drop_window.cpp occupancy_map.cpp strict_yaml.cpp
  LIBS PUBLIC yaml-cpp opencv_core opencv_imgcodecs)

lf_add_python_module(_core SOURCES python_module.cpp LIBS leader_follower_core)

if(CATKIN_ENABLE_TESTING)
  lf_add_gtest(test_core LIBS leader_follower_core
    SOURCES test/test_occupancy_map.cpp test/test_geometry.cpp test/test_drop_window.cpp)
endif()
