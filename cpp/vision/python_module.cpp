#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include "leader_follower/vision/detector.hpp"
#include "leader_follower/vision/renderer.hpp"
#include "leader_follower/world/course_marker.hpp"
#include "leader_follower/world/waffle.hpp"

namespace py = pybind11;
namespace lf = leader_follower;
namespace lv = leader_follower::vision;
namespace lw = leader_follower::world;

namespace {

Eigen::Isometry3d isometry(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d t;
  t.matrix() = m;
  return t;
}

py::array_t<uint8_t> toArray(const cv::Mat& image) {
  py::array_t<uint8_t> out({image.rows, image.cols, image.channels()});
  for (int r = 0; r < image.rows; ++r)
    std::copy(image.ptr<uint8_t>(r), image.ptr<uint8_t>(r) + image.cols * image.channels(),
              out.mutable_data(r));
  return out;
}

cv::Mat fromArray(const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2 && !(a.ndim() == 3 && (a.shape(2) == 1 || a.shape(2) == 3)))
    throw std::invalid_argument("image must be HxW or HxWx3 uint8");
  const int channels = a.ndim() == 3 ? static_cast<int>(a.shape(2)) : 1;
  return cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC(channels),
                 const_cast<uint8_t*>(a.data()))
      .clone();
}

class PyRenderer {
 public:
  PyRenderer(const std::string& map_yaml, const std::string& appearance_yaml, bool unknown_is_solid)
      : renderer_(lf::loadOccupancyMap(map_yaml),
                  lv::parseAppearance(YAML::Load(appearance_yaml), "<appearance>"),
                  unknown_is_solid) {}
  explicit PyRenderer(const lv::WorldView& view)
      : renderer_(lf::loadOccupancyMap(view.map_yaml), view.appearance, view.unknown_is_solid) {}

  py::array_t<uint8_t> render(const std::vector<std::pair<std::string, Eigen::Matrix4d>>& robots,
                              const std::vector<lv::MarkerPlate>& plates,
                              const Eigen::Matrix4d& camera_in_map, const lv::PinholeCamera& camera,
                              const std::string& skip_robot, const Eigen::Vector3d& linear,
                              const Eigen::Vector3d& angular) {
    lv::Scene scene;
    for (const auto& [name, pose] : robots) scene.robots.push_back({name, isometry(pose)});
    scene.plates = plates;
    {
      py::gil_scoped_release release;
      renderer_.render(scene, isometry(camera_in_map), camera, skip_robot, &image_,
                       lv::CameraMotion{linear, angular});
    }
    return toArray(image_);
  }

  lv::Renderer& get() { return renderer_; }

 private:
  lv::Renderer renderer_;
  cv::Mat image_;
};

std::unique_ptr<lv::FiducialDetector> makeDetector(int dictionary, double fiducial_len,
                                                   const std::string& ignore_fiducials,
                                                   const std::string& fiducial_len_override,
                                                   bool do_pose_estimation, bool track_regions) {
  lv::DetectorConfig config;
  config.dictionary = dictionary;
  config.fiducial_len = fiducial_len;
  config.ignore_fiducials = lv::parseIgnoreFiducials(ignore_fiducials);
  config.fiducial_len_override = lv::parseFiducialLenOverride(fiducial_len_override);
  config.do_pose_estimation = do_pose_estimation;
  config.track_regions = track_regions;
  return std::make_unique<lv::FiducialDetector>(config);
}

}  // namespace

