#include "leader_follower/core/occupancy_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "leader_follower/core/atomic_file.hpp"
#include "leader_follower/core/config_error.hpp"

namespace leader_follower {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kMapKeys = {"image",           "resolution",  "origin", "negate",
                                        "occupied_thresh", "free_thresh", "mode"};

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  std::ostringstream out;
  out << node;
  return out.str();
}

double readNumber(const YAML::Node& root, const std::string& file, const std::string& key) {
  const YAML::Node node = root[key];
  if (!node) throw ConfigError(file, key, "", "missing key");
  try {
    const double value = node.as<double>();
    if (!std::isfinite(value)) throw ConfigError(file, key, scalarText(node), "must be finite");
    return value;
  } catch (const YAML::Exception&) {
    throw ConfigError(file, key, scalarText(node), "must be a number");
  }
}

}  // namespace

bool OccupancyMap::worldToCell(double x, double y, int* cx, int* cy) const {
  const double c = std::cos(origin_yaw), s = std::sin(origin_yaw);
  const double dx = x - origin_x, dy = y - origin_y;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  *cx = static_cast<int>(std::floor(lx / resolution));
  *cy = static_cast<int>(std::floor(ly / resolution));
  return inBounds(*cx, *cy);
}

void OccupancyMap::cellToWorld(int cx, int cy, double* x, double* y) const {
  const double lx = (cx + 0.5) * resolution, ly = (cy + 0.5) * resolution;
  const double c = std::cos(origin_yaw), s = std::sin(origin_yaw);
  *x = origin_x + c * lx - s * ly;
  *y = origin_y + s * lx + c * ly;
}

MapMetadata readMapMetadata(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(yaml_path, "(file)", "", "cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError(yaml_path, "(file)", "", std::string("is not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw ConfigError(yaml_path, "(file)", "", "must be a YAML mapping");
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (!kMapKeys.count(key)) throw ConfigError(yaml_path, key, "", "unknown key");
  }

  MapMetadata meta;
  meta.yaml_path = yaml_path;
  const YAML::Node image = root["image"];
  if (!image) throw ConfigError(yaml_path, "image", "", "missing key");
  if (!image.IsScalar() || image.Scalar().empty())
    throw ConfigError(yaml_path, "image", scalarText(image), "must be a file name");
  fs::path image_path(image.Scalar());
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  meta.image_path = image_path.string();

  meta.resolution = readNumber(root, yaml_path, "resolution");
  if (meta.resolution <= 0.0)
    throw ConfigError(yaml_path, "resolution", scalarText(root["resolution"]), "must be > 0");

  const YAML::Node origin = root["origin"];
  if (!origin) throw ConfigError(yaml_path, "origin", "", "missing key");
  if (!origin.IsSequence() || origin.size() != 3)
    throw ConfigError(yaml_path, "origin", scalarText(origin), "must be [x, y, yaw]");
  for (int i = 0; i < 3; ++i) {
    try {
      meta.origin[i] = origin[i].as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(yaml_path, "origin[" + std::to_string(i) + "]", scalarText(origin[i]),
                        "must be a number");
    }
    if (!std::isfinite(meta.origin[i]))
      throw ConfigError(yaml_path, "origin[" + std::to_string(i) + "]", scalarText(origin[i]),
                        "must be finite");
  }

  if (root["negate"]) {
    const YAML::Node negate = root["negate"];
    const std::string text = scalarText(negate);
    if (text == "0" || text == "false")
      meta.negate = false;
    else if (text == "1" || text == "true")
      meta.negate = true;
    else
      throw ConfigError(yaml_path, "negate", text, "must be 0 or 1");
  }
  meta.occupied_thresh = readNumber(root, yaml_path, "occupied_thresh");
  meta.free_thresh = readNumber(root, yaml_path, "free_thresh");
  if (meta.occupied_thresh <= 0.0 || meta.occupied_thresh > 1.0)
    throw ConfigError(yaml_path, "occupied_thresh", scalarText(root["occupied_thresh"]),
                      "must be in (0, 1]");
  if (meta.free_thresh < 0.0 || meta.free_thresh >= meta.occupied_thresh)
    throw ConfigError(yaml_path, "free_thresh", scalarText(root["free_thresh"]),
                      "must be in [0, occupied_thresh)");

  if (root["mode"]) {
    const std::string mode = scalarText(root["mode"]);
    if (mode == "trinary")
      meta.mode = MapMode::kTrinary;
    else if (mode == "scale")
      meta.mode = MapMode::kScale;
    else if (mode == "raw")
      meta.mode = MapMode::kRaw;
    else
      throw ConfigError(yaml_path, "mode", mode, "must be trinary, scale or raw");
  }
  return meta;
}

