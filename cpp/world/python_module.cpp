#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>

#include "leader_follower/world/lockstep.hpp"
#include "leader_follower/world/world.hpp"

namespace py = pybind11;
namespace lfw = leader_follower::world;

namespace {

size_t robotOf(const lfw::World& world, const py::object& robot) {
  if (py::isinstance<py::str>(robot)) {
    const int index = world.robotIndex(robot.cast<std::string>());
    if (index < 0) throw py::key_error("unknown robot '" + robot.cast<std::string>() + "'");
    return static_cast<size_t>(index);
  }
  const long index = robot.cast<long>();
  if (index < 0 || static_cast<size_t>(index) >= world.robotCount())
    throw py::index_error("robot index " + std::to_string(index) + " out of range");
  return static_cast<size_t>(index);
}

py::tuple poseTuple(const leader_follower::Pose2D& pose) {
  return py::make_tuple(pose.x, pose.y, pose.theta);
}

py::dict scanDict(const lfw::LaserScan& scan) {
  py::dict out;
  out["tick"] = scan.tick;
  out["angle_min"] = scan.angle_min;
  out["angle_increment"] = scan.angle_increment;
  out["range_min"] = scan.range_min;
  out["range_max"] = scan.range_max;
  py::array_t<float> ranges(scan.ranges.size());
  std::copy(scan.ranges.begin(), scan.ranges.end(), ranges.mutable_data());
  out["ranges"] = ranges;
  return out;
}

}  // namespace

PYBIND11_MODULE(_world, m) {
  m.doc() =
      "The ROS-free Box2D world of leader_follower: build a world from a world file, "
      "command the robots, step the fixed physics tick and read poses, scans and contacts.";
  // ConfigError is registered by _core; re-export it so `_world.ConfigError` is the same class.
  m.attr("ConfigError") = py::module_::import("leader_follower._core").attr("ConfigError");

  py::class_<lfw::World>(m, "World")
      .def_static("from_file", &lfw::World::fromFile, py::arg("path"), py::arg("seed") = 0,
                  "Load a world file (config/worlds/*.yaml); raises ConfigError naming file, "
                  "key path and value.")
      .def_property_readonly("robots",
                             [](const lfw::World& w) {
                               std::vector<std::string> names;
                               for (size_t i = 0; i < w.robotCount(); ++i)
                                 names.push_back(w.robotName(i));
                               return names;
                             })
      .def_property_readonly("tick", &lfw::World::tick)
      .def_property_readonly("time", &lfw::World::time, "sim time, s")
      .def_property_readonly("dt", &lfw::World::dt, "s per physics tick")
      .def_property_readonly("contact_count", &lfw::World::contactCount)
      .def_property_readonly("static_rectangle_count", &lfw::World::staticRectangleCount)
      .def(
          "set_command",
          [](lfw::World& w, const py::object& robot, double v, double omega) {
            w.setCommand(robotOf(w, robot), v, omega);
          },
          py::arg("robot"), py::arg("v"), py::arg("w"),
          "cmd_vel: forward m/s and turn rad/s; clamped to the limits, held for "
          "cmd_vel_timeout s of sim time.")
      .def("step", &lfw::World::step, py::arg("ticks") = 1,
           py::call_guard<py::gil_scoped_release>())
      .def(
          "pose",
          [](const lfw::World& w, const py::object& r) { return poseTuple(w.pose(robotOf(w, r))); },
          py::arg("robot"), "ground truth (x, y, yaw) in map")
      .def(
          "odometry",
          [](const lfw::World& w, const py::object& r) {
            return poseTuple(w.odometry(robotOf(w, r)));
          },
          py::arg("robot"), "(x, y, yaw) in <robot>_tf/odom")
      .def(
          "velocity",
          [](const lfw::World& w, const py::object& r) {
            const auto twist = w.velocity(robotOf(w, r));
            return py::make_tuple(twist.v, twist.w);
          },
          py::arg("robot"), "ground-truth (v m/s, w rad/s) in base_footprint")
      .def(
          "scan_due",
          [](const lfw::World& w, const py::object& r) { return w.scanDue(robotOf(w, r)); },
          py::arg("robot"))
      .def(
          "scan",
          [](lfw::World& w, const py::object& r, bool see_robots) {
            return scanDict(w.scan(robotOf(w, r), see_robots));
          },
          py::arg("robot"), py::arg("see_robots") = true,
          "one laser sweep now: dict of angle_min, angle_increment, range_min, range_max, "
          "ranges (float32 array; +inf no return, -inf closer than range_min); "
          "see_robots=False: walls only")
      .def(
          "contacts",
          [](lfw::World& w) {
            py::list out;
            for (const auto& c : w.takeContacts()) {
              py::dict event;
              event["tick"] = c.tick;
              event["body_a"] = c.body_a;
              event["body_b"] = c.body_b;
              event["point"] = py::make_tuple(c.x, c.y);
              out.append(event);
            }
            return out;
          },
          "contacts that began since the last call")
      .def(
          "set_robot_pose",
          [](lfw::World& w, const py::object& r, double x, double y, double yaw) {
            const std::string error = w.setRobotPose(robotOf(w, r), {x, y, yaw});
            if (!error.empty()) throw py::value_error(error);
          },
          py::arg("robot"), py::arg("x"), py::arg("y"), py::arg("yaw"),
          "teleport; raises ValueError with the reason when the pose is not free")
      .def("reset", &lfw::World::reset);

  py::class_<lfw::LockstepGate>(
      m, "LockstepGate",
      "the wait set of lockstep simulation (docs/world.md, Lockstep); times in ns of sim time")
      .def(py::init<>())
      .def(
          "acknowledge",
          [](lfw::LockstepGate& g, const std::string& participant, int64_t stamp,
             const std::string& stream, int64_t next_due, const std::vector<std::string>& consumes,
             const std::vector<std::string>& produced, bool leaving, const std::string& node,
             const std::vector<std::string>& counted) {
            lfw::ParticipantAck ack;
            ack.participant = participant;
            ack.node = node.empty() ? participant : node;
            ack.stamp = stamp;
            ack.stream = stream;
            ack.next_due = next_due;
            ack.consumes = consumes;
            ack.produced = produced;
            ack.leaving = leaving;
            ack.counted = counted;
            return g.acknowledge(ack);
          },
          py::arg("participant"), py::arg("stamp"), py::arg("stream") = "",
          py::arg("next_due") = lfw::kNotDue, py::arg("consumes") = std::vector<std::string>{},
          py::arg("produced") = std::vector<std::string>{}, py::arg("leaving") = false,
          py::arg("node") = "", py::arg("counted") = std::vector<std::string>{},
          "True when the participant is new")
      .def("produced", &lfw::LockstepGate::produced, py::arg("stream"), py::arg("stamp"))
      .def("publish_blockers", &lfw::LockstepGate::publishBlockers)
      .def("stream_blockers", &lfw::LockstepGate::streamBlockers, py::arg("now"))
      .def("tick_blockers", &lfw::LockstepGate::tickBlockers, py::arg("now"))
      .def("next_due", &lfw::LockstepGate::nextDue, py::arg("after"), "-1: none")
      .def("keep_nodes", &lfw::LockstepGate::keepNodes, py::arg("alive"))
      .def("missing", &lfw::LockstepGate::missing, py::arg("expected"))
      .def("names", &lfw::LockstepGate::names);
}
