#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <regex>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/vision/appearance.hpp"
#include "leader_follower/vision/scene.hpp"

namespace leader_follower {
namespace vision {
namespace {

const std::string kFixtures = std::string(LF_SOURCE_DIR) + "/test/fixtures/vision/";

TEST(Appearance, WorldFileGivesMapAndEveryKey) {
  const WorldView view = loadWorldView(kFixtures + "world.yaml");
  EXPECT_EQ(view.map_yaml, kFixtures + "room.yaml");
  EXPECT_TRUE(view.unknown_is_solid);
  EXPECT_DOUBLE_EQ(view.appearance.wall_height, 1.2);
  EXPECT_EQ(view.appearance.floor_colour, (Rgb{140, 120, 100}));
  ASSERT_EQ(view.appearance.regions.size(), 1u);
  EXPECT_EQ(view.appearance.regions[0].name, "east");
  EXPECT_EQ(view.appearance.regions[0].wall_colour, (Rgb{180, 60, 40}));
}

TEST(Appearance, AbsentSectionGivesDefaults) {
  const Appearance a = parseAppearance(YAML::Load("{}")["appearance"], "w.yaml");
  EXPECT_DOUBLE_EQ(a.wall_height, Appearance().wall_height);
  EXPECT_FALSE(a.dark_walls);
}

void expectError(const std::string& file, const std::string& pattern) {
  try {
    loadWorldView(kFixtures + file);
    FAIL() << "no error for " << file;
  } catch (const ConfigError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
  }
}

TEST(Appearance, ErrorsNameFileKeyAndValue) {
  expectError("bad_appearance_key.yaml",
              "bad_appearance_key.yaml: appearance.wall_hieght: unknown key");
  expectError("bad_appearance_colour.yaml",
              "bad_appearance_colour.yaml: appearance.floor_colour\\[1\\] = '300': must be");
  expectError("bad_appearance_region.yaml",
              "appearance.regions\\[0\\].max = '\\[1, 1\\]': must be greater than min");
  expectError("missing.yaml", "missing.yaml: .*cannot read");
}

// Nine aliases of the level below, ten levels deep: 9^10 values if the message expanded them.
TEST(Appearance, AliasBombValueIsShownCutShort) {
  std::string text = "appearance:\n  wall_colour:\n    - &l0 [x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 10; ++level) {
    text += "    - &l" + std::to_string(level) + " [";
    for (int i = 0; i < 9; ++i) text += (i ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  try {
    parseAppearance(YAML::Load(text)["appearance"], "bomb.yaml");
    FAIL() << "no error for the alias bomb";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(std::regex_search(
        what, std::regex("bomb.yaml: appearance.wall_colour = '.*\\.\\.\\..*': must be")))
        << what;
    EXPECT_LT(what.size(), 300u) << what;
  }
}

TEST(Scene, ParentFramesOfRobots) {
  std::string robot;
  double z = -1;
  EXPECT_TRUE(robotOfFrame("leader_tf/base_footprint", &robot, &z));
  EXPECT_EQ(robot, "leader");
  EXPECT_DOUBLE_EQ(z, 0.0);
  EXPECT_TRUE(robotOfFrame("/leader_tf/base_link", &robot, &z));
  EXPECT_DOUBLE_EQ(z, 0.010);
  EXPECT_FALSE(robotOfFrame("leader_tf/base_scan", &robot, &z));
  EXPECT_FALSE(robotOfFrame("map", &robot, &z));
}

TEST(Scene, CameraMountIsTheWafflesOpticalFrame) {
  const Eigen::Isometry3d mount = waffleCameraMount();
  EXPECT_TRUE(mount.translation().isApprox(Eigen::Vector3d(0.069, -0.047, 0.117)));
  EXPECT_TRUE(mount.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));   // forward
  EXPECT_TRUE(mount.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));  // right
  const Eigen::Isometry3d back = uprightPlateOffset(-0.05, 0, 0.3, M_PI);
  EXPECT_TRUE(back.linear().col(2).isApprox(-Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE(back.linear().col(1).isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
