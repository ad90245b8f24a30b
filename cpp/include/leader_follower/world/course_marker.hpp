#pragma once

// The course's ArUco marker on the leader, defined once: the spawner attaches it, the camera
// draws it, the detector measures it and the follower inverts it (Python reads it from
// leader_follower._core.course_marker). Two upright faces on base_footprint: the front one
// looks along the robot's x (yaw 0), the back one against it (yaw pi).
namespace leader_follower {
namespace world {
namespace course_marker {
constexpr int kDictionary = 0;  // OpenCV's predefined DICT_4X4_50
constexpr int kMarkerId = 0;
constexpr double kSize = 0.15;  // m, side of the black square
constexpr int kModules = 6;     // across the black square: 4 data bits and a border bit each side
constexpr int kBorderModules = 2;  // white quiet zone around it, in modules
constexpr double kBorder = kBorderModules * kSize / kModules;  // m
constexpr double kHeight = 0.30;   // m, plate centre above base_footprint
constexpr double kFrontX = -0.04;  // m, front face's centre along the robot's x
constexpr double kBackX = -0.05;   // m, back face's centre
}  // namespace course_marker
}  // namespace world
}  // namespace leader_follower
