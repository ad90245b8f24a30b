#include "nav_params.hpp"

#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "leader_follower/nav/plugins.hpp"

namespace leader_follower {
namespace nav {
namespace {

using Value = XmlRpc::XmlRpcValue;

std::string show(const Value& raw) {
  std::ostringstream text;
  text << Value(raw);
  return text.str();
}

// The value at a '/'-separated key of a tree of structs; nullptr when there is none.
const Value* lookUp(const Value& tree, const std::string& key) {
  const Value* node = &tree;
  size_t begin = 0;
  while (begin <= key.size()) {
    const size_t end = std::min(key.find('/', begin), key.size());
    const std::string part = key.substr(begin, end - begin);
    if (node->getType() != Value::TypeStruct || !node->hasMember(part)) return nullptr;
    node = &(*node)[part];
    begin = end + 1;
  }
  return node;
}

// Every name of a leaf (a value that is not a struct), as the parameter server lists them.
void leafNames(const Value& node, const std::string& prefix, std::vector<std::string>* names) {
  if (node.getType() != Value::TypeStruct) {
    if (!prefix.empty()) names->push_back(prefix);
    return;
  }
  for (auto it = node.begin(); it != node.end(); ++it)
    leafNames(it->second, prefix.empty() ? it->first : prefix + "/" + it->first, names);
}

// Reads names relative to ~ from the tree of ~'s parameters, remembers which it knows, and
// reports the rest.
class Reader {
 public:
  Reader(const Value& tree, const std::string& ns) : tree_(tree), ns_(ns) {}

  bool get(const std::string& key, Value* raw) {
    known_.insert(key);
    const Value* found = lookUp(tree_, key);
    if (found) *raw = *found;
    return found != nullptr;
  }
  bool has(const std::string& key) const { return lookUp(tree_, key) != nullptr; }

  // The first of `keys` that is set (the others known too; a different value in one of
  // them is reported); "" when none is.
  std::string pick(const std::vector<std::string>& keys) {
    std::string chosen;
    Value first;
    for (const std::string& key : keys) {
      Value raw;
      if (!get(key, &raw)) continue;
      if (chosen.empty()) {
        chosen = key, first = raw;
      } else if (show(raw) != show(first)) {
        warnings_.push_back("~" + key + " = " + show(raw) + " differs from ~" + chosen + " = " +
                            show(first) + ": one costmap serves planner and controller, " + chosen +
                            " is used");
      }
    }
    return chosen;
  }

  void number(const std::string& key, double* value, const std::function<bool(double)>& ok,
              const std::string& rule) {
    Value raw;
    if (key.empty() || !get(key, &raw)) return;
    double v = 0.0;
    if (raw.getType() == Value::TypeDouble)
      v = static_cast<double>(raw);
    else if (raw.getType() == Value::TypeInt)
      v = static_cast<int>(raw);
    else
      fail(key, raw, "must be a number");
    if (!ok(v)) fail(key, raw, rule);
    *value = v;
  }
  void any(const std::string& key, double* value) {
    number(
        key, value, [](double) { return true; }, "");
  }
  void positive(const std::string& key, double* value) {
    number(
        key, value, [](double v) { return v > 0.0; }, "must be > 0");
  }
  void nonNegative(const std::string& key, double* value) {
    number(
        key, value, [](double v) { return v >= 0.0; }, "must be >= 0");
  }
  void integer(const std::string& key, int* value, int min) {
    Value raw;
    if (key.empty() || !get(key, &raw)) return;
    if (raw.getType() != Value::TypeInt || static_cast<int>(raw) < min)
      fail(key, raw, "must be an integer >= " + std::to_string(min));
    *value = static_cast<int>(raw);
  }
  void flag(const std::string& key, bool* value) {
    Value raw;
    if (key.empty() || !get(key, &raw)) return;
    if (raw.getType() != Value::TypeBoolean) fail(key, raw, "must be true or false");
    *value = static_cast<bool>(raw);
  }
  void text(const std::string& key, std::string* value) {
    Value raw;
    if (key.empty() || !get(key, &raw)) return;
    if (raw.getType() != Value::TypeString) fail(key, raw, "must be a string");
    *value = static_cast<std::string>(raw);
  }
  void footprint(const std::string& key, Footprint* value) {
    Value raw;
    if (key.empty() || !get(key, &raw)) return;
    const std::string rule = "must be a list of at least 3 [x, y] points in metres";
    // costmap_2d also takes the list written as a string.
    if (raw.getType() == Value::TypeString) raw = parseList(key, static_cast<std::string>(raw));
    if (raw.getType() != Value::TypeArray || raw.size() < 3) fail(key, raw, rule);
    Footprint points;
    for (int i = 0; i < raw.size(); ++i) {
      Value& p = raw[i];
      if (p.getType() != Value::TypeArray || p.size() != 2) fail(key, raw, rule);
      double xy[2];
      for (int j = 0; j < 2; ++j) {
        if (p[j].getType() == Value::TypeDouble)
          xy[j] = static_cast<double>(p[j]);
        else if (p[j].getType() == Value::TypeInt)
          xy[j] = static_cast<int>(p[j]);
        else
          fail(key, raw, rule);
      }
      points.push_back({xy[0], xy[1]});
    }
    *value = points;
  }
  // A name this implementation accepts without acting on it: reported once, together.
  void noEffect(const std::string& key) {
    known_.insert(key);
    if (has(key)) no_effect_.push_back(key);
  }
  void warn(const std::string& text) { warnings_.push_back(text); }

