#include "leader_follower/nav/plugins.hpp"

#include <algorithm>
#include <stdexcept>

namespace leader_follower {
namespace nav {
namespace {

std::string className(const std::string& type) { return pluginNamespace(type); }

}  // namespace

std::string pluginNamespace(const std::string& type) {
  const size_t slash = type.rfind('/');
  return slash == std::string::npos ? type : type.substr(slash + 1);
}

const std::vector<std::string>& globalPlannerTypes() {
  static const std::vector<std::string> types{"navfn/NavfnROS", "global_planner/GlobalPlanner"};
  return types;
}

const std::vector<std::string>& localPlannerTypes() {
  static const std::vector<std::string> types{"dwa_local_planner/DWAPlannerROS",
                                              "base_local_planner/TrajectoryPlannerROS"};
  return types;
}

const std::vector<std::string>& recoveryTypes() {
  static const std::vector<std::string> types{"clear_costmap_recovery/ClearCostmapRecovery",
                                              "rotate_recovery/RotateRecovery"};
  return types;
}

bool knownType(const std::string& what, const std::string& type,
               const std::vector<std::string>& types, std::string* error) {
  for (const std::string& known : types)
    if (type == known || type == className(known)) return true;
  std::string list;
  for (const std::string& known : types) list += (list.empty() ? "" : ", ") + known;
  *error = what + " '" + type + "' is not available here; known: " + list;
  return false;
}

std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const std::string& type, const Costmap& costmap,
                                                 const PlannerParams& params) {
  std::string error;
  if (!knownType("base_global_planner", type, globalPlannerTypes(), &error))
    throw std::invalid_argument(error);
  return std::make_unique<OmplPlanner>(costmap, params);
}

std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& type, const Costmap& costmap,
                                               const ControllerParams& params) {
  std::string error;
  if (!knownType("base_local_planner", type, localPlannerTypes(), &error))
    throw std::invalid_argument(error);
  return std::make_unique<Controller>(costmap, params);
}

std::unique_ptr<RecoveryBehavior> makeRecovery(const RecoverySpec& spec, Costmap* costmap,
                                               LocalPlanner* local) {
  std::string error;
  if (!knownType("recovery behaviour " + spec.name + ": type", spec.type, recoveryTypes(), &error))
    throw std::invalid_argument(error);
  if (className(spec.type) == "ClearCostmapRecovery")
    return std::make_unique<ClearCostmapRecovery>(spec.name, costmap, spec.reset_distance);
  return std::make_unique<RotateRecovery>(spec.name, local, spec.max_rotational_vel);
}

std::vector<RecoverySpec> defaultRecoveries(double conservative_reset_dist,
                                            double circumscribed_radius,
                                            bool clearing_rotation_allowed) {
  const std::string clear = "clear_costmap_recovery/ClearCostmapRecovery";
  const std::string rotate = "rotate_recovery/RotateRecovery";
  std::vector<RecoverySpec> specs;
  specs.push_back({"conservative_reset", clear, conservative_reset_dist});
  if (clearing_rotation_allowed) specs.push_back({"rotate_recovery", rotate});
  specs.push_back({"aggressive_reset", clear, 4.0 * circumscribed_radius});
  if (clearing_rotation_allowed) specs.push_back({"rotate_recovery", rotate});
  return specs;
}

}  // namespace nav
}  // namespace leader_follower
