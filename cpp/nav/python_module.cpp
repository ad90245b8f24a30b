#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/nav/grid_planner.hpp"
#include "leader_follower/nav/motion_check.hpp"
#include "leader_follower/nav/navigator.hpp"
#include "leader_follower/nav/unicycle.hpp"

namespace py = pybind11;
namespace lf = leader_follower;
namespace nav = leader_follower::nav;

namespace {

// Fills a parameter struct from keyword arguments; an unknown key is a ValueError.
template <typename Params>
Params fromKwargs(const py::kwargs& kwargs, const std::map<std::string, double Params::*>& numbers,
                  const std::map<std::string, bool Params::*>& flags = {}) {
  Params params;
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (numbers.count(key)) {
      params.*numbers.at(key) = item.second.cast<double>();
    } else if (flags.count(key)) {
      params.*flags.at(key) = item.second.cast<bool>();
    } else {
      throw py::value_error("unknown parameter '" + key + "'");
    }
  }
  return params;
}

nav::CostmapParams costmapParams(const py::kwargs& kwargs) {
  using P = nav::CostmapParams;
  return fromKwargs<P>(kwargs,
                       {{"inflation_radius", &P::inflation_radius},
                        {"cost_scaling_factor", &P::cost_scaling_factor},
                        {"obstacle_range", &P::obstacle_range},
                        {"raytrace_range", &P::raytrace_range},
                        {"footprint_padding", &P::footprint_padding},
                        {"scan_padding", &P::scan_padding}},
                       {{"track_unknown_space", &P::track_unknown_space},
                        {"marking", &P::marking},
                        {"clearing", &P::clearing},
                        {"footprint_clearing_enabled", &P::footprint_clearing_enabled}});
}

nav::PlannerParams plannerParams(const py::kwargs& kwargs) {
  using P = nav::PlannerParams;
  py::kwargs rest;
  int attempts = P().planning_attempts, milestones = P().roadmap_milestones;
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (key == "planning_attempts")
      attempts = item.second.cast<int>();
    else if (key == "roadmap_milestones")
      milestones = item.second.cast<int>();
    else
      rest[item.first] = item.second;
  }
  P params = fromKwargs<P>(rest, {{"plan_clearance", &P::plan_clearance},
                                  {"max_planning_time", &P::max_planning_time},
                                  {"roadmap_build_time", &P::roadmap_build_time},
                                  {"default_tolerance", &P::default_tolerance},
                                  {"path_resolution", &P::path_resolution},
                                  {"cost_weight", &P::cost_weight}});
  params.planning_attempts = attempts;
  params.roadmap_milestones = milestones;
  return params;
}

nav::ControllerParams controllerParams(const py::kwargs& kwargs) {
  using P = nav::ControllerParams;
  return fromKwargs<P>(kwargs, {{"max_vel_x", &P::max_vel_x},
                                {"min_vel_x", &P::min_vel_x},
                                {"max_vel_theta", &P::max_vel_theta},
                                {"min_in_place_vel_theta", &P::min_in_place_vel_theta},
                                {"acc_lim_x", &P::acc_lim_x},
                                {"acc_lim_theta", &P::acc_lim_theta},
                                {"xy_goal_tolerance", &P::xy_goal_tolerance},
                                {"yaw_goal_tolerance", &P::yaw_goal_tolerance},
                                {"lookahead_time", &P::lookahead_time},
                                {"min_lookahead_dist", &P::min_lookahead_dist},
                                {"max_lookahead_dist", &P::max_lookahead_dist},
                                {"rotate_to_heading_angle", &P::rotate_to_heading_angle},
                                {"slowdown_distance", &P::slowdown_distance},
                                {"min_speed_scale", &P::min_speed_scale},
                                {"sim_time", &P::sim_time}});
}

py::list toList(const nav::Path& path) {
  py::list out;
  for (const nav::Point2D& p : path) out.append(py::make_tuple(p.x, p.y));
  return out;
}

nav::Point2D toPoint(const std::pair<double, double>& p) { return {p.first, p.second}; }

const char* stateName(nav::NavState state) { return nav::navStateName(state); }

}  // namespace

