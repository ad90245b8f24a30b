#pragma once

#include <memory>
#include <string>
#include <vector>

#include "leader_follower/nav/controller.hpp"
#include "leader_follower/nav/ompl_planner.hpp"
#include "leader_follower/nav/recovery.hpp"

namespace leader_follower {
namespace nav {

// move_base chooses its planners and recovery behaviours by plugin type names
// (base_global_planner, base_local_planner, recovery_behaviors). These are the names this
// package serves and what serves them.

// "navfn/NavfnROS" -> "NavfnROS": the namespace under ~ its parameters live in.
std::string pluginNamespace(const std::string& type);

// navfn/NavfnROS and global_planner/GlobalPlanner: the OMPL planner.
const std::vector<std::string>& globalPlannerTypes();
// dwa_local_planner/DWAPlannerROS and base_local_planner/TrajectoryPlannerROS: the controller.
const std::vector<std::string>& localPlannerTypes();
// clear_costmap_recovery/ClearCostmapRecovery and rotate_recovery/RotateRecovery.
const std::vector<std::string>& recoveryTypes();

// True when `type` is one of `types` (also by its bare class name, as move_base accepts);
// else *error names the type and lists the known ones.
bool knownType(const std::string& what, const std::string& type,
               const std::vector<std::string>& types, std::string* error);

// Throw std::invalid_argument for an unknown type.
std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const std::string& type, const Costmap& costmap,
                                                 const PlannerParams& params);
std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& type, const Costmap& costmap,
                                               const ControllerParams& params);

// One entry of recovery_behaviors.
struct RecoverySpec {
  std::string name;
  std::string type;
  double reset_distance = 3.0;      // m, ClearCostmapRecovery
  double max_rotational_vel = 1.0;  // rad/s, RotateRecovery
};

std::unique_ptr<RecoveryBehavior> makeRecovery(const RecoverySpec& spec, Costmap* costmap,
                                               LocalPlanner* local);

// move_base's list when recovery_behaviors is not set: conservative_reset (keeping the
// obstacles within conservative_reset_dist), rotate_recovery, aggressive_reset (keeping
// those within 4 circumscribed radii), rotate_recovery; no rotations unless
// clearing_rotation_allowed.
std::vector<RecoverySpec> defaultRecoveries(double conservative_reset_dist,
                                            double circumscribed_radius,
                                            bool clearing_rotation_allowed);

}  // namespace nav
}  // namespace leader_follower
