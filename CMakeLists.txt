cmake_minimum_required(VERSION 3.16)
project(leader_follower)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The C++ components under cpp/. A developer working on one area may build a subset with
# -DLF_ONLY_COMPONENTS="core;world"; the test command always builds all of them.
set(LF_COMPONENTS core world vision nav localization)
set(LF_ONLY_COMPONENTS "" CACHE STRING "Build only these C++ components (empty: all)")
if(LF_ONLY_COMPONENTS)
  set(LF_COMPONENTS ${LF_ONLY_COMPONENTS})
endif()

set(LF_ROS_DEPS
  roscpp rospy nodelet pluginlib std_msgs std_srvs geometry_msgs sensor_msgs nav_msgs
  map_msgs visualization_msgs move_base_msgs actionlib actionlib_msgs tf2 tf2_ros tf2_msgs
  tf2_geometry_msgs cv_bridge rosgraph_msgs rosbag)
find_package(catkin REQUIRED COMPONENTS ${LF_ROS_DEPS} message_generation)

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(box2d REQUIRED)
find_package(ompl REQUIRED)
set(PYBIND11_PYTHON_VERSION ${PYTHON_VERSION})
# pluginlib's ament dependencies already ran FindPython3 without Development, which
# switches pybind11 to its FindPython mode: complete that search with Debian's interpreter.
set(Python3_EXECUTABLE ${PYTHON_EXECUTABLE})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
# catkin 0.8.10 on Debian 13 finds the interpreter with FindPython (Python_FOUND), which
# pybind11 then prefers: that search needs the Development component too.
if(Python_FOUND)
  find_package(Python REQUIRED COMPONENTS Interpreter Development)
endif()
find_package(pybind11 CONFIG REQUIRED)

catkin_python_setup()

add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS cpp/include
  CATKIN_DEPENDS message_runtime ${LF_ROS_DEPS}
)

set(LF_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
set(LF_PYTHON_DESTINATION ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})

# lf_add_python_module(<name> SOURCES ... LIBS ...): a pybind11 module importable as
# leader_follower.<name> from the devel and install spaces.
function(lf_add_python_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  pybind11_add_module(${name} NO_EXTRAS ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LF_PYTHON_DESTINATION})
  install(TARGETS ${name} LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
endfunction()

# lf_add_core_library(<name> SOURCES ... LIBS ...): a ROS-free library with the package's
# include directory, linked to LIBS (with their PUBLIC/PRIVATE words), position-independent
# (the Python modules and nodelets link it), installed.
function(lf_add_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${LF_INCLUDE_DIR})
  target_link_libraries(${name} ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  install(TARGETS ${name}
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
endfunction()

# lf_add_ros_target(<target>): include paths, message dependencies and catkin libraries
# for a node or nodelet (never for a ROS-free core library).
function(lf_add_ros_target target)
  target_include_directories(${target} PRIVATE ${LF_INCLUDE_DIR} ${catkin_INCLUDE_DIRS})
  target_link_libraries(${target} ${catkin_LIBRARIES})
  add_dependencies(${target} ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
endfunction()

# lf_add_ros_edge(<component> NODE <name> SOURCES ... LIBS ...): a component's ROS edge as
# the library leader_follower_<component>_ros (SOURCES, linked to LIBS), shared by the node
# <name> (ros/<name>_node.cpp) and the nodelet library leader_follower_<component>_nodelets
# (ros/<name>_nodelet.cpp); installs all three.
function(lf_add_ros_edge component)
  cmake_parse_arguments(ARG "" "NODE" "SOURCES;LIBS" ${ARGN})
  set(edge leader_follower_${component}_ros)
  set(nodelets leader_follower_${component}_nodelets)
  add_library(${edge} ${ARG_SOURCES})
  lf_add_ros_target(${edge})
  target_link_libraries(${edge} ${ARG_LIBS})
  set_target_properties(${edge} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_executable(${ARG_NODE} ros/${ARG_NODE}_node.cpp)
  add_library(${nodelets} ros/${ARG_NODE}_nodelet.cpp)
  foreach(target ${ARG_NODE} ${nodelets})
    lf_add_ros_target(${target})
    target_link_libraries(${target} ${edge})
  endforeach()
  install(TARGETS ${edge} ${nodelets}
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(TARGETS ${ARG_NODE} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()

# lf_add_gtest(<name> SOURCES ... LIBS ...): a gtest of the component whose CMakeLists.txt
# calls it, run in its test/ folder, linked to LIBS and gtest_main, with LF_SOURCE_DIR (the
# repository) defined. Only inside if(CATKIN_ENABLE_TESTING).
function(lf_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  catkin_add_gtest(${name} ${ARG_SOURCES} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(${name} ${ARG_LIBS} gtest_main)
  target_compile_definitions(${name} PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(component ${LF_COMPONENTS})
  add_subdirectory(cpp/${component})
endforeach()

install(DIRECTORY launch maps config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS
  python/scripts/leader
  python/scripts/follower
  python/scripts/fiducial_broadcaster
  python/scripts/spawn_marker_on_robot
  python/scripts/room_service
  python/scripts/teleop_key
  python/scripts/evaluator
  python/scripts/export_bag
  python/scripts/run_trials
  python/scripts/random_tour
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY cpp/include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(FILES cpp/world/nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/cpp/world)
install(FILES cpp/vision/nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/cpp/vision)
install(FILES cpp/nav/nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/cpp/nav)
install(FILES cpp/localization/nodelets.xml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/cpp/localization)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_run_tests_target("pytest" "python_unit" "pytest-python_unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test/python --junit-xml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-python_unit.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB LF_ROSTESTS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/test/rostest/*.test)
  foreach(rostest_file ${LF_ROSTESTS})
    add_rostest(${rostest_file})
  endforeach()
endif()
