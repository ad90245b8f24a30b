#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace leader_follower {

// An occupancy grid with nav_msgs/OccupancyGrid's conventions: row-major, row 0 at the
// origin (lowest y), values 0 free, 100 occupied, -1 unknown (or 0..100 in scale mode).
struct OccupancyMap {
  int width = 0;
  int height = 0;
  double resolution = 0.0;  // m per cell
  double origin_x = 0.0;    // m, map frame position of cell (0, 0)'s outer corner
  double origin_y = 0.0;
  double origin_yaw = 0.0;  // rad
  std::vector<int8_t> data;

  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;
  static constexpr int8_t kUnknown = -1;

  bool inBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  int8_t at(int cx, int cy) const { return data[static_cast<size_t>(cy) * width + cx]; }
  // World coordinates to a cell; false when outside the grid.
  bool worldToCell(double x, double y, int* cx, int* cy) const;
  // Centre of a cell in world coordinates.
  void cellToWorld(int cx, int cy, double* x, double* y) const;
};

enum class MapMode { kTrinary, kScale, kRaw };

// The map_server YAML fields, checked.
struct MapMetadata {
  std::string yaml_path;
  std::string image_path;  // resolved against the YAML's folder
  double resolution = 0.0;
  double origin[3] = {0.0, 0.0, 0.0};
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

// Reads and checks a map_server YAML file; throws ConfigError naming file, key and value.
MapMetadata readMapMetadata(const std::string& yaml_path);

// Converts an 8-bit grey image (row 0 = top) with map_server's semantics.
OccupancyMap occupancyFromImage(const std::vector<uint8_t>& pixels, int width, int height,
                                const MapMetadata& meta);
// The same with an alpha channel (empty = opaque): translucent cells are unknown in scale mode.
OccupancyMap occupancyFromImage(const std::vector<uint8_t>& pixels,
                                const std::vector<uint8_t>& alpha, int width, int height,
                                const MapMetadata& meta);

// Loads a map in map_server format (PGM or PNG plus its YAML), as map_server would.
OccupancyMap loadOccupancyMap(const std::string& yaml_path);

// Writes a map in map_saver's format (trinary PGM and YAML), each file atomically.
void saveOccupancyMap(const OccupancyMap& map, const std::string& yaml_path);

}  // namespace leader_follower
