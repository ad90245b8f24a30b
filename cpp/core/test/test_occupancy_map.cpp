#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/core/occupancy_map.hpp"

namespace lf = leader_follower;

namespace {

const std::string kFixtures = std::string(LF_SOURCE_DIR) + "/test/fixtures/maps/";

std::string errorOf(const std::string& yaml) {
  try {
    lf::loadOccupancyMap(kFixtures + yaml);
  } catch (const lf::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OccupancyMap, TinyMapFollowsMapServerSemantics) {
  const lf::OccupancyMap map = lf::loadOccupancyMap(kFixtures + "tiny.yaml");
  ASSERT_EQ(map.width, 4);
  ASSERT_EQ(map.height, 3);
  EXPECT_DOUBLE_EQ(map.resolution, 0.5);
  EXPECT_DOUBLE_EQ(map.origin_x, -1.0);
  // Image row 0 (top) is the last grid row.
  EXPECT_EQ(map.at(0, 2), lf::OccupancyMap::kOccupied);
  EXPECT_EQ(map.at(1, 2), lf::OccupancyMap::kFree);
  EXPECT_EQ(map.at(2, 2), lf::OccupancyMap::kUnknown);
  EXPECT_EQ(map.at(0, 0), lf::OccupancyMap::kOccupied);
  EXPECT_EQ(map.at(3, 0), lf::OccupancyMap::kUnknown);
}

TEST(OccupancyMap, NegateInvertsGrey) {
  const lf::OccupancyMap map = lf::loadOccupancyMap(kFixtures + "negated.yaml");
  EXPECT_EQ(map.at(0, 2), lf::OccupancyMap::kFree);
  EXPECT_EQ(map.at(1, 2), lf::OccupancyMap::kOccupied);
}

TEST(OccupancyMap, WorldCellRoundTrip) {
  const lf::OccupancyMap map = lf::loadOccupancyMap(kFixtures + "tiny.yaml");
  int cx = -1, cy = -1;
  ASSERT_TRUE(map.worldToCell(-0.9, 2.1, &cx, &cy));
  EXPECT_EQ(cx, 0);
  EXPECT_EQ(cy, 0);
  double x = 0, y = 0;
  map.cellToWorld(3, 2, &x, &y);
  EXPECT_NEAR(x, 0.75, 1e-9);
  EXPECT_NEAR(y, 3.25, 1e-9);
  EXPECT_FALSE(map.worldToCell(-1.1, 2.1, &cx, &cy));
}

TEST(OccupancyMap, SmallHouseLoads) {
  const lf::OccupancyMap map =
      lf::loadOccupancyMap(std::string(LF_SOURCE_DIR) + "/maps/small_house.yaml");
  EXPECT_EQ(map.width, 500);
  EXPECT_EQ(map.height, 500);
  EXPECT_NEAR(map.origin_x, -12.5, 1e-9);
  int cx = 0, cy = 0;
  ASSERT_TRUE(map.worldToCell(5.0, 1.0, &cx, &cy));
  EXPECT_EQ(map.at(cx, cy), lf::OccupancyMap::kFree) << "the leader's start cell must be free";
  size_t occupied = 0;
  for (int8_t v : map.data) occupied += v == lf::OccupancyMap::kOccupied;
  EXPECT_GT(occupied, 1000u);
}

TEST(OccupancyMap, ErrorsNameFileKeyAndValue) {
  EXPECT_NE(errorOf("missing_image.yaml").find("missing_image.yaml: image = '"), std::string::npos);
  EXPECT_NE(errorOf("missing_image.yaml").find("file not found"), std::string::npos);
  EXPECT_NE(errorOf("negative_resolution.yaml").find("resolution = '-0.5': must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("text_resolution.yaml").find("resolution = 'fine': must be a number"),
            std::string::npos);
  EXPECT_NE(errorOf("unknown_key.yaml").find("unknown_key.yaml: colour: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("short_origin.yaml").find("origin"), std::string::npos);
  EXPECT_NE(errorOf("undecodable_image.yaml").find("cannot be decoded"), std::string::npos);
  EXPECT_NE(errorOf("no_such_file.yaml").find("cannot be read"), std::string::npos);
}

TEST(OccupancyMap, SaveThenLoadIsIdentical) {
  const lf::OccupancyMap map = lf::loadOccupancyMap(kFixtures + "tiny.yaml");
  const auto folder = std::filesystem::temp_directory_path() / "lf_test_core_save";
  std::filesystem::create_directories(folder);
  const std::string yaml = (folder / "saved.yaml").string();
  lf::saveOccupancyMap(map, yaml);
  const lf::OccupancyMap again = lf::loadOccupancyMap(yaml);
  EXPECT_EQ(again.width, map.width);
  EXPECT_EQ(again.data, map.data);
  EXPECT_NEAR(again.origin_y, map.origin_y, 1e-6);
  std::filesystem::remove_all(folder);
}