OccupancyMap occupancyFromImage(const std::vector<uint8_t>& pixels, int width, int height,
                                const MapMetadata& meta) {
  return occupancyFromImage(pixels, std::vector<uint8_t>(), width, height, meta);
}

OccupancyMap occupancyFromImage(const std::vector<uint8_t>& pixels,
                                const std::vector<uint8_t>& alpha, int width, int height,
                                const MapMetadata& meta) {
  OccupancyMap map;
  map.width = width;
  map.height = height;
  map.resolution = meta.resolution;
  map.origin_x = meta.origin[0];
  map.origin_y = meta.origin[1];
  map.origin_yaw = meta.origin[2];
  map.data.assign(static_cast<size_t>(width) * height, OccupancyMap::kUnknown);
  for (int row = 0; row < height; ++row) {
    const int cy = height - 1 - row;
    for (int cx = 0; cx < width; ++cx) {
      const size_t pixel = static_cast<size_t>(row) * width + cx;
      double grey = pixels[pixel];
      if (meta.negate) grey = 255.0 - grey;
      int8_t& cell = map.data[static_cast<size_t>(cy) * width + cx];
      if (meta.mode == MapMode::kRaw) {
        cell = static_cast<int8_t>(static_cast<int>(grey));
        continue;
      }
      const double occupancy = (255.0 - grey) / 255.0;
      const bool opaque = alpha.empty() || alpha[pixel] == 255;
      if (occupancy > meta.occupied_thresh) {
        cell = OccupancyMap::kOccupied;
      } else if (occupancy < meta.free_thresh) {
        cell = OccupancyMap::kFree;
      } else if (meta.mode == MapMode::kTrinary || !opaque) {
        cell = OccupancyMap::kUnknown;
      } else {
        const double ratio =
            (occupancy - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
        cell = static_cast<int8_t>(1 + 98 * ratio);
      }
    }
  }
  return map;
}

OccupancyMap loadOccupancyMap(const std::string& yaml_path) {
  const MapMetadata meta = readMapMetadata(yaml_path);
  if (!fs::exists(meta.image_path))
    throw ConfigError(yaml_path, "image", meta.image_path, "file not found");
  const cv::Mat image = cv::imread(meta.image_path, cv::IMREAD_UNCHANGED);
  if (image.empty())
    throw ConfigError(yaml_path, "image", meta.image_path,
                      "cannot be decoded (supported: PGM, PNG, BMP, JPEG)");
  if (image.depth() != CV_8U)
    throw ConfigError(yaml_path, "image", meta.image_path, "must have 8-bit channels");
  const int channels = image.channels();
  const int colour_channels = (channels == 2 || channels == 4) ? channels - 1 : channels;
  std::vector<uint8_t> grey(static_cast<size_t>(image.cols) * image.rows);
  std::vector<uint8_t> alpha;
  if (colour_channels != channels) alpha.resize(grey.size());
  for (int row = 0; row < image.rows; ++row) {
    const uint8_t* src = image.ptr<uint8_t>(row);
    for (int col = 0; col < image.cols; ++col) {
      const uint8_t* px = src + static_cast<size_t>(col) * channels;
      int sum = 0;
      for (int k = 0; k < colour_channels; ++k) sum += px[k];
      const size_t index = static_cast<size_t>(row) * image.cols + col;
      grey[index] = static_cast<uint8_t>(sum / colour_channels);
      if (!alpha.empty()) alpha[index] = px[channels - 1];
    }
  }
  return occupancyFromImage(grey, alpha, image.cols, image.rows, meta);
}

void saveOccupancyMap(const OccupancyMap& map, const std::string& yaml_path) {
  const fs::path yaml(yaml_path);
  const fs::path pgm = fs::path(yaml).replace_extension(".pgm");
  std::ostringstream image;
  image << "P5\n# CREATOR: leader_follower " << map.resolution << " m/pix\n"
        << map.width << " " << map.height << "\n255\n";
  for (int row = 0; row < map.height; ++row) {
    const int cy = map.height - 1 - row;
    for (int cx = 0; cx < map.width; ++cx) {
      const int8_t v = map.at(cx, cy);
      const char grey = v == OccupancyMap::kFree ? static_cast<char>(254)
                        : (v >= 65)              ? static_cast<char>(0)
                                                 : static_cast<char>(205);
      image.put(grey);
    }
  }
  writeFileAtomically(pgm.string(), image.str());
  std::ostringstream meta;
  meta.setf(std::ios::fixed);
  meta.precision(6);
  meta << "image: " << pgm.filename().string() << "\nresolution: " << map.resolution
       << "\norigin: [" << map.origin_x << ", " << map.origin_y << ", " << map.origin_yaw
       << "]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n";
  writeFileAtomically(yaml_path, meta.str());
}

}  // namespace leader_follower
