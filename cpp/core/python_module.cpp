#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/world/course_marker.hpp"
#include "leader_follower/world/waffle.hpp"

namespace py = pybind11;
namespace lf = leader_follower;
namespace lw = leader_follower::world;

namespace {

// The robot model (world/waffle.hpp) as module attributes, for the Python side.
void defineWaffle(py::module_ m) {
  namespace w = lw::waffle;
  m.doc() = "The TurtleBot3 Waffle: geometry, limits and sensor mountings (SI units).";
  py::list footprint;
  for (const auto& p : w::kFootprint) footprint.append(py::make_tuple(p[0], p[1]));
  m.attr("footprint") = py::tuple(footprint);
  m.attr("rear_x") = w::kRearX;
  m.attr("front_x") = w::kFrontX;
  m.attr("half_width") = w::kHalfWidth;
  m.attr("wheel_separation") = w::kWheelSeparation;
  m.attr("wheel_radius") = w::kWheelRadius;
  m.attr("max_linear_speed") = w::kMaxLinearSpeed;
  m.attr("max_angular_speed") = w::kMaxAngularSpeed;
  m.attr("laser_in_base") = py::make_tuple(w::kLaserX, w::kLaserY, w::kBaseLinkZ + w::kLaserZ);
  m.attr("camera_in_base") = py::make_tuple(w::kCameraX, w::kCameraY, w::kBaseLinkZ + w::kCameraZ);
  m.attr("camera_hfov") = w::kCameraHfov;
  m.attr("camera_width") = w::kCameraWidth;
  m.attr("camera_height") = w::kCameraHeight;
  m.attr("camera_rate") = w::kCameraRate;
}

// The course marker (world/course_marker.hpp).
void defineCourseMarker(py::module_ m) {
  namespace c = lw::course_marker;
  m.doc() = "The course's ArUco marker on the leader (m, OpenCV dictionary number).";
  m.attr("dictionary") = c::kDictionary;
  m.attr("marker_id") = c::kMarkerId;
  m.attr("size") = c::kSize;
  m.attr("modules") = c::kModules;
  m.attr("border_modules") = c::kBorderModules;
  m.attr("border") = c::kBorder;
  m.attr("height") = c::kHeight;
  m.attr("front_x") = c::kFrontX;
  m.attr("back_x") = c::kBackX;
  m.attr("sides") = c::kSides;
  m.attr("side_x") = c::kSideX;
  m.attr("side_y") = c::kSideY;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "ROS-free core of leader_follower: maps, geometry and the robot model.";
  py::register_exception<lf::ConfigError>(m, "ConfigError", PyExc_ValueError);
  defineWaffle(m.def_submodule("waffle"));
  defineCourseMarker(m.def_submodule("course_marker"));

  py::class_<lf::OccupancyMap>(m, "OccupancyMap")
      .def_readonly("width", &lf::OccupancyMap::width)
      .def_readonly("height", &lf::OccupancyMap::height)
      .def_readonly("resolution", &lf::OccupancyMap::resolution)
      .def_readonly("origin_x", &lf::OccupancyMap::origin_x)
      .def_readonly("origin_y", &lf::OccupancyMap::origin_y)
      .def_readonly("origin_yaw", &lf::OccupancyMap::origin_yaw)
      .def("world_to_cell",
           [](const lf::OccupancyMap& map, double x, double y) -> py::object {
             int cx = 0, cy = 0;
             if (!map.worldToCell(x, y, &cx, &cy)) return py::none();
             return py::make_tuple(cx, cy);
           })
      .def("cell_to_world",
           [](const lf::OccupancyMap& map, int cx, int cy) {
             double x = 0, y = 0;
             map.cellToWorld(cx, cy, &x, &y);
             return py::make_tuple(x, y);
           })
      .def_property_readonly("data", [](const lf::OccupancyMap& map) {
        py::array_t<int8_t> grid({map.height, map.width});
        std::copy(map.data.begin(), map.data.end(), grid.mutable_data());
        return grid;
      });

  m.def("load_occupancy_map", &lf::loadOccupancyMap, py::arg("yaml_path"),
        "Load a map in map_server format; raises ConfigError naming file, key and value.");
  m.def("normalize_angle", &lf::normalizeAngle, py::arg("angle"));
  m.def("yaw_from_quaternion", &lf::yawFromQuaternion, py::arg("x"), py::arg("y"), py::arg("z"),
        py::arg("w"));
}