  // Every name under ~ that nothing read gets a warning; `inactive` namespaces (another
  // planner's) one line each.
  std::vector<std::string> report(const std::map<std::string, std::string>& inactive) {
    std::vector<std::string> names;
    leafNames(tree_, "", &names);
    std::map<std::string, std::vector<std::string>> not_read;
    for (const std::string& key : names) {
      if (known_.count(key)) continue;
      const std::string ns = key.substr(0, key.find('/'));
      if (key.find('/') != std::string::npos && inactive.count(ns)) {
        not_read[ns].push_back(key);
        continue;
      }
      warnings_.push_back("unknown parameter ~" + key + " (ignored; see config/navigation.yaml)");
    }
    for (const auto& [ns, keys] : not_read)
      warnings_.push_back("parameters under ~" + ns + "/ are not read (" + inactive.at(ns) +
                          "): " + join(keys));
    if (!no_effect_.empty())
      warnings_.push_back("accepted, without effect in this implementation: " + join(no_effect_));
    return warnings_;
  }

  [[noreturn]] void fail(const std::string& key, const Value& raw, const std::string& rule) const {
    throw std::invalid_argument("parameter " + ns_ + "/" + key + " = '" + show(raw) + "': " + rule);
  }

 private:
  static std::string join(const std::vector<std::string>& keys) {
    std::string out;
    for (const std::string& k : keys) out += (out.empty() ? "~" : ", ~") + k;
    return out;
  }
  Value parseList(const std::string& key, const std::string& text) const {
    // "[[x, y], [x, y], ...]"
    Value list;
    list.setSize(0);
    std::istringstream in(text);
    char c = 0;
    int depth = 0;
    std::vector<double> point;
    while (in >> c) {
      if (c == '[') {
        ++depth;
        point.clear();
      } else if (c == ']') {
        if (depth == 2) {
          if (point.size() != 2) break;
          Value p;
          p.setSize(2);
          p[0] = point[0], p[1] = point[1];
          list[list.size()] = p;
        }
        --depth;
      } else if (c != ',') {
        in.putback(c);
        double v = 0.0;
        if (!(in >> v)) fail(key, Value(text), "must be a list of [x, y] points in metres");
        point.push_back(v);
      }
    }
    return list;
  }

