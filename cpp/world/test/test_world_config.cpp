#include <gtest/gtest.h>

#include <string>

#include "expect_contains.hpp"
#include "leader_follower/core/config_error.hpp"
#include "leader_follower/world/world.hpp"

namespace lfw = leader_follower::world;

namespace {

const std::string kFixtures = std::string(LF_SOURCE_DIR) + "/test/fixtures/worlds/";

struct InvalidWorld {
  const char* file;
  const char* key;
  const char* reason;
};

// Builds the world from the fixture and returns the error message ("" when it loads).
std::string errorOf(const std::string& file) {
  try {
    lfw::World::fromFile(kFixtures + file, 0);
  } catch (const leader_follower::ConfigError& e) {
    return e.what();
  }
  return "";
}

class InvalidWorldTest : public ::testing::TestWithParam<InvalidWorld> {};

TEST_P(InvalidWorldTest, FailsNamingFileKeyAndReason) {
  const InvalidWorld& c = GetParam();
  const std::string message = errorOf(c.file);
  ASSERT_FALSE(message.empty()) << c.file << " loaded";
  EXPECT_CONTAINS(message, c.file);
  EXPECT_CONTAINS(message, c.key);
  EXPECT_CONTAINS(message, c.reason);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, InvalidWorldTest,
    ::testing::Values(
        InvalidWorld{"invalid_unknown_key.yaml", "gravity", "unknown key"},
        InvalidWorld{"invalid_unknown_robot_key.yaml", "robots[0].colour", "unknown key"},
        InvalidWorld{"invalid_wrong_type.yaml", "robots[0].pose.x = 'two'", "must be a number"},
        InvalidWorld{"invalid_missing_map_file.yaml", "map = 'no_such_map.yaml'", "file not found"},
        InvalidWorld{"invalid_missing_map_key.yaml", "map", "missing key"},
        InvalidWorld{"invalid_no_robots.yaml", "robots", "non-empty list"},
        InvalidWorld{"invalid_missing_pose.yaml", "robots[0].pose", "missing key"},
        InvalidWorld{"invalid_model.yaml", "robots[0].model = 'burger'", "unknown model"},
        InvalidWorld{"invalid_duplicate_name.yaml", "robots[1].name = 'leader'",
                     "duplicate robot name"},
        InvalidWorld{"invalid_bad_name.yaml", "robots[0].name = '2nd-robot'", "ROS name"},
        InvalidWorld{"invalid_speed_above_model.yaml", "robots[0].limits.max_linear_speed = '0.5'",
                     "must be <= 0.26"},
        InvalidWorld{"invalid_negative_acceleration.yaml",
                     "robots[0].limits.max_angular_acceleration = '-1.0'", "must be >= 0"},
        InvalidWorld{"invalid_laser_ranges.yaml", "robots[0].sensors.laser.range_max = '0.3'",
                     "must be > range_min"},
        InvalidWorld{"invalid_laser_rate.yaml", "robots[0].sensors.laser.rate = '3.0'",
                     "must divide the physics rate"},
        InvalidWorld{"invalid_physics_rate.yaml", "physics.rate = '5'", "must be in [10, 1000]"},
        InvalidWorld{"invalid_inside_wall.yaml", "robots[0].pose = '{x: 4.25, y: 2.75, yaw: 0}'",
                     "inside a wall"},
        InvalidWorld{"invalid_overlapping.yaml", "robots[1].pose", "overlaps robot 'leader'"},
        InvalidWorld{"invalid_outside_map.yaml", "robots[0].pose", "outside the map"},
        InvalidWorld{"invalid_not_yaml.yaml", "(file)", "is not valid YAML"},
        InvalidWorld{"invalid_duplicate_key.yaml", "robots[0].pose.x", "key given twice"},
        InvalidWorld{"invalid_empty.yaml", "(file)", "is empty"}));

TEST(WorldConfig, MissingWorldFileIsAConfigError) {
  EXPECT_CONTAINS(errorOf("no_such_world.yaml"), "cannot be read");
}

TEST(WorldConfig, ShippedWorldsLoadWithTheCourseStarts) {
  const std::string worlds = std::string(LF_SOURCE_DIR) + "/config/worlds/";
  auto house = lfw::World::fromFile(worlds + "small_house.yaml", 0);
  ASSERT_EQ(house->robotCount(), 2u);
  EXPECT_EQ(house->robotName(0), "leader");
  EXPECT_DOUBLE_EQ(house->pose(0).x, 5.0);
  EXPECT_DOUBLE_EQ(house->pose(0).y, 1.0);
  EXPECT_EQ(house->robotName(1), "follower");
  EXPECT_DOUBLE_EQ(house->pose(1).x, 4.0);
  EXPECT_DOUBLE_EQ(house->pose(1).theta, 0.0);
  EXPECT_TRUE(house->config().robots[1].camera.enabled);
  // 250,000 cells became a few thousand rectangles.
  EXPECT_LT(house->staticRectangleCount(), 6000u);
  auto quick = lfw::World::fromFile(worlds + "quick_test.yaml", 0);
  EXPECT_EQ(quick->robotCount(), 2u);
}

}  // namespace