PYBIND11_MODULE(_vision, m) {
  m.doc() = "ROS-free core of leader_follower's camera: the renderer and the ArUco detector.";
  // One Python type for the C++ ConfigError: _core registers it, _vision re-exports it.
  m.attr("ConfigError") = py::module_::import("leader_follower._core").attr("ConfigError");

  py::class_<lv::PinholeCamera>(m, "PinholeCamera")
      .def_static("from_hfov", &lv::PinholeCamera::fromHorizontalFov, py::arg("width"),
                  py::arg("height"), py::arg("hfov") = lw::waffle::kCameraHfov)
      .def_readwrite("width", &lv::PinholeCamera::width)
      .def_readwrite("height", &lv::PinholeCamera::height)
      .def_readwrite("fx", &lv::PinholeCamera::fx)
      .def_readwrite("fy", &lv::PinholeCamera::fy)
      .def_readwrite("cx", &lv::PinholeCamera::cx)
      .def_readwrite("cy", &lv::PinholeCamera::cy)
      .def_readwrite("distortion", &lv::PinholeCamera::distortion);

  py::class_<lv::MarkerPlate>(m, "MarkerPlate")
      .def(py::init([](const std::string& robot, const Eigen::Matrix4d& offset, int dictionary,
                       int marker_id, double size, double border) {
             return lv::MarkerPlate{robot, isometry(offset), dictionary, marker_id, size, border};
           }),
           py::arg("robot"), py::arg("offset"),
           py::arg("dictionary") = lw::course_marker::kDictionary,
           py::arg("marker_id") = lw::course_marker::kMarkerId,
           py::arg("size") = lw::course_marker::kSize,
           py::arg("border") = lw::course_marker::kBorder)
      .def_readwrite("robot", &lv::MarkerPlate::robot)
      .def_readwrite("marker_id", &lv::MarkerPlate::marker_id)
      .def_readwrite("size", &lv::MarkerPlate::size)
      .def_readwrite("border", &lv::MarkerPlate::border);

  m.def(
      "camera_motion",
      [](const Eigen::Matrix4d& camera_in_map, const Eigen::Vector3d& body_position,
         const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
        const lv::CameraMotion m =
            lv::cameraMotion(isometry(camera_in_map), body_position, linear, angular);
        return py::make_tuple(m.linear, m.angular);
      },
      py::arg("camera_in_map"), py::arg("body_position"), py::arg("linear"), py::arg("angular"),
      "(linear, angular) of the optical frame, in it, for a body moving at linear (m/s, map) "
      "and angular (rad/s, map).");
  m.def(
      "waffle_camera_mount", []() { return lv::waffleCameraMount().matrix(); },
      "base_footprint -> camera_rgb_optical_frame of the Waffle, 4x4.");
  m.def(
      "upright_plate_offset",
      [](double x, double y, double z, double yaw) {
        return lv::uprightPlateOffset(x, y, z, yaw).matrix();
      },
      py::arg("x"), py::arg("y"), py::arg("z"), py::arg("yaw"));

  py::class_<PyRenderer>(m, "Renderer")
      .def(py::init<const std::string&, const std::string&, bool>(), py::arg("map_yaml"),
           py::arg("appearance_yaml") = "", py::arg("unknown_is_solid") = true)
      .def_static("from_world_file",
                  [](const std::string& path) {
                    return std::make_unique<PyRenderer>(lv::loadWorldView(path));
                  })
      .def("render", &PyRenderer::render, py::arg("robots"), py::arg("plates"),
           py::arg("camera_in_map"), py::arg("camera"), py::arg("skip_robot") = "",
           py::arg("linear") = Eigen::Vector3d::Zero(),
           py::arg("angular") = Eigen::Vector3d::Zero(),
           "Render RGB (HxWx3 uint8); robots: [(name, 4x4 base_footprint pose in map)]; linear "
           "(m/s) and angular (rad/s): the camera's own velocity in its optical frame.")
      .def(
          "set_effects",
          [](PyRenderer& r, double read_noise_sd, double shot_noise_gain, double blur_sigma,
             double exposure_time, double vignetting, double brightness, double offset,
             bool auto_exposure, double exposure_target, double exposure_speed,
             double exposure_min_gain, double exposure_max_gain, unsigned seed) {
            lv::SensorEffects e;
            e.read_noise_sd = read_noise_sd;
            e.shot_noise_gain = shot_noise_gain;
            e.blur_sigma = blur_sigma;
            e.exposure_time = exposure_time;
            e.vignetting = vignetting;
            e.brightness = brightness;
            e.offset = offset;
            e.auto_exposure = auto_exposure;
            e.exposure_target = exposure_target;
            e.exposure_speed = exposure_speed;
            e.exposure_min_gain = exposure_min_gain;
            e.exposure_max_gain = exposure_max_gain;
            e.seed = seed;
            r.get().setEffects(e);
          },
          py::arg("read_noise_sd") = 0.0, py::arg("shot_noise_gain") = 0.0,
          py::arg("blur_sigma") = 0.0, py::arg("exposure_time") = 0.0, py::arg("vignetting") = 0.0,
          py::arg("brightness") = 1.0, py::arg("offset") = 0.0, py::arg("auto_exposure") = false,
          py::arg("exposure_target") = 0.45, py::arg("exposure_speed") = 0.3,
          py::arg("exposure_min_gain") = 0.25, py::arg("exposure_max_gain") = 4.0,
          py::arg("seed") = 1, "Sensor effects (SensorEffects; units in config/camera.yaml).")
      .def_property_readonly("exposure_gain",
                             [](PyRenderer& r) { return r.get().effects().exposureGain(); });

  py::class_<lv::FiducialDetection>(m, "FiducialDetection")
      .def_readonly("id", &lv::FiducialDetection::id)
      .def_property_readonly("corners",
                             [](const lv::FiducialDetection& d) {
                               py::array_t<double> out({4, 2});
                               for (int i = 0; i < 4; ++i) {
                                 out.mutable_at(i, 0) = d.corners[i].x;
                                 out.mutable_at(i, 1) = d.corners[i].y;
                               }
                               return out;
                             })
      .def_readonly("has_pose", &lv::FiducialDetection::has_pose)
      .def_readonly("translation", &lv::FiducialDetection::translation)
      .def_property_readonly("rotation",
                             [](const lv::FiducialDetection& d) {
                               return py::make_tuple(d.rotation.x(), d.rotation.y(), d.rotation.z(),
                                                     d.rotation.w());
                             })
      .def_property_readonly(
          "rotation_matrix",
          [](const lv::FiducialDetection& d) { return Eigen::Matrix3d(d.rotation); })
      .def_readonly("image_error", &lv::FiducialDetection::image_error)
      .def_readonly("object_error", &lv::FiducialDetection::object_error)
      .def_readonly("fiducial_area", &lv::FiducialDetection::fiducial_area)
      .def_readonly("ambiguous", &lv::FiducialDetection::ambiguous);

  py::class_<lv::FiducialDetector>(m, "Detector")
      .def(py::init(&makeDetector), py::arg("dictionary") = lw::course_marker::kDictionary,
           py::arg("fiducial_len") = lw::course_marker::kSize, py::arg("ignore_fiducials") = "",
           py::arg("fiducial_len_override") = "", py::arg("do_pose_estimation") = true,
           py::arg("track_regions") = true)
      .def(
          "detect",
          [](lv::FiducialDetector& d,
             const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& image,
             const lv::PinholeCamera* camera, double stamp, bool bgr) {
            const cv::Mat mat = fromArray(image);
            py::gil_scoped_release release;
            return d.detect(mat, camera, stamp, bgr);
          },
          py::arg("image"), py::arg("camera") = nullptr, py::arg("stamp") = 0.0,
          py::arg("bgr") = false)
      .def("reset", &lv::FiducialDetector::reset);
}
