#pragma once

// The course's ArUco marker on the leader, defined once: the spawner attaches it, the camera
// draws it, the detector measures it and the follower inverts it (Python reads it from
// leader_follower._core.course_marker). Upright faces of the same marker on base_footprint:
// the front one looks along the robot's x (yaw 0), the back one against it (yaw pi) and, with
// sides, the left one to +y (yaw pi/2) and the right one to -y (yaw -pi/2). They make a box
// 0.25 m wide (with the border) round the footprint's centre, inside the Waffle's outline, so
// that one face is always within 45 degrees of any view. The course's own two back-to-back
// plates are front_x -0.04, back_x -0.05 without sides (the spawner's parameters).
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
constexpr double kFrontX = 0.061;  // m, front face's centre along the robot's x
constexpr double kBackX = -0.189;  // m, back face's centre
constexpr bool kSides = true;      // the left and right faces too
constexpr double kSideX = -0.064;  // m, the side faces' centres along the robot's x
constexpr double kSideY = 0.125;   // m, and across it (left +kSideY, right -kSideY)
}  // namespace course_marker
}  // namespace world
}  // namespace leader_follower
