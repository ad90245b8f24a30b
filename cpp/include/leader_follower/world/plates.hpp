#pragma once

#include <string>
#include <vector>

namespace leader_follower {
namespace world {

// A flat ArUco marker plate fixed to a robot frame (msg/MarkerPlate.msg without ROS).
struct Plate {
  std::string name;
  std::string parent_frame;              // "<robot>_tf/<frame>", no leading slash
  double position[3] = {0, 0, 0};        // m, in parent_frame
  double orientation[4] = {0, 0, 0, 1};  // quaternion x, y, z, w (normalised on attach)
  int dictionary = 0;                    // OpenCV predefined dictionary number
  int marker_id = 0;
  double size = 0.0;    // m, black square side
  double border = 0.0;  // m, white border width
};

// Number of markers in an OpenCV predefined dictionary, 0 for an unknown number.
int dictionarySize(int dictionary);

// The plates attached to robots. attach/detach return "" on success, else the reason.
class PlateRegistry {
 public:
  explicit PlateRegistry(std::vector<std::string> robots) : robots_(std::move(robots)) {}

  std::string attach(Plate plate);
  std::string detach(const std::string& name);
  const std::vector<Plate>& plates() const { return plates_; }
  void clear() { plates_.clear(); }

  // "" if frame is "<robot>_tf/<frame of the Waffle>" of a known robot, else the reason.
  std::string checkFrame(const std::string& frame) const;

 private:
  std::vector<std::string> robots_;
  std::vector<Plate> plates_;
};

}  // namespace world
}  // namespace leader_follower