PYBIND11_MODULE(_nav, m) {
  m.doc() = "ROS-free navigation of leader_follower: costmap, OMPL and grid planners, controller.";

  py::class_<nav::Costmap>(m, "Costmap")
      .def(py::init([](const std::string& yaml_path, const py::kwargs& kwargs) {
             return std::make_unique<nav::Costmap>(lf::loadOccupancyMap(yaml_path),
                                                   costmapParams(kwargs));
           }),
           py::arg("map_yaml"),
           "Costmap of a map_server map; keyword arguments as in config/navigation.yaml.")
      .def_property_readonly("width", &nav::Costmap::width)
      .def_property_readonly("height", &nav::Costmap::height)
      .def_property_readonly("resolution", &nav::Costmap::resolution)
      .def_property_readonly("inscribed_radius", &nav::Costmap::inscribedRadius)
      .def_property_readonly("circumscribed_radius", &nav::Costmap::circumscribedRadius)
      .def_property_readonly("laser_obstacle_count", &nav::Costmap::laserObstacleCount)
      .def("cell_to_world",
           [](const nav::Costmap& c, int cx, int cy) {
             double x = 0, y = 0;
             c.cellToWorld(cx, cy, &x, &y);
             return py::make_tuple(x, y);
           })
      .def("distance_at", &nav::Costmap::distanceAt)
      .def("cost_at", &nav::Costmap::costAt)
      .def("footprint_collides",
           [](const nav::Costmap& c, double x, double y, double theta) {
             const lf::Pose2D pose{x, y, theta};
             return c.footprintCollides(pose);
           })
      .def("update_laser",
           [](nav::Costmap& c, std::pair<double, double> origin,
              const std::vector<std::pair<double, double>>& ends, const std::vector<bool>& hits) {
             if (ends.size() != hits.size())
               throw py::value_error("ends and hits differ in length");
             std::vector<nav::Costmap::Beam> beams;
             for (size_t i = 0; i < ends.size(); ++i) beams.push_back({toPoint(ends[i]), hits[i]});
             c.updateLaser(toPoint(origin), beams);
           })
      .def(
          "clear_laser_obstacles",
          [](nav::Costmap& c, std::pair<double, double> center, double keep_radius) {
            c.clearLaserObstacles(toPoint(center), keep_radius);
          },
          py::arg("center") = std::make_pair(0.0, 0.0), py::arg("keep_radius") = 0.0)
      .def("occupancy_data", [](const nav::Costmap& c) {
        py::array_t<int8_t> grid({c.height(), c.width()});
        const std::vector<int8_t> data = c.toOccupancyData();
        std::copy(data.begin(), data.end(), grid.mutable_data());
        return grid;
      });

  py::class_<nav::GridPlanner>(m, "GridPlanner")
      .def(py::init<const nav::Costmap&, double>(), py::arg("costmap"), py::arg("clearance"),
           py::keep_alive<1, 2>())
      .def("plan",
           [](const nav::GridPlanner& g, std::pair<double, double> s, std::pair<double, double> e) {
             return toList(g.plan(toPoint(s), toPoint(e)));
           })
      .def("valid", &nav::GridPlanner::valid)
      .def("component_labels", [](const nav::GridPlanner& g) {
        return py::array_t<int>(static_cast<py::ssize_t>(g.componentLabels().size()),
                                g.componentLabels().data());
      });

  py::class_<nav::OmplPlanner>(m, "OmplPlanner")
      .def(py::init([](const nav::Costmap& costmap, const py::kwargs& kwargs) {
             return std::make_unique<nav::OmplPlanner>(costmap, plannerParams(kwargs));
           }),
           py::arg("costmap"), py::keep_alive<1, 2>())
      .def_property_readonly("clearance", &nav::OmplPlanner::clearance)
      .def("plan",
           [](nav::OmplPlanner& p, std::pair<double, double> s, std::pair<double, double> e) {
             const nav::PlanResult r = p.plan(toPoint(s), toPoint(e));
             py::dict out;
             out["ok"] = r.ok;
             out["error"] = r.error;
             out["path"] = toList(r.path);
             out["time"] = r.time;
             out["length"] = r.length;
             out["from_roadmap"] = r.from_roadmap;
             return out;
           });

  py::class_<nav::Navigator>(m, "Navigator")
      .def(py::init([](nav::Costmap& costmap, const py::dict& planner, const py::dict& controller) {
             py::kwargs p, c;
             for (const auto& item : planner) p[item.first] = item.second;
             for (const auto& item : controller) c[item.first] = item.second;
             return std::make_unique<nav::Navigator>(&costmap, plannerParams(p),
                                                     controllerParams(c), nav::NavigatorParams());
           }),
           py::arg("costmap"), py::arg("planner") = py::dict(), py::arg("controller") = py::dict(),
           py::keep_alive<1, 2>())
      .def("start",
           [](nav::Navigator& n, std::tuple<double, double, double> robot,
              std::tuple<double, double, double> goal, double now) {
             auto [rx, ry, rt] = robot;
             auto [gx, gy, gt] = goal;
             return n.start({rx, ry, rt}, {gx, gy, gt}, now);
           })
      .def("cancel", &nav::Navigator::cancel)
      .def("plan", [](const nav::Navigator& n) { return toList(n.plan()); })
      .def("update",
           [](nav::Navigator& n, std::tuple<double, double, double> robot, double now, double dt) {
             auto [x, y, t] = robot;
             const nav::NavStep step = n.update({x, y, t}, now, dt);
             py::dict out;
             out["v"] = step.cmd.v;
             out["w"] = step.cmd.w;
             out["state"] = stateName(step.state);
             out["text"] = step.text;
             out["tracking_error"] = step.tracking_error;
             return out;
           });

  py::class_<nav::MotionCheck>(m, "MotionCheck")
      .def(py::init<const nav::Costmap&>(), py::arg("costmap"), py::keep_alive<1, 2>())
      .def(
          "filter",
          [](const nav::MotionCheck& c, std::tuple<double, double, double> pose, double v, double w,
             double horizon) {
            auto [x, y, t] = pose;
            std::string reason;
            const nav::Twist out = c.filter({x, y, t}, {v, w}, horizon, &reason);
            return py::make_tuple(out.v, out.w, reason);
          },
          py::arg("pose"), py::arg("v"), py::arg("w"), py::arg("horizon"),
          "a cmd_vel_request as move_base forwards it: (v, w, reason)")
      .def("turn_free",
           [](const nav::MotionCheck& c, std::tuple<double, double, double> pose, double angle) {
             auto [x, y, t] = pose;
             return c.turnFree({x, y, t}, angle);
           });

  // Where the laser sits in base_footprint (the robot model), for feeding scans.
  m.attr("LASER_OFFSET") =
      py::make_tuple(leader_follower::world::kLaserOffsetX, leader_follower::world::kLaserOffsetY);

  m.def(
      "integrate_unicycle",
      [](std::tuple<double, double, double> pose, double v, double w, double dt) {
        auto [x, y, t] = pose;
        const lf::Pose2D p = nav::integrateUnicycle({x, y, t}, {v, w}, dt);
        return py::make_tuple(p.x, p.y, p.theta);
      },
      py::arg("pose"), py::arg("v"), py::arg("w"), py::arg("dt"));
}
