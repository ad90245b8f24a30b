#include "leader_follower/world/world_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/core/strict_yaml.hpp"
#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace world {
namespace {

namespace fs = std::filesystem;

// The tick count between two samples of a sensor must be a whole number.
void checkRateDividesTicks(const StrictYaml& y, const YAML::Node& node, const std::string& path,
                           double rate, int physics_rate) {
  const double ticks = physics_rate / rate;
  if (std::fabs(ticks - std::round(ticks)) > 1e-9 || ticks < 1.0)
    y.fail(StrictYaml::join(path, "rate"), node["rate"],
           "must divide the physics rate (" + std::to_string(physics_rate) + " Hz)");
}

LaserConfig parseLaser(const StrictYaml& y, const YAML::Node& node, const std::string& path,
                       int physics_rate) {
  LaserConfig laser;
  y.expectMap(node, path,
              {"enabled", "samples", "angle_min", "angle_max", "range_min", "range_max", "rate",
               "noise_sd"});
  laser.enabled = y.boolean(node, path, "enabled", laser.enabled);
  laser.samples = y.integer(node, path, "samples", laser.samples);
  if (laser.samples < 1 || laser.samples > 10000)
    y.fail(StrictYaml::join(path, "samples"), node["samples"], "must be in [1, 10000]");
  const double increment = 2.0 * M_PI / laser.samples;
  laser.angle_min = y.number(node, path, "angle_min", 0.0);
  laser.angle_max = y.number(node, path, "angle_max", 2.0 * M_PI - increment);
  if (laser.angle_max < laser.angle_min || laser.angle_max - laser.angle_min > 2.0 * M_PI)
    y.fail(StrictYaml::join(path, "angle_max"), node["angle_max"],
           "must be in [angle_min, angle_min + 2 pi]");
  laser.range_min = y.number(node, path, "range_min", laser.range_min);
  y.positive(node, path, "range_min", laser.range_min);
  laser.range_max = y.number(node, path, "range_max", laser.range_max);
  if (laser.range_max <= laser.range_min)
    y.fail(StrictYaml::join(path, "range_max"), node["range_max"], "must be > range_min");
  laser.rate = y.number(node, path, "rate", laser.rate);
  y.positive(node, path, "rate", laser.rate);
  checkRateDividesTicks(y, node, path, laser.rate, physics_rate);
  laser.noise_sd = y.number(node, path, "noise_sd", laser.noise_sd);
  y.atLeast(node, path, "noise_sd", laser.noise_sd, 0.0);
  return laser;
}

CameraConfig parseCamera(const StrictYaml& y, const YAML::Node& node, const std::string& path) {
  CameraConfig camera;
  y.expectMap(node, path, {"enabled", "hfov", "width", "height", "rate"});
  camera.enabled = y.boolean(node, path, "enabled", true);
  camera.hfov = y.number(node, path, "hfov", camera.hfov);
  if (!(camera.hfov > 0.0 && camera.hfov < M_PI))
    y.fail(StrictYaml::join(path, "hfov"), node["hfov"], "must be in (0, pi)");
  camera.width = y.integer(node, path, "width", camera.width);
  y.positive(node, path, "width", camera.width);
  camera.height = y.integer(node, path, "height", camera.height);
  y.positive(node, path, "height", camera.height);
  camera.rate = y.number(node, path, "rate", camera.rate);
  y.positive(node, path, "rate", camera.rate);
  return camera;
}

RobotLimits parseLimits(const StrictYaml& y, const YAML::Node& node, const std::string& path) {
  RobotLimits limits;
  y.expectMap(node, path,
              {"max_linear_speed", "max_angular_speed", "max_linear_acceleration",
               "max_angular_acceleration", "max_wheel_speed"});
  limits.max_linear_speed = y.number(node, path, "max_linear_speed", limits.max_linear_speed);
  y.positive(node, path, "max_linear_speed", limits.max_linear_speed);
  y.atMost(node, path, "max_linear_speed", limits.max_linear_speed, waffle::kMaxLinearSpeed);
  limits.max_angular_speed = y.number(node, path, "max_angular_speed", limits.max_angular_speed);
  y.positive(node, path, "max_angular_speed", limits.max_angular_speed);
  y.atMost(node, path, "max_angular_speed", limits.max_angular_speed, waffle::kMaxAngularSpeed);
  limits.max_linear_acceleration =
      y.number(node, path, "max_linear_acceleration", limits.max_linear_acceleration);
  y.atLeast(node, path, "max_linear_acceleration", limits.max_linear_acceleration, 0.0);
  limits.max_angular_acceleration =
      y.number(node, path, "max_angular_acceleration", limits.max_angular_acceleration);
  y.atLeast(node, path, "max_angular_acceleration", limits.max_angular_acceleration, 0.0);
  limits.max_wheel_speed = y.number(node, path, "max_wheel_speed", limits.max_wheel_speed);
  y.atLeast(node, path, "max_wheel_speed", limits.max_wheel_speed, 0.0);
  return limits;
}

RobotConfig parseRobot(const StrictYaml& y, const YAML::Node& node, const std::string& path,
                       int physics_rate) {
  RobotConfig robot;
  y.expectMap(node, path, {"name", "model", "pose", "limits", "sensors", "odometry_noise"});
  robot.name = y.requiredText(node, path, "name");
  static const std::regex kName("[a-zA-Z][a-zA-Z0-9_]*");
  if (!std::regex_match(robot.name, kName))
    y.fail(StrictYaml::join(path, "name"), node["name"],
           "must be a ROS name: a letter, then letters, digits or _");
  robot.model = y.text(node, path, "model", robot.model);
  if (robot.model != "waffle")
    y.fail(StrictYaml::join(path, "model"), node["model"], "unknown model (known: waffle)");

  const std::string pose_path = StrictYaml::join(path, "pose");
  if (!node["pose"]) y.fail(pose_path, YAML::Node(), "missing key");
  const YAML::Node pose = node["pose"];
  y.expectMap(pose, pose_path, {"x", "y", "yaw"});
  robot.start.x = y.requiredNumber(pose, pose_path, "x");
  robot.start.y = y.requiredNumber(pose, pose_path, "y");
  robot.start.theta = y.number(pose, pose_path, "yaw", 0.0);

  if (node["limits"])
    robot.limits = parseLimits(y, node["limits"], StrictYaml::join(path, "limits"));
  if (node["sensors"]) {
    const std::string sensors_path = StrictYaml::join(path, "sensors");
    const YAML::Node sensors = node["sensors"];
    y.expectMap(sensors, sensors_path, {"laser", "camera"});
    if (sensors["laser"])
      robot.laser =
          parseLaser(y, sensors["laser"], StrictYaml::join(sensors_path, "laser"), physics_rate);
    if (sensors["camera"])
      robot.camera = parseCamera(y, sensors["camera"], StrictYaml::join(sensors_path, "camera"));
  }
  if (node["odometry_noise"]) {
    const std::string noise_path = StrictYaml::join(path, "odometry_noise");
    const YAML::Node noise = node["odometry_noise"];
    y.expectMap(noise, noise_path, {"translation", "rotation"});
    robot.odometry_noise.translation =
        y.number(noise, noise_path, "translation", robot.odometry_noise.translation);
    y.atLeast(noise, noise_path, "translation", robot.odometry_noise.translation, 0.0);
    robot.odometry_noise.rotation =
        y.number(noise, noise_path, "rotation", robot.odometry_noise.rotation);
    y.atLeast(noise, noise_path, "rotation", robot.odometry_noise.rotation, 0.0);
  }
  return robot;
}

void parsePhysics(const StrictYaml& y, const YAML::Node& node, WorldConfig* config) {
  y.expectMap(node, "physics", {"rate", "cmd_vel_timeout", "contact_debounce"});
  config->physics_rate = y.integer(node, "physics", "rate", config->physics_rate);
  if (config->physics_rate < 10 || config->physics_rate > 1000 ||
      1000000000 % config->physics_rate != 0)
    y.fail("physics.rate", node["rate"], "must be in [10, 1000] Hz and divide 1e9 ns");
  config->cmd_vel_timeout = y.number(node, "physics", "cmd_vel_timeout", config->cmd_vel_timeout);
  y.positive(node, "physics", "cmd_vel_timeout", config->cmd_vel_timeout);
  config->contact_debounce =
      y.number(node, "physics", "contact_debounce", config->contact_debounce);
  y.atLeast(node, "physics", "contact_debounce", config->contact_debounce, 0.0);
}

}  // namespace