  const Value& tree_;
  const std::string ns_;
  std::set<std::string> known_;
  std::vector<std::string> no_effect_;
  std::vector<std::string> warnings_;
};

const std::vector<std::string> kCostmaps{"global_costmap", "local_costmap"};

// The layers' namespaces of one costmap: by costmap_2d's plugin list when it has one, else
// the usual names.
struct Layers {
  std::string inflation = "inflation_layer", obstacle = "obstacle_layer", stat = "static_layer";
};

Layers readLayers(Reader& r, const std::string& costmap) {
  Layers layers;
  Value plugins;
  if (!r.get(costmap + "/plugins", &plugins)) return layers;
  if (plugins.getType() != Value::TypeArray)
    r.fail(costmap + "/plugins", plugins, "must be a list");
  for (int i = 0; i < plugins.size(); ++i) {
    Value& p = plugins[i];
    if (p.getType() != Value::TypeStruct || !p.hasMember("name") || !p.hasMember("type"))
      r.fail(costmap + "/plugins", plugins, "must be a list of {name: ..., type: ...}");
    const std::string name = p["name"], type = p["type"];
    if (type == "costmap_2d::InflationLayer")
      layers.inflation = name;
    else if (type == "costmap_2d::ObstacleLayer" || type == "costmap_2d::VoxelLayer")
      layers.obstacle = name;
    else if (type == "costmap_2d::StaticLayer")
      layers.stat = name;
    else
      r.warn("~" + costmap + "/plugins: layer " + name + " of type " + type +
             " is not available here (static, obstacle and inflation layers are)");
  }
  return layers;
}

// The names a costmap value may have, global_costmap's first: <costmap>/<layer>/<key>,
// then <costmap>/<key>.
std::vector<std::string> costmapNames(const std::map<std::string, Layers>& layers,
                                      std::string Layers::*layer, const std::string& key,
                                      bool local_too = true) {
  std::vector<std::string> names;
  for (const std::string& costmap : kCostmaps) {
    if (costmap == "local_costmap" && !local_too) continue;
    if (layer) names.push_back(costmap + "/" + layers.at(costmap).*layer + "/" + key);
    names.push_back(costmap + "/" + key);
  }
  return names;
}

void readObservationSources(Reader& r, const std::map<std::string, Layers>& layers,
                            MoveBaseParams* p) {
  for (const std::string& costmap : kCostmaps) {
    for (const std::string& prefix :
         {costmap + "/", costmap + "/" + layers.at(costmap).obstacle + "/"}) {
      std::string sources;
      r.text(prefix + "observation_sources", &sources);
      std::istringstream in(sources);
      for (std::string source; in >> source;) {
        const std::string ns = prefix + source + "/";
        std::string topic = source, type = "PointCloud";
        r.text(ns + "topic", &topic);
        r.text(ns + "data_type", &type);
        if (type != "LaserScan")
          throw std::invalid_argument("parameter " + ns + "data_type = '" + type +
                                      "': only LaserScan observation sources are available here");
        r.flag(ns + "marking", &p->costmap.marking);
        r.flag(ns + "clearing", &p->costmap.clearing);
        for (const char* k :
             {"sensor_frame", "expected_update_rate", "observation_persistence", "inf_is_valid",
              "min_obstacle_height", "max_obstacle_height", "obstacle_range", "raytrace_range"})
          r.noEffect(ns + k);
        bool seen = false;
        for (const std::string& t : p->scan_topics) seen = seen || t == topic;
        if (!seen) p->scan_topics.push_back(topic);
      }
    }
  }
  if (p->scan_topics.empty()) p->scan_topics.push_back("scan");
}

void readCostmaps(Reader& r, MoveBaseParams* p) {
  std::map<std::string, Layers> layers;
  for (const std::string& costmap : kCostmaps) layers[costmap] = readLayers(r, costmap);
  CostmapParams& c = p->costmap;
  const auto names = [&](std::string Layers::*layer, const std::string& key) {
    return costmapNames(layers, layer, key);
  };
  const std::string footprint_key = r.pick(names(nullptr, "footprint"));
  r.footprint(footprint_key, &c.footprint);
  double robot_radius = 0.0;
  const std::string radius_key = r.pick(names(nullptr, "robot_radius"));
  r.positive(radius_key, &robot_radius);
  if (!radius_key.empty() && footprint_key.empty()) {
    Footprint circle;  // costmap_2d makes a 16-gon of the radius
    for (int i = 0; i < 16; ++i)
      circle.push_back(
          {robot_radius * std::cos(i * M_PI / 8), robot_radius * std::sin(i * M_PI / 8)});
    c.footprint = circle;
  }
  r.nonNegative(r.pick(names(nullptr, "footprint_padding")), &c.footprint_padding);
  r.nonNegative(r.pick(names(&Layers::inflation, "inflation_radius")), &c.inflation_radius);
  r.positive(r.pick(names(&Layers::inflation, "cost_scaling_factor")), &c.cost_scaling_factor);
  r.positive(r.pick(names(&Layers::obstacle, "obstacle_range")), &c.obstacle_range);
  r.positive(r.pick(names(&Layers::obstacle, "raytrace_range")), &c.raytrace_range);
  r.flag(r.pick(names(&Layers::obstacle, "footprint_clearing_enabled")),
         &c.footprint_clearing_enabled);
  std::vector<std::string> unknown_names = names(&Layers::obstacle, "track_unknown_space");
  for (const std::string& costmap : kCostmaps)
    unknown_names.push_back(costmap + "/" + layers[costmap].stat + "/track_unknown_space");
  r.flag(r.pick(unknown_names), &c.track_unknown_space);
  const std::string unknown_key = r.pick(names(&Layers::stat, "unknown_cost_value"));
  r.integer(unknown_key, &c.unknown_cost_value, -1);
  if (c.unknown_cost_value > 100)
    throw std::invalid_argument("parameter ~" + unknown_key + " = " +
                                std::to_string(c.unknown_cost_value) +
                                ": must be a map value, -1..100");
  r.nonNegative(r.pick(names(nullptr, "scan_padding")), &c.scan_padding);
  readObservationSources(r, layers, p);

  // global_costmap only: frames, the map, its publication.
  r.text("global_costmap/global_frame", &p->global_frame);
  r.text("global_costmap/robot_base_frame", &p->robot_base_frame);
  r.positive("global_costmap/transform_tolerance", &p->transform_tolerance);
  r.positive("global_costmap/publish_frequency", &p->global_publish_frequency);
  r.text(r.pick({"global_costmap/" + layers["global_costmap"].stat + "/map_topic",
                 "global_costmap/map_topic"}),
         &p->map_topic);
  // local_costmap only: the window published for rviz (the controller uses the whole map).
  r.nonNegative("local_costmap/publish_frequency", &p->local_publish_frequency);
  r.positive("local_costmap/width", &p->local_width);
  r.positive("local_costmap/height", &p->local_height);

  for (const std::string& costmap : kCostmaps) {
    const Layers& l = layers[costmap];
    for (const char* k : {"update_frequency",
                          "static_map",
                          "rolling_window",
                          "map_type",
                          "origin_x",
                          "origin_y",
                          "always_send_full_costmap",
                          "lethal_cost_threshold",
                          "combination_method",
                          "max_obstacle_height",
                          "min_obstacle_height",
                          "z_resolution",
                          "z_voxels",
                          "unknown_threshold",
                          "mark_threshold",
                          "publish_voxel_map",
                          "trinary_value",
                          "use_maximum",
                          "first_map_only",
                          "subscribe_to_updates"})
      r.noEffect(costmap + "/" + k);
    for (const std::string& layer : {l.inflation, l.obstacle, l.stat}) {
      r.noEffect(costmap + "/" + layer + "/enabled");
      for (const char* k :
           {"combination_method", "max_obstacle_height", "lethal_cost_threshold", "trinary_value",
            "use_maximum", "first_map_only", "subscribe_to_updates"})
        r.noEffect(costmap + "/" + layer + "/" + k);
    }
  }
  r.noEffect("global_costmap/width");
  r.noEffect("global_costmap/height");
  r.noEffect("global_costmap/resolution");
  r.noEffect("local_costmap/resolution");
  for (const char* k : {"global_frame", "robot_base_frame", "transform_tolerance", "map_topic"})
    r.noEffect(std::string("local_costmap/") + k);
}

void readGlobalPlanner(Reader& r, const std::string& ns, PlannerParams* pl) {
  r.nonNegative(ns + "/default_tolerance", &pl->default_tolerance);
  bool allow_unknown = false;
  r.flag(ns + "/allow_unknown", &allow_unknown);
  if (allow_unknown)
    r.warn("~" + ns +
           "/allow_unknown: true is not honoured: the planner never plans through unknown "
           "space (the world simulator treats it as solid)");
  r.nonNegative(ns + "/plan_clearance", &pl->plan_clearance);
  r.nonNegative(ns + "/roadmap_build_time", &pl->roadmap_build_time);
  r.integer(ns + "/roadmap_milestones", &pl->roadmap_milestones, 0);
  r.positive(ns + "/max_planning_time", &pl->max_planning_time);
  r.integer(ns + "/planning_attempts", &pl->planning_attempts, 1);
  r.positive(ns + "/path_resolution", &pl->path_resolution);
  r.nonNegative(ns + "/cost_weight", &pl->cost_weight);
  for (const char* k :
       {"visualize_potential", "planner_window_x", "planner_window_y", "use_dijkstra",
        "use_quadratic", "use_grid_path", "old_navfn_behavior", "cost_factor", "neutral_cost",
        "lethal_cost", "orientation_mode", "orientation_window_size", "outline_map",
        "publish_potential", "planner_costmap_publish_frequency"})
    r.noEffect(ns + "/" + k);
}

void readLocalPlanner(Reader& r, const std::string& ns, ControllerParams* ct) {
  const std::string k = ns + "/";
  r.positive(k + "max_vel_x", &ct->max_vel_x);
  double max_trans = 0.0;
  r.positive(k + "max_vel_trans", &max_trans);
  r.positive(k + "max_trans_vel", &max_trans);
  if (max_trans > 0.0) ct->max_vel_x = std::min(ct->max_vel_x, max_trans);
  double min_vel_x = ct->min_vel_x;
  r.any(k + "min_vel_x", &min_vel_x);
  if (min_vel_x > 0.0) {
    r.warn("~" + k + "min_vel_x = " + std::to_string(min_vel_x) +
           " > 0: the controller never backs out; its slowest forward speed is not raised");
    min_vel_x = 0.0;
  }
  ct->min_vel_x = min_vel_x;
  r.positive(r.pick({k + "max_vel_theta", k + "max_rot_vel"}), &ct->max_vel_theta);
  double min_theta = 0.0;
  const std::string min_theta_key = r.pick({k + "min_vel_theta", k + "min_rot_vel"});
  r.any(min_theta_key, &min_theta);
  // DWA's minimum turn rate (> 0); base_local_planner's negative bound is -max_vel_theta.
  if (min_theta > 0.0) ct->min_in_place_vel_theta = min_theta;
  r.nonNegative(k + "min_in_place_vel_theta", &ct->min_in_place_vel_theta);
  r.positive(k + "acc_lim_x", &ct->acc_lim_x);
  r.positive(r.pick({k + "acc_lim_theta", k + "acc_lim_th"}), &ct->acc_lim_theta);
  r.positive(k + "xy_goal_tolerance", &ct->xy_goal_tolerance);
  r.positive(k + "yaw_goal_tolerance", &ct->yaw_goal_tolerance);
  r.flag(k + "latch_xy_goal_tolerance", &ct->latch_xy_goal_tolerance);
  r.positive(k + "sim_time", &ct->sim_time);
  r.integer(k + "vx_samples", &ct->vx_samples, 2);
  r.integer(r.pick({k + "vth_samples", k + "vtheta_samples"}), &ct->vth_samples, 1);
  bool holonomic = false;
  r.flag(k + "holonomic_robot", &holonomic);
  if (holonomic)
    throw std::invalid_argument("parameter " + k + "holonomic_robot = true: a TurtleBot3 is not");
  r.positive(k + "lookahead_time", &ct->lookahead_time);
  r.positive(k + "min_lookahead_dist", &ct->min_lookahead_dist);
  r.positive(k + "max_lookahead_dist", &ct->max_lookahead_dist);
  r.positive(k + "rotate_to_heading_angle", &ct->rotate_to_heading_angle);
  r.positive(k + "slowdown_distance", &ct->slowdown_distance);
  r.number(
      k + "min_speed_scale", &ct->min_speed_scale, [](double v) { return v > 0.0 && v <= 1.0; },
      "must be in (0, 1]");
  // DWA's and base_local_planner's scoring weights and options: this controller follows the
  // plan by pure pursuit and samples only to get out of a blocked command.
  for (const char* name : {"min_vel_trans",
                           "min_trans_vel",
                           "max_vel_y",
                           "min_vel_y",
                           "acc_lim_y",
                           "acc_lim_trans",
                           "vy_samples",
                           "sim_granularity",
                           "angular_sim_granularity",
                           "path_distance_bias",
                           "goal_distance_bias",
                           "occdist_scale",
                           "pdist_scale",
                           "gdist_scale",
                           "forward_point_distance",
                           "stop_time_buffer",
                           "scaling_speed",
                           "max_scaling_factor",
                           "oscillation_reset_dist",
                           "oscillation_reset_angle",
                           "publish_traj_pc",
                           "publish_cost_grid_pc",
                           "global_frame_id",
                           "prune_plan",
                           "meter_scoring",
                           "heading_lookahead",
                           "heading_scoring",
                           "heading_scoring_timestep",
                           "dwa",
                           "simple_attractor",
                           "escape_vel",
                           "escape_reset_dist",
                           "escape_reset_theta",
                           "twirling_scale",
                           "use_dwa",
                           "restore_defaults",
                           "trans_stopped_vel",
                           "theta_stopped_vel",
                           "rot_stopped_vel",
                           "y_vels",
                           "controller_frequency"})
    r.noEffect(k + name);
}

void readRecoveries(Reader& r, NavigatorParams* n) {
  Value list;
  if (!r.get("recovery_behaviors", &list)) return;
  const std::string rule = "must be a list of {name: ..., type: ...}";
  if (list.getType() != Value::TypeArray) r.fail("recovery_behaviors", list, rule);
  std::set<std::string> names;
  for (int i = 0; i < list.size(); ++i) {
    Value& b = list[i];
    if (b.getType() != Value::TypeStruct || !b.hasMember("name") || !b.hasMember("type") ||
        b["name"].getType() != Value::TypeString || b["type"].getType() != Value::TypeString)
      r.fail("recovery_behaviors", list, rule);
    RecoverySpec spec;
    spec.name = static_cast<std::string>(b["name"]);
    spec.type = static_cast<std::string>(b["type"]);
    if (!names.insert(spec.name).second)
      r.fail("recovery_behaviors", list, "names a behaviour twice (" + spec.name + ")");
    std::string error;
    if (!knownType("recovery_behaviors: " + spec.name + " of type", spec.type, recoveryTypes(),
                   &error))
      r.fail("recovery_behaviors", list, error);
    if (pluginNamespace(spec.type) == "ClearCostmapRecovery") {
      r.nonNegative(spec.name + "/reset_distance", &spec.reset_distance);
      for (const char* k :
           {"layer_names", "force_updating", "affected_maps", "invert_area_to_clear"})
        r.noEffect(spec.name + "/" + k);
    } else {
      for (const char* k : {"sim_granularity", "frequency", "max_rotational_vel", "acc_lim_th",
                            "min_in_place_rotational_vel", "tolerance"})
        r.noEffect(spec.name + "/" + k);
    }
    n->recovery_behaviors.push_back(spec);
  }
}

}  // namespace

MoveBaseParams readMoveBaseParams(const XmlRpc::XmlRpcValue& tree, const std::string& ns,
                                  const std::string& robot_base_frame) {
  MoveBaseParams p;
  p.robot_base_frame = robot_base_frame;
  Reader r(tree, ns);
  r.text("base_global_planner", &p.base_global_planner);
  r.text("base_local_planner", &p.base_local_planner);
  std::string error;
  if (!knownType("base_global_planner", p.base_global_planner, globalPlannerTypes(), &error) ||
      !knownType("base_local_planner", p.base_local_planner, localPlannerTypes(), &error))
    throw std::invalid_argument("parameter " + error);
  r.positive("controller_frequency", &p.controller_frequency);

  NavigatorParams& n = p.navigator;
  r.nonNegative("planner_frequency", &n.planner_frequency);
  r.positive("controller_patience", &n.controller_patience);
  r.positive("planner_patience", &n.planner_patience);
  r.integer("max_planning_retries", &n.max_planning_retries, -1);
  r.nonNegative("oscillation_timeout", &n.oscillation_timeout);
  r.positive("oscillation_distance", &n.oscillation_distance);
  r.nonNegative("conservative_reset_dist", &n.conservative_reset_dist);
  r.flag("recovery_behavior_enabled", &n.recovery_behavior_enabled);
  r.flag("clearing_rotation_allowed", &n.clearing_rotation_allowed);
  readRecoveries(r, &n);
  bool shutdown_costmaps = false;
  r.flag("shutdown_costmaps", &shutdown_costmaps);
  if (shutdown_costmaps)
    r.warn(
        "~shutdown_costmaps: true is not honoured: the costmap stays live while idle, "
        "for the cmd_vel_request check");
  for (const char* k : {"make_plan_clear_costmap", "make_plan_add_unreachable_goal",
                        "restore_defaults", "aggressive_reset_dist"})
    r.noEffect(k);

  readCostmaps(r, &p);
  const std::string global_ns = pluginNamespace(p.base_global_planner);
  const std::string local_ns = pluginNamespace(p.base_local_planner);
  readGlobalPlanner(r, global_ns, &p.planner);
  readLocalPlanner(r, local_ns, &p.controller);

  std::map<std::string, std::string> inactive;
  for (const std::string& type : globalPlannerTypes())
    if (pluginNamespace(type) != global_ns)
      inactive[pluginNamespace(type)] = "base_global_planner is " + p.base_global_planner;
  for (const std::string& type : localPlannerTypes())
    if (pluginNamespace(type) != local_ns)
      inactive[pluginNamespace(type)] = "base_local_planner is " + p.base_local_planner;
  p.warnings = r.report(inactive);

  const ControllerParams& ct = p.controller;
  namespace waffle = world::waffle;
  if (ct.max_vel_x > waffle::kMaxLinearSpeed || ct.max_vel_theta > waffle::kMaxAngularSpeed ||
      -ct.min_vel_x > waffle::kMaxLinearSpeed)
    throw std::invalid_argument(
        "parameters " + ns + "/" + local_ns + "/max_vel_x = " + std::to_string(ct.max_vel_x) +
        ", min_vel_x = " + std::to_string(ct.min_vel_x) +
        ", max_vel_theta = " + std::to_string(ct.max_vel_theta) +
        ": a TurtleBot3 Waffle allows at most " + std::to_string(waffle::kMaxLinearSpeed) +
        " m/s and " + std::to_string(waffle::kMaxAngularSpeed) + " rad/s");
  if (ct.min_lookahead_dist > ct.max_lookahead_dist)
    throw std::invalid_argument("parameter " + ns + "/" + local_ns + "/min_lookahead_dist" +
                                ": must not exceed max_lookahead_dist");
  return p;
}

MoveBaseParams readMoveBaseParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  std::string robot = nh.getNamespace();
  while (!robot.empty() && robot.front() == '/') robot.erase(0, 1);
  Value tree;
  if (!ros::param::get(pnh.getNamespace(), tree) || tree.getType() != Value::TypeStruct)
    tree = Value();
  return readMoveBaseParams(tree, pnh.getNamespace(),
                            robot.empty() ? "base_footprint" : robot + "_tf/base_footprint");
}

}  // namespace nav
}  // namespace leader_follower
