#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/localization/amcl.hpp"

namespace py = pybind11;
namespace lf = leader_follower;
namespace loc = leader_follower::localization;

namespace {

// amcl's parameter names (as on the ROS node) from keyword arguments; an unknown key is a
// ValueError.
loc::AmclParams paramsFromKwargs(const py::kwargs& kwargs) {
  loc::AmclParams p;
  const std::map<std::string, double*> numbers = {
      {"kld_err", &p.filter.kld_err},
      {"kld_z", &p.filter.kld_z},
      {"recovery_alpha_slow", &p.filter.recovery_alpha_slow},
      {"recovery_alpha_fast", &p.filter.recovery_alpha_fast},
      {"laser_min_range", &p.laser.min_range},
      {"laser_max_range", &p.laser.max_range},
      {"laser_z_hit", &p.laser.z_hit},
      {"laser_z_short", &p.laser.z_short},
      {"laser_z_max", &p.laser.z_max},
      {"laser_z_rand", &p.laser.z_rand},
      {"laser_sigma_hit", &p.laser.sigma_hit},
      {"laser_lambda_short", &p.laser.lambda_short},
      {"laser_likelihood_max_dist", &p.laser.likelihood_max_dist},
      {"odom_alpha1", &p.odom.alpha1},
      {"odom_alpha2", &p.odom.alpha2},
      {"odom_alpha3", &p.odom.alpha3},
      {"odom_alpha4", &p.odom.alpha4},
      {"odom_scale_sd_trans", &p.odom.scale_sd_trans},
      {"odom_scale_sd_rot", &p.odom.scale_sd_rot},
      {"update_min_d", &p.update_min_d},
      {"update_min_a", &p.update_min_a},
      {"initial_pose_x", &p.initial_pose.x},
      {"initial_pose_y", &p.initial_pose.y},
      {"initial_pose_a", &p.initial_pose.theta},
      {"initial_cov_xx", &p.initial_cov[0]},
      {"initial_cov_yy", &p.initial_cov[4]},
      {"initial_cov_aa", &p.initial_cov[8]}};
  const std::map<std::string, int*> integers = {{"min_particles", &p.filter.min_particles},
                                                {"max_particles", &p.filter.max_particles},
                                                {"laser_max_beams", &p.laser.max_beams},
                                                {"resample_interval", &p.resample_interval}};
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (numbers.count(key)) {
      *numbers.at(key) = item.second.cast<double>();
    } else if (integers.count(key)) {
      *integers.at(key) = item.second.cast<int>();
    } else if (key == "selective_resampling") {
      p.selective_resampling = item.second.cast<bool>();
    } else if (key == "laser_unknown_is_obstacle") {
      p.laser.unknown_is_obstacle = item.second.cast<bool>();
    } else if (key == "laser_max_range_free") {
      p.laser.max_range_free = item.second.cast<bool>();
    } else if (key == "laser_model_type") {
      p.laser.type = loc::laserModelTypeFromName(item.second.cast<std::string>());
    } else if (key == "odom_model_type") {
      if (item.second.cast<std::string>() != "diff")
        throw py::value_error("odom_model_type: only 'diff' is supported");
    } else {
      throw py::value_error("unknown parameter '" + key + "'");
    }
  }
  return p;
}

lf::Pose2D poseOf(const py::sequence& s) {
  if (py::len(s) != 3) throw py::value_error("a pose is (x, y, yaw)");
  return {s[0].cast<double>(), s[1].cast<double>(), s[2].cast<double>()};
}

py::tuple poseTuple(const lf::Pose2D& p) { return py::make_tuple(p.x, p.y, p.theta); }

}  // namespace

PYBIND11_MODULE(_localization, m) {
  m.doc() =
      "The ROS-free core of leader_follower's amcl: KLD-sampling augmented MCL on a laser "
      "likelihood field (or beam model) with the odometry motion model.";
  m.def("kld_sample_count", &loc::kldSampleCount, py::arg("bins"), py::arg("kld_err"),
        py::arg("kld_z"));
  m.def(
      "distance_field",
      [](const std::string& map_yaml, double max_distance, bool unknown_is_obstacle) {
        const loc::DistanceField field(lf::loadOccupancyMap(map_yaml), max_distance,
                                       unknown_is_obstacle);
        py::array_t<float> out({field.height(), field.width()});
        std::copy(field.data().begin(), field.data().end(), out.mutable_data());
        return out;
      },
      py::arg("map_yaml"), py::arg("max_distance"), py::arg("unknown_is_obstacle") = false,
      "distance (m) from each cell to the nearest obstacle surface, rows from the map origin");

  py::class_<loc::Amcl>(m, "Amcl")
      .def(py::init([](const std::string& map_yaml, uint64_t seed, const py::kwargs& kwargs) {
             return loc::Amcl(paramsFromKwargs(kwargs), lf::loadOccupancyMap(map_yaml), seed);
           }),
           py::arg("map_yaml"), py::arg("seed") = 0,
           "a filter on a map_server map; keyword arguments are amcl's parameters")
      .def(
          "set_initial_pose",
          [](loc::Amcl& a, const py::sequence& pose, double cov_xx, double cov_yy, double cov_aa) {
            a.setInitialPose(poseOf(pose), {cov_xx, 0, 0, 0, cov_yy, 0, 0, 0, cov_aa});
          },
          py::arg("pose"), py::arg("cov_xx"), py::arg("cov_yy"), py::arg("cov_aa"))
      .def("global_localization", &loc::Amcl::globalLocalization)
      .def("request_nomotion_update", &loc::Amcl::requestNoMotionUpdate)
      .def(
          "process_scan",
          [](loc::Amcl& a, const py::dict& scan, const py::sequence& odom,
             const py::sequence& laser_pose) {
            loc::LaserScan s;
            s.angle_min = scan["angle_min"].cast<double>();
            s.angle_increment = scan["angle_increment"].cast<double>();
            s.range_min = scan["range_min"].cast<double>();
            s.range_max = scan["range_max"].cast<double>();
            s.ranges = scan["ranges"].cast<std::vector<float>>();
            const lf::Pose2D o = poseOf(odom), l = poseOf(laser_pose);
            py::gil_scoped_release release;
            return a.processScan(s, o, l);
          },
          py::arg("scan"), py::arg("odom"), py::arg("laser_pose") = py::make_tuple(0.0, 0.0, 0.0),
          "one scan (a dict as World.scan returns) with the odometry pose at its time; True "
          "when the filter was updated")
      .def("estimate", [](const loc::Amcl& a) { return poseTuple(a.estimate().mean); })
      .def("estimate_covariance", [](const loc::Amcl& a) { return a.estimate().covariance; })
      .def("map_to_odom", [](const loc::Amcl& a) { return poseTuple(a.mapToOdom()); })
      .def_property_readonly("particle_count",
                             [](const loc::Amcl& a) { return a.filter().particles().size(); })
      .def("particles", [](const loc::Amcl& a) {
        const auto& ps = a.filter().particles();
        py::array_t<double> out({static_cast<py::ssize_t>(ps.size()), py::ssize_t{4}});
        auto r = out.mutable_unchecked<2>();
        for (size_t i = 0; i < ps.size(); ++i) {
          r(i, 0) = ps[i].pose.x;
          r(i, 1) = ps[i].pose.y;
          r(i, 2) = ps[i].pose.theta;
          r(i, 3) = ps[i].weight;
        }
        return out;
      });
}
