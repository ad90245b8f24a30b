#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"

namespace py = pybind11;
namespace lf = leader_follower;

PYBIND11_MODULE(_core, m) {
  m.doc() = "ROS-free core of leader_follower: maps and geometry.";
  py::register_exception<lf::ConfigError>(m, "ConfigError", PyExc_ValueError);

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
