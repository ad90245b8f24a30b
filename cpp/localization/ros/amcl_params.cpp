#include "amcl_params.hpp"

#include <xmlrpcpp/XmlRpcValue.h>

#include <sstream>
#include <stdexcept>

#include "leader_follower/world/world_config.hpp"

namespace leader_follower {
namespace localization {
namespace {

class Reader {
 public:
  explicit Reader(const ros::NodeHandle& pnh) : pnh_(pnh) {}

  bool number(const std::string& key, double* value) {
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return false;
    if (raw.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      *value = static_cast<double>(raw);
    else if (raw.getType() == XmlRpc::XmlRpcValue::TypeInt)
      *value = static_cast<int>(raw);
    else
      fail(key, raw, "must be a number");
    return true;
  }
  void integer(const std::string& key, int* value) {
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return;
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeInt) fail(key, raw, "must be an integer");
    *value = static_cast<int>(raw);
  }
  bool flag(const std::string& key, bool* value) {
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return false;
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeBoolean) fail(key, raw, "must be true or false");
    *value = static_cast<bool>(raw);
    return true;
  }
  void text(const std::string& key, std::string* value) {
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(key, raw)) return;
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeString) fail(key, raw, "must be a string");
    *value = static_cast<std::string>(raw);
  }
  [[noreturn]] void fail(const std::string& key, const XmlRpc::XmlRpcValue& raw,
                         const std::string& rule) const {
    std::ostringstream out;
    out << "parameter " << pnh_.resolveName(key) << " = " << raw.toXml() << ": " << rule;
    throw std::invalid_argument(out.str());
  }

 private:
  ros::NodeHandle pnh_;
};

std::string stripSlash(std::string frame) {
  while (!frame.empty() && frame.front() == '/') frame.erase(0, 1);
  return frame;
}

}  // namespace

AmclNodeParams readAmclParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  AmclNodeParams p;
  AmclParams& f = p.filter;
  Reader r(pnh);
  r.integer("min_particles", &f.filter.min_particles);
  r.integer("max_particles", &f.filter.max_particles);
  r.number("kld_err", &f.filter.kld_err);
  r.number("kld_z", &f.filter.kld_z);
  r.number("recovery_alpha_slow", &f.filter.recovery_alpha_slow);
  r.number("recovery_alpha_fast", &f.filter.recovery_alpha_fast);
  r.number("update_min_d", &f.update_min_d);
  r.number("update_min_a", &f.update_min_a);
  r.integer("resample_interval", &f.resample_interval);
  r.flag("selective_resampling", &f.selective_resampling);
  std::string laser_model = "likelihood_field";
  r.text("laser_model_type", &laser_model);
  try {
    f.laser.type = laserModelTypeFromName(laser_model);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("parameter " + pnh.resolveName("laser_model_type") + " = '" +
                                laser_model + "': must be likelihood_field or beam");
  }
  r.integer("laser_max_beams", &f.laser.max_beams);
  r.number("laser_min_range", &f.laser.min_range);
  r.number("laser_max_range", &f.laser.max_range);
  r.number("laser_z_hit", &f.laser.z_hit);
  r.number("laser_z_short", &f.laser.z_short);
  r.number("laser_z_max", &f.laser.z_max);
  r.number("laser_z_rand", &f.laser.z_rand);
  r.number("laser_sigma_hit", &f.laser.sigma_hit);
  r.number("laser_lambda_short", &f.laser.lambda_short);
  r.number("laser_likelihood_max_dist", &f.laser.likelihood_max_dist);
  r.flag("laser_max_range_free", &f.laser.max_range_free);
  const bool has_unknown_is_obstacle =
      r.flag("laser_unknown_is_obstacle", &f.laser.unknown_is_obstacle);
  std::string odom_model = "diff";
  r.text("odom_model_type", &odom_model);
  if (odom_model != "diff")
    throw std::invalid_argument("parameter " + pnh.resolveName("odom_model_type") + " = '" +
                                odom_model + "': only diff is supported (differential drive)");
  r.number("odom_alpha1", &f.odom.alpha1);
  r.number("odom_alpha2", &f.odom.alpha2);
  r.number("odom_alpha3", &f.odom.alpha3);
  r.number("odom_alpha4", &f.odom.alpha4);
  r.number("odom_scale_sd_trans", &f.odom.scale_sd_trans);
  r.number("odom_scale_sd_rot", &f.odom.scale_sd_rot);
  r.number("initial_cov_xx", &f.initial_cov[0]);
  r.number("initial_cov_yy", &f.initial_cov[4]);
  r.number("initial_cov_aa", &f.initial_cov[8]);
  r.text("global_frame_id", &p.global_frame_id);
  r.text("odom_frame_id", &p.odom_frame_id);
  r.text("base_frame_id", &p.base_frame_id);
  p.global_frame_id = stripSlash(p.global_frame_id);
  p.odom_frame_id = stripSlash(p.odom_frame_id);
  p.base_frame_id = stripSlash(p.base_frame_id);
  r.flag("tf_broadcast", &p.tf_broadcast);
  r.number("transform_tolerance", &p.transform_tolerance);
  if (!(p.transform_tolerance >= 0.0))
    throw std::invalid_argument("parameter " + pnh.resolveName("transform_tolerance") + " = " +
                                std::to_string(p.transform_tolerance) + ": must be >= 0");
  r.integer("seed", &p.seed);
  r.text("world_file", &p.world_file);
  p.world_robot = stripSlash(nh.getNamespace());
  r.text("world_robot", &p.world_robot);

  // The initial pose: amcl's parameters, else the robot's start in the world file; unknown
  // cells are obstacles when the parameter says so, else when the world file's laser stops at
  // them.
  const bool has_x = r.number("initial_pose_x", &f.initial_pose.x);
  const bool has_y = r.number("initial_pose_y", &f.initial_pose.y);
  const bool has_a = r.number("initial_pose_a", &f.initial_pose.theta);
  if (!p.world_file.empty()) {
    const world::WorldConfig world = world::parseWorldFile(p.world_file);
    if (!has_unknown_is_obstacle) f.laser.unknown_is_obstacle = world.unknown_is_solid;
    bool found = has_x || has_y || has_a;
    for (const world::RobotConfig& robot : world.robots)
      if (!(has_x || has_y || has_a) && robot.name == p.world_robot) {
        f.initial_pose = robot.start;
        found = true;
      }
    if (!found)
      throw std::invalid_argument("parameter " + pnh.resolveName("world_robot") + " = '" +
                                  p.world_robot + "': no such robot in " + p.world_file);
  }
  try {
    checkAmclParams(f);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("parameter " + pnh.resolveName("") + "/" + e.what());
  }
  return p;
}

}  // namespace localization
}  // namespace leader_follower
