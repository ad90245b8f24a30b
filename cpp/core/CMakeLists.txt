add_library(leader_follower_core
  atomic_file.cpp
  drop_window.cpp
  occupancy_map.cpp)
target_include_directories(leader_follower_core PUBLIC ${LF_INCLUDE_DIR})
target_link_libraries(leader_follower_core PUBLIC yaml-cpp opencv_core opencv_imgcodecs)
set_target_properties(leader_follower_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS leader_follower_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

lf_add_python_module(_core SOURCES python_module.cpp LIBS leader_follower_core)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core test/test_occupancy_map.cpp test/test_geometry.cpp
    test/test_drop_window.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(test_core leader_follower_core gtest_main)
  target_compile_definitions(test_core PRIVATE
    LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
