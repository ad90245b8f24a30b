#include "leader_follower/vision/appearance.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/core/strict_yaml.hpp"

namespace leader_follower {
namespace vision {
namespace {

namespace fs = std::filesystem;

class Reader {
 public:
  explicit Reader(std::string file) : yaml_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const YAML::Node& node,
                         const std::string& why) const {
    yaml_.fail(key, node, why);
  }

  void onlyKeys(const YAML::Node& node, const std::string& key,
                const std::set<std::string>& allowed) const {
    yaml_.expectMap(node, key, allowed);
  }

  double number(const YAML::Node& node, const std::string& key, double low, double high) const {
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, node, "must be a number");
    }
    if (!std::isfinite(value) || value < low || value > high) {
      std::ostringstream range;
      range << "must be between " << low << " and " << high;
      fail(key, node, range.str());
    }
    return value;
  }

  bool flag(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, node, "must be true or false");
    }
  }

  Rgb colour(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3)
      fail(key, node, "must be [r, g, b] with each value 0-255");
    Rgb rgb;
    for (int i = 0; i < 3; ++i) {
      const double v = number(node[i], key + "[" + std::to_string(i) + "]", 0, 255);
      if (v != std::floor(v)) fail(key, node, "must be [r, g, b] with integer values 0-255");
      rgb[i] = static_cast<uint8_t>(v);
    }
    return rgb;
  }

  void point(const YAML::Node& node, const std::string& key, double* x, double* y) const {
    if (!node.IsSequence() || node.size() != 2) fail(key, node, "must be [x, y] in metres");
    *x = number(node[0], key + "[0]", -1e6, 1e6);
    *y = number(node[1], key + "[1]", -1e6, 1e6);
  }

 private:
  StrictYaml yaml_;
};

WallRegion parseRegion(const Reader& r, const YAML::Node& node, const std::string& key) {
  r.onlyKeys(node, key, {"name", "min", "max", "wall_colour"});
  WallRegion region;
  for (const char* required : {"min", "max", "wall_colour"})
    if (!node[required]) r.fail(key + "." + required, YAML::Node(), "missing key");
  if (node["name"]) region.name = node["name"].as<std::string>();
  r.point(node["min"], key + ".min", &region.min_x, &region.min_y);
  r.point(node["max"], key + ".max", &region.max_x, &region.max_y);
  if (region.max_x <= region.min_x || region.max_y <= region.min_y)
    r.fail(key + ".max", node["max"], "must be greater than min in x and y");
  region.wall_colour = r.colour(node["wall_colour"], key + ".wall_colour");
  return region;
}

}  // namespace

Appearance parseAppearance(const YAML::Node& node, const std::string& file) {
  const Reader r(file);
  const std::string k = "appearance";
  Appearance a;
  if (!node || node.IsNull()) return a;
  r.onlyKeys(node, k,
             {"wall_height", "wall_colour", "floor_colour", "ceiling", "ceiling_colour",
              "background_colour", "robot_colour", "robot_height", "dark_walls", "dark_wall_colour",
              "regions"});
  if (node["wall_height"])
    a.wall_height = r.number(node["wall_height"], k + ".wall_height", 0.05, 20);
  if (node["robot_height"])
    a.robot_height = r.number(node["robot_height"], k + ".robot_height", 0.01, 2);
  if (node["ceiling"]) a.ceiling = r.flag(node["ceiling"], k + ".ceiling");
  if (node["dark_walls"]) a.dark_walls = r.flag(node["dark_walls"], k + ".dark_walls");
  const std::pair<const char*, Rgb*> colours[] = {
      {"wall_colour", &a.wall_colour},       {"floor_colour", &a.floor_colour},
      {"ceiling_colour", &a.ceiling_colour}, {"background_colour", &a.background_colour},
      {"robot_colour", &a.robot_colour},     {"dark_wall_colour", &a.dark_wall_colour}};
  for (const auto& [name, target] : colours)
    if (node[name]) *target = r.colour(node[name], k + "." + name);
  if (const YAML::Node regions = node["regions"]) {
    if (!regions.IsSequence()) r.fail(k + ".regions", regions, "must be a list of regions");
    for (size_t i = 0; i < regions.size(); ++i)
      a.regions.push_back(parseRegion(r, regions[i], k + ".regions[" + std::to_string(i) + "]"));
  }
  return a;
}

WorldView loadWorldView(const std::string& world_file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(world_file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(world_file, "", "", "cannot read the world file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(world_file, "", "", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw ConfigError(world_file, "", "", "must be a YAML mapping");
  const YAML::Node map = root["map"];
  if (!map || !map.IsScalar()) throw ConfigError(world_file, "map", "", "missing map path");
  WorldView view;
  fs::path map_path(map.Scalar());
  if (map_path.is_relative()) map_path = fs::absolute(world_file).parent_path() / map_path;
  view.map_yaml = map_path.lexically_normal().string();
  if (const YAML::Node unknown = root["unknown_is_solid"])
    view.unknown_is_solid = Reader(world_file).flag(unknown, "unknown_is_solid");
  view.appearance = parseAppearance(root["appearance"], world_file);
  return view;
}

}  // namespace vision
}  // namespace leader_follower
