#include "leader_follower/world/plates.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace leader_follower {
namespace world {
namespace {

const char* const kRobotFrames[] = {"base_footprint", "base_link", "base_scan", "camera_rgb_frame",
                                    "camera_rgb_optical_frame"};

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

int dictionarySize(int dictionary) {
  // OpenCV's PredefinedDictionaryType: 4x4, 5x5, 6x6, 7x7 with 50/100/250/1000 markers,
  // then ARUCO_ORIGINAL and the four AprilTag families.
  static const int kSizes[] = {50,   100, 250, 1000, 50,   100,  250, 1000, 50,   100, 250,
                               1000, 50,  100, 250,  1000, 1024, 30,  35,   2320, 587};
  if (dictionary < 0 || dictionary >= static_cast<int>(sizeof(kSizes) / sizeof(kSizes[0])))
    return 0;
  return kSizes[dictionary];
}

std::string PlateRegistry::checkFrame(const std::string& frame) const {
  const std::string name = !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
  const size_t slash = name.find("_tf/");
  if (slash == std::string::npos)
    return "unknown frame '" + frame + "' (expected <robot>_tf/<frame>)";
  const std::string robot = name.substr(0, slash);
  const std::string link = name.substr(slash + 4);
  if (std::find(robots_.begin(), robots_.end(), robot) == robots_.end())
    return "unknown robot '" + robot + "' in frame '" + frame + "'";
  for (const char* known : kRobotFrames)
    if (link == known) return "";
  return "unknown frame '" + frame +
         "' (robot frames: base_footprint, base_link, base_scan, "
         "camera_rgb_frame, camera_rgb_optical_frame)";
}

std::string PlateRegistry::attach(Plate plate) {
  if (plate.name.empty()) return "the plate needs a name";
  for (const Plate& existing : plates_)
    if (existing.name == plate.name) return "an object named '" + plate.name + "' is attached";
  const std::string frame_error = checkFrame(plate.parent_frame);
  if (!frame_error.empty()) return frame_error;
  if (plate.parent_frame[0] == '/') plate.parent_frame = plate.parent_frame.substr(1);
  if (!(std::isfinite(plate.size) && plate.size > 0.0))
    return "size = " + number(plate.size) + ": must be > 0 m";
  if (!(std::isfinite(plate.border) && plate.border >= 0.0))
    return "border = " + number(plate.border) + ": must be >= 0 m";
  const int markers = dictionarySize(plate.dictionary);
  if (markers == 0)
    return "dictionary = " + std::to_string(plate.dictionary) +
           ": unknown OpenCV predefined dictionary (0..20)";
  if (plate.marker_id < 0 || plate.marker_id >= markers)
    return "marker_id = " + std::to_string(plate.marker_id) + ": dictionary " +
           std::to_string(plate.dictionary) + " has ids 0.." + std::to_string(markers - 1);
  for (double p : plate.position)
    if (!std::isfinite(p)) return "offset.position must be finite";
  double norm = 0.0;
  for (double q : plate.orientation) norm += q * q;
  norm = std::sqrt(norm);
  if (!std::isfinite(norm) || norm < 1e-9)
    return "offset.orientation must be a non-zero, finite quaternion";
  for (double& q : plate.orientation) q /= norm;
  plates_.push_back(plate);
  return "";
}

std::string PlateRegistry::detach(const std::string& name) {
  const auto it = std::find_if(plates_.begin(), plates_.end(),
                               [&](const Plate& plate) { return plate.name == name; });
  if (it == plates_.end()) return "no object named '" + name + "' is attached";
  plates_.erase(it);
  return "";
}

}  // namespace world
}  // namespace leader_follower
