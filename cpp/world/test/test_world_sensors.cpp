#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "expect_contains.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/world/diff_drive.hpp"
#include "leader_follower/world/static_geometry.hpp"
#include "leader_follower/world/world.hpp"

namespace lfw = leader_follower::world;

namespace {

// The quick-test room with its noise models off: these tests compare with exact values.
const std::string kQuickTest =
    std::string(LF_SOURCE_DIR) + "/test/fixtures/worlds/quick_test_exact.yaml";
constexpr size_t kLeader = 0;

TEST(WorldLaser, SeesWallsAndTheOtherRobot) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  const lfw::LaserScan scan = world->scan(kLeader);
  ASSERT_EQ(scan.ranges.size(), 360u);
  EXPECT_NEAR(scan.angle_increment, 2 * M_PI / 360, 1e-9);
  // The laser sits at x = 2 - 0.064 = 1.936; walls at x 5.9, y 0.1 and y 3.9.
  EXPECT_TRUE(std::isinf(scan.ranges[0]) && scan.ranges[0] > 0);  // 3.96 m > range_max
  EXPECT_NEAR(scan.ranges[90], 2.9, 0.005);
  EXPECT_NEAR(scan.ranges[270], 0.9, 0.005);
  // Behind: the follower's front edge at x = 1.077.
  EXPECT_NEAR(scan.ranges[180], 1.936 - 1.077, 0.005);
}

TEST(WorldLaser, ScansAtItsRate) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  int scans = 0;
  for (int i = 0; i < 100; ++i) {
    world->step();
    scans += world->scanDue(kLeader) ? 1 : 0;
  }
  EXPECT_EQ(scans, 5);
}

TEST(WorldPose, SetRobotPoseChecksThePlace) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  EXPECT_CONTAINS(world->setRobotPose(kLeader, {4.25, 2.75, 0.0}), "inside a wall");
  EXPECT_CONTAINS(world->setRobotPose(kLeader, {1.1, 1.0, 0.0}), "overlaps robot 'follower'");
  EXPECT_CONTAINS(world->setRobotPose(kLeader, {-3.0, 1.0, 0.0}), "outside the map");
  EXPECT_EQ(world->setRobotPose(kLeader, {3.0, 2.0, 1.0}), "");
  EXPECT_NEAR(world->pose(kLeader).x, 3.0, 1e-6);
  EXPECT_NEAR(world->pose(kLeader).theta, 1.0, 1e-6);
  // A teleport is a kidnapping: odometry does not jump, the exact localization follows.
  EXPECT_DOUBLE_EQ(world->odometry(kLeader).x, 0.0);
  EXPECT_NEAR(world->mapToOdom(kLeader).x, 3.0, 1e-6);
}

TEST(WorldPlates, AttachValidatesAndDetachRemoves) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  lfw::Plate plate;
  plate.name = "leader_marker_front";
  plate.parent_frame = "/leader_tf/base_footprint";
  plate.orientation[3] = 2.0;
  plate.size = 0.15;
  plate.border = 0.02;
  lfw::PlateRegistry& plates = world->plates();
  EXPECT_EQ(plates.attach(plate), "");
  ASSERT_EQ(plates.plates().size(), 1u);
  EXPECT_EQ(plates.plates()[0].parent_frame, "leader_tf/base_footprint");
  EXPECT_DOUBLE_EQ(plates.plates()[0].orientation[3], 1.0);
  EXPECT_CONTAINS(plates.attach(plate), "is attached");

  lfw::Plate bad = plate;
  bad.name = "other";
  bad.parent_frame = "ghost_tf/base_link";
  EXPECT_CONTAINS(plates.attach(bad), "unknown robot 'ghost'");
  bad.parent_frame = "leader_tf/wheel";
  EXPECT_CONTAINS(plates.attach(bad), "unknown frame");
  bad.parent_frame = "leader_tf/base_link";
  bad.size = 0.0;
  EXPECT_CONTAINS(plates.attach(bad), "size = 0");
  bad.size = 0.1;
  bad.dictionary = 99;
  EXPECT_CONTAINS(plates.attach(bad), "dictionary = 99");
  bad.dictionary = 0;
  bad.marker_id = 50;
  EXPECT_CONTAINS(plates.attach(bad), "has ids 0..49");
  bad.marker_id = 1;
  bad.orientation[3] = 0.0;
  EXPECT_CONTAINS(plates.attach(bad), "quaternion");
  EXPECT_EQ(plates.plates().size(), 1u);

  EXPECT_CONTAINS(plates.detach("nothing"), "no object named 'nothing'");
  EXPECT_EQ(plates.detach("leader_marker_front"), "");
  EXPECT_TRUE(plates.plates().empty());
}

TEST(DiffDrive, WheelLimitAndAccelerationLimit) {
  lfw::RobotLimits limits;
  limits.max_wheel_speed = 0.26;
  lfw::DiffDrive drive(limits, 0.287);
  const lfw::Twist2D clamped = drive.clamp({0.26, 1.82});
  double left = 0, right = 0;
  drive.wheelSpeeds(clamped, &left, &right);
  EXPECT_LE(std::fabs(right), 0.26 + 1e-12);
  EXPECT_LE(std::fabs(left), 0.26 + 1e-12);
  const lfw::Twist2D first = drive.step({0.2, 0.0}, 0.01);
  EXPECT_NEAR(first.v, limits.max_linear_acceleration * 0.01, 1e-12);
}

TEST(StaticGeometry, RectanglesCoverExactlyTheSolidCells) {
  leader_follower::OccupancyMap map;
  map.width = 7;
  map.height = 5;
  map.resolution = 0.1;
  const char* rows[] = {"##..#..", "##..?..", "...###.", "#..###.", "#......"};
  for (int cy = 0; cy < map.height; ++cy)
    for (int cx = 0; cx < map.width; ++cx) {
      const char c = rows[cy][cx];
      map.data.push_back(c == '#' ? 100 : c == '?' ? -1 : 0);
    }
  for (bool unknown_solid : {true, false}) {
    std::vector<int> cover(map.data.size(), 0);
    for (const lfw::CellRect& r : lfw::mergeSolidCells(map, unknown_solid))
      for (int y = r.cy; y < r.cy + r.height; ++y)
        for (int x = r.cx; x < r.cx + r.width; ++x) ++cover[y * map.width + x];
    for (int cy = 0; cy < map.height; ++cy)
      for (int cx = 0; cx < map.width; ++cx)
        EXPECT_EQ(cover[cy * map.width + cx], lfw::isSolidCell(map, cx, cy, unknown_solid) ? 1 : 0)
            << cx << "," << cy;
  }
  EXPECT_EQ(lfw::mergeSolidCells(map, false).size(), 4u);
}

}  // namespace