WorldConfig parseWorldFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path, "(file)", "", "cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "(file)", "", std::string("is not valid YAML: ") + e.what());
  }
  if (root.IsNull()) throw ConfigError(path, "(file)", "", "is empty");
  const StrictYaml y(path);
  y.expectMap(root, "", {"map", "unknown_is_solid", "physics", "robots", "appearance"});

  WorldConfig config;
  config.file = path;
  fs::path map_path(y.requiredText(root, "", "map"));
  if (map_path.is_relative()) map_path = fs::absolute(path).parent_path() / map_path;
  config.map_yaml = map_path.lexically_normal().string();
  if (!fs::is_regular_file(config.map_yaml)) y.fail("map", root["map"], "file not found");
  config.unknown_is_solid = y.boolean(root, "", "unknown_is_solid", config.unknown_is_solid);
  if (root["physics"]) parsePhysics(y, root["physics"], &config);

  const YAML::Node robots = root["robots"];
  if (!robots) y.fail("robots", YAML::Node(), "missing key");
  if (!robots.IsSequence() || robots.size() == 0)
    y.fail("robots", robots, "must be a non-empty list of robots");
  std::set<std::string> names;
  for (size_t i = 0; i < robots.size(); ++i) {
    const std::string robot_path = "robots[" + std::to_string(i) + "]";
    RobotConfig robot = parseRobot(y, robots[i], robot_path, config.physics_rate);
    if (!names.insert(robot.name).second)
      y.fail(robot_path + ".name", robots[i]["name"], "duplicate robot name");
    config.robots.push_back(robot);
  }
  return config;
}

}  // namespace world
}  // namespace leader_follower
