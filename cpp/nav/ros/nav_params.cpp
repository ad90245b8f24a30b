#include "nav_params.hpp"

#include <xmlrpcpp/XmlRpcValue.h>

#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace leader_follower {
namespace nav {
namespace {

class Reader {
 public:
  explicit Reader(const ros::NodeHandle& pnh) : pnh_(pnh) {}

  // A number that must satisfy `ok` (described by `rule`).
  void number(const std::string& key, double* value, const std::function<bool(double)>& ok,
              const std::string& rule) {
    known_[key] = true;
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return;
    double v = 0.0;
    if (raw.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      v = static_cast<double>(raw);
    else if (raw.getType() == XmlRpc::XmlRpcValue::TypeInt)
      v = static_cast<int>(raw);
    else
      fail(key, raw, "must be a number");
    if (!ok(v)) fail(key, raw, rule);
    *value = v;
  }
  void positive(const std::string& key, double* value) {
    const auto rule = [](double v) { return v > 0.0; };
    number(key, value, rule, "must be > 0");
  }
  void nonNegative(const std::string& key, double* value) {
    const auto rule = [](double v) { return v >= 0.0; };
    number(key, value, rule, "must be >= 0");
  }
  void integer(const std::string& key, int* value, int min) {
    known_[key] = true;
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return;
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeInt || static_cast<int>(raw) < min)
      fail(key, raw, "must be an integer >= " + std::to_string(min));
    *value = static_cast<int>(raw);
  }
  void flag(const std::string& key, bool* value) {
    known_[key] = true;
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return;
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeBoolean) fail(key, raw, "must be true or false");
    *value = static_cast<bool>(raw);
  }
  void text(const std::string& key, std::string* value) {
    known_[key] = true;
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return;
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeString) fail(key, raw, "must be a string");
    *value = static_cast<std::string>(raw);
  }
  void footprint(const std::string& key, Footprint* value) {
    known_[key] = true;
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return;
    const std::string rule = "must be a list of at least 3 [x, y] points in metres";
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeArray || raw.size() < 3) fail(key, raw, rule);
    Footprint points;
    for (int i = 0; i < raw.size(); ++i) {
      XmlRpc::XmlRpcValue& p = raw[i];
      if (p.getType() != XmlRpc::XmlRpcValue::TypeArray || p.size() != 2) fail(key, raw, rule);
      double xy[2];
      for (int j = 0; j < 2; ++j) {
        if (p[j].getType() == XmlRpc::XmlRpcValue::TypeDouble)
          xy[j] = static_cast<double>(p[j]);
        else if (p[j].getType() == XmlRpc::XmlRpcValue::TypeInt)
          xy[j] = static_cast<int>(p[j]);
        else
          fail(key, raw, rule);
      }
      points.push_back({xy[0], xy[1]});
    }
    *value = points;
  }
  // Every parameter under the private namespace must be one of the known keys.
  void rejectUnknown() const {
    std::vector<std::string> names;
    ros::param::getParamNames(names);
    const std::string prefix = pnh_.getNamespace() + "/";
    for (const std::string& name : names) {
      if (name.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string key = name.substr(prefix.size());
      if (!known_.count(key))
        throw std::invalid_argument("parameter " + name +
                                    ": unknown parameter (see config/navigation.yaml)");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& key, XmlRpc::XmlRpcValue& raw,
                         const std::string& rule) const {
    std::ostringstream text;
    text << raw;
    throw std::invalid_argument("parameter " + pnh_.resolveName(key) + " = '" + text.str() +
                                "': " + rule);
  }

  const ros::NodeHandle& pnh_;
  std::map<std::string, bool> known_;
};

std::string defaultBaseFrame(const ros::NodeHandle& nh) {
  std::string ns = nh.getNamespace();
  while (!ns.empty() && ns.front() == '/') ns.erase(0, 1);
  return ns.empty() ? "base_footprint" : ns + "_tf/base_footprint";
}

}  // namespace

