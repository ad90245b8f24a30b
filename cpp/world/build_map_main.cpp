// build_map: the course's gmapping run, reproducibly. Moves one robot of a world through a
// route (a coverage lattice by default) and saves the laser-built map in map_saver format.
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/core/strict_yaml.hpp"
#include "leader_follower/world/map_builder.hpp"
#include "leader_follower/world/map_comparison.hpp"

namespace lf = leader_follower;
namespace lfw = leader_follower::world;

namespace {

const char* const kUsage =
    "usage: build_map <world.yaml> <out_map.yaml> [--robot NAME] [--spacing M] [--route FILE]\n"
    "  --robot    the robot that maps (default: the first of the world file)\n"
    "  --spacing  lattice spacing of the coverage route, m (default 0.5)\n"
    "  --route    YAML file 'route: [[x, y], ...]' (map frame, m) driven instead, a scan\n"
    "             every 0.1 m\n";

std::vector<lf::Pose2D> readRoute(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw lf::ConfigError(path, "(file)", "", std::string("cannot be read as YAML: ") + e.what());
  }
  const lf::StrictYaml y(path);
  y.expectMap(root, "", {"route"});
  const YAML::Node route = root["route"];
  if (!route || !route.IsSequence() || route.size() < 2)
    y.fail("route", route, "must be a list of at least two [x, y] points");
  std::vector<lf::Pose2D> points;
  for (size_t i = 0; i < route.size(); ++i) {
    const std::string key = "route[" + std::to_string(i) + "]";
    lf::Pose2D p;
    if (!route[i].IsSequence() || route[i].size() != 2 ||
        !YAML::convert<double>::decode(route[i][0], p.x) ||
        !YAML::convert<double>::decode(route[i][1], p.y))
      y.fail(key, route[i], "must be [x, y] in m");
    points.push_back(p);
  }
  return points;
}

int run(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string world_file = argv[1], out_file = argv[2];
  std::string robot_name, route_file;
  double spacing = 0.5;
  for (int i = 3; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "build_map: " << flag << " needs a value\n" << kUsage;
      return 2;
    }
    const std::string value = argv[++i];
    if (flag == "--robot") {
      robot_name = value;
    } else if (flag == "--route") {
      route_file = value;
    } else if (flag == "--spacing") {
      char* end = nullptr;
      spacing = std::strtod(value.c_str(), &end);
      if (*end != '\0' || !(spacing >= 0.05 && spacing <= 5.0)) {
        std::cerr << "build_map: --spacing " << value << ": must be a number in [0.05, 5] m\n";
        return 2;
      }
    } else {
      std::cerr << "build_map: unknown option " << flag << "\n" << kUsage;
      return 2;
    }
  }
  auto world = lfw::World::fromFile(world_file, 0);
  const int robot = robot_name.empty() ? 0 : world->robotIndex(robot_name);
  if (robot < 0) {
    std::cerr << "build_map: no robot '" << robot_name << "' in " << world_file << "\n";
    return 2;
  }
  const std::vector<lf::Pose2D> route = route_file.empty()
                                            ? lfw::coverageRoute(world.get(), robot, spacing)
                                            : lfw::densifyRoute(readRoute(route_file), 0.1);
  lfw::MapBuilder builder(world->map());
  const size_t scans = lfw::buildMap(world.get(), robot, route, &builder);
  const lf::OccupancyMap map = builder.result();
  lf::saveOccupancyMap(map, out_file);
  const lfw::MapComparison comparison =
      lfw::compareMaps(map, world->map(), world->pose(robot), world->config().unknown_is_solid);
  std::cout << "build_map: " << scans << " scans of '" << world->robotName(robot) << "' over "
            << route.size() << " route poses -> " << out_file << "\n"
            << "against " << world->config().map_yaml << ": " << comparison.summary() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "build_map: " << e.what() << "\n";
    return 1;
  }
}
