#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace leader_follower {
namespace vision {

using Rgb = std::array<uint8_t, 3>;

// Walls whose cells' centres fall inside [min, max] (map frame, m) take this colour; later
// regions win over earlier ones.
struct WallRegion {
  std::string name;
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  Rgb wall_colour = {200, 200, 190};
};

// How the world looks: the optional `appearance:` section of a world file.
struct Appearance {
  double wall_height = 1.0;  // m, every wall
  Rgb wall_colour = {205, 200, 185};
  Rgb floor_colour = {150, 130, 105};
  bool ceiling = true;  // a ceiling at wall_height; false: background colour above
  Rgb ceiling_colour = {235, 235, 230};
  Rgb background_colour = {170, 190, 215};
  Rgb robot_colour = {55, 55, 60};
  double robot_height = 0.141;  // m, the Waffle's body
  bool dark_walls = false;      // every wall dark_wall_colour (the course's failure case)
  Rgb dark_wall_colour = {22, 22, 24};
  std::vector<WallRegion> regions;
};

// Parses an `appearance:` node strictly; throws ConfigError naming file, key and value.
Appearance parseAppearance(const YAML::Node& node, const std::string& file);

// What the camera needs from a world file: the map (resolved against the world file's folder),
// whether unknown cells are solid, and the appearance (defaults when the section is absent).
struct WorldView {
  std::string map_yaml;
  bool unknown_is_solid = true;
  Appearance appearance;
};

WorldView loadWorldView(const std::string& world_file);

}  // namespace vision
}  // namespace leader_follower