MoveBaseParams readMoveBaseParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  MoveBaseParams p;
  p.robot_base_frame = defaultBaseFrame(nh);
  Reader r(pnh);
  r.text("global_frame", &p.global_frame);
  r.text("robot_base_frame", &p.robot_base_frame);
  r.text("map_topic", &p.map_topic);
  r.positive("controller_frequency", &p.controller_frequency);
  r.positive("costmap_publish_frequency", &p.costmap_publish_frequency);
  r.positive("transform_tolerance", &p.transform_tolerance);

  CostmapParams& c = p.costmap;
  r.nonNegative("inflation_radius", &c.inflation_radius);
  r.positive("cost_scaling_factor", &c.cost_scaling_factor);
  r.flag("track_unknown_space", &c.track_unknown_space);
  r.integer("unknown_cost_value", &c.unknown_cost_value, -1);
  if (c.unknown_cost_value > 100)
    throw std::invalid_argument("parameter " + pnh.resolveName("unknown_cost_value") + " = " +
                                std::to_string(c.unknown_cost_value) +
                                ": must be a map value, -1..100");
  r.positive("obstacle_range", &c.obstacle_range);
  r.positive("raytrace_range", &c.raytrace_range);
  r.footprint("footprint", &c.footprint);
  r.nonNegative("footprint_padding", &c.footprint_padding);
  r.nonNegative("scan_padding", &c.scan_padding);

  PlannerParams& pl = p.planner;
  r.nonNegative("plan_clearance", &pl.plan_clearance);
  r.nonNegative("roadmap_build_time", &pl.roadmap_build_time);
  r.integer("roadmap_milestones", &pl.roadmap_milestones, 0);
  r.positive("max_planning_time", &pl.max_planning_time);
  r.integer("planning_attempts", &pl.planning_attempts, 1);
  r.nonNegative("default_tolerance", &pl.default_tolerance);
  r.positive("path_resolution", &pl.path_resolution);
  r.nonNegative("cost_weight", &pl.cost_weight);

  ControllerParams& ct = p.controller;
  r.positive("max_vel_x", &ct.max_vel_x);
  r.number(
      "min_vel_x", &ct.min_vel_x, [](double v) { return v <= 0.0; },
      "must be <= 0 (0: never back out)");
  r.positive("max_vel_theta", &ct.max_vel_theta);
  r.nonNegative("min_in_place_vel_theta", &ct.min_in_place_vel_theta);
  r.positive("acc_lim_x", &ct.acc_lim_x);
  r.positive("acc_lim_theta", &ct.acc_lim_theta);
  r.positive("xy_goal_tolerance", &ct.xy_goal_tolerance);
  r.positive("yaw_goal_tolerance", &ct.yaw_goal_tolerance);
  r.positive("lookahead_time", &ct.lookahead_time);
  r.positive("min_lookahead_dist", &ct.min_lookahead_dist);
  r.positive("max_lookahead_dist", &ct.max_lookahead_dist);
  r.positive("rotate_to_heading_angle", &ct.rotate_to_heading_angle);
  r.positive("slowdown_distance", &ct.slowdown_distance);
  r.number(
      "min_speed_scale", &ct.min_speed_scale, [](double v) { return v > 0.0 && v <= 1.0; },
      "must be in (0, 1]");
  r.positive("sim_time", &ct.sim_time);
  r.integer("vx_samples", &ct.vx_samples, 2);
  r.integer("vth_samples", &ct.vth_samples, 1);

  NavigatorParams& n = p.navigator;
  r.nonNegative("planner_frequency", &n.planner_frequency);
  r.positive("controller_patience", &n.controller_patience);
  r.positive("planner_patience", &n.planner_patience);
  r.nonNegative("oscillation_timeout", &n.oscillation_timeout);
  r.positive("oscillation_distance", &n.oscillation_distance);
  r.nonNegative("conservative_reset_dist", &n.conservative_reset_dist);
  r.flag("recovery_behavior_enabled", &n.recovery_behavior_enabled);
  r.flag("clearing_rotation_allowed", &n.clearing_rotation_allowed);
  r.rejectUnknown();

  namespace waffle = world::waffle;
  if (ct.max_vel_x > waffle::kMaxLinearSpeed || ct.max_vel_theta > waffle::kMaxAngularSpeed ||
      -ct.min_vel_x > waffle::kMaxLinearSpeed)
    throw std::invalid_argument(
        "parameters " + pnh.resolveName("max_vel_x") + " = " + std::to_string(ct.max_vel_x) +
        ", min_vel_x = " + std::to_string(ct.min_vel_x) +
        ", max_vel_theta = " + std::to_string(ct.max_vel_theta) +
        ": a TurtleBot3 Waffle allows at most " + std::to_string(waffle::kMaxLinearSpeed) +
        " m/s and " + std::to_string(waffle::kMaxAngularSpeed) + " rad/s");
  if (ct.min_lookahead_dist > ct.max_lookahead_dist)
    throw std::invalid_argument("parameter " + pnh.resolveName("min_lookahead_dist") +
                                ": must not exceed max_lookahead_dist");
  return p;
}

}  // namespace nav
}  // namespace leader_follower
