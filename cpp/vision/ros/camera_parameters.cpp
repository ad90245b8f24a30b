#include "camera_parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace vision {
namespace {

class Reader {
 public:
  explicit Reader(const ros::NodeHandle& pnh) : pnh_(pnh) {}

  double number(const std::string& key, double fallback, double low, double high) const {
    XmlRpc::XmlRpcValue value;
    if (!pnh_.getParam(key, value)) return fallback;
    double x = 0.0;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      x = static_cast<double>(value);
    else if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
      x = static_cast<int>(value);
    else
      fail(key, value, "must be a number");
    if (!std::isfinite(x) || x < low || x > high) {
      std::ostringstream range;
      range << "must be between " << low << " and " << high;
      fail(key, value, range.str());
    }
    return x;
  }

  int integer(const std::string& key, int fallback, int low, int high) const {
    const double x = number(key, fallback, low, high);
    if (x != std::floor(x)) fail(key, x, "must be a whole number");
    return static_cast<int>(x);
  }

  bool flag(const std::string& key, bool fallback) const {
    XmlRpc::XmlRpcValue value;
    if (!pnh_.getParam(key, value)) return fallback;
    if (value.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
      fail(key, value, "must be true or false");
    return static_cast<bool>(value);
  }

  std::string text(const std::string& key) const {
    XmlRpc::XmlRpcValue value;
    if (!pnh_.getParam(key, value)) fail(key, std::string(), "is not set");
    if (value.getType() != XmlRpc::XmlRpcValue::TypeString ||
        static_cast<std::string>(value).empty())
      fail(key, value, "must be a file path");
    return static_cast<std::string>(value);
  }

  std::array<double, 5> distortion(const std::string& key,
                                   const std::array<double, 5>& fallback) const {
    XmlRpc::XmlRpcValue value;
    if (!pnh_.getParam(key, value)) return fallback;
    if (value.getType() != XmlRpc::XmlRpcValue::TypeArray || value.size() != 5)
      fail(key, value, "must be [k1, k2, p1, p2, k3] (plumb_bob)");
    std::array<double, 5> d{};
    for (int i = 0; i < 5; ++i) {
      if (value[i].getType() == XmlRpc::XmlRpcValue::TypeDouble)
        d[i] = static_cast<double>(value[i]);
      else if (value[i].getType() == XmlRpc::XmlRpcValue::TypeInt)
        d[i] = static_cast<int>(value[i]);
      else
        fail(key, value, "must be [k1, k2, p1, p2, k3] (plumb_bob), numbers");
      if (!(std::abs(d[i]) <= 1.0)) fail(key, value, "each coefficient must be within [-1, 1]");
    }
    return d;
  }

  template <class T>
  [[noreturn]] void fail(const std::string& key, const T& value, const std::string& why) const {
    std::ostringstream line;
    line << "camera: parameter " << pnh_.resolveName(key) << " = '" << value << "': " << why;
    throw std::runtime_error(line.str());
  }

 private:
  const ros::NodeHandle& pnh_;
};

}  // namespace

CameraParameters readCameraParameters(const ros::NodeHandle& pnh) {
  const Reader r(pnh);
  CameraParameters p;
  p.world_file = r.text("world_file");
  namespace waffle = world::waffle;
  const int width = r.integer("width", waffle::kCameraWidth, 16, 8192);
  const int height = r.integer("height", waffle::kCameraHeight, 16, 8192);
  p.camera = PinholeCamera::fromHorizontalFov(width, height,
                                              r.number("hfov", waffle::kCameraHfov, 0.1, 3.0));
  p.timing.rate = r.number("rate", waffle::kCameraRate, 0.1, 1000.0);
  p.effects_on = r.flag("effects", true);
  const int seed = r.integer("seed", 0, 0, 1 << 30);
  // Read every key either way, so a bad value is reported even with the effects off.
  const std::array<double, 5> distortion =
      r.distortion("distortion", {-0.08, 0.04, 0.0005, -0.0005, 0.0});
  SensorEffects e;
  e.read_noise_sd = r.number("read_noise_sd", 2.0, 0.0, 100.0);
  e.shot_noise_gain = r.number("shot_noise_gain", 0.06, 0.0, 10.0);
  e.blur_sigma = r.number("blur_sigma", 0.0, 0.0, 20.0);
  e.exposure_time = r.number("exposure_time", 0.02, 0.0, 0.2);
  e.vignetting = r.number("vignetting", 0.3, 0.0, 0.95);
  e.brightness = r.number("brightness", 1.0, 0.0, 10.0);
  e.offset = r.number("brightness_offset", 0.0, -255.0, 255.0);
  e.auto_exposure = r.flag("auto_exposure", true);
  e.exposure_target = r.number("exposure_target", 0.45, 0.02, 0.98);
  e.exposure_speed = r.number("exposure_speed", 0.3, 0.0, 1.0);
  e.exposure_min_gain = r.number("exposure_min_gain", 0.25, 0.01, 100.0);
  e.exposure_max_gain = r.number("exposure_max_gain", 4.0, 0.01, 100.0);
  if (e.exposure_max_gain < e.exposure_min_gain)
    r.fail("exposure_max_gain", e.exposure_max_gain, "must be at least exposure_min_gain");
  e.seed = static_cast<unsigned>(2 * seed + 1);
  FrameTiming t = p.timing;
  t.jitter_sd = r.number("jitter_sd", 0.002, 0.0, 1.0);
  t.drop_rate = r.number("drop_rate", 0.01, 0.0, 0.9);
  t.latency = r.number("latency", 0.03, 0.0, 5.0);
  t.latency_sd = r.number("latency_sd", 0.003, 0.0, 1.0);
  t.seed = static_cast<unsigned>(2 * seed + 2);
  if (p.effects_on) {
    p.camera.distortion = distortion;
    p.effects = e;
    p.timing = t;
  }
  return p;
}

}  // namespace vision
}  // namespace leader_follower
